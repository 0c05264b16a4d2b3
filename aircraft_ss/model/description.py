"""The model description as data: bodies, points, links, roles and beams (dataclasses, SI units)."""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .._checks import suggest
from ..exceptions import ModelError
from .units import UnitError, parse_quantity

__all__ = ['Parameter', 'Body', 'Point', 'Link', 'OccupantRole', 'GearRole', 'Beam', 'Description', 'parameter_matrix']

GROUND = "ground:"


@dataclass(frozen=True)
class Parameter:
    """One numerical value of a description.

    Attributes
    ----------
    name : str
        Path of the value in the description, e.g. ``"links.nose_gear.k"``.
    value : float
        Value in SI units.
    dimension : str
        ``"mass"``, ``"inertia"``, ``"stiffness"``, ``"damping"`` or ``"length"``.
    text : str
        The value as written in the description (with its unit).
    symbol : str or None
        The symbol of the reference (``"k_ln"``), if the description gives one.
    source : str or None
        Source note of the entry the value belongs to.
    """

    name: str
    value: float
    dimension: str
    text: str
    symbol: str | None = None
    source: str | None = None


@dataclass(frozen=True)
class Body:
    """A degree of freedom with its mass (translation) or inertia (rotation)."""

    name: str
    parameter: str
    label: str = ""

    @property
    def rotational(self) -> bool:
        """True for a rotation (inertia in kg*m^2), False for a translation."""
        return self.parameter.endswith(".inertia")


@dataclass(frozen=True)
class Point:
    """An attachment point on the rigid fuselage.

    ``x_parameter``/``x_sign`` give its position aft of the centre of gravity
    (``x = x_sign * value``, m), ``z_parameter``/``z_sign`` its position to
    the left (m). ``None`` means on the axis.
    """

    name: str
    x_parameter: str | None
    x_sign: float
    z_parameter: str | None
    z_sign: float
    label: str = ""


@dataclass(frozen=True)
class Link:
    """A spring and damper in parallel between ``top`` and ``bottom``.

    The deflection is ``motion(top) - motion(bottom)`` (positive when the link
    is extended); ``actuator`` names an optional force input acting in the
    link, positive when it extends the link.
    """

    name: str
    top: str
    bottom: str
    k_parameter: str
    c_parameter: str
    actuator: str | None = None
    label: str = ""


@dataclass(frozen=True)
class OccupantRole:
    """An occupant declared in the ``[occupants.<name>]`` table of a description.

    Attributes
    ----------
    name : str
        Occupant name (``"pilot"``).
    bodies : tuple of str
        Its DOFs from the seat up: the seat first, the head last.
    point : str
        The fuselage point the seat is mounted on; in the ``"pilot"`` variant,
        where the fuselage is gone, ``"ground:<input>"`` (the floor input).
    label : str
        Human-readable name.
    """

    name: str
    bodies: tuple[str, ...]
    point: str
    label: str = ""


@dataclass(frozen=True)
class GearRole:
    """A landing gear declared in the ``[gears.<name>]`` table of a description.

    Attributes
    ----------
    name : str
        Gear name (``"nose"``).
    tyre : str
        The tyre link: a tyre body to a ground input (the runway under it).
    strut : str
        The strut link: a fuselage point (the gear mount) to the tyre body.
    label : str
        Human-readable name.
    oleo : mapping of str to float or None
        The ``oleo`` sub-table: keywords of
        :func:`aircraft_ss.model.gearlaws.calibrate_oleo` (a strut calibrated to the
        link's stiffness and damping) or the fields of
        :class:`aircraft_ss.model.gearlaws.OleoStrut` (a strut given outright, when
        ``area`` is given), values in SI (Pa, m, m^2, m^3, N, m/s, N*s/m,
        N*s^2/m^2, N/m, ratios -); ``None`` for the defaults.
    tyre_law : mapping of str to float or None
        The ``tyre_law`` sub-table: keywords of :class:`aircraft_ss.model.gearlaws.Tyre`
        beyond the link's stiffness and damping (``damping_onset``, m);
        ``None`` for the defaults.
    """

    name: str
    tyre: str
    strut: str
    label: str = ""
    oleo: Mapping[str, float] | None = field(default=None, hash=False)
    tyre_law: Mapping[str, float] | None = field(default=None, hash=False)


@dataclass(frozen=True)
class Beam:
    """A flexible fuselage: Euler-Bernoulli elements between nodes on its axis.

    Declared in a ``[beams.<name>]`` table (see ``docs/model-format.md`` and
    :mod:`aircraft_ss.model.beam`). Its node DOFs are bodies of the description
    (``w`` translations, ``psi`` rotations); points of the fuselage move with
    the element they lie in.

    Attributes
    ----------
    name : str
        Beam name (``"fuselage"``).
    stations : tuple of str
        Parameter paths of the node positions (m, aft of the reference point;
        negative forward), ascending.
    w, psi : tuple of str
        Node DOFs: deflections (m, up positive) and rotations ``dw/dx`` (rad).
    EI : tuple of str
        Parameter path of each element's bending stiffness (N*m^2).
    mass_per_length : tuple of str
        Parameter path of each element's mass per length (kg/m).
    label : str
        Human-readable name.
    """

    name: str
    stations: tuple[str, ...]
    w: tuple[str, ...]
    psi: tuple[str, ...]
    EI: tuple[str, ...]
    mass_per_length: tuple[str, ...]
    label: str = ""

    @property
    def dofs(self) -> tuple[str, ...]:
        """The node DOFs, node by node: ``w_1, psi_1, w_2, psi_2, ...``."""
        return tuple(d for pair in zip(self.w, self.psi) for d in pair)


@dataclass(frozen=True)
class Description:
    """A validated model description (structure plus SI parameters).

    Attributes
    ----------
    name : str
        Short name of the model.
    bodies : tuple of Body
        The DOFs, in the order of the state vector.
    fuselage : dict
        ``{"bounce": dof, "pitch": dof or None, "roll": dof or None}``; empty
        when the model has no fuselage. For a flexible fuselage ``bounce`` and
        ``pitch`` are None and ``"beam"`` names the beam its points lie on.
    points : tuple of Point
        Attachment points on the fuselage.
    links : tuple of Link
        Springs and dampers.
    parameters : dict of str to Parameter
        Every numerical value, by path name, in SI.
    source : str
        Where the description comes from (file path or ``"<string>"``).
    title : str
        Human-readable title.
    notes : dict of str to str
        Free-form notes of the ``[model]`` table.
    occupants : tuple of OccupantRole or None
        Occupants declared in ``[occupants]``; ``None`` when the file declares
        none (then :mod:`aircraft_ss.model.roles` infers them).
    gears : tuple of GearRole or None
        Gears declared in ``[gears]``; ``None`` when inferred.
    beams : tuple of Beam
        Flexible fuselage beams (``[beams]``); empty for a rigid fuselage.
    """

    name: str
    bodies: tuple[Body, ...]
    fuselage: Mapping[str, str | None]
    points: tuple[Point, ...]
    links: tuple[Link, ...]
    parameters: Mapping[str, Parameter]
    source: str = "<string>"
    title: str = ""
    notes: Mapping[str, str] = field(default_factory=dict)
    occupants: tuple[OccupantRole, ...] | None = None
    gears: tuple[GearRole, ...] | None = None
    beams: tuple[Beam, ...] = ()

    # -- structure -------------------------------------------------------
    @property
    def dofs(self) -> tuple[str, ...]:
        """DOF names in state order."""
        return tuple(b.name for b in self.bodies)

    @property
    def ground_inputs(self) -> tuple[str, ...]:
        """Names of the prescribed ground motions, in order of first use."""
        names: list[str] = []
        for link in self.links:
            for place in (link.top, link.bottom):
                if place.startswith(GROUND) and place[len(GROUND):] not in names:
                    names.append(place[len(GROUND):])
        return tuple(names)

    @property
    def actuators(self) -> tuple[str, ...]:
        """Names of the link force inputs, in link order."""
        return tuple(link.actuator for link in self.links if link.actuator)

    def point(self, name: str) -> Point:
        """The fuselage point called ``name``.

        Parameters
        ----------
        name : str
            Point name (``"seat_mount"``).

        Returns
        -------
        Point
            Its lever-arm parameters (m) and signs.

        Raises
        ------
        ModelError
            If there is no such point.
        """
        for p in self.points:
            if p.name == name:
                return p
        raise ModelError(f"{self.source}: no point {name!r}")

    def link(self, name: str) -> Link:
        """The link called ``name``.

        Parameters
        ----------
        name : str
            Link name (``"nose_gear"``).

        Returns
        -------
        Link
            Its ends and the paths of its stiffness (N/m) and damping (N*s/m).

        Raises
        ------
        ModelError
            If there is no such link.
        """
        for link in self.links:
            if link.name == name:
                return link
        raise ModelError(f"{self.source}: no link {name!r}")

    # -- parameters ------------------------------------------------------
    @property
    def symbols(self) -> dict[str, tuple[str, ...]]:
        """Map each reference symbol to the parameter paths that carry it."""
        out: dict[str, list[str]] = {}
        for p in self.parameters.values():
            if p.symbol:
                out.setdefault(p.symbol, []).append(p.name)
        return {k: tuple(v) for k, v in out.items()}

    def resolve(self, name: str) -> tuple[str, ...]:
        """Parameter paths named by ``name``, a path or a reference symbol.

        A symbol such as ``"l_t"`` may name several values (both main gears'
        aft distance); they are changed together.

        Parameters
        ----------
        name : str
            A path (``"links.seat_suspension.k"``) or a symbol (``"k_fs"``).

        Returns
        -------
        tuple of str
            The parameter paths.

        Raises
        ------
        ModelError
            For an unknown name; the message lists the known paths and symbols.
        """
        if name in self.parameters:
            return (name,)
        symbols = self.symbols
        if name in symbols:
            return symbols[name]
        raise ModelError(
            f"{self.source}: unknown parameter {name!r}"
            f"{suggest(name, list(symbols) + list(self.parameters))}; known are the paths "
            f"{', '.join(self.parameters)} and the symbols {', '.join(symbols)}"
        )

    def with_values(self, values: Mapping[str, float]) -> Description:
        """A copy with some parameters replaced (SI values, by path or symbol).

        Parameters
        ----------
        values : mapping of str to float or str
            New values in SI units (kg, kg*m^2, N/m, N*s/m, m), by path or
            symbol; or a string with a unit as in the description file
            (``"31 N/mm"``).

        Returns
        -------
        Description
            The changed copy; this description is unchanged.

        Raises
        ------
        ModelError
            For an unknown name, a value that is not a real number (a
            boolean, None, a list, a complex) or a quantity of another
            dimension, or one that is not finite and positive (zero allowed
            for damping). The message names the parameter.
        """
        if not isinstance(values, Mapping):
            raise ModelError(f"{self.source}: values must be a mapping of parameter names (paths "
                             f"or symbols) to values, got {type(values).__name__}")
        params = dict(self.parameters)
        given: dict[str, str] = {}
        for name, value in values.items():
            if not isinstance(name, str):
                raise ModelError(f"{self.source}: parameter names must be strings, got {name!r}")
            for path in self.resolve(name):
                if path in given:
                    raise ModelError(
                        f"{self.source}: {path} is set twice, as {given[path]!r} and as {name!r}; "
                        f"give each parameter once")
                given[path] = name
                p = params[path]
                v = _si_value(value, p.dimension, f"{self.source}: {path}")
                params[path] = replace(p, value=v, text=value if isinstance(value, str)
                                       else f"{v!r} SI")
        return replace(self, parameters=params)

    def value(self, name: str) -> float:
        """SI value of a parameter given by path or symbol.

        Parameters
        ----------
        name : str
            Path or symbol (the first of its values, for a shared symbol).

        Returns
        -------
        float
            The value in SI units (kg, kg*m^2, N/m, N*s/m or m).
        """
        return self.parameters[self.resolve(name)[0]].value
#: Dimensions whose values may be zero (all others must be positive).
_ZERO_ALLOWED = {"damping", "node mass", "node inertia"}


def _si_value(value: Any, dimension: str, where: str) -> float:
    """A parameter value given in code: a real number (SI) or a unit string."""
    if isinstance(value, str):
        try:
            v = parse_quantity(value, dimension)
        except UnitError as exc:
            raise ModelError(f"{where}: {exc}") from None
    elif isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.ndarray)) \
            or (isinstance(value, np.ndarray) and (value.ndim != 0 or value.dtype.kind not in "iuf")):
        raise ModelError(f"{where}: expected a real number in SI units or a string with a unit "
                         f"(e.g. '31 N/mm'), got {value!r}")
    else:
        v = float(value)
    _check_value(v, dimension, where)
    return v


def _check_value(value: float, dimension: str, where: str) -> None:
    if not math.isfinite(value):
        raise ModelError(f"{where}: value must be finite, got {value!r}")
    if dimension == "position":
        return
    if dimension in _ZERO_ALLOWED:
        if value < 0:
            raise ModelError(f"{where}: {dimension} must not be negative, got {value!r}")
    elif value <= 0:
        raise ModelError(f"{where}: {dimension} must be positive, got {value!r}")


def parameter_matrix(desc: Description, n: int = 1) -> np.ndarray:
    """The description's parameter values repeated for ``n`` variants.

    Parameters
    ----------
    desc : Description
        The model description.
    n : int
        Number of rows.

    Returns
    -------
    ndarray, shape (n, n_parameters)
        SI values, columns in the order of ``desc.parameters``.
    """
    row = np.array([p.value for p in desc.parameters.values()], dtype=float)
    return np.repeat(row[None, :], n, axis=0)
