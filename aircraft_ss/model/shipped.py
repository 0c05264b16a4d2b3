"""The models the package ships: the paper's aircraft-and-pilot model, the flexible fuselage, and the loader
of model files."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np

from ..exceptions import ModelError
from .core import Model
from .description import Body, Description, Parameter
from .reader import parse_description, read_description, tomllib
from .variants import make_variant, subset

__all__ = ['paper_model', 'load_model', 'paper_results', 'paper_description', 'flexible_description',
           'flexible_model', 'rigid_counterpart', 'FLEXIBLE_FILE']


def load_model(path: str | Path, variant: str = "full") -> Model:
    """Load a model description file (TOML) and build its model.

    Parameters
    ----------
    path : str or pathlib.Path
        The description file; see ``docs/model-format.md``.
    variant : {"full", "vertical", "aircraft", "pilot"}
        Which variant to build (see :func:`make_variant`).

    Returns
    -------
    Model

    Raises
    ------
    ModelError
        If the file is invalid (the message names the file and the entry), or
        the model has a free body.
    """
    return Model(make_variant(read_description(path), variant), variant)


def paper_description() -> Description:
    """The shipped description of the reference paper's model (with its errata corrected)."""
    text = resources.files("aircraft_ss").joinpath("data/paper.toml").read_text(encoding="utf-8")
    return parse_description(text, "aircraft_ss/data/paper.toml")


def paper_model(variant: str = "full", **values: float) -> Model:
    """The reference paper's aircraft-and-pilot model.

    Parameters
    ----------
    variant : {"full", "vertical", "aircraft", "pilot"}
        ``"full"`` is the 11-DOF model of the paper's Eq. (6); ``"vertical"``
        the 9-DOF bounce model of its Fig. 9; ``"aircraft"`` the 6-DOF aircraft
        alone; ``"pilot"`` the 5-DOF pilot on a rigid floor.
    **values : float
        Parameters to change, by path or symbol, in SI (``k_fs=40e3``).

    Returns
    -------
    Model

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> paper_model("vertical").dofs
    ('y_tn', 'y_tl', 'y_tr', 'y_f', 'y_s', 'y_p', 'y_l', 'y_u', 'y_h')
    """
    desc = paper_description()
    if values:
        desc = desc.with_values(values)
    return Model(make_variant(desc, variant), variant)


def paper_results() -> Mapping[str, object]:
    """Published results of the reference paper (Table 2, figure notes), as data.

    Returns
    -------
    dict
        The contents of ``aircraft_ss/data/paper_results.toml``; frequencies in Hz.
    """
    text = resources.files("aircraft_ss").joinpath("data/paper_results.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)

#: The shipped file, relative to the package.
FLEXIBLE_FILE = "data/flexible.toml"


def flexible_description(occupants: Iterable[str] | None = None) -> Description:
    """The shipped flexible-fuselage description, optionally with fewer occupants.

    Parameters
    ----------
    occupants : iterable of str, optional
        Names of the occupants to keep (``["pilot"]``); the others' bodies and
        links are removed. Default: all (pilot, front, mid, aft).

    Returns
    -------
    Description

    Raises
    ------
    ModelError
        For an occupant name the model does not have (the message lists them).

    Examples
    --------
    >>> from aircraft_ss.model.shipped import flexible_description
    >>> [o.name for o in flexible_description(["pilot"]).occupants]
    ['pilot']
    """
    text = resources.files("aircraft_ss").joinpath(FLEXIBLE_FILE).read_text(encoding="utf-8")
    desc = parse_description(text, f"aircraft_ss/{FLEXIBLE_FILE}")
    if occupants is None:
        return desc
    keep = list(occupants)
    have = {o.name: o for o in desc.occupants}
    for name in keep:
        if name not in have:
            raise ModelError(f"{desc.source}: no occupant {name!r}; the model has {', '.join(have)}")
    drop = {b for name, o in have.items() if name not in keep for b in o.bodies}
    sub = subset(desc, set(desc.dofs) - drop)
    used = {e for link in sub.links for e in (link.top, link.bottom)}
    points = tuple(p for p in sub.points if p.name in used)
    params = {k: v for k, v in sub.parameters.items()
              if not k.startswith("points.") or any(k.startswith(f"points.{p.name}.") for p in points)}
    return replace(sub, points=points, parameters=params,
                   occupants=tuple(o for o in desc.occupants if o.name in keep))


def flexible_model(variant: str = "full", occupants: Iterable[str] | None = None,
                   **values: float) -> Model:
    """The shipped flexible-fuselage aircraft with its pilot and passengers.

    Parameters
    ----------
    variant : {"full", "vertical", "aircraft", "pilot"}
        See :func:`aircraft_ss.model.make_variant` (``"vertical"`` holds the
        roll DOF only: the beam carries bounce, pitch and bending).
    occupants : iterable of str, optional
        Occupants to keep (default all: ``pilot``, ``front``, ``mid``, ``aft``).
    **values : float
        Parameters to change, by path or symbol, in SI (``EI_f=4e8``, N*m^2).

    Returns
    -------
    Model

    Examples
    --------
    >>> from aircraft_ss.model.shipped import flexible_model
    >>> model = flexible_model()
    >>> model.n, [o.name for o in model.topology.occupants]
    (46, ['pilot', 'front', 'mid', 'aft'])
    """
    desc = flexible_description(occupants)
    if values:
        desc = desc.with_values(values)
    return Model(make_variant(desc, variant), variant)


def rigid_counterpart(desc: Description, bounce: str = "bounce", pitch: str = "pitch") -> Description:
    """The rigid-fuselage limit of a beam description (``EI -> infinity``).

    The beam becomes a bounce body with its mass and a pitch body with its
    second moment of mass about the reference point (``x = 0``), which must be
    its centre of mass; the points keep their positions and the links their
    ends, so the description is the rigid model the beam model converges to.

    Parameters
    ----------
    desc : Description
        A description with a beam fuselage (``[fuselage] beam``).
    bounce, pitch : str, optional
        Names of the new bounce (m) and pitch (rad) DOFs.

    Returns
    -------
    Description
        Bodies: the others in their order, then ``bounce`` (kg) and ``pitch``
        (kg*m^2); parameters ``bodies.<bounce>.mass`` (symbol ``m_f``) and
        ``bodies.<pitch>.inertia`` (``I_z``).

    Raises
    ------
    ModelError
        If the description has no beam fuselage, or the beam's centre of mass
        is not at the reference point (relative offset above 1e-9).

    Examples
    --------
    >>> from aircraft_ss.model.shipped import flexible_description, rigid_counterpart
    >>> rigid = rigid_counterpart(flexible_description(["pilot"]))
    >>> print(f"{rigid.value('m_f'):.6g} kg, {rigid.value('I_z'):.6g} kg*m^2")
    22000 kg, 100000 kg*m^2
    """
    from .beam import beam_blocks

    name = desc.fuselage.get("beam") if desc.fuselage else None
    if not name:
        raise ModelError(f"{desc.source}: the model has no beam fuselage ([fuselage] beam)")
    b = [i for i, beam in enumerate(desc.beams) if beam.name == name][0]
    beam = desc.beams[b]
    idx, x, Kb, Mb = beam_blocks(desc)[b]
    t = np.zeros(len(idx))
    t[0::2] = 1.0
    p = np.zeros(len(idx))
    p[0::2] = x
    p[1::2] = 1.0
    mass, first, inertia = t @ Mb @ t, t @ Mb @ p, p @ Mb @ p
    if abs(first / mass) > 1e-9 * (x[-1] - x[0]):
        raise ModelError(f"{desc.source}: beams.{name}: its centre of mass is {first / mass:g} m aft "
                         f"of the reference point, not at it; a rigid counterpart needs it there")
    drop = set(beam.dofs)
    used = set(beam.stations) | set(beam.EI) | set(beam.mass_per_length) | {
        bd.parameter for bd in desc.bodies if bd.name in drop}
    params = {k: v for k, v in desc.parameters.items() if k not in used}
    mp, ip = f"bodies.{bounce}.mass", f"bodies.{pitch}.inertia"
    params[mp] = Parameter(mp, float(mass), "mass", f"{float(mass)!r} kg", "m_f", f"beams.{name}")
    params[ip] = Parameter(ip, float(inertia), "inertia", f"{float(inertia)!r} kg*m^2", "I_z",
                           f"beams.{name}")
    label = beam.label or name
    bodies = tuple(bd for bd in desc.bodies if bd.name not in drop) + (
        Body(bounce, mp, f"{label} bounce"), Body(pitch, ip, f"{label} pitch"))
    fus = {"bounce": bounce, "pitch": pitch, "roll": desc.fuselage.get("roll")}
    return replace(desc, bodies=bodies, fuselage=fus, parameters=params, beams=(),
                   name=f"{desc.name}_rigid", title=f"{desc.title} (rigid fuselage)")
