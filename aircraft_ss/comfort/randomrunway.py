"""Ride comfort on random runways from the spectra: r.m.s. of weighted outputs, per mode, one and two tracks."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import integrate

from .._checks import check_speed, suggest
from .._limits import check_samples
from ..algorithms.fastresponse import modal_frequency_response
from ..algorithms.grids import hz_grid
from ..algorithms.signals import subsystem
from ..analysis.freevibration import damped_modes
from ..exceptions import ModelError
from ..excitation.inputs import delayed_runway_response, runway_geometry
from ..excitation.profiles import iso8608_level, iso8608_psd
from ..excitation.tracks import track_coherence
from ..results import Result
from . import iso2631 as comfort
from . import weightings

__all__ = ['occupant_outputs', 'ModeShare', 'RandomRunwayResult', 'random_runway_rms', 'TwoTrackResult',
           'two_track_rms']



def occupant_outputs(model, occupant=None) -> tuple[str, str]:
    """The plant outputs of an occupant's seat and head accelerations.

    Parameters
    ----------
    model : Model
        Any variant with the occupant.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    (str, str)
        The seat acceleration output (m/s^2; the one ISO 2631-1 weights, seat
        surface, vertical) and the head acceleration output (m/s^2, reported
        unweighted).

    Raises
    ------
    ModelError
        If the model has no occupant, or none of that name.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> occupant_outputs(paper_model())
    ('y_s_ddot', 'y_h_ddot')
    """
    occ = model.topology.occupant(occupant)
    return f"{occ.seat}_ddot", f"{occ.head}_ddot"


def _default_outputs(model, outputs, occupant):
    """``(occupant name, seat output, head output, outputs)``: ``outputs`` checked, or by
    default the occupant's seat and head accelerations (once each: one body can be both)."""
    occ = model.topology.occupant(occupant).name if model.topology.occupants else None
    seat_out, head_out = occupant_outputs(model, occ) if occ else (None, None)
    if occ is None and outputs is None:
        raise ModelError(f"outputs: the {model.variant!r} variant has no occupant, so no default "
                         "seat and head outputs; name the outputs")
    default = tuple(dict.fromkeys((seat_out, head_out)))
    return occ, seat_out, head_out, _outputs(model, default if outputs is None else outputs)

# Default frequency band of the integrals (Hz): ISO 2631-1 covers
# 0.5 Hz to 80 Hz for health, comfort and perception.
_BAND = (0.5, 80.0)
# Automatic grid: points per period of the wheelbase-delay ripple
# (period V / wheelbase in Hz) at the top of the band, points per
# half-power width of the sharpest resonance, and the least number.
_RIPPLE_POINTS = 16
_PEAK_POINTS = 8
_MIN_POINTS = 2048
# Frequencies per call of the runway frequency response (bounds memory).
_CHUNK = 20000
_ATTRIBUTIONS = ("modal", "bins")


# ---------------------------------------------------------------------------
# validation


def _roughness_class(roughness_class) -> str:
    iso8608_level(roughness_class)          # raises a ValueError naming it
    return roughness_class.strip().upper()


def _weighting(weighting):
    """(canonical name or None, transfer function or None)."""
    if weighting is None:
        return None, None
    try:
        W = weightings.weighting(weighting)
    except ValueError:
        raise ValueError(
            f"weighting={weighting!r} is not known; expected None (unweighted) or one "
            f"of {sorted(weightings.WEIGHTINGS)}") from None
    return W.name, W


def _band(band) -> tuple[float, float]:
    try:
        lo, hi = (float(b) for b in band)
    except (TypeError, ValueError):
        raise ValueError(f"band must be two frequencies (Hz), got {band!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"band must satisfy 0 < low < high (Hz, finite), got {band!r}")
    return lo, hi


def _outputs(model, outputs) -> tuple[str, ...]:
    if isinstance(outputs, str):
        outputs = (outputs,)
    try:
        outputs = tuple(outputs)
    except TypeError:
        raise ValueError(f"outputs must be a sequence of output names, got {outputs!r}") from None
    if not outputs:
        raise ValueError("outputs must name at least one plant output")
    known = model.to_statespace().output_labels
    for o in outputs:
        if o not in known:
            raise ValueError(f"outputs: unknown output {o!r}{suggest(o, known)}; the plant has "
                             f"{', '.join(known)}")
    if len(set(outputs)) != len(outputs):
        raise ValueError(f"outputs must not repeat a name, got {outputs!r}")
    return outputs


def _n_freq(n_freq):
    if n_freq is None:
        return None
    if isinstance(n_freq, bool) or not isinstance(n_freq, (int, np.integer)) or n_freq < 16:
        raise ValueError(f"n_freq must be None (automatic) or an integer >= 16, got {n_freq!r}")
    return int(n_freq)


def _attribution(attribution) -> str:
    if attribution not in _ATTRIBUTIONS:
        raise ValueError(f"attribution must be one of {', '.join(map(repr, _ATTRIBUTIONS))}, "
                         f"got {attribution!r}")
    return attribution


# ---------------------------------------------------------------------------
# spectra


def _auto_points(band, speed, wheelbase, zeta_min) -> float:
    """Log-grid size resolving the delay ripple and the sharpest peak (an integer value,
    left a float so that an absurd size is reported rather than allocated)."""
    span = math.log(band[1] / band[0])
    ripple = span * band[1] * wheelbase * _RIPPLE_POINTS / speed
    peak = span * _PEAK_POINTS / (2 * max(zeta_min, 1e-3))
    return max(_MIN_POINTS, math.ceil(ripple) if math.isfinite(ripple) else ripple, math.ceil(peak))


def _grid(model, band, speed, n_freq, modes=None) -> np.ndarray:
    if n_freq is None:
        modes = damped_modes(model) if modes is None else modes
        zeta = modes.zeta[modes.oscillatory]
        n_freq = _auto_points(band, speed, runway_geometry(model).wheelbase,
                              float(zeta.min()) if zeta.size else 1.0)
        n_freq = check_samples(n_freq, "frequency points (to resolve the wheelbase-delay ripple)",
                               f"speed = {speed:g} m/s", bytes_per_sample=16.0 * 8)
    return hz_grid(band[0], band[1], n_freq)


def _responses(model, f, speed, outputs) -> dict[str, np.ndarray]:
    """Complex one-track runway responses of the outputs at f (Hz), f ascending.

    The same as :func:`~aircraft_ss.excitation.runway_frequency_response`
    for just these outputs (the plant reduced to them first)."""
    plant = subsystem(model.to_statespace(), list(outputs))
    geometry = runway_geometry(model)
    parts = {o: [] for o in outputs}
    for start in range(0, f.size, _CHUNK):
        fr = delayed_runway_response(plant, geometry, 2 * np.pi * f[start:start + _CHUNK], speed)
        H = np.asarray(fr.complex).reshape(len(outputs), 1, -1)
        for k, o in enumerate(outputs):
            parts[o].append(H[k, 0])
    return {o: np.concatenate(p) for o, p in parts.items()}


def _runway_psd(f, speed, roughness_class) -> np.ndarray:
    """Temporal one-sided PSD of the runway height, m^2/Hz."""
    return iso8608_psd(f / speed, roughness_class) / speed


def _rms(psd, f) -> float:
    return math.sqrt(max(float(integrate.trapezoid(psd, f)), 0.0))


# ---------------------------------------------------------------------------
# attribution to modes


@dataclass(frozen=True)
class ModeShare(Result):
    """Share of one mode of the damped plant in a mean-square response.

    Attributes
    ----------
    number : int
        Row of the mode in :func:`aircraft_ss.analysis.freevibration.damped_modes`
        (1-based, sorted by natural frequency).
    kind : {"pair", "real"}
        A complex pole pair (an oscillatory mode) or a real pole (an
        overdamped motion).
    frequency_hz : float
        Natural frequency ``|p| / 2 pi`` (Hz); the corner frequency of a
        real pole.
    damped_frequency_hz : float
        Damped natural frequency ``|Im p| / 2 pi`` (Hz) of a pair, at which
        it resonates; 0 for a real pole.
    zeta : float
        Damping ratio ``-Re p / |p|`` (1 for a real pole).
    dominant : str
        DOF with the largest share of the mode's kinetic energy
        (:func:`aircraft_ss.analysis.freevibration.damped_modes`).
    share : float
        Fraction (dimensionless) of the mean square. With ``"modal"``
        attribution the shares of all modes sum to 1 for an output without
        feedthrough from the runway (every body acceleration but the tyres',
        the fuselage and pilot DOFs, gear strokes); for one with feedthrough
        (tyre deflections) the direct part ``D`` belongs to no mode and the
        shares sum to less. A share can be slightly negative (a mode that
        cancels part of the others' response).
    """

    number: int
    kind: str
    frequency_hz: float
    damped_frequency_hz: float
    zeta: float
    dominant: str
    share: float

    @property
    def label(self) -> str:
        """Short description, e.g. ``"#8 theta pair, 4.83 Hz"`` (a pair at its damped frequency)."""
        if self.kind == "pair":
            return f"#{self.number} {self.dominant} pair, {self.damped_frequency_hz:.2f} Hz"
        return f"#{self.number} {self.dominant} real pole, {self.frequency_hz:.2f} Hz"

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return f"{self.label}: {100 * self.share:.1f}%"


def _mode_shares(model, modes, f, speed, weight, output, H, attribution):
    """Shares of the modes in the mean square of ``weight * |H|^2``."""
    total = float(integrate.trapezoid(weight * np.abs(H) ** 2, f))
    poles = modes.poles
    share = np.zeros(poles.size)
    if total > 0 and attribution == "bins":
        pairs = np.flatnonzero(modes.oscillatory)
        if pairs.size:
            fd = modes.damped_frequency_hz[pairs]
            nearest = pairs[np.argmin(np.abs(np.log(f[:, None] / fd[None, :])), axis=1)]
            for j in pairs:
                inside = nearest == j
                # the trapezoidal rule is linear in the samples: splitting
                # them into bins splits the total exactly
                p = np.where(inside, weight * np.abs(H) ** 2, 0.0)
                share[j] = float(integrate.trapezoid(p, f)) / total
    elif total > 0:
        plant = model.to_statespace()
        geometry = runway_geometry(model)
        idx = [plant.input_labels.index(g) for g in geometry.inputs]
        B = np.asarray(plant.B)[:, idx]
        row = plant.output_labels.index(output)
        C = np.asarray(plant.C)[row]
        # the modes' own eigenvectors: one decomposition (damped_modes), the
        # conjugate of each pair added back
        lam, Cv, modal_in = modes.poles, C @ modes.vectors, modes.left_vectors @ B
        w = 2 * np.pi * f
        E = np.exp(-1j * np.outer(w, geometry.delays(speed))) * geometry.track_weights(1)[:, 0]
        # H(jw) = E D + sum_k (C v_k) (E modal_in[k]) / (jw - lam_k); a feedthrough
        # part E D (zero for bodies that do not touch the runway, the seat and
        # head among them) belongs to no mode and is left out of the shares
        jw = 1j * w[:, None]
        Hk = (E @ modal_in.T) * Cv / (jw - lam[None, :])
        Hc = (E @ modal_in.conj().T) * Cv.conj() / (jw - lam.conj()[None, :])
        Hk = Hk + np.where(modes.oscillatory[None, :], Hc, 0.0)
        part = integrate.trapezoid(weight[:, None] * np.real(np.conj(H)[:, None] * Hk), f, axis=0)
        share = part / total
    rows = []
    for j in range(poles.size):
        osc = bool(modes.oscillatory[j])
        rows.append(ModeShare(
            number=j + 1, kind="pair" if osc else "real",
            frequency_hz=float(modes.frequency_hz[j]),
            damped_frequency_hz=float(modes.damped_frequency_hz[j]), zeta=float(modes.zeta[j]),
            dominant=modes.dominant[j], share=float(share[j])))
    return tuple(rows)


# ---------------------------------------------------------------------------
# analytic random-runway response


@dataclass(frozen=True, eq=False)
class RandomRunwayResult(Result):
    """Response spectra and r.m.s. values of a taxi run on a random runway.

    Attributes
    ----------
    roughness_class : str
        ISO 8608 class.
    speed : float
        Taxi speed (m/s).
    weighting : str or None
        ISO 2631-1 weighting applied to the accelerations, or None.
    band : (float, float)
        Frequency band of the integrals (Hz).
    outputs : tuple of str
        Plant outputs evaluated.
    rms : dict
        Unweighted r.m.s. of each output over the band (output units: m/s^2
        for accelerations, m for displacements).
    weighted_rms : dict
        Weighted r.m.s. (m/s^2) of each acceleration output (``*_ddot``);
        empty without a weighting. Only the seat value with ``Wk`` is an
        ISO 2631-1 quantity.
    a_w : float or None
        The seat's weighted r.m.s. (m/s^2), ISO 2631-1 ``a_w``; None without
        a weighting or when the occupant's seat acceleration is not among
        the outputs.
    comfort : str or None
        Annex C label of ``a_w`` (:func:`aircraft_ss.comfort.comfort_label`).
    head_rms : float or None
        Unweighted r.m.s. head acceleration (m/s^2), None when the
        occupant's head acceleration is not among the outputs.
    head_wk_nonstandard : float or None
        ``Wk``-weighted r.m.s. head acceleration (m/s^2). Non-standard:
        ISO 2631-1 weights the seat surface, not the head; for comparison only.
    frequency_hz : ndarray
        The frequency grid (Hz), log-spaced over the band.
    runway_psd : ndarray
        Temporal one-sided PSD of the runway height ``G_t(f)`` (m^2/Hz).
    psd : dict
        Unweighted one-sided PSD of each output (output unit^2/Hz).
    weighted_psd : dict
        Weighted PSD of each acceleration output ((m/s^2)^2/Hz).
    natural_frequencies_hz : ndarray
        Undamped natural frequencies of the model (Hz).
    mode_shares : tuple of ModeShare
        Share of each mode of the damped plant in the mean square of the
        first output (weighted if a weighting is given), see ``attribution``.
    attribution : str
        ``"modal"`` or ``"bins"``, see :func:`random_runway_rms`.
    occupant : str or None
        The occupant whose seat gives ``a_w`` and whose head ``head_rms``.
    seat_output : str or None
        That occupant's seat acceleration output (m/s^2).
    """

    roughness_class: str
    speed: float
    weighting: str | None
    band: tuple[float, float]
    outputs: tuple[str, ...]
    rms: dict
    weighted_rms: dict
    a_w: float | None
    comfort: str | None
    head_rms: float | None
    head_wk_nonstandard: float | None
    frequency_hz: np.ndarray = field(repr=False)
    runway_psd: np.ndarray = field(repr=False)
    psd: dict = field(repr=False)
    weighted_psd: dict = field(repr=False)
    natural_frequencies_hz: np.ndarray = field(repr=False)
    mode_shares: tuple = field(repr=False)
    attribution: str = "modal"
    occupant: str | None = None
    seat_output: str | None = None

    @property
    def dominant_mode(self) -> ModeShare:
        """The mode with the largest share in the first output's mean square."""
        return max(self.mode_shares, key=lambda m: m.share)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        w = self.weighting or "none"
        lines = [f"Random runway: ISO 8608 class {self.roughness_class} at {self.speed:g} m/s "
                 f"(one track, {self.band[0]:g}-{self.band[1]:g} Hz, weighting {w})",
                 f"  {'output':<12}{'r.m.s.':>12}{'weighted':>12}  note"]
        for o in self.outputs:
            wr = self.weighted_rms.get(o)
            note = ""
            if wr is not None:
                note = ("ISO 2631-1 a_w" if o == self.seat_output and self.weighting == "Wk"
                        else "non-standard weighting")
            lines.append(f"  {o:<12}{self.rms[o]:>12.4g}"
                         f"{'' if wr is None else f'{wr:.4g}':>12}  {note}".rstrip())
        if self.a_w is not None:
            lines.append(f"  seat a_w = {self.a_w:.3g} m/s^2: {self.comfort} (Annex C)")
        dom = self.dominant_mode
        lines.append(f"  dominant mode in {self.outputs[0]} ({self.attribution}): {dom}")
        return "\n".join(lines)

    def table(self) -> list[dict]:
        """One row per output: r.m.s. and weighted r.m.s. in the output's unit.

        Returns
        -------
        list of dict
        """
        return [{"output": o, "unit": "m/s^2" if o.endswith("_ddot") else "m", "rms": float(self.rms[o]),
                 "weighted_rms": None if self.weighted_rms.get(o) is None else float(self.weighted_rms[o])}
                for o in self.outputs]

    def verdicts(self) -> list[str]:
        """The seat's ISO 2631-1 a_w and its Annex C label.

        Returns
        -------
        list of str
        """
        if self.a_w is None:
            return []
        return [f"seat a_w = {self.a_w:.3g} m/s^2: {self.comfort} (ISO 2631-1 Annex C)"]


def random_runway_result_plot(result, output=None, *, ax=None, fig=None):
    """Plot the weighted PSD of the seat acceleration, natural frequencies marked.

    Parameters
    ----------
    result : RandomRunwayResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    output : str, optional
        Output to draw (default the occupant's seat acceleration if
        evaluated, else the first).

    Returns
    -------
    control.ControlPlot
        One axes: log-log PSD ((m/s^2)^2/Hz, or unit^2/Hz) against frequency (Hz):
        weighted (solid) and unweighted (dashed), the undamped natural
        frequencies as grey dashed lines, the damped pairs' frequencies
        as dotted lines labelled with their dominant DOF, and the band
        where ``|Wk| >= 1`` shaded.
    """
    if ax is None and fig is not None:        # a given figure: its first axes, or a new one
        from ..results import plot_axes

        ax = plot_axes(None, fig)
    import matplotlib.pyplot as plt

    if output is None:
        output = result.seat_output if result.seat_output in result.outputs else result.outputs[0]
    if output not in result.outputs:
        raise ValueError(f"output {output!r} was not evaluated; choose one of {result.outputs}")
    if ax is None:
        _, ax = plt.subplots(layout="constrained")
    f = result.frequency_hz
    if output in result.weighted_psd:
        ax.loglog(f, result.weighted_psd[output], label=f"{result.weighting}-weighted {output}")
    ax.loglog(f, result.psd[output], "--", lw=0.8, label=f"unweighted {output}")
    lo, hi = weightings.band_of_max_sensitivity("Wk")
    ax.axvspan(lo, hi, color="C2", alpha=0.1, label=f"|Wk| ≥ 1 ({lo:.2f}-{hi:.2f} Hz)")
    for k, fn in enumerate(result.natural_frequencies_hz):
        ax.axvline(fn, color="0.6", ls="--", lw=0.7,
                   label="undamped natural frequencies" if k == 0 else None)
    first = True
    for m in result.mode_shares:
        if m.kind == "pair" and result.band[0] <= m.damped_frequency_hz <= result.band[1]:
            ax.axvline(m.damped_frequency_hz, color="C3", ls=":", lw=1.0,
                       label="damped pairs" if first else None)
            ax.annotate(m.dominant, (m.damped_frequency_hz, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(2, -4), textcoords="offset points", fontsize=8, color="C3",
                        rotation=90, va="top")
            first = False
    ax.set_xlim(*result.band)
    ax.set_xlabel("frequency (Hz)")
    unit = "(m/s²)²/Hz" if output.endswith("_ddot") else "unit²/Hz"
    ax.set_ylabel(f"PSD of {output} ({unit})")
    ax.set_title(f"ISO 8608 class {result.roughness_class}, {result.speed:g} m/s")
    legend = ax.legend(loc="lower left", fontsize=8)
    from ..plotting import control_plot

    return control_plot([list(ax.lines)], [[ax]], ax.figure, legend)


def random_runway_rms(model, roughness_class, speed, outputs=None, weighting="Wk",
                      band=_BAND, n_freq=None, attribution="modal", *,
                      occupant=None) -> RandomRunwayResult:
    r"""R.m.s. responses to taxiing on an ISO 8608 random runway, from the spectra.

    Parameters
    ----------
    model : Model
        Model with runway inputs and a pitch DOF (the ``"full"`` variant
        for an occupant's seat and head).
    roughness_class : {"A", "B", "C", "D", "E", "F", "G", "H"}
        ISO 8608 roughness class (class mean).
    speed : float
        Taxi speed (m/s), > 0.
    outputs : sequence of str, optional
        Plant outputs (:meth:`Model.to_statespace`); default the occupant's
        seat and head accelerations (:func:`occupant_outputs`). The first is
        the one attributed to modes.
    weighting : {"Wk", "Wd", None}, optional
        ISO 2631-1 weighting applied to the acceleration outputs; default
        ``"Wk"`` (vertical, seat); None for none.
    band : (float, float), optional
        Frequency band (Hz) of the integrals, default 0.5-80 Hz (ISO 2631-1).
    n_freq : int, optional
        Points of the log-spaced frequency grid (>= 16). Default: enough for
        16 points per period of the wheelbase-delay ripple at the top of the
        band and 8 per half-power width of the sharpest resonance (at least
        2048); doubling it changes the r.m.s. by far less than 0.1%.
    attribution : {"modal", "bins"}, optional
        How the mean square of the first output is shared among the modes,
        see Notes. Default ``"modal"``.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`) whose seat gives ``a_w`` and
        whose head ``head_rms``; default the first declared.

    Returns
    -------
    RandomRunwayResult
        r.m.s. values (output units), the seat ``a_w`` (m/s^2) and its
        comfort label, the PSDs and the mode shares; printable, plottable.

    Raises
    ------
    ValueError
        For a speed that is not > 0, an unknown roughness class, output or
        weighting, a bad band, ``n_freq`` or ``attribution``;
        :class:`aircraft_ss.ModelError` for a model without runway geometry,
        or without the occupant (without an occupant at all when no
        ``outputs`` are named).

    Notes
    -----
    At speed :math:`V` a spatial frequency :math:`n` (cycle/m) is met at
    :math:`f = nV` (Hz), so the temporal one-sided PSD of the runway height
    is :math:`G_t(f) = G_d(f/V)/V` (m^2/Hz), :math:`G_d` of
    :func:`aircraft_ss.excitation.profiles.iso8608_psd`. With the exact one-track runway
    transfer function :math:`H(j\omega) = H_n + (H_l + H_r)
    e^{-j\omega\tau}`, :math:`\tau = (l_n + l_t)/V`
    (:func:`aircraft_ss.excitation.runway_frequency_response`) and the
    weighting :math:`W` (1 if None),

    .. math::

        G_y(f) = |W(j 2\pi f)\,H(j 2\pi f)|^2\, G_t(f), \qquad
        y_{rms} = \Big[\int_{f_1}^{f_2} G_y(f)\,df\Big]^{1/2},

    by the trapezoidal rule on a log-spaced grid. For a stationary random
    runway this is the limit of a long taxi simulation.

    Mode shares: ``"modal"`` (default) splits the response exactly into the
    poles :math:`\lambda_k` of the damped plant,
    :math:`H = \sum_k H_k + D`, :math:`H_k(j\omega) = c v_k \sum_i w_i
    e^{-j\omega\tau_i} (V^{-1} b_i)_k / (j\omega - \lambda_k)`, a
    conjugate pair counted as one mode, and gives mode :math:`k` the share
    :math:`\int |W|^2 G_t\,\mathrm{Re}(\bar H H_k)\,df / \int G_y\,df`;
    the shares sum to one when :math:`D = 0` (the seat and head, every
    output but the tyre deflections; the feedthrough part is no mode's and is
    left out), and one can be negative where a mode cancels part of the
    others. ``"bins"`` gives each frequency to the damped pair
    with the nearest damped natural frequency :math:`|\mathrm{Im}\,
    \lambda_k|/2\pi` (in log frequency) and integrates :math:`G_y` over
    each bin; real (overdamped) poles then get nothing.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> r = random_runway_rms(paper_model(), "C", speed=10.0)
    >>> print(f"a_w = {r.a_w:.2f} m/s^2 ({r.comfort}), head {r.head_rms:.2f} m/s^2")
    a_w = 2.37 m/s^2 (very uncomfortable / extremely uncomfortable), head 3.64 m/s^2
    >>> r.dominant_mode.dominant
    'theta'
    """
    cls = _roughness_class(roughness_class)
    V = check_speed(speed)
    occ, seat_out, head_out, outputs = _default_outputs(model, outputs, occupant)
    name, W = _weighting(weighting)
    band = _band(band)
    n_freq = _n_freq(n_freq)
    attribution = _attribution(attribution)
    modes = damped_modes(model)
    f = _grid(model, band, V, n_freq, modes)
    H = _responses(model, f, V, outputs)
    Gt = _runway_psd(f, V, cls)
    W2 = None if W is None else np.abs(W(2j * np.pi * f)) ** 2
    psd = {o: np.abs(H[o]) ** 2 * Gt for o in outputs}
    wpsd = {o: W2 * psd[o] for o in outputs if W2 is not None and o.endswith("_ddot")}
    rms = {o: _rms(psd[o], f) for o in outputs}
    wrms = {o: _rms(wpsd[o], f) for o in wpsd}
    first = outputs[0]
    weight = Gt * (W2 if first in wpsd else 1.0)
    shares = _mode_shares(model, modes, f, V, weight, first, H[first], attribution)
    a_w = wrms.get(seat_out)
    head_wk = None
    if head_out in outputs:
        head_wk = wrms[head_out] if name == "Wk" else _rms(
            np.abs(weightings.weighting("Wk")(2j * np.pi * f)) ** 2 * psd[head_out], f)
    return RandomRunwayResult(
        roughness_class=cls, speed=V, weighting=name, band=band, outputs=outputs,
        rms=rms, weighted_rms=wrms, a_w=a_w,
        comfort=None if a_w is None else comfort.comfort_label(a_w),
        head_rms=rms.get(head_out), head_wk_nonstandard=head_wk,
        frequency_hz=f, runway_psd=Gt, psd=psd, weighted_psd=wpsd,
        natural_frequencies_hz=model.modes().frequencies_hz, mode_shares=shares,
        attribution=attribution, occupant=occ, seat_output=seat_out)


# ---------------------------------------------------------------------------
# two correlated tracks (the coherence models are in aircraft_ss.excitation.tracks)


@dataclass(frozen=True, eq=False)
class TwoTrackResult(Result):
    """R.m.s. responses to a taxi on two random runway tracks (spectral).

    Attributes
    ----------
    roughness_class : str
    speed : float
        Taxi speed (m/s).
    separation : float
        Track distance (m).
    coherence : str
        Coherence model name (``"callable"`` for a function).
    outputs : tuple of str
    rms : dict
        r.m.s. of each output (output units: m/s^2 for accelerations).
    weighted_rms : dict
        Weighted r.m.s. of each acceleration output (m/s^2).
    a_w : float or None
        ``Wk``-weighted r.m.s. of the first output, if an acceleration (m/s^2).
    comfort : str or None
        ISO 2631-1 Annex C label of ``a_w``.
    frequency_hz, runway_psd, rho : ndarray
        Grid (Hz), track PSD ``G_t`` (m^2/Hz) and coherence (-) on it.
    psd : dict
        One-sided PSD of each output ((unit)^2/Hz).
    """

    roughness_class: str
    speed: float
    separation: float
    coherence: str
    outputs: tuple
    rms: dict
    weighted_rms: dict
    a_w: float | None
    comfort: str | None
    frequency_hz: np.ndarray
    runway_psd: np.ndarray
    rho: np.ndarray
    psd: dict

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        lines = [f"two tracks {self.separation:g} m apart ({self.coherence}), ISO 8608 class "
                 f"{self.roughness_class} at {self.speed:g} m/s"]
        for o in self.outputs:
            w = self.weighted_rms.get(o)
            lines.append(f"  {o:<24} r.m.s. {self.rms[o]:.4g}" + (f", weighted {w:.4g}" if w else ""))
        return "\n".join(lines)

    def table(self) -> list[dict]:
        """One row per output: r.m.s. and weighted r.m.s. in the output's unit.

        Returns
        -------
        list of dict
        """
        return [{"output": o, "unit": "m/s^2" if o.endswith("_ddot") else "m", "rms": float(self.rms[o]),
                 "weighted_rms": None if self.weighted_rms.get(o) is None else float(self.weighted_rms[o])}
                for o in self.outputs]

    def verdicts(self) -> list[str]:
        """The first output's a_w and its Annex C label.

        Returns
        -------
        list of str
        """
        return [] if self.a_w is None else [f"a_w = {self.a_w:.3g} m/s^2: {self.comfort} (ISO 2631-1 Annex C)"]


def two_track_rms(model, roughness_class, speed, outputs=None, weighting="Wk", band=_BAND,
                  n_freq=None, coherence="isotropic", separation=None) -> TwoTrackResult:
    r"""Analytic r.m.s. responses to taxiing on a random runway surface, each tyre on its own track.

    Parameters
    ----------
    model : Model
        Model with runway inputs and main tyres left and right of the centre
        line (the paper model, the flexible model).
    roughness_class : {"A", ..., "H"}
        ISO 8608 class of the surface (every track).
    speed : float
        Taxi speed (m/s), > 0.
    outputs : sequence of str, optional
        Plant outputs; the first one's weighted r.m.s. is ``a_w``. Default
        the first occupant's seat and head accelerations.
    weighting : {"Wk", "Wd", None}, optional
        ISO 2631-1 weighting of the acceleration outputs.
    band : (float, float), optional
        Frequency band (Hz) of the integrals, default 0.5-80 Hz.
    n_freq : int, optional
        Grid size; default as :func:`aircraft_ss.comfort.randomrunway.random_runway_rms`.
    coherence : {"isotropic", "identical", "independent"} or callable, optional
        Coherence between two tracks as a function of their lateral distance
        (:func:`~aircraft_ss.excitation.tracks.isotropic_coherence` of an
        isotropic surface by default); ``"identical"``: every tyre on one
        track, the one-track result.
    separation : float, optional
        Distance between the main tyres' tracks (m); default their lateral
        distance in the geometry (``2 l_l`` = 3 m for the paper); the other
        tyres' offsets scale with it.

    Returns
    -------
    TwoTrackResult
        ``rho`` is the coherence of the widest pair (the main tyres).

    Notes
    -----
    Each tyre ``i`` runs on the line of the surface at its lateral offset
    ``z_i`` (:func:`aircraft_ss.excitation.runway_geometry`; the nose tyre on
    the centre line), ``tau_i`` behind the leading tyre. With ``H_i`` the
    plant's response to runway input ``i`` and the cross spectrum of two
    lines ``rho(n, |z_i - z_j|) G_t``,

    .. math::

        G_y = |W|^2 G_t \sum_{i,j} \rho_{ij}\, H_i \bar H_j\, e^{-j\omega(\tau_i - \tau_j)},

    which for ``rho = 1`` is ``|W|^2 G_t |\sum_i H_i e^{-j\omega\tau_i}|^2``, the
    one-track result of :func:`aircraft_ss.comfort.randomrunway.random_runway_rms`,
    and for independent lines ``|W|^2 G_t \sum_i |H_i|^2``. On an isotropic
    surface the nose tyre's input has the full spectrum and is partly
    coherent with each main tyre's (at half the main-gear track).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.comfort.randomrunway import two_track_rms
    >>> r = two_track_rms(paper_model(), "C", 10.0, outputs=("y_s_ddot", "phi_ddot"))
    >>> print(f"a_w = {r.a_w:.2f} m/s^2, roll {r.rms['phi_ddot']:.3f} rad/s^2")
    a_w = 2.18 m/s^2, roll 0.465 rad/s^2
    """
    cls = _roughness_class(roughness_class)
    V = check_speed(speed)
    _, _, _, outputs = _default_outputs(model, outputs, None)
    name, W = _weighting(weighting)
    band = _band(band)
    n_freq = _n_freq(n_freq)
    geometry = runway_geometry(model)
    if separation is None:
        separation = float(geometry.z.max() - geometry.z.min())
    f = _grid(model, band, V, n_freq)
    # every tyre on its own line of the surface: at its lateral offset (the nose on the centre
    # line), delayed by its distance behind the leading tyre; the cross spectrum of each pair
    # is the coherence at their lateral distance times the track spectrum
    z = np.asarray(geometry.z, dtype=float)
    if np.ptp(z) > 0:
        z = z * (float(separation) / float(np.ptp(z)))
    plant = model.to_statespace()[list(outputs), list(geometry.inputs)]
    tau = geometry.delays(V)
    H = []
    for start in range(0, f.size, _CHUNK):
        w = 2 * np.pi * f[start:start + _CHUNK]
        Hc = np.asarray(modal_frequency_response(plant, w).complex).reshape(
            len(outputs), len(geometry.inputs), w.size)
        H.append(Hc * np.exp(-1j * np.multiply.outer(tau, w))[None])
    H = np.concatenate(H, axis=-1)
    pairs = {}
    for i in range(z.size):
        for j in range(i + 1, z.size):
            pairs[i, j] = track_coherence(coherence, f / V, abs(z[i] - z[j]))
    widest = max(pairs, key=lambda ij: abs(z[ij[0]] - z[ij[1]])) if pairs else None
    rho = pairs[widest] if widest else np.ones_like(f)
    Gt = _runway_psd(f, V, cls)
    W2 = None if W is None else np.abs(W(2j * np.pi * f)) ** 2
    psd, rms, wrms = {}, {}, {}
    for k, o in enumerate(outputs):
        gain = (np.abs(H[k]) ** 2).sum(axis=0)
        for (i, j), r in pairs.items():
            gain = gain + 2 * r * np.real(H[k, i] * np.conj(H[k, j]))
        psd[o] = np.clip(gain, 0, None) * Gt
        rms[o] = _rms(psd[o], f)
        if W2 is not None and o.endswith("_ddot"):
            wrms[o] = _rms(W2 * psd[o], f)
    a_w = wrms.get(outputs[0]) if name == "Wk" else None
    return TwoTrackResult(cls, V, float(separation),
                          coherence if isinstance(coherence, str) else "callable", outputs, rms, wrms,
                          a_w, None if a_w is None else comfort.comfort_label(a_w), f, Gt, rho, psd)
