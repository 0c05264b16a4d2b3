"""Which solver python-control uses, decided once for the whole package.

python-control picks SLICOT (slycot) for ``lqr``, ``lqe``, ``care``, ``dare``,
``lyap`` and friends whenever slycot is importable, and SciPy otherwise. On
the aircraft plant (states in m, rad, m/s and rad/s, masses from 4 kg to
1e5 kg*m^2, eigenvalues from 0.66 to 2500 rad/s) SLICOT's generalized
Riccati solver ``sg02ad`` reports "poor scaling" and python-control turns
that warning into an error, so the same call worked without slycot and
failed with it. The package therefore always passes ``method="scipy"``:
SciPy's :func:`scipy.linalg.solve_continuous_are` balances the Hamiltonian
pencil itself and solves these problems accurately (relative residual 4e-12
for the ride-comfort LQR, 2e-8 for the Kalman filter of the LQG design, checked
on every call, see :func:`lqr`), and the results are bit-for-bit the same
whether or not slycot is installed. The Kalman filter is the worse case for
SLICOT: there ``control.lqe`` (``sb02md``) raises nothing but returns a
solution with a relative residual of 0.8 and an *unstable* estimator
(eigenvalues of ``A - L C`` up to +340 rad/s), also after the diagonal state
scaling of the scaled realisation. Installing slycot (the
``aircraft_ss[slycot]`` extra) is then purely optional: it adds
python-control's ``minreal``, ``balanced_reduction``, ``hinfsyn`` for the
user; the package itself never relies on it (its own model reduction is
:mod:`aircraft_ss.algorithms.reduction`).

Other calls that switch backend with slycot, and what the package does:
``control.ss(tf)`` (SLICOT ``td04ad`` gives another state realisation): the
Pade delays are realised with :func:`scipy.signal.tf2ss`, as python-control
does without slycot; frequency responses (SLICOT ``tb05ad`` inside
``StateSpace.__call__``): the package evaluates its own with
:mod:`aircraft_ss.algorithms.fastresponse`; transmission zeros (``ab08nd``) appear only
in pole-zero plots.
"""

from __future__ import annotations

import control
import numpy as np

#: The method the package passes to python-control's Riccati-based routines.
RICCATI_METHOD = "scipy"

#: Largest relative residual of a Riccati solution that is accepted.
RESIDUAL_MAX = 1e-6


def _residual(A, B, Q, R, N, X) -> float:
    """Relative residual of ``A'X + XA - (XB + N) R^-1 (B'X + N') + Q = 0``."""
    XBN = X @ B + N
    res = A.T @ X + X @ A - XBN @ np.linalg.solve(R, XBN.T) + Q
    scale = (np.linalg.norm(A.T @ X) * 2 + np.linalg.norm(Q)
             + np.linalg.norm(XBN @ np.linalg.solve(R, XBN.T)))
    return float(np.linalg.norm(res) / max(scale, 1e-300))


def lqr(A, B, Q, R, N=None, what: str = "lqr"):
    """``control.lqr(A, B, Q, R, N, method=RICCATI_METHOD)`` with a residual check.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix (1/s).
    B : array_like, shape (n, m)
        Input matrix (state units per input unit per s).
    Q, R, N : array_like
        Weights (n x n, m x m, n x m) of ``int x'Qx + 2x'Nu + u'Ru dt``.
    what : str, optional
        Name used in the error message.

    Returns
    -------
    K : ndarray, shape (m, n)
        Gain of ``u = -K x`` (input units per state unit).
    X : ndarray, shape (n, n)
        Stabilising solution of the Riccati equation.
    E : ndarray, shape (n,)
        Closed-loop eigenvalues (rad/s).

    Raises
    ------
    ValueError
        If there is no stabilising solution, or its relative residual
        exceeds :data:`RESIDUAL_MAX`; the message starts with `what`.
    """
    A, B, Q, R = (np.asarray(M, dtype=float) for M in (A, B, Q, R))
    N = np.zeros(B.shape) if N is None else np.asarray(N, dtype=float)
    try:
        K, X, E = control.lqr(A, B, Q, R, N, method=RICCATI_METHOD)
    except np.linalg.LinAlgError as exc:
        raise ValueError(f"{what}: the Riccati equation has no stabilising solution "
                         f"({exc}); is every unstable mode controllable?") from None
    X = np.asarray(X)
    res = _residual(A, B, Q, R, N, X)
    if not res <= RESIDUAL_MAX:
        raise ValueError(f"{what}: the Riccati solution is inaccurate (relative residual "
                         f"{res:.2g} > {RESIDUAL_MAX:g}); rescale the problem")
    return np.asarray(K), X, np.asarray(E)


def lqe(A, G, C, QN, RN, what: str = "lqe"):
    """``control.lqe(A, G, C, QN, RN, method=RICCATI_METHOD)`` with a residual check.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix (1/s).
    G : array_like, shape (n, q)
        Process-noise input matrix.
    C : array_like, shape (p, n)
        Measurement matrix.
    QN, RN : array_like
        Process (q x q) and measurement (p x p) noise intensities.
    what : str, optional
        Name used in the error message.

    Returns
    -------
    L : ndarray, shape (n, p)
        Kalman gain (state units per measurement unit per s).
    P : ndarray, shape (n, n)
        Error covariance.
    E : ndarray, shape (n,)
        Estimator eigenvalues (rad/s).

    Raises
    ------
    ValueError
        If there is no stabilising solution, or its relative residual
        exceeds :data:`RESIDUAL_MAX`; the message starts with `what`.
    """
    A, G, C, QN, RN = (np.asarray(M, dtype=float) for M in (A, G, C, QN, RN))
    try:
        L, P, E = control.lqe(A, G, C, QN, RN, method=RICCATI_METHOD)
    except np.linalg.LinAlgError as exc:
        raise ValueError(f"{what}: the Riccati equation has no stabilising solution "
                         f"({exc}); is every unstable mode observable?") from None
    P = np.asarray(P)
    res = _residual(A.T, C.T, G @ QN @ G.T, RN, np.zeros(C.T.shape), P)
    if not res <= RESIDUAL_MAX:
        raise ValueError(f"{what}: the Riccati solution is inaccurate (relative residual "
                         f"{res:.2g} > {RESIDUAL_MAX:g}); rescale the problem")
    return np.asarray(L), P, np.asarray(E)
