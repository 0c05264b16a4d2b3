import math
import re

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


@pytest.mark.parametrize("text, dim, fix", [
    ("12 kg m^2", "inertia", "kg*m^2"),        # a space for the '*'
    ("3 Ns/m", "damping", "N*s/m"),            # symbols run together
    ("3 N s / m", "damping", "N*s/m"),
    ("1 kgmm^2", "inertia", "kg*mm^2"),
    ("2 Kg", "mass", "kg"),                    # the case of a symbol
    ("5 newton/m", "stiffness", "N/m"),        # a spelled-out name
])
def test_unit_error_suggests_the_fix_and_the_fix_reads(text, dim, fix):
    with pytest.raises(UnitError, match=rf"did you mean '{re.escape(fix)}'\?"):
        parse_quantity(text, dim)
    number = text.split()[0]
    direct = parse_quantity(f"{number} {fix}", dim)       # the suggestion is what was meant
    assert direct == pytest.approx(float(number) * {"kg*m^2": 1, "N*s/m": 1, "kg*mm^2": 1e-6, "kg": 1,
                                                   "N/m": 1}[fix])


def test_unit_error_suggests_only_a_fix_of_the_right_dimension():
    # 'kgg' splits into kg*g, a mass squared: not offered; the dimension's example is
    with pytest.raises(UnitError, match=r"'kgg'; a mass is written e.g. 'kg'") as err:
        parse_quantity("4 kgg", "mass")
    assert "kg*g" not in str(err.value)
    # nothing close: no guess, the known units
    with pytest.raises(UnitError, match=r"furlong.*known units") as err:
        parse_quantity("1 N/furlong", "stiffness")
    assert "did you mean" not in str(err.value)


def test_a_description_with_a_spaced_unit_names_the_entry_and_the_fix():
    from pathlib import Path

    import aircraft_ss
    from aircraft_ss.exceptions import ModelError
    from aircraft_ss.model.reader import parse_description

    text = (Path(aircraft_ss.__file__).parent / "data" / "paper.toml").read_text(encoding="utf-8")
    assert '"100e9 kg*mm^2"' in text
    with pytest.raises(ModelError, match=r"bodies\.theta\.inertia: .*did you mean 'kg\*mm\^2'\?"):
        parse_description(text.replace('"100e9 kg*mm^2"', '"100e9 kg mm^2"', 1))
