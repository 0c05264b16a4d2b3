"""Active-gear designs closed around the nonlinear ground plant, with actuator limits.

A design of :mod:`aircraft_ss.active` (its controller reads plant outputs and
commands the gear forces ``u_*``) is closed around
:class:`~aircraft_ss.nonlinear.GroundPlant` through an actuator that
saturates and lags::

    u_cmd = controller(sensors),   u' = (clip(u_cmd, -F_max, F_max) - u) / tau.

The sensors are the design's: kinematic ones (strokes, displacements,
velocities) are the same linear maps of the state as in the linear plant;
acceleration sensors are taken from the nonlinear accelerations. The seat
``a_w`` (ISO 2631-1, ``Wk``) of each design on a runway is set beside the
passive nonlinear aircraft and beside the linear closed loop's prediction.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from .._checks import flag, positive
from ..comfort.iso2631 import evaluate
from ..exceptions import ModelError
from ..results import Result
from .groundrun import GroundRun, ground_runs, refuse_exceedances
from .integrators import METHODS
from .plant import RK4_LIMIT, GroundPlant
from .scenarios import _ground_profiles, check_resolution, run_steps, runway_inputs

__all__ = ["ActuatorLimits", "ClosedLoopRun", "NonlinearComparison", "closed_loop_run", "compare_nonlinear",
           "lagged_loop_growth"]


@dataclass(frozen=True)
class ActuatorLimits:
    """Force saturation and first-order lag of every gear actuator.

    Parameters
    ----------
    force : float
        Largest force magnitude (N); default 30 kN.
    lag : float
        Time constant of the first-order lag (s); default 10 ms.
    """

    force: float = 30e3
    lag: float = 0.01

    def __post_init__(self):
        positive("ActuatorLimits.force", self.force, "N")
        positive("ActuatorLimits.lag", self.lag, "s")


def _sensor_maps(design, plant: GroundPlant):
    """Rows giving each sensor from the state (kinematic) or from the accelerations."""
    ap = design.plant
    sysp = ap.system
    model = plant.model
    n = model.n
    A, B = sysp.A, sysp.B
    A21, A22, B2 = A[n:, :n], A[n:, n:], B[n:]
    names = list(design.controller.input_labels)
    Ck, Dk, Pa, kind = [], [], [], []
    states = list(sysp.state_labels)
    for name in names:
        if name not in sysp.output_labels and name.startswith("state_") and name[6:] in states:
            Ck.append(np.eye(2 * n)[states.index(name[6:])]); Dk.append(np.zeros(B.shape[1]))
            Pa.append(np.zeros(n)); kind.append("state")
            continue
        j = sysp.output_labels.index(name)
        c, d = sysp.C[j], sysp.D[j]
        p = np.linalg.solve(A21.T, c[:n])
        scale = max(np.abs(c).max(), 1e-300)
        if (np.abs(p @ A22 - c[n:]).max() <= 1e-9 * scale
                and np.abs(p @ B2 - d).max() <= 1e-9 * max(np.abs(d).max(), scale * 1e-6)
                and np.abs(p).max() > 0):
            Ck.append(np.zeros(2 * n)); Dk.append(np.zeros(B.shape[1])); Pa.append(p); kind.append("acc")
        else:
            Ck.append(c); Dk.append(d); Pa.append(np.zeros(n)); kind.append("kin")
    return np.array(Ck), np.array(Dk), np.array(Pa), kind


def _loop_inputs(plant: GroundPlant, design, profile, V, N, dt):
    """What every closed-loop path steps with: times and runway inputs, sensor maps, controller.

    Returns ``th`` (the half-step times, s), ``R`` and ``RDtrue`` (runway heights, m, and rates,
    m/s, at them), ``RD`` (each step's mean rate), the sensor maps of :func:`_sensor_maps` and
    the controller's ``(A, B, C, D)``."""
    th = np.arange(2 * N + 1) * dt / 2
    R, RDtrue = runway_inputs(plant, profile, V * th, V)
    RD = (R[2::2] - R[:-2:2]) / dt
    Ck, Dk, Pa, _ = _sensor_maps(design, plant)
    ctrl = design.controller
    return th, R, RDtrue, RD, (Ck, Dk, Pa), tuple(np.asarray(m, dtype=float)
                                                  for m in (ctrl.A, ctrl.B, ctrl.C, ctrl.D))


@dataclass(frozen=True, eq=False)
class ClosedLoopRun(Result):
    """A nonlinear run with an active-gear design.

    Attributes
    ----------
    design : str
        Design name.
    run : GroundRun
        The run's gear figures (the strut forces are the oleo's; the
        actuator forces are separate).
    force : ndarray, shape (n_act, N)
        Actuator forces (N), after saturation and lag.
    command : ndarray, shape (n_act, N)
        Commanded forces (N), before saturation.
    limits : ActuatorLimits
    """

    design: str
    run: GroundRun
    force: np.ndarray
    command: np.ndarray
    limits: ActuatorLimits

    @property
    def saturated(self) -> float:
        """Share of the time any actuator command exceeds the force limit (-)."""
        return float((np.abs(self.command) > self.limits.force).any(axis=0).mean())

    def verdicts(self) -> list[str]:
        """The run's verdicts: ``OUT OF MODEL`` where a gear limit is exceeded (``run.exceedances``).

        Returns
        -------
        list of str
        """
        return self.run.verdicts()

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"design {self.design!r}: peak actuator force {np.abs(self.force).max() / 1e3:.3g} kN"
                + (f", SATURATES {100 * self.saturated:.1f} % of the time" if self.saturated else "")
                + "\n" + self.run.text())


def closed_loop_run_plot(result, *, ax=None, fig=None):
    """Plot the commanded (dotted) and delivered actuator forces in kN against time in s.

    Parameters
    ----------
    result : ClosedLoopRun
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        Per actuator, the delivered (solid) and commanded (dotted) force
        in one colour, and the force limits (kN) as black lines, with a legend.
    """
    from ..plotting import STYLES
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    lines = []
    for i in range(result.force.shape[0]):
        color = STYLES[i % len(STYLES)][0]
        lines.extend(ax.plot(result.run.time, result.force[i] / 1e3, color=color, ls="-", lw=1.0,
                             label=f"actuator {i}"))
        lines.extend(ax.plot(result.run.time, result.command[i] / 1e3, color=color, ls=":", lw=1.0))
    lines.append(ax.axhline(result.limits.force / 1e3, color="k", lw=0.8))
    lines.append(ax.axhline(-result.limits.force / 1e3, color="k", lw=0.8))
    return finish_plot(ax, lines, xlabel="time (s)", ylabel="actuator force (kN)", title=f"design {result.design!r}")


def lagged_loop_growth(design, lag: float) -> float:
    r"""Largest real part (1/s) of a continuous design's loop with a first-order actuator lag.

    Parameters
    ----------
    design : ActiveDesign or RobustDesign
        A continuous design (``design.dt`` None).
    lag : float
        Time constant (s) of the lag between the command and the gear force, > 0.

    Returns
    -------
    float
        The largest real part of the eigenvalues (1/s) of the linear loop
        :math:`\dot x = A x + B_u f`, :math:`\dot x_k = A_k x_k + B_k y`,
        :math:`\tau \dot f = C_k x_k + D_k y - f`, :math:`y = C_y x + D_{yu} f`
        (the plant with an ideal force source the controller is closed
        around, runway at rest): negative for a loop the lag leaves stable.
        It is :func:`aircraft_ss.active.designs.actuator_loop_growth` with the
        first-order actuator of this lag, whatever actuator the design assumed.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import skyhook_design
    >>> bool(lagged_loop_growth(skyhook_design(paper_model()), 0.01) < 0)
    True
    """
    from ..active.designs import actuator_loop_growth
    from ..active.implementation import lag_actuator

    return actuator_loop_growth(design, lag_actuator(lag))


def closed_loop_run(plant: GroundPlant, design, profile, speed, duration, dt=1e-3,
                    limits: ActuatorLimits = ActuatorLimits(), method="auto",
                    engine="auto", strict=False) -> ClosedLoopRun:
    """A taxi run of the nonlinear plant under an active-gear design.

    Parameters
    ----------
    plant : GroundPlant
    design : ActiveDesign, RobustDesign or control.LTI
        Any design :func:`aircraft_ss.active.as_design` takes, on
        ``plant.model`` (same actuators): skyhook, LQR, LQG, H2,
        H-infinity, or a user controller from plant outputs to the actuators.
    profile : Profile
        The runway (one track).
    speed : float
        Ground speed (m/s).
    duration : float
        Run length (s).
    dt : float, optional
        Step (s); default 1 ms. With ``method="rk4"`` it is checked against
        the fastest closed-loop pole and the lag (an LQG design's Kalman
        filter, near -1.5e5 1/s, then needs about 2e-5 s).
    limits : ActuatorLimits, optional
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        ``"auto"`` (default): the fastest installed: ETDRK4 by its compiled
        kernel where numba is installed (the ``[fast]`` extra), otherwise
        the waveform method on numpy; ``run.method`` says which ran.
        ``"etdrk4"``: the closed loop linearised at the static
        equilibrium (plant, sensors, controller and actuator lag) is
        integrated exactly, and what the gear laws and the saturation add
        to it to fourth order (:func:`aircraft_ss.nonlinear.integrate`); the
        step is then limited only by the gear laws' own stiffness.
        ``"waveform"``: the same split, the remainder iterated over windows
        (faster on numpy; windows where the actuators saturate are halved
        and stepped by ETDRK4). ``"rk4"``: the classical RK4 on the whole
        loop.
    engine : {"auto", "numpy", "numba"}, optional
        For ``"etdrk4"``: ``"numba"`` runs the compiled kernel of
        :func:`aircraft_ss.nonlinear.integrate` on the closed loop (the
        saturations as further remainder entries), ``"numpy"`` the
        vectorised numpy path; ``"auto"`` (default): numba where installed.
        Both give the same result to rounding. The other methods run on
        numpy.
    strict : bool, optional
        Raise a ``ValueError`` naming the gear, the quantity and the time
        where the run leaves the gear model (as
        :func:`~aircraft_ss.nonlinear.scenarios.taxi_run` does);
        default False: the run finishes and its ``verdicts()`` say
        ``OUT OF MODEL``.

    Returns
    -------
    ClosedLoopRun

    Raises
    ------
    ModelError
        If the design's actuators are not the model's.
    ValueError
        For a step too coarse for the closed loop, a sampled design whose
        sample time is not a whole number of steps, ``engine="numba"``
        with a method other than ETDRK4, or a continuous design whose loop
        the actuator lag makes unstable (:func:`lagged_loop_growth` >= 0)
        and whose run diverges.
    ImportError
        For ``engine="numba"`` without numba.

    Warns
    -----
    UserWarning
        For a continuous design whose loop the actuator lag makes unstable.

    Notes
    -----
    A sampled-data design (:func:`aircraft_ss.active.sampled.discretize`,
    ``design.dt`` set) runs as a hybrid loop whatever ``method``: the
    nonlinear plant and the actuator lag by the classical RK4 at the step
    ``dt``, the controller updated at its own sample times from the sensors
    sampled there, its command held in between (zero-order hold).
    """
    strict = flag("strict", strict)
    result = _closed_loop_run(plant, design, profile, speed, duration, dt, limits, method, engine)
    if strict:
        refuse_exceedances(f"the closed loop of {result.design!r}", result.run.exceedances)
    return result


#: Closed loops whose step matrices a plant keeps (the most recently used), so that runs of one design repeat
#: none of the matrix exponentials (0.65 s of a 5 s LQG run).
_LOOP_CACHE = 8


def _closed_loop_run(plant, design, profile, speed, duration, dt, limits, method, engine) -> ClosedLoopRun:
    from ..active.designs import as_design

    model = plant.model
    design = as_design(design, model)
    if tuple(design.plant.controls) != tuple(model.actuators):
        raise ModelError(f"design {design.name!r} drives {design.plant.controls}, the model has "
                         f"{model.actuators}")
    V = positive("speed", speed, "m/s")
    T = positive("duration", duration, "s")
    if not isinstance(limits, ActuatorLimits):
        raise ValueError(f"limits must be an ActuatorLimits (force in N, lag in s), got {type(limits).__name__}")
    if design.dt:
        return _closed_loop_sampled(plant, design, profile, V, T, dt, limits)
    grow = lagged_loop_growth(design, limits.lag)
    if grow >= 0:
        red = getattr(design, "reduction", None)
        act = getattr(design, "actuator", None)
        knows = ("the design assumed an actuator of "
                 f"{act.bandwidth_hz:.4g} Hz (a lag of {1 / (2 * math.pi * act.bandwidth_hz):.3g} s)"
                 if act is not None else "the design assumed an ideal force source")
        warnings.warn(
            f"design {design.name!r}: its loop is stable as designed but unstable with the "
            f"lag of {limits.lag:g} s (linearised at the static equilibrium, largest real part "
            f"{grow:.4g} 1/s), so the run may grow until the actuators saturate or diverge; {knows}"
            + (f" (and was designed on the plant with {red.text()})" if red is not None else "")
            + "; give ActuatorLimits(lag=...) nearer the design's assumption, or design with this "
            "actuator (actuator=lag_actuator(lag) in lqr_design, lqg_design or generalized_plant)",
            UserWarning, stacklevel=3)
    method, engine = _resolve(method, engine)
    if method in ("etdrk4", "waveform"):
        try:
            return _closed_loop_etd(plant, design, profile, V, T, dt, limits, method, engine)
        except (ValueError, FloatingPointError) as exc:   # the integrators' "diverged" is the latter
            if grow < 0:
                raise
            raise ValueError(f"design {design.name!r}: the run on the nonlinear plant diverged ("
                             f"{' '.join(str(exc).split())}): its loop with the actuator lag of "
                             f"{limits.lag:g} s is unstable (largest real part {grow:.4g} 1/s); give "
                             "ActuatorLimits(lag=...) nearer the design's assumption, or design with "
                             "the actuator's dynamics") from None
    dt, N = run_steps(plant, T, dt, "rk4")
    check_resolution(_ground_profiles(plant, profile, 1)[1], V, dt)
    lam = max(np.abs(np.linalg.eigvals(design.closed_loop.A)).max(initial=0.0), 1.0 / limits.lag)
    if dt * lam > RK4_LIMIT:
        raise ValueError(f"dt = {dt:g} s is too coarse for the closed loop of {design.name!r} "
                         f"(|lambda| = {lam:.4g} 1/s); use dt <= {RK4_LIMIT / lam:.3g} s")
    n, na = model.n, len(model.actuators)
    th, R, RDtrue, RD, (Ck, Dk, Pa), (Ac, Bc, Cc, Dc) = _loop_inputs(plant, design, profile, V, N, dt)
    F = plant.F
    Fmax, tau = limits.force, limits.lag

    def deriv(X, W, xc, u, i, k):
        r, rd = R[i], RD[k]
        Vt = W + F @ r
        xdd, _ = plant.accelerations(np.r_[X, Vt], r, rd, u)
        y = Ck @ np.r_[X, W] + Dk @ np.r_[r, u] + Pa @ xdd
        cmd = Cc @ xc + Dc @ y if Cc.size else Dc @ y
        dxc = Ac @ xc + Bc @ y if Ac.size else xc
        du = (np.clip(cmd, -Fmax, Fmax) - u) / tau
        return Vt, xdd - F @ rd, dxc, du, cmd

    X, W = np.zeros(n), np.zeros(n)
    xc, u = np.zeros(Ac.shape[0]), np.zeros(na)
    Y = np.zeros((N + 1, 2 * n))
    Uout = np.zeros((N + 1, na))
    Cmd = np.zeros((N + 1, na))
    h2, h6 = dt / 2, dt / 6
    for k in range(N):
        i = 2 * k
        v1, a1, c1, u1, cmd = deriv(X, W, xc, u, i, k)
        Cmd[k] = cmd
        v2, a2, c2, u2, _ = deriv(X + h2 * v1, W + h2 * a1, xc + h2 * c1, u + h2 * u1, i + 1, k)
        v3, a3, c3, u3, _ = deriv(X + h2 * v2, W + h2 * a2, xc + h2 * c2, u + h2 * u2, i + 1, k)
        v4, a4, c4, u4, _ = deriv(X + dt * v3, W + dt * a3, xc + dt * c3, u + dt * u3, i + 2, k)
        X = X + h6 * (v1 + 2 * (v2 + v3) + v4)
        W = W + h6 * (a1 + 2 * (a2 + a3) + a4)
        xc = xc + h6 * (c1 + 2 * (c2 + c3) + c4)
        u = u + h6 * (u1 + 2 * (u2 + u3) + u4)
        Y[k + 1] = np.r_[X, W + F @ R[i + 2]]
        Uout[k + 1] = u
    Cmd[N] = Cmd[N - 1]
    run = ground_runs(plant, f"taxi at {V:g} m/s, design {design.name}", th[::2], Y[:, None],
                      R[::2, None], RDtrue[::2, None], None, U=Uout[:, None], method="rk4 (numpy)")[0]
    return ClosedLoopRun(design.name, run, Uout.T, Cmd.T, limits)


def _resolve(method, engine):
    """The method and engine of a closed-loop run, ``"auto"`` resolved."""
    from ._kernels import compiled

    if method != "auto" and method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))} or 'auto', got {method!r}")
    if engine not in ("auto", "numpy", "numba"):
        raise ValueError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    have = compiled("etdrk4") is not None
    if engine == "numba" and not have:
        raise ImportError("engine='numba' needs numba (pip install 'aircraft_ss[fast]')")
    if method == "auto":
        method = "etdrk4" if engine == "numba" or (engine == "auto" and have) else "waveform"
    if method != "etdrk4":
        if engine == "numba":
            raise ValueError(f"engine='numba' runs the closed loop by ETDRK4, not method={method!r}")
        return method, "numpy"
    return method, ("numba" if engine != "numpy" and have else "numpy")


def _closed_loop_sampled(plant: GroundPlant, design, profile, V, T, dt, limits):
    """:func:`closed_loop_run` of a sampled controller: RK4 on the plant, the command held."""
    model = plant.model
    dt = plant.check_step(dt)
    Tc = float(design.dt)
    steps = Tc / dt
    if abs(steps - round(steps)) > 1e-9 * steps or round(steps) < 1:
        raise ValueError(f"dt = {dt:g} s: the controller's sample time {Tc:g} s must be a whole "
                         f"number of steps; use dt = {Tc:g} s or a fraction of it")
    steps = int(round(steps))
    lam = 1.0 / limits.lag
    if dt * lam > RK4_LIMIT:
        raise ValueError(f"dt = {dt:g} s is too coarse for the actuator lag {limits.lag:g} s; "
                         f"use dt <= {RK4_LIMIT / lam:.3g} s")
    n, na = model.n, len(model.actuators)
    N = max(int(math.ceil(T / dt - 1e-9)), 1)
    th, R, RDtrue, RD, (Ck, Dk, Pa), (Ac, Bc, Cc, Dc) = _loop_inputs(plant, design, profile, V, N, dt)
    F = plant.F
    Fmax, tau = limits.force, limits.lag

    def deriv(X, W, u, cmd, i, k):
        r, rd = R[i], RD[k]
        Vt = W + F @ r
        xdd, _ = plant.accelerations(np.r_[X, Vt], r, rd, u)
        return Vt, xdd - F @ rd, (np.clip(cmd, -Fmax, Fmax) - u) / tau

    X, W = np.zeros(n), np.zeros(n)
    xc, u = np.zeros(Ac.shape[0]), np.zeros(na)
    Y = np.zeros((N + 1, 2 * n))
    Uout = np.zeros((N + 1, na))
    Cmd = np.zeros((N + 1, na))
    cmd = np.zeros(na)
    h2, h6 = dt / 2, dt / 6
    for k in range(N):
        i = 2 * k
        if k % steps == 0:                         # a controller sample: read, update, hold
            r, rd = R[i], RD[k]
            xdd, _ = plant.accelerations(np.r_[X, W + F @ r], r, rd, u)
            y = Ck @ np.r_[X, W] + Dk @ np.r_[r, u] + Pa @ xdd
            cmd = Cc @ xc + Dc @ y if Cc.size else Dc @ y
            xc = Ac @ xc + Bc @ y if Ac.size else xc
        Cmd[k] = cmd
        v1, a1, u1 = deriv(X, W, u, cmd, i, k)
        v2, a2, u2 = deriv(X + h2 * v1, W + h2 * a1, u + h2 * u1, cmd, i + 1, k)
        v3, a3, u3 = deriv(X + h2 * v2, W + h2 * a2, u + h2 * u2, cmd, i + 1, k)
        v4, a4, u4 = deriv(X + dt * v3, W + dt * a3, u + dt * u3, cmd, i + 2, k)
        X = X + h6 * (v1 + 2 * (v2 + v3) + v4)
        W = W + h6 * (a1 + 2 * (a2 + a3) + a4)
        u = u + h6 * (u1 + 2 * (u2 + u3) + u4)
        Y[k + 1] = np.r_[X, W + F @ R[i + 2]]
        Uout[k + 1] = u
    Cmd[N] = Cmd[N - 1]
    run = ground_runs(plant, f"taxi at {V:g} m/s, design {design.name} at {1 / Tc:g} Hz", th[::2],
                      Y[:, None], R[::2, None], RDtrue[::2, None], None, U=Uout[:, None])[0]
    return ClosedLoopRun(design.name, run, Uout.T, Cmd.T, limits)


def _closed_loop_etd(plant: GroundPlant, design, profile, V, T, dt, limits, method, engine="numpy"):
    """:func:`closed_loop_run` by ETDRK4 (or the waveform method) about the linearised closed loop."""
    from ..algorithms.expint import jacobians
    from .integrators import _stepper, etd_matrices, remainder_function

    model = plant.model
    dt, N = run_steps(plant, T, dt, "etdrk4")
    check_resolution(_ground_profiles(plant, profile, 1)[1], V, dt)
    n, na, g = model.n, len(model.actuators), len(plant.laws)
    th, R, RDtrue, RD, (Ck, Dk, Pa), (Ac, Bc, Cc, Dc) = _loop_inputs(plant, design, profile, V, N, dt)
    R, RD = R[:, None], RD[:, None]
    nc = Ac.shape[0]
    J, Jr, Jd, BN = (a[0] if a.ndim == 3 else a for a in etd_matrices(plant))
    FT = plant.F.T
    Fmax, tau = limits.force, limits.lag
    m = 2 * n

    def loop(Z, r, rd, dF, sat):
        """Closed-loop rate, affine in every argument, and the command (N)."""
        Y, xc, u = Z[..., :m], Z[..., m:m + nc], Z[..., m + nc:]
        nv = np.concatenate([dF, np.zeros(Z.shape[:-1] + (1,)), u], axis=-1)
        Yd = Y @ J.T + r @ Jr.T + rd @ Jd.T + nv @ BN.T
        xdd = Yd[..., n:] + rd @ FT
        y = Y @ Ck.T + np.concatenate([r, u], axis=-1) @ Dk.T + xdd @ Pa.T
        cmd = xc @ Cc.T + y @ Dc.T
        dxc = xc @ Ac.T + y @ Bc.T
        return np.concatenate([Yd, dxc, (cmd + sat - u) / tau], axis=-1), cmd

    mz, ng = m + nc + na, R.shape[-1]
    zero_f, zero_s = np.zeros((1, 2 * g)), np.zeros((1, na))
    Jcl, Jrcl, Jdcl = (a[0] for a in jacobians(lambda Z, r, rd: loop(Z, r, rd, zero_f, zero_s)[0], mz, ng))
    z0, r0 = np.zeros((1, mz)), np.zeros((1, ng))
    BNcl = np.empty((mz, 2 * g + na))
    for j in range(2 * g + na):  # affine in the remainder: one difference per column is exact
        e = np.zeros((1, 2 * g + na))
        e[0, j] = 1.0
        BNcl[:, j] = loop(z0, r0, r0, e[:, :2 * g], e[:, 2 * g:])[0][0]
    plant_rem = remainder_function(plant, R, RD)

    def remainder(Z, i, k):
        dF = plant_rem(Z[..., :m], i, k)[..., :2 * g]
        _, cmd = loop(Z, R[i], RD[k], dF, np.zeros(Z.shape[:-1] + (na,)))
        return np.concatenate([dF, np.clip(cmd, -Fmax, Fmax) - cmd], axis=-1)

    stepper = _stepper(plant, dt, method, (Jcl, Jrcl, Jdcl, BNcl), keep=_LOOP_CACHE)
    if engine == "numba":
        Z = _compiled_loop(plant, loop, stepper, R, RD, mz, Fmax, dt)
    else:
        Z = stepper.run(remainder, np.zeros((1, mz)), R, RD, N)[:, 0]
    # commands at the steps, all at once (the last step's runway rate held)
    RDs = np.concatenate([RD[:, 0], RD[-1:, 0]])
    Rs = R[::2, 0]
    rem_t = remainder_function(plant, Rs[None], RDs[None])
    dF = rem_t(Z[:, :m], 0, 0)[:, :2 * g]
    _, Cmd = loop(Z, Rs, RDs, dF, np.zeros((N + 1, na)))
    Y = Z[:, :m].copy()
    Y[:, n:] += Rs @ FT
    Uout = Z[:, m + nc:]
    run = ground_runs(plant, f"taxi at {V:g} m/s, design {design.name}", th[::2], Y[:, None],
                      R[::2], RDtrue[::2, None], None, U=Uout[:, None], method=f"{method} ({engine})")[0]
    return ClosedLoopRun(design.name, run, Uout.T.copy(), Cmd.T.copy(), limits)


def _compiled_loop(plant: GroundPlant, loop, stepper, R, RD, mz, fmax, dt):
    """The closed loop's states at the steps by the compiled ETDRK4 kernel (one run).

    The kernel's remainder is the gear forces' departures (from the gear
    kinematics, linear maps of the plant's states) and the saturations
    ``clip(cmd) - cmd`` of the commands, linear maps of the loop's states,
    the runway and the gear forces' departures; ``loop`` is linear, so its
    values at unit vectors are those maps.
    """
    from ._kernels import compiled, fused_matrices
    from .integrators import _gear_projections, check_finite

    g, ng = len(plant.laws), R.shape[-1]
    na = stepper.Q.shape[0] - 2 * g          # the remainder: 2g gear entries, one per actuator

    def unit(k, block):
        parts = [np.zeros((k, q)) for q in (mz, ng, ng, 2 * g, na)]
        parts[block] = np.eye(k)
        return loop(*parts)[1]

    Pw, Pwr, Pwrd, off, G = _gear_projections(plant, mz)
    Pw = np.hstack([Pw, unit(mz, 0)])
    Pwr = np.hstack([Pwr, unit(ng, 1)])
    Pwrd = np.hstack([Pwrd, unit(ng, 2)])
    CdF = np.ascontiguousarray(unit(2 * g, 3))
    off = np.concatenate([off, np.zeros(na)])
    N = RD.shape[0]
    out = np.empty((N + 1, 1, mz))
    out[0] = 0.0
    compiled("etdrk4")(np.zeros((1, mz)), np.ascontiguousarray(R), np.ascontiguousarray(RD),
                       np.zeros(R.shape[:2] + (0,)), fused_matrices(stepper, Pw, Pwr, Pwrd), off, G, CdF,
                       float(fmax), out)
    return check_finite(out, dt)[:, 0]


@dataclass(frozen=True, eq=False)
class NonlinearComparison(Result):
    """Seat ``a_w`` of active-gear designs on the nonlinear plant against the linear prediction.

    Attributes
    ----------
    designs : tuple of str
    passive_nonlinear, passive_linear : float
        Seat a_w (m/s^2) of the passive aircraft, nonlinear and linear.
    nonlinear, linear : ndarray
        Seat a_w (m/s^2) of each design, nonlinear plant with actuator
        limits, and the linear closed loop without them.
    saturated : ndarray
        Share of the time each design's command exceeds the force limit (-).
    peak_force : ndarray
        Largest delivered actuator force of each design (N).
    runs : tuple of ClosedLoopRun
    """

    designs: tuple
    passive_nonlinear: float
    passive_linear: float
    nonlinear: np.ndarray
    linear: np.ndarray
    saturated: np.ndarray
    peak_force: np.ndarray
    runs: tuple

    def table(self) -> list[dict]:
        """One row per design, passive first (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``design``, ``a_w_nonlinear`` and ``a_w_linear`` (seat a_w,
            m/s^2), ``peak_force`` (N) and ``saturated`` (share of the time, -).
        """
        rows = [{"design": "passive", "a_w_nonlinear": float(self.passive_nonlinear),
                 "a_w_linear": float(self.passive_linear), "peak_force": 0.0, "saturated": 0.0}]
        rows += [{"design": d, "a_w_nonlinear": float(self.nonlinear[i]),
                  "a_w_linear": float(self.linear[i]), "peak_force": float(self.peak_force[i]),
                  "saturated": float(self.saturated[i])} for i, d in enumerate(self.designs)]
        return rows

    def text(self) -> str:
        """Readable table (m/s^2, %, kN).

        Returns
        -------
        str
        """
        rows = [f"{'design':<10}{'a_w nl':>9}{'red. nl %':>11}{'a_w lin':>9}{'red. lin %':>12}"
                f"{'peak kN':>9}{'saturated %':>13}",
                f"{'passive':<10}{self.passive_nonlinear:>9.4f}{'':>11}{self.passive_linear:>9.4f}"]
        for i, d in enumerate(self.designs):
            rn = 100 * (1 - self.nonlinear[i] / self.passive_nonlinear)
            rl = 100 * (1 - self.linear[i] / self.passive_linear)
            rows.append(f"{d:<10}{self.nonlinear[i]:>9.4f}{rn:>11.1f}{self.linear[i]:>9.4f}{rl:>12.1f}"
                        f"{self.peak_force[i] / 1e3:>9.2f}{100 * self.saturated[i]:>13.1f}"
                        + ("  SATURATES" if self.saturated[i] > 0 else ""))
        return "\n".join(rows)

    def headline(self) -> str:
        """One line: the passive seat ``a_w`` (m/s^2), nonlinear and linear, and the designs compared.

        Returns
        -------
        str
        """
        return (f"seat a_w of {', '.join(self.designs)} on the nonlinear plant against the linear prediction "
                f"(passive {self.passive_nonlinear:.3g} m/s^2 nonlinear, {self.passive_linear:.3g} linear)")


def nonlinear_comparison_plot(result, *, ax=None, fig=None):
    """Bar chart of the seat a_w (m/s^2), nonlinear and linear, per design.

    Parameters
    ----------
    result : NonlinearComparison
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        Two bars per design (passive first): the nonlinear plant with
        actuator limits and the linear prediction, with a legend.
    """
    from ..plotting import STYLES, control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    names = ["passive", *result.designs]
    x = np.arange(len(names))
    nl = ax.bar(x - 0.2, [result.passive_nonlinear, *result.nonlinear], 0.4, color=STYLES[0][0],
                label="nonlinear, limited")
    li = ax.bar(x + 0.2, [result.passive_linear, *result.linear], 0.4, color=STYLES[1][0],
                label="linear prediction")
    ax.set_xticks(x, names)
    ax.set_ylabel("seat a_w (m/s²)")
    ax.grid(alpha=0.3, axis="y")
    legend = ax.legend(loc="best", fontsize="small")
    return control_plot([list(nl) + list(li)], [[ax]], ax.figure, legend)


def compare_nonlinear(plant: GroundPlant, designs, profile, speed, duration, dt=1e-3,
                    limits: ActuatorLimits = ActuatorLimits(), method="auto",
                    engine="auto") -> NonlinearComparison:
    """Every design on the nonlinear plant with actuator limits, beside the linear prediction.

    Parameters
    ----------
    plant : GroundPlant
    designs : sequence of designs
        Any kind :func:`aircraft_ss.active.as_design` takes (skyhook, LQR,
        LQG, H2, H-infinity, user controllers), on ``plant.model``.
    profile : Profile
        The runway (e.g. ``runway.iso8608("C", ...)``).
    speed, duration, dt : float
        m/s, s, s (``dt`` default 1 ms).
    limits : ActuatorLimits, optional
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        Integration method of every run (:func:`closed_loop_run`; the
        passive run's ``"auto"`` as :func:`~aircraft_ss.nonlinear.scenarios.taxi_run`).
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`closed_loop_run` (and the passive run's, as for
        :func:`~aircraft_ss.nonlinear.scenarios.taxi_runs`).

    Returns
    -------
    NonlinearComparison
    """
    from ..active.designs import as_design, passive_design
    from ..algorithms.fastresponse import modal_forced_response
    from .scenarios import taxi_runs

    designs = list(designs) if not hasattr(designs, "closed_loop") else [designs]
    if not designs:
        raise ValueError("compare_nonlinear: designs is empty; give at least one ActiveDesign")
    names = [getattr(d, "name", None) for d in designs]
    for i, name in enumerate(names):
        if name in names[:i] or name == "passive":
            raise ValueError(f"designs[{i}]: the name {name!r} is "
                             + ("reserved for the passive plant" if name == "passive" else
                                f"that of designs[{names.index(name)}] already")
                             + "; give each design its own name (name=... of the design function)")
    model = plant.model
    designs = [as_design(d, model) for d in designs]
    seat = f"{model.topology.occupant().seat}_ddot"
    passive = taxi_runs(plant, [profile], speed, duration, dt, engine=engine, method=method)[0]
    t = passive.time
    R, _ = runway_inputs(plant, profile, speed * t, speed)
    settle = min(2.0, max(t[-1] - 1.0, 0.0) / 2)

    def a_w(t, a):
        return evaluate(t, a, settle=settle).a_w

    def linear(design):
        if design.dt:
            from ..active.sampled import sampled_response

            U = np.zeros((design.closed_loop.ninputs, t.size))
            for k, g in enumerate(model.ground_inputs):
                U[design.closed_loop.input_labels.index(g)] = R[:, k]
            resp = sampled_response(design.closed_loop, t, U)
            return a_w(resp.time, resp.outputs[list(resp.output_labels).index(seat)])
        resp = modal_forced_response(design.closed_loop, t, R.T)
        return a_w(t, resp.outputs[list(resp.output_labels).index(seat)])

    runs = [closed_loop_run(plant, d, profile, speed, duration, dt, limits, method, engine) for d in designs]
    for d, r in zip(designs, runs):
        if not np.all(np.isfinite(r.run.seat_acceleration)):
            grow = lagged_loop_growth(d, limits.lag) if not d.dt else float("nan")
            raise ValueError(f"design {d.name!r}: the run on the nonlinear plant diverged (non-finite "
                             f"response); its loop with the actuator lag of {limits.lag:g} s has a "
                             f"largest real part of {grow:.4g} 1/s: give ActuatorLimits(lag=...) nearer "
                             "the design's assumption, or design with the actuator's dynamics")
    return NonlinearComparison(
        tuple(d.name for d in designs), a_w(t, passive.seat_acceleration),
        linear(passive_design(model)),
        np.array([a_w(t, r.run.seat_acceleration) for r in runs]),
        np.array([linear(d) for d in designs]),
        np.array([r.saturated for r in runs]),
        np.array([np.abs(r.force).max() for r in runs]), tuple(runs))
