"""ISO 2631-1 frequency weightings: the asymptotes of the Annex A formulae, the filter against
python-control, and the running r.m.s. of eq. (4).

ISO 2631-1:1997, Annex A (Table A.2; the same as ISO 8041): with
``H_h`` the high pass at f1, ``H_l`` the low pass at f2, ``H_t`` the
acceleration-velocity transition (f3, f4, Q4) and ``H_s`` the upward step
(f5, Q5, f6, Q6, Wk only), the weighting is their product. Wk: f1 = 0.4,
f2 = 100, f3 = f4 = 12.5, f5 = 2.37, f6 = 3.35 Hz, Q4 = 0.63, Q5 = Q6 = 0.91;
Wd: f1 = 0.4, f2 = 100, f3 = f4 = 2 Hz, Q4 = 0.63. The table values
(Table 3) are checked in test_iso2631.py.
"""

import control
import numpy as np
import pytest

from aircraft_ss.comfort.weightings import WEIGHTINGS, running_rms, weighted_response, weighting, weighting_sections

F5_F6 = (2.37 / 3.35) ** 2             # gain of the Wk upward step below f5 (Annex A, H_s)


def gain(name, f):
    return np.abs(weighting(name)(2j * np.pi * np.asarray(f, dtype=float)))


def test_annex_a_parameters():
    assert dict(WEIGHTINGS["Wk"]) == {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "Q4": 0.63,
                                      "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91}
    assert (WEIGHTINGS["Wd"]["f3"], WEIGHTINGS["Wd"]["f4"], WEIGHTINGS["Wd"]["Q4"]) == (2.0, 2.0, 0.63)
    assert WEIGHTINGS["Wd"]["f5"] is None


@pytest.mark.parametrize("f", [1e-3, 3e-3, 1e-2])
def test_low_frequency_asymptote_is_the_second_order_high_pass(f):
    # f << f1: H_h -> (f / f1)^2, H_t -> 1, H_l -> 1; Wk also has the step's (f5/f6)^2
    assert gain("Wk", f) == pytest.approx((f / 0.4) ** 2 * F5_F6, rel=5 * f / 0.4)
    assert gain("Wd", f) == pytest.approx((f / 0.4) ** 2, rel=5 * f / 0.4)


@pytest.mark.parametrize("f", [3e3, 1e4, 3e4])
def test_high_frequency_asymptote_falls_as_f_cubed(f):
    # f >> f2: H_l -> (f2 / f)^2 and H_t -> f4^2 / (f3 f) (velocity-proportional): W -> f2^2 f4^2 / (f3 f^3)
    for name in ("Wk", "Wd"):
        p = WEIGHTINGS[name]
        expected = p["f2"] ** 2 * p["f4"] ** 2 / (p["f3"] * f ** 3)
        assert gain(name, f) == pytest.approx(expected, rel=200 / f)


def test_wd_acceleration_then_velocity_proportional_between_the_band_limits():
    # f1 << f << f3: |W| -> 1;  f3 << f << f2: |W| -> f3 / f  (f3 = f4 = 2 Hz)
    assert gain("Wd", 1.0) == pytest.approx(1.0, abs=0.06)
    for f in (10.0, 15.0, 20.0):
        assert gain("Wd", f) == pytest.approx(2.0 / f, rel=0.06)
    # the slope between 10 and 20 Hz is -1 on log axes (within the band-limit's bend)
    slope = np.log(gain("Wd", 20.0) / gain("Wd", 10.0)) / np.log(2.0)
    assert slope == pytest.approx(-1.0, abs=0.05)


def test_wk_step_plateau_and_velocity_region():
    # between f1 and f5 the Wk step sits at (f5/f6)^2; well above f6 and below f3 about 1
    for f in (0.8, 1.0, 1.25):
        assert gain("Wk", f) == pytest.approx(F5_F6, rel=0.06)
    for f in (40.0, 50.0):
        assert gain("Wk", f) == pytest.approx(12.5 / f, rel=0.1)          # f3 / f, velocity-proportional


def test_sections_multiply_to_the_transfer_function():
    for name in ("Wk", "Wd"):
        f = np.geomspace(0.05, 500.0, 40)
        s = 2j * np.pi * f
        h = np.ones_like(s)
        for num, den in weighting_sections(name):
            h = h * np.polyval(num, s) / np.polyval(den, s)
        np.testing.assert_allclose(weighting(name)(s), h, rtol=1e-9)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_weighted_response_equals_python_controls_forced_response(name):
    # two routes to the response from rest to a piecewise-linear signal: modal FOH here, state space there
    rng = np.random.default_rng(4)
    t = np.arange(0.0, 4.0, 2e-3)
    a = np.cumsum(rng.normal(size=t.size)) * 0.05 + np.sin(2 * np.pi * 5.0 * t)
    ours = np.asarray(weighted_response(t, a, name).outputs)
    ref = np.asarray(control.forced_response(control.ss(weighting(name)), T=t, U=a).outputs)
    np.testing.assert_allclose(ours, ref, atol=1e-8 * np.abs(ref).max())


def test_weighted_sine_amplitude_is_the_gain_less_the_hold_loss():
    # docstring claim: a sine of frequency f comes out with |W| sinc^2(f h)
    h = 1 / 512
    t = np.arange(0.0, 12.0, h)
    f = 16.0
    keep = t > 8.0
    y = np.asarray(weighted_response(t, np.sin(2 * np.pi * f * t), "Wk").outputs)[keep]
    basis = np.column_stack([np.sin(2 * np.pi * f * t[keep]), np.cos(2 * np.pi * f * t[keep])])
    amplitude = np.hypot(*np.linalg.lstsq(basis, y, rcond=None)[0])       # between the samples too
    assert amplitude == pytest.approx(float(gain("Wk", f)) * np.sinc(f * h) ** 2, rel=2e-4)
    assert amplitude < float(gain("Wk", f)) * (1 - 0.9 * (np.pi * f * h) ** 2 / 3)


def test_running_rms_of_a_sine_and_of_a_burst():
    t = np.arange(0.0, 6.0, 1e-3)
    r = running_rms(t, 3.0 * np.sin(2 * np.pi * 4.0 * t), tau=1.0)       # tau = 4 periods
    np.testing.assert_allclose(np.asarray(r.outputs), 3.0 / np.sqrt(2), rtol=1e-5)
    assert r.time[0] == pytest.approx(1.0)
    # a rectangular burst of height A and length L < tau: the maximum (MTVV) is A sqrt(L / tau)
    burst = np.where((t >= 2.0) & (t < 2.25), 2.0, 0.0)
    mtvv = float(np.max(np.asarray(running_rms(t, burst, tau=1.0).outputs)))
    assert mtvv == pytest.approx(2.0 * np.sqrt(0.25), rel=5e-3)
    with pytest.raises(ValueError, match="shorter than the 10 s"):
        running_rms(t, burst, tau=10.0)


def test_unknown_weighting_is_refused():
    with pytest.raises(ValueError, match=r"'Wb' is not a known weighting; expected one of \['Wd', 'Wk'\]"):
        weighting("Wb")
    with pytest.raises(ValueError, match="weighting='Wz'"):
        weighted_response([0.0, 1.0], [0.0, 0.0], "Wz")
