"""Active-gear designs on the nonlinear ground plant."""

import numpy as np
import pytest

from aircraft_ss.excitation import profiles as runway
from aircraft_ss.nonlinear.closedloop import ActuatorLimits, closed_loop_run, compare_nonlinear


@pytest.fixture(scope="module")
def plant(ground_plant):
    return ground_plant          # the session's (tests/conftest.py)


@pytest.fixture(scope="module")
def lqr(paper_lqr):
    return paper_lqr


@pytest.mark.slow
def test_small_runway_without_limits_matches_the_linear_closed_loop(plant, lqr):
    smooth = runway.iso8608("A", 60.0, seed=8608)
    cmp = compare_nonlinear(plant, [lqr], smooth, 10.0, 3.0, limits=ActuatorLimits(1e9, 2e-3))
    assert cmp.nonlinear[0] == pytest.approx(cmp.linear[0], rel=0.03)
    assert cmp.passive_nonlinear == pytest.approx(cmp.passive_linear, rel=0.01)
    assert cmp.nonlinear[0] < 0.8 * cmp.passive_nonlinear  # the design works on the nonlinear plant
    assert cmp.saturated[0] == 0 and "SATURATES" not in cmp.text()


@pytest.mark.slow
def test_a_design_that_saturates_says_so(plant, lqr):
    rough = runway.iso8608("C", 60.0, seed=8608)
    limits = ActuatorLimits(force=5e3, lag=0.01)
    res = closed_loop_run(plant, lqr, rough, 10.0, 2.0, limits=limits)
    assert res.saturated > 0
    assert np.abs(res.force).max() <= limits.force * (1 + 1e-5)  # the lag never overshoots (to 1e-5)
    assert "SATURATES" in str(res)


@pytest.fixture(scope="module")
def lqg(paper_lqg):
    return paper_lqg


@pytest.mark.slow
def test_lqg_on_the_nonlinear_plant_matches_the_linear_closed_loop(plant, lqg):
    # its Kalman filter has a pole near -1.5e5 1/s: ETDRK4 steps the linearised loop
    # exactly, so 1 ms is enough, and halving the step changes nothing visible
    smooth = runway.iso8608("A", 60.0, seed=8608)
    cmp = compare_nonlinear(plant, [lqg], smooth, 10.0, 3.0, limits=ActuatorLimits(1e9, 2e-3))
    assert cmp.nonlinear[0] == pytest.approx(cmp.linear[0], rel=0.03)
    assert cmp.nonlinear[0] < 0.8 * cmp.passive_nonlinear
    fine = closed_loop_run(plant, lqg, smooth, 10.0, 3.0, dt=5e-4, limits=ActuatorLimits(1e9, 2e-3))
    a, b = cmp.runs[0].run.seat_acceleration, fine.run.seat_acceleration[::2]
    assert np.abs(a - b).max() <= 1e-5 * np.abs(b).max()


@pytest.mark.slow
def test_etdrk4_closed_loop_equals_rk4_at_a_fine_step(plant, lqr):
    rough = runway.iso8608("C", 60.0, seed=8608)
    limits = ActuatorLimits(force=10e3)
    etd = closed_loop_run(plant, lqr, rough, 10.0, 1.5, limits=limits)  # saturates
    rk4 = closed_loop_run(plant, lqr, rough, 10.0, 1.5, dt=2.5e-4, limits=limits, method="rk4")
    assert etd.saturated > 0
    a, b = etd.run.seat_acceleration, rk4.run.seat_acceleration[::4]
    assert np.abs(a - b).max() <= 1e-4 * np.abs(b).max()
    assert np.abs(etd.force - rk4.force[:, ::4]).max() <= 1e-3 * etd.limits.force


@pytest.mark.slow
def test_waveform_closed_loop_equals_etdrk4(plant, lqg):
    rough = runway.iso8608("C", 60.0, seed=8608)
    limits = ActuatorLimits(force=10e3)
    etd = closed_loop_run(plant, lqg, rough, 10.0, 2.0, limits=limits, method="etdrk4")
    wave = closed_loop_run(plant, lqg, rough, 10.0, 2.0, limits=limits, method="waveform")
    assert etd.saturated > 0.05  # windows where the actuators saturate: halved, then ETDRK4
    a, b = wave.run.seat_acceleration, etd.run.seat_acceleration
    assert np.abs(a - b).max() <= 1e-4 * np.abs(b).max()
    assert np.abs(wave.force - etd.force).max() <= 1e-4 * limits.force


def test_a_step_too_coarse_for_the_closed_loop_is_refused(plant, lqg):
    rough = runway.iso8608("C", 60.0, seed=8608)
    with pytest.raises(ValueError, match="too coarse for the closed loop of 'lqg'"):
        closed_loop_run(plant, lqg, rough, 10.0, 1.0, dt=5e-4, method="rk4")
    with pytest.raises(ValueError, match="method must be one of"):
        closed_loop_run(plant, lqg, rough, 10.0, 1.0, method="euler")
    with pytest.raises(ValueError, match="ActuatorLimits.lag"):
        ActuatorLimits(lag=0.0)


@pytest.mark.parametrize("which", ["lqr", "lqg"])
def test_the_compiled_closed_loop_equals_numpy(plant, which, request):
    """The numba kernel of the closed loop computes what ETDRK4 on numpy computes, saturations included."""
    pytest.importorskip("numba")
    design = request.getfixturevalue(which)
    rough = runway.iso8608("C", 60.0, seed=8608)
    limits = ActuatorLimits(force=10e3)
    fast = closed_loop_run(plant, design, rough, 10.0, 1.0, limits=limits, method="etdrk4", engine="numba")
    slow = closed_loop_run(plant, design, rough, 10.0, 1.0, limits=limits, method="etdrk4", engine="numpy")
    assert fast.saturated > 0.05                     # the saturation's nonsmooth law is exercised
    assert (fast.run.method, slow.run.method) == ("etdrk4 (numba)", "etdrk4 (numpy)")
    a, b = fast.run.seat_acceleration, slow.run.seat_acceleration
    assert np.abs(a - b).max() <= 1e-9 * np.abs(b).max()
    assert np.abs(fast.force - slow.force).max() <= 1e-9 * limits.force
    assert np.abs(fast.command - slow.command).max() <= 1e-9 * np.abs(slow.command).max()
    assert np.abs(fast.run.peak_strut_load - slow.run.peak_strut_load).max() <= 1e-9 * slow.run.peak_strut_load.max()


def test_auto_takes_the_compiled_kernel_only_where_numba_is(plant, lqr, monkeypatch):
    from aircraft_ss.nonlinear import _kernels

    bump = runway.one_minus_cosine(0.03, 4.0, total_length=20.0)
    if _kernels.compiled("etdrk4") is not None:
        assert closed_loop_run(plant, lqr, bump, 10.0, 0.2).run.method == "etdrk4 (numba)"
    monkeypatch.setattr(_kernels, "compiled", lambda method="rk4": None)   # as without numba
    assert closed_loop_run(plant, lqr, bump, 10.0, 0.2).run.method == "waveform (numpy)"
    with pytest.raises(ImportError, match="numba"):
        closed_loop_run(plant, lqr, bump, 10.0, 0.2, engine="numba")
    with pytest.raises(ValueError, match="engine"):
        closed_loop_run(plant, lqr, bump, 10.0, 0.2, engine="fortran")


def test_a_closed_loop_that_leaves_the_gear_model_says_so_or_raises_when_strict(plant, lqr):
    wild = runway.one_minus_cosine(3.0, 5.0, total_length=40.0)
    run = closed_loop_run(plant, lqr, wild, 20.0, 1.0)
    assert run.run.exceedances and any(v.startswith("OUT OF MODEL") for v in run.verdicts())
    with pytest.raises(ValueError, match="leaves the gear model: .*strut stroke"):
        closed_loop_run(plant, lqr, wild, 20.0, 1.0, strict=True)
    calm = runway.one_minus_cosine(0.01, 5.0, total_length=40.0)
    assert not closed_loop_run(plant, lqr, calm, 20.0, 1.0, strict=True).run.exceedances


def test_a_second_run_of_a_design_reuses_its_step_matrices_and_gives_the_same_run(plant, lqr):
    from aircraft_ss.nonlinear import closedloop

    plant.__dict__.pop("_loop_steppers", None)      # the module's plant: other tests' loops left out
    bump = runway.one_minus_cosine(0.02, 5.0, total_length=20.0)
    first = closed_loop_run(plant, lqr, bump, 20.0, 0.3, method="etdrk4", engine="numpy")
    kept = dict(plant.__dict__["_loop_steppers"])
    again = closed_loop_run(plant, lqr, bump, 20.0, 0.3, method="etdrk4", engine="numpy")
    assert plant.__dict__["_loop_steppers"] == kept                    # nothing rebuilt
    np.testing.assert_array_equal(again.force, first.force)
    # another lag is another closed loop: its own matrices
    closed_loop_run(plant, lqr, bump, 20.0, 0.3, limits=ActuatorLimits(30e3, 0.02), method="etdrk4",
                    engine="numpy")
    assert len(plant.__dict__["_loop_steppers"]) == len(kept) + 1
    assert len(plant.__dict__["_loop_steppers"]) <= closedloop._LOOP_CACHE
