"""Conditioning checks of an assembled model: free bodies, eigenvalue resolution."""

from __future__ import annotations

import math
import warnings
from typing import TYPE_CHECKING

import numpy as np

from .._checks import flag
from ..exceptions import ModelError

if TYPE_CHECKING:
    from .core import Model

__all__ = ['free_motions', 'FREE_BODY_TOL', 'eigenvalue_resolution', 'state_space_resolution']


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
        Rows ``sqrt(l / l_max) v^T D`` of the eigenpairs ``(l, v)`` of the
        diagonally scaled rest ``D^-1 (K - U^T diag(k) U) D^-1`` (``D`` the
        square root of its diagonal), above :func:`element_tolerance` (none
        for a model of links alone: rounding stays far below that); with
        :func:`free_motions` a motion is free when it deflects no link and no
        element.

    Notes
    -----
    The scaling makes the test independent of the units of the DOFs and of
    the element lengths (the rotation columns of an element of length ``h``
    carry ``h`` times its deflection columns); the tolerance grows with the
    number of DOFs only as ``sqrt(n)``, the rounding of a symmetric
    eigensolver on such a banded matrix (a free-free beam of 1,000 elements
    has its smallest elastic eigenvalue at about 8e-12 of the largest, its
    two rigid ones at about 1e-16).
    """
    K = np.asarray(K, dtype=float)
    rest = K - np.einsum("nli,nl,nlj->nij", U, k, U)
    rest = 0.5 * (rest + rest.transpose(0, 2, 1))
    scale = np.abs(K).max(axis=(1, 2))
    d = np.sqrt(np.clip(np.diagonal(rest, axis1=1, axis2=2), 0.0, None))
    d = np.where(d > np.sqrt(ROUNDING * scale)[:, None], d, 0.0)     # no element at that DOF
    with np.errstate(divide="ignore"):
        inv = np.where(d > 0, 1.0 / np.where(d > 0, d, 1.0), 0.0)
    l, v = np.linalg.eigh(rest * inv[:, :, None] * inv[:, None, :])
    lmax = np.maximum(l[:, -1:], 1e-300)
    keep = l > element_tolerance(K.shape[1]) * lmax
    r = int(keep.sum(axis=1).max(initial=0))
    out = np.zeros((K.shape[0], r, K.shape[1]))
    for i in range(K.shape[0]):
        li, vi = l[i, keep[i]], v[i][:, keep[i]]
        if li.size:
            out[i, :li.size] = (np.sqrt(li / li.max()) * vi).T * d[i]
    return out


#: Rounding of an assembled stiffness relative to its largest entry below
#: which a diagonal entry of the element part counts as no element there.
ROUNDING = 1e-12


def element_tolerance(n: int) -> float:
    """Relative size below which an eigenvalue of the scaled element stiffness counts as zero.

    Parameters
    ----------
    n : int
        Number of DOFs.

    Returns
    -------
    float
        ``64 sqrt(n) eps`` (-): 1.7e-13 for 44 DOFs, 6.3e-13 for 2,000.

    Examples
    --------
    >>> bool(element_tolerance(2000) < 1e-12)
    True
    """
    return 64.0 * math.sqrt(max(int(n), 1)) * np.finfo(float).eps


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


def _element_lengths(model: Model):
    """(length (m), beam name, element number, aft position of its first node (m)) per element."""
    p = model.description.parameters
    out = []
    for beam in model.description.beams:
        xs = [p[s].value for s in beam.stations]
        out += [(xs[i + 1] - xs[i], beam.name, i + 1, xs[i]) for i in range(len(xs) - 1)]
    return out


#: Deformation rows of one Euler-Bernoulli element over ``[w_i, h psi_i, w_j, h psi_j]``:
#: the two eigenvectors of its dimensionless stiffness with non-zero eigenvalues,
#: each weighted by the square root of its eigenvalue over the largest.
_ELEMENT_SHAPE = np.array([[12.0, 6, -12, 6], [6, 4, -6, 2], [-12, -6, 12, -6], [6, 2, -6, 4]])
_l, _v = np.linalg.eigh(_ELEMENT_SHAPE)
_ELEMENT_ROWS = (np.sqrt(_l[2:] / _l[-1]) * _v[:, 2:]).T          # (2, 4); _l[:2] are 0
del _l, _v


def _beam_rows(model: Model) -> np.ndarray:
    """Deformation rows of every beam element from its geometry, shape (2 n_elements, n).

    Each row is zero exactly on the element's rigid motions (the same as
    :func:`element_rows`, without an eigensolve of the assembled stiffness);
    entries are metres per unit DOF, like the link deflection rows.
    """
    index = {d: i for i, d in enumerate(model.dofs)}
    p = model.description.parameters
    rows = []
    for beam in model.description.beams:
        xs = [p[s].value for s in beam.stations]
        for e in range(len(xs) - 1):
            h = xs[e + 1] - xs[e]
            r = np.zeros((2, len(model.dofs)))
            cols = [index[beam.w[e]], index[beam.psi[e]], index[beam.w[e + 1]], index[beam.psi[e + 1]]]
            r[:, cols] = _ELEMENT_ROWS * np.array([1.0, h, 1.0, h])
            rows.append(r)
    return np.concatenate(rows, axis=0)


def _short_element(model: Model) -> str:
    """A sentence on the shortest beam element against the longest ("" without beams)."""
    lengths = _element_lengths(model)
    if not lengths:
        return ""
    h, beam, e, x = min(lengths)
    longest = max(lengths)[0]
    return (f"; the shortest beam element, beams.{beam} element {e} (aft of {x:.6g} m), is "
            f"{h:.3g} m long, {longest / h:.3g} times shorter than the longest ({longest:.3g} m), "
            f"and its stiffness (~EI/h^3) is {(longest / h) ** 3:.3g} times theirs: space the "
            f"nodes more evenly or merge the close ones")


#: Element length ratio (longest over shortest) beyond which a beam element's
#: stiffness (~EI/h^3) swamps its neighbours' in floating point: (1/eps)^(1/3).
ELEMENT_RATIO = (1.0 / np.finfo(float).eps) ** (1.0 / 3.0)


def _check_not_free(model: Model) -> None:
    """Reject a model with a rigid-body (zero-frequency) motion, or with masses so
    small that its mass-normalised stiffness overflows."""
    source = model.description.source
    lengths = _element_lengths(model)
    if lengths and max(lengths)[0] / min(lengths)[0] > ELEMENT_RATIO:
        raise ModelError(f"{source}: the beam cannot be resolved in floating point"
                         + _short_element(model))
    U = model.U[None]
    if model.description.beams:
        U = np.concatenate([U, _beam_rows(model)[None]], axis=1)
    free, motion = free_motions(U)
    if free[0]:
        share = np.abs(motion[0])
        names = [model.dofs[i] for i in np.flatnonzero(share > 0.1 * share.max())]
        shown = ", ".join(names[:8]) + (f" and {len(names) - 8} more" if len(names) > 8 else "")
        raise ModelError(
            f"{source}: the model has a free body (a motion that deflects "
            f"no link); the motion involves {shown}: link it to the ground or to "
            f"the structure"
        )
    m = np.diag(model.M)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        Kn = model.K / np.sqrt(m)[:, None] / np.sqrt(m)[None, :]
        w2 = np.linalg.eigvalsh(Kn) if np.isfinite(Kn).all() else np.array([np.nan])
    error = eigenvalue_resolution(w2[None])[0]
    # Model.modes() solves the slowest modes from the inverse pencil (see
    # modal_analysis): they are resolved to n eps sqrt(span), not n eps span.
    modal = eigenvalue_resolution(w2[None], inverse=True)[0]
    if not modal <= RESOLUTION_ERROR:
        d = np.diag(Kn)
        i = int(np.argmax(np.where(np.isfinite(d), d, np.inf)))
        raise ModelError(
            f"{source}: the stiffness-to-mass ratios span too wide a range to "
            f"resolve the slowest mode in floating point (largest {d[i]:.3g} 1/s^2 at "
            f"{model.description.bodies[i].parameter} = {m[i]:.3g}, smallest omega^2 "
            f"{w2[0]:.3g} rad^2/s^2): check the smallest mass and the softest and stiffest links"
            + _short_element(model))
    if error > RESOLUTION_WARNING:
        # the bound is a worst case; a graded model (a stiff beam on soft gears) is resolved far
        # better: warn on the slowest frequency the state-space matrix gives, measured
        measured = state_space_resolution(model.M, model.K)
        if measured > RESOLUTION_WARNING / 2:
            warnings.warn(f"{source}: the stiffness-to-mass ratios span {w2[-1] / w2[0]:.1e}: "
                          f"Model.modes() resolves every natural frequency to about "
                          f"{modal / 2:.1e} (relative), but results from the state-space matrices "
                          f"(poles, time and frequency responses) have the slowest resolved only to "
                          f"about {measured:.1e} (measured; bound {error / 2:.1e})", RuntimeWarning,
                          stacklevel=3)


def state_space_resolution(M: np.ndarray, K: np.ndarray) -> float:
    """Measured relative error of the slowest natural frequency from the first-order matrix.

    The eigenvalues of ``A = [[0, I], [-M^-1 K, 0]]`` (what python-control's
    ``poles()`` computes, LAPACK ``geev`` with balancing) against the slowest
    frequency of the inverse pencil ``(M, K)``, resolved to ``n eps sqrt(span)``
    (:func:`eigenvalue_resolution` with ``inverse=True``).

    Parameters
    ----------
    M, K : ndarray, shape (n, n)
        Mass (kg, kg*m^2) and stiffness (N/m, N*m/rad) matrices, symmetric
        positive definite.

    Returns
    -------
    float
        ``|omega_A - omega_1| / omega_1`` (-), ``omega_1`` the slowest
        natural frequency (rad/s); ``inf`` if it cannot be computed.

    Examples
    --------
    >>> import numpy as np
    >>> M, K = np.eye(2), np.array([[1.0 + 1e12, -1e12], [-1e12, 1e12]])   # coupled, stiff
    >>> bool(state_space_resolution(M, K) > 1e-6)
    True
    >>> bool(state_space_resolution(np.eye(2), np.diag([1.0, 1e12])) < 1e-14)   # uncoupled
    True
    """
    import scipy.linalg

    M, K = np.asarray(M, dtype=float), np.asarray(K, dtype=float)
    n = M.shape[0]
    try:
        slow = scipy.linalg.eigh(M, K, eigvals_only=True, subset_by_index=[n - 1, n - 1])[0]
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), np.zeros((n, n))]])
        w_A = float(np.abs(np.linalg.eigvals(A)).min())
    except (np.linalg.LinAlgError, ValueError):
        return float("inf")
    if not (np.isfinite(slow) and slow > 0):
        return float("inf")
    w1 = 1.0 / math.sqrt(slow)
    return abs(w_A - w1) / w1


#: Relative rounding bound on the slowest omega^2 above which a model is refused
#: (see :func:`eigenvalue_resolution`), and above which a warning is given.
RESOLUTION_ERROR = 0.1
RESOLUTION_WARNING = 1e-6


def eigenvalue_resolution(w2: np.ndarray, inverse: bool = False) -> np.ndarray:
    """Rounding bound ``n eps max(omega^2) / min(omega^2)`` on the slowest omega^2.

    A symmetric eigensolver perturbs every eigenvalue by about ``eps`` times
    the largest; relative to the smallest that is this bound.

    Parameters
    ----------
    w2 : ndarray, shape (N, n)
        Ascending squared natural frequencies (rad^2/s^2) of N models.
    inverse : bool, optional
        The estimate for the combined solve of
        :func:`~aircraft_ss.model.modal.modal_analysis` instead (the modes
        below the geometric mean of the range solved from the inverse pencil
        ``(M, K)``, the others from ``(K, M)``): ``n eps sqrt(max / min)``,
        the rounding measured on fine beam meshes (default False).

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
    >>> float(eigenvalue_resolution(np.array([[1.0, 1e16]]), inverse=True)[0]) < 1e-6
    True
    """
    inverse = flag("inverse", inverse)
    w2 = np.asarray(w2, dtype=float)
    n = w2.shape[1]
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        span = np.abs(w2).max(axis=1) / w2[:, 0]
        bound = n * np.finfo(float).eps * (np.sqrt(span) if inverse else span)
    ok = np.isfinite(w2).all(axis=1) & (w2[:, 0] > 0)
    return np.where(ok, bound, np.inf)
