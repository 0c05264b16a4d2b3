"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.eigen`,
:mod:`aircraft_ss.analysis.sweeps`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'SweepDesign': 'aircraft_ss.analysis.sweeps.SweepDesign',
    'SweepResult': 'aircraft_ss.analysis.sweeps.SweepResult',
    'as_description': 'aircraft_ss.analysis.sweeps.as_description',
    'batched_eigh': 'aircraft_ss.algorithms.eigen.batched_eigh',
    'mac_matrix': 'aircraft_ss.algorithms.eigen.mac_matrix',
    'solve_variants': 'aircraft_ss.analysis.sweeps.solve_variants',
    'sweep': 'aircraft_ss.analysis.sweeps.sweep',
    'sweep_design': 'aircraft_ss.analysis.sweeps.sweep_design',
    'track_modes': 'aircraft_ss.algorithms.eigen.track_modes',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
