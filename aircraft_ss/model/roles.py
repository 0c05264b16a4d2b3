"""Roles in a model: which bodies are an occupant, which links make a gear.

Code after :class:`~aircraft_ss.model.Model` asks this module, never for DOF
names: "where does the pilot sit, which body is the head, which ground input
is under the left main tyre, which actuator drives the nose strut".

Roles are declared in the description file (``[occupants.<name>]`` and
``[gears.<name>]``, see ``docs/model-format.md``) or, for a file that declares
none, inferred from its links:

- an **occupant** is a group of translational bodies joined to each other by
  links and to the structure only through one fuselage point (the seat mount).
  Its seat is the body linked to that point; its bodies are ordered by their
  distance (in links) from the seat, ties in state order; its head is the last
  of them. The inferred name is the point's name without a ``_mount`` suffix.
- a **gear** is a tyre link (a translational body to a ground input) whose
  body is joined to a fuselage point (or the fuselage bounce body) by a strut
  link. The inferred name is the strut link's name.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from .._checks import suggest
from ..exceptions import ModelError
from .description import GROUND, Description, GearRole, OccupantRole

if TYPE_CHECKING:  # pragma: no cover
    from .core import Model

__all__ = ["Occupant", "Gear", "Topology", "topology", "infer_occupants", "infer_gears"]


@dataclass(frozen=True)
class Occupant:
    """A seated occupant: a chain of bodies from the seat up to the head.

    Attributes
    ----------
    name : str
        Occupant name (``"pilot"``).
    bodies : tuple of str
        Its DOFs (displacements in m, up positive), the seat first, the head last.
    seat_link : str
        The link between the seat body and its base.
    point : str or None
        The fuselage point the seat is mounted on; ``None`` where the model has
        no fuselage (the ``"pilot"`` variant), see ``floor_input``.
    floor_input : str or None
        The ground input (m) that stands for the floor where the model has no
        fuselage; ``None`` otherwise.
    label : str
        Human-readable name.
    """

    name: str
    bodies: tuple[str, ...]
    seat_link: str
    point: str | None
    floor_input: str | None
    label: str = ""

    @property
    def seat(self) -> str:
        """The seat body (DOF name)."""
        return self.bodies[0]

    @property
    def head(self) -> str:
        """The head body (DOF name)."""
        return self.bodies[-1]

    @property
    def title(self) -> str:
        """The label, or the name where there is none."""
        return self.label or self.name


@dataclass(frozen=True)
class Gear:
    """A landing gear: a tyre on the runway and a strut to the fuselage.

    Attributes
    ----------
    name : str
        Gear name (``"nose"``).
    tyre : str
        The tyre body (DOF name; displacement in m).
    tyre_link : str
        The tyre link (tyre body to the runway).
    strut : str
        The strut link (gear mount to tyre body).
    point : str or None
        The fuselage point of the gear mount; ``None`` where the strut is
        attached to the fuselage bounce body directly.
    ground : str
        The ground input under the tyre: the runway height (m).
    actuator : str or None
        The force input (N) acting in the strut, if the strut has one.
    label : str
        Human-readable name.
    oleo : mapping of str to float or None
        The gear's ``oleo`` law table in SI (see
        :class:`aircraft_ss.model.description.GearRole`), or None.
    tyre_law : mapping of str to float or None
        The gear's ``tyre_law`` table in SI, or None.
    node : str or None
        The deflection DOF (m) of the fuselage beam node the strut hangs
        from, where it is attached to a node instead of a point; else None.
    """

    name: str
    tyre: str
    tyre_link: str
    strut: str
    point: str | None
    ground: str
    actuator: str | None
    label: str = ""
    oleo: Mapping[str, float] | None = field(default=None, hash=False)
    tyre_law: Mapping[str, float] | None = field(default=None, hash=False)
    node: str | None = None

    @property
    def title(self) -> str:
        """The label, or the name where there is none."""
        return self.label or self.name

    @property
    def mount(self) -> str | None:
        """What the strut hangs from: the fuselage point, else the beam node DOF (None: the bounce body)."""
        return self.point or self.node


class Topology:
    """The roles of one model: its occupants, gears and fuselage DOFs.

    Parameters
    ----------
    occupants : sequence of Occupant
        In declaration order.
    gears : sequence of Gear
        In declaration order.
    fuselage : mapping
        ``{"bounce": dof, "pitch": dof or None, "roll": dof or None}``, empty
        for a model without a fuselage; a flexible fuselage adds
        ``"beam": name`` (its bounce and pitch are None).
    beam_dofs : sequence of str, optional
        The node DOFs of the fuselage beam (``w_1, psi_1, ...``), empty for
        a rigid fuselage.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> topo = paper_model().topology
    >>> topo.occupant().head, topo.occupant().point
    ('y_h', 'seat_mount')
    >>> [g.ground for g in topo.gears]
    ['r_n', 'r_l', 'r_r']
    """

    def __init__(self, occupants, gears, fuselage, beam_dofs=()):
        self.occupants: tuple[Occupant, ...] = tuple(occupants)
        self.gears: tuple[Gear, ...] = tuple(gears)
        self.fuselage = dict(fuselage)
        self.beam_dofs: tuple[str, ...] = tuple(beam_dofs)

    def occupant(self, name: str | None = None) -> Occupant:
        """One occupant by name; by default the only one, or the first declared.

        Parameters
        ----------
        name : str, optional
            Occupant name; ``None`` for the first.

        Returns
        -------
        Occupant

        Raises
        ------
        ModelError
            If the model has no occupant, or none of that name (the message
            lists the occupants there are).
        """
        if not self.occupants:
            raise ModelError("the model has no occupant")
        if name is None:
            return self.occupants[0]
        for occ in self.occupants:
            if occ.name == name:
                return occ
        raise ModelError(
            f"no occupant {name!r}; the model has {', '.join(o.name for o in self.occupants)}"
            + suggest(name, [o.name for o in self.occupants]))

    def gear(self, name: str) -> Gear:
        """One gear by name.

        Parameters
        ----------
        name : str
            Gear name (``"nose"``).

        Returns
        -------
        Gear

        Raises
        ------
        ModelError
            If there is no such gear (the message lists the gears there are).
        """
        for gear in self.gears:
            if gear.name == name:
                return gear
        raise ModelError(
            f"no gear {name!r}; the model has {', '.join(g.name for g in self.gears) or 'none'}"
            + suggest(name, [g.name for g in self.gears]))

    @property
    def occupant_bodies(self) -> tuple[str, ...]:
        """Every occupant's bodies, occupant by occupant."""
        return tuple(b for occ in self.occupants for b in occ.bodies)

    @property
    def fuselage_dofs(self) -> tuple[str, ...]:
        """The fuselage DOFs there are: bounce, pitch, roll (in that order)."""
        return tuple(self.fuselage[r] for r in ("bounce", "pitch", "roll") if self.fuselage.get(r))

    @property
    def structure_dofs(self) -> tuple[str, ...]:
        """The DOFs of the fuselage structure: its rigid DOFs, then the beam's node DOFs.

        For a rigid fuselage these are :attr:`fuselage_dofs` (bounce, pitch,
        roll); a beam fuselage adds its node deflections (m) and rotations
        (rad) after its roll DOF. Empty for a model without a fuselage.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> paper_model().topology.structure_dofs
        ('y_f', 'theta', 'phi')
        """
        return self.fuselage_dofs + self.beam_dofs

    @property
    def has_beam(self) -> bool:
        """Whether the fuselage is a flexible beam (``[fuselage] beam``)."""
        return bool(self.beam_dofs)

    def __repr__(self) -> str:
        occ = ", ".join(o.name for o in self.occupants) or "none"
        gears = ", ".join(g.name for g in self.gears) or "none"
        return f"<Topology occupants: {occ}; gears: {gears}>"


# ---------------------------------------------------------------------------


def topology(source: Model | Description) -> Topology:
    """The roles of a model or description, declared or inferred, validated.

    Parameters
    ----------
    source : Model or Description
        The model (its description is used) or a description.

    Returns
    -------
    Topology

    Raises
    ------
    ModelError
        If a declared role does not fit the links (an occupant whose seat is not
        linked to its point, whose bodies are not joined; a gear whose tyre link
        does not reach the ground or whose strut does not join the tyre body to
        the fuselage), or if an occupant cannot be inferred (linked to several
        fuselage points: declare it). The message names the role.
    """
    desc = source if isinstance(source, Description) else source.description
    occ_roles = desc.occupants if desc.occupants is not None else infer_occupants(desc)
    gear_roles = desc.gears if desc.gears is not None else infer_gears(desc)
    occupants = [_resolve_occupant(desc, role) for role in occ_roles]
    gears = [_resolve_gear(desc, role) for role in gear_roles]
    seen: dict[str, str] = {}
    for occ in occupants:
        for b in occ.bodies:
            if b in seen:
                raise ModelError(
                    f"{desc.source}: body {b!r} belongs to occupants {seen[b]!r} and {occ.name!r}")
            seen[b] = occ.name
    for key, what in (("tyre_link", "tyre link"), ("strut", "strut link")):
        owner: dict[str, str] = {}
        for gear in gears:
            used = getattr(gear, key)
            if used in owner:
                raise ModelError(
                    f"{desc.source}: gears.{gear.name}: its {what} {used!r} is the {what} of gear "
                    f"{owner[used]!r} already; each tyre and each strut belongs to one gear")
            owner[used] = gear.name
    for gear in gears:
        if gear.tyre in seen:
            raise ModelError(
                f"{desc.source}: gear {gear.name!r}: tyre body {gear.tyre!r} belongs to "
                f"occupant {seen[gear.tyre]!r}")
    beam = next((b for b in desc.beams if b.name == desc.fuselage.get("beam")), None) \
        if desc.fuselage else None
    return Topology(occupants, gears, desc.fuselage, beam.dofs if beam is not None else ())


def _beam_nodes(desc: Description) -> set[str]:
    """The deflection DOFs of the fuselage beam's nodes (a strut may hang from one)."""
    name = (desc.fuselage or {}).get("beam")
    return {w for b in desc.beams if b.name == name for w in b.w}


def _translational(desc: Description) -> dict[str, bool]:
    return {b.name: not b.rotational for b in desc.bodies}


def _is_point(desc: Description, place: str) -> bool:
    return any(p.name == place for p in desc.points)


def _neighbours(desc: Description, bodies: set[str]) -> dict[str, list[str]]:
    """Body-to-body links among ``bodies`` as an adjacency list (state order)."""
    adj: dict[str, list[str]] = {b: [] for b in desc.dofs if b in bodies}
    for link in desc.links:
        if link.top in bodies and link.bottom in bodies:
            adj[link.top].append(link.bottom)
            adj[link.bottom].append(link.top)
    return adj


def _chain_order(desc: Description, seat: str, group: set[str]) -> tuple[str, ...]:
    """Bodies of ``group`` by distance in links from the seat, ties in state order."""
    adj = _neighbours(desc, group)
    dist = {seat: 0}
    queue = deque([seat])
    while queue:
        b = queue.popleft()
        for nb in adj[b]:
            if nb not in dist:
                dist[nb] = dist[b] + 1
                queue.append(nb)
    order = {d: i for i, d in enumerate(desc.dofs)}
    return tuple(sorted(dist, key=lambda b: (dist[b], order[b])))


def _components(desc: Description) -> list[set[str]]:
    """Groups of translational bodies joined by body-to-body links, in state order."""
    trans = {b for b, t in _translational(desc).items() if t}
    adj = _neighbours(desc, trans)
    seen: set[str] = set()
    groups = []
    for b in adj:
        if b in seen:
            continue
        group, stack = set(), [b]
        while stack:
            x = stack.pop()
            if x in group:
                continue
            group.add(x)
            stack.extend(adj[x])
        seen |= group
        groups.append(group)
    return groups


def infer_occupants(desc: Description) -> tuple[OccupantRole, ...]:
    """Occupant roles inferred from the links of a description without ``[occupants]``.

    Parameters
    ----------
    desc : Description
        The description.

    Returns
    -------
    tuple of OccupantRole
        One per group of bodies attached to the structure only through
        fuselage points, in state order of their seats.

    Raises
    ------
    ModelError
        If such a group is attached through more than one fuselage point
        (which one is the seat mount cannot be told: declare ``[occupants]``).
    """
    fus = {d for d in desc.fuselage.values() if d}
    roles = []
    for group in _components(desc):
        if group & fus:
            continue
        ends = []
        grounded = False
        for link in desc.links:
            for a, b in ((link.top, link.bottom), (link.bottom, link.top)):
                if a in group and b not in group:
                    if b.startswith(GROUND) or b in fus:
                        grounded = True
                    elif _is_point(desc, b):
                        ends.append((b, a))
        if grounded or not ends:
            continue
        points = list(dict.fromkeys(p for p, _ in ends))
        if len(points) > 1:
            raise ModelError(
                f"{desc.source}: the bodies {', '.join(sorted(group))} are attached to several "
                f"fuselage points ({', '.join(points)}); declare the occupant and its seat "
                f"point in an [occupants.<name>] table")
        point = points[0]
        order = {d: i for i, d in enumerate(desc.dofs)}
        seat = min((b for p, b in ends), key=order.__getitem__)
        name = point[:-len("_mount")] if point.endswith("_mount") and len(point) > 6 else point
        roles.append(OccupantRole(name, _chain_order(desc, seat, group), point))
    roles.sort(key=lambda r: desc.dofs.index(r.bodies[0]))
    return tuple(roles)


def infer_gears(desc: Description) -> tuple[GearRole, ...]:
    """Gear roles inferred from the links of a description without ``[gears]``.

    Parameters
    ----------
    desc : Description
        The description.

    Returns
    -------
    tuple of GearRole
        One per tyre link (a translational body to a ground input) whose body
        is joined to a fuselage point or the fuselage bounce body, in link order.
    """
    trans = _translational(desc)
    bounce = desc.fuselage.get("bounce")
    nodes = _beam_nodes(desc)
    roles = []
    for tyre in desc.links:
        ends = {tyre.top, tyre.bottom}
        grounds = [e for e in ends if e.startswith(GROUND)]
        bodies = [e for e in ends if trans.get(e) and e != bounce and e not in nodes]
        if len(grounds) != 1 or len(bodies) != 1:
            continue
        body = bodies[0]
        for strut in desc.links:
            other = {strut.top, strut.bottom} - {body}
            if strut is tyre or len(other) != 1 or body not in (strut.top, strut.bottom):
                continue
            (o,) = other
            if _is_point(desc, o) or (o == bounce and o is not None) or o in nodes:
                roles.append(GearRole(strut.name, tyre.name, strut.name))
                break
    return tuple(roles)


def _link(desc: Description, name: str, where: str):
    for link in desc.links:
        if link.name == name:
            return link
    raise ModelError(f"{where}: no link {name!r}")


def _resolve_occupant(desc: Description, role: OccupantRole) -> Occupant:
    where = f"{desc.source}: occupants.{role.name}"
    dofs = set(desc.dofs)
    missing = [b for b in role.bodies if b not in dofs]
    if missing:
        raise ModelError(f"{where}: no body {missing[0]!r} in this model")
    seat = role.bodies[0]
    seat_links = [link for link in desc.links if {link.top, link.bottom} == {seat, role.point}]
    if not seat_links:
        raise ModelError(f"{where}: no link joins the seat {seat!r} to {role.point!r}")
    reached = set(_chain_order(desc, seat, set(role.bodies)))
    apart = [b for b in role.bodies if b not in reached]
    if apart:
        raise ModelError(f"{where}: body {apart[0]!r} is not linked to the seat {seat!r} "
                         f"through the occupant's own bodies")
    hanging = _hanging(desc, set(role.bodies))
    if hanging:
        holder, group = hanging
        raise ModelError(
            f"{where}: the bodies {', '.join(group)} hang on the occupant's body {holder!r} and "
            f"on nothing else, but are not in its chain; add them to occupants.{role.name}.bodies "
            f"(from the seat up to the head) or leave out [occupants] to have the chain derived")
    ground = role.point.startswith(GROUND)
    return Occupant(role.name, tuple(role.bodies), seat_links[0].name,
                    None if ground else role.point,
                    role.point[len(GROUND):] if ground else None, role.label)


def _hanging(desc: Description, chain: set[str]):
    """A group of bodies attached to the structure only through ``chain``, or None.

    Returns ``(chain body it hangs on, its bodies in state order)``: bodies
    reached by links from the chain (not through it) that touch no ground
    input, no fuselage point, no fuselage or beam DOF and nothing else.
    """
    structure = {d for d in desc.fuselage.values() if d}
    structure |= {d for beam in desc.beams for d in (*beam.w, *beam.psi)}
    order = {d: i for i, d in enumerate(desc.dofs)}
    adj: dict[str, list[str]] = {}
    for link in desc.links:
        adj.setdefault(link.top, []).append(link.bottom)
        adj.setdefault(link.bottom, []).append(link.top)
    seen: set[str] = set()
    for body in sorted(chain, key=order.__getitem__):
        for start in adj.get(body, []):
            if start in chain or start in seen or start not in order or start in structure:
                continue
            group, stack, anchored = set(), [start], False
            while stack:
                x = stack.pop()
                if x in group:
                    continue
                group.add(x)
                for nb in adj.get(x, []):
                    if nb in chain:
                        continue
                    if nb not in order or nb in structure:     # ground, point, fuselage
                        anchored = True
                    else:
                        stack.append(nb)
            seen |= group
            if not anchored:
                return body, sorted(group, key=order.__getitem__)
    return None


def _resolve_gear(desc: Description, role: GearRole) -> Gear:
    where = f"{desc.source}: gears.{role.name}"
    trans = _translational(desc)
    bounce = desc.fuselage.get("bounce")
    nodes = _beam_nodes(desc)
    tyre = _link(desc, role.tyre, f"{where}.tyre")
    grounds = [e for e in (tyre.top, tyre.bottom) if e.startswith(GROUND)]
    bodies = [e for e in (tyre.top, tyre.bottom) if trans.get(e) and e != bounce and e not in nodes]
    if len(grounds) != 1 or len(bodies) != 1:
        raise ModelError(f"{where}.tyre: link {tyre.name!r} must join a tyre body to a "
                         f"ground input ('ground:<input>')")
    body = bodies[0]
    strut = _link(desc, role.strut, f"{where}.strut")
    if body not in (strut.top, strut.bottom):
        raise ModelError(f"{where}.strut: link {strut.name!r} does not reach the tyre body {body!r}")
    (other,) = {strut.top, strut.bottom} - {body}
    if not (_is_point(desc, other) or other == bounce or other in nodes):
        raise ModelError(f"{where}.strut: link {strut.name!r} must join the tyre body to a "
                         f"fuselage point, the fuselage bounce body or a beam node deflection, "
                         f"not to {other!r}")
    return Gear(role.name, body, tyre.name, strut.name, other if _is_point(desc, other) else None,
                grounds[0][len(GROUND):], strut.actuator, role.label, role.oleo, role.tyre_law,
                other if other in nodes else None)
