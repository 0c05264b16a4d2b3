"""Mass, centre of gravity and inertia of any model, from its matrices and its roles.

The rigid-body motions of the free aircraft (every link to the ground
removed) span the null space of its stiffness matrix. Among them the model
is asked for three, defined by how its fuselage points move (a point at
``x`` aft and ``z`` left of the reference point):

- heave ``h``: every point and every body up by 1 m;
- pitch ``p``: every point up by ``x`` (per rad, aft up);
- roll ``q``: every point up by ``z`` (per rad, left up).

With the mass matrix ``M`` the total mass is ``m = h' M h``, the first
moments ``h' M p = m x_cg`` and ``h' M q = m z_cg``, the inertias about the
reference point ``p' M p`` and ``q' M q`` (parallel axes to the centre of
gravity: ``- m x_cg^2``, ``- m z_cg^2``). This holds for a rigid fuselage
and for a beam (its consistent mass matrix integrates the shell exactly), and
counts every body: tyres, gears and occupants. Each group's share (the
structure, each gear's tyre, each occupant) is the same form restricted to
its DOFs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import text_table
from ..exceptions import ModelError
from ..results import Result
from .gearlaws import G

if TYPE_CHECKING:  # pragma: no cover
    from .core import Model

__all__ = ["MassProperties", "mass_properties"]


@dataclass(frozen=True, eq=False)
class MassProperties(Result):
    """Weight-and-balance figures of a model.

    Attributes
    ----------
    model : str
        Model name and variant.
    mass : float
        Total mass (kg).
    x_cg : float
        Centre of gravity aft of the reference point (m); NaN without pitch.
    z_cg : float
        Centre of gravity left of the centre line (m); NaN without roll.
    pitch_inertia : float
        Pitch moment of inertia about the centre of gravity (kg*m^2); NaN
        without pitch.
    roll_inertia : float
        Roll moment of inertia about the longitudinal axis through the
        centre of gravity (kg*m^2); NaN without roll.
    groups : tuple of (str, float, float)
        ``(group, mass in kg, x of its centre of gravity in m aft)``: the
        fuselage structure, each gear's tyre body, each occupant.
    """

    model: str
    mass: float
    x_cg: float
    z_cg: float
    pitch_inertia: float
    roll_inertia: float
    groups: tuple = ()

    def table(self) -> list[dict]:
        """One row per group and a total row.

        Returns
        -------
        list of dict
            ``group``, ``mass`` (kg) and ``x_cg`` (m aft of the reference
            point; NaN without pitch).
        """
        rows = [{"group": g, "mass": m, "x_cg": x} for g, m, x in self.groups]
        return rows + [{"group": "total", "mass": self.mass, "x_cg": self.x_cg}]

    def column_units(self) -> dict:
        """Units of the table's columns.

        Returns
        -------
        dict
        """
        return {"group": "", "mass": "kg", "x_cg": "m"}

    def text(self) -> str:
        """Summary and table, for the CLI and the report.

        Returns
        -------
        str
        """
        def fmt(v, unit, spec=".4f"):
            return "n/a" if np.isnan(v) else f"{v:{spec}} {unit}"

        rows = [(r["group"], f"{r['mass']:.6g}", "" if np.isnan(r["x_cg"]) else f"{r['x_cg']:+.4f}")
                for r in self.table()]
        lines = [f"Mass properties of {self.model}",
                 f"  total mass {self.mass:.6g} kg (weight {self.mass * G / 1e3:.4g} kN)",
                 f"  centre of gravity {fmt(self.x_cg, 'm')} aft, {fmt(self.z_cg, 'm')} left "
                 "of the reference point",
                 f"  pitch inertia about the CG {fmt(self.pitch_inertia, 'kg*m^2', '.6g')}, "
                 f"roll inertia {fmt(self.roll_inertia, 'kg*m^2', '.6g')}", "",
                 text_table(("group", "mass (kg)", "x_cg aft (m)"), rows)]
        return "\n".join(lines)


def mass_properties_plot(result, *, ax=None, fig=None):
    """Bar chart of the group masses (kg, log scale).

    Parameters
    ----------
    result : MassProperties
        What to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
    """
    from ..results import finish_plot, plot_axes

    ax = plot_axes(ax, fig)
    names = [g for g, _, _ in result.groups]
    bars = ax.bar(range(len(names)), [m for _, m, _ in result.groups])
    ax.set_xticks(range(len(names)), names, rotation=30, ha="right")
    ax.set_yscale("log")
    return finish_plot(ax, list(bars), xlabel="group", ylabel="mass (kg)",
                       title=f"{result.model}: total {result.mass:.5g} kg", legend=False, grid=False)


def _point_positions(model: Model) -> np.ndarray:
    """(n_points, 2): x aft and z left of every fuselage point (m)."""
    desc = model.description
    values = model.parameters
    out = []
    for name in model.points:
        pt = desc.point(name)
        x = pt.x_sign * values[pt.x_parameter] if pt.x_parameter else 0.0
        z = pt.z_sign * values[pt.z_parameter] if pt.z_parameter else 0.0
        out.append((x, z))
    return np.array(out, dtype=float).reshape(-1, 2)


def mass_properties(model: Model) -> MassProperties:
    """Total mass, centre of gravity and pitch and roll inertias of a model (beam models included).

    Parameters
    ----------
    model : Model
        A model with a fuselage (the ``"full"``, ``"vertical"`` or
        ``"aircraft"`` variants); see the module notes for the method.

    Returns
    -------
    MassProperties
        Masses in kg, positions in m (aft, left of the reference point),
        inertias in kg*m^2 about the centre of gravity.

    Raises
    ------
    ModelError
        For a model without the fuselage role (``[fuselage]``) or without
        fuselage points.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> mp = mass_properties(paper_model())
    >>> print(f"{mp.mass:.2f} kg, CG {mp.x_cg:+.4f} m aft")
    22725.67 kg, CG -0.0233 m aft
    """
    topo = model.topology
    if not topo.structure_dofs:
        raise ModelError(f"mass properties need the fuselage role ([fuselage] bounce/pitch/roll or "
                         f"beam); the {model.variant!r} variant of {model.description.name!r} has none")
    if not model.points:
        raise ModelError("mass properties need fuselage points ([points]) to define the axes")
    par = model.parameters
    K = model.K.copy()
    for j, lk in enumerate(model.description.links):
        if np.any(model.G[j]):  # a link to the ground: removed, the aircraft set free
            K -= par[lk.k_parameter] * np.outer(model.U[j], model.U[j])
    d = np.sqrt(np.diag(model.M))
    w, v = np.linalg.eigh(K / np.outer(d, d))
    R = v[:, w < 1e-9 * max(w.max(), 1.0)] / d[:, None]  # rigid-body motions of the free aircraft
    pos = _point_positions(model)
    PR = model.P @ R
    ones = np.ones(len(model.points))

    def motion(target):
        c, *_ = np.linalg.lstsq(PR, target, rcond=None)
        ok = np.allclose(PR @ c, target, atol=1e-9 * max(np.abs(target).max(), 1.0))
        return R @ c if ok and np.ptp(target) + abs(target).max() > 0 else None

    h = motion(ones)
    if h is None:
        raise ModelError("mass properties: the model has no rigid heave of its fuselage points")
    p = motion(pos[:, 0]) if np.ptp(pos[:, 0]) > 0 else None
    q = motion(pos[:, 1]) if np.ptp(pos[:, 1]) > 0 else None
    M = model.M
    m = float(h @ M @ h)
    x_cg = float(h @ M @ p) / m if p is not None else np.nan
    z_cg = float(h @ M @ q) / m if q is not None else np.nan
    Ip = float(p @ M @ p) - m * x_cg ** 2 if p is not None else np.nan
    Ir = float(q @ M @ q) - m * z_cg ** 2 if q is not None else np.nan
    groups = [("fuselage structure", list(topo.structure_dofs))]
    groups += [(f"gear {g.name} (tyre)", [g.tyre]) for g in topo.gears]
    groups += [(f"occupant {o.name}", list(o.bodies)) for o in topo.occupants]
    rows = []
    for label, dofs in groups:
        idx = [model.index(dd) for dd in dofs]
        hg = np.zeros(model.n)
        hg[idx] = h[idx]
        mg = float(hg @ M @ hg)
        xg = float(hg @ M @ p) / mg if p is not None and mg > 0 else np.nan
        rows.append((label, mg, xg))
    return MassProperties(f"{model.description.name} ({model.variant})", m, x_cg, z_cg, Ip, Ir,
                          tuple(rows))
