"""Balanced and modal truncation without slycot, checked against their own bounds."""

import importlib.util

import control
import numpy as np
import pytest

from aircraft_ss import paper_model, runway_system
from aircraft_ss.active import compare, lqg_design, rough_run
from aircraft_ss.active.designs import _finish
from aircraft_ss.algorithms.fastresponse import modal_frequency_response
from aircraft_ss.algorithms.reduction import balanced_truncation, modal_truncation
from aircraft_ss.algorithms.signals import subsystem

HAVE_SLYCOT = importlib.util.find_spec("slycot") is not None


@pytest.fixture(scope="module")
def channel():
    """Runway (one track, wheelbase delay by Pade) -> pilot head acceleration."""
    return subsystem(runway_system(paper_model(), 10.0), "y_h_ddot", "r")


def _hinf_error(a, b, omega):
    Ha = modal_frequency_response(a, omega, method="solve").complex
    Hb = modal_frequency_response(b, omega, method="solve").complex
    return float(np.abs(Ha - Hb).max())


def test_balanced_truncation_meets_its_a_priori_bound(channel):
    omega = np.concatenate([[0.0], np.logspace(-2, 4, 4000)])
    for order in (6, 10, 16):
        red = balanced_truncation(channel, order)
        assert red.system.nstates == order
        assert red.system.input_labels == ["r"] and red.system.output_labels == ["y_h_ddot"]
        assert np.all(np.linalg.eigvals(red.system.A).real < 0)
        err = _hinf_error(channel, red.system, omega)
        assert err <= red.error_bound * (1 + 1e-9), (order, err, red.error_bound)
        # and the error is at least the first truncated HSV (lower bound)
        assert err >= 0.5 * red.hsv[order]
    hsv = balanced_truncation(channel, 6).hsv
    assert np.all(np.diff(hsv) <= 0) and hsv.size == channel.nstates


def test_uncontrollable_roll_states_have_zero_hankel_values(model):
    """Nose tyre -> head: the antisymmetric (roll) states, 4 of 22, carry nothing."""
    g = subsystem(model.to_statespace(realization="modal"), "y_h_ddot", "r_n")
    hsv = balanced_truncation(g, 1).hsv
    assert np.sum(hsv <= 1e-10 * hsv[0]) == 4
    assert hsv[17] > 1e-10 * hsv[0]


def test_tol_picks_the_order(channel):
    full = balanced_truncation(channel, 1)
    tol = 0.05 * full.hsv[0]
    red = balanced_truncation(channel, tol=tol)
    assert red.error_bound <= tol
    r = red.system.nstates
    assert 2 * full.hsv[r - 1:].sum() > tol


def test_errors_name_the_argument(channel):
    with pytest.raises(ValueError, match="order: must be an integer from 1 to 28"):
        balanced_truncation(channel, 29)
    with pytest.raises(ValueError, match="order: must be an integer"):
        balanced_truncation(channel, 0)
    with pytest.raises(ValueError, match="order: give exactly one of order and tol"):
        balanced_truncation(channel)
    unstable = control.ss([[1.0]], [[1.0]], [[1.0]], [[0.0]])
    with pytest.raises(ValueError, match="sys: must be asymptotically stable"):
        balanced_truncation(unstable, 1)
    with pytest.raises(ValueError, match="keep: mode index must be from 1 to"):
        modal_truncation(channel, [0])
    modal = subsystem(paper_model().to_statespace(realization="modal"), "y_h_ddot", "r_n")
    with pytest.raises(ValueError, match="keep: 'mode99_x' is not a state"):
        modal_truncation(modal, ["mode99_x"])
    with pytest.raises(ValueError, match="band: no mode between 500 and 600 Hz"):
        modal_truncation(modal, band=(500, 600))


def test_modal_truncation_keeps_named_modes_and_is_exact_on_them():
    model = paper_model()
    modal = subsystem(model.to_statespace(realization="modal"), "y_h_ddot", "r_n")
    head = [s for s in modal.state_labels if "_y_h_" in s and s.endswith("_re")][0]
    red = modal_truncation(modal, [head, "mode5_y_f_2.17Hz_im"])
    k_head = int(head.split("_")[0][4:])
    assert red.system.state_labels == sorted(["mode5_re", "mode5_im", f"mode{k_head}_re",
                                              f"mode{k_head}_im"], key=lambda s: int(s[4:].split("_")[0]))
    kept = np.sort_complex(np.linalg.eigvals(red.system.A))
    full = np.linalg.eigvals(modal.A)
    for p in kept:
        assert np.min(np.abs(full - p)) <= 1e-9 * abs(p)
    # the full modal sum equals the system
    everything = modal_truncation(modal, band=(0.0, 1e6)).system
    omega = np.logspace(-1, 3, 300)
    assert _hinf_error(modal, everything, omega) <= 1e-9 * np.abs(
        modal_frequency_response(modal, omega).complex).max()


@pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot not installed")
def test_agrees_with_python_control_balanced_reduction(channel):
    red = balanced_truncation(channel, 10)
    ref_hsv = np.sort(np.abs(control.hsvd(channel)))[::-1]
    # slycot's Gramians on the unbalanced system have residuals ~3e-5: agree to 1e-4
    np.testing.assert_allclose(red.hsv[:16], ref_hsv[:16], rtol=1e-4)
    ref = control.balanced_reduction(channel, 10)
    omega = np.logspace(-1, 3, 500)
    scale = np.abs(modal_frequency_response(channel, omega).complex).max()
    assert _hinf_error(red.system, ref, omega) <= 1e-6 * scale


def test_reduced_lqg_controller_keeps_seat_comfort():
    """The 25-state LQG controller reduced: class C at 10 m/s, seat a_w within 2 %."""
    model = paper_model()
    full = lqg_design(model)
    nu = int(np.sum(np.linalg.eigvals(full.controller.A).real >= 0))
    with pytest.raises(ValueError, match="sys: must be asymptotically stable"):
        balanced_truncation(full.controller, 12)
    red = balanced_truncation(full.controller, 16, unstable="keep")
    assert red.system.nstates == 16 and nu < 16
    ctrl = control.ss(red.system.A, red.system.B, red.system.C, red.system.D,
                      states=red.system.state_labels, inputs=full.controller.input_labels,
                      outputs=full.controller.output_labels, name="lqg_red")
    reduced = _finish("lqg_red", "lqg", full.plant, ctrl, full.gain, "gain", False)
    assert reduced.stable
    res = compare(model, [full, reduced], [rough_run(model, duration=30.0)])
    a_full = res.value("iso8608_C", "lqg", "seat_a_w")
    a_red = res.value("iso8608_C", "lqg_red", "seat_a_w")
    assert abs(a_red / a_full - 1) < 0.02, (a_full, a_red)


def test_residualisation_errors_agree_with_one_reduction_per_cut(beam_cabin):
    from aircraft_ss.algorithms.reduction import modal_residualisation, residualisation_errors

    g = beam_cabin.to_statespace()
    cuts = [80.0, 120.0, 400.0, 800.0]
    outs = list(g.output_labels[::3])
    e = residualisation_errors(g, cuts, band=(0.1, 80.0), outputs=outs)
    for c, row in zip(cuts, e):
        r = modal_residualisation(g, c, band=(0.1, 80.0))
        np.testing.assert_allclose(row, [r.errors[o] for o in outs], rtol=1e-6, atol=1e-9)
