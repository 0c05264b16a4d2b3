"""Active landing gear: passive against each design over the runs.

:func:`compare` simulates the passive gear and each design
(:mod:`aircraft_ss.active.designs`) over a 1-cosine bump and an ISO 8608 random
runway (:mod:`aircraft_ss.active.runs`) and reports (:class:`ComparisonResult`) the
ISO 2631-1 ``Wk``-weighted seat acceleration, strokes, tyre deflections and
forces (:data:`METRICS`, SI; mm and kN in tables and plots).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import control
import numpy as np

from .._checks import check_speed, text_table
from .._limits import STEPS_ERROR, check_step, fastest_mode, fastest_modes
from ..algorithms.fastresponse import modal_forced_response
from ..algorithms.signals import subsystem
from ..comfort.iso2631 import evaluate as _comfort_evaluate
from ..excitation.inputs import delayed_runway_response, runway_geometry
from ..excitation.rideband import ISO2631_F_MAX, ride_band_cut, ride_band_plant
from ..model.core import Model
from ..model.statespace import output_groups
from ..results import Result
from .designs import ActiveDesign, as_design, passive_design
from .plant import ActivePlant, active_plant, role_outputs
from .runs import Run, default_runs

__all__ = [
    "ComparisonResult",
    "METRICS",
    "compare",
]


#: Metrics of :func:`compare`: key -> (label, SI unit, display unit, display factor).
METRICS = {
    "seat_a_w": ("seat a_w (Wk)", "m/s^2", "m/s^2", 1.0),
    "head_rms": ("head rms", "m/s^2", "m/s^2", 1.0),
    "cg_rms": ("CG rms", "m/s^2", "m/s^2", 1.0),
    "pitch_rms": ("pitch rms", "rad/s^2", "rad/s^2", 1.0),
    "stroke_peak": ("stroke peak", "m", "mm", 1e3),
    "stroke_rms": ("stroke rms", "m", "mm", 1e3),
    "tyre_peak": ("tyre peak", "m", "mm", 1e3),
    "force_peak": ("force peak", "N", "kN", 1e-3),
    "force_rms": ("force rms", "N", "kN", 1e-3),
}


def _rms(y):
    return float(np.sqrt(np.mean(np.square(y))))


def _simulate(design: ActiveDesign, run: Run, cl=None) -> control.TimeResponseData:
    cl = design.closed_loop if cl is None else cl
    U = np.zeros((cl.ninputs, run.time.size))
    for k, g in enumerate(run.ground_inputs):
        U[cl.input_labels.index(g)] = run.inputs[k]
    if design.dt:                     # sampled design: the runway at its sample times
        from .sampled import sampled_response

        return sampled_response(cl, run.time, U)
    return modal_forced_response(cl, run.time, U)


def _metrics(resp: control.TimeResponseData, plant: ActivePlant, occupant=None) -> dict[str, float]:
    labels = list(resp.output_labels)
    Y = np.asarray(resp.outputs)
    t = np.asarray(resp.time)

    def get(name):
        return Y[labels.index(name)]

    groups = output_groups(plant.model)
    strokes = np.array([get(o) for o in groups["stroke"]])
    tyres = np.array([get(o) for o in groups["tyre"]])
    forces = np.array([get(u) for u in plant.controls])
    role = {k: o if o in labels else None for k, o in role_outputs(plant.model, occupant).items()}
    out = {
        "seat_a_w": _comfort_evaluate(t, get(role["seat"]), "Wk").a_w if role["seat"] else math.nan,
        "head_rms": _rms(get(role["head"])) if role["head"] else math.nan,
        "cg_rms": _rms(get(role["bounce"])) if role["bounce"] else math.nan,
        "pitch_rms": _rms(get(role["pitch"])) if role["pitch"] else math.nan,
        "stroke_peak": float(np.abs(strokes).max()),
        "stroke_rms": max(_rms(s) for s in strokes),
        "tyre_peak": float(np.abs(tyres).max()),
        "force_peak": float(np.abs(forces).max()),
        "force_rms": max(_rms(f) for f in forces),
    }
    return out


def _runway_frd(design: ActiveDesign, output: str, omega, speed) -> control.FrequencyResponseData:
    """Response of ``output`` to one runway profile, tyres delayed by the wheelbase."""
    return delayed_runway_response(subsystem(design.closed_loop, [output]),
                                   runway_geometry(design.plant.model), omega, speed,
                                   name=design.name)


@dataclass(frozen=True, eq=False)
class ComparisonResult(Result):
    """Passive against active designs over taxi runs.

    Attributes
    ----------
    designs : dict
        Name -> :class:`ActiveDesign`, ``"passive"`` first.
    runs : tuple of Run
    metrics : dict
        ``(run name, design name)`` -> dict of :data:`METRICS` values (SI).
    responses : dict
        ``(run name, design name)`` -> ``control.TimeResponseData`` of the
        closed loop (every plant output and the forces).
    occupant : str or None
        The occupant whose seat and head the metrics are (None for a model
        without one).
    reductions : dict
        ``(run, design) ->`` the :class:`~aircraft_ss.algorithms.reduction.Residualised`
        of the closed loop that run stepped (the band and its error), or None
        where every mode was kept.
    """

    designs: dict
    runs: tuple
    metrics: dict
    responses: dict
    occupant: str | None = None
    reductions: dict = None

    def value(self, run: str, design: str, metric: str) -> float:
        """One metric (SI units), e.g. ``value("iso8608_C", "lqr", "seat_a_w")``.

        Parameters
        ----------
        run : str
            Name of one of ``runs`` (``"bump"``, ``"iso8608_C"``, ...).
        design : str
            Key of ``designs``, ``"passive"`` included.
        metric : str
            Key of :data:`METRICS`: ``"seat_a_w"``, ``"head_rms"``,
            ``"cg_rms"`` (m/s^2), ``"pitch_rms"`` (rad/s^2),
            ``"stroke_peak"``, ``"stroke_rms"``, ``"tyre_peak"`` (m),
            ``"force_peak"``, ``"force_rms"`` (N).

        Returns
        -------
        float
            The metric in its SI unit (m/s^2, rad/s^2, m or N; not the mm or
            kN of :meth:`table`); NaN if the model lacks the signal (e.g.
            ``head_rms`` without an occupant).

        Raises
        ------
        ValueError
            For an unknown run, design or metric.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> from aircraft_ss.active import bump_run, skyhook_design
        >>> model = paper_model()
        >>> res = compare(model, skyhook_design(model), [bump_run(model, duration=2.0)])
        >>> res.value("bump", "passive", "force_peak")     # no actuator force (N)
        0.0
        >>> res.value("bump", "skyhook", "seat_a_w") < res.value("bump", "passive", "seat_a_w")
        True
        """
        self._check(run, design, metric)
        return self.metrics[run, design][metric]

    def reduction(self, run: str, design: str, metric: str = "seat_a_w") -> float:
        """``1 - value(design) / value(passive)`` (0.25 is a 25 % reduction).

        Parameters
        ----------
        run : str
            Name of one of ``runs``.
        design : str
            Key of ``designs`` (``"passive"`` gives 0).
        metric : str, optional
            Key of :data:`METRICS`; default ``"seat_a_w"`` (the ISO 2631-1
            ``Wk``-weighted seat acceleration).

        Returns
        -------
        float
            Relative reduction of the metric against the passive plant (-):
            positive is better than passive, negative an increase.

        Raises
        ------
        ValueError
            For an unknown run, design or metric, or a metric that is zero for
            the passive plant (``"force_peak"``, ``"force_rms"``: passive has
            no actuator force, so there is nothing to reduce).

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> from aircraft_ss.active import bump_run, skyhook_design
        >>> model = paper_model()
        >>> res = compare(model, skyhook_design(model), [bump_run(model, duration=2.0)])
        >>> print(f"{res.reduction('bump', 'skyhook'):.2f}")    # seat a_w down 43 %
        0.43
        >>> res.reduction("bump", "passive")
        0.0
        """
        passive = self.value(run, "passive", metric)
        if passive == 0:
            raise ValueError(f"metric: {metric!r} is zero for the passive plant on run {run!r}; "
                             "no reduction to report (compare the values instead)")
        return 1.0 - self.value(run, design, metric) / passive

    def _check(self, run, design, metric):
        runs = [r.name for r in self.runs]
        if run not in runs:
            raise ValueError(f"run: unknown run {run!r}; have {', '.join(runs)}")
        if design not in self.designs:
            raise ValueError(f"design: unknown design {design!r}; have {', '.join(self.designs)}")
        if metric not in METRICS:
            raise ValueError(f"metric: unknown metric {metric!r}; have {', '.join(METRICS)}")

    def poles(self) -> dict[str, np.ndarray]:
        """Closed-loop poles (rad/s) of each design.

        Returns
        -------
        dict of str to ndarray of complex
            Design name (``"passive"`` first) -> :meth:`ActiveDesign.poles`,
            the closed-loop poles (rad/s) sorted by magnitude.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> from aircraft_ss.active import bump_run, skyhook_design
        >>> model = paper_model()
        >>> res = compare(model, skyhook_design(model), [bump_run(model, duration=2.0)])
        >>> {name: p.size for name, p in res.poles().items()}
        {'passive': 22, 'skyhook': 22}
        """
        return {k: d.poles() for k, d in self.designs.items()}

    def table(self, run: str | None = None) -> list[dict]:
        """The metrics of one run (or of every run) as table rows, one per metric (SI).

        Parameters
        ----------
        run : str, optional
            Name of one of ``runs``; default every run, each row then
            starting with its ``run``.

        Returns
        -------
        list of dict
            One row per :data:`METRICS` entry: ``metric`` (its key),
            ``label``, ``unit`` (SI: m/s^2, rad/s^2, m, N) and one value per
            design name (in ``unit``); then the row ``metric =
            "seat_a_w_change"`` (unit ``"%"``, ``-100 * reduction``).

        Raises
        ------
        ValueError
            For an unknown run.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> from aircraft_ss.active import bump_run, skyhook_design
        >>> model = paper_model()
        >>> res = compare(model, skyhook_design(model), [bump_run(model, duration=2.0)])
        >>> row = res.table("bump")[0]
        >>> row["metric"], row["unit"], row["skyhook"] < row["passive"]
        ('seat_a_w', 'm/s^2', True)
        """
        if run is None:
            return [{"run": r.name, **row} for r in self.runs for row in self.table(r.name)]
        self._check(run, "passive", "seat_a_w")
        rows = [{"metric": key, "label": label, "unit": unit,
                 **{d: float(self.metrics[run, d][key]) for d in self.designs}}
                for key, (label, unit, _, _) in METRICS.items()]
        rows.append({"metric": "seat_a_w_change", "label": "seat a_w change", "unit": "%",
                     **{d: -100 * self.reduction(run, d) + 0.0 for d in self.designs}})
        return rows

    def text(self, run: str | None = None) -> str:
        """The metric table of one run as text, designs as columns (mm, kN for strokes and forces).

        Parameters
        ----------
        run : str, optional
            Name of one of ``runs``; default every run's table, then the
            closed-loop poles of each design (also ``str()``).

        Returns
        -------
        str
            The run's description, then one row per :data:`METRICS` entry in
            its display unit (m/s^2, rad/s^2; mm for strokes and tyre
            deflections, kN for forces) and a last row ``"seat a_w change
            (%)"`` (``-100 * reduction``, negative is a reduction), one
            column per design.

        Raises
        ------
        ValueError
            For an unknown run.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> from aircraft_ss.active import bump_run, skyhook_design
        >>> model = paper_model()
        >>> res = compare(model, skyhook_design(model), [bump_run(model, duration=2.0)])
        >>> print(res.text("bump"))
        run 'bump': 1-cosine 50 mm x 6 m; 2.0 s at 10 m/s, dt = 0.002 s
        metric  passive  skyhook
        ...
        seat a_w change (%)  +0.0  -43.5
        """
        if run is None:
            parts = [self.text(r.name) for r in self.runs]
            lines = []
            for k, p in self.poles().items():
                mag = np.abs(p)
                zeta = -p.real / np.where(mag > 0, mag, 1.0)
                lines.append(f"  {k}: {p.size} poles, max Re {p.real.max():.3g} rad/s, "
                             f"least damping ratio {zeta.min():.3f}")
            return "\n\n".join(parts) + "\n\nclosed-loop poles\n" + "\n".join(lines)
        self._check(run, "passive", "seat_a_w")
        names = list(self.designs)
        rows = []
        for key, (label, _, unit, factor) in METRICS.items():
            rows.append([f"{label} ({unit})"] + [f"{self.metrics[run, d][key] * factor:.3f}"
                                                 for d in names])
        rows.append(["seat a_w change (%)"] + [f"{-100 * self.reduction(run, d) + 0.0:+.1f}"
                                               for d in names])
        run_obj = next(r for r in self.runs if r.name == run)
        return f"{run_obj}\n" + text_table(["metric"] + names, rows)

    def headline(self) -> str:
        """One line: the designs and runs compared.

        Returns
        -------
        str
        """
        return (f"{', '.join(self.designs)} over {len(self.runs)} run(s): "
                f"{', '.join(r.name for r in self.runs)}")

    def verdicts(self) -> list[str]:
        """The seat ``a_w`` change of each active design on each run, in words.

        Returns
        -------
        list of str
        """
        return [f"{d} on {r.name}: seat a_w {-100 * self.reduction(r.name, d):+.1f} % against passive"
                for r in self.runs for d in self.designs if d != "passive"]

    def bode(self, output: str | None = None, omega=None, speed: float | None = None, *,
             fig=None, ax=None):
        """Bode plot from one runway profile to ``output``, passive against each design.

        Parameters
        ----------
        output : str, optional
            A closed-loop output (default the occupant's head acceleration,
            m/s^2 per m).
        omega : array_like, optional
            Frequencies (rad/s); default
            :func:`aircraft_ss.algorithms.grids.omega_grid` (0.1-100 Hz).
        speed : float, optional
            Taxi speed for the wheelbase delay (m/s); default the first
            run's.
        fig : matplotlib.figure.Figure, optional
            Figure to draw in (default a new one).
        ax : array of two matplotlib.axes.Axes, optional
            Magnitude and phase axes to draw in instead.

        Returns
        -------
        control.ControlPlot
            Magnitude (unit of ``output`` per metre of runway) and phase
            (deg) against frequency (Hz), one line style per design, the
            phases on consistent branches (:func:`aircraft_ss.plotting.bode`).
        """
        from ..algorithms.grids import omega_grid
        from ..plotting import bode, signal_label, signal_unit

        any_design = next(iter(self.designs.values()))
        if output is None:
            output = role_outputs(any_design.plant.model, self.occupant)["head"]
        if output not in any_design.closed_loop.output_labels:
            raise ValueError(f"output: unknown signal {output!r}; have "
                             f"{', '.join(any_design.closed_loop.output_labels)}")
        speed = self.runs[0].speed if speed is None else check_speed(speed)
        omega = omega_grid() if omega is None else np.asarray(omega, float)
        frds = [_runway_frd(d, output, omega, speed) for d in self.designs.values()]
        model = any_design.plant.model
        unit = signal_unit(model, output)
        words = signal_label(model, output)
        return bode([(np.asarray(fr.omega) / (2 * np.pi), np.asarray(fr.complex).reshape(-1), name)
                     for fr, name in zip(frds, self.designs)],
                    magnitude_label=f"|{output} / r| ({unit}/m)",
                    title=f"runway height to {words.split(' [')[0]} at {speed:g} m/s, "
                          f"passive and active gear [r -> {output}]", fig=fig, ax=ax)


def comparison_result_plot(result, run=None, signal=None, *, ax=None, fig=None):
    """Time histories of one signal for every design.

    Parameters
    ----------
    result : ComparisonResult
        The result to draw.
    run : str, optional
        Name of one of ``runs``; default the first run.
    signal : str, optional
        A closed-loop output: any plant output (SI: m, rad, m/s, rad/s,
        m/s^2, rad/s^2) or actuator force (N); default the occupant's
        seat acceleration (m/s^2).
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One line per design against time (s), told apart by line style,
        with a legend; displacements in mm or micrometres as the data ask.

    Raises
    ------
    ValueError
        For an unknown run or signal.
    """
    from ..plotting import STYLES, control_plot, display_scale, signal_label, signal_unit
    from ..results import plot_axes

    run = result.runs[0].name if run is None else run
    result._check(run, "passive", "seat_a_w")
    model = next(iter(result.designs.values())).plant.model
    if signal is None:
        signal = role_outputs(result.designs["passive"].plant.model, result.occupant)["seat"]
    data = {}
    for d in result.designs:
        r = result.responses[run, d]
        labels = list(r.output_labels)
        if signal not in labels:
            raise ValueError(f"signal: unknown signal {signal!r}; have {', '.join(labels)}")
        data[d] = (r.time, np.asarray(r.outputs)[labels.index(signal)])
    unit = signal_unit(model, signal)
    factor, unit = display_scale(np.concatenate([y for _, y in data.values()]), unit)
    ax = plot_axes(ax, fig)
    lines = []
    for k, (d, (t, y)) in enumerate(data.items()):
        color, ls, _ = STYLES[k % len(STYLES)]
        lines.extend(ax.plot(t, factor * y, color=color, ls=ls, lw=1.0, label=d))
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{signal_label(model, signal)} ({unit})")
    ax.set_title(f"run {run!r}: passive and active gear", fontsize="medium")
    ax.grid(alpha=0.3)
    legend = ax.legend(fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def compare(model: Model, designs, runs: Sequence[Run] | None = None, *,
            occupant: str | None = None, band="auto") -> ComparisonResult:
    r"""Compare the passive plant against active designs over taxi runs.

    Parameters
    ----------
    model : Model
        The model every design was built for.
    designs : ActiveDesign, sequence of ActiveDesign or mapping name -> ActiveDesign
        The designs; the passive plant (:func:`passive_design`) is added as
        ``"passive"``. Any kind :func:`~aircraft_ss.active.designs.as_design`
        takes: skyhook, LQR, LQG, an H2 or H-infinity design of
        :mod:`aircraft_ss.active.robust` (its ``.design``), or a user
        controller (a python-control LTI system from plant outputs to the
        actuators).
    runs : sequence of Run, optional
        Default :func:`default_runs` (a 50 mm x 6 m 1-cosine bump and an
        ISO 8608 class C runway, 30 s, both at 10 m/s) at a 2 ms step, halved
        until the fastest closed-loop mode up to the band (80 Hz for
        ``"auto"``) has at least 10 steps per period; the modes above are
        the band's (kept if the step samples them and the error needs them,
        else residualised, each run's ``band`` said in ``reductions``). With
        ``band="auto"`` the step is halved further, to 1/16 of 2 ms at most,
        until it samples every mode a loop keeps to meet the ride-band
        tolerance, so that the default runs meet it.
    occupant : str, optional
        The occupant (:attr:`Model.topology`) whose seat and head give
        ``seat_a_w`` and ``head_rms``; default the first declared.
    band : "auto", float or None, optional
        The closed-loop modes the runs keep
        (:func:`aircraft_ss.excitation.ride_band_plant`): by default the
        modes up to the lowest cut within the ride-band tolerance that a
        run's step samples are kept and the oscillatory ones above are
        residualised (a beam fuselage's element modes; what was chosen is in
        ``reductions``); None keeps every mode.

    Returns
    -------
    ComparisonResult
        Per run and design: ``seat_a_w`` (ISO 2631-1 ``Wk``-weighted r.m.s.
        of the occupant's seat acceleration over the record, m/s^2),
        ``head_rms``, ``cg_rms`` (fuselage bounce)
        (m/s^2), ``pitch_rms`` (rad/s^2), ``stroke_peak``, ``stroke_rms``
        (largest over the gears, m), ``tyre_peak`` (m, change of compression
        from static), ``force_peak``, ``force_rms`` (largest over the
        actuators, N).

    Raises
    ------
    ValueError
        If a design is not an :class:`ActiveDesign`, belongs to another model,
        or has a duplicate or reserved name, or a run does not match the model.

    Notes
    -----
    r.m.s. values are :math:`\sqrt{\frac{1}{N}\sum y_k^2}` about the static
    equilibrium; closed loops are simulated with
    :func:`aircraft_ss.algorithms.fastresponse.modal_forced_response` (first-order
    hold on the runway inputs); a sampled-data design
    (:func:`aircraft_ss.active.sampled.discretize`) at its own sample times,
    the runway interpolated to them and held over each sample
    (:func:`aircraft_ss.active.sampled.sampled_response`).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import rough_run, skyhook_design
    >>> model = paper_model()
    >>> runs = [rough_run(model, duration=5.0)]
    >>> res = compare(model, [skyhook_design(model)], runs)
    >>> list(res.designs)
    ['passive', 'skyhook']
    >>> res.value("iso8608_C", "skyhook", "seat_a_w") < res.value("iso8608_C", "passive", "seat_a_w")
    True
    """
    if not isinstance(model, Model):
        raise ValueError(f"model: expected an aircraft_ss Model, got {type(model).__name__}")
    if isinstance(designs, ActiveDesign) or hasattr(designs, "generalized_plant") \
            or isinstance(designs, control.LTI):
        designs = [designs]
    if isinstance(designs, Mapping):
        items = [(k, as_design(d, model)) for k, d in designs.items()]
    elif isinstance(designs, (str, bytes)) or not isinstance(designs, Iterable):
        raise ValueError(f"designs: expected an ActiveDesign, a sequence of them or a mapping "
                         f"name -> ActiveDesign, got {designs!r}")
    else:
        items = []
        for d in designs:
            if not (isinstance(d, (ActiveDesign, control.LTI)) or hasattr(d, "generalized_plant")):
                raise ValueError(f"designs: expected ActiveDesign entries (or H2/H-infinity designs, "
                                 f"LTI controllers), got {type(d).__name__}")
            d = as_design(d, model)
            items.append((d.name, d))
    out = {}
    for key, d in items:
        if not isinstance(d, ActiveDesign):
            raise ValueError(f"designs[{key!r}]: expected an ActiveDesign, got {type(d).__name__}")
        if key == "passive" or key in out:
            raise ValueError(f"designs: duplicate or reserved name {key!r}")
        m = d.plant.model
        if m is not model and not (m.n == model.n and np.array_equal(m.M, model.M)
                                   and np.array_equal(m.K, model.K)
                                   and np.array_equal(m.C, model.C)):
            raise ValueError(f"designs[{key!r}]: built for another model")
        out[key] = d
    plant = active_plant(model)
    designs = {"passive": passive_design(plant), **out}
    reductions = {}

    def loop(d, dt, argument="t"):
        return ride_band_plant(model, d.closed_loop, dt, band, argument=argument)

    def resolved(d):
        # the fastest closed-loop mode the default step must resolve: every one with band=None,
        # else those up to the band (80 Hz for "auto"; the modes above are the band's to keep
        # or residualise at the step, ride_band_plant)
        if band is None:
            return fastest_mode(d.closed_loop.A)
        top = 2 * np.pi * (ISO2631_F_MAX if isinstance(band, str) else float(band))
        im = np.abs(np.linalg.eigvals(np.asarray(d.closed_loop.A, dtype=float)).imag)
        return float(im[im <= top * (1 + 1e-12)].max(initial=0.0))

    omega_max = max(resolved(d) for d in designs.values() if not d.dt)
    if runs is None:
        # 2 ms, or the power-of-two fraction of it that gives the fastest closed-loop
        # mode of the ride band at least 10 steps per period (python-control users rerun
        # with finer runs)
        dt = 2e-3
        while omega_max > 0 and dt > 2 * np.pi / omega_max / 10:
            dt /= 2
        if isinstance(band, str):
            # and finer, down to 1/16 of it, while a loop's ride-band cut (the modes the
            # tolerance needs) is not sampled: the runs then meet the tolerance
            need = max((ride_band_cut(model, d.closed_loop) for d in designs.values() if not d.dt),
                       default=0.0)
            while need > 0 and dt * STEPS_ERROR * need > 1 and dt > 2e-3 / 16:
                dt /= 2
        runs = default_runs(model, dt)
    runs = tuple(runs)
    if not runs:
        raise ValueError("runs: give at least one Run")
    for r in runs:
        if not isinstance(r, Run):
            raise ValueError(f"runs: expected Run entries, got {type(r).__name__}")
        if tuple(r.ground_inputs) != tuple(model.ground_inputs):
            raise ValueError(f"runs: run {r.name!r} drives {r.ground_inputs}, the model has "
                             f"{model.ground_inputs}")
    if len({r.name for r in runs}) != len(runs):
        raise ValueError("runs: run names must be unique")
    occ = model.topology.occupant(occupant).name if (
        model.topology.occupants or occupant is not None) else None
    loops = {}
    for r in runs:
        dt = float(r.time[1] - r.time[0])
        for k, d in designs.items():
            loops[r.name, k], reductions[r.name, k] = (
                (d.closed_loop, None) if band is None else loop(d, dt, f"runs: run {r.name!r}"))
        # modes kept above the ride band for their share of the stated error need not be resolved
        fast = {k: fastest_modes(loops[r.name, k].A, ISO2631_F_MAX) for k in designs}
        watched = max(w[1] if getattr(reductions[r.name, k], "judged", None) else w[0]
                      for k, w in fast.items())
        check_step(dt, max(w[0] for w in fast.values()), f"runs: run {r.name!r}", stacklevel=3,
                   omega_watched=watched)
    metrics, responses = {}, {}
    for r in runs:
        for k, d in designs.items():
            resp = _simulate(d, r, loops[r.name, k])
            responses[r.name, k] = resp
            metrics[r.name, k] = _metrics(resp, d.plant, occ)
    return ComparisonResult(designs, runs, metrics, responses, occ, reductions)
