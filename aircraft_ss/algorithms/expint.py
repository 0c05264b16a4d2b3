"""Exponential time differencing: the fourth-order ETDRK4 with the linear part exact.

Internal to :mod:`aircraft_ss.nonlinear` and :mod:`aircraft_ss.nonlinear.closedloop`.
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

import math

import numpy as np
import scipy.linalg

from .blasthreads import blas_threads

__all__ = ["phi_functions", "jacobians", "ETDRK4", "Waveform", "foh_step"]


def phi_functions(L, h, kmax=3):
    """The functions ``phi_0`` to ``phi_kmax`` of ``h L`` from one exponential of an augmented matrix.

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
        for k, v in mats.items():
            setattr(self, k, np.ascontiguousarray(np.swapaxes(v, -1, -2)))

    @staticmethod
    def mul(Y, M):
        """``Y @ M`` row by row (``M`` transposed, stacked or not).

        Parameters
        ----------
        Y : ndarray, shape (B, m)
            One row per run.
        M : ndarray, shape (m, p) or (B, m, p)
            One matrix for every run, or one per run.

        Returns
        -------
        ndarray, shape (B, p)
        """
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
        with blas_threads(1):   # small products: threads only wait for each other
            return self._run(remainder, Y0, R, RD, N)

    def _run(self, remainder, Y0, R, RD, N):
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


def _mm(A, M):
    """``A @ M`` for a stack ``A`` (..., p) and a matrix ``M`` (p, q), as one 2-D product (speed)."""
    return (A.reshape(-1, A.shape[-1]) @ M).reshape(A.shape[:-1] + M.shape[-1:])


def _lagrange_monomials(nodes):
    """Coefficients ``a[j, p]`` of the Lagrange basis ``l_j(s) = sum_p a[j, p] s^p`` on ``nodes``."""
    V = np.vander(np.asarray(nodes, dtype=float), increasing=True)  # V[i, p] = nodes[i]^p
    return np.linalg.inv(V).T  # l_j(nodes[i]) = delta_ij


class Waveform:
    """Exponential waveform relaxation: the split of :class:`ETDRK4`, the remainder iterated.

    Over a window of steps the remainder ``n`` is taken from the previous
    sweep at every half step of the window and interpolated, over each step,
    by the cubic through the half steps ``-1/2, 0, 1/2, 1`` (each with that
    step's runway rate, as ETDRK4's stages);
    the linear part and the runway forcing are integrated exactly, as in
    :class:`ETDRK4`. The states this gives (at the steps, and from them at
    the half steps) update ``n``, until a sweep changes no state by more
    than ``tol`` of its largest value: the result is then the fixed point of
    an implicit fourth-order exponential quadrature. Each sweep is a
    handful of vectorised operations over every step of the window (the
    linear recursion runs mode by mode through :func:`scipy.signal.lfilter`),
    so an integrator bound by the interpreter's per-step cost gains about
    the window length. A window whose sweeps stop contracting (the
    remainder as stiff as the plant: a touchdown, a stop engaging) is
    halved, and the smallest are stepped by :class:`ETDRK4`; ``fallbacks``
    counts those stretches (a tyre leaving the ground in a taxi run
    converges). After a stretch the windows start at the smallest length
    and double with each that converges, and each stretch that
    follows another without a converged window between is twice as long
    (up to ``window``), so that where windows keep failing (an actuator
    saturating again and again) the failed sweeps cost a shrinking share.

    Parameters
    ----------
    J, Jr, Jd, dt, BN
        As for :class:`ETDRK4`, one parameter set (``J`` of shape (m, m)).
    window : int, optional
        Steps per window (>= 2); default 2000.
    tol : float, optional
        Convergence of the sweeps (relative to each state's largest value in
        the window, or to 1e-6 of the largest of all); default 3e-7, below
        the method's own error (it and ETDRK4 differ by about 4e-6 of the
        states at 1 ms on a rough runway).
    max_sweeps : int, optional
        Sweeps before a window is halved; default 30.
    smallest : int, optional
        A window that does not converge is halved down to this many steps,
        and then stepped by ETDRK4; default 64.
    """

    #: interpolation nodes of the remainder over a step, in steps: centred, and at the run's start
    NODES = {"centre": (-0.5, 0.0, 0.5, 1.0), "first": (0.0, 0.5, 1.0, 1.5)}

    def __init__(self, J, Jr, Jd, dt, BN=None, window=2000, tol=3e-7, max_sweeps=30, smallest=64):
        J, Jr, Jd = (np.asarray(a, dtype=float) for a in (J, Jr, Jd))
        if J.ndim == 3:
            if J.shape[0] != 1:
                raise ValueError("the waveform method runs one parameter set")
            J, Jr, Jd = J[0], Jr[0], Jd[0]
        BN = np.eye(J.shape[0]) if BN is None else np.asarray(BN, dtype=float)
        if window < 2:
            raise ValueError(f"window must be at least 2 steps, got {window!r}")
        self.etd = ETDRK4(J, Jr, Jd, dt, BN)
        h = float(dt)
        full, half = phi_functions(J, h, kmax=4), phi_functions(J, h / 2, kmax=4)
        # over the step: int_0^h e^{J (h - s)} (s/h)^p ds = h p! phi_{p+1}(h J); over its first
        # half, with s = (h/2) u: (h/2) 2^-p p! phi_{p+1}(h J / 2)
        mono_full = [h * math.factorial(p) * full[p + 1] @ BN for p in range(4)]
        mono_half = [h / 2 * 0.5 ** p * math.factorial(p) * half[p + 1] @ BN for p in range(4)]
        self.weights = {}  # per stencil: (offset in half steps, weights over the step | its first half)
        for name, nodes in self.NODES.items():
            a = _lagrange_monomials(nodes)
            self.weights[name] = [
                (int(round(2 * c)), np.ascontiguousarray(np.hstack([
                    sum(a[j, p] * mono[p] for p in range(4)).T for mono in (mono_full, mono_half)])))
                for j, c in enumerate(nodes)]
        d, P = np.linalg.eig(self.etd.E)  # rows: y_{k+1} = y_k E (E stored transposed)
        # a real E has its complex modes in conjugate pairs: filter one of each, count it twice
        keep = d.imag >= 0
        self.modes, self.P = d[keep], P[:, keep]
        self.Pinv = np.linalg.inv(P)[keep] * np.where(d[keep].imag > 0, 2.0, 1.0)[:, None]
        self.window, self.tol, self.max_sweeps = int(window), float(tol), int(max_sweeps)
        self.smallest = max(int(smallest), 2)
        self.fallbacks = 0

    def _linear(self, y0, G):
        """States ``y_1 .. y_W`` of ``y_{k+1} = y_k E + G_k`` from ``y0`` (B, m); ``G`` (W, B, m)."""
        import scipy.signal

        H = _mm(G, self.P)
        Z0 = y0 @ self.P
        out = np.empty(H.shape, dtype=complex)
        for j, d in enumerate(self.modes):
            out[..., j] = scipy.signal.lfilter([1.0], [1.0, -d], H[..., j], axis=0,
                                               zi=(d * Z0[:, j])[None])[0]
        return _mm(out, self.Pinv).real

    def _nodes(self, remainder, Yh, yprev, k0, N, consistent=True):
        """``n`` at the four interpolation nodes of every step of a window, (W, 4, B, p).

        ``Yh`` holds the states at the window's half steps ``0 .. 2W``;
        ``yprev`` the state at the half step before (None at the run's start,
        or after a window stepped by ETDRK4: the first step then looks
        forward). Every node of step ``k`` takes that step's runway rate, as
        ETDRK4's stages do: the remainder can depend on it (a tyre within its
        damping onset), and a rate jumping inside one cubic would cost the
        order. With ``consistent=False`` every half step takes its own step's
        rate instead (half the evaluations: the sweeps far from convergence).
        """
        W = (Yh.shape[0] - 1) // 2
        ext = np.concatenate([(Yh[0] if yprev is None else yprev)[None], Yh])  # ext[j + 1] = y_{j/2}
        k = np.arange(W)
        J = 2 * k[:, None] + np.array([c for c, _ in self.weights["centre"]])[None]
        if yprev is None:
            J[0] = [c for c, _ in self.weights["first"]]
        if not consistent:
            j = np.arange(-1, 2 * W + 1) + 2 * k0
            n = remainder(ext, np.maximum(j, 0), np.clip(j // 2, 0, N - 1))
            return n[J + 1]
        S = ext[J + 1]
        n = remainder(S.reshape((-1,) + S.shape[2:]), (2 * k0 + J).ravel(),
                      np.repeat(k0 + k, J.shape[1]))
        return n.reshape(J.shape + n.shape[1:])

    def _quadrature(self, nodes, forward):
        """The remainder's integrals over every step and over its first half, (W, B, 2m)."""
        G = 0.0
        for c, (_, Wc) in enumerate(self.weights["centre"]):
            G = G + _mm(nodes[:, c], Wc)
        if forward:  # the first step's nodes look forward
            G[0] = sum(_mm(nodes[0, c], Wc) for c, (_, Wc) in enumerate(self.weights["first"]))
        return G

    def run(self, remainder, Y0, R, RD, N):
        """As :meth:`ETDRK4.run`; ``remainder`` also takes integer arrays ``i, k`` (many steps at once).

        Parameters
        ----------
        remainder : callable
            ``remainder(Y, i, k)`` -> (..., B, p), with ``i``, ``k`` integers or arrays.
        Y0 : ndarray, shape (B, m)
            Initial states.
        R : ndarray, shape (2N + 1, B, ng)
            Runway heights (m) at the half steps.
        RD : ndarray, shape (N, B, ng)
            Runway rates (m/s) over each step.
        N : int
            Number of steps.

        Returns
        -------
        ndarray, shape (N + 1, B, m)
            The states at every step.
        """
        with blas_threads(1):   # small products: threads only wait for each other
            return self._run(remainder, Y0, R, RD, N)

    def _run(self, remainder, Y0, R, RD, N):
        etd = self.etd
        gd = _mm(RD, etd.Hc)  # the runway forcing of every step and half step, exact (as in ETDRK4)
        F1 = _mm(R[:-1:2], etd.Ha) + _mm(R[1::2], etd.Hb) + gd
        Fr = _mm(F1, etd.E2) + _mm(R[1::2], etd.Ha) + _mm(R[2::2], etd.Hb) + gd

        def shifted(k0):
            return lambda Y, i, k: remainder(Y, i + 2 * k0, k + k0)

        m = Y0.shape[-1]
        out = np.empty((N + 1,) + Y0.shape)
        out[0] = Y0
        yprev = nlast = None
        k0, W = 0, self.window
        streak = 0   # windows stepped by ETDRK4 in a row: each such stretch twice the last, up to a window
        while k0 < N:
            W = min(W, N - k0)
            y0 = out[k0]
            converged = False
            if W >= 2 or yprev is not None:  # a forward first step needs two steps
                Yh = np.broadcast_to(y0, (2 * W + 1,) + y0.shape).copy()  # first guess: the state held
                consistent = False  # until the sweeps are within 1e-4: then each step its own rate
                if nlast is None:
                    nodes = self._nodes(remainder, Yh, yprev, k0, N, consistent)
                else:  # the remainder held from the end of the window before
                    nodes = np.broadcast_to(nlast, (W, 4) + nlast.shape)
                last = np.inf
                for sweep in range(self.max_sweeps):
                    Q = self._quadrature(nodes, yprev is None)
                    Y = np.concatenate([y0[None], self._linear(y0, Fr[k0:k0 + W] + Q[..., :m])])
                    mid = _mm(Y[:-1], etd.E2) + F1[k0:k0 + W] + Q[..., m:]
                    new = np.empty_like(Yh)
                    new[::2], new[1::2] = Y, mid
                    change = np.abs(new - Yh).max(axis=(0, 1))
                    size = np.abs(new).max(axis=(0, 1))
                    # states below 1e-6 of the largest count against that (a motion the run hardly excites)
                    rel = float((change / np.maximum(size, 1e-6 * size.max() + 1e-300)).max())
                    Yh = new
                    if rel <= self.tol and consistent:
                        converged = True
                        break
                    consistent = consistent or rel <= 1e-4
                    nodes = self._nodes(remainder, Yh, yprev, k0, N, consistent)
                    if sweep >= 3 and rel > 0.7 * last:  # stopped contracting
                        break
                    last = rel
            if converged:
                out[k0 + 1:k0 + W + 1] = Yh[2::2]
                yprev, nlast = Yh[-2], nodes[-1, -1]
                k0 += W
                streak = 0
                W = min(2 * W, self.window)   # grow back: a stubborn stretch (saturation) may be over
                continue
            if W > self.smallest:  # try the first half alone
                W = max(W // 2, self.smallest)
                continue
            # a short window that will not converge: ETDRK4 steps it, and, where windows keep
            # failing (an actuator that saturates again and again), a stretch twice as long each
            # time, so that the failed sweeps cost a shrinking share of the run
            W = min(self.smallest << min(streak, 30), self.window, N - k0)
            self.fallbacks += 1
            streak += 1
            out[k0 + 1:k0 + W + 1] = etd.run(shifted(k0), y0, R[2 * k0:2 * (k0 + W) + 1],
                                             RD[k0:k0 + W], W)[1:]
            yprev = nlast = None  # no half step before the next window: its first step looks forward
            k0 += W
            W = self.smallest                 # then short windows, doubling as they converge
        return out


# |lam h| below which phi_1, phi_2 are evaluated from their Taylor series
# (the direct formula for phi_2 loses about 2 eps / |lam h| relative).
_SERIES_RADIUS = 0.5
_SERIES_TERMS = 18          # 0.5**18 / 20! < 1e-23: far below eps


def _phi12(x):
    """phi_1(x) = (e^x - 1)/x and phi_2(x) = (e^x - 1 - x)/x^2, complex x.

    Taylor series ``phi_k(x) = sum_j x^j / (j + k)!`` for ``|x| < 0.5``
    (includes the limit ``x = 0``: 1 and 1/2), closed forms with ``expm1``
    elsewhere; relative error a few eps everywhere.
    """
    x = np.asarray(x, dtype=complex)
    p1 = np.empty_like(x)
    p2 = np.empty_like(x)
    small = np.abs(x) < _SERIES_RADIUS
    xl = x[~small]
    em1 = np.expm1(xl)
    p1[~small] = em1 / xl
    p2[~small] = (em1 - xl) / xl**2
    xs = x[small]
    s1 = np.zeros_like(xs)
    s2 = np.zeros_like(xs)
    for j in range(_SERIES_TERMS, -1, -1):
        s1 = s1 * xs + 1.0 / math.factorial(j + 1)
        s2 = s2 * xs + 1.0 / math.factorial(j + 2)
    p1[small] = s1
    p2[small] = s2
    return p1, p2


def foh_step(lam, h):
    r"""Exact first-order-hold step of first-order modes ``z' = lam z + v``.

    With ``v`` linear between samples ``h`` apart,
    ``z[k+1] = a z[k] + beta0 v[k] + beta1 v[k+1]`` exactly.

    Parameters
    ----------
    lam : complex or array_like of complex
        Eigenvalues of the modes (1/s).
    h : float
        Time step (s).

    Returns
    -------
    a, beta0, beta1 : ndarray of complex
        ``a = e^{lam h}`` (dimensionless), ``beta0 = h (phi_1 - phi_2)`` and
        ``beta1 = h phi_2`` (s), each of the shape of ``lam``.

    Notes
    -----
    The functions :math:`\varphi_1(x) = (e^x - 1)/x` and
    :math:`\varphi_2(x) = (e^x - 1 - x)/x^2` at :math:`x = \lambda h`, from
    their Taylor series for :math:`|x| < 0.5` (the closed forms lose about
    :math:`2\epsilon/|x|` there, and are 0/0 at :math:`x = 0`), so the step
    is accurate to a few eps for every ``lam`` including 0.

    Examples
    --------
    >>> a, b0, b1 = foh_step(0.0, 0.1)         # an integrator: z += h (v0 + v1) / 2
    >>> complex(a).real, complex(b0).real, complex(b1).real
    (1.0, 0.05, 0.05)
    """
    x = np.asarray(lam, dtype=complex) * h
    phi1, phi2 = _phi12(x)
    return np.exp(x), h * (phi1 - phi2), h * phi2
