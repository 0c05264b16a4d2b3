"""Designs with the actuator: the actuated plant, the loop's growth with an actuator, the "auto" choice."""

import warnings

import numpy as np
import pytest

from aircraft_ss.active import active_plant, lqg_design, lqr_design, skyhook_design
from aircraft_ss.active.designs import actuator_loop_growth, with_actuator_choice
from aircraft_ss.active.implementation import Actuator, actuated_system, design_actuator, lag_actuator
from aircraft_ss.active.robust import generalized_plant, h2_design


def _freq(sys, w):
    """Frequency response (outputs x inputs) at w rad/s by a direct solve."""
    A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    return C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B) + D


@pytest.mark.parametrize("actuator", [Actuator(bandwidth_hz=12.0), Actuator(bandwidth_hz=20.0, order=2,
                                                                           damping=0.5)])
def test_the_actuated_plant_is_the_plant_after_the_actuator(turboprop, actuator):
    p = active_plant(turboprop)
    s = actuated_system(p.system, p.controls, actuator)
    ui = [p.system.input_labels.index(u) for u in p.controls]
    wa = 2 * np.pi * actuator.bandwidth_hz
    for w in (0.3, 30.0, 300.0):                     # rad/s
        a = (wa / (1j * w + wa) if actuator.order == 1 else
             wa ** 2 / ((1j * w) ** 2 + 2 * actuator.damping * wa * 1j * w + wa ** 2))
        expect = _freq(p.system, w)
        expect[:, ui] *= a                           # each control column through its actuator
        np.testing.assert_allclose(_freq(s, w), expect, rtol=1e-8, atol=1e-12 * np.abs(expect).max())
    assert s.input_labels == p.system.input_labels and s.output_labels == p.system.output_labels
    assert s.nstates == p.system.nstates + actuator.order * len(p.controls)


def test_the_loop_growth_with_a_lag_is_the_first_order_loop_by_hand(model):
    """Against the loop written out: x' = A x + B_u f, x_k' = A_k x_k + B_k y, tau f' = u - f."""
    d = lqg_design(model)
    s, k = d.measured_plant(), d.controller
    ui = [s.input_labels.index(u) for u in k.output_labels]
    yi = [s.output_labels.index(y) for y in k.input_labels]
    A, B, C, D = (np.asarray(m, dtype=float) for m in (s.A, s.B, s.C, s.D))
    Bu, Cy, Dyu = B[:, ui], C[yi], D[yi][:, ui]
    for tau in (1e-3, 1e-2, 0.2):
        n, nk, nu = A.shape[0], k.nstates, len(ui)
        Acl = np.block([[A, np.zeros((n, nk)), Bu],
                        [k.B @ Cy, k.A, k.B @ Dyu],
                        [k.D @ Cy / tau, k.C / tau, (k.D @ Dyu - np.eye(nu)) / tau]])
        assert actuator_loop_growth(d, lag_actuator(tau)) == pytest.approx(
            np.linalg.eigvals(Acl).real.max(), rel=1e-7, abs=1e-9)


def test_an_lqr_with_its_actuator_separates_into_the_regulator_and_the_actuator_model(model):
    """The controller's model of the actuator matches the actuator: the loop's poles are the LQR's
    on the plant and actuator states, and the model's error decaying at the actuator's pole."""
    act = Actuator(bandwidth_hz=5.0)
    d = lqr_design(model, actuator=act)
    assert d.actuator == act and d.controller.nstates == 3 and d.stable
    p = active_plant(model)
    s = actuated_system(p.system, p.controls, act)
    ui = [s.input_labels.index(u) for u in p.controls]
    reg = np.linalg.eigvals(s.A - s.B[:, ui] @ d.gain)
    expect = np.sort_complex(np.r_[reg, [-2 * np.pi * act.bandwidth_hz] * 3])
    np.testing.assert_allclose(np.sort_complex(d.poles()), expect, rtol=1e-7)
    assert d.gain.shape == (3, p.system.nstates + 3)
    # with that actuator the loop is stable; it is its own check of the lag
    assert actuator_loop_growth(d, act) == pytest.approx(d.poles().real.max(), rel=1e-7)


def test_auto_keeps_the_design_for_an_ideal_force_source_where_the_actuator_does_no_harm(model):
    for d in (lqr_design(model), lqg_design(model), h2_design(generalized_plant(model)).design):
        assert d.actuator is None and actuator_loop_growth(d, Actuator()) < 0
    ideal = lqr_design(model, actuator=None)
    np.testing.assert_array_equal(lqr_design(model).gain, ideal.gain)


def test_auto_designs_with_the_actuator_where_the_ideal_design_is_unstable_with_it(model):
    p = active_plant(model)
    built = []

    def build(act, allow_unstable):
        built.append(act)
        # a velocity feedback so stiff that the 10 ms lag destabilises it; with the actuator a
        # gentler one
        return skyhook_design(p, c_sky=3e7 if act is None else 1e5)

    d = with_actuator_choice(build, "auto")
    assert built == [None, Actuator()] and d.parameters["actuator_auto"]
    assert actuator_loop_growth(build(None, False), Actuator()) > 0
    built.clear()
    assert with_actuator_choice(build, None).parameters.get("actuator_auto") is None
    assert built == [None]


@pytest.mark.parametrize("bad, error", [("fast", ValueError), (0.01, TypeError), (True, TypeError)])
def test_a_bad_actuator_argument_is_named(model, bad, error):
    with pytest.raises(error, match="actuator"):
        design_actuator(bad)
    with pytest.raises(error, match="actuator"):
        lqr_design(model, actuator=bad)


def test_a_user_gain_is_not_redesigned(model):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        K = lqr_design(model).gain
        d = lqr_design(model, gain=0.5 * K)
    assert d.actuator is None
    np.testing.assert_array_equal(d.gain, 0.5 * K)


def test_a_skyhook_with_its_actuator_predicts_the_nonlinear_run(beam_tail):
    """The same law; with the actuator in its loop, the linear prediction is the nonlinear run's."""
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.nonlinear import ActuatorLimits, GroundPlant, compare_nonlinear

    ideal = skyhook_design(beam_tail)
    real = skyhook_design(beam_tail, actuator=Actuator(), name="sky_real")
    np.testing.assert_array_equal(ideal.controller.D, real.controller.D)
    assert real.closed_loop.nstates == ideal.closed_loop.nstates + 3
    cmp = compare_nonlinear(GroundPlant(beam_tail), [ideal, real], runway.iso8608("A", 40.0, seed=4),
                            10.0, 2.0, limits=ActuatorLimits(1e9, 0.01))
    assert not cmp.saturated.any()
    # the ideal loop lacks the lag its nonlinear run has; the other holds it
    assert abs(cmp.nonlinear[1] / cmp.linear[1] - 1) < 0.03      # 2.2 %
    assert abs(cmp.nonlinear[0] / cmp.linear[0] - 1) > 0.5       # 76 % when measured
    with pytest.raises(ValueError, match="skyhook"):
        skyhook_design(beam_tail, actuator="auto")


def test_the_feedback_form_of_a_design_with_its_actuator_is_its_loop(model):
    import control

    d = lqg_design(model, actuator=Actuator(bandwidth_hz=8.0))
    P, K_fb = d.feedback_form()
    assert P.nstates == active_plant(model).system.nstates + 3        # the actuator's states
    np.testing.assert_allclose(np.sort_complex(control.feedback(P, K_fb).poles()),
                               np.sort_complex(d.poles()), rtol=1e-7)
