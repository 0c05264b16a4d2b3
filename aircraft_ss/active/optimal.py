"""Optimal active-gear designs: the LQR on a ride-comfort cost, the LQG on a Kalman estimate from the sensors."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import check_speed, flag, identifier, non_negative, positive, text_table
from ..algorithms import riccati as _solvers
from ..excitation.profiles import ISO8608_BAND, ISO8608_N0
from ..model.statespace import output_groups
from ..results import Result
from .designs import _as_plant, _finish, _with_state_outputs, search_design_plants
from .plant import ActivePlant, role_outputs, sensor_kind
from .runs import roughness_level

if TYPE_CHECKING:
    from .designs import ActiveDesign

__all__ = ['LQRCost', 'DEFAULT_WEIGHTS', 'lqr_cost', 'lqr_design', 'lqg_design']


#: Default weights of the LQR cost (:func:`lqr_cost`): ``seat``, ``head``,
#: ``bounce`` on accelerations (s^4/m^2), ``pitch``, ``roll`` on angular
#: accelerations (s^4/rad^2), ``stroke``, ``tyre`` on deflections (1/m^2),
#: ``force`` on actuator forces (1/N^2). Tuned so that on the class C runway
#: at 10 m/s the seat ``a_w`` falls by about half with strokes of a few cm and
#: forces of some ten kN (see the comparison in ``notebooks/06_active_gear``).
_WEIGHT_UNITS = {"seat": "s^4/m^2", "head": "s^4/m^2", "bounce": "s^4/m^2", "pitch": "s^4/rad^2",
                 "roll": "s^4/rad^2", "stroke": "1/m^2", "tyre": "1/m^2", "force": "1/N^2"}

DEFAULT_WEIGHTS = {
    "seat": 10.0,
    "head": 0.0,
    "bounce": 0.1,
    "pitch": 1.0,
    "roll": 1.0,
    "stroke": 1e6,
    "tyre": 1e2,
    "force": 1e-8,
}


@dataclass(frozen=True, eq=False)
class LQRCost(Result):
    r"""Quadratic cost ``J = integral(z' W z + u' R_u u) dt`` as LQR matrices.

    Attributes
    ----------
    outputs : tuple of str
        Plant outputs in ``z``.
    Cz, Dz : ndarray
        ``z = Cz X + Dz u`` (actuator columns only).
    W : ndarray
        Diagonal output weights.
    R_u : ndarray
        Force weight ``force * I`` (1/N^2).
    Q, R, N : ndarray
        ``Cz' W Cz``, ``Dz' W Dz + R_u``, ``Cz' W Dz``.
    weights : dict
        The named weights used.
    """

    outputs: tuple[str, ...]
    Cz: np.ndarray
    Dz: np.ndarray
    W: np.ndarray
    R_u: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    weights: dict

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        rows = [(o, f"{w:.3g}") for o, w in zip(self.outputs, np.diag(self.W))]
        rows.append(("force (each u)", f"{self.R_u[0, 0]:.3g}"))
        return "LQR cost  J = int z'Wz + u'R_u u dt\n" + text_table(("output", "weight"), rows)

    def table(self) -> list[dict]:
        """One row per weighted signal: the output (or the forces) and its weight.

        Returns
        -------
        list of dict
        """
        rows = [{"signal": o, "weight": float(w)} for o, w in zip(self.outputs, np.diag(self.W))]
        rows.append({"signal": "force (each u)", "weight": float(self.R_u[0, 0])})
        return rows


def lqr_cost(model, *, occupant: str | None = None, **weights: float) -> LQRCost:
    r"""The ride-comfort LQR cost on plant outputs and actuator forces.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`.
    occupant : str, optional
        The occupant (:attr:`Model.topology`) whose seat and head the
        ``seat`` and ``head`` weights act on; default the first declared.
    **weights : float
        Any of ``seat`` (on the occupant's seat acceleration), ``head`` (its
        head acceleration), ``bounce`` (the fuselage bounce acceleration),
        all s^4/m^2; ``pitch``, ``roll`` (the fuselage angular accelerations),
        s^4/rad^2; ``stroke`` (each gear stroke) and ``tyre`` (each tyre
        deflection), 1/m^2; ``force`` (each actuator force), 1/N^2. Missing
        ones take :data:`DEFAULT_WEIGHTS`; all must be finite and ``>= 0``.
        Terms whose output the model lacks (``roll`` in the ``"vertical"``
        variant) are dropped.

    Returns
    -------
    LQRCost

    Raises
    ------
    ValueError
        For an unknown weight name or a negative / non-finite weight, or if
        ``R`` is not positive definite (give ``force > 0``).

    Notes
    -----
    With ``z = Cz X + Dz u`` (the accelerations depend on ``u`` directly) the
    cost :math:`J = \int z^T W z + u^T R_u u \, dt` is, in LQR form,

    .. math::

        J = \int X^T Q X + 2 X^T N u + u^T R u \, dt,\quad
        Q = C_z^T W C_z,\; N = C_z^T W D_z,\; R = D_z^T W D_z + R_u.

    The runway columns of the plant are ignored: the regulator is designed
    on the actuator channel only.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> cost = lqr_cost(paper_model(), seat=1.0)
    >>> cost.outputs[:3]
    ('y_s_ddot', 'y_f_ddot', 'theta_ddot')
    >>> cost.Q.shape, cost.R.shape, cost.N.shape
    ((22, 22), (3, 3), (22, 3))
    """
    plant = _as_plant(model)
    unknown = [k for k in weights if k not in DEFAULT_WEIGHTS]
    if unknown:
        raise ValueError(f"weights: unknown weight(s) {', '.join(map(repr, unknown))}; "
                         f"known: {', '.join(DEFAULT_WEIGHTS)}")
    w = dict(DEFAULT_WEIGHTS)
    for k, v in weights.items():
        w[k] = non_negative(f"{k} weight", v, _WEIGHT_UNITS[k])
    sysp = plant.system
    groups = output_groups(plant.model)
    single = role_outputs(plant.model, occupant)
    terms = [(single[k], k) for k in ("seat", "head", "bounce", "pitch", "roll")]
    terms += [(o, "stroke") for o in groups["stroke"]] + [(o, "tyre") for o in groups["tyre"]]
    terms = [(o, k) for o, k in terms if o in sysp.output_labels and w[k] > 0]
    ui = [sysp.input_labels.index(u) for u in plant.controls]
    idx = [sysp.output_labels.index(o) for o, _ in terms]
    Cz = sysp.C[idx]
    Dz = sysp.D[idx][:, ui]
    Wd = np.diag([w[k] for _, k in terms])
    R_u = w["force"] * np.eye(len(ui))
    Q = Cz.T @ Wd @ Cz
    R = Dz.T @ Wd @ Dz + R_u
    N = Cz.T @ Wd @ Dz
    Q, R = (Q + Q.T) / 2, (R + R.T) / 2
    if np.linalg.eigvalsh(R).min() <= 1e-14 * max(np.abs(R).max(), 1e-300):
        raise ValueError("force: R = Dz' W Dz + force*I is not positive definite; give force > 0")
    return LQRCost(tuple(o for o, _ in terms), Cz, Dz, Wd, R_u, Q, R, N, w)




def _check_gain(gain, plant: ActivePlant) -> np.ndarray:
    K = np.asarray(gain, dtype=float)
    shape = (len(plant.controls), plant.system.nstates)
    if K.shape != shape:
        raise ValueError(f"gain: expected shape {shape} (actuators x plant states), got {K.shape}")
    if not np.all(np.isfinite(K)):
        raise ValueError("gain: has non-finite entries")
    return K


def lqr_design(model, *, gain=None, name: str = "lqr", allow_unstable: bool = False,
               occupant: str | None = None, **weights: float) -> ActiveDesign:
    r"""Full-state LQR on the ride-comfort cost of :func:`lqr_cost`.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`.
    gain : array_like, shape (n_act, 2n), optional
        A user state-feedback gain (N per state unit) instead of the LQR
        solution; it is checked for closed-loop stability.
    name : str, optional
        Design name, an identifier (default ``"lqr"``); also the
        controller's system name.
    allow_unstable : bool, optional
        Warn instead of raising :class:`UnstableDesignError`.
    occupant : str, optional
        The occupant of the ``seat`` and ``head`` weights (see :func:`lqr_cost`).
    **weights : float
        Cost weights, see :func:`lqr_cost` and :data:`DEFAULT_WEIGHTS`.

    Returns
    -------
    ActiveDesign
        Static controller ``u = -K X`` from the plant states (outputs
        ``"state_<state>"`` of the plant, an idealisation: full state
        measurement), ``parameters`` holds the weights.

    Raises
    ------
    ValueError
        For bad weights or a gain of wrong shape; :class:`UnstableDesignError`
        for a non-stabilising gain.

    Notes
    -----
    ``K = R^-1 (B_u^T S + N^T)`` with ``S`` the stabilising solution of the
    algebraic Riccati equation (``control.lqr(A, B_u, Q, R, N)``)

    .. math:: A^T S + S A - (S B_u + N) R^{-1} (B_u^T S + N^T) + Q = 0.

    The equation is always solved by SciPy (``method="scipy"``), with or
    without slycot installed: see :mod:`aircraft_ss.algorithms.riccati` for why.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> d = lqr_design(paper_model())
    >>> d.stable, d.gain.shape
    (True, (3, 22))
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    plant = _as_plant(model)
    identifier("name", name)
    cost = lqr_cost(plant, occupant=occupant, **weights)
    K = _lqr_gain(plant, cost) if gain is None else _check_gain(gain, plant)
    sysplant = _with_state_outputs(plant)
    ctrl = control.ss(np.zeros((0, 0)), np.zeros((0, K.shape[1])), np.zeros((K.shape[0], 0)), -K,
                      inputs=[f"state_{x}" for x in plant.system.state_labels],
                      outputs=list(plant.controls), name=name)
    return _finish(name, "lqr", plant, ctrl, K, "gain", allow_unstable,
                   parameters=dict(cost.weights, user_gain=gain is not None), sysplant=sysplant)


def _lqr_gain(plant: ActivePlant, cost: LQRCost) -> np.ndarray:
    """The LQR state-feedback gain (N per state unit) of ``cost`` on ``plant``'s actuators."""
    ui = [plant.system.input_labels.index(u) for u in plant.controls]
    A, B = plant.system.A, plant.system.B[:, ui]
    w = {k: v for k, v in cost.weights.items() if isinstance(v, (int, float)) and v > 0}
    spread = (f"weights from {min(w, key=w.get)}={min(w.values()):.3g} to "
              f"{max(w, key=w.get)}={max(w.values()):.3g}") if w else "these weights"
    if not np.any(cost.Q) and not np.any(cost.N):
        # only the force is weighted: u = 0 minimises the integral of u^T R u, and S = 0
        # solves the Riccati equation exactly, stabilising where the plant is stable
        if np.linalg.eigvals(A).real.max() < 0:
            return np.zeros((B.shape[1], A.shape[0]))
        raise ValueError("only the actuator force is weighted (every state weight is 0): the "
                         "optimum is no control, which does not stabilise this plant; weight a "
                         "response (seat, head, bounce, ...) as well")
    try:
        K, _, _ = _solvers.lqr(A, B, cost.Q, cost.R, cost.N, "weights")
    except ValueError as exc:
        raise ValueError(f"the LQR Riccati equation cannot be solved for {spread} ({exc}); "
                         f"bring the weights closer together") from None
    if not np.isfinite(K).all() or np.linalg.eigvals(A - B @ K).real.max() >= 0:
        raise ValueError(f"the LQR Riccati equation is not solved accurately for {spread} (the "
                         f"solution does not stabilise the plant, as an exact one must); bring the "
                         f"weights closer together")
    return K


def lqg_design(model, *, gain=None, speed: float = 10.0, roughness_class: float | str = "C",
               acc_noise: float = 1e-3, rate_noise: float = 1e-4, stroke_noise: float = 1e-5,
               name: str = "lqg", allow_unstable: bool = False, occupant: str | None = None,
               band="auto", **weights: float) -> ActiveDesign:
    r"""LQG: the LQR of :func:`lqr_design` on a Kalman estimate from the sensors.

    Parameters
    ----------
    model : Model or ActivePlant
        With an :class:`ActivePlant` its ``sensors`` are used, else the
        realistic set.
    gain : array_like, shape (n_act, n_design), optional
        A user state-feedback gain instead of the LQR solution, on the
        states of the design plant (``2n`` for a plant used as it is).
    speed : float, optional
        Taxi speed (m/s) of the runway disturbance model, > 0. Default 10.
    roughness_class : str or float, optional
        ISO 8608 class (``"A"`` ... ``"H"``) or its level ``Gd(n0)`` (m^3) of
        the disturbance model. Default ``"C"``.
    acc_noise, rate_noise, stroke_noise : float, optional
        One-sided noise densities of acceleration (m/s^2/sqrt(Hz)), rate
        (m/s/sqrt(Hz)) and displacement sensors (m/sqrt(Hz)), > 0; a sensor's
        kind follows its name (``*_ddot``/``acc_*`` and the floor accelerations,
        ``*_dot``/``vel_*``, other). Defaults 1e-3, 1e-4, 1e-5.
    name : str, optional
        Design name, an identifier (default ``"lqg"``); also the
        controller's system name.
    allow_unstable : bool, optional
        Warn instead of raising :class:`UnstableDesignError`.
    occupant : str, optional
        The occupant of the ``seat`` and ``head`` weights (see :func:`lqr_cost`).
    band : "auto", float or None, optional
        The plant the LQR gain and the Kalman filter are designed on
        (:func:`aircraft_ss.active.plant.design_plant`): by default a plant
        with modes above 80 Hz (a beam fuselage's element modes) has those
        the ride band does not need residualised, with the error stated in
        the design's ``reduction``; a rigid model is used as it is. A float
        residualises the modes above it (Hz); None designs on the full plant.
        The loop is always closed, and its stability checked, on the full plant.
    **weights : float
        LQR cost weights, see :func:`lqr_cost`.

    Returns
    -------
    ActiveDesign
        Controller from the sensors to ``u_*`` with ``n_design + n_ground``
        states ``"xhat_<state>"`` (the estimated states of the design plant,
        ``2n`` of them for a plant used as it is, then the estimated runway
        heights ``"xhat_r_*"``); ``estimator_gain`` is the Kalman gain;
        ``reduction`` the residualisation designed on, or None;
        ``parameters`` then holds ``design_band_hz`` (the cut, Hz) and
        ``design_error`` (the error on the ride outputs, -).

    Raises
    ------
    ValueError
        For bad weights, speed, roughness or noise levels;
        :class:`UnstableDesignError` for a non-stabilising gain.

    Notes
    -----
    Disturbance model: each runway input is white noise through a
    first-order shaping filter,

    .. math::

        \dot\rho_k = -a \rho_k + w_k,\quad a = 2\pi V n_{min},\quad
        E[w_k(t) w_k(s)] = q\,\delta(t - s),\quad q = 2\pi^2 G_d(n_0) n_0^2 V,

    so that for frequencies well above :math:`a` the one-sided PSD of
    :math:`\rho_k`, :math:`q / (2\pi^2 f^2)`, is ISO 8608's
    :math:`G_d(n) = G_d(n_0) (n/n_0)^{-2}` seen at speed :math:`V`
    (:math:`n_0` = 0.1, :math:`n_{min}` = 0.011 cycles/m); the three tracks
    are taken as independent (the wheelbase delay is not modelled). The
    augmented model :math:`\dot\xi = A_a \xi + B_a u + G w`,
    :math:`y = C_a \xi + D_{yu} u + v` (:math:`\xi = [X; \rho]`,
    the runway entering through the plant's runway columns, also into the
    sensors) gives the Kalman gain ``L = control.lqe(A_a, G, C_a, q I,
    R_v)`` with :math:`R_v = \mathrm{diag}(\sigma_k^2 / 2)` from the
    densities. The controller is the explicit state space (the
    python-control estimator I/O system is nonlinear and ignores ``D``)

    .. math::

        \dot{\hat\xi} = (A_a - B_a K_a - L (C_a - D_{yu} K_a)) \hat\xi + L y,
        \qquad u = -K_a \hat\xi,\quad K_a = [K\;\; 0].

    By separation the closed-loop poles are those of :math:`A - B_u K` and
    of :math:`A_a - L C_a`.

    On the runs of :func:`~aircraft_ss.active.comparison.compare` this design does a little better than the
    full-state LQR it is built on (class C at 10 m/s: seat ``a_w`` about 50 %
    below passive against 48 %), even on the LQR's own cost. That is no
    contradiction: the LQR gain is the optimal static feedback for a *white*
    disturbance, and the runway is not white (a displacement spectrum falling
    as ``n^-2``); the estimator makes the LQG a dynamic controller, filtering
    the feedback, which the static gain cannot.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> d = lqg_design(paper_model())
    >>> d.stable, d.controller.nstates, d.controller.input_labels[-1]
    (True, 25, 'floor_ddot')
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    plant = _as_plant(model)
    identifier("name", name)
    speed = check_speed(speed)
    gd0 = roughness_level(roughness_class)
    noise = {}
    for arg, value, unit in (("acc_noise", acc_noise, "m/s^2/sqrt(Hz)"),
                             ("rate_noise", rate_noise, "m/s/sqrt(Hz)"),
                             ("stroke_noise", stroke_noise, "m/sqrt(Hz)")):
        noise[arg.split("_")[0]] = positive(arg, value, unit)
    full = plant

    def build(plant, red, allow_unstable):
        cost = lqr_cost(plant, occupant=occupant, **weights)
        K = _lqr_gain(plant, cost) if gain is None else _check_gain(gain, plant)
        cost_w = cost.weights
        sysp = plant.system
        nx, ng, nu = sysp.nstates, len(plant.disturbances), len(plant.controls)
        ri = [sysp.input_labels.index(r) for r in plant.disturbances]
        ui = [sysp.input_labels.index(u) for u in plant.controls]
        yi = [sysp.output_labels.index(y) for y in plant.sensors]
        A, B, C, D = sysp.A, sysp.B, sysp.C, sysp.D
        a = 2 * np.pi * speed * ISO8608_BAND[0]
        q = 2 * np.pi ** 2 * gd0 * ISO8608_N0 ** 2 * speed
        Aa = np.block([[A, B[:, ri]], [np.zeros((ng, nx)), -a * np.eye(ng)]])
        Ba = np.vstack([B[:, ui], np.zeros((ng, nu))])
        G = np.vstack([np.zeros((nx, ng)), np.eye(ng)])
        Ca = np.hstack([C[yi], D[yi][:, ri]])
        Dyu = D[yi][:, ui]
        floors = output_groups(plant.model)["floor"]
        Rv = np.diag([noise[sensor_kind(y, floors)] ** 2 / 2 for y in plant.sensors])
        given = ", ".join(f"{k}_noise={v:g}" for k, v in noise.items())
        try:
            L, _, _ = _solvers.lqe(Aa, G, Ca, q * np.eye(ng), Rv, "noise")
        except ValueError as exc:
            raise ValueError(f"the Kalman filter cannot be designed for {given} (sensor noise "
                             f"intensities {np.diag(Rv).min():.3g} to {np.diag(Rv).max():.3g} against a "
                             f"runway intensity {q:.3g}): {exc}; give noise "
                             f"levels nearer the sensors' real ones") from None
        if not np.isfinite(L).all() or np.linalg.eigvals(Aa - L @ Ca).real.max() >= 0:
            raise ValueError(f"the Kalman filter is not solved accurately for {given}: the estimator "
                             f"is not stable, as an exact one must be; give noise levels nearer the "
                             f"sensors' real ones")
        Ka = np.hstack([K, np.zeros((nu, ng))])
        Ac = Aa - Ba @ Ka - L @ (Ca - Dyu @ Ka)
        states = [f"xhat_{x}" for x in sysp.state_labels] + [f"xhat_{r}" for r in plant.disturbances]
        ctrl = control.ss(Ac, L, -Ka, np.zeros((nu, len(yi))), inputs=list(plant.sensors),
                          outputs=list(plant.controls), states=states, name=name)
        params = dict(cost_w, speed=speed, roughness=gd0, acc_noise=noise["acc"],
                      rate_noise=noise["rate"], stroke_noise=noise["stroke"],
                      shaping_pole=a, runway_intensity=q, user_gain=gain is not None)
        if red is not None:
            params.update(design_band_hz=red.f_max, design_error=red.judged_error)
        return _finish(name, "lqg", full, ctrl, K, "gain", allow_unstable, estimator_gain=L,
                       parameters=params, reduction=red)

    return search_design_plants(full, band, build, "lqg", name, allow_unstable)
