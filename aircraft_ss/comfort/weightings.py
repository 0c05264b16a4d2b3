"""ISO 2631-1 frequency weightings (Wk, Wd, ...) and weighted, running r.m.s. signals."""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

import numpy as np

from .._checks import positive, time_grid

__all__ = ['weighting_sections', 'WEIGHTINGS', 'weighting', 'band_of_max_sensitivity', 'weighted_response',
           'running_rms']

# ---------------------------------------------------------------------------
# Frequency weightings (ISO 2631-1 Annex A, Table A.2; ISO 8041)
# ---------------------------------------------------------------------------

#: Parameters of the analytic weightings, frequencies in Hz. ``f5 = f6 = None``
#: means "no upward step" (the standard writes infinity). Band limiting is
#: second-order Butterworth for every weighting here (Q1 = Q2 = 1/sqrt(2)).
WEIGHTINGS: Mapping[str, Mapping[str, float | None]] = MappingProxyType({
    "Wk": MappingProxyType({"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5,
                            "Q4": 0.63, "f5": 2.37, "Q5": 0.91, "f6": 3.35,
                            "Q6": 0.91}),
    "Wd": MappingProxyType({"f1": 0.4, "f2": 100.0, "f3": 2.0, "f4": 2.0,
                            "Q4": 0.63, "f5": None, "Q5": None, "f6": None,
                            "Q6": None}),
})

# Health multiplying factor k of each weighting's direction (ISO 2631-1,
# 7.2.3: k = 1.4 for x and y with Wd, 1.0 for z with Wk, seated person).
_HEALTH_K = {"Wk": 1.0, "Wd": 1.4}


def _canonical_name(name, argument="name"):
    """Return the canonical weighting name, or raise a ValueError."""
    if isinstance(name, str):
        for known in WEIGHTINGS:
            if name.strip().lower() == known.lower():
                return known
    raise ValueError(
        f"{argument}={name!r} is not a known weighting; "
        f"expected one of {sorted(WEIGHTINGS)}")


def weighting_sections(name):
    """Second-order sections ``(num, den)`` of a weighting, in s (rad/s).

    Parameters
    ----------
    name : {"Wk", "Wd"}
        The ISO 2631-1 weighting.

    Returns
    -------
    list of (ndarray, ndarray)
        Numerator and denominator coefficients of each section, highest power
        of ``s`` (rad/s) first.

    The product of the sections is the weighting. Keeping the factors apart
    lets the frequency response and the partial fractions be computed
    without expanding the 8th-order polynomials.
    """
    p = WEIGHTINGS[name]
    w1, w2 = 2 * math.pi * p["f1"], 2 * math.pi * p["f2"]
    w3, w4, q4 = 2 * math.pi * p["f3"], 2 * math.pi * p["f4"], p["Q4"]
    r2 = math.sqrt(2.0)
    sections = [
        # high pass (band limiting): s^2 / (s^2 + sqrt2 w1 s + w1^2)
        ([1.0, 0.0, 0.0], [1.0, r2 * w1, w1 ** 2]),
        # low pass (band limiting): w2^2 / (s^2 + sqrt2 w2 s + w2^2)
        ([w2 ** 2], [1.0, r2 * w2, w2 ** 2]),
        # acceleration-velocity transition, times w4^2 / w4^2:
        # (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)
        ([w4 ** 2 / w3, w4 ** 2], [1.0, w4 / q4, w4 ** 2]),
    ]
    if p["f5"] is not None:
        w5, q5 = 2 * math.pi * p["f5"], p["Q5"]
        w6, q6 = 2 * math.pi * p["f6"], p["Q6"]
        # upward step: (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2);
        # gain (w5/w6)^2 at DC, 1 at high frequency
        sections.append(([1.0, w5 / q5, w5 ** 2], [1.0, w6 / q6, w6 ** 2]))
    return sections


def weighting(name="Wk"):
    r"""Frequency weighting of ISO 2631-1 as a transfer function.

    Parameters
    ----------
    name : {"Wk", "Wd"}
        ``"Wk"``: vertical (z) direction, seat surface, also used for
        comfort of a seated person; ``"Wd"``: horizontal (x, y) directions.
        Case is ignored.

    Returns
    -------
    W : control.TransferFunction
        Dimensionless weighting (input ``"a"``, acceleration in m/s^2;
        output ``"a_w"``, weighted acceleration in m/s^2), with ``s`` in
        rad/s; named after the weighting. Order 8 for ``Wk``, 6 for ``Wd``.

    Raises
    ------
    ValueError
        If ``name`` is not a known weighting.

    Notes
    -----
    ISO 2631-1 Annex A (identical to ISO 8041) defines, with
    :math:`\omega_i = 2 \pi f_i`,

    .. math::

        H_h &= \frac{s^2}{s^2 + \sqrt{2}\,\omega_1 s + \omega_1^2}, \qquad
        H_l = \frac{\omega_2^2}{s^2 + \sqrt{2}\,\omega_2 s + \omega_2^2},\\
        H_t &= \frac{1 + s/\omega_3}
                     {1 + s/(Q_4 \omega_4) + s^2/\omega_4^2}, \qquad
        H_s = \frac{s^2 + s\,\omega_5/Q_5 + \omega_5^2}
                    {s^2 + s\,\omega_6/Q_6 + \omega_6^2},

    and :math:`W = H_h H_l H_t H_s` (``Wd`` has no upward step
    :math:`H_s`). Parameters are in :data:`WEIGHTINGS`: ``Wk`` has
    f1 = 0.4, f2 = 100, f3 = f4 = 12.5, f5 = 2.37, f6 = 3.35 Hz,
    Q4 = 0.63, Q5 = Q6 = 0.91; ``Wd`` has f3 = f4 = 2 Hz, Q4 = 0.63.

    The upward step is written as the standard writes it, equivalently
    :math:`\frac{1 + s/(Q_5\omega_5) + s^2/\omega_5^2}
    {1 + s/(Q_6\omega_6) + s^2/\omega_6^2} (\omega_5/\omega_6)^2`:
    its gain is :math:`(f_5/f_6)^2 \approx 0.50` at low frequency and 1 at
    high frequency. That is what the standard's one-third-octave table
    shows (``Wk`` = 0.482 at 1 Hz, 1.054 at 6.3 Hz); normalising the step
    to unit gain at DC would double ``Wk`` above a few hertz.

    Examples
    --------
    >>> import numpy as np
    >>> W = weighting("Wk")
    >>> W.ninputs, W.noutputs, W.input_labels, W.output_labels
    (1, 1, ['a'], ['a_w'])
    >>> print(round(abs(W(2j * np.pi * 1.0)), 3))   # table: 0.482
    0.482
    """
    import control

    name = _canonical_name(name)
    W = control.tf(1.0, 1.0)
    for num, den in weighting_sections(name):
        W = W * control.tf(num, den)
    return control.tf(W.num[0][0], W.den[0][0], inputs="a", outputs="a_w",
                      name=name)


def _gain(name, f):
    """|W(j 2 pi f)| from the sections (no polynomial expansion)."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    h = np.ones_like(s)
    for num, den in weighting_sections(name):
        h = h * np.polyval(num, s) / np.polyval(den, s)
    return np.abs(h)


def band_of_max_sensitivity(name="Wk", level=1.0):
    r"""Frequency band where a weighting is at or above a level.

    Parameters
    ----------
    name : {"Wk", "Wd"}
        Weighting, see :func:`weighting`.
    level : float, optional
        Gain level (dimensionless, > 0); default 1.0, the weighting's
        nominal reference gain.

    Returns
    -------
    band : tuple of float
        ``(f_low, f_high)`` in Hz, with :math:`|W(j 2 \pi f)| \ge`
        ``level`` for ``f_low <= f <= f_high``.

    Raises
    ------
    ValueError
        If ``name`` is unknown, or ``level`` is not a positive number or is
        above the weighting's peak gain.

    Notes
    -----
    Both weightings here have a single maximum. The peak is found by
    bounded scalar minimisation of :math:`-|W|` over :math:`\log_{10} f`,
    and the two crossings :math:`|W(j 2 \pi f)| = \text{level}` by Brent's
    method on each side of the peak, between 1 mHz and 10 kHz.

    Examples
    --------
    >>> lo, hi = band_of_max_sensitivity("Wk")
    >>> print(f"{lo:.2f} Hz to {hi:.2f} Hz")
    4.31 Hz to 9.60 Hz
    """
    from scipy import optimize

    name = _canonical_name(name)
    level = positive("level", level, "(gain)")

    def gain_log(x):
        return float(_gain(name, 10.0 ** x))

    res = optimize.minimize_scalar(lambda x: -gain_log(x), bounds=(-1.0, 2.0),
                                   method="bounded",
                                   options={"xatol": 1e-10})
    x_peak, peak = float(res.x), -float(res.fun)
    if level > peak:
        raise ValueError(
            f"level={level} is above the peak gain {peak:.4f} of {name} "
            f"(at {10 ** x_peak:.3f} Hz)")
    if level == peak:
        return (10 ** x_peak, 10 ** x_peak)
    lo = optimize.brentq(lambda x: gain_log(x) - level, -3.0, x_peak,
                         xtol=1e-13)
    hi = optimize.brentq(lambda x: gain_log(x) - level, x_peak, 4.0,
                         xtol=1e-13)
    return (10.0 ** lo, 10.0 ** hi)


# ---------------------------------------------------------------------------
# Time-domain evaluation (ISO 2631-1, clauses 6.1 to 6.3)
# ---------------------------------------------------------------------------



def _check_signal(a, n, argument="a"):
    """Validate a real 1-D signal of length n."""
    a = np.asarray(a)
    if a.ndim != 1:
        raise ValueError(f"{argument} must be a 1-D signal (m/s^2), "
                         f"got shape {a.shape}")
    if np.iscomplexobj(a):
        raise ValueError(f"{argument} must be real")
    a = a.astype(float)
    if a.size != n:
        raise ValueError(f"{argument} has {a.size} samples but t has {n}; "
                         f"lengths must match")
    bad = ~np.isfinite(a)
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{argument}[{k}] = {a[k]} is not finite "
                         f"({int(bad.sum())} non-finite samples)")
    return a


def _poles_residues(name):
    """Partial fractions of a weighting: ``W(s) = d + sum r_i / (s - p_i)``.

    Computed section by section (no polynomial expansion); the poles of the
    different sections are distinct, so every pole is simple.
    """
    secs = weighting_sections(name)
    poles, residues = [], []
    d = 1.0
    for m, (num, den) in enumerate(secs):
        d *= num[0] / den[0] if len(num) == len(den) else 0.0
        dden = np.polyder(den)
        for pole in np.roots(den):
            r = np.polyval(num, pole) / np.polyval(dden, pole)
            for j, (num_j, den_j) in enumerate(secs):
                if j != m:
                    r *= np.polyval(num_j, pole) / np.polyval(den_j, pole)
            poles.append(pole)
            residues.append(r)
    return np.array(poles), np.array(residues), d


def _foh_filter(name, dt, a):
    """Response from rest of a weighting to the piecewise-linear input
    through the samples ``a`` (exact, mode by mode)."""
    from scipy import signal

    from ..algorithms.expint import foh_step

    poles, residues, d = _poles_residues(name)
    y = d * a
    # x[k+1] = e x[k] + beta0 u[k] + beta1 u[k+1], x[0] = 0: the step of fastresponse
    e, beta0, beta1 = foh_step(poles, dt)
    for r, ek, b0, b1 in zip(residues, e, beta0, beta1):
        x, _ = signal.lfilter([b1, b0], [1.0, -ek], a.astype(complex),
                              zi=np.array([-b1 * a[0]], dtype=complex))
        y = y + (r * x).real
    return y


def weighted_response(t, a, weighting="Wk"):
    r"""Frequency-weighted acceleration time history.

    Parameters
    ----------
    t : array_like
        Uniformly spaced, increasing sample times (s).
    a : array_like
        Acceleration at those times (m/s^2), same length as ``t``.
    weighting : {"Wk", "Wd"}, optional
        Weighting, see :func:`weighting`. Default ``"Wk"``.

    Returns
    -------
    response : control.TimeResponseData
        ``time`` (s), ``inputs`` (the signal ``"a"``, m/s^2) and
        ``outputs`` (the weighted signal ``"a_w"``, m/s^2), from rest.

    Raises
    ------
    ValueError
        For a non-uniform or non-increasing ``t``, fewer than 2 samples,
        non-finite samples, a length mismatch or an unknown weighting.

    Notes
    -----
    The result is the exact response, from rest at ``t[0]``, of
    :func:`weighting` to the signal interpolated linearly between samples
    (a first-order hold), the same as ``control.forced_response`` computes,
    but faster and without expanding the 8th-order polynomial: the
    weighting is split into partial fractions
    :math:`W(s) = \sum_i r_i/(s - p_i)` section by section, and each mode
    :math:`\dot x_i = p_i x_i + a` advances exactly over a step
    :math:`h`,

    .. math::

        x_i[k+1] = e^{p_i h} x_i[k] + (I_0 - I_1)\, a[k] + I_1\, a[k+1],
        \quad I_0 = \frac{e^{p_i h} - 1}{p_i}, \quad
        I_1 = \frac{e^{p_i h} - 1 - p_i h}{p_i^2 h},

    in ``scipy.signal.lfilter``; :math:`a_w = \mathrm{Re} \sum_i r_i x_i`.
    The only error is the interpolation of the samples: a sine of frequency
    f comes out with gain :math:`|W(j 2 \pi f)|\,
    \mathrm{sinc}^2(f h)`, low by about :math:`(\pi f h)^2 / 3`
    (0.08 % at 16 Hz sampled at 1024 Hz). The start from rest leaves a
    transient of the 0.4 Hz band-limiting high-pass, decaying as
    :math:`e^{-1.78 t}` (t in s).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 1e-3)
    >>> r = weighted_response(t, np.sin(2 * np.pi * 6.3 * t))
    >>> r.output_labels
    ['a_w']
    >>> steady = np.asarray(r.outputs)[t > 10]
    >>> print(round(float(np.max(np.abs(steady))), 3))   # |Wk(6.3 Hz)|
    1.054
    """
    import control

    name = _canonical_name(weighting, "weighting")
    t, dt = time_grid("t", t)
    a = _check_signal(a, t.size)
    y = _foh_filter(name, dt, a)
    return control.TimeResponseData(
        time=t, outputs=y, inputs=a, output_labels=["a_w"],
        input_labels=["a"], sysname=name, title=f"{name}-weighted response")


def _running_mean_square(t, x2, tau):
    """Mean of x2 over [t0 - tau, t0] for every sample t0 >= t[0] + tau."""
    cum = np.concatenate(
        [[0.0], np.cumsum(0.5 * (x2[1:] + x2[:-1]) * np.diff(t))])
    start = np.searchsorted(t, t[0] + tau * (1 - 1e-12))
    t0 = t[start:]
    # cumulative integral at t0 - tau, linear between samples
    lower = np.interp(t0 - tau, t, cum)
    return t0, np.maximum(cum[start:] - lower, 0.0) / tau


def running_rms(t, a_w, tau=1.0):
    r"""Running r.m.s. of a weighted signal (ISO 2631-1, eq. (4)).

    Parameters
    ----------
    t : array_like
        Uniformly spaced, increasing sample times (s).
    a_w : array_like
        Frequency-weighted acceleration (m/s^2), same length as ``t``.
    tau : float, optional
        Integration time (s), > 0 and not longer than the record; default
        1 s, the value ISO 2631-1 recommends for the MTVV.

    Returns
    -------
    rms : control.TimeResponseData
        ``time`` = the observation times :math:`t_0` (s), from
        ``t[0] + tau`` to the end (full windows only); ``outputs`` = the
        running r.m.s. ``"a_w_rms"`` (m/s^2).

    Raises
    ------
    ValueError
        For a bad time vector or signal, or ``tau`` not positive or longer
        than the record.

    Notes
    -----
    Linear integration (eq. (4) of ISO 2631-1):

    .. math::

        a_w(t_0) = \left[ \frac{1}{\tau}
                   \int_{t_0 - \tau}^{t_0} a_w^2(t)\, dt \right]^{1/2},

    with the integral by the trapezoidal rule on the samples (the
    cumulative integral is interpolated linearly when :math:`t_0 - \tau`
    falls between samples). The maximum over :math:`t_0` is the MTVV,
    eq. (5).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 5.0, 1e-3)
    >>> r = running_rms(t, 2.0 * np.sin(2 * np.pi * 5.0 * t))
    >>> print(round(float(r.outputs.max()), 4), round(float(r.time[0]), 3))
    1.4142 1.0
    """
    import control

    tau = positive("tau", tau, "s")
    t, _ = time_grid("t", t, minimum_duration=tau)
    x = _check_signal(a_w, t.size, "a_w")
    t0, ms = _running_mean_square(t, x * x, tau)
    return control.TimeResponseData(
        time=t0, outputs=np.sqrt(ms), output_labels=["a_w_rms"],
        issiso=True, title=f"running r.m.s., tau = {tau:g} s")
