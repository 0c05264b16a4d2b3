"""System norms and the generalized plant: closed forms, quadrature, and dense frequency grids."""

import control
import numpy as np
import pytest
import scipy.integrate

from aircraft_ss.algorithms.synthesis import GeneralizedPlant, as_generalized, h2_norm, hinf_norm


def _sdof(wn, zeta):
    return control.ss(control.tf([wn ** 2], [1, 2 * zeta * wn, wn ** 2]))


def _random_stable(n=6, m=2, p=3, seed=0, D=False):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n))
    A -= (np.linalg.eigvals(A).real.max() + 0.3) * np.eye(n)
    return control.ss(A, rng.normal(size=(n, m)), rng.normal(size=(p, n)),
                      rng.normal(size=(p, m)) if D else np.zeros((p, m)))


@pytest.mark.parametrize("a, b, c", [(2.0, 1.0, 1.0), (0.05, 3.0, 0.2), (400.0, 1.0, 7.0)])
def test_h2_norm_of_a_first_order_system(a, b, c):
    # c b / (s + a): |H|^2 integrated over frequency / 2 pi = (c b)^2 / (2 a)
    assert h2_norm(control.ss(-a, b, c, 0.0)) == pytest.approx(abs(c * b) / np.sqrt(2 * a), rel=1e-12)


@pytest.mark.parametrize("wn, zeta", [(2 * np.pi * 1.2, 0.05), (30.0, 0.4)])
def test_h2_norm_of_an_oscillator_closed_form_and_quadrature(wn, zeta):
    # wn^2 / (s^2 + 2 zeta wn s + wn^2): H2^2 = wn / (4 zeta)
    g = _sdof(wn, zeta)
    assert h2_norm(g) == pytest.approx(np.sqrt(wn / (4 * zeta)), rel=1e-10)

    def gain2(w):
        return abs(wn ** 2 / (wn ** 2 - w ** 2 + 2j * zeta * wn * w)) ** 2

    q = sum(scipy.integrate.quad(gain2, lo, hi, limit=400, epsabs=0)[0]
            for lo, hi in ((0, wn), (wn, 10 * wn), (10 * wn, np.inf)))
    assert h2_norm(g) == pytest.approx(np.sqrt(q / np.pi), rel=1e-7)


def test_h2_norm_is_the_frobenius_sum_over_channels_and_similarity_invariant():
    g = _random_stable()
    total = np.sqrt(sum(h2_norm(g[i, j]) ** 2 for i in range(g.noutputs) for j in range(g.ninputs)))
    assert h2_norm(g) == pytest.approx(total, rel=1e-10)
    T = np.diag([1e-3, 1.0, 1e3, 1.0, 10.0, 0.1])          # a badly scaled realisation
    gs = control.ss(np.linalg.solve(T, g.A @ T), np.linalg.solve(T, g.B), g.C @ T, g.D)
    assert h2_norm(gs) == pytest.approx(h2_norm(g), rel=1e-9)


def test_h2_norm_refuses_feedthrough_and_instability():
    with pytest.raises(ValueError, match="D is not zero"):
        h2_norm(control.ss(-1.0, 1.0, 1.0, 0.5))
    with pytest.raises(ValueError, match="unstable"):
        h2_norm(control.ss(0.1, 1.0, 1.0, 0.0))
    assert h2_norm(control.ss([], [], [], np.zeros((1, 1)))) == 0.0


@pytest.mark.parametrize("zeta", [0.01, 0.1, 0.5])
def test_hinf_norm_of_an_oscillator_is_its_resonant_peak(zeta):
    wn = 2 * np.pi * 3.0
    norm, w = hinf_norm(_sdof(wn, zeta), tol=1e-9, return_frequency=True)
    assert norm == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta ** 2)), rel=1e-8)
    assert w == pytest.approx(wn * np.sqrt(1 - 2 * zeta ** 2), rel=1e-3)


def test_hinf_norm_of_an_overdamped_oscillator_is_its_static_gain():
    # zeta >= 1/sqrt(2): no resonance, the peak is the DC gain 1 at omega = 0
    norm, w = hinf_norm(_sdof(10.0, 0.9), return_frequency=True)
    assert norm == pytest.approx(1.0, rel=1e-9) and w == 0.0


def test_hinf_norm_peak_at_infinite_frequency_and_static_gain():
    norm, w = hinf_norm(control.ss(control.tf([2.0, 0.0], [1.0, 1.0])), return_frequency=True)  # 2 s/(s+1)
    assert norm == pytest.approx(2.0) and w == np.inf
    D = np.array([[1.0, 2.0], [0.0, 3.0]])
    assert hinf_norm(control.ss([], [], [], D)) == pytest.approx(np.linalg.norm(D, 2))


@pytest.mark.parametrize("feedthrough", [False, True])
def test_hinf_norm_of_a_mimo_system_bounds_and_matches_a_dense_grid(feedthrough):
    g = _random_stable(seed=4, D=feedthrough)
    norm, w_peak = hinf_norm(g, tol=1e-8, return_frequency=True)
    A, B, C, D = g.A, g.B, g.C, g.D
    n = A.shape[0]

    def sigma(w):
        return np.linalg.norm(D + C @ np.linalg.solve(1j * w * np.eye(n) - A, B), 2)

    grid = np.concatenate([[0.0], np.geomspace(1e-3, 1e3, 3000)])
    on_grid = max(sigma(w) for w in grid)
    assert norm >= on_grid * (1 - 1e-8)                    # no point of the grid is above the norm
    assert norm == pytest.approx(sigma(w_peak), rel=1e-8)  # and it is attained where it says
    assert norm <= on_grid * 1.01


def test_hinf_norm_refuses_instability_and_a_bad_tolerance():
    with pytest.raises(ValueError, match="unstable"):
        hinf_norm(control.ss(1.0, 1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="tol"):
        hinf_norm(_sdof(1.0, 0.1), tol=0.0)


def test_as_generalized_splits_the_channels_and_partition_gives_the_blocks():
    g = _random_stable(n=4, m=3, p=3, seed=2, D=True)
    g = control.ss(g.A, g.B, g.C, g.D, inputs=["w1", "w2", "u"], outputs=["z1", "z2", "y"])
    P = as_generalized(g, nmeas=1, ncon=1)
    assert isinstance(P, GeneralizedPlant)
    assert (P.disturbances, P.controls, P.performance, P.measurements) == (("w1", "w2"), ("u",),
                                                                           ("z1", "z2"), ("y",))
    assert (P.nmeas, P.ncon) == (1, 1)
    A, B1, B2, C1, C2, D11, D12, D21, D22 = P.partition()
    np.testing.assert_array_equal(np.block([[A, B1, B2], [C1, D11, D12], [C2, D21, D22]]),
                                  np.block([[g.A, g.B], [g.C, g.D]]))
    assert as_generalized(P, None, None) is P
    assert "w (2) w1, w2" in str(P)


def test_as_generalized_refusals():
    g = _random_stable(n=3, m=2, p=2)
    for bad in (0, 2, True, 1.0):
        with pytest.raises(ValueError, match="nmeas: must be an integer from 1 to 1"):
            as_generalized(g, bad, 1)
    with pytest.raises(TypeError, match="GeneralizedPlant or a control.StateSpace"):
        as_generalized(control.tf([1], [1, 1]), 1, 1)
    with pytest.raises(ValueError, match="continuous-time"):
        as_generalized(control.ss(g.A * 0.1, g.B, g.C, g.D, 0.01), 1, 1)
    with pytest.raises(ValueError, match="only with a bare StateSpace"):
        as_generalized(as_generalized(g, 1, 1), 1, None)
