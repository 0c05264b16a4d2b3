"""Tests of aircraft_ss.comfort (ISO 2631-1 weightings and metrics)."""

import math

import control
import numpy as np
import pytest

from aircraft_ss.comfort import (
    COMFORT_SCALE,
    HGCZ_LOWER_8H,
    HGCZ_UPPER_8H,
    ComfortResult,
    band_of_max_sensitivity,
    comfort_label,
    evaluate,
    health_zone,
    running_rms,
    weighted_response,
    weighting,
    weighting_sections,
)
from aircraft_ss.comfort.iso2631 import _advice

# ---------------------------------------------------------------------------
# Reference data: ISO 2631-1:1997, Table 3 (principal frequency weightings in
# one-third octaves), weighting factors x 1000, as printed, band centres
# 0.1 Hz to 400 Hz (band numbers x = -10 .. 26).
# ---------------------------------------------------------------------------

NOMINAL_HZ = [
    0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25,
    1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0,
    31.5, 40.0, 50.0, 63.0, 80.0, 100.0, 125.0, 160.0, 200.0, 250.0, 315.0,
    400.0]
TABLE3 = {
    "Wk": [
        31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494,
        531, 631, 804, 967, 1039, 1054, 1036, 988, 902, 768, 636, 513, 405,
        314, 246, 186, 132, 88.7, 54.0, 28.5, 15.2, 7.90, 3.98, 1.95],
    "Wd": [
        62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968,
        890, 776, 642, 512, 409, 323, 253, 212, 161, 125, 100, 80.0, 63.2,
        49.4, 38.8, 29.5, 21.1, 14.1, 8.63, 4.55, 2.43, 1.26, 0.64, 0.31],
}
# The printed Wd factor at 10 Hz (212) breaks the table's own smoothness:
# its neighbours (253 at 8 Hz, 161 at 12.5 Hz) have the geometric mean 201.8
# and the analytic definition gives 201.7. It is checked against its
# neighbours in test_wd_10hz_entry instead.
MISPRINTS = {("Wd", 10.0)}

TABLE_CASES = [(name, f, v) for name, values in TABLE3.items()
               for f, v in zip(NOMINAL_HZ, values)
               if (name, f) not in MISPRINTS]


def gain(name, f_hz):
    return abs(weighting(name)(2j * np.pi * f_hz))


@pytest.mark.parametrize("name,f_hz,printed", TABLE_CASES)
def test_weighting_matches_iso2631_table3(name, f_hz, printed):
    # The table is computed at the nominal band-centre frequencies (not at
    # 10^(x/10); there the difference reaches 2.5 % for Wk, 2 % for Wd).
    # Every printed value has at least 2 significant digits, most have 3;
    # the largest difference found is 0.61 % (Wd at 400 Hz, printed 0.31),
    # so 1 % holds for every entry.
    assert gain(name, f_hz) * 1000 == pytest.approx(printed, rel=0.01)


def test_wd_10hz_entry():
    neighbours = math.sqrt(253 * 161) / 1000
    assert gain("Wd", 10.0) == pytest.approx(neighbours, rel=0.002)
    assert abs(gain("Wd", 10.0) * 1000 - 212) / 212 > 0.04


def test_wk_upward_step_goes_from_f5_over_f6_squared_to_one():
    # The step as ISO 2631-1 writes it has gain (f5/f6)^2 = 0.50 at low
    # frequency and 1 at high frequency; normalised to unit DC gain it
    # would double Wk above a few hertz (2.1 at 6.3 Hz against the
    # table's 1.054, see the table test).
    num, den = weighting_sections("Wk")[-1]
    assert np.polyval(num, 0) / np.polyval(den, 0) == pytest.approx(
        (2.37 / 3.35) ** 2, rel=1e-12)
    s = 2j * np.pi * 1e4
    assert abs(np.polyval(num, s) / np.polyval(den, s)) == pytest.approx(
        1.0, rel=1e-3)
    assert len(weighting_sections("Wd")) == 3    # no step for Wd


def test_weighting_structure_and_names():
    Wk, Wd = weighting("Wk"), weighting("wd")
    assert isinstance(Wk, control.TransferFunction)
    assert Wk.name == "Wk" and Wd.name == "Wd"
    assert Wk.input_labels == ["a"] and Wk.output_labels == ["a_w"]
    assert len(Wk.poles()) == 8 and len(Wd.poles()) == 6
    assert np.all(Wk.poles().real < 0) and np.all(Wd.poles().real < 0)
    # band limited: zero gain at DC (double zero) and roll-off at high f
    assert gain("Wk", 1e-4) < 1e-6 and gain("Wk", 1e4) < 1e-4
    assert gain("Wd", 1e-4) < 1e-6 and gain("Wd", 1e4) < 1e-5


def test_wk_peak_between_5_and_6p3_hz():
    f = np.logspace(np.log10(3.0), np.log10(12.0), 20001)
    g = np.abs(weighting("Wk")(2j * np.pi * f))
    k = int(np.argmax(g))
    assert 5.0 < f[k] < 6.3
    assert f[k] == pytest.approx(6.17, abs=0.01)
    assert g[k] == pytest.approx(1.0545, abs=1e-4)
    assert g[k] >= 1.054   # at least the table's largest entry


@pytest.mark.parametrize("name,level", [("Wk", 1.0), ("Wk", 0.8),
                                        ("Wd", 1.0), ("Wd", 0.5)])
def test_band_of_max_sensitivity_crossings(name, level):
    lo, hi = band_of_max_sensitivity(name, level)
    assert lo < hi
    assert gain(name, lo) == pytest.approx(level, rel=1e-9)
    assert gain(name, hi) == pytest.approx(level, rel=1e-9)
    inside = np.geomspace(lo, hi, 50)[1:-1]
    assert np.all(np.abs(weighting(name)(2j * np.pi * inside)) > level)
    assert gain(name, lo * 0.98) < level and gain(name, hi * 1.02) < level


def test_band_of_max_sensitivity_wk_values():
    lo, hi = band_of_max_sensitivity()
    assert lo == pytest.approx(4.313, abs=1e-3)
    assert hi == pytest.approx(9.595, abs=1e-3)
    # consistent with the table: 967 at 4 Hz, 1039 at 5 Hz, 1036 at 8 Hz,
    # 988 at 10 Hz
    assert 4.0 < lo < 5.0 and 8.0 < hi < 10.0


@pytest.mark.parametrize("level", [2.0, 0.0, -1.0, float("nan"), "high"])
def test_band_of_max_sensitivity_bad_level(level):
    with pytest.raises(ValueError, match="level"):
        band_of_max_sensitivity("Wk", level)


@pytest.mark.parametrize("bad", ["Wb", "", None, 3])
def test_unknown_weighting_name(bad):
    with pytest.raises(ValueError, match="name"):
        weighting(bad)
    with pytest.raises(ValueError, match="name"):
        band_of_max_sensitivity(bad)
    t = np.arange(0.0, 2.0, 0.01)
    with pytest.raises(ValueError, match="weighting"):
        weighted_response(t, np.zeros_like(t), bad)
    with pytest.raises(ValueError, match="weighting"):
        evaluate(t, np.zeros_like(t), bad)


# ---------------------------------------------------------------------------
# Time domain
# ---------------------------------------------------------------------------

FS = 1024.0


def sine(f_hz, duration, amplitude=1.0, fs=FS):
    t = np.arange(0.0, duration, 1.0 / fs)
    return t, amplitude * np.sin(2 * np.pi * f_hz * t)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_weighted_response_agrees_with_forced_response(name):
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 8.0, 1 / 200.0)
    a = rng.standard_normal(t.size)
    mine = weighted_response(t, a, name)
    ref = control.forced_response(weighting(name), t, a)
    assert isinstance(mine, control.TimeResponseData)
    assert mine.output_labels == ["a_w"] and mine.input_labels == ["a"]
    np.testing.assert_allclose(mine.outputs, ref.outputs, rtol=0,
                               atol=1e-7 * np.max(np.abs(ref.outputs)))
    np.testing.assert_array_equal(mine.time, t)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
@pytest.mark.parametrize("f_hz", [0.5, 1.0, 4.0, 6.3, 16.0, 63.0])
def test_weighted_sine_gain(name, f_hz):
    # Steady state (after 10 s, the high-pass transient e^{-1.78 t} is
    # 2e-8 of its initial size): the first-order hold gives exactly
    # |W| sinc^2(f h); for f <= 16 Hz at 1024 Hz that is within 0.1 % of |W|.
    t, a = sine(f_hz, 30.0)
    y = np.asarray(weighted_response(t, a, name).outputs)[t >= 10.0]
    rms = np.sqrt(np.mean(y ** 2))
    x = np.pi * f_hz / FS
    expected = gain(name, f_hz) / math.sqrt(2)
    assert rms == pytest.approx(expected * (math.sin(x) / x) ** 2, rel=1e-5)
    if f_hz <= 16:
        assert rms == pytest.approx(expected, rel=1e-3)


@pytest.mark.parametrize("name,f_hz", [("Wk", 5.0), ("Wk", 2.0),
                                       ("Wd", 1.0), ("Wd", 8.0)])
def test_evaluate_steady_sine_closed_forms(name, f_hz):
    amplitude, duration, settle = 0.7, 64.0, 6.0
    t, a = sine(f_hz, duration + settle, amplitude)
    r = evaluate(t, a, name, settle=settle)
    peak_w = amplitude * gain(name, f_hz)
    T = r.duration
    assert T == pytest.approx(duration, abs=2 / FS)
    assert r.a_w == pytest.approx(peak_w / math.sqrt(2), rel=1e-3)
    # integer number of cycles in the 1 s window: running r.m.s. is flat
    assert r.mtvv == pytest.approx(r.a_w, rel=1e-3)
    assert r.vdv == pytest.approx(peak_w * (3 * T / 8) ** 0.25, rel=1e-3)
    assert r.peak == pytest.approx(peak_w, rel=1e-3)
    assert r.crest_factor == pytest.approx(math.sqrt(2), rel=1e-3)
    assert r.vdv_ratio == pytest.approx(math.sqrt(2) * 0.375 ** 0.25,
                                        rel=2e-3)
    assert r.advice == ()


def test_evaluate_whole_record_includes_transient():
    # Without settling the start-up transient is in the record: a_w stays
    # within 0.1 % (60 s record), but the peak of the transient shows.
    t, a = sine(5.0, 60.0)
    whole = evaluate(t, a)
    steady = evaluate(t, a, settle=5.0)
    assert whole.a_w == pytest.approx(gain("Wk", 5.0) / math.sqrt(2),
                                      rel=1e-3)
    assert whole.crest_factor > steady.crest_factor
    assert whole.settle == 0.0 and steady.settle == 5.0
    assert whole.duration == pytest.approx(steady.duration + 5.0)


@pytest.mark.parametrize("f_hz", [1.25, 2.25, 0.75])
def test_running_rms_closed_form(f_hz):
    # ms(t0) = A^2/2 [1 - sin(w tau)/(w tau) cos(w (2 t0 - tau))]
    A, tau = 2.0, 1.0
    t, a = sine(f_hz, 12.0, A)
    r = running_rms(t, a, tau)
    w = 2 * np.pi * f_hz
    ms = A**2 / 2 * (1 - np.sin(w * tau) / (w * tau)
                     * np.cos(w * (2 * r.time - tau)))
    np.testing.assert_allclose(r.outputs, np.sqrt(ms), rtol=1e-5)
    factor = math.sqrt(1 + abs(math.sin(w * tau)) / (w * tau))
    assert np.max(r.outputs) == pytest.approx(A / math.sqrt(2) * factor,
                                              rel=1e-5)
    assert r.time[0] == pytest.approx(tau) and r.time[-1] == t[-1]
    assert r.output_labels == ["a_w_rms"]


def test_running_rms_window_not_multiple_of_step():
    # tau = 0.3 s with h = 0.007 s: the lower integration limit falls
    # between samples; a constant signal keeps its r.m.s. exactly
    t = np.arange(0.0, 3.0, 0.007)
    r = running_rms(t, np.full(t.size, 1.5), tau=0.3)
    np.testing.assert_allclose(r.outputs, 1.5, rtol=1e-12)


def test_running_rms_of_step_grows_as_sqrt():
    # samples 0 up to t = 2 - h, 1 from t = 2 on; linear between samples,
    # so a_w^2 rises over [2 - h, 2] and its integral is
    # (t0 - 2) + h/2 while the window holds the rise:
    # running r.m.s. = sqrt((t0 - 2 + h/2) / tau), tau = 1 s
    h = 1e-3
    t = np.arange(0, 5000) * h
    x = (np.arange(5000) >= 2000).astype(float)
    r = running_rms(t, x, 1.0)
    sel = (r.time > 2.0) & (r.time < 2.99)
    np.testing.assert_allclose(r.outputs[sel],
                               np.sqrt(r.time[sel] - 2.0 + h / 2),
                               rtol=1e-9)
    # once the window is past the rise it holds 1 everywhere
    np.testing.assert_allclose(r.outputs[r.time >= 3.0 + h], 1.0,
                               rtol=1e-12)


def pulse_train(fs=512.0, duration=60.0, every=10.0, width=0.1, height=5.0):
    t = np.arange(0.0, duration, 1 / fs)
    a = np.zeros_like(t)
    for t0 in np.arange(5.0, duration, every):
        m = (t >= t0) & (t < t0 + width)
        a[m] = height * np.sin(np.pi * (t[m] - t0) / width)
    return t, a


def test_sparse_pulse_train_needs_additional_methods():
    t, a = pulse_train()
    r = evaluate(t, a)
    assert r.crest_factor > 9
    assert r.mtvv_ratio > 1.5 and r.vdv_ratio > 1.75
    assert len(r.advice) == 3
    assert "crest factor" in r.advice[0] and "> 9" in r.advice[0]
    assert "MTVV" in r.advice[1] and "VDV" in r.advice[2]
    assert r.crest_factor == pytest.approx(r.peak / r.a_w)
    # more pulses in the same time: the ratios fall (less transient)
    dense = evaluate(*pulse_train(every=0.5))
    assert dense.crest_factor < r.crest_factor


def test_advice_thresholds():
    assert _advice(9.0, 1.5, 1.75) == ()
    assert len(_advice(9.01, 1.5, 1.75)) == 1
    assert "MTVV" in _advice(9.0, 1.51, 1.75)[0]
    assert "VDV" in _advice(9.0, 1.5, 1.76)[0]


def test_result_str_repr_and_plot():
    t, a = sine(5.0, 20.0, 0.5)
    r = evaluate(t, a, exposure=4 * 3600, settle=5.0)
    assert isinstance(r, ComfortResult)
    text = str(r)
    for word in ("a_w", "MTVV", "VDV", "crest factor", "m/s^2",
                 "a little uncomfortable", "caution zone", "4 h",
                 "basic method"):
        assert word in text
    assert "response" not in repr(r) and "a_w=" in repr(r)
    plt = pytest.importorskip("matplotlib.pyplot")   # Agg via conftest
    ax = r.plot().axes[0, 0]
    assert ax.get_xlabel() == "time (s)"
    assert len(ax.lines) == 5      # signal, running r.m.s., MTVV marker, settling, a_w
    mtvv = ax.lines[2]
    assert mtvv.get_ydata()[0] == pytest.approx(r.mtvv)       # marked at the MTVV
    plt.close(ax.figure)


# ---------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------


def test_bad_time_vectors():
    a = np.zeros(300)
    t = np.arange(300) * 0.01
    bumpy = t.copy()
    bumpy[150] += 0.003
    with pytest.raises(ValueError, match="t must be uniformly spaced"):
        evaluate(bumpy, a)
    with pytest.raises(ValueError, match="t must be strictly increasing"):
        evaluate(t[::-1], a)
    with pytest.raises(ValueError, match=r"t spans .* shorter than the 1 s"):
        evaluate(t[:80], a[:80])
    with pytest.raises(ValueError, match="t needs at least 2 samples"):
        weighted_response(t[:1], a[:1])
    with pytest.raises(ValueError, match=r"t\[3\]"):
        tn = t.copy()
        tn[3] = np.nan
        evaluate(tn, a)
    with pytest.raises(ValueError, match="t must be a 1-D"):
        evaluate(t.reshape(3, 100), a)


def test_bad_signals():
    t = np.arange(300) * 0.01
    a = np.zeros(300)
    an = a.copy()
    an[7] = np.nan
    with pytest.raises(ValueError, match=r"a\[7\] = nan is not finite"):
        evaluate(t, an)
    with pytest.raises(ValueError, match=r"a has 299 samples but t has 300"):
        evaluate(t, a[:-1])
    with pytest.raises(ValueError, match="a must be a 1-D"):
        evaluate(t, a.reshape(3, 100))
    with pytest.raises(ValueError, match="a must be real"):
        weighted_response(t, a + 1j)
    with pytest.raises(ValueError, match=r"a_w\[7\]"):
        running_rms(t, an)


def test_bad_running_rms_window():
    t = np.arange(300) * 0.01
    x = np.ones(300)
    for tau in (0.0, -1.0, float("nan"), "1 s"):
        with pytest.raises(ValueError, match="tau"):
            running_rms(t, x, tau)
    with pytest.raises(ValueError, match=r"t spans .* shorter than the 5 s"):
        running_rms(t, x, 5.0)


def test_bad_settle_and_exposure():
    t = np.arange(300) * 0.01
    a = np.zeros(300)
    for settle in (-1.0, float("nan"), "x", 2.5):
        with pytest.raises(ValueError, match="settle"):
            evaluate(t, a, settle=settle)
    for exposure in (8.0, 599.0, 1e6, float("nan"), "8 h"):
        with pytest.raises(ValueError, match="exposure"):
            evaluate(t, a, exposure=exposure)


# ---------------------------------------------------------------------------
# Annex C comfort scale and Annex B health zone
# ---------------------------------------------------------------------------

NU, LU, FU, U, VU, EU = (
    "not uncomfortable", "a little uncomfortable", "fairly uncomfortable",
    "uncomfortable", "very uncomfortable", "extremely uncomfortable")


@pytest.mark.parametrize("a_w,expected", [
    (0.0, NU), (0.3149, NU), (0.315, LU), (0.49, LU),
    (0.5, f"{LU} / {FU}"), (0.55, f"{LU} / {FU}"), (0.6299, f"{LU} / {FU}"),
    (0.63, FU), (0.79, FU), (0.8, f"{FU} / {U}"), (0.999, f"{FU} / {U}"),
    (1.0, U), (1.249, U), (1.25, f"{U} / {VU}"), (1.599, f"{U} / {VU}"),
    (1.6, VU), (1.99, VU), (2.0, f"{VU} / {EU}"), (2.49, f"{VU} / {EU}"),
    (2.5, EU), (30.0, EU),
])
def test_comfort_label(a_w, expected):
    assert comfort_label(a_w) == expected


def test_comfort_scale_covers_every_value_once_or_twice():
    for a_w in np.linspace(0.0, 4.0, 4001):
        n = sum(lo <= a_w < hi for lo, hi, _ in COMFORT_SCALE)
        assert n in (1, 2)


@pytest.mark.parametrize("bad", [-0.1, float("nan"), float("inf"), "0.5"])
def test_comfort_label_bad_input(bad):
    with pytest.raises(ValueError, match="a_w"):
        comfort_label(bad)


EIGHT_HOURS = 8 * 3600.0


@pytest.mark.parametrize("a_w,zone", [
    (0.0, "below"), (0.429, "below"), (HGCZ_LOWER_8H, "within"),
    (0.6, "within"), (HGCZ_UPPER_8H, "within"), (0.871, "above"),
])
def test_health_zone_at_8_hours(a_w, zone):
    assert health_zone(a_w, EIGHT_HOURS) == zone


@pytest.mark.parametrize("hours", [1 / 6, 0.5, 1.0, 2.0, 4.0, 12.0, 24.0])
def test_health_zone_follows_equation_b1(hours):
    # a_w1 T1^1/2 = a_w2 T2^1/2: the bounds scale with sqrt(8 h / T)
    T = hours * 3600
    scale = math.sqrt(EIGHT_HOURS / T)
    lo, hi = HGCZ_LOWER_8H * scale, HGCZ_UPPER_8H * scale
    assert health_zone(lo * 0.999, T) == "below"
    assert health_zone(lo * 1.001, T) == "within"
    assert health_zone(hi * 0.999, T) == "within"
    assert health_zone(hi * 1.001, T) == "above"


def test_health_zone_10_minutes_bounds():
    # Figure B.1: the B.1 lines reach about 3 and 6 m/s^2 at 10 min
    assert health_zone(2.9, 600) == "below"
    assert health_zone(3.1, 600) == "within"
    assert health_zone(5.9, 600) == "within"
    assert health_zone(6.1, 600) == "above"


@pytest.mark.parametrize("exposure", [8, 599.0, 86401.0, -1.0,
                                      float("nan"), None, "8 h"])
def test_health_zone_bad_exposure(exposure):
    with pytest.raises(ValueError, match="exposure"):
        health_zone(0.5, exposure)


def test_health_zone_bad_magnitude():
    with pytest.raises(ValueError, match="a_w"):
        health_zone(-0.5, EIGHT_HOURS)


def test_evaluate_health_uses_k_factor():
    # a_w = 0.35 m/s^2: below the 8 h zone for z (k = 1), within it for
    # x or y (k = 1.4 gives 0.49 m/s^2)
    f_hz = 1.0
    amplitude = 0.35 * math.sqrt(2)
    t, a = sine(f_hz, 30.0, amplitude / gain("Wd", f_hz), fs=256.0)
    r = evaluate(t, a, "Wd", exposure=EIGHT_HOURS, settle=6.0)
    assert r.a_w == pytest.approx(0.35, rel=1e-3)
    assert r.health_k == 1.4 and r.health == "within"
    t, a = sine(f_hz, 30.0, amplitude / gain("Wk", f_hz), fs=256.0)
    r = evaluate(t, a, "Wk", exposure=EIGHT_HOURS, settle=6.0)
    assert r.a_w == pytest.approx(0.35, rel=1e-3)
    assert r.health_k == 1.0 and r.health == "below"
    assert evaluate(t, a).health is None


def test_evaluate_takes_a_time_response_and_an_output_name():
    """evaluate(resp, "y_s_ddot") is evaluate(t, a) on that output's row, from any plant."""
    from aircraft_ss import paper_model

    sub = paper_model().to_statespace()[["y_s_ddot", "y_h_ddot"], ["r_n"]]
    t = np.arange(0.0, 8.0, 1e-3)
    u = 0.01 * np.sin(2 * np.pi * 3.0 * t)
    resp = control.forced_response(sub, t, u)
    by_name = evaluate(resp, "y_h_ddot", settle=2.0)
    by_array = evaluate(t, np.asarray(resp.outputs)[1], settle=2.0)
    assert by_name.a_w == by_array.a_w and by_name.mtvv == by_array.mtvv
    with pytest.raises(ValueError, match=r"no output 'y_h_dd'; did you mean 'y_h_ddot'"):
        evaluate(resp, "y_h_dd")
    with pytest.raises(ValueError, match="2 outputs; name the one"):
        evaluate(resp)
    # a response of one output needs no name; a single-channel SISO squeeze changes nothing
    one = control.forced_response(sub[["y_s_ddot"], :], t, u)
    assert evaluate(one, settle=2.0).a_w == evaluate(t, np.asarray(one.outputs), settle=2.0).a_w
    with pytest.raises(TypeError, match="give the times t and the acceleration a"):
        evaluate(t)
