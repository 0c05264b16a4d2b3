"""Frequency grids and the ride band (Hz) used across the package."""

from __future__ import annotations

import math

import numpy as np

from .._deprecation import warn_deprecated

__all__ = ['RIDE_BAND_HZ', 'hz_grid', 'omega_grid', 'frequency_grid']

#: The ride band (Hz) a pole-zero map zooms on by default.
RIDE_BAND_HZ = (0.1, 40.0)


def _band(func: str, f_min, f_max, n) -> tuple[float, float, int]:
    f_min, f_max = float(f_min), float(f_max)
    if not (math.isfinite(f_min) and math.isfinite(f_max) and 0 < f_min < f_max):
        raise ValueError(f"{func}: need 0 < f_min < f_max (Hz), got {f_min!r}, {f_max!r}")
    if isinstance(n, bool) or int(n) != n or n < 2:
        raise ValueError(f"{func}: n must be an integer >= 2, got {n!r}")
    return f_min, f_max, int(n)


def hz_grid(f_min: float = 0.1, f_max: float = 100.0, n: int = 1000) -> np.ndarray:
    """The package's default frequency grid in Hz: ``n`` log-spaced points, Hz in, Hz out.

    Parameters
    ----------
    f_min, f_max : float, optional
        Band (Hz), ``0 < f_min < f_max``; default 0.1-100 Hz.
    n : int, optional
        Number of points (>= 2), default 1000.

    Returns
    -------
    ndarray
        Frequencies (Hz), increasing, for tables and plot axes.

    Examples
    --------
    >>> [round(float(f), 6) for f in hz_grid(1.0, 10.0, 3)]
    [1.0, 3.162278, 10.0]
    """
    f_min, f_max, n = _band("hz_grid", f_min, f_max, n)
    return np.geomspace(f_min, f_max, n)


def omega_grid(f_min: float = 0.1, f_max: float = 100.0, n: int = 1000) -> np.ndarray:
    """The package's default frequency grid as angular frequencies: band in Hz, rad/s out.

    Parameters
    ----------
    f_min, f_max : float, optional
        Band (Hz), ``0 < f_min < f_max``; default 0.1-100 Hz.
    n : int, optional
        Number of points (>= 2), default 1000.

    Returns
    -------
    ndarray
        Angular frequencies ``omega`` (rad/s), increasing, for python-control
        calls: ``2 pi hz_grid(f_min, f_max, n)``.

    Examples
    --------
    >>> w = omega_grid(1.0, 10.0, 3)
    >>> [round(float(x / (2 * np.pi)), 6) for x in w]
    [1.0, 3.162278, 10.0]
    """
    f_min, f_max, n = _band("omega_grid", f_min, f_max, n)
    return 2 * np.pi * np.geomspace(f_min, f_max, n)


def frequency_grid(f_min: float = 0.1, f_max: float = 100.0, n: int = 1000) -> np.ndarray:
    """Deprecated name of :func:`omega_grid` (it takes Hz and returns rad/s).

    Parameters
    ----------
    f_min, f_max : float, optional
        Band (Hz); default 0.1-100 Hz.
    n : int, optional
        Number of points (>= 2), default 1000.

    Returns
    -------
    ndarray
        Angular frequencies (rad/s), as :func:`omega_grid`.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     w = frequency_grid(1.0, 10.0, 3)
    >>> bool(np.all(w == omega_grid(1.0, 10.0, 3)))
    True
    """
    warn_deprecated("aircraft_ss.algorithms.grids.frequency_grid",
                    "aircraft_ss.algorithms.grids.omega_grid (band in Hz, rad/s out) or hz_grid "
                    "(Hz in, Hz out)", stacklevel=3)
    return omega_grid(f_min, f_max, n)
