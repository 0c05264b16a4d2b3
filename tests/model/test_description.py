"""The description: names resolve to parameter paths, values change only where asked, bad values refused."""

import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.description import parameter_matrix
from aircraft_ss.model.shipped import paper_description


@pytest.fixture(scope="module")
def desc():
    return paper_description()


def test_a_shared_symbol_names_every_value_that_carries_it(desc):
    paths = desc.resolve("l_t")
    assert len(paths) == 2 and all(p.startswith("points.") for p in paths)       # both main gears aft
    assert desc.resolve(paths[0]) == (paths[0],)
    for symbol, names in desc.symbols.items():
        assert all(desc.parameters[n].symbol == symbol for n in names)
    with pytest.raises(ModelError, match="unknown parameter 'l_q'.*; known are the paths .* and the symbols"):
        desc.resolve("l_q")


def test_with_values_changes_a_copy_and_only_the_named_values(desc):
    before = {k: p.value for k, p in desc.parameters.items()}
    new = desc.with_values({"l_t": 2.5, "k_fs": "40 N/mm"})
    assert {k: p.value for k, p in desc.parameters.items()} == before      # the original is unchanged
    changed = {k for k in before if new.parameters[k].value != before[k]}
    assert changed == set(desc.resolve("l_t")) | set(desc.resolve("k_fs"))
    assert new.value("l_t") == 2.5
    assert new.value("k_fs") == pytest.approx(40e3, rel=1e-15)           # N/mm -> N/m
    assert new.parameters[desc.resolve("k_fs")[0]].text == "40 N/mm"


@pytest.mark.parametrize("value, message", [
    (True, "expected a real number"), (None, "expected a real number"), ([1.0], "expected a real number"),
    (1j, "expected a real number"), (-1.0, "must be positive"), (0.0, "must be positive"),
    (float("inf"), "must be finite"), ("3 kg", "links.seat_suspension.k"),
])
def test_bad_stiffness_values_are_refused_naming_the_parameter(desc, value, message):
    path = desc.resolve("k_fs")[0]
    with pytest.raises(ModelError, match=message) as err:
        desc.with_values({"k_fs": value})
    assert path in str(err.value)


def test_zero_damping_is_allowed_negative_is_not(desc):
    assert desc.with_values({"c_fs": 0.0}).value("c_fs") == 0.0
    with pytest.raises(ModelError, match="damping must not be negative"):
        desc.with_values({"c_fs": -1.0})
    with pytest.raises(ModelError, match="parameter names must be strings"):
        desc.with_values({3: 1.0})


def test_structure_lookups(desc):
    assert desc.ground_inputs == tuple(dict.fromkeys(
        end[len("ground:"):] for link in desc.links for end in (link.top, link.bottom)
        if end.startswith("ground:")))
    assert len(desc.actuators) == sum(1 for link in desc.links if link.actuator)
    rot = [b.name for b in desc.bodies if b.rotational]
    assert set(rot) == {desc.fuselage["pitch"], desc.fuselage["roll"]}
    assert desc.point(desc.points[0].name) is desc.points[0]
    assert desc.link(desc.links[-1].name) is desc.links[-1]
    with pytest.raises(ModelError, match="no point 'tail'"):
        desc.point("tail")
    with pytest.raises(ModelError, match="no link 'tail'"):
        desc.link("tail")


def test_parameter_matrix_rows_are_the_values_in_path_order(desc):
    P = parameter_matrix(desc, 3)
    assert P.shape == (3, len(desc.parameters))
    np.testing.assert_array_equal(P[0], [p.value for p in desc.parameters.values()])
    assert (P == P[:1]).all()


def test_an_unknown_symbol_or_path_gets_the_closest_known_ones():
    from aircraft_ss import paper_model
    from aircraft_ss.exceptions import ModelError

    model = paper_model()
    with pytest.raises(ModelError, match=r"unknown parameter 'k_fz'; did you mean 'k_fs'\?"):
        model.with_values(k_fz=1.0)
    path = model.description.resolve("k_fs")[0]
    with pytest.raises(ModelError, match=rf"did you mean '{path}'"):
        model.with_values(**{path[:-1] + "x": 1.0})
