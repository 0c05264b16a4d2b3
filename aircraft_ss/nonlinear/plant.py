"""The nonlinear ground plant: the linear model with oleo struts and lift-off tyres as force laws."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np
import scipy.linalg

from .._checks import positive
from ..exceptions import ModelError
from ..model.gearlaws import G, OleoStrut, Tyre, calibrate_oleo
from ..model.naming import state_names
from ..model.statespace import output_groups
from .integrators import METHODS

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = ['GroundPlant', 'GearLaw', 'ground_plant', 'stack_plants']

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
        Per gear name, an :class:`~aircraft_ss.model.gearlaws.OleoStrut` or a dict of
        :func:`~aircraft_ss.model.gearlaws.calibrate_oleo` keywords. A gear not named
        takes the ``oleo`` table of its ``[gears.<name>]`` entry in the model
        description (and its tyre the ``tyre_law`` table), or, without one,
        is calibrated with the defaults.
    gravity : float, optional
        Gravity (m/s^2); default standard gravity.
    load_factor_limit : float, optional
        The aircraft's limit ground load factor (total ground load over the
        weight, -), from its own loads data; runs flag a load factor beyond
        it (``GroundRun.exceedances``). Default None: no check, as the
        package knows no general value (CS/FAR 25.473 prescribe the limit
        descent velocity, not a load factor). The struts' usable strokes and
        the tyres' ``max_deflection`` are always checked.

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
    >>> from aircraft_ss.nonlinear import GroundPlant
    >>> plant = GroundPlant(paper_model())
    >>> for law in plant.laws:
    ...     print(f"{law.name:6s} {law.static_load / 1e3:6.1f} kN  stroke {law.static_stroke:.3f} m")
    nose     43.8 kN  stroke 0.183 m
    left     86.3 kN  stroke 0.594 m
    right    86.3 kN  stroke 0.594 m
    """

    def __init__(self, model: Model, struts=None, gravity: float = G, load_factor_limit=None):
        self.model = model
        self.load_factor_limit = (None if load_factor_limit is None
                                  else positive("load_factor_limit", load_factor_limit, "-"))
        topo = model.topology
        self.gears = topo.gears
        if not self.gears:
            raise ModelError(f"the {model.variant!r} variant has no gears (the ground plant needs the "
                             "gear role: a tyre link and a strut, [gears.<name>])")
        if not topo.structure_dofs:
            raise ModelError(f"the {model.variant!r} variant has no fuselage (the ground plant needs the "
                             "fuselage role: [fuselage] bounce/pitch/roll or beam)")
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
        # gravity and the static loads of everything that stays linear: the links other than
        # the gears' and the elastic beam elements (which are not links)
        self.f_static = self.f_gravity - self.K_l @ x_g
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
        fus = [model.index(d) for d in model.topology.structure_dofs]
        # start from the structure's own weight (a beam then carries its lift where its
        # mass is, without bending), then the least correction that balances the whole
        # weight's resultant and moments on the rigid-body modes R
        e = np.zeros(model.n)
        e[fus] = -self.f_gravity[fus]
        target = -R.T @ self.f_gravity - R.T @ e
        sol, *_ = np.linalg.lstsq(R[fus].T, target, rcond=None)
        e[fus] += sol
        if not np.allclose(R.T @ e, -R.T @ self.f_gravity, rtol=1e-9, atol=1e-9 * self.weight):
            raise ModelError("the lift cannot balance the weight on the fuselage structure's DOFs "
                             f"({', '.join(model.topology.structure_dofs)})")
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
        from ..model.naming import floor_points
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
        Per gear name, an :class:`~aircraft_ss.model.gearlaws.OleoStrut` or a dict of
        :func:`~aircraft_ss.model.gearlaws.calibrate_oleo` keywords, as for :class:`GroundPlant`.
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
