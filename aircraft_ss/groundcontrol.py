"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.nonlinear.closedloop`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ActiveComparison': 'aircraft_ss.nonlinear.closedloop.NonlinearComparison',
    'ActuatorLimits': 'aircraft_ss.nonlinear.closedloop.ActuatorLimits',
    'ClosedLoopRun': 'aircraft_ss.nonlinear.closedloop.ClosedLoopRun',
    'closed_loop_run': 'aircraft_ss.nonlinear.closedloop.closed_loop_run',
    'compare_designs': 'aircraft_ss.nonlinear.closedloop.compare_nonlinear',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
