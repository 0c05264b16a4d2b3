"""Every kind of design in every analysis: skyhook, LQR, LQG, H2, H-infinity and a user controller."""

import control
import numpy as np
import pytest

from aircraft_ss import ModelError
from aircraft_ss.active import as_design, compare, lqg_design, lqr_design, skyhook_design
from aircraft_ss.active.robust import generalized_plant, h2_design, hinf_design
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.nonlinear import ActuatorLimits, GroundPlant, closed_loop_run, compare_nonlinear


@pytest.fixture(scope="module")
def designs(turboprop):
    P = generalized_plant(turboprop)
    mounts = ["vel_nose_leg", "vel_port_leg", "vel_starboard_leg"]
    user = control.ss([], [], [], -1.5e4 * np.eye(3), inputs=mounts,
                      outputs=list(turboprop.actuators), name="mine")
    return [skyhook_design(turboprop, c_sky=3e4), lqr_design(turboprop), lqg_design(turboprop),
            h2_design(P), hinf_design(P), user]


def test_as_design_gives_an_active_design_of_every_kind(turboprop, designs):
    got = [as_design(d, turboprop) for d in designs]
    assert [d.kind for d in got] == ["skyhook", "lqr", "lqg", "h2", "hinf", "user"]
    assert all(d.stable for d in got)
    # the user controller is a skyhook of the same gain on the same mount velocities
    user, sky = got[-1], as_design(skyhook_design(turboprop, c_sky=1.5e4), turboprop)
    assert user.closed_loop.output_labels == sky.closed_loop.output_labels
    for w in (1.0, 10.0, 100.0):  # rad/s
        np.testing.assert_allclose(user.closed_loop(1j * w), sky.closed_loop(1j * w), rtol=1e-9, atol=1e-12)


def test_a_controller_must_drive_the_actuators(turboprop):
    bad = control.ss([], [], [], [[1.0]], inputs=["vel_nose_leg"], outputs=["f_nose"])
    with pytest.raises(ValueError, match="actuators"):
        as_design(bad, turboprop)
    with pytest.raises(ModelError, match="model"):
        as_design(bad)


def test_compare_and_the_nonlinear_loops_take_every_kind(turboprop, designs):
    from aircraft_ss.active import rough_run

    runs = [rough_run(turboprop, duration=3.0, dt=5e-4)]
    res = compare(turboprop, designs, runs)
    assert list(res.designs) == ["passive", "skyhook", "lqr", "lqg", "h2", "hinf", "mine"]
    plant = GroundPlant(turboprop)
    profile = runway.iso8608("C", 40.0, seed=5)
    run = closed_loop_run(plant, designs[3], profile, 10.0, 0.5)  # an H2 design as it is
    assert np.isfinite(run.force).all()
    # a smooth runway, no saturation, a fast actuator: the nonlinear plant stays near its
    # linearisation, so each design's nonlinear a_w is the linear closed loop's prediction
    smooth = runway.iso8608("A", 40.0, seed=5)
    ideal = [d for d in designs if getattr(as_design(d, turboprop), "actuator", None) is None]
    cmp = compare_nonlinear(plant, ideal, smooth, 10.0, 2.0, limits=ActuatorLimits(1e9, 1e-4))
    assert cmp.designs == ("skyhook", "lqr", "lqg", "h2", "mine")
    assert not cmp.saturated.any()
    np.testing.assert_allclose(cmp.nonlinear, cmp.linear, rtol=0.05)
    # the H-infinity design for an ideal force source is unstable with the 10 ms actuator (its
    # central controller has poles near 7e6 rad/s), so by default it is designed with that
    # actuator, which its linear loop then holds: run with that actuator, the nonlinear plant
    # gives the linear prediction (within 5.1 % here, the gear's nonlinearity: the same at a step
    # of 0.1 ms, 2 % at 5 m/s; the designs for an ideal force source, run with the 10 ms lag
    # their linear loops lack, are 8 % and 14 % off for LQG and H2)
    hinf = as_design(designs[4], turboprop)
    assert hinf.actuator is not None and hinf.parameters["actuator_auto"]
    assert "designed with its actuator" in str(hinf)
    cmp = compare_nonlinear(plant, [hinf], smooth, 10.0, 2.0,
                            limits=ActuatorLimits(1e9, 1 / (2 * np.pi * hinf.actuator.bandwidth_hz)))
    assert not cmp.saturated.any()
    np.testing.assert_allclose(cmp.nonlinear, cmp.linear, rtol=0.07)
