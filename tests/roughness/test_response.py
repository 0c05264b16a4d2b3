"""The aircraft's response along a runway: the speeds of a sweep, the outputs from the roles, nothing
on a flat runway, and the linear plant's figures proportional to the profile."""

from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.excitation import profiles
from aircraft_ss.model.naming import floor_outputs
from aircraft_ss.model.shipped import load_model, paper_model
from aircraft_ss.roughness.response import RunwayResponse, default_speeds, response_outputs, runway_response

ROOT = Path(__file__).resolve().parents[2]


def test_default_speeds_are_even_from_the_lowest_to_rotation():
    np.testing.assert_allclose(default_speeds(70.0, 4), [10.0, 30.0, 50.0, 70.0])
    np.testing.assert_allclose(np.diff(default_speeds(61.0, 7, low=5.0)), 56.0 / 6)
    with pytest.raises(ValueError, match="must exceed the lowest speed"):
        default_speeds(8.0)
    with pytest.raises(ValueError, match="count"):
        default_speeds(70.0, 0)


def test_response_outputs_come_from_the_roles():
    two = load_model(ROOT / "docs" / "examples" / "two_occupants.toml")
    out = response_outputs(two)
    topo = two.topology
    assert out["pilot"] == floor_outputs(two)[topo.occupant().name]
    assert out["cg"] == f"{topo.fuselage['bounce']}_ddot"
    assert set(out["seats"]) == {o.name for o in topo.occupants}
    with pytest.raises(ModelError, match="no gears"):
        response_outputs(paper_model("pilot"))


@pytest.fixture(scope="module")
def bumpy():
    return profiles.iso8608("C", 150.0, seed=3, spacing=0.05)


def test_a_flat_runway_gives_no_response(bumpy):
    flat = profiles.Profile(bumpy.distance, np.zeros_like(bumpy.height))
    r = runway_response(flat, speeds=[15.0])
    assert isinstance(r, RunwayResponse) and r.plant == "linear"
    (run,) = r.runs
    assert run.pilot_peak == 0.0 and run.cg_peak == 0.0 and run.exceedances == ()


def test_the_linear_figures_are_proportional_to_the_profile(bumpy):
    double = profiles.Profile(bumpy.distance, 2 * bumpy.height)
    a, b = (runway_response(p, speeds=[15.0, 30.0]) for p in (bumpy, double))
    np.testing.assert_allclose(a.speeds, [15.0, 30.0])
    for ra, rb in zip(a.runs, b.runs):
        assert rb.pilot_peak == pytest.approx(2 * ra.pilot_peak, rel=1e-9)
        assert rb.cg_peak == pytest.approx(2 * ra.cg_peak, rel=1e-9)
        # the per-bin maxima: the overall peak is the largest of them
        assert np.nanmax(ra.pilot_bins) == pytest.approx(ra.pilot_peak, rel=1e-12)
        for occ in a.occupants:
            assert rb.a_w[occ] == pytest.approx(2 * ra.a_w[occ], rel=1e-9)
