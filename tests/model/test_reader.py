"""Bad input: every problem of a description is a ModelError naming the entry and the file."""

from importlib import resources

import pytest

from aircraft_ss import ModelError, load_model

PAPER = resources.files("aircraft_ss").joinpath("data/paper.toml").read_text(encoding="utf-8")


def write(tmp_path, text):
    path = tmp_path / "model.toml"
    path.write_text(text, encoding="utf-8")
    return path


def replace_once(text, old, new):
    assert text.count(old) >= 1, old
    return text.replace(old, new, 1)


def test_paper_file_loads(tmp_path):
    m = load_model(write(tmp_path, PAPER))
    assert m.n == 11


def test_modelerror_is_valueerror():
    assert issubclass(ModelError, ValueError)


CASES = [
    ("syntax", lambda t: t.replace('[bodies.y_tn]', '[bodies.y_tn'), "TOML syntax error"),
    ("unknown table", lambda t: t + '\n[wings]\nspan = "30 m"\n', r"unknown table \[wings\]"),
    ("unknown key", lambda t: replace_once(t, 'mass = "130 kg"', 'mass = "130 kg"\ncolour = "red"'),
     r"bodies\.y_tn: unknown key 'colour'"),
    ("unknown unit", lambda t: replace_once(t, 'k = "1.59e3 N/mm"', 'k = "1.59e3 N/furlong"'),
     r"links\.nose_tyre\.k: unknown unit 'furlong'"),
    ("wrong dimension", lambda t: replace_once(t, 'mass = "130 kg"', 'mass = "130 N/mm"'),
     r"bodies\.y_tn\.mass: unit 'N/mm' is not a mass"),
    ("negative mass", lambda t: replace_once(t, 'mass = "130 kg"', 'mass = "-130 kg"'),
     r"bodies\.y_tn\.mass: mass must be positive"),
    ("zero inertia", lambda t: replace_once(t, 'inertia = "65e9 kg*mm^2"', 'inertia = "0 kg*mm^2"'),
     r"bodies\.phi\.inertia: inertia must be positive"),
    ("zero stiffness", lambda t: replace_once(t, 'k = "31 N/mm"', 'k = "0 N/mm"'),
     r"links\.seat_suspension\.k: stiffness must be positive"),
    ("negative damping", lambda t: replace_once(t, 'c = "0.83 N*s/mm"', 'c = "-0.83 N*s/mm"'),
     r"links\.seat_suspension\.c: damping must not be negative"),
    ("infinite stiffness", lambda t: replace_once(t, 'k = "31 N/mm"', 'k = "1e999 N/mm"'),
     r"links\.seat_suspension\.k: .*not finite"),
    ("negative length", lambda t: replace_once(t, 'forward = "7000 mm"', 'forward = "-7000 mm"'),
     r"points\.seat_mount\.forward: length must be positive"),
    ("zero length", lambda t: replace_once(t, 'forward = "7000 mm"', 'forward = "0 mm"'),
     r"points\.seat_mount\.forward: length must be positive"),
    ("missing unit", lambda t: replace_once(t, 'mass = "130 kg"', 'mass = 130'),
     r"bodies\.y_tn\.mass: the number 130 has no unit: .*'130 kg'"),
    ("link to missing DOF", lambda t: replace_once(t, 'top = "y_h"', 'top = "y_head"'),
     r"links\.neck\.top: no body or point 'y_head'"),
    ("link to missing point", lambda t: replace_once(t, 'bottom = "seat_mount"', 'bottom = "seat_rail"'),
     r"links\.seat_suspension\.bottom: no body or point 'seat_rail'"),
    ("missing stiffness", lambda t: replace_once(t, 'k = "166.99 N/mm"\n', ''),
     r"links\.neck: missing key 'k'"),
    ("mass and inertia", lambda t: replace_once(t, 'mass = "130 kg"', 'mass = "130 kg"\ninertia = "1 kg*m^2"'),
     r"bodies\.y_tn: give exactly one"),
    ("fuselage names a missing body", lambda t: replace_once(t, 'pitch = "theta"', 'pitch = "pitch"'),
     r"fuselage\.pitch: no body 'pitch'"),
    ("two sides", lambda t: replace_once(t, 'forward = "7000 mm"', 'forward = "7000 mm"\naft = "1 m"'),
     r"points\.seat_mount: give at most one of 'aft' and 'forward'"),
    ("symbol for no value", lambda t: replace_once(t, 'symbols = { mass = "m_tn" }', 'symbols = { k = "m_tn" }'),
     r"bodies\.y_tn\.symbols\.k: no value 'k'"),
    ("shared symbol, two values", lambda t: replace_once(t, 'aft = "1940 mm"', 'aft = "1950 mm"'),
     r"symbol 'l_t' is given different values"),
    ("free body", lambda t: t + '\n[bodies.y_x]\nmass = "1 kg"\n', r"free body .*y_x"),
]


@pytest.mark.parametrize("name, mutate, match", CASES, ids=[c[0] for c in CASES])
def test_bad_input_names_the_entry_and_file(tmp_path, name, mutate, match):
    path = write(tmp_path, mutate(PAPER))
    with pytest.raises(ModelError, match=match) as info:
        load_model(path)
    assert str(path) in str(info.value)


def test_removing_the_nose_gear_frees_the_pitch(tmp_path):
    start = PAPER.index("[links.nose_gear]")
    end = PAPER.index("[links.left_gear]")
    text = PAPER[:start] + PAPER[end:]
    with pytest.raises(ModelError, match=r"gears\.nose\.strut: no link 'nose_gear'"):
        load_model(write(tmp_path, text))
    g0, g1 = text.index("[gears.nose]"), text.index("[gears.left]")
    with pytest.raises(ModelError, match=r"free body .*theta"):
        load_model(write(tmp_path, text[:g0] + text[g1:]))


def test_unreadable_file(tmp_path):
    with pytest.raises(ModelError, match="cannot read"):
        load_model(tmp_path / "missing.toml")


def test_unknown_variant():
    from aircraft_ss import paper_model

    with pytest.raises(ModelError, match="unknown variant 'lateral'"):
        paper_model("lateral")


def test_unknown_parameter_names_known_ones():
    from aircraft_ss import paper_model

    with pytest.raises(ModelError, match="unknown parameter 'k_xx'.*k_fs"):
        paper_model(k_xx=1.0)


def test_bad_value_on_change():
    from aircraft_ss import paper_model

    with pytest.raises(ModelError, match="links.seat_suspension.k: stiffness must be positive"):
        paper_model(k_fs=-1.0)


def test_shared_symbol_changes_both_values():
    from aircraft_ss import paper_model

    m = paper_model(l_t=2.5)
    p = m.description.parameters
    assert p["points.left_gear_mount.aft"].value == p["points.right_gear_mount.aft"].value == 2.5
