"""Peak refinement: the parabola vertex in closed form, resonance peaks of oscillators."""

import control
import numpy as np
import pytest

from aircraft_ss.algorithms.peaks import Peak, find_peaks, largest_peak, parabola_vertex


def test_parabola_vertex_recovers_any_concave_parabola_from_three_unequal_points():
    rng = np.random.default_rng(1)
    a = -rng.uniform(0.1, 5.0, 50)
    xv_true = rng.uniform(-1, 1, 50)
    yv_true = rng.normal(size=50)
    x0 = xv_true - rng.uniform(0.05, 1.0, 50)
    x2 = xv_true + rng.uniform(0.05, 1.0, 50)
    x1 = x0 + rng.uniform(0.2, 0.8, 50) * (x2 - x0)

    def y(x):
        return a * (x - xv_true) ** 2 + yv_true

    xv, yv = parabola_vertex(x0, x1, x2, y(x0), y(x1), y(x2))
    np.testing.assert_allclose(xv, xv_true, atol=1e-12)
    np.testing.assert_allclose(yv, yv_true, atol=1e-12)


def test_parabola_vertex_clips_and_leaves_non_concave_points_alone():
    # a convex (or straight) parabola: the middle point is returned
    xv, yv = parabola_vertex(0.0, 1.0, 3.0, 1.0, 0.0, 4.0)
    assert (float(xv), float(yv)) == (1.0, 0.0)
    xv, yv = parabola_vertex(0.0, 1.0, 2.0, 0.0, 1.0, 2.0)
    assert (float(xv), float(yv)) == (1.0, 1.0)
    # a concave one whose vertex lies beyond x2 is clipped to x2, on the parabola
    xv, yv = parabola_vertex(0.0, 1.0, 2.0, 0.0, 0.9, 1.6)       # y = -0.1 x^2 + x, vertex at 5
    assert float(xv) == 2.0 and float(yv) == pytest.approx(1.6)


def _sdof_gain(f, fn, zeta):
    r = f / fn
    return 1.0 / np.abs(1 - r ** 2 + 2j * zeta * r)


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.3])
def test_largest_peak_of_an_oscillator_is_at_wn_sqrt_1_minus_2_zeta2(zeta):
    fn = 3.7
    f = np.geomspace(0.5, 30.0, 400)
    fp, gp = largest_peak(f, _sdof_gain(f, fn, zeta))
    # displacement transmissibility of a SDOF: peak at fn sqrt(1 - 2 zeta^2), 1/(2 zeta sqrt(1 - zeta^2))
    assert fp[0] == pytest.approx(fn * np.sqrt(1 - 2 * zeta ** 2), rel=2e-4)
    assert gp[0] == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta ** 2)), rel=2e-4)
    # refined well inside one grid step (1 % here)
    step = f[1] / f[0] - 1
    assert abs(fp[0] / (fn * np.sqrt(1 - 2 * zeta ** 2)) - 1) < 0.1 * step


def test_largest_peak_rows_and_end_maxima():
    f = np.geomspace(1.0, 10.0, 300)
    rows = np.vstack([_sdof_gain(f, 2.0, 0.05), _sdof_gain(f, 6.0, 0.05), 1.0 / f])
    fp, gp = largest_peak(f, rows)
    np.testing.assert_allclose(fp[:2], [2.0 * np.sqrt(1 - 2 * 0.05 ** 2), 6.0 * np.sqrt(1 - 2 * 0.05 ** 2)],
                               rtol=2e-4)
    assert fp[2] == 1.0 and gp[2] == 1.0            # decreasing curve: its first point, untouched


def test_find_peaks_of_two_separated_oscillators():
    w1, w2, z = 2 * np.pi * 1.5, 2 * np.pi * 9.0, 0.05
    sys = control.tf([w1 ** 2], [1, 2 * z * w1, w1 ** 2]) + 0.5 * control.tf([w2 ** 2], [1, 2 * z * w2, w2 ** 2])
    resp = control.frequency_response(sys, 2 * np.pi * np.geomspace(0.3, 40.0, 1500))
    peaks = find_peaks(resp)
    assert len(peaks) == 2 and all(isinstance(p, Peak) for p in peaks)
    assert peaks[0].frequency_hz < peaks[1].frequency_hz
    # well separated modes: each peak close to its own oscillator's damped-peak frequency
    assert peaks[0].frequency_hz == pytest.approx(1.5 * np.sqrt(1 - 2 * z ** 2), rel=5e-3)
    assert peaks[1].frequency_hz == pytest.approx(9.0 * np.sqrt(1 - 2 * z ** 2), rel=5e-3)
    # the larger fraction drops the small peak; str speaks Hz
    only = find_peaks(resp, min_fraction=0.9)
    assert len(only) == 1 and only[0] == peaks[0]
    assert str(peaks[0]).endswith(f"Hz: {peaks[0].gain:.4g}")


def test_find_peaks_none_on_a_first_order_lag_and_refusals():
    resp = control.frequency_response(control.tf([1], [0.1, 1]), np.geomspace(0.1, 100, 200))
    assert find_peaks(resp) == ()
    with pytest.raises(ValueError, match="FrequencyResponseData"):
        find_peaks(np.ones(3))
    with pytest.raises(ValueError, match="SISO"):
        find_peaks(control.frequency_response(control.ss(np.eye(2) * -1, np.eye(2), np.eye(2), 0), [1.0, 2.0]))
    with pytest.raises(ValueError, match="prominence must be > 1"):
        find_peaks(resp, prominence=1.0)
    with pytest.raises(ValueError, match="min_fraction"):
        find_peaks(resp, min_fraction=1.5)
