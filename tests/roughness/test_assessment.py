"""A runway assessment is its parts: the IRI, the ISO 8608 fit and the straightedge each as computed on
their own, and what was left out said in the notes."""

import numpy as np
import pytest

from aircraft_ss.excitation import profiles
from aircraft_ss.roughness.assessment import Assessment, assess
from aircraft_ss.roughness.goldencar import iri
from aircraft_ss.roughness.iso8608fit import classify
from aircraft_ss.roughness.rollingstraightedge import straightedge


@pytest.fixture(scope="module")
def runway():
    return profiles.iso8608("D", 300.0, seed=5, spacing=0.05)


def test_the_assessment_holds_each_part_as_computed_alone(runway):
    a = assess(runway, response=False, straightedge_length="12 ft", straightedge_limit="0.25 in", segment=50.0)
    assert isinstance(a, Assessment) and a.response is None
    alone = iri(runway, 50.0)
    assert a.iri.overall == alone.overall
    np.testing.assert_array_equal(a.iri.segments, alone.segments)
    fit = classify(runway)
    assert (a.fit.roughness_class, a.fit.level) == (fit.roughness_class, fit.level)
    se = straightedge(runway, "12 ft", "0.25 in")
    assert a.straightedge.max_deviation == se.max_deviation
    s = a.summary()
    assert s["iso8608_class"] == fit.roughness_class
    assert s["iri_m_per_km"] == pytest.approx(alone.overall)
    assert s["straightedge_exceedances"] == len(se.exceedances())


def test_what_is_left_out_is_said(runway):
    a = assess(runway, response=False)
    assert a.straightedge is None
    assert any("straightedge" in note for note in a.notes)
    short = profiles.iso8608("C", 0.6, seed=1, spacing=0.05)          # 13 points: too few for a PSD
    b = assess(short, response=False)
    assert b.fit is None and any("ISO 8608" in note for note in b.notes)
