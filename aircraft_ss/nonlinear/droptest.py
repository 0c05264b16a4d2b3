"""The drop test of one gear (oleo strut and tyre) under a falling mass: the classic energy check."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import number, positive
from ..model.gearlaws import G
from ..results import Result

if TYPE_CHECKING:
    from ..model.gearlaws import OleoStrut, Tyre

__all__ = ['DropTest', 'drop_test']


@dataclass(frozen=True, eq=False)
class DropTest(Result):
    """A single-gear drop test and its energy balance.

    Attributes
    ----------
    time : ndarray
        Times (s).
    stroke, tyre_deflection : ndarray
        Strut stroke and tyre compression (m).
    strut_force, tyre_force : ndarray
        Loads (N).
    absorbed : float
        Work of the strut and tyre forces over the run, ``int F_s s' + F_t d' dt`` (J).
    energy_lost : float
        Kinetic plus potential energy lost by the two masses (J), gravity net of lift.
    efficiency : float
        Strut efficiency: work of the strut from leaving its top-out stop to
        its largest stroke, divided by its peak load times that stroke (-).
        Oleo-pneumatic struts reach about 0.7-0.9 (shock-absorber efficiency
        tables of "Aircraft Landing Gear Design: Principles and Practices",
        AIAA Education Series, 1988, and of "Aircraft Design: A Conceptual
        Approach", AIAA Education Series).
    """

    time: np.ndarray
    stroke: np.ndarray
    tyre_deflection: np.ndarray
    strut_force: np.ndarray
    tyre_force: np.ndarray
    absorbed: float
    energy_lost: float
    efficiency: float

    @property
    def energy_error(self) -> float:
        """``|absorbed - energy_lost| / energy_lost`` (-)."""
        return abs(self.absorbed - self.energy_lost) / self.energy_lost

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"drop test: peak strut load {self.strut_force.max() / 1e3:.4g} kN, stroke "
                f"{self.stroke.max():.4g} m, energy absorbed {self.absorbed / 1e3:.4g} kJ "
                f"(energy lost {self.energy_lost / 1e3:.4g} kJ, error {self.energy_error:.2e}), "
                f"strut efficiency {self.efficiency:.3f}")


def drop_test_plot(result, *, ax=None, fig=None):
    """Plot the strut load (kN) against its stroke (m): the load-stroke curve.

    Parameters
    ----------
    result : DropTest
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One line, the load-stroke curve.
    """
    from ..plotting import STYLES
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    color, ls, _ = STYLES[0]
    lines = ax.plot(result.stroke, result.strut_force / 1e3, color=color, ls=ls, lw=1.0)
    return finish_plot(ax, lines, xlabel="stroke (m)", ylabel="strut load (kN)", legend=False)


def drop_test(strut: OleoStrut, tyre: Tyre, mass, tyre_mass, sink_rate, lift=None,
              duration=0.5, dt=1e-4, gravity=G) -> DropTest:
    """Drop a mass on one gear (strut and tyre) and balance the energy.

    Parameters
    ----------
    strut : OleoStrut
    tyre : Tyre
    mass : float
        Mass on the strut (kg), > 0.
    tyre_mass : float
        Mass between strut and tyre (kg), > 0.
    sink_rate : float
        Vertical speed at contact (m/s, positive down), > 0.
    lift : float, optional
        Constant upward force on ``mass`` (N); default its weight (wing lift
        equal to weight, the usual drop-test idealisation).
    duration : float, optional
        Run length (s); default 0.5.
    dt : float, optional
        RK4 step (s); default 0.1 ms.
    gravity : float, optional
        m/s^2.

    Returns
    -------
    DropTest

    Notes
    -----
    Starts with the strut on its top-out stop carrying the tyre mass's
    weight and the tyre just touching; ``m y'' = L - m g + F_s``,
    ``m_t y_t'' = -m_t g - F_s + F_t``, ``s = s_0 - (y - y_t)``,
    ``d = -y_t``. The work is integrated by the trapezoidal rule from the
    recorded forces and rates, independently of the integrator.

    Examples
    --------
    >>> from aircraft_ss.model.gearlaws import G, Tyre, calibrate_oleo
    >>> strut = calibrate_oleo(86e3, 408e3, 625e3)
    >>> test = drop_test(strut, Tyre(1.59e6, 4066.0), 86e3 / G, 260.0, 3.0, duration=0.3)
    >>> print(f"error {test.energy_error:.0e}, efficiency {test.efficiency:.2f}")
    error 4e-06, efficiency 0.80
    """
    m = positive("mass", mass, "kg")
    mt = positive("tyre_mass", tyre_mass, "kg")
    vs = positive("sink_rate (positive down)", sink_rate, "m/s")
    L = m * gravity if lift is None else number("lift", lift, "N")
    T = positive("duration", duration, "s")
    h = positive("dt", dt, "s")
    s0 = (-mt * gravity - strut.preload) / strut.stop_stiffness
    N = int(math.ceil(T / h - 1e-9))

    def rhs(z):
        y, yt, v, vt = z
        s, sd = s0 - (y - yt), -(v - vt)
        Fs = float(strut.force(s, sd))
        Ft = float(tyre.force(-yt, -vt))
        return np.array([v, vt, (L - m * gravity + Fs) / m, (-mt * gravity - Fs + Ft) / mt]), Fs, Ft

    Z = np.empty((N + 1, 4))
    Z[0] = [0.0, 0.0, -vs, -vs]
    for k in range(N):
        z = Z[k]
        a1 = rhs(z)[0]
        a2 = rhs(z + h / 2 * a1)[0]
        a3 = rhs(z + h / 2 * a2)[0]
        a4 = rhs(z + h * a3)[0]
        Z[k + 1] = z + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
    t = np.arange(N + 1) * h
    y, yt, v, vt = Z.T
    s, sd, d, dd = s0 - (y - yt), -(v - vt), -yt, -vt
    Fs, Ft = strut.force(s, sd), tyre.force(d, dd)
    absorbed = float(np.trapezoid(Fs * sd + Ft * dd, t))
    ke = 0.5 * m * v ** 2 + 0.5 * mt * vt ** 2
    pe = (m * gravity - L) * y + mt * gravity * yt
    lost = float((ke[0] + pe[0]) - (ke[-1] + pe[-1]))
    k = int(np.argmax(s))
    j = int(np.argmax(s >= 0.0))  # off the top-out stop
    travel = s[k] - s[j]
    work = float(np.trapezoid((Fs * sd)[j:k + 1], t[j:k + 1]))
    eff = work / (Fs[j:k + 1].max() * travel) if k > j and travel > 0 else math.nan
    return DropTest(t, s, d, Fs, Ft, absorbed, lost, eff)
