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
    cmp = compare_nonlinear(plant, designs, smooth, 10.0, 2.0, limits=ActuatorLimits(1e9, 1e-4))
    assert cmp.designs == ("skyhook", "lqr", "lqg", "h2", "hinf", "mine")
    assert not cmp.saturated.any()
    # (not the H-infinity design: its central controller has poles near 7e6 rad/s and the
    # 0.1 ms actuator lag, absent from the linear loop, changes its a_w by a factor of two)
    keep = [i for i, d in enumerate(cmp.designs) if d != "hinf"]
    np.testing.assert_allclose(cmp.nonlinear[keep], cmp.linear[keep], rtol=0.05)
    assert np.isfinite(cmp.nonlinear).all()
