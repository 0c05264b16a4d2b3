"""The ground-run integrators: rest stays rest, the three methods agree, RK4 and ETDRK4 converge at
fourth order, and a small bump gives the linear model's response."""

import control
import numpy as np
import pytest

from aircraft_ss.model.shipped import paper_model
from aircraft_ss.nonlinear.integrators import METHODS, integrate, rate_function, rk4
from aircraft_ss.nonlinear.plant import GroundPlant

T = 0.35         # s: a short run (each numpy step costs about a millisecond)


@pytest.fixture(scope="module")
def plant():
    return GroundPlant(paper_model())


def _bump(plant, dt, height, T=T, batch=1):
    """Half-step runway heights (2N + 1, B, n_ground): a 1-cosine of 0.1 s under every tyre,
    the tyres behind the first delayed by their distance at 40 m/s."""
    from aircraft_ss.excitation.inputs import runway_geometry

    geom = runway_geometry(plant.model)
    delay = (geom.x - geom.x.min()) / 40.0
    N = int(round(T / dt))
    t = np.arange(2 * N + 1) * dt / 2
    R = np.zeros((2 * N + 1, batch, len(plant.model.ground_inputs)))
    for j, g in enumerate(plant.model.ground_inputs):
        tau = t - 0.02 - delay[list(geom.inputs).index(g)]
        R[:, :, j] = np.where((tau > 0) & (tau < 0.1), height / 2 * (1 - np.cos(2 * np.pi * tau / 0.1)), 0.0)[:, None]
    return R


def _ramp(plant, dt, height, T=T):
    """A ramp of ``height`` over 50 ms under each tyre, its corners on a 2 ms grid: the runway is
    piecewise linear on every grid used, so only the integrator's own error remains."""
    from aircraft_ss.excitation.inputs import runway_geometry

    geom = runway_geometry(plant.model)
    delay = np.round((geom.x - geom.x.min()) / 40.0 / 2e-3) * 2e-3
    N = int(round(T / dt))
    t = np.arange(2 * N + 1) * dt / 2
    R = np.zeros((2 * N + 1, 1, len(plant.model.ground_inputs)))
    for j, g in enumerate(plant.model.ground_inputs):
        R[:, 0, j] = height * np.clip((t - 0.02 - delay[list(geom.inputs).index(g)]) / 0.05, 0.0, 1.0)
    return R


@pytest.mark.parametrize("method", METHODS)
def test_rest_on_a_flat_runway_stays_at_rest(plant, method):
    R = np.zeros((2 * 50 + 1, 1, 3))
    Y = integrate(plant, np.zeros((1, 2 * plant.model.n)), 1e-3, R, method=method, engine="numpy")
    assert Y.shape == (51, 1, 2 * plant.model.n)
    assert np.abs(Y).max() < 1e-12


def test_the_rate_is_zero_at_rest(plant):
    R = np.zeros((5, 2, 3))
    rate = rate_function(plant, R, np.zeros((2, 2, 3)))
    assert np.abs(rate(np.zeros((2, 2 * plant.model.n)), 0, 0)).max() < 1e-9


def test_the_methods_agree_on_a_ramp(plant):
    # at 1 ms RK4 is near its stability limit on the strut-damping poles (its own error about 1e-2
    # of the main tyres' rates); ETDRK4 and the waveform method share their quadrature and agree closely
    dt = 1e-3
    R = _ramp(plant, dt, 0.02)
    y0 = np.zeros((1, 2 * plant.model.n))
    runs = {m: integrate(plant, y0, dt, R, method=m, engine="numpy") for m in METHODS}
    scale = np.abs(runs["etdrk4"]).max(axis=(0, 1))
    scale = np.maximum(scale, 1e-3 * scale.max())
    assert np.max(np.abs(runs["waveform"] - runs["etdrk4"]) / scale) < 1e-5
    assert np.max(np.abs(runs["rk4"] - runs["etdrk4"]) / scale) < 2e-2


def test_etdrk4_converges_at_fourth_order(plant):
    # differences of successive halvings fall by 2^4 (Richardson); the gear laws' remainder sets them
    y0 = np.zeros((1, 2 * plant.model.n))
    ends = [integrate(plant, y0, dt, _ramp(plant, dt, 0.02), engine="numpy")[-1] for dt in (2e-3, 1e-3, 5e-4)]
    d1, d2 = np.abs(ends[0] - ends[1]).max(), np.abs(ends[1] - ends[2]).max()
    assert 2 ** 3.3 < d1 / d2 < 2 ** 4.7, (d1, d2)


def test_a_small_bump_gives_the_linear_models_response(plant):
    # 1 mm: the gear laws hardly leave their tangents; the states then follow the linear plant
    # (states [x, x' - F r] of to_statespace; both start at rest)
    dt, h = 1e-3, 1e-3
    R = _bump(plant, dt, h)
    Y = integrate(plant, np.zeros((1, 2 * plant.model.n)), dt, R, engine="numpy")[:, 0]
    n = plant.model.n
    lin = plant.model.to_statespace()
    U = np.zeros((lin.ninputs, Y.shape[0]))
    U[:3] = R[::2, 0].T
    ref = control.forced_response(lin, T=np.arange(Y.shape[0]) * dt, U=U, return_x=True).states
    x = Y[:, :n].T
    assert np.max(np.abs(x - ref[:n])) < 2e-2 * np.abs(ref[:n]).max()
    # and the difference shrinks with the height (second order in it)
    Y2 = integrate(plant, np.zeros((1, 2 * n)), dt, 2 * R, engine="numpy")[:, 0]
    d1 = np.abs(x - ref[:n]).max()
    d2 = np.abs(Y2[:, :n].T - 2 * ref[:n]).max()
    assert 2.5 < d2 / d1 < 6


def test_batched_runs_are_the_single_runs(plant):
    dt = 1e-3
    R = np.concatenate([_bump(plant, dt, 0.02, T=0.1), _bump(plant, dt, 0.05, T=0.1)], axis=1)
    y0 = np.zeros((2, 2 * plant.model.n))
    both = rk4(plant, y0, dt, R, engine="numpy")
    for b in range(2):
        one = rk4(plant, y0[b:b + 1], dt, R[:, b:b + 1], engine="numpy")
        np.testing.assert_allclose(both[:, b], one[:, 0], rtol=1e-12, atol=1e-15)


def test_refusals(plant):
    y0 = np.zeros((1, 2 * plant.model.n))
    with pytest.raises(ValueError, match=r"R must have shape \(2N \+ 1, 1, 3\) \(half steps, runs, ground inputs"):
        integrate(plant, y0, 1e-3, np.zeros((4, 1, 3)))
    with pytest.raises(ValueError, match="engine must be"):
        integrate(plant, y0, 1e-3, np.zeros((5, 1, 3)), engine="fortran")
    with pytest.raises(ValueError, match="too coarse"):
        integrate(plant, y0, 0.05, np.zeros((5, 1, 3)), method="rk4")
