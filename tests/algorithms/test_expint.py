"""Exponential integrators: phi functions against series and quadrature, ETDRK4 and the
waveform method against the exact solution of linear systems, and their order."""

import math

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.algorithms.expint import ETDRK4, Waveform, jacobians, phi_functions

RNG = np.random.default_rng(6)


def _oscillators():
    """A 4-state linear system: two damped oscillators, lightly coupled (1/s)."""
    w1, w2, z = 2 * np.pi * 1.3, 2 * np.pi * 4.1, 0.08
    return np.array([[0.0, 1.0, 0.0, 0.0],
                     [-w1 ** 2, -2 * z * w1, 5.0, 0.0],
                     [0.0, 0.0, 0.0, 1.0],
                     [8.0, 0.0, -w2 ** 2, -2 * z * w2]])


def _series(Z, k, terms=40):
    """phi_k(Z) = sum_j Z^j / (j + k)!"""
    out, P = np.zeros_like(Z), np.eye(len(Z))
    for j in range(terms):
        out = out + P / math.factorial(j + k)
        P = P @ Z
    return out


def test_phi_functions_equal_their_taylor_series():
    L = RNG.normal(size=(4, 4))
    h = 0.3
    phis = phi_functions(L, h, kmax=4)
    assert len(phis) == 5
    np.testing.assert_allclose(phis[0], scipy.linalg.expm(h * L), rtol=1e-12)
    for k in range(5):
        np.testing.assert_allclose(phis[k], _series(h * L, k), rtol=1e-11, atol=1e-14)


def test_phi_functions_equal_their_integral_definition():
    # phi_k(Z) = 1/(k-1)! int_0^1 e^{(1-s) Z} s^(k-1) ds, k >= 1 (Gauss-Legendre, 40 nodes)
    Z = 0.01 * _oscillators()
    x, wq = np.polynomial.legendre.leggauss(40)
    s, wq = 0.5 * (x + 1), 0.5 * wq
    phis = phi_functions(Z, 1.0, kmax=3)
    for k in (1, 2, 3):
        quad = sum(w * scipy.linalg.expm((1 - si) * Z) * si ** (k - 1) for si, w in zip(s, wq))
        np.testing.assert_allclose(phis[k], quad / math.factorial(k - 1), rtol=1e-12, atol=1e-15)


def test_phi_of_a_scalar_closed_forms_and_the_recurrence():
    z = -2500.0 * 1e-3           # a stiff strut pole over a 1 ms step
    p = [float(f[0, 0]) for f in phi_functions([[-2500.0]], 1e-3)]
    e = math.exp(z)
    assert p[1] == pytest.approx((e - 1) / z, rel=1e-13)
    assert p[2] == pytest.approx((e - 1 - z) / z ** 2, rel=1e-12)
    assert p[3] == pytest.approx((e - 1 - z - z * z / 2) / z ** 3, rel=1e-10)
    # phi_k(Z) = Z phi_{k+1}(Z) + I / k!  on a matrix, and a stack gives each one's own
    L = np.stack([_oscillators(), -np.eye(4) * 30.0])
    stack = phi_functions(L, 0.02)
    for i in range(2):
        Z = 0.02 * L[i]
        for k in range(3):
            np.testing.assert_allclose(stack[k][i], Z @ stack[k + 1][i] + np.eye(4) / math.factorial(k),
                                       atol=1e-13)


def test_jacobians_of_a_linear_rate_are_its_matrices():
    m, ng, B = 4, 2, 3
    J = RNG.normal(size=(B, m, m))
    Jr, Jd = RNG.normal(size=(B, m, ng)), RNG.normal(size=(B, m, ng))

    def rate(Y, r, rd):
        return (np.einsum("bij,bj->bi", J, Y) + np.einsum("bij,bj->bi", Jr, r)
                + np.einsum("bij,bj->bi", Jd, rd) + 0.3 * Y ** 2)     # quadratic: zero slope at 0

    Jn, Jrn, Jdn = jacobians(rate, m, ng, batch=B)
    for a, b in ((Jn, J), (Jrn, Jr), (Jdn, Jd)):
        np.testing.assert_allclose(a, b, atol=1e-8)


def _ramp_exact(J, Jr, Jd, y0, a, T):
    """y' = J y + Jr a t + Jd a, y(0) = y0: the exponential of the augmented (y, t, 1) system."""
    m, ng = Jr.shape
    Z = np.zeros((m + 2, m + 2))
    Z[:m, :m] = J
    Z[:m, m] = Jr @ a
    Z[:m, m + 1] = Jd @ a
    Z[m, m + 1] = 1.0
    return (scipy.linalg.expm(T * Z) @ np.concatenate([y0, [0.0, 1.0]]))[:m]


def _ramp_inputs(a, N, dt):
    t_half = np.arange(2 * N + 1) * dt / 2
    R = (t_half[:, None] * a[None])[:, None, :]             # (2N+1, 1, ng)
    RD = np.broadcast_to(a, (N, 1, len(a))).copy()
    return R, RD


def test_etdrk4_on_a_linear_system_with_a_runway_ramp_is_exact():
    J = _oscillators()
    Jr, Jd = RNG.normal(size=(4, 2)), RNG.normal(size=(4, 2))
    a = np.array([0.02, -0.01])
    y0 = RNG.normal(size=4)
    N, dt = 25, 0.02
    R, RD = _ramp_inputs(a, N, dt)
    out = ETDRK4(J, Jr, Jd, dt).run(lambda Y, i, k: np.zeros_like(Y), y0[None], R, RD, N)
    assert out.shape == (N + 1, 1, 4)
    for k in (1, 7, N):
        np.testing.assert_allclose(out[k, 0], _ramp_exact(J, Jr, Jd, y0, a, k * dt), rtol=1e-10, atol=1e-12)
    # without forcing: powers of expm(h J)
    free = ETDRK4(J, Jr, Jd, dt).run(lambda Y, i, k: np.zeros_like(Y), y0[None], 0 * R, 0 * RD, N)
    np.testing.assert_allclose(free[N, 0], scipy.linalg.expm(N * dt * J) @ y0, rtol=1e-11, atol=1e-13)


def _split_error(dt, T=0.6):
    """ETDRK4 with part of a linear system as its 'remainder', against expm of the whole."""
    J = _oscillators()
    G = 3.0 * np.array([[0, 0, 0, 0], [-4.0, -1.0, 0, 0], [0, 0, 0, 0], [0, 0, 2.0, -1.5]])
    y0 = np.array([0.01, 0.0, -0.02, 0.1])
    N = int(round(T / dt))
    zeros = np.zeros((2 * N + 1, 1, 1)), np.zeros((N, 1, 1))
    out = ETDRK4(J, np.zeros((4, 1)), np.zeros((4, 1)), dt).run(
        lambda Y, i, k: Y @ G.T, y0[None], *zeros, N)
    return np.abs(out[-1, 0] - scipy.linalg.expm(T * (J + G)) @ y0).max()


def test_etdrk4_is_fourth_order_in_its_remainder():
    e1, e2 = _split_error(0.02), _split_error(0.01)
    assert e2 < 1e-6
    assert 2 ** 3.5 < e1 / e2 < 2 ** 4.6          # halving the step: 16 times smaller


def test_etdrk4_batched_rows_equal_single_runs():
    J = np.stack([_oscillators(), 1.5 * _oscillators()])
    Jr = np.stack([np.ones((4, 1)), -np.ones((4, 1))])
    Jd = np.zeros((2, 4, 1))
    N, dt = 10, 0.01
    R, RD = _ramp_inputs(np.array([0.05]), N, dt)
    R2, RD2 = np.repeat(R, 2, axis=1), np.repeat(RD, 2, axis=1)
    y0 = np.array([[0.0, 0.1, 0.0, 0.0], [0.01, 0.0, 0.0, 0.0]])
    both = ETDRK4(J, Jr, Jd, dt).run(lambda Y, i, k: 0.1 * Y ** 2, y0, R2, RD2, N)
    for b in range(2):
        one = ETDRK4(J[b], Jr[b], Jd[b], dt).run(lambda Y, i, k: 0.1 * Y ** 2, y0[b:b + 1], R, RD, N)
        np.testing.assert_allclose(both[:, b], one[:, 0], rtol=1e-13, atol=1e-16)


def test_waveform_agrees_with_etdrk4_and_with_a_reference_solution():
    # a weakly nonlinear remainder (a cubic spring): every method near the same trajectory
    J = _oscillators()
    Jr = np.array([[0.0], [40.0], [0.0], [0.0]])       # the cubic stays a small part of the stiffness
    N, dt = 200, 2e-3
    R, RD = _ramp_inputs(np.array([0.01]), N, dt)

    def remainder(Y, i, k):
        n = np.zeros_like(Y)
        n[..., 1] = -2.0e5 * Y[..., 0] ** 3
        return n

    y0 = np.array([[0.002, 0.0, 0.0, 0.0]])
    wf = Waveform(J, Jr, np.zeros((4, 1)), dt, window=100)
    a = wf.run(remainder, y0, R, RD, N)
    b = ETDRK4(J, Jr, np.zeros((4, 1)), dt).run(remainder, y0, R, RD, N)

    # the reference: ETDRK4 at an eighth of the step (fourth order: 4000 times more accurate)
    Rf, RDf = _ramp_inputs(np.array([0.01]), 8 * N, dt / 8)
    ref = ETDRK4(J, Jr, np.zeros((4, 1)), dt / 8).run(remainder, y0, Rf, RDf, 8 * N)[::8, 0]
    scale = np.abs(ref).max(axis=0)
    assert np.max(np.abs(a[:, 0] - ref) / scale) < 1e-5
    assert np.max(np.abs(b[:, 0] - ref) / scale) < 1e-5
    assert np.max(np.abs(a[:, 0] - b[:, 0]) / scale) > 0          # two methods, not one
    assert wf.fallbacks == 0


def test_waveform_refuses_a_batch_and_a_short_window():
    J = np.stack([_oscillators()] * 2)
    with pytest.raises(ValueError, match="one parameter set"):
        Waveform(J, np.zeros((2, 4, 1)), np.zeros((2, 4, 1)), 1e-3)
    with pytest.raises(ValueError, match="at least 2 steps"):
        Waveform(_oscillators(), np.zeros((4, 1)), np.zeros((4, 1)), 1e-3, window=1)
