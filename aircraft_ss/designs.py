"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.active.designs`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ActiveDesign': 'aircraft_ss.active.designs.ActiveDesign',
    'DEFAULT_WEIGHTS': 'aircraft_ss.active.optimal.DEFAULT_WEIGHTS',
    'LQRCost': 'aircraft_ss.active.optimal.LQRCost',
    'UnstableDesignError': 'aircraft_ss.active.designs.UnstableDesignError',
    'UnstableDesignWarning': 'aircraft_ss.active.designs.UnstableDesignWarning',
    'closed_loop_design': 'aircraft_ss.active.designs.closed_loop_design',
    'lqg_design': 'aircraft_ss.active.optimal.lqg_design',
    'lqr_cost': 'aircraft_ss.active.optimal.lqr_cost',
    'lqr_design': 'aircraft_ss.active.optimal.lqr_design',
    'passive_design': 'aircraft_ss.active.designs.passive_design',
    'skyhook_design': 'aircraft_ss.active.designs.skyhook_design',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
