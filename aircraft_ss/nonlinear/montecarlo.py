"""Monte Carlo runs of the nonlinear gear over many runway profiles, serially or in parallel."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import positive
from ..results import Result
from .groundrun import PILOT_LIMIT
from .integrators import resolve_method
from .scenarios import taxi_runs

if TYPE_CHECKING:
    from .plant import GroundPlant

__all__ = ['monte_carlo', 'MonteCarloResult']


@dataclass(frozen=True, eq=False)
class MonteCarloResult(Result):
    """Figures of a set of nonlinear taxi runs.

    Attributes
    ----------
    gears : tuple of str
    peak_strut_load : ndarray, shape (runs, n_gears)
        N.
    load_factor : ndarray, shape (runs,)
        Peak ground load over weight (-).
    airborne_time : ndarray, shape (runs, n_gears)
        s.
    pilot_peak : ndarray, shape (runs,)
        Peak pilot-station acceleration (m/s^2).
    a_w : ndarray, shape (runs,)
        ISO 2631-1 weighted r.m.s. seat acceleration (m/s^2).
    method : str
        How the runs were integrated, ``"<method> (<engine>)"``.
    out_of_model : ndarray of int, shape (runs,), optional
        Gear limits each run exceeded (its ``GroundRun.exceedances``: a strut
        on its bottoming stop, a tyre beyond its ``max_deflection``, a load
        factor beyond the plant's ``load_factor_limit``); 0 within the gear
        model. None where not recorded.
    """

    gears: tuple
    peak_strut_load: np.ndarray
    load_factor: np.ndarray
    airborne_time: np.ndarray
    pilot_peak: np.ndarray
    a_w: np.ndarray
    method: str = ""
    out_of_model: np.ndarray | None = None

    def verdicts(self) -> list[str]:
        """``OUT OF MODEL`` with the number of runs that left the gear model, or nothing.

        Returns
        -------
        list of str
        """
        if self.out_of_model is None or not np.any(self.out_of_model):
            return []
        bad = int(np.count_nonzero(self.out_of_model))
        return [f"OUT OF MODEL: {bad} of {len(self.load_factor)} runs exceeded a gear limit (runs "
                f"{', '.join(str(k) for k in np.flatnonzero(self.out_of_model)[:10])}"
                f"{', ...' if bad > 10 else ''}); their loads are not those of a real gear"]

    def table(self) -> list[dict]:
        """One row per run (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``run`` (index), ``load_factor`` (-), ``pilot_peak`` (m/s^2),
            ``a_w`` (m/s^2), ``out_of_model`` (gear limits exceeded, where
            recorded) and, per gear ``g``, ``peak_strut_load_<g>`` (N) and
            ``airborne_time_<g>`` (s).
        """
        out = []
        for k in range(len(self.load_factor)):
            row = {"run": k, "load_factor": float(self.load_factor[k]),
                   "pilot_peak": float(self.pilot_peak[k]), "a_w": float(self.a_w[k])}
            if self.out_of_model is not None:
                row["out_of_model"] = int(self.out_of_model[k])
            for i, g in enumerate(self.gears):
                row[f"peak_strut_load_{g}"] = float(self.peak_strut_load[k, i])
                row[f"airborne_time_{g}"] = float(self.airborne_time[k, i])
            out.append(row)
        return out

    def text(self) -> str:
        """Mean and largest figures over the runs (kN, -, s, m/s^2).

        Returns
        -------
        str
        """
        rows = [f"{len(self.load_factor)} runs: load factor mean {self.load_factor.mean():.3f}, "
                f"max {self.load_factor.max():.3f}; pilot station over 0.4 g in "
                f"{int((self.pilot_peak > PILOT_LIMIT).sum())} runs; seat a_w mean {self.a_w.mean():.3g} m/s^2"
                + (f" (integrated by {self.method})" if self.method else "")
                + ("" if self.out_of_model is None or not np.any(self.out_of_model) else
                   f"; OUT OF MODEL in {int(np.count_nonzero(self.out_of_model))} runs")]
        for i, g in enumerate(self.gears):
            rows.append(f"  {g:<8} peak strut load max {self.peak_strut_load[:, i].max() / 1e3:8.2f} kN, "
                        f"airborne max {self.airborne_time[:, i].max():.3f} s")
        return "\n".join(rows)


def monte_carlo_result_plot(result, *, ax=None, fig=None):
    """Histogram of the load factor (-) over the runs.

    Parameters
    ----------
    result : MonteCarloResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        The histogram's bars (number of runs per load-factor bin).
    """
    from ..plotting import STYLES
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    _, _, bars = ax.hist(result.load_factor, bins="auto", color=STYLES[0][0])
    return finish_plot(ax, list(bars), xlabel="load factor (-)", ylabel="runs (-)", legend=False)


def _summaries(plant, profiles, speed, duration, dt, tracks, engine="auto", method="auto"):
    runs = taxi_runs(plant, profiles, speed, duration, dt, tracks, engine, method)
    comfort = [r.comfort for r in runs]          # a property that filters the run: once each
    return (np.array([r.peak_strut_load for r in runs]), np.array([r.load_factor for r in runs]),
            np.array([r.airborne_time for r in runs]), np.array([r.pilot_peak for r in runs]),
            np.array([c.a_w if c is not None else math.nan for c in comfort]),
            np.array([len(r.exceedances) for r in runs], dtype=int))


def monte_carlo(plant: GroundPlant, profiles, speed, duration=None, dt=1e-3, tracks=1, batch=16,
                executor=None, engine="auto", method="auto") -> MonteCarloResult:
    """Nonlinear taxi runs over many runways, in batches, optionally in parallel.

    Parameters
    ----------
    plant : GroundPlant
    profiles : sequence of Profile (or pairs for ``tracks=2``)
        One runway realisation per run (e.g. ``runway.iso8608`` with seeds).
    speed : float
        Ground speed (m/s).
    duration : float, optional
        Run length (s); default as :func:`taxi_runs`.
    dt : float, optional
        Step (s); default 1 ms.
    tracks : {1, 2, 3}, optional
    batch : int, optional
        Runs integrated together (vectorised) per task; default 16.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Runs the batches (``executor.map``); default serial. A process pool,
        a ``dask.distributed`` client or its ``get_executor()`` give the same
        results: the batches are the same either way. A client is sent the
        plant once (``client.scatter(plant, broadcast=True)``) and the runways
        directly to its workers; the others get the plant with every batch.
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`integrate`; ``"auto"`` is resolved here, in the calling
        process, and the workers use that engine (so that they compute what
        the serial run computes; a worker without numba then refuses
        ``"numba"``).
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

    Returns
    -------
    MonteCarloResult
    """
    profiles = list(profiles)
    if not profiles:
        raise ValueError("profiles must hold at least one runway")
    if not (isinstance(batch, int) and batch > 0):
        raise ValueError(f"batch must be a positive integer, got {batch!r}")
    if duration is None:
        from ..excitation.inputs import runway_geometry

        V = positive("speed", speed, "m/s")
        length = min(min(p.length for p in ([q] if tracks == 1 else q)) for q in profiles)
        duration = (length + runway_geometry(plant.model).wheelbase) / V
    method, engine = resolve_method(plant, method, engine)
    chunks = [profiles[i:i + batch] for i in range(0, len(profiles), batch)]
    args = ([plant] * len(chunks), chunks, [speed] * len(chunks), [duration] * len(chunks),
            [dt] * len(chunks), [tracks] * len(chunks), [engine] * len(chunks), [method] * len(chunks))
    if executor is None:
        parts = list(map(_summaries, *args))
    elif callable(getattr(executor, "scatter", None)) and callable(getattr(executor, "gather", None)):
        # a dask.distributed Client: the plant goes to every worker once, not with every task,
        # and the runways to the workers directly, not through the scheduler's task graph
        shared = executor.scatter(plant, broadcast=True)
        runways = executor.scatter(chunks)
        parts = executor.gather(executor.map(_summaries, [shared] * len(chunks), runways, *args[2:],
                                             pure=False))
    else:
        parts = list(executor.map(_summaries, *args))
    cat = [np.concatenate([p[i] for p in parts]) for i in range(6)]
    return MonteCarloResult(tuple(g.name for g in plant.gears), *cat[:5], method=f"{method} ({engine})",
                            out_of_model=cat[5])
