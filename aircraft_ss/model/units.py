"""Quantities with units, as they are written in a model description.

A closed table of the units that lumped-parameter vibration models need;
nothing is guessed. A quantity is written ``"<number> <unit>"``, for example
``"1.59e3 N/mm"``, ``"4.066 N*s/mm"`` or ``"100e9 kg*mm^2"``, and is converted
to SI on load. A unit is a product of table symbols, each optionally raised to
an integer power (``^2``), joined by ``*`` and at most one ``/`` (everything
after the ``/`` is in the denominator).
"""

from __future__ import annotations

import math
import re

from .._checks import suggest

__all__ = ["DIMENSIONS", "UnitError", "parse_quantity"]


class UnitError(ValueError):
    """A quantity that cannot be read, or has the wrong dimension."""


# Base dimensions as exponent tuples (mass, length, time, angle).
_M = (1, 0, 0, 0)
_L = (0, 1, 0, 0)
_T = (0, 0, 1, 0)
_A = (0, 0, 0, 1)
_ONE = (0, 0, 0, 0)

# symbol -> (factor to SI, dimension)
_UNITS: dict[str, tuple[float, tuple[int, int, int, int]]] = {
    "kg": (1.0, _M),
    "g": (1e-3, _M),
    "t": (1e3, _M),
    "m": (1.0, _L),
    "cm": (1e-2, _L),
    "mm": (1e-3, _L),
    "km": (1e3, _L),
    # international foot, inch and statute mile (exact by definition: 1 in = 25.4 mm)
    "ft": (0.3048, _L),
    "in": (0.0254, _L),
    "mi": (1609.344, _L),
    "s": (1.0, _T),
    "ms": (1e-3, _T),
    "min": (60.0, _T),
    "h": (3600.0, _T),
    "N": (1.0, (1, 1, -2, 0)),
    "kN": (1e3, (1, 1, -2, 0)),
    "MN": (1e6, (1, 1, -2, 0)),
    "rad": (1.0, _A),
    "deg": (math.pi / 180.0, _A),
    "Hz": (1.0, (0, 0, -1, 0)),
    "Pa": (1.0, (1, -1, -2, 0)),
    "kPa": (1e3, (1, -1, -2, 0)),
    "MPa": (1e6, (1, -1, -2, 0)),
    "bar": (1e5, (1, -1, -2, 0)),
    "l": (1e-3, (0, 3, 0, 0)),
    "1": (1.0, _ONE),
}

#: Named dimensions a description field may ask for (the fields of
#: docs/model-format.md: masses, inertias, lengths, stiffnesses, dampings).
DIMENSIONS: dict[str, tuple[int, int, int, int]] = {
    "mass": _M,
    "inertia": (1, 2, 0, 0),
    "length": _L,
    "stiffness": (1, 0, -2, 0),
    "damping": (1, 0, -1, 0),
    # beam elements (see aircraft_ss/beam.py)
    "position": _L,
    "bending stiffness": (1, 3, -2, 0),
    "mass per length": (1, -1, 0, 0),
    "node mass": _M,
    "node inertia": (1, 2, 0, 0),
    # gear laws (see aircraft_ss/gear.py)
    "pressure": (1, -1, -2, 0),
    "force": (1, 1, -2, 0),
    "velocity": (0, 1, -1, 0),
    "area": (0, 2, 0, 0),
    "volume": (0, 3, 0, 0),
    "quadratic damping": (1, -1, 0, 0),
}

_EXAMPLES = {
    "mass": "kg",
    "inertia": "kg*m^2",
    "length": "m",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "position": "m",
    "bending stiffness": "N*m^2",
    "mass per length": "kg/m",
    "node mass": "kg",
    "node inertia": "kg*m^2",
    "pressure": "MPa",
    "force": "N",
    "velocity": "m/s",
    "area": "m^2",
    "volume": "m^3",
    "quadratic damping": "N*s^2/m^2",
}

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_FACTOR = re.compile(r"^([A-Za-z]+|1)(?:\^([-+]?\d+))?$")


#: Spelled-out names a hint maps to their symbol (only for the "did you mean" of an error).
_SPELLED = {"kilogram": "kg", "kilograms": "kg", "gram": "g", "meter": "m", "metre": "m",
            "meters": "m", "metres": "m", "millimeter": "mm", "millimetre": "mm", "second": "s",
            "seconds": "s", "sec": "s", "newton": "N", "newtons": "N", "kilonewton": "kN",
            "radian": "rad", "radians": "rad", "degree": "deg", "degrees": "deg", "hertz": "Hz",
            "pascal": "Pa", "litre": "l", "liter": "l"}


def _symbols(word: str) -> list[str] | None:
    """``word`` as table symbols: itself in another case, spelled out, or run together (``"kgm"``)."""
    lower = {k.lower(): k for k in _UNITS}
    if word.lower() in _SPELLED:
        return [_SPELLED[word.lower()]]
    if word.lower() in lower and sum(k.lower() == word.lower() for k in _UNITS) == 1:
        return [lower[word.lower()]]
    best: list[list[str] | None] = [[]] + [None] * len(word)      # fewest pieces
    for end in range(1, len(word) + 1):
        for start in range(end):
            piece = word[start:end]
            if best[start] is not None and piece in _UNITS and piece != "1":
                cand = best[start] + [piece]
                if best[end] is None or len(cand) < len(best[end]):
                    best[end] = cand
    return best[-1]


def _fix(unit: str, dimension: str) -> str | None:
    """A unit of ``dimension`` the table reads, close to ``unit`` (``"kg m^2"`` -> ``"kg*m^2"``)."""
    text = re.sub(r"\s*([*/^])\s*", r"\1", unit.strip())
    text = re.sub(r"\s+", "*", text)
    out = []
    for tok in re.split(r"([*/])", text):
        match = re.match(r"^([A-Za-z]+)(\^[-+]?\d+)?$", tok)
        if match and match.group(1) not in _UNITS:
            pieces = _symbols(match.group(1))
            if pieces is None:
                return None
            tok = "*".join(pieces) + (match.group(2) or "")
        out.append(tok)
    fixed = "".join(out)
    try:
        dim = _parse_unit(fixed)[1]
    except UnitError:
        return None
    return fixed if dim == DIMENSIONS[dimension] else None


def _parse_unit(unit: str, dimension: str | None = None) -> tuple[float, tuple[int, ...]]:
    """Return (factor to SI, dimension exponents) of a unit string; hints toward ``dimension``."""
    text = unit.replace(" ", "")
    if not text:
        raise UnitError("no unit given")
    parts = text.split("/")
    if len(parts) > 2:
        raise UnitError(f"unit {unit!r} has more than one '/'")
    factor = 1.0
    dim = [0, 0, 0, 0]
    for sign, part in zip((1, -1), parts):
        if not part:
            raise UnitError(f"unit {unit!r} has an empty side of '/'")
        for token in part.split("*"):
            match = _FACTOR.match(token)
            if match is None or match.group(1) not in _UNITS:
                known = ", ".join(sorted(_UNITS))
                tip = ""
                if dimension is not None:
                    fixed = _fix(unit, dimension)
                    joined = " (symbols are joined by '*')" if fixed and fixed.count("*") > unit.count("*") else ""
                    tip = (f"; did you mean {fixed!r}?{joined}" if fixed else
                           f"; a {dimension} is written e.g. {_EXAMPLES[dimension]!r}"
                           + suggest(match.group(1) if match else token, _UNITS).replace(";", ","))
                raise UnitError(f"unknown unit {token!r} in {unit!r}{tip} (known units: {known})")
            scale, base = _UNITS[match.group(1)]
            power = sign * int(match.group(2) or 1)
            factor *= scale**power
            dim = [d + power * b for d, b in zip(dim, base)]
    return factor, tuple(dim)


def parse_quantity(text: str, dimension: str) -> float:
    """Convert a quantity string with its unit to SI.

    Parameters
    ----------
    text : str
        Number and unit, e.g. ``"673 N/mm"`` or ``"100e9 kg*mm^2"``.
    dimension : str
        The dimension the value must have, a key of :data:`DIMENSIONS`
        (``"mass"``, ``"inertia"``, ``"length"``, ``"stiffness"``,
        ``"damping"``, ...).

    Returns
    -------
    float
        The value in SI units of that dimension (kg, kg*m^2, m, N/m, N*s/m, ...).

    Raises
    ------
    UnitError
        If the text is not a number followed by a known unit, or the unit has
        another dimension.

    Examples
    --------
    >>> parse_quantity("673 N/mm", "stiffness")
    673000.0
    >>> parse_quantity("100e9 kg*mm^2", "inertia")
    100000.0
    >>> parse_quantity("4.066 N*s/mm", "damping")
    4066.0
    >>> parse_quantity("12 kg m^2", "inertia")
    Traceback (most recent call last):
    ...
    aircraft_ss.model.units.UnitError: unknown unit 'kgm^2' in 'kg m^2'; did you mean 'kg*m^2'? ...
    """
    if dimension not in DIMENSIONS:
        raise UnitError(f"unknown dimension {dimension!r}")
    example = _EXAMPLES[dimension]
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        raise UnitError(f"the number {text!r} has no unit: a {dimension} is written with its "
                        f"unit, as a string such as '{text!r} {example}'")
    if not isinstance(text, str):
        raise UnitError(f"expected a string with a unit such as '1 {example}', got {text!r}")
    match = _NUMBER.match(text)
    if match is None:
        raise UnitError(f"{text!r} is not a number followed by a unit")
    number, unit = match.groups()
    if not unit:
        raise UnitError(f"{text!r} has no unit: a {dimension} is written with its unit, "
                        f"such as '{number} {example}'")
    factor, dim = _parse_unit(unit, dimension)
    if dim != DIMENSIONS[dimension]:
        raise UnitError(
            f"unit {unit!r} is not a {dimension} (expected e.g. {_EXAMPLES[dimension]!r})"
        )
    value = float(number) * factor
    if not math.isfinite(value):
        raise UnitError(f"{text!r} is not finite")
    return value
