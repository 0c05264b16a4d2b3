"""The compiled kernels (numba, optional) compute what the numpy path computes."""

import numpy as np
import pytest

pytest.importorskip("numba")

from aircraft_ss.model.shipped import paper_model  # noqa: E402
from aircraft_ss.nonlinear._kernels import compiled  # noqa: E402
from aircraft_ss.nonlinear.integrators import integrate  # noqa: E402
from aircraft_ss.nonlinear.plant import GroundPlant  # noqa: E402


@pytest.fixture(scope="module")
def plant():
    return GroundPlant(paper_model())


def _inputs(plant, dt, T=0.2):
    """Half-step runway heights (a 2 cm ramp then a dip, some tyres off the ground), lift and
    actuator forces for two runs."""
    N = int(round(T / dt))
    t = np.arange(2 * N + 1) * dt / 2
    ng, na = len(plant.model.ground_inputs), len(plant.model.actuators)
    R = np.zeros((2 * N + 1, 2, ng))
    R[:, 0, :] = 0.02 * np.clip((t - 0.02) / 0.03, 0, 1)[:, None]
    R[:, 1, :] = -0.06 * np.sin(2 * np.pi * 8 * t)[:, None] * (t < 0.12)[:, None]   # deep enough to lift off
    lift = np.stack([np.full(t.size, 0.3), np.linspace(0.0, 0.9, t.size)], axis=1)
    U = np.zeros((2 * N + 1, 2, na))
    U[:, 1, 0] = 5e3 * np.sin(2 * np.pi * 3 * t)
    return R, lift, U


@pytest.mark.parametrize("method", ["rk4", "etdrk4"])
def test_compiled_equals_numpy(plant, method):
    assert compiled(method) is not None
    dt = 5e-4
    R, lift, U = _inputs(plant, dt)
    rng = np.random.default_rng(2)
    y0 = 1e-3 * rng.normal(size=(2, 2 * plant.model.n))
    fast = integrate(plant, y0, dt, R, lift, U, method=method, engine="numba")
    slow = integrate(plant, y0, dt, R, lift, U, method=method, engine="numpy")
    scale = np.abs(slow).max(axis=(0, 1))
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9 * scale.max())
    # the second run really leaves the ground somewhere: the tyres' nonsmooth law is exercised
    _, q = plant.accelerations(slow[:, 1], R[::2, 1], np.zeros_like(R[::2, 1]))
    assert np.any(q[5] == 0.0)


def test_the_kernels_refuse_what_they_do_not_run(plant):
    from aircraft_ss.nonlinear.plant import stack_plants

    stacked = stack_plants([plant, plant])
    R, _, _ = _inputs(plant, 5e-4, T=0.01)
    with pytest.raises(ValueError, match="engine='numba' runs one parameter set"):
        integrate(stacked, np.zeros((2, 2 * plant.model.n)), 5e-4, R, engine="numba")
    with pytest.raises(ValueError, match="waveform"):
        integrate(plant, np.zeros((2, 2 * plant.model.n)), 5e-4, R, method="waveform", engine="numba")


def test_fused_kernel_over_chunks_and_lanes(plant, monkeypatch):
    """Chunks of steps and groups of runs in lockstep that do not divide the run change nothing."""
    from aircraft_ss.nonlinear import _kernels

    dt = 5e-4
    R, lift, U = _inputs(plant, dt, T=0.1)
    R = np.concatenate([R, 0.5 * R[:, 1:]], axis=1)     # three runs
    y0 = np.zeros((3, 2 * plant.model.n))
    slow = integrate(plant, y0, dt, R, method="etdrk4", engine="numpy")
    monkeypatch.setattr(_kernels, "CHUNK", 37)
    monkeypatch.setattr(_kernels, "LANES", 2)
    fast = integrate(plant, y0, dt, R, method="etdrk4", engine="numba")
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9 * np.abs(slow).max())
    assert np.abs(slow[:, 2]).max() > 0.1 * np.abs(slow[:, 0]).max()   # every run moves
