"""Time integrators of the nonlinear ground plant: RK4, ETDRK4 and the waveform method."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .plant import GroundPlant

__all__ = ['integrate', 'rk4', 'rate_function', 'remainder_function', 'etd_matrices',
           'check_inputs', 'check_finite', 'resolve_method', 'METHODS']


def rate_function(plant: GroundPlant, R, RD, lift=None, U=None):
    """The rate of the integrators' states ``[x, w]``, with ``w = x' - F r``, along a run.

    Parameters
    ----------
    plant : GroundPlant
    R : ndarray, shape (2N + 1, B, n_ground)
        Runway heights (m) at the half steps.
    RD : ndarray, shape (N, B, n_ground)
        Runway rates (m/s) over each step (their secants).
    lift : ndarray, shape (2N + 1, B), optional
        Lift over weight (-) at the half steps.
    U : ndarray, shape (2N + 1, B, n_act), optional
        Actuator forces (N) at the half steps.

    Returns
    -------
    callable
        ``rate(Y, i, k)``: for states ``Y`` (B, 2n) at half step ``i`` of
        step ``k``, their rates (B, 2n): m/s and rad/s, then m/s^2 and
        rad/s^2. In contact the runway rate cancels from ``w'``, so its jumps
        (a piecewise-linear runway) do not spoil the order of a method.
    """
    n = plant.model.n
    g = len(plant.laws)
    ng = R.shape[-1]
    Ux = np.vstack([plant.U_s, plant.U_t]).T  # (n, 2g)
    A_x, A_v = plant._A[:, :n].T.copy(), plant._A[:, n:].T.copy()
    Bs, Bt = plant._Bf[:, :g].T.copy(), plant._Bf[:, g:].T.copy()
    GT = np.hstack([plant.G_s.T, plant.G_t.T])  # (n_ground, 2g)
    FT = plant.F.T.copy()
    ArT, AdT = plant._Ar[:, :ng].T.copy(), plant._Ar[:, ng:].T.copy()
    s_eq = np.atleast_2d(plant.s_eq)
    eq = np.concatenate([s_eq, np.broadcast_to(plant.d_eq, s_eq.shape)], axis=-1)
    strut, tyre = plant.strut_forces, plant.tyre_forces
    ext = np.broadcast_to(plant._c0, R.shape[:2] + (n,))
    if lift is not None:
        ext = ext + np.asarray(lift, dtype=float)[..., None] * plant._eL
    if U is not None:
        ext = ext + U @ plant._Bu.T
    has_r = plant._has_r

    def rate(Y, i, k):
        X, W = Y[:, :n], Y[:, n:]
        r, rd = R[i], RD[k]
        V = W + r @ FT
        d = eq - (X @ Ux - r @ GT)
        dv = rd @ GT - V @ Ux
        a = (X @ A_x + V @ A_v + strut(d[:, :g], dv[:, :g]) @ Bs + tyre(d[:, g:], dv[:, g:]) @ Bt
             + ext[i] - rd @ FT)
        if has_r:
            a = a + r @ ArT + rd @ AdT
        return np.concatenate([V, a], axis=-1)

    return rate


def remainder_function(plant: GroundPlant, R, RD, lift=None, U=None):
    """What the gear laws, the lift and the actuators add to the linearised plant, along a run.

    Parameters
    ----------
    plant : GroundPlant
    R : ndarray, shape (2N + 1, B, n_ground)
        Runway heights (m) at the half steps.
    RD : ndarray, shape (N, B, n_ground)
        Runway rates (m/s) over each step.
    lift : ndarray, shape (2N + 1, B), optional
        Lift over weight (-) at the half steps.
    U : ndarray, shape (2N + 1, B, n_act), optional
        Actuator forces (N) at the half steps.

    Returns
    -------
    callable
        ``remainder(Y, i, k)`` -> (..., B, 2 n_gears + 1 + n_act), for states
        ``Y`` (..., B, 2n) at half steps ``i`` of steps ``k`` (integers, or
        integer arrays of the leading shape): each strut's and
        each tyre's force less its linearisation at the static equilibrium
        (N), the lift over weight (-) and the actuator forces (N). With
        :func:`etd_matrices`, ``rate(Y) = J Y + J_r r + J_d rd + BN
        remainder(Y)`` for :func:`rate_function`'s ``rate``.
    """
    n = plant.model.n
    g = len(plant.laws)
    na = len(plant.model.actuators)
    Ux = np.vstack([plant.U_s, plant.U_t]).T
    GT = np.hstack([plant.G_s.T, plant.G_t.T])
    FT = plant.F.T.copy()
    s_eq = np.atleast_2d(plant.s_eq)
    eq = np.concatenate([s_eq, np.broadcast_to(plant.d_eq, s_eq.shape)], axis=-1)
    F0, Kq, Cq = _gear_linearisation(plant)
    strut, tyre = plant.strut_forces, plant.tyre_forces
    L = np.zeros(R.shape[:2]) if lift is None else np.broadcast_to(np.asarray(lift, dtype=float), R.shape[:2])
    Uh = np.zeros(R.shape[:2] + (na,)) if U is None else U
    extra = np.concatenate([L[..., None], Uh], axis=-1)

    flat = not getattr(plant, "stacked", 0)  # many steps at once: one 2-D product each (speed)

    def remainder(Y, i, k):
        lead = Y.shape[:-1]
        if flat and len(lead) > 1:
            r, rd = R[i].reshape(-1, R.shape[-1]), RD[k].reshape(-1, RD.shape[-1])
            Yf = Y.reshape(-1, Y.shape[-1])
            return _remainder(Yf, r, rd, extra[i].reshape(-1, extra.shape[-1])).reshape(lead + (-1,))
        return _remainder(Y, R[i], RD[k], np.broadcast_to(extra[i], lead + extra.shape[-1:]))

    def _remainder(Y, r, rd, ex):
        X, V = Y[..., :n], Y[..., n:] + r @ FT
        q = eq - (X @ Ux - r @ GT)  # strokes and tyre compressions
        qd = rd @ GT - V @ Ux
        F = np.concatenate([strut(q[..., :g], qd[..., :g]), tyre(q[..., g:], qd[..., g:])], axis=-1)
        return np.concatenate([F - (F0 + Kq * (q - eq) + Cq * qd), ex], axis=-1)

    return remainder


def _gear_linearisation(plant: GroundPlant):
    """Static forces, stiffnesses and dampings of the gear laws at the equilibrium, (S, 2g) each."""
    s_eq = np.atleast_2d(plant.s_eq)
    d_eq = np.broadcast_to(plant.d_eq, s_eq.shape)
    z, e = np.zeros_like(s_eq), 1e-7
    laws = ((plant.strut_forces, s_eq), (plant.tyre_forces, d_eq))
    F0 = np.concatenate([f(q, z) for f, q in laws], axis=-1)
    Kq = np.concatenate([(f(q + e, z) - f(q - e, z)) / (2 * e) for f, q in laws], axis=-1)
    Cq = np.concatenate([(f(q, z + e) - f(q, z - e)) / (2 * e) for f, q in laws], axis=-1)
    return F0, Kq, Cq


def etd_matrices(plant: GroundPlant):
    """The linear part of the ground plant, as :mod:`aircraft_ss.algorithms.expint` steps it (cached).

    Parameters
    ----------
    plant : GroundPlant
        A plant, or a stacked one (one linear part per parameter set).

    Returns
    -------
    J : ndarray, shape (S, 2n, 2n)
        Jacobian (1/s) of :func:`rate_function`'s rate at the static
        equilibrium, for ``S`` parameter sets (1 unless stacked).
    Jr, Jd : ndarray, shape (S, 2n, n_ground)
        Its runway-height (1/s per m) and runway-rate inputs.
    BN : ndarray, shape (2n, 2 n_gears + 1 + n_act)
        How :func:`remainder_function`'s entries enter the rates.
    """
    cached = plant.__dict__.get("_etd")
    if cached is not None:
        return cached
    from ..algorithms.expint import jacobians

    n, g = plant.model.n, len(plant.laws)
    ng = plant.F.shape[1]
    BN = np.zeros((2 * n, 2 * g + 1 + len(plant.model.actuators)))
    BN[n:] = np.hstack([plant._Bf, plant._eL[:, None], plant._Bu])
    S = getattr(plant, "stacked", 0) or 1

    def linear(Y, r, rd):  # rate less the remainder: affine, so central differences are exact
        R, RD = r[None], rd[None]
        return rate_function(plant, R, RD)(Y, 0, 0) - remainder_function(plant, R, RD)(Y, 0, 0) @ BN.T

    out = (*jacobians(linear, 2 * n, ng, batch=S), BN)
    plant.__dict__["_etd"] = out
    return out


#: Integration methods of :func:`integrate`.
METHODS = ("etdrk4", "rk4", "waveform")


def resolve_method(plant: GroundPlant, method="auto", engine="auto") -> tuple[str, str]:
    """The integration method and engine a run takes, ``"auto"`` resolved.

    Parameters
    ----------
    plant : GroundPlant
        One parameter set, or a stacked plant (:func:`~aircraft_ss.nonlinear.plant.stack_plants`).
    method : {"auto", "etdrk4", "rk4", "waveform"}, optional
        ``"auto"`` (default): the fastest that meets 1e-4 of every peak
        with what is installed: ETDRK4 by its compiled kernel where numba is
        installed (the ``[fast]`` extra) and the plant holds one parameter
        set; otherwise the waveform method on numpy (about ten times faster
        than ETDRK4 on numpy; its windows that do not converge are stepped
        by ETDRK4), and ETDRK4 on numpy for a stacked plant (the waveform
        method runs one parameter set).
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`integrate`; ``"numpy"`` rules the compiled kernel out.

    Returns
    -------
    method : str
        One of :data:`METHODS`.
    engine : str
        ``"numpy"`` or ``"numba"``.

    Raises
    ------
    ValueError
        For an unknown method or engine.

    Examples
    --------
    >>> from aircraft_ss.model import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> resolve_method(GroundPlant(paper_model()), engine="numpy")
    ('waveform', 'numpy')
    >>> resolve_method(GroundPlant(paper_model()), "rk4", engine="numpy")
    ('rk4', 'numpy')
    """
    if method != "auto" and method not in METHODS:
        raise ValueError(f"method must be 'auto' or one of {', '.join(map(repr, METHODS))}, "
                         f"got {method!r}")
    if engine not in ("auto", "numpy", "numba"):
        raise ValueError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    stacked = bool(getattr(plant, "stacked", 0))
    if method == "auto":
        if engine == "numba":
            return "etdrk4", "numba"
        if engine == "auto" and not stacked:
            from ._kernels import compiled

            if compiled("etdrk4") is not None:
                return "etdrk4", "numba"
        return ("etdrk4" if stacked else "waveform"), "numpy"
    if engine == "auto":
        if method == "waveform" or stacked:
            return method, "numpy"
        from ._kernels import compiled

        return method, ("numba" if compiled(method) is not None else "numpy")
    return method, engine


def integrate(plant: GroundPlant, y0, dt, R, lift=None, U=None, method="etdrk4", engine="auto"):
    """Integrate a stack of runs at a fixed step, vectorised over runs.

    Parameters
    ----------
    plant : GroundPlant
    y0 : ndarray, shape (B, 2n)
        Initial displacements (m, rad) and true rates (m/s, rad/s) of ``B`` runs.
    dt : float
        Step (s); checked against the stiffest mode the method leaves to
        explicit steps (:meth:`GroundPlant.check_step`).
    R : ndarray, shape (2N + 1, B, n_ground)
        Runway heights (m) at the half steps ``k dt / 2``. Within each step
        the runway rate is taken as the step's secant ``(r(t + dt) - r(t)) /
        dt``, exact for a runway linear over the step.
    lift : ndarray, shape (2N + 1, B), optional
        Lift over weight (-) at the half steps; default none.
    U : ndarray, shape (2N + 1, B, n_act), optional
        Actuator forces (N) at the half steps; default none.
    method : {"etdrk4", "rk4", "waveform", "auto"}, optional
        ``"auto"``: as :func:`resolve_method` chooses.
        ``"etdrk4"`` (default): fourth-order exponential time differencing
        (Cox and Matthews, 2002) about the static equilibrium; the linear
        part of the plant (its stiff strut-damping poles included) and the
        runway forcing, linear between half steps, are integrated exactly,
        the nonlinear remainder of the gear laws to fourth order.
        ``"rk4"``: the classical Runge-Kutta method, whose step the plant's
        fastest linear pole limits. ``"waveform"``: the split of ETDRK4,
        with the remainder iterated over windows of 2000 steps to the fixed
        point of a fourth-order exponential quadrature, each sweep
        vectorised over the window (numpy only, one parameter set; about
        ten times faster than ETDRK4 on numpy for a taxi run, agreeing with
        it to about 1e-5 of the peaks). Windows whose sweeps stop
        converging (a touchdown, a stop engaging) are halved down to 64
        steps and then stepped by ETDRK4.
    engine : {"auto", "numpy", "numba"}, optional
        ``"numpy"``: vectorised over the runs; ``"numba"``: a compiled
        kernel of ETDRK4 or RK4 (needs the optional numba, the ``[fast]``
        extra); ``"auto"`` (default): numba where installed, else numpy.
        Both give the same result to rounding.

    Returns
    -------
    ndarray, shape (N + 1, B, 2n)
        States at the steps ``k dt``.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> plant = GroundPlant(paper_model())
    >>> R = np.full((6001, 1, 3), 0.01)        # every tyre on a 1 cm step at t = 0
    >>> Y = integrate(plant, np.zeros((1, 22)), 1e-3, R)
    >>> print(Y.shape, f"fuselage up {Y[-1, 0, 3] * 1e3:.1f} mm after 3 s")
    (3001, 1, 22) fuselage up 10.1 mm after 3 s
    """
    if method == "auto":
        method, engine = resolve_method(plant, method, engine)
    dt = plant.check_step(dt, method=method)
    y0, R, lift, U = check_inputs(plant, y0, R, lift, U)
    nh = R.shape[0]
    N = (nh - 1) // 2
    if engine not in ("auto", "numpy", "numba"):
        raise ValueError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    stacked = getattr(plant, "stacked", 0)
    if stacked and stacked != y0.shape[0]:
        raise ValueError(f"the stacked plant holds {stacked} parameter sets, the batch {y0.shape[0]} runs")
    if engine == "numba" and stacked:
        raise ValueError("engine='numba' runs one parameter set; use engine='numpy' for stacked plants")
    if method == "waveform" and (stacked or engine == "numba"):
        raise ValueError("method='waveform' runs one parameter set with the numpy engine")
    kernel = None
    if engine != "numpy" and not stacked and method != "waveform":
        from ._kernels import compiled

        kernel = compiled(method)
        if kernel is None and engine == "numba":
            raise ImportError("engine='numba' needs numba (pip install 'aircraft_ss[fast]')")
    RD = (R[2::2] - R[:-2:2]) / dt  # (N, B, n_ground): secant rate of each step
    if kernel is not None:
        return check_finite(_compiled_run(kernel, method, plant, y0, dt, R, RD, lift, U), dt)
    with np.errstate(over="ignore", invalid="ignore"):      # a diverging run is named below
        return check_finite(_integrate_numpy(plant, y0, dt, R, RD, lift, U, method, N), dt)


def _integrate_numpy(plant, y0, dt, R, RD, lift, U, method, N):
    n = plant.model.n
    FT = plant.F.T
    Y0 = np.concatenate([y0[:, :n], y0[:, n:] - R[0] @ FT], axis=-1)
    if method == "etdrk4":
        Y = _stepper(plant, dt).run(remainder_function(plant, R, RD, lift, U), Y0, R, RD, N)
    elif method == "waveform":  # run by run: each converges on its own windows
        wave = _stepper(plant, dt, method)
        L = None if lift is None else np.broadcast_to(np.asarray(lift, dtype=float), R.shape[:2])
        Y = np.concatenate([wave.run(remainder_function(
            plant, R[:, b:b + 1], RD[:, b:b + 1], None if L is None else L[:, b:b + 1],
            None if U is None else U[:, b:b + 1]), Y0[b:b + 1], R[:, b:b + 1], RD[:, b:b + 1], N)
            for b in range(Y0.shape[0])], axis=1)
    else:
        Y = np.empty((N + 1,) + y0.shape)
        Y[0] = Yk = Y0
        h2, h6 = dt / 2, dt / 6
        rate = rate_function(plant, R, RD, lift, U)
        for k in range(N):
            i = 2 * k
            k1 = rate(Yk, i, k)
            k2 = rate(Yk + h2 * k1, i + 1, k)
            k3 = rate(Yk + h2 * k2, i + 1, k)
            k4 = rate(Yk + dt * k3, i + 2, k)
            Y[k + 1] = Yk = Yk + h6 * (k1 + 2 * (k2 + k3) + k4)
    Y[:, :, n:] += R[::2] @ FT  # true rates
    return Y


def check_inputs(plant: GroundPlant, y0, R, lift=None, U=None):
    """``y0``, ``R``, ``lift`` and ``U`` of :func:`integrate` as float arrays, shapes and values checked.

    Parameters
    ----------
    plant : GroundPlant
    y0 : array_like, shape (B, 2n) or (2n,)
        Initial states (m, rad; m/s, rad/s).
    R : array_like, shape (2N + 1, B, n_ground)
        Runway heights (m) at the half steps.
    lift : array_like, shape (2N + 1, B) or (2N + 1, 1), optional
        Lift over weight (-).
    U : array_like, shape (2N + 1, B, n_act), optional
        Actuator forces (N).

    Returns
    -------
    y0, R, lift, U : ndarray or None

    Raises
    ------
    ValueError
        Naming the argument, the shape it has and the shape it needs, or the
        first entry that is not finite.
    """
    n = plant.model.n
    ng, na = len(plant.model.ground_inputs), len(plant.model.actuators)

    def array(name, value, unit):
        try:
            a = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be an array of numbers ({unit}), got "
                             f"{type(value).__name__}") from None
        bad = np.argwhere(~np.isfinite(a))
        if bad.size:
            raise ValueError(f"{name}{[int(i) for i in bad[0]]} = {a[tuple(bad[0])]} is not finite ({unit})")
        return a

    y0 = np.atleast_2d(array("y0", y0, "m, rad, m/s, rad/s"))
    if y0.ndim != 2 or y0.shape[1] != 2 * n:
        raise ValueError(f"y0 must have shape (B, {2 * n}) (displacements then rates of the "
                         f"{n} DOFs), got {y0.shape}")
    B = y0.shape[0]
    R = array("R", R, "m")
    if R.ndim != 3 or R.shape[0] % 2 != 1 or R.shape[1] not in (1, B) or R.shape[2] != ng:
        raise ValueError(f"R must have shape (2N + 1, {B}, {ng}) (half steps, runs, ground inputs "
                         f"{', '.join(plant.model.ground_inputs)}), got {R.shape}")
    nh = R.shape[0]
    if lift is not None:
        lift = array("lift", lift, "-")
        if lift.ndim != 2 or lift.shape[0] != nh or lift.shape[1] not in (1, B):
            raise ValueError(f"lift must have shape ({nh}, {B}) (half steps, runs), like R's first "
                             f"two axes, got {lift.shape}")
    if U is not None:
        U = array("U", U, "N")
        if U.ndim != 3 or U.shape[0] != nh or U.shape[1] not in (1, B) or U.shape[2] != na:
            raise ValueError(f"U must have shape ({nh}, {B}, {na}) (half steps, runs, actuators "
                             f"{', '.join(plant.model.actuators) or 'none'}), got {U.shape}")
    return y0, R, lift, U


def check_finite(Y: np.ndarray, dt: float) -> np.ndarray:
    """``Y``, or a ``FloatingPointError`` naming the first step and run where a state is not finite.

    Parameters
    ----------
    Y : ndarray, shape (N + 1, B, 2n)
        States at the steps.
    dt : float
        The step (s).

    Returns
    -------
    ndarray
        ``Y``, unchanged.
    """
    finite = np.isfinite(Y).all(axis=2)
    if not finite.all():
        k, b = (int(i) for i in np.argwhere(~finite)[0])
        raise FloatingPointError(
            f"the run diverged: the states of run {b} are not finite from t = {k * dt:.6g} s "
            f"(step {k}); the input drives the gear far beyond its laws (a runway feature or "
            f"sink rate outside what a landing gear survives), or the step is too coarse")
    return Y


def _stepper(plant: GroundPlant, dt, method="etdrk4", matrices=None, keep=None):
    """The ETDRK4 (or waveform) stepper at step ``dt``, kept on the plant.

    Of the plant's own linearisation (:func:`etd_matrices`), cached per method and step; or of
    other ``matrices`` ``(J, Jr, Jd, BN)`` (a closed loop), cached by their digest, the ``keep``
    most recently used kept."""
    from ..algorithms.expint import ETDRK4, Waveform

    if matrices is None:
        cache, key = plant.__dict__.setdefault("_steppers", {}), (method, dt)
    else:
        import hashlib

        digest = hashlib.sha256(b"".join(np.ascontiguousarray(a).tobytes() + str(a.shape).encode()
                                         for a in matrices)).hexdigest()
        cache, key = plant.__dict__.setdefault("_loop_steppers", {}), (method, float(dt), digest)
    if key in cache:
        cache[key] = cache.pop(key)            # the most recently used last
        return cache[key]
    while keep is not None and len(cache) >= keep:
        cache.pop(next(iter(cache)))           # the least recently used first
    J, Jr, Jd, BN = etd_matrices(plant) if matrices is None else matrices
    cache[key] = (Waveform if method == "waveform" else ETDRK4)(J, Jr, Jd, dt, BN)
    return cache[key]


def rk4(plant: GroundPlant, y0, dt, R, lift=None, U=None, engine="auto"):
    """:func:`integrate` by the classical fixed-step RK4 (``method="rk4"``).

    Parameters
    ----------
    plant : GroundPlant
    y0 : ndarray, shape (B, 2n)
        Initial displacements (m, rad) and true rates (m/s, rad/s).
    dt : float
        Step (s); RK4 needs ``dt |lambda|_max <= 2.7`` for the plant's
        fastest pole.
    R : ndarray, shape (2N + 1, B, n_ground)
        Runway heights (m) at the half steps.
    lift : ndarray, shape (2N + 1, B), optional
        Lift over weight (-).
    U : ndarray, shape (2N + 1, B, n_act), optional
        Actuator forces (N).
    engine : {"auto", "numpy", "numba"}, optional

    Returns
    -------
    ndarray, shape (N + 1, B, 2n)
        States at the steps ``k dt``.
    """
    return integrate(plant, y0, dt, R, lift, U, method="rk4", engine=engine)


def _compiled_run(kernel, method, plant, y0, dt, R, RD, lift, U):
    """:func:`integrate` by the compiled kernels of :mod:`aircraft_ss.nonlinear._kernels`."""
    n = plant.model.n
    N = (R.shape[0] - 1) // 2
    B = y0.shape[0]
    g = len(plant.laws)
    R = np.ascontiguousarray(np.broadcast_to(R, (R.shape[0], B, R.shape[2])), dtype=float)
    RD = np.ascontiguousarray(np.broadcast_to(RD, (RD.shape[0], B, RD.shape[2])), dtype=float)
    LIFT = np.zeros(R.shape[:2]) if lift is None else np.ascontiguousarray(
        np.broadcast_to(np.asarray(lift, dtype=float), R.shape[:2]))
    na = len(plant.model.actuators) if U is not None else 0
    U = np.zeros(R.shape[:2] + (0,)) if U is None else np.ascontiguousarray(
        np.broadcast_to(np.asarray(U, dtype=float), R.shape[:2] + (na,)))
    out = np.empty((N + 1, B, 2 * n))
    out[0] = y0
    X0 = np.ascontiguousarray(y0[:, :n])
    W0 = np.ascontiguousarray(y0[:, n:] - R[0] @ plant.F.T)
    if method == "etdrk4":
        from ._kernels import fused_matrices

        st = _stepper(plant, dt)
        Pw, Pwr, Pwrd, off, G = _gear_projections(plant, 2 * n)
        if lift is None and na == 0:   # without lift and actuator forces their entries drop out
            st, EX = _Columns(st, 2 * g), np.zeros(R.shape[:2] + (0,))
        else:
            EX = np.concatenate([LIFT[..., None], U if na else np.zeros(R.shape[:2] + (len(
                plant.model.actuators),))], axis=-1)
        out[0] = np.concatenate([X0, W0], axis=-1)
        kernel(out[0], R, RD, EX, fused_matrices(st, Pw, Pwr, Pwrd), off, G, np.zeros((2 * g, 0)),
               0.0, out)
        out[:, :, n:] += R[::2] @ plant.F.T  # true rates
        return out
    p = plant._p
    Bu = plant._Bu if na else np.zeros((n, 0))
    P = tuple(np.ascontiguousarray(a, dtype=float) for a in (
        plant._A[:, :n], plant._A[:, n:], plant.U_s, plant.U_t, plant.G_s, plant.G_t,
        plant._Bf[:, :g], plant._Bf[:, g:], plant.F, plant._Ar, Bu, plant._c0, plant._eL,
        plant.s_eq, plant.d_eq, p["area"], p["gas_volume"], p["polytropic"],
        p["inflation_pressure"] * p["area"], 101_325.0 * p["area"], 0.01 * p["gas_volume"],
        p["c_linear"], p["c_quad_compression"], p["c_quad_rebound"], p["friction"],
        p["friction_velocity"], p["stroke"], p["stop_stiffness"], p["stop_damping"],
        plant._kt, plant._ct, plant._donset))
    kernel(X0, W0, float(dt), R, RD, LIFT, U, out, P)
    return out


class _Columns:
    """ETDRK4 step matrices with the remainder's entries cut to the first ``p``."""

    def __init__(self, st, p):
        for name in ("E", "E2", "Ha", "Hb", "Hc"):
            setattr(self, name, getattr(st, name))
        for name in ("Q", "f1", "f2", "f3"):
            setattr(self, name, getattr(st, name)[:p])


def _gear_projections(plant: GroundPlant, mz):
    """The gear kinematics as linear maps of the integrators' states, and the gear parameters.

    Parameters
    ----------
    plant : GroundPlant
        One parameter set.
    mz : int
        Number of states (``2n``, or more for a closed loop whose first ``2n``
        states are the plant's ``[x, w]``).

    Returns
    -------
    Pw : ndarray, shape (mz, 4 n_gears)
        Strokes (m), stroke rates (m/s), tyre compressions (m) and their
        rates (m/s) from the states, less ``off``.
    Pwr, Pwrd : ndarray, shape (n_ground, 4 n_gears)
        Their runway-height (m/m) and runway-rate (s/s) parts.
    off : ndarray, shape (4 n_gears,)
        Their values at the static equilibrium (m, m/s).
    G : ndarray, shape (25, n_gears)
        The gear laws' parameters and linearisations, rows as
        :data:`aircraft_ss.nonlinear._kernels.GEAR_ROWS`.
    """
    n, g = plant.model.n, len(plant.laws)
    ng = plant.F.shape[1]
    Us, Ut, Gs, Gt = plant.U_s, plant.U_t, plant.G_s, plant.G_t
    Pw = np.zeros((mz, 4 * g))
    Pwr = np.zeros((ng, 4 * g))
    Pwrd = np.zeros((ng, 4 * g))
    for j, (U_, G_) in enumerate(((Us, Gs), (Ut, Gt))):
        c = 2 * j * g
        Pw[:n, c:c + g] = -U_.T                 # displacement
        Pwr[:, c:c + g] = G_.T
        Pw[n:2 * n, c + g:c + 2 * g] = -U_.T    # rate: w + F r
        Pwr[:, c + g:c + 2 * g] = -(U_ @ plant.F).T
        Pwrd[:, c + g:c + 2 * g] = G_.T
    s_eq = np.asarray(plant.s_eq, dtype=float).reshape(-1)
    d_eq = np.broadcast_to(np.asarray(plant.d_eq, dtype=float).reshape(-1), s_eq.shape)
    off = np.concatenate([s_eq, np.zeros(g), d_eq, np.zeros(g)])
    p = plant._p
    F0, Kq, Cq = (a[0] for a in _gear_linearisation(plant))
    G = np.array([s_eq, d_eq, p["area"], p["gas_volume"], p["polytropic"],
                  p["inflation_pressure"] * p["area"], 101_325.0 * p["area"], 0.01 * p["gas_volume"],
                  p["c_linear"], p["c_quad_compression"], p["c_quad_rebound"], p["friction"],
                  p["friction_velocity"], p["stroke"], p["stop_stiffness"], p["stop_damping"],
                  plant._kt, plant._ct, plant._donset,
                  F0[:g], Kq[:g], Cq[:g], F0[g:], Kq[g:], Cq[g:]], dtype=float)
    return Pw, Pwr, Pwrd, off, np.ascontiguousarray(G)
