"""The rolling straightedge: a chord of a parabola stands a L^2 / 4 off it wherever it rests,
a straight or inclined surface gives nothing, and the exceedances follow the limit."""

import numpy as np
import pytest

from aircraft_ss.excitation.profiles import Profile
from aircraft_ss.roughness.rollingstraightedge import StraightedgeResult, length_value, straightedge

DX = 0.01


def _profile(h_of_x, length=20.0):
    x = np.arange(0.0, length + DX / 2, DX)
    return Profile(x, h_of_x(x))


@pytest.mark.parametrize("a", [1e-3, 5e-4])
def test_a_valley_parabola_gives_a_l2_over_4_everywhere(a):
    # any chord of length L of y = a (x - c)^2 is a L^2 / 4 above the curve at its middle
    L = 3.0
    r = straightedge(_profile(lambda x: a * (x - 7.0) ** 2), L)
    assert isinstance(r, StraightedgeResult) and r.length == pytest.approx(L)
    np.testing.assert_allclose(r.deviation, a * L ** 2 / 4, rtol=1e-9)
    np.testing.assert_allclose(r.above, 0.0, atol=1e-15)


def test_a_hump_is_above_the_chord_not_below():
    a, L = 1e-3, 3.0
    r = straightedge(_profile(lambda x: -a * (x - 7.0) ** 2), L)
    np.testing.assert_allclose(r.deviation, 0.0, atol=1e-15)
    np.testing.assert_allclose(r.above, a * L ** 2 / 4, rtol=1e-9)


def test_a_linear_trend_changes_nothing():
    rng = np.random.default_rng(5)
    base = np.cumsum(rng.normal(size=2001)) * 1e-4
    x = np.arange(2001) * DX
    r0 = straightedge(Profile(x, base), 2.0)
    r1 = straightedge(Profile(x, base + 0.03 * x - 1.0), 2.0)
    np.testing.assert_allclose(r1.deviation, r0.deviation, atol=1e-12)
    assert r1.max_deviation == pytest.approx(r0.max_deviation, abs=1e-12)


def test_exceedances_of_a_single_dip():
    # a 1-cosine dip of depth d and length 2 m under a 3.66 m straightedge: the straightedge bridges it
    d = 0.01
    def dip(x):
        s = (x - 8.0) / 2.0
        return np.where((s >= 0) & (s <= 1), -d / 2 * (1 - np.cos(2 * np.pi * s)), 0.0)

    r = straightedge(_profile(dip), "12 ft", limit="0.25 in")
    assert r.length == pytest.approx(round(3.6576 / DX) * DX)
    assert r.max_deviation == pytest.approx(d, rel=1e-6)
    (stretch,) = r.exceedances()
    assert stretch["max_deviation_m"] == pytest.approx(d, rel=1e-6)
    # the straightedge's rear end must lie before the dip's bottom and its front beyond it
    assert stretch["start_m"] < 9.0 < stretch["end_m"] + r.length
    assert straightedge(_profile(dip), "12 ft").exceedances() == []


def test_lengths_and_refusals():
    assert length_value("12 ft", "length") == pytest.approx(3.6576)
    assert length_value(2.5, "length") == 2.5
    p = _profile(lambda x: 0 * x, length=1.0)
    with pytest.raises(ValueError, match="under two samples"):
        straightedge(p, 0.01)
    with pytest.raises(ValueError, match="longer than the profile"):
        straightedge(p, 5.0)
    with pytest.raises(ValueError):
        length_value("3 kg", "length")
