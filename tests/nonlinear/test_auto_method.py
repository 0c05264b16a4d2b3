"""The default integration method: chosen from what is installed, and said in the result.

``method="auto"`` takes ETDRK4's compiled kernel where numba is installed
and the waveform method on numpy alone (ETDRK4 on numpy for a stacked
plant); every run says which ran. The auto choice must meet 1e-4 of every
peak of ETDRK4 (the method the solve_ivp agreement tests hold to 2e-5).
"""

import numpy as np
import pytest

from aircraft_ss.excitation import profiles as runway
from aircraft_ss.nonlinear import _kernels as _groundkernel
from aircraft_ss.nonlinear import (
    monte_carlo,
    resolve_method,
    stack_plants,
)
from aircraft_ss.nonlinear.scenarios import landing_run as landing
from aircraft_ss.nonlinear.scenarios import takeoff_run as takeoff
from aircraft_ss.nonlinear.scenarios import taxi_run as taxi


@pytest.fixture(scope="module")
def plant(ground_plant):
    return ground_plant          # the session's (tests/conftest.py)


@pytest.fixture
def no_numba(monkeypatch):
    monkeypatch.setattr(_groundkernel, "compiled", lambda method="rk4": None)


def _peaks(run):
    return np.r_[run.peak_strut_load, run.peak_tyre_load, run.stroke.max(axis=1), run.pilot_peak]


def test_resolution_follows_what_is_installed(plant, no_numba):
    assert resolve_method(plant) == ("waveform", "numpy")
    assert resolve_method(plant, engine="numpy") == ("waveform", "numpy")
    assert resolve_method(plant, "etdrk4") == ("etdrk4", "numpy")
    stacked = stack_plants([plant, plant])
    assert resolve_method(stacked) == ("etdrk4", "numpy")      # the waveform runs one set
    with pytest.raises(ValueError, match="method must be 'auto' or one of"):
        resolve_method(plant, "euler")
    with pytest.raises(ValueError, match="engine must be"):
        resolve_method(plant, engine="fortran")


def test_resolution_with_numba(plant):
    pytest.importorskip("numba")
    assert resolve_method(plant) == ("etdrk4", "numba")
    assert resolve_method(plant, engine="numpy") == ("waveform", "numpy")
    assert resolve_method(plant, "waveform") == ("waveform", "numpy")


def test_default_taxi_on_numpy_is_the_waveform_and_meets_etdrk4(plant, no_numba):
    rough = runway.iso8608("C", length=80.0, seed=4)
    auto = taxi(plant, rough, 20.0, duration=3.0)
    assert auto.method == "waveform (numpy)" and "integrated by waveform (numpy)" in auto.text()
    ref = taxi(plant, rough, 20.0, duration=3.0, method="etdrk4")
    assert ref.method == "etdrk4 (numpy)"
    a, b = _peaks(auto), _peaks(ref)
    assert np.abs(a - b).max() <= 1e-4 * np.abs(b).max()
    np.testing.assert_allclose(a, b, rtol=1e-4)


@pytest.mark.slow
def test_every_run_says_how_it_was_integrated(plant, no_numba):
    bump = runway.one_minus_cosine(0.02, 5.0, total_length=20.0)
    assert landing(plant, 2.0, duration=0.3).method == "waveform (numpy)"
    assert takeoff(plant, bump, 10.0, 5.0).method == "waveform (numpy)"
    assert taxi(plant, bump, 20.0, method="rk4", dt=2.5e-4).method == "rk4 (numpy)"
    mc = monte_carlo(plant, [bump, bump], 20.0, duration=0.5)
    assert mc.method == "waveform (numpy)" and "integrated by waveform (numpy)" in mc.text()


def test_a_closed_loop_says_how_it_was_integrated(plant, paper_lqr):
    from aircraft_ss.nonlinear.closedloop import closed_loop_run

    bump = runway.one_minus_cosine(0.02, 5.0, total_length=20.0)
    from aircraft_ss.nonlinear._kernels import compiled

    auto = closed_loop_run(plant, paper_lqr, bump, 20.0, 0.3)
    # the compiled kernel where numba is installed, else the waveform method on numpy
    assert auto.run.method == ("etdrk4 (numba)" if compiled("etdrk4") is not None else "waveform (numpy)")
    wave = closed_loop_run(plant, paper_lqr, bump, 20.0, 0.3, engine="numpy")
    assert wave.run.method == "waveform (numpy)"
    etd = closed_loop_run(plant, paper_lqr, bump, 20.0, 0.3, method="etdrk4", engine="numpy")
    assert etd.run.method == "etdrk4 (numpy)"
    for run in (auto, wave):
        assert np.abs(run.force - etd.force).max() <= 1e-4 * np.abs(etd.force).max()
