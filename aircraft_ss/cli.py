"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.reporting.cli`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'add_comfort_parser': 'aircraft_ss.reporting.cli.add_comfort_parser',
    'build_parser': 'aircraft_ss.reporting.cli.build_parser',
    'cmd_comfort': 'aircraft_ss.reporting.cli.cmd_comfort',
    'cmd_errata': 'aircraft_ss.reporting.cli.cmd_errata',
    'cmd_modes': 'aircraft_ss.reporting.cli.cmd_modes',
    'cmd_report': 'aircraft_ss.reporting.cli.cmd_report',
    'main': 'aircraft_ss.reporting.cli.main',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
