"""The nonlinear ground plant: oleo-pneumatic gears, tyres that lift off, gravity and lift.

The linear model ``M x'' + C x' + K x = K_r r + C_r r' + B_u u`` is split
into its gear struts and tyres (the links of ``model.topology.gears``) and
the rest. The rest stays linear; each strut becomes an
:class:`~aircraft_ss.gear.OleoStrut` and each tyre a
:class:`~aircraft_ss.gear.Tyre` (see :mod:`aircraft_ss.gear`)::

    M x'' = -K_l x - C_l x' + K_rl r + C_rl r' + B_u u + f_0
            + sum_gears (U_s^T F_s(s, s') + U_t^T F_t(d, d')) + lift(t) e_L

``x`` is measured from the static equilibrium on the ground, as in the
linear model. ``f_0`` is gravity plus the static loads of the linear links,
from the static deflection under gravity ``K x_g = -g M t`` (``t`` the
rigid lift of every body by 1 m); a strut's static load ``W_s`` sets its
static stroke ``s_eq`` and a tyre's its static deflection ``d_eq``, so
``x = 0`` balances exactly. Strut stroke and tyre compression are
``s = s_eq - (U_s x - G_s r)`` and ``d = d_eq - (U_t x - G_t r)``.
The lift ``e_L`` acts on the fuselage DOFs with the resultant and moments
of the whole weight (per unit of lift over weight).

By default every strut is calibrated (:func:`aircraft_ss.gear.calibrate_oleo`)
so that its small-signal stiffness and damping at the static load are the
linear model's: linearised at ``x = 0`` the plant *is* ``to_statespace()``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg

from ._checks import number, positive
from .description import ModelError
from .gear import G, OleoStrut, Tyre, calibrate_oleo
from .model import Model
from .statespace import output_groups, state_names

__all__ = ["GroundPlant", "GearLaw", "GroundRun", "ground_plant", "integrate", "rk4", "rate_function",
           "remainder_function", "etd_matrices", "airborne_state", "landing",
           "taxi", "taxi_runs", "takeoff", "runway_inputs", "PILOT_LIMIT", "taxi_reference",
           "monte_carlo", "MonteCarloResult", "LinearComparison", "compare_bumps", "compare_landings",
           "stack_plants", "ground_runs"]

#: RK4 is stable for h |lambda| below about 2.78 on the real axis, 2.83 on the imaginary.
RK4_LIMIT = 2.7


@dataclass(frozen=True)
class GearLaw:
    """The nonlinear laws of one gear and its static state.

    Attributes
    ----------
    name : str
        Gear name (its role in ``model.topology``).
    strut : OleoStrut
    tyre : Tyre
    static_load : float
        Strut load at the static equilibrium (N).
    tyre_load : float
        Tyre load at the static equilibrium (N).
    static_stroke : float
        Strut stroke at the static equilibrium (m).
    tyre_deflection : float
        Tyre compression at the static equilibrium (m).
    """

    name: str
    strut: OleoStrut
    tyre: Tyre
    static_load: float
    tyre_load: float
    static_stroke: float
    tyre_deflection: float


class GroundPlant:
    """A model on its gears: the nonlinear plant of :mod:`aircraft_ss.nonlinear`.

    Parameters
    ----------
    model : Model
        A model with gears and a fuselage (``"full"``, ``"vertical"`` or
        ``"aircraft"`` variants).
    struts : mapping, optional
        Per gear name, an :class:`~aircraft_ss.gear.OleoStrut` or a dict of
        :func:`~aircraft_ss.gear.calibrate_oleo` keywords. A gear not named
        takes the ``oleo`` table of its ``[gears.<name>]`` entry in the model
        description (and its tyre the ``tyre_law`` table), or, without one,
        is calibrated with the defaults.
    gravity : float, optional
        Gravity (m/s^2); default standard gravity.

    Attributes
    ----------
    laws : tuple of GearLaw
        Per gear, in the order of ``model.topology.gears``.
    weight : float
        Total weight (N).

    Raises
    ------
    ModelError
        For a model without gears or fuselage, an unknown gear name, or a
        strut that the static load bottoms out or leaves topped out.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> plant = GroundPlant(paper_model())
    >>> for law in plant.laws:
    ...     print(f"{law.name:6s} {law.static_load / 1e3:6.1f} kN  stroke {law.static_stroke:.3f} m")
    nose     43.8 kN  stroke 0.183 m
    left     86.3 kN  stroke 0.594 m
    right    86.3 kN  stroke 0.594 m
    """

    def __init__(self, model: Model, struts=None, gravity: float = G):
        self.model = model
        topo = model.topology
        self.gears = topo.gears
        if not self.gears:
            raise ModelError(f"the {model.variant!r} variant has no gears")
        if not topo.fuselage:
            raise ModelError(f"the {model.variant!r} variant has no fuselage")
        struts = dict(struts or {})
        unknown = set(struts) - {g.name for g in self.gears}
        if unknown:
            raise ModelError(f"struts: no gear {sorted(unknown)[0]!r}; the model has "
                             f"{', '.join(g.name for g in self.gears)}")
        self.gravity = positive("gravity", gravity, "m/s^2")
        n = model.n
        links = model.description.links
        par = model.parameters
        kc = {lk.name: (par[lk.k_parameter], par[lk.c_parameter]) for lk in links}
        runway = [i for i, g in enumerate(model.ground_inputs) if g in {ge.ground for ge in self.gears}]
        # rigid lift, gravity, static deflection and link loads
        self.rise = np.linalg.solve(model.K, model.K_r[:, runway].sum(axis=1))
        self.f_gravity = -self.gravity * model.M @ self.rise
        self.weight = float(-self.rise @ self.f_gravity)
        x_g = np.linalg.solve(model.K, self.f_gravity)
        loads = {lk.name: -kc[lk.name][0] * float(model.U[j] @ x_g) for j, lk in enumerate(links)}
        nonlinear = {g.strut for g in self.gears} | {g.tyre_link for g in self.gears}
        self.f_static = self.f_gravity.copy()
        self.K_l, self.C_l = model.K.copy(), model.C.copy()
        self.K_rl, self.C_rl = model.K_r.copy(), model.C_r.copy()
        for j, lk in enumerate(links):
            u, g = model.U[j], model.G[j]
            if lk.name in nonlinear:
                k, c = kc[lk.name]
                self.K_l -= k * np.outer(u, u)
                self.C_l -= c * np.outer(u, u)
                self.K_rl -= k * np.outer(u, g)
                self.C_rl -= c * np.outer(u, g)
            else:
                self.f_static += u * loads[lk.name]
        laws = []
        for gear in self.gears:
            ks, cs = kc[gear.strut]
            name = f"gears.{gear.name}.oleo"
            if gear.name in struts:
                spec = struts[gear.name]
            elif gear.oleo is not None:  # the law of the description's [gears.<name>] oleo table
                spec = dict(gear.oleo)
                name = f"{model.description.source}: {name}"
                if "area" in spec:
                    spec = OleoStrut(name=name, **spec)
            else:
                spec = {}
            W = loads[gear.strut]
            if isinstance(spec, OleoStrut):
                strut = spec
            elif isinstance(spec, dict):
                strut = calibrate_oleo(W, ks, cs, name=name, **spec)
            else:
                raise ModelError(f"struts[{gear.name!r}] must be an OleoStrut or a dict of calibrate_oleo "
                                 f"keywords, got {type(spec).__name__}")
            kt, ct = kc[gear.tyre_link]
            tyre_name = f"gears.{gear.name}.tyre"
            if gear.tyre_law is not None:
                tyre_name = f"{model.description.source}: gears.{gear.name}.tyre_law"
            tyre = Tyre(kt, ct, name=tyre_name, **dict(gear.tyre_law or {}))
            d_eq = loads[gear.tyre_link] / kt
            if d_eq <= tyre.damping_onset:
                raise ModelError(f"{tyre.name}: static deflection {d_eq:.4g} m is within the damping "
                                 f"onset {tyre.damping_onset:.4g} m")
            laws.append(GearLaw(gear.name, strut, tyre, W, loads[gear.tyre_link], strut.static_stroke(W), d_eq))
        self.laws = tuple(laws)
        js = [model.links.index(g.strut) for g in self.gears]
        jt = [model.links.index(g.tyre_link) for g in self.gears]
        self.U_s, self.G_s = model.U[js], model.G[js]
        self.U_t, self.G_t = model.U[jt], model.G[jt]
        self.Minv = scipy.linalg.solve(model.M, np.eye(n), assume_a="pos")
        self.F = self.Minv @ model.C_r  # v = x' - F r (the linear plant's state)
        self.lift_vector = self._lift_vector()
        self._arrays()

    # -- set-up ---------------------------------------------------------------
    def _lift_vector(self) -> np.ndarray:
        """Lift per unit of lift/weight, on the fuselage DOFs, with the weight's resultant and moments."""
        model = self.model
        K_free = model.K - sum(self.laws[i].tyre.stiffness * np.outer(u, u) for i, u in enumerate(self.U_t))
        w, v = np.linalg.eigh(K_free / np.outer(np.sqrt(np.diag(model.M)), np.sqrt(np.diag(model.M))))
        R = v[:, w < 1e-9 * w.max()] / np.sqrt(np.diag(model.M))[:, None]
        fus = [model.index(d) for d in model.topology.fuselage.values() if d]
        target = -R.T @ self.f_gravity
        sol, *_ = np.linalg.lstsq(R[fus].T, target, rcond=None)
        if not np.allclose(R[fus].T @ sol, target, rtol=1e-9, atol=1e-9 * self.weight):
            raise ModelError("the lift cannot balance the weight on the fuselage DOFs")
        e = np.zeros(model.n)
        e[fus] = sol
        return e

    def _arrays(self):
        laws = self.laws
        self._p = {k: np.array([getattr(l.strut, k) for l in laws]) for k in (
            "area", "inflation_pressure", "gas_volume", "stroke", "c_linear", "c_quad_compression",
            "c_quad_rebound", "polytropic", "friction", "friction_velocity", "stop_stiffness",
            "stop_damping")}
        self._kt = np.array([l.tyre.stiffness for l in laws])
        self._ct = np.array([l.tyre.damping for l in laws])
        self._donset = 1.0 / np.array([l.tyre.damping_onset for l in laws])
        self.s_eq = np.array([l.static_stroke for l in laws])
        self.d_eq = np.array([l.tyre_deflection for l in laws])
        Z = np.zeros_like(self.U_s)
        self._Q = np.vstack([np.hstack([self.U_s, Z]), np.hstack([Z, self.U_s]),
                             np.hstack([self.U_t, Z]), np.hstack([Z, self.U_t])])  # (4g, 2n)
        Zg = np.zeros_like(self.G_s)
        self._Qr = np.vstack([np.hstack([self.G_s, Zg]), np.hstack([Zg, self.G_s]),
                              np.hstack([self.G_t, Zg]), np.hstack([Zg, self.G_t])])  # (4g, 2ng)
        self._A = self.Minv @ np.hstack([-self.K_l, -self.C_l])  # (n, 2n)
        self._Ar = self.Minv @ np.hstack([self.K_rl, self.C_rl])  # (n, 2ng)
        self._Bf = self.Minv @ np.vstack([self.U_s, self.U_t]).T  # (n, 2g)
        self._Bu = self.Minv @ self.model.B_u
        self._c0 = self.Minv @ self.f_static
        self._eL = self.Minv @ self.lift_vector
        self._has_r = bool(np.any(self._Ar))
        self._strut = self._strut_law()

    # -- laws, vectorised over gears -----------------------------------------
    def strut_forces(self, s, v):
        """Strut forces (N) of every gear at strokes ``s`` and rates ``v`` (..., n_gears), m and m/s.

        Parameters
        ----------
        s : ndarray, shape (..., n_gears)
            Strut strokes (m): 0 at full extension, positive in compression.
        v : ndarray, shape (..., n_gears)
            Stroke rates (m/s), positive in compression.

        Returns
        -------
        ndarray, shape (..., n_gears)
            Strut forces (N, positive in compression).
        """
        return self._strut(s, v)

    def _strut_law(self):
        """The vectorised strut law as a closure over the parameter arrays (speed)."""
        p = self._p
        A, V0, n = p["area"], p["gas_volume"], p["polytropic"]
        P0A, PaA, Vmin = p["inflation_pressure"] * A, 101_325.0 * A, 0.01 * V0
        cl, cqc, cqr = p["c_linear"], p["c_quad_compression"], p["c_quad_rebound"]
        Ff, vf, L = p["friction"], p["friction_velocity"], p["stroke"]
        ks, cs = p["stop_stiffness"], p["stop_damping"]
        stop_damped = bool(np.any(cs))

        dcq = cqc - cqr
        Pa_total = PaA

        def law(s, v):
            vol = np.maximum(V0 - A * np.maximum(s, 0.0), Vmin)
            f = P0A * (V0 / vol) ** n
            f -= Pa_total
            f += (cl + (cqr + dcq * (v > 0)) * np.abs(v)) * v
            f += Ff * np.tanh(v / vf)
            f += ks * (np.minimum(s, 0.0) + np.maximum(s - L, 0.0))
            if stop_damped:
                over = np.minimum(s, 0.0) + np.maximum(s - L, 0.0)
                f += cs * v * (over != 0)
            return f

        return law

    def tyre_forces(self, d, v):
        """Tyre forces (N, >= 0) at compressions ``d`` and rates ``v`` (..., n_gears), m and m/s.

        Parameters
        ----------
        d : ndarray, shape (..., n_gears)
            Tyre compressions (m), positive in contact.
        v : ndarray, shape (..., n_gears)
            Compression rates (m/s), positive in compression.

        Returns
        -------
        ndarray, shape (..., n_gears)
            Tyre forces (N), zero off the ground and never pulling.
        """
        w = np.minimum(np.maximum(d * self._donset, 0.0), 1.0)
        return np.maximum(self._kt * d + self._ct * w * v, 0.0) * (d > 0)

    def accelerations(self, y, r, rd, u=None, lift=0.0):
        """Accelerations and gear states of states ``y = [x, x']`` (true rates), batched.

        Parameters
        ----------
        y : ndarray, shape (..., 2n)
            Displacements from the static equilibrium (m, rad) and their true
            rates (m/s, rad/s).
        r, rd : ndarray, shape (..., n_ground)
            Runway heights (m) and their rates (m/s).
        u : ndarray, shape (..., n_act), optional
            Actuator forces (N).
        lift : float or ndarray, shape (...)
            Lift over weight (-).

        Returns
        -------
        xdd : ndarray, shape (..., n)
            Accelerations (m/s^2, rad/s^2) about the static equilibrium.
        q : tuple of ndarray, each (..., n_gears)
            Strut stroke (m), stroke rate (m/s), tyre compression (m), its
            rate (m/s), strut force (N), tyre force (N).
        """
        g = len(self.laws)
        q = y @ self._Q.T
        rr = np.concatenate([r, rd], axis=-1)
        q = q - rr @ self._Qr.T
        s = self.s_eq - q[..., :g]
        sd = -q[..., g:2 * g]
        d = self.d_eq - q[..., 2 * g:3 * g]
        dd = -q[..., 3 * g:]
        Fs = self.strut_forces(s, sd)
        Ft = self.tyre_forces(d, dd)
        xdd = y @ self._A.T + np.concatenate([Fs, Ft], axis=-1) @ self._Bf.T + self._c0
        if self._has_r:
            xdd = xdd + rr @ self._Ar.T
        if u is not None:
            xdd = xdd + u @ self._Bu.T
        if lift is not None:
            xdd = xdd + np.multiply.outer(np.asarray(lift, dtype=float), self._eL)
        return xdd, (s, sd, d, dd, Fs, Ft)

    # -- python-control -------------------------------------------------------
    @property
    def rate_inputs(self) -> list[str]:
        """Names of the runway-rate inputs ``"<r>_dot"`` (m/s) of :meth:`iosystem`."""
        return [f"{r}_dot" for r in self.model.ground_inputs]

    def extra_outputs(self) -> list[str]:
        """Names of the outputs beyond ``to_statespace()``'s: forces (N), strokes (m), flags (-)."""
        names = [g.name for g in self.gears]
        return ([f"strut_force_{n}" for n in names] + [f"tyre_force_{n}" for n in names]
                + [f"oleo_stroke_{n}" for n in names] + [f"wow_{n}" for n in names])

    def iosystem(self, name=None) -> control.NonlinearIOSystem:
        """The plant as a python-control ``NonlinearIOSystem``.

        Parameters
        ----------
        name : str, optional
            System name (default ``"<model>_<variant>_ground"``).

        Returns
        -------
        control.NonlinearIOSystem
            States, inputs and outputs named as ``model.to_statespace()``'s,
            with the states ``"<dof>_dot"`` holding ``x' - M^-1 C_r r`` as
            there; the inputs end with the runway rates ``"<r>_dot"`` (m/s),
            needed only while a tyre is off the ground (in contact they
            cancel exactly, as in the linear plant); the outputs end with
            :meth:`extra_outputs`: strut and tyre forces (N), absolute strut
            strokes (m) and a weight-on-wheels flag per tyre (1 on the
            ground, 0 airborne). Linearised at zero state and input it equals
            ``model.to_statespace()`` (the rate inputs get zero columns).
        """
        model = self.model
        n = model.n
        ng = len(model.ground_inputs)
        na = len(model.actuators)
        lin = model.to_statespace()
        groups = output_groups(model)
        out_lin = lin.output_labels
        idx_kin = [out_lin.index(o) for o in groups["displacement"] + groups["velocity"]
                   + groups["stroke"] + groups["tyre"]]
        kin_names = [out_lin[i] for i in idx_kin]
        C_kin, D_kin = lin.C[idx_kin], lin.D[idx_kin]
        acc_dofs = [model.index(o[:-len("_ddot")]) for o in groups["acceleration"]]
        from .statespace import floor_points
        P = np.array([model.point_vector(p) for p in floor_points(model)]).reshape(-1, n)
        order = [out_lin.index(o) for o in kin_names + groups["acceleration"] + groups["floor"]]
        perm = np.argsort(order)
        F = self.F

        def _eval(x, uvec):
            x = np.asarray(x, dtype=float)
            uvec = np.asarray(uvec, dtype=float)
            r, ua, rd = uvec[:ng], uvec[ng:ng + na], uvec[ng + na:]
            y = np.r_[x[:n], x[n:] + F @ r]
            xdd, q = self.accelerations(y, r, rd, ua)
            return xdd, q, r, rd

        def updfcn(t, x, uvec, params):
            xdd, _, _, rd = _eval(x, uvec)
            return np.r_[x[n:] + F @ uvec[:ng], xdd - F @ rd]

        def outfcn(t, x, uvec, params):
            xdd, q, _, _ = _eval(x, uvec)
            s, _, d, _, Fs, Ft = q
            kin = C_kin @ x + D_kin @ uvec[:ng + na]
            ordered = np.r_[kin, xdd[acc_dofs], P @ xdd][perm]
            return np.r_[ordered, Fs, Ft, s, (d > 0).astype(float)]

        return control.NonlinearIOSystem(
            updfcn, outfcn, states=state_names(model.dofs),
            inputs=list(model.ground_inputs) + list(model.actuators) + self.rate_inputs,
            outputs=list(out_lin) + self.extra_outputs(),
            name=name or f"{model.description.name}_{model.variant}_ground")

    # -- step size --------------------------------------------------------------
    def stiffest_rate(self, method="rk4") -> float:
        """Largest ``|lambda|`` (1/s) that an explicit step of ``method`` must resolve.

        Parameters
        ----------
        method : {"rk4", "etdrk4", "waveform"}, optional
            ``"rk4"``: the larger of the linear plant's fastest eigenvalue
            magnitude and that of the plant with every stop engaged (strut
            stiffness raised by the stop stiffness). ``"etdrk4"`` integrates
            the linear plant exactly, so only what the gear laws add to it
            counts: the natural frequency of the stop and tyre stiffnesses on
            the masses (a stop engaging, a tyre leaving the ground).

        Returns
        -------
        float
            Rate (1/s).
        """
        n = self.model.n
        stops = np.atleast_2d(self._p["stop_stiffness"]).max(axis=0)  # stiffest of stacked sets
        dK = sum(k * np.outer(u, u) for k, u in zip(stops, self.U_s))
        if method in ("etdrk4", "waveform"):
            dK = dK + sum(k * np.outer(u, u) for k, u in zip(self._kt, self.U_t))
            w = scipy.linalg.eigh(dK, self.model.M, eigvals_only=True)
            return float(np.sqrt(max(w.max(), 0.0)))
        if method != "rk4":
            raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}, got {method!r}")
        lam = np.abs(np.linalg.eigvals(self.model.to_statespace().A)).max()
        K = self.model.K + dK
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-self.Minv @ K, -self.Minv @ self.model.C]])
        return float(max(lam, np.abs(np.linalg.eigvals(A)).max()))

    def check_step(self, dt, method="rk4") -> float:
        """The step ``dt`` (s) if ``method`` resolves the stiffest mode it steps explicitly.

        Parameters
        ----------
        dt : float
            Step (s), > 0.
        method : {"rk4", "etdrk4", "waveform"}, optional
            See :meth:`stiffest_rate`.

        Returns
        -------
        float
            ``dt`` (s), checked.

        Raises
        ------
        ValueError
            If ``dt * |lambda|_max`` exceeds the RK4 stability limit (2.7); the
            message gives the largest usable step.
        """
        dt = positive("dt", dt, "s")
        lam = self.stiffest_rate(method)
        if dt * lam > RK4_LIMIT:
            what = "stiffest mode" if method == "rk4" else "stiffest mode of the gear laws (stops, tyres)"
            raise ValueError(
                f"dt = {dt:g} s is too coarse for the {what} (|lambda| = {lam:.4g} 1/s, "
                f"dt |lambda| = {dt * lam:.3g} > {RK4_LIMIT:g}, the {method} stability limit); "
                f"use dt <= {RK4_LIMIT / lam:.3g} s")
        return dt

    def __getstate__(self):
        state = dict(self.__dict__)
        state.pop("_strut", None)  # a closure: rebuilt on unpickling
        state.pop("_etd", None)  # caches of the ETDRK4 step matrices: rebuilt on use
        state.pop("_steppers", None)
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._strut = self._strut_law()

    def __repr__(self):
        return f"GroundPlant({self.model!r}, gears={[g.name for g in self.gears]})"


def ground_plant(model: Model, struts=None, gravity: float = G) -> GroundPlant:
    """The nonlinear ground plant of a model (see :class:`GroundPlant`).

    Parameters
    ----------
    model : Model
        A model with gears and a fuselage.
    struts : mapping, optional
        Per gear name, an :class:`~aircraft_ss.gear.OleoStrut` or a dict of
        :func:`~aircraft_ss.gear.calibrate_oleo` keywords, as for :class:`GroundPlant`.
    gravity : float, optional
        Gravity (m/s^2); default standard gravity.

    Returns
    -------
    GroundPlant

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> sys = ground_plant(paper_model()).iosystem()
    >>> sys.ninputs, sys.noutputs, sys.nstates
    (9, 49, 22)
    """
    return GroundPlant(model, struts=struts, gravity=gravity)


def stack_plants(plants) -> GroundPlant:
    """One plant standing for several that differ only in their strut laws (parameter sets).

    Parameters
    ----------
    plants : sequence of GroundPlant
        Plants of one model (same matrices and tyres), e.g.
        ``[GroundPlant(model, struts={"left": {...}, ...}) for ...]``.

    Returns
    -------
    GroundPlant
        A copy of the first whose strut parameters and static strokes have a
        leading axis, one row per plant: :func:`rk4` (numpy engine) and
        :func:`taxi_runs` run row ``b`` of a batch with plant ``b``.

    Raises
    ------
    ModelError
        If the plants do not share their model's matrices.
    """
    import copy

    plants = list(plants)
    if not plants or not all(isinstance(p, GroundPlant) for p in plants):
        raise ModelError("stack_plants needs a non-empty sequence of GroundPlant")
    first = plants[0]
    for i, p in enumerate(plants[1:], 1):
        if not (np.array_equal(p._A, first._A) and np.array_equal(p._c0, first._c0)
                and np.array_equal(p._kt, first._kt) and np.array_equal(p.d_eq, first.d_eq)):
            raise ModelError(f"plants[{i}] is not of the same model as plants[0]")
    out = copy.copy(first)
    out.__dict__.pop("_etd", None)  # the first plant's ETDRK4 caches
    out.__dict__.pop("_steppers", None)
    out._p = {k: np.stack([p._p[k] for p in plants]) for k in first._p}
    out.s_eq = np.stack([p.s_eq for p in plants])
    out.laws = first.laws
    out.stacked = len(plants)
    out._strut = out._strut_law()
    return out


# ---------------------------------------------------------------------------
# runs: a batched fixed-step integrator and the landing, taxi and take-off runs

#: Pilot-station vertical acceleration limit of rough-runway studies (m/s^2):
#: +-0.4 g, the cockpit-acceleration criterion proposed in "Recent Studies of
#: Runway Roughness" (NASA SP, Conference on Aircraft Operating Problems, 1965)
#: for runway sections where precise control is needed, as today's
#: runway-roughness tools use it.
PILOT_LIMIT = 0.4 * G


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
    """The linear part of the ground plant, as :mod:`aircraft_ss._expint` steps it (cached).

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
    from ._expint import jacobians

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
    method : {"etdrk4", "rk4", "waveform"}, optional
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
    >>> plant = GroundPlant(paper_model())
    >>> R = np.full((6001, 1, 3), 0.01)        # every tyre on a 1 cm step at t = 0
    >>> Y = integrate(plant, np.zeros((1, 22)), 1e-3, R)
    >>> print(Y.shape, f"fuselage up {Y[-1, 0, 3] * 1e3:.1f} mm after 3 s")
    (3001, 1, 22) fuselage up 10.1 mm after 3 s
    """
    dt = plant.check_step(dt, method=method)
    y0 = np.atleast_2d(np.asarray(y0, dtype=float))
    nh = R.shape[0]
    if R.ndim != 3 or nh % 2 != 1:
        raise ValueError(f"R must have shape (2N + 1, B, n_ground), got {R.shape}")
    N = (nh - 1) // 2
    n = plant.model.n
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
        from ._groundkernel import compiled

        kernel = compiled(method)
        if kernel is None and engine == "numba":
            raise ImportError("engine='numba' needs numba (pip install 'aircraft_ss[fast]')")
    RD = (R[2::2] - R[:-2:2]) / dt  # (N, B, n_ground): secant rate of each step
    if kernel is not None:
        return _compiled_run(kernel, method, plant, y0, dt, R, RD, lift, U)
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


def _stepper(plant: GroundPlant, dt, method="etdrk4"):
    """The ETDRK4 (or waveform) step matrices of ``plant`` at step ``dt`` (cached per step)."""
    from ._expint import ETDRK4, Waveform

    cache = plant.__dict__.setdefault("_steppers", {})
    if (method, dt) not in cache:
        J, Jr, Jd, BN = etd_matrices(plant)
        cache[method, dt] = (Waveform if method == "waveform" else ETDRK4)(J, Jr, Jd, dt, BN)
    return cache[method, dt]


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
    """:func:`integrate` by the compiled kernels of :mod:`aircraft_ss._groundkernel`."""
    n = plant.model.n
    N = (R.shape[0] - 1) // 2
    B = y0.shape[0]
    R = np.ascontiguousarray(R, dtype=float)
    RD = np.ascontiguousarray(RD, dtype=float)
    LIFT = np.zeros(R.shape[:2]) if lift is None else np.ascontiguousarray(
        np.broadcast_to(np.asarray(lift, dtype=float), R.shape[:2]))
    Bu = plant._Bu if U is not None else np.zeros((n, 0))
    U = np.zeros(R.shape[:2] + (0,)) if U is None else np.ascontiguousarray(U, dtype=float)
    p = plant._p
    g = len(plant.laws)
    P = tuple(np.ascontiguousarray(a, dtype=float) for a in (
        plant._A[:, :n], plant._A[:, n:], plant.U_s, plant.U_t, plant.G_s, plant.G_t,
        plant._Bf[:, :g], plant._Bf[:, g:], plant.F, plant._Ar, Bu, plant._c0, plant._eL,
        plant.s_eq, plant.d_eq, p["area"], p["gas_volume"], p["polytropic"],
        p["inflation_pressure"] * p["area"], 101_325.0 * p["area"], 0.01 * p["gas_volume"],
        p["c_linear"], p["c_quad_compression"], p["c_quad_rebound"], p["friction"],
        p["friction_velocity"], p["stroke"], p["stop_stiffness"], p["stop_damping"],
        plant._kt, plant._ct, plant._donset))
    out = np.empty((N + 1, B, 2 * n))
    out[0] = y0
    X0 = np.ascontiguousarray(y0[:, :n])
    W0 = np.ascontiguousarray(y0[:, n:] - R[0] @ plant.F.T)
    if method == "etdrk4":
        st = _stepper(plant, dt)
        M = tuple(np.ascontiguousarray(a, dtype=float) for a in (
            st.E, st.E2, st.Q, st.f1, st.f2, st.f3, st.Ha, st.Hb, st.Hc))
        LIN = tuple(np.ascontiguousarray(a[0], dtype=float) for a in _gear_linearisation(plant))
        kernel(X0, W0, float(dt), R, RD, LIFT, U, out, P, M, LIN)
    else:
        kernel(X0, W0, float(dt), R, RD, LIFT, U, out, P)
    return out


@dataclass(frozen=True, eq=False)
class GroundRun:
    """One nonlinear ground run and its figures.

    Attributes
    ----------
    kind : str
        ``"landing"``, ``"taxi"`` or ``"take-off"`` and its conditions.
    time : ndarray
        Times (s).
    gears : tuple of str
        Gear names.
    strut_force, tyre_force : ndarray, shape (n_gears, N)
        Strut and tyre loads (N, compression positive).
    stroke : ndarray, shape (n_gears, N)
        Strut strokes (m, 0 fully extended).
    stroke_limit : ndarray, shape (n_gears,)
        Usable stroke of each strut (m).
    pilot_acceleration : ndarray, shape (N,)
        Vertical acceleration of the cockpit floor under the pilot's seat
        about 1 g (m/s^2).
    seat_acceleration : ndarray, shape (N,)
        Vertical acceleration of the seat body (m/s^2), for ISO 2631.
    weight : float
        Aircraft weight (N).
    states : ndarray, shape (N, 2n)
        Displacements and true rates (not shown).
    """

    kind: str
    time: np.ndarray
    gears: tuple
    strut_force: np.ndarray
    tyre_force: np.ndarray
    stroke: np.ndarray
    stroke_limit: np.ndarray
    pilot_acceleration: np.ndarray
    seat_acceleration: np.ndarray
    weight: float
    states: np.ndarray = field(repr=False, default=None)

    @property
    def peak_strut_load(self) -> np.ndarray:
        """Largest strut load of each gear (N)."""
        return self.strut_force.max(axis=1)

    @property
    def peak_tyre_load(self) -> np.ndarray:
        """Largest tyre load of each gear (N)."""
        return self.tyre_force.max(axis=1)

    @property
    def load_factor(self) -> float:
        """Largest total ground load over the weight (-)."""
        return float(self.tyre_force.sum(axis=0).max() / self.weight)

    @property
    def top_margin(self) -> np.ndarray:
        """Smallest stroke of each strut: its margin to the top-out stop (m, < 0 on the stop)."""
        return self.stroke.min(axis=1)

    @property
    def bottom_margin(self) -> np.ndarray:
        """Margin of each strut to the bottoming stop (m, < 0 on the stop)."""
        return self.stroke_limit - self.stroke.max(axis=1)

    @property
    def airborne_time(self) -> np.ndarray:
        """Time each tyre carries no load (s)."""
        dt = float(self.time[1] - self.time[0])
        return (self.tyre_force <= 0).sum(axis=1) * dt

    @property
    def pilot_peak(self) -> float:
        """Largest absolute pilot-station acceleration (m/s^2)."""
        return float(np.abs(self.pilot_acceleration).max())

    @property
    def pilot_exceeds(self) -> bool:
        """Whether the pilot station leaves the +-0.4 g band of rough-runway criteria."""
        return self.pilot_peak > PILOT_LIMIT

    @property
    def comfort(self):
        """ISO 2631-1 figures of the seat acceleration, or None under 1 s.

        Returns
        -------
        ComfortResult or None
            :class:`~aircraft_ss.comfort.ComfortResult` of the seat acceleration (m/s^2).
        """
        from .comfort import evaluate

        if self.time[-1] - self.time[0] < 1.0:
            return None
        return evaluate(self.time, self.seat_acceleration)

    def table(self) -> list[dict]:
        """One row per gear (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``gear``, ``peak_strut_load`` and ``peak_tyre_load`` (N),
            ``peak_stroke``, ``top_margin`` and ``bottom_margin`` (m),
            ``airborne_time`` (s). The run's own figures (load factor,
            pilot-station peak, comfort) are attributes; :meth:`text` has them all.
        """
        return [{"gear": g, "peak_strut_load": float(self.peak_strut_load[i]),
                 "peak_tyre_load": float(self.peak_tyre_load[i]),
                 "peak_stroke": float(self.stroke[i].max()), "top_margin": float(self.top_margin[i]),
                 "bottom_margin": float(self.bottom_margin[i]),
                 "airborne_time": float(self.airborne_time[i])} for i, g in enumerate(self.gears)]

    def text(self) -> str:
        """A readable table of the run's figures (kN, m, s, m/s^2).

        Returns
        -------
        str
        """
        rows = [f"{self.kind}: {self.time[-1]:.3g} s, load factor {self.load_factor:.3f}",
                f"{'gear':<8}{'strut kN':>10}{'tyre kN':>10}{'stroke m':>10}{'top m':>9}"
                f"{'bottom m':>10}{'airborne s':>12}"]
        for i, g in enumerate(self.gears):
            rows.append(f"{g:<8}{self.peak_strut_load[i] / 1e3:>10.2f}{self.peak_tyre_load[i] / 1e3:>10.2f}"
                        f"{self.stroke[i].max():>10.4f}{self.top_margin[i]:>9.4f}"
                        f"{self.bottom_margin[i]:>10.4f}{self.airborne_time[i]:>12.3f}")
        rows.append(f"pilot station peak {self.pilot_peak:.3f} m/s^2 ({self.pilot_peak / G:.3f} g): "
                    + ("OUTSIDE" if self.pilot_exceeds else "within") + " +-0.4 g")
        c = self.comfort
        if c is not None:
            rows.append(f"seat ISO 2631-1: a_w {c.a_w:.3g} m/s^2 ({c.comfort}), MTVV {c.mtvv:.3g} m/s^2, "
                        f"VDV {c.vdv:.3g} m/s^1.75")
        return "\n".join(rows)

    def __str__(self) -> str:
        return self.text()

    def plot(self, ax=None):
        """Plot the strut (solid) and tyre (dashed) loads in kN against time in s.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure is made if omitted.

        Returns
        -------
        control.ControlPlot
            Two lines per gear (strut and tyre, one colour per gear) against
            time (s), with a legend.
        """
        from .plotting import STYLES, control_plot, new_axes

        ax = new_axes(ax)
        lines = []
        for i, g in enumerate(self.gears):
            color = STYLES[i % len(STYLES)][0]
            lines.extend(ax.plot(self.time, self.strut_force[i] / 1e3, color=color, ls="-", lw=1.0,
                                 label=f"{g} strut"))
            lines.extend(ax.plot(self.time, self.tyre_force[i] / 1e3, color=color, ls="--", lw=1.0,
                                 label=f"{g} tyre"))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("load (kN)")
        ax.set_title(self.kind, fontsize="medium")
        ax.grid(alpha=0.3)
        legend = ax.legend(loc="best", fontsize="small")
        return control_plot([lines], [[ax]], ax.figure, legend)


def ground_runs(plant: GroundPlant, kind, t, Y, R, RD, lift, U=None) -> list[GroundRun]:
    """The :class:`GroundRun` of each run of a batch, from its states at the full steps.

    Parameters
    ----------
    plant : GroundPlant
    kind : str or sequence of str
        Description of the runs (one for all, or one per run).
    t : ndarray, shape (N,)
        Times (s).
    Y : ndarray, shape (N, B, 2n)
        States of the ``B`` runs: displacements (m, rad) and true rates
        (m/s, rad/s), as :func:`rk4` returns them.
    R, RD : ndarray, shape (N, B, n_ground)
        Runway heights (m) and their rates (m/s) at those times.
    lift : ndarray, shape (N, B), or None
        Lift over weight (-); None for none.
    U : ndarray, shape (N, B, n_act), optional
        Actuator forces (N); default none.

    Returns
    -------
    list of GroundRun
        One per run of the batch.
    """
    xdd, (s, _, _, _, Fs, Ft) = plant.accelerations(Y, R, RD, U, lift=lift)
    occ = plant.model.topology.occupant()
    pv = plant.model.point_vector(occ.point)
    seat = plant.model.index(occ.seat)
    limit = np.broadcast_to(plant._p["stroke"], (Y.shape[1], len(plant.laws)))
    out = []
    for b in range(Y.shape[1]):
        out.append(GroundRun(kind if isinstance(kind, str) else kind[b], t, tuple(g.name for g in plant.gears),
                             Fs[:, b].T.copy(), Ft[:, b].T.copy(), s[:, b].T.copy(), limit[b].copy(),
                             xdd[:, b] @ pv, xdd[:, b, seat].copy(), plant.weight, Y[:, b].copy()))
    return out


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
    rows, target = [], []
    for j, (gear, law) in enumerate(zip(plant.gears, plant.laws)):
        i = model.index(gear.tyre)
        F = -plant.f_gravity[i] / plant.U_s[j, i]
        s_air = (F - law.strut.preload) / law.strut.stop_stiffness
        rows += [plant.U_s[j], plant.U_t[j]]
        target += [law.static_stroke - s_air, law.tyre_deflection]
    nl = {g.strut for g in plant.gears} | {g.tyre_link for g in plant.gears}
    for j, name in enumerate(model.links):
        if name not in nl:
            rows.append(model.U[j])
            target.append(0.0)
    Umat, target = np.array(rows), np.array(target)
    x, *_ = np.linalg.lstsq(Umat, target, rcond=None)
    if np.abs(Umat @ x - target).max() > 1e-9 * max(np.abs(target).max(), 1e-3):
        raise ModelError(
            f"the {model.variant!r} variant has no attitude that puts every tyre on the runway with "
            "every strut extended (a landing needs the fuselage pitch and roll DOFs, as in the 'full' "
            "variant)")
    return np.r_[x, -number("sink_rate", sink_rate, "m/s") * plant.rise]


def landing(plant: GroundPlant, sink_rate, duration=1.5, dt=2.5e-4, method="etdrk4") -> GroundRun:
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
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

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
    >>> run = landing(GroundPlant(paper_model()), 2.0, duration=0.5)
    >>> bool(run.tyre_force.min() >= 0.0)
    True
    """
    vs = positive("sink_rate (positive down)", sink_rate, "m/s")
    T = positive("duration", duration, "s")
    N = max(int(math.ceil(T / dt - 1e-9)), 1)
    ng = len(plant.model.ground_inputs)
    R = np.zeros((2 * N + 1, 1, ng))
    lift = np.ones((2 * N + 1, 1))
    Y = integrate(plant, airborne_state(plant, vs)[None], dt, R, lift, method=method)
    return ground_runs(plant, f"landing at {vs:g} m/s", np.arange(N + 1) * dt, Y, R[::2], R[::2], lift[::2])[0]


def _profile_rate(p, x):
    """Slope dh/dx (-) of a profile's linear interpolation at distances x (0 outside it)."""
    slope = np.diff(p.height) / p.spacing
    k = np.searchsorted(p.distance, x, side="right") - 1
    inside = (k >= 0) & (k < slope.size)
    return np.where(inside, slope[np.clip(k, 0, slope.size - 1)], 0.0)


def _ground_profiles(plant, profile, tracks):
    from .excitation import runway_geometry
    from .runway import Profile

    geometry = runway_geometry(plant.model)
    profiles = [profile] if tracks == 1 else list(profile)
    for p in profiles:
        if not isinstance(p, Profile):
            raise ValueError(f"profile must be an aircraft_ss.runway.Profile, got {type(p).__name__}")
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
    tracks : {1, 2}, optional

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
    return R, RD


def taxi_runs(plant: GroundPlant, profiles, speed, duration=None, dt=1e-3, tracks=1,
              engine="auto", method="etdrk4") -> list[GroundRun]:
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
        a real pole at about -2500 1/s: ETDRK4 (the default method)
        integrates it exactly and agrees with a tight ``solve_ivp`` run to
        2e-5 of the strut-load peak at 1 ms on ISO 8608 class C; RK4 at 1 ms
        (``h |lambda| = 2.5``) is stable but agrees only to about 1e-2.
    tracks : {1, 2}, optional
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`integrate`.
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

    Returns
    -------
    list of GroundRun
        One per profile; each starts at rest at the static equilibrium.
    """
    from .excitation import runway_geometry

    V = positive("speed", speed, "m/s")
    profiles = list(profiles)
    if not profiles:
        raise ValueError("profiles must hold at least one runway")
    geometry = runway_geometry(plant.model)
    if duration is None:
        length = min(min(p.length for p in ([q] if tracks == 1 else q)) for q in profiles)
        duration = (length + geometry.wheelbase) / V
    T = positive("duration", duration, "s")
    dt = plant.check_step(dt, method)
    N = max(int(math.ceil(T / dt - 1e-9)), 1)
    th = np.arange(2 * N + 1) * dt / 2
    RR = [runway_inputs(plant, p, V * th, V, tracks) for p in profiles]
    R = np.stack([r for r, _ in RR], axis=1)
    RD = np.stack([rd for _, rd in RR], axis=1)
    y0 = np.zeros((len(profiles), 2 * plant.model.n))
    Y = integrate(plant, y0, dt, R, method=method, engine=engine)
    return ground_runs(plant, f"taxi at {V:g} m/s", th[::2], Y, R[::2], RD[::2], None)


def taxi(plant: GroundPlant, profile, speed, duration=None, dt=1e-3, tracks=1,
         method="etdrk4") -> GroundRun:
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
    tracks : {1, 2}, optional
        Number of runway tracks (-).
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

    Returns
    -------
    GroundRun
        Starting at rest at the static equilibrium.

    Examples
    --------
    >>> from aircraft_ss import paper_model, runway
    >>> bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    >>> run = taxi(GroundPlant(paper_model()), bump, 20.0)
    >>> print(f"load factor {run.load_factor:.2f}, nose tyre airborne {run.airborne_time[0]:.3f} s")
    load factor 1.69, nose tyre airborne 0.036 s
    """
    return taxi_runs(plant, [profile], speed, duration, dt, tracks, method=method)[0]


def takeoff(plant: GroundPlant, profile, liftoff_speed, acceleration, start_speed=0.0, dt=1e-3,
            tracks=1, method="etdrk4") -> GroundRun:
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
    tracks : {1, 2}, optional
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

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
    >>> from aircraft_ss import paper_model, runway
    >>> flat = runway.step(0.0, 0.0, total_length=10.0)
    >>> run = takeoff(GroundPlant(paper_model()), flat, 10.0, 5.0)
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
    dt = plant.check_step(dt, method)
    T = (Vlo - V0) / a
    N = max(int(math.ceil(T / dt - 1e-9)), 1)
    th = np.minimum(np.arange(2 * N + 1) * dt / 2, T)
    V = V0 + a * th
    R, RD = runway_inputs(plant, profile, V0 * th + a * th ** 2 / 2, V, tracks)
    lift = (V / Vlo) ** 2
    Y = integrate(plant, np.zeros((1, 2 * plant.model.n)), dt, R[:, None], lift[:, None], method=method)
    kind = f"take-off {V0:g} to {Vlo:g} m/s at {a:g} m/s^2"
    return ground_runs(plant, kind, th[::2], Y, R[::2, None], RD[::2, None], lift[::2, None])[0]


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
    tracks : {1, 2}, optional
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


@dataclass(frozen=True, eq=False)
class MonteCarloResult:
    """Figures of a set of nonlinear taxi runs.

    Attributes
    ----------
    gears : tuple of str
    peak_strut_load : ndarray, shape (runs, n_gears)
        N.
    load_factor : ndarray, shape (runs,)
        Peak ground load over weight (-).
    airborne_time : ndarray, shape (runs, n_gears)
        s.
    pilot_peak : ndarray, shape (runs,)
        Peak pilot-station acceleration (m/s^2).
    a_w : ndarray, shape (runs,)
        ISO 2631-1 weighted r.m.s. seat acceleration (m/s^2).
    """

    gears: tuple
    peak_strut_load: np.ndarray
    load_factor: np.ndarray
    airborne_time: np.ndarray
    pilot_peak: np.ndarray
    a_w: np.ndarray

    def table(self) -> list[dict]:
        """One row per run (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``run`` (index), ``load_factor`` (-), ``pilot_peak`` (m/s^2),
            ``a_w`` (m/s^2) and, per gear ``g``, ``peak_strut_load_<g>`` (N)
            and ``airborne_time_<g>`` (s).
        """
        out = []
        for k in range(len(self.load_factor)):
            row = {"run": k, "load_factor": float(self.load_factor[k]),
                   "pilot_peak": float(self.pilot_peak[k]), "a_w": float(self.a_w[k])}
            for i, g in enumerate(self.gears):
                row[f"peak_strut_load_{g}"] = float(self.peak_strut_load[k, i])
                row[f"airborne_time_{g}"] = float(self.airborne_time[k, i])
            out.append(row)
        return out

    def text(self) -> str:
        """Mean and largest figures over the runs (kN, -, s, m/s^2).

        Returns
        -------
        str
        """
        rows = [f"{len(self.load_factor)} runs: load factor mean {self.load_factor.mean():.3f}, "
                f"max {self.load_factor.max():.3f}; pilot station over 0.4 g in "
                f"{int((self.pilot_peak > PILOT_LIMIT).sum())} runs; seat a_w mean {self.a_w.mean():.3g} m/s^2"]
        for i, g in enumerate(self.gears):
            rows.append(f"  {g:<8} peak strut load max {self.peak_strut_load[:, i].max() / 1e3:8.2f} kN, "
                        f"airborne max {self.airborne_time[:, i].max():.3f} s")
        return "\n".join(rows)

    def __str__(self):
        return self.text()

    def plot(self, ax=None):
        """Histogram of the load factor (-) over the runs.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; default a new figure.

        Returns
        -------
        control.ControlPlot
            The histogram's bars (number of runs per load-factor bin).
        """
        from .plotting import STYLES, control_plot, new_axes

        ax = new_axes(ax)
        _, _, bars = ax.hist(self.load_factor, bins="auto", color=STYLES[0][0])
        ax.set_xlabel("load factor (-)")
        ax.set_ylabel("runs (-)")
        ax.grid(alpha=0.3)
        return control_plot([list(bars)], [[ax]], ax.figure)


def _summaries(plant, profiles, speed, duration, dt, tracks, engine="auto", method="etdrk4"):
    runs = taxi_runs(plant, profiles, speed, duration, dt, tracks, engine, method)
    return (np.array([r.peak_strut_load for r in runs]), np.array([r.load_factor for r in runs]),
            np.array([r.airborne_time for r in runs]), np.array([r.pilot_peak for r in runs]),
            np.array([r.comfort.a_w if r.comfort is not None else math.nan for r in runs]))


def monte_carlo(plant: GroundPlant, profiles, speed, duration=None, dt=1e-3, tracks=1, batch=16,
                executor=None, engine="auto", method="etdrk4") -> MonteCarloResult:
    """Nonlinear taxi runs over many runways, in batches, optionally in parallel.

    Parameters
    ----------
    plant : GroundPlant
    profiles : sequence of Profile (or pairs for ``tracks=2``)
        One runway realisation per run (e.g. ``runway.iso8608`` with seeds).
    speed : float
        Ground speed (m/s).
    duration : float, optional
        Run length (s); default as :func:`taxi_runs`.
    dt : float, optional
        Step (s); default 1 ms.
    tracks : {1, 2}, optional
    batch : int, optional
        Runs integrated together (vectorised) per task; default 16.
    executor : concurrent.futures.Executor, optional
        Runs the batches (``executor.map``); default serial. A process pool
        or a ``dask.distributed`` client gives the same results: the batches
        are the same either way.
    engine : {"auto", "numpy", "numba"}, optional
        As for :func:`integrate`; ``"auto"`` is resolved here, in the calling
        process, and the workers use that engine (so that they compute what
        the serial run computes; a worker without numba then refuses
        ``"numba"``).
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integration method (:func:`integrate`).

    Returns
    -------
    MonteCarloResult
    """
    profiles = list(profiles)
    if not profiles:
        raise ValueError("profiles must hold at least one runway")
    if not (isinstance(batch, int) and batch > 0):
        raise ValueError(f"batch must be a positive integer, got {batch!r}")
    if duration is None:
        from .excitation import runway_geometry

        V = positive("speed", speed, "m/s")
        length = min(min(p.length for p in ([q] if tracks == 1 else q)) for q in profiles)
        duration = (length + runway_geometry(plant.model).wheelbase) / V
    if engine == "auto":
        from ._groundkernel import compiled

        engine = ("numba" if compiled(method) is not None and not getattr(plant, "stacked", 0)
                  and method != "waveform" else "numpy")
    chunks = [profiles[i:i + batch] for i in range(0, len(profiles), batch)]
    args = ([plant] * len(chunks), chunks, [speed] * len(chunks), [duration] * len(chunks),
            [dt] * len(chunks), [tracks] * len(chunks), [engine] * len(chunks), [method] * len(chunks))
    parts = list(map(_summaries, *args) if executor is None else executor.map(_summaries, *args))
    cat = [np.concatenate([p[i] for p in parts]) for i in range(5)]
    return MonteCarloResult(tuple(g.name for g in plant.gears), *cat)


# ---------------------------------------------------------------------------
# linear against nonlinear


@dataclass(frozen=True, eq=False)
class LinearComparison:
    """Peaks of nonlinear runs beside the linear plant's, over an amplitude.

    Attributes
    ----------
    kind : str
        ``"bump height (m)"`` or ``"sink rate (m/s)"``.
    amplitude : ndarray
        Bump heights (m) or sink rates (m/s).
    nonlinear, linear : ndarray, shape (len(amplitude), 2)
        Peak dynamic strut load over all gears (N, the load less the static
        one) and peak pilot-station acceleration (m/s^2).
    tolerance : float
        Relative difference that marks the linear model invalid (-).
    """

    kind: str
    amplitude: np.ndarray
    nonlinear: np.ndarray
    linear: np.ndarray
    tolerance: float = 0.1

    @property
    def difference(self) -> np.ndarray:
        """``|nonlinear - linear| / linear`` per amplitude and figure (-)."""
        return np.abs(self.nonlinear - self.linear) / np.abs(self.linear)

    @property
    def limit(self):
        """Smallest amplitude where either figure parts by more than the tolerance, or None."""
        bad = np.flatnonzero((self.difference > self.tolerance).any(axis=1))
        return float(self.amplitude[bad[0]]) if bad.size else None

    def table(self) -> list[dict]:
        """One row per amplitude (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``amplitude`` (m or m/s), ``strut_nonlinear`` and ``strut_linear``
            (peak dynamic strut load, N), ``pilot_nonlinear`` and
            ``pilot_linear`` (m/s^2), their relative ``strut_difference`` and
            ``pilot_difference`` (-), ``valid`` (both within the tolerance).
        """
        return [{"amplitude": float(a), "strut_nonlinear": float(nl[0]), "strut_linear": float(li[0]),
                 "pilot_nonlinear": float(nl[1]), "pilot_linear": float(li[1]),
                 "strut_difference": float(d[0]), "pilot_difference": float(d[1]),
                 "valid": bool((d <= self.tolerance).all())}
                for a, nl, li, d in zip(self.amplitude, self.nonlinear, self.linear, self.difference)]

    def text(self) -> str:
        """Readable table (kN, m/s^2, %).

        Returns
        -------
        str
        """
        rows = [f"{self.kind:>16}{'strut nl kN':>13}{'lin kN':>9}{'diff %':>8}"
                f"{'pilot nl':>10}{'lin':>8}{'diff %':>8}"]
        for a, nl, li, d in zip(self.amplitude, self.nonlinear, self.linear, self.difference):
            rows.append(f"{a:>16.4g}{nl[0] / 1e3:>13.2f}{li[0] / 1e3:>9.2f}{100 * d[0]:>8.1f}"
                        f"{nl[1]:>10.3f}{li[1]:>8.3f}{100 * d[1]:>8.1f}")
        bad = self.amplitude[(self.difference > self.tolerance).any(axis=1)]
        rows.append(f"linear model within {100 * self.tolerance:g} % " + (
            "except at " + ", ".join(f"{a:g}" for a in bad) if bad.size else "over the whole range"))
        return "\n".join(rows)

    def __str__(self):
        return self.text()

    def plot(self, ax=None):
        """Relative difference (%) of both figures against the amplitude.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; default a new figure.

        Returns
        -------
        control.ControlPlot
            The two differences (%) against the amplitude (m or m/s), and
            the tolerance as a black dashed line, with a legend.
        """
        from .plotting import STYLES, control_plot, new_axes

        ax = new_axes(ax)
        lines = []
        for k, (marker, label) in enumerate((("o", "peak dynamic strut load"),
                                             ("s", "peak pilot-station acceleration"))):
            color, ls, _ = STYLES[k % len(STYLES)]
            lines.extend(ax.plot(self.amplitude, 100 * self.difference[:, k], color=color, ls=ls,
                                 marker=marker, lw=1.0, label=label))
        lines.append(ax.axhline(100 * self.tolerance, color="k", ls="--", lw=0.8,
                                label=f"tolerance {100 * self.tolerance:g} %"))
        ax.set_xlabel(self.kind)
        ax.set_ylabel("nonlinear vs linear (%)")
        ax.grid(alpha=0.3)
        legend = ax.legend(loc="best", fontsize="small")
        return control_plot([lines], [[ax]], ax.figure, legend)


def compare_bumps(plant: GroundPlant, heights, speed=20.0, length=5.0, dt=5e-4,
                  tolerance=0.1) -> LinearComparison:
    """Nonlinear against linear taxi runs over 1-cosine bumps of growing height.

    Parameters
    ----------
    plant : GroundPlant
    heights : array_like
        Bump heights (m), > 0.
    speed : float, optional
        Ground speed (m/s); default 20.
    length : float, optional
        Bump length (m); default 5.
    dt : float, optional
        RK4 step (s); the linear run uses the same times.
    tolerance : float, optional
        Relative difference that marks the linear model invalid; default 0.1.

    Returns
    -------
    LinearComparison
    """
    from .excitation import taxi as linear_taxi
    from .runway import one_minus_cosine

    heights = np.atleast_1d(np.asarray(heights, dtype=float))
    total = length + 25.0
    bumps = [one_minus_cosine(h, length, total_length=total) for h in heights]
    runs = taxi_runs(plant, bumps, speed, dt=dt)
    model = plant.model
    if any(g.actuator is None for g in plant.gears):
        raise ModelError("compare_bumps needs a stroke output, i.e. an actuator, on every gear")
    strokes = [f"stroke_{g.actuator[2:] if g.actuator.startswith('u_') else g.actuator}" for g in plant.gears]
    k = np.array([l.strut.stiffness(l.static_stroke) for l in plant.laws])
    c = np.array([l.strut.damping for l in plant.laws])
    nl, li = [], []
    for bump, run in zip(bumps, runs):
        lin = linear_taxi(model, bump, speed, t=run.time, extend=True)
        out = dict(zip(lin.output_labels, lin.outputs))
        s = np.array([out[name] for name in strokes])
        sd = np.gradient(s, run.time, axis=1)
        nl.append([np.abs(run.strut_force - np.array([l.static_load for l in plant.laws])[:, None]).max(),
                   run.pilot_peak])
        li.append([np.abs(k[:, None] * s + c[:, None] * sd).max(), np.abs(out["floor_ddot"]).max()])
    return LinearComparison("bump height (m)", heights, np.array(nl), np.array(li), tolerance)


def compare_landings(plant: GroundPlant, sink_rates, duration=1.0, dt=2.5e-4,
                     tolerance=0.1) -> LinearComparison:
    """Nonlinear landings against :func:`aircraft_ss.excitation.landing_impact`, over the sink rate.

    Parameters
    ----------
    plant : GroundPlant
    sink_rates : array_like
        Sink rates at touchdown (m/s), > 0.
    duration : float, optional
        Run length (s); default 1.
    dt : float, optional
        RK4 step (s); the linear run uses the same times.
    tolerance : float, optional
        Relative difference that marks the linear model invalid; default 0.1.

    Returns
    -------
    LinearComparison
        The nonlinear figures are the peak strut load (lift equal to weight,
        so the gear starts unloaded) and pilot-station acceleration; the
        linear ones the peak strut load above the static one and the peak
        floor acceleration of the linear impact (weight carried from the
        first instant, tyres that may pull).
    """
    from .excitation import landing_impact

    rates = np.atleast_1d(np.asarray(sink_rates, dtype=float))
    model = plant.model
    if any(g.actuator is None for g in plant.gears):
        raise ModelError("compare_landings needs a stroke output, i.e. an actuator, on every gear")
    strokes = [f"stroke_{g.actuator[2:] if g.actuator.startswith('u_') else g.actuator}" for g in plant.gears]
    k = np.array([l.strut.stiffness(l.static_stroke) for l in plant.laws])
    c = np.array([l.strut.damping for l in plant.laws])
    nl, li = [], []
    for vs in rates:
        run = landing(plant, vs, duration=duration, dt=dt)
        lin = landing_impact(model, vs, run.time)
        out = dict(zip(lin.output_labels, lin.outputs))
        s = np.array([out[name] for name in strokes])
        sd = np.gradient(s, run.time, axis=1)
        nl.append([run.strut_force.max(), run.pilot_peak])
        li.append([np.abs(k[:, None] * s + c[:, None] * sd).max(), np.abs(out["floor_ddot"]).max()])
    return LinearComparison("sink rate (m/s)", rates, np.array(nl), np.array(li), tolerance)
