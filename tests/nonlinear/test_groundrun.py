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


# -- beyond the gear model: bottoming struts, tyres beyond their data, the load factor ---------------

def _bump_run(plant, height, **kw):
    from aircraft_ss.excitation.profiles import one_minus_cosine
    from aircraft_ss.nonlinear.scenarios import taxi_run

    return taxi_run(plant, one_minus_cosine(height, 5.0, total_length=40.0), 20.0, **kw)


@pytest.mark.parametrize("which", ["paper", "turboprop", "beam_cabin"])
def test_a_3_m_bump_is_flagged_out_of_model_and_refused_when_strict(which, request):
    model = paper_model() if which == "paper" else request.getfixturevalue(which)
    plant = GroundPlant(model)
    small = _bump_run(plant, 0.01, strict=True)            # a 1 cm bump stays within the gear model
    assert small.within_model and small.verdicts() == [] and "OUT OF MODEL" not in small.text()
    run = _bump_run(plant, 3.0)
    assert not run.within_model
    assert "OUT OF MODEL" in run.headline() and "OUT OF MODEL" in run.verdicts()[0]
    struts = [e for e in run.exceedances if e.quantity == "strut stroke"]
    # flagged exactly where the recorded stroke passes the usable stroke (the bottom margin < 0)
    assert {e.gear for e in struts} == {g for g, m in zip(run.gears, run.bottom_margin) if m < 0}
    assert struts
    for e in struts:
        g = run.gears.index(e.gear)
        assert e.limit == run.stroke_limit[g] == plant.laws[g].strut.stroke
        assert e.value == pytest.approx(run.stroke[g].max(), rel=1e-12)
        assert e.time == run.time[np.argmax(run.stroke[g] > e.limit)]
        assert e.gear in e.describe() and "strut stroke" in e.describe()
    first = struts[0]
    with pytest.raises(ValueError, match=rf"gear '{first.gear}': strut stroke .* from t = {first.time:.4g} s"):
        _bump_run(plant, 3.0, strict=True)
    with pytest.raises(ValueError, match="strict"):
        _bump_run(plant, 0.01, strict="yes")


def _paper_with_tyre_law(law):
    from importlib import resources

    from aircraft_ss.model.core import Model
    from aircraft_ss.model.reader import parse_description
    from aircraft_ss.model.variants import make_variant

    text = (resources.files("aircraft_ss") / "data" / "paper.toml").read_text()
    text = text.replace('strut = "nose_gear"\n', f'strut = "nose_gear"\ntyre_law = {{ {law} }}\n')
    return Model(make_variant(parse_description(text, "<paper+tyre>"), "full"), "full")


def test_a_tyre_beyond_its_max_deflection_and_a_load_factor_beyond_the_limit_are_flagged():
    plant = GroundPlant(paper_model())
    run = _bump_run(plant, 0.1)
    k = plant.laws[0].tyre.stiffness
    peak = run.peak_tyre_load[0] / k                      # at most the peak compression's k d
    limit = 0.5 * (plant.laws[0].tyre_deflection + peak)  # between the static and the peak deflection
    flagged = _bump_run(GroundPlant(_paper_with_tyre_law(f'max_deflection = "{limit * 1e3:.6f} mm"')), 0.1)
    tyre = [e for e in flagged.exceedances if e.quantity == "tyre deflection"]
    assert [e.gear for e in tyre] == ["nose"]
    assert tyre[0].limit == pytest.approx(limit, rel=1e-7)      # written to 1e-9 m
    # at the largest compression its rate is zero, so the load there is k d: at most the peak load
    assert limit < tyre[0].value <= peak * (1 + 1e-9)
    high = f'max_deflection = "{tyre[0].value * 1.001 * 1e3:.6f} mm"'
    assert not [e for e in _bump_run(GroundPlant(_paper_with_tyre_law(high)), 0.1).exceedances
                if e.quantity == "tyre deflection"]
    # the load factor: flagged above the plant's limit, with the run's own figure
    n = run.load_factor
    lf = _bump_run(GroundPlant(paper_model(), load_factor_limit=0.5 * (1 + n)), 0.1)
    (e,) = [e for e in lf.exceedances if e.quantity == "load factor"]
    assert e.value == pytest.approx(n, rel=1e-12) and e.gear == ""
    total = lf.tyre_force.sum(axis=0) / lf.weight
    assert e.time == lf.time[np.argmax(total > 0.5 * (1 + n))]
    assert not [e for e in _bump_run(GroundPlant(paper_model(), load_factor_limit=1.01 * n), 0.1).exceedances
                if e.quantity == "load factor"]
    for bad in (0.0, -2.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="load_factor_limit"):
            GroundPlant(paper_model(), load_factor_limit=bad)


def test_the_tyre_data_entries_are_read_with_their_units_and_checked():
    from aircraft_ss.exceptions import ModelError

    model = _paper_with_tyre_law('max_deflection = "0.12 m", contact_length = "35 cm"')
    tyre = GroundPlant(model).laws[0].tyre
    assert tyre.max_deflection == pytest.approx(0.12) and tyre.contact_length == pytest.approx(0.35)
    for law, match in (('max_deflection = 0.12', "max_deflection"), ('contact_length = "-3 cm"', "contact_length"),
                       ('max_deflection = "1 mm"', "max_deflection"), ('footprint = "1 m"', "footprint")):
        with pytest.raises(ModelError, match=match):
            _paper_with_tyre_law(law)


def test_the_step_and_the_bump_are_checked_against_the_tyre_contact_length():
    from aircraft_ss.excitation.profiles import one_minus_cosine
    from aircraft_ss.nonlinear.scenarios import check_contact, taxi_run
    from aircraft_ss.nonlinear.validity import compare_bumps

    plant = GroundPlant(_paper_with_tyre_law('contact_length = "0.3 m"'))
    check_contact(plant, 20.0, 1e-3)                      # 2 cm per step
    with pytest.raises(ValueError, match=r"gear 'nose': speed x dt = 400 m/s x 0.001 s = 0.4 m .* 0.3 m"):
        check_contact(plant, 400.0, 1e-3)
    with pytest.raises(ValueError, match="contact length"):
        taxi_run(plant, one_minus_cosine(0.01, 5.0, total_length=40.0, spacing=0.1), 200.0, dt=2e-3)
    with pytest.raises(ValueError, match=r"length = 0.2 m is shorter than the contact length 0.3 m of gear 'nose'"):
        compare_bumps(plant, [0.01], length=0.2)
