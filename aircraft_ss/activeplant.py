"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.active.plant`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ActivePlant': 'aircraft_ss.active.plant.ActivePlant',
    'ModalTable': 'aircraft_ss.active.plant.ModalTable',
    'active_plant': 'aircraft_ss.active.plant.active_plant',
    'gear_mounts': 'aircraft_ss.active.plant.gear_mounts',
    'realistic_sensors': 'aircraft_ss.active.plant.realistic_sensors',
    'role_outputs': 'aircraft_ss.active.plant.role_outputs',
    'sensor_kind': 'aircraft_ss.active.plant.sensor_kind',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
