"""IRI against two independent implementations: the golden car's frequency response
(closed form for a sinusoid) and a fine time-domain solve of the elevation-driven car."""

import numpy as np
import pytest
import scipy.integrate

from aircraft_ss.excitation import profiles as runway
from aircraft_ss.roughness.goldencar import (
    IRI_BASE,
    IRI_C,
    IRI_INITIAL_LENGTH,
    IRI_K1,
    IRI_K2,
    IRI_MU,
    IRI_SPEED,
    M_PER_KM_TO_IN_PER_MI,
    golden_car,
    iri,
    rectified_slope,
)

TOL = 5e-3    # the 0.5 %


def closed_form_sine(amplitude, wavelength):
    """Steady-state IRI (m/km) of y = a sin(2 pi x / lambda): mean |RS| = (2/pi) |H| a."""
    A, B = golden_car()
    w = 2 * np.pi * IRI_SPEED / wavelength
    H = np.array([0.0, 1.0, 0.0, -1.0]) @ np.linalg.solve(1j * w * np.eye(4) - A, B)   # y -> zs' - zu'
    smoothing = abs(np.sinc(IRI_BASE / wavelength))          # 250 mm moving average of a sinusoid
    return 1e3 * (2 / np.pi) * amplitude * smoothing * abs(H) / IRI_SPEED


def time_domain_iri(profile):
    """IRI (m/km) by solve_ivp of the elevation-driven car on the moving-averaged profile."""
    x, h = profile.distance - profile.distance[0], profile.height
    dx = profile.spacing
    k = max(1, int(round(IRI_BASE / dx)))
    b = k * dx
    Y = np.r_[0.0, np.cumsum((h[1:] + h[:-1]) / 2 * dx)]     # exact integral of the linear interpolant

    def integral(s):
        j = np.clip(int(s // dx), 0, x.size - 2)
        t = s - x[j]
        return Y[j] + h[j] * t + (h[j + 1] - h[j]) * t * t / (2 * dx)

    def smoothed(s):
        return (integral(s + b) - integral(s)) / b

    k1, k2, c, mu = IRI_K1, IRI_K2, IRI_C, IRI_MU
    V = IRI_SPEED

    def rhs(t, z):
        zs, vs, zu, vu, _ = z
        fs = k2 * (zs - zu) + c * (vs - vu)
        return [vs, -fs, vu, (fs - k1 * (zu - smoothed(V * t))) / mu, abs(vs - vu)]

    k11 = int(round(IRI_INITIAL_LENGTH / dx))
    slope = (h[k11] - h[0]) / (k11 * dx)
    T = (x[-1] - b) / V
    z0 = [smoothed(0.0), V * slope, smoothed(0.0), V * slope, 0.0]
    sol = scipy.integrate.solve_ivp(rhs, (0.0, T), z0, method="DOP853", rtol=1e-7, atol=1e-10,
                                    max_step=4 * dx / V)
    assert sol.success
    return 1e3 * sol.y[4, -1] / (V * T)


@pytest.mark.parametrize("wavelength", [1.0, 2.5, 6.25, 20.0])   # whole half-waves per 100 m
def test_sinusoid_against_the_frequency_response(wavelength):
    a = 0.004
    p = runway.sine(a, wavelength, 1500.0, spacing=0.025)
    r = iri(p, segment=100.0)
    steady = r.segments[4:-1]               # past the start transient, whole segments
    expected = closed_form_sine(a, wavelength)
    assert np.all(np.abs(steady / expected - 1) < TOL), (steady / expected - 1)


def test_sinusoid_scales_with_amplitude_and_in_per_mi():
    p1 = runway.sine(0.002, 5.0, 300.0, spacing=0.025)
    p2 = runway.sine(0.006, 5.0, 300.0, spacing=0.025)
    r1, r2 = iri(p1), iri(p2)
    assert r2.overall == pytest.approx(3 * r1.overall, rel=1e-12)
    assert r1.overall_in_per_mi == pytest.approx(r1.overall * 63360 / 1000, rel=1e-12)
    assert M_PER_KM_TO_IN_PER_MI == pytest.approx(1e-3 * 12 * 5280)


def test_step_against_a_time_domain_solve():
    p = runway.step(0.01, 40.0, total_length=160.0, spacing=0.025)
    ours, reference = iri(p, segment=1e4).overall, time_domain_iri(p)
    assert ours == pytest.approx(reference, rel=TOL)


def test_iso8608_class_c_against_a_time_domain_solve():
    p = runway.iso8608("C", 120.0, seed=3, spacing=0.025)
    ours, reference = iri(p, segment=1e4).overall, time_domain_iri(p)
    assert ours == pytest.approx(reference, rel=TOL)


def test_flat_and_inclined_profiles_have_zero_iri():
    x = np.arange(0, 200.0, 0.05)
    r = iri(runway.Profile(x, 0.01 * x))         # a constant grade is no roughness
    assert r.overall < 1e-9


def test_segments_average_to_the_overall():
    p = runway.iso8608("B", 1000.0, seed=5, spacing=0.05)
    r = iri(p, segment=100.0)
    assert r.segments.size == 10 and np.all(np.isfinite(r.segments))
    assert np.mean(r.segments) == pytest.approx(r.overall, rel=1e-3)
    assert [row["start_m"] for row in r.table()][:2] == [0.0, 100.0]


def test_sample_spacing_does_not_change_the_iri_much():
    fine = runway.iso8608("C", 400.0, seed=8, spacing=0.025)
    coarse = runway.Profile(fine.distance[::2], fine.height[::2])
    assert iri(coarse).overall == pytest.approx(iri(fine).overall, rel=0.02)


def test_bad_input():
    with pytest.raises(ValueError, match="segment"):
        iri(runway.sine(0.01, 5.0, 50.0), segment=0.0)
    with pytest.raises(ValueError, match="finite"):
        rectified_slope([0.0, np.nan, 0.0] * 10, 0.05)
    with pytest.raises(ValueError, match="moving-average"):
        rectified_slope(np.zeros(4), 0.05)
