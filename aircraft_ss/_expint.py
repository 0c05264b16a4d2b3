"""Exponential time differencing: the fourth-order ETDRK4 with the linear part exact.

Internal to :mod:`aircraft_ss.nonlinear` and :mod:`aircraft_ss.groundcontrol`.
A system written about an equilibrium as

    y' = J y + J_r r(t) + J_d rd_k + N(y, t)

(``J``, ``J_r``, ``J_d`` its Jacobians there, ``r`` the runway heights, piecewise
linear between half steps, ``rd_k`` the runway rates, constant over step
``k``, and ``N`` the nonlinear remainder) is stepped by the Cox-Matthews
scheme ("Exponential time differencing for stiff systems", J. Comput. Phys.
176, 2002) applied to the variation-of-constants formula: the linear part and
the runway forcing are integrated exactly (matrix exponentials and the
``phi_k`` functions, computed once per step size), the remainder to fourth
order. A stiff but linear pole, such as the strut damping acting on the
unsprung mass (about -2500 1/s on the paper model), then limits neither
stability nor accuracy; only the remainder's own stiffness does.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg


def phi_functions(L, h, kmax=3):
    """``phi_0 .. phi_kmax`` of ``h L`` from one exponential of an augmented matrix.

    Parameters
    ----------
    L : ndarray, shape (m, m) or (S, m, m)
        Matrix (1/s), or a stack of them.
    h : float
        Step (s).
    kmax : int, optional

    Returns
    -------
    list of ndarray
        ``phi_k(h L)`` for ``k = 0 .. kmax`` (``phi_0 = exp(h L)``), each
        with the shape of ``L``.
    """
    L = np.asarray(L, dtype=float)
    if L.ndim == 3:
        rows = [phi_functions(Li, h, kmax) for Li in L]
        return [np.stack([r[k] for r in rows]) for k in range(kmax + 1)]
    m = L.shape[0]
    Z = np.zeros(((kmax + 1) * m, (kmax + 1) * m))
    Z[:m, :m] = h * L
    for k in range(kmax):
        Z[k * m:(k + 1) * m, (k + 1) * m:(k + 2) * m] = np.eye(m)
    E = scipy.linalg.expm(Z)
    return [E[:m, :m]] + [E[:m, k * m:(k + 1) * m] for k in range(1, kmax + 1)]


def jacobians(rate, m, ng, batch=1, step=1e-6):
    """Central-difference Jacobians ``J, J_r, J_d`` of ``rate(Y, r, rd)`` at zero.

    Parameters
    ----------
    rate : callable
        ``rate(Y, r, rd)`` with ``Y`` (B, m), ``r`` and ``rd`` (B, ng),
        returning (B, m).
    m, ng : int
        State and runway-input sizes.
    batch : int, optional
        Rows ``B``; rows of a stacked plant have Jacobians of their own.
    step : float, optional
        Difference step (m, m/s or the state's own unit).

    Returns
    -------
    J, J_r, J_d : ndarray, shapes (B, m, m), (B, m, ng), (B, m, ng)
    """
    Y, r = np.zeros((batch, m)), np.zeros((batch, ng))
    J = np.empty((batch, m, m))
    Jr = np.empty((batch, m, ng))
    Jd = np.empty((batch, m, ng))
    for j in range(m):
        e = np.zeros((batch, m))
        e[:, j] = step
        J[:, :, j] = (rate(Y + e, r, r) - rate(Y - e, r, r)) / (2 * step)
    for j in range(ng):
        e = np.zeros((batch, ng))
        e[:, j] = step
        Jr[:, :, j] = (rate(Y, e, r) - rate(Y, -e, r)) / (2 * step)
        Jd[:, :, j] = (rate(Y, r, e) - rate(Y, r, -e)) / (2 * step)
    return J, Jr, Jd


class ETDRK4:
    """The step matrices of ETDRK4 for one step size (see the module docstring).

    Parameters
    ----------
    J : ndarray, shape (m, m) or (S, m, m)
        Linear part (1/s), or one per row of a batch.
    Jr, Jd : ndarray, shape (m, ng) or (S, m, ng)
        Runway-height and runway-rate input matrices.
    dt : float
        Step (s).
    BN : ndarray, shape (m, p) or (S, m, p), optional
        The remainder enters as ``BN n(y, t)`` with ``n`` of size ``p`` (for
        the ground plant: the gear forces' departures from their
        linearisation, the lift and the actuator forces); default the
        identity (``n`` the whole remainder).

    Notes
    -----
    All matrices are stored transposed, for row-vector states ``(B, m)``:
    ``E`` (``exp(h J)``), ``E2`` (``exp(h J / 2)``), and, acting on ``n``,
    ``Q`` (``h/2 phi_1(h J/2) BN``) and the weights ``f1, f2, f3`` of Cox
    and Matthews; ``Ha``, ``Hb`` and ``Hc`` are the exact runway integrals
    over a half step, for heights linear between the half steps and a rate
    constant over the step.
    """

    def __init__(self, J, Jr, Jd, dt, BN=None):
        J, Jr, Jd = (np.asarray(a, dtype=float) for a in (J, Jr, Jd))
        BN = np.broadcast_to(np.eye(J.shape[-1]), J.shape) if BN is None else np.asarray(BN, dtype=float)
        if J.ndim == 3 and J.shape[0] == 1:
            J, Jr, Jd = J[0], Jr[0], Jd[0]
            BN = BN[0] if BN.ndim == 3 else BN
        h = float(dt)
        p0, p1, p2, p3 = phi_functions(J, h)
        q0, q1, q2, _ = phi_functions(J, h / 2)
        s = h / 2
        mats = {
            "E": p0, "E2": q0, "Q": s * q1 @ BN,
            "f1": h * (p1 - 3 * p2 + 4 * p3) @ BN, "f2": h * (p2 - 2 * p3) @ BN,
            "f3": h * (-p2 + 4 * p3) @ BN,
            # runway integrals over a half step s: heights linear from ra to rb,
            # int_0^s e^{J (s - t)} (ra + (rb - ra) t / s) dt = s (phi1 - phi2) ra + s phi2 rb
            "Ha": (s * (q1 - q2)) @ Jr, "Hb": (s * q2) @ Jr, "Hc": (s * q1) @ Jd,
        }
        self.stacked = J.ndim == 3
        self.dt = h
        for k, v in mats.items():
            setattr(self, k, np.ascontiguousarray(np.swapaxes(v, -1, -2)))

    @staticmethod
    def mul(Y, M):
        """``Y @ M`` row by row (``M`` transposed, stacked or not)."""
        if M.ndim == 3:
            return np.matmul(Y[:, None, :], M)[:, 0]
        return Y @ M

    def run(self, remainder, Y0, R, RD, N):
        """``N`` steps from ``Y0``; ``remainder(Y, i, k)`` is ``n`` at half step ``i`` of step ``k``.

        Parameters
        ----------
        remainder : callable
            ``remainder(Y, i, k)`` -> (B, p).
        Y0 : ndarray, shape (B, m)
        R : ndarray, shape (2N + 1, B, ng)
            Runway heights (m) at the half steps.
        RD : ndarray, shape (N, B, ng)
            Runway rates (m/s) over each step.
        N : int

        Returns
        -------
        ndarray, shape (N + 1, B, m)
            The states at the steps.
        """
        mul = self.mul
        E, E2, Q, f1, f2, f3 = self.E, self.E2, self.Q, self.f1, self.f2, self.f3
        Ha, Hb, Hc = self.Ha, self.Hb, self.Hc
        out = np.empty((N + 1,) + Y0.shape)
        Y = out[0] = Y0
        for k in range(N):
            i = 2 * k
            gd = mul(RD[k], Hc)
            F1 = mul(R[i], Ha) + mul(R[i + 1], Hb) + gd      # forcing over the first half step
            F2 = mul(R[i + 1], Ha) + mul(R[i + 2], Hb) + gd  # and over the second
            Nu = remainder(Y, i, k)
            YE2 = mul(Y, E2) + F1
            a = YE2 + mul(Nu, Q)
            Na = remainder(a, i + 1, k)
            b = YE2 + mul(Na, Q)
            Nb = remainder(b, i + 1, k)
            c = mul(a, E2) + F2 + mul(2 * Nb - Nu, Q)
            Nc = remainder(c, i + 2, k)
            Y = (mul(Y, E) + mul(F1, E2) + F2 + mul(Nu, f1) + mul(2 * (Na + Nb), f2)
                 + mul(Nc, f3))
            out[k + 1] = Y
        return out
