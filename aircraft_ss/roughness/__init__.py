"""The roughness floor: a measured runway profile in; IRI, ISO 8608 class, straightedge and the
aircraft's own response along the runway out.

- :mod:`~aircraft_ss.roughness.profiles`: measured CSV/TSV profiles (gaps reported, never
  filled), the synthetic 3 km runway;
- :mod:`~aircraft_ss.roughness.goldencar`: the International Roughness Index (golden car);
- :mod:`~aircraft_ss.roughness.iso8608fit`: ISO 8608 PSD fit and class;
- :mod:`~aircraft_ss.roughness.rollingstraightedge`: rolling straightedge deviations;
- :mod:`~aircraft_ss.roughness.response`: the aircraft's response along the runway;
- :mod:`~aircraft_ss.roughness.assessment`: :func:`assess`, all of them at once.

The report (``aircraft-ss runway``) is written by :mod:`aircraft_ss.reporting.runway`. The
Boeing Bump Index is not included: its allowable curve was not found in a public source that
could be cited.
"""

from .._deprecation import lazy_module

_EXPORTS = {
    'Assessment': '.assessment',
    'assess': '.assessment',
    'IRIResult': '.goldencar',
    'iri': '.goldencar',
    'golden_car': '.goldencar',
    'rectified_slope': '.goldencar',
    'ISO8608Fit': '.iso8608fit',
    'classify': '.iso8608fit',
    'iso8608_class': '.iso8608fit',
    'Gap': '.profiles',
    'MeasuredProfile': '.profiles',
    'ProfileError': '.profiles',
    'read_profile': '.profiles',
    'synthetic_runway': '.profiles',
    'length_unit': '.profiles',
    'RunResponse': '.response',
    'RunwayResponse': '.response',
    'runway_response': '.response',
    'default_speeds': '.response',
    'response_outputs': '.response',
    'StraightedgeResult': '.rollingstraightedge',
    'straightedge': '.rollingstraightedge',
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
