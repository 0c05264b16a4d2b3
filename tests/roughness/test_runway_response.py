"""The aircraft's response along the runway against the package's own taxi runs on the same profile."""

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from aircraft_ss import comfort, excitation, load_model, nonlinear
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.roughness import read_profile, runway_response
from aircraft_ss.roughness.response import response_outputs

EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples"


@pytest.fixture(scope="module")
def bump():
    return runway.one_minus_cosine(0.02, 6.0, 40.0, total_length=120.0, spacing=0.025)


def test_linear_runs_are_the_taxi_runs(model, bump):
    r = runway_response(bump, model, speeds=[15.0, 40.0])
    names = response_outputs(model)
    for run, V in zip(r.runs, (15.0, 40.0)):
        ref = excitation.taxi(model, bump, V, extend=True)
        out = {n: np.asarray(ref.outputs[ref.output_labels.index(n)]) for n in ref.output_labels}
        assert run.pilot_peak == pytest.approx(np.abs(out[names["pilot"]]).max(), rel=1e-9)
        assert run.cg_peak == pytest.approx(np.abs(out[names["cg"]]).max(), rel=1e-9)
        c = comfort.evaluate(ref.time, out[names["seats"]["pilot"]])
        assert run.a_w["pilot"] == pytest.approx(c.a_w, rel=1e-9)
        assert run.mtvv["pilot"] == pytest.approx(c.mtvv, rel=1e-9)
        assert np.nanmax(run.pilot_bins) == pytest.approx(run.pilot_peak, rel=1e-12)


def test_exceedances_are_where_the_bump_is(model, bump):
    r = runway_response(bump, model, speeds=[30.0])
    (run,) = r.runs
    assert run.pilot_peak > r.limit and run.exceedances
    wheelbase = excitation.runway_geometry(model).wheelbase
    for start, end, peak in run.exceedances:
        assert 40.0 - 1e-9 <= start and end <= 46.0 + wheelbase + 30.0 * 1.0   # decays within 1 s
        assert peak > r.limit
    worst = r.worst_sections(1)[0]
    assert 40.0 <= worst["end_m"] and worst["start_m"] <= 46.0 + wheelbase
    assert worst["beyond_limit"] and worst["speed_m_s"] == 30.0


def test_nonlinear_runs_are_the_nonlinear_taxi_runs(model, bump):
    r = runway_response(bump, model, speeds=[20.0], nonlinear=True)
    ref = nonlinear.taxi_run(nonlinear.GroundPlant(model), bump, 20.0)
    assert r.runs[0].pilot_peak == pytest.approx(ref.pilot_peak, rel=1e-12)
    assert r.runs[0].a_w["pilot"] == pytest.approx(ref.comfort.a_w, rel=1e-9)


def test_nonlinear_runs_that_leave_the_gear_model_say_so(model):
    """A 3 m bump bottoms the struts: the run carries the taxi run's gear exceedances and a verdict."""
    wild = runway.one_minus_cosine(3.0, 5.0, 20.0, total_length=60.0, spacing=0.025)
    r = runway_response(wild, model, speeds=[20.0], nonlinear=True)
    ref = nonlinear.taxi_run(nonlinear.GroundPlant(model), wild, 20.0)
    assert r.runs[0].gear_limits == tuple(e.describe() for e in ref.exceedances) != ()
    assert r.verdicts()[0].startswith("OUT OF MODEL: 1 of 1 runs") and "OUT OF MODEL" in r.text()
    assert r.table()[0]["gear_limits"] == len(ref.exceedances)
    calm = runway.one_minus_cosine(0.002, 6.0, 20.0, total_length=80.0, spacing=0.025)
    assert runway_response(calm, model, speeds=[20.0], nonlinear=True).verdicts() == []
    assert runway_response(wild, model, speeds=[20.0]).verdicts() == []     # the linear plant has no gear limits


def test_linear_and_nonlinear_agree_on_a_small_bump(model):
    small = runway.one_minus_cosine(0.002, 6.0, 20.0, total_length=80.0, spacing=0.025)
    lin = runway_response(small, model, speeds=[20.0]).runs[0]
    non = runway_response(small, model, speeds=[20.0], nonlinear=True).runs[0]
    assert non.cg_peak == pytest.approx(lin.cg_peak, rel=0.05)
    assert non.a_w["pilot"] == pytest.approx(lin.a_w["pilot"], rel=0.05)


def test_every_occupant_of_another_model(bump):
    model = load_model(EXAMPLES / "two_occupants.toml")
    r = runway_response(bump, model, speeds=[20.0])
    assert set(r.occupants) == {o.name for o in model.topology.occupants} and len(r.occupants) == 2
    names = response_outputs(model)
    ref = excitation.taxi(model, bump, 20.0, extend=True)
    for occ in r.occupants:
        a = np.asarray(ref.outputs[ref.output_labels.index(names["seats"][occ])])
        assert r.runs[0].a_w[occ] == pytest.approx(comfort.evaluate(ref.time, a).a_w, rel=1e-9)
    assert {f"a_w_{o}" for o in r.occupants} <= set(r.table()[0])


def test_takeoff_run(model):
    p = runway.one_minus_cosine(0.02, 6.0, 150.0, total_length=400.0, spacing=0.05)
    r = runway_response(p, model, speeds=[20.0], rotation_speed=40.0, takeoff_acceleration=2.5)
    take = r.runs[-1]
    assert take.kind == "take-off" and take.duration == pytest.approx(40.0 / 2.5)
    assert np.isfinite(take.pilot_bins[int((40.0 ** 2 / 5.0 - 1.0) // 10.0)])     # reached 320 m
    assert all(start >= 150.0 - 1e-9 for start, _, _ in take.exceedances)
    flat = runway.step(0.0, 0.0, total_length=400.0, spacing=0.05)
    quiet = runway_response(flat, model, speeds=[20.0], rotation_speed=40.0, takeoff_acceleration=2.5)
    assert quiet.runs[-1].pilot_peak == 0.0
    assert any("no lift" in n for n in r.notes)


def test_an_executor_gives_the_serial_results(model, bump):
    serial = runway_response(bump, model, speeds=[10.0, 25.0])
    with ThreadPoolExecutor(2) as pool:
        parallel = runway_response(bump, model, speeds=[10.0, 25.0], executor=pool)
    assert [r.pilot_peak for r in serial.runs] == [r.pilot_peak for r in parallel.runs]


def test_plot_and_text(model, bump):
    import matplotlib.pyplot as plt

    r = runway_response(bump, model, speeds=[10.0, 20.0, 30.0])
    cp = r.plot()
    assert cp.figure.axes[0].get_xlabel() == "leading-tyre distance (m)"
    plt.close(cp.figure)
    assert "pilot" in r.text() and len(r.table()) == 3


def test_bad_arguments(model, bump):
    with pytest.raises(ValueError, match="rotation_speed"):
        runway_response(bump, model)
    with pytest.raises(ValueError, match="speeds"):
        runway_response(bump, model, speeds=[10.0, -1.0])
    with pytest.raises(ValueError, match="rotation_speed"):
        runway_response(bump, model, speeds=[10.0], takeoff_acceleration=2.0)


def test_a_level_offset_is_not_a_step(model, bump):
    raised = runway.Profile(bump.distance, bump.height + 0.3, "raised")
    a = runway_response(bump, model, speeds=[20.0]).runs[0]
    b = runway_response(raised, model, speeds=[20.0]).runs[0]
    assert b.pilot_peak == pytest.approx(a.pilot_peak, rel=1e-9)


def two_track_file(tmp_path, left, right):
    rows = ["distance,left,right"] + [f"{d:.4f},{a:.9f},{b:.9f}" for d, a, b in zip(left.distance, left.height,
                                                                                   right.height)]
    (tmp_path / "two.csv").write_text("\n".join(rows) + "\n")
    return read_profile(tmp_path / "two.csv", elevation=["left", "right"], offsets=[1.5, -1.5])


def test_two_equal_tracks_are_one_track(model, bump, tmp_path):
    two = two_track_file(tmp_path, bump, bump)
    one = runway_response(bump, model, speeds=[20.0]).runs[0]
    both = runway_response(two, model, speeds=[20.0], tracks=2).runs[0]
    assert both.pilot_peak == pytest.approx(one.pilot_peak, rel=1e-6)
    assert both.cg_peak == pytest.approx(one.cg_peak, rel=1e-6)
    pair = runway_response((bump, bump), model, speeds=[20.0], rotation_speed=30.0, takeoff_acceleration=3.0,
                           nonlinear=True, tracks=2)
    single = runway_response(bump, model, speeds=[20.0], rotation_speed=30.0, takeoff_acceleration=3.0,
                             nonlinear=True)
    assert [r.pilot_peak for r in pair.runs] == pytest.approx([r.pilot_peak for r in single.runs], rel=1e-9)


def test_opposite_tracks_roll_the_aircraft_without_bounce(model, bump):
    down = runway.Profile(bump.distance, -bump.height)
    one = runway_response(bump, model, speeds=[20.0]).runs[0]
    rolled = runway_response((bump, down), model, speeds=[20.0], tracks=2).runs[0]
    assert rolled.cg_peak < 1e-9 * one.cg_peak           # a symmetric aircraft only rolls
    with pytest.raises(ValueError, match="tracks=2"):
        runway_response(bump, model, speeds=[20.0], tracks=2)


def test_nonlinear_takeoff_has_comfort_figures(model, bump):
    r = runway_response(bump, model, speeds=[20.0], rotation_speed=20.0, takeoff_acceleration=5.0,
                        nonlinear=True)
    take = r.runs[-1]
    assert take.kind == "take-off" and np.isfinite(take.a_w["pilot"]) and np.isfinite(take.mtvv["pilot"])
