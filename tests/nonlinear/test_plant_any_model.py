"""The nonlinear ground plant from the roles: rigid renamed, beam-fuselage and shipped flexible models."""

import numpy as np
import pytest

from aircraft_ss import ModelError, flexible_model
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.nonlinear import (
    GroundPlant,
    airborne_state,
    closed_loop_run,
    landing_run,
    monte_carlo,
    takeoff_run,
    taxi_run,
)


@pytest.fixture(scope="module")
def flexible():
    return flexible_model()


@pytest.fixture(scope="module", params=["turboprop", "beam_cabin", "beam_tail", "flexible"])
def any_model(request):
    return request.getfixturevalue(request.param)


def _jacobian(fun, z0, h):
    cols = []
    for i in range(z0.size):
        e = np.zeros_like(z0)
        e[i] = h[i]
        cols.append((fun(z0 + e) - fun(z0 - e)) / (2 * h[i]))
    return np.array(cols).T


def test_the_beam_node_strut_is_a_gear_of_the_topology(beam_cabin):
    nose = beam_cabin.topology.gear("nose_strut")
    assert nose.point is None and nose.node == "v_2" and nose.mount == "v_2"
    assert [o.name for o in beam_cabin.topology.occupants] == ["pilot", "row3", "row9"]
    assert beam_cabin.topology.structure_dofs[0] == "rollangle"
    assert set(beam_cabin.topology.beam_dofs) == {f"{p}_{i}" for p in ("v", "rot") for i in range(1, 9)}


def test_the_static_state_is_an_equilibrium_and_the_gears_carry_the_weight(any_model):
    plant = GroundPlant(any_model)
    ng = len(any_model.ground_inputs)
    xdd, q = plant.accelerations(np.zeros(2 * any_model.n), np.zeros(ng), np.zeros(ng), lift=0.0)
    assert np.abs(any_model.M @ xdd).max() < 1e-6 * plant.weight
    # the tyres carry the weight less nothing: their loads add up to the total weight
    assert q[5].sum() == pytest.approx(plant.weight, rel=1e-9)
    # total weight = g times the total mass (the rigid lift of every body)
    assert plant.weight == pytest.approx(plant.gravity * float(plant.rise @ any_model.M @ plant.rise), rel=1e-12)


def test_the_lift_balances_the_weight_on_every_rigid_mode(any_model):
    plant = GroundPlant(any_model)
    y0 = airborne_state(plant)
    ng = len(any_model.ground_inputs)
    xdd, q = plant.accelerations(y0, np.zeros(ng), np.zeros(ng), lift=1.0)
    assert np.abs(any_model.M @ xdd).max() < 1e-6 * plant.weight
    assert np.abs(q[5]).max() < 1e-6 * plant.weight  # tyres just touching, unloaded
    assert np.all(q[0] < 0)  # every strut on its top-out stop


def test_the_linearised_plant_is_to_statespace(any_model):
    plant = GroundPlant(any_model)
    sys = plant.iosystem()
    lin = any_model.to_statespace()
    assert sys.state_labels == lin.state_labels
    assert sys.output_labels[:lin.noutputs] == lin.output_labels
    ng, na = len(any_model.ground_inputs), len(any_model.actuators)
    x0, u0 = np.zeros(sys.nstates), np.zeros(sys.ninputs)
    # central differences; the rate steps small, for the struts' quadratic orifice damping
    # differs in compression and rebound (its one-sided curvature is the difference's error)
    hx = np.r_[np.full(any_model.n, 1e-7), np.full(any_model.n, 1e-10)]
    hu = np.array([1e-9] * ng + [1.0] * na + [1e-10] * ng)  # a runway height moves v by M^-1 C_r r
    A = _jacobian(lambda x: sys.updfcn(0, x, u0, {}), x0, hx)
    B = _jacobian(lambda u: sys.updfcn(0, x0, u, {}), u0, hu)
    C = _jacobian(lambda x: sys.outfcn(0, x, u0, {}), x0, hx)
    D = _jacobian(lambda u: sys.outfcn(0, x0, u, {}), u0, hu)
    k, m = lin.noutputs, lin.ninputs
    for got, want in ((A, lin.A), (B[:, :m], lin.B), (C[:k], lin.C), (D[:k, :m], lin.D)):
        assert np.abs(got - want).max() <= 1e-6 * np.abs(want).max()


def test_a_landing_on_each_model_is_absorbed_by_its_gears(any_model):
    plant = GroundPlant(any_model)
    run = landing_run(plant, 2.0, duration=0.6)
    assert np.isfinite(run.strut_force).all()
    assert run.tyre_force.min() >= 0.0
    # the struts stroke beyond their static points only by what the sink energy needs
    peak = run.strut_force.max(axis=-1)
    assert np.all(peak > np.array([law.static_load for law in plant.laws]))


def test_taxi_takeoff_monte_carlo_and_closed_loop_on_the_flexible_model(flexible):
    from aircraft_ss.active import skyhook_design

    plant = GroundPlant(flexible)
    profile = runway.iso8608("C", 40.0, seed=3)
    run = taxi_run(plant, profile, 10.0, duration=1.0)
    assert np.isfinite(run.seat_acceleration).all() and run.tyre_force.min() >= 0.0
    # on a smooth runway the taxi stays at the static equilibrium
    flat = taxi_run(plant, runway.step(0.0, 0.0, 40.0), 10.0, duration=0.5)
    assert np.abs(flat.seat_acceleration).max() < 1e-6
    off = takeoff_run(plant, profile, liftoff_speed=12.0, acceleration=8.0, start_speed=6.0)
    assert np.isfinite(off.strut_force).all()
    mc = monte_carlo(plant, [runway.iso8608("C", 30.0, seed=s) for s in range(2)], 10.0, duration=0.5)
    assert len(mc.load_factor) == 2
    cl = closed_loop_run(plant, skyhook_design(flexible), profile, 10.0, 0.5)
    assert np.isfinite(cl.force).all() and np.abs(cl.force).max() > 0


def test_a_model_without_gears_names_the_missing_role(turboprop):
    from conftest import TURBOPROP_TOML, model_from_toml

    pilot_only = model_from_toml(TURBOPROP_TOML, "turboprop", "pilot")
    with pytest.raises(ModelError, match="gear role"):
        GroundPlant(pilot_only)
