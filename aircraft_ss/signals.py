"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.signals`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'connect': 'aircraft_ss.algorithms.signals.connect_by_name',
    'feedback': 'aircraft_ss.algorithms.signals.close_loop_by_name',
    'series': 'aircraft_ss.algorithms.signals.series_by_name',
    'subsystem': 'aircraft_ss.algorithms.signals.subsystem',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
