"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.beam`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'CANTILEVER_BETA_L': 'aircraft_ss.model.beam.CANTILEVER_BETA_L',
    'FREE_FREE_BETA_L': 'aircraft_ss.model.beam.FREE_FREE_BETA_L',
    'beam_blocks': 'aircraft_ss.model.beam.beam_blocks',
    'beam_mode_names': 'aircraft_ss.model.beam.beam_mode_names',
    'element_mass': 'aircraft_ss.model.beam.element_mass',
    'element_stiffness': 'aircraft_ss.model.beam.element_stiffness',
    'hermite': 'aircraft_ss.model.beam.hermite',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
