"""Robustness of an active-gear design to the model's own parameters.

A design is made for the nominal model; the aircraft it flies on has another
seat stiffness, another pilot, another payload, worn struts. This module
names the uncertain parameters by the model's symbols (``k_fs``, ``m_h``,
``c_ll`` ...) with ranges (:class:`ParameterBox`), and evaluates a design's
closed loop over the box, batched (:func:`robustness_study`):

- the points: every vertex of the box, a full grid of ``levels`` values per
  parameter (the vertices included) and, optionally, random samples inside;
- the plants of all points assembled at once (:func:`aircraft_ss.assembly.assemble`
  on the checked parameter matrix of :func:`aircraft_ss.sweeps.sweep_design`,
  the machinery of the parameter sweeps), the controller closed around each,
  the closed-loop poles by one batched eigenvalue call;
- the seat ``a_w`` (ISO 2631-1 ``Wk``) of each closed loop on an ISO 8608
  random runway from its exact spectral integral (one track, the wheelbase
  delay exact), as :func:`aircraft_ss.random_runway_rms` computes it for the
  passive aircraft;
- the worst case (an unstable point first, else the largest ``a_w``), reported
  by its parameter values (:class:`RobustnessResult`).

:func:`robust_lqr` re-tunes the LQR weights for the worst case over the box
(a min-max over the vertices) and :func:`compare_robustness` sets designs side
by side. All quantities are SI; frequencies in Hz in tables and plots.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import control
import numpy as np

from .._checks import check_speed, text_table
from ..analysis.sweeps import sweep_design
from ..comfort.weightings import weighting
from ..exceptions import ModelError
from ..excitation.inputs import runway_geometry
from ..excitation.profiles import iso8608_level, iso8608_psd
from ..model.assembly import assemble
from ..model.naming import floor_outputs
from ..results import Result, plot_axes
from .plant import role_outputs

__all__ = [
    "UncertainParameter",
    "ParameterBox",
    "RobustnessResult",
    "parameter_box",
    "robustness_study",
]

#: Band (Hz) of the spectral a_w integral: that of :func:`aircraft_ss.random_runway_rms`.
_BAND_HZ = (0.5, 80.0)


@dataclass(frozen=True)
class UncertainParameter:
    """One uncertain parameter: a name, the values it sets and its range.

    Attributes
    ----------
    name : str
        The label (a symbol such as ``"k_fs"``, a description path, or the
        label of a group).
    targets : tuple of str
        The symbols or paths it sets (one, or a group moved together).
    nominal : tuple of float
        The nominal value of each target (SI).
    low, high : float
        The range: the value itself (SI) for a single target; a factor on
        each nominal value (-) for a group.
    relative : bool
        True for a group (factors), False for one target (values).
    unit : str
        The SI unit of the range (``"-"`` for a factor).
    """

    name: str
    targets: tuple
    nominal: tuple
    low: float
    high: float
    relative: bool = False
    unit: str = ""

    def values(self, x) -> dict[str, np.ndarray]:
        """The target values of range points ``x`` (the range's unit).

        Parameters
        ----------
        x : array_like
            Points of the range (SI for one target, factors for a group).

        Returns
        -------
        dict of str to ndarray
            Target -> SI values.
        """
        x = np.asarray(x, dtype=float)
        if self.relative:
            return {t: x * v for t, v in zip(self.targets, self.nominal)}
        return {self.targets[0]: x}


_UNITS = {"mass": "kg", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m"}


@dataclass(frozen=True)
class ParameterBox(Result):
    """A box of uncertain parameters of one model.

    Attributes
    ----------
    model : Model
    parameters : tuple of UncertainParameter
    """

    model: object
    parameters: tuple

    @property
    def names(self) -> tuple[str, ...]:
        """The parameters' names, in order.

        Returns
        -------
        tuple of str
        """
        return tuple(p.name for p in self.parameters)

    @property
    def nominal_point(self) -> np.ndarray:
        """The nominal point in range units (SI value, or factor 1 for a group).

        Returns
        -------
        ndarray, shape (p,)
        """
        return np.array([1.0 if p.relative else p.nominal[0] for p in self.parameters])

    def vertices(self) -> np.ndarray:
        """Every corner of the box.

        Returns
        -------
        ndarray, shape (2**p, p)
            Range units (SI values; factors for groups).
        """
        return np.array(list(itertools.product(*[(p.low, p.high) for p in self.parameters])))

    def grid(self, levels: int) -> np.ndarray:
        """A full grid, ``levels`` evenly spaced values per parameter (corners included).

        Parameters
        ----------
        levels : int
            Values per parameter, >= 2.

        Returns
        -------
        ndarray, shape (levels**p, p)
        """
        axes = [np.linspace(p.low, p.high, levels) for p in self.parameters]
        return np.array(list(itertools.product(*axes)))

    def sample(self, n: int, seed: int = 0) -> np.ndarray:
        """``n`` uniform random points inside the box.

        Parameters
        ----------
        n : int
            Number of points, >= 0.
        seed : int, optional
            Seed of the generator (so the points repeat).

        Returns
        -------
        ndarray, shape (n, p)
        """
        rng = np.random.default_rng(seed)
        lo = np.array([p.low for p in self.parameters])
        hi = np.array([p.high for p in self.parameters])
        return lo + (hi - lo) * rng.random((int(n), lo.size))

    def assignments(self, points) -> dict[str, np.ndarray]:
        """Target symbol/path -> SI values of each point (for :func:`aircraft_ss.sweeps.sweep_design`).

        Parameters
        ----------
        points : array_like, shape (N, p)
            Points in range units.

        Returns
        -------
        dict of str to ndarray, shape (N,)
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out = {}
        for k, p in enumerate(self.parameters):
            out.update(p.values(points[:, k]))
        return out

    def model_at(self, point):
        """The model at one point of the box (a new :class:`~aircraft_ss.model.Model`).

        Parameters
        ----------
        point : array_like, shape (p,)
            Range units.

        Returns
        -------
        Model
        """
        values = {k: float(v[0]) for k, v in self.assignments(np.atleast_2d(point)).items()}
        return self.model.with_values(**values)

    def table(self) -> list[dict]:
        """One row per uncertain parameter: its name, what it sets and its range.

        Returns
        -------
        list of dict
            ``name``, ``sets``, ``low`` and ``high`` (in ``unit``: SI for one
            target, a factor for a group) and ``unit``.
        """
        return [{"name": p.name, "sets": ", ".join(p.targets), "low": p.low, "high": p.high, "unit": p.unit}
                for p in self.parameters]

    def text(self) -> str:
        """The box as text (also ``str()``).

        Returns
        -------
        str
        """
        rows = [(r["name"], r["sets"], f"{r['low']:.4g}", f"{r['high']:.4g}", r["unit"]) for r in self.table()]
        return "uncertain parameters\n" + text_table(("name", "sets", "low", "high", "unit"), rows)


def parameter_box(model, ranges: Mapping) -> ParameterBox:
    """A box of uncertain parameters named by the model's symbols.

    Parameters
    ----------
    model : Model
        The nominal model.
    ranges : mapping
        ``symbol or path -> (low, high)`` in SI (kg, kg*m^2, N/m, N*s/m),
        e.g. ``{"k_fs": (25e3, 40e3), "m_h": (4.0, 7.0)}``; or, for several
        values moved together, ``label -> (low, high, targets)`` with factors
        on each target's nominal value, e.g. ``{"strut_c": (0.7, 1.3,
        ("c_ll", "c_lr", "c_ln"))}``.

    Returns
    -------
    ParameterBox

    Raises
    ------
    ModelError
        For an unknown symbol or path (the message lists the known ones).
    ValueError
        For a range that is not ``low <= high`` with both allowed values, a
        value set twice, or a length (a geometry change moves the sensors
        and the wheelbase delay, which the study keeps nominal).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> box = parameter_box(paper_model(), {"k_fs": (25e3, 40e3),
    ...                                     "strut_c": (0.7, 1.3, ("c_ll", "c_lr"))})
    >>> box.names, box.vertices().shape
    (('k_fs', 'strut_c'), (4, 2))
    """
    if not isinstance(ranges, Mapping) or not ranges:
        raise ValueError("ranges: give a mapping symbol -> (low, high), at least one entry")
    desc = model.description
    params, seen = [], {}
    for name, spec in ranges.items():
        spec = tuple(spec)
        if len(spec) == 3:
            lo, hi, targets = spec
            targets = (targets,) if isinstance(targets, str) else tuple(targets)
            relative = True
        elif len(spec) == 2:
            lo, hi = spec
            targets, relative = (name,), False
        else:
            raise ValueError(f"ranges[{name!r}]: expected (low, high) or (low, high, targets), "
                             f"got {spec!r}")
        lo, hi = float(lo), float(hi)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise ValueError(f"ranges[{name!r}]: need finite low <= high, got ({lo!r}, {hi!r})")
        nominal, dims = [], set()
        for t in targets:
            paths = desc.resolve(t)                         # ModelError naming the known ones
            for path in paths:
                if path in seen:
                    raise ValueError(f"ranges: {name!r} and {seen[path]!r} both set {path}")
                seen[path] = name
            par = desc.parameters[paths[0]]
            if par.dimension in ("length", "position"):
                raise ValueError(f"ranges[{name!r}]: {t} is a length; geometry is kept nominal "
                                 "(the sensor points and the wheelbase delay would move)")
            dims.add(par.dimension)
            nominal.append(float(par.value))
        floor = 0.0 if dims == {"damping"} else None
        for v in (lo, hi):
            if (floor is None and v <= 0) or (floor is not None and v < 0):
                raise ValueError(f"ranges[{name!r}]: {v!r} is not an allowed "
                                 f"{'factor' if relative else next(iter(dims))} "
                                 f"({'>= 0' if floor is not None else '> 0'})")
        unit = "-" if relative else _UNITS.get(next(iter(dims)), "SI")
        params.append(UncertainParameter(str(name), targets, tuple(nominal), lo, hi, relative, unit))
    return ParameterBox(model, tuple(params))


# ---------------------------------------------------------------------------
# batched plants


def _first_order(a):
    """Batched blocks F, A21, A22, B2 (as :func:`aircraft_ss.statespace.to_statespace`)."""
    Minv = np.linalg.inv(a.M)
    F = Minv @ a.C_r
    A21 = -Minv @ a.K
    A22 = -Minv @ a.C
    B2 = np.concatenate([Minv @ (a.K_r - a.C @ F), Minv @ a.B_u], axis=2)
    return F, A21, A22, B2


def _rows(model, a, names):
    """Batched rows (C over [x, v], D over [r, u]) of named plant outputs.

    Each name is read by the grammar of the plant's outputs (``<dof>``,
    ``<dof>_dot``, ``<dof>_ddot``, ``stroke_*``, ``tyre_*``, floor,
    ``acc_<point>``, ``vel_<point>``, ``state_<state>``); strokes and tyres are
    matched to their link on the nominal row."""
    from ..model.statespace import output_groups

    n, N = model.n, a.M.shape[0]
    F, A21, A22, B2 = _first_order(a)
    na = a.B_u.shape[2]
    ng = a.K_r.shape[2]
    zx = np.zeros((N, n))
    dofs = list(model.dofs)
    states = list(model.to_statespace().state_labels)
    points = list(model.points)
    floors = {name: model.topology.occupant(occ).point for occ, name in floor_outputs(model).items()}
    links = set(output_groups(model)["stroke"]) | set(output_groups(model)["tyre"])
    nominal = model.to_statespace()
    Cs, Ds = [], []
    for name in names:
        if name.startswith("state_") and name[6:] in states:
            c = np.zeros((N, 2 * n))
            c[:, states.index(name[6:])] = 1.0
            d = np.zeros((N, ng + na))
        elif name in dofs:
            c = np.concatenate([np.broadcast_to(np.eye(n)[dofs.index(name)], (N, n)), zx], axis=1)
            d = np.zeros((N, ng + na))
        elif name.endswith("_ddot") and name[:-5] in dofs:
            i = dofs.index(name[:-5])
            c = np.concatenate([A21[:, i], A22[:, i]], axis=1)
            d = B2[:, i]
        elif name.endswith("_dot") and name[:-4] in dofs:
            i = dofs.index(name[:-4])
            c = np.concatenate([zx, np.broadcast_to(np.eye(n)[i], (N, n))], axis=1)
            d = np.concatenate([F[:, i], np.zeros((N, na))], axis=1)
        elif name in floors or (name.startswith("acc_") and name[4:] in points):
            pv = a.P[:, points.index(floors.get(name, name[4:]))]
            c = np.concatenate([np.einsum("ni,nij->nj", pv, A21), np.einsum("ni,nij->nj", pv, A22)], 1)
            d = np.einsum("ni,nij->nj", pv, B2)
        elif name.startswith("vel_") and name[4:] in points:
            pv = a.P[:, points.index(name[4:])]
            c = np.concatenate([zx, pv], axis=1)
            d = np.concatenate([np.einsum("ni,nij->nj", pv, F), np.zeros((N, na))], axis=1)
        elif name in links:
            k = nominal.output_labels.index(name)
            row = np.asarray(nominal.C)[k, :n]
            j = int(np.argmin(np.abs(-model.U - row).sum(axis=1)))
            c = np.concatenate([-a.U[:, j], zx], axis=1)
            d = np.concatenate([np.broadcast_to(a.G[j], (N, ng)), np.zeros((N, na))], axis=1)
        else:
            raise ModelError(f"output {name!r}: not a plant output the robustness study can "
                             "rebuild for another parameter set")
        Cs.append(c)
        Ds.append(d)
    A = np.concatenate([np.concatenate([np.zeros((N, n, n)), np.broadcast_to(np.eye(n), (N, n, n))], 2),
                        np.concatenate([A21, A22], 2)], axis=1)
    B = np.concatenate([np.concatenate([F, np.zeros((N, n, na))], 2), B2], axis=1)
    return A, B, np.stack(Cs, axis=1), np.stack(Ds, axis=1)


def _closed_loops(model, a, controller, seat, n_ground):
    """Batched closed loops runway -> seat: (Acl, Bcl, Ccl, Dcl)."""
    ys = list(controller.input_labels)
    A, B, C, D = _rows(model, a, ys + [seat])
    if controller.isdtime(strict=True):            # the plants discretised exactly (ZOH)
        A, B = _zoh_batched(A, B, controller.dt)
    Cy, Dy, Cz, Dz = C[:, :-1], D[:, :-1], C[:, -1:], D[:, -1:]
    Br, Bu = B[..., :n_ground], B[..., n_ground:]
    Dyr, Dyu, Dzr, Dzu = Dy[..., :n_ground], Dy[..., n_ground:], Dz[..., :n_ground], Dz[..., n_ground:]
    Ac, Bc, Cc, Dc = (np.asarray(M, dtype=float) for M in
                      (controller.A, controller.B, controller.C, controller.D))
    N, nc, nu = A.shape[0], Ac.shape[0], Bu.shape[2]
    Ac, Bc, Cc = Ac.reshape(nc, nc), Bc.reshape(nc, len(ys)), Cc.reshape(nu, nc)
    Zi = np.linalg.inv(np.eye(nu) - Dc @ Dyu)                 # u = Zi (Cc xc + Dc (Cy X + Dyr r))
    Ux, Uc, Ur = Zi @ Dc @ Cy, Zi @ Cc, Zi @ Dc @ Dyr
    Acl = np.concatenate([np.concatenate([A + Bu @ Ux, Bu @ Uc], 2),
                          np.concatenate([Bc @ (Cy + Dyu @ Ux), np.broadcast_to(Ac, (N, nc, nc))
                                          + Bc @ Dyu @ Uc], 2)], axis=1)
    Bcl = np.concatenate([Br + Bu @ Ur, Bc @ (Dyr + Dyu @ Ur)], axis=1)
    Ccl = np.concatenate([Cz + Dzu @ Ux, Dzu @ Uc], axis=2)
    Dcl = Dzr + Dzu @ Ur
    return Acl, Bcl, Ccl, Dcl


def _zoh_batched(A, B, dt):
    """Zero-order-hold discretisation of a batch: ``expm([[A, B], [0, 0]] dt)``."""
    import scipy.linalg

    N, n, m = B.shape
    M = np.zeros((N, n + m, n + m))
    M[:, :n, :n], M[:, :n, n:] = A * dt, B * dt
    E = scipy.linalg.expm(M)
    return E[:, :n, :n], E[:, :n, n:]


def _seat_aw(Acl, Bcl, Ccl, Dcl, f, delays, gt, w2, chunk: int = 8, dt=None):
    """Seat a_w (m/s^2) of each closed loop: sqrt(int |W|^2 |sum_i H_i e^{-jw tau_i}|^2 G_t df).

    The responses from each loop's eigendecomposition, batched over the loops;
    a loop whose eigenvectors are ill-conditioned is solved frequency by frequency."""
    s = 2j * np.pi * f
    phase = np.exp(-s[:, None] * delays[None, :])            # (F, ng): one track, delayed
    if dt:                                                   # a sampled loop: z = e^{j w dt}
        s = np.exp(s * dt)
    N, ns = Acl.shape[0], Acl.shape[1]
    out = np.empty(N)
    for start in range(0, N, chunk):
        sl = slice(start, min(start + chunk, N))
        ev, V = np.linalg.eig(Acl[sl])
        cond = np.linalg.cond(V)
        Bm = np.linalg.solve(V, Bcl[sl].astype(complex))             # (c, ns, ng)
        Cm = (Ccl[sl] @ V)[:, 0]                                     # (c, ns)
        R = 1.0 / (s[None, None, :] - ev[:, :, None])                # (c, ns, F)
        H = np.einsum("cj,cjg,cjf,fg->cf", Cm, Bm, R, phase, optimize=True)
        H += np.einsum("cg,fg->cf", Dcl[sl][:, 0], phase)
        for k in np.flatnonzero(~(cond < 1e8)):
            i = start + k
            H[k] = [(Ccl[i] @ np.linalg.solve(sk * np.eye(ns) - Acl[i], Bcl[i] @ ph))[0]
                    + Dcl[i][0] @ ph for sk, ph in zip(s, phase)]
        y = w2[None] * np.abs(H) ** 2 * gt[None]
        out[sl] = np.sqrt(np.maximum(np.trapezoid(y, f, axis=1), 0.0))
    return out


# ---------------------------------------------------------------------------
# the study


@dataclass(frozen=True, eq=False)
class RobustnessResult(Result):
    """A design's closed loop over a parameter box.

    Attributes
    ----------
    design : str
        Design name.
    box : ParameterBox
    points : ndarray, shape (N, p)
        The points (range units: SI values, factors for groups).
    kind : tuple of str
        ``"nominal"``, ``"vertex"``, ``"grid"`` or ``"sample"`` per point.
    max_real_pole : ndarray, shape (N,)
        Largest real part of the closed-loop poles (1/s).
    stable : ndarray of bool, shape (N,)
    a_w : ndarray, shape (N,)
        Seat ``a_w`` (m/s^2) with the design (NaN where unstable).
    passive_a_w : ndarray, shape (N,)
        Seat ``a_w`` (m/s^2) of the passive aircraft at each point.
    roughness_class : str
    speed : float
        m/s.
    timings : dict
        Seconds spent assembling, on poles and on the a_w integrals.
    """

    design: str
    box: ParameterBox
    points: np.ndarray
    kind: tuple
    max_real_pole: np.ndarray
    stable: np.ndarray
    a_w: np.ndarray
    passive_a_w: np.ndarray
    roughness_class: str = "C"
    speed: float = 10.0
    timings: dict = field(default_factory=dict)

    @property
    def nominal(self) -> int:
        """Index of the nominal point.

        Returns
        -------
        int
        """
        return self.kind.index("nominal")

    @property
    def worst(self) -> int:
        """Index of the worst point: the least stable if any is unstable, else the largest a_w.

        Returns
        -------
        int
        """
        if not self.stable.all():
            return int(np.argmax(self.max_real_pole))
        return int(np.nanargmax(self.a_w))

    @property
    def reduction(self) -> np.ndarray:
        """Seat a_w reduction against passive at each point (-; 0.3 is 30 % lower).

        Returns
        -------
        ndarray, shape (N,)
        """
        return 1.0 - self.a_w / self.passive_a_w

    def values_at(self, i: int) -> dict[str, float]:
        """The parameter values of point ``i`` (range units).

        Parameters
        ----------
        i : int

        Returns
        -------
        dict of str to float
        """
        return {n: float(v) for n, v in zip(self.box.names, self.points[i])}

    def table(self) -> list[dict]:
        """The nominal and the worst point, as rows.

        Returns
        -------
        list of dict
            ``point`` (``"nominal"``, ``"worst"``), each parameter's value,
            ``stable``, ``max_real_pole`` (1/s), ``a_w``, ``passive_a_w``
            (m/s^2), ``reduction`` (-).
        """
        rows = []
        for label, i in (("nominal", self.nominal), ("worst", self.worst)):
            rows.append({"point": label, **self.values_at(i), "stable": bool(self.stable[i]),
                         "max_real_pole": float(self.max_real_pole[i]), "a_w": float(self.a_w[i]),
                         "passive_a_w": float(self.passive_a_w[i]),
                         "reduction": float(self.reduction[i])})
        return rows

    def text(self) -> str:
        """Summary: how many points, how many stable, nominal and worst.

        Returns
        -------
        str
        """
        head = (f"design {self.design!r} over {len(self.kind)} points of the box "
                f"({sum(k == 'vertex' for k in self.kind)} vertices), ISO 8608 class "
                f"{self.roughness_class} at {self.speed:g} m/s: "
                f"{int(self.stable.sum())} stable\n")
        names = list(self.box.names)
        rows = [[r["point"]] + [f"{r[n]:.4g}" for n in names]
                + [("yes" if r["stable"] else "NO"), f"{r['max_real_pole']:.3g}", f"{r['a_w']:.4f}",
                   f"{r['passive_a_w']:.4f}", f"{100 * r['reduction']:.1f}"] for r in self.table()]
        return head + text_table(["point", *names, "stable", "max Re (1/s)", "a_w (m/s^2)",
                                  "passive", "reduction (%)"], rows)


def robustness_result_plot(result, *, ax=None, fig=None):
    """Seat a_w at every point against the passive one, nominal and worst marked.

    Parameters
    ----------
    result : RobustnessResult
        What to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
        Active against passive seat ``a_w`` (m/s^2), one marker per
        point (vertices, grid, samples told apart), the nominal and worst
        points ringed, and the line of no change.
    """
    from ..plotting import STYLES, control_plot

    ax = plot_axes(ax, fig)
    lines = []
    for k, what in enumerate(("vertex", "grid", "sample")):
        sel = np.array([x == what for x in result.kind])
        if sel.any():
            lines.extend(ax.plot(result.passive_a_w[sel], result.a_w[sel], ls="none",
                                 marker="osx"[k], color=STYLES[k][0], ms=4, label=what))
    for i, label, color in ((result.nominal, "nominal", "k"), (result.worst, "worst", "C3")):
        lines.extend(ax.plot([result.passive_a_w[i]], [result.a_w[i]], ls="none", marker="o",
                             mfc="none", mec=color, ms=10, label=label))
    lo = float(np.nanmin(np.r_[result.passive_a_w, result.a_w]))
    hi = float(np.nanmax(np.r_[result.passive_a_w, result.a_w]))
    lines.extend(ax.plot([lo, hi], [lo, hi], color="0.6", lw=0.8))
    ax.set_xlabel("passive seat a_w (m/s²)")
    ax.set_ylabel(f"seat a_w with {result.design} (m/s²)")
    ax.set_title(f"design {result.design!r} over the parameter box [robustness_study]",
                 fontsize="medium")
    ax.grid(alpha=0.3)
    legend = ax.legend(fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def _controller_of(design):
    inner = getattr(design, "design", None)
    d = inner if inner is not None and hasattr(inner, "controller") else design
    if not hasattr(d, "controller") or not hasattr(d, "plant"):
        raise TypeError(f"design: expected an ActiveDesign (or a robust design carrying one), "
                        f"got {type(design).__name__}")
    return d


def _study(box, designs, points, kind, roughness_class, speed, n_freq, occupant):
    import time

    model = box.model
    desc = model.description
    t0 = time.perf_counter()
    sd = sweep_design(desc, box.assignments(points), what="box point")
    a = assemble(desc, sd.values)
    t1 = time.perf_counter()
    seat = role_outputs(model, occupant)["seat"]
    if seat is None:
        raise ModelError("model: the robustness study needs an occupant (the seat a_w)")
    geo = runway_geometry(model)
    delays = np.array([dict(zip(geo.inputs, geo.delays(speed))).get(g, 0.0)
                       for g in model.ground_inputs])
    f = np.logspace(math.log10(_BAND_HZ[0]), math.log10(_BAND_HZ[1]), n_freq)
    gt = iso8608_psd(f / speed, roughness_class) / speed
    w2 = np.abs(weighting("Wk")(2j * np.pi * f)) ** 2
    ng = len(model.ground_inputs)
    out = []
    tp = ta = 0.0
    for d in designs:
        s0 = time.perf_counter()
        Acl, Bcl, Ccl, Dcl = _closed_loops(model, a, d.controller, seat, ng)
        lam = np.linalg.eigvals(Acl)
        dt = d.controller.dt if d.controller.isdtime(strict=True) else None
        # largest real part of the (s-plane equivalent, ln|z| / dt) closed-loop poles, 1/s
        mr = (np.log(np.abs(lam)).max(axis=1) / dt) if dt else lam.real.max(axis=1)
        s1 = time.perf_counter()
        aw = np.full(mr.size, np.nan)
        ok = mr < 0
        if ok.any():
            aw[ok] = _seat_aw(Acl[ok], Bcl[ok], Ccl[ok], Dcl[ok], f, delays, gt, w2, dt=dt)
        tp += s1 - s0
        ta += time.perf_counter() - s1
        out.append((mr, aw))
    return out, {"assemble": t1 - t0, "poles": tp, "a_w": ta}


def _zero_controller(model, names, dt=0):
    """The zero controller (the passive aircraft) on the same sensors and time base."""
    m = len(model.actuators)
    return control.ss(np.zeros((0, 0)), np.zeros((0, len(names))), np.zeros((m, 0)),
                      np.zeros((m, len(names))), dt if dt else 0,
                      inputs=list(names), outputs=list(model.actuators))


def _points(box, levels, samples, seed):
    pts = [box.nominal_point[None], box.vertices()]
    kind = ["nominal"] + ["vertex"] * pts[1].shape[0]
    if levels is not None and levels > 2:
        g = box.grid(levels)
        inner = [not np.any(np.all(np.isclose(v, pts[1]), axis=1)) for v in g]
        g = g[np.array(inner, bool)]
        pts.append(g)
        kind += ["grid"] * g.shape[0]
    if samples:
        pts.append(box.sample(samples, seed))
        kind += ["sample"] * samples
    return np.vstack(pts), tuple(kind)


def robustness_study(design, box: ParameterBox, *, levels: int | None = 3, samples: int = 0,
                     seed: int = 0, roughness_class: str = "C", speed: float = 10.0,
                     n_freq: int = 1500, occupant: str | None = None) -> RobustnessResult:
    r"""Closed-loop stability and seat a_w of a design over a parameter box, batched.

    Parameters
    ----------
    design : ActiveDesign or a robust design carrying one (``.design``)
        Designed on ``box.model``; its controller is kept fixed.
    box : ParameterBox
        The uncertain parameters (:func:`parameter_box`).
    levels : int or None, optional
        Values per parameter of a full grid (corners included), >= 2; default
        3 (the corners and the middles). ``None``: the vertices only.
    samples : int, optional
        Extra uniform random points inside the box (default none).
    seed : int, optional
        Seed of those samples.
    roughness_class : str, optional
        ISO 8608 class of the runway (default ``"C"``).
    speed : float, optional
        Taxi speed (m/s), > 0; default 10.
    n_freq : int, optional
        Points of the log frequency grid of the a_w integral over 0.5-80 Hz
        (the band of :func:`aircraft_ss.random_runway_rms`), >= 100;
        default 1500.
    occupant : str, optional
        Whose seat; default the first declared.

    Returns
    -------
    RobustnessResult
        Point 0 is the nominal model, then the vertices, the grid, the
        samples; ``worst`` indexes the worst point. For a sampled design
        (:func:`aircraft_ss.active.sampled.discretize`) each plant is
        discretised exactly (zero-order hold, one batched matrix
        exponential), ``max_real_pole`` is ``ln|z| / dt`` of the largest
        pole and the responses are taken at ``z = exp(j 2 pi f dt)``.

    Raises
    ------
    ModelError
        For a point where the model is not valid (named by its values).

    Notes
    -----
    For the plant of each point (the matrices of all points assembled at
    once), the controller :math:`\dot x_c = A_c x_c + B_c y`,
    :math:`u = C_c x_c + D_c y` (the package's sign: ``u`` is the actuator
    force itself) and :math:`y = C_y X + D_{yr} r + D_{yu} u` give the closed
    loop with :math:`u = Z^{-1}(C_c x_c + D_c C_y X + D_c D_{yr} r)`,
    :math:`Z = I - D_c D_{yu}`; its poles come from one batched
    ``numpy.linalg.eigvals``. The seat ``a_w`` is

    .. math::

        a_w^2 = \int_{0.5\,Hz}^{80\,Hz} |W_k(f)|^2\,\Big|\sum_i H_i(j2\pi f)\,
        e^{-j 2\pi f \tau_i}\Big|^2 G_t(f)\, df,

    :math:`H_i` the closed-loop response of the seat acceleration to tyre
    :math:`i`'s runway height, :math:`\tau_i` its wheelbase delay,
    :math:`G_t(f) = G_d(f/V)/V` the ISO 8608 spectrum at speed :math:`V`
    (trapezoidal rule on the log grid; the responses from each closed loop's
    eigendecomposition, or by direct solves where it is ill-conditioned).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import skyhook_design
    >>> model = paper_model()
    >>> box = parameter_box(model, {"k_fs": (25e3, 40e3), "m_h": (4.0, 7.0)})
    >>> r = robustness_study(skyhook_design(model), box, levels=None)
    >>> len(r.kind), bool(r.stable.all()), bool(r.a_w[r.worst] >= r.a_w[r.nominal])
    (5, True, True)
    """
    d = _controller_of(design)
    if d.plant.model is not box.model and d.plant.model.n != box.model.n:
        raise ValueError("design: built for another model than the box's")
    iso8608_level(roughness_class, "roughness_class")
    speed = check_speed(speed)
    if isinstance(n_freq, bool) or not isinstance(n_freq, (int, np.integer)) or n_freq < 100:
        raise ValueError(f"n_freq: must be an integer >= 100, got {n_freq!r}")
    if levels is not None and (isinstance(levels, bool) or not isinstance(levels, (int, np.integer))
                               or levels < 2):
        raise ValueError(f"levels: must be None or an integer >= 2, got {levels!r}")
    points, kind = _points(box, levels, samples, seed)
    passive = type("Passive", (), {"controller": _zero_controller(box.model, d.controller.input_labels,
                                                                    d.controller.dt)})
    (res, base), timings = _study(box, [d, passive], points, kind, roughness_class.strip().upper(),
                                  speed, int(n_freq), occupant)
    mr, aw = res
    return RobustnessResult(d.name, box, points, kind, mr, mr < 0, aw, base[1],
                            roughness_class.strip().upper(), speed, timings)
