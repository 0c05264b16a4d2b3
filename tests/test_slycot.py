"""The same designs with and without slycot (python-control's optional SLICOT backend)."""

import importlib.util

import control
import numpy as np
import pytest

from aircraft_ss.active import active_plant, lqg_design, lqr_cost, lqr_design, skyhook_design
from aircraft_ss.algorithms.riccati import lqe, lqr

HAVE_SLYCOT = importlib.util.find_spec("slycot") is not None


def _designs(model):
    return {"skyhook": skyhook_design(model), "lqr": lqr_design(model), "lqg": lqg_design(model)}


@pytest.fixture(scope="module")
def designs(model):
    return _designs(model)


def test_designs_are_identical_with_slycot_hidden(model, designs, no_slycot):
    """The package decides the solver itself: hiding slycot changes no bit."""
    import control.exception

    assert not control.exception.slycot_check()
    hidden = _designs(model)
    for k, d in designs.items():
        assert d.stable and hidden[k].stable
        np.testing.assert_array_equal(hidden[k].gain, d.gain)
        np.testing.assert_array_equal(hidden[k].closed_loop.A, d.closed_loop.A)
    np.testing.assert_array_equal(hidden["lqg"].estimator_gain, designs["lqg"].estimator_gain)


def test_riccati_solutions_satisfy_their_equations(model, designs):
    """Residuals of the LQR and Kalman Riccati equations, independent of the solver."""
    plant = active_plant(model)
    cost = lqr_cost(plant)
    s = plant.system
    Bu = s.B[:, [s.input_labels.index(u) for u in plant.controls]]
    K, X, E = lqr(s.A, Bu, cost.Q, cost.R, cost.N)
    res = s.A.T @ X + X @ s.A - (X @ Bu + cost.N) @ K + cost.Q
    assert np.linalg.norm(res) <= 1e-9 * np.linalg.norm(s.A.T @ X)
    np.testing.assert_allclose(K, np.linalg.solve(cost.R, Bu.T @ X + cost.N.T), rtol=1e-10)
    assert np.all(E.real < 0)
    np.testing.assert_array_equal(designs["lqr"].gain, K)


def test_inaccurate_riccati_solution_is_refused():
    """An uncontrollable unstable mode has no stabilising solution: a clear error."""
    A = np.diag([1.0, -1.0])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(ValueError, match="weights: the Riccati equation has no stabilising"):
        lqr(A, B, np.eye(2), np.eye(1), what="weights")


def test_kalman_gain_of_a_scalar_system():
    """x' = -a x + w, y = x + v: P = -a + sqrt(a^2 + q/r) r ... closed form."""
    a, q, r = 2.0, 3.0, 0.5
    L, P, E = lqe([[-a]], [[1.0]], [[1.0]], [[q]], [[r]])
    p = r * (-a + np.sqrt(a ** 2 + q / r))
    np.testing.assert_allclose(P, [[p]], rtol=1e-12)
    np.testing.assert_allclose(L, [[p / r]], rtol=1e-12)
    np.testing.assert_allclose(E, [-np.sqrt(a ** 2 + q / r)], rtol=1e-12)


@pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot not installed")
def test_slycot_lqr_on_the_scaled_problem_agrees(model, designs):
    """SLICOT's solver on a diagonally scaled copy gives the package's gain."""
    plant = active_plant(model)
    cost = lqr_cost(plant)
    s = plant.system
    Bu = s.B[:, [s.input_labels.index(u) for u in plant.controls]]
    t = np.r_[1 / np.sqrt(np.diag(model.K)), 1 / np.sqrt(np.diag(model.M))]   # x = t z
    As, Bs = s.A * t[None, :] / t[:, None], Bu / t[:, None]
    Qs, Ns = cost.Q * np.outer(t, t), cost.N * t[:, None]
    Ks, _, _ = control.lqr(As, Bs, Qs, cost.R, Ns, method="slycot")
    np.testing.assert_allclose(Ks / t[None, :], designs["lqr"].gain, rtol=1e-6,
                               atol=1e-9 * np.abs(designs["lqr"].gain).max())
