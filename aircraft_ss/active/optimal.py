"""Optimal active-gear designs: the LQR on a ride-comfort cost, the LQG on a Kalman estimate from the sensors."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import check_speed, flag, identifier, non_negative, positive, suggest, text_table
from .._deprecation import warn_deprecated
from ..algorithms import riccati as _solvers
from ..excitation.profiles import ISO8608_BAND, ISO8608_N0
from ..model.statespace import output_groups
from ..results import Result
from .designs import _as_plant, _finish, _with_state_outputs, search_design_plants, with_actuator_choice
from .implementation import design_actuator
from .plant import ActivePlant, actuated_plant, sensor_kind
from .runs import roughness_level
from .weights import inverse_unit, weight_terms

if TYPE_CHECKING:
    from .designs import ActiveDesign

__all__ = ['LQRCost', 'DEFAULT_WEIGHTS', 'lqr_cost', 'lqr_design', 'lqg_design', 'legacy_weights']


#: Default weights of the LQR cost (:func:`lqr_cost`), per signal in the inverse
#: of its unit (:mod:`aircraft_ss.active.weights`): ``seat`` 1 per 0.32 m/s^2
#: (``sqrt(10)`` s^2/m), ``head`` off, ``bounce`` 1 per 3.2 m/s^2, ``pitch`` and
#: ``roll`` 1 per rad/s^2, ``stroke`` 1 per mm, ``tyre`` 1 per 0.1 m, ``force`` 1
#: per 10 kN. The seat is not ``Wk``-weighted here (a static state feedback has
#: no filter states). Tuned so that on the class C runway at 10 m/s the seat
#: ``a_w`` falls by about half with strokes of a few cm and forces of some ten kN
#: (see the comparison in ``notebooks/06_active_gear``).
DEFAULT_WEIGHTS = {
    "seat": 10.0 ** 0.5,
    "head": 0.0,
    "bounce": 0.1 ** 0.5,
    "pitch": 1.0,
    "roll": 1.0,
    "stroke": 1 / 1e-3,
    "tyre": 1 / 0.1,
    "force": 1 / 1e4,
}

#: Units of the deprecated weights on squares (``lqr_cost(stroke=1e6)``, version 0.2).
_SQUARE_UNITS = {"seat": "s^4/m^2", "head": "s^4/m^2", "bounce": "s^4/m^2", "pitch": "s^4/rad^2",
                 "roll": "s^4/rad^2", "stroke": "1/m^2", "tyre": "1/m^2", "force": "1/N^2"}


def legacy_weights(func: str, weights, legacy: dict):
    """The LQR weights in the convention, from the new form or the deprecated squares.

    Parameters
    ----------
    func : str
        The calling function's name, for the messages.
    weights : mapping or None
        The weights given in the convention (per signal, in inverse units).
    legacy : dict
        The deprecated keyword weights on squares (``stroke=1e6``, 1/m^2);
        each becomes its square root, the others take :data:`DEFAULT_WEIGHTS`,
        with one ``DeprecationWarning`` giving the new call.

    Returns
    -------
    weights : mapping or None
        The weights to use (``None``: the defaults).
    strict : bool
        True if the user named the signals (a role the model lacks is then an
        error), False for the defaults and the deprecated form (left out).

    Raises
    ------
    TypeError
        If both forms are given.
    ValueError
        For an unknown deprecated name or a negative weight.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     w, strict = legacy_weights("lqr_design", None, {"stroke": 4e6})
    >>> w["stroke"], strict
    (2000.0, False)
    """
    if not legacy:
        return weights, weights is not None
    if weights is not None:
        raise TypeError(f"{func}: give weights={{...}} or the deprecated weights on squares "
                        f"({', '.join(legacy)}=...), not both")
    unknown = [k for k in legacy if k not in DEFAULT_WEIGHTS]
    if unknown:
        raise ValueError(f"weights: unknown weight(s) {', '.join(map(repr, unknown))}"
                         f"{suggest(unknown[0], DEFAULT_WEIGHTS)}; known: {', '.join(DEFAULT_WEIGHTS)}")
    roots = {k: non_negative(f"{k} weight", v, _SQUARE_UNITS[k]) ** 0.5 for k, v in legacy.items()}
    given = ", ".join(f"{k}={v:g}" for k, v in legacy.items())
    new = ", ".join(f"{k}={v:.6g}" for k, v in roots.items())
    warn_deprecated(f"{func}({given}) (weights on squares)",
                    f"{func}(weights=dict(DEFAULT_WEIGHTS, {new})) (per signal, in the inverse "
                    f"of its unit: docs/conventions.md)", stacklevel=4)
    return dict(DEFAULT_WEIGHTS, **roots), False


@dataclass(frozen=True, eq=False)
class LQRCost(Result):
    r"""Quadratic cost ``J = integral(sum (w_i z_i)^2 + sum (w_j u_j)^2) dt`` as LQR matrices.

    Attributes
    ----------
    outputs : tuple of str
        Plant outputs in ``z``.
    Cz, Dz : ndarray
        ``z = Cz X + Dz u`` (actuator columns only).
    W : ndarray
        ``diag(w_i^2)``, the squared output weights.
    R_u : ndarray
        ``diag(w_j^2)``, the squared force weights (1/N^2).
    Q, R, N : ndarray
        ``Cz' W Cz``, ``Dz' W Dz + R_u``, ``Cz' W Dz``.
    weights : dict
        The weights by the names given (per signal, in the inverse of its unit).
    terms : tuple of WeightTerm
        Every weighted signal, with its weight, unit and size of one unit of cost.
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
    terms: tuple = ()

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        rows = [(r["signal"], f"{r['weight']:.4g} {r['unit']}", f"{r['costs 1 at']:.4g} {r['of']}")
                for r in self.table()]
        return ("LQR cost  J = int sum (w z)^2 dt, one unit of cost per 1/w of each signal "
                "(accelerations not ISO-weighted)\n"
                + text_table(("signal", "weight w", "costs 1 at"), rows))

    def table(self) -> list[dict]:
        """One row per weighted signal: its weight, the weight's unit and the size that costs 1.

        Returns
        -------
        list of dict
        """
        return [{"signal": t.signal, "weight": t.weight, "unit": inverse_unit(t.unit),
                 "costs 1 at": t.size, "of": t.unit, "weighted as": t.key} for t in self.terms]


def lqr_cost(model, *, weights=None, occupant: str | None = None, **legacy: float) -> LQRCost:
    r"""The ride-comfort LQR cost on plant outputs and actuator forces.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`.
    weights : mapping, optional
        Per named signal, the inverse of the size that costs one unit
        (:mod:`aircraft_ss.active.weights`, the convention of every design):
        roles ``seat``, ``head``, ``bounce`` (s^2/m, on the accelerations,
        not ISO-weighted), ``pitch``, ``roll`` (s^2/rad), ``stroke``, ``tyre``
        (1/m, each gear), ``force`` (1/N, each actuator), or any plant output
        or actuator by name. Only the signals named are weighted; default
        :data:`DEFAULT_WEIGHTS` (tweak it with ``dict(DEFAULT_WEIGHTS, seat=5)``).
        All finite and ``>= 0``; 0 leaves a signal out.
    occupant : str, optional
        The occupant (:attr:`Model.topology`) whose seat and head the
        ``seat`` and ``head`` weights act on; default the first declared.
    **legacy : float
        Deprecated: the weights on squares of version 0.2 (``stroke=1e6``,
        1/m^2), each the square of the new weight, the others at their
        defaults; a ``DeprecationWarning`` gives the new call.

    Returns
    -------
    LQRCost

    Raises
    ------
    ValueError
        For an unknown signal name or a negative / non-finite weight, or if
        ``R`` is not positive definite (give a ``force`` weight).

    Notes
    -----
    With ``z = Cz X + Dz u`` (the accelerations depend on ``u`` directly) and
    the squared weights ``W = diag(w_i^2)``, ``R_u = diag(w_j^2)``, the cost
    :math:`J = \int z^T W z + u^T R_u u \, dt` is, in LQR form,

    .. math::

        J = \int X^T Q X + 2 X^T N u + u^T R u \, dt,\quad
        Q = C_z^T W C_z,\; N = C_z^T W D_z,\; R = D_z^T W D_z + R_u.

    Roles whose signal the model lacks (``roll`` in the ``"vertical"``
    variant) are left out of the defaults. The runway columns of the plant
    are ignored: the regulator is designed on the actuator channel only.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> cost = lqr_cost(paper_model(), weights={"seat": 1.0, "stroke": 1 / 0.05, "force": 1e-4})
    >>> cost.outputs
    ('y_s_ddot', 'stroke_n', 'stroke_l', 'stroke_r')
    >>> cost.Q.shape, cost.R.shape, cost.N.shape, float(cost.W[1, 1])
    ((22, 22), (3, 3), (22, 3), 400.0)
    """
    weights, strict = legacy_weights("lqr_cost", weights, legacy)
    return _cost(model, weights, strict, occupant)


def _cost(model, weights, strict: bool, occupant) -> LQRCost:
    plant = _as_plant(model)
    terms = weight_terms(plant, weights, defaults=DEFAULT_WEIGHTS, occupant=occupant,
                         strict=strict)
    sysp = plant.system
    ui = [sysp.input_labels.index(u) for u in plant.controls]
    zt = [t for t in terms if t.signal not in plant.controls]
    ut = {t.signal: t.weight for t in terms if t.signal in plant.controls}
    idx = [sysp.output_labels.index(t.signal) for t in zt]
    Cz = sysp.C[idx]
    Dz = sysp.D[idx][:, ui]
    Wd = np.diag([t.weight ** 2 for t in zt])
    R_u = np.diag([ut.get(u, 0.0) ** 2 for u in plant.controls])
    Q = Cz.T @ Wd @ Cz
    R = Dz.T @ Wd @ Dz + R_u
    N = Cz.T @ Wd @ Dz
    Q, R = (Q + Q.T) / 2, (R + R.T) / 2
    if np.linalg.eigvalsh(R).min() <= 1e-14 * max(np.abs(R).max(), 1e-300):
        raise ValueError("force: R = Dz' W Dz + force*I is not positive definite; give a force "
                         "weight > 0")
    named = dict(DEFAULT_WEIGHTS if weights is None else
                 weights if isinstance(weights, Mapping) else {t.key: t.weight for t in terms})
    return LQRCost(tuple(t.signal for t in zt), Cz, Dz, Wd, R_u, Q, R, N,
                   {k: float(v) for k, v in named.items()}, terms)


def _check_gain(gain, plant: ActivePlant) -> np.ndarray:
    K = np.asarray(gain, dtype=float)
    shape = (len(plant.controls), plant.system.nstates)
    if K.shape != shape:
        raise ValueError(f"gain: expected shape {shape} (actuators x plant states), got {K.shape}")
    if not np.all(np.isfinite(K)):
        raise ValueError("gain: has non-finite entries")
    return K


def lqr_design(model, *, weights=None, gain=None, name: str = "lqr", allow_unstable: bool = False,
               occupant: str | None = None, actuator="auto", **legacy: float) -> ActiveDesign:
    r"""Full-state LQR on the ride-comfort cost of :func:`lqr_cost`.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`.
    weights : mapping, optional
        Cost weights per named signal, in the inverse of its unit (see
        :func:`lqr_cost`); default :data:`DEFAULT_WEIGHTS`.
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
    actuator : "auto", None or Actuator, optional
        The actuator between each command and its gear force
        (:class:`aircraft_ss.active.implementation.Actuator`). None designs
        for an ideal force source; an Actuator designs with it (the ``force``
        weight then acts on the command); ``"auto"`` (default) designs for an
        ideal force source unless that loop is unstable with the default
        Actuator (the 10 ms lag of the nonlinear closed loop, which makes a
        beam fuselage's lightly damped modes unstable under some designs),
        and then with it (:func:`~aircraft_ss.active.designs.with_actuator_choice`).
        With a user ``gain``, ``"auto"`` means None.
    **legacy : float
        Deprecated weights on squares (see :func:`lqr_cost`).

    Returns
    -------
    ActiveDesign
        Static controller ``u = -K X`` from the plant states (outputs
        ``"state_<state>"`` of the plant, an idealisation: full state
        measurement), ``parameters`` holds the weights. Designed with an
        actuator, ``K = [K_x, K_q]`` is the LQR gain on the plant and
        actuator states, and the controller computes the actuator states
        from its own commands (a model of the actuator, states
        ``"xhat_<u>_act<i>"``): ``u = -K_x X - K_q \hat q``.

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
    weights, strict = legacy_weights("lqr_design", weights, legacy)
    allow_unstable = flag("allow_unstable", allow_unstable)
    plant = _as_plant(model)
    identifier("name", name)
    actuator = design_actuator(actuator)
    if gain is not None and actuator == "auto":
        actuator = None
    sysplant = _with_state_outputs(plant)
    inputs = [f"state_{x}" for x in plant.system.state_labels]

    def build(act, allow_unstable):
        dp = plant if act is None else actuated_plant(plant, act)
        cost = _cost(dp, weights, strict, occupant)
        K = _lqr_gain(dp, cost) if gain is None else _check_gain(gain, dp)
        params = dict(cost.weights, user_gain=gain is not None)
        if act is None:
            ctrl = control.ss(np.zeros((0, 0)), np.zeros((0, K.shape[1])), np.zeros((K.shape[0], 0)),
                              -K, inputs=inputs, outputs=list(plant.controls), name=name)
        else:
            ctrl = _with_actuator_model(K, dp, plant, inputs, name)
            params.update(actuator_bandwidth_hz=act.bandwidth_hz)
        return _finish(name, "lqr", plant, ctrl, K, "gain", allow_unstable, parameters=params,
                       sysplant=sysplant, actuator=act)

    return with_actuator_choice(build, actuator, allow_unstable)


def _with_actuator_model(K, dp: ActivePlant, plant: ActivePlant, inputs, name):
    """The controller ``u = -K_x X - K_q q``, ``q`` from a model of the actuator driven by ``u``."""
    n = plant.system.nstates
    A, B = np.asarray(dp.system.A), np.asarray(dp.system.B)
    ui = [dp.system.input_labels.index(u) for u in dp.controls]
    Aq, Bq = A[n:, n:], B[n:][:, ui]
    Kx, Kq = K[:, :n], K[:, n:]
    return control.ss(Aq - Bq @ Kq, -Bq @ Kx, -Kq, -Kx, inputs=inputs, outputs=list(plant.controls),
                      states=[f"xhat_{q}" for q in dp.system.state_labels[n:]], name=name)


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
               weights=None, band="auto", actuator="auto", **legacy: float) -> ActiveDesign:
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
    weights : mapping, optional
        LQR cost weights per named signal, in the inverse of its unit (see
        :func:`lqr_cost`); default :data:`DEFAULT_WEIGHTS`.
    **legacy : float
        Deprecated weights on squares (see :func:`lqr_cost`).
    band : "auto", float or None, optional
        The plant the LQR gain and the Kalman filter are designed on
        (:func:`aircraft_ss.active.plant.design_plant`): by default a plant
        with modes above 80 Hz (a beam fuselage's element modes) has those
        the ride band does not need residualised, with the error stated in
        the design's ``reduction``; a rigid model is used as it is. A float
        residualises the modes above it (Hz); None designs on the full plant.
        The loop is always closed, and its stability checked, on the full plant.
    actuator : "auto", None or Actuator, optional
        As for :func:`lqr_design`: designed with an actuator, the Kalman
        filter also estimates the actuator states (``"xhat_<u>_act<i>"``),
        and the controller's outputs are the commands. ``"auto"`` is tried
        on each design plant of the ``band`` search.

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
    weights, strict = legacy_weights("lqg_design", weights, legacy)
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
    actuator = design_actuator(actuator)
    if gain is not None and actuator == "auto":
        actuator = None

    def build(dp, red, allow_unstable):
        return with_actuator_choice(lambda act, au: build_with(dp, red, act, au), actuator,
                                    allow_unstable)

    def build_with(plant, red, act, allow_unstable):
        if act is not None:
            plant = actuated_plant(plant, act)
        cost = _cost(plant, weights, strict, occupant)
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
        if act is not None:
            params.update(actuator_bandwidth_hz=act.bandwidth_hz)
        return _finish(name, "lqg", full, ctrl, K, "gain", allow_unstable, estimator_gain=L,
                       parameters=params, reduction=red, actuator=act)

    return search_design_plants(full, band, build, "lqg", name, allow_unstable)
