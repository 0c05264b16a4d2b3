"""Compiled kernels of :func:`aircraft_ss.nonlinear.integrate` (optional: needs numba).

The same methods as the vectorised numpy path; :func:`aircraft_ss.nonlinear.integrate`
uses them when numba imports and falls back to numpy otherwise (same results
to rounding). RK4 runs one run at a time in scalar loops. ETDRK4 (the step
matrices of :class:`aircraft_ss.algorithms.expint.ETDRK4`) runs fused
(:func:`run_fused`): the step's chain of small products (a dozen
matrix-vector products of the state, the runway and the remainder) is
multiplied out beforehand into one product of the state with a (mz, 3 nw +
mz) matrix, which gives at once the gear kinematics of the first stage and
the linear parts of those of the later stages and of the new state, and a
few small products of the stages' remainders; the runway's share of every
step is computed before the steps in one product per chunk of steps, and
several runs go in lockstep. The closed loop of
:func:`aircraft_ss.nonlinear.closed_loop_run` uses the same kernel, its
actuator saturations as further remainder entries.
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


def _law(k, s, v, d, dd, G):
    """Strut and tyre force (N) of gear ``k`` at stroke ``s``, rate ``v``, tyre compression ``d``, rate ``dd``.

    ``G`` holds one row per parameter (:data:`GEAR_ROWS`), one column per gear.
    """
    vol = G[3, k] - G[2, k] * max(s, 0.0)
    if vol < G[7, k]:
        vol = G[7, k]
    f = G[5, k] * (G[3, k] / vol) ** G[4, k] - G[6, k]
    cq = G[9, k] if v > 0 else G[10, k]
    f += (G[8, k] + cq * abs(v)) * v + G[11, k] * math.tanh(v / G[12, k])
    over = min(s, 0.0) + max(s - G[13, k], 0.0)
    f += G[14, k] * over
    if over != 0.0:
        f += G[15, k] * v
    ft = 0.0
    if d > 0:
        w = min(max(d * G[18, k], 0.0), 1.0)
        ft = max(G[16, k] * d + G[17, k] * w * dd, 0.0)
    return f, ft


#: Rows of the gear-parameter array ``G`` of :func:`_law` and :func:`_run_fused`.
GEAR_ROWS = ("s_eq", "d_eq", "area", "gas_volume", "polytropic", "P0A", "PaA", "Vmin", "c_linear",
             "c_quad_compression", "c_quad_rebound", "friction", "friction_velocity", "stroke",
             "stop_stiffness", "stop_damping", "kt", "ct", "1/damping_onset",
             "F0_strut", "K_strut", "C_strut", "F0_tyre", "K_tyre", "C_tyre")


def _depart(w, G, CdF, fmax, out):
    """The state-dependent remainder: gear forces less their linearisation, then saturations.

    ``w`` holds the strokes, stroke rates, tyre compressions and their rates
    (``g`` each), then the actuator commands before the gear forces' share
    (``ns``); ``out[:2g]`` gets each strut's and tyre's departure from its
    linearisation (N), ``out[2g:2g + ns]`` ``clip(cmd) - cmd`` (N) of each
    command ``cmd = w[4g:] + out[:2g] @ CdF``.
    """
    g = G.shape[1]
    for k in range(g):
        s = w[k]
        v = w[g + k]
        d = w[2 * g + k]
        dd = w[3 * g + k]
        f, ft = _law(k, s, v, d, dd, G)
        out[k] = f - (G[19, k] + G[20, k] * (s - G[0, k]) + G[21, k] * v)
        out[g + k] = ft - (G[22, k] + G[23, k] * (d - G[1, k]) + G[24, k] * dd)
    for j in range(CdF.shape[1]):
        c = w[4 * g + j]
        for q in range(2 * g):
            c += out[q] * CdF[q, j]
        out[2 * g + j] = min(max(c, -fmax), fmax) - c


def _run_fused(Y0, A0, EX, MY, Mu, Ma, Mb, Mc, off, G, CdF, fmax, out, lanes=8):
    """ETDRK4 with its step fused into one product of the state and a few small ones.

    Per step ``k``, ``A0[k] + Y @ MY`` gives at once the projections (gear
    kinematics and commands) of the first stage and the linear parts of
    those of the three later stages and of the new state (``A0``: the
    runway's share, computed beforehand for all steps in one product); each
    stage's remainder then adds its share (``Mu``, ``Ma``, ``Mb``, ``Mc``)
    to the later ones. ``lanes`` runs go in lockstep (their gear laws
    overlap, the matrices are read once for all). ``Y0`` (B, mz) is
    overwritten with the last state; ``out[k + 1, b]`` gets the state of
    run ``b`` after step ``k`` (``k`` from 0 to ``len(A0) - 1``).
    """
    B = Y0.shape[0]
    mz = Y0.shape[1]
    N = A0.shape[0]
    ne = EX.shape[2]
    nw = off.shape[0]
    p = Mu.shape[0]
    nd = p - ne
    ncol = MY.shape[1]
    cy = 3 * nw                       # where the new state's columns start
    L = max(min(lanes, B), 1)
    acc = np.empty((L, ncol))
    y = np.empty((L, mz))
    w = np.empty(nw)
    Nu = np.zeros((L, p)); Na = np.zeros((L, p)); Nb = np.zeros((L, p)); Nc = np.zeros((L, p))
    for b0 in range(0, B, L):
        nl = min(L, B - b0)
        for l in range(nl):
            for j in range(mz):
                y[l, j] = Y0[b0 + l, j]
        for k in range(N):
            i = 2 * k
            for l in range(nl):
                b = b0 + l
                for j in range(ne):
                    Nu[l, nd + j] = EX[i, b, j]
                    Na[l, nd + j] = EX[i + 1, b, j]
                    Nb[l, nd + j] = EX[i + 1, b, j]
                    Nc[l, nd + j] = EX[i + 2, b, j]
                al = acc[l]
                for j in range(ncol):
                    al[j] = A0[k, b, j]
            for q in range(mz):
                for l in range(nl):
                    yq = y[l, q]
                    al = acc[l]
                    for j in range(ncol):
                        al[j] += yq * MY[q, j]
            for l in range(nl):              # stage u: the state itself
                al = acc[l]
                for j in range(nw):
                    w[j] = al[j] + off[j]
                _depart(w, G, CdF, fmax, Nu[l])
                for q in range(p):           # its share of stages a and c and of the new state
                    nq = Nu[l, q]
                    for j in range(nw, ncol):
                        al[j] += nq * Mu[q, j - nw]
            for l in range(nl):              # stage a (acc[nw:2nw] now holds it)
                al = acc[l]
                for j in range(nw):
                    w[j] = al[nw + j] + off[j]
                _depart(w, G, CdF, fmax, Na[l])
            for l in range(nl):              # stage b: stage a's base, Na's share for Nu's
                al = acc[l]
                for j in range(nw):
                    t = al[nw + j] + off[j]
                    for q in range(p):
                        t += (Na[l, q] - Nu[l, q]) * Mu[q, j]
                    w[j] = t
                _depart(w, G, CdF, fmax, Nb[l])
                for q in range(p):
                    nq = Na[l, q]
                    mq = Nb[l, q]
                    for j in range(ncol - cy):
                        al[cy + j] += nq * Ma[q, j] + mq * Mb[q, nw + j]
                    for j in range(nw):
                        al[2 * nw + j] += mq * Mb[q, j]
            for l in range(nl):              # stage c, then the new state
                al = acc[l]
                for j in range(nw):
                    w[j] = al[2 * nw + j] + off[j]
                _depart(w, G, CdF, fmax, Nc[l])
                for j in range(mz):
                    y[l, j] = al[cy + j]
                for q in range(p):
                    nq = Nc[l, q]
                    for j in range(mz):
                        y[l, j] += nq * Mc[q, j]
                for j in range(mz):
                    out[k + 1, b0 + l, j] = y[l, j]
        for l in range(nl):
            for j in range(mz):
                Y0[b0 + l, j] = y[l, j]


#: Steps whose runway share :func:`run_fused` computes in one product; runs it steps in lockstep.
CHUNK, LANES = 1024, 8


def run_fused(Y0, R, RD, EX, M, off, G, CdF, fmax, out, chunk=None, lanes=None):
    """ETDRK4 steps by :func:`_run_fused`, the runway's share of each chunk of steps in one product.

    ``M`` is :func:`fused_matrices`' tuple; ``R`` (2N + 1, B, ng), ``RD`` (N,
    B, ng) and ``EX`` (2N + 1, B, ne) as for the kernel of :func:`compiled`;
    ``out[0]`` must hold ``Y0``; ``out[1:]`` gets the states at the steps.
    """
    from ..algorithms.blasthreads import blas_threads

    MY, MS, Mu, Ma, Mb, Mc = M
    N = RD.shape[0]
    chunk = CHUNK if chunk is None else chunk
    lanes = LANES if lanes is None else lanes
    Y = np.array(Y0, dtype=float)
    with blas_threads(1):
        for k0 in range(0, N, chunk):
            k1 = min(k0 + chunk, N)
            i0 = 2 * k0
            S = np.concatenate([R[i0:2 * k1:2], R[i0 + 1:2 * k1:2], R[i0 + 2:2 * k1 + 1:2], RD[k0:k1]],
                               axis=-1)
            A0 = (S.reshape(-1, S.shape[-1]) @ MS).reshape(S.shape[:2] + (MS.shape[1],))
            _run_fused(Y, A0, np.ascontiguousarray(EX[i0:2 * k1 + 1]), MY, Mu, Ma, Mb, Mc, off, G,
                       CdF, fmax, out[k0:k1 + 1], lanes)
    return out


def fused_matrices(st, Pw, Pwr, Pwrd):
    """The matrices of :func:`_run_fused` from ETDRK4's step matrices and the projections.

    Parameters
    ----------
    st : aircraft_ss.algorithms.expint.ETDRK4
        Step matrices (transposed: row-vector states).
    Pw : ndarray, shape (mz, nw)
        Projections of the state (gear kinematics, commands).
    Pwr, Pwrd : ndarray, shape (ng, nw)
        The projections' runway-height and runway-rate parts.

    Returns
    -------
    MY, MS, Mu, Ma, Mb, Mc : ndarray
        The state's (mz, 3 nw + mz) and the inputs' (4 ng, 3 nw + mz)
        matrices, and each stage's remainder's: ``Mu`` (p, 2 nw + mz) to
        stages a, c and the new state, ``Ma`` (p, mz), ``Mb`` (p, nw + mz)
        to stage c and the new state, ``Mc`` (p, mz).
    """
    E, E2, Q, f1, f2, f3, Ha, Hb, Hc = (np.asarray(a, dtype=float) for a in (
        st.E, st.E2, st.Q, st.f1, st.f2, st.f3, st.Ha, st.Hb, st.Hc))
    E22 = E2 @ E2
    ng = Ha.shape[0]
    Z = np.zeros((ng, Pw.shape[1]))
    # columns: stage u, stage a (b: the same less Nu's share), stage c, new state
    MY = np.hstack([Pw, E2 @ Pw, E22 @ Pw, E])
    rows = [  # r_i, r_{i+1}, r_{i+2}, rd
        np.hstack([Pwr, Ha @ Pw, Ha @ E2 @ Pw, Ha @ E2]),
        np.hstack([Z, Hb @ Pw + Pwr, Hb @ E2 @ Pw + Ha @ Pw, Hb @ E2 + Ha]),
        np.hstack([Z, Z, Hb @ Pw + Pwr, Hb]),
        np.hstack([Pwrd, Hc @ Pw + Pwrd, Hc @ E2 @ Pw + Hc @ Pw + Pwrd, Hc @ E2 + Hc]),
    ]
    QP = Q @ Pw
    Mu = np.hstack([QP, Q @ E2 @ Pw - QP, f1])
    Ma = 2 * f2
    Mb = np.hstack([2 * QP, 2 * f2])
    return tuple(np.ascontiguousarray(a) for a in (MY, np.vstack(rows), Mu, Ma, Mb, f3))


if numba is not None:
    _gear = numba.njit(cache=True)(_gear)
    _acc = numba.njit(cache=True)(_acc)
    _run = numba.njit(cache=True)(_run)
    _law = numba.njit(cache=True)(_law)
    _depart = numba.njit(cache=True)(_depart)
    _run_fused = numba.njit(cache=True)(_run_fused)


def compiled(method="rk4"):
    """The numba-compiled kernel of ``method`` ("rk4" or "etdrk4"), or None without numba."""
    if numba is None:
        return None
    return run_fused if method == "etdrk4" else _run
