"""ISO 8608 classification: class limits at half and twice the class means, a synthetic profile
comes back in its class with w = 2, a profile of another waviness is fitted as such, and the
level scales with the square of the profile."""

import math

import numpy as np
import pytest

from aircraft_ss.excitation import profiles
from aircraft_ss.excitation.profiles import Profile
from aircraft_ss.roughness.iso8608fit import ISO8608Fit, classify, iso8608_class


def test_class_limits_are_half_and_twice_the_class_means():
    # ISO 8608: class means 16e-6 * 4^k m^3 (A..H), a factor 4 apart; limits at their geometric means
    for k, letter in enumerate("ABCDEFGH"):
        mean = 16e-6 * 4 ** k
        assert iso8608_class(mean) == letter
        if k:
            assert iso8608_class(0.5 * mean * 1.001) == letter
            assert iso8608_class(0.5 * mean * 0.999) == "ABCDEFGH"[k - 1]
    assert iso8608_class(1e-12) == "A" and iso8608_class(1.0) == "H"
    for bad in (0.0, -1.0, math.nan, "C"):
        with pytest.raises(ValueError, match="level"):
            iso8608_class(bad)


@pytest.mark.parametrize("letter, seed", [("B", 1), ("E", 2)])
def test_a_synthetic_class_profile_is_classified_back(letter, seed):
    fit = classify(profiles.iso8608(letter, 2000.0, seed=seed, spacing=0.05))
    assert isinstance(fit, ISO8608Fit)
    assert fit.roughness_class == letter
    assert fit.level == pytest.approx(profiles.iso8608_level(letter), rel=0.15)
    assert fit.waviness == pytest.approx(2.0, abs=0.1)


def test_another_waviness_is_fitted_and_the_level_scales_with_the_square():
    # random-phase harmonics with G_d(n) = G0 (n / n0)^-3 over the band, written here
    rng = np.random.default_rng(9)
    dx, N = 0.05, 40000
    x = np.arange(N) * dx
    k = np.arange(N // 2 + 1)
    n = k / (N * dx)
    keep = (n >= 0.011) & (n <= 2.83)
    G0, w = 64e-6, 3.0
    amp = np.zeros(k.size)
    amp[keep] = np.sqrt(2 * G0 * (n[keep] / 0.1) ** -w / (N * dx))     # sqrt(2 G dn) per harmonic
    spectrum = amp * N / 2 * np.exp(1j * rng.uniform(0, 2 * np.pi, k.size))
    h = np.fft.irfft(spectrum, n=N)                                     # sum of amp cos(2 pi n x + phi)
    fit = classify(Profile(x, h))
    assert fit.waviness == pytest.approx(w, abs=0.15)
    twice = classify(Profile(x, 2 * h))
    assert twice.level == pytest.approx(4 * fit.level, rel=1e-9)
    assert twice.waviness == pytest.approx(fit.waviness, abs=1e-9)


def test_a_profile_too_short_is_refused():
    with pytest.raises(ValueError):
        classify(Profile(np.arange(10) * 0.05, np.zeros(10)))
