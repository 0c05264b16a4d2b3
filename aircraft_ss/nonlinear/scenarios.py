"""Scenarios of the nonlinear gear: landing, taxi and take-off runs."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .._checks import flag, number, positive
from .._limits import check_samples
from ..exceptions import ModelError
from .groundrun import ground_runs
from .integrators import integrate, resolve_method

if TYPE_CHECKING:
    from .groundrun import GroundRun
    from .plant import GroundPlant

__all__ = ['check_contact', 'airborne_state', 'landing_run', 'taxi_run', 'taxi_runs', 'takeoff_run',
           'runway_inputs', 'taxi_reference']


def airborne_state(plant: GroundPlant, sink_rate: float = 0.0) -> np.ndarray:
    """State at touchdown: gear fully extended, tyres just touching and unloaded.

    Parameters
    ----------
    plant : GroundPlant
    sink_rate : float, optional
        Vertical speed of every body (m/s, positive down); default 0.

    Returns
    -------
    ndarray, shape (2n,)
        Displacements from the ground equilibrium (m, rad) and true rates
        (m/s, rad/s): each strut hangs on its top-out stop carrying its tyre's
        weight, each tyre touches the runway with zero compression, every
        other link at its static length (lift equal to weight carries the
        fuselage, so the occupant loads are as on the ground).
    """
    model = plant.model
    rows, target, hang = [], [], np.zeros(model.n)
    for j, (gear, law) in enumerate(zip(plant.gears, plant.laws)):
        i = model.index(gear.tyre)
        F = -plant.f_gravity[i] / plant.U_s[j, i]
        s_air = (F - law.strut.preload) / law.strut.stop_stiffness
        rows += [plant.U_s[j], plant.U_t[j]]
        target += [law.static_stroke - s_air, law.tyre_deflection]
        hang += F * plant.U_s[j]
    # equilibrium of everything that stays linear (links and beam elements) under gravity,
    # lift equal to weight and the hanging struts, with the gear constraints as multipliers:
    # [K_l  C^T] [x]   [f_static + lift + struts]
    # [C    0  ] [l] = [stroke and tyre targets  ]
    Cmat, target = np.array(rows), np.array(target)
    scale = max(np.abs(plant.K_l).max(), 1.0)
    rhs = plant.f_static + plant.lift_vector + hang
    ncon = Cmat.shape[0]
    kkt = np.block([[plant.K_l / scale, Cmat.T], [Cmat, np.zeros((ncon, ncon))]])
    sol, *_ = np.linalg.lstsq(kkt, np.r_[rhs / scale, target], rcond=None)
    x = sol[:model.n]
    x += np.linalg.lstsq(Cmat, target - Cmat @ x, rcond=None)[0]  # the constraints to round-off
    if (np.abs(Cmat @ x - target).max() > 1e-9 * max(np.abs(target).max(), 1e-3)
            or np.abs(plant.K_l @ x - rhs).max() > 1e-8 * plant.weight):
        raise ModelError(
            f"the {model.variant!r} variant has no attitude that puts every tyre on the runway with "
            "every strut extended (a landing needs the fuselage pitch and roll DOFs, as in the 'full' "
            "variant)")
    return np.r_[x, -number("sink_rate", sink_rate, "m/s") * plant.rise]


def landing_run(plant: GroundPlant, sink_rate, duration=1.5, dt=2.5e-4, method="auto",
                strict=False) -> GroundRun:
    """Touchdown at a sink rate, lift equal to weight, gear extended and tyres unloaded.

    Parameters
    ----------
    plant : GroundPlant
    sink_rate : float
        Vertical speed at touchdown (m/s, positive down), > 0; 1-3 m/s is the
        range of normal to limit landings (3.05 m/s, CS/FAR 25.473).
    duration : float, optional
        Length of the run (s); default 1.5.
    dt : float, optional
        Step (s); default 0.25 ms.
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`); default ``"auto"``, the
        fastest installed (:func:`resolve_method`). ``GroundRun.method``
        says which ran.
    strict : bool, optional
        Raise a ``ValueError`` naming the gear, the quantity and the time
        where the run leaves the gear model (a strut on its bottoming stop,
        a tyre beyond its ``max_deflection``, the load factor beyond the
        plant's ``load_factor_limit``); default False: the run finishes and
        flags it (``GroundRun.exceedances``, its verdicts and headline say
        ``OUT OF MODEL``).

    Returns
    -------
    GroundRun

    Notes
    -----
    Starts from :func:`airborne_state`; the lift stays equal to the weight
    through the run (the usual drop-test idealisation), so the gear ends up
    carrying only the occupant's and its own dynamic loads. No spin-up drag,
    no runway roughness.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> run = landing_run(GroundPlant(paper_model()), 2.0, duration=0.5)
    >>> bool(run.tyre_force.min() >= 0.0)
    True
    """
    vs = positive("sink_rate (positive down)", sink_rate, "m/s")
    strict = flag("strict", strict)
    method, engine = resolve_method(plant, method)
    dt, N = run_steps(plant, duration, dt, method)
    ng = len(plant.model.ground_inputs)
    R = np.zeros((2 * N + 1, 1, ng))
    lift = np.ones((2 * N + 1, 1))
    Y = integrate(plant, airborne_state(plant, vs)[None], dt, R, lift, method=method, engine=engine)
    return ground_runs(plant, f"landing at {vs:g} m/s", np.arange(N + 1) * dt, Y, R[::2], R[::2], lift[::2],
                       method=f"{method} ({engine})", strict=strict)[0]


def run_steps(plant: GroundPlant, duration, dt, method="etdrk4", what="duration") -> tuple[float, int]:
    """The checked step (s) and the number of steps of a run, before anything is allocated.

    Parameters
    ----------
    plant : GroundPlant
    duration : float
        Run length (s), finite and > 0.
    dt : float
        Step (s), finite, > 0 and resolving the plant (:meth:`GroundPlant.check_step`).
    method : str, optional
        Integration method, for the step check.
    what : str, optional
        What sets the duration, for the message (``"duration"``, or the
        take-off's speeds and acceleration).

    Returns
    -------
    dt : float
        The step (s).
    N : int
        Number of steps (-), at least 1.

    Raises
    ------
    ValueError
        If a value is not finite and positive, or the ``2N + 1`` half steps
        exceed :data:`aircraft_ss._limits.MAX_SAMPLES` (the message names the
        duration and the step).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> run_steps(GroundPlant(paper_model()), 1.0, 1e-3)
    (0.001, 1000)
    """
    dt = plant.check_step(dt, method)
    T = positive("duration", duration, "s")
    check_samples(2 * T / dt + 1, "half steps", f"{what} = {T:g} s at dt = {dt:g} s",
                  bytes_per_sample=8.0 * (2 * plant.model.n + len(plant.model.ground_inputs)))
    return dt, max(int(math.ceil(T / dt - 1e-9)), 1)


#: Largest distance the aircraft may travel in a half step, in runway samples:
#: beyond it the half-step heights skip samples of the profile and its bumps.
SAMPLES_PER_HALF_STEP = 2.0


def check_resolution(profiles, speed, dt) -> None:
    """Refuse a run whose half step ``speed dt / 2`` skips runway samples.

    Parameters
    ----------
    profiles : sequence of Profile
        The runways of the run (both tracks).
    speed : float
        Largest ground speed of the run (m/s).
    dt : float
        Step (s).

    Raises
    ------
    ValueError
        If the distance of a half step exceeds :data:`SAMPLES_PER_HALF_STEP`
        times a profile's sampling interval: the heights the integrator takes
        would step over the profile's features (a 5 m bump at 1e6 m/s is
        crossed in a fraction of one step). The message gives the largest step.

    Notes
    -----
    The tyres are point contacts: a real tyre's footprint (about 0.1 to
    0.3 m long) filters shorter features, which this check does not model.
    """
    for p in profiles:
        travel = speed * dt / 2
        if travel > SAMPLES_PER_HALF_STEP * p.spacing:
            raise ValueError(
                f"speed x dt / 2 = {speed:g} m/s x {dt:g} s / 2 = {travel:.3g} m per half step is more "
                f"than {SAMPLES_PER_HALF_STEP:g} samples of the runway {p.name!r} (sampled every "
                f"{p.spacing:g} m): the run would step over its features; use dt <= "
                f"{2 * SAMPLES_PER_HALF_STEP * p.spacing / speed:.3g} s at this speed")


def check_contact(plant: GroundPlant, speed, dt) -> None:
    """Refuse a step that carries a tyre further than its footprint, where the tyre data give it.

    Parameters
    ----------
    plant : GroundPlant
        Its tyres' ``contact_length`` (m, the ``tyre_law`` entry; tyres
        without one are not checked).
    speed : float
        Largest ground speed of the run (m/s).
    dt : float
        Step (s).

    Raises
    ------
    ValueError
        If ``speed x dt`` exceeds a tyre's contact length, naming the gear:
        the tyre then crosses more than its own footprint in one step, and the
        point contact is sampled more coarsely than the tyre feels the runway.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> check_contact(GroundPlant(paper_model()), 20.0, 1e-3)   # no contact lengths: nothing to check
    """
    for gear, law in zip(plant.gears, plant.laws):
        length = law.tyre.contact_length
        if length is not None and speed * dt > length:
            raise ValueError(
                f"gear {gear.name!r}: speed x dt = {speed:g} m/s x {dt:g} s = {speed * dt:.3g} m is more "
                f"than the tyre's contact length {length:.3g} m ({law.tyre.name}): the step crosses "
                f"more than the footprint; use dt <= {length / speed:.3g} s at this speed")


def _profile_rate(p, x):
    """Slope dh/dx (-) of a profile's linear interpolation at distances x (0 outside it)."""
    slope = np.diff(p.height) / p.spacing
    k = np.searchsorted(p.distance, x, side="right") - 1
    inside = (k >= 0) & (k < slope.size)
    return np.where(inside, slope[np.clip(k, 0, slope.size - 1)], 0.0)


def _ground_profiles(plant, profile, tracks):
    from ..excitation.inputs import runway_geometry
    from ..excitation.profiles import Profile

    if isinstance(tracks, bool) or tracks not in (1, 2, 3):
        raise ValueError(f"tracks must be 1 (one profile under every tyre), 2 (a pair of profiles, "
                         f"left and right) or 3 (one line per tyre, in the order of the runway "
                         f"inputs), got {tracks!r}")
    geometry = runway_geometry(plant.model)
    if tracks == 1:
        profiles = [profile]
    else:
        what = "a pair of profiles (left, right)" if tracks == 2 else "one profile per runway input"
        if isinstance(profile, Profile) or not isinstance(profile, (tuple, list)) or len(profile) != tracks:
            raise ValueError(f"tracks={tracks} needs {what}, got {type(profile).__name__}"
                             + (f" of {len(profile)}" if isinstance(profile, (tuple, list)) else ""))
        profiles = list(profile)
    for p in profiles:
        if not isinstance(p, Profile):
            raise ValueError(f"profile must be an aircraft_ss.excitation.profiles.Profile, got {type(p).__name__}")
    return geometry, profiles


def runway_inputs(plant: GroundPlant, profile, distance, speed, tracks=1):
    """Runway heights and rates under each tyre when the leading tyre is at ``distance``.

    Parameters
    ----------
    plant : GroundPlant
    profile : Profile or (Profile, Profile)
        As for :func:`aircraft_ss.excitation.taxi`.
    distance : array_like, shape (T,)
        Distance of the leading tyre from the profile's start (m).
    speed : array_like, shape (T,) or float
        Ground speed (m/s) at those instants.
    tracks : {1, 2, 3}, optional

    Returns
    -------
    R, RD : ndarray, shape (T, n_ground)
        Heights (m) and their time rates (m/s) per ground input (runway
        inputs in the order of ``model.ground_inputs``; others zero).
    """
    geometry, profiles = _ground_profiles(plant, profile, tracks)
    weights = geometry.track_weights(tracks)
    model = plant.model
    s = np.asarray(distance, dtype=float)
    V = np.broadcast_to(np.asarray(speed, dtype=float), s.shape)
    R = np.zeros(s.shape + (len(model.ground_inputs),))
    RD = np.zeros_like(R)
    for i, name in enumerate(geometry.inputs):
        col = model.ground_inputs.index(name)
        for k, p in enumerate(profiles):
            if weights[i, k]:
                x = p.distance[0] + s - geometry.offsets[i]
                R[..., col] += weights[i, k] * p.height_at(x)
                RD[..., col] += weights[i, k] * _profile_rate(p, x) * V
    if not (np.isfinite(R).all() and np.isfinite(RD).all()):
        bad = [p.name for p in profiles if not np.isfinite(p.height).all()]
        raise ValueError(f"runway heights under the tyres are not finite (profile "
                         f"{', '.join(map(repr, bad)) or 'heights'} or speed): every height must "
                         f"be a finite number of metres")
    return R, RD


def taxi_runs(plant: GroundPlant, profiles, speed, duration=None, dt=1e-3, tracks=1,
              engine="auto", method="auto", strict=False) -> list[GroundRun]:
    """Taxi runs at constant speed over several runways at once (one batch).

    Parameters
    ----------
    plant : GroundPlant
        Or a stacked plant (:func:`stack_plants`), one parameter set per profile.
    profiles : sequence of Profile (or of pairs for ``tracks=2``)
        One runway per run.
    speed : float
        Ground speed (m/s), > 0.
    duration : float, optional
        Run length (s); default until the last tyre passes the end of the
        shortest profile.
    dt : float, optional
        Step (s); default 1 ms. For the paper model the strut damping puts
        a real pole at about -2500 1/s: ETDRK4 (and the waveform method on its split)
        integrates it exactly and agrees with a tight ``solve_ivp`` run to
        2e-5 of the strut-load peak at 1 ms on ISO 8608 class C; RK4 at 1 ms
        (``h |lambda| = 2.5``) is stable but agrees only to about 1e-2.
    tracks : {1, 2, 3}, optional
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`integrate`.
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`); default ``"auto"``, the
        fastest installed (:func:`resolve_method`). ``GroundRun.method``
        says which ran.
    strict : bool, optional
        Raise a ``ValueError`` naming the gear, the quantity and the time
        where the run leaves the gear model (a strut on its bottoming stop,
        a tyre beyond its ``max_deflection``, the load factor beyond the
        plant's ``load_factor_limit``); default False: the run finishes and
        flags it (``GroundRun.exceedances``, its verdicts and headline say
        ``OUT OF MODEL``).

    Returns
    -------
    list of GroundRun
        One per profile; each starts at rest at the static equilibrium.
    """
    from ..excitation.inputs import runway_geometry

    V = positive("speed", speed, "m/s")
    strict = flag("strict", strict)
    profiles = list(profiles)
    if not profiles:
        raise ValueError("profiles must hold at least one runway")
    geometry = runway_geometry(plant.model)
    grounds = [_ground_profiles(plant, q, tracks)[1] for q in profiles]
    if duration is None:
        length = min(min(p.length for p in g) for g in grounds)
        duration = (length + geometry.wheelbase) / V
    method, engine = resolve_method(plant, method, engine)
    dt, N = run_steps(plant, duration, dt, method)
    for g in grounds:
        check_resolution(g, V, dt)
    check_contact(plant, V, dt)
    th = np.arange(2 * N + 1) * dt / 2
    RR = [runway_inputs(plant, p, V * th, V, tracks) for p in profiles]
    R = np.stack([r for r, _ in RR], axis=1)
    RD = np.stack([rd for _, rd in RR], axis=1)
    y0 = np.zeros((len(profiles), 2 * plant.model.n))
    Y = integrate(plant, y0, dt, R, method=method, engine=engine)
    return ground_runs(plant, f"taxi at {V:g} m/s", th[::2], Y, R[::2], RD[::2], None,
                       method=f"{method} ({engine})", strict=strict)


def taxi_run(plant: GroundPlant, profile, speed, duration=None, dt=1e-3, tracks=1,
             method="auto", strict=False) -> GroundRun:
    """A nonlinear taxi run at constant speed (see :func:`taxi_runs`).

    Parameters
    ----------
    plant : GroundPlant
    profile : Profile or (Profile, Profile)
        The runway (one profile, or a pair for ``tracks=2``).
    speed : float
        Ground speed (m/s), > 0.
    duration : float, optional
        Run length (s); default until the last tyre passes the profile's end.
    dt : float, optional
        Step (s); default 1 ms.
    tracks : {1, 2, 3}, optional
        Number of runway tracks (-).
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`); default ``"auto"``, the
        fastest installed (:func:`resolve_method`). ``GroundRun.method``
        says which ran.
    strict : bool, optional
        As for :func:`taxi_runs`: raise where the run leaves the gear model;
        default False (flag it in ``GroundRun.exceedances``).

    Returns
    -------
    GroundRun
        Starting at rest at the static equilibrium.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> from aircraft_ss.excitation import profiles as runway
    >>> bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    >>> run = taxi_run(GroundPlant(paper_model()), bump, 20.0)
    >>> print(f"load factor {run.load_factor:.2f}, nose tyre airborne {run.airborne_time[0]:.3f} s")
    load factor 1.69, nose tyre airborne 0.036 s
    """
    strict = flag("strict", strict)
    return taxi_runs(plant, [profile], speed, duration, dt, tracks, method=method, strict=strict)[0]


def takeoff_run(plant: GroundPlant, profile, liftoff_speed, acceleration, start_speed=0.0, dt=1e-3,
                tracks=1, method="auto", strict=False) -> GroundRun:
    """A take-off run: constant acceleration to lift-off, lift growing with the speed squared.

    Parameters
    ----------
    plant : GroundPlant
    profile : Profile or (Profile, Profile)
        The runway (flat at its last height beyond its end).
    liftoff_speed : float
        Speed at lift-off (m/s), > ``start_speed``; there the lift equals the weight.
    acceleration : float
        Longitudinal acceleration (m/s^2), > 0.
    start_speed : float, optional
        Speed at the start (m/s), >= 0; default 0 (from rest).
    dt : float, optional
        Step (s); default 1 ms.
    tracks : {1, 2, 3}, optional
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`); default ``"auto"``, the
        fastest installed (:func:`resolve_method`). ``GroundRun.method``
        says which ran.
    strict : bool, optional
        As for :func:`taxi_runs`: raise where the run leaves the gear model;
        default False (flag it in ``GroundRun.exceedances``).

    Returns
    -------
    GroundRun
        From the start (static equilibrium, at rest) to lift-off, with lift
        ``W (V / V_lo)^2``.

    Raises
    ------
    ValueError
        If ``liftoff_speed`` is not above ``start_speed``, or a value is not positive.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> from aircraft_ss.excitation import profiles as runway
    >>> flat = runway.step(0.0, 0.0, total_length=10.0)
    >>> run = takeoff_run(GroundPlant(paper_model()), flat, 10.0, 5.0)
    >>> print(f"{run.time[-1]:.1f} s, last tyre load {run.tyre_force[:, -1].sum() / run.weight:.3f} W")
    2.0 s, last tyre load 0.016 W
    """
    V0 = number("start_speed", start_speed, "m/s")
    if V0 < 0:
        raise ValueError(f"start_speed must be >= 0 m/s, got {start_speed!r}")
    Vlo = positive("liftoff_speed", liftoff_speed, "m/s")
    if not Vlo > V0:
        raise ValueError(f"liftoff_speed = {Vlo:g} m/s must exceed start_speed = {V0:g} m/s")
    a = positive("acceleration", acceleration, "m/s^2")
    strict = flag("strict", strict)
    method, engine = resolve_method(plant, method)
    T = (Vlo - V0) / a
    dt, N = run_steps(plant, T, dt, method, what=f"the time from {V0:g} to {Vlo:g} m/s at acceleration = {a:g} m/s^2")
    check_resolution(_ground_profiles(plant, profile, tracks)[1], Vlo, dt)
    check_contact(plant, Vlo, dt)
    th = np.minimum(np.arange(2 * N + 1) * dt / 2, T)
    V = V0 + a * th
    R, RD = runway_inputs(plant, profile, V0 * th + a * th ** 2 / 2, V, tracks)
    lift = (V / Vlo) ** 2
    Y = integrate(plant, np.zeros((1, 2 * plant.model.n)), dt, R[:, None], lift[:, None], method=method,
                  engine=engine)
    kind = f"take-off {V0:g} to {Vlo:g} m/s at {a:g} m/s^2"
    return ground_runs(plant, kind, th[::2], Y, R[::2, None], RD[::2, None], lift[::2, None],
                       method=f"{method} ({engine})", strict=strict)[0]


def taxi_reference(plant: GroundPlant, profile, speed, t, tracks=1, rtol=1e-8, atol=1e-12) -> np.ndarray:
    """A taxi run by ``scipy.integrate.solve_ivp`` (RK45), the reference for :func:`rk4`.

    Parameters
    ----------
    plant : GroundPlant
    profile : Profile or (Profile, Profile)
    speed : float
        Ground speed (m/s).
    t : array_like
        Output times (s), from 0.
    tracks : {1, 2, 3}, optional
    rtol, atol : float, optional
        Tolerances of ``solve_ivp`` (-, and m or m/s).

    Returns
    -------
    ndarray, shape (len(t), 2n)
        Displacements (m, rad) and true rates (m/s, rad/s).
    """
    import scipy.integrate

    V = positive("speed", speed, "m/s")
    t = np.asarray(t, dtype=float)

    def rhs(time, y):
        r, rd = runway_inputs(plant, profile, np.array([V * time]), V, tracks)
        xdd, _ = plant.accelerations(y, r[0], rd[0])
        return np.r_[y[plant.model.n:], xdd]

    sol = scipy.integrate.solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * plant.model.n), method="RK45",
                                    t_eval=t, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y.T
