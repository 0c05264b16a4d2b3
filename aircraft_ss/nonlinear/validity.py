"""Where the linear model holds: linear against nonlinear bumps and landings."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import positive
from ..exceptions import ModelError
from ..results import Result
from .scenarios import landing_run, taxi_runs

if TYPE_CHECKING:
    from .plant import GroundPlant

__all__ = ['LinearComparison', 'compare_bumps', 'compare_landings']


# ---------------------------------------------------------------------------
# linear against nonlinear


@dataclass(frozen=True, eq=False)
class LinearComparison(Result):
    """Peaks of nonlinear runs beside the linear plant's, over an amplitude.

    Attributes
    ----------
    kind : str
        ``"bump height (m)"`` or ``"sink rate (m/s)"``.
    amplitude : ndarray
        Bump heights (m) or sink rates (m/s).
    nonlinear, linear : ndarray, shape (len(amplitude), 2)
        Peak dynamic strut load over all gears (N, the load less the static
        one) and peak pilot-station acceleration (m/s^2).
    tolerance : float
        Relative difference that marks the linear model invalid (-).
    out_of_model : ndarray of bool, shape (len(amplitude),), optional
        Whether the nonlinear run at each amplitude leaves the gear model
        (``GroundRun.exceedances``: a strut on its bottoming stop, a tyre
        beyond its data); None where not recorded.
    """

    kind: str
    amplitude: np.ndarray
    nonlinear: np.ndarray
    linear: np.ndarray
    tolerance: float = 0.1
    out_of_model: np.ndarray = None

    def _beyond(self) -> np.ndarray:
        return (np.zeros(len(self.amplitude), bool) if self.out_of_model is None
                else np.asarray(self.out_of_model, bool))

    @property
    def difference(self) -> np.ndarray:
        """``|nonlinear - linear| / linear`` per amplitude and figure (-)."""
        return np.abs(self.nonlinear - self.linear) / np.abs(self.linear)

    @property
    def limit(self):
        """Smallest amplitude where either figure parts by more than the tolerance, or None."""
        bad = np.flatnonzero((self.difference > self.tolerance).any(axis=1))
        return float(self.amplitude[bad[0]]) if bad.size else None

    def table(self) -> list[dict]:
        """One row per amplitude (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``amplitude`` (m or m/s), ``strut_nonlinear`` and ``strut_linear``
            (peak dynamic strut load, N), ``pilot_nonlinear`` and
            ``pilot_linear`` (m/s^2), their relative ``strut_difference`` and
            ``pilot_difference`` (-), ``valid`` (both within the tolerance),
            ``out_of_model`` (the nonlinear run leaves the gear model).
        """
        return [{"amplitude": float(a), "strut_nonlinear": float(nl[0]), "strut_linear": float(li[0]),
                 "pilot_nonlinear": float(nl[1]), "pilot_linear": float(li[1]),
                 "strut_difference": float(d[0]), "pilot_difference": float(d[1]),
                 "valid": bool((d <= self.tolerance).all()), "out_of_model": bool(o)}
                for a, nl, li, d, o in zip(self.amplitude, self.nonlinear, self.linear, self.difference,
                                           self._beyond())]

    def text(self) -> str:
        """Readable table (kN, m/s^2, %).

        Returns
        -------
        str
        """
        rows = [f"{self.kind:>16}{'strut nl kN':>13}{'lin kN':>9}{'diff %':>8}"
                f"{'pilot nl':>10}{'lin':>8}{'diff %':>8}"]
        for a, nl, li, d in zip(self.amplitude, self.nonlinear, self.linear, self.difference):
            rows.append(f"{a:>16.4g}{nl[0] / 1e3:>13.2f}{li[0] / 1e3:>9.2f}{100 * d[0]:>8.1f}"
                        f"{nl[1]:>10.3f}{li[1]:>8.3f}{100 * d[1]:>8.1f}")
        bad = self.amplitude[(self.difference > self.tolerance).any(axis=1)]
        rows.append(f"linear model within {100 * self.tolerance:g} % " + (
            "except at " + ", ".join(f"{a:g}" for a in bad) if bad.size else "over the whole range"))
        return "\n".join(rows + self.verdicts())

    def verdicts(self) -> list[str]:
        """``OUT OF MODEL`` with the amplitudes whose nonlinear runs leave the gear model, or nothing.

        Returns
        -------
        list of str
        """
        out = self.amplitude[self._beyond()]
        if not out.size:
            return []
        return [f"OUT OF MODEL at {', '.join(f'{a:g}' for a in out)}: the nonlinear runs leave the gear "
                f"model there (a strut on its bottoming stop or a tyre beyond its data); their loads are "
                f"not those of a real gear"]

    def headline(self) -> str:
        """One line: the amplitudes compared.

        Returns
        -------
        str
        """
        return (f"nonlinear against linear peaks over {len(self.amplitude)} values of the {self.kind}, "
                f"tolerance {self.tolerance:.0%}")


def linear_comparison_plot(result, *, ax=None, fig=None):
    """Relative difference (%) of both figures against the amplitude.

    Parameters
    ----------
    result : LinearComparison
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        The two differences (%) against the amplitude (m or m/s), and
        the tolerance as a black dashed line, with a legend.
    """
    from ..plotting import STYLES
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    lines = []
    for k, (marker, label) in enumerate((("o", "peak dynamic strut load"),
                                         ("s", "peak pilot-station acceleration"))):
        color, ls, _ = STYLES[k % len(STYLES)]
        lines.extend(ax.plot(result.amplitude, 100 * result.difference[:, k], color=color, ls=ls,
                             marker=marker, lw=1.0, label=label))
    lines.append(ax.axhline(100 * result.tolerance, color="k", ls="--", lw=0.8,
                            label=f"tolerance {100 * result.tolerance:g} %"))
    return finish_plot(ax, lines, xlabel=result.kind, ylabel="nonlinear vs linear (%)")


def _linear_outputs(plant):
    """The linear plant's stroke output of each gear and the first occupant's floor output, from the roles."""
    from ..model.naming import floor_outputs, short_names

    model = plant.model
    key = short_names(link.actuator for link in model.description.links if link.actuator)
    floors = floor_outputs(model)
    if not floors:
        raise ModelError("the linear comparison needs an occupant on a fuselage point (the occupant "
                         "role, [occupants.<name>] with its point)")
    return ([f"stroke_{key[g.actuator]}" for g in plant.gears],
            floors.get(model.topology.occupant().name, next(iter(floors.values()))))


def compare_bumps(plant: GroundPlant, heights, speed=20.0, length=5.0, dt=5e-4,
                  tolerance=0.1) -> LinearComparison:
    """Nonlinear against linear taxi runs over 1-cosine bumps of growing height.

    Parameters
    ----------
    plant : GroundPlant
    heights : array_like
        Bump heights (m), > 0.
    speed : float, optional
        Ground speed (m/s); default 20.
    length : float, optional
        Bump length (m); default 5; not shorter than any tyre's
        ``contact_length`` where the tyre data give it.
    dt : float, optional
        RK4 step (s); the linear run uses the same times.
    tolerance : float, optional
        Relative difference that marks the linear model invalid; default 0.1.

    Returns
    -------
    LinearComparison
    """
    from ..excitation.inputs import taxi as linear_taxi
    from ..excitation.profiles import one_minus_cosine

    tolerance = positive("tolerance", tolerance, "-")
    heights = np.atleast_1d(np.asarray(heights, dtype=float))
    length = positive("length", length, "m")
    for gear, law in zip(plant.gears, plant.laws):
        if law.tyre.contact_length is not None and length < law.tyre.contact_length:
            raise ValueError(f"length = {length:g} m is shorter than the contact length "
                             f"{law.tyre.contact_length:g} m of gear {gear.name!r}'s tyre: a point contact "
                             f"does not describe a bump shorter than the footprint (the tyre envelops it)")
    total = length + 25.0
    bumps = [one_minus_cosine(h, length, total_length=total) for h in heights]
    runs = taxi_runs(plant, bumps, speed, dt=dt)
    model = plant.model
    if any(g.actuator is None for g in plant.gears):
        raise ModelError("compare_bumps needs a stroke output, i.e. an actuator, on every gear")
    strokes, floor = _linear_outputs(plant)
    k = np.array([l.strut.stiffness(l.static_stroke) for l in plant.laws])
    c = np.array([l.strut.damping for l in plant.laws])
    nl, li = [], []
    for bump, run in zip(bumps, runs):
        lin = linear_taxi(model, bump, speed, t=run.time, extend=True)
        out = dict(zip(lin.output_labels, lin.outputs))
        s = np.array([out[name] for name in strokes])
        sd = np.gradient(s, run.time, axis=1)
        nl.append([np.abs(run.strut_force - np.array([l.static_load for l in plant.laws])[:, None]).max(),
                   run.pilot_peak])
        li.append([np.abs(k[:, None] * s + c[:, None] * sd).max(), np.abs(out[floor]).max()])
    return LinearComparison("bump height (m)", heights, np.array(nl), np.array(li), tolerance,
                            np.array([not run.within_model for run in runs]))


def compare_landings(plant: GroundPlant, sink_rates, duration=1.0, dt=2.5e-4,
                     tolerance=0.1) -> LinearComparison:
    """Nonlinear landings against :func:`aircraft_ss.excitation.landing_impact`, over the sink rate.

    Parameters
    ----------
    plant : GroundPlant
    sink_rates : array_like
        Sink rates at touchdown (m/s), > 0.
    duration : float, optional
        Run length (s); default 1.
    dt : float, optional
        RK4 step (s); the linear run uses the same times.
    tolerance : float, optional
        Relative difference that marks the linear model invalid; default 0.1.

    Returns
    -------
    LinearComparison
        The nonlinear figures are the peak strut load (lift equal to weight,
        so the gear starts unloaded) and pilot-station acceleration; the
        linear ones the peak strut load above the static one and the peak
        floor acceleration of the linear impact (weight carried from the
        first instant, tyres that may pull).
    """
    from ..excitation.inputs import landing_impact

    tolerance = positive("tolerance", tolerance, "-")
    rates = np.atleast_1d(np.asarray(sink_rates, dtype=float))
    model = plant.model
    if any(g.actuator is None for g in plant.gears):
        raise ModelError("compare_landings needs a stroke output, i.e. an actuator, on every gear")
    strokes, floor = _linear_outputs(plant)
    k = np.array([l.strut.stiffness(l.static_stroke) for l in plant.laws])
    c = np.array([l.strut.damping for l in plant.laws])
    nl, li, beyond = [], [], []
    for vs in rates:
        run = landing_run(plant, vs, duration=duration, dt=dt)
        beyond.append(not run.within_model)
        lin = landing_impact(model, vs, run.time)
        out = dict(zip(lin.output_labels, lin.outputs))
        s = np.array([out[name] for name in strokes])
        sd = np.gradient(s, run.time, axis=1)
        nl.append([run.strut_force.max(), run.pilot_peak])
        li.append([np.abs(k[:, None] * s + c[:, None] * sd).max(), np.abs(out[floor]).max()])
    return LinearComparison("sink rate (m/s)", rates, np.array(nl), np.array(li), tolerance, np.array(beyond))
