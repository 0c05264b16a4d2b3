"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.comfort.cabin`,
:mod:`aircraft_ss.model.shipped`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'CabinMap': 'aircraft_ss.comfort.cabin.CabinMap',
    'FLEXIBLE_FILE': 'aircraft_ss.model.shipped.FLEXIBLE_FILE',
    'StiffnessSweep': 'aircraft_ss.comfort.cabin.StiffnessSweep',
    'cabin_comfort_map': 'aircraft_ss.comfort.cabin.cabin_comfort_map',
    'flexible_description': 'aircraft_ss.model.shipped.flexible_description',
    'flexible_model': 'aircraft_ss.model.shipped.flexible_model',
    'rigid_counterpart': 'aircraft_ss.model.shipped.rigid_counterpart',
    'stiffness_sweep': 'aircraft_ss.comfort.cabin.stiffness_sweep',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
