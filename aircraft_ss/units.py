"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.units`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DIMENSIONS': 'aircraft_ss.model.units.DIMENSIONS',
    'UnitError': 'aircraft_ss.model.units.UnitError',
    'parse_quantity': 'aircraft_ss.model.units.parse_quantity',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
