"""The nonlinear ground plant (aircraft_ss.nonlinear.plant): static equilibrium, its linearisation
is the linear model, a rigid rise of runway and aircraft changes nothing, lift balances weight,
stacked plants are their rows."""

import re
from pathlib import Path

import control
import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.gearlaws import G
from aircraft_ss.model.shipped import load_model, paper_model
from aircraft_ss.nonlinear.plant import GroundPlant, ground_plant, stack_plants

ROOT = Path(__file__).resolve().parents[2]


def _bicycle(tmp_path_factory):
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    path = tmp_path_factory.mktemp("nlplant") / "bicycle.toml"
    path.write_text(re.search(r"```toml\n(.*?)```", text, re.S).group(1), encoding="utf-8")
    return load_model(path)


@pytest.fixture(scope="module", params=["paper", "bicycle"])
def plant(request, tmp_path_factory):
    model = paper_model() if request.param == "paper" else _bicycle(tmp_path_factory)
    return GroundPlant(model)


def _zeros(plant, batch=()):
    m = plant.model
    return (np.zeros(batch + (2 * m.n,)), np.zeros(batch + (len(m.ground_inputs),)),
            np.zeros(batch + (len(m.ground_inputs),)))


def test_static_equilibrium_rest_forces_and_weight(plant):
    m = plant.model
    y, r, rd = _zeros(plant)
    xdd, (s, sd, d, dd, Fs, Ft) = plant.accelerations(y, r, rd)
    assert np.abs(xdd).max() < 1e-9
    np.testing.assert_allclose(Fs, [law.static_load for law in plant.laws], rtol=1e-12)
    np.testing.assert_allclose(Ft, [law.tyre_load for law in plant.laws], rtol=1e-12)
    # the tyres carry the weight of every translating body
    mass = sum(m.M[i, i] for i, b in enumerate(m.description.bodies) if not b.rotational)
    assert plant.weight == pytest.approx(mass * G, rel=1e-12)
    assert Ft.sum() == pytest.approx(plant.weight, rel=1e-10)
    for law in plant.laws:
        assert float(law.strut.force(law.static_stroke, 0.0)) == pytest.approx(law.static_load, rel=1e-12)
        assert 0 < law.static_stroke < law.strut.stroke


def test_linearisation_at_rest_is_the_linear_model(plant):
    # central differences of the nonlinear accelerations: -M^-1 K, -M^-1 C, M^-1 K_r, M^-1 C_r
    m = plant.model
    n, ng = m.n, len(m.ground_inputs)
    Minv = np.linalg.inv(m.M)
    y0, r0, rd0 = _zeros(plant)
    h = 1e-7
    cols = {"x": (n, lambda e: (np.r_[e, np.zeros(n)], r0, rd0)),
            "v": (n, lambda e: (np.r_[np.zeros(n), e], r0, rd0)),
            "r": (ng, lambda e: (y0, e, rd0)), "rd": (ng, lambda e: (y0, r0, e))}
    expected = {"x": -Minv @ m.K, "v": -Minv @ m.C, "r": Minv @ m.K_r, "rd": Minv @ m.C_r}
    for key, (size, args) in cols.items():
        J = np.empty((n, size))
        for j in range(size):
            e = np.zeros(size)
            e[j] = h
            J[:, j] = (plant.accelerations(*args(e))[0] - plant.accelerations(*args(-e))[0]) / (2 * h)
        scale = np.abs(expected[key]).max()
        np.testing.assert_allclose(J, expected[key], atol=1e-5 * scale, err_msg=key)


def test_the_iosystem_linearised_at_rest_is_to_statespace(plant):
    m = plant.model
    sys = plant.iosystem()
    lin = m.to_statespace()
    ng, na = len(m.ground_inputs), len(m.actuators)
    L = control.linearize(sys, np.zeros(sys.nstates), np.zeros(sys.ninputs), eps=1e-9)   # forward differences
    k = ng + na
    assert sys.state_labels == lin.state_labels and sys.output_labels[:lin.noutputs] == lin.output_labels
    for name in ("A", "B", "C", "D"):
        got = np.asarray(getattr(L, name))
        want = np.asarray(getattr(lin, name))
        if name in ("B", "D"):
            np.testing.assert_allclose(got[..., k:][:lin.noutputs if name == "D" else None], 0.0,
                                       atol=1e-5 * max(np.abs(want).max(), 1.0))
            got = got[..., :k]
        if name in ("C", "D"):
            got = got[:lin.noutputs]
        scale = max(np.abs(want).max(), 1.0)
        np.testing.assert_allclose(got, want, atol=1e-5 * scale, err_msg=name)


def test_a_rigid_rise_of_runway_and_aircraft_is_still_equilibrium(plant):
    m = plant.model
    h = 0.3
    y = np.r_[h * plant.rise, np.zeros(m.n)]
    r = np.full(len(m.ground_inputs), h)
    xdd, (s, sd, d, dd, Fs, Ft) = plant.accelerations(y, r, np.zeros_like(r))
    assert np.abs(xdd).max() < 1e-8
    np.testing.assert_allclose(s, plant.s_eq, atol=1e-12)
    np.testing.assert_allclose(d, plant.d_eq, atol=1e-12)


def test_lift_equal_to_weight_lifts_with_exactly_the_weight(plant):
    m = plant.model
    y, r, rd = _zeros(plant)
    xdd, _ = plant.accelerations(y, r, rd, lift=1.0)
    # the net vertical force on the rigid rise: rise^T M x'' = lift = W
    assert plant.rise @ m.M @ xdd == pytest.approx(plant.weight, rel=1e-9)
    # on the fuselage only: the lift vector has no component on the other bodies
    fus = {m.index(dof) for dof in m.topology.fuselage.values() if dof}
    assert all(plant.lift_vector[i] == 0 for i in range(m.n) if i not in fus)


def test_stacked_plants_are_their_rows():
    model = paper_model()
    soft = GroundPlant(model, struts={g.name: {"pressure_ratio": 3.0} for g in model.topology.gears})
    base = ground_plant(model)
    both = stack_plants([base, soft])
    rng = np.random.default_rng(0)
    # large motions: the two strut laws share stiffness and damping at rest, not beyond
    y = 0.05 * rng.normal(size=(2, 2 * model.n))
    r = 0.05 * rng.normal(size=(2, 3))
    rd = 0.5 * rng.normal(size=(2, 3))
    xdd, _ = both.accelerations(y, r, rd)
    for b, p in enumerate((base, soft)):
        np.testing.assert_allclose(xdd[b], p.accelerations(y[b], r[b], rd[b])[0], rtol=1e-12, atol=1e-12)
    assert not np.allclose(soft.accelerations(y[0], r[0], rd[0])[0], base.accelerations(y[0], r[0], rd[0])[0],
                           rtol=1e-3)
    with pytest.raises(ModelError, match="plants\\[1\\] is not of the same model"):
        stack_plants([base, GroundPlant(paper_model(k_fs=50e3))])


def test_step_check_and_refusals():
    plant = GroundPlant(paper_model())
    lam = plant.stiffest_rate("rk4")
    assert plant.check_step(2.0 / lam) == pytest.approx(2.0 / lam)
    with pytest.raises(ValueError, match="too coarse"):
        plant.check_step(3.0 / lam)
    assert plant.stiffest_rate("etdrk4") < lam           # the linear part no longer limits the step
    with pytest.raises(ModelError, match="has no gears"):
        GroundPlant(paper_model("pilot"))
    with pytest.raises(ModelError, match="struts: no gear 'tail'"):
        GroundPlant(paper_model(), struts={"tail": {}})
