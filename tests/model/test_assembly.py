"""Assembly of M, C, K: symmetry, definiteness, rigid motions, statics, and the two assembly routes."""

import re
from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.model.assembly import assemble, geometry
from aircraft_ss.model.description import parameter_matrix
from aircraft_ss.model.reader import parse_description
from aircraft_ss.model.shipped import paper_description

ROOT = Path(__file__).resolve().parents[2]
G = 9.80665


def _bicycle():
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    return parse_description(re.search(r"```toml\n(.*?)```", text, re.S).group(1))


def _two_occupants():
    return parse_description((ROOT / "docs" / "examples" / "two_occupants.toml").read_text(encoding="utf-8"))


DESCRIPTIONS = {"paper": paper_description, "bicycle": _bicycle, "two_occupants": _two_occupants}


@pytest.fixture(scope="module", params=sorted(DESCRIPTIONS))
def desc(request):
    return DESCRIPTIONS[request.param]()


def _translational(desc):
    return np.array([0.0 if b.rotational else 1.0 for b in desc.bodies])


def test_matrices_symmetric_mass_definite_stiffness_definite_when_grounded(desc):
    a = assemble(desc)
    for name in ("M", "C", "K"):
        A = getattr(a, name)[0]
        assert np.array_equal(A, A.T), name
    assert np.all(np.linalg.eigvalsh(a.M[0]) > 0)
    assert np.all(np.linalg.eigvalsh(a.C[0]) >= -1e-9 * np.abs(a.C[0]).max())
    w = np.linalg.eigvalsh(a.K[0])
    assert w.min() > 1e-12 * w.max()           # every body reaches the ground through a spring


def test_a_uniform_ground_rise_lifts_every_translation_by_exactly_that_much(desc):
    # K x = K_r r with every ground input at h: the whole aircraft rises by h, nothing rotates
    a = assemble(desc)
    h = 0.037
    r = h * np.ones(len(desc.ground_inputs))
    x = np.linalg.solve(a.K[0], a.K_r[0] @ r)
    np.testing.assert_allclose(x, h * _translational(desc), atol=1e-12)
    # the same holds for the damping: a rigid lift at a uniform rate stretches no damper
    np.testing.assert_allclose(a.C[0] @ (h * _translational(desc)), a.C_r[0] @ r, atol=1e-9 * np.abs(a.C_r).max())


def test_the_ground_carries_the_weight_in_static_equilibrium(desc):
    # K x = -M g (translations): the links to the ground push up with the total weight
    a = assemble(desc)
    t = _translational(desc)
    x = np.linalg.solve(a.K[0], -a.M[0] @ t * G)
    to_ground = np.flatnonzero(np.abs(a.G).sum(axis=1))
    forces = a.k[0] * (a.U[0] @ x)                      # tension of every link (r = 0)
    assert -forces[to_ground].sum() == pytest.approx(t @ a.M[0] @ t * G, rel=1e-10)


def test_k_and_k_r_are_the_link_sums_and_b_u_the_actuator_columns(desc):
    a = assemble(desc)
    U, Gm, k, c = a.U[0], a.G, a.k[0], a.c[0]
    np.testing.assert_allclose(a.K[0], U.T @ np.diag(k) @ U, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(a.C[0], U.T @ np.diag(c) @ U, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(a.K_r[0], U.T @ np.diag(k) @ Gm, rtol=1e-13, atol=1e-9)
    act = [j for j, link in enumerate(desc.links) if link.actuator]
    np.testing.assert_array_equal(a.B_u[0], U[act].T)
    # the link ends: +1 at a body on top, -1 below, ground inputs in G
    for j, link in enumerate(desc.links):
        if link.bottom.startswith("ground:"):
            assert Gm[j, desc.ground_inputs.index(link.bottom[7:])] == 1.0
        if link.top in desc.dofs:
            assert U[j, desc.dofs.index(link.top)] == 1.0


def test_point_vectors_bounce_plus_arm_times_pitch_positive_pitch_lowers_the_nose():
    # docs/model-format.md: x positive aft, positive pitch lowers the nose; a point at x moves y_f + x theta
    desc = _bicycle()
    _, _, P = geometry(desc, parameter_matrix(desc))
    arms = {"nose_gear_mount": -7.76, "main_gear_mount": 1.94, "seat_mount": -7.0}
    for i, p in enumerate(desc.points):
        expected = np.zeros(len(desc.dofs))
        expected[desc.dofs.index("y_f")] = 1.0
        expected[desc.dofs.index("theta")] = arms[p.name]
        np.testing.assert_allclose(P[0, i], expected, rtol=1e-15)


def test_batched_assembly_equals_one_model_at_a_time():
    desc = paper_description()
    base = parameter_matrix(desc, 3)
    rng = np.random.default_rng(5)
    names = list(desc.parameters)
    stiff = [i for i, n in enumerate(names) if desc.parameters[n].dimension in ("stiffness", "damping", "mass")]
    lengths = [i for i, n in enumerate(names) if desc.parameters[n].dimension == "length"]
    same_geometry = base.copy()
    same_geometry[:, stiff] *= rng.uniform(0.5, 2.0, (3, len(stiff)))
    other_geometry = same_geometry.copy()
    other_geometry[:, lengths] *= rng.uniform(0.8, 1.2, (3, len(lengths)))
    for values in (same_geometry, other_geometry):       # the shared-geometry route and the general one
        batch = assemble(desc, values)
        for i in range(3):
            one = assemble(desc, values[i:i + 1])
            for name in ("M", "C", "K", "K_r", "C_r", "B_u", "P"):
                np.testing.assert_allclose(getattr(batch, name)[i], getattr(one, name)[0], rtol=1e-13,
                                           atol=1e-15 * np.abs(getattr(one, name)).max(), err_msg=name)


def test_values_of_the_wrong_shape_are_refused():
    desc = _bicycle()
    with pytest.raises(ValueError, match=rf"values must have shape \(N, {len(desc.parameters)}\)"):
        assemble(desc, np.ones((2, len(desc.parameters) + 1)))
