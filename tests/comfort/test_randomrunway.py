"""Ride comfort on a random runway: analytic spectra against independent methods."""

import argparse
import json

import control
import numpy as np
import pytest
from scipy import integrate

from aircraft_ss import ModelError, comfort, paper_model
from aircraft_ss.analysis.freevibration import damped_modes
from aircraft_ss.comfort.randomrunway import occupant_outputs, random_runway_rms
from aircraft_ss.comfort.speeds import comfort_speed_sweep, speed_sweep_figure
from aircraft_ss.comfort.verdict import band_check, comfort_verdict
from aircraft_ss.excitation import taxi
from aircraft_ss.excitation.profiles import iso8608
from aircraft_ss.reporting.cli import add_comfort_parser, cmd_comfort
from aircraft_ss.reporting.report import comfort_summary_markdown

# ISO 8608 class C: G_d(n0) = 16e-6 * 4**2 m^3 at n0 = 0.1 cycle/m.
G0_C, N0 = 256e-6, 0.1
# The paper pilot's seat and head acceleration outputs, from the roles.
SEAT, HEAD = occupant_outputs(paper_model())


@pytest.fixture(scope="module")
def result_c10(model):
    return random_runway_rms(model, "C", 10.0)


def _direct_rms(model, speed, weighting, outputs=(SEAT, HEAD), band=(0.5, 80.0), n=16001):
    """R.m.s. by Simpson's rule on a linear grid, from python-control's own
    frequency response of the 3-input plant and the delay applied by hand."""
    plant = model.to_statespace()
    sub = plant[list(outputs), ["r_n", "r_l", "r_r"]]
    f = np.linspace(*band, n)
    w = 2 * np.pi * f
    H = np.asarray(control.frequency_response(sub, w).complex)          # (out, 3, n)
    pitch = model.index("theta")
    x_nose = model.point_vector("nose_gear_mount")[pitch]
    x_main = model.point_vector("left_gear_mount")[pitch]
    tau = (x_main - x_nose) / speed
    Hr = H[:, 0] + (H[:, 1] + H[:, 2]) * np.exp(-1j * w * tau)
    Gt = G0_C * (f / speed / N0) ** -2 / speed
    W2 = 1.0
    if weighting:
        W2 = np.abs(np.asarray(control.frequency_response(comfort.weighting(weighting), w).complex))
        W2 = W2.reshape(-1) ** 2
    return {o: np.sqrt(integrate.simpson(W2 * np.abs(Hr[k]) ** 2 * Gt, x=f))
            for k, o in enumerate(outputs)}


# --- the analytic integral against independent computations ----------------

@pytest.mark.parametrize("weighting", [None, "Wk"])
def test_rms_equals_direct_integral(model, weighting):
    r = random_runway_rms(model, "C", 10.0, weighting=weighting)
    direct = _direct_rms(model, 10.0, weighting)
    values = r.weighted_rms if weighting else r.rms
    for o in (SEAT, HEAD):
        assert values[o] == pytest.approx(direct[o], rel=1e-6)
    if weighting is None:
        assert r.weighted_rms == {} and r.a_w is None and r.comfort is None


def test_runway_psd_closed_form(result_c10):
    f = result_c10.frequency_hz
    assert np.allclose(result_c10.runway_psd, G0_C * N0 ** 2 * 10.0 / f ** 2, rtol=1e-12)
    assert f[0] == pytest.approx(0.5) and f[-1] == pytest.approx(80.0)


@pytest.mark.parametrize("speed", [2.0, 10.0, 40.0])
def test_grid_converged(model, speed):
    r = random_runway_rms(model, "C", speed)
    r2 = random_runway_rms(model, "C", speed, n_freq=2 * r.frequency_hz.size)
    assert r2.a_w == pytest.approx(r.a_w, rel=1e-3)
    assert r2.head_rms == pytest.approx(r.head_rms, rel=1e-3)


def test_analytic_matches_long_taxi_simulation(model, result_c10):
    V, T = 10.0, 200.0
    # spacing 0.01 m: 1 kHz samples at 10 m/s, so the linear interpolation
    # between samples barely filters the 80 Hz top of the band
    profile = iso8608("C", V * T, seed=7, spacing=0.01, band=(0.5 / V, 80.0 / V))
    run = taxi(model, profile, V)
    labels = list(run.output_labels)
    seat, head = (np.asarray(run.outputs[labels.index(o)]) for o in (SEAT, HEAD))
    settle = 10.0
    ev = comfort.evaluate(run.time, seat, "Wk", settle=settle)
    keep = run.time >= settle
    assert ev.a_w == pytest.approx(result_c10.a_w, rel=0.05)
    assert np.sqrt(np.mean(seat[keep] ** 2)) == pytest.approx(result_c10.rms[SEAT], rel=0.05)
    assert np.sqrt(np.mean(head[keep] ** 2)) == pytest.approx(result_c10.head_rms, rel=0.05)


# --- invariants ---------------------------------------------------------------

def test_class_b_is_twice_class_a(model):
    a = random_runway_rms(model, "A", 15.0)
    b = random_runway_rms(model, "b", 15.0)
    assert b.roughness_class == "B"
    for o in (SEAT, HEAD):
        assert b.rms[o] == pytest.approx(2 * a.rms[o], rel=1e-12)
        assert b.weighted_rms[o] == pytest.approx(2 * a.weighted_rms[o], rel=1e-12)
        assert np.allclose(b.psd[o], 4 * a.psd[o], rtol=1e-12)


def test_speed_sweep_agrees_with_single_runs(model):
    speeds = [3.0, 25.0]
    s = comfort_speed_sweep(model, classes=("A", "C", "E"), speeds=speeds)
    assert s.a_w.shape == (3, 2)
    assert np.allclose(s.a_w[1] / s.a_w[0], 4.0) and np.allclose(s.a_w[2] / s.a_w[1], 4.0)
    for j, v in enumerate(speeds):
        r = random_runway_rms(model, "C", v)
        assert s.a_w[1, j] == pytest.approx(r.a_w, rel=1e-12)
        assert s.head_rms[1, j] == pytest.approx(r.head_rms, rel=1e-12)
    assert s.comfort("C", 0) == comfort.comfort_label(s.a_w[1, 0])
    text = str(s)
    assert "class E" in text and f"{s.a_w[2, 1]:.3g}" in text


def test_head_weighting_is_labelled_nonstandard(model, result_c10):
    unweighted = random_runway_rms(model, "C", 10.0, weighting=None)
    assert unweighted.head_wk_nonstandard == pytest.approx(result_c10.weighted_rms[HEAD])
    assert result_c10.head_rms == pytest.approx(unweighted.rms[HEAD])
    assert result_c10.head_wk_nonstandard < result_c10.head_rms   # Wk < 1 over most of the band
    text = str(result_c10)
    assert "ISO 2631-1 a_w" in text and "non-standard" in text


# --- attribution to modes and the band check ----------------------------------

def test_modal_shares_sum_to_one_and_roll_is_not_excited(result_c10, model):
    shares = result_c10.mode_shares
    assert sum(m.share for m in shares) == pytest.approx(1.0, abs=1e-9)
    roll = [m for m in shares if m.kind == "pair" and m.dominant == "phi"]
    assert roll and all(abs(m.share) < 1e-9 for m in roll)   # one track: no roll
    poles = damped_modes(model).poles
    assert [m.number for m in shares] == list(range(1, poles.size + 1))


def test_bins_and_modal_attribution_agree_on_the_dominant_mode(model, result_c10):
    bins = random_runway_rms(model, "C", 10.0, attribution="bins")
    assert sum(m.share for m in bins.mode_shares) == pytest.approx(1.0, abs=1e-12)
    assert all(m.share == 0 for m in bins.mode_shares if m.kind == "real")
    assert all(m.share >= 0 for m in bins.mode_shares)
    assert bins.dominant_mode.number == result_c10.dominant_mode.number
    dom = result_c10.dominant_mode
    assert dom.kind == "pair" and dom.share > 0.3
    # the dominant pair's bin holds the peak of the weighted seat PSD
    fd = np.array([m.damped_frequency_hz for m in bins.mode_shares if m.kind == "pair"])
    f_peak = result_c10.frequency_hz[np.argmax(result_c10.weighted_psd[SEAT])]
    assert fd[np.argmin(np.abs(np.log(f_peak / fd)))] == pytest.approx(dom.damped_frequency_hz)


@pytest.mark.parametrize("level", [1.0, 0.5])
def test_band_check_agrees_with_natural_frequencies(model, level):
    bc = band_check(model, level=level)
    lo, hi = comfort.band_of_max_sensitivity("Wk", level)
    assert bc.band == pytest.approx((lo, hi))
    fn = model.modes().frequencies_hz
    expected = tuple(int(i) + 1 for i in np.flatnonzero((fn >= lo) & (fn <= hi)))
    assert bc.inside == expected
    assert sorted(bc.inside + bc.outside) == list(range(1, fn.size + 1))
    dm = damped_modes(model)
    fd = np.abs(dm.poles.imag) / (2 * np.pi)
    np.testing.assert_allclose(dm.damped_frequency_hz, fd, rtol=1e-15)
    pairs = dm.oscillatory & (fd >= lo) & (fd <= hi)
    assert bc.damped_inside == tuple(int(i) + 1 for i in np.flatnonzero(pairs))
    assert set(bc.damped_inside).isdisjoint(bc.damped_outside)
    assert len(bc.damped_inside + bc.damped_outside) == int(dm.oscillatory.sum())
    assert "band check" in str(bc) and f"{lo:.2f}" in str(bc)


def test_paper_band_check(model):
    # the reference paper: no natural frequency in the sensitive band (Wk >= 1
    # from 4.31 to 9.60 Hz); a wider band (level 0.5) takes some in
    assert band_check(model).inside == ()
    assert band_check(model, level=0.5).inside != ()


# --- plots, report, command line ----------------------------------------------

def test_plots(result_c10, model):
    import matplotlib.pyplot as plt

    ax = result_c10.plot().axes[0, 0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert len(ax.lines) >= 2 + len(result_c10.natural_frequencies_hz)
    with pytest.raises(ValueError, match="stroke_n"):
        result_c10.plot(output="stroke_n")
    plt.close("all")
    fig = speed_sweep_figure(model, classes=("A", "C"), speeds=[5.0, 10.0, 20.0])
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and len(ax.lines) == 2
    texts = {t.get_text() for t in ax.texts}
    assert {label for _, _, label in comfort.COMFORT_SCALE} <= texts
    assert len(ax.patches) == len(comfort.COMFORT_SCALE)
    plt.close("all")


def test_summary_markdown(model, result_c10):
    text = comfort_summary_markdown(model, "C", 10.0)
    assert text.startswith("## ")
    assert f"| C | 10 | {result_c10.a_w:.3g} | {result_c10.comfort} |" in text
    assert result_c10.dominant_mode.label in text


def test_verdict_is_the_band_check(model, result_c10):
    v, bc = comfort_verdict(model, "C", 10.0)
    assert v["seat_a_w_m_s2"] == pytest.approx(result_c10.a_w, rel=1e-12)
    dom = result_c10.dominant_mode
    assert v["dominant_mode"]["damped_frequency_hz"] == dom.damped_frequency_hz
    assert v["dominant_mode"]["frequency_hz"] == dom.frequency_hz > dom.damped_frequency_hz
    json.dumps(v)


def _parser():
    parser = argparse.ArgumentParser(prog="aircraft-ss")
    add_comfort_parser(parser.add_subparsers(dest="command", required=True))
    return parser


def test_cli_json(capsys, result_c10):
    args = _parser().parse_args(["comfort", "--class", "C", "--speed", "10", "--json"])
    assert args.func(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["seat_a_w_m_s2"] == pytest.approx(result_c10.a_w)
    assert out["head_rms_unweighted_m_s2"] == pytest.approx(result_c10.head_rms)
    assert out["comfort"] == result_c10.comfort
    assert out["dominant_mode"]["number"] == result_c10.dominant_mode.number


def test_cli_table(capsys, result_c10):
    args = _parser().parse_args(["comfort", "--class", "c"])
    assert cmd_comfort(args) == 0
    out = capsys.readouterr().out
    for text in ("class C", f"{result_c10.a_w:.3g} m/s^2", result_c10.comfort,
                 f"{result_c10.head_rms:.3g} m/s^2", result_c10.dominant_mode.label):
        assert text in out


def test_cli_errors(capsys):
    with pytest.raises(SystemExit):
        _parser().parse_args(["comfort", "--class", "Z"])
    args = _parser().parse_args(["comfort", "--speed", "-5"])
    with pytest.raises(ValueError, match="speed"):
        cmd_comfort(args)


# --- bad input ------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, match", [
    ({"speed": 0.0}, "speed"),
    ({"speed": -3.0}, "speed"),
    ({"speed": float("nan")}, "speed"),
    ({"speed": "fast"}, "speed"),
    ({"roughness_class": "Z"}, "roughness_class"),
    ({"roughness_class": 3}, "roughness_class"),
    ({"outputs": ("y_s_ddot", "y_nose_ddot")}, "y_nose_ddot"),
    ({"outputs": ()}, "outputs"),
    ({"outputs": ("y_s_ddot", "y_s_ddot")}, "repeat"),
    ({"weighting": "Wz"}, "weighting"),
    ({"band": (80.0, 0.5)}, "band"),
    ({"band": (0.0, 80.0)}, "band"),
    ({"band": 5.0}, "band"),
    ({"n_freq": 4}, "n_freq"),
    ({"n_freq": 100.5}, "n_freq"),
    ({"attribution": "energy"}, "attribution"),
])
def test_random_runway_rms_errors(model, kwargs, match):
    args = {"roughness_class": "C", "speed": 10.0, **kwargs}
    with pytest.raises(ValueError, match=match):
        random_runway_rms(model, **args)


def test_model_without_runway_geometry():
    with pytest.raises(ModelError, match="pitch"):
        random_runway_rms(paper_model("vertical"), "C", 10.0, outputs=("y_s_ddot",))


@pytest.mark.parametrize("kwargs, match", [
    ({"speeds": [5.0, -1.0]}, r"speeds\[1\]"),
    ({"speeds": []}, "speeds"),
    ({"classes": ()}, "classes"),
    ({"classes": ("A", "Q")}, "roughness_class"),
    ({"weighting": None}, "weighting"),
    ({"weighting": "W"}, "weighting"),
])
def test_speed_sweep_errors(model, kwargs, match):
    with pytest.raises(ValueError, match=match):
        comfort_speed_sweep(model, **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    ({"weighting": None}, "weighting"),
    ({"weighting": "Wx"}, "weighting"),
    ({"level": 0.0}, "level"),
    ({"level": 5.0}, "level"),
    ({"speed": 0.0}, "speed"),
])
def test_band_check_errors(model, kwargs, match):
    with pytest.raises(ValueError, match=match):
        band_check(model, **kwargs)
