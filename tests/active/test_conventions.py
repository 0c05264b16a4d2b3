"""Sign convention and names of the controllers (aircraft_ss.active.conventions)."""

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import closed_loop_design, lqg_design, lqr_design, skyhook_design
from aircraft_ss.active.conventions import SIGN_CONVENTION, feedback_form, loop_margins, with_names
from aircraft_ss.active.sampled import discretize


@pytest.fixture(scope="module")
def designs():
    m = paper_model()
    d = {"skyhook": skyhook_design(m), "lqr": lqr_design(m), "lqg": lqg_design(m)}
    d["skyhook_sampled"] = discretize(d["skyhook"], 1000.0)
    return d


@pytest.mark.parametrize("name", ["skyhook", "lqr", "lqg", "skyhook_sampled"])
def test_feedback_form_gives_the_design_loop(designs, name):
    d = designs[name]
    P, K_fb = feedback_form(d)
    loop = control.feedback(P, K_fb)                    # python-control: u = -K_fb y
    mine = np.sort_complex(loop.poles())
    ref = np.sort_complex(d.poles())
    np.testing.assert_allclose(mine, ref, rtol=1e-7, atol=1e-7 * np.abs(ref).max())
    assert K_fb.input_labels == d.controller.input_labels


def test_the_sign_trap(designs):
    # the package's controller handed to control.feedback as it is: the sign flips
    d = designs["lqr"]
    P, _ = feedback_form(d)
    wrong = control.feedback(P, d.controller)
    assert wrong.poles().real.max() > 0
    assert "u = K y" in SIGN_CONVENTION


def test_names_back_on_a_rebuilt_controller(designs):
    d = designs["lqg"]
    bare = control.ss(*control.ssdata(d.controller))
    with pytest.raises(ValueError, match="with_names"):
        closed_loop_design("lqg_bare", "lqg", d.plant, bare, d.gain)
    fixed = with_names(bare, d)
    again = closed_loop_design("lqg_named", "lqg", d.plant, fixed, d.gain)
    np.testing.assert_allclose(np.sort_complex(again.poles()), np.sort_complex(d.poles()), rtol=1e-9)
    assert fixed.state_labels == d.controller.state_labels
    with pytest.raises(ValueError, match="by position"):
        with_names(control.ss(-1.0, 1.0, 1.0, 0.0), d)


@pytest.mark.parametrize("name", ["skyhook", "lqg"])
def test_classical_gain_margin_puts_a_pole_on_the_axis(designs, name):
    # scaling one actuator channel of the controller by its gain margin makes the loop
    # marginally stable: an independent check of the loop broken at that signal
    d = designs[name]
    disk, classical, sens = loop_margins(d)
    K = d.controller
    for i in range(len(classical.channels)):
        g = classical.gain_margin[i]
        if not np.isfinite(g):
            continue
        scale = np.ones(K.noutputs)
        scale[i] = g
        Ks = control.ss(K.A, K.B, scale[:, None] * np.asarray(K.C), scale[:, None] * np.asarray(K.D),
                        inputs=K.input_labels, outputs=K.output_labels)
        s = closed_loop_design("scaled", d.kind, d.plant, Ks, d.gain, allow_unstable=True,
                               sysplant=None).poles()
        assert np.abs(s.real).min() < 1e-6 * max(1.0, classical.phase_crossover[i])
    assert disk.multiloop_alpha <= disk.alpha.min() + 1e-9
    assert sens.peak_S >= 1.0


def test_sampled_margins_are_discrete(designs):
    disk, _, _ = loop_margins(designs["skyhook_sampled"])
    assert disk.omega[-1] == pytest.approx(np.pi / 1e-3)
    cont, _, _ = loop_margins(designs["skyhook"])
    assert disk.multiloop_alpha <= cont.multiloop_alpha * 1.05
