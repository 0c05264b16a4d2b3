"""LQR and LQG designs (aircraft_ss.active.optimal): the Riccati optimum, checked another way."""

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.active import active_plant
from aircraft_ss.active.optimal import lqr_cost, lqr_design


@pytest.fixture(scope="module")
def plant(model):
    return active_plant(model)


def _ab(plant):
    ui = [plant.system.input_labels.index(u) for u in plant.controls]
    return plant.system.A, plant.system.B[:, ui]


def test_lqr_gain_solves_the_riccati_equation_of_its_cost(plant):
    # the gain is R^-1 (B' S + N') with S the stabilising solution of the CARE, found
    # here by SciPy's Schur method on the cost's own Q, R, N
    cost = lqr_cost(plant.model)
    A, B = _ab(plant)
    S = scipy.linalg.solve_continuous_are(A, B, cost.Q, cost.R, s=cost.N)
    K_ref = np.linalg.solve(cost.R, B.T @ S + cost.N.T)
    d = lqr_design(plant)
    assert d.stable and d.controller.nstates == 0            # a static state feedback
    # the package's sign convention u = K y: the controller's gain is minus the LQR's
    K = -np.asarray(d.controller.D)
    assert d.controller.input_labels == [f"state_{x}" for x in plant.system.state_labels]
    np.testing.assert_allclose(K, K_ref, rtol=1e-6, atol=1e-9 * np.abs(K_ref).max())
    # the closed loop A - B K of the reference gain is stable: the optimum stabilises
    assert np.linalg.eigvals(A - B @ K_ref).real.max() < 0


def test_only_a_force_weight_gives_the_zero_gain_on_a_stable_plant(plant):
    # J = integral(u' R u): u = 0 is optimal, and the passive aircraft is stable
    d = lqr_design(plant, gain=None, weights={"force": 1e-4})
    assert np.abs(np.asarray(d.controller.D)).max() == 0.0
