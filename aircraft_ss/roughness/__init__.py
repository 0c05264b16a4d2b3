"""Runway roughness assessment: a measured profile in, IRI, straightedge and the aircraft's response out."""

from .profiles import MeasuredProfile, ProfileError, read_profile, synthetic_runway

__all__ = ["MeasuredProfile", "ProfileError", "read_profile", "synthetic_runway"]
