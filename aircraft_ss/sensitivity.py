"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.sensitivity`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'SensitivityResult': 'aircraft_ss.model.sensitivity.SensitivityResult',
    'frequency_sensitivities': 'aircraft_ss.model.sensitivity.frequency_sensitivities',
    'parameter_derivatives': 'aircraft_ss.model.sensitivity.parameter_derivatives',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
