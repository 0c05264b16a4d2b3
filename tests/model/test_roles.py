"""Roles: occupants and gears, declared in the file or inferred from the links."""

from pathlib import Path

import numpy as np
import pytest

from aircraft_ss import VARIANTS, ModelError, load_model, paper_model, parse_description
from aircraft_ss.model.roles import infer_gears, infer_occupants, topology
from aircraft_ss.model.shipped import paper_description

EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples"
PAPER = (Path(__file__).resolve().parents[2] / "aircraft_ss" / "data" / "paper.toml").read_text()


def test_declared_roles_of_the_paper_match_the_inferred_ones():
    desc = paper_description()
    declared = topology(desc)
    occ = infer_occupants(desc)
    assert [o.bodies for o in occ] == [o.bodies for o in declared.occupants]
    assert [o.point for o in occ] == [o.point for o in declared.occupants]
    gears = infer_gears(desc)
    assert [(g.tyre, g.strut) for g in gears] == [(g.tyre_link, g.strut) for g in declared.gears]


def test_paper_roles():
    topo = paper_model().topology
    pilot = topo.occupant()
    assert pilot is topo.occupant("pilot")
    assert (pilot.seat, pilot.head, pilot.point, pilot.seat_link) == (
        "y_s", "y_h", "seat_mount", "seat_suspension")
    assert [(g.name, g.tyre, g.ground, g.actuator, g.point) for g in topo.gears] == [
        ("nose", "y_tn", "r_n", "u_n", "nose_gear_mount"),
        ("left", "y_tl", "r_l", "u_l", "left_gear_mount"),
        ("right", "y_tr", "r_r", "u_r", "right_gear_mount")]


@pytest.mark.parametrize("variant", VARIANTS)
def test_roles_survive_every_variant(variant):
    model = paper_model(variant)
    topo = model.topology
    for occ in topo.occupants:
        assert set(occ.bodies) <= set(model.dofs)
        assert (occ.point is None) == (occ.floor_input is not None)
        if occ.floor_input:
            assert occ.floor_input in model.ground_inputs
    for gear in topo.gears:
        assert gear.ground in model.ground_inputs and gear.tyre in model.dofs
    assert bool(topo.occupants) == (variant != "aircraft")
    assert bool(topo.gears) == (variant != "pilot")


def test_renamed_model_infers_its_roles_and_equals_the_paper():
    model = load_model(EXAMPLES / "renamed.toml")
    paper = paper_model()
    assert model.description.occupants is None and model.description.gears is None
    occ = model.topology.occupant()
    assert (occ.seat, occ.head) == ("seat", "head")
    assert [g.ground for g in model.topology.gears] == ["runway_nose", "runway_left", "runway_right"]
    np.testing.assert_array_equal(model.K, paper.K)
    np.testing.assert_array_equal(model.M, paper.M)


def test_two_occupants_each_sit_on_their_point():
    model = load_model(EXAMPLES / "two_occupants.toml")
    topo = model.topology
    assert [o.name for o in topo.occupants] == ["pilot", "passenger"]
    assert topo.occupant().name == "pilot"  # the first declared is the default
    assert topo.occupant("passenger").point == "pax_seat_mount"
    pilot_variant = load_model(EXAMPLES / "two_occupants.toml", "pilot")
    # one floor input per seat point, each driving only its own occupant
    assert pilot_variant.ground_inputs == ("floor_seat_mount", "floor_pax_seat_mount")
    for occ in pilot_variant.topology.occupants:
        col = pilot_variant.ground_inputs.index(occ.floor_input)
        driven = {pilot_variant.dofs[i] for i in np.flatnonzero(pilot_variant.K_r[:, col])}
        assert driven == {occ.seat}


def test_unknown_occupant_lists_the_ones_there_are():
    with pytest.raises(ModelError, match="no occupant 'copilot'; the model has pilot"):
        paper_model().topology.occupant("copilot")
    with pytest.raises(ModelError, match="no occupant"):
        paper_model("aircraft").topology.occupant()
    with pytest.raises(ModelError, match="no gear 'tail'; the model has nose, left, right"):
        paper_model().topology.gear("tail")


@pytest.mark.parametrize("old, new, match", [
    ('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = ["y_p", "y_s", "y_l", "y_u", "y_h"]',
     r"occupants\.pilot: no link joins the seat 'y_p' to 'seat_mount'"),
    ('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = ["y_s", "y_p", "y_l", "y_u", "y_tn"]',
     r"occupants\.pilot: body 'y_tn' is not linked to the seat"),
    ('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = ["y_s", "y_p", "theta"]',
     r"occupants\.pilot\.bodies: no translational body 'theta'"),
    ('point = "seat_mount"', 'point = "cockpit"', r"occupants\.pilot\.point: no point 'cockpit'"),
    ('tyre = "nose_tyre"', 'tyre = "nose_gear"', r"gears\.nose\.tyre: link 'nose_gear' must join"),
    ('strut = "nose_gear"', 'strut = "left_gear"', r"gears\.nose\.strut: link 'left_gear' does not reach"),
    ('strut = "nose_gear"', 'strut = "wing"', r"gears\.nose\.strut: no link 'wing'"),
    ('label = "nose gear"', 'colour = "red"', r"gears\.nose: unknown key 'colour'"),
])
def test_bad_roles_name_the_entry(old, new, match):
    assert old in PAPER
    with pytest.raises(ModelError, match=match):
        paper_model_from(PAPER.replace(old, new, 1))


def paper_model_from(text):
    from aircraft_ss import Model
    return Model(parse_description(text, "edited.toml"))


def test_an_occupant_on_two_points_must_be_declared():
    text = PAPER[:PAPER.index("# -- roles")]
    text += '\n[links.backrest]\ntop = "y_u"\nbottom = "nose_gear_mount"\nk = "1 N/mm"\nc = "0 N*s/m"\n'
    with pytest.raises(ModelError, match=r"several fuselage points .*declare the occupant"):
        paper_model_from(text)
