"""Rolling straightedge: the largest deviation under a straightedge at every position.

The simulated straightedge of length ``L`` rests with its two ends on the
profile at ``x`` and ``x + L`` (the rolling straightedge's end supports); the
**deviation** at position ``x`` is the largest gap between the straightedge
and the surface below it,

    D(x) = max over 0 <= u <= L of [ h(x) + (h(x + L) - h(x)) u / L - h(x + u) ],

which is >= 0 (0 for a straight surface); ``above`` is the largest height of
the surface above that chord (a hump the straightedge would rock on). Both are
evaluated on the profile's samples, ``L = n dx`` with ``n = round(L / dx)``,
vectorised over every position at once (one pass per offset ``u`` under the
straightedge, never a loop over positions).

Length and limit: the FAA's acceptance test of new airfield pavement
(AC 150/5370-10, Standard Specifications for Construction of Airports, Items
P-401 and P-501, surface smoothness) uses a straightedge and a tolerance in
inches; the length and limit of the current edition, and the paragraph that
states them, could not be confirmed in a source available here (editions have
used 12 ft and 16 ft straightedges), so neither is defaulted: the caller gives
both (e.g. ``length="12 ft"``, ``limit="0.25 in"`` after checking them against
the edition that governs the work).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..excitation.profiles import Profile
from ..model.units import UnitError, parse_quantity
from ..results import Result
from .profiles import plain_track

__all__ = ["StraightedgeResult", "straightedge", "length_value"]


def length_value(value, argument: str) -> float:
    """A length given as a number (m) or a string with a unit (``"12 ft"``), in m.

    Parameters
    ----------
    value : float or str
        The length (m; a string holding only a number is in m too), or
        ``"<number> <unit>"`` with a length unit of :mod:`aircraft_ss.model.units`.
    argument : str
        Argument name for the message.

    Returns
    -------
    float
        The length (m), > 0.

    Examples
    --------
    >>> length_value("12 ft", "length"), length_value(0.006, "limit")
    (3.6576, 0.006)
    """
    if isinstance(value, str) and not _plain_number(value):
        try:
            v = parse_quantity(value, "length")
        except UnitError as exc:
            raise ValueError(f"{argument}: {exc}") from None
    else:
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{argument} must be a length (m, or a string such as '12 ft'), "
                             f"got {value!r}") from None
    if not (v > 0 and np.isfinite(v)):
        raise ValueError(f"{argument} must be a finite length > 0, got {value!r}")
    return v


def _plain_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


@dataclass(frozen=True, eq=False)
class StraightedgeResult(Result):
    """Straightedge deviations along a profile.

    Attributes
    ----------
    position : ndarray, shape (P,)
        Distance of the straightedge's rear end (m).
    deviation : ndarray, shape (P,)
        Largest gap under the straightedge (m, >= 0); NaN where it spans a gap.
    above : ndarray, shape (P,)
        Largest height of the surface above the chord (m, >= 0).
    length : float
        Straightedge length used (m), a whole number of samples.
    limit : float or None
        The deviation limit (m) given, or None.
    name : str
        Profile label.
    """

    position: np.ndarray
    deviation: np.ndarray
    above: np.ndarray
    length: float
    limit: float | None = None
    name: str = "profile"

    @property
    def max_deviation(self) -> float:
        """Largest deviation along the profile (m)."""
        return float(np.nanmax(self.deviation))

    def exceedances(self) -> list[dict]:
        """Stretches where the deviation exceeds the limit.

        Returns
        -------
        list of dict
            ``start_m``, ``end_m`` (positions of the straightedge's rear end,
            m), ``max_deviation_m`` and ``at_m`` (where it is largest, m);
            empty without a limit.
        """
        if self.limit is None:
            return []
        over = np.nan_to_num(self.deviation, nan=0.0) > self.limit
        edges = np.flatnonzero(np.diff(np.r_[0, over.astype(np.int8), 0]))
        out = []
        for a, b in zip(edges[::2], edges[1::2]):
            k = a + int(np.argmax(self.deviation[a:b]))
            out.append({"start_m": float(self.position[a]), "end_m": float(self.position[b - 1]),
                        "max_deviation_m": float(self.deviation[k]), "at_m": float(self.position[k])})
        return out

    def table(self) -> list[dict]:
        """The exceedances (see :meth:`exceedances`).

        Returns
        -------
        list of dict
        """
        return self.exceedances()

    def text(self) -> str:
        """Summary and exceedances.

        Returns
        -------
        str
        """
        rows = [f"Straightedge {self.length:.3f} m on {self.name}: largest deviation "
                f"{1e3 * self.max_deviation:.2f} mm"]
        if self.limit is None:
            rows.append("no limit given")
        else:
            ex = self.exceedances()
            rows.append(f"limit {1e3 * self.limit:.2f} mm: {len(ex)} stretch(es) over it")
            for e in ex:
                rows.append(f"  {e['start_m']:.2f}-{e['end_m']:.2f} m: {1e3 * e['max_deviation_m']:.2f} mm "
                            f"at {e['at_m']:.2f} m")
        return "\n".join(rows)


def straightedge_result_plot(result, *, ax=None, fig=None):
    """Deviation (mm) along the runway, the limit and its exceedances marked.

    Parameters
    ----------
    result : StraightedgeResult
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
    lines = ax.plot(result.position, 1e3 * result.deviation, lw=0.6, color="C0",
                    label=f"deviation under a {result.length:.2f} m straightedge")
    if result.limit is not None:
        lines.append(ax.axhline(1e3 * result.limit, color="C3", ls="--", lw=1.0,
                                label=f"limit {1e3 * result.limit:.2f} mm"))
        for e in result.exceedances():
            ax.axvspan(e["start_m"], e["end_m"] + result.length, color="C3", alpha=0.25, lw=0)
    ax.set_xlabel("distance (m)")
    ax.set_ylabel("deviation (mm)")
    ax.grid(alpha=0.3)
    legend = ax.legend(loc="upper right", fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def straightedge(profile, length, limit=None, track=0) -> StraightedgeResult:
    """Largest straightedge deviation at every position along a profile.

    Parameters
    ----------
    profile : Profile or MeasuredProfile
        The profile (m); on a measured profile, positions whose straightedge
        spans a gap give NaN.
    length : float or str
        Straightedge length (m, or ``"12 ft"``), at least two samples.
    limit : float or str, optional
        Deviation limit (m, or ``"0.25 in"``) for :meth:`StraightedgeResult.exceedances`.
    track : int or str, optional
        Track of a measured profile.

    Returns
    -------
    StraightedgeResult

    Raises
    ------
    ValueError
        For a length shorter than two samples or longer than the profile.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> dip = runway.one_minus_cosine(-0.01, 2.0, 10.0, total_length=30.0, spacing=0.025)
    >>> r = straightedge(dip, "12 ft", limit="0.25 in")
    >>> print(f"{r.max_deviation * 1e3:.2f} mm, {len(r.exceedances())} stretch")
    10.00 mm, 1 stretch
    """
    L = length_value(length, "length")
    lim = None if limit is None else length_value(limit, "limit")
    if isinstance(profile, Profile):
        plain_track(track)
        x, h, name = profile.distance, profile.height, profile.name
    else:
        k = profile.track_index(track)
        x, h, name = profile.distance, profile.elevation[k], f"{profile.name} [{profile.tracks[k]}]"
    dx = float((x[-1] - x[0]) / (x.size - 1))
    n = int(round(L / dx))
    if n < 2:
        raise ValueError(f"length {L:g} m is under two samples of {dx:g} m")
    if n >= x.size:
        raise ValueError(f"length {L:g} m is longer than the profile ({x[-1] - x[0]:g} m)")
    h = np.asarray(h, dtype=float)
    P = x.size - n
    rear, front = h[:P], h[n:]
    rise = front - rear
    below = np.zeros(P)
    above = np.zeros(P)
    for u in range(1, n):                    # offsets under the straightedge, all positions at once
        gap = rear + rise * (u / n) - h[u:u + P]
        np.maximum(below, gap, out=below)
        np.maximum(above, -gap, out=above)
    bad = ~np.isfinite(rise)
    if not np.all(np.isfinite(h)):
        # any NaN under the straightedge makes its position NaN (np.maximum propagates it already)
        bad |= ~np.isfinite(below)
    below[bad] = np.nan
    above[bad] = np.nan
    return StraightedgeResult(x[:P].copy(), below, above, n * dx, lim, name)
