"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.analysis.polezero`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'PoleZeroMap': 'aircraft_ss.analysis.polezero.PoleZeroMap',
    'ZERO_LIMIT': 'aircraft_ss.analysis.polezero.ZERO_LIMIT',
    'channel_zeros': 'aircraft_ss.analysis.polezero.channel_zeros',
    'pole_zero_map': 'aircraft_ss.analysis.polezero.pole_zero_map',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
