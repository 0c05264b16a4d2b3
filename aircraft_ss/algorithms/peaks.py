"""Peaks of frequency responses, refined by a parabola through the three samples around each."""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import scipy.signal

from .._checks import number
from ..results import Result

__all__ = ['Peak', 'find_peaks', 'largest_peak', 'parabola_vertex']


@dataclass(frozen=True)
class Peak(Result):
    """A resonance peak of a transmissibility.

    Attributes
    ----------
    frequency_hz : float
        Frequency of the peak (Hz).
    gain : float
        Magnitude at the peak (units of the transmissibility).
    """

    frequency_hz: float
    gain: float

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return f"{self.frequency_hz:.3f} Hz: {self.gain:.4g}"


def parabola_vertex(x0, x1, x2, y0, y1, y2):
    """Vertex of the parabola through three points around a sampled maximum.

    Parameters
    ----------
    x0, x1, x2 : array_like
        Abscissae, ``x0 < x1 < x2`` (any unit; log frequency here).
    y0, y1, y2 : array_like
        Ordinates, ``y1`` the sampled maximum (log gain here).

    Returns
    -------
    xv, yv : ndarray
        The vertex, clipped to ``[x0, x2]``; ``(x1, y1)`` where the parabola
        is not concave.

    Examples
    --------
    >>> xv, yv = parabola_vertex(0.0, 1.0, 2.0, 0.0, 1.0, 0.0)
    >>> float(xv), float(yv)
    (1.0, 1.0)
    """
    x0, x1, x2, y0, y1, y2 = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                                   for v in (x0, x1, x2, y0, y1, y2)))
    h1, h2 = x1 - x0, x2 - x1
    s1, s2 = (y1 - y0) / h1, (y2 - y1) / h2
    a = (s2 - s1) / (h1 + h2)                    # y = a u^2 + b u + y1, u = x - x1
    b = s1 + a * h1
    concave = a < 0
    u = np.where(concave, -b / (2 * np.where(concave, a, -1.0)), 0.0)
    u = np.clip(u, -h1, h2)
    return x1 + u, y1 + b * u + a * u * u


def find_peaks(response: control.FrequencyResponseData, prominence=1.05, min_fraction=0.1) -> tuple:
    """Resonance peaks of a SISO frequency response.

    Parameters
    ----------
    response : control.FrequencyResponseData
        SISO response on increasing frequencies (rad/s).
    prominence : float, optional
        Least ratio of a peak to the higher of the two valleys around it
        (dimensionless, > 1); default 1.05.
    min_fraction : float, optional
        Keep only peaks at least this fraction of the largest peak; default 0.1.

    Returns
    -------
    tuple of Peak
        In order of frequency.

    Notes
    -----
    Local maxima of ``log|H|`` on the grid (``scipy.signal.find_peaks``),
    refined by the parabola through the maximum and its two neighbours in
    ``(log w, log|H|)``: for ``y_{-1}, y_0, y_1`` at log steps ``-h_1, 0, h_2``
    the vertex of the interpolating parabola gives the frequency and gain.

    Examples
    --------
    >>> import numpy as np, control
    >>> from aircraft_ss.algorithms.peaks import find_peaks
    >>> wn, zeta = 2 * np.pi * 5.0, 0.05
    >>> osc = control.tf([wn**2], [1, 2 * zeta * wn, wn**2])
    >>> peak, = find_peaks(control.frequency_response(osc, np.linspace(1, 100, 500)))
    >>> print(f"{peak.frequency_hz:.3f} Hz, gain {peak.gain:.3f}")   # sqrt(1-2 zeta^2) fn, 1/(2 zeta sqrt(1-zeta^2))
    4.987 Hz, gain 10.013
    """
    if not isinstance(response, control.FrequencyResponseData):
        raise ValueError(f"response must be a control.FrequencyResponseData, got {type(response).__name__}")
    if response.ninputs != 1 or response.noutputs != 1:
        raise ValueError(f"response must be SISO, got {response.noutputs} outputs x {response.ninputs} inputs")
    if not number("prominence", prominence, "-") > 1:
        raise ValueError(f"prominence must be > 1, got {prominence!r}")
    if not 0 <= number("min_fraction", min_fraction, "-") <= 1:
        raise ValueError(f"min_fraction must be in [0, 1], got {min_fraction!r}")
    w = np.asarray(response.omega, dtype=float)
    mag = np.abs(np.asarray(response.complex).reshape(-1))
    ok = (w > 0) & np.isfinite(mag) & (mag > 0)
    w, mag = w[ok], mag[ok]
    lm = np.log(mag)
    idx, _ = scipy.signal.find_peaks(lm, prominence=np.log(prominence))
    fv, gv = _refine(w / (2 * np.pi), mag[None, :], np.zeros(idx.size, dtype=int), idx)
    peaks = [Peak(float(f), float(g)) for f, g in zip(fv, gv)]
    if peaks and min_fraction > 0:
        top = max(p.gain for p in peaks)
        peaks = [p for p in peaks if p.gain >= min_fraction * top]
    return tuple(peaks)


def _refine(f, gain, rows, idx):
    """Peaks at interior grid points ``gain[rows, idx]`` refined in (log f, log gain)."""
    x, y = np.log(f), np.log(gain)
    xv, yv = parabola_vertex(x[idx - 1], x[idx], x[idx + 1],
                             y[rows, idx - 1], y[rows, idx], y[rows, idx + 1])
    return np.exp(xv), np.exp(yv)


def largest_peak(f, magnitude):
    """The largest value of each row of sampled gains, refined between the grid points.

    The one peak refinement of the package (:func:`find_peaks` uses it for
    every local maximum).

    Parameters
    ----------
    f : array_like, shape (F,)
        Increasing positive frequencies (Hz), F >= 3.
    magnitude : array_like, shape (F,) or (N, F)
        Positive magnitudes at ``f`` (any unit), one row per curve.

    Returns
    -------
    frequency : ndarray, shape (N,)
        Frequency of each row's peak (Hz).
    peak : ndarray, shape (N,)
        Its magnitude (unit of ``magnitude``).

    Notes
    -----
    The grid maximum, refined by the vertex of the parabola through it and
    its two neighbours in ``(log f, log gain)`` (:func:`parabola_vertex`); a
    maximum at either end of the grid is returned as it is.

    Examples
    --------
    >>> import numpy as np
    >>> f = np.geomspace(1.0, 10.0, 201)               # zeta = 0.1 oscillator, fn = 4 Hz
    >>> fp, gp = largest_peak(f, 1.0 / np.abs(1 - (f / 4.0) ** 2 + 0.2j * f / 4.0))
    >>> print(f"{fp[0]:.3f} Hz, {gp[0]:.3f}")        # fn sqrt(1 - 2 zeta^2), 1 / (2 zeta sqrt(1 - zeta^2))
    3.960 Hz, 5.025
    """
    f = np.asarray(f, dtype=float)
    gain = np.atleast_2d(np.asarray(magnitude, dtype=float))
    i = np.argmax(gain, axis=1)
    rows = np.arange(gain.shape[0])
    peak_f, peak_g = f[i].copy(), gain[rows, i].copy()
    inner = (i > 0) & (i < f.size - 1)
    peak_f[inner], peak_g[inner] = _refine(f, gain, rows[inner], i[inner])
    return peak_f, peak_g
