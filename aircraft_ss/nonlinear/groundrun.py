"""The result of a nonlinear ground run: loads, strokes, the pilot station and the margins."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from .._checks import flag
from ..model.gearlaws import G
from ..results import Result

if TYPE_CHECKING:
    from .plant import GroundPlant

__all__ = ['GroundRun', 'GearExceedance', 'PILOT_LIMIT', 'ground_runs', 'gear_exceedances', 'refuse_exceedances']


# ---------------------------------------------------------------------------
# runs: a batched fixed-step integrator and the landing, taxi and take-off runs

#: Pilot-station vertical acceleration limit of rough-runway studies (m/s^2):
#: +-0.4 g, the cockpit-acceleration criterion proposed in "Recent Studies of
#: Runway Roughness" (NASA SP, Conference on Aircraft Operating Problems, 1965)
#: for runway sections where precise control is needed, as today's
#: runway-roughness tools use it.
PILOT_LIMIT = 0.4 * G


class GearExceedance(NamedTuple):
    """A run leaving what the gear model describes: one quantity of one gear beyond its limit.

    Attributes
    ----------
    gear : str
        Gear name, or ``""`` for the whole aircraft (the load factor).
    quantity : str
        ``"strut stroke"`` (the bottoming stop engaged), ``"tyre deflection"``
        (beyond the tyre's ``max_deflection``) or ``"load factor"`` (beyond
        the plant's ``load_factor_limit``).
    time : float
        First time beyond the limit (s).
    value : float
        Largest value over the run (m, or - for the load factor).
    limit : float
        The limit (same unit), from the model (strut stroke, tyre data) or
        the plant's ``load_factor_limit``.
    unit : str
        ``"m"`` or ``"-"``.
    """

    gear: str
    quantity: str
    time: float
    value: float
    limit: float
    unit: str

    def describe(self) -> str:
        """The exceedance in words: the gear, the quantity, its peak and limit, the first time, why.

        Returns
        -------
        str
        """
        what = f"gear {self.gear!r}: " if self.gear else ""
        why = {"strut stroke": "the bottoming stop engaged, a penalty spring whose loads no gear carries",
               "tyre deflection": "beyond the tyre's max_deflection, where its linear law no longer holds",
               "load factor": "beyond the plant's load_factor_limit"}[self.quantity]
        unit = f" {self.unit}" if self.unit != "-" else ""
        return (f"{what}{self.quantity} {self.value:.4g}{unit} > {self.limit:.4g}{unit} from "
                f"t = {self.time:.4g} s ({why})")


@dataclass(frozen=True, eq=False)
class GroundRun(Result):
    """One nonlinear ground run and its figures.

    Attributes
    ----------
    kind : str
        ``"landing"``, ``"taxi"`` or ``"take-off"`` and its conditions.
    time : ndarray
        Times (s).
    gears : tuple of str
        Gear names.
    strut_force, tyre_force : ndarray, shape (n_gears, N)
        Strut and tyre loads (N, compression positive).
    stroke : ndarray, shape (n_gears, N)
        Strut strokes (m, 0 fully extended).
    stroke_limit : ndarray, shape (n_gears,)
        Usable stroke of each strut (m).
    pilot_acceleration : ndarray, shape (N,)
        Vertical acceleration of the cockpit floor under the pilot's seat
        about 1 g (m/s^2).
    seat_acceleration : ndarray, shape (N,)
        Vertical acceleration of the seat body (m/s^2), for ISO 2631.
    weight : float
        Aircraft weight (N).
    states : ndarray, shape (N, 2n)
        Displacements and true rates (not shown).
    method : str
        How the run was integrated, ``"<method> (<engine>)"`` (e.g.
        ``"waveform (numpy)"``; empty if not recorded).
    exceedances : tuple of GearExceedance
        Where the run leaves what the gear model describes (a strut on its
        bottoming stop, a tyre beyond its data, the load factor beyond the
        plant's limit); empty when within. :meth:`verdicts`, :meth:`text`
        and the headline say so; runs with ``strict=True`` raise instead.
    """

    kind: str
    time: np.ndarray
    gears: tuple
    strut_force: np.ndarray
    tyre_force: np.ndarray
    stroke: np.ndarray
    stroke_limit: np.ndarray
    pilot_acceleration: np.ndarray
    seat_acceleration: np.ndarray
    weight: float
    states: np.ndarray = field(repr=False, default=None)
    method: str = ""
    exceedances: tuple = ()

    @property
    def within_model(self) -> bool:
        """Whether no gear leaves what its model describes (no :attr:`exceedances`)."""
        return not self.exceedances

    def verdicts(self) -> list[str]:
        """``OUT OF MODEL`` and each exceedance, or nothing when the run stays within the gear model.

        Returns
        -------
        list of str
        """
        if not self.exceedances:
            return []
        return ([f"OUT OF MODEL: {len(self.exceedances)} gear limit(s) exceeded; the loads beyond "
                 "are not those of a real gear"] + [f"  {e.describe()}" for e in self.exceedances])

    def headline(self) -> str:
        """One line: the run, its load factor, and OUT OF MODEL where a gear limit is exceeded.

        Returns
        -------
        str
        """
        return (f"{self.kind}: {self.time[-1]:.3g} s, load factor {self.load_factor:.3f}"
                + (f" (integrated by {self.method})" if self.method else "")
                + (f"; OUT OF MODEL ({len(self.exceedances)} gear limit(s) exceeded)"
                   if self.exceedances else ""))

    @property
    def peak_strut_load(self) -> np.ndarray:
        """Largest strut load of each gear (N)."""
        return self.strut_force.max(axis=1)

    @property
    def peak_tyre_load(self) -> np.ndarray:
        """Largest tyre load of each gear (N)."""
        return self.tyre_force.max(axis=1)

    @property
    def load_factor(self) -> float:
        """Largest total ground load over the weight (-)."""
        return float(self.tyre_force.sum(axis=0).max() / self.weight)

    @property
    def top_margin(self) -> np.ndarray:
        """Smallest stroke of each strut: its margin to the top-out stop (m, < 0 on the stop)."""
        return self.stroke.min(axis=1)

    @property
    def bottom_margin(self) -> np.ndarray:
        """Margin of each strut to the bottoming stop (m, < 0 on the stop)."""
        return self.stroke_limit - self.stroke.max(axis=1)

    @property
    def airborne_time(self) -> np.ndarray:
        """Time each tyre carries no load (s)."""
        dt = float(self.time[1] - self.time[0])
        return (self.tyre_force <= 0).sum(axis=1) * dt

    @property
    def pilot_peak(self) -> float:
        """Largest absolute pilot-station acceleration (m/s^2)."""
        return float(np.abs(self.pilot_acceleration).max())

    @property
    def pilot_exceeds(self) -> bool:
        """Whether the pilot station leaves the +-0.4 g band of rough-runway criteria."""
        return self.pilot_peak > PILOT_LIMIT

    @property
    def comfort(self):
        """ISO 2631-1 figures of the seat acceleration, or None under 1 s.

        Returns
        -------
        ComfortResult or None
            :class:`~aircraft_ss.comfort.ComfortResult` of the seat acceleration (m/s^2).
        """
        from ..comfort.iso2631 import evaluate

        if self.time[-1] - self.time[0] < 1.0:
            return None
        return evaluate(self.time, self.seat_acceleration)

    def table(self) -> list[dict]:
        """One row per gear (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``gear``, ``peak_strut_load`` and ``peak_tyre_load`` (N),
            ``peak_stroke``, ``top_margin`` and ``bottom_margin`` (m),
            ``airborne_time`` (s). The run's own figures (load factor,
            pilot-station peak, comfort) are attributes; :meth:`text` has them all.
        """
        return [{"gear": g, "peak_strut_load": float(self.peak_strut_load[i]),
                 "peak_tyre_load": float(self.peak_tyre_load[i]),
                 "peak_stroke": float(self.stroke[i].max()), "top_margin": float(self.top_margin[i]),
                 "bottom_margin": float(self.bottom_margin[i]),
                 "airborne_time": float(self.airborne_time[i])} for i, g in enumerate(self.gears)]

    def text(self) -> str:
        """A readable table of the run's figures (kN, m, s, m/s^2).

        Returns
        -------
        str
        """
        rows = [self.headline(),
                f"{'gear':<8}{'strut kN':>10}{'tyre kN':>10}{'stroke m':>10}{'top m':>9}"
                f"{'bottom m':>10}{'airborne s':>12}"]
        for i, g in enumerate(self.gears):
            rows.append(f"{g:<8}{self.peak_strut_load[i] / 1e3:>10.2f}{self.peak_tyre_load[i] / 1e3:>10.2f}"
                        f"{self.stroke[i].max():>10.4f}{self.top_margin[i]:>9.4f}"
                        f"{self.bottom_margin[i]:>10.4f}{self.airborne_time[i]:>12.3f}")
        rows.append(f"pilot station peak {self.pilot_peak:.3f} m/s^2 ({self.pilot_peak / G:.3f} g): "
                    + ("OUTSIDE" if self.pilot_exceeds else "within") + " +-0.4 g")
        c = self.comfort
        if c is not None:
            rows.append(f"seat ISO 2631-1: a_w {c.a_w:.3g} m/s^2 ({c.comfort}), MTVV {c.mtvv:.3g} m/s^2, "
                        f"VDV {c.vdv:.3g} m/s^1.75")
        return "\n".join(rows + self.verdicts())


def ground_run_plot(result, *, ax=None, fig=None):
    """Plot the strut (solid) and tyre (dashed) loads in kN against time in s.

    Parameters
    ----------
    result : GroundRun
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; a new figure is made if omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        Two lines per gear (strut and tyre, one colour per gear) against
        time (s), with a legend.
    """
    from ..plotting import STYLES
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    lines = []
    for i, g in enumerate(result.gears):
        color = STYLES[i % len(STYLES)][0]
        lines.extend(ax.plot(result.time, result.strut_force[i] / 1e3, color=color, ls="-", lw=1.0,
                             label=f"{g} strut"))
        lines.extend(ax.plot(result.time, result.tyre_force[i] / 1e3, color=color, ls="--", lw=1.0,
                             label=f"{g} tyre"))
    return finish_plot(ax, lines, xlabel="time (s)", ylabel="load (kN)", title=result.kind)


def check_gear_limits(plant: GroundPlant, t, s, stroke) -> None:
    """Refuse runs that drive a strut a whole stroke through one of its stops.

    Parameters
    ----------
    plant : GroundPlant
    t : ndarray, shape (N,)
        Times (s).
    s : ndarray, shape (N, B, n_gears)
        Strut compressions (m), positive in compression.
    stroke : ndarray, shape (B, n_gears)
        Usable strokes (m).

    Raises
    ------
    ValueError
        Where a compression exceeds twice the usable stroke, or an extension
        exceeds one stroke: the stop has been penetrated by a whole stroke,
        a load no landing gear carries (a 300 m bump gave 7.9e46 kN), and
        the laws (penalty stops) no longer describe the gear.
    """
    over = (s > 2 * stroke[None]) | (s < -stroke[None])
    if over.any():
        k, b, g = (int(i) for i in np.argwhere(over)[0])
        raise ValueError(
            f"gear {plant.gears[g].name!r} (run {b}) is driven {s[k, b, g]:.3g} m at t = {t[k]:.4g} s, "
            f"a whole stroke ({stroke[b, g]:.3g} m) through its stop: beyond what a landing gear "
            f"survives, where its laws no longer hold; the runway feature or the sink rate is "
            f"too large for this gear")


def gear_exceedances(plant: GroundPlant, t, s, d, Ft) -> list[tuple]:
    """What each run of a batch does beyond the gear model's limits.

    Parameters
    ----------
    plant : GroundPlant
        Its laws give the limits: each strut's usable stroke, each tyre's
        ``max_deflection`` (where the tyre data give it) and the plant's
        ``load_factor_limit`` (where set).
    t : ndarray, shape (N,)
        Times (s).
    s, d, Ft : ndarray, shape (N, B, n_gears)
        Strut strokes (m), tyre compressions (m) and tyre loads (N).

    Returns
    -------
    list of tuple of GearExceedance
        One tuple per run, empty where the run stays within.
    """
    names = [g.name for g in plant.gears]
    checks = [("strut stroke", s, np.array([l.strut.stroke for l in plant.laws]))]
    tyre = np.array([np.inf if l.tyre.max_deflection is None else l.tyre.max_deflection for l in plant.laws])
    checks.append(("tyre deflection", d, tyre))
    out = []
    for b in range(s.shape[1]):
        found = []
        for quantity, q, limit in checks:
            for g, name in enumerate(names):
                over = q[:, b, g] > limit[g]
                if over.any():
                    found.append(GearExceedance(name, quantity, float(t[int(np.argmax(over))]),
                                                float(q[:, b, g].max()), float(limit[g]), "m"))
        nlim = getattr(plant, "load_factor_limit", None)
        if nlim is not None:
            n = Ft[:, b].sum(axis=-1) / plant.weight
            over = n > nlim
            if over.any():
                found.append(GearExceedance("", "load factor", float(t[int(np.argmax(over))]),
                                            float(n.max()), float(nlim), "-"))
        out.append(tuple(found))
    return out


def refuse_exceedances(what: str, found) -> None:
    """Raise where a run leaves the gear model: the ``strict=True`` of every run.

    Parameters
    ----------
    what : str
        The run, for the message (``"run 0 (taxi at 10 m/s)"``).
    found : sequence of GearExceedance
        Its exceedances (:func:`gear_exceedances`); nothing happens for none.

    Raises
    ------
    ValueError
        Naming each gear, quantity, value and limit.
    """
    if found:
        raise ValueError(f"{what} leaves the gear model: " + "; ".join(e.describe() for e in found))


def ground_runs(plant: GroundPlant, kind, t, Y, R, RD, lift, U=None, method="",
                strict=False) -> list[GroundRun]:
    """The :class:`GroundRun` of each run of a batch, from its states at the full steps.

    Parameters
    ----------
    plant : GroundPlant
    kind : str or sequence of str
        Description of the runs (one for all, or one per run).
    t : ndarray, shape (N,)
        Times (s).
    Y : ndarray, shape (N, B, 2n)
        States of the ``B`` runs: displacements (m, rad) and true rates
        (m/s, rad/s), as :func:`rk4` returns them.
    R, RD : ndarray, shape (N, B, n_ground)
        Runway heights (m) and their rates (m/s) at those times.
    lift : ndarray, shape (N, B), or None
        Lift over weight (-); None for none.
    U : ndarray, shape (N, B, n_act), optional
        Actuator forces (N); default none.
    method : str, optional
        How the runs were integrated (``GroundRun.method``); default not recorded.
    strict : bool, optional
        Raise where a run leaves the gear model (:func:`gear_exceedances`)
        instead of flagging it in ``GroundRun.exceedances``; default False.

    Returns
    -------
    list of GroundRun
        One per run of the batch.

    Raises
    ------
    ValueError
        With ``strict=True``, naming the run, the gear, the quantity, its
        value, its limit and the first time beyond it.
    """
    strict = flag("strict", strict)
    xdd, (s, _, d, _, Fs, Ft) = plant.accelerations(Y, R, RD, U, lift=lift)
    occ = plant.model.topology.occupant()
    pv = plant.model.point_vector(occ.point)
    seat = plant.model.index(occ.seat)
    limit = np.broadcast_to(plant._p["stroke"], (Y.shape[1], len(plant.laws)))
    check_gear_limits(plant, t, s, limit)
    beyond = gear_exceedances(plant, t, s, d, Ft)
    if strict:
        for b, found in enumerate(beyond):
            refuse_exceedances(f"run {b} ({kind if isinstance(kind, str) else kind[b]})", found)
    out = []
    for b in range(Y.shape[1]):
        out.append(GroundRun(kind if isinstance(kind, str) else kind[b], t, tuple(g.name for g in plant.gears),
                             Fs[:, b].T.copy(), Ft[:, b].T.copy(), s[:, b].T.copy(), limit[b].copy(),
                             xdd[:, b] @ pv, xdd[:, b, seat].copy(), plant.weight, Y[:, b].copy(),
                             method, beyond[b]))
    return out
