"""Batched generalized eigenproblems and MAC: against scipy pair by pair, closed forms, tracking."""

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.algorithms.eigen import batched_eigh, mac_matrix, track_modes

RNG = np.random.default_rng(19)


def _spd(n, rng, scale=1.0):
    a = rng.normal(size=(n, n))
    return scale * (a @ a.T + n * np.eye(n))


@pytest.mark.parametrize("diagonal_mass", [True, False])
def test_batched_equals_scipy_eigh_pair_by_pair(diagonal_mass):
    n, N = 5, 7
    K = np.array([_spd(n, RNG, 1e4) for _ in range(N)])
    M = np.array([np.diag(RNG.uniform(1, 50, n)) if diagonal_mass else _spd(n, RNG) for _ in range(N)])
    w2, S = batched_eigh(K, M)
    w2_only, none = batched_eigh(K, M, vectors=False)
    assert none is None
    np.testing.assert_allclose(w2_only, w2, rtol=1e-12)
    for k in range(N):
        ref = scipy.linalg.eigh(K[k], M[k], eigvals_only=True)
        np.testing.assert_allclose(w2[k], ref, rtol=1e-10)
        # mass-normalised, diagonalises K, and solves the pencil
        np.testing.assert_allclose(S[k].T @ M[k] @ S[k], np.eye(n), atol=1e-10)
        np.testing.assert_allclose(S[k].T @ K[k] @ S[k], np.diag(w2[k]), rtol=1e-9, atol=1e-6 * w2[k].max())
        np.testing.assert_allclose(K[k] @ S[k], M[k] @ S[k] * w2[k], rtol=1e-9, atol=1e-7 * w2[k].max())
        # sign convention: the largest kinetic-energy component of each shape is positive
        energy = S[k] * (M[k] @ S[k])
        lead = np.argmax(energy, axis=0)
        assert np.all(S[k][lead, np.arange(n)] > 0)


def test_spring_mass_chain_closed_form():
    # n equal masses between n+1 equal springs, both ends fixed:
    # omega_j^2 = 4 k/m sin^2(j pi / (2 (n + 1)))
    n, k, m = 6, 3.0e4, 2.0
    K = k * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    w2, S = batched_eigh(K, m * np.eye(n))
    j = np.arange(1, n + 1)
    np.testing.assert_allclose(w2[0], 4 * k / m * np.sin(j * np.pi / (2 * (n + 1))) ** 2, rtol=1e-12)
    # and the shapes are the sines sin(i j pi / (n+1)), up to normalisation
    i = np.arange(1, n + 1)[:, None]
    sines = np.sin(i * j * np.pi / (n + 1))
    np.testing.assert_allclose(mac_matrix(S[0], sines), np.eye(n), atol=1e-12)


def test_bad_shapes_and_indefinite_mass_refused():
    with pytest.raises(ValueError, match="stacks of square matrices"):
        batched_eigh(np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match=r"M\[1\] is not positive definite"):
        batched_eigh(np.array([np.eye(2)] * 2), np.array([np.eye(2), np.diag([1.0, 0.0])]))
    with pytest.raises(ValueError, match="Cholesky"):
        batched_eigh(np.eye(2), np.array([[1.0, 2.0], [2.0, 1.0]]))


def test_mac_is_one_for_parallel_zero_for_m_orthogonal_and_scale_invariant():
    n = 4
    K, M = _spd(n, RNG, 100.0), _spd(n, RNG)
    w2, S = batched_eigh(K, M)
    S = S[0]
    mac = mac_matrix(S, S, M)
    np.testing.assert_allclose(mac, np.eye(n), atol=1e-12)
    np.testing.assert_allclose(mac_matrix(S, -3.0 * S, M), np.eye(n), atol=1e-12)
    # without the mass weight, shapes of a non-diagonal M are not orthogonal
    assert np.max(mac_matrix(S, S) - np.eye(n)) > 1e-3
    assert np.all(mac_matrix(RNG.normal(size=(n, 3)), RNG.normal(size=(n, 2))) <= 1 + 1e-12)


def test_track_modes_follows_decoupled_modes_through_a_crossing():
    # two uncoupled oscillators, the first stiffening through the second's frequency
    k1 = np.linspace(1.0, 3.0, 10)          # never exactly 2: no repeated pair
    K = np.array([np.diag([a, 2.0]) for a in k1])
    w2, S = batched_eigh(K, np.eye(2))
    order, mac = track_modes(S)
    tracked = np.take_along_axis(w2, order, axis=1)
    np.testing.assert_allclose(tracked[:, 0], k1, rtol=1e-12)      # mode 0 is always the first body
    np.testing.assert_allclose(tracked[:, 1], 2.0, rtol=1e-12)
    assert order[0].tolist() == [0, 1] and order[-1].tolist() == [1, 0]
    np.testing.assert_allclose(mac, 1.0, atol=1e-12)


def test_track_modes_of_an_unchanging_system_is_the_identity():
    K, M = _spd(4, RNG, 10.0), _spd(4, RNG)
    _, S = batched_eigh(np.array([K] * 5), M)
    order, mac = track_modes(S, M)
    assert (order == np.arange(4)).all()
    np.testing.assert_allclose(mac, 1.0, atol=1e-10)
    with pytest.raises(ValueError, match=r"\(N, n, m\)"):
        track_modes(S[0])
