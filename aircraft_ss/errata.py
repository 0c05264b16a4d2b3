"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.reporting.errata`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'ERRATA': 'aircraft_ss.reporting.errata.ERRATA',
    'Erratum': 'aircraft_ss.reporting.errata.Erratum',
    'errata_markdown': 'aircraft_ss.reporting.errata.errata_markdown',
    'errata_table': 'aircraft_ss.reporting.errata.errata_table',
    'frequencies_without': 'aircraft_ss.reporting.errata.frequencies_without',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
