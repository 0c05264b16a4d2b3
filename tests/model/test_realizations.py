"""Scaled and modal realisations: same input/output behaviour, better conditioned."""

import importlib.util

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import active_plant, lqr_cost, lqr_design
from aircraft_ss.algorithms.fastresponse import modal_frequency_response
from aircraft_ss.algorithms.signals import subsystem
from aircraft_ss.model.statespace import REALIZATIONS, realization_transform

HAVE_SLYCOT = importlib.util.find_spec("slycot") is not None


@pytest.fixture(scope="module")
def systems(model):
    return {r: model.to_statespace(realization=r) for r in REALIZATIONS}


def test_same_frequency_response(systems):
    omega = 2 * np.pi * np.logspace(-2, 2.5, 400)
    ref = modal_frequency_response(systems["physical"], omega, method="solve").complex
    # per channel (1e-9 relative); a channel that is zero by symmetry (phi_ddot
    # from u_n) is judged against its output's largest response
    peak = np.abs(ref).max(axis=2)
    row = peak.max(axis=1, keepdims=True)
    live = peak > 1e-10 * row
    for r in ("scaled", "modal"):
        s = systems[r]
        assert s.input_labels == systems["physical"].input_labels
        assert s.output_labels == systems["physical"].output_labels
        H = modal_frequency_response(s, omega, method="solve").complex
        err = np.abs(H - ref).max(axis=2)
        assert np.max(err[live] / peak[live]) < 1e-9, r
        assert np.max((err / row)[~live]) < 1e-9, r


def test_transform_maps_back(model, systems):
    phys = systems["physical"]
    for r in ("scaled", "modal"):
        T, s = realization_transform(model, r), systems[r]
        np.testing.assert_allclose(T @ s.A, phys.A @ T, atol=1e-9 * np.abs(phys.A @ T).max())
        np.testing.assert_allclose(T @ s.B, phys.B, atol=1e-9 * np.abs(phys.B).max())
        np.testing.assert_allclose(s.C, phys.C @ T, atol=1e-12 * np.abs(phys.C @ T).max())
    assert systems["scaled"].state_labels == phys.state_labels
    np.testing.assert_array_equal(realization_transform(model, "physical"), np.eye(22))


def test_modal_form_is_block_diagonal_with_the_damped_poles(model, systems):
    s = systems["modal"]
    A = s.A
    lam = np.linalg.eigvals(systems["physical"].A)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(lam),
                               rtol=1e-9)
    k = 0
    for name in s.state_labels:
        assert name.startswith("mode") and "Hz" in name
    while k < A.shape[0]:
        size = 2 if s.state_labels[k].endswith("_re") else 1
        assert not np.any(A[k:k + size, :k]) and not np.any(A[k:k + size, k + size:])
        k += size
    # frequencies in the names are |lambda| / 2 pi
    f = sorted(float(n.split("_")[-2 if n.endswith(("_re", "_im")) else -1][:-2])
               for n in s.state_labels if not n.endswith("_im"))
    np.testing.assert_allclose(f, np.sort(np.unique(np.round(np.abs(lam) / 2 / np.pi, 2))),
                               atol=0.006)


def test_condition_numbers_fall(model, systems):
    cond = {r: np.linalg.cond(s.A) for r, s in systems.items()}
    assert cond["scaled"] < cond["physical"] / 20 and cond["modal"] < cond["physical"] / 20
    for r in ("scaled", "modal"):
        assert np.linalg.cond(realization_transform(model, r)) < 1e4


def _mirror(model):
    """The left-right mirror as a DOF map from the model's own data: swap the
    DOFs the left and right runway inputs drive, reverse the roll DOF; checked
    to leave M, K and C unchanged."""
    n = model.n
    S = np.eye(n)
    left, right = (np.flatnonzero(model.K_r[:, model.ground_inputs.index(g)])
                   for g in ("r_l", "r_r"))
    for a, b in zip(left, right):
        S[[a, b]] = S[[b, a]]
    roll = model.description.fuselage["roll"]
    S[model.index(roll), model.index(roll)] = -1.0
    for M in (model.M, model.K, model.C):
        np.testing.assert_allclose(S.T @ M @ S, M, atol=1e-9 * np.abs(M).max())
    return S


def _expected_roll_states(model):
    S = _mirror(model)
    return S, 2 * int(np.sum(np.isclose(np.linalg.eigvalsh(S), -1.0)))   # states


def _blocks(sys):
    k, out = 0, []
    while k < sys.nstates:
        size = 2 if sys.state_labels[k].endswith("_re") else 1
        out.append(slice(k, k + size))
        k += size
    return out


def test_roll_modes_are_uncontrollable_from_the_nose_tyre(model, systems):
    """Exactly the antisymmetric (roll) modal states get no input from r_n and
    give no head output; their shapes are antisymmetric."""
    S, expected = _expected_roll_states(model)
    g = subsystem(systems["modal"], "y_h_ddot", "r_n")
    dead_b = np.flatnonzero(g.B[:, 0] == 0.0)
    assert dead_b.size == expected == 4
    c = np.abs(g.C[0])
    np.testing.assert_array_equal(dead_b, np.flatnonzero(c <= 1e-12 * c.max()))
    T = realization_transform(model, "modal")
    n = model.n
    for i in dead_b:
        for v in (T[:n, i], T[n:, i]):
            np.testing.assert_allclose(S @ v, -v, atol=1e-12 * np.abs(T[:, i]).max())
    assert any("phi" in g.state_labels[i] for i in dead_b)
    # the left main tyre drives them (the roll modes are not uncontrollable as such)
    assert np.all(subsystem(systems["modal"], inputs="r_l").B[dead_b, 0] != 0)


def test_ctrb_and_obsv_ranks_per_mode(model, systems):
    """numpy's default rank tolerance on each modal block: 22 - 4 controllable and
    observable states from the nose tyre to the head; the whole Krylov matrix is
    numerically rank-deficient in every realisation (eigenvalues 0.66-2500 rad/s)."""
    _, expected = _expected_roll_states(model)
    g = subsystem(systems["modal"], "y_h_ddot", "r_n")
    rc = sum(np.linalg.matrix_rank(control.ctrb(g.A[b, b], g.B[b])) for b in _blocks(g))
    ro = sum(np.linalg.matrix_rank(control.obsv(g.A[b, b], g.C[:, b])) for b in _blocks(g))
    assert rc == ro == 22 - expected
    for s in systems.values():
        gg = subsystem(s, "y_h_ddot", "r_n")
        assert np.linalg.matrix_rank(control.ctrb(gg.A, gg.B)) < 22 - expected


@pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot not installed")
def test_minreal_at_default_tolerance_removes_exactly_the_roll_states(model, systems):
    _, expected = _expected_roll_states(model)
    g = subsystem(systems["modal"], "y_h_ddot", "r_n")
    r = control.minreal(g, verbose=False)
    assert r.nstates == 22 - expected
    dead = np.flatnonzero(g.B[:, 0] == 0.0)
    live_poles = np.linalg.eigvals(np.delete(np.delete(g.A, dead, 0), dead, 1))
    np.testing.assert_allclose(np.sort_complex(r.poles()), np.sort_complex(live_poles),
                               rtol=1e-8)
    omega = np.logspace(-1, 3, 200)
    H = modal_frequency_response(g, omega, method="solve").complex
    Hr = modal_frequency_response(r, omega, method="solve").complex
    assert np.abs(H - Hr).max() <= 1e-8 * np.abs(H).max()
    # the physical realisation keeps them all (the failure this realisation fixes)
    assert control.minreal(subsystem(systems["physical"], "y_h_ddot", "r_n"),
                           verbose=False).nstates == 22


@pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot not installed")
@pytest.mark.parametrize("realization", ["scaled", "modal"])
def test_slycot_lqr_on_the_realisations(model, realization):
    """control.lqr through SLICOT works on the well-conditioned realisations and
    gives the package's (SciPy) gain once mapped back: K_x = K_z T^-1."""
    plant = active_plant(model)
    cost = lqr_cost(plant)
    T = realization_transform(model, realization)
    s = model.to_statespace(realization=realization)
    ui = [s.input_labels.index(u) for u in plant.controls]
    Qz = T.T @ cost.Q @ T
    Kz, _, E = control.lqr(s.A, s.B[:, ui], (Qz + Qz.T) / 2, cost.R, T.T @ cost.N,
                           method="slycot")
    K = np.linalg.solve(T.T, np.asarray(Kz).T).T
    ref = lqr_design(model).gain
    np.testing.assert_allclose(K, ref, rtol=0, atol=1e-6 * np.abs(ref).max())
    assert np.all(np.asarray(E).real < 0)


def test_bad_realization(model):
    with pytest.raises(ValueError, match="realization: must be one of 'physical', 'scaled'"):
        model.to_statespace(realization="balanced")
    with pytest.raises(ValueError, match="realization: must be one of"):
        realization_transform(model, "jordan")


@pytest.mark.parametrize("variant", ["vertical", "aircraft", "pilot", "asymmetric"])
def test_other_variants_and_an_asymmetric_model(variant):
    """Same input/output behaviour everywhere; the mirror is used only where it holds."""
    from aircraft_ss.model.statespace import _mirror

    if variant == "asymmetric":
        model = paper_model()
        model = model.with_values(**{"links.left_tyre.k": 1.1 * model.parameters["links.left_tyre.k"]})
    else:
        model = paper_model(variant)
    assert (_mirror(model) is not None) == (variant == "aircraft")
    phys = model.to_statespace()
    omega = 2 * np.pi * np.logspace(-1, 2.5, 200)
    ref = modal_frequency_response(phys, omega, method="solve").complex
    peak = np.abs(ref).max(axis=2)
    live = peak > 1e-10 * peak.max(axis=1, keepdims=True)
    for r in ("scaled", "modal"):
        s = model.to_statespace(realization=r)
        err = np.abs(modal_frequency_response(s, omega, method="solve").complex - ref).max(axis=2)
        assert np.max(err[live] / peak[live]) < 1e-9, r
        assert np.linalg.cond(s.A) < np.linalg.cond(phys.A) / 10
