"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.excitation.profiles`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DEFAULT_SPACING': 'aircraft_ss.excitation.profiles.DEFAULT_SPACING',
    'ISO8608_BAND': 'aircraft_ss.excitation.profiles.ISO8608_BAND',
    'ISO8608_CLASSES': 'aircraft_ss.excitation.profiles.ISO8608_CLASSES',
    'ISO8608_N0': 'aircraft_ss.excitation.profiles.ISO8608_N0',
    'Profile': 'aircraft_ss.excitation.profiles.Profile',
    'from_csv': 'aircraft_ss.excitation.profiles.from_csv',
    'iso8608': 'aircraft_ss.excitation.profiles.iso8608',
    'iso8608_level': 'aircraft_ss.excitation.profiles.iso8608_level',
    'iso8608_psd': 'aircraft_ss.excitation.profiles.iso8608_psd',
    'one_minus_cosine': 'aircraft_ss.excitation.profiles.one_minus_cosine',
    'ramp': 'aircraft_ss.excitation.profiles.ramp',
    'sine': 'aircraft_ss.excitation.profiles.sine',
    'step': 'aircraft_ss.excitation.profiles.step',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
