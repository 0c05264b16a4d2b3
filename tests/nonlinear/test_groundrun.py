"""Ground-run figures from states: at rest the static loads and margins, a rigid bounce gives the
airborne time in closed form, and the ground carries weight plus the rigid body's inertia."""

import numpy as np
import pytest

from aircraft_ss.model.gearlaws import G
from aircraft_ss.model.shipped import paper_model
from aircraft_ss.nonlinear.groundrun import PILOT_LIMIT, GroundRun, ground_runs
from aircraft_ss.nonlinear.plant import GroundPlant


@pytest.fixture(scope="module")
def plant():
    return GroundPlant(paper_model())


def _runs(plant, Y, lift=None):
    N, B = Y.shape[:2]
    ng = len(plant.model.ground_inputs)
    t = np.arange(N) * 1e-3
    zeros = np.zeros((N, B, ng))
    return ground_runs(plant, "test", t, Y, zeros, zeros, lift), t


def test_at_rest_every_figure_is_the_static_one(plant):
    Y = np.zeros((50, 2, 2 * plant.model.n))
    runs, _ = _runs(plant, Y)
    assert len(runs) == 2 and all(isinstance(r, GroundRun) for r in runs)
    r = runs[0]
    np.testing.assert_allclose(r.peak_strut_load, [law.static_load for law in plant.laws], rtol=1e-12)
    assert r.load_factor == pytest.approx(1.0, rel=1e-10)
    np.testing.assert_allclose(r.top_margin, plant.s_eq, rtol=1e-12)
    np.testing.assert_allclose(r.bottom_margin, [law.strut.stroke - law.static_stroke for law in plant.laws],
                               rtol=1e-12)
    np.testing.assert_array_equal(r.airborne_time, 0.0)
    assert r.pilot_peak < 1e-9 and not r.pilot_exceeds
    assert r.comfort is None                       # under 1 s


def test_a_rigid_bounce_leaves_each_tyre_for_the_closed_form_time(plant):
    # Y = a sin(w t) * rise: each tyre's compression is d_eq - a sin(w t), so it is airborne while
    # sin(w t) > d_eq / a: a fraction 1/2 - arcsin(d_eq / a) / pi of whole periods
    n = plant.model.n
    # slow enough (a w = 0.5 m/s) that the tyre dampers never pull a tyre off before it leaves:
    # k d + c (d / d_onset) d' > 0 for d' > -k d_onset / c = -0.78 m/s
    f, a = 1.0, 0.08
    t = np.arange(2000) * 1e-3                      # 2 periods
    w = 2 * np.pi * f
    Y = np.zeros((t.size, 1, 2 * n))
    Y[:, 0, :n] = a * np.sin(w * t)[:, None] * plant.rise
    Y[:, 0, n:] = a * w * np.cos(w * t)[:, None] * plant.rise
    (run,), _ = _runs(plant, Y)
    expected = t.size * 1e-3 * (0.5 - np.arcsin(plant.d_eq / a) / np.pi)
    assert np.all(plant.d_eq < a)
    np.testing.assert_allclose(run.airborne_time, expected, atol=3e-3)
    # the struts stay at their static stroke: the bounce is rigid
    np.testing.assert_allclose(run.stroke, np.repeat(plant.s_eq[:, None], t.size, axis=1), atol=1e-12)


def test_the_ground_load_is_weight_plus_the_rigid_inertia(plant):
    # rise^T M x'' = sum of tyre loads - weight (no lift): load factor from a random motion
    rng = np.random.default_rng(7)
    n = plant.model.n
    Y = 2e-3 * rng.normal(size=(30, 1, 2 * n))
    (run,), _ = _runs(plant, Y)
    xdd, _ = plant.accelerations(Y[:, 0], np.zeros((30, 3)), np.zeros((30, 3)))
    total = run.tyre_force.sum(axis=0)
    np.testing.assert_allclose(total - plant.weight, xdd @ plant.model.M @ plant.rise, rtol=1e-9,
                               atol=1e-9 * plant.weight)
    assert run.load_factor == pytest.approx(total.max() / plant.weight)


def test_lift_at_the_static_state_accelerates_the_aircraft_and_the_text(plant):
    n = plant.model.n
    Y = np.zeros((20, 1, 2 * n))
    (run,), _ = _runs(plant, Y, lift=np.full((20, 1), 1.0))
    # all the weight on the wing at the static state: the tyres still carry their static loads,
    # so the aircraft accelerates up; the ground load itself is unchanged
    assert run.load_factor == pytest.approx(1.0, rel=1e-10)
    assert run.pilot_peak > 0.1
    assert PILOT_LIMIT == pytest.approx(0.4 * G)
    text = run.text()
    assert text.startswith("test:") and ("OUTSIDE" in text) == run.pilot_exceeds
    rows = run.table()
    assert [r["gear"] for r in rows] == [g.name for g in plant.gears]
