"""Runway height profiles: discrete bumps, ISO 8608 random roughness, measured data.

A :class:`Profile` is the runway height (m, up positive) sampled at uniformly
spaced distances (m) along one track. The constructors build the usual test
features (1-cosine bump, step, ramp, sine wave), random roughness with the
displacement spectrum of an ISO 8608 road/runway class, and measured profiles
read from a two-column CSV file. :func:`aircraft_ss.excitation.taxi` rolls the
aircraft over a profile.

Every generated profile starts at zero height at distance 0, so it joins the
flat runway (height 0) the aircraft is at rest on before the profile.
"""

from __future__ import annotations

import math
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._checks import UNIFORM_RTOL, number, positive, regular_file_text, uniform_grid
from .._limits import check_samples
from ..results import Result

__all__ = [
    "DEFAULT_SPACING",
    "ISO8608_BAND",
    "ISO8608_CLASSES",
    "ISO8608_N0",
    "Profile",
    "from_csv",
    "iso8608",
    "iso8608_level",
    "iso8608_psd",
    "one_minus_cosine",
    "ramp",
    "sine",
    "step",
]

#: Default sample spacing of generated profiles (m).
DEFAULT_SPACING = 0.05

#: Reference spatial frequency of ISO 8608 (cycle/m).
ISO8608_N0 = 0.1

#: Class mean of the displacement PSD at ``n0`` (m^3) for ISO 8608 classes A..H:
#: ``16 * 4**k * 1e-6`` for the k-th class.
ISO8608_CLASSES = {c: 16e-6 * 4.0 ** k for k, c in enumerate("ABCDEFGH")}

#: Spatial-frequency band of ISO 8608 classification (cycle/m).
ISO8608_BAND = (0.011, 2.83)



@dataclass(frozen=True, eq=False)
class Profile(Result):
    """A runway height profile along one track, uniformly sampled.

    Parameters
    ----------
    distance : array_like, shape (N,)
        Distances along the runway (m), strictly increasing and uniformly
        spaced (to 1e-6 of the step), ``N >= 2``.
    height : array_like, shape (N,)
        Runway height at each distance (m, up positive).
    name : str, optional
        A label for tables and plots.

    Attributes
    ----------
    spacing : float
        Sample spacing (m).
    length : float
        ``distance[-1] - distance[0]`` (m).

    Raises
    ------
    ValueError
        If the arrays are not 1-D of equal length, not finite, or the
        distances are not strictly increasing and uniform.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> bump = runway.one_minus_cosine(0.03, 2.0, start=1.0, total_length=4.0)
    >>> print(f"{bump.length:.1f} m, {bump.spacing:.2f} m, {bump.height_at(2.0):.3f} m")
    4.0 m, 0.05 m, 0.030 m
    """

    distance: np.ndarray
    height: np.ndarray
    name: str = "profile"

    def __post_init__(self):
        for key, unit in (("distance", "m"), ("height", "m")):
            raw = getattr(self, key)
            if isinstance(raw, (str, bytes)):
                raise ValueError(f"{key} must be an array of numbers ({unit}), got a string {raw!r}")
            if isinstance(raw, np.ndarray) and raw.dtype.kind in "iuf":
                continue                                   # numbers already
            flat = np.asarray(raw, dtype=object).ravel()
            for i, v in enumerate(flat):
                if isinstance(v, (str, bytes, bool, np.bool_)) or v is None:
                    raise ValueError(f"{key}[{i}] = {v!r} is not a number ({unit}); give numbers "
                                     f"in metres (a file is read by runway.from_csv)")
        d = np.array(self.distance, dtype=float)
        h = np.array(self.height, dtype=float)
        if d.ndim != 1 or h.ndim != 1:
            raise ValueError(f"distance and height must be 1-D, got shapes {d.shape} and {h.shape}")
        if d.size != h.size:
            raise ValueError(f"distance and height must have the same length, got {d.size} and {h.size}")
        if d.size < 2:
            raise ValueError(f"a profile needs at least 2 points, got {d.size}")
        if not np.all(np.isfinite(h)):
            raise ValueError(f"height must be finite; entry {int(np.flatnonzero(~np.isfinite(h))[0])} is not")
        d = uniform_grid("distance", d, "m",
                         "resample it, e.g. with runway.from_csv or numpy.interp")[0].copy()
        d.setflags(write=False)
        h.setflags(write=False)
        object.__setattr__(self, "distance", d)
        object.__setattr__(self, "height", h)

    @property
    def spacing(self) -> float:
        """Sample spacing (m)."""
        return float((self.distance[-1] - self.distance[0]) / (self.distance.size - 1))

    @property
    def length(self) -> float:
        """Length of the profile, ``distance[-1] - distance[0]`` (m)."""
        return float(self.distance[-1] - self.distance[0])

    def height_at(self, x) -> np.ndarray:
        """Height at distances ``x`` (m) measured along the runway, by linear interpolation.

        Parameters
        ----------
        x : float or array_like
            Distances (m), in the coordinates of :attr:`distance`.

        Returns
        -------
        ndarray
            Heights (m). Before the profile's first point the runway is flat at
            zero height; after its last point it is flat at the last height.

        Notes
        -----
        ``h(x) = h_k + (h_{k+1} - h_k) (x - d_k) / (d_{k+1} - d_k)`` for
        ``d_k <= x <= d_{k+1}``.
        """
        return np.interp(np.asarray(x, dtype=float), self.distance, self.height,
                         left=0.0, right=float(self.height[-1]))

    def rms(self) -> float:
        """Root-mean-square height about the mean.

        Returns
        -------
        float
            ``std(height)`` (m).
        """
        return float(np.std(self.height))

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"Profile {self.name!r}: {self.distance.size} points, "
                f"{self.distance[0]:g} to {self.distance[-1]:g} m every {self.spacing:g} m, "
                f"height {self.height.min():.4g} to {self.height.max():.4g} m (rms {self.rms():.3g} m)")


def profile_plot(result, *, ax=None, fig=None, **kwargs):
    """Plot height (mm) against distance (m).

    Parameters
    ----------
    result : Profile
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    **kwargs
        Passed to ``ax.plot``.

    Returns
    -------
    control.ControlPlot
        One axes: height (mm) against distance (m).
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    kwargs.setdefault("label", result.name)
    lines = ax.plot(result.distance, 1e3 * result.height, **kwargs)
    ax.set_xlabel("distance (m)")
    ax.set_ylabel("runway height (mm)")
    ax.grid(True)
    return control_plot([lines], [[ax]], ax.figure)


# ---------------------------------------------------------------------------
# constructors


def profile_grid(total_length: float, spacing: float) -> np.ndarray:
    """Distances of a uniformly sampled profile from 0 to ``total_length`` (m).

    Parameters
    ----------
    total_length : float
        Profile length (m).
    spacing : float
        Wanted sample spacing (m); the grid's is the nearest that divides the length.

    Returns
    -------
    ndarray
        The distances (m), first 0 and last ``total_length``.
    """
    n = check_samples(round(total_length / spacing) + 1, "runway profile samples",
                      f"spacing = {spacing:g} m over a length of {total_length:g} m") - 1
    if n < 1:
        raise ValueError(f"total_length ({total_length:g} m) must be at least one spacing ({spacing:g} m)")
    return np.arange(n + 1) * (total_length / n)


def _feature_extent(length, start, total_length, spacing):
    length = positive("length", length, "m")
    start = number("start", start, "m")
    if start < 0:
        raise ValueError(f"start must be >= 0 m, got {start!r}")
    spacing = positive("spacing", spacing, "m")
    end = start + length
    total = end if total_length is None else positive("total_length", total_length, "m")
    if total < end * (1 - 1e-12):
        raise ValueError(f"total_length ({total:g} m) is shorter than the feature, which ends at {end:g} m")
    return length, start, max(total, end), spacing


def one_minus_cosine(height, length, start=0.0, *, total_length=None, spacing=DEFAULT_SPACING,
                     name=None) -> Profile:
    """A 1-cosine bump (or dip, for negative height).

    Parameters
    ----------
    height : float
        Bump height (m); negative for a dip.
    length : float
        Bump length along the runway (m).
    start : float, optional
        Distance where the bump begins (m), default 0.
    total_length : float, optional
        Length of the profile (m), default ``start + length``.
    spacing : float, optional
        Sample spacing (m), default 0.05.
    name : str, optional
        Label (default describes the bump).

    Returns
    -------
    Profile

    Notes
    -----
    ``h(x) = H/2 (1 - cos(2 pi (x - x0) / L))`` for ``x0 <= x <= x0 + L``, else 0.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.one_minus_cosine(0.05, 10.0)
    >>> print(f"{p.height.max():.3f} m at {p.distance[p.height.argmax()]:.1f} m")
    0.050 m at 5.0 m
    """
    height = number("height", height, "m")
    length, start, total, spacing = _feature_extent(length, start, total_length, spacing)
    x = profile_grid(total, spacing)
    inside = (x >= start) & (x <= start + length)
    h = np.where(inside, 0.5 * height * (1 - np.cos(2 * np.pi * (x - start) / length)), 0.0)
    return Profile(x, h, name or f"1-cosine {1e3 * height:g} mm x {length:g} m")


def step(height, start, total_length=None, *, spacing=DEFAULT_SPACING, name=None) -> Profile:
    """A step of the runway height (a sampled step: linear over one spacing).

    Parameters
    ----------
    height : float
        Step height (m).
    start : float
        Distance of the step (m), >= 0.
    total_length : float, optional
        Length of the profile (m), > start; default ``start + spacing`` (the
        step and no run-out: taxi runs past it with ``extend=True``).
    spacing : float, optional
        Sample spacing (m), default 0.05.
    name : str, optional
        Label.

    Returns
    -------
    Profile

    Notes
    -----
    ``h(x) = H`` for ``x > x0`` and 0 for ``x <= x0``; sampled, the rise takes
    the one spacing after ``x0`` (rounded to the grid).

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.step(0.02, start=1.0, total_length=3.0)
    >>> print(p.height_at([0.5, 2.0, 10.0]))
    [0.   0.02 0.02]
    """
    height = number("height", height, "m")
    spacing = positive("spacing", spacing, "m")
    start = number("start", start, "m")
    if start < 0:
        raise ValueError(f"start must be >= 0 m, got {start!r}")
    if total_length is None:
        total_length = start + spacing
    total = positive("total_length", total_length, "m")
    if total <= start:
        raise ValueError(f"total_length ({total:g} m) must exceed start ({start:g} m)")
    x = profile_grid(total, spacing)
    h = np.where(x > start + 1e-9 * spacing, height, 0.0)
    return Profile(x, h, name or f"step {1e3 * height:g} mm")


def ramp(height, length, start=0.0, *, total_length=None, spacing=DEFAULT_SPACING, name=None) -> Profile:
    """A linear rise of the runway height, then flat.

    Parameters
    ----------
    height : float
        Total rise (m).
    length : float
        Length of the rise (m).
    start : float, optional
        Distance where the rise begins (m), default 0.
    total_length : float, optional
        Length of the profile (m), default ``start + length``.
    spacing : float, optional
        Sample spacing (m), default 0.05.
    name : str, optional
        Label.

    Returns
    -------
    Profile

    Notes
    -----
    ``h(x) = H min(max((x - x0) / L, 0), 1)``.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.ramp(0.1, 4.0, start=2.0, total_length=10.0)
    >>> print(p.height_at([1.0, 4.0, 8.0]))
    [0.   0.05 0.1 ]
    """
    height = number("height", height, "m")
    length, start, total, spacing = _feature_extent(length, start, total_length, spacing)
    x = profile_grid(total, spacing)
    h = height * np.clip((x - start) / length, 0.0, 1.0)
    return Profile(x, h, name or f"ramp {1e3 * height:g} mm over {length:g} m")


def sine(amplitude, wavelength, length, *, spacing=DEFAULT_SPACING, name=None) -> Profile:
    """A sinusoidal runway, starting at zero height.

    Parameters
    ----------
    amplitude : float
        Amplitude (m).
    wavelength : float
        Wavelength (m); a tyre rolling at speed V sees the frequency V / wavelength (Hz).
    length : float
        Length of the profile (m).
    spacing : float, optional
        Sample spacing (m), default 0.05.
    name : str, optional
        Label.

    Returns
    -------
    Profile

    Notes
    -----
    ``h(x) = A sin(2 pi x / lambda)``.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.sine(0.01, 4.0, 20.0)
    >>> print(f"{p.height_at(1.0):.4f} m")
    0.0100 m
    """
    amplitude = number("amplitude", amplitude, "m")
    wavelength = positive("wavelength", wavelength, "m")
    length = positive("length", length, "m")
    spacing = positive("spacing", spacing, "m")
    x = profile_grid(length, spacing)
    return Profile(x, amplitude * np.sin(2 * np.pi * x / wavelength),
                   name or f"sine {1e3 * amplitude:g} mm, {wavelength:g} m")


# ---------------------------------------------------------------------------
# ISO 8608


def iso8608_level(roughness_class, argument="roughness_class") -> float:
    """The level ``Gd(n0)`` of an ISO 8608 class.

    Parameters
    ----------
    roughness_class : str
        ISO 8608 class letter, ``"A"`` to ``"H"`` (case and spaces ignored).
    argument : str, optional
        Argument name for the message.

    Returns
    -------
    float
        ``Gd(n0)`` (m^3) at ``n0`` = :data:`ISO8608_N0` (cycle/m).

    Raises
    ------
    ValueError
        For an unknown class, naming ``argument`` and the known classes.

    Examples
    --------
    >>> print(f"{iso8608_level('c'):.3g} m^3")
    0.000256 m^3
    """
    key = roughness_class.strip().upper() if isinstance(roughness_class, str) else roughness_class
    try:
        return ISO8608_CLASSES[key]
    except (KeyError, TypeError):
        raise ValueError(
            f"{argument}: unknown ISO 8608 class {roughness_class!r}; choose one of "
            f"{', '.join(ISO8608_CLASSES)}") from None


def iso8608_psd(n, roughness_class) -> np.ndarray:
    """One-sided displacement PSD of an ISO 8608 roughness class.

    Parameters
    ----------
    n : float or array_like
        Spatial frequencies (cycle/m), > 0.
    roughness_class : {"A", "B", "C", "D", "E", "F", "G", "H"}
        ISO 8608 class (class mean); lower case accepted.

    Returns
    -------
    ndarray
        ``G_d(n)`` (m^3, i.e. m^2 per cycle/m).

    Raises
    ------
    ValueError
        For an unknown class or a frequency that is not finite and > 0.

    Notes
    -----
    ``G_d(n) = G_d(n0) (n / n0)^-2`` with ``n0 = 0.1`` cycle/m and
    ``G_d(n0) = 16e-6 * 4^k`` m^3 for the k-th class (A: k = 0, ..., H: k = 7).

    Examples
    --------
    >>> from aircraft_ss.excitation.profiles import iso8608_psd
    >>> print(f"{iso8608_psd(0.1, 'C'):.3e} m^3")
    2.560e-04 m^3
    """
    level = iso8608_level(roughness_class)
    n = np.asarray(n, dtype=float)
    if not np.all(np.isfinite(n) & (n > 0)):
        raise ValueError("n must be finite and > 0 cycle/m")
    return level * (n / ISO8608_N0) ** -2


def iso8608(roughness_class, length, seed=None, spacing=DEFAULT_SPACING, *, band=ISO8608_BAND,
            name=None) -> Profile:
    """Random runway roughness with the displacement spectrum of an ISO 8608 class.

    Parameters
    ----------
    roughness_class : {"A", "B", "C", "D", "E", "F", "G", "H"}
        ISO 8608 class (class mean of ``G_d(n0)``).
    length : float
        Profile length (m).
    seed : int or numpy.random.Generator, optional
        Random phases; the same seed gives the same profile, and the same seed
        with another class gives the same shape scaled by ``2^(class step)``.
    spacing : float, optional
        Sample spacing (m), default 0.05 (Nyquist 10 cycle/m).
    band : (float, float), optional
        Spatial-frequency band (cycle/m) that carries the spectrum; default the
        ISO 8608 band 0.011-2.83 cycle/m, cut to what the length and spacing
        resolve (``1/length`` to ``1/(2 spacing)``).
    name : str, optional
        Label.

    Returns
    -------
    Profile
        Starting at distance 0 and, by a constant shift, at zero height.

    Raises
    ------
    ValueError
        For an unknown class, a non-positive length or spacing, or a band
        that holds no frequency of the profile.

    Notes
    -----
    Random-phase harmonic synthesis evaluated by one inverse FFT: with ``N``
    samples, ``n_k = k / (N dx)`` and independent uniform phases ``phi_k``,

    ``h(x) = sum_k sqrt(2 G_d(n_k) dn) cos(2 pi n_k x + phi_k)``,  ``dn = 1/(N dx)``,

    over the ``n_k`` inside the band, so the one-sided PSD of ``h`` is
    ``G_d(n)`` there (see :func:`iso8608_psd`) and zero outside. The constant
    shift that makes ``h(0) = 0`` only changes the mean (``n = 0``).

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.iso8608("C", 200.0, seed=1)
    >>> print(p.distance.size, round(p.length), float(p.height[0]))
    4001 200 0.0
    """
    level = iso8608_level(roughness_class)
    length = positive("length", length, "m")
    spacing = positive("spacing", spacing, "m")
    try:
        lo, hi = (float(b) for b in band)
    except (TypeError, ValueError):
        raise ValueError(f"band must be two frequencies (cycle/m), got {band!r}") from None
    if not (0 < lo < hi):
        raise ValueError(f"band must satisfy 0 < low < high (cycle/m), got {band!r}")
    x = profile_grid(length, spacing)
    dx = x[1] - x[0]
    N = x.size
    k = np.arange(N // 2 + 1)
    n = k / (N * dx)
    keep = (n >= lo) & (n <= hi) & (k > 0) & (2 * k < N)   # no DC, no Nyquist term
    if not keep.any():
        raise ValueError(
            f"band {lo:g}-{hi:g} cycle/m holds no frequency of a {length:g} m profile "
            f"sampled every {dx:g} m")
    rng = random_generator(seed)
    phase = rng.uniform(0.0, 2 * np.pi, size=k.size)
    amp = np.zeros(k.size)
    amp[keep] = np.sqrt(2 * level * (n[keep] / ISO8608_N0) ** -2 / (N * dx))
    h = np.fft.irfft(0.5 * N * amp * np.exp(1j * phase), n=N)
    cls = roughness_class.upper()
    return Profile(x, h - h[0], name or f"ISO 8608 class {cls}")


# ---------------------------------------------------------------------------
# measured profiles


def random_generator(seed) -> np.random.Generator:
    """``numpy.random.default_rng(seed)``, the seed checked first.

    Parameters
    ----------
    seed : None, int >= 0, numpy.random.SeedSequence or numpy.random.Generator
        The seed of a random profile.

    Returns
    -------
    numpy.random.Generator

    Raises
    ------
    ValueError
        Naming ``seed`` for anything else (a negative or fractional number, a string, a bool).

    Examples
    --------
    >>> float(random_generator(2).uniform()) == float(np.random.default_rng(2).uniform())
    True
    """
    if seed is not None and not isinstance(seed, (np.random.Generator, np.random.SeedSequence)) and (
            isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0):
        raise ValueError(f"seed must be None, a non-negative integer or a numpy.random.Generator, "
                         f"got {seed!r}")
    return np.random.default_rng(seed)


def from_csv(path, *, spacing=None, name=None) -> Profile:
    """Read a measured profile: two columns, distance (m) and height (m).

    Parameters
    ----------
    path : str or pathlib.Path
        CSV file (comma, semicolon, tab or whitespace separated); one optional
        header row; blank lines and lines starting with ``#`` are skipped.
    spacing : float, optional
        Resample to this spacing (m). Default: keep the samples if they are
        uniformly spaced (to 1e-6), else resample at their median spacing and
        say so with a ``UserWarning``.
    name : str, optional
        Label (default: the file name).

    Returns
    -------
    Profile
        Distances as in the file (not shifted to 0).

    Raises
    ------
    ValueError
        Naming the file and the row (1-based line number) of a row that does
        not hold two numbers, a non-finite value, a distance not greater than
        the one before (unsorted or duplicate), or a file with fewer than 2 rows.

    Notes
    -----
    Resampling is linear interpolation, ``h(x) = h_k + (h_{k+1} - h_k)
    (x - d_k)/(d_{k+1} - d_k)``, on ``d_0 + j dx`` up to the last distance.

    Examples
    --------
    >>> import os, tempfile
    >>> from aircraft_ss.excitation import profiles as runway
    >>> fd, path = tempfile.mkstemp(suffix=".csv")
    >>> with os.fdopen(fd, "w") as f:
    ...     _ = f.write("distance_m,height_m\\n0,0\\n0.5,0.01\\n1.0,0\\n")
    >>> p = runway.from_csv(path)
    >>> print(p.distance.size, p.spacing, p.height.max())
    3 0.5 0.01
    >>> os.remove(path)
    """
    path = Path(path)
    text = regular_file_text(path, "a profile")
    rows: list[tuple[int, float, float]] = []
    first = True
    for lineno, line in enumerate(text.splitlines(), start=1):
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if any(c in stripped for c in ",;\t"):
            fields = [f.strip().strip('"') for f in re.split(r"[,;\t]", stripped)]
        else:
            fields = stripped.split()
        try:
            if len(fields) != 2:
                raise ValueError
            d, h = float(fields[0]), float(fields[1])
        except ValueError:
            if first and not any(_is_number(f) for f in fields):
                first = False
                continue  # header
            raise ValueError(
                f"{path}: row {lineno}: expected two numbers (distance m, height m), got {stripped!r}") from None
        first = False
        if not (math.isfinite(d) and math.isfinite(h)):
            raise ValueError(f"{path}: row {lineno}: values must be finite, got {stripped!r}")
        if rows and d <= rows[-1][1]:
            what = "duplicate" if d == rows[-1][1] else "unsorted"
            raise ValueError(
                f"{path}: row {lineno}: {what} distance {d:g} m (row {rows[-1][0]} has {rows[-1][1]:g} m); "
                "distances must be strictly increasing")
        rows.append((lineno, d, h))
    if len(rows) < 2:
        raise ValueError(f"{path}: needs at least 2 data rows, found {len(rows)}")
    dist = np.array([r[1] for r in rows])
    height = np.array([r[2] for r in rows])
    label = name or path.name
    steps = np.diff(dist)
    mean = (dist[-1] - dist[0]) / (dist.size - 1)
    uniform = np.max(np.abs(steps - mean)) <= UNIFORM_RTOL * mean
    if spacing is None and uniform:
        return Profile(dist, height, label)
    if spacing is None:
        dx = float(np.median(steps))
        warnings.warn(f"{path}: distances are not uniformly spaced; resampled by linear "
                      f"interpolation every {dx:g} m (the median spacing)", UserWarning, stacklevel=2)
    else:
        dx = positive("spacing", spacing, "m")
    n = math.floor((dist[-1] - dist[0]) / dx * (1 + 1e-12))
    check_samples(n + 1, "runway profile samples",
                  f"{path}: spacing = {dx:g} m over {dist[-1] - dist[0]:g} m")
    n = int(n)
    if n < 1:
        raise ValueError(f"spacing ({dx:g} m) exceeds the profile length ({dist[-1] - dist[0]:g} m)")
    x = dist[0] + dx * np.arange(n + 1)
    return Profile(x, np.interp(x, dist, height), label)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
