"""Conditioning checks of an assembled model: free bodies, eigenvalue resolution."""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np

from ..exceptions import ModelError

if TYPE_CHECKING:
    from .core import Model

__all__ = ['free_motions', 'FREE_BODY_TOL', 'eigenvalue_resolution']


#: Relative tolerance of the rigid-body test: a motion counts as free when the
#: smallest singular value of the column-normalised link-deflection matrix is
#: below this fraction of the largest (see :func:`free_motions`).
FREE_BODY_TOL = 1e-10


def element_rows(K: np.ndarray, U: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Deformation rows of the stiffness that is not in the links (beam elements).

    Parameters
    ----------
    K : ndarray, shape (N, n, n)
        Stiffness matrices (N/m, per radian for rotations).
    U : ndarray, shape (N, n_links, n)
        Link deflection vectors.
    k : ndarray, shape (N, n_links)
        Link stiffnesses (N/m).

    Returns
    -------
    ndarray, shape (N, r, n)
        Rows ``sqrt(l / l_max) v^T`` of the eigenpairs ``(l, v)`` of
        ``K - U^T diag(k) U`` above ``1e-9`` of ``K``'s largest entry
        (none for a model of links alone: rounding stays far below that);
        with :func:`free_motions` a motion is free when it deflects no link
        and no element.
    """
    K = np.asarray(K, dtype=float)
    rest = K - np.einsum("nli,nl,nlj->nij", U, k, U)
    scale = np.abs(K).max(axis=(1, 2))
    l, v = np.linalg.eigh(0.5 * (rest + rest.transpose(0, 2, 1)))
    keep = l > 1e-9 * scale[:, None]
    r = int(keep.sum(axis=1).max(initial=0))
    out = np.zeros((K.shape[0], r, K.shape[1]))
    for i in range(K.shape[0]):
        li, vi = l[i, keep[i]], v[i][:, keep[i]]
        if li.size:
            out[i, :li.size] = (np.sqrt(li / li.max()) * vi).T
    return out


def free_motions(U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rigid-body (zero-stiffness) motions of one or many models, tested directly.

    With every link stiffness positive, ``K = U^T diag(k) U`` vanishes on a
    motion ``x`` exactly when ``U x = 0``: no link deflects. The test is
    therefore on the geometry alone, independent of how stiff or how heavy
    anything is: the columns of ``U`` (one per DOF; metres per metre or per
    radian) are scaled to unit length and the motion is free when the
    smallest singular value is below :data:`FREE_BODY_TOL` times the largest.

    Parameters
    ----------
    U : ndarray, shape (N, n_links, n) or (n_links, n)
        Link deflection vectors (m per unit DOF motion).

    Returns
    -------
    free : ndarray of bool, shape (N,)
        Whether each model has a rigid-body motion.
    motion : ndarray, shape (N, n)
        The (column-scaled) motion closest to rigid, unit length.

    Examples
    --------
    >>> import numpy as np
    >>> free_motions(np.array([[1.0, -1.0]]))[0]      # one spring between two bodies
    array([ True])
    >>> free_motions(np.array([[1.0, 0.0], [1.0, -1.0]]))[0]
    array([False])
    """
    U = np.asarray(U, dtype=float)
    if U.ndim == 2:
        U = U[None]
    N, L, n = U.shape
    norms = np.linalg.norm(U, axis=1)                  # (N, n)
    with np.errstate(invalid="ignore", divide="ignore"):
        Un = U / np.where(norms > 0, norms, 1.0)[:, None, :]
    if L < n:
        Un = np.concatenate([Un, np.zeros((N, n - L, n))], axis=1)
    _, sv, vt = np.linalg.svd(Un)
    free = (norms == 0).any(axis=1) | (sv[:, -1] <= FREE_BODY_TOL * sv[:, 0])
    return free, vt[:, -1, :]


def _link_stiffness(model: Model) -> np.ndarray:
    p = model.description.parameters
    return np.array([[p[link.k_parameter].value for link in model.description.links]])


def _check_not_free(model: Model) -> None:
    """Reject a model with a rigid-body (zero-frequency) motion, or with masses so
    small that its mass-normalised stiffness overflows."""
    U = model.U[None]
    if model.description.beams:
        U = np.concatenate([U, element_rows(model.K[None], U, _link_stiffness(model))], axis=1)
    free, motion = free_motions(U)
    if free[0]:
        share = np.abs(motion[0])
        names = [model.dofs[i] for i in np.flatnonzero(share > 0.1 * share.max())]
        raise ModelError(
            f"{model.description.source}: the model has a free body (a motion that deflects "
            f"no link); the motion involves {', '.join(names)}: link it to the ground or to "
            f"the structure"
        )
    m = np.diag(model.M)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        Kn = model.K / np.sqrt(m)[:, None] / np.sqrt(m)[None, :]
        w2 = np.linalg.eigvalsh(Kn) if np.isfinite(Kn).all() else np.array([np.nan])
    error = eigenvalue_resolution(w2[None])[0]
    if not error <= RESOLUTION_ERROR:
        d = np.diag(Kn)
        i = int(np.argmax(np.where(np.isfinite(d), d, np.inf)))
        raise ModelError(
            f"{model.description.source}: the stiffness-to-mass ratios span too wide a range to "
            f"resolve the slowest mode in floating point (largest {d[i]:.3g} 1/s^2 at "
            f"{model.description.bodies[i].parameter} = {m[i]:.3g}, smallest omega^2 "
            f"{w2[0]:.3g} rad^2/s^2): check the smallest mass and the softest and stiffest links")
    if error > RESOLUTION_WARNING:
        warnings.warn(f"{model.description.source}: the slowest natural frequency is resolved only "
                      f"to about {error / 2:.1e} (relative): the stiffness-to-mass ratios span "
                      f"{w2[-1] / w2[0]:.1e}", RuntimeWarning, stacklevel=3)


#: Relative rounding bound on the slowest omega^2 above which a model is refused
#: (see :func:`eigenvalue_resolution`), and above which a warning is given.
RESOLUTION_ERROR = 0.1
RESOLUTION_WARNING = 1e-6


def eigenvalue_resolution(w2: np.ndarray) -> np.ndarray:
    """Rounding bound ``n eps max(omega^2) / min(omega^2)`` on the slowest omega^2.

    A symmetric eigensolver perturbs every eigenvalue by about ``eps`` times
    the largest; relative to the smallest that is this bound.

    Parameters
    ----------
    w2 : ndarray, shape (N, n)
        Ascending squared natural frequencies (rad^2/s^2) of N models.

    Returns
    -------
    ndarray, shape (N,)
        The relative bound (-); ``inf`` where the smallest is not positive or
        anything is not finite.

    Examples
    --------
    >>> import numpy as np
    >>> float(eigenvalue_resolution(np.array([[1.0, 1e4]]))[0]) < 1e-10
    True
    """
    w2 = np.asarray(w2, dtype=float)
    n = w2.shape[1]
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        bound = n * np.finfo(float).eps * np.abs(w2).max(axis=1) / w2[:, 0]
    ok = np.isfinite(w2).all(axis=1) & (w2[:, 0] > 0)
    return np.where(ok, bound, np.inf)
