import math

import pytest

from aircraft_ss.model.units import UnitError, parse_quantity


@pytest.mark.parametrize("text, dim, si", [
    ("130 kg", "mass", 130.0),
    ("22e3 kg", "mass", 22e3),
    ("1.59e3 N/mm", "stiffness", 1.59e6),
    ("4.066 N*s/mm", "damping", 4066.0),
    ("100e9 kg*mm^2", "inertia", 1e5),
    ("7760 mm", "length", 7.76),
    ("2e4 N/m", "stiffness", 2e4),
    ("1 kN/mm", "stiffness", 1e6),
    ("0.00776 km", "length", 7.76),
    ("1 kN*s/m", "damping", 1e3),
    ("1.5 t", "mass", 1.5e3),
])
def test_conversion_to_si(text, dim, si):
    assert math.isclose(parse_quantity(text, dim), si, rel_tol=1e-15)


def test_same_quantity_two_spellings_agree():
    # 1 N = 1 kg*m/s^2, so N*s/m and kg/s are the same damping unit
    assert parse_quantity("3 N*s/m", "damping") == parse_quantity("3 kg/s", "damping")


@pytest.mark.parametrize("text, dim, match", [
    ("1 N/furlong", "stiffness", "furlong"),
    ("130 N/mm", "mass", "not a mass"),
    ("130", "mass", "no unit"),
    ("kg", "mass", "not a number"),
    ("1e400 kg", "mass", "not finite"),
    ("1 N/m/s", "damping", "more than one"),
    ("1 N/", "stiffness", "empty side"),
    (130, "mass", "the number 130 has no unit: .* .130 kg."),
    ("130", "mass", "has no unit: .* .130 kg."),
    ([130], "mass", "expected a string"),
])
def test_bad_quantities(text, dim, match):
    with pytest.raises(UnitError, match=match):
        parse_quantity(text, dim)


def test_unknown_dimension():
    with pytest.raises(UnitError, match="unknown dimension"):
        parse_quantity("1 kg", "colour")


def test_gear_law_dimensions():
    assert parse_quantity("10 MPa", "pressure") == 10e6
    assert parse_quantity("80 bar", "pressure") == 8e6
    assert parse_quantity("101.325 kPa", "pressure") == pytest.approx(101325.0)
    assert parse_quantity("4 l", "volume") == pytest.approx(4e-3)
    assert parse_quantity("7 kN*s^2/m^2", "quadratic damping") == 7e3
    assert parse_quantity("50 mm/s", "velocity") == pytest.approx(0.05)
    with pytest.raises(UnitError, match="not a pressure"):
        parse_quantity("10 N/m", "pressure")
