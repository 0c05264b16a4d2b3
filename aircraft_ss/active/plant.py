"""Active landing gear: the controller-ready plant view.

Each landing gear of the plant carries a force actuator in parallel with its
oleo (the gears' actuator inputs, :attr:`~aircraft_ss.model.Model.topology`;
N, positive extending the gear). This module treats those forces as control
inputs and the runway heights under the tyres (the gears' ground inputs, m)
as disturbances, and offers

- :func:`active_plant`: the plant (:class:`ActivePlant`) with a realistic
  sensor set (:func:`realistic_sensors`: vertical fuselage acceleration at
  each gear attachment, gear strokes, seat-floor acceleration) and a per-mode
  controllability/observability table (:class:`ModalTable`);
- :func:`design_plant`: the plant a controller is designed on (a beam
  fuselage's element modes residualised, the error stated);
- the sensor and role helpers the designs and the comparison share:
  :func:`sensor_kind` (the noise level a sensor takes), :func:`role_outputs`
  (seat, head and fuselage acceleration outputs) and :func:`gear_mounts`
  (where each actuator acts).

The designs are in :mod:`aircraft_ss.active.designs`, the runs in
:mod:`aircraft_ss.active.runs` and the comparison in :mod:`aircraft_ss.active.comparison`;
:mod:`aircraft_ss.active` gathers the four. All quantities are SI;
frequencies are rad/s in python-control calls and Hz in tables and plots.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from .._checks import text_table
from ..algorithms.signals import subsystem
from ..analysis.freevibration import DampedModes, damped_modes
from ..exceptions import ModelError
from ..model.core import Model
from ..model.statespace import output_groups
from ..results import Result

__all__ = [
    "ActivePlant",
    "ModalTable",
    "active_plant",
    "realistic_sensors",
    "sensor_kind",
    "role_outputs",
    "gear_mounts",
    "design_plant",
    "actuated_plant",
]


def role_outputs(model: Model, occupant=None) -> dict[str, str | None]:
    """Acceleration outputs of the roles: the occupant's seat and head, the fuselage DOFs.

    Parameters
    ----------
    model : Model
        The model (its :attr:`~aircraft_ss.model.Model.topology` gives the roles).
    occupant : str, optional
        Occupant name; default the first declared (none if the model has no occupant).

    Returns
    -------
    dict of str to str or None
        ``"seat"``, ``"head"``, ``"bounce"``, ``"pitch"``, ``"roll"`` -> the
        name of the acceleration output (``"<dof>_ddot"``; m/s^2, rad/s^2 for
        pitch and roll), ``None`` for a role the model lacks (no occupant, no
        roll DOF, ...).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> role_outputs(paper_model())["seat"]
    'y_s_ddot'
    """
    topo = model.topology
    occ = topo.occupant(occupant) if (topo.occupants or occupant is not None) else None
    out = {"seat": occ and f"{occ.seat}_ddot", "head": occ and f"{occ.head}_ddot"}
    for role in ("bounce", "pitch", "roll"):
        dof = topo.fuselage.get(role)
        out[role] = f"{dof}_ddot" if dof else None
    return out



def gear_mounts(model: Model) -> dict[str, tuple[str, float]]:
    """Actuator -> (fuselage point it acts on, sign of its force on that point), from the gears.

    Parameters
    ----------
    model : Model
        The model; only its gears with an actuator and a fuselage point count.

    Returns
    -------
    dict of str to (str, float)
        Actuator input name (N) -> the fuselage point (or beam node DOF) its
        strut attaches to and the sign (+1.0 or -1.0, -) of the actuator
        force on it.
    """
    links = {link.name: link for link in model.description.links}
    out = {}
    for gear in model.topology.gears:
        if gear.actuator and gear.mount:
            out[gear.actuator] = (gear.mount, 1.0 if links[gear.strut].top == gear.mount else -1.0)
    return out


def _mount_vectors(model: Model) -> dict[str, np.ndarray]:
    """Motion vector (m per unit DOF) of every fuselage point and of every beam node a strut hangs from."""
    out = {p: model.point_vector(p) for p in model.points}
    for gear in model.topology.gears:
        if gear.node:
            out[gear.node] = np.eye(model.n)[model.index(gear.node)]
    return out


@dataclass(frozen=True, eq=False)
class ModalTable(DampedModes):
    """Per-mode controllability and observability of an :class:`ActivePlant`.

    The damped modes of the plant (:class:`aircraft_ss.analysis.freevibration.DampedModes`:
    ``poles``, ``frequency_hz``, ``damped_frequency_hz``, ``zeta``,
    ``oscillatory``, ``dominant`` ...) with, for each mode, how well the
    chosen actuators reach it and the chosen sensors see it.

    Attributes
    ----------
    controllability, observability : ndarray, shape (m,)
        Cosines in [0, 1] (see :meth:`ActivePlant.modal_table`).
    actuators, sensors : tuple of str
        Signals the measures refer to.
    tol : float
        Cosines below ``tol`` count as uncontrollable / unobservable.
    """

    controllability: np.ndarray = field(default=None, repr=False)
    observability: np.ndarray = field(default=None, repr=False)
    actuators: tuple[str, ...] = ()
    sensors: tuple[str, ...] = ()
    tol: float = 1e-8

    @property
    def uncontrollable(self) -> np.ndarray:
        """Indices of modes whose controllability is below ``tol`` (PBH rank test fails).

        Returns
        -------
        ndarray of int
            0-based row indices into ``poles`` (ascending); empty if
            every mode is controllable from ``actuators``.
        """
        return np.flatnonzero(self.controllability < self.tol)

    @property
    def unobservable(self) -> np.ndarray:
        """Indices of modes whose observability is below ``tol``.

        Returns
        -------
        ndarray of int
            0-based row indices into ``poles`` (ascending); empty if
            every mode is observable from ``sensors``.
        """
        return np.flatnonzero(self.observability < self.tol)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        rows = [(i + 1, f"{f:.3f}", f"{z:.3f}", d, f"{c:.2e}", f"{o:.2e}")
                for i, (f, z, d, c, o) in enumerate(zip(
                    self.frequency_hz, self.zeta, self.dominant,
                    self.controllability, self.observability))]
        head = (f"controllability from {', '.join(self.actuators)}; "
                f"observability from {', '.join(self.sensors)}\n")
        return head + text_table(("mode", "f (Hz)", "zeta", "dominant", "ctrb", "obsv"), rows)


@dataclass(frozen=True, eq=False)
class ActivePlant(Result):
    """The plant as seen by an active-gear controller.

    Attributes
    ----------
    model : Model
        The second-order model.
    system : control.StateSpace
        The 2n-state plant (name ``"plant"``): inputs the disturbances then the
        controls (``r_n, r_l, r_r`` in m, ``u_n, u_l, u_r`` in N); outputs every
        output of :meth:`Model.to_statespace` plus, for each fuselage point,
        ``"acc_<point>"`` (vertical acceleration, m/s^2) and ``"vel_<point>"``
        (vertical velocity, m/s).
    sensors : tuple of str
        The measured outputs.
    controls : tuple of str
        The actuator inputs (N).
    disturbances : tuple of str
        The runway inputs (m).
    """

    model: Model
    system: control.StateSpace
    sensors: tuple[str, ...]
    controls: tuple[str, ...]
    disturbances: tuple[str, ...]

    @property
    def measurement(self) -> control.StateSpace:
        """The sensors from the controls: ``subsystem(system, sensors, controls)``.

        Returns
        -------
        control.StateSpace
            The plant's 2n states (names kept); inputs the actuator forces ``controls``
            (N), outputs the ``sensors`` (m/s^2 for accelerations, m/s for
            velocities, m for strokes and displacements); the runway inputs
            are left out.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> g = active_plant(paper_model()).measurement
        >>> g.input_labels, g.noutputs
        (['u_n', 'u_l', 'u_r'], 7)
        """
        return subsystem(self.system, self.sensors, self.controls)

    def modal_table(self, actuators: Sequence[str] | None = None,
                    sensors: Sequence[str] | None = None, tol: float = 1e-8) -> ModalTable:
        r"""Modal controllability and observability, one row per mode.

        Parameters
        ----------
        actuators : sequence of str, optional
            Control inputs to judge (default all of ``controls``).
        sensors : sequence of str, optional
            Outputs to judge (default ``sensors``).
        tol : float, optional
            Cosine below which a mode counts as uncontrollable/unobservable.

        Returns
        -------
        ModalTable

        Raises
        ------
        ValueError
            For an unknown actuator or sensor name.

        Notes
        -----
        With right and left eigenvectors :math:`A v_i = \lambda_i v_i`,
        :math:`w_i^H A = \lambda_i w_i^H`, both scaled to unit norm, and the
        columns :math:`b_j` of :math:`B` and rows :math:`c_k` of :math:`C`
        scaled to unit norm,

        .. math::

            \text{ctrb}_i = \max_j |\hat w_i^H \hat b_j|, \qquad
            \text{obsv}_i = \max_k |\hat c_k \hat v_i|,

        the cosine of the smallest angle between the mode and an actuator
        (a sensor). Zero is exactly the failure of the PBH rank test
        (:math:`w_i^H B = 0` or :math:`C v_i = 0`); the size of a nonzero
        value depends on the state coordinates (m, rad, m/s, rad/s here) and
        is only a relative measure.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> plant = active_plant(paper_model())
        >>> table = plant.modal_table()
        >>> len(table.uncontrollable), len(table.unobservable)
        (0, 0)
        >>> sym = plant.modal_table(actuators=["u_n"], sensors=["stroke_n"])
        >>> sorted({sym.dominant[i] for i in sym.unobservable})   # roll modes
        ['phi', 'y_tl']
        """
        actuators = _names(actuators, self.controls, "actuators", self.controls)
        sensors = _names(sensors, self.sensors, "sensors", self.system.output_labels)
        sub = subsystem(self.system, sensors, actuators)
        modes = damped_modes(self.model, self.system)
        M, K = self.model.M, self.model.K
        scale = np.sqrt(np.r_[np.diag(K), np.diag(M)])      # energy coordinates
        V = modes.vectors * scale[:, None]
        W = modes.left_vectors / scale[None, :]
        B = np.asarray(sub.B) * scale[:, None]
        C = np.asarray(sub.C) / scale[None, :]
        W = W / np.linalg.norm(W, axis=1, keepdims=True)
        V = V / np.linalg.norm(V, axis=0)
        Bn = B / np.linalg.norm(B, axis=0)
        Cn = C / np.linalg.norm(C, axis=1, keepdims=True)
        ctrb = np.abs(W @ Bn).max(axis=1)
        obsv = np.abs(Cn @ V).max(axis=0)
        base = {f.name: getattr(modes, f.name) for f in dataclasses.fields(DampedModes)}
        return ModalTable(**base, controllability=ctrb, observability=obsv,
                          actuators=tuple(actuators), sensors=tuple(sensors), tol=tol)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"active plant of {self.model!r}: {self.system.nstates} states\n"
                f"  controls     {', '.join(self.controls)} (N)\n"
                f"  disturbances {', '.join(self.disturbances)} (m)\n"
                f"  sensors      {', '.join(self.sensors)}")

    def table(self) -> list[dict]:
        """One row per channel of the plant: its name, role and unit.

        Returns
        -------
        list of dict
        """
        return ([{"channel": c, "role": "control", "unit": "N"} for c in self.controls]
                + [{"channel": d, "role": "disturbance", "unit": "m"} for d in self.disturbances]
                + [{"channel": s, "role": "sensor", "unit": ""} for s in self.sensors])


def _names(given, default, argument, available) -> tuple[str, ...]:
    """Validate a list of signal names against ``available``."""
    if given is None:
        return tuple(default)
    if isinstance(given, str):
        given = [given]
    given = tuple(given)
    if not given:
        raise ValueError(f"{argument}: give at least one signal name")
    unknown = [g for g in given if g not in available]
    if unknown:
        raise ValueError(f"{argument}: unknown signal(s) {', '.join(map(repr, unknown))}; "
                         f"available: {', '.join(available)}")
    return given


def realistic_sensors(model: Model) -> tuple[str, ...]:
    """The realistic sensor set: mount accelerations, gear strokes, floor acceleration.

    Parameters
    ----------
    model : Model
        The model (any variant); the mounts are the fuselage points of its
        gears' struts (:attr:`Model.topology`) that carry an actuator.

    Returns
    -------
    tuple of str
        ``"acc_<point>"`` for every fuselage point an actuator acts on (m/s^2),
        every gear stroke ``"stroke_*"`` (m) and the floor acceleration under
        each occupant (``"floor_ddot"``, or ``"floor_ddot_<occupant>"`` for
        several; m/s^2).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> realistic_sensors(paper_model())[:3]
    ('acc_nose_gear_mount', 'acc_left_gear_mount', 'acc_right_gear_mount')
    """
    groups = output_groups(model)
    mounts = list(dict.fromkeys(p for p, _ in gear_mounts(model).values()))
    return tuple([f"acc_{p}" for p in mounts] + groups["stroke"] + groups["floor"])


def active_plant(model: Model, sensors: str | Sequence[str] = "realistic") -> ActivePlant:
    r"""The plant with actuator inputs as controls and a sensor set.

    Parameters
    ----------
    model : Model
        A model with actuators (``model.actuators``), e.g. ``paper_model()``.
    sensors : "realistic" or sequence of str, optional
        ``"realistic"`` (default): :func:`realistic_sensors` -- vertical
        fuselage acceleration at each gear attachment (m/s^2), gear strokes
        (m), seat-floor acceleration (m/s^2); no absolute displacement or
        velocity. Or any list of output names of the returned ``system``.

    Returns
    -------
    ActivePlant

    Raises
    ------
    ModelError
        If the model has no actuators.
    ValueError
        For an unknown sensor set or signal name.

    Notes
    -----
    The plant has states :math:`X = [x; v]` with :math:`v = \dot x - F r`,
    :math:`F = M^{-1} C_r` (see :mod:`aircraft_ss.model.statespace`). A fuselage
    point with vector :math:`p` (its motion is :math:`p^T x`) has velocity
    :math:`p^T \dot x = p^T (C_v X + D_v w)` from the plant's velocity
    outputs and, when :math:`p^T F = 0` (no tyre damper acts on the point
    directly), acceleration

    .. math::

        p^T \ddot x = p^T \dot v = p^T (A_{21} x + A_{22} v + B_2 w),

    the acceleration rows of the plant; :math:`w = [r; u]`.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> plant = active_plant(paper_model())
    >>> plant.controls, plant.disturbances
    (('u_n', 'u_l', 'u_r'), ('r_n', 'r_l', 'r_r'))
    >>> plant.sensors[3:]
    ('stroke_n', 'stroke_l', 'stroke_r', 'floor_ddot')
    """
    if not isinstance(model, Model):
        raise TypeError(f"model: expected an aircraft_ss Model, got {type(model).__name__}")
    if not model.actuators:
        raise ModelError(f"model: variant {model.variant!r} has no actuators; "
                         "an active-gear plant needs the gear force inputs")
    base = model.to_statespace(name="plant")
    n = model.n
    A, B, C, D = base.A, base.B, base.C, base.D
    ng = len(model.ground_inputs)
    vel = [base.output_labels.index(f"{d}_dot") for d in model.dofs]
    Cv, Dv = C[vel], D[vel]
    F = Dv[:, :ng]
    scale = max(np.abs(F).max(initial=0.0), 1e-300)
    names, Crows, Drows = [], [], []
    mounts = _mount_vectors(model)
    for p, pv in mounts.items():
        if np.all(np.abs(pv @ F) <= 1e-12 * scale):
            names.append(f"acc_{p}")
            Crows.append(pv @ A[n:])
            Drows.append(pv @ B[n:])
    for p, pv in mounts.items():
        names.append(f"vel_{p}")
        Crows.append(pv @ Cv)
        Drows.append(pv @ Dv)
    system = control.ss(
        A, B, np.vstack([C, *Crows]), np.vstack([D, *Drows]),
        states=base.state_labels, inputs=base.input_labels,
        outputs=base.output_labels + names, name="plant")
    if isinstance(sensors, str):
        if sensors != "realistic":
            raise ValueError(f"sensors: unknown sensor set {sensors!r}; give 'realistic' "
                             "or a list of output names")
        chosen = realistic_sensors(model)
    else:
        chosen = _names(sensors, (), "sensors", system.output_labels)
    return ActivePlant(model, system, tuple(chosen), tuple(model.actuators),
                       tuple(model.ground_inputs))



def sensor_kind(name: str, floors=()) -> str:
    """Which noise level a sensor output takes: acceleration, rate or displacement.

    Parameters
    ----------
    name : str
        A sensor output name.
    floors : sequence of str, optional
        The plant's floor-acceleration outputs (accelerations whatever their name).

    Returns
    -------
    str
        ``"acc"`` (m/s^2), ``"rate"`` (m/s) or ``"stroke"`` (m).

    Examples
    --------
    >>> sensor_kind("y_h_ddot"), sensor_kind("y_f_dot"), sensor_kind("stroke_n")
    ('acc', 'rate', 'stroke')
    """
    if name.endswith("_ddot") or name.startswith("acc_") or name in floors:
        return "acc"
    if name.endswith("_dot") or name.startswith("vel_"):
        return "rate"
    return "stroke"




def actuated_plant(plant: ActivePlant, actuator) -> ActivePlant:
    """The active plant with an actuator between each command and its gear force.

    Parameters
    ----------
    plant : ActivePlant
    actuator : aircraft_ss.active.implementation.Actuator

    Returns
    -------
    ActivePlant
        Same model and signals; ``system`` is
        :func:`aircraft_ss.active.implementation.actuated_system` of the
        plant's (the controls are the commands, N).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import active_plant
    >>> from aircraft_ss.active.implementation import Actuator
    >>> actuated_plant(active_plant(paper_model()), Actuator()).system.nstates
    25
    """
    from .implementation import actuated_system

    return dataclasses.replace(plant, system=actuated_system(plant.system, plant.controls, actuator))


def design_plant(plant, band="auto"):
    r"""The plant a controller is designed on: the active plant with its modes above the ride band residualised.

    The LQG, H2 and H-infinity designs solve Riccati equations on the plant;
    a beam fuselage's element modes (kHz, measured by low-noise
    accelerometers) spread the filter's eigenvalues over seven decades, and
    the solutions on the full plant fail their accuracy checks. Those
    designs are therefore built on the plant of this function and closed
    around the full plant, where their stability is checked (see
    :func:`design_plants` for what happens when it fails there).

    Parameters
    ----------
    plant : Model or ActivePlant
        The model with actuators, or its :func:`active_plant`.
    band : "auto", float or None, optional
        ``"auto"`` (default): for a plant with oscillatory modes above 80 Hz,
        the lowest cut whose residualised plant is within
        :data:`aircraft_ss.excitation.RIDE_TOLERANCE` of the full one on the
        ride outputs over 0.1-80 Hz (ISO 2631-1:1997, clause 1), no step
        limit (:func:`aircraft_ss.excitation.ride_band_plant`); a plant
        without such modes (every rigid model) is used as it is. A float:
        residualise the oscillatory modes above it (Hz), the error stated on
        the same outputs and band. None: the full plant.

    Returns
    -------
    plant : ActivePlant
        The plant to design on: the same model, sensors, controls and
        disturbances; its ``system`` residualised (modal states
        ``"mode<k>..."``) or, when nothing was, the given plant itself.
    reduction : aircraft_ss.algorithms.reduction.Residualised or None
        The cut (``f_max``, Hz), the removed modes and the error (-) on
        each output; None when the plant is used as it is.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> p = active_plant(paper_model())
    >>> dp, red = design_plant(p)
    >>> dp is p, red        # every mode of the paper model is below 80 Hz
    (True, None)
    """
    from .._checks import positive
    from .._limits import fastest_mode
    from ..algorithms.reduction import modal_residualisation
    from ..excitation.rideband import RIDE_BAND, ride_band_plant, ride_outputs

    if not isinstance(plant, ActivePlant):
        plant = active_plant(plant)
    if band is None:
        return plant, None
    if isinstance(band, str):
        system, red = ride_band_plant(plant.model, plant.system, None, band, argument="band")
    else:
        f = positive("band", band, "Hz")
        if fastest_mode(plant.system.A) / (2 * np.pi) <= f:
            return plant, None
        red = modal_residualisation(plant.system, f, band=RIDE_BAND)
        red = dataclasses.replace(red, judged=ride_outputs(plant.model, plant.system))
        system = red.system
    if red is None:
        return plant, None
    return dataclasses.replace(plant, system=system), red


def _higher_cuts(plant: ActivePlant, reduction) -> list:
    """The cuts to try after ``reduction`` when a design on it is unstable on the full plant.

    Parameters
    ----------
    plant : ActivePlant
        The full plant.
    reduction : Residualised or None
        The residualisation designed on first.

    Returns
    -------
    list of float or None
        Each oscillatory mode frequency (Hz) above ``reduction.f_max`` but the
        highest (keeping one more mode each time), then None (the full plant);
        empty for no reduction.
    """
    if reduction is None:
        return []
    lam = np.linalg.eigvals(np.asarray(plant.system.A, dtype=float))
    f = np.unique(np.abs(lam.imag) / (2 * np.pi))
    f = f[f > reduction.f_max]
    return [float(x) for x in f[:-1]] + [None]
