"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.analysis.freevibration`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DampedModes': 'aircraft_ss.analysis.freevibration.DampedModes',
    'FreeVibrationStudy': 'aircraft_ss.analysis.freevibration.FreeVibrationStudy',
    'damped_modes': 'aircraft_ss.analysis.freevibration.damped_modes',
    'free_vibration': 'aircraft_ss.analysis.freevibration.free_vibration',
    'free_vibration_study': 'aircraft_ss.analysis.freevibration.free_vibration_study',
    'modal_superposition': 'aircraft_ss.analysis.freevibration.modal_superposition',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
