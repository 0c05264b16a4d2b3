"""Frequency grids and the ride band (Hz) used across the package."""

from __future__ import annotations

import math

import numpy as np

__all__ = ['RIDE_BAND_HZ', 'frequency_grid']

#: The ride band (Hz) a pole-zero map zooms on by default.
RIDE_BAND_HZ = (0.1, 40.0)


def frequency_grid(f_min: float = 0.1, f_max: float = 100.0, n: int = 1000) -> np.ndarray:
    """The package's default frequency grid: ``n`` log-spaced points.

    Parameters
    ----------
    f_min, f_max : float, optional
        Band (Hz), ``0 < f_min < f_max``; default 0.1-100 Hz.
    n : int, optional
        Number of points (>= 2), default 1000.

    Returns
    -------
    ndarray
        Angular frequencies (rad/s), increasing, for python-control calls.

    Examples
    --------
    >>> w = frequency_grid(1.0, 10.0, 3)
    >>> [round(float(x / (2 * np.pi)), 6) for x in w]
    [1.0, 3.162278, 10.0]
    """
    f_min, f_max = float(f_min), float(f_max)
    if not (math.isfinite(f_min) and math.isfinite(f_max) and 0 < f_min < f_max):
        raise ValueError(f"frequency_grid: need 0 < f_min < f_max (Hz), got {f_min!r}, {f_max!r}")
    if isinstance(n, bool) or int(n) != n or n < 2:
        raise ValueError(f"frequency_grid: n must be an integer >= 2, got {n!r}")
    return 2 * np.pi * np.geomspace(f_min, f_max, int(n))
