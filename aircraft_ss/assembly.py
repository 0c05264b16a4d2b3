"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.assembly`,
:mod:`aircraft_ss.model.description`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'Assembly': 'aircraft_ss.model.assembly.Assembly',
    'assemble': 'aircraft_ss.model.assembly.assemble',
    'parameter_matrix': 'aircraft_ss.model.description.parameter_matrix',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
