"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.peaks`,
:mod:`aircraft_ss.analysis.transmissibility`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DEFAULT_OMEGA': 'aircraft_ss.analysis.transmissibility.DEFAULT_OMEGA',
    'Peak': 'aircraft_ss.algorithms.peaks.Peak',
    'Transmissibility': 'aircraft_ss.analysis.transmissibility.Transmissibility',
    'base_transmissibility': 'aircraft_ss.analysis.transmissibility.base_transmissibility',
    'carried_bodies': 'aircraft_ss.analysis.transmissibility.carried_bodies',
    'find_peaks': 'aircraft_ss.algorithms.peaks.find_peaks',
    'floor_to_head': 'aircraft_ss.analysis.transmissibility.floor_to_head',
    'largest_peak': 'aircraft_ss.algorithms.peaks.largest_peak',
    'parabola_vertex': 'aircraft_ss.algorithms.peaks.parabola_vertex',
    'runway_to_head': 'aircraft_ss.analysis.transmissibility.runway_to_head',
    'seat_to_head': 'aircraft_ss.analysis.transmissibility.seat_to_head',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
