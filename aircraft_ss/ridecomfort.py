"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.comfort.randomrunway`,
:mod:`aircraft_ss.comfort.speeds`, :mod:`aircraft_ss.comfort.verdict`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'BandCheck': 'aircraft_ss.comfort.verdict.BandCheck',
    'ModeShare': 'aircraft_ss.comfort.randomrunway.ModeShare',
    'RandomRunwayResult': 'aircraft_ss.comfort.randomrunway.RandomRunwayResult',
    'SpeedSweepResult': 'aircraft_ss.comfort.speeds.SpeedSweepResult',
    'TwoTrackResult': 'aircraft_ss.comfort.randomrunway.TwoTrackResult',
    'band_check': 'aircraft_ss.comfort.verdict.band_check',
    'comfort_speed_sweep': 'aircraft_ss.comfort.speeds.comfort_speed_sweep',
    'comfort_verdict': 'aircraft_ss.comfort.verdict.comfort_verdict',
    'occupant_outputs': 'aircraft_ss.comfort.randomrunway.occupant_outputs',
    'random_runway_rms': 'aircraft_ss.comfort.randomrunway.random_runway_rms',
    'speed_sweep_figure': 'aircraft_ss.comfort.speeds.speed_sweep_figure',
    'two_track_rms': 'aircraft_ss.comfort.randomrunway.two_track_rms',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
