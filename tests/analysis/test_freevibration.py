"""Free vibration: initial_response against closed forms; damped modes against control.damp."""

import control
import numpy as np
import pytest
import scipy.linalg

from aircraft_ss import paper_model
from aircraft_ss.analysis.freevibration import damped_modes, free_vibration, modal_superposition


@pytest.mark.parametrize("amp", [0.001, 0.002])
def test_undamped_equals_modal_superposition(model, amp):
    r = free_vibration(model, {"y_tn": amp}, duration=2.0, damping=False)
    x = modal_superposition(model, {"y_tn": amp}, r.time)
    for i, d in enumerate(model.dofs):
        got = r.outputs[r.output_labels.index(d)]
        scale = max(np.abs(x[i]).max(), 1e-9 * amp)  # roll is zero by symmetry
        assert np.abs(got - x[i]).max() <= 1e-6 * scale, d
    phi = r.outputs[r.output_labels.index("phi")]
    assert np.abs(phi).max() < 1e-12 * amp  # a centre-line excitation does not roll


def test_damped_equals_matrix_exponential(model):
    r = free_vibration(model, {"y_tn": 0.001}, duration=2.0, damping=True, n_samples=201)
    sys = model.to_statespace()
    X0 = np.zeros(22)
    X0[0] = 0.001
    for k in (1, 50, 123, 200):
        xk = scipy.linalg.expm(sys.A * r.time[k]) @ X0
        for i, d in enumerate(model.dofs):
            got = r.outputs[r.output_labels.index(d), k]
            scale = max(np.abs(r.outputs[r.output_labels.index(d)]).max(), 1e-9)  # roll: 0
            assert abs(got - xk[i]) <= 1e-6 * scale, (d, k)


def test_amplitude_is_linear_in_initial_displacement(model):
    a = free_vibration(model, {"y_tn": 0.001})
    b = free_vibration(model, {"y_tn": 0.002})
    np.testing.assert_allclose(b.outputs, 2 * a.outputs, rtol=1e-12, atol=1e-18)


def test_undamped_energy_is_conserved(model):
    r = free_vibration(model, {"y_tn": 0.001}, duration=1.0)
    x = r.outputs[[r.output_labels.index(d) for d in model.dofs]]
    v = r.outputs[[r.output_labels.index(f"{d}_dot") for d in model.dofs]]
    E = 0.5 * np.einsum("it,ij,jt->t", v, model.M, v) + 0.5 * np.einsum("it,ij,jt->t", x, model.K, x)
    np.testing.assert_allclose(E, E[0], rtol=1e-6)


def test_damped_modes_agree_with_control_damp(model):
    dm = damped_modes(model)
    wn, zeta, poles = control.damp(model.to_statespace(), doprint=False)
    upper = poles.imag >= 0
    np.testing.assert_allclose(np.sort(dm.frequency_hz * 2 * np.pi), np.sort(wn[upper]), rtol=1e-9)
    np.testing.assert_allclose(np.sort(dm.zeta), np.sort(zeta[upper]), rtol=1e-9, atol=1e-12)
    assert len(dm.poles) == int(dm.oscillatory.sum()) + int((~dm.oscillatory).sum())
    assert 2 * dm.oscillatory.sum() + (~dm.oscillatory).sum() == 22
    assert np.all(dm.zeta[~dm.oscillatory] == pytest.approx(1.0))
    assert "real pole" in str(dm) and "overdamped" in dm.markdown()


def test_undamped_damped_modes_have_zero_damping():
    m = paper_model("pilot").with_values(**{k: 0.0 for k in ("c_fs", "c_sp", "c_pl", "c_pu", "c_lu", "c_uh")})
    dm = damped_modes(m)
    np.testing.assert_allclose(dm.zeta, 0.0, atol=1e-9)
    np.testing.assert_allclose(dm.frequency_hz, m.modes().frequencies_hz, rtol=1e-9)


def test_bad_arguments(model):
    with pytest.raises(ValueError, match="duration must be finite and > 0 s"):
        free_vibration(model, duration=-1)
    with pytest.raises(ValueError, match="no DOF 'y_q'"):
        free_vibration(model, {"y_q": 0.001})
    with pytest.raises(ValueError, match="n_samples"):
        free_vibration(model, n_samples=1)


def test_duration_sets_the_end_of_the_record(model):
    new = free_vibration(model, duration=0.5, n_samples=101)
    assert new.time[-1] == 0.5 and len(new.time) == 101
    with pytest.raises(TypeError, match="T"):            # the name of 0.1, removed in 0.2
        free_vibration(model, T=0.5, n_samples=101)


def test_damped_frequency(model):
    dm = damped_modes(model)
    wd = np.abs(dm.poles.imag) / (2 * np.pi)
    np.testing.assert_allclose(dm.damped_frequency_hz, wd, rtol=1e-15)
    # a pair: f_d = f_n sqrt(1 - zeta^2); a real pole does not oscillate
    osc = dm.oscillatory
    np.testing.assert_allclose(dm.damped_frequency_hz[osc],
                               dm.frequency_hz[osc] * np.sqrt(1 - dm.zeta[osc] ** 2), rtol=1e-12)
    assert np.all(dm.damped_frequency_hz[~osc] == 0)
    assert not hasattr(dm, "wn_hz")                        # the name of 0.1, removed in 0.2


def test_eigenvectors_are_those_of_the_plant(model):
    dm = damped_modes(model)
    A = np.asarray(model.to_statespace().A)
    V, W = dm.vectors, dm.left_vectors
    scale = np.linalg.norm(A, 2) * np.linalg.norm(V, axis=0)      # backward error of each pair
    assert np.max(np.linalg.norm(A @ V - V * dm.poles, axis=0) / scale) < 1e-13
    np.testing.assert_allclose(np.diag(W @ V), 1.0, atol=1e-9)
    assert dm.condition < 1e3


def test_dominant_dof_is_the_largest_kinetic_energy_share():
    """Two masses on springs in series: a heavy one on a soft spring over a light one on a stiff tyre.

    The slow mode is the heavy mass bouncing, the fast one the light mass
    between its springs (the textbook wheel-hop pair)."""
    from aircraft_ss.model import Model
    from aircraft_ss.model.reader import parse_description
    text = """
[model]
name = "two"
[bodies.low]
mass = "1 kg"
[bodies.high]
mass = "100 kg"
[links.tyre]
top = "low"
bottom = "ground:r"
k = "100000 N/m"
c = "10 N*s/m"
[links.spring]
top = "high"
bottom = "low"
k = "10000 N/m"
c = "10 N*s/m"
"""
    m = Model(parse_description(text))
    dm = damped_modes(m)
    assert dm.dominant == ("high", "low")
    # by hand: velocity part of each eigenvector, kinetic energy of each DOF
    v = dm.vectors[m.n:]
    e = np.real(np.conj(v) * (m.M @ v))
    assert [m.dofs[i] for i in np.argmax(e, axis=0)] == list(dm.dominant)
