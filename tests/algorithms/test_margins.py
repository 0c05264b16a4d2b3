"""Loop analysis (aircraft_ss.algorithms.margins) against hand computations."""

import math

import control
import numpy as np
import pytest

from aircraft_ss.algorithms.loopatpoint import classical_margins
from aircraft_ss.algorithms.margins import (
    disk_gain_phase,
    disk_margins,
    loop_transfer,
    sensitivity_sigma,
)


def double_integrator_loop(k):
    return control.ss(control.tf(k, [1, 1, 0]), inputs="e", outputs="e")


@pytest.mark.parametrize("k", [0.5, 2.0, 4.0, 25.0])
def test_symmetric_disk_margin_closed_form(k):
    # L = k/(s(s+1)): |S - 1/2|^2 = 1 + 4kx/((x-k)^2 + x), x = w^2, largest at x = k
    dm = disk_margins(double_integrator_loop(k))
    assert dm.alpha[0] == pytest.approx(2 / math.sqrt(1 + 4 * k), abs=1e-6)
    assert dm.frequency[0] == pytest.approx(math.sqrt(k), rel=1e-4)
    # one channel: the multiloop margin is the loop-at-a-time one
    assert dm.multiloop_alpha == pytest.approx(dm.alpha[0], abs=1e-9)


@pytest.mark.parametrize("k", [1.0, 4.0, 25.0])
def test_skewed_disk_margins_closed_form(k):
    L = double_integrator_loop(k)
    # sigma = -1: alpha = 1/||T||, |T|^2 = k^2/((k-x)^2 + x), largest at x = k - 1/2
    t = disk_margins(L, skew=-1.0)
    assert t.alpha[0] == pytest.approx(math.sqrt(k - 0.25) / k, abs=1e-6)
    # sigma = +1: alpha = 1/||S||, largest |S|^2 at x = (k + sqrt(k^2 + 2k))/2
    x = (k + math.sqrt(k * k + 2 * k)) / 2
    s_peak = math.sqrt(x * (x + 1) / ((k - x) ** 2 + x))
    s = disk_margins(L, skew=1.0)
    assert s.alpha[0] == pytest.approx(1 / s_peak, abs=1e-6)


def test_first_order_loop_disk_margin():
    # L = k/(s + 1): |S - 1/2| = |jw + 1 - k| / (2|jw + 1 + k|), largest at w = 0 for k > 1 ...
    # sup over w is 1/2 at w -> inf only if |1-k| < 1+k, always: alpha = 2, but at skew 1
    # alpha = 1/||S||, ||S|| = 1 (w -> inf) so alpha = 1
    L = control.ss(control.tf(3.0, [1, 1]), inputs="e", outputs="e")
    assert disk_margins(L, skew=1.0).alpha[0] == pytest.approx(1.0, abs=1e-6)
    # sigma = -1: ||T|| = k/(1+k) at w = 0
    assert disk_margins(L, skew=-1.0).alpha[0] == pytest.approx(4.0 / 3.0, abs=1e-6)


def test_gain_phase_from_disk():
    lo, hi, pm = disk_gain_phase(0.7)
    assert lo == pytest.approx((2 - 0.7) / (2 + 0.7))
    assert hi == pytest.approx((2 + 0.7) / (2 - 0.7))
    assert pm == pytest.approx(math.degrees(2 * math.atan(0.35)))
    lo, hi, pm = disk_gain_phase(0.5, skew=1.0)          # |1 - 1/f| <= alpha
    assert (lo, hi) == pytest.approx((1 / 1.5, 1 / 0.5))
    assert pm == pytest.approx(math.degrees(2 * math.asin(0.25)))
    assert disk_gain_phase(3.0)[1] == math.inf
    with pytest.raises(ValueError, match="skew"):
        disk_gain_phase(0.5, skew=2.0)


def test_disk_bounds_the_classical_margins():
    # the disk is inside the true gain / phase region: classical margins are at least as large
    L = double_integrator_loop(4.0)
    dm = disk_margins(L)
    gm, pm, *_ = control.stability_margins(L)
    assert dm.phase_margin[0] <= pm + 1e-9
    assert dm.gain_margin[0, 1] <= (gm if np.isfinite(gm) else np.inf)


def diagonal_loop():
    A = np.diag([-1.0, -2.0, -0.5])
    B = np.diag([3.0, 10.0, 1.0])
    return control.ss(A, B, np.eye(3), np.zeros((3, 3)), inputs=["a", "b", "c"],
                      outputs=["a", "b", "c"])


def test_multiloop_on_diagonal_loop_is_worst_single_loop():
    L = diagonal_loop()
    dm = disk_margins(L)
    for i, (a, b) in enumerate([(-1.0, 3.0), (-2.0, 10.0), (-0.5, 1.0)]):
        single = disk_margins(control.ss(a, b, 1.0, 0.0))
        assert dm.alpha[i] == pytest.approx(single.alpha[0], abs=1e-9)
    assert dm.multiloop_alpha == pytest.approx(dm.alpha.min(), abs=1e-7)


@pytest.mark.parametrize("B", [[[1.0, 4.0], [0.0, 1.0]], [[1.0, 3.0], [-2.0, 1.0]],
                               [[2.0, -1.5], [1.0, 0.5]]])
def test_multiloop_against_brute_force(B):
    # mu of a diagonal complex perturbation: max over diagonal unitary U of rho(M U)
    # (only the relative phase matters for two channels), at every grid frequency
    L = control.ss(-np.eye(2), np.array(B), np.eye(2), np.zeros((2, 2)), inputs=["a", "b"],
                   outputs=["a", "b"])
    dm = disk_margins(L)
    assert dm.multiloop_alpha <= dm.alpha.min() + 1e-9
    w = np.r_[np.logspace(-2, 2, 400), 1e6]
    M = np.linalg.inv(np.eye(2) + np.moveaxis(L(1j * w), -1, 0)) - 0.5 * np.eye(2)
    ph = np.exp(1j * np.linspace(0, 2 * np.pi, 721))
    U = np.zeros((ph.size, 2, 2), complex)
    U[:, 0, 0], U[:, 1, 1] = 1.0, ph
    rho = np.abs(np.linalg.eigvals(M[:, None] @ U[None])).max(axis=(1, 2))
    brute = 1 / rho.max()
    assert dm.multiloop_alpha == pytest.approx(brute, rel=1e-3)
    assert dm.multiloop_alpha <= brute * (1 + 1e-9)      # a guaranteed (lower) margin


def test_sensitivity_sigma_first_order():
    L = control.ss(control.tf(2.0, [1, 0]))
    w = np.logspace(-2, 2, 50)
    r = sensitivity_sigma(L, w)
    np.testing.assert_allclose(r.sigma_S[:, 0], w / np.sqrt(w ** 2 + 4), rtol=1e-12)
    np.testing.assert_allclose(r.sigma_T[:, 0], 2 / np.sqrt(w ** 2 + 4), rtol=1e-12)
    r2 = sensitivity_sigma(double_integrator_loop(4.0))
    # ||S - 1/2|| from the disk test is at most ||S|| + 1/2
    assert r2.peak_S >= 1 / disk_margins(double_integrator_loop(4.0), skew=1.0).alpha[0] - 1e-6


def test_discrete_loop_and_sign_convention():
    P = control.ss(-1.0, 1.0, 1.0, 0.0, inputs="u", outputs="y")
    Kpos = control.ss([], [], [], [[-3.0]], inputs="y", outputs="u")
    Lpos = loop_transfer(P, Kpos, feedback=+1)
    Kneg = control.ss([], [], [], [[3.0]], inputs="y", outputs="u")
    Lneg = loop_transfer(P, Kneg)
    assert float(Lpos.dcgain()) == pytest.approx(float(Lneg.dcgain()))
    Pd = control.c2d(P, 0.01, "zoh")
    Kd = control.ss([], [], [], [[-3.0]], 0.01, inputs="y", outputs="u")
    Ld = loop_transfer(Pd, Kd, feedback=+1)
    dm_c, dm_d = disk_margins(Lpos), disk_margins(Ld)
    assert Ld.isdtime()
    # sampled loop 3 (1 - a) / (z - a): |S - 1/2| grows to the Nyquist frequency, z = -1
    a = math.exp(-0.01)
    Ln = 3 * (1 - a) / (-1 - a)
    assert dm_d.alpha[0] == pytest.approx(2 * abs(1 + Ln) / abs(1 - Ln), abs=1e-6)
    assert dm_c.alpha[0] == pytest.approx(2.0, abs=1e-6)
    with pytest.raises(ValueError, match="not plant"):
        loop_transfer(P, control.ss([], [], [], [[1.0]], inputs="z", outputs="u"))


def test_unstable_loop_has_zero_margin():
    L = control.ss(control.tf(-2.0, [1, 1]))      # 1 + L has a root at s = 1
    dm = disk_margins(L)
    assert not dm.stable and dm.alpha[0] == 0 and dm.multiloop_alpha == 0


def test_results_print_and_plot():
    import matplotlib

    matplotlib.use("Agg")
    L = diagonal_loop()
    dm = disk_margins(L, location="input")
    assert "multiloop" in str(dm) and len(dm.table()) == 4
    assert isinstance(dm.plot(), control.ControlPlot)
    r = sensitivity_sigma(L)
    assert "S" in r.text() and isinstance(r.plot(), control.ControlPlot)
    cm = classical_margins(L, "b")
    assert cm.channels == ("b",) and isinstance(cm.plot(), control.ControlPlot)
    assert "PM" in str(cm)
