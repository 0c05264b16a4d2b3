"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.active.comparison`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ComparisonResult': 'aircraft_ss.active.comparison.ComparisonResult',
    'METRICS': 'aircraft_ss.active.comparison.METRICS',
    'compare': 'aircraft_ss.active.comparison.compare',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
