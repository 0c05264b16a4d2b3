"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.active.runs`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'Run': 'aircraft_ss.active.runs.Run',
    'bump_run': 'aircraft_ss.active.runs.bump_run',
    'default_runs': 'aircraft_ss.active.runs.default_runs',
    'rough_run': 'aircraft_ss.active.runs.rough_run',
    'roughness_level': 'aircraft_ss.active.runs.roughness_level',
    'run_from_profile': 'aircraft_ss.active.runs.run_from_profile',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
