"""Sub-systems and interconnections keep their names and raise no spurious warnings."""

import warnings

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import lqg_design, lqr_design, passive_design, skyhook_design
from aircraft_ss.algorithms.fastresponse import modal_frequency_response
from aircraft_ss.algorithms.signals import close_loop_by_name as feedback
from aircraft_ss.algorithms.signals import connect_by_name as connect
from aircraft_ss.algorithms.signals import series_by_name as series
from aircraft_ss.algorithms.signals import subsystem


@pytest.fixture(scope="module")
def sys():
    return paper_model().to_statespace()


def test_subsystem_keeps_states_and_equals_indexing(sys):
    g = subsystem(sys, ["y_h_ddot", "y_s_ddot"], ["r_n", "u_l"])
    assert g.state_labels == sys.state_labels and g.name == sys.name
    assert g.output_labels == ["y_h_ddot", "y_s_ddot"] and g.input_labels == ["r_n", "u_l"]
    ref = sys[["y_h_ddot", "y_s_ddot"], ["r_n", "u_l"]]       # python-control's indexing
    for M in "ABCD":
        np.testing.assert_array_equal(getattr(g, M), getattr(ref, M))
    assert ref.state_labels[0] == "x[0]"                       # what it loses


def test_subsystem_errors_name_the_signal(sys):
    with pytest.raises(ValueError, match="outputs: 'paper_full' has no signal.*'y_q'"):
        subsystem(sys, ["y_h", "y_q"])
    with pytest.raises(ValueError, match="inputs: .*'r_x'"):
        subsystem(sys, inputs="r_x")
    with pytest.raises(ValueError, match="sys: expected a control.StateSpace"):
        subsystem(control.tf(1, [1, 1]))


def test_series_is_the_product_and_keeps_names(sys):
    g = subsystem(sys, "y_s_ddot", "r_n", name="g")
    w = control.ss([[-10.0]], [[10.0]], [[1.0]], [[0.0]], inputs="y_s_ddot", outputs="a_f",
                   states="filt", name="w")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gw = series(g, w)
    assert gw.input_labels == ["r_n"] and gw.output_labels == ["a_f"]
    assert gw.state_labels == sys.state_labels + ["filt"]
    omega = np.logspace(-1, 2.5, 50)
    H = modal_frequency_response(gw, omega).complex
    ref = (modal_frequency_response(g, omega).complex * 10 / (1j * omega + 10))
    np.testing.assert_allclose(H, ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    with pytest.raises(ValueError, match="systems\\[1\\]: no input of 'g'"):
        series(w, g)


def test_feedback_matches_the_closed_form(sys):
    """A velocity damper c from y_f_dot to u_n: A_cl = A + B_u c C_v (u = -c y_f_dot)."""
    plant = subsystem(sys, inputs=["r_n", "u_n"], name="plant")
    c = 2e4
    damper = control.ss([], [], [], [[-c]], inputs="y_f_dot", outputs="u_n", name="damper")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        loop = feedback(plant, damper, outputs=["y_f", "u_n"])
    assert loop.input_labels == ["r_n"] and loop.state_labels == sys.state_labels
    i, j = plant.output_labels.index("y_f_dot"), plant.input_labels.index("u_n")
    Acl = plant.A - c * np.outer(plant.B[:, j], plant.C[i])     # D[y_f_dot, u_n] = 0
    np.testing.assert_allclose(loop.A, Acl, rtol=1e-12, atol=1e-9)
    with pytest.raises(ValueError, match="controller inputs: 'plant' has no signal.*'v_q'"):
        feedback(plant, control.ss([], [], [], [[1.0]], inputs="v_q", outputs="u_n", name="k"))


def test_connect_errors():
    a = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs="u", outputs="y", name="a")
    b = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs="y", outputs="y", name="b")
    with pytest.raises(ValueError, match="block names must be distinct, 'a'"):
        connect([a, a], inputs="u", outputs="y")
    with pytest.raises(ValueError, match="output 'y' is produced by more than one block"):
        connect([a, b], inputs="u", outputs="y")
    with pytest.raises(ValueError, match="inputs: no block has an input 'w'"):
        connect([a], inputs="w", outputs="y")
    with pytest.raises(ValueError, match="outputs: no block has an output 'z'"):
        connect([a], inputs="u", outputs="z")
    with pytest.raises(ValueError, match="outputs: no block has an output 'u'"):
        connect([a], inputs="u", outputs="u")


def test_package_interconnections_raise_no_warning():
    model = paper_model()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        designs = [passive_design(model), skyhook_design(model), lqr_design(model),
                   lqg_design(model)]
    for d in designs:
        assert d.closed_loop.state_labels[:22] == model.to_statespace().state_labels
        assert d.closed_loop.input_labels == list(model.ground_inputs)


def test_an_unknown_signal_gets_the_closest_known_ones():
    from aircraft_ss import paper_model
    from aircraft_ss.algorithms.signals import subsystem

    with pytest.raises(ValueError, match=r"no signal\(s\) 'y_s_dd'; did you mean 'y_s_ddot'"):
        subsystem(paper_model().to_statespace(), ["y_s_dd"], ["r_n"])
