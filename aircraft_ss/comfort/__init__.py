"""The comfort floor: ISO 2631-1 weightings and metrics (:mod:`~aircraft_ss.comfort.iso2631`),
random-runway comfort from the spectra (:mod:`~aircraft_ss.comfort.randomrunway`), speed sweeps,
verdicts and cabin maps.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'cabin_comfort_map': '.cabin',
    'CabinMap': '.cabin',
    'stiffness_sweep': '.cabin',
    'StiffnessSweep': '.cabin',
    'sampling_loss': '.iso2631',
    'COMFORT_SCALE': '.iso2631',
    'HGCZ_LOWER_8H': '.iso2631',
    'HGCZ_UPPER_8H': '.iso2631',
    'HGCZ_B2_LOWER_8H': '.iso2631',
    'HGCZ_B2_UPPER_8H': '.iso2631',
    'caution_zone': '.iso2631',
    'ComfortResult': '.iso2631',
    'third_octave_bands': '.iso2631',
    'evaluate': '.iso2631',
    'comfort_label': '.iso2631',
    'health_zone': '.iso2631',
    'occupant_outputs': '.randomrunway',
    'ModeShare': '.randomrunway',
    'RandomRunwayResult': '.randomrunway',
    'random_runway_rms': '.randomrunway',
    'TwoTrackResult': '.randomrunway',
    'two_track_rms': '.randomrunway',
    'SpeedSweepResult': '.speeds',
    'comfort_speed_sweep': '.speeds',
    'speed_sweep_figure': '.speeds',
    'BandCheck': '.verdict',
    'band_check': '.verdict',
    'comfort_verdict': '.verdict',
    'weighting_sections': '.weightings',
    'WEIGHTINGS': '.weightings',
    'weighting': '.weightings',
    'band_of_max_sensitivity': '.weightings',
    'weighted_response': '.weightings',
    'running_rms': '.weightings',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
