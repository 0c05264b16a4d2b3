"""The analysis floor: free vibration, pole-zero maps, transmissibility, parameter sweeps and
populations of occupants.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'free_vibration': '.freevibration',
    'modal_superposition': '.freevibration',
    'DampedModes': '.freevibration',
    'damped_modes': '.freevibration',
    'FreeVibrationStudy': '.freevibration',
    'free_vibration_study': '.freevibration',
    'ZERO_LIMIT': '.polezero',
    'PoleZeroMap': '.polezero',
    'channel_zeros': '.polezero',
    'pole_zero_map': '.polezero',
    'seat_base_transmissibility': '.population',
    'PopulationResult': '.population',
    'pilot_population': '.population',
    'occupant_chain': '.population',
    'SweepResult': '.sweeps',
    'sweep': '.sweeps',
    'SweepDesign': '.sweeps',
    'as_description': '.sweeps',
    'sweep_design': '.sweeps',
    'solve_variants': '.sweeps',
    'DEFAULT_OMEGA': '.transmissibility',
    'Transmissibility': '.transmissibility',
    'base_transmissibility': '.transmissibility',
    'carried_bodies': '.transmissibility',
    'floor_to_head': '.transmissibility',
    'runway_to_head': '.transmissibility',
    'seat_to_head': '.transmissibility',
}

#: Names of version 0.1, still resolved with a ``DeprecationWarning`` naming the new one.
_MOVED = {
    'occupant': 'aircraft_ss.analysis.population.occupant_chain',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS, _MOVED)
