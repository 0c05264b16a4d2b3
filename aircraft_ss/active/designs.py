"""Active landing gear: the designs, each a controller and its closed loop.

Three baseline designs of the gear actuator forces (N) on the plant of
:func:`aircraft_ss.active.plant.active_plant`, each a python-control
controller plus its closed loop built with :func:`control.interconnect`
(every signal name kept, :class:`ActiveDesign`):

- :func:`skyhook_design` (ideal skyhook damper);
- :func:`lqr_design` (full-state LQR on a ride-comfort cost, :func:`lqr_cost`,
  :data:`DEFAULT_WEIGHTS`);
- :func:`lqg_design` (that LQR on a Kalman estimate from the realistic
  sensors);

:func:`passive_design` is the zero controller and :func:`closed_loop_design`
wraps any other controller (H2, H-infinity of :mod:`aircraft_ss.active.robust`).
A controller that does not stabilise the plant raises
:class:`UnstableDesignError` (or warns, :class:`UnstableDesignWarning`).
All quantities are SI.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import control
import numpy as np

from .._checks import check_speed, flag, identifier, non_negative, positive, text_table
from ..algorithms import riccati as _solvers
from ..algorithms.signals import close_loop_by_name as _feedback
from ..exceptions import ModelError
from ..excitation.profiles import ISO8608_BAND, ISO8608_N0
from ..model.statespace import output_groups
from ..results import Result
from .plant import ActivePlant, active_plant, gear_mounts, role_outputs, sensor_kind
from .runs import roughness_level

__all__ = [
    "closed_loop_design",
    "LQRCost",
    "ActiveDesign",
    "UnstableDesignError",
    "UnstableDesignWarning",
    "DEFAULT_WEIGHTS",
    "lqr_cost",
    "passive_design",
    "skyhook_design",
    "lqr_design",
    "lqg_design",
    "as_design",
]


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



class UnstableDesignError(ValueError):
    """A controller (typically a user-given gain) that does not stabilise the plant."""


class UnstableDesignWarning(UserWarning):
    """Issued instead of :class:`UnstableDesignError` with ``allow_unstable=True``."""



def _as_plant(model_or_plant) -> ActivePlant:
    if isinstance(model_or_plant, ActivePlant):
        return model_or_plant
    return active_plant(model_or_plant)


@dataclass(frozen=True, eq=False)
class ActiveDesign(Result):
    """A controller for the active gear and its closed loop.

    Attributes
    ----------
    name : str
        Design name (also the name of the controller system).
    kind : str
        ``"passive"``, ``"skyhook"``, ``"lqr"`` or ``"lqg"``; ``"h2"`` or
        ``"hinf"`` for the designs of :mod:`aircraft_ss.active.robust`.
    plant : ActivePlant
    controller : control.StateSpace
        From the measured signals (its inputs, named as plant outputs) to the
        actuator forces ``u_*`` (N).
    closed_loop : control.StateSpace
        From the runway inputs ``r_*`` (m) to every plant output plus the
        actuator forces; states: the plant's then the controller's, by name.
    gain : ndarray
        The state-feedback gain ``K`` (``u = -K X``, N per state unit) for
        LQR/LQG, the static output gain ``-D_c`` for skyhook and passive,
        ``-C_c`` (on the controller's states) for H2/H-infinity.
    estimator_gain : ndarray or None
        Kalman gain of an LQG design.
    parameters : dict
        The design's parameters (weights, noise levels, ...), SI.
    """

    name: str
    kind: str
    plant: ActivePlant
    controller: control.StateSpace
    closed_loop: control.StateSpace
    gain: np.ndarray
    estimator_gain: np.ndarray | None = None
    parameters: dict = field(default_factory=dict)

    @property
    def dt(self):
        """Sample time of a sampled-data design (s), None for a continuous one.

        Returns
        -------
        float or None
            ``closed_loop.dt`` when the controller is discrete (the plant then
            discretised exactly, zero-order hold), else None.
        """
        return self.closed_loop.dt if self.closed_loop.isdtime(strict=True) else None

    def discretize(self, fs: float, method: str = "zoh", delay: int = 1, name: str | None = None):
        """This design's controller run at a sample rate, around the plant discretised exactly.

        See :func:`aircraft_ss.active.sampled.discretize` (the same arguments).

        Parameters
        ----------
        fs : float
            Sample rate (Hz), > 0.
        method : {"zoh", "tustin"}, optional
            How the controller is discretised; default ``"zoh"``.
        delay : int, optional
            Computation delay in samples, >= 0; default 1.
        name : str, optional
            Name of the sampled design; default ``"<name>_<fs>Hz"``.

        Returns
        -------
        ActiveDesign
            A sampled-data design (``dt = 1/fs``).

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> d = skyhook_design(paper_model()).discretize(1000.0)
        >>> d.dt, d.stable, d.name
        (0.001, True, 'skyhook_1000Hz')
        """
        from .sampled import discretize

        return discretize(self, fs, method=method, delay=delay, name=name)

    def measured_plant(self) -> control.StateSpace:
        """The plant the controller is closed around: ``plant.system``, with state outputs if read.

        Returns
        -------
        control.StateSpace
            The continuous plant (SI); with the outputs ``"state_<state>"``
            (the plant states) when the controller reads them (a full-state LQR).
        """
        if all(y in self.plant.system.output_labels for y in self.controller.input_labels):
            return self.plant.system
        return _with_state_outputs(self.plant)

    def with_controller(self, name: str, controller: control.StateSpace, *, parameters=None,
                        argument: str = "controller", allow_unstable: bool = False):
        """The same design with another controller (a reduced, sampled or renamed one).

        Parameters
        ----------
        name : str
            Name of the new design (an identifier).
        controller : control.StateSpace
            Continuous or discrete; its signals named as this controller's.
        parameters : dict, optional
            Added to this design's parameters.
        argument : str, optional
            What an unstable loop is blamed on, in the message.
        allow_unstable : bool, optional
            Warn instead of raising for an unstable loop.

        Returns
        -------
        ActiveDesign
            Same kind, plant, gain and estimator gain; the loop closed anew
            (:func:`closed_loop_design`).

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> d = skyhook_design(paper_model())
        >>> d.with_controller("sky_again", d.controller).stable
        True
        """
        return closed_loop_design(name, self.kind, self.plant, controller, self.gain,
                                  argument=argument, allow_unstable=allow_unstable,
                                  estimator_gain=self.estimator_gain,
                                  parameters=dict(self.parameters, **(parameters or {})),
                                  sysplant=self.measured_plant())

    def feedback_form(self):
        """The plant and ``-K`` for python-control's ``control.feedback`` (negative feedback).

        See :func:`aircraft_ss.active.conventions.feedback_form`.

        Returns
        -------
        P, K_fb : control.StateSpace
            ``control.feedback(P, K_fb)`` is this design's loop (forces in N,
            sensors SI).

        Examples
        --------
        >>> import control, numpy as np
        >>> from aircraft_ss import paper_model
        >>> P, K_fb = lqr_design(paper_model()).feedback_form()
        >>> bool(np.all(control.feedback(P, K_fb).poles().real < 0))
        True
        """
        from .conventions import feedback_form

        return feedback_form(self)

    def poles(self) -> np.ndarray:
        """Closed-loop poles (rad/s; z-plane for a sampled design), sorted by magnitude.

        Returns
        -------
        ndarray of complex, shape (n_states,)
            Eigenvalues of ``closed_loop.A`` (rad/s; dimensionless z-plane
            poles for a sampled-data design, ``dt`` set), plant and controller
            states together, in ascending order of ``|p|`` (ties keep their
            order); complex poles appear in conjugate pairs.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> p = passive_design(paper_model()).poles()
        >>> p.size, bool((p.real < 0).all())
        (22, True)
        """
        p = self.closed_loop.poles()
        return p[np.argsort(np.abs(p), kind="stable")]

    @property
    def stable(self) -> bool:
        """True if every closed-loop pole has a negative real part.

        Returns
        -------
        bool
            ``all(poles().real < 0)`` (``all(abs(poles()) < 1)`` for a sampled
            design): asymptotic stability of the closed loop.
        """
        return _stable(self.poles(), self.dt)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        p = self.poles()
        if self.dt:                               # s-plane equivalents of the z-plane poles
            p = np.log(p.astype(complex) + 1e-300) / self.dt
            p = p[np.argsort(np.abs(p), kind="stable")]
        mag = np.abs(p)
        zeta = -p.real / np.where(mag > 0, mag, 1.0)
        params = ", ".join(f"{k}={v}" if isinstance(v, bool) else f"{k}={v:g}"
                           for k, v in self.parameters.items() if isinstance(v, (int, float)))
        return (f"{self.kind} design {self.name!r}: controller {self.controller.ninputs} -> "
                f"{self.controller.noutputs} with {self.controller.nstates} states; "
                f"inputs {', '.join(self.controller.input_labels[:8])}"
                f"{' ...' if self.controller.ninputs > 8 else ''}\n"
                f"  closed loop {self.closed_loop.nstates} states, "
                f"{'stable' if self.stable else 'UNSTABLE'}; slowest pole "
                f"{p[0].real:.3g}{p[0].imag:+.3g}j rad/s, least damping ratio {zeta.min():.3f}"
                + (f"\n  {params}" if params else ""))


def _stable(poles, dt) -> bool:
    """All poles in the left half-plane (continuous) or inside the unit circle (``dt``)."""
    return bool(np.all(np.abs(poles) < 1)) if dt else bool(np.all(poles.real < 0))


def _zoh(sys: control.StateSpace, dt: float) -> control.StateSpace:
    """``sys`` discretised exactly for inputs held over each sample (names kept)."""
    d = control.c2d(control.ss(sys.A, sys.B, sys.C, sys.D), dt, "zoh")
    return control.ss(d.A, d.B, d.C, d.D, dt, states=sys.state_labels, inputs=sys.input_labels,
                      outputs=sys.output_labels, name=sys.name)


def _close_loop(plant: ActivePlant, controller: control.StateSpace, sysplant=None):
    """Interconnect plant and controller; inputs r_*, outputs plant outputs + u_*.

    A discrete controller meets the plant discretised exactly (zero-order hold)."""
    sysplant = plant.system if sysplant is None else sysplant
    if controller.isdtime(strict=True) and not sysplant.isdtime(strict=True):
        sysplant = _zoh(sysplant, controller.dt)
    outputs = list(plant.system.output_labels) + list(plant.controls)
    return _feedback(sysplant, controller, inputs=list(plant.disturbances), outputs=outputs,
                     name=f"{controller.name}_closed_loop")


def _check_names(plant: ActivePlant, controller, sysplant) -> None:
    """A clear error for a controller whose signals are not the plant's (names lost)."""
    if not isinstance(controller, control.StateSpace):
        raise TypeError(f"controller: expected a control.StateSpace, got {type(controller).__name__}")
    outs = (plant.system if sysplant is None else sysplant).output_labels
    bad_in = [y for y in controller.input_labels if y not in outs]
    bad_out = [u for u in controller.output_labels if u not in plant.controls]
    if bad_in or bad_out:
        listing = ", ".join(map(repr, (bad_in + bad_out)[:4])) + (" ..." if len(bad_in + bad_out) > 4 else "")
        raise ValueError(
            f"controller: signal(s) {listing} are not the plant's (its inputs must be plant "
            f"outputs such as {', '.join(plant.sensors[:3])}, its outputs the actuators "
            f"{', '.join(plant.controls)}); a controller from control.balred, minreal or a "
            "rebuilt state space has lost its names: put them back with "
            "aircraft_ss.active.with_names(controller, original_controller)")


def _finish(name, kind, plant, controller, gain, argument, allow_unstable,
            estimator_gain=None, parameters=None, sysplant=None) -> ActiveDesign:
    _check_names(plant, controller, sysplant)
    cl = _close_loop(plant, controller, sysplant)
    design = ActiveDesign(name, kind, plant, controller, cl, np.asarray(gain, dtype=float),
                          estimator_gain, dict(parameters or {}))
    p = design.poles()
    if not _stable(p, design.dt):
        if design.dt:
            bad = p[np.abs(p) >= 1]
            where = f"poles with |z| >= 1 at dt = {design.dt:g} s: " + ", ".join(
                f"{z.real:.4g}{z.imag:+.4g}j" for z in bad[:6])
        else:
            bad = p[p.real >= 0]
            where = "poles with Re >= 0: " + ", ".join(
                f"{z.real:.4g}{z.imag:+.4g}j" for z in bad[:6]) + " rad/s"
        msg = f"{argument}: the closed loop of {kind} design {name!r} is unstable; {where}"
        if not allow_unstable:
            raise UnstableDesignError(msg)
        warnings.warn(msg, UnstableDesignWarning, stacklevel=3)
    return design


def closed_loop_design(name: str, kind: str, plant, controller, gain, *, argument: str = "gain",
                       allow_unstable: bool = False, estimator_gain=None, parameters=None,
                       sysplant=None) -> ActiveDesign:
    """Close a controller around the active plant and check the loop.

    The step every design of this module ends with; designs built elsewhere
    (:mod:`aircraft_ss.active.robust`) use it too.

    Parameters
    ----------
    name : str
        Design name (an identifier).
    kind : str
        What kind of design it is (``"lqr"``, ``"hinf"`` ...), for messages.
    plant : ActivePlant
        The plant the controller is closed around.
    controller : control.StateSpace
        From the plant's ``sensors`` (SI) to its ``controls`` (N).
    gain : array_like
        The design's static gain or output matrix (N per SI unit of state or
        sensor), kept on the design.
    argument : str, optional
        The argument an unstable loop is blamed on, in the message.
    allow_unstable : bool, optional
        Warn instead of raising when the loop is unstable.
    estimator_gain : array_like, optional
        Kalman gain of an observer-based design.
    parameters : dict, optional
        What the design was built from, kept on the design.
    sysplant : control.StateSpace, optional
        Another realisation of the plant to close the loop on.

    Returns
    -------
    ActiveDesign

    Raises
    ------
    UnstableDesignError
        If the closed loop has a pole with Re >= 0 and not ``allow_unstable``.
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    return _finish(identifier("name", name), kind, plant, controller, gain, argument, allow_unstable,
                   estimator_gain, parameters, sysplant)


def as_design(design, model=None, *, name: str | None = None) -> ActiveDesign:
    """Any design as an :class:`ActiveDesign`: skyhook, LQR, LQG, H2, H-infinity or a user controller.

    Every analysis that takes designs (:func:`aircraft_ss.active.compare`,
    :func:`aircraft_ss.nonlinear.closed_loop_run`,
    :func:`aircraft_ss.nonlinear.compare_nonlinear`, the report) passes its
    designs through here, so they all accept the same kinds.

    Parameters
    ----------
    design : ActiveDesign, RobustDesign or control.LTI
        An :class:`ActiveDesign` (returned as it is); an H2 or H-infinity
        design of :mod:`aircraft_ss.active.robust` built on a generalized
        plant of a model (its ``.design``); or a user controller, a
        python-control LTI system whose inputs are named as outputs of
        :func:`active_plant` (``"acc_<point>"``, ``"vel_<point>"``,
        ``"stroke_*"``, any plant output; SI) and whose outputs are the
        model's actuators (N).
    model : Model or ActivePlant, optional
        Needed for a user controller: the model it is closed around.
    name : str, optional
        Name of a user controller's design; default the system's name.

    Returns
    -------
    ActiveDesign

    Raises
    ------
    ModelError
        For an H2/H-infinity design on a bare ``StateSpace`` plant (no model
        to close it around) or a user controller without ``model``.
    ValueError
        For a controller whose inputs are not plant outputs or whose outputs
        are not the model's actuators, or anything else.

    Examples
    --------
    >>> import control
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> model = paper_model()
    >>> k = control.ss([], [], [], -2e5 * np.eye(3),
    ...                inputs=["vel_nose_gear_mount", "vel_left_gear_mount", "vel_right_gear_mount"],
    ...                outputs=["u_n", "u_l", "u_r"], name="mine")
    >>> d = as_design(k, model)
    >>> d.kind, d.name, d.stable
    ('user', 'mine', True)
    """
    if isinstance(design, ActiveDesign):
        return design
    inner = getattr(design, "design", False)
    if inner is not False and hasattr(design, "generalized_plant"):
        if isinstance(inner, ActiveDesign):
            return inner
        raise ModelError(f"design {getattr(design, 'name', '?')!r}: an H2/H-infinity design on a bare "
                         "StateSpace plant has no model to close it around; build it on "
                         "generalized_plant(model)")
    if isinstance(design, control.LTI):
        if model is None:
            raise ModelError("a user controller needs the model it is closed around (model=...)")
        ctrl = control.ss(design)
        ctrl = control.ss(ctrl.A, ctrl.B, ctrl.C, ctrl.D, inputs=design.input_labels,
                          outputs=design.output_labels, name=name or design.name)
        plant = model if isinstance(model, ActivePlant) else active_plant(
            model, sensors=list(design.input_labels))
        if sorted(design.output_labels) != sorted(plant.controls):
            raise ValueError(f"design {ctrl.name!r}: a controller's outputs must be the actuators "
                             f"{', '.join(plant.controls)}, got {', '.join(design.output_labels)}")
        gain = -np.asarray(ctrl.D if ctrl.nstates == 0 else ctrl.C, dtype=float)
        return closed_loop_design(identifier("name", ctrl.name), "user", plant, ctrl, gain,
                                  argument="controller")
    raise ValueError(f"design: expected an ActiveDesign, an H2/H-infinity design or a python-control "
                     f"LTI controller, got {type(design).__name__}")


def passive_design(model, name: str = "passive") -> ActiveDesign:
    """The zero controller: the passive plant in closed-loop form.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`; the zero
        controller reads the plant's ``sensors`` (the realistic set for a model).
    name : str, optional
        Design name, an identifier (default ``"passive"``); also the
        controller's system name.

    Returns
    -------
    ActiveDesign
        ``u = 0`` from the realistic sensors; its closed loop has the plant's
        states and responses exactly.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> d = passive_design(paper_model())
    >>> d.closed_loop.nstates, d.stable
    (22, True)
    """
    plant = _as_plant(model)
    identifier("name", name)
    m = len(plant.controls)
    ctrl = control.ss(np.zeros((0, 0)), np.zeros((0, len(plant.sensors))), np.zeros((m, 0)),
                      np.zeros((m, len(plant.sensors))), inputs=list(plant.sensors),
                      outputs=list(plant.controls), name=name)
    return _finish(name, "passive", plant, ctrl, np.zeros((m, len(plant.sensors))), "gain", False)


def skyhook_design(model, c_sky: float = 1e5, name: str = "skyhook",
                   allow_unstable: bool = False) -> ActiveDesign:
    r"""Skyhook damping: each gear pushes against its mount's absolute velocity.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators (each acting on a fuselage point), or its
        :func:`active_plant`.
    c_sky : float, optional
        Skyhook damping constant (N*s/m), ``>= 0``; default 1e5 (about a
        sixth of the main oleo damping).
    name : str, optional
        Design name, an identifier (default ``"skyhook"``); also the
        controller's system name.
    allow_unstable : bool, optional
        Warn (:class:`UnstableDesignWarning`) instead of raising for an
        unstable closed loop.

    Returns
    -------
    ActiveDesign
        Static controller from ``vel_<mount>`` (m/s) to ``u_*`` (N).

    Raises
    ------
    ValueError
        If ``c_sky`` is negative or not finite.

    Notes
    -----
    The force of gear ``j`` on the fuselage is

    .. math:: f_j = -c_{sky}\, \dot y_{m_j},

    a damper to an inertial "sky" at the attachment point :math:`m_j`; the
    actuator in the gear applies it (``u_j = -c_sky * vel_<m_j>``, positive
    ``u`` extending the gear, i.e. pushing the fuselage up) and its reaction
    acts on the tyre. The absolute velocity of a point is not a realistic
    sensor: skyhook conventionally assumes it (an integrated accelerometer
    with a high-pass to remove drift); this design uses the ideal signal.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> d = skyhook_design(paper_model(), c_sky=2e5)
    >>> d.controller.input_labels
    ['vel_nose_gear_mount', 'vel_left_gear_mount', 'vel_right_gear_mount']
    >>> print(d.controller.D[0, 0])
    -200000.0
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    plant = _as_plant(model)
    identifier("name", name)
    c_sky = non_negative("c_sky", c_sky, "N*s/m")
    mounts = gear_mounts(plant.model)
    missing = [u for u in plant.controls if u not in mounts]
    if missing:
        raise ModelError(f"model: actuator(s) {', '.join(missing)} act on no fuselage point; "
                         "skyhook needs the mount velocity")
    inputs = [f"vel_{mounts[u][0]}" for u in plant.controls]
    signs = np.array([mounts[u][1] for u in plant.controls])
    Dc = -c_sky * np.diag(signs)
    m = len(plant.controls)
    ctrl = control.ss(np.zeros((0, 0)), np.zeros((0, m)), np.zeros((m, 0)), Dc,
                      inputs=inputs, outputs=list(plant.controls), name=name)
    return _finish(name, "skyhook", plant, ctrl, -Dc, "c_sky", allow_unstable,
                   parameters={"c_sky": c_sky})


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


def _with_state_outputs(plant: ActivePlant) -> control.StateSpace:
    """The plant with extra outputs ``"state_<state>"`` equal to its states."""
    s = plant.system
    nx = s.nstates
    return control.ss(s.A, s.B, np.vstack([s.C, np.eye(nx)]),
                      np.vstack([s.D, np.zeros((nx, s.ninputs))]),
                      states=s.state_labels, inputs=s.input_labels,
                      outputs=s.output_labels + [f"state_{x}" for x in s.state_labels],
                      name=s.name)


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
               **weights: float) -> ActiveDesign:
    r"""LQG: the LQR of :func:`lqr_design` on a Kalman estimate from the sensors.

    Parameters
    ----------
    model : Model or ActivePlant
        With an :class:`ActivePlant` its ``sensors`` are used, else the
        realistic set.
    gain : array_like, shape (n_act, 2n), optional
        A user state-feedback gain instead of the LQR solution.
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
    **weights : float
        LQR cost weights, see :func:`lqr_cost`.

    Returns
    -------
    ActiveDesign
        Controller from the sensors to ``u_*`` with ``2n + n_ground`` states
        ``"xhat_<state>"`` (the estimated plant states, then the estimated
        runway heights ``"xhat_r_*"``); ``estimator_gain`` is the Kalman gain.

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
    return _finish(name, "lqg", plant, ctrl, K, "gain", allow_unstable, estimator_gain=L,
                   parameters=params)


