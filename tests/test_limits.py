"""Size and step limits: the boundaries exactly where the docstrings put them."""

import math
import warnings

import numpy as np
import pytest

from aircraft_ss import _limits


def test_check_samples_boundary_and_message():
    assert _limits.check_samples(_limits.MAX_SAMPLES, "samples", "c") == _limits.MAX_SAMPLES
    assert _limits.check_samples(12.9, "samples", "c") == 12
    with pytest.raises(ValueError, match=r"^spacing = 1 m would need 5e\+07 profile samples"):
        _limits.check_samples(_limits.MAX_SAMPLES + 1, "profile samples", "spacing = 1 m")
    for n in (math.inf, math.nan):
        with pytest.raises(ValueError, match="the limit is 5e\\+07"):
            _limits.check_samples(n, "samples", "c")


def test_check_samples_reports_the_memory_it_would_need():
    # 2**30 samples of 4 bytes are exactly 4 GiB
    with pytest.raises(ValueError, match=r"\(4 GiB\)"):
        _limits.check_samples(2 ** 30, "samples", "c", bytes_per_sample=4)


@pytest.mark.parametrize("wn, zeta", [(2 * np.pi * 3.0, 0.05), (50.0, 0.7), (1.0, 0.0)])
def test_fastest_mode_of_one_oscillator_is_its_damped_frequency(wn, zeta):
    A = [[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]
    assert _limits.fastest_mode(A) == pytest.approx(wn * math.sqrt(1 - zeta ** 2), rel=1e-12)


def test_fastest_mode_picks_the_fastest_and_ignores_real_poles():
    import scipy.linalg

    def osc(wn, z):
        return np.array([[0.0, 1.0], [-wn ** 2, -2 * z * wn]])

    A = scipy.linalg.block_diag(osc(3.0, 0.1), osc(40.0, 0.02), [[-1e4]])
    assert _limits.fastest_mode(A) == pytest.approx(40.0 * math.sqrt(1 - 0.02 ** 2))
    assert _limits.fastest_mode([[-5.0, 0.0], [0.0, -1e6]]) == 0.0       # overdamped: no oscillation
    assert _limits.fastest_mode(np.zeros((0, 0))) == 0.0


def test_check_step_error_warning_and_silence_at_the_stated_ratios():
    w = 2 * np.pi * 10.0                      # period 0.1 s
    period = 0.1
    with pytest.raises(ValueError, match="aliased"):
        _limits.check_step(period / 1.9, w, "t")
    with pytest.warns(RuntimeWarning, match="steps per period"):
        _limits.check_step(period / 2.1, w, "t")
    with pytest.warns(RuntimeWarning, match="t: only 9.9 steps"):
        _limits.check_step(period / 9.9, w, "t")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _limits.check_step(period / 10.1, w, "t")
        _limits.check_step(1e3, 0.0, "t")     # nothing oscillates: any step


def test_check_step_advice_is_a_step_that_passes():
    w = 2 * np.pi * 37.0
    with pytest.raises(ValueError) as err:
        _limits.check_step(0.5, w, "dt")
    advice = float(str(err.value).split("at most ")[1].split(" s")[0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _limits.check_step(advice, w, "dt")



def test_a_watched_mode_limits_the_warning_not_the_aliasing_error():
    from aircraft_ss._limits import check_step

    w = 2 * np.pi * 300.0                                  # 300 Hz: 3.3 steps per period at 1 ms
    assert _limits.STEPS_WARNING == 10
    with pytest.raises(ValueError, match="aliased"):
        check_step(2e-3, w, "t", omega_watched=2 * np.pi * 10.0)     # 1.7 steps: still refused
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_step(1e-3, w, "t", omega_watched=2 * np.pi * 40.0)     # 25 steps of the watched mode
    with pytest.warns(RuntimeWarning, match=r"fastest mode \(150 Hz\)"):
        check_step(1e-3, w, "t", omega_watched=2 * np.pi * 150.0)    # 6.7 steps of it


def test_modes_kept_above_the_ride_band_for_the_error_need_no_resolving(beam_cabin):
    from aircraft_ss._limits import STEPS_WARNING, fastest_mode
    from aircraft_ss.excitation import ride_band_plant

    dt = 1.25e-3                       # 11 steps per period of the fastest ride-band mode (71 Hz)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        plant, red = ride_band_plant(beam_cabin, beam_cabin.to_statespace(), dt)
    # a mode above 80 Hz is kept, with fewer steps per period than the warning asks of a
    # ride-band mode, and the error is stated (and met)
    assert red.met and red.f_max > 80.0
    assert 1 / (fastest_mode(plant.A) / (2 * np.pi)) / dt < STEPS_WARNING
