"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.reporting.report`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'MANIFEST': 'aircraft_ss.reporting.report.MANIFEST',
    'ReportError': 'aircraft_ss.reporting.report.ReportError',
    'comfort_summary_markdown': 'aircraft_ss.reporting.report.comfort_summary_markdown',
    'write_report': 'aircraft_ss.reporting.report.write_report',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
