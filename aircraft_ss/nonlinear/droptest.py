"""The drop test of one gear (oleo strut and tyre) under a falling mass: the classic energy check."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import number, positive
from .._limits import check_samples
from ..model.gearlaws import G
from ..results import Result

if TYPE_CHECKING:
    from ..model.gearlaws import OleoStrut, Tyre

__all__ = ['DropTest', 'drop_test', 'drop_step_bound', 'RK4_DROP']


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
    substeps : int
        RK4 steps taken per recorded step ``dt`` (-): more than 1 where
        ``dt`` alone would not be stable on the stiffest motion, the strut
        damping and stops on the tyre mass (:func:`drop_test`).
    """

    time: np.ndarray
    stroke: np.ndarray
    tyre_deflection: np.ndarray
    strut_force: np.ndarray
    tyre_force: np.ndarray
    absorbed: float
    energy_lost: float
    efficiency: float
    substeps: int = 1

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
                f"strut efficiency {self.efficiency:.3f}"
                + (f" (RK4 at dt / {self.substeps}: the strut damping on the tyre mass is stiffer than dt)"
                   if self.substeps > 1 else ""))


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
        Recording step (s); default 0.1 ms. RK4 takes ``DropTest.substeps``
        equal steps within each, as many as keep ``h |lambda|`` within
        :data:`RK4_DROP` for the fastest eigenvalue of the two masses on the
        gear (:func:`drop_step_bound`): the strut's stop stiffness and its
        damping at the sink rate, on the tyre mass.
    gravity : float, optional
        m/s^2.

    Returns
    -------
    DropTest

    Raises
    ------
    FloatingPointError
        If the states stop being finite (naming the time).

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
    gravity = positive("gravity", gravity, "m/s^2")
    s0 = (-mt * gravity - strut.preload) / strut.stop_stiffness
    N = int(math.ceil(T / h - 1e-9))
    check_samples(N + 1, "steps", f"duration = {T:g} s at dt = {h:g} s", bytes_per_sample=64.0)
    sub = max(1, int(math.ceil(h * drop_step_bound(strut, tyre, m, mt, vs) / RK4_DROP - 1e-12)))
    check_samples(N * sub, "RK4 steps", f"duration = {T:g} s at dt = {h:g} s, split in {sub:.3g} RK4 steps "
                  f"for the strut damping at sink_rate = {vs:g} m/s on tyre_mass = {mt:g} kg,")
    hs = h / sub

    def rhs(z):
        y, yt, v, vt = z
        s, sd = s0 - (y - yt), -(v - vt)
        Fs = float(strut.force(s, sd))
        Ft = float(tyre.force(-yt, -vt))
        return np.array([v, vt, (L - m * gravity + Fs) / m, (-mt * gravity - Fs + Ft) / mt]), Fs, Ft

    Z = np.empty((N + 1, 4))
    Z[0] = [0.0, 0.0, -vs, -vs]
    with np.errstate(over="ignore", invalid="ignore"):       # a diverging drop is named below
        for k in range(N):
            z = Z[k]
            for _ in range(sub):
                a1 = rhs(z)[0]
                a2 = rhs(z + hs / 2 * a1)[0]
                a3 = rhs(z + hs / 2 * a2)[0]
                a4 = rhs(z + hs * a3)[0]
                z = z + hs / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            Z[k + 1] = z
            if not np.isfinite(z).all():
                raise FloatingPointError(
                    f"the drop diverged at t = {(k + 1) * h:.6g} s (dt = {h:g} s in {sub} RK4 steps): "
                    f"the gear is driven beyond its laws; a smaller dt resolves it if the step is the cause")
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
    return DropTest(t, s, d, Fs, Ft, absorbed, lost, eff, sub)


#: Largest ``h |lambda|`` :func:`drop_test` lets an RK4 step take (-): RK4 is stable on the
#: negative real axis up to ``h |lambda| = 2.785`` and on the imaginary axis up to ``2 sqrt(2)``;
#: 2 keeps a margin for the estimate of ``lambda``.
RK4_DROP = 2.0


def drop_step_bound(strut: OleoStrut, tyre: Tyre, mass, tyre_mass, sink_rate) -> float:
    """Fastest eigenvalue modulus (1/s) of the two masses on the linearised gear, over a drop.

    Parameters
    ----------
    strut : OleoStrut
    tyre : Tyre
    mass, tyre_mass : float
        Mass on the strut and between strut and tyre (kg).
    sink_rate : float
        Sink rate (m/s): the stroke rate the damping is linearised at.

    Returns
    -------
    float
        Largest ``|lambda|`` (1/s) of the two-mass system with the strut's
        stiffest rate (its stop stiffness plus the gas stiffness at full
        stroke) and its damping at a stroke rate equal to the sink rate
        (``c_l + 2 c_q v + F_f / v_f`` plus the stop damping), and the tyre's
        stiffness and damping.

    Examples
    --------
    >>> from aircraft_ss.model.gearlaws import Tyre, calibrate_oleo
    >>> strut = calibrate_oleo(86e3, 408e3, 625e3)
    >>> lam = drop_step_bound(strut, Tyre(1.59e6, 4066.0), 8770.0, 50.0, 2.0)
    >>> print(f"{lam:.3g} 1/s: RK4 needs dt <= {RK4_DROP / lam:.2g} s")
    1.59e+04 1/s: RK4 needs dt <= 0.00013 s
    """
    ks = strut.stop_stiffness + float(strut.stiffness(strut.stroke))
    cs = (strut.c_linear + 2 * max(strut.c_quad_compression, strut.c_quad_rebound) * sink_rate
          + strut.friction / strut.friction_velocity + strut.stop_damping)
    Minv = np.diag([1.0 / mass, 1.0 / tyre_mass])
    K = np.array([[ks, -ks], [-ks, ks + tyre.stiffness]])
    C = np.array([[cs, -cs], [-cs, cs + tyre.damping]])
    J = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ C]])
    return float(np.abs(np.linalg.eigvals(J)).max())
