"""Batched generalized symmetric eigenproblems and the modal assurance criterion (MAC)."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.linalg
import scipy.optimize

from .._checks import flag

__all__ = ['batched_eigh', 'mac_matrix', 'track_modes']


# ---------------------------------------------------------------------------
# batched linear algebra


#: Stacks at least this tall are split over the machine's cores (threads:
#: NumPy's linear-algebra kernels release the GIL).
_THREADED_STACK = 20_000


def _stacked(func, A):
    """``func(A)`` for a stack of matrices, split over threads when it is tall.

    ``func`` is :func:`numpy.linalg.eigvalsh` or :func:`numpy.linalg.eigh`;
    each thread solves a contiguous slice and the results are concatenated,
    so the answer is the same as one call's.
    """
    workers = min(os.cpu_count() or 1, 4)
    if workers == 1 or A.shape[0] < _THREADED_STACK:
        return func(A)
    parts = np.array_split(A, workers)
    with ThreadPoolExecutor(workers) as pool:
        results = list(pool.map(func, parts))
    if isinstance(results[0], np.ndarray):
        return np.concatenate(results)
    return tuple(np.concatenate(r) for r in zip(*results))


#: Variants per block of the diagonal-mass route: a block's temporaries stay
#: in the cache, and the blocks are shared out over threads.
_BLOCK = 4096


def _by_blocks(block, N: int) -> None:
    """``block(start)`` for the blocks of ``_BLOCK`` rows of a stack of ``N``, over threads when tall."""
    starts = range(0, N, _BLOCK)
    workers = min(os.cpu_count() or 1, 4)
    if workers == 1 or N < _THREADED_STACK:
        for start in starts:
            block(start)
    else:
        with ThreadPoolExecutor(workers) as pool:
            list(pool.map(block, starts))


def _diagonal_pairs(K: np.ndarray, l_inv: np.ndarray, vectors: bool):
    """:func:`batched_eigh` for diagonal masses ``M = diag(1 / l_inv^2)``, block by block.

    Each block of variants is scaled (``L^-1 K L^-1``), solved and (with
    vectors) its shapes scaled and signed in place while it is in the cache;
    tall stacks are split over threads (NumPy's kernels release the GIL).
    """
    N, n, _ = K.shape
    w2 = np.empty((N, n))
    S = np.empty((N, n, n)) if vectors else None

    def block(start: int) -> None:
        sl = slice(start, min(start + _BLOCK, N))
        li = l_inv[sl]
        Kt = li[:, :, None] * li[:, None, :]
        Kt *= K[sl]
        if not vectors:
            w2[sl] = np.linalg.eigvalsh(Kt)
            return
        w2[sl], V = np.linalg.eigh(Kt)
        # s_i^2 m_i = v_i^2: a shape's largest kinetic-energy component is its
        # eigenvector's largest component
        lead = np.argmax(V * V, axis=1)[:, None, :]
        signs = np.sign(np.take_along_axis(V, lead, axis=1))
        signs[signs == 0] = 1.0
        V *= li[:, :, None]
        V *= signs
        S[sl] = V

    _by_blocks(block, N)
    return w2, S


def batched_eigh(K, M, vectors: bool = True):
    """Solve ``(K - omega^2 M) s = 0`` for a stack of symmetric-definite pairs.

    Parameters
    ----------
    K : array_like, shape (N, n, n) or (n, n)
        Symmetric stiffness matrices (N/m, N*m/rad, ...).
    M : array_like, shape (N, n, n) or (n, n)
        Symmetric positive-definite mass matrices (kg, kg*m^2); need not be
        diagonal.
    vectors : bool, optional
        Also return the mode shapes (default True).

    Returns
    -------
    w2 : ndarray, shape (N, n)
        Eigenvalues ``omega^2`` ((rad/s)^2), ascending in each row.
    S : ndarray, shape (N, n, n), or None
        Mass-normalised mode shapes, one per column (``S.T @ M @ S = I``),
        each signed so that its largest kinetic-energy component
        ``s * (M @ s)`` is positive (the convention of
        :func:`aircraft_ss.model.modal.modal_analysis`). None if ``vectors`` is False.

    Raises
    ------
    ValueError
        If the shapes disagree or a mass matrix is not positive definite.

    Notes
    -----
    The pair is reduced to a standard symmetric problem. If every ``M`` is
    diagonal (checked), ``L = sqrt(diag M)`` and
    ``K~ = L^-1 K L^-1``; otherwise ``M = L L^T`` by batched Cholesky
    factorisation and ``K~ = L^-1 K L^-T`` by batched triangular solves.
    Then ``K~ V = V diag(omega^2)`` is solved by batched calls of
    :func:`numpy.linalg.eigh` (or ``eigvalsh``), and ``S = L^-T V``. With
    diagonal masses the stack is taken in blocks of 4,096 (scaled, solved,
    scaled back and signed while in the cache); tall stacks (20,000 and more)
    are shared out over threads.

    Examples
    --------
    Two equal masses between three equal springs, and the same with a
    second pair scaled by 4 in stiffness (frequencies doubled):

    >>> import numpy as np
    >>> K = np.array([[[2., -1], [-1, 2]], [[8, -4], [-4, 8]]])
    >>> w2, S = batched_eigh(K, np.eye(2))
    >>> np.round(w2, 12)
    array([[ 1.,  3.],
           [ 4., 12.]])
    """
    vectors = flag("vectors", vectors)
    K = np.asarray(K, dtype=float)
    M = np.asarray(M, dtype=float)
    if K.ndim == 2:
        K = K[None]
    if M.ndim == 2:
        M = M[None]
    if K.ndim != 3 or K.shape[-1] != K.shape[-2] or M.shape[-2:] != K.shape[-2:]:
        raise ValueError(f"K and M must be stacks of square matrices of one size, "
                         f"got {K.shape} and {M.shape}")
    M = np.broadcast_to(M, K.shape)
    diag = np.diagonal(M, axis1=1, axis2=2)
    if np.count_nonzero(M) == np.count_nonzero(diag):
        if not (diag > 0).all():
            bad = int(np.flatnonzero((diag <= 0).any(axis=1))[0])
            raise ValueError(f"M[{bad}] is not positive definite (a diagonal entry is not positive)")
        return _diagonal_pairs(K, 1.0 / np.sqrt(diag), vectors)
    else:
        try:
            L = np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            raise ValueError("M is not positive definite (Cholesky factorisation failed)") from None
        X = scipy.linalg.solve_triangular(L, K, lower=True, check_finite=False)  # L^-1 K
        Kt = scipy.linalg.solve_triangular(L, np.swapaxes(X, 1, 2), lower=True,
                                           check_finite=False)  # L^-1 K L^-T
        Kt = 0.5 * (Kt + np.swapaxes(Kt, 1, 2))
        if not vectors:
            return _stacked(np.linalg.eigvalsh, Kt), None
        w2, V = _stacked(np.linalg.eigh, Kt)
        S = scipy.linalg.solve_triangular(L, V, lower=True, trans="T", check_finite=False)
    energy = S * (M @ S)
    lead = np.argmax(energy, axis=1)[:, None, :]
    signs = np.sign(np.take_along_axis(S, lead, axis=1))
    signs[signs == 0] = 1.0
    return w2, S * signs


def _diagonal_of(M: np.ndarray) -> np.ndarray | None:
    """The diagonals (..., n) of a stack of matrices that are all diagonal, else None."""
    if M.ndim < 2 or M.shape[-1] != M.shape[-2]:
        return None
    d = np.diagonal(M, axis1=-2, axis2=-1)
    return d if np.count_nonzero(M) == np.count_nonzero(d) else None


def mac_matrix(A, B, M=None):
    """Mass-weighted modal assurance criterion between two sets of shapes.

    Parameters
    ----------
    A, B : array_like, shape (..., n, m)
        Mode shapes, one per column (m per set), of the same DOFs.
    M : array_like, shape (..., n, n), optional
        Mass matrix (kg, kg*m^2) used as the weight; default the identity.

    Returns
    -------
    ndarray, shape (..., m, m)
        ``MAC[i, j]`` between column ``i`` of ``A`` and column ``j`` of ``B``,
        between 0 (M-orthogonal) and 1 (parallel).

    Notes
    -----
    ::

        MAC_ij = (a_i^T M b_j)^2 / ((a_i^T M a_i) (b_j^T M b_j))

    Weighting by M compares translations and rotations on one footing (the
    kinetic energy) and makes distinct modes of one system exactly
    orthogonal.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(mac_matrix(np.eye(2), np.array([[1., 1], [1, -1]])), 3)
    array([[0.5, 0.5],
           [0.5, 0.5]])
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    if M is None:
        MA, MB = A, B
    else:
        M = np.asarray(M, dtype=float)
        m = _diagonal_of(M)
        if m is None:
            MA, MB = M @ A, M @ B
        else:                           # a diagonal weight: a scaling, not a product
            MA, MB = A * m[..., :, None], B * m[..., :, None]
    cross = np.swapaxes(A, -1, -2) @ MB
    na = np.einsum("...ki,...ki->...i", A, MA)
    nb = np.einsum("...ki,...ki->...i", B, MB)
    return cross ** 2 / (na[..., :, None] * nb[..., None, :])


def track_modes(shapes, M=None):
    """Order the modes of an ordered sweep so that each column stays one mode.

    Parameters
    ----------
    shapes : array_like, shape (N, n, m)
        Mode shapes of N consecutive variants, columns in any order (usually
        ascending frequency).
    M : array_like, shape (N, n, n) or (n, n), optional
        Mass matrices (kg, kg*m^2) of the variants, the MAC weight; default
        the identity.

    Returns
    -------
    order : ndarray of int, shape (N, m)
        ``order[k, i]`` is the column of variant ``k`` that is tracked mode
        ``i``; ``order[0]`` is ``0, 1, ..., m-1`` (the modes are named by
        their place in the first variant).
    mac : ndarray, shape (N, m)
        MAC between tracked mode ``i`` of variant ``k - 1`` and of variant
        ``k`` (``mac[0] = 1``); values well below 1 flag a step too coarse to
        be sure of.

    Notes
    -----
    For each pair of consecutive variants the mass-weighted MAC matrix
    between the shapes of variant ``k - 1`` and those of variant ``k`` is
    computed for all pairs at once (one batched product, the mass matrix
    of variant ``k`` as weight), and the columns are matched by maximum
    total MAC: where the row-wise maxima already form a permutation this is
    the optimum and is taken directly (vectorised); the remaining steps are
    solved by the Hungarian algorithm
    (:func:`scipy.optimize.linear_sum_assignment` on ``-MAC``), a loop over
    those steps only of ``m x m`` problems. The step permutations
    ``sigma_k`` are then composed, ``order[k] = sigma_k[order[k - 1]]``, by a
    prefix scan in ``log2(N)`` vectorised steps.

    Tracking is meaningful only for a 1-D *ordered* sweep whose steps are
    small compared with the changes of the shapes: through a crossing of
    decoupled modes (which keep their shapes) the column follows the mode;
    through a veering (an avoided crossing of coupled modes) a fine sweep
    follows the continuous frequency branch while its shape changes
    character, a coarse step follows the character instead. For an
    unordered (Monte Carlo) design do not track: sort. Exactly repeated
    frequencies within one variant have no unique shapes, and their
    tracking is arbitrary.

    Examples
    --------
    Two uncoupled modes whose frequency order swaps between two variants:

    >>> import numpy as np
    >>> shapes = np.array([np.eye(2), np.eye(2)[:, ::-1]])
    >>> order, mac = track_modes(shapes)
    >>> order.tolist()
    [[0, 1], [1, 0]]
    """
    S = np.asarray(shapes, dtype=float)
    if S.ndim != 3:
        raise ValueError(f"shapes must have shape (N, n, m), got {S.shape}")
    N, _, m = S.shape
    if N == 0:
        raise ValueError("shapes is empty: nothing to track")
    Mk = None if M is None else np.broadcast_to(np.asarray(M, dtype=float),
                                                (N, S.shape[1], S.shape[1]))[1:]
    sigma = np.empty((N - 1, m), dtype=np.intp)
    step_mac = np.empty((N - 1, m))

    def block(start: int) -> None:
        # MAC between variants k-1 and k (rows: k-1), a block at a time while
        # it is in the cache; the step's matching where the row maxima are a
        # permutation (the Hungarian algorithm elsewhere)
        sl = slice(start, min(start + _BLOCK, N - 1))
        mac = mac_matrix(S[:-1][sl], S[1:][sl], None if Mk is None else Mk[sl])
        sig = np.argmax(mac, axis=2)
        is_perm = (np.sort(sig, axis=1) == np.arange(m)).all(axis=1)
        for k in np.flatnonzero(~is_perm):
            rows, cols = scipy.optimize.linear_sum_assignment(-mac[k])
            sig[k, rows] = cols
        sigma[sl] = sig
        step_mac[sl] = np.take_along_axis(mac, sig[:, :, None], axis=2)[:, :, 0]

    _by_blocks(block, N - 1)
    P = np.concatenate([np.arange(m)[None, :], sigma], axis=0)
    d = 1
    while d < N:  # prefix scan: P[k] <- P[k] o P[k-d]
        P[d:] = np.take_along_axis(P[d:], P[:-d], axis=1)
        d *= 2
    out_mac = np.ones((N, m))
    out_mac[1:] = np.take_along_axis(step_mac, P[:-1], axis=1)
    return P, out_mac
