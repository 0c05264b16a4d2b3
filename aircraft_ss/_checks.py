"""Checks of arguments, shared by the modules: one message style; one text-table layout.

Each returns the value (a float, or an array and its step) or raises a
``ValueError`` that names the argument, its unit and the value given.

This is the package's one shared internal module: every module may import
from it, and no module imports a private (``_``) name of another module.  A
validator that two modules need lives here; a helper of one concept is a
public function of the module that owns the concept.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def number(name: str, value, unit: str) -> float:
    """``value`` as a finite float; strings and booleans are refused.

    Parameters
    ----------
    name : str
        Argument name, for the message.
    value : object
        The value given.
    unit : str
        Its SI unit, for the message (``"m/s"``).

    Returns
    -------
    float

    Examples
    --------
    >>> number("height", 0.03, "m")
    0.03
    >>> number("height", "tall", "m")
    Traceback (most recent call last):
    ...
    ValueError: height must be a number (m), got 'tall'
    """
    if isinstance(value, (str, bytes, bool)):
        raise ValueError(f"{name} must be a number ({unit}), got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number ({unit}), got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite ({unit}), got {value!r}")
    return v


def positive(name: str, value, unit: str) -> float:
    """``value`` as a finite float > 0 (see :func:`number`).

    Examples
    --------
    >>> positive("speed", 10, "m/s")
    10.0
    >>> positive("speed", 0.0, "m/s")
    Traceback (most recent call last):
    ...
    ValueError: speed must be finite and > 0 m/s, got 0.0
    """
    try:
        v = number(name, value, unit)
    except ValueError as exc:
        if "must be finite" not in str(exc):
            raise
        v = math.nan
    if not v > 0:
        raise ValueError(f"{name} must be finite and > 0 {unit}, got {value!r}")
    return v


def non_negative(name: str, value, unit: str) -> float:
    """``value`` as a finite float >= 0 (see :func:`number`).

    Parameters
    ----------
    name : str
        Argument name, for the message.
    value : object
        The value given.
    unit : str
        Its SI unit, for the message.

    Returns
    -------
    float

    Examples
    --------
    >>> non_negative("c_sky", 0, "N*s/m")
    0.0
    >>> non_negative("c_sky", -1.0, "N*s/m")
    Traceback (most recent call last):
    ...
    ValueError: c_sky must be finite and >= 0 N*s/m, got -1.0
    """
    v = number(name, value, unit)
    if not v >= 0:
        raise ValueError(f"{name} must be finite and >= 0 {unit}, got {value!r}")
    return v


def check_speed(value, name: str = "speed") -> float:
    """A speed: a finite float > 0 (m/s), see :func:`positive`.

    Parameters
    ----------
    value : object
        The value given (m/s).
    name : str, optional
        Argument name, for the message (``"speeds[3]"``).

    Returns
    -------
    float
        The speed (m/s).

    Examples
    --------
    >>> check_speed(10)
    10.0
    """
    return positive(name, value, "m/s")


#: Relative size of the smallest mass-normalised eigenvalue of K (the
#: smallest omega^2 over the largest) at or below which K counts as singular:
#: the model has a free body.
SINGULAR_K = 1e-10


def singular_stiffness(w2):
    """Whether mass-normalised eigenvalues of K mark a singular K (a free body).

    Parameters
    ----------
    w2 : array_like, shape (..., n)
        Eigenvalues ``omega^2`` (rad^2/s^2) of ``(K, M)``, ascending along
        the last axis.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        True where the smallest is at most :data:`SINGULAR_K` times the
        largest in magnitude, or any is not finite.

    Examples
    --------
    >>> bool(singular_stiffness([0.0, 4.0])), bool(singular_stiffness([1.0, 4.0]))
    (True, False)
    """
    w2 = np.asarray(w2, dtype=float)
    with np.errstate(invalid="ignore"):
        return ~np.isfinite(w2).all(axis=-1) | (
            w2[..., 0] <= SINGULAR_K * np.maximum(np.abs(w2[..., -1]), 1e-300))


def frequencies(omega, name: str = "omega", non_negative: bool = False) -> np.ndarray:
    """Real, finite angular frequencies (rad/s) as a sorted 1-D array.

    Parameters
    ----------
    omega : float or array_like
        One frequency or a 1-D array of them (rad/s).
    name : str, optional
        Argument name, for the message.
    non_negative : bool, optional
        Also refuse negative frequencies (default False: a negative one is
        the conjugate side, which a frequency response may evaluate).

    Returns
    -------
    ndarray, shape (F,)
        The frequencies (rad/s), ascending.

    Examples
    --------
    >>> frequencies([3.0, 1.0])
    array([1., 3.])
    >>> frequencies(-1.0, non_negative=True)
    Traceback (most recent call last):
    ...
    ValueError: omega must be >= 0 rad/s; got -1.0
    """
    if np.iscomplexobj(omega):
        raise ValueError(f"{name}: frequencies must be real (rad/s)")
    try:
        w = np.array(omega, dtype=float, ndmin=1)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: must be a real scalar or 1-D array of frequencies in rad/s") from None
    if w.ndim != 1:
        raise ValueError(f"{name}: must be a scalar or 1-D array, got shape {w.shape}")
    if w.size == 0:
        raise ValueError(f"{name}: needs at least one frequency")
    if not np.all(np.isfinite(w)):
        raise ValueError(f"{name}: frequencies must be finite")
    w = np.sort(w)
    if non_negative and w[0] < 0:
        raise ValueError(f"{name} must be >= 0 rad/s; got {w[0]}")
    return w


#: Relative tolerance on the uniformity of a sampling grid (times, distances).
UNIFORM_RTOL = 1e-6


def uniform_grid(name: str, values, unit: str, hint: str = ""):
    """A 1-D, finite, strictly increasing and uniformly spaced grid, and its step.

    Parameters
    ----------
    name : str
        Argument name, for the message (``"t"``, ``"distance"``).
    values : array_like
        The grid.
    unit : str
        Its SI unit (``"s"``, ``"m"``).
    hint : str, optional
        Appended to the message of a non-uniform grid (how to resample).

    Returns
    -------
    grid : ndarray, shape (N,)
        The values as floats.
    step : float
        The mean step ``(grid[-1] - grid[0]) / (N - 1)``, in ``unit``; every
        step equals it to :data:`UNIFORM_RTOL`.

    Examples
    --------
    >>> uniform_grid("t", [0.0, 0.5, 1.0], "s")[1]
    0.5
    >>> uniform_grid("t", [0.0, 0.5, 1.5], "s")
    Traceback (most recent call last):
    ...
    ValueError: t must be uniformly spaced (mean step 0.75 s, step 0 is 0.5 s)
    """
    if np.iscomplexobj(values):
        raise ValueError(f"{name} must be real ({unit})")
    try:
        x = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a 1-D array of numbers ({unit})") from None
    if x.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array ({unit}), got shape {x.shape}")
    if x.size < 2:
        raise ValueError(f"{name} needs at least 2 samples, got {x.size}")
    bad = np.flatnonzero(~np.isfinite(x))
    if bad.size:
        raise ValueError(f"{name}[{bad[0]}] = {x[bad[0]]} is not finite")
    steps = np.diff(x)
    if np.any(steps <= 0):
        raise ValueError(f"{name} must be strictly increasing; step {int(np.argmax(steps <= 0))} "
                         f"(from {name}[{int(np.argmax(steps <= 0))}]) is not")
    step = (x[-1] - x[0]) / (x.size - 1)
    worst = int(np.argmax(np.abs(steps - step)))
    if abs(steps[worst] - step) > UNIFORM_RTOL * step:
        raise ValueError(f"{name} must be uniformly spaced (mean step {step:g} {unit}, step {worst} "
                         f"is {steps[worst]:g} {unit})" + (f"; {hint}" if hint else ""))
    return x, float(step)


def flag(name: str, value) -> bool:
    """``value`` as a bool; only ``True``/``False`` (and numpy booleans) are accepted.

    A truthy string such as ``"no"`` would otherwise act as True.

    Examples
    --------
    >>> flag("damping", False)
    False
    >>> flag("damping", "no")
    Traceback (most recent call last):
    ...
    ValueError: damping must be True or False, got 'no'
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"{name} must be True or False, got {value!r}")


def text(name: str, value, allow_none: bool = True) -> str | None:
    """``value`` as a non-empty string (or None when allowed).

    Examples
    --------
    >>> text("name", 5)
    Traceback (most recent call last):
    ...
    ValueError: name must be a non-empty string, got 5
    """
    if value is None and allow_none:
        return None
    if not isinstance(value, str) or not value:
        raise ValueError(f"name must be a non-empty string, got {value!r}".replace("name", name, 1))
    return value
def time_grid(name: str, t, hint: str = "", minimum_duration: float = 0.0):
    """A uniform time grid (s), its step, and at least ``minimum_duration`` long.

    Parameters
    ----------
    name : str
        Argument name, for the message (``"t"``).
    t : array_like, shape (N,) or (1, N)
        The times (s); a single row is taken as a 1-D grid.
    hint : str, optional
        Appended to the message of a non-uniform grid (how to resample).
    minimum_duration : float, optional
        Shortest span ``t[-1] - t[0]`` accepted (s), default 0.

    Returns
    -------
    t : ndarray, shape (N,)
        The times (s).
    step : float
        The time step (s), see :func:`uniform_grid`.

    Examples
    --------
    >>> time_grid("t", [0.0, 0.5, 1.0])[1]
    0.5
    >>> time_grid("t", [0.0, 0.5, 1.0], minimum_duration=2.0)
    Traceback (most recent call last):
    ...
    ValueError: t spans 1 s, shorter than the 2 s the evaluation needs
    """
    if not np.iscomplexobj(t):
        t = np.asarray(t)
        if t.ndim == 2 and t.shape[0] == 1:
            t = t[0]
    t, step = uniform_grid(name, t, "s", hint)
    span = t[-1] - t[0]
    if span < minimum_duration * (1 - 1e-12):
        raise ValueError(f"{name} spans {span:.6g} s, shorter than the {minimum_duration:g} s "
                         f"the evaluation needs")
    return t, step


def identifier(name: str, value) -> str:
    """``value`` as an identifier-like string (a design or system name).

    Examples
    --------
    >>> identifier("name", "lqr")
    'lqr'
    >>> identifier("name", "my design")
    Traceback (most recent call last):
    ...
    ValueError: name: must be an identifier-like string, got 'my design'
    """
    if not isinstance(value, str) or not value.isidentifier():
        raise ValueError(f"{name}: must be an identifier-like string, got {value!r}")
    return value


def regular_file_text(path, what: str = "a profile", error=ValueError) -> str:
    """The UTF-8 text of a regular file; FIFOs, devices and directories refused without reading.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    what : str, optional
        What the file must hold, for the message (``"a profile"``).
    error : type, optional
        Exception class of the refusals; default ``ValueError``.

    Returns
    -------
    str
        The text (a leading byte-order mark dropped).

    Raises
    ------
    error
        Naming the file: not a regular file (opened without blocking and
        checked on the open descriptor, so ``/dev/zero`` or a FIFO is never
        read), missing, or not UTF-8.

    Examples
    --------
    >>> regular_file_text("/dev/zero")
    Traceback (most recent call last):
    ...
    ValueError: /dev/zero: is a device; a profile must be a regular file
    """
    import os
    import stat

    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        fd = os.open(path, flags)
    except IsADirectoryError:
        raise error(f"{path}: is a directory; {what} must be a regular file") from None
    except OSError as exc:
        raise error(f"{path}: {exc.strerror or exc}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = ("a FIFO" if stat.S_ISFIFO(st.st_mode) else "a directory" if stat.S_ISDIR(st.st_mode)
                    else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
                    else "not a regular file")
            raise error(f"{path}: is {kind}; {what} must be a regular file")
        chunks = []
        while chunk := os.read(fd, 1 << 20):
            chunks.append(chunk)
    finally:
        os.close(fd)
    data = b"".join(chunks)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not UTF-8 text (byte {exc.start}: {data[exc.start:exc.start + 1]!r}); "
                    f"save it as UTF-8") from None


def text_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A plain-text table: right-aligned columns under a header and a rule.

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequence of str
        The cells, row by row (one per column; already formatted, with units
        in the titles).

    Returns
    -------
    str
        The lines of the table joined by newlines.

    Examples
    --------
    >>> print(text_table(("mode", "f (Hz)"), [("1", "1.25")]))
    mode  f (Hz)
    ------------
       1    1.25
    """
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    line = "  ".join(str(h).rjust(w) for h, w in zip(header, widths))
    out = [line, "-" * len(line)]
    out += ["  ".join(str(c).rjust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(out)


def suggest(name, known) -> str:
    """A ``"; did you mean 'x'?"`` hint from the known names closest to ``name`` ("" if none).

    Parameters
    ----------
    name : str
        The name given.
    known : iterable of str
        The names there are.

    Returns
    -------
    str
        The hint, to append to a message.

    Examples
    --------
    >>> suggest("pelvs", ["y_p", "pelvis", "torso"])
    "; did you mean 'pelvis'?"
    >>> suggest("zzz", ["pelvis"])
    ''
    """
    import difflib

    if not isinstance(name, str):
        return ""
    close = difflib.get_close_matches(name, [str(k) for k in known], n=2, cutoff=0.6)
    if not close:
        return ""
    return "; did you mean " + " or ".join(repr(c) for c in close) + "?"
