"""The Riccati wrappers: closed forms, scipy's CARE, duality, and the residual check that guards them."""

import control
import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.algorithms import riccati
from aircraft_ss.algorithms.riccati import RESIDUAL_MAX, lqe, lqr


def _plant(n=6, m=2, seed=3):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) - 0.5 * np.eye(n)
    return A, rng.normal(size=(n, m))


def test_scalar_lqr_closed_form():
    # x' = a x + b u, J = int q x^2 + r u^2: X = r (a + sqrt(a^2 + b^2 q / r)) / b^2, K = b X / r
    a, b, q, r = 1.5, 2.0, 3.0, 0.5
    K, X, E = lqr([[a]], [[b]], [[q]], [[r]])
    x = r * (a + np.sqrt(a * a + b * b * q / r)) / b ** 2
    assert X[0, 0] == pytest.approx(x, rel=1e-12)
    assert K[0, 0] == pytest.approx(b * x / r, rel=1e-12)
    assert E[0] == pytest.approx(-np.sqrt(a * a + b * b * q / r), rel=1e-12)


def test_double_integrator_lqr_closed_form():
    # x'' = u, Q = diag(q1, q2), R = 1: K = [sqrt(q1), sqrt(q2 + 2 sqrt(q1))]
    q1, q2 = 4.0, 1.0
    K, X, E = lqr([[0, 1], [0, 0]], [[0], [1]], np.diag([q1, q2]), [[1.0]])
    np.testing.assert_allclose(K[0], [np.sqrt(q1), np.sqrt(q2 + 2 * np.sqrt(q1))], rtol=1e-12)


def test_lqr_solves_scipy_care_and_places_the_closed_loop():
    A, B = _plant()
    n, m = B.shape
    Q, R = np.diag(np.arange(1.0, n + 1)), np.diag([2.0, 0.3])
    N = 0.05 * np.ones((n, m))
    K, X, E = lqr(A, B, Q, R, N)
    Xs = scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)
    np.testing.assert_allclose(X, Xs, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ X + N.T), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(A - B @ K)), rtol=1e-8)
    assert np.all(E.real < 0)
    np.testing.assert_allclose(X, X.T, atol=1e-10 * np.abs(X).max())
    assert np.all(np.linalg.eigvalsh(X) > 0)
    assert riccati._residual(A, B, Q, R, N, X) < 1e-12
    assert riccati._residual(A, B, Q, R, N, 1.01 * X) > 1e-3       # the residual sees a wrong X


def test_lqe_is_the_dual_lqr():
    A, C = _plant(5, 2, seed=8)
    C = C.T
    G = np.eye(5)[:, :3]
    QN, RN = np.diag([1.0, 2.0, 0.5]), np.diag([0.1, 0.4])
    L, P, E = lqe(A, G, C, QN, RN)
    Kd, Xd, _ = lqr(A.T, C.T, G @ QN @ G.T, RN)
    np.testing.assert_allclose(P, Xd, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(L, Kd.T, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(A - L @ C)), rtol=1e-8)


def test_an_uncontrollable_unstable_mode_is_refused_by_name():
    A = np.diag([1.0, -2.0])
    B = np.array([[0.0], [1.0]])                   # the unstable state has no input
    with pytest.raises(ValueError, match="^skyhook_lqr: .*controllable"):
        lqr(A, B, np.eye(2), [[1.0]], what="skyhook_lqr")
    with pytest.raises(ValueError, match="^kalman: .*observable"):
        lqe(A, np.eye(2), B.T, np.eye(2), [[1.0]], what="kalman")


def test_an_inaccurate_solution_is_refused(monkeypatch):
    A, B = _plant(4, 1)
    K, X, E = control.lqr(A, B, np.eye(4), np.eye(1), method="scipy")

    def bad(*args, **kwargs):
        return K, X * (1 + 100 * RESIDUAL_MAX), E

    monkeypatch.setattr(riccati.control, "lqr", bad)
    with pytest.raises(ValueError, match="^design: the Riccati solution is inaccurate"):
        lqr(A, B, np.eye(4), np.eye(1), what="design")


def test_the_method_is_scipy_with_or_without_slycot(no_slycot):
    A, B = _plant(4, 1)
    K, X, _ = lqr(A, B, np.eye(4), np.eye(1))
    np.testing.assert_allclose(X, scipy.linalg.solve_continuous_are(A, B, np.eye(4), np.eye(1)), rtol=1e-9)
    assert riccati.RICCATI_METHOD == "scipy"
