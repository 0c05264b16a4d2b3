"""The active-gear plant (aircraft_ss.active.plant): point sensors from the DOF outputs,
acceleration = j omega velocity, and the modes a centreline actuator cannot reach on a symmetric
aircraft."""

import numpy as np
import pytest

from aircraft_ss.active.plant import (
    ActivePlant,
    ModalTable,
    active_plant,
    gear_mounts,
    realistic_sensors,
    role_outputs,
    sensor_kind,
)
from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.shipped import paper_model


@pytest.fixture(scope="module")
def model():
    return paper_model()


@pytest.fixture(scope="module")
def plant(model):
    return active_plant(model)


def _rows(sys, names):
    idx = [sys.output_labels.index(n) for n in names]
    return np.asarray(sys.C)[idx], np.asarray(sys.D)[idx]


def test_point_outputs_are_the_point_vector_times_the_dof_outputs(model, plant):
    sys = plant.system
    for p in model.points:
        pv = model.point_vector(p)
        on = np.flatnonzero(pv)
        assert {model.dofs[i] for i in on} <= set(model.topology.fuselage_dofs)
        for kind, suffix in (("vel", "_dot"), ("acc", "_ddot")):
            C, D = _rows(sys, [f"{model.dofs[i]}{suffix}" for i in on])
            Cp, Dp = _rows(sys, [f"{kind}_{p}"])
            np.testing.assert_allclose(Cp[0], pv[on] @ C, rtol=1e-12, atol=1e-12 * np.abs(C).max())
            np.testing.assert_allclose(Dp[0], pv[on] @ D, rtol=1e-12, atol=1e-12 * max(np.abs(D).max(), 1.0))


def test_acceleration_is_j_omega_times_velocity_at_every_point(model, plant):
    sys = plant.system
    w = 2 * np.pi * np.array([0.7, 3.0, 11.0])
    H = sys(1j * w)
    for p in model.points:
        acc = H[sys.output_labels.index(f"acc_{p}")]
        vel = H[sys.output_labels.index(f"vel_{p}")]
        np.testing.assert_allclose(acc, 1j * w * vel, rtol=1e-9, atol=1e-12 * np.abs(acc).max())


def test_the_floor_sensor_is_the_acceleration_of_the_seat_point(model, plant):
    seat_point = model.topology.occupants[0].point
    Cf, Df = _rows(plant.system, ["floor_ddot"])
    Cp, Dp = _rows(plant.system, [f"acc_{seat_point}"])
    np.testing.assert_allclose(Cf, Cp, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(Df, Dp, rtol=1e-12, atol=1e-12)


def test_realistic_sensors_and_the_roles(model, plant):
    mounts = gear_mounts(model)
    assert set(mounts) == set(model.actuators)
    for point, sign in mounts.values():
        assert point in model.points and sign in (1.0, -1.0)
    assert plant.sensors == realistic_sensors(model)
    assert all(s.startswith(("acc_", "stroke_", "floor_ddot")) for s in plant.sensors)
    assert plant.controls == tuple(model.actuators) and plant.disturbances == tuple(model.ground_inputs)
    g = plant.measurement
    assert g.input_labels == list(plant.controls) and g.output_labels == list(plant.sensors)
    roles = role_outputs(model)
    occ = model.topology.occupants[0]
    assert roles["seat"] == f"{occ.seat}_ddot" and roles["head"] == f"{occ.head}_ddot"
    assert role_outputs(paper_model("vertical"))["roll"] is None


def test_every_mode_is_reached_by_all_gears_and_seen_by_the_realistic_sensors(plant):
    table = plant.modal_table()
    assert isinstance(table, ModalTable)
    assert table.uncontrollable.size == 0 and table.unobservable.size == 0
    assert np.all((table.controllability >= 0) & (table.controllability <= 1 + 1e-12))


def test_a_centreline_actuator_cannot_reach_the_antisymmetric_modes(model, plant):
    # the paper aircraft is left-right symmetric and its nose gear sits on the centreline:
    # the roll modes are orthogonal to the nose force and invisible in the nose stroke
    roll = model.dofs.index(model.topology.fuselage["roll"])
    links = {link.name: link for link in model.description.links}
    centre, sides = [], []
    for gear in model.topology.gears:
        tyre_body = model.dofs.index(links[gear.tyre_link].top)
        (centre if model.point_vector(gear.point)[roll] == 0 else sides).append((gear, tyre_body))
    assert len(centre) == 1 and len(sides) == 2
    gear = centre[0][0]
    stroke = f"stroke_{gear.actuator.split('_', 1)[1]}"
    table = plant.modal_table(actuators=[gear.actuator], sensors=[stroke])
    unreached = set(table.uncontrollable)
    assert unreached and unreached == set(table.unobservable)
    n = model.n
    still = [centre[0][1]] + [model.dofs.index(model.topology.fuselage[r]) for r in ("bounce", "pitch")]
    for i in unreached:
        v = table.vectors[:n, i]
        # antisymmetric: the side tyres move oppositely; bounce, pitch and the centre tyre stay still
        assert abs(v[sides[0][1]] + v[sides[1][1]]) < 1e-8 * np.abs(v).max()
        assert np.all(np.abs(v[still]) < 1e-8 * np.abs(v).max())
    # every other mode of a symmetric structure is symmetric: no roll, the side tyres together
    for i in set(range(len(table.poles))) - unreached:
        v = table.vectors[:n, i]
        assert abs(v[roll]) < 1e-8 * np.abs(v).max()
        assert abs(v[sides[0][1]] - v[sides[1][1]]) < 1e-8 * np.abs(v).max()


def test_refusals(model, plant):
    with pytest.raises(ModelError, match="'pilot' has no actuators"):
        active_plant(paper_model("pilot"))
    with pytest.raises(TypeError, match="aircraft_ss Model"):
        active_plant(plant.system)
    with pytest.raises(ValueError, match="unknown sensor set 'all'"):
        active_plant(model, "all")
    with pytest.raises(ValueError, match=r"sensors: unknown signal\(s\) 'y_q'"):
        active_plant(model, ["y_f_ddot", "y_q"])
    with pytest.raises(ValueError, match="actuators: give at least one"):
        plant.modal_table(actuators=[])
    assert isinstance(plant, ActivePlant) and "controls     u_n, u_l, u_r (N)" in str(plant)


@pytest.mark.parametrize("name, kind", [("acc_seat_mount", "acc"), ("floor_x", "acc"), ("vel_nose", "rate"),
                                        ("y_f_dot", "rate"), ("phi_ddot", "acc"), ("stroke_n", "stroke"),
                                        ("y_f", "stroke")])
def test_sensor_kind(name, kind):
    assert sensor_kind(name, floors=("floor_x",)) == kind
