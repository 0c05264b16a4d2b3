"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.excitation.tracks`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'COHERENCES': 'aircraft_ss.excitation.tracks.COHERENCES',
    'isotropic_coherence': 'aircraft_ss.excitation.tracks.isotropic_coherence',
    'track_coherence': 'aircraft_ss.excitation.tracks.track_coherence',
    'two_track_profiles': 'aircraft_ss.excitation.tracks.two_track_profiles',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
