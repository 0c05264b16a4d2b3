"""The IRI's golden car: the ASTM E1926 constants, zero on straight profiles, linear in the profile,
and a long sinusoid against the golden car's own frequency response."""

import numpy as np
import pytest

from aircraft_ss.excitation.profiles import Profile
from aircraft_ss.roughness.goldencar import IRI_BASE, IRI_SPEED, M_PER_KM_TO_IN_PER_MI, golden_car, iri, rectified_slope

DX = 0.05


def _sine(amplitude, wavelength, length=2000.0):
    x = np.arange(0.0, length + DX / 2, DX)
    return x, amplitude * np.sin(2 * np.pi * x / wavelength)


def test_golden_car_is_the_astm_quarter_car():
    # World Bank TP 46 / ASTM E1926: k1 = 653, k2 = 63.3 (1/s^2), c = 6 (1/s), mu = 0.15; 80 km/h
    A, B = golden_car()
    assert IRI_SPEED == pytest.approx(80 / 3.6)
    assert M_PER_KM_TO_IN_PER_MI == pytest.approx(63360 / 1000)
    np.testing.assert_allclose(A[1], [-63.3, -6.0, 63.3, 6.0])
    np.testing.assert_allclose(A[3], [63.3 / 0.15, 6.0 / 0.15, -(653 + 63.3) / 0.15, -6.0 / 0.15])
    np.testing.assert_allclose(B, [0, 0, 0, 653 / 0.15])
    assert np.all(np.linalg.eigvals(A).real < 0)
    # a steady road height lifts both masses by as much: A z + B y = 0 at z = (y, 0, y, 0)
    np.testing.assert_allclose(A @ np.array([1.0, 0, 1.0, 0]) + B, 0.0, atol=1e-12)


def test_a_flat_or_uniformly_inclined_profile_has_no_roughness():
    x = np.arange(0.0, 500.0, DX)
    for h in (np.zeros_like(x), 0.02 * x - 3.0):
        assert np.abs(rectified_slope(h, DX)).max() < 1e-12
        assert iri(Profile(x, h)).overall < 1e-9


def test_the_iri_is_linear_in_the_profile_and_in_per_mi_is_m_per_km_times_63_36():
    rng = np.random.default_rng(3)
    x = np.arange(0.0, 400.0, DX)
    h = np.cumsum(rng.normal(size=x.size)) * 1e-4
    one, three = iri(Profile(x, h)), iri(Profile(x, 3 * h))
    assert three.overall == pytest.approx(3 * one.overall, rel=1e-10)
    assert one.overall_in_per_mi == pytest.approx(63.36 * one.overall, rel=1e-12)


@pytest.mark.parametrize("wavelength", [4.0, 15.0, 40.0])
def test_a_long_sinusoid_against_the_frequency_response(wavelength):
    # profile slope s = a k cos(k x), smoothed over the base b: amplitude a 2 sin(k b / 2) / b; the
    # rectified slope |z_s' - z_u'| of the steady response has the mean (2 / pi) |H(j w)| times that,
    # w = V k and H the response of z_s - z_u to the road (the same for slopes as for heights)
    a = 0.005
    x, h = _sine(a, wavelength)
    k = 2 * np.pi / wavelength
    A, B = golden_car()
    H = np.array([1.0, 0, -1.0, 0]) @ np.linalg.solve(1j * IRI_SPEED * k * np.eye(4) - A, B)
    slope = a * 2 * np.sin(k * IRI_BASE / 2) / IRI_BASE
    expected = 2 / np.pi * abs(H) * slope * 1000                     # m/km
    rs = rectified_slope(h, DX)
    steady = rs[int(100 / DX):]                                      # the start transient gone
    periods = int(steady.size * DX // wavelength)
    mean = steady[: int(round(periods * wavelength / DX))].mean() * 1000
    assert mean == pytest.approx(expected, rel=5e-3)


def test_segments_cover_the_profile_and_refusals():
    x, h = _sine(0.003, 8.0, length=1000.0)
    r = iri(Profile(x, h), segment=250.0)
    assert r.segments.size == 4 and r.start[0] == 0.0 and r.end[-1] == pytest.approx(1000.0)
    assert np.all(r.segments > 0)
    assert r.overall == pytest.approx(np.mean(r.segments), rel=0.05)
    with pytest.raises(ValueError):
        rectified_slope(np.zeros(3), DX)
    with pytest.raises(ValueError):
        rectified_slope([0.0, np.nan, 0.0] * 10, DX)
