"""Where the linear model holds: small bumps agree with the nonlinear plant, the linear figures are
proportional to the amplitude, the limit is the first amplitude past the tolerance."""

from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.model.shipped import load_model, paper_model
from aircraft_ss.nonlinear.plant import GroundPlant
from aircraft_ss.nonlinear.validity import LinearComparison, compare_bumps, compare_landings

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def plant():
    return GroundPlant(paper_model())


@pytest.fixture(scope="module")
def bumps(plant):
    return compare_bumps(plant, [0.002, 0.004, 0.05])


def test_small_bumps_agree_with_the_linear_plant(bumps):
    assert isinstance(bumps, LinearComparison) and bumps.kind == "bump height (m)"
    assert np.all(bumps.difference[:2] < 5e-3)
    # the gas spring hardens: the 5 cm bump parts from the linear strut load far more than 2 mm
    assert bumps.difference[2, 0] > 10 * bumps.difference[0, 0]


def test_the_linear_figures_are_proportional_to_the_amplitude(plant, bumps):
    np.testing.assert_allclose(bumps.linear[1] / bumps.linear[0], 2.0, rtol=1e-9)
    np.testing.assert_allclose(bumps.linear[2] / bumps.linear[0], 25.0, rtol=1e-9)
    landings = compare_landings(plant, [0.5, 1.5], duration=0.4, dt=5e-4)
    assert landings.kind == "sink rate (m/s)"
    np.testing.assert_allclose(landings.linear[1] / landings.linear[0], 3.0, rtol=1e-9)
    # the nonlinear peak strut load grows with the sink rate too
    assert landings.nonlinear[1, 0] > landings.nonlinear[0, 0]


def test_difference_and_limit_in_closed_form():
    c = LinearComparison("bump height (m)", np.array([0.01, 0.02, 0.03]),
                         nonlinear=np.array([[1.0, 2.0], [2.3, 4.0], [3.9, 6.0]]),
                         linear=np.array([[1.0, 2.0], [2.0, 4.0], [3.0, 6.0]]), tolerance=0.1)
    np.testing.assert_allclose(c.difference, [[0, 0], [0.15, 0], [0.3, 0]])
    assert c.limit == 0.02
    assert LinearComparison(c.kind, c.amplitude, c.nonlinear, c.linear, tolerance=0.5).limit is None
    assert len(c.table()) == 3 and "bump height" in c.text()


def test_a_model_with_other_actuator_names():
    renamed = GroundPlant(load_model(ROOT / "docs" / "examples" / "renamed.toml"))
    c = compare_bumps(renamed, [0.002])
    assert np.all(c.difference < 5e-3)


def test_amplitudes_whose_runs_leave_the_gear_model_are_flagged(plant, bumps):
    # small bumps stay within; a 1 m bump bottoms the nose strut (load factor about 8): the comparison says so
    assert not any(r["out_of_model"] for r in bumps.table()) and bumps.verdicts() == []
    big = compare_bumps(plant, [0.01, 1.0])
    assert [r["out_of_model"] for r in big.table()] == [False, True]
    assert big.verdicts() and big.verdicts()[0].startswith("OUT OF MODEL at 1:") and "OUT OF MODEL" in big.text()
