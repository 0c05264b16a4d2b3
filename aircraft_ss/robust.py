"""Generalized plant and robust (H2, H-infinity) active-gear designs, without slycot.

The standard problem of robust control: a generalized plant ``P`` with
inputs ``[w; u]`` (disturbances, controls) and outputs ``[z; y]``
(performance, measurements), and a controller ``u = K y`` that minimises the
H2 or H-infinity norm of the closed loop ``w -> z``.

- :func:`generalized_plant` builds ``P`` for the active gear, in the spirit of
  MATLAB's ``augw``/``connect``: the runway is white noise through its
  ISO 8608 shaping filter, delayed to the main tyres by a Pade approximation;
  performance outputs are chosen by name (seat or head acceleration through
  the ISO 2631-1 ``Wk`` weighting, gear strokes, tyre deflections, actuator
  forces, any plant output), each with a weight; the measurements are the
  realistic sensor set of :func:`aircraft_ss.active.active_plant`, each with
  its sensor-noise input. Every channel and state is named.
- :func:`h2_design` solves the H2 problem by its two Riccati equations
  (state feedback and filter); :func:`hinf_design` the H-infinity problem by a
  gamma iteration on the two Riccati equations of the standard state-space
  solution ("State-space solutions to standard H2 and H-infinity control
  problems", IEEE Trans. Automatic Control 34(8), 1989, doi:10.1109/9.29425),
  with the scalings and the loop shift that lift the
  normalisation assumptions on ``D12``, ``D21`` and ``D22``. Both use SciPy's
  solvers only: they work the same with or without slycot.
- :func:`h2_norm` (Lyapunov Gramian) and :func:`hinf_norm` (Hamiltonian
  iteration of Boyd-Balakrishnan / Bruinsma-Steinbuch) give the closed-loop
  norms independently of the synthesis.

Designs on a :class:`GeneralizedPlant` of the active gear carry an
:class:`aircraft_ss.active.ActiveDesign` (``.design``) that
:func:`aircraft_ss.active.compare` takes beside skyhook, LQR and LQG.

All quantities are SI; frequencies are rad/s.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg

from . import active as _active
from . import comfort as _comfort
from ._checks import identifier, number, positive
from .excitation import pade_delay, runway_geometry
from .ridecomfort import occupant_outputs
from .runway import ISO8608_BAND, ISO8608_N0
from .statespace import output_groups

__all__ = [
    "GeneralizedPlant",
    "RobustDesign",
    "RankConditionError",
    "GammaNotReachedError",
    "DEFAULT_PERFORMANCE",
    "Actuator",
    "Rolloff",
    "generalized_plant",
    "h2_design",
    "hinf_design",
    "h2_norm",
    "hinf_norm",
]

#: Default performance weights of :func:`generalized_plant`: ``seat`` on the
#: ``Wk``-weighted seat acceleration (s^2/m), ``stroke`` on each gear stroke
#: (1/m), ``tyre`` on each tyre deflection (1/m), ``force`` on each actuator
#: force (1/N). Each weight is the inverse of the size that counts as "one
#: unit" of that output: 1 m/s^2 of weighted seat acceleration, 50 mm of
#: stroke, 20 mm of tyre deflection, 12 kN of force. On the class C runway at
#: 10 m/s the H-infinity design then uses the LQG design's r.m.s. actuator force
#: (about 12 kN) with a quarter less stroke and a lower seat ``a_w`` (see
#: ``notebooks/08_controller_workflow``).
DEFAULT_PERFORMANCE = {"seat": 1.0, "stroke": 1 / 0.05, "tyre": 1 / 0.02, "force": 1 / 1.2e4}


class RankConditionError(ValueError):
    """A standing assumption of the H2/H-infinity problem fails (the message names it)."""


class GammaNotReachedError(ValueError):
    """No stabilising controller reaches the requested H-infinity level gamma."""


# ---------------------------------------------------------------------------
# generalized plant


@dataclass(frozen=True, eq=False)
class GeneralizedPlant:
    """A generalized plant ``P: [w; u] -> [z; y]`` with named channels.

    Attributes
    ----------
    system : control.StateSpace
        Inputs ``disturbances`` then ``controls``; outputs ``performance``
        then ``measurements``; named states.
    disturbances : tuple of str
        The exogenous inputs ``w`` (unit-intensity white noise for the H2
        problem, unit-energy signals for the H-infinity problem).
    controls : tuple of str
        The control inputs ``u`` (N for the active gear).
    performance : tuple of str
        The weighted performance outputs ``z`` (dimensionless).
    measurements : tuple of str
        The measured outputs ``y`` (SI), named as the plant outputs they are.
    plant : aircraft_ss.active.ActivePlant or None
        The active plant the generalized plant was built from (``None`` for a
        plant given as a bare ``StateSpace``).
    parameters : dict
        The construction's parameters (weights, speed, noise levels, ...), SI.
    """

    system: control.StateSpace
    disturbances: tuple[str, ...]
    controls: tuple[str, ...]
    performance: tuple[str, ...]
    measurements: tuple[str, ...]
    plant: object = None
    parameters: dict = field(default_factory=dict)

    @property
    def nmeas(self) -> int:
        """Number of measured outputs ``y`` (the controller's inputs).

        Returns
        -------
        int
        """
        return len(self.measurements)

    @property
    def ncon(self) -> int:
        """Number of control inputs ``u`` (the controller's outputs).

        Returns
        -------
        int
        """
        return len(self.controls)

    def partition(self) -> tuple[np.ndarray, ...]:
        """The blocks ``A, B1, B2, C1, C2, D11, D12, D21, D22`` of ``system``.

        Returns
        -------
        tuple of ndarray
            ``B1``, ``D11``, ``D21`` are the disturbance columns, ``B2``,
            ``D12``, ``D22`` the control columns; ``C1``, ``D11``, ``D12`` the
            performance rows, ``C2``, ``D21``, ``D22`` the measurement rows.
        """
        s = self.system
        nw, nz = len(self.disturbances), len(self.performance)
        A, B, C, D = (np.asarray(M, dtype=float) for M in (s.A, s.B, s.C, s.D))
        return (A, B[:, :nw], B[:, nw:], C[:nz], C[nz:],
                D[:nz, :nw], D[:nz, nw:], D[nz:, :nw], D[nz:, nw:])

    def __str__(self) -> str:
        return (f"generalized plant {self.system.name!r}: {self.system.nstates} states\n"
                f"  w ({len(self.disturbances)}) {', '.join(self.disturbances)}\n"
                f"  u ({self.ncon}) {', '.join(self.controls)}\n"
                f"  z ({len(self.performance)}) {', '.join(self.performance)}\n"
                f"  y ({self.nmeas}) {', '.join(self.measurements)}")


def _as_generalized(P, nmeas, ncon) -> GeneralizedPlant:
    """A :class:`GeneralizedPlant` from one, or from a StateSpace with ``nmeas``, ``ncon``."""
    if isinstance(P, GeneralizedPlant):
        if nmeas is not None or ncon is not None:
            raise ValueError("nmeas, ncon: give them only with a bare StateSpace plant")
        return P
    if not isinstance(P, control.StateSpace):
        raise TypeError(f"P: expected a GeneralizedPlant or a control.StateSpace, "
                        f"got {type(P).__name__}")
    if not P.isctime():
        raise ValueError("P: only continuous-time plants are supported")
    for arg, v, total in (("nmeas", nmeas, P.noutputs), ("ncon", ncon, P.ninputs)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v < total:
            raise ValueError(f"{arg}: must be an integer from 1 to {total - 1} for this plant "
                             f"({P.ninputs} inputs, {P.noutputs} outputs), got {v!r}")
    ins, outs = list(P.input_labels), list(P.output_labels)
    return GeneralizedPlant(P, tuple(ins[:-ncon]), tuple(ins[-ncon:]), tuple(outs[:-nmeas]),
                            tuple(outs[-nmeas:]))


def _series_ss(sections, name):
    """State space of a product of (num, den) sections in s, balanced section by section."""
    sys = None
    for num, den in sections:
        g = control.ss(control.tf(num, den))
        T = np.diag(scipy.linalg.matrix_balance(np.asarray(g.A), permute=False,
                                                separate=True)[1][0])
        g = control.ss(np.linalg.solve(T, g.A @ T), np.linalg.solve(T, g.B), g.C @ T, g.D)
        sys = g if sys is None else control.series(sys, g)
    A, B, C, D = (np.asarray(M, dtype=float) for M in (sys.A, sys.B, sys.C, sys.D))
    return A, B, C, D, [f"{name}_wk{i}" for i in range(A.shape[0])]


def _noise_density(name, noise, floors=()):
    return noise[_active.sensor_kind(name, floors)]


def _performance_terms(plant, performance, occupant=None):
    """(z name, plant output, weight, weighted-by-Wk) for every performance entry."""
    if performance is None:
        performance = DEFAULT_PERFORMANCE
    if isinstance(performance, str):
        performance = [performance]
    if not isinstance(performance, Mapping):
        performance = {k: DEFAULT_PERFORMANCE.get(k, 1.0) for k in performance}
    if not performance:
        raise ValueError("performance: give at least one performance output")
    groups = output_groups(plant.model)
    outputs = plant.system.output_labels
    known = ["seat", "head", "stroke", "tyre", "force"]
    terms = []
    for key, weight in performance.items():
        if not isinstance(key, str):
            raise ValueError(f"performance: names must be strings, got {key!r}")
        w = number(f"performance[{key!r}]", weight, "1/unit of the output")
        if w <= 0:
            raise ValueError(f"performance[{key!r}]: the weight must be > 0, got {weight!r}")
        if key in ("seat", "head"):
            if not plant.model.topology.occupants:
                raise ValueError(f"performance: {key!r} needs an occupant, which the "
                                 f"{plant.model.variant!r} variant does not have")
            seat, head = occupant_outputs(plant.model, occupant)
            out = seat if key == "seat" else head
            if out not in outputs:
                raise ValueError(f"performance: {key!r} needs the output {out!r}, which the "
                                 f"{plant.model.variant!r} variant does not have")
            terms.append((f"z_{key}", out, w, True))
        elif key in ("stroke", "tyre"):
            terms += [(f"z_{o}", o, w, False) for o in groups[key]]
        elif key == "force":
            terms += [(f"z_{u}", u, w, False) for u in plant.controls]
        elif key in outputs:
            terms.append((f"z_{key}", key, w, False))
        else:
            raise ValueError(f"performance: unknown performance output {key!r}; have "
                             f"{', '.join(known)} or any plant output: {', '.join(outputs)}")
    names = [t[0] for t in terms]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"performance: output(s) {', '.join(dup)} given twice")
    return terms


def generalized_plant(model, performance=None, *, speed: float = 10.0,
                      roughness_class: float | str = "C", pade_order: int = 10,
                      sensors: str | Sequence[str] = "realistic", acc_noise: float = 1e-3,
                      rate_noise: float = 1e-4, stroke_noise: float = 1e-5,
                      name: str = "P", occupant: str | None = None, actuator=None,
                      rolloff=None, delay: float = 0.0, delay_order: int = 2) -> GeneralizedPlant:
    r"""The generalized plant of the active gear: runway and sensor noise to weighted outputs.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`aircraft_ss.active.active_plant`
        (whose sensors are then used unless ``sensors`` is given).
    performance : mapping or sequence of str, optional
        Performance outputs by name, each with its weight (default
        :data:`DEFAULT_PERFORMANCE`); a sequence takes the default weight of
        each entry (1 for a plain plant output). Names: ``"seat"``,
        ``"head"`` (seat or head acceleration through the ISO 2631-1 ``Wk``
        weighting, weight in s^2/m), ``"stroke"`` (every gear stroke, 1/m),
        ``"tyre"`` (every tyre deflection, 1/m), ``"force"`` (every actuator
        force, 1/N), or any output of the active plant (weight in 1/its unit).
    speed : float, optional
        Taxi speed (m/s), > 0; default 10.
    roughness_class : str or float, optional
        ISO 8608 class (``"A"`` ... ``"H"``) or ``Gd(n0)`` (m^3); default ``"C"``.
    pade_order : int, optional
        Order of the Pade approximation of the wheelbase delay, 1-10; default
        10 (see Notes).
    sensors : "realistic" or sequence of str, optional
        The measured outputs (see :func:`aircraft_ss.active.active_plant`).
    acc_noise, rate_noise, stroke_noise : float, optional
        One-sided noise densities of acceleration (m/s^2/sqrt(Hz)), rate
        (m/s/sqrt(Hz)) and displacement sensors (m/sqrt(Hz)), > 0; as in
        :func:`aircraft_ss.active.lqg_design`. Defaults 1e-3, 1e-4, 1e-5.
    name : str, optional
        Name of the system; default ``"P"``.
    occupant : str, optional
        Whose seat and head ``"seat"`` and ``"head"`` mean
        (:attr:`Model.topology`); default the first declared.
    actuator : Actuator, optional
        The actuator between each command and its gear force (bandwidth,
        force and rate limits as weights); default none (the command is the
        force). See :class:`Actuator`.
    rolloff : Rolloff, optional
        A weight rising with frequency on each command (the control
        sensitivity ``K S`` must roll off above its corner); default none.
    delay : float, optional
        Computation delay of the controller (s), >= 0, by a Pade approximant
        of order ``delay_order`` on each command; default 0. For a controller
        run at ``fs`` with one sample of delay, ``1.5 / fs`` (the sample and
        the zero-order hold's half sample).
    delay_order : int, optional
        Order of that Pade approximant, 1-6; default 2.

    Returns
    -------
    GeneralizedPlant
        Inputs ``w = ["w_runway", "n_<sensor>", ...]`` (unit white noise, see
        Notes) and ``u = ["u_n", "u_l", "u_r"]`` (N); outputs ``z``
        (``"z_seat"``, ``"z_stroke_n"``, ..., ``"z_u_n"``, ...; weighted,
        dimensionless) and ``y`` (the sensors, named as the plant outputs, SI);
        states: the plant's, the runway filter's ``"runway"`` (m), the Pade
        states ``"r_delay0_<i>"``, the weighting filters' ``"<key>_wk<i>"``.

    Raises
    ------
    ValueError
        For a performance output that does not exist (the message lists the
        available ones), a weight that is not > 0, a bad speed, roughness,
        Pade order or noise level; :class:`aircraft_ss.ModelError` for a model
        without actuators.

    Notes
    -----
    The runway height under the nose tyre is the output of the shaping filter

    .. math::

        \dot\rho = -a \rho + \sqrt{q}\, w_{runway},\quad a = 2\pi V n_{min},\quad
        q = 2\pi^2 G_d(n_0) n_0^2 V,

    driven by unit-intensity white noise: above :math:`a` its one-sided PSD
    :math:`q / (2\pi^2 f^2)` is ISO 8608's :math:`G_d(n) = G_d(n_0) (n/n_0)^{-2}`
    at speed :math:`V` (:math:`n_0` = 0.1, :math:`n_{min}` = 0.011
    cycles/m; the filter of :func:`aircraft_ss.active.lqg_design`). A main
    tyre sees :math:`\rho` delayed by its distance behind the nose over
    :math:`V`, by the Pade approximant of
    :func:`aircraft_ss.excitation.runway_system`; the phase between nose and
    main tyres matters for the pitch mode (4.8 Hz), and at 10 m/s order 10
    gives the passive seat ``a_w`` within 1 % of the exact-delay spectral
    integral of :func:`aircraft_ss.random_runway_rms` (order 6: 18 % high).
    A sensor of one-sided noise
    density :math:`\sigma` reads :math:`y + (\sigma/\sqrt 2)\, n` with
    :math:`n` unit-intensity white noise. So the squared H2 norm of the closed
    loop ``w -> z`` is the sum of the variances of the weighted outputs: with
    ``performance={"seat": 1}`` alone it is the square of the seat's
    ISO 2631-1 ``a_w`` (m/s^2) on that runway.

    The ``Wk`` filter is the eighth-order rational weighting of
    :func:`aircraft_ss.comfort.weighting` (strictly proper), realised as a
    series of second-order sections. ``D11 = 0`` by construction; ``D12`` has
    full column rank only with a ``force`` weight, ``D21`` full row rank
    through the sensor noise.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> P = generalized_plant(paper_model())
    >>> P.disturbances[:2], P.controls
    (('w_runway', 'n_acc_nose_gear_mount'), ('u_n', 'u_l', 'u_r'))
    >>> P.performance[:3], P.nmeas, P.system.nstates
    (('z_seat', 'z_stroke_n', 'z_stroke_l'), 7, 41)
    >>> generalized_plant(paper_model(), {"pilot_comfort": 1.0})
    Traceback (most recent call last):
    ...
    ValueError: performance: unknown performance output 'pilot_comfort'; have seat, ...
    """
    if isinstance(model, _active.ActivePlant):
        plant = model if sensors == "realistic" else _active.active_plant(model.model, sensors)
    else:
        plant = _active.active_plant(model, sensors)
    speed = positive("speed", speed, "m/s")
    gd0 = _active.roughness_level(roughness_class)
    if isinstance(pade_order, bool) or not isinstance(pade_order, (int, np.integer)) \
            or not 1 <= pade_order <= 10:
        raise ValueError(f"pade_order: must be an integer from 1 to 10, got {pade_order!r}")
    noise = {}
    for arg, value, unit in (("acc_noise", acc_noise, "m/s^2/sqrt(Hz)"),
                             ("rate_noise", rate_noise, "m/s/sqrt(Hz)"),
                             ("stroke_noise", stroke_noise, "m/sqrt(Hz)")):
        noise[arg.split("_")[0]] = positive(arg, value, unit)
    terms = _performance_terms(plant, performance, occupant)

    sysp = plant.system
    A, B, C, D = (np.asarray(M, dtype=float) for M in (sysp.A, sysp.B, sysp.C, sysp.D))
    nx = A.shape[0]
    ri = [sysp.input_labels.index(r) for r in plant.disturbances]
    ui = [sysp.input_labels.index(u) for u in plant.controls]
    Br, Bu, Dr, Du = B[:, ri], B[:, ui], D[:, ri], D[:, ui]

    # runway prefilter: rho (shaping filter), then one Pade block per distinct delay
    a = 2 * np.pi * speed * ISO8608_BAND[0]
    q = 2 * np.pi ** 2 * gd0 * ISO8608_N0 ** 2 * speed
    geometry = runway_geometry(plant.model)
    tau = dict(zip(geometry.inputs, geometry.delays(speed)))
    delays = np.unique([t for t in tau.values() if t > 0])
    nf = 1 + pade_order * delays.size
    Af = np.zeros((nf, nf))
    Bf = np.zeros((nf, 1))
    Cf = np.zeros((len(ri), nf))
    Af[0, 0], Bf[0, 0] = -a, math.sqrt(q)
    fstates = ["runway"]
    for j, d in enumerate(delays):
        Ad, Bd, Cd, Dd = pade_delay(float(d), int(pade_order))
        Td = _balance(Ad)                              # companion form: balance it
        Ad, Bd, Cd = np.linalg.solve(Td, Ad @ Td), np.linalg.solve(Td, Bd), Cd @ Td
        at = 1 + j * pade_order
        Af[at:at + pade_order, at:at + pade_order] = Ad
        Af[at:at + pade_order, 0] = Bd[:, 0]
        for k, g in enumerate(plant.disturbances):
            if g in tau and abs(tau[g] - d) <= 1e-12 * d:
                Cf[k, at:at + pade_order] = Cd[0]
                Cf[k, 0] += Dd[0, 0]
        fstates += [f"r_delay{j}_{i}" for i in range(pade_order)]
    for k, g in enumerate(plant.disturbances):
        if g not in tau or tau[g] <= 0:
            Cf[k, 0] = 1.0

    # weighting filters (Wk) on the frequency-weighted outputs
    wk = [(t, _series_ss(_comfort.weighting_sections("Wk"), t[0][2:])) for t in terms if t[3]]
    nq = sum(f[0].shape[0] for _, f in wk)
    n = nx + nf + nq
    nw = 1 + len(plant.sensors)
    nu = len(ui)
    AP = np.zeros((n, n))
    B1 = np.zeros((n, nw))
    B2 = np.zeros((n, nu))
    AP[:nx, :nx] = A
    AP[:nx, nx:nx + nf] = Br @ Cf
    AP[nx:nx + nf, nx:nx + nf] = Af
    B1[nx:nx + nf, :1] = Bf
    B2[:nx] = Bu

    def row(out):                     # [state row, control row] of a plant output
        k = sysp.output_labels.index(out)
        return np.r_[C[k], Dr[k] @ Cf, np.zeros(nq)], Du[k]

    zrows, zD, qstates = [], [], []
    at = nx + nf
    filt = {t[0]: f for t, f in wk}
    for zname, out, w, weighted in terms:
        if out in plant.controls:
            cz, dz = np.zeros(n), np.eye(nu)[plant.controls.index(out)]
        else:
            cz, dz = row(out)
        if weighted:
            Aw, Bw, Cw, Dw, states = filt[zname]
            m = Aw.shape[0]
            AP[at:at + m, at:at + m] = Aw
            AP[at:at + m] += np.outer(Bw[:, 0], cz)
            B2[at:at + m] += np.outer(Bw[:, 0], dz)
            cz = np.zeros(n)
            cz[at:at + m] = Cw[0]
            cz += Dw[0, 0] * row(out)[0]
            dz = Dw[0, 0] * dz
            qstates += states
            at += m
        zrows.append(w * cz)
        zD.append(w * dz)
    C1 = np.array(zrows)
    D12 = np.array(zD)
    ys = [row(s) for s in plant.sensors]
    C2 = np.array([c for c, _ in ys])
    D22 = np.array([d for _, d in ys])
    floors = output_groups(plant.model)["floor"]
    sig = np.array([_noise_density(s, noise, floors) / math.sqrt(2.0) for s in plant.sensors])
    D21 = np.hstack([np.zeros((len(ys), 1)), np.diag(sig)])
    D11 = np.zeros((len(terms), nw))
    w_names = ["w_runway"] + [f"n_{s}" for s in plant.sensors]
    z_names = [t[0] for t in terms]
    system = control.ss(AP, np.hstack([B1, B2]), np.vstack([C1, C2]),
                        np.block([[D11, D12], [D21, D22]]),
                        states=list(sysp.state_labels) + fstates + qstates,
                        inputs=w_names + list(plant.controls),
                        outputs=z_names + list(plant.sensors), name=name)
    params = {"performance": {t[0]: t[2] for t in terms}, "speed": speed, "roughness": gd0,
              "pade_order": int(pade_order), "acc_noise": noise["acc"],
              "rate_noise": noise["rate"], "stroke_noise": noise["stroke"],
              "shaping_pole": a, "runway_intensity": q}
    G = GeneralizedPlant(system, tuple(w_names), tuple(plant.controls), tuple(z_names),
                         tuple(plant.sensors), plant, params)
    if actuator is not None or rolloff is not None or delay:
        G = _with_implementation(G, actuator, rolloff, delay, delay_order)
    return G


# ---------------------------------------------------------------------------
# implementation: computation delay, actuator, roll-off


@dataclass(frozen=True)
class Actuator:
    r"""The actuator of each gear: its bandwidth, force and rate limits (as weights).

    Parameters
    ----------
    bandwidth_hz : float
        Corner frequency (Hz), > 0; default :math:`1/(2\pi \cdot 10\,ms)`
        = 15.9 Hz, the 10 ms lag of the actuator that
        :class:`aircraft_ss.groundcontrol.ActuatorLimits` puts in the
        nonlinear closed loop, so that a design sees the actuator its
        nonlinear check meets; a servo-hydraulic or electromechanical gear
        actuator is usually credited with some 10-30 Hz (no published
        figure for a gear actuator is cited here: set yours).
    order : {1, 2}
        First-order lag :math:`\omega_a / (s + \omega_a)` or second-order
        :math:`\omega_a^2 / (s^2 + 2\zeta\omega_a s + \omega_a^2)`; default 1.
    damping : float
        Damping ratio :math:`\zeta` of the second-order model (-); default 0.7.
    force_limit : float
        Force (N) that counts as one unit of the delivered force, when the
        performance has no ``"force"`` weight; default 30 kN (the limit of
        :class:`~aircraft_ss.groundcontrol.ActuatorLimits`).
    rate_limit : float
        Force rate (N/s) that counts as one unit of the output ``z_rate_*``;
        default 3e6 N/s, the largest rate of that actuator (30 kN in 10 ms).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> P = generalized_plant(paper_model(), actuator=Actuator(), rolloff=Rolloff(), delay=1.5e-3)
    >>> P.performance[-6:-3], P.controls
    (('z_rate_u_n', 'z_rate_u_l', 'z_rate_u_r'), ('u_n', 'u_l', 'u_r'))
    >>> round(Actuator().bandwidth_hz, 2)
    15.92
    """

    bandwidth_hz: float = 1.0 / (2 * math.pi * 0.01)
    order: int = 1
    damping: float = 0.7
    force_limit: float = 30e3
    rate_limit: float = 3e6

    def __post_init__(self):
        positive("Actuator.bandwidth_hz", self.bandwidth_hz, "Hz")
        if self.order not in (1, 2) or isinstance(self.order, bool):
            raise ValueError(f"Actuator.order: must be 1 or 2, got {self.order!r}")
        positive("Actuator.damping", self.damping, "-")
        positive("Actuator.force_limit", self.force_limit, "N")
        positive("Actuator.rate_limit", self.rate_limit, "N/s")

    def system(self):
        """The actuator as (A, B, C, D) from command (N) to delivered force (N).

        Returns
        -------
        tuple of ndarray
            Companion-form matrices (A in 1/s).

        Examples
        --------
        >>> A, B, C, D = Actuator(bandwidth_hz=10.0).system()
        >>> round(float(-A[0, 0]), 4)       # 2 pi 10 rad/s
        62.8319
        """
        w = 2 * math.pi * self.bandwidth_hz
        if self.order == 1:
            return np.array([[-w]]), np.array([[w]]), np.array([[1.0]]), np.zeros((1, 1))
        return (np.array([[0.0, 1.0], [-w * w, -2 * self.damping * w]]), np.array([[0.0], [w * w]]),
                np.array([[1.0, 0.0]]), np.zeros((1, 1)))


@dataclass(frozen=True)
class Rolloff:
    r"""A roll-off weight on each command: ``W(s) = (s/w_c + 1) / (s/(ratio w_c) + 1) / reference``.

    Parameters
    ----------
    corner_hz : float
        Where the weight starts to rise (Hz), > 0; default 10 Hz.
    ratio : float
        High- to low-frequency gain of the weight (-), > 1; default 100
        (40 dB: the control sensitivity must fall 20 dB/decade over two
        decades above the corner).
    reference : float
        Command (N) that counts as one unit at low frequency; default 120 kN,
        ten times the ``"force"`` weight of :data:`DEFAULT_PERFORMANCE`, so
        that the weight matters only above its corner.

    Notes
    -----
    The defaults are a tuning, not a standard: with :class:`Actuator` and a
    1.5 ms computation delay they keep the H2 and H-infinity designs of
    :func:`generalized_plant`'s defaults stable when run at 1 kHz with one
    sample of delay (a 15 Hz corner, or a 300 kN reference, does not), at
    the cost of some 3 % of their seat ``a_w`` on the class C runway
    (``notebooks/08_controller_workflow``).
    """

    corner_hz: float = 10.0
    ratio: float = 100.0
    reference: float = 1.2e5

    def __post_init__(self):
        positive("Rolloff.corner_hz", self.corner_hz, "Hz")
        if not number("Rolloff.ratio", self.ratio, "-") > 1:
            raise ValueError(f"Rolloff.ratio: must be > 1, got {self.ratio!r}")
        positive("Rolloff.reference", self.reference, "N")

    def system(self):
        """The weight as (A, B, C, D) from command (N) to the weighted output (-).

        Returns
        -------
        tuple of ndarray
            First-order realisation (A in 1/s; D the high-frequency gain, 1/N).

        Examples
        --------
        >>> A, B, C, D = Rolloff(reference=1e4).system()
        >>> float(D[0, 0]), float((D - C @ np.linalg.solve(A, B))[0, 0])     # ratio/ref, 1/ref
        (0.01, 0.0001)
        """
        wc = 2 * math.pi * self.corner_hz
        p = self.ratio * wc                       # W = ratio (s + wc) / (s + p) / reference
        k = self.ratio / self.reference
        return np.array([[-p]]), np.array([[1.0]]), np.array([[k * (wc - p)]]), np.array([[k]])


def _with_implementation(G: GeneralizedPlant, actuator, rolloff, delay, delay_order) -> GeneralizedPlant:
    """``G`` with each command through a Pade delay and the actuator, and roll-off outputs.

    ``u_c -> Pade(delay) -> actuator -> f`` (the force the old plant took as
    its control); extra outputs ``z_rate_<u>`` (actuator rate over its limit)
    and ``z_roll_<u>`` (the roll-off weight on the command)."""
    if actuator is not None and not isinstance(actuator, Actuator):
        raise TypeError(f"actuator: expected an Actuator, got {type(actuator).__name__}")
    if rolloff is not None and not isinstance(rolloff, Rolloff):
        raise TypeError(f"rolloff: expected a Rolloff, got {type(rolloff).__name__}")
    delay = number("delay", delay, "s")
    if delay < 0:
        raise ValueError(f"delay: must be >= 0 s, got {delay!r}")
    if isinstance(delay_order, bool) or not isinstance(delay_order, (int, np.integer)) \
            or not 1 <= delay_order <= 6:
        raise ValueError(f"delay_order: must be an integer from 1 to 6, got {delay_order!r}")
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    nu = len(G.controls)
    # one channel's chain u_c -> f: Pade, then the actuator
    chain = (np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.eye(1))
    cstates = []
    if delay > 0:
        Ad, Bd, Cd, Dd = pade_delay(delay, int(delay_order))
        Td = _balance(Ad)
        chain = (np.linalg.solve(Td, Ad @ Td), np.linalg.solve(Td, Bd), Cd @ Td, Dd)
        cstates += [f"delay{i}" for i in range(int(delay_order))]
    if actuator is not None:
        Aa, Ba, Ca, Da = actuator.system()
        Aq, Bq, Cq, Dq = chain
        chain = (np.block([[Aq, np.zeros((Aq.shape[0], Aa.shape[0]))], [Ba @ Cq, Aa]]),
                 np.vstack([Bq, Ba @ Dq]), np.hstack([Da @ Cq, Ca]), Da @ Dq)
        cstates += [f"act{i}" for i in range(Aa.shape[0])]
    Aq, Bq, Cq, Dq = (np.kron(np.eye(nu), M) for M in chain)     # every channel
    nq = Aq.shape[0]
    qnames = [f"{u}_{c}" for u in G.controls for c in cstates]
    zc = list(G.performance)
    n = A.shape[0]
    C1n = np.hstack([C1, D12 @ Cq])
    rowsC, rowsD = [C1n], [D12 @ Dq]
    rnames = []
    if actuator is not None:                        # force rate: d/dt (Cq q) with Dq = 0
        if np.any(Dq):
            raise ValueError("actuator: must be strictly proper")
        rowsC.append(np.hstack([np.zeros((nu, n)), Cq @ Aq]) / actuator.rate_limit)
        rowsD.append(Cq @ Bq / actuator.rate_limit)
        rnames += [f"z_rate_{u}" for u in G.controls]
        if not any(z.startswith("z_") and z[2:] in G.controls for z in zc):
            rowsC.append(np.hstack([np.zeros((nu, n)), Cq]) / actuator.force_limit)
            rowsD.append(np.zeros((nu, nu)))
            rnames += [f"z_force_{u}" for u in G.controls]
    Aw = np.zeros((0, 0))
    Bw = np.zeros((0, nu))
    if rolloff is not None:
        a, b, c, d = rolloff.system()
        Aw, Bw, Cw, Dw = (np.kron(np.eye(nu), M) for M in (a, b, c, d))
        rnames += [f"z_roll_{u}" for u in G.controls]
    nw_ = Aw.shape[0]
    Anew = np.block([[A, B2 @ Cq, np.zeros((n, nw_))],
                     [np.zeros((nq, n)), Aq, np.zeros((nq, nw_))],
                     [np.zeros((nw_, n + nq)), Aw]])
    B1n = np.vstack([B1, np.zeros((nq + nw_, B1.shape[1]))])
    B2n = np.vstack([B2 @ Dq, Bq, Bw])
    Cz = [np.hstack([r, np.zeros((r.shape[0], nw_))]) for r in rowsC]
    Dz = list(rowsD)
    if rolloff is not None:
        Cz.append(np.hstack([np.zeros((nu, n + nq)), Cw]))
        Dz.append(Dw)
    C1n, D12n = np.vstack(Cz), np.vstack(Dz)
    C2n = np.hstack([C2, D22 @ Cq, np.zeros((C2.shape[0], nw_))])
    D22n = D22 @ Dq
    nz = C1n.shape[0]
    D11n = np.vstack([D11, np.zeros((nz - D11.shape[0], D11.shape[1]))])
    s = G.system
    states = list(s.state_labels) + qnames + [f"{u}_roll" for u in G.controls][:nw_]
    system = control.ss(Anew, np.hstack([B1n, B2n]), np.vstack([C1n, C2n]),
                        np.block([[D11n, D12n], [D21, D22n]]), states=states,
                        inputs=list(G.disturbances) + list(G.controls),
                        outputs=zc + rnames + list(G.measurements), name=s.name)
    params = dict(G.parameters, delay=delay, delay_order=int(delay_order))
    if actuator is not None:
        params.update(actuator_bandwidth_hz=actuator.bandwidth_hz, actuator_order=actuator.order,
                      force_limit=actuator.force_limit, rate_limit=actuator.rate_limit)
    if rolloff is not None:
        params.update(rolloff_corner_hz=rolloff.corner_hz, rolloff_ratio=rolloff.ratio,
                      rolloff_reference=rolloff.reference)
    return GeneralizedPlant(system, G.disturbances, G.controls, tuple(zc + rnames),
                            G.measurements, G.plant, params)


# ---------------------------------------------------------------------------
# norms


def _abcd(sys):
    return tuple(np.asarray(M, dtype=float) for M in (sys.A, sys.B, sys.C, sys.D))


def h2_norm(sys: control.StateSpace) -> float:
    r"""H2 norm of a stable continuous-time system from its controllability Gramian.

    Parameters
    ----------
    sys : control.StateSpace
        A stable, strictly proper system (``D = 0``).

    Returns
    -------
    float
        :math:`\sqrt{\mathrm{tr}(C W_c C^T)}` with
        :math:`A W_c + W_c A^T + B B^T = 0` (``scipy.linalg.solve_continuous_lyapunov``),
        in the unit of output per sqrt(unit of input * s): the r.m.s. of the
        output (summed over the outputs) under unit-intensity white noise on
        every input.

    Raises
    ------
    ValueError
        If the system is unstable or has a nonzero ``D`` (infinite norm).

    Examples
    --------
    >>> import control
    >>> print(round(h2_norm(control.ss(-2.0, 1.0, 1.0, 0.0)), 6))   # 1/sqrt(2a), a = 2
    0.5
    """
    A, B, C, D = _abcd(sys)
    if np.any(np.abs(D) > 0):
        raise ValueError("sys: D is not zero, the H2 norm is infinite")
    if A.size and np.linalg.eigvals(A).real.max() >= 0:
        raise ValueError("sys: unstable, the H2 norm is infinite")
    if not A.size:
        return 0.0
    T = _balance(A)
    A, B, C = np.linalg.solve(T, A @ T), np.linalg.solve(T, B), C @ T
    W = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return float(math.sqrt(max(np.trace(C @ W @ C.T), 0.0)))


def _balance(A) -> np.ndarray:
    """Diagonal similarity (powers of 2) that balances ``A`` (no permutation)."""
    if not A.size:
        return np.eye(0)
    return np.diag(scipy.linalg.matrix_balance(A, permute=False, separate=True)[1][0])


def _sigma_max(A, B, C, D, omega):
    n = A.shape[0]
    out = []
    for w in np.atleast_1d(omega):
        G = D + C @ np.linalg.solve(1j * w * np.eye(n) - A, B) if n else D
        out.append(np.linalg.norm(G, 2))
    return np.array(out)


def hinf_norm(sys: control.StateSpace, tol: float = 1e-6, return_frequency: bool = False):
    r"""H-infinity norm (peak gain over frequency) of a stable continuous-time system.

    Parameters
    ----------
    sys : control.StateSpace
        A stable system.
    tol : float, optional
        Relative accuracy of the result (-), > 0; default 1e-6.
    return_frequency : bool, optional
        Also return the frequency of the peak.

    Returns
    -------
    norm : float
        :math:`\sup_\omega \bar\sigma(G(j\omega))`, output unit per input unit.
    omega : float
        The frequency of the peak (rad/s; ``inf`` for a peak at infinite
        frequency), only with ``return_frequency``.

    Raises
    ------
    ValueError
        If the system is unstable or ``tol`` not > 0.

    Notes
    -----
    The level-set iteration of Boyd and Balakrishnan / Bruinsma and
    Steinbuch ("A fast algorithm to compute the H-infinity-norm of a
    transfer function matrix", Systems & Control Letters 14, 1990): for a
    lower bound :math:`\gamma` the Hamiltonian

    .. math::

        H = \begin{bmatrix} A - B R^{-1} D^T C & -\gamma B R^{-1} B^T \\
            \gamma C^T S^{-1} C & -A^T + C^T D R^{-1} B^T \end{bmatrix},\quad
        R = D^T D - \gamma^2 I,\; S = D D^T - \gamma^2 I,

    has an eigenvalue :math:`j\omega` exactly where :math:`\gamma` is a
    singular value of :math:`G(j\omega)`; the gain is evaluated at the
    midpoints of those frequencies and the bound raised until :math:`H` at
    :math:`(1 + 2\,tol)\gamma` has none. The state is balanced first.

    Examples
    --------
    >>> import control
    >>> g = control.tf([100.0], [1.0, 2.0, 100.0])     # zeta = 0.1: peak 1/(2 zeta sqrt(1-zeta^2))
    >>> print(round(hinf_norm(control.ss(g)), 5))
    5.02519
    """
    tol = positive("tol", tol, "-")
    A, B, C, D = _abcd(sys)
    n = A.shape[0]
    if n and np.linalg.eigvals(A).real.max() >= 0:
        raise ValueError("sys: unstable, the H-infinity norm is infinite")
    if n:
        T = _balance(A)
        A, B, C = np.linalg.solve(T, A @ T), np.linalg.solve(T, B), C @ T
    best_w = math.inf
    lb = np.linalg.norm(D, 2) if D.size else 0.0
    if n:
        lam = np.linalg.eigvals(A)
        cand = [0.0] + [abs(z.imag) for z in lam] + [abs(z) for z in lam]
        g = _sigma_max(A, B, C, D, cand)
        if g.max() > lb:
            lb, best_w = float(g.max()), float(cand[int(np.argmax(g))])
    if lb == 0.0 or not n:
        return (lb, best_w) if return_frequency else lb
    for _ in range(200):
        gam = (1 + 2 * tol) * lb
        R = D.T @ D - gam ** 2 * np.eye(D.shape[1])
        S = D @ D.T - gam ** 2 * np.eye(D.shape[0])
        Ri = np.linalg.inv(R)
        H = np.block([[A - B @ Ri @ D.T @ C, -gam * B @ Ri @ B.T],
                      [gam * C.T @ np.linalg.solve(S, C), -A.T + C.T @ D @ Ri @ B.T]])
        ev = np.linalg.eigvals(H)
        scale = max(np.abs(ev).max(), 1.0)
        w = np.sort(np.abs(ev[(np.abs(ev.real) <= 1e-8 * scale) & (ev.imag >= 0)].imag))
        if w.size == 0:
            break
        if w.size == 1:
            mids = w
        else:
            mids = np.sqrt(np.maximum(w[:-1] * w[1:], 0.0)) + (w[:-1] * w[1:] <= 0) * w[1:] / 2
        g = _sigma_max(A, B, C, D, mids)
        if g.max() <= lb:
            break
        lb, best_w = float(g.max()), float(mids[int(np.argmax(g))])
    return (lb, best_w) if return_frequency else lb


# ---------------------------------------------------------------------------
# the standard problem: checks, normalisation, Riccati equations


@dataclass(frozen=True)
class _Standard:
    """The plant in synthesis coordinates: balanced state, ``D12' D12 = I``, ``D21 D21' = I``."""

    A: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    C1: np.ndarray
    C2: np.ndarray
    D12: np.ndarray
    D21: np.ndarray
    D22: np.ndarray
    T: np.ndarray        # x = T x_s
    Su: np.ndarray       # u = Su u_s
    Sy: np.ndarray       # y_s = Sy y


def _inv_sqrt(M):
    lam, V = np.linalg.eigh((M + M.T) / 2)
    return V @ np.diag(lam ** -0.5) @ V.T


def _rank_deficient(M, tol=1e-10):
    s = np.linalg.svd(M, compute_uv=False) if M.size else np.zeros(0)
    return int(np.sum(s > tol * max(s.max(initial=0.0), 1e-300))) < min(M.shape)


def _pbh(A, M, lam, right, tol=1e-9):
    """True if [A - lam I, M] (right=False) or [A - lam I; M] (right=True) loses rank."""
    n = A.shape[0]
    Z = A - lam * np.eye(n)
    Z = np.vstack([Z, M]) if right else np.hstack([Z, M])
    s = np.linalg.svd(Z, compute_uv=False)
    return bool(s[n - 1] <= tol * max(s[0], 1e-300))


def _standard_form(G: GeneralizedPlant) -> _Standard:
    """Check the standing assumptions (naming the one that fails) and normalise."""
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    scale = max(np.abs(G.system.D).max(initial=0.0), 1e-300)
    if np.any(np.abs(D11) > 1e-12 * scale):
        i, j = np.unravel_index(np.argmax(np.abs(D11)), D11.shape)
        raise RankConditionError(
            f"D11 != 0: performance output {G.performance[i]!r} depends directly on "
            f"disturbance {G.disturbances[j]!r}; this solver needs D11 = 0 (make the "
            "performance path strictly proper, e.g. weight a filtered signal)")
    if _rank_deficient(D12) or D12.shape[0] < D12.shape[1]:
        weak = [G.controls[k] for k in np.flatnonzero(np.linalg.norm(D12, axis=0) == 0)]
        raise RankConditionError(
            "rank condition on D12 (performance from controls) fails: D12 must have full "
            f"column rank {G.ncon}; " + (f"control(s) {', '.join(weak)} reach no performance "
                                         "output directly; " if weak else "")
            + "add a weight on the actuator forces (performance 'force')")
    if _rank_deficient(D21) or D21.shape[1] < D21.shape[0]:
        quiet = [G.measurements[k] for k in np.flatnonzero(np.linalg.norm(D21, axis=1) == 0)]
        raise RankConditionError(
            "rank condition on D21 (measurements from disturbances) fails: D21 must have "
            f"full row rank {G.nmeas}; " + (f"measurement(s) {', '.join(quiet)} carry no "
                                            "noise; " if quiet else "")
            + "give every sensor a noise input")
    T = _balance(A)
    A = np.linalg.solve(T, A @ T)
    B1, B2 = np.linalg.solve(T, B1), np.linalg.solve(T, B2)
    C1, C2 = C1 @ T, C2 @ T
    Su = _inv_sqrt(D12.T @ D12)
    Sy = _inv_sqrt(D21 @ D21.T)
    B2, D12 = B2 @ Su, D12 @ Su
    C2, D21, D22 = Sy @ C2, Sy @ D21, Sy @ D22 @ Su
    lam = np.linalg.eigvals(A)
    big = max(np.abs(lam).max(initial=0.0), 1.0)
    for z in lam[lam.real >= -1e-9 * big]:
        if _pbh(A, B2, z, right=False):
            raise RankConditionError(f"(A, B2) is not stabilisable: the mode at {z:.4g} rad/s "
                                     f"is not reached from the controls {', '.join(G.controls)}")
        if _pbh(A, C2, z, right=True):
            raise RankConditionError(f"(C2, A) is not detectable: the mode at {z:.4g} rad/s "
                                     f"is not seen by the measurements")
    At = A - B2 @ D12.T @ C1
    Ct = C1 - D12 @ (D12.T @ C1)
    for z in np.linalg.eigvals(At):
        if abs(z.real) <= 1e-9 * big and _pbh(At, Ct, z, right=True):
            raise RankConditionError(
                "rank condition on [A - jwI, B2; C1, D12] fails at w = "
                f"{abs(z.imag):.4g} rad/s: the control-to-performance channel has an invariant "
                "zero on the imaginary axis")
    Ah = A - B1 @ D21.T @ C2
    Bh = B1 - (B1 @ D21.T) @ D21
    for z in np.linalg.eigvals(Ah):
        if abs(z.real) <= 1e-9 * big and _pbh(Ah, Bh, z, right=False):
            raise RankConditionError(
                "rank condition on [A - jwI, B1; C2, D21] fails at w = "
                f"{abs(z.imag):.4g} rad/s: the disturbance-to-measurement channel has an "
                "invariant zero on the imaginary axis")
    return _Standard(A, B1, B2, C1, C2, D12, D21, D22, T, Su, Sy)


def _care(A, B, Q, R, S):
    """Stabilising solution of A'X + XA - (XB + S) R^-1 (B'X + S') + Q = 0, or None."""
    try:
        X = scipy.linalg.solve_continuous_are(A, B, Q, R, s=S)
    except (np.linalg.LinAlgError, ValueError):
        return None
    if not np.all(np.isfinite(X)):
        return None
    X = (X + X.T) / 2
    K = np.linalg.solve(R, B.T @ X + S.T)
    lam = np.linalg.eigvals(A - B @ K)
    if lam.real.max() >= -1e-9 * max(np.abs(lam).max(), 1.0):
        return None
    res = A.T @ X + X @ A - (X @ B + S) @ K + Q
    ref = max(np.linalg.norm(A.T @ X, 1), np.linalg.norm(Q, 1), np.linalg.norm(X @ B @ K, 1),
              1e-300)
    if np.linalg.norm(res, 1) > 1e-4 * ref:          # a sanity check: garbage is O(1)
        return None
    return X


def _hinf_riccati(s: _Standard, gamma: float):
    """(X, Y, None) if gamma is feasible, else (None, None, reason)."""
    nw, nz = s.B1.shape[1], s.C1.shape[0]
    nu, ny = s.B2.shape[1], s.C2.shape[0]
    R = np.diag(np.r_[-gamma ** 2 * np.ones(nw), np.ones(nu)])
    X = _care(s.A, np.hstack([s.B1, s.B2]), s.C1.T @ s.C1, R,
              np.hstack([np.zeros((s.A.shape[0], nw)), s.C1.T @ s.D12]))
    if X is None:
        return None, None, "the X Riccati equation has no stabilising solution"
    Rt = np.diag(np.r_[-gamma ** 2 * np.ones(nz), np.ones(ny)])
    Y = _care(s.A.T, np.hstack([s.C1.T, s.C2.T]), s.B1 @ s.B1.T, Rt,
              np.hstack([np.zeros((s.A.shape[0], nz)), s.B1 @ s.D21.T]))
    if Y is None:
        return None, None, "the Y Riccati equation has no stabilising solution"
    for M, label in ((X, "X"), (Y, "Y")):
        ev = np.linalg.eigvalsh(M)
        if ev.min() < -1e-8 * max(np.abs(ev).max(), 1e-300):
            return None, None, f"{label} is not positive semidefinite (min eigenvalue {ev.min():.3g})"
    rho = np.abs(np.linalg.eigvals(X @ Y)).max()
    if rho >= gamma ** 2 * (1 - 1e-9):
        return None, None, f"rho(XY) = {rho:.6g} >= gamma^2 = {gamma ** 2:.6g}"
    return X, Y, None


# ---------------------------------------------------------------------------
# designs


@dataclass(frozen=True, eq=False)
class RobustDesign:
    """An H2 or H-infinity controller on a generalized plant, and its closed loops.

    Attributes
    ----------
    name : str
        Design name (also the controller system's name).
    kind : str
        ``"h2"`` or ``"hinf"``.
    controller : control.StateSpace
        From the measurements (inputs named as ``generalized_plant.measurements``)
        to the controls (outputs named as ``generalized_plant.controls``);
        states ``"xhat_<state>"``, the controller's estimate of each state
        of the generalized plant (the central controllers are observer-based),
        each divided by a power of two for conditioning (diagonal balancing):
        the estimate of state ``i`` is
        ``parameters["controller_scaling"][i] * xhat_i``.
    generalized_plant : GeneralizedPlant
    performance_loop : control.StateSpace
        The closed loop ``w -> z`` (lower linear fractional transformation),
        states of the plant then of the controller.
    gamma : float
        H-infinity design: the level the controller was built for (closed
        loop ``||w -> z||_inf < gamma``); NaN for an H2 design.
    gamma_bounds : tuple of float
        H-infinity design: the bisection's last infeasible and feasible
        levels (the optimum lies between); ``(nan, nan)`` for H2 or a
        requested gamma.
    h2_norm : float
        H2 norm of ``performance_loop`` (Lyapunov Gramian, :func:`h2_norm`).
    hinf_norm : float
        H-infinity norm of ``performance_loop`` (:func:`hinf_norm`).
    h2_riccati_norm : float
        H2 design: the optimal H2 norm from the Riccati solutions
        (``trace(B1' X B1) + trace(F Y F')``); NaN for H-infinity.
    X, Y : ndarray
        The Riccati solutions (state-feedback and filter) in the synthesis
        coordinates (balanced states, normalised controls and measurements).
    design : aircraft_ss.active.ActiveDesign or None
        The controller on the active plant the generalized plant was built
        from (for :func:`aircraft_ss.active.compare`); ``None`` for a bare
        ``StateSpace`` plant.
    parameters : dict
        Design parameters (tolerance, gamma, ...), and the generalized
        plant's.
    """

    name: str
    kind: str
    controller: control.StateSpace
    generalized_plant: GeneralizedPlant
    performance_loop: control.StateSpace
    gamma: float
    gamma_bounds: tuple
    h2_norm: float
    hinf_norm: float
    h2_riccati_norm: float
    X: np.ndarray
    Y: np.ndarray
    design: object = None
    parameters: dict = field(default_factory=dict)

    @property
    def norm(self) -> float:
        """The norm the design minimises: ``h2_norm`` for H2, ``hinf_norm`` for H-infinity.

        Returns
        -------
        float
            Closed-loop norm ``w -> z`` (weighted, dimensionless for the
            active gear's generalized plant).
        """
        return self.h2_norm if self.kind == "h2" else self.hinf_norm

    @property
    def stable(self) -> bool:
        """True if every pole of ``performance_loop`` has a negative real part.

        Returns
        -------
        bool
        """
        p = self.performance_loop.poles()
        return bool(np.all(p.real < 0))

    def __str__(self) -> str:
        head = {"h2": "H2", "hinf": "H-infinity"}[self.kind]
        k = self.controller
        lines = [f"{head} design {self.name!r}: controller {k.ninputs} -> {k.noutputs} "
                 f"with {k.nstates} states on {self.generalized_plant.system.name!r}"]
        if self.kind == "hinf":
            lines.append(f"  gamma {self.gamma:.6g}" + (
                f" (optimum in [{self.gamma_bounds[0]:.6g}, {self.gamma_bounds[1]:.6g}])"
                if np.isfinite(self.gamma_bounds[0]) else ""))
        lines.append(f"  closed loop w -> z: H2 norm {self.h2_norm:.6g}, H-infinity norm "
                     f"{self.hinf_norm:.6g}, {'stable' if self.stable else 'UNSTABLE'}")
        return "\n".join(lines)


def _controller(s: _Standard, Ak, Bk, Ck, G: GeneralizedPlant, name: str) -> control.StateSpace:
    """Undo the loop shift (D22), the scalings and the balancing; name the signals."""
    Ak = Ak - Bk @ s.D22 @ Ck
    Bk = Bk @ s.Sy
    Ck = s.Su @ Ck
    Tk = _balance(Ak)                         # xhat_s = Tk xhat_b
    Ak = np.linalg.solve(Tk, Ak @ Tk)
    Bk = np.linalg.solve(Tk, Bk)
    Ck = Ck @ Tk
    K = control.ss(Ak, Bk, Ck, np.zeros((Ck.shape[0], Bk.shape[1])),
                   inputs=list(G.measurements), outputs=list(G.controls),
                   states=[f"xhat_{x}" for x in G.system.state_labels], name=name)
    return K, np.diag(s.T) * np.diag(Tk)


def _performance_loop(G: GeneralizedPlant, K: control.StateSpace) -> control.StateSpace:
    """Lower LFT ``F_l(P, K)`` for a strictly proper ``K``: w -> z, states of P then K."""
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    Ak, Bk, Ck, _ = _abcd(K)
    Acl = np.block([[A, B2 @ Ck], [Bk @ C2, Ak + Bk @ D22 @ Ck]])
    Bcl = np.vstack([B1, Bk @ D21])
    Ccl = np.hstack([C1, D12 @ Ck])
    return control.ss(Acl, Bcl, Ccl, D11, states=list(G.system.state_labels) + list(K.state_labels),
                      inputs=list(G.disturbances), outputs=list(G.performance),
                      name=f"{K.name}_performance_loop")


def _finish(G, s, kind, name, Ak, Bk, Ck, X, Y, gamma, bounds, h2_ric, params) -> RobustDesign:
    K, scaling = _controller(s, Ak, Bk, Ck, G, name)
    cl = _performance_loop(G, K)
    if np.linalg.eigvals(cl.A).real.max() >= 0:
        raise np.linalg.LinAlgError(
            f"{kind} design {name!r}: the computed closed loop is unstable (numerical "
            "failure of the synthesis; try a larger gamma or better-scaled weights)")
    params = dict(params, **G.parameters, controller_scaling=scaling)
    design = None
    if G.plant is not None:
        design = _active.closed_loop_design(
            name, kind, G.plant, K, -np.asarray(K.C), argument="P",
            parameters={k: v for k, v in params.items() if isinstance(v, (int, float))})
    return RobustDesign(name, kind, K, G, cl, gamma, bounds, h2_norm(cl), hinf_norm(cl),
                        h2_ric, X, Y, design, params)


def h2_design(P, nmeas: int | None = None, ncon: int | None = None, *,
              name: str = "h2") -> RobustDesign:
    r"""H2-optimal controller by the two Riccati equations (SciPy; no slycot needed).

    Parameters
    ----------
    P : GeneralizedPlant or control.StateSpace
        The generalized plant, e.g. from :func:`generalized_plant`; a bare
        ``StateSpace`` with inputs ``[w; u]`` and outputs ``[z; y]`` needs
        ``nmeas`` and ``ncon`` (as ``control.hinfsyn``).
    nmeas, ncon : int, optional
        Number of measurements (last outputs) and controls (last inputs) of
        a bare ``StateSpace``.
    name : str, optional
        Design and controller name, an identifier; default ``"h2"``.

    Returns
    -------
    RobustDesign
        ``kind == "h2"``; ``h2_norm`` the closed-loop norm by the Lyapunov
        Gramian, ``h2_riccati_norm`` the same by the Riccati formula.

    Raises
    ------
    RankConditionError
        If ``D11 != 0``, ``D12`` lacks full column rank, ``D21`` full row
        rank, the plant is not stabilisable / detectable, or a channel has an
        invariant zero on the imaginary axis (the message names which).

    Notes
    -----
    In coordinates where :math:`D_{12}^T D_{12} = I` and
    :math:`D_{21} D_{21}^T = I` (scalings :math:`u = S_u \tilde u`,
    :math:`\tilde y = S_y y`), with :math:`D_{22} = 0` (restored by the loop
    shift :math:`K = K_0 (I + D_{22} K_0)^{-1}`), the stabilising solutions of

    .. math::

        A^T X + X A - (X B_2 + C_1^T D_{12})(B_2^T X + D_{12}^T C_1) + C_1^T C_1 = 0,\\
        A Y + Y A^T - (Y C_2^T + B_1 D_{21}^T)(C_2 Y + D_{21} B_1^T) + B_1 B_1^T = 0

    (``scipy.linalg.solve_continuous_are``) give
    :math:`F = -(B_2^T X + D_{12}^T C_1)`, :math:`L = -(Y C_2^T + B_1 D_{21}^T)`,
    the controller :math:`\dot{\hat x} = (A + B_2 F + L C_2)\hat x - L y`,
    :math:`u = F \hat x`, and the optimal norm
    :math:`\|T_{zw}\|_2^2 = \mathrm{tr}(B_1^T X B_1) + \mathrm{tr}(F Y F^T)`
    (doi:10.1109/9.29425). This is the LQG
    controller of the plant with process noise :math:`B_1 w`, measurement
    noise :math:`D_{21} w` and cost :math:`E[z^T z]`.

    Examples
    --------
    >>> import control
    >>> P = control.ss(-1.0, [[1.0, 0.0, 1.0]], [[1.0], [0.0], [1.0]],
    ...                [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    >>> d = h2_design(P, nmeas=1, ncon=1)
    >>> print(f"{d.h2_norm:.6f} {d.h2_riccati_norm:.6f}")
    0.696621 0.696621
    """
    G = _as_generalized(P, nmeas, ncon)
    identifier("name", name)
    s = _standard_form(G)
    X = _care(s.A, s.B2, s.C1.T @ s.C1, np.eye(s.B2.shape[1]), s.C1.T @ s.D12)
    Y = _care(s.A.T, s.C2.T, s.B1 @ s.B1.T, np.eye(s.C2.shape[0]), s.B1 @ s.D21.T)
    if X is None or Y is None:
        raise np.linalg.LinAlgError(f"h2 design {name!r}: the "
                                    f"{'state-feedback' if X is None else 'filter'} Riccati "
                                    "equation has no stabilising solution (numerical failure)")
    F = -(s.B2.T @ X + s.D12.T @ s.C1)
    L = -(Y @ s.C2.T + s.B1 @ s.D21.T)
    Ak = s.A + s.B2 @ F + L @ s.C2
    ric = math.sqrt(max(np.trace(s.B1.T @ X @ s.B1) + np.trace(F @ Y @ F.T), 0.0))
    return _finish(G, s, "h2", name, Ak, -L, F, X, Y, math.nan, (math.nan, math.nan), ric, {})


def _central(s: _Standard, gamma, X, Y):
    """The central controller at ``gamma`` (synthesis coordinates)."""
    g2 = gamma ** -2
    n = s.A.shape[0]
    F = -(s.B2.T @ X + s.D12.T @ s.C1)
    L = -(Y @ s.C2.T + s.B1 @ s.D21.T)
    ZL = np.linalg.solve(np.eye(n) - g2 * Y @ X, L)
    Ak = s.A + g2 * s.B1 @ s.B1.T @ X + s.B2 @ F + ZL @ (s.C2 + g2 * s.D21 @ s.B1.T @ X)
    return Ak, -ZL, F


def hinf_design(P, nmeas: int | None = None, ncon: int | None = None, *,
                gamma: float | None = None, tol: float = 1e-4, gamma_max: float = 1e8,
                name: str = "hinf") -> RobustDesign:
    r"""H-infinity controller by gamma iteration on the two standard Riccati equations (no slycot).

    Parameters
    ----------
    P : GeneralizedPlant or control.StateSpace
        The generalized plant; a bare ``StateSpace`` (inputs ``[w; u]``,
        outputs ``[z; y]``) needs ``nmeas`` and ``ncon``.
    nmeas, ncon : int, optional
        Number of measurements (last outputs) and controls (last inputs) of
        a bare ``StateSpace``.
    gamma : float, optional
        A requested level (closed-loop norm unit, > 0): the central
        controller for it, with no iteration. Default: the optimum by
        bisection.
    tol : float, optional
        Relative width of the final bisection bracket (-), > 0; default 1e-4.
    gamma_max : float, optional
        Largest level tried (> 0); default 1e8.
    name : str, optional
        Design and controller name, an identifier; default ``"hinf"``.

    Returns
    -------
    RobustDesign
        ``kind == "hinf"``; ``gamma`` the level of the controller (the upper
        end of ``gamma_bounds`` after bisection), ``hinf_norm`` the achieved
        closed-loop peak gain (below ``gamma``).

    Raises
    ------
    GammaNotReachedError
        If the requested ``gamma`` is infeasible (the message gives the
        failing condition and the optimum), or none up to ``gamma_max`` is.
    RankConditionError
        For a failing standing assumption (named, see :func:`h2_design`).

    Notes
    -----
    In the coordinates of :func:`h2_design` (``D12' D12 = I``,
    ``D21 D21' = I``, ``D22 = 0`` by the loop shift; ``D11 = 0``), a
    controller with :math:`\|T_{zw}\|_\infty < \gamma` exists if and only if
    the Riccati equations

    .. math::

        A^T X + X A + \gamma^{-2} X B_1 B_1^T X
            - (X B_2 + C_1^T D_{12})(B_2^T X + D_{12}^T C_1) + C_1^T C_1 = 0,\\
        A Y + Y A^T + \gamma^{-2} Y C_1^T C_1 Y
            - (Y C_2^T + B_1 D_{21}^T)(C_2 Y + D_{21} B_1^T) + B_1 B_1^T = 0

    have stabilising solutions :math:`X \ge 0`, :math:`Y \ge 0` with
    :math:`\rho(XY) < \gamma^2` (doi:10.1109/9.29425;
    solved as ``scipy.linalg.solve_continuous_are`` with the indefinite
    weight :math:`\mathrm{diag}(-\gamma^2 I, I)`). The bisection halves
    :math:`\log\gamma` until the bracket is narrower than ``tol``. The central
    controller, with :math:`F = -(B_2^T X + D_{12}^T C_1)`,
    :math:`L = -(Y C_2^T + B_1 D_{21}^T)`,
    :math:`Z = (I - \gamma^{-2} Y X)^{-1}`, is

    .. math::

        \dot{\hat x} = \left(A + \gamma^{-2} B_1 B_1^T X + B_2 F
            + Z L (C_2 + \gamma^{-2} D_{21} B_1^T X)\right)\hat x - Z L y,
        \qquad u = F \hat x.

    Examples
    --------
    First-order plant with a closed-form optimum :math:`\gamma = \sqrt 3 - 1`
    (see ``tests/test_robust.py``):

    >>> import control
    >>> P = control.ss(-1.0, [[1.0, 0.0, 1.0]], [[1.0], [0.0], [1.0]],
    ...                [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    >>> d = hinf_design(P, nmeas=1, ncon=1)
    >>> print(f"{d.gamma:.4f}")
    0.7321
    >>> hinf_design(P, nmeas=1, ncon=1, gamma=0.72)
    Traceback (most recent call last):
    ...
    aircraft_ss.robust.GammaNotReachedError: gamma=0.72 cannot be reached: ... the optimum is about 0.732...
    """
    G = _as_generalized(P, nmeas, ncon)
    identifier("name", name)
    tol = positive("tol", tol, "-")
    gamma_max = positive("gamma_max", gamma_max, "closed-loop norm unit")
    s = _standard_form(G)
    bounds = (math.nan, math.nan)
    if gamma is not None:
        gamma = positive("gamma", gamma, "closed-loop norm unit")
        X, Y, why = _hinf_riccati(s, gamma)
        if why is not None:
            lo, hi = _bisect(s, tol, gamma_max)
            raise GammaNotReachedError(f"gamma={gamma:g} cannot be reached: {why}; the optimum "
                                       f"is about {hi:.6g}")
    else:
        lo, hi = _bisect(s, tol, gamma_max)
        gamma = hi
        X, Y, _ = _hinf_riccati(s, gamma)
        bounds = (lo, hi)
    Ak, Bk, Ck = _central(s, gamma, X, Y)
    return _finish(G, s, "hinf", name, Ak, Bk, Ck, X, Y, gamma, bounds, math.nan,
                   {"gamma": gamma, "tol": tol})


def _bisect(s: _Standard, tol: float, gamma_max: float) -> tuple[float, float]:
    """(last infeasible, first feasible) gamma, ``hi / lo - 1 <= tol``."""
    feasible = lambda g: _hinf_riccati(s, g)[2] is None          # noqa: E731
    hi = min(1.0, gamma_max)
    while not feasible(hi):
        if hi >= gamma_max:
            raise GammaNotReachedError(f"no stabilising controller reaches gamma <= "
                                       f"gamma_max={gamma_max:g}: {_hinf_riccati(s, gamma_max)[2]}")
        hi = min(4.0 * hi, gamma_max)
    lo = hi / 4.0
    while feasible(lo):
        hi, lo = lo, lo / 4.0
        if lo < 1e-12:
            return 0.0, hi
    while hi / lo - 1 > tol:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    return lo, hi
