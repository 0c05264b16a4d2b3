"""Runway roughness assessment: a measured profile in; IRI, straightedge and the aircraft's response out.

- :mod:`~aircraft_ss.roughness.profiles`: measured CSV/TSV profiles (gaps
  reported, never filled), the synthetic 3 km runway;
- :mod:`~aircraft_ss.roughness.iri`: the International Roughness Index (golden car);
- :mod:`~aircraft_ss.roughness.iso8608fit`: ISO 8608 PSD fit and class;
- :mod:`~aircraft_ss.roughness.straightedge`: rolling straightedge deviations;
- :mod:`~aircraft_ss.roughness.response`: the aircraft's response along the runway;
- :mod:`~aircraft_ss.roughness.assessment`: :func:`assess`, all of them at once;
- :mod:`~aircraft_ss.roughness.report`: the report (``aircraft-ss runway``).

The Boeing Bump Index is not included: its allowable curve was not found in a
public source that could be cited.
"""

from .assessment import Assessment, assess
from .iri import IRIResult, iri
from .iso8608fit import ISO8608Fit, classify
from .profiles import MeasuredProfile, ProfileError, read_profile, synthetic_runway, write_profile_csv
from .report import write_runway_report
from .response import RunwayResponse, runway_response
from .straightedge import StraightedgeResult, straightedge

__all__ = ["Assessment", "assess", "IRIResult", "iri", "ISO8608Fit", "classify", "MeasuredProfile",
           "ProfileError", "read_profile", "synthetic_runway", "write_profile_csv", "write_runway_report",
           "RunwayResponse", "runway_response", "StraightedgeResult", "straightedge"]
