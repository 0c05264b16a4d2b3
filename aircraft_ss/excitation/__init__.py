"""The excitation floor: runway profiles (ISO 8608, bumps), correlated tracks, and the runway inputs
of a model (wheelbase delay, taxi and landing-impact runs).
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'RunwayGeometry': '.inputs',
    'TWO_TRACKS_DEPRECATED': '.inputs',
    'ISO2631_F_MAX': '.rideband',
    'RIDE_BAND': '.rideband',
    'RIDE_TOLERANCE': '.rideband',
    'ride_band_plant': '.rideband',
    'ride_band_cut': '.rideband',
    'ride_outputs': '.rideband',
    'delayed_runway_response': '.inputs',
    'landing_impact': '.inputs',
    'runway_frequency_response': '.inputs',
    'runway_geometry': '.inputs',
    'runway_system': '.inputs',
    'taxi': '.inputs',
    'taxi_inputs': '.inputs',
    'DEFAULT_SPACING': '.profiles',
    'ISO8608_BAND': '.profiles',
    'ISO8608_CLASSES': '.profiles',
    'ISO8608_N0': '.profiles',
    'Profile': '.profiles',
    'from_csv': '.profiles',
    'iso8608': '.profiles',
    'iso8608_level': '.profiles',
    'iso8608_psd': '.profiles',
    'one_minus_cosine': '.profiles',
    'ramp': '.profiles',
    'sine': '.profiles',
    'step': '.profiles',
    'COHERENCES': '.tracks',
    'isotropic_coherence': '.tracks',
    'track_coherence': '.tracks',
    'two_track_profiles': '.tracks',
    'surface_profiles': '.tracks',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
