"""Signal names: states, short input names, the floor outputs of each occupant."""

from pathlib import Path

import pytest

from aircraft_ss.model.naming import floor_outputs, floor_points, short_names, state_names
from aircraft_ss.model.shipped import load_model, paper_model

ROOT = Path(__file__).resolve().parents[2]


def test_state_names_displacements_then_rates():
    assert state_names(("a", "b", "c")) == ["a", "b", "c", "a_dot", "b_dot", "c_dot"]
    assert state_names([]) == []


@pytest.mark.parametrize("names, expected", [
    (["r_n", "r_m", "plain"], {"r_n": "n", "r_m": "m", "plain": "plain"}),
    (["a_x", "b_x_y"], {"a_x": "x", "b_x_y": "x_y"}),
    (["runway_left", "taxiway_left"], {"runway_left": "runway_left", "taxiway_left": "taxiway_left"}),
    (["_lead", "x_lead"], {"_lead": "_lead", "x_lead": "lead"}),
    (["a_b", "a_b"], {"a_b": "b"}),
    (["runway_nose", "force_nose"], {"runway_nose": "runway_nose", "force_nose": "force_nose"}),   # one kind per call
])
def test_short_names_after_the_first_underscore_unless_they_clash(names, expected):
    assert short_names(names) == expected


def test_short_names_of_one_kind_are_unique():
    names = ["runway_nose", "runway_left", "runway_right", "left", "x_y"]
    out = short_names(names)
    assert len(set(out.values())) == len(out)


def test_one_occupant_gets_floor_ddot_at_its_seat_point():
    m = paper_model()
    seats = {o.point for o in m.topology.occupants}
    assert floor_points(m) == sorted(seats) == [next(iter(seats))]
    assert floor_outputs(m) == {m.topology.occupants[0].name: "floor_ddot"}
    # the seat point is where an occupant's link meets the fuselage
    bodies = set(m.topology.occupant_bodies)
    ends = {e for link in m.description.links if {link.top, link.bottom} & bodies
            for e in (link.top, link.bottom)} - bodies
    assert set(floor_points(m)) == ends


def test_two_occupants_get_one_floor_output_each():
    m = load_model(ROOT / "docs" / "examples" / "two_occupants.toml")
    names = [o.name for o in m.topology.occupants]
    assert len(names) == 2
    assert floor_outputs(m) == {n: f"floor_ddot_{n}" for n in names}
    assert len(floor_points(m)) == len({o.point for o in m.topology.occupants})


def test_a_pilot_on_a_rigid_floor_has_no_fuselage_point():
    m = paper_model("pilot")
    assert floor_points(m) == []           # the floor is a ground input, not a point
    assert floor_outputs(m) == {}
