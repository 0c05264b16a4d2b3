"""Loop at a point: one channel of a loop broken, the others closed, and its classical margins.

For a square loop transfer ``L`` closed in negative feedback (as in
:mod:`aircraft_ss.algorithms.margins`):

- :func:`loop_at_a_point`: the SISO loop seen at one named signal with every
  other channel closed (so that ``1 / (1 + L_i) = S_ii``);
- :func:`classical_margins`: its gain and phase margins, with the rules of
  ``control.stability_margins`` but located on the state-space frequency
  response (:class:`ClassicalMargins`).

Frequencies are rad/s in the calls and Hz in tables and plots.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.optimize

from .._checks import text_table
from ..results import Result, plot_axes
from .margins import _abcd, _check_loop, _db, _grid, _response

__all__ = ["ClassicalMargins", "loop_at_a_point", "classical_margins"]


def loop_at_a_point(L, signal) -> control.StateSpace:
    r"""The SISO loop seen at one channel, every other channel closed.

    Parameters
    ----------
    L : control.StateSpace
        Square loop transfer, negative feedback (:func:`loop_transfer`).
    signal : str or int
        The channel to break, by name (one of ``L.input_labels``) or index.

    Returns
    -------
    control.StateSpace
        SISO loop :math:`L_i = e_i^T (I + L \bar E_i)^{-1} L e_i`,
        :math:`\bar E_i` the identity with a zero at ``(i, i)``; for negative
        feedback, so that ``1 / (1 + L_i) = S_ii``. Named ``signal``.

    Raises
    ------
    ValueError
        For an unknown signal (the message lists the channels).

    Examples
    --------
    A diagonal loop: breaking one channel leaves its own loop.

    >>> import control
    >>> L = control.ss([[-1.0, 0.0], [0.0, -1.0]], [[2.0, 0.0], [0.0, 3.0]], [[1.0, 0.0], [0.0, 1.0]],
    ...                0.0, inputs=["a", "b"], outputs=["a", "b"])    # diag(2, 3) / (s + 1)
    >>> float(loop_at_a_point(L, "b").dcgain())
    3.0
    """
    L = _check_loop(L)
    labels = list(L.input_labels)
    if isinstance(signal, (int, np.integer)) and not isinstance(signal, bool):
        if not 0 <= signal < len(labels):
            raise ValueError(f"signal: index {signal} out of range for {len(labels)} channels")
        i = int(signal)
    elif signal in labels:
        i = labels.index(signal)
    else:
        raise ValueError(f"signal: unknown channel {signal!r}; the loop has {', '.join(labels)}")
    E = np.eye(len(labels))
    E[i, i] = 0.0
    A, B, C, D = _abcd(L)
    Z = np.eye(len(labels)) + D @ E
    Zi = np.linalg.inv(Z)
    # y = L (v e_i - E y): x' = A x + B (v e_i - E y), y = C x + D (v e_i - E y)
    Cy = Zi @ C
    Dy = Zi @ D
    Acl = A - B @ E @ Cy
    Bcl = B @ (np.eye(len(labels)) - E @ Dy)
    out = control.ss(Acl, Bcl[:, [i]], Cy[[i]], Dy[[i]][:, [i]], L.dt,
                     inputs=[labels[i]], outputs=[labels[i]], name=f"L_{labels[i]}")
    return out


@dataclass(frozen=True, eq=False)
class ClassicalMargins(Result):
    """Classical gain and phase margins of each channel, broken one at a time.

    Attributes
    ----------
    channels : tuple of str
    gain_margin : ndarray, shape (m,)
        Gain margin (-) of each channel's loop (``inf`` if the Nyquist plot
        never crosses the negative real axis).
    phase_margin : ndarray, shape (m,)
        Phase margin (deg).
    gain_crossover, phase_crossover : ndarray, shape (m,)
        Phase-crossover (gain-margin) and gain-crossover (phase-margin)
        frequencies (rad/s), NaN where none.
    location : str
    omega : ndarray
        Grid (rad/s) of the stored loop responses.
    responses : ndarray, shape (m, F)
        Each channel's loop ``L_i(j omega)`` (complex, -), for the plot.
    """

    channels: tuple
    gain_margin: np.ndarray
    phase_margin: np.ndarray
    gain_crossover: np.ndarray
    phase_crossover: np.ndarray
    location: str = "loop"
    omega: np.ndarray = field(default=None, repr=False)
    responses: np.ndarray = field(default=None, repr=False)

    def table(self) -> list[dict]:
        """One row per channel.

        Returns
        -------
        list of dict
            ``channel``, ``gain_margin`` (-), ``gain_margin_db`` (dB),
            ``phase_margin_deg`` (deg), ``gm_frequency_hz``,
            ``pm_frequency_hz`` (Hz).
        """
        return [{"channel": c, "gain_margin": float(g), "gain_margin_db": _db(g),
                 "phase_margin_deg": float(p), "gm_frequency_hz": float(wg) / (2 * math.pi),
                 "pm_frequency_hz": float(wp) / (2 * math.pi)}
                for c, g, p, wg, wp in zip(self.channels, self.gain_margin, self.phase_margin,
                                           self.gain_crossover, self.phase_crossover)]

    def text(self) -> str:
        """The margins as text (dB, deg, Hz).

        Returns
        -------
        str
        """
        rows = [(r["channel"], f"{r['gain_margin_db']:+.2f}", f"{r['gm_frequency_hz']:.3g}",
                 f"{r['phase_margin_deg']:.2f}", f"{r['pm_frequency_hz']:.3g}") for r in self.table()]
        return (f"classical margins, loop broken at each channel of the {self.location}\n"
                + text_table(("channel", "GM (dB)", "at (Hz)", "PM (deg)", "at (Hz)"), rows))


def classical_margins_plot(result, *, ax=None, fig=None):
    """Nyquist curves of each channel's loop near the critical point.

    Parameters
    ----------
    result : ClassicalMargins
        What to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
        ``L_i(j omega)`` (-) in the complex plane for the positive
        frequencies of the grid, one line per channel, the critical
        point -1 and the unit circle, limited to |L| <= 3.
    """
    from ..plotting import STYLES, control_plot

    ax = plot_axes(ax, fig)
    lines = []
    for k, c in enumerate(result.channels):
        color, ls, _ = STYLES[k % len(STYLES)]
        z = result.responses[k]
        lines.extend(ax.plot(z.real, z.imag, color=color, ls=ls, lw=1.0, label=c))
    th = np.linspace(0, 2 * np.pi, 200)
    lines.extend(ax.plot(np.cos(th), np.sin(th), color="0.6", lw=0.6))
    lines.extend(ax.plot([-1], [1e-12], "k+", ms=10))
    ax.set_xlim(-3, 3)
    ax.set_ylim(-3, 3)
    ax.set_aspect("equal")
    ax.set_xlabel("Re L (-)")
    ax.set_ylabel("Im L (-)")
    ax.set_title(f"loop at each channel of the {result.location} [classical_margins]",
                 fontsize="medium")
    ax.grid(alpha=0.3)
    legend = ax.legend(fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def _classical(Li: control.StateSpace, w: np.ndarray):
    """(GM, PM, phase-crossover, gain-crossover frequency) of a SISO loop, by its state space.

    python-control's rules (``control.stability_margins``): the gain margin
    nearest 1 (in log) over the crossings of the negative real axis, the phase
    margin smallest in magnitude over the unit-gain crossings; each crossing
    is located on ``w`` and refined by Brent's method on the exact response."""
    w = w[w > 0]

    def H(x):
        return _response(Li, np.atleast_1d(np.asarray(x, float)))[:, 0, 0]

    h = H(w)
    with np.errstate(divide="ignore"):
        mag = np.log(np.abs(h))
    arg = np.angle(-h)

    def cross(values, fun):
        idx = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)
        out = []
        for i in idx:
            if abs(values[i] - values[i + 1]) > math.pi:      # a wrap of the angle, not a crossing
                continue
            out.append(scipy.optimize.brentq(lambda x: fun(x), w[i], w[i + 1], xtol=1e-14,
                                             rtol=1e-13))
        return np.array(out)

    w180 = cross(arg, lambda x: float(np.angle(-H(x))[0]))
    if w180.size:
        r = H(w180)
        w180 = w180[r.real <= 0]
    wc = cross(mag, lambda x: float(np.log(np.abs(H(x)))[0]))
    gm, wg = math.inf, math.nan
    if w180.size:
        with np.errstate(divide="ignore"):
            G = 1.0 / np.abs(H(w180))
        k = int(np.argmin(np.abs(np.log(G))))
        gm, wg = float(G[k]), float(w180[k])
    pm, wp = math.inf, math.nan
    if wc.size:
        PM = np.remainder(np.angle(H(wc), deg=True), 360.0) - 180.0
        k = int(np.argmin(np.abs(PM)))
        pm, wp = float(PM[k]), float(wc[k])
    return gm, pm, wg, wp


def classical_margins(L, signals=None, omega=None, *, location: str = "loop") -> ClassicalMargins:
    """Classical gain and phase margins with the loop broken at each named signal.

    Parameters
    ----------
    L : control.StateSpace
        Square loop transfer, negative feedback.
    signals : str or sequence of str, optional
        The channels to break (default all), by name.
    omega : array_like, optional
        Grid (rad/s) of the stored responses (for the plot); default as
        :func:`disk_margins`.
    location : str, optional
        A word for the break point, for tables.

    Returns
    -------
    ClassicalMargins
        Of each :func:`loop_at_a_point`, with the rules of
        ``control.stability_margins`` (the gain margin nearest 1, the phase
        margin smallest in magnitude) but located on the loop's frequency
        response and refined by Brent's method: polynomial root finding, as
        python-control does, loses every digit on a high-order loop.

    Examples
    --------
    >>> import control
    >>> L = control.ss(control.tf(4, [1, 1, 0]), inputs="e", outputs="e")
    >>> cm = classical_margins(L)
    >>> import math
    >>> wc = math.sqrt((math.sqrt(65) - 1) / 2)        # |L(j wc)| = 1
    >>> print(f"{cm.phase_margin[0]:.6f} {90 - math.degrees(math.atan(wc)):.6f}")
    28.020176 28.020176
    """
    L = _check_loop(L)
    if signals is None:
        signals = list(L.input_labels)
    elif isinstance(signals, str):
        signals = [signals]
    w = _grid(L, omega)
    gm, pm, wg, wp, resp = [], [], [], [], []
    for s in signals:
        Li = loop_at_a_point(L, s)
        g, p, wgi, wpi = _classical(Li, w)
        gm.append(g)
        pm.append(p)
        wg.append(wgi)
        wp.append(wpi)
        resp.append(_response(Li, w)[:, 0, 0])
    return ClassicalMargins(tuple(signals), np.array(gm, float), np.array(pm, float),
                            np.array(wg, float), np.array(wp, float), location, w, np.array(resp))
