"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.algorithms.fastresponse`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'AGREEMENT': 'aircraft_ss.algorithms.fastresponse.AGREEMENT',
    'COND_MAX': 'aircraft_ss.algorithms.fastresponse.COND_MAX',
    'ModalForm': 'aircraft_ss.algorithms.fastresponse.ModalForm',
    'NEAR_POLE': 'aircraft_ss.algorithms.fastresponse.NEAR_POLE',
    'SPREAD': 'aircraft_ss.algorithms.fastresponse.SPREAD',
    'eigenvector_condition': 'aircraft_ss.algorithms.fastresponse.eigenvector_condition',
    'foh_step': 'aircraft_ss.algorithms.fastresponse.foh_step',
    'modal_forced_response': 'aircraft_ss.algorithms.fastresponse.modal_forced_response',
    'modal_frequency_response': 'aircraft_ss.algorithms.fastresponse.modal_frequency_response',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
