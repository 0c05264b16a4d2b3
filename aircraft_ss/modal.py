"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.modal`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ModalResult': 'aircraft_ss.model.modal.ModalResult',
    'modal_analysis': 'aircraft_ss.model.modal.modal_analysis',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
