"""Active landing gear: plant views, skyhook, LQR and LQG designs, comparison.

Each landing gear of the plant carries a force actuator in parallel with its
oleo (the gears' actuator inputs, :attr:`~aircraft_ss.model.Model.topology`;
N, positive extending the gear). The active-gear toolbox treats those forces
as control inputs and the runway heights under the tyres (the gears' ground
inputs, m) as disturbances. This module gathers its four modules, one
concept each, under one name (``from aircraft_ss import active``):

- :mod:`aircraft_ss.active.plant` -- :func:`active_plant`: the plant with a
  realistic sensor set (vertical fuselage acceleration at each gear
  attachment, gear strokes, seat-floor acceleration) and a per-mode
  controllability/observability table;
- :mod:`aircraft_ss.active.designs` -- three baseline designs, each a python-control
  controller plus its closed loop built with :func:`control.interconnect`
  (every signal name kept): :func:`skyhook_design` (ideal skyhook damper),
  :func:`lqr_design` (full-state LQR on a ride-comfort cost,
  :func:`lqr_cost`) and :func:`lqg_design` (that LQR on a Kalman estimate
  from the realistic sensors); :func:`passive_design` is the zero controller;
- :mod:`aircraft_ss.active.runs` -- the 1-cosine bump and ISO 8608 random runway
  runs (:func:`bump_run`, :func:`rough_run`);
- :mod:`aircraft_ss.active.comparison` -- :func:`compare`: passive against each
  design over those runs, with ISO 2631-1 ``Wk``-weighted seat acceleration,
  strokes, tyre deflections and forces.

All quantities are SI; frequencies are rad/s in python-control calls and Hz in
tables and plots.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'ComparisonResult': '.comparison',
    'METRICS': '.comparison',
    'compare': '.comparison',
    'SIGN_CONVENTION': '.conventions',
    'feedback_form': '.conventions',
    'with_names': '.conventions',
    'loop_margins': '.conventions',
    'closed_loop_design': '.designs',
    'ActiveDesign': '.designs',
    'UnstableDesignError': '.designs',
    'UnstableDesignWarning': '.designs',
    'passive_design': '.designs',
    'skyhook_design': '.designs',
    'as_design': '.designs',
    'search_design_plants': '.designs',
    'actuator_loop_growth': '.designs',
    'with_actuator_choice': '.designs',
    'Actuator': '.implementation',
    'actuated_system': '.implementation',
    'lag_actuator': '.implementation',
    'design_actuator': '.implementation',
    'Rolloff': '.implementation',
    'Load': '.implementation',
    'with_implementation': '.implementation',
    'LQRCost': '.optimal',
    'DEFAULT_WEIGHTS': '.optimal',
    'lqr_cost': '.optimal',
    'lqr_design': '.optimal',
    'lqg_design': '.optimal',
    'legacy_weights': '.optimal',
    'ActivePlant': '.plant',
    'ModalTable': '.plant',
    'active_plant': '.plant',
    'realistic_sensors': '.plant',
    'sensor_kind': '.plant',
    'role_outputs': '.plant',
    'gear_mounts': '.plant',
    'design_plant': '.plant',
    'actuated_plant': '.plant',
    'compare_robustness': '.retune',
    'robust_lqr': '.retune',
    'RobustDesign': '.robust',
    'DEFAULT_PERFORMANCE': '.robust',
    'generalized_plant': '.robust',
    'h2_design': '.robust',
    'hinf_design': '.robust',
    'ROLES': '.weights',
    'WeightTerm': '.weights',
    'weight_terms': '.weights',
    'inverse_unit': '.weights',
    'roughness_level': '.runs',
    'Run': '.runs',
    'run_from_profile': '.runs',
    'bump_run': '.runs',
    'rough_run': '.runs',
    'default_runs': '.runs',
    'discretize': '.sampled',
    'delay_line': '.sampled',
    'sampled_response': '.sampled',
    'UncertainParameter': '.uncertainty',
    'ParameterBox': '.uncertainty',
    'RobustnessResult': '.uncertainty',
    'parameter_box': '.uncertainty',
    'robustness_study': '.uncertainty',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
