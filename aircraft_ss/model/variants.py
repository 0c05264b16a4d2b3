"""Model variants: the same description with bodies removed or held (full, vertical, aircraft, pilot)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from ..exceptions import ModelError
from .description import GROUND, Description, GearRole, OccupantRole
from .roles import topology

__all__ = ['VARIANTS', 'make_variant']

#: Variants every description offers.
VARIANTS = ("full", "vertical", "aircraft", "pilot")

#: Name of the ground input that replaces the fuselage floor in the "pilot" variant.
FLOOR = "floor"


# ---------------------------------------------------------------------------
# variants


def subset(desc: Description, keep: set[str], floor: Mapping[str, str] | None = None) -> Description:
    """A description with only the bodies in ``keep`` and what still joins them.

    Parameters
    ----------
    desc : Description
        The description.
    keep : set of str
        The bodies (DOF names) to keep; links to removed bodies go.
    floor : mapping of str to str, optional
        Where the fuselage is removed, the ground input that each fuselage
        point becomes (default ``"floor"`` for every point).

    Returns
    -------
    Description
        The variants of :func:`make_variant` are built with it.
    """
    bodies = tuple(b for b in desc.bodies if b.name in keep)
    fus = dict(desc.fuselage)
    beams = tuple(b for b in desc.beams if set(b.dofs) <= keep)
    if fus and fus.get("beam") and fus["beam"] not in {b.name for b in beams}:
        fus = {}
    elif fus and not fus.get("beam") and fus["bounce"] not in keep:
        fus = {}
    elif fus:
        for role in ("pitch", "roll"):
            if fus[role] not in keep:
                fus[role] = None
    points = ()
    if fus:
        points = tuple(
            replace(p,
                    x_parameter=p.x_parameter if fus["pitch"] or fus.get("beam") else None,
                    x_sign=p.x_sign if fus["pitch"] or fus.get("beam") else 0.0,
                    z_parameter=p.z_parameter if fus["roll"] else None,
                    z_sign=p.z_sign if fus["roll"] else 0.0)
            for p in desc.points)
    point_names = {p.name for p in desc.points}

    def place(p):
        if p in point_names and not fus:
            return GROUND + (floor or {}).get(p, FLOOR)
        if p in point_names or p.startswith(GROUND) or p in keep:
            return p
        return None  # a removed body

    links = []
    for link in desc.links:
        top, bottom = place(link.top), place(link.bottom)
        if top is None or bottom is None:
            continue
        if top.startswith(GROUND) and bottom.startswith(GROUND):
            continue
        links.append(replace(link, top=top, bottom=bottom))
    used = {b.parameter for b in bodies}
    for beam in beams:
        used |= set(beam.stations) | set(beam.EI) | set(beam.mass_per_length)
    for p in points:
        used |= {p.x_parameter, p.z_parameter}
    for link in links:
        used |= {link.k_parameter, link.c_parameter}
    params = {k: v for k, v in desc.parameters.items() if k in used}
    return replace(desc, bodies=bodies, fuselage=fus, points=points, links=tuple(links),
                   parameters=params, beams=beams)


def make_variant(desc: Description, variant: str) -> Description:
    """A variant of a description, derived from it (never retyped).

    Parameters
    ----------
    desc : Description
        The full description.
    variant : {"full", "vertical", "aircraft", "pilot"}
        ``"full"``: as described. ``"vertical"``: pitch and roll held at zero
        (the bounce DOFs only). ``"aircraft"``: the occupant bodies (those
        attached to the structure only through fuselage points) and their links
        removed. ``"pilot"``: the occupant alone, with each link to a fuselage
        point attached to a prescribed floor motion, the ground input ``"floor"``
        (held at zero for modes: seat on a rigid floor).

    Returns
    -------
    Description
    """
    if variant not in VARIANTS:
        raise ModelError(f"unknown variant {variant!r}; choose one of {', '.join(VARIANTS)}")
    names = set(desc.dofs)
    if variant == "full":
        return desc
    if variant == "vertical":
        held = {desc.fuselage.get("pitch"), desc.fuselage.get("roll")}
        return subset(desc, names - held)
    topo = topology(desc)
    occupant = set(topo.occupant_bodies)
    if not occupant:
        raise ModelError(f"{desc.source}: variant {variant!r} needs an occupant (pilot) in the model")
    roles = [OccupantRole(o.name, o.bodies, o.point, o.label) for o in topo.occupants]
    gears = tuple(GearRole(g.name, g.tyre_link, g.strut, g.label, g.oleo, g.tyre_law) for g in topo.gears)
    if variant == "aircraft":
        return replace(subset(desc, names - occupant), occupants=(), gears=gears)
    # the "pilot" variant: one floor input per fuselage point that carries an occupant
    points = {p.name for p in desc.points}
    used = list(dict.fromkeys(
        end for link in desc.links for end in (link.top, link.bottom)
        if end in points and {link.top, link.bottom} & occupant))
    floor = {p: FLOOR if len(used) == 1 else f"{FLOOR}_{p}" for p in used}
    roles = tuple(replace(r, point=GROUND + floor[r.point]) for r in roles)
    return replace(subset(desc, occupant, floor), occupants=roles, gears=())
