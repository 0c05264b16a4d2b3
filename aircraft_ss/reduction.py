"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.reduction`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ReducedSystem': 'aircraft_ss.algorithms.reduction.ReducedSystem',
    'balanced_truncation': 'aircraft_ss.algorithms.reduction.balanced_truncation',
    'modal_truncation': 'aircraft_ss.algorithms.reduction.modal_truncation',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
