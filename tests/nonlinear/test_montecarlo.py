"""Monte Carlo taxi runs: the batches change nothing, a pool gives the serial result, and each run's
figures are its own run's."""

import concurrent.futures

import numpy as np
import pytest

from aircraft_ss.excitation import profiles
from aircraft_ss.model.shipped import paper_model
from aircraft_ss.nonlinear.montecarlo import MonteCarloResult, monte_carlo
from aircraft_ss.nonlinear.plant import GroundPlant
from aircraft_ss.nonlinear.scenarios import taxi_runs

V = 20.0


@pytest.fixture(scope="module")
def plant():
    return GroundPlant(paper_model())


@pytest.fixture(scope="module")
def runways():
    return [profiles.iso8608("D", 15.0, seed=s) for s in (1, 2, 3)]


@pytest.fixture(scope="module")
def serial(plant, runways):
    return monte_carlo(plant, runways, V, batch=2)


def test_batches_do_not_change_the_figures(plant, runways, serial):
    assert isinstance(serial, MonteCarloResult)
    one_by_one = monte_carlo(plant, runways, V, batch=1)
    for name in ("peak_strut_load", "load_factor", "airborne_time", "pilot_peak", "a_w"):
        np.testing.assert_allclose(getattr(one_by_one, name), getattr(serial, name), rtol=1e-10,
                                   equal_nan=True, err_msg=name)


def test_each_figure_is_that_of_its_own_run(plant, runways, serial):
    runs = taxi_runs(plant, runways, V)
    for k, run in enumerate(runs):
        np.testing.assert_allclose(serial.peak_strut_load[k], run.peak_strut_load, rtol=1e-10)
        assert serial.load_factor[k] == pytest.approx(run.load_factor, rel=1e-10)
        assert serial.pilot_peak[k] == pytest.approx(run.pilot_peak, rel=1e-10)
    # different runways, different figures; and every strut above its static load
    assert len(set(np.round(serial.load_factor, 12))) == 3
    assert np.all(serial.peak_strut_load > np.array([law.static_load for law in plant.laws]))
    assert serial.peak_strut_load.shape == (3, len(plant.laws))


def test_a_thread_pool_gives_the_serial_result(plant, runways, serial):
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        pooled = monte_carlo(plant, runways, V, batch=2, executor=pool)
    np.testing.assert_array_equal(pooled.peak_strut_load, serial.peak_strut_load)
    np.testing.assert_array_equal(pooled.load_factor, serial.load_factor)


def test_table_rows_and_refusals(plant, runways, serial):
    rows = serial.table()
    assert [r["run"] for r in rows] == [0, 1, 2]
    assert rows[1]["load_factor"] == serial.load_factor[1]
    assert all(f"peak_strut_load_{g.name}" in rows[0] for g in plant.gears)
    with pytest.raises(ValueError, match="at least one runway"):
        monte_carlo(plant, [], V)
    with pytest.raises(ValueError, match="batch must be a positive integer"):
        monte_carlo(plant, runways, V, batch=0)


def test_runs_that_leave_the_gear_model_are_counted_and_said(plant):
    """A 3 m bump bottoms every strut: the Monte Carlo result counts that run and says OUT OF MODEL."""
    from aircraft_ss.excitation import profiles
    from aircraft_ss.nonlinear import monte_carlo

    calm = profiles.one_minus_cosine(0.01, 5.0, total_length=40.0)
    wild = profiles.one_minus_cosine(3.0, 5.0, total_length=40.0)
    mc = monte_carlo(plant, [calm, wild, calm], 20.0, duration=1.0, batch=2)
    assert mc.out_of_model[0] == 0 and mc.out_of_model[2] == 0 and mc.out_of_model[1] >= 1
    assert mc.verdicts()[0].startswith("OUT OF MODEL: 1 of 3 runs") and "runs 1)" in mc.verdicts()[0]
    assert "OUT OF MODEL in 1 runs" in mc.text()
    assert [row["out_of_model"] for row in mc.table()] == list(mc.out_of_model)
    quiet = monte_carlo(plant, [calm], 20.0, duration=1.0)
    assert quiet.verdicts() == [] and "OUT OF MODEL" not in quiet.text()
