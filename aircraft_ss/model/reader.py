"""The TOML reader of model descriptions: units converted on load, every entry checked and named in errors."""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .._checks import suggest
from ..exceptions import ModelError
from .description import GROUND, Beam, Body, Description, GearRole, Link, OccupantRole, Parameter, Point, _check_value
from .units import UnitError, parse_quantity

__all__ = ['read_description', 'parse_description']

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib


# ---------------------------------------------------------------------------
# reading

_TOP = {"model", "fuselage", "bodies", "points", "links", "occupants", "gears", "beams"}
_MODEL_KEYS = {"name", "title", "source", "notes"}
_FUSELAGE_KEYS = {"bounce", "pitch", "roll", "beam", "source"}
_BODY_KEYS = {"label", "mass", "inertia", "symbols", "source"}
_POINT_KEYS = {"label", "forward", "aft", "left", "right", "symbols", "source"}
_LINK_KEYS = {"label", "top", "bottom", "k", "c", "actuator", "symbols", "source"}
_OCCUPANT_KEYS = {"label", "bodies", "point", "source"}
_GEAR_KEYS = {"label", "tyre", "strut", "source", "oleo", "tyre_law"}
#: Keys of a gear's ``oleo`` table and their dimensions (None: a plain number, -).
#: Calibrated strut (keywords of ``gear.calibrate_oleo``):
_OLEO_CALIBRATION = {"static_pressure": "pressure", "pressure_ratio": None, "compressed_ratio": None,
                     "polytropic": None, "design_sink_rate": "velocity", "hydraulic_load_ratio": None,
                     "rebound_ratio": None, "friction_ratio": None, "friction": "force",
                     "friction_velocity": "velocity", "stop_factor": None}
#: A strut given outright (fields of ``gear.OleoStrut``; ``area`` selects this form):
_OLEO_EXPLICIT = {"area": "area", "inflation_pressure": "pressure", "gas_volume": "volume",
                  "stroke": "length", "c_linear": "damping", "c_quad_compression": "quadratic damping",
                  "c_quad_rebound": "quadratic damping", "polytropic": None, "friction": "force",
                  "friction_velocity": "velocity", "stop_stiffness": "stiffness",
                  "stop_damping": "damping"}
_OLEO_REQUIRED = ("area", "inflation_pressure", "gas_volume", "stroke", "c_linear",
                  "c_quad_compression", "c_quad_rebound")
#: Keys of a gear's ``tyre_law`` table (fields of ``gear.Tyre`` beyond k and c).
_TYRE_LAW = {"damping_onset": "length", "max_deflection": "length", "contact_length": "length"}
_BEAM_KEYS = {"label", "aft", "EI", "mass_per_length", "node_masses", "node_inertias",
              "dof_names", "symbols", "source"}


def _unknown_keys(table: Mapping[str, Any], allowed: set[str], where: str) -> None:
    extra = [k for k in table if k not in allowed]
    if extra:
        raise ModelError(
            f"{where}: unknown key {extra[0]!r} (allowed: {', '.join(sorted(allowed))})"
        )


def _names(table: Mapping[str, Any], where: str) -> Mapping[str, Any]:
    """``table`` after checking that every key is a usable name (non-empty, no padding)."""
    for key in table:
        if not key or key.strip() != key or any(c in key for c in ".:\"' "):
            raise ModelError(f"{where}: bad name {key!r} (a name must be non-empty, without "
                             f"spaces, quotes, '.' or ':')")
    return table


def _table(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise ModelError(f"{where}: expected a table, got {type(value).__name__}")
    return value


def _string(value: Any, where: str) -> str:
    if not isinstance(value, str):
        raise ModelError(f"{where}: expected a string, got {value!r}")
    return value


class _Reader:
    def __init__(self, source: str):
        self.source = source
        self.parameters: dict[str, Parameter] = {}

    def where(self, *path: str) -> str:
        return f"{self.source}: {'.'.join(path)}"

    def quantity(self, entry: Mapping[str, Any], section: str, name: str, key: str,
                 dimension: str) -> str:
        path = f"{section}.{name}.{key}"
        where = self.where(section, name, key)
        text = entry[key]
        try:
            value = parse_quantity(text, dimension)
        except UnitError as exc:
            raise ModelError(f"{where}: {exc}") from None
        _check_value(value, dimension, where)
        symbols = _table(entry.get("symbols", {}), self.where(section, name, "symbols"))
        symbol = symbols.get(key)
        if symbol is not None:
            symbol = _string(symbol, self.where(section, name, "symbols", key))
        source = entry.get("source")
        if source is not None:
            source = _string(source, self.where(section, name, "source"))
        self.parameters[path] = Parameter(path, value, dimension, text, symbol, source)
        return path

    def check_symbols(self, entry: Mapping[str, Any], section: str, name: str,
                      valued: set[str]) -> None:
        symbols = _table(entry.get("symbols", {}), self.where(section, name, "symbols"))
        for key in symbols:
            if key not in valued:
                raise ModelError(
                    f"{self.where(section, name, 'symbols', key)}: no value {key!r} in this entry"
                )


def parse_description(text: str, source: str = "<string>") -> Description:
    """Parse and validate a model description written in TOML.

    Parameters
    ----------
    text : str
        The TOML text.
    source : str, optional
        Name used in error messages (usually the file path).

    Returns
    -------
    Description
        The validated description, values in SI.

    Raises
    ------
    ModelError
        For a TOML syntax error, an unknown table or key, an unknown unit or
        one of the wrong dimension, a value that is not finite and positive, a
        link to a DOF, point or input that does not exist, or a missing entry.
        The message names the entry.
    """
    if not isinstance(text, str):
        raise ModelError(f"{source}: the description must be text (str), got {type(text).__name__}")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ModelError(f"{source}: TOML syntax error: {exc}") from None
    except RecursionError:
        raise ModelError(f"{source}: TOML nested too deeply to read (a description needs "
                         f"at most three levels of tables)") from None
    return _build(data, source)


#: Largest model description file read (bytes): 16 MiB, some hundred times a
#: 1,000-node beam written out node by node.
MAX_DESCRIPTION_BYTES = 16 * 2 ** 20


def _read_regular_file(path: Path) -> bytes:
    """The bytes of a regular file of at most :data:`MAX_DESCRIPTION_BYTES`.

    Opened without blocking and checked on the open descriptor, so a FIFO, a
    device (``/dev/zero``) or a directory is refused without reading it,
    whatever the name was when it was looked up.
    """
    import os
    import stat

    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    fd = os.open(path, flags)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = ("a FIFO" if stat.S_ISFIFO(st.st_mode) else "a directory" if stat.S_ISDIR(st.st_mode)
                    else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
                    else "a socket" if stat.S_ISSOCK(st.st_mode) else "not a regular file")
            raise ModelError(f"{path}: is {kind}; a model description must be a regular file")
        if st.st_size > MAX_DESCRIPTION_BYTES:
            raise ModelError(f"{path}: {st.st_size} bytes, larger than a model description may be "
                             f"({MAX_DESCRIPTION_BYTES} bytes, MAX_DESCRIPTION_BYTES)")
        chunks, size = [], 0
        while size <= MAX_DESCRIPTION_BYTES:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > MAX_DESCRIPTION_BYTES:
            raise ModelError(f"{path}: grew beyond {MAX_DESCRIPTION_BYTES} bytes while read")
        return b"".join(chunks)
    finally:
        os.close(fd)


def read_description(path: str | Path) -> Description:
    """Read and validate a model description file (TOML).

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    Description

    Raises
    ------
    ModelError
        See :func:`parse_description`; also when the file cannot be read.
    """
    if not isinstance(path, (str, Path)) or not str(path).strip():
        raise ModelError(f"the model description path must be a non-empty file name, got {path!r}")
    path = Path(path)
    try:
        text = _read_regular_file(path).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.object[exc.start:exc.start + 1]!r}); "
                         f"save the description as UTF-8") from None
    except OSError as exc:
        raise ModelError(f"{path}: cannot read the model description: {exc.strerror}") from None
    return parse_description(text, str(path))


def _read_model(data: Mapping[str, Any], r: _Reader) -> tuple[str, str, Mapping[str, Any]]:
    """The top-level tables present and allowed, and the ``[model]`` table: name, title, notes."""
    source = r.source
    for key in data:
        if key not in _TOP:
            raise ModelError(
                f"{source}: unknown table [{key}] (allowed: {', '.join(sorted(_TOP))})"
            )
    for key in ("model",) if "beams" in data else ("model", "bodies", "links"):
        if key not in data:
            raise ModelError(f"{source}: missing table [{key}]")

    model = _table(data["model"], r.where("model"))
    _unknown_keys(model, _MODEL_KEYS, r.where("model"))
    if "name" not in model:
        raise ModelError(f"{r.where('model')}: missing key 'name'")
    name = _string(model["name"], r.where("model", "name"))
    title = _string(model.get("title", name), r.where("model", "title"))
    notes = _table(model.get("notes", {}), r.where("model", "notes"))
    return name, title, notes


def _read_bodies(data: Mapping[str, Any], r: _Reader) -> list[Body]:
    """The ``[bodies]`` table: each body with exactly one of a mass or an inertia."""
    # bodies -------------------------------------------------------------
    bodies: list[Body] = []
    for bname, entry in _names(_table(data.get("bodies", {}), r.where("bodies")), r.where("bodies")).items():
        entry = _table(entry, r.where("bodies", bname))
        _unknown_keys(entry, _BODY_KEYS, r.where("bodies", bname))
        has = [k for k in ("mass", "inertia") if k in entry]
        if len(has) != 1:
            raise ModelError(
                f"{r.where('bodies', bname)}: give exactly one of 'mass' (translation) "
                f"or 'inertia' (rotation)"
            )
        key = has[0]
        r.check_symbols(entry, "bodies", bname, {key})
        path = r.quantity(entry, "bodies", bname, key, key)
        bodies.append(Body(bname, path, _string(entry.get("label", ""), r.where("bodies", bname, "label"))))
    return bodies


def _read_fuselage(data: Mapping[str, Any], r: _Reader, bodies: list[Body],
                   by_name: Mapping[str, Body], beams=()) -> dict[str, str | None]:
    """The ``[fuselage]`` table (bounce, pitch, roll DOFs, or the beam of a flexible
    fuselage); every rotational body outside the beams has one of these roles."""
    # fuselage -----------------------------------------------------------
    fuselage: dict[str, str | None] = {}
    if "fuselage" in data:
        fus = _table(data["fuselage"], r.where("fuselage"))
        _unknown_keys(fus, _FUSELAGE_KEYS, r.where("fuselage"))
        if "beam" in fus:
            bname = _string(fus["beam"], r.where("fuselage", "beam"))
            if bname not in {b.name for b in beams}:
                raise ModelError(f"{r.where('fuselage', 'beam')}: no beam {bname!r} ([beams.<name>])")
            for role in ("bounce", "pitch"):
                if role in fus:
                    raise ModelError(f"{r.where('fuselage', role)}: a flexible fuselage (beam) "
                                     f"carries bounce and pitch itself; remove this key")
            fuselage["beam"] = bname
        elif "bounce" not in fus:
            raise ModelError(f"{r.where('fuselage')}: missing key 'bounce' (or 'beam')")
        for role in ("bounce", "pitch", "roll"):
            dof = fus.get(role)
            if dof is None:
                fuselage[role] = None
                continue
            dof = _string(dof, r.where("fuselage", role))
            if dof not in by_name:
                raise ModelError(f"{r.where('fuselage', role)}: no body {dof!r}" + suggest(dof, by_name))
            if by_name[dof].rotational != (role != "bounce"):
                need = "an inertia" if role != "bounce" else "a mass"
                raise ModelError(f"{r.where('fuselage', role)}: body {dof!r} must have {need}")
            fuselage[role] = dof
    rot_roles = {fuselage.get("pitch"), fuselage.get("roll")}
    if beams and not fuselage.get("beam"):
        raise ModelError(f"{r.where('fuselage')}: a model with [beams] needs [fuselage] beam = "
                         f"'<name>' (the beam its points lie on)")
    for b in bodies:
        if b.rotational and b.name not in rot_roles:
            raise ModelError(
                f"{r.where('bodies', b.name)}: a body with an inertia must be the "
                f"fuselage pitch or roll ([fuselage] pitch/roll)"
            )
    return fuselage


def _read_points(data: Mapping[str, Any], r: _Reader, fuselage: Mapping[str, str | None],
                 by_name: Mapping[str, Body]) -> list[Point]:
    """The ``[points]`` table: fuselage points with their offsets (which need pitch or roll)."""
    # points -------------------------------------------------------------
    points: list[Point] = []
    if "points" in data:
        if not fuselage:
            raise ModelError(f"{r.where('points')}: points need a [fuselage] table")
        for pname, entry in _names(_table(data["points"], r.where("points")), r.where("points")).items():
            entry = _table(entry, r.where("points", pname))
            _unknown_keys(entry, _POINT_KEYS, r.where("points", pname))
            if pname in by_name:
                raise ModelError(f"{r.where('points', pname)}: a body has this name already")
            coords = {}
            for axis, (pos, neg) in {"x": ("aft", "forward"), "z": ("left", "right")}.items():
                given = [k for k in (pos, neg) if k in entry]
                if len(given) > 1:
                    raise ModelError(
                        f"{r.where('points', pname)}: give at most one of {pos!r} and {neg!r}"
                    )
                if given:
                    path = r.quantity(entry, "points", pname, given[0], "length")
                    coords[axis] = (path, 1.0 if given[0] == pos else -1.0)
                else:
                    coords[axis] = (None, 0.0)
            r.check_symbols(entry, "points", pname, {"aft", "forward", "left", "right"} & set(entry))
            if coords["x"][0] and not (fuselage.get("pitch") or fuselage.get("beam")):
                raise ModelError(f"{r.where('points', pname)}: an x offset needs [fuselage] pitch")
            if coords["z"][0] and not fuselage.get("roll"):
                raise ModelError(f"{r.where('points', pname)}: a z offset needs [fuselage] roll")
            points.append(Point(pname, *coords["x"], *coords["z"],
                                label=_string(entry.get("label", ""), r.where("points", pname, "label"))))
    return points


def _read_links(data: Mapping[str, Any], r: _Reader, by_name: Mapping[str, Body],
                point_names: set[str]) -> list[Link]:
    """The ``[links]`` table: two places each (body, point or ground input), k, c, actuator."""
    # links --------------------------------------------------------------
    links: list[Link] = []
    actuators: set[str] = set()
    for lname, entry in _names(_table(data.get("links", {}), r.where("links")), r.where("links")).items():
        entry = _table(entry, r.where("links", lname))
        where = r.where("links", lname)
        _unknown_keys(entry, _LINK_KEYS, where)
        for key in ("top", "bottom", "k", "c"):
            if key not in entry:
                raise ModelError(f"{where}: missing key {key!r}")
        places = []
        for key in ("top", "bottom"):
            place = _string(entry[key], r.where("links", lname, key))
            if place.startswith(GROUND):
                if not place[len(GROUND):].isidentifier():
                    raise ModelError(f"{r.where('links', lname, key)}: bad input name in {place!r}")
            elif place in by_name:
                if by_name[place].rotational:
                    raise ModelError(
                        f"{r.where('links', lname, key)}: {place!r} is a rotation; "
                        f"attach links to a fuselage point instead"
                    )
            elif place not in point_names:
                raise ModelError(
                    f"{r.where('links', lname, key)}: no body or point {place!r}"
                    f"{suggest(place, [*by_name, *point_names]) or ' '}"
                    f"(bodies: {', '.join(by_name)}; points: {', '.join(point_names) or 'none'}; "
                    f"or 'ground:<input>')"
                )
            places.append(place)
        if places[0] == places[1]:
            raise ModelError(f"{where}: top and bottom are the same place {places[0]!r}")
        if all(p.startswith(GROUND) for p in places):
            raise ModelError(f"{where}: a link between two ground inputs moves no body")
        r.check_symbols(entry, "links", lname, {"k", "c"})
        kp = r.quantity(entry, "links", lname, "k", "stiffness")
        cp = r.quantity(entry, "links", lname, "c", "damping")
        act = entry.get("actuator")
        if act is not None:
            act = _string(act, r.where("links", lname, "actuator"))
            if not act.isidentifier() or act in actuators:
                raise ModelError(f"{r.where('links', lname, 'actuator')}: bad or repeated name {act!r}")
            actuators.add(act)
        links.append(Link(lname, places[0], places[1], kp, cp, act,
                          _string(entry.get("label", ""), r.where("links", lname, "label"))))
    return links


def _build(data: Mapping[str, Any], source: str) -> Description:
    """A :class:`Description` from parsed TOML, table by table.

    The steps: the ``[model]`` table, the bodies, the beams (a flexible
    fuselage's node bodies), the fuselage roles, the fuselage points, the
    links, the roles of occupants and gears; then every symbol shared by several values
    must carry one value.
    """
    r = _Reader(source)
    name, title, notes = _read_model(data, r)
    plain = _read_bodies(data, r)
    beams, beam_bodies = _read_beams(data, r, {b.name for b in plain})
    if not plain and not beams:
        raise ModelError(f"{r.where('bodies')}: the model has no bodies")
    bodies = plain + beam_bodies
    by_name = {b.name: b for b in bodies}
    fuselage = _read_fuselage(data, r, plain, by_name, beams)
    points = _read_points(data, r, fuselage, by_name)
    point_names = {p.name for p in points}
    links = _read_links(data, r, by_name, point_names)

    occupants, gears = _read_roles(data, r, by_name, point_names, links)

    # shared symbols must carry one value
    desc = Description(name, tuple(bodies), fuselage, tuple(points), tuple(links),
                       r.parameters, source, title, dict(notes), occupants, gears, tuple(beams))
    _check_beam_points(desc)
    for symbol, paths in desc.symbols.items():
        values = {r.parameters[p].value for p in paths}
        if len(values) > 1:
            raise ModelError(
                f"{source}: symbol {symbol!r} is given different values in {', '.join(paths)}"
            )
    return desc


def _read_roles(data: Mapping[str, Any], r: _Reader, by_name: Mapping[str, Body],
                point_names: set[str], links: list[Link]):
    """The ``[occupants]`` and ``[gears]`` tables (``None`` for each one absent)."""
    link_names = {link.name for link in links}
    occupants = gears = None
    if "occupants" in data:
        occupants = []
        for oname, entry in _names(_table(data["occupants"], r.where("occupants")), r.where("occupants")).items():
            where = r.where("occupants", oname)
            entry = _table(entry, where)
            _unknown_keys(entry, _OCCUPANT_KEYS, where)
            for key in ("bodies", "point"):
                if key not in entry:
                    raise ModelError(f"{where}: missing key {key!r}")
            chain = entry["bodies"]
            if not isinstance(chain, list) or not chain:
                raise ModelError(
                    f"{r.where('occupants', oname, 'bodies')}: expected a list of body names "
                    f"from the seat up to the head, got {chain!r}")
            for b in chain:
                b = _string(b, r.where("occupants", oname, "bodies"))
                if b not in by_name or by_name[b].rotational:
                    raise ModelError(
                        f"{r.where('occupants', oname, 'bodies')}: no translational body {b!r}"
                        + suggest(b, [k for k, v in by_name.items() if not v.rotational]))
            if len(set(chain)) != len(chain):
                raise ModelError(f"{r.where('occupants', oname, 'bodies')}: a body is listed twice")
            point = _string(entry["point"], r.where("occupants", oname, "point"))
            if point not in point_names:
                raise ModelError(f"{r.where('occupants', oname, 'point')}: no point {point!r}"
                                 + suggest(point, point_names))
            occupants.append(OccupantRole(oname, tuple(chain), point,
                                          _string(entry.get("label", ""), where)))
        occupants = tuple(occupants)
    if "gears" in data:
        gears = []
        for gname, entry in _names(_table(data["gears"], r.where("gears")), r.where("gears")).items():
            where = r.where("gears", gname)
            entry = _table(entry, where)
            _unknown_keys(entry, _GEAR_KEYS, where)
            names = {}
            for key in ("tyre", "strut"):
                if key not in entry:
                    raise ModelError(f"{where}: missing key {key!r}")
                names[key] = _string(entry[key], r.where("gears", gname, key))
                if names[key] not in link_names:
                    raise ModelError(f"{r.where('gears', gname, key)}: no link {names[key]!r}"
                                     + suggest(names[key], link_names))
            oleo = _read_oleo(entry["oleo"], r, gname) if "oleo" in entry else None
            tyre_law = None
            if "tyre_law" in entry:
                at = r.where("gears", gname, "tyre_law")
                tyre_law = _law_values(_table(entry["tyre_law"], at), _TYRE_LAW, at)
                _law_check(tyre_law, "gear.Tyre", at)
            gears.append(GearRole(gname, names["tyre"], names["strut"],
                                  _string(entry.get("label", ""), where), oleo, tyre_law))
        gears = tuple(gears)
    return occupants, gears


def _law_values(table: Mapping[str, Any], keys: Mapping[str, str | None], where: str) -> dict[str, float]:
    """SI values of a gear-law table: strings with units, or plain numbers for ratios."""
    _unknown_keys(table, set(keys), where)
    out = {}
    for key, value in table.items():
        at = f"{where}.{key}"
        dimension = keys[key]
        if dimension is None:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ModelError(f"{at}: expected a plain number (-), got {value!r}")
            v = float(value)
            if not math.isfinite(v) or v <= 0:
                raise ModelError(f"{at}: must be finite and positive, got {value!r}")
        else:
            try:  # a non-string is refused with an example of the unit
                v = parse_quantity(value, dimension)
            except UnitError as exc:
                raise ModelError(f"{at}: {exc}") from None
            if not math.isfinite(v) or v < 0 or (v == 0 and dimension not in ("damping", "force", "quadratic damping")):
                raise ModelError(f"{at}: {dimension} must be positive, got {value!r}")
        out[key] = v
    return out


def _law_check(values: Mapping[str, float], law: str, where: str) -> None:
    """Build the law once (``gear.OleoStrut`` or ``gear.Tyre``) so that its own checks name the entry."""
    from . import gearlaws as gear

    if law == "gear.Tyre":
        gear.Tyre(1.0, 0.0, name=where, **values)
    else:
        gear.OleoStrut(name=where, **values)


def _read_oleo(value: Any, r: _Reader, gname: str) -> dict[str, float]:
    """A gear's ``oleo`` table: a calibrated strut, or (with ``area``) one given outright."""
    where = r.where("gears", gname, "oleo")
    table = _table(value, where)
    if "area" in table:
        values = _law_values(table, _OLEO_EXPLICIT, where)
        for key in _OLEO_REQUIRED:
            if key not in values:
                raise ModelError(f"{where}: missing key {key!r} (a strut given by its 'area' needs "
                                 f"{', '.join(_OLEO_REQUIRED)})")
        _law_check(values, "gear.OleoStrut", where)
        return values
    outright = [k for k in table if k in _OLEO_EXPLICIT and k not in _OLEO_CALIBRATION]
    if outright:
        raise ModelError(f"{where}: unknown key {outright[0]!r} for a calibrated strut (allowed: "
                         f"{', '.join(sorted(_OLEO_CALIBRATION))}); a strut given outright needs "
                         f"'area' and {', '.join(_OLEO_REQUIRED[1:])}")
    values = _law_values(table, _OLEO_CALIBRATION, where)
    for key in ("pressure_ratio", "compressed_ratio"):
        if key in values and not values[key] > 1:
            raise ModelError(f"{where}.{key}: must be > 1, got {values[key]!r}")
    if "friction" in values and "friction_ratio" in values:
        raise ModelError(f"{where}: give at most one of 'friction' and 'friction_ratio'")
    return values


def _read_beams(data: Mapping[str, Any], r: _Reader, taken: set[str]):
    """The ``[beams]`` table: Beam entries and their node bodies (in node order)."""
    beams: list[Beam] = []
    bodies: list[Body] = []
    for bname, entry in _names(_table(data.get("beams", {}), r.where("beams")), r.where("beams")).items():
        where = r.where("beams", bname)
        entry = _table(entry, where)
        _unknown_keys(entry, _BEAM_KEYS, where)
        for key in ("aft", "EI", "mass_per_length"):
            if key not in entry:
                raise ModelError(f"{where}: missing key {key!r}")
        symbols = _table(entry.get("symbols", {}), r.where("beams", bname, "symbols"))
        for key in symbols:
            if key not in ("EI", "mass_per_length") or not isinstance(entry[key], str):
                raise ModelError(f"{r.where('beams', bname, 'symbols', key)}: a symbol may only "
                                 f"name a uniform 'EI' or 'mass_per_length' (a single value)")
        source = entry.get("source")
        if source is not None:
            source = _string(source, r.where("beams", bname, "source"))

        def one(text, path, dimension, symbol=None, source=source):
            at = f"{r.source}: {path}"
            try:
                value = parse_quantity(text, dimension)
            except UnitError as exc:
                raise ModelError(f"{at}: {exc}") from None
            _check_value(value, dimension, at)
            r.parameters[path] = Parameter(path, value, dimension, text, symbol, source)
            return path

        def many(key, count, dimension, what, default=None, bname=bname, entry=entry,
                 symbols=symbols):
            """Paths of a per-node or per-element list (or one uniform value)."""
            base = f"beams.{bname}.{key}"
            given = entry.get(key, default)
            if isinstance(given, (str, int, float)) and not isinstance(given, bool):
                return (one(given, base, dimension, symbols.get(key)),) * count
            if not isinstance(given, list) or len(given) != count:
                raise ModelError(f"{r.where('beams', bname, key)}: expected one value or a list "
                                 f"of {count} (one per {what}), got {given!r}")
            return tuple(one(t, f"{base}.{i + 1}", dimension) for i, t in enumerate(given))

        stations_text = entry["aft"]
        if not isinstance(stations_text, list) or len(stations_text) < 2:
            raise ModelError(f"{r.where('beams', bname, 'aft')}: expected a list of at least two "
                             f"node positions (aft of the reference point, e.g. '-9.5 m')")
        stations = tuple(one(t, f"beams.{bname}.aft.{i + 1}", "position")
                         for i, t in enumerate(stations_text))
        xs = [r.parameters[p].value for p in stations]
        for i in range(len(xs) - 1):
            if not xs[i + 1] > xs[i]:
                raise ModelError(f"{r.where('beams', bname, 'aft')}: node positions must increase "
                                 f"(nose to tail); node {i + 2} ({stations_text[i + 1]}) is not aft "
                                 f"of node {i + 1} ({stations_text[i]})")
        n = len(xs)
        EI = many("EI", n - 1, "bending stiffness", "element")
        mpl = many("mass_per_length", n - 1, "mass per length", "element")
        prefixes = entry.get("dof_names", ["w", "psi"])
        if (not isinstance(prefixes, list) or len(prefixes) != 2
                or not all(isinstance(p, str) and p.isidentifier() for p in prefixes)):
            raise ModelError(f"{r.where('beams', bname, 'dof_names')}: expected two name prefixes "
                             f"(deflection, rotation), e.g. ['w', 'psi'], got {prefixes!r}")
        w = tuple(f"{prefixes[0]}_{i + 1}" for i in range(n))
        psi = tuple(f"{prefixes[1]}_{i + 1}" for i in range(n))
        for d in w + psi:
            if d in taken:
                raise ModelError(f"{where}: node DOF {d!r} has the name of another body; "
                                 f"choose other 'dof_names'")
            taken.add(d)
        masses = entry.get("node_masses", ["0 kg"] * n)
        inertias = entry.get("node_inertias", ["0 kg*m^2"] * n)
        for key, given in (("node_masses", masses), ("node_inertias", inertias)):
            if not isinstance(given, list) or len(given) != n:
                raise ModelError(f"{r.where('beams', bname, key)}: expected a list of {n} values "
                                 f"(one per node), got {given!r}")
        label = _string(entry.get("label", ""), r.where("beams", bname, "label"))
        for i in range(n):
            mp = one(masses[i], f"beams.{bname}.{w[i]}.mass", "node mass")
            ip = one(inertias[i], f"beams.{bname}.{psi[i]}.inertia", "node inertia")
            bodies.append(Body(w[i], mp, f"{label or bname} node {i + 1} deflection"))
            bodies.append(Body(psi[i], ip, f"{label or bname} node {i + 1} rotation"))
        beams.append(Beam(bname, stations, w, psi, EI, mpl, label))
    return beams, bodies


def _check_beam_points(desc: Description) -> None:
    """Every point of a flexible fuselage must lie on its beam."""
    name = desc.fuselage.get("beam") if desc.fuselage else None
    if not name:
        return
    beam = next(b for b in desc.beams if b.name == name)
    lo, hi = (desc.parameters[beam.stations[i]].value for i in (0, -1))
    for p in desc.points:
        x = p.x_sign * desc.parameters[p.x_parameter].value if p.x_parameter else 0.0
        if not lo <= x <= hi:
            raise ModelError(f"{desc.source}: points.{p.name}: at {x:g} m aft it lies off the beam "
                             f"{name!r}, which runs from {lo:g} m to {hi:g} m aft")
