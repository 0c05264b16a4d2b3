"""Sampled-data designs (aircraft_ss.active.sampled): stability and seat a_w at 1 kHz."""

import math
import warnings

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import compare, lqg_design, lqr_design, rough_run, skyhook_design
from aircraft_ss.active.designs import UnstableDesignError, _zoh
from aircraft_ss.active.implementation import Actuator, Rolloff
from aircraft_ss.active.robust import generalized_plant, h2_design, hinf_design
from aircraft_ss.active.sampled import delay_line, discretize, sampled_response
from aircraft_ss.excitation.profiles import one_minus_cosine


@pytest.fixture(scope="module")
def model():
    return paper_model()


@pytest.fixture(scope="module")
def continuous(model):
    P = generalized_plant(model, actuator=Actuator(), rolloff=Rolloff(), delay=1.5e-3)
    return {"skyhook": skyhook_design(model), "lqr": lqr_design(model), "lqg": lqg_design(model),
            "h2": h2_design(P).design, "hinf": hinf_design(P).design}


@pytest.fixture(scope="module")
def sampled(continuous):
    return {k: discretize(d, 1000.0, delay=1) for k, d in continuous.items()}


@pytest.fixture(scope="module")
def comparison(model, continuous, sampled):
    runs = [rough_run(model, "C", speed=10.0, duration=10.0, dt=1e-3)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return compare(model, list(continuous.values()) + list(sampled.values()), runs)


def test_every_default_design_is_stable_at_1khz_with_one_sample_delay(sampled):
    for k, d in sampled.items():
        assert d.dt == 1e-3 and d.stable, k
        assert np.abs(d.poles()).max() < 1
        assert d.parameters["delay"] == 1 and d.parameters["continuous"] == k


def test_seat_a_w_within_5_percent_of_continuous(comparison, continuous, sampled):
    for k in continuous:
        a = comparison.value("iso8608_C", continuous[k].name, "seat_a_w")
        b = comparison.value("iso8608_C", sampled[k].name, "seat_a_w")
        assert abs(b / a - 1) < 0.05, (k, a, b)


def test_robust_designs_without_implementation_fail_at_1khz(model):
    # the reason for the actuator, roll-off and delay of the generalized plant
    with pytest.raises(UnstableDesignError, match=r"\|z\| >= 1"):
        discretize(hinf_design(generalized_plant(model)), 1000.0)


def test_sampled_static_loop_by_hand(model, continuous):
    # skyhook with one sample of delay: X+ = Phi X + Gam q, q+ = Dc (Cy X + Dyu q)
    d = continuous["skyhook"]
    dd = discretize(d, 500.0)
    K = d.controller
    P = _zoh(d.plant.system, 2e-3)
    ui = [P.input_labels.index(u) for u in K.output_labels]
    yi = [P.output_labels.index(y) for y in K.input_labels]
    Phi, Gam = np.asarray(P.A), np.asarray(P.B)[:, ui]
    Cy, Dyu = np.asarray(P.C)[yi], np.asarray(P.D)[yi][:, ui]
    Dc = np.asarray(K.D)
    Acl = np.block([[Phi, Gam], [Dc @ Cy, Dc @ Dyu]])
    mine = np.sort_complex(np.linalg.eigvals(Acl))
    np.testing.assert_allclose(np.sort_complex(dd.poles()), mine, atol=1e-9)


def test_fast_sampling_approaches_the_continuous_poles(continuous):
    d = continuous["lqr"]
    dd = discretize(d, 20000.0, delay=0)
    s = np.log(dd.poles().astype(complex)) / dd.dt
    slow = d.poles()[:6]
    for p in slow:
        assert np.abs(s - p).min() < 1e-3 * abs(p) + 1e-6


def test_delay_line_and_sampled_response():
    g = delay_line(["a", "b"], 3, 0.1)
    r = control.forced_response(g, np.arange(6) * 0.1, np.vstack([np.arange(6.0), -np.arange(6.0)]))
    np.testing.assert_allclose(r.outputs[0], [0, 0, 0, 0, 1, 2])
    sys = control.ss(0.5, 1.0, 1.0, 0.0, 0.1)
    t = np.linspace(0, 1, 101)
    out = sampled_response(sys, t, np.sin(t)[None])
    np.testing.assert_allclose(out.time, np.arange(11) * 0.1, atol=1e-12)
    assert out.inputs[0, 5] == pytest.approx(math.sin(0.5), abs=1e-9)


def test_tustin_lqg_stable(continuous):
    assert discretize(continuous["lqg"], 1000.0, method="tustin").stable


def test_bad_arguments(continuous, sampled):
    d = continuous["skyhook"]
    with pytest.raises(ValueError, match="fs"):
        discretize(d, 0.0)
    with pytest.raises(ValueError, match="method"):
        discretize(d, 1000.0, method="euler")
    with pytest.raises(ValueError, match="delay"):
        discretize(d, 1000.0, delay=-1)
    with pytest.raises(ValueError, match="already sampled"):
        discretize(sampled["skyhook"], 1000.0)


def test_method_on_the_design(continuous):
    d = continuous["skyhook"].discretize(1000.0)
    assert d.name == "skyhook_1000Hz" and d.stable


def test_nonlinear_sampled_run_follows_the_continuous_one(model, continuous, sampled):
    from aircraft_ss.nonlinear.closedloop import closed_loop_run
    from aircraft_ss.nonlinear.plant import ground_plant

    gp = ground_plant(model)
    prof = one_minus_cosine(0.03, 6.0, 2.0, total_length=40.0)
    cont = closed_loop_run(gp, continuous["skyhook"], prof, 10.0, 3.0, dt=1e-3)
    samp = closed_loop_run(gp, sampled["skyhook"], prof, 10.0, 3.0, dt=5e-4)
    a = np.interp(cont.run.time, samp.run.time, samp.run.seat_acceleration)
    ref = cont.run.seat_acceleration
    assert np.sqrt(np.mean((a - ref) ** 2)) < 0.05 * np.sqrt(np.mean(ref ** 2))
    # the command is held over each controller sample (two steps of 0.5 ms)
    cmd = samp.command[:, :-1]
    np.testing.assert_array_equal(cmd[:, 0::2], cmd[:, 1::2])
    with pytest.raises(ValueError, match="whole"):
        closed_loop_run(gp, sampled["skyhook"], prof, 10.0, 1.0, dt=3e-4)
