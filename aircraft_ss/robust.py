"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.active.robust`,
:mod:`aircraft_ss.algorithms.synthesis`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DEFAULT_PERFORMANCE': 'aircraft_ss.active.robust.DEFAULT_PERFORMANCE',
    'GammaNotReachedError': 'aircraft_ss.algorithms.synthesis.GammaNotReachedError',
    'GeneralizedPlant': 'aircraft_ss.algorithms.synthesis.GeneralizedPlant',
    'RankConditionError': 'aircraft_ss.algorithms.synthesis.RankConditionError',
    'RobustDesign': 'aircraft_ss.active.robust.RobustDesign',
    'generalized_plant': 'aircraft_ss.active.robust.generalized_plant',
    'h2_design': 'aircraft_ss.active.robust.h2_design',
    'h2_norm': 'aircraft_ss.algorithms.synthesis.h2_norm',
    'hinf_design': 'aircraft_ss.active.robust.hinf_design',
    'hinf_norm': 'aircraft_ss.algorithms.synthesis.hinf_norm',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
