"""Compiled kernels of :func:`aircraft_ss.nonlinear.integrate` (optional: needs numba).

The same arithmetic as the vectorised numpy path (RK4, and ETDRK4 with the
step matrices of :class:`aircraft_ss.algorithms.expint.ETDRK4`), one run at a time in
scalar loops; :func:`aircraft_ss.nonlinear.integrate` uses them when numba
imports and falls back to numpy otherwise (same results to rounding).
"""

from __future__ import annotations

import math

import numpy as np

try:  # optional accelerator
    import numba
except ImportError:  # pragma: no cover - exercised where numba is absent
    numba = None


def _gear(k, X, V, r, rd, P):
    """Stroke, stroke rate, tyre compression, its rate, strut and tyre force of gear ``k``."""
    (Ax, Av, Us, Ut, Gs, Gt, Bs, Bt, F, Ar, Bu, c0, eL, s_eq, d_eq,
     A, V0, npoly, P0A, PaA, Vmin, cl, cqc, cqr, Ff, vf, L, ks, cs, kt, ct, donset) = P
    n = V.shape[0]
    ng = r.shape[0]
    ds = 0.0
    dv = 0.0
    dt_ = 0.0
    dtv = 0.0
    for j in range(n):
        ds += Us[k, j] * X[j]
        dv += Us[k, j] * V[j]
        dt_ += Ut[k, j] * X[j]
        dtv += Ut[k, j] * V[j]
    for j in range(ng):
        ds -= Gs[k, j] * r[j]
        dv -= Gs[k, j] * rd[j]
        dt_ -= Gt[k, j] * r[j]
        dtv -= Gt[k, j] * rd[j]
    s = s_eq[k] - ds
    v = -dv
    vol = V0[k] - A[k] * max(s, 0.0)
    if vol < Vmin[k]:
        vol = Vmin[k]
    f = P0A[k] * (V0[k] / vol) ** npoly[k] - PaA[k]
    cq = cqc[k] if v > 0 else cqr[k]
    f += (cl[k] + cq * abs(v)) * v + Ff[k] * math.tanh(v / vf[k])
    over = min(s, 0.0) + max(s - L[k], 0.0)
    f += ks[k] * over
    if over != 0.0:
        f += cs[k] * v
    d = d_eq[k] - dt_
    dd = -dtv
    ft = 0.0
    if d > 0:
        w = min(max(d * donset[k], 0.0), 1.0)
        ft = max(kt[k] * d + ct[k] * w * dd, 0.0)
    return s, v, d, dd, f, ft


def _acc(X, W, r, rd, lift, u, out_v, out_a, P):
    (Ax, Av, Us, Ut, Gs, Gt, Bs, Bt, F, Ar, Bu, c0, eL, s_eq, d_eq,
     A, V0, npoly, P0A, PaA, Vmin, cl, cqc, cqr, Ff, vf, L, ks, cs, kt, ct, donset) = P
    n = X.shape[0]
    g = s_eq.shape[0]
    ng = r.shape[0]
    for i in range(n):
        acc = 0.0
        for j in range(ng):
            acc += F[i, j] * r[j]
        out_v[i] = W[i] + acc
    for i in range(n):
        a = c0[i] + lift * eL[i]
        for j in range(n):
            a += Ax[i, j] * X[j] + Av[i, j] * out_v[j]
        for j in range(ng):
            a += Ar[i, j] * r[j] + Ar[i, ng + j] * rd[j] - F[i, j] * rd[j]
        for j in range(u.shape[0]):
            a += Bu[i, j] * u[j]
        out_a[i] = a
    for k in range(g):
        s, v, d, dd, f, ft = _gear(k, X, out_v, r, rd, P)
        for i in range(n):
            out_a[i] += Bs[i, k] * f + Bt[i, k] * ft


def _run(X0, W0, dt, R, RD, LIFT, U, out, P):
    B = X0.shape[0]
    n = X0.shape[1]
    N = RD.shape[0]
    F = P[8]
    h2 = dt / 2
    h6 = dt / 6
    v1 = np.empty(n); v2 = np.empty(n); v3 = np.empty(n); v4 = np.empty(n)
    a1 = np.empty(n); a2 = np.empty(n); a3 = np.empty(n); a4 = np.empty(n)
    Xs = np.empty(n); Ws = np.empty(n)
    for b in range(B):
        X = X0[b].copy()
        W = W0[b].copy()
        for k in range(N):
            i = 2 * k
            rd = RD[k, b]
            _acc(X, W, R[i, b], rd, LIFT[i, b], U[i, b], v1, a1, P)
            for j in range(n):
                Xs[j] = X[j] + h2 * v1[j]
                Ws[j] = W[j] + h2 * a1[j]
            _acc(Xs, Ws, R[i + 1, b], rd, LIFT[i + 1, b], U[i + 1, b], v2, a2, P)
            for j in range(n):
                Xs[j] = X[j] + h2 * v2[j]
                Ws[j] = W[j] + h2 * a2[j]
            _acc(Xs, Ws, R[i + 1, b], rd, LIFT[i + 1, b], U[i + 1, b], v3, a3, P)
            for j in range(n):
                Xs[j] = X[j] + dt * v3[j]
                Ws[j] = W[j] + dt * a3[j]
            _acc(Xs, Ws, R[i + 2, b], rd, LIFT[i + 2, b], U[i + 2, b], v4, a4, P)
            for j in range(n):
                X[j] += h6 * (v1[j] + 2 * (v2[j] + v3[j]) + v4[j])
                W[j] += h6 * (a1[j] + 2 * (a2[j] + a3[j]) + a4[j])
            r2 = R[i + 2, b]
            for j in range(n):
                out[k + 1, b, j] = X[j]
                acc = W[j]
                for m in range(r2.shape[0]):
                    acc += F[j, m] * r2[m]
                out[k + 1, b, n + j] = acc


def _rowmul(y, M, out, add):
    """``out (+)= y @ M`` for a vector ``y`` and a matrix ``M``."""
    for j in range(M.shape[1]):
        acc = out[j] if add else 0.0
        for i in range(M.shape[0]):
            acc += y[i] * M[i, j]
        out[j] = acc


def _remainder(Y, r, rd, lift, u, P, LIN, V, out):
    """Gear forces less their linearisation, the lift and the actuator forces, into ``out``."""
    (Ax, Av, Us, Ut, Gs, Gt, Bs, Bt, F, Ar, Bu, c0, eL, s_eq, d_eq,
     A, V0, npoly, P0A, PaA, Vmin, cl, cqc, cqr, Ff, vf, L, ks, cs, kt, ct, donset) = P
    F0, Kq, Cq = LIN
    n = V.shape[0]
    g = s_eq.shape[0]
    ng = r.shape[0]
    for i in range(n):
        acc = Y[n + i]
        for j in range(ng):
            acc += F[i, j] * r[j]
        V[i] = acc
    for k in range(g):
        s, v, d, dd, f, ft = _gear(k, Y, V, r, rd, P)
        out[k] = f - (F0[k] + Kq[k] * (s - s_eq[k]) + Cq[k] * v)
        out[g + k] = ft - (F0[g + k] + Kq[g + k] * (d - d_eq[k]) + Cq[g + k] * dd)
    out[2 * g] = lift
    for j in range(out.shape[0] - 2 * g - 1):  # actuator forces, zero for a run without them
        out[2 * g + 1 + j] = u[j] if j < u.shape[0] else 0.0


def _run_etd(X0, W0, dt, R, RD, LIFT, U, out, P, M, LIN):
    E, E2, Q, f1, f2, f3, Ha, Hb, Hc = M
    B = X0.shape[0]
    n = X0.shape[1]
    m = 2 * n
    p = Q.shape[0]
    N = RD.shape[0]
    F = P[8]
    V = np.empty(n)
    Y = np.empty(m); Yn = np.empty(m); S = np.empty(m)
    F1 = np.empty(m); F2 = np.empty(m)
    Nu = np.empty(p); Na = np.empty(p); Nb = np.empty(p); Nc = np.empty(p); T = np.empty(p)
    sa = np.empty(m); sb = np.empty(m); sc = np.empty(m)
    for b in range(B):
        for j in range(n):
            Y[j] = X0[b, j]
            Y[n + j] = W0[b, j]
        for k in range(N):
            i = 2 * k
            rd = RD[k, b]
            _rowmul(R[i, b], Ha, F1, False)
            _rowmul(R[i + 1, b], Hb, F1, True)
            _rowmul(rd, Hc, F1, True)
            _rowmul(R[i + 1, b], Ha, F2, False)
            _rowmul(R[i + 2, b], Hb, F2, True)
            _rowmul(rd, Hc, F2, True)
            _remainder(Y, R[i, b], rd, LIFT[i, b], U[i, b], P, LIN, V, Nu)
            _rowmul(Y, E2, S, False)                 # S = Y E2 + F1
            for j in range(m):
                S[j] += F1[j]
            _rowmul(Nu, Q, sa, False)
            for j in range(m):
                sa[j] += S[j]                        # stage a
            _remainder(sa, R[i + 1, b], rd, LIFT[i + 1, b], U[i + 1, b], P, LIN, V, Na)
            _rowmul(Na, Q, sb, False)
            for j in range(m):
                sb[j] += S[j]                        # stage b
            _remainder(sb, R[i + 1, b], rd, LIFT[i + 1, b], U[i + 1, b], P, LIN, V, Nb)
            for j in range(p):
                T[j] = 2 * Nb[j] - Nu[j]
            _rowmul(T, Q, sc, False)
            _rowmul(sa, E2, sc, True)
            for j in range(m):
                sc[j] += F2[j]                       # stage c
            _remainder(sc, R[i + 2, b], rd, LIFT[i + 2, b], U[i + 2, b], P, LIN, V, Nc)
            _rowmul(Y, E, Yn, False)
            _rowmul(F1, E2, Yn, True)
            _rowmul(Nu, f1, Yn, True)
            for j in range(p):
                T[j] = 2 * (Na[j] + Nb[j])
            _rowmul(T, f2, Yn, True)
            _rowmul(Nc, f3, Yn, True)
            for j in range(m):
                Y[j] = Yn[j] + F2[j]
            r2 = R[i + 2, b]
            for j in range(n):
                out[k + 1, b, j] = Y[j]
                acc = Y[n + j]
                for q in range(r2.shape[0]):
                    acc += F[j, q] * r2[q]
                out[k + 1, b, n + j] = acc


if numba is not None:
    _gear = numba.njit(cache=True)(_gear)
    _acc = numba.njit(cache=True)(_acc)
    _run = numba.njit(cache=True)(_run)
    _rowmul = numba.njit(cache=True)(_rowmul)
    _remainder = numba.njit(cache=True)(_remainder)
    _run_etd = numba.njit(cache=True)(_run_etd)


def compiled(method="rk4"):
    """The numba-compiled kernel of ``method`` ("rk4" or "etdrk4"), or None without numba."""
    if numba is None:
        return None
    return _run_etd if method == "etdrk4" else _run
