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

from .._checks import flag, identifier, non_negative
from ..algorithms.signals import close_loop_by_name as _feedback
from ..exceptions import ModelError
from ..results import Result
from .plant import ActivePlant, _higher_cuts, active_plant, design_plant, gear_mounts

__all__ = ['closed_loop_design', 'ActiveDesign', 'UnstableDesignError', 'UnstableDesignWarning', 'passive_design',
           'skyhook_design', 'as_design', 'search_design_plants', 'actuator_loop_growth',
           'with_actuator_choice']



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
    reduction : aircraft_ss.algorithms.reduction.Residualised or None
        The plant the controller was designed on, when it is not ``plant``:
        ``plant.system`` with its modes above ``reduction.f_max`` (Hz)
        residualised and the error that makes in the ride band
        (:func:`aircraft_ss.active.plant.design_plant`; a beam fuselage's
        element modes). ``closed_loop`` is always closed around the full
        ``plant``. None: designed on ``plant`` itself.
    actuator : aircraft_ss.active.implementation.Actuator or None
        The actuator the controller was designed with (its output is then the
        command to that actuator, and ``closed_loop`` has the actuator
        between each command and its gear force, states ``"<u>_act<i>"``);
        None: designed for an ideal force source (command = force).
    """

    name: str
    kind: str
    plant: ActivePlant
    controller: control.StateSpace
    closed_loop: control.StateSpace
    gain: np.ndarray
    estimator_gain: np.ndarray | None = None
    parameters: dict = field(default_factory=dict)
    reduction: object = None
    actuator: object = None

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

    def loop_plant(self) -> control.StateSpace:
        """The plant of ``closed_loop``: :meth:`measured_plant` after the design's actuator, if any.

        Returns
        -------
        control.StateSpace
            :meth:`measured_plant` itself for a design with an ideal force
            source (``actuator`` None); else that plant with ``actuator``
            between each command and its force
            (:func:`aircraft_ss.active.implementation.actuated_system`).

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> d = skyhook_design(paper_model())
        >>> d.loop_plant() is d.plant.system
        True
        """
        sysplant = self.measured_plant()
        if self.actuator is None:
            return sysplant
        from .implementation import actuated_system

        return actuated_system(sysplant, self.plant.controls, self.actuator)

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
        allow_unstable = flag("allow_unstable", allow_unstable)
        return closed_loop_design(name, self.kind, self.plant, controller, self.gain,
                                  argument=argument, allow_unstable=allow_unstable,
                                  estimator_gain=self.estimator_gain,
                                  parameters=dict(self.parameters, **(parameters or {})),
                                  sysplant=self.measured_plant(), reduction=self.reduction,
                                  actuator=self.actuator)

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
        >>> from aircraft_ss.active import lqr_design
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
                + (f"\n  designed on the plant with {self.reduction.text()}; closed around the "
                   f"full plant" if self.reduction is not None else "")
                + (f"\n  designed with its actuator (order {self.actuator.order}, "
                   f"{self.actuator.bandwidth_hz:.4g} Hz), in the closed loop"
                   + (": the design for an ideal force source is unstable with it"
                      if self.parameters.get("actuator_auto") else "")
                   if self.actuator is not None else "")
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
            estimator_gain=None, parameters=None, sysplant=None, reduction=None,
            actuator=None) -> ActiveDesign:
    _check_names(plant, controller, sysplant)
    if actuator is not None:
        from .implementation import actuated_system

        sysplant = actuated_system(plant.system if sysplant is None else sysplant, plant.controls,
                                   actuator)
    cl = _close_loop(plant, controller, sysplant)
    design = ActiveDesign(name, kind, plant, controller, cl, np.asarray(gain, dtype=float),
                          estimator_gain, dict(parameters or {}), reduction, actuator)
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
        if actuator is not None:
            msg += f" (with its actuator of {actuator.bandwidth_hz:.4g} Hz)"
        if reduction is not None:
            msg += (f" (closed around the full plant; designed on the plant with "
                    f"{reduction.text()})")
        if not allow_unstable:
            raise UnstableDesignError(msg)
        warnings.warn(msg, UnstableDesignWarning, stacklevel=3)
    return design


def closed_loop_design(name: str, kind: str, plant, controller, gain, *, argument: str = "gain",
                       allow_unstable: bool = False, estimator_gain=None, parameters=None,
                       sysplant=None, reduction=None, actuator=None) -> ActiveDesign:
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
    reduction : aircraft_ss.algorithms.reduction.Residualised, optional
        The residualisation of ``plant.system`` the controller was designed
        on (:func:`aircraft_ss.active.plant.design_plant`), kept on the design
        as ``reduction``; the loop is still closed around ``plant``.
    actuator : aircraft_ss.active.implementation.Actuator, optional
        The actuator the controller was designed with: the loop is closed
        with it between each command and its force, and it is kept on the
        design as ``actuator``.

    Returns
    -------
    ActiveDesign

    Raises
    ------
    UnstableDesignError
        If the closed loop has a pole with Re >= 0 and not ``allow_unstable``.
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    if actuator is not None:
        from .implementation import Actuator

        if not isinstance(actuator, Actuator):
            raise TypeError(f"actuator: expected an Actuator or None, got {type(actuator).__name__}")
    return _finish(identifier("name", name), kind, plant, controller, gain, argument, allow_unstable,
                   estimator_gain, parameters, sysplant, reduction, actuator)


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
                   allow_unstable: bool = False, actuator=None) -> ActiveDesign:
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
    actuator : None or Actuator, optional
        The law is the same with any actuator; an
        :class:`~aircraft_ss.active.implementation.Actuator` puts it in the
        design's closed loop (``design.actuator``), so that its linear
        results hold the actuator's lag. Default None (an ideal force source).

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
    from .implementation import design_actuator

    allow_unstable = flag("allow_unstable", allow_unstable)
    actuator = design_actuator(actuator)
    if isinstance(actuator, str):
        raise ValueError("actuator: the skyhook law has no design to change; give None or an Actuator")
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
                   parameters={"c_sky": c_sky}, actuator=actuator)


def actuator_loop_growth(design, actuator) -> float:
    r"""Largest real part (1/s) of a continuous design's loop with an actuator it may not know.

    Parameters
    ----------
    design : ActiveDesign or RobustDesign
        A continuous design (``design.dt`` None), or an H2/H-infinity design
        on a model (:func:`as_design`).
    actuator : aircraft_ss.active.implementation.Actuator
        The actuator between each command and its gear force on the aircraft.

    Returns
    -------
    float
        The largest real part of the eigenvalues (1/s) of the loop of the
        design's controller around :meth:`ActiveDesign.measured_plant` (the
        plant with an ideal force source) after ``actuator``
        (:func:`aircraft_ss.active.implementation.actuated_system`): negative
        for a loop that actuator leaves stable, whatever actuator the design
        assumed.

    Raises
    ------
    ValueError
        For a sampled-data design.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active.implementation import Actuator
    >>> bool(actuator_loop_growth(skyhook_design(paper_model()), Actuator()) < 0)
    True
    """
    from .implementation import Actuator, actuated_system

    if not isinstance(actuator, Actuator):
        raise TypeError(f"actuator: expected an Actuator, got {type(actuator).__name__}")
    design = as_design(design)
    if design.dt:
        raise ValueError(f"design {design.name!r}: a sampled-data design (dt = {design.dt:g} s); "
                         "this is the continuous loop's check")
    k = design.controller
    s = actuated_system(design.measured_plant(), design.plant.controls, actuator)
    ui = [s.input_labels.index(u) for u in k.output_labels]
    yi = [s.output_labels.index(y) for y in k.input_labels]
    A, B, C = (np.asarray(m, dtype=float) for m in (s.A, s.B, s.C))
    Ak, Bk, Ck, Dk = (np.asarray(m, dtype=float) for m in (k.A, k.B, k.C, k.D))
    Bu, Cy = B[:, ui], C[yi]                  # D = 0 on the commands: the actuator is strictly proper
    Acl = np.block([[A + Bu @ Dk @ Cy, Bu @ Ck], [Bk @ Cy, Ak]])
    return float(np.linalg.eigvals(Acl).real.max())


def _keeps_ideal(design) -> bool:
    """The ``"auto"`` rule's test of a design for an ideal force source: stable, and with the default actuator."""
    from .implementation import Actuator

    return design.stable and bool(design.dt or actuator_loop_growth(design, Actuator()) < 0)


def with_actuator_choice(build, actuator, allow_unstable: bool = False):
    """A design for an ideal force source, or with the actuator: the ``actuator`` argument of every design.

    Parameters
    ----------
    build : callable
        ``build(actuator, allow_unstable) -> ActiveDesign``: the design with
        that actuator (None: an ideal force source).
    actuator : None, "auto" or Actuator
        See :func:`aircraft_ss.active.implementation.design_actuator`.
        ``"auto"``: the design for an ideal force source when its loop is
        stable both as it is and with the default
        :class:`~aircraft_ss.active.implementation.Actuator` (the 10 ms lag
        of :class:`~aircraft_ss.nonlinear.closedloop.ActuatorLimits`);
        otherwise the design with that actuator, when its loop is stable.
    allow_unstable : bool, optional
        Passed to ``build`` for the design returned.

    Returns
    -------
    ActiveDesign
        With ``actuator`` set when designed with one, and
        ``parameters["actuator_auto"]`` True when ``"auto"`` chose it;
        ``parameters["default_actuator_unstable"]`` True for a design for an
        ideal force source returned because no stable design with the
        actuator was found (its loop is unstable with the default actuator).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> p = active_plant(paper_model())
    >>> d = with_actuator_choice(lambda act, au: skyhook_design(p), "auto")
    >>> d.actuator is None      # the skyhook is stable with the 10 ms lag
    True
    """
    from .implementation import Actuator, design_actuator

    actuator = design_actuator(actuator)
    allow_unstable = flag("allow_unstable", allow_unstable)
    if actuator != "auto":
        return build(actuator, allow_unstable)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnstableDesignWarning)
        ideal = build(None, True)
        if _keeps_ideal(ideal):
            return ideal
        try:
            real = build(Actuator(), True)
        except (ValueError, np.linalg.LinAlgError):
            real = None
    if real is not None and real.stable:
        real.parameters["actuator_auto"] = True
        return real
    if ideal.stable:
        ideal.parameters["default_actuator_unstable"] = True
        return ideal
    return build(None, allow_unstable)


def _with_state_outputs(plant: ActivePlant) -> control.StateSpace:
    """The plant with extra outputs ``"state_<state>"`` equal to its states."""
    s = plant.system
    nx = s.nstates
    return control.ss(s.A, s.B, np.vstack([s.C, np.eye(nx)]),
                      np.vstack([s.D, np.zeros((nx, s.ninputs))]),
                      states=s.state_labels, inputs=s.input_labels,
                      outputs=s.output_labels + [f"state_{x}" for x in s.state_labels],
                      name=s.name)


def search_design_plants(plant, band, build, kind: str, name: str, allow_unstable: bool = False):
    """A design on the first design plant whose loop is stable on the full plant.

    Residualised modes are not in the design model, and a controller built
    without them may destabilise them on the full plant (spillover: the
    element modes of a beam fuselage have damping ratios of 1e-4 to 1e-2).
    With ``band="auto"`` this tries the plant of :func:`design_plant`, then
    keeps one more mode at a time, then the full plant, and returns the
    first design whose closed loop around the full plant is stable.

    Parameters
    ----------
    plant : ActivePlant
        The full plant (the loop is closed around it).
    band : "auto", float or None
        As :func:`design_plant`; only ``"auto"`` searches.
    build : callable
        ``build(design_plant, reduction, allow_unstable) -> ActiveDesign``,
        closing its loop around ``plant``.
    kind, name : str
        For the message.
    allow_unstable : bool, optional
        Return the first design built, with a warning, if none is stable.

    Returns
    -------
    ActiveDesign
        Its ``reduction`` is the plant it was designed on (None: the full
        plant); ``parameters["design_tries"]`` how many design plants were
        tried (for a searched design).

    Raises
    ------
    UnstableDesignError
        If no design plant gives a stable loop on the full plant (the message
        lists each try and why it failed).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> p = active_plant(paper_model())
    >>> d = search_design_plants(p, "auto", lambda dp, red, au: passive_design(dp), "passive", "p")
    >>> d.reduction is None     # a rigid model: the plant as it is, no search
    True
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    dp, red = design_plant(plant, band)
    if red is None or not isinstance(band, str):
        return build(dp, red, allow_unstable)
    tries, first, fallback = [], None, None
    for cut in [red.f_max] + _higher_cuts(plant, red):
        if cut != red.f_max:
            dp, red = design_plant(plant, cut) if cut is not None else (plant, None)
        where = "the full plant" if red is None else f"the plant residualised above {red.f_max:.4g} Hz"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UnstableDesignWarning)
                d = build(dp, red, True)
        except (ValueError, np.linalg.LinAlgError) as exc:
            tries.append(f"on {where}: {' '.join(str(exc).split())[:160]}")
            continue
        if d.stable and d.parameters.get("default_actuator_unstable"):
            fallback = fallback or d              # stable, but not with the actuator: look on
            tries.append(f"on {where}: stable, but unstable with the default actuator")
            continue
        if d.stable:
            d.parameters["design_tries"] = len(tries) + 1
            return d
        first = first or d
        worst = d.poles()[np.argmax(d.poles().real)]
        tries.append(f"on {where}: unstable on the full plant (pole {worst.real:.3g}{worst.imag:+.4g}j rad/s)")
    if fallback is not None:
        fallback.parameters["design_tries"] = len(tries)
        return fallback
    msg = (f"{kind} design {name!r}: no design plant gives a closed loop stable on the full plant "
           f"(the residualised modes are destabilised by the controller, or the Riccati equations on "
           f"the full plant fail): " + "; ".join(tries))
    if allow_unstable and first is not None:
        warnings.warn(msg, UnstableDesignWarning, stacklevel=3)
        return first
    raise UnstableDesignError(msg)
