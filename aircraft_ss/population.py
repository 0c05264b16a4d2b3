"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.analysis.population`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'PopulationResult': 'aircraft_ss.analysis.population.PopulationResult',
    'occupant': 'aircraft_ss.analysis.population.occupant_chain',
    'pilot_population': 'aircraft_ss.analysis.population.pilot_population',
    'seat_base_transmissibility': 'aircraft_ss.analysis.population.seat_base_transmissibility',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
