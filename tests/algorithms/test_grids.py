"""The default frequency grid: log spacing, end points, units, refusals."""

import numpy as np
import pytest

from aircraft_ss.algorithms.grids import RIDE_BAND_HZ, frequency_grid, hz_grid, omega_grid


def test_grid_is_rad_per_second_with_the_band_ends_exactly():
    w = omega_grid(0.5, 20.0, 41)
    assert w.shape == (41,)
    assert w[0] == pytest.approx(2 * np.pi * 0.5, rel=1e-14)
    assert w[-1] == pytest.approx(2 * np.pi * 20.0, rel=1e-14)


def test_grid_is_geometric_constant_ratio():
    w = omega_grid(0.1, 100.0, 31)                # three decades in 30 steps: 10 per decade
    ratio = w[1:] / w[:-1]
    np.testing.assert_allclose(ratio, 10 ** 0.1, rtol=1e-12)


def test_default_grid_covers_the_ride_band():
    w = omega_grid()
    f = w / (2 * np.pi)
    assert np.all(np.diff(f) > 0) and len(f) == 1000
    assert f[0] <= RIDE_BAND_HZ[0] and f[-1] >= RIDE_BAND_HZ[1]
    assert 0 < RIDE_BAND_HZ[0] < RIDE_BAND_HZ[1]


@pytest.mark.parametrize("args", [(0.0, 1.0), (-1.0, 1.0), (2.0, 1.0), (1.0, 1.0), (1.0, np.inf),
                                  (np.nan, 1.0)])
def test_bad_band_refused(args):
    with pytest.raises(ValueError, match="0 < f_min < f_max"):
        omega_grid(*args)


@pytest.mark.parametrize("n", [1, 0, 2.5, True])
def test_bad_count_refused(n):
    with pytest.raises(ValueError, match="integer >= 2"):
        omega_grid(1.0, 2.0, n)


def test_hz_grid_is_the_omega_grid_over_two_pi():
    np.testing.assert_allclose(2 * np.pi * hz_grid(0.3, 30.0, 50), omega_grid(0.3, 30.0, 50), rtol=1e-15)
    assert hz_grid()[0] == pytest.approx(0.1, rel=1e-14) and hz_grid()[-1] == pytest.approx(100.0, rel=1e-14)
    with pytest.raises(ValueError, match="hz_grid: need 0 < f_min < f_max"):
        hz_grid(2.0, 1.0)


def test_the_old_name_is_a_deprecated_alias_of_the_rad_per_second_grid():
    with pytest.warns(DeprecationWarning, match="frequency_grid is deprecated, use .*omega_grid"):
        w = frequency_grid(1.0, 10.0, 5)
    np.testing.assert_array_equal(w, omega_grid(1.0, 10.0, 5))
