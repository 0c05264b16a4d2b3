"""Every analysis at its defaults on beam models that are not the paper's, without a warning.

The shipped flexible model and ``beam_tail`` (no roll DOF, every gear on a point between beam
nodes, three occupants); ``beam_cabin`` has the same in tests/active/test_beam_designs.py and
tests/reporting/test_report_beam_model.py.
"""

import warnings

import numpy as np
import pytest

from aircraft_ss import flexible_model
from aircraft_ss.active import (
    as_design,
    generalized_plant,
    h2_design,
    hinf_design,
    lqg_design,
    lqr_design,
    skyhook_design,
)
from aircraft_ss.comfort.verdict import comfort_verdict
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.excitation.inputs import taxi
from aircraft_ss.nonlinear import (
    ActuatorLimits,
    GroundPlant,
    compare_nonlinear,
    lagged_loop_growth,
    landing_run,
    taxi_run,
)


@pytest.fixture(scope="module", params=["beam_tail", "flexible"])
def beam_model(request):
    return flexible_model() if request.param == "flexible" else request.getfixturevalue(request.param)


@pytest.fixture(scope="module")
def five(beam_model):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        P = generalized_plant(beam_model)
        return [skyhook_design(beam_model), lqr_design(beam_model), lqg_design(beam_model),
                h2_design(P), hinf_design(P)]


@pytest.mark.slow
def test_linear_runs_and_comfort_at_the_defaults(beam_model):
    bump = runway.one_minus_cosine(0.03, 5.0, total_length=60.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run = taxi(beam_model, bump, 10.0)
        verdict, _ = comfort_verdict(beam_model)
    assert run.reduction is not None and run.reduction.met     # the element modes residualised
    assert np.isfinite(run.outputs).all()
    assert verdict["seat_a_w_m_s2"] > 0


@pytest.mark.slow
def test_nonlinear_landing_and_taxi_at_the_defaults(beam_model):
    plant = GroundPlant(beam_model)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        landing = landing_run(plant, 2.0, duration=0.6)
        rough = taxi_run(plant, runway.iso8608("C", 40.0, seed=3), 10.0, duration=1.0)
    # the gears carry the landing: each strut beyond its static load, the tyres never pulling
    assert np.all(landing.strut_force.max(axis=-1) > [law.static_load for law in plant.laws])
    assert landing.tyre_force.min() >= 0.0 and not landing.exceedances
    assert np.isfinite(rough.seat_acceleration).all()


@pytest.mark.slow
def test_all_five_design_kinds_on_the_nonlinear_plant_at_the_defaults(beam_model, five):
    limits = ActuatorLimits()
    # every default design is stable with the nonlinear loop's actuator; those designed with it
    # hold it in their linear loops
    assert all(lagged_loop_growth(d, limits.lag) < 0 for d in five)
    designs = [as_design(d) for d in five]
    assert all(d.stable for d in designs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        nl = compare_nonlinear(GroundPlant(beam_model), five, runway.iso8608("A", 40.0, seed=2), 10.0, 1.0)
    assert nl.designs == ("skyhook", "lqr", "lqg", "h2", "hinf")
    assert not nl.saturated.any()
    known = [i for i, d in enumerate(designs) if d.actuator is not None]
    assert known                               # at least the LQG, H2 and H-infinity designs
    # a smooth runway and no saturation: the nonlinear plant gives each such design's linear
    # prediction (the loop of the plant, the design's actuator and its controller)
    np.testing.assert_allclose(nl.nonlinear[known], nl.linear[known], rtol=0.05)
