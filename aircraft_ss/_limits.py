"""Size limits checked before anything is allocated: one cap, one message style.

A profile, a time grid or a frequency grid larger than :data:`MAX_SAMPLES`
is refused with a ``ValueError`` that names the argument responsible and the
size it would need, instead of exhausting the memory of the machine.

Time steps are checked against the fastest oscillatory mode of the system
they sample (:func:`check_step`): an error beyond the Nyquist limit, where
the sampled response is aliased, a warning where it is only approximate.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

__all__ = ["MAX_SAMPLES", "check_samples", "fastest_mode", "check_step"]

#: Largest number of samples of one grid (profile, time or frequency points):
#: 5e7, i.e. 400 MB for one float64 array, before the copies a computation makes.
MAX_SAMPLES = 50_000_000


def check_samples(n: float, what: str, cause: str, bytes_per_sample: float = 8.0) -> int:
    """``n`` as an int, or a ``ValueError`` naming ``cause`` if it exceeds :data:`MAX_SAMPLES`.

    Parameters
    ----------
    n : float
        The number of samples the request needs (may be huge or infinite).
    what : str
        What the samples are (``"runway profile samples"``).
    cause : str
        The arguments that set the size, with their values
        (``"spacing = 1e-07 m over length = 100 m"``).
    bytes_per_sample : float, optional
        Memory per sample of the largest array built (bytes), for the message.

    Returns
    -------
    int

    Examples
    --------
    >>> check_samples(1e3, "samples", "spacing = 0.1 m")
    1000
    >>> check_samples(1e9, "runway profile samples", "spacing = 1e-07 m over length = 100 m")
    Traceback (most recent call last):
    ...
    ValueError: spacing = 1e-07 m over length = 100 m would need 1e+09 runway profile samples (7.45 GiB); ...
    """
    if not math.isfinite(n) or n > MAX_SAMPLES:
        size = n * bytes_per_sample / 2 ** 30
        raise ValueError(
            f"{cause} would need {n:.3g} {what} ({size:.3g} GiB); the limit is "
            f"{MAX_SAMPLES:.0e} (aircraft_ss._limits.MAX_SAMPLES)")
    return int(n)


#: Time steps per period of the fastest oscillatory mode below which a result
#: is refused (the Nyquist limit: the mode is aliased) and below which a
#: warning says it is approximate.
STEPS_ERROR = 2.0
STEPS_WARNING = 10.0


def fastest_mode(A) -> float:
    """Largest imaginary part of the eigenvalues of ``A`` (rad/s); 0 without oscillation.

    Parameters
    ----------
    A : array_like, shape (n, n)
        A state matrix (1/s).

    Returns
    -------
    float
        rad/s.
    """
    A = np.asarray(A, dtype=float)
    if A.size == 0:
        return 0.0
    return float(np.max(np.abs(np.linalg.eigvals(A).imag), initial=0.0))


def fastest_mode_below(A, f_max: float) -> float:
    """Largest imaginary part (rad/s) of the eigenvalues of ``A`` up to ``f_max`` Hz; 0 if none.

    Parameters
    ----------
    A : array_like, shape (n, n)
        A state matrix (1/s).
    f_max : float
        The highest frequency counted (Hz).

    Returns
    -------
    float
        rad/s.

    Examples
    --------
    >>> A = np.diag([-1.0, -1.0, -1.0, -1.0]) + np.array(
    ...     [[0, 10.0, 0, 0], [-10.0, 0, 0, 0], [0, 0, 0, 1e4], [0, 0, -1e4, 0]])
    >>> round(fastest_mode_below(A, 100.0), 6)      # the 1.6 kHz pair is above 100 Hz
    10.0
    """
    return fastest_modes(A, f_max)[1]


def fastest_modes(A, f_max: float) -> tuple[float, float]:
    """:func:`fastest_mode` and :func:`fastest_mode_below` of ``A`` from one eigen-decomposition.

    Parameters
    ----------
    A : array_like, shape (n, n)
        A state matrix (1/s).
    f_max : float
        The highest frequency counted for the second (Hz).

    Returns
    -------
    tuple of float
        The fastest oscillatory mode, and the fastest up to ``f_max`` (rad/s).

    Examples
    --------
    >>> A = np.array([[-1.0, 10.0], [-10.0, -1.0]])
    >>> [round(w, 6) for w in fastest_modes(A, 1.0)]       # 1.6 Hz: above 1 Hz
    [10.0, 0.0]
    """
    A = np.asarray(A, dtype=float)
    if A.size == 0:
        return 0.0, 0.0
    im = np.abs(np.linalg.eigvals(A).imag)
    return (float(im.max(initial=0.0)),
            float(im[im <= 2 * np.pi * f_max * (1 + 1e-12)].max(initial=0.0)))


def check_step(dt: float, omega_max: float, what: str, stacklevel: int = 3,
               omega_watched: float | None = None) -> None:
    """Refuse a step that aliases the fastest mode; warn when it resolves it poorly.

    Parameters
    ----------
    dt : float
        The step (s).
    omega_max : float
        The fastest oscillatory mode (rad/s), e.g. :func:`fastest_mode`.
    what : str
        The argument that sets the step, for the message (``"t"``).
    stacklevel : int, optional
        For the warning.
    omega_watched : float, optional
        The fastest mode whose peaks the result must resolve (rad/s), for the
        warning only; default ``omega_max``. A ride-band result whose modes
        above the band were kept for their share of the error, stated with it,
        watches the band's modes only.

    Raises
    ------
    ValueError
        When ``dt`` exceeds half the period of the fastest mode (fewer than
        :data:`STEPS_ERROR` steps per period): the sampled response is aliased.

    Warns
    -----
    RuntimeWarning
        With fewer than :data:`STEPS_WARNING` steps per period: the peaks of
        that mode are missed between samples and metrics come out low.

    Examples
    --------
    >>> check_step(1e-3, 2 * np.pi * 37.0, "t")          # 27 steps per period: fine
    >>> check_step(0.5, 2 * np.pi * 37.0, "t")
    Traceback (most recent call last):
    ...
    ValueError: t: a step of 0.5 s is 0.054 of a period of the fastest mode (37 Hz, period 0.027 s): ...
    """
    if not omega_max > 0:
        return
    period = 2 * np.pi / omega_max
    per = period / dt
    advice = f"use a step of at most {period / 20:.3g} s (20 per period)"
    if per < STEPS_ERROR:
        raise ValueError(
            f"{what}: a step of {dt:.3g} s is {per:.2g} of a period of the fastest mode "
            f"({omega_max / (2 * np.pi):.3g} Hz, period {period:.3g} s): the response would be "
            f"aliased (meaningless); {advice}")
    watched = omega_max if omega_watched is None else min(omega_watched, omega_max)
    if not watched > 0:
        return
    per = 2 * np.pi / watched / dt
    if per < STEPS_WARNING:
        warnings.warn(
            f"{what}: only {per:.3g} steps per period of the fastest mode "
            f"({watched / (2 * np.pi):.3g} Hz): peaks are missed between samples and the "
            f"result is approximate; use a step of at most {2 * np.pi / watched / 20:.3g} s "
            "(20 per period)", RuntimeWarning, stacklevel=stacklevel)
