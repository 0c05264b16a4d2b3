"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.naming`,
:mod:`aircraft_ss.model.statespace`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'REALIZATIONS': 'aircraft_ss.model.statespace.REALIZATIONS',
    'floor_outputs': 'aircraft_ss.model.naming.floor_outputs',
    'floor_points': 'aircraft_ss.model.naming.floor_points',
    'output_groups': 'aircraft_ss.model.statespace.output_groups',
    'realization_transform': 'aircraft_ss.model.statespace.realization_transform',
    'short_names': 'aircraft_ss.model.naming.short_names',
    'state_names': 'aircraft_ss.model.naming.state_names',
    'to_statespace': 'aircraft_ss.model.statespace.to_statespace',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
