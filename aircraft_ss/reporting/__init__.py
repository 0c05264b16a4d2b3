"""The top floor: the paper-reproduction report, the errata, the command line and safe file writes.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'Erratum': '.errata',
    'ERRATA': '.errata',
    'frequencies_without': '.errata',
    'errata_table': '.errata',
    'errata_markdown': '.errata',
    'Explorer': '.explorer',
    'default_symbols': '.explorer',
    'explore': '.explorer',
    'write_report': '.report',
    'ReportError': '.report',
    'MANIFEST': '.report',
    'comfort_summary_markdown': '.report',
    'RUNWAY_MANIFEST': '.runway',
    'RunwayReportError': '.runway',
    'write_runway_report': '.runway',
    'runway_report_files': '.runway',
    'write_profile_csv': '.runway',
    'add_runway_parser': '.runway',
    'cmd_runway': '.runway',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
