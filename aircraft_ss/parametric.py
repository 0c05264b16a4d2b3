"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.eigen`,
:mod:`aircraft_ss.analysis.population`, :mod:`aircraft_ss.analysis.sweeps`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'PopulationResult': 'aircraft_ss.analysis.population.PopulationResult',
    'SweepResult': 'aircraft_ss.analysis.sweeps.SweepResult',
    'batched_eigh': 'aircraft_ss.algorithms.eigen.batched_eigh',
    'mac_matrix': 'aircraft_ss.algorithms.eigen.mac_matrix',
    'occupant': 'aircraft_ss.analysis.population.occupant_chain',
    'pilot_population': 'aircraft_ss.analysis.population.pilot_population',
    'seat_base_transmissibility': 'aircraft_ss.analysis.population.seat_base_transmissibility',
    'sweep': 'aircraft_ss.analysis.sweeps.sweep',
    'track_modes': 'aircraft_ss.algorithms.eigen.track_modes',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
