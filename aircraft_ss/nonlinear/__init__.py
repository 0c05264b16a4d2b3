"""The nonlinear floor: the ground plant with oleo struts and lift-off tyres, its integrators and
compiled kernels, landing/taxi/take-off scenarios, Monte Carlo, the limits of the linear model,
the drop test and active gear closed around the nonlinear plant.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'ActuatorLimits': '.closedloop',
    'ClosedLoopRun': '.closedloop',
    'NonlinearComparison': '.closedloop',
    'closed_loop_run': '.closedloop',
    'compare_nonlinear': '.closedloop',
    'lagged_loop_growth': '.closedloop',
    'DropTest': '.droptest',
    'drop_test': '.droptest',
    'drop_step_bound': '.droptest',
    'RK4_DROP': '.droptest',
    'GroundRun': '.groundrun',
    'PILOT_LIMIT': '.groundrun',
    'ground_runs': '.groundrun',
    'GearExceedance': '.groundrun',
    'gear_exceedances': '.groundrun',
    'refuse_exceedances': '.groundrun',
    'integrate': '.integrators',
    'rk4': '.integrators',
    'rate_function': '.integrators',
    'remainder_function': '.integrators',
    'etd_matrices': '.integrators',
    'check_inputs': '.integrators',
    'check_finite': '.integrators',
    'resolve_method': '.integrators',
    'METHODS': '.integrators',
    'monte_carlo': '.montecarlo',
    'MonteCarloResult': '.montecarlo',
    'GroundPlant': '.plant',
    'GearLaw': '.plant',
    'ground_plant': '.plant',
    'stack_plants': '.plant',
    'airborne_state': '.scenarios',
    'check_contact': '.scenarios',
    'landing_run': '.scenarios',
    'taxi_run': '.scenarios',
    'taxi_runs': '.scenarios',
    'takeoff_run': '.scenarios',
    'runway_inputs': '.scenarios',
    'taxi_reference': '.scenarios',
    'LinearComparison': '.validity',
    'compare_bumps': '.validity',
    'compare_landings': '.validity',
}

#: Names of version 0.1, still resolved with a ``DeprecationWarning`` naming the new one.
_MOVED = {
    'taxi': 'aircraft_ss.nonlinear.scenarios.taxi_run',
    'landing': 'aircraft_ss.nonlinear.scenarios.landing_run',
    'takeoff': 'aircraft_ss.nonlinear.scenarios.takeoff_run',
    'compare_designs': 'aircraft_ss.nonlinear.closedloop.compare_nonlinear',
    'ActiveComparison': 'aircraft_ss.nonlinear.closedloop.NonlinearComparison',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS, _MOVED)
