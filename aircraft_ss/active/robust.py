"""The active gear's generalized plant and its H2 and H-infinity designs."""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import control
import numpy as np
import scipy.linalg

from .._checks import identifier, positive, suggest
from .._deprecation import legacy_keyword
from ..algorithms.synthesis import (
    GammaNotReachedError,
    GeneralizedPlant,
    RankConditionError,
    abcd,
    as_generalized,
    balance,
    bisect_gamma,
    care,
    central_controller,
    h2_norm,
    hinf_norm,
    hinf_riccati,
    standard_form,
)
from ..comfort.weightings import weighting_sections
from ..excitation.inputs import pade_delay, runway_geometry
from ..excitation.profiles import ISO8608_BAND, ISO8608_N0
from ..model.statespace import output_groups
from ..results import Result
from .designs import UnstableDesignError, closed_loop_design
from .implementation import Actuator, Rolloff, design_actuator
from .plant import ActivePlant, _higher_cuts, active_plant, design_plant, sensor_kind
from .runs import roughness_level
from .weights import weight_terms

if TYPE_CHECKING:
    from ..algorithms.synthesis import StandardForm

__all__ = ['RobustDesign', 'DEFAULT_PERFORMANCE', 'generalized_plant', 'h2_design', 'hinf_design']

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
    return noise[sensor_kind(name, floors)]


def _performance_terms(plant, weights, occupant=None):
    """(z name, plant output, weight, weighted-by-Wk) for every weighted signal."""
    terms = weight_terms(plant, weights, defaults=DEFAULT_PERFORMANCE, occupant=occupant,
                         iso_roles=("seat", "head"))
    if not terms:
        raise ValueError("weights: give at least one weighted signal")
    return [(f"z_{t.key}" if t.iso else f"z_{t.signal}", t.signal, t.weight, bool(t.iso))
            for t in terms]


def generalized_plant(model, weights=None, *, speed: float = 10.0,
                      roughness_class: float | str = "C", pade_order: int = 10,
                      sensors: str | Sequence[str] = "realistic", acc_noise: float = 1e-3,
                      rate_noise: float = 1e-4, stroke_noise: float = 1e-5,
                      name: str = "P", occupant: str | None = None, actuator="auto",
                      rolloff=None, delay: float = 0.0, delay_order: int = 2,
                      load=None, band="auto", **legacy) -> GeneralizedPlant:
    r"""The generalized plant of the active gear: runway and sensor noise to weighted outputs.

    Parameters
    ----------
    model : Model or ActivePlant
        The model with actuators, or its :func:`aircraft_ss.active.active_plant`
        (whose sensors are then used unless ``sensors`` is given).
    weights : mapping or sequence of str, optional
        The performance outputs: per named signal, the inverse of the size
        that counts as one unit (:mod:`aircraft_ss.active.weights`, the
        convention of every design); default :data:`DEFAULT_PERFORMANCE`. A
        sequence of names takes the default weight of each (1 for a plain
        output). Names: ``"seat"``, ``"head"`` (seat or head acceleration
        through the ISO 2631-1 ``Wk`` weighting, s^2/m), ``"bounce"``
        (s^2/m), ``"pitch"``, ``"roll"`` (s^2/rad), ``"stroke"`` (every gear
        stroke, 1/m), ``"tyre"`` (every tyre deflection, 1/m), ``"force"``
        (every actuator force, 1/N), or any output or actuator of the active
        plant (1/its unit). Only the signals named are weighted.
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
    actuator : "auto", None or aircraft_ss.active.implementation.Actuator, optional
        The actuator between each command and its gear force (bandwidth,
        force and rate limits as weights). None: none (the command is the
        force). ``"auto"`` (default): none, but :func:`h2_design` and
        :func:`hinf_design` rebuild the plant with the default Actuator (the
        10 ms lag of the nonlinear closed loop) when their design without it
        is unstable with that lag or on the full plant
        (:func:`aircraft_ss.active.designs.with_actuator_choice`; a beam
        fuselage's lightly damped modes), and then with the default Rolloff
        too if that is not stable either; ``parameters["actuator_auto"]``
        then True.
    rolloff : aircraft_ss.active.implementation.Rolloff, optional
        A weight rising with frequency on each command (the control
        sensitivity must roll off above its corner); default none.
    delay : float, optional
        Computation delay of the controller (s), >= 0, by a Pade approximant
        of order ``delay_order`` on each command; default 0. For a controller
        run at ``fs`` with one sample of delay, ``1.5 / fs`` (the sample and
        the zero-order hold's half sample).
    delay_order : int, optional
        Order of that Pade approximant, 1-6; default 2. See
        :func:`aircraft_ss.active.implementation.with_implementation`.
    load : aircraft_ss.active.implementation.Load, optional
        A slowly varying force at each gear (extra disturbances ``"d_<u>"``),
        which makes the design keep the struts' static stiffness; default none.
    band : "auto", float or None, optional
        The plant the generalized plant is built on
        (:func:`aircraft_ss.active.plant.design_plant`): by default a plant
        with modes above 80 Hz (a beam fuselage's element modes) has those
        the ride band does not need residualised, the cut and the error
        stated in ``parameters`` (``design_band_hz``, ``design_error``,
        ``design_reduction``); a rigid model is used as it is. A float
        residualises the modes above it (Hz); None keeps the full plant.
        ``plant`` stays the full active plant: the designs of
        :func:`h2_design` and :func:`hinf_design` are closed around it.
    **legacy
        ``performance=``, the deprecated name of ``weights`` (same form).

    Returns
    -------
    GeneralizedPlant
        Inputs ``w = ["w_runway", "n_<sensor>", ...]`` (unit white noise, see
        Notes) and ``u = ["u_n", "u_l", "u_r"]`` (N); outputs ``z``
        (``"z_seat"``, ``"z_stroke_n"``, ..., ``"z_u_n"``, ...; weighted,
        dimensionless) and ``y`` (the sensors, named as the plant outputs, SI);
        states: the plant's, the runway filter's ``"runway"`` (m), the Pade
        states ``"r_delay0_<i>"``, the weighting filters' ``"<key>_wk<i>"``.
        ``parameters["performance"]`` holds each ``z``'s weight and
        ``parameters["iso_weighting"]`` whether it passes ISO 2631-1 ``Wk``.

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
    ``weights={"seat": 1}`` alone it is the square of the seat's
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
    ValueError: weights: unknown signal 'pilot_comfort' -- weight a role (seat, head, ...
    """
    weights = legacy_keyword(legacy, "generalized_plant", "performance", "weights", weights)
    if legacy:
        raise TypeError(f"generalized_plant: unexpected keyword(s) {', '.join(legacy)}"
                        f"{suggest(next(iter(legacy)), ['weights', 'speed', 'roughness_class'])}")
    actuator = design_actuator(actuator)
    given = dict(weights=weights, speed=speed, roughness_class=roughness_class,
                 pade_order=pade_order, sensors=sensors, acc_noise=acc_noise, rate_noise=rate_noise,
                 stroke_noise=stroke_noise, name=name, occupant=occupant, actuator=actuator,
                 rolloff=rolloff, delay=delay, delay_order=delay_order, load=load)
    if isinstance(model, ActivePlant):
        plant = model if sensors == "realistic" else active_plant(model.model, sensors)
    else:
        plant = active_plant(model, sensors)
    speed = positive("speed", speed, "m/s")
    gd0 = roughness_level(roughness_class)
    if isinstance(pade_order, bool) or not isinstance(pade_order, (int, np.integer)) \
            or not 1 <= pade_order <= 10:
        raise ValueError(f"pade_order: must be an integer from 1 to 10, got {pade_order!r}")
    noise = {}
    for arg, value, unit in (("acc_noise", acc_noise, "m/s^2/sqrt(Hz)"),
                             ("rate_noise", rate_noise, "m/s/sqrt(Hz)"),
                             ("stroke_noise", stroke_noise, "m/sqrt(Hz)")):
        noise[arg.split("_")[0]] = positive(arg, value, unit)
    terms = _performance_terms(plant, weights, occupant)
    _, red = design_plant(plant, band)

    sysp = plant.system if red is None else red.system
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
        Td = balance(Ad)                              # companion form: balance it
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
    wk = [(t, _series_ss(weighting_sections("Wk"), t[0][2:])) for t in terms if t[3]]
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
    params = {"performance": {t[0]: t[2] for t in terms},
              "iso_weighting": {t[0]: "Wk (ISO 2631-1)" if t[3] else "none" for t in terms},
              "speed": speed, "roughness": gd0,
              "pade_order": int(pade_order), "acc_noise": noise["acc"],
              "rate_noise": noise["rate"], "stroke_noise": noise["stroke"],
              "shaping_pole": a, "runway_intensity": q}
    params.update(actuator_choice=actuator,
                  design_rebuild=functools.partial(generalized_plant, model, **given))
    if red is not None:
        params.update(design_band_hz=red.f_max, design_error=red.judged_error, design_reduction=red,
                      design_search=isinstance(band, str))
    G = GeneralizedPlant(system, tuple(w_names), tuple(plant.controls), tuple(z_names),
                         tuple(plant.sensors), plant, params)
    if isinstance(actuator, Actuator) or rolloff is not None or delay or load is not None:
        from .implementation import with_implementation

        G = with_implementation(G, actuator if isinstance(actuator, Actuator) else None, rolloff,
                                delay, delay_order, load)
    return G


# ---------------------------------------------------------------------------
# designs


@dataclass(frozen=True, eq=False)
class RobustDesign(Result):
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

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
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
        red = self.generalized_plant.parameters.get("design_reduction")
        if red is not None:
            lines.append(f"  designed on the plant with {red.text()}; "
                         + ("closed around the full plant: "
                            + ("stable" if self.design is None or self.design.stable else "UNSTABLE")))
        return "\n".join(lines)


def _controller(s: StandardForm, Ak, Bk, Ck, G: GeneralizedPlant, name: str) -> control.StateSpace:
    """Undo the loop shift (D22), the scalings and the balancing; name the signals."""
    Ak = Ak - Bk @ s.D22 @ Ck
    Bk = Bk @ s.Sy
    Ck = s.Su @ Ck
    Tk = balance(Ak)                         # xhat_s = Tk xhat_b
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
    Ak, Bk, Ck, _ = abcd(K)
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
        design = closed_loop_design(
            name, kind, G.plant, K, -np.asarray(K.C), argument="P",
            parameters={k: v for k, v in params.items() if isinstance(v, (int, float))},
            reduction=params.get("design_reduction"),
            actuator=a if isinstance(a := params.get("actuator_choice"), Actuator) else None)
    return RobustDesign(name, kind, K, G, cl, gamma, bounds, h2_norm(cl), hinf_norm(cl),
                        h2_ric, X, Y, design, params)


def _searched(G: GeneralizedPlant, make, kind: str, name: str, screen=None) -> RobustDesign:
    """``make(G)``, or on a residualised design plant the first that is stable on the full plant.

    :func:`aircraft_ss.active.designs.search_design_plants` for the generalized plant: the
    design on ``G``, else on ``G`` rebuilt keeping one more mode at a time, then on the full plant.
    ``screen(G)`` (raising where it fails) is tried first on each (the H2 design before an
    H-infinity bisection: a tenth of its cost)."""
    red = G.parameters.get("design_reduction")
    if red is None or not G.parameters.get("design_search") or G.plant is None:
        return _with_actuator(G, make)
    tries, fallback = [], None
    for cut in [red.f_max] + _higher_cuts(G.plant, red):
        Gc = G if cut == red.f_max else G.parameters["design_rebuild"](band=cut)
        where = ("the full plant" if cut is None else
                 f"the plant residualised above {Gc.parameters['design_band_hz']:.4g} Hz")

        def attempt(Gc, cut=cut):
            if screen is not None and cut is not None:
                screen(Gc)
            return make(Gc)

        try:
            d = _with_actuator(Gc, attempt)
        except (ValueError, np.linalg.LinAlgError) as exc:
            tries.append(f"on {where}: {' '.join(str(exc).split())[:160]}")
            continue
        if d.design is not None and d.design.parameters.get("default_actuator_unstable"):
            fallback = fallback or d              # stable, but not with the actuator: look on
            tries.append(f"on {where}: stable, but unstable with the default actuator")
            continue
        d.parameters["design_tries"] = len(tries) + 1
        if d.design is not None:
            d.design.parameters["design_tries"] = len(tries) + 1
        return d
    if fallback is not None:
        fallback.parameters["design_tries"] = fallback.design.parameters["design_tries"] = len(tries)
        return fallback
    raise UnstableDesignError(
        f"{kind} design {name!r}: no design plant gives a closed loop stable on the full plant (the "
        f"residualised modes are destabilised by the controller, or the Riccati equations on the full "
        f"plant fail): " + "; ".join(tries))


def _with_actuator(G: GeneralizedPlant, make) -> RobustDesign:
    """``make(G)``; for ``actuator="auto"``, on ``G`` rebuilt with the default Actuator where that is unstable.

    The rule of :func:`aircraft_ss.active.designs.with_actuator_choice`: the
    design without an actuator when its loop is stable on the full plant both
    as it is and with the default actuator's lag, else the design on ``G``
    rebuilt with that actuator (same cut) when its loop is stable, else with
    that actuator and the default :class:`~aircraft_ss.active.implementation.Rolloff`
    (a beam model's element modes above the roll-off's corner: without it the
    H-infinity Riccati equations of the full beam plant may have no
    stabilising solution)."""
    from .designs import _keeps_ideal

    if G.parameters.get("actuator_choice") != "auto" or G.plant is None:
        return make(G)
    try:
        d, failed = make(G), None
    except RankConditionError:
        raise                                     # the weights' fault: no actuator hides it
    except (ValueError, np.linalg.LinAlgError) as exc:
        d, failed = None, exc
    if d is not None and (d.design is None or _keeps_ideal(d.design)):
        return d
    band = G.parameters.get("design_band_hz")
    for extra in ({}, {"rolloff": Rolloff()}):
        try:
            da = make(G.parameters["design_rebuild"](band=band, actuator=Actuator(), **extra))
        except (ValueError, np.linalg.LinAlgError):
            continue
        if da.design is not None and da.design.stable:
            da.parameters["actuator_auto"] = True
            da.design.parameters["actuator_auto"] = True
            return da
    if d is None:
        raise failed
    if d.design is not None:
        d.design.parameters["default_actuator_unstable"] = True
    return d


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

    On a generalized plant that :func:`generalized_plant` built on a
    residualised plant (``band="auto"`` on a model with modes above 80 Hz),
    the design whose loop around the full active plant is unstable is
    rebuilt keeping one more mode at a time, then on the full plant, and the
    first stable one is returned (``parameters["design_tries"]``;
    :func:`aircraft_ss.active.designs.search_design_plants`). The same holds
    for :func:`hinf_design`, each level screened by the H2 design first.

    Examples
    --------
    >>> import control
    >>> P = control.ss(-1.0, [[1.0, 0.0, 1.0]], [[1.0], [0.0], [1.0]],
    ...                [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    >>> d = h2_design(P, nmeas=1, ncon=1)
    >>> print(f"{d.h2_norm:.6f} {d.h2_riccati_norm:.6f}")
    0.696621 0.696621
    """
    G = as_generalized(P, nmeas, ncon)
    identifier("name", name)
    return _searched(G, lambda G: _h2(G, name), "h2", name)


def _h2(G: GeneralizedPlant, name: str) -> RobustDesign:
    """:func:`h2_design` on one generalized plant."""
    s = standard_form(G)
    X = care(s.A, s.B2, s.C1.T @ s.C1, np.eye(s.B2.shape[1]), s.C1.T @ s.D12)
    Y = care(s.A.T, s.C2.T, s.B1 @ s.B1.T, np.eye(s.C2.shape[0]), s.B1 @ s.D21.T)
    if X is None or Y is None:
        raise np.linalg.LinAlgError(f"h2 design {name!r}: the "
                                    f"{'state-feedback' if X is None else 'filter'} Riccati "
                                    "equation has no stabilising solution (numerical failure)")
    F = -(s.B2.T @ X + s.D12.T @ s.C1)
    L = -(Y @ s.C2.T + s.B1 @ s.D21.T)
    Ak = s.A + s.B2 @ F + L @ s.C2
    ric = math.sqrt(max(np.trace(s.B1.T @ X @ s.B1) + np.trace(F @ Y @ F.T), 0.0))
    return _finish(G, s, "h2", name, Ak, -L, F, X, Y, math.nan, (math.nan, math.nan), ric, {})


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
    aircraft_ss.algorithms.synthesis.GammaNotReachedError: gamma=0.72 cannot be reached: ...
    """
    G = as_generalized(P, nmeas, ncon)
    identifier("name", name)
    tol = positive("tol", tol, "-")
    gamma_max = positive("gamma_max", gamma_max, "closed-loop norm unit")
    if gamma is not None:
        gamma = positive("gamma", gamma, "closed-loop norm unit")
    return _searched(G, lambda G: _hinf(G, gamma, tol, gamma_max, name), "hinf", name,
                     screen=lambda G: _h2(G, name))


def _hinf(G: GeneralizedPlant, gamma, tol: float, gamma_max: float, name: str) -> RobustDesign:
    """:func:`hinf_design` on one generalized plant."""
    s = standard_form(G)
    bounds = (math.nan, math.nan)
    if gamma is not None:
        X, Y, why = hinf_riccati(s, gamma)
        if why is not None:
            lo, hi = bisect_gamma(s, tol, gamma_max)
            raise GammaNotReachedError(f"gamma={gamma:g} cannot be reached: {why}; the optimum "
                                       f"is about {hi:.6g}")
    else:
        lo, hi = bisect_gamma(s, tol, gamma_max)
        gamma = hi
        X, Y, _ = hinf_riccati(s, gamma)
        bounds = (lo, hi)
    Ak, Bk, Ck = central_controller(s, gamma, X, Y)
    return _finish(G, s, "hinf", name, Ak, Bk, Ck, X, Y, gamma, bounds, math.nan,
                   {"gamma": gamma, "tol": tol})
