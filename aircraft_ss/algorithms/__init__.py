"""Numerics that are not about aircraft: modal forms and fast responses, exponential integrators,
Riccati solves, H2/H-infinity synthesis, batched eigen-solvers and MAC, peaks, grids, reduction and
name-keeping interconnections of python-control systems.

The floor above ``_checks``/``exceptions``; it imports nothing else of the package.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'blas_threads': '.blasthreads',
    'machine_busy': '.blasthreads',
    'batched_eigh': '.eigen',
    'mac_matrix': '.eigen',
    'track_modes': '.eigen',
    'phi_functions': '.expint',
    'jacobians': '.expint',
    'ETDRK4': '.expint',
    'Waveform': '.expint',
    'foh_step': '.expint',
    'COND_MAX': '.fastresponse',
    'AGREEMENT': '.fastresponse',
    'FLEXIBLE_AGREEMENT': '.fastresponse',
    'NEAR_POLE': '.fastresponse',
    'SPREAD': '.fastresponse',
    'ModalForm': '.fastresponse',
    'eigenvector_condition': '.fastresponse',
    'modal_frequency_response': '.fastresponse',
    'modal_forced_response': '.fastresponse',
    'eigenvalue_spread': '.fastresponse',
    'SPREAD_MAX': '.fastresponse',
    'RIDE_BAND_HZ': '.grids',
    'hz_grid': '.grids',
    'omega_grid': '.grids',
    'frequency_grid': '.grids',
    'ClassicalMargins': '.loopatpoint',
    'loop_at_a_point': '.loopatpoint',
    'classical_margins': '.loopatpoint',
    'DiskMargins': '.margins',
    'LoopSensitivity': '.margins',
    'loop_transfer': '.margins',
    'disk_margins': '.margins',
    'disk_gain_phase': '.margins',
    'sensitivity_sigma': '.margins',
    'Peak': '.peaks',
    'find_peaks': '.peaks',
    'largest_peak': '.peaks',
    'parabola_vertex': '.peaks',
    'ReducedSystem': '.reduction',
    'Residualised': '.reduction',
    'balanced_truncation': '.reduction',
    'modal_truncation': '.reduction',
    'modal_residualisation': '.reduction',
    'residualisation_errors': '.reduction',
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
