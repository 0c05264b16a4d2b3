"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.roles`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'Gear': 'aircraft_ss.model.roles.Gear',
    'Occupant': 'aircraft_ss.model.roles.Occupant',
    'Topology': 'aircraft_ss.model.roles.Topology',
    'infer_gears': 'aircraft_ss.model.roles.infer_gears',
    'infer_occupants': 'aircraft_ss.model.roles.infer_occupants',
    'topology': 'aircraft_ss.model.roles.topology',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
