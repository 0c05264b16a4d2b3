"""Pilot populations: the occupant chain, seat-to-head transmissibility, Monte Carlo.

- :func:`occupant` -- the seat, the bodies it carries and the links of an
  occupant (the roles of :mod:`aircraft_ss.model.roles`);
- :func:`seat_base_transmissibility` -- seat-to-head transmissibility of one
  model, on :func:`aircraft_ss.analysis.transmissibility.base_transmissibility`, the
  package's one seat-to-head kernel;
- :func:`pilot_population` -- a Monte Carlo population of pilots (masses and
  stiffnesses of the occupant bodies and links drawn at random) and the
  distribution of natural frequencies (batched, by
  :mod:`aircraft_ss.analysis.sweeps`) and of the seat-to-head transmissibility peak
  (:func:`aircraft_ss.algorithms.peaks.largest_peak`),
  :class:`PopulationResult`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np

from ..algorithms.peaks import largest_peak
from ..exceptions import ModelError
from ..model.assembly import assemble
from ..results import Result
from .sweeps import as_description, solve_variants, sweep_design
from .transmissibility import base_transmissibility

if TYPE_CHECKING:
    from ..model.description import Description

__all__ = [
    "seat_base_transmissibility",
    "PopulationResult",
    "pilot_population",
    "occupant_chain",
]

def occupant_chain(model, name: str | None = None) -> tuple[str, tuple[str, ...], tuple[str, ...]]:
    """The seat, the bodies it carries and the links of an occupant.

    Parameters
    ----------
    model : Model or Description
        A model (or description) with an occupant; any variant that keeps it.
    name : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    seat : str
        DOF of the occupant body attached to the structure (or to the floor
        input); ``"y_s"`` for the paper model.
    carried : tuple of str
        The other occupant DOFs, the head last (pelvis, lower torso, upper
        torso, head).
    links : tuple of str
        Links attached to one of the occupant's bodies (seat suspension to neck).

    Raises
    ------
    ModelError
        If the model has no occupant, or none of that name.

    Notes
    -----
    The roles of :mod:`aircraft_ss.model.roles` (declared in the model file or
    inferred): the occupant's bodies from the seat up to the head.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> occupant_chain(paper_model())[:2]
    ('y_s', ('y_p', 'y_l', 'y_u', 'y_h'))
    """
    from ..model.roles import topology

    desc = as_description(model)
    topo = topology(desc)
    if not topo.occupants:
        raise ModelError(f"{desc.source}: the model has no occupant (pilot) bodies")
    occ = topo.occupant(name)
    bodies = set(occ.bodies)
    links = tuple(l.name for l in desc.links if {l.top, l.bottom} & bodies)
    return occ.seat, tuple(occ.bodies[1:]), links


_occupant_chain = occupant_chain  # for the functions whose ``occupant`` argument hides it


def seat_base_transmissibility(model, omega, response: str | None = None, *,
                               occupant: str | None = None):
    """Transmissibility from the seat motion to an occupant body (the head).

    Parameters
    ----------
    model : Model or Description
        Any variant that contains the occupant.
    omega : array_like
        Angular frequencies (rad/s), non-negative.
    response : str, optional
        DOF of the response, one of the bodies the seat carries (default:
        the occupant's head).
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    control.FrequencyResponseData
        One input ``"<seat>_ddot"``, one output ``"<response>_ddot"``: the
        complex ratio of the accelerations (equal to that of the
        displacements), dimensionless, at ``omega``.

    Raises
    ------
    ValueError
        For a ``response`` that is not carried by the seat, or bad ``omega``.

    Notes
    -----
    With the seat DOF ``s`` prescribed and ``p`` the bodies it carries
    (the other occupant bodies, linked to nothing but each other and the
    seat), ``Z(w) = -w^2 M + j w C + K`` gives
    ``X_p = -Z_pp^-1 (j w C + K)_ps X_s``: the transmissibility depends on
    the carried bodies only, and it is 1 at ``w = 0``.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> H = seat_base_transmissibility(paper_model("pilot"), 2 * np.pi * np.array([1e-3, 4.0]))
    >>> print(np.round(np.abs(H.complex.ravel()), 2))
    [1.   1.39]
    """
    desc = as_description(model)
    seat, carried, _ = _occupant_chain(desc, occupant)
    response = carried[-1] if response is None else response
    if response not in carried:
        raise ValueError(f"response {response!r} is not carried by the seat {seat!r}; "
                         f"choose one of {', '.join(carried)}")
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.ndim != 1 or not np.isfinite(omega).all() or (omega < 0).any():
        raise ValueError("omega must be a 1-D array of finite non-negative frequencies (rad/s)")
    a = assemble(desc)
    dofs = desc.dofs
    rest = np.array([dofs.index(d) for d in carried])
    H = base_transmissibility(a.M, a.C, a.K, dofs.index(seat), rest, dofs.index(response), omega)
    return control.FrequencyResponseData(H[0][None, None, :], omega,
                                         inputs=[f"{seat}_ddot"], outputs=[f"{response}_ddot"],
                                         name=f"{response}/{seat}", return_magphase=True,
                                         plot_type="bode")


@dataclass(frozen=True, eq=False)
class PopulationResult(Result):
    """Natural frequencies and seat-to-head transmissibility of a sampled pilot population.

    Attributes
    ----------
    samples : dict of str to ndarray, shape (N,)
        The sampled values (SI), by name.
    spread : dict of str to float
        Coefficient of variation of each name.
    distribution : str
        ``"lognormal"`` or ``"normal"``.
    frequencies_hz : ndarray, shape (N, n)
        Undamped natural frequencies (Hz) of each sample, ascending.
    peak_frequency_hz : ndarray, shape (N,)
        Frequency (Hz) of the largest seat-to-head transmissibility.
    peak_gain : ndarray, shape (N,)
        That largest ``|a_head / a_seat|`` (-).
    seat, head : str
        DOFs of the transmissibility.
    dofs : tuple of str
        DOFs of the model.
    seed : int or None
        Seed of the random generator.
    """

    samples: dict[str, np.ndarray]
    spread: dict[str, float]
    distribution: str
    frequencies_hz: np.ndarray
    peak_frequency_hz: np.ndarray
    peak_gain: np.ndarray
    seat: str
    head: str
    dofs: tuple[str, ...]
    seed: int | None = None

    @property
    def n_samples(self) -> int:
        """Number of samples N.

        Returns
        -------
        int
            The number of sampled pilots (the length of ``peak_gain``).
        """
        return self.peak_gain.size

    def percentiles(self, q=(5, 50, 95)) -> dict[str, np.ndarray]:
        """Percentiles of every result quantity.

        Parameters
        ----------
        q : sequence of float, optional
            Percentiles (0..100); default ``(5, 50, 95)``.

        Returns
        -------
        dict of str to ndarray
            ``"frequencies_hz"`` (len(q), n), natural frequencies (Hz) per
            mode; ``"peak_frequency_hz"`` (len(q),), Hz, and ``"peak_gain"``
            (len(q),), -, of the seat-to-head transmissibility peak.
        """
        return {"frequencies_hz": np.percentile(self.frequencies_hz, q, axis=0),
                "peak_frequency_hz": np.percentile(self.peak_frequency_hz, q),
                "peak_gain": np.percentile(self.peak_gain, q)}

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        q = (5, 50, 95)
        p = self.percentiles(q)
        cvs = sorted(set(self.spread.values()))
        cv = ", ".join(f"{100 * c:.3g} %" for c in cvs)
        lines = [f"Pilot population: {self.n_samples} samples, {self.distribution}, "
                 f"coefficient of variation {cv} of {', '.join(self.samples)}"
                 + (f" (seed {self.seed})" if self.seed is not None else ""),
                 f"{'quantity':<32}" + "".join(f"{f'{v} %':>10}" for v in q)]
        for i in range(self.frequencies_hz.shape[1]):
            lines.append(f"{f'mode {i + 1} (Hz)':<32}"
                         + "".join(f"{v:>10.3f}" for v in p["frequencies_hz"][:, i]))
        lines.append(f"{f'{self.head}/{self.seat} peak frequency (Hz)':<32}"
                     + "".join(f"{v:>10.3f}" for v in p["peak_frequency_hz"]))
        lines.append(f"{f'{self.head}/{self.seat} peak gain (-)':<32}"
                     + "".join(f"{v:>10.3f}" for v in p["peak_gain"]))
        return "\n".join(lines)

    def table(self) -> list[dict]:
        """One row per quantity (natural frequencies, transmissibility peak): its 5, 50 and 95 % percentiles.

        Returns
        -------
        list of dict
        """
        p = self.percentiles((5, 50, 95))
        rows = [{"quantity": f"mode {i + 1}", "unit": "Hz", **dict(zip(("p5", "p50", "p95"), map(float, col)))}
                for i, col in enumerate(p["frequencies_hz"].T)]
        rows.append({"quantity": f"{self.head}/{self.seat} peak frequency", "unit": "Hz",
                     **dict(zip(("p5", "p50", "p95"), map(float, p["peak_frequency_hz"])))})
        rows.append({"quantity": f"{self.head}/{self.seat} peak gain", "unit": "-",
                     **dict(zip(("p5", "p50", "p95"), map(float, p["peak_gain"])))})
        return rows


def population_result_plot(result, bins=30, axes=None, *, ax=None, fig=None):
    """Histograms of the transmissibility peak frequency and gain.

    Parameters
    ----------
    result : PopulationResult
        The result to draw.
    bins : int, optional
        Number of histogram bins (default 30).
    axes : sequence of two matplotlib.axes.Axes, optional
        Where to draw; a new figure is made if omitted.
    ax : sequence of two matplotlib.axes.Axes, optional
        The same as ``axes`` (the keyword of every plot of the package).
    fig : matplotlib.figure.Figure, optional
        A figure to add the two axes to (instead of ``axes``).

    Returns
    -------
    control.ControlPlot
        Axes (1 x 2): the histogram of the peak frequency (Hz) and that
        of the peak gain (-), each with its 5, 50 and 95 % percentiles
        marked.
    """
    import matplotlib.pyplot as plt

    from ..plotting import control_plot

    axes = ax if axes is None else axes
    if axes is None:
        if fig is None:
            fig = plt.figure(figsize=(9, 3.5), layout="constrained")
        axes = fig.subplots(1, 2)
    axes = np.asarray(axes).ravel()
    lines = []
    for ax, data, label in ((axes[0], result.peak_frequency_hz, "peak frequency (Hz)"),
                            (axes[1], result.peak_gain, "peak gain |a_head / a_seat| (-)")):
        mine = list(ax.hist(data, bins=bins, color="C0", alpha=0.8)[2])
        for v, ls in zip(np.percentile(data, (5, 50, 95)), (":", "-", ":")):
            mine.append(ax.axvline(v, color="k", ls=ls, lw=1))
        ax.set_xlabel(label)
        ax.set_ylabel("samples (count)")
        ax.grid(alpha=0.3)
        lines.append(mine)
    axes[0].set_title(f"{result.head}/{result.seat} transmissibility, {result.n_samples} pilots")
    return control_plot(lines, axes.reshape(1, 2), axes[0].figure)


def _default_population(desc: Description, carriers: tuple[str, ...], links: tuple[str, ...]):
    symbols = desc.symbols
    names = []
    paths = [b.parameter for b in desc.bodies if b.name in carriers]
    paths += [desc.link(l).k_parameter for l in links]
    for path in paths:
        sym = desc.parameters[path].symbol
        names.append(sym if sym and symbols[sym] == (path,) else path)
    return names


def pilot_population(model, n: int, spread: float = 0.1, seed: int | None = None,
                     params: Sequence[str] | Mapping[str, float] | None = None,
                     distribution: str = "lognormal",
                     frequencies_hz=None, *, occupant: str | None = None) -> PopulationResult:
    """Monte Carlo population of pilots: spread of frequencies and of the seat-to-head peak.

    Parameters
    ----------
    model : Model
        A model containing the occupant (``"full"``, ``"vertical"`` or
        ``"pilot"`` variant).
    n : int
        Number of samples.
    spread : float, optional
        Coefficient of variation (standard deviation / mean, -) of every
        sampled value (default 0.1, i.e. 10 %).
    seed : int, optional
        Seed of :func:`numpy.random.default_rng`, for a reproducible population.
    params : sequence of str, or dict of str to float, optional
        Names (paths or symbols) to sample, or a mapping of name to its own
        coefficient of variation. Default: the masses of the occupant bodies
        and the stiffnesses of the occupant links; for the paper model
        ``m_s m_p m_l m_u m_h`` and ``k_fs k_sp k_pl k_pu k_lu k_uh``.
    distribution : {"lognormal", "normal"}, optional
        Independent lognormal (default; always positive) or normal draws,
        each with mean the description's value and the given coefficient of
        variation. A normal draw that is not positive is reported by sample
        index (:class:`~aircraft_ss.ModelError`).
    frequencies_hz : array_like, optional
        Frequency grid (Hz) for the transmissibility peak; default 400
        points log-spaced over 0.5-50 Hz.
    occupant : str, optional
        The occupant sampled (:attr:`Model.topology`); default the first
        declared.

    Returns
    -------
    PopulationResult
        Samples, natural frequencies (N, n) sorted ascending per sample, and
        the peak frequency (Hz) and gain of the seat-to-head transmissibility.

    Raises
    ------
    ValueError
        For a bad ``n``, ``spread`` or ``distribution``; ModelError for an
        unknown name, an invalid sample or a model without occupant.

    Notes
    -----
    Lognormal draws with mean ``p0`` and coefficient of variation ``v`` have
    ``sigma^2 = ln(1 + v^2)`` and ``mu = ln(p0) - sigma^2 / 2``. A symbol
    naming several values changes them together (one draw).

    The natural frequencies come from :func:`~aircraft_ss.analysis.sweeps.sweep` (``track=False``,
    sorted). The transmissibility ``H(w) = a_head / a_seat`` treats the seat
    motion as prescribed: with ``p`` the carried bodies (pelvis, lower torso,
    upper torso, head) and ``s`` the seat,
    ``H = -[Z_pp^-1 (j w C + K)_ps]_head`` with ``Z = -w^2 M + j w C + K``,
    solved for all samples and frequencies by batched
    :func:`numpy.linalg.solve` (4 x 4 systems). It depends on the carried
    bodies only, not on the seat or the aircraft. The peak is the grid
    maximum refined by a parabola through the three grid points around it
    (in log frequency and log gain).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> pop = pilot_population(paper_model("pilot"), 200, seed=1)
    >>> print(f"{np.median(pop.peak_frequency_hz):.1f} Hz")
    4.1 Hz
    """
    desc = as_description(model)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer number of samples, got {n!r}")
    if distribution not in ("lognormal", "normal"):
        raise ValueError(f"distribution must be 'lognormal' or 'normal', got {distribution!r}")
    seat, carried, links = _occupant_chain(desc, occupant)
    if params is None:
        params = _default_population(desc, (seat, *carried), links)
    if isinstance(params, str):
        raise ValueError(f"params must be a sequence of names or a mapping, got the string {params!r}")
    cv = dict(params) if isinstance(params, Mapping) else {name: spread for name in params}
    if not cv:
        raise ValueError("params is empty: nothing to sample")
    for name, v in cv.items():
        desc.resolve(name)
        if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v >= 0):
            raise ValueError(f"spread of {name!r} must be a finite number >= 0, got {v!r}")
    rng = np.random.default_rng(seed)
    samples = {}
    for name, v in cv.items():
        p0 = desc.value(name)
        if distribution == "lognormal":
            s2 = math.log1p(v * v)
            samples[name] = rng.lognormal(math.log(p0) - s2 / 2, math.sqrt(s2), n)
        else:
            samples[name] = rng.normal(p0, v * p0, n)
    design = sweep_design(desc, samples, "sample")
    a = assemble(desc, design.values)
    w2, _ = solve_variants(design, a, vectors=False, what="sample", beams=bool(desc.beams))
    freqs = np.sqrt(w2) / (2 * np.pi)
    f = (np.geomspace(0.5, 50.0, 400) if frequencies_hz is None
         else np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or f.size < 3 or not (np.diff(f) > 0).all() or f[0] <= 0:
        raise ValueError("frequencies_hz must be at least 3 increasing positive frequencies (Hz)")
    dofs = desc.dofs
    rest = np.array([dofs.index(d) for d in carried])
    gain = np.abs(base_transmissibility(a.M, a.C, a.K, dofs.index(seat), rest,
                                        dofs.index(carried[-1]), 2 * np.pi * f))
    peak_f, peak_g = largest_peak(f, gain)
    return PopulationResult(design.arrays, {k: float(v) for k, v in cv.items()}, distribution,
                            freqs, peak_f, peak_g, seat, carried[-1], dofs, seed)
