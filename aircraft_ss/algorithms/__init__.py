"""Numerics that are not about aircraft: modal forms and fast responses, exponential integrators,
Riccati solves, H2/H-infinity synthesis, batched eigen-solvers and MAC, peaks, grids, reduction and
name-keeping interconnections of python-control systems.

The floor above ``_checks``/``exceptions``; it imports nothing else of the package.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'batched_eigh': '.eigen',
    'mac_matrix': '.eigen',
    'track_modes': '.eigen',
    'COND_MAX': '.fastresponse',
    'AGREEMENT': '.fastresponse',
    'NEAR_POLE': '.fastresponse',
    'SPREAD': '.fastresponse',
    'ModalForm': '.fastresponse',
    'eigenvector_condition': '.fastresponse',
    'foh_step': '.fastresponse',
    'modal_frequency_response': '.fastresponse',
    'modal_forced_response': '.fastresponse',
    'RIDE_BAND_HZ': '.grids',
    'frequency_grid': '.grids',
    'Peak': '.peaks',
    'find_peaks': '.peaks',
    'largest_peak': '.peaks',
    'parabola_vertex': '.peaks',
    'ReducedSystem': '.reduction',
    'balanced_truncation': '.reduction',
    'modal_truncation': '.reduction',
    'Residualised': '.reduction',
    'modal_residualisation': '.reduction',
    'subsystem': '.signals',
    'connect_by_name': '.signals',
    'series_by_name': '.signals',
    'close_loop_by_name': '.signals',
    'GeneralizedPlant': '.synthesis',
    'RankConditionError': '.synthesis',
    'GammaNotReachedError': '.synthesis',
    'h2_norm': '.synthesis',
    'hinf_norm': '.synthesis',
}

#: Names of version 0.1, still resolved with a ``DeprecationWarning`` naming the new one.
_MOVED = {
    'connect': 'aircraft_ss.algorithms.signals.connect_by_name',
    'series': 'aircraft_ss.algorithms.signals.series_by_name',
    'feedback': 'aircraft_ss.algorithms.signals.close_loop_by_name',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS, _MOVED)
