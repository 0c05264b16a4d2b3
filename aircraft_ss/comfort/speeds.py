"""Ride comfort against taxi speed for several ISO 8608 runway classes."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import check_speed
from ..analysis.freevibration import damped_modes
from ..results import Result
from . import iso2631 as comfort
from .randomrunway import (
    _BAND,
    _band,
    _default_outputs,
    _grid,
    _n_freq,
    _responses,
    _rms,
    _roughness_class,
    _runway_psd,
    _weighting,
)

__all__ = ['SpeedSweepResult', 'comfort_speed_sweep', 'speed_sweep_figure']


# ---------------------------------------------------------------------------
# speed sweep


@dataclass(frozen=True, eq=False)
class SpeedSweepResult(Result):
    """Seat ``a_w`` against taxi speed for several ISO 8608 classes.

    Attributes
    ----------
    classes : tuple of str
        ISO 8608 classes, the rows of the arrays.
    speeds : ndarray
        Taxi speeds (m/s), the columns.
    a_w : ndarray, shape (len(classes), len(speeds))
        Weighted r.m.s. seat acceleration (m/s^2).
    head_rms : ndarray, shape (len(classes), len(speeds))
        Unweighted r.m.s. head acceleration (m/s^2).
    weighting : str
        The seat's weighting (``"Wk"``).
    band : (float, float)
        Frequency band of the integrals (Hz).
    occupant : str or None
        The occupant whose seat and head these are.
    """

    classes: tuple[str, ...]
    speeds: np.ndarray
    a_w: np.ndarray
    head_rms: np.ndarray
    weighting: str
    band: tuple[float, float]
    occupant: str | None = None

    def comfort(self, roughness_class, speed_index) -> str:
        """Annex C comfort label of ``a_w`` for one class and speed.

        Parameters
        ----------
        roughness_class : str
            One of :attr:`classes`.
        speed_index : int
            Index into :attr:`speeds`.

        Returns
        -------
        str
            The ISO 2631-1 Annex C label (:func:`aircraft_ss.comfort.comfort_label`).
        """
        return comfort.comfort_label(self.a_w[self.classes.index(roughness_class), speed_index])

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        head = f"{'V (m/s)':>8}" + "".join(f"{'class ' + c:>10}" for c in self.classes)
        lines = [f"Seat a_w ({self.weighting}, m/s^2) on ISO 8608 runways, one track, "
                 f"{self.band[0]:g}-{self.band[1]:g} Hz", head]
        for j, v in enumerate(self.speeds):
            lines.append(f"{v:>8.3g}" + "".join(f"{a:>10.3g}" for a in self.a_w[:, j]))
        return "\n".join(lines)

    _units = {"speed": "m/s", "a_w": "m/s^2", "head_rms": "m/s^2"}

    def table(self) -> list[dict]:
        """One row per class and speed: seat a_w and head r.m.s. (m/s^2), the Annex C label.

        Returns
        -------
        list of dict
        """
        return [{"roughness_class": c, "speed": float(v), "a_w": float(self.a_w[i, j]),
                 "head_rms": float(self.head_rms[i, j]), "comfort": self.comfort(c, j)}
                for i, c in enumerate(self.classes) for j, v in enumerate(self.speeds)]


def speed_sweep_result_plot(result, *, ax=None, fig=None):
    """Draw ``a_w`` against speed, one curve per class, over the comfort bands.

    Parameters
    ----------
    result : SpeedSweepResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One axes: ``a_w`` (m/s^2, log scale) against speed (m/s); the ISO 2631-1
        Annex C ranges (:data:`aircraft_ss.comfort.COMFORT_SCALE`) as
        shaded, labelled horizontal bands (they overlap as in the
        standard).
    """
    if ax is None and fig is not None:        # a given figure: its first axes, or a new one
        from ..results import plot_axes

        ax = plot_axes(None, fig)
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.5))
    for c, a in zip(result.classes, result.a_w):
        ax.semilogy(result.speeds, a, "o-", ms=3, label=f"class {c}")
    data = result.a_w[result.a_w > 0]
    ylo = min(0.1, float(data.min()) / 1.5) if data.size else 0.1
    yhi = max(4.0, float(data.max()) * 1.5) if data.size else 4.0
    colors = plt.get_cmap("RdYlGn_r")(np.linspace(0.05, 0.95, len(comfort.COMFORT_SCALE)))
    for (lo, hi, label), color in zip(comfort.COMFORT_SCALE, colors):
        lo_, hi_ = max(lo, ylo), min(hi, yhi)
        ax.axhspan(lo_, hi_, color=color, alpha=0.15, lw=0)
        ax.text(1.01, math.sqrt(lo_ * hi_), label, color="0.25",
                transform=ax.get_yaxis_transform(), va="center", fontsize=8)
    ax.set_ylim(ylo, yhi)
    ax.set_xlim(float(result.speeds.min()), float(result.speeds.max()))
    ax.set_xlabel("taxi speed (m/s)")
    ax.set_ylabel(f"seat a_w ({result.weighting}, m/s²)")
    ax.set_title("Ride comfort on ISO 8608 runways (ISO 2631-1 Annex C bands)")
    ax.grid(True, which="both", alpha=0.3)
    legend = ax.legend(loc="lower right", fontsize=8)
    if ax.figure.get_layout_engine() is None:
        ax.figure.subplots_adjust(right=0.75)
    from ..plotting import control_plot

    return control_plot([list(ax.lines)], [[ax]], ax.figure, legend)


#: Default taxi speeds of the speed sweep (m/s), read-only: 20 from 2 to 40.
_SPEEDS = np.linspace(2, 40, 20)
_SPEEDS.flags.writeable = False


def comfort_speed_sweep(model, classes=("A", "B", "C", "D", "E"), speeds=_SPEEDS,
                        weighting="Wk", band=_BAND, n_freq=None, *,
                        occupant=None) -> SpeedSweepResult:
    r"""Seat ``a_w`` against taxi speed on ISO 8608 runways of several classes.

    Parameters
    ----------
    model : Model
        Model with runway inputs, a pitch DOF and an occupant.
    classes : sequence of str, optional
        ISO 8608 classes, default A to E.
    speeds : array_like, optional
        Taxi speeds (m/s), each > 0; default 20 speeds from 2 to 40 m/s.
    weighting : {"Wk", "Wd"}, optional
        Weighting of the seat acceleration, default ``"Wk"``.
    band : (float, float), optional
        Frequency band (Hz), default 0.5-80 Hz.
    n_freq : int, optional
        Grid size per speed, see :func:`random_runway_rms`.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    SpeedSweepResult
        ``a_w`` (m/s^2) and the unweighted head r.m.s. (m/s^2), shape
        (classes, speeds); printable, plottable.

    Raises
    ------
    ValueError
        For an empty or unknown class, a speed that is not > 0, no speeds,
        or a weighting that is None or unknown.

    Notes
    -----
    Each entry is :func:`random_runway_rms`'s
    :math:`a_w = [\int |W H|^2 G_d(f/V)/V\,df]^{1/2}`. The frequency
    response is computed once per speed and serves every class; as
    :math:`G_d` of the classes differ by factors of 4, ``a_w`` doubles
    from one class to the next.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> s = comfort_speed_sweep(paper_model(), classes=("A", "C"), speeds=[5.0, 20.0])
    >>> print(s.a_w.round(2))
    [[0.42 0.85]
     [1.67 3.41]]
    """
    if isinstance(classes, str):
        classes = (classes,)
    classes = tuple(_roughness_class(c) for c in classes)
    if not classes:
        raise ValueError("classes must hold at least one ISO 8608 class")
    try:
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"speeds must be an array of speeds (m/s), got {speeds!r}") from None
    if speeds.ndim != 1 or speeds.size == 0:
        raise ValueError(f"speeds must be a non-empty 1-D array (m/s), got shape {speeds.shape}")
    for k, v in enumerate(speeds):
        check_speed(v, f"speeds[{k}]")
    if weighting is None:
        raise ValueError("weighting must be a weighting name (e.g. 'Wk'), not None, for a_w")
    name, W = _weighting(weighting)
    band = _band(band)
    n_freq = _n_freq(n_freq)
    occ = model.topology.occupant(occupant).name
    _, seat_out, head_out, pair = _default_outputs(model, None, occ)
    modes = damped_modes(model)
    a_w = np.empty((len(classes), speeds.size))
    head = np.empty_like(a_w)
    for j, V in enumerate(speeds):
        f = _grid(model, band, V, n_freq, modes)
        H = _responses(model, f, V, pair)
        W2 = np.abs(W(2j * np.pi * f)) ** 2
        seat, hd = np.abs(H[seat_out]) ** 2, np.abs(H[head_out]) ** 2
        for i, c in enumerate(classes):
            Gt = _runway_psd(f, V, c)
            a_w[i, j] = _rms(W2 * seat * Gt, f)
            head[i, j] = _rms(hd * Gt, f)
    return SpeedSweepResult(classes, speeds, a_w, head, name, band, occ)


def speed_sweep_figure(model, classes=("A", "B", "C", "D", "E"), speeds=_SPEEDS,
                       *, occupant=None):
    """The speed-sweep figure of the report.

    Parameters
    ----------
    model : Model
        Model with runway inputs, a pitch DOF and a seat.
    classes : sequence of str, optional
        ISO 8608 classes, default A to E.
    speeds : array_like, optional
        Taxi speeds (m/s), default 2-40 m/s.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    matplotlib.figure.Figure
        :meth:`SpeedSweepResult.plot` of :func:`comfort_speed_sweep`.

    Notes
    -----
    See :func:`comfort_speed_sweep` for the equation,
    :math:`a_w(V) = [\\int |W_k H|^2 G_d(f/V)/V\\,df]^{1/2}`.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> fig = speed_sweep_figure(paper_model(), speeds=[5.0, 10.0])
    >>> len(fig.axes[0].lines)
    5
    """
    return comfort_speed_sweep(model, classes, speeds, occupant=occupant).plot().figure
