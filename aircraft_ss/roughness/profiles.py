"""Measured runway profiles: CSV/TSV files in, uniformly sampled tracks with their gaps out.

A profiler (inertial profiler, rod and level, laser scanner) writes one row
per measured point: a distance along the runway and the elevation of one or
more longitudinal tracks. :func:`read_profile` reads such a file into a
:class:`MeasuredProfile`:

* columns by name from a header row (``distance``, ``elevation``, ...; a unit
  in brackets, ``"distance (ft)"``, is read too) or by number (``columns=``);
* lengths in any length unit of :mod:`aircraft_ss.model.units` (m, cm, mm, km, ft,
  in, mi), converted to m;
* uneven spacing resampled onto a uniform grid by **linear interpolation
  between the two measured neighbours** of each grid point (no smoothing, no
  extrapolation);
* gaps (a missing or non-numeric elevation, ``nan``, or a distance step longer
  than ``max_gap``) reported with their distances and lines, and never filled:
  the grid points inside a gap are NaN, and the contiguous pieces
  (:meth:`MeasuredProfile.pieces`) are what the analyses use;
* optional detrending (mean or least-squares line, over the measured points);
* a lateral offset per track (m, left of the centre line positive).

Every error names the file and the line: ``"runway.csv: line 17: ..."``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._checks import positive, regular_file_text
from ..excitation.profiles import Profile, iso8608, one_minus_cosine, ramp
from ..model.units import UnitError, parse_quantity
from ..results import Result

__all__ = ["Gap", "MeasuredProfile", "ProfileError", "read_profile", "length_unit",
           "synthetic_runway", "DISTANCE_NAMES", "ELEVATION_NAMES"]

#: Header names taken as the distance column when none is named (case ignored).
DISTANCE_NAMES = ("distance", "station", "chainage", "dist", "x")
#: Header names taken as the elevation column when none is named (case ignored).
ELEVATION_NAMES = ("elevation", "height", "elev", "z", "h")
#: Field texts read as a missing value (case ignored), besides an empty field.
MISSING = ("nan", "na", "n/a", "-", "null", "none", "missing")
#: Default gap threshold: a distance step longer than this many median steps is a gap.
GAP_STEPS = 5.0


def plain_track(track) -> None:
    """Refuse a track other than the first (0) for a plain :class:`~aircraft_ss.excitation.profiles.Profile`.

    Parameters
    ----------
    track : int or str
        The track asked for.

    Raises
    ------
    ValueError
        Naming the track: a plain profile holds one track, index 0.

    Examples
    --------
    >>> plain_track(0)
    """
    if isinstance(track, (bool, np.bool_)) or not isinstance(track, (int, np.integer)) or track != 0:
        raise ValueError(f"track must be 0 for a Profile (it holds one track), got {track!r}")


class ProfileError(ValueError):
    """A profile file that cannot be read; the message names the file and the line."""


def length_unit(unit: str, argument: str = "unit") -> float:
    """Metres per unit of a length unit of :mod:`aircraft_ss.model.units`.

    Parameters
    ----------
    unit : str
        A length unit: ``"m"``, ``"mm"``, ``"cm"``, ``"km"``, ``"ft"``, ``"in"``, ``"mi"``.
    argument : str, optional
        Argument name for the message.

    Returns
    -------
    float
        The unit in m.

    Raises
    ------
    ValueError
        For a unit that is not a length.

    Examples
    --------
    >>> length_unit("ft"), length_unit("mm")
    (0.3048, 0.001)
    """
    try:
        return parse_quantity(f"1 {unit}", "length")
    except UnitError as exc:
        raise ValueError(f"{argument}: {exc}") from None


@dataclass(frozen=True)
class Gap:
    """A stretch of a track without measured data.

    Attributes
    ----------
    start, end : float
        Distances (m) of the last measured point before the gap and the
        first one after it.
    line_before, line_after : int
        File lines of those two points (1-based; 0 where there is none).
    track : str
        Track name (column), or ``"all"`` for a distance gap of every track.
    reason : str
        ``"missing values"`` or ``"distance step"``.
    """

    start: float
    end: float
    line_before: int
    line_after: int
    track: str
    reason: str

    @property
    def length(self) -> float:
        """Length of the gap (m)."""
        return self.end - self.start


@dataclass(frozen=True, eq=False)
class MeasuredProfile(Result):
    """One or more measured tracks on a uniform distance grid, gaps left as NaN.

    Attributes
    ----------
    distance : ndarray, shape (N,)
        Uniformly spaced distances (m).
    elevation : ndarray, shape (n_tracks, N)
        Elevation of each track (m, up positive); NaN inside gaps.
    tracks : tuple of str
        Track names (the column names).
    offsets : tuple of float
        Lateral offset of each track (m, left of the centre line positive).
    gaps : tuple of Gap
        Every gap found.
    name : str
        Label (the file name).
    resampling : str
        How the grid was made: ``"none (uniform samples)"`` or the method.
    detrend : str or None
        Detrending applied (``"mean"``, ``"linear"``) or None.
    """

    distance: np.ndarray
    elevation: np.ndarray
    tracks: tuple
    offsets: tuple
    gaps: tuple = ()
    name: str = "profile"
    resampling: str = "none (uniform samples)"
    detrend: str | None = None

    @property
    def spacing(self) -> float:
        """Grid spacing (m)."""
        return float((self.distance[-1] - self.distance[0]) / (self.distance.size - 1))

    @property
    def length(self) -> float:
        """Length of the grid (m)."""
        return float(self.distance[-1] - self.distance[0])

    def track_index(self, track=0) -> int:
        """Index of a track given by index or name.

        Parameters
        ----------
        track : int or str
            Track index (0-based) or name.

        Returns
        -------
        int
        """
        if isinstance(track, str):
            if track not in self.tracks:
                raise ValueError(f"track: no track {track!r}; the profile has {', '.join(self.tracks)}")
            return self.tracks.index(track)
        if isinstance(track, (bool, np.bool_)) or not isinstance(track, (int, np.integer)) \
                or not 0 <= track < len(self.tracks):
            raise ValueError(f"track must be a name or an index 0..{len(self.tracks) - 1}, got {track!r}")
        return int(track)

    def pieces(self, track=0, min_length: float = 0.0) -> list[Profile]:
        """The contiguous measured pieces of one track, as :class:`~aircraft_ss.excitation.profiles.Profile`.

        Parameters
        ----------
        track : int or str, optional
            Track index or name; default the first.
        min_length : float, optional
            Leave out pieces shorter than this (m); default 0 (pieces of at
            least two points).

        Returns
        -------
        list of Profile
            In order along the runway, distances as on the grid (m).

        Examples
        --------
        >>> import numpy as np
        >>> p = MeasuredProfile(np.arange(6.0), np.array([[0, 1, np.nan, np.nan, 2, 3.0]]),
        ...                     ("z",), (0.0,))
        >>> [(float(q.distance[0]), float(q.distance[-1])) for q in p.pieces()]
        [(0.0, 1.0), (4.0, 5.0)]
        """
        k = self.track_index(track)
        h = self.elevation[k]
        ok = np.isfinite(h)
        edges = np.flatnonzero(np.diff(np.r_[0, ok.astype(np.int8), 0]))
        out = []
        for a, b in zip(edges[::2], edges[1::2]):
            if b - a >= 2 and self.distance[b - 1] - self.distance[a] >= min_length:
                out.append(Profile(self.distance[a:b], h[a:b], f"{self.name} [{self.tracks[k]}]"))
        return out

    def profile(self, track=0) -> Profile:
        """The whole of one track as a Profile; refused where it has gaps.

        Parameters
        ----------
        track : int or str, optional
            Track index or name.

        Returns
        -------
        Profile

        Raises
        ------
        ValueError
            If the track has a gap (use :meth:`pieces`).
        """
        k = self.track_index(track)
        if not np.all(np.isfinite(self.elevation[k])):
            raise ValueError(f"track {self.tracks[k]!r} of {self.name} has gaps; use .pieces() "
                             "(gaps are never filled)")
        return Profile(self.distance, self.elevation[k], f"{self.name} [{self.tracks[k]}]")

    def table(self) -> list[dict]:
        """One row per gap.

        Returns
        -------
        list of dict
            ``track``, ``start_m``, ``end_m``, ``length_m``, ``line_before``,
            ``line_after``, ``reason``.
        """
        return [{"track": g.track, "start_m": g.start, "end_m": g.end, "length_m": g.length,
                 "line_before": g.line_before, "line_after": g.line_after, "reason": g.reason}
                for g in self.gaps]

    def text(self) -> str:
        """Summary: grid, tracks, resampling, detrending and gaps.

        Returns
        -------
        str
        """
        measured = [int(np.isfinite(e).sum()) for e in self.elevation]
        rows = [f"Measured profile {self.name!r}: {self.distance.size} grid points, "
                f"{self.distance[0]:g} to {self.distance[-1]:g} m every {self.spacing:.4g} m",
                f"resampling: {self.resampling}; detrend: {self.detrend or 'none'}"]
        for name, off, m in zip(self.tracks, self.offsets, measured):
            rows.append(f"track {name!r}: lateral offset {off:+.3g} m, {m} points with data")
        if not self.gaps:
            rows.append("no gaps")
        for g in self.gaps:
            rows.append(f"gap ({g.reason}, track {g.track}): {g.start:.3f} to {g.end:.3f} m "
                        f"({g.length:.3f} m), between lines {g.line_before} and {g.line_after}; not filled")
        return "\n".join(rows)


def measured_profile_plot(result, *, ax=None, fig=None):
    """Elevation (mm) of every track against distance (m); gaps show as breaks.

    Parameters
    ----------
    result : MeasuredProfile
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    lines = []
    for name, h in zip(result.tracks, result.elevation):
        lines.extend(ax.plot(result.distance, 1e3 * h, lw=0.7, label=name))
    for g in result.gaps:
        ax.axvspan(g.start, g.end, color="0.85", zorder=0)
    ax.set_xlabel("distance (m)")
    ax.set_ylabel("elevation (mm)")
    ax.set_title(result.name, fontsize="medium")
    ax.grid(alpha=0.3)
    legend = ax.legend(loc="best", fontsize="small") if len(result.tracks) > 1 else None
    return control_plot([lines], [[ax]], ax.figure, legend)


# ---------------------------------------------------------------------------
# reading


_BRACKET = re.compile(r"^(.*?)\s*[\(\[]\s*([^\)\]]*)\s*[\)\]]\s*$")


def _header_field(field: str) -> tuple[str, str | None]:
    """Name (lower case) and bracketed unit of one header field."""
    match = _BRACKET.match(field)
    if match:
        return match.group(1).strip().lower(), match.group(2).strip() or None
    return field.strip().lower(), None


def _split(line: str, sep: str | None) -> list[str]:
    if sep is None:
        return line.split()
    return [f.strip().strip('"') for f in line.split(sep)]


def _value(text: str):
    """float, or None for a missing value; raises ValueError for anything else."""
    t = text.strip()
    if not t or t.lower() in MISSING:
        return None
    v = float(t)
    if math.isnan(v):
        return None
    if not math.isfinite(v):
        raise ValueError
    return v


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_profile(path, *, distance=None, elevation=None, columns=None, distance_unit=None,
                 elevation_unit=None, spacing=None, max_gap=None, detrend=None, offsets=None,
                 name=None) -> MeasuredProfile:
    """Read a measured longitudinal profile from a CSV or TSV file.

    Parameters
    ----------
    path : str or pathlib.Path
        The file: comma, semicolon, tab or whitespace separated (the separator
        of the first data line is used throughout); lines starting with ``#``
        and blank lines are skipped; one optional header row.
    distance : str, optional
        Header name of the distance column (case and a bracketed unit
        ignored). Default: the first of :data:`DISTANCE_NAMES` in the header.
    elevation : str or sequence of str, optional
        Header name(s) of the elevation column(s), one per track. Default:
        the first of :data:`ELEVATION_NAMES`.
    columns : sequence of int, optional
        Column numbers instead of names, **1-based** as in a spreadsheet: the
        distance column first, then one per track, e.g. ``(1, 3)``. Needed for
        a file without a header.
    distance_unit, elevation_unit : str, optional
        Length units of the columns (``"m"``, ``"mm"``, ``"ft"``, ``"in"``, ...).
        Default: the unit in brackets in the header (``"distance (ft)"``), else m.
    spacing : float, optional
        Grid spacing (m). Default: keep the samples when they are uniformly
        spaced (to 1e-6), else the median measured step.
    max_gap : float, optional
        A distance step longer than this (m) is a gap; default
        :data:`GAP_STEPS` median steps.
    detrend : {None, "mean", "linear"}, optional
        Remove each track's mean or least-squares line (over its measured
        points) before resampling; default none.
    offsets : float or sequence of float, optional
        Lateral offset of each track (m, left positive); default 0.
    name : str, optional
        Label; default the file name.

    Returns
    -------
    MeasuredProfile
        Distances in m on a uniform grid from the first measured distance;
        elevations in m, NaN in the gaps.

    Raises
    ------
    ProfileError
        One line naming the file and the line: a row with a non-numeric
        distance or elevation, too few fields, a distance not greater than the
        one before, a header without the named columns, no header and no
        ``columns``, fewer than two measured points.
    ValueError
        For a bad argument (unit, spacing, detrend, offsets).

    Notes
    -----
    Resampling: grid point ``x`` between measured neighbours ``d_k <= x <=
    d_{k+1}`` gets ``h_k + (h_{k+1} - h_k) (x - d_k) / (d_{k+1} - d_k)``
    when both neighbours are measured and ``d_{k+1} - d_k <= max_gap``, and
    NaN otherwise. Nothing is extrapolated or invented.

    Examples
    --------
    >>> import os, tempfile
    >>> fd, path = tempfile.mkstemp(suffix=".csv")
    >>> with os.fdopen(fd, "w") as f:
    ...     _ = f.write("station (ft),elevation (in)\\n0,0\\n1,0.5\\n2,\\n3,0.25\\n4,0\\n")
    >>> p = read_profile(path)
    >>> print(p.spacing, p.elevation[0].round(4).tolist())
    0.3048 [0.0, 0.0127, nan, 0.0064, 0.0]
    >>> print(p.gaps[0].reason, p.gaps[0].line_before, p.gaps[0].line_after)
    missing values 3 5
    >>> os.remove(path)
    """
    path = Path(path)
    where = path.name
    text = regular_file_text(path, "a profile", ProfileError)
    if detrend not in (None, "mean", "linear"):
        raise ValueError(f"detrend must be None, 'mean' or 'linear', got {detrend!r}")

    lines = [(i, ln.strip()) for i, ln in enumerate(text.splitlines(), start=1)]
    lines = [(i, ln) for i, ln in lines if ln and not ln.startswith("#")]
    if not lines:
        raise ProfileError(f"{where}: no data lines")
    sep = None
    for _, ln in lines:
        for c in ("\t", ",", ";"):
            if c in ln:
                sep = c
                break
        if sep is not None or _is_number(ln.split()[0]):
            break
    first_fields = _split(lines[0][1], sep)
    header = None
    if not all(_is_number(f) or not f.strip() or f.strip().lower() in MISSING for f in first_fields):
        header = [_header_field(f) for f in first_fields]
        header_line = lines[0][0]
        lines = lines[1:]

    # which columns, which units
    if columns is not None:
        try:
            cols = [int(c) for c in columns]
        except (TypeError, ValueError):
            raise ValueError(f"columns must be column numbers (1-based), got {columns!r}") from None
        if len(cols) < 2 or min(cols) < 1:
            raise ValueError(f"columns must be at least two column numbers >= 1 (distance first), got {columns!r}")
        cols = [c - 1 for c in cols]
        if header is not None and max(cols) >= len(header):
            raise ProfileError(f"{where}: line {header_line}: column {max(cols) + 1} asked for, "
                               f"the header has {len(header)}")
    elif header is None:
        raise ProfileError(f"{where}: line {lines[0][0]}: no header row; give the column numbers "
                           "(columns=(distance, elevation), 1-based; --columns 1,2)")
    else:
        names = [h[0] for h in header]

        def find(wanted, defaults, what):
            if wanted is not None:
                key = _header_field(wanted)[0]
                if key not in names:
                    raise ProfileError(f"{where}: line {header_line}: no column {wanted!r} "
                                       f"(the header has {', '.join(first_fields)})")
                return names.index(key)
            for d in defaults:
                if d in names:
                    return names.index(d)
            raise ProfileError(f"{where}: line {header_line}: no {what} column found among "
                               f"{', '.join(first_fields)}; name it ({what}=...) or give columns")

        wanted = [elevation] if isinstance(elevation, str) or elevation is None else list(elevation)
        cols = [find(distance, DISTANCE_NAMES, "distance")]
        cols += [find(w, ELEVATION_NAMES, "elevation") for w in wanted]
    track_names = tuple(header[c][0] if header else f"column {c + 1}" for c in cols[1:])
    if header is not None:
        track_names = tuple(first_fields[c].strip() for c in cols[1:])

    def unit_of(given, col, argument):
        if given is not None:
            return length_unit(given, argument)
        if header is not None and header[col][1]:
            try:
                return parse_quantity(f"1 {header[col][1]}", "length")
            except UnitError as exc:
                raise ProfileError(f"{where}: line {header_line}: column {first_fields[col]!r}: {exc}") from None
        return 1.0

    fd = unit_of(distance_unit, cols[0], "distance_unit")
    fe = [unit_of(elevation_unit, c, "elevation_unit") for c in cols[1:]]
    ntr = len(cols) - 1
    if offsets is None:
        offs = (0.0,) * ntr
    else:
        offs = tuple(float(o) for o in (np.atleast_1d(np.asarray(offsets, dtype=float))))
        if len(offs) != ntr or not all(math.isfinite(o) for o in offs):
            raise ValueError(f"offsets must be {ntr} finite lateral offset(s) in m, got {offsets!r}")

    # rows
    need = max(cols) + 1
    line_no, dist, elev = [], [], []
    for lineno, ln in lines:
        fields = _split(ln, sep)
        if len(fields) < need:
            raise ProfileError(f"{where}: line {lineno}: {len(fields)} field(s), column {need} needed: {ln!r}")
        try:
            d = _value(fields[cols[0]])
            if d is None:
                raise ValueError
        except ValueError:
            raise ProfileError(f"{where}: line {lineno}: distance {fields[cols[0]]!r} is not a number") from None
        row = []
        for c, f in zip(cols[1:], fe):
            try:
                v = _value(fields[c])
            except ValueError:
                raise ProfileError(f"{where}: line {lineno}: elevation {fields[c]!r} is not a number "
                                   f"(leave it empty or write nan for a missing value)") from None
            row.append(math.nan if v is None else v * f)
        d *= fd
        if dist and d <= dist[-1]:
            what = "repeats" if d == dist[-1] else "is less than"
            raise ProfileError(f"{where}: line {lineno}: distance {d:g} m {what} the one on line "
                               f"{line_no[-1]} ({dist[-1]:g} m); distances must increase")
        line_no.append(lineno)
        dist.append(d)
        elev.append(row)
    d = np.array(dist)
    e = np.array(elev, dtype=float).T.reshape(ntr, -1)
    lines_arr = np.array(line_no)
    if d.size < 2 or not np.any(np.isfinite(e).sum(axis=1) >= 2):
        raise ProfileError(f"{where}: fewer than two measured points")

    steps = np.diff(d)
    median = float(np.median(steps))
    gap_limit = GAP_STEPS * median if max_gap is None else positive("max_gap", max_gap, "m")
    gaps = []
    for k in np.flatnonzero(steps > gap_limit):
        gaps.append(Gap(float(d[k]), float(d[k + 1]), int(lines_arr[k]), int(lines_arr[k + 1]), "all",
                        "distance step"))
    for t in range(ntr):
        ok = np.isfinite(e[t])
        edges = np.flatnonzero(np.diff(np.r_[1, ok.astype(np.int8), 1]))
        for a, b in zip(edges[::2], edges[1::2]):       # missing run a..b-1
            before, after = a - 1, b
            gaps.append(Gap(float(d[before]) if before >= 0 else float(d[a]),
                            float(d[after]) if after < d.size else float(d[b - 1]),
                            int(lines_arr[before]) if before >= 0 else 0,
                            int(lines_arr[after]) if after < d.size else 0,
                            track_names[t], "missing values"))
        if detrend is not None and ok.sum() >= 2:
            if detrend == "mean":
                e[t, ok] -= e[t, ok].mean()
            else:
                coef = np.polyfit(d[ok], e[t, ok], 1)
                e[t, ok] -= np.polyval(coef, d[ok])
    gaps.sort(key=lambda g: (g.start, g.track))

    uniform = np.max(np.abs(steps - (d[-1] - d[0]) / (d.size - 1))) <= 1e-6 * median
    if spacing is None and uniform:
        x, grid, method = d, e, "none (uniform samples)"
    else:
        dx = median if spacing is None else positive("spacing", spacing, "m")
        n = int(math.floor((d[-1] - d[0]) / dx * (1 + 1e-12)))
        if n < 1:
            raise ValueError(f"spacing ({dx:g} m) exceeds the profile length ({d[-1] - d[0]:g} m)")
        from .._limits import check_samples

        check_samples(n + 1, "profile grid points", f"{where}: spacing {dx:g} m over {d[-1] - d[0]:g} m")
        x = d[0] + dx * np.arange(n + 1)
        k = np.clip(np.searchsorted(d, x, side="right") - 1, 0, d.size - 2)
        w = (x - d[k]) / (d[k + 1] - d[k])
        grid = e[:, k] * (1 - w) + e[:, k + 1] * w        # NaN where a neighbour is missing
        exact = np.isclose(w, 0.0, atol=1e-9)
        grid[:, exact] = e[:, k[exact]]                   # on a measured point: that point
        exact1 = np.isclose(w, 1.0, atol=1e-9)
        grid[:, exact1] = e[:, k[exact1] + 1]
        long = (d[k + 1] - d[k] > gap_limit) & ~exact & ~exact1
        grid[:, long] = np.nan
        method = (f"linear interpolation between the measured neighbours onto {dx:.6g} m "
                  f"({'median step' if spacing is None else 'given'}); gap points left NaN")
    return MeasuredProfile(np.asarray(x, dtype=float), np.asarray(grid, dtype=float), track_names, offs,
                           tuple(gaps), name or path.name, method, detrend)


# ---------------------------------------------------------------------------
# a synthetic runway


def synthetic_runway(length: float = 3000.0, spacing: float = 0.025, seed: int = 23,
                     roughness_class: str = "A") -> Profile:
    """A synthetic runway: ISO 8608 random roughness with a few known features.

    Parameters
    ----------
    length : float, optional
        Length (m); default 3000.
    spacing : float, optional
        Sample spacing (m); default 0.025 (25 mm).
    seed : int, optional
        Random seed of the roughness.
    roughness_class : str, optional
        ISO 8608 class of the random part; default ``"A"``.

    Returns
    -------
    Profile
        The random profile (:func:`aircraft_ss.excitation.profiles.iso8608`) plus a 20 mm
        1-cosine bump 8 m long at 30 % of the length, a 15 mm 1-cosine dip
        20 m long at 55 %, and a 10 mm ramp up over 2 m at 80 %.

    Examples
    --------
    >>> p = synthetic_runway(300.0, 0.05)
    >>> print(p.distance.size, round(p.length))
    6001 300
    """
    base = iso8608(roughness_class, length, seed=seed, spacing=spacing)
    x = base.distance
    h = base.height.copy()
    for height, size, at in ((0.02, 8.0, 0.30), (-0.015, 20.0, 0.55)):
        bump = one_minus_cosine(height, size, at * length, total_length=length, spacing=spacing)
        h += np.interp(x, bump.distance, bump.height)
    up = ramp(0.01, 2.0, 0.8 * length, total_length=length, spacing=spacing)
    h += np.interp(x, up.distance, up.height)
    return Profile(x, h, f"synthetic {length / 1e3:g} km runway (ISO 8608 class {roughness_class} "
                         "+ bump, dip, ramp)")
