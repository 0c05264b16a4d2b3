"""Generic H2 and H-infinity norms and the standard-form Riccati solutions of output-feedback synthesis."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg

from .._checks import flag, positive
from ..results import Result

__all__ = ['GeneralizedPlant', 'RankConditionError', 'GammaNotReachedError', 'h2_norm', 'hinf_norm']


class RankConditionError(ValueError):
    """A standing assumption of the H2/H-infinity problem fails (the message names it)."""


class GammaNotReachedError(ValueError):
    """No stabilising controller reaches the requested H-infinity level gamma."""


# ---------------------------------------------------------------------------
# generalized plant


@dataclass(frozen=True, eq=False)
class GeneralizedPlant(Result):
    """A generalized plant ``P: [w; u] -> [z; y]`` with named channels.

    Attributes
    ----------
    system : control.StateSpace
        Inputs ``disturbances`` then ``controls``; outputs ``performance``
        then ``measurements``; named states.
    disturbances : tuple of str
        The exogenous inputs ``w`` (unit-intensity white noise for the H2
        problem, unit-energy signals for the H-infinity problem).
    controls : tuple of str
        The control inputs ``u`` (N for the active gear).
    performance : tuple of str
        The weighted performance outputs ``z`` (dimensionless).
    measurements : tuple of str
        The measured outputs ``y`` (SI), named as the plant outputs they are.
    plant : aircraft_ss.active.ActivePlant or None
        The active plant the generalized plant was built from (``None`` for a
        plant given as a bare ``StateSpace``).
    parameters : dict
        The construction's parameters (weights, speed, noise levels, ...), SI.
    """

    system: control.StateSpace
    disturbances: tuple[str, ...]
    controls: tuple[str, ...]
    performance: tuple[str, ...]
    measurements: tuple[str, ...]
    plant: object = None
    parameters: dict = field(default_factory=dict)

    @property
    def nmeas(self) -> int:
        """Number of measured outputs ``y`` (the controller's inputs).

        Returns
        -------
        int
        """
        return len(self.measurements)

    @property
    def ncon(self) -> int:
        """Number of control inputs ``u`` (the controller's outputs).

        Returns
        -------
        int
        """
        return len(self.controls)

    def partition(self) -> tuple[np.ndarray, ...]:
        """The blocks ``A, B1, B2, C1, C2, D11, D12, D21, D22`` of ``system``.

        Returns
        -------
        tuple of ndarray
            ``B1``, ``D11``, ``D21`` are the disturbance columns, ``B2``,
            ``D12``, ``D22`` the control columns; ``C1``, ``D11``, ``D12`` the
            performance rows, ``C2``, ``D21``, ``D22`` the measurement rows.
        """
        s = self.system
        nw, nz = len(self.disturbances), len(self.performance)
        A, B, C, D = (np.asarray(M, dtype=float) for M in (s.A, s.B, s.C, s.D))
        return (A, B[:, :nw], B[:, nw:], C[:nz], C[nz:],
                D[:nz, :nw], D[:nz, nw:], D[nz:, :nw], D[nz:, nw:])

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"generalized plant {self.system.name!r}: {self.system.nstates} states\n"
                f"  w ({len(self.disturbances)}) {', '.join(self.disturbances)}\n"
                f"  u ({self.ncon}) {', '.join(self.controls)}\n"
                f"  z ({len(self.performance)}) {', '.join(self.performance)}\n"
                f"  y ({self.nmeas}) {', '.join(self.measurements)}")

    def table(self) -> list[dict]:
        """One row per channel: its name and its part of the plant (w, u, z or y).

        Returns
        -------
        list of dict
        """
        return ([{"channel": c, "part": "w (disturbance)"} for c in self.disturbances]
                + [{"channel": c, "part": "u (control)"} for c in self.controls]
                + [{"channel": c, "part": "z (performance)"} for c in self.performance]
                + [{"channel": c, "part": "y (measurement)"} for c in self.measurements])


def as_generalized(P, nmeas, ncon) -> GeneralizedPlant:
    """A :class:`GeneralizedPlant` from one, or from a StateSpace with ``nmeas``, ``ncon``."""
    if isinstance(P, GeneralizedPlant):
        if nmeas is not None or ncon is not None:
            raise ValueError("nmeas, ncon: give them only with a bare StateSpace plant")
        return P
    if not isinstance(P, control.StateSpace):
        raise TypeError(f"P: expected a GeneralizedPlant or a control.StateSpace, "
                        f"got {type(P).__name__}")
    if not P.isctime():
        raise ValueError("P: only continuous-time plants are supported")
    for arg, v, total in (("nmeas", nmeas, P.noutputs), ("ncon", ncon, P.ninputs)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v < total:
            raise ValueError(f"{arg}: must be an integer from 1 to {total - 1} for this plant "
                             f"({P.ninputs} inputs, {P.noutputs} outputs), got {v!r}")
    ins, outs = list(P.input_labels), list(P.output_labels)
    return GeneralizedPlant(P, tuple(ins[:-ncon]), tuple(ins[-ncon:]), tuple(outs[:-nmeas]),
                            tuple(outs[-nmeas:]))


# ---------------------------------------------------------------------------
# norms


def abcd(sys):
    return tuple(np.asarray(M, dtype=float) for M in (sys.A, sys.B, sys.C, sys.D))


def h2_norm(sys: control.StateSpace) -> float:
    r"""H2 norm of a stable continuous-time system from its controllability Gramian.

    Parameters
    ----------
    sys : control.StateSpace
        A stable, strictly proper system (``D = 0``).

    Returns
    -------
    float
        :math:`\sqrt{\mathrm{tr}(C W_c C^T)}` with
        :math:`A W_c + W_c A^T + B B^T = 0` (``scipy.linalg.solve_continuous_lyapunov``),
        in the unit of output per sqrt(unit of input * s): the r.m.s. of the
        output (summed over the outputs) under unit-intensity white noise on
        every input.

    Raises
    ------
    ValueError
        If the system is unstable or has a nonzero ``D`` (infinite norm).

    Examples
    --------
    >>> import control
    >>> print(round(h2_norm(control.ss(-2.0, 1.0, 1.0, 0.0)), 6))   # 1/sqrt(2a), a = 2
    0.5
    """
    A, B, C, D = abcd(sys)
    if np.any(np.abs(D) > 0):
        raise ValueError("sys: D is not zero, the H2 norm is infinite")
    if A.size and np.linalg.eigvals(A).real.max() >= 0:
        raise ValueError("sys: unstable, the H2 norm is infinite")
    if not A.size:
        return 0.0
    T = balance(A)
    A, B, C = np.linalg.solve(T, A @ T), np.linalg.solve(T, B), C @ T
    W = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return float(math.sqrt(max(np.trace(C @ W @ C.T), 0.0)))


def balance(A) -> np.ndarray:
    """Diagonal similarity (powers of 2) that balances ``A`` (no permutation)."""
    if not A.size:
        return np.eye(0)
    return np.diag(scipy.linalg.matrix_balance(A, permute=False, separate=True)[1][0])


def _sigma_max(A, B, C, D, omega):
    n = A.shape[0]
    out = []
    for w in np.atleast_1d(omega):
        G = D + C @ np.linalg.solve(1j * w * np.eye(n) - A, B) if n else D
        out.append(np.linalg.norm(G, 2))
    return np.array(out)


def hinf_norm(sys: control.StateSpace, tol: float = 1e-6, return_frequency: bool = False):
    r"""H-infinity norm (peak gain over frequency) of a stable continuous-time system.

    Parameters
    ----------
    sys : control.StateSpace
        A stable system.
    tol : float, optional
        Relative accuracy of the result (-), > 0; default 1e-6.
    return_frequency : bool, optional
        Also return the frequency of the peak.

    Returns
    -------
    norm : float
        :math:`\sup_\omega \bar\sigma(G(j\omega))`, output unit per input unit.
    omega : float
        The frequency of the peak (rad/s; ``inf`` for a peak at infinite
        frequency), only with ``return_frequency``.

    Raises
    ------
    ValueError
        If the system is unstable or ``tol`` not > 0.

    Notes
    -----
    The level-set iteration of Boyd and Balakrishnan / Bruinsma and
    Steinbuch ("A fast algorithm to compute the H-infinity-norm of a
    transfer function matrix", Systems & Control Letters 14, 1990): for a
    lower bound :math:`\gamma` the Hamiltonian

    .. math::

        H = \begin{bmatrix} A - B R^{-1} D^T C & -\gamma B R^{-1} B^T \\
            \gamma C^T S^{-1} C & -A^T + C^T D R^{-1} B^T \end{bmatrix},\quad
        R = D^T D - \gamma^2 I,\; S = D D^T - \gamma^2 I,

    has an eigenvalue :math:`j\omega` exactly where :math:`\gamma` is a
    singular value of :math:`G(j\omega)`; the gain is evaluated at the
    midpoints of those frequencies and the bound raised until :math:`H` at
    :math:`(1 + 2\,tol)\gamma` has none. The state is balanced first.

    Examples
    --------
    >>> import control
    >>> g = control.tf([100.0], [1.0, 2.0, 100.0])     # zeta = 0.1: peak 1/(2 zeta sqrt(1-zeta^2))
    >>> print(round(hinf_norm(control.ss(g)), 5))
    5.02519
    """
    return_frequency = flag("return_frequency", return_frequency)
    tol = positive("tol", tol, "-")
    A, B, C, D = abcd(sys)
    n = A.shape[0]
    if n and np.linalg.eigvals(A).real.max() >= 0:
        raise ValueError("sys: unstable, the H-infinity norm is infinite")
    if n:
        T = balance(A)
        A, B, C = np.linalg.solve(T, A @ T), np.linalg.solve(T, B), C @ T
    best_w = math.inf
    lb = np.linalg.norm(D, 2) if D.size else 0.0
    if n:
        lam = np.linalg.eigvals(A)
        cand = [0.0] + [abs(z.imag) for z in lam] + [abs(z) for z in lam]
        g = _sigma_max(A, B, C, D, cand)
        if g.max() > lb:
            lb, best_w = float(g.max()), float(cand[int(np.argmax(g))])
    if lb == 0.0 or not n:
        return (lb, best_w) if return_frequency else lb
    for _ in range(200):
        gam = (1 + 2 * tol) * lb
        R = D.T @ D - gam ** 2 * np.eye(D.shape[1])
        S = D @ D.T - gam ** 2 * np.eye(D.shape[0])
        Ri = np.linalg.inv(R)
        H = np.block([[A - B @ Ri @ D.T @ C, -gam * B @ Ri @ B.T],
                      [gam * C.T @ np.linalg.solve(S, C), -A.T + C.T @ D @ Ri @ B.T]])
        ev = np.linalg.eigvals(H)
        scale = max(np.abs(ev).max(), 1.0)
        w = np.sort(np.abs(ev[(np.abs(ev.real) <= 1e-8 * scale) & (ev.imag >= 0)].imag))
        if w.size == 0:
            break
        if w.size == 1:
            mids = w
        else:
            mids = np.sqrt(np.maximum(w[:-1] * w[1:], 0.0)) + (w[:-1] * w[1:] <= 0) * w[1:] / 2
        g = _sigma_max(A, B, C, D, mids)
        if g.max() <= lb:
            break
        lb, best_w = float(g.max()), float(mids[int(np.argmax(g))])
    return (lb, best_w) if return_frequency else lb


# ---------------------------------------------------------------------------
# the standard problem: checks, normalisation, Riccati equations


@dataclass(frozen=True)
class StandardForm:
    """The plant in synthesis coordinates: balanced state, ``D12' D12 = I``, ``D21 D21' = I``."""

    A: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    C1: np.ndarray
    C2: np.ndarray
    D12: np.ndarray
    D21: np.ndarray
    D22: np.ndarray
    T: np.ndarray        # x = T x_s
    Su: np.ndarray       # u = Su u_s
    Sy: np.ndarray       # y_s = Sy y


def _inv_sqrt(M):
    lam, V = np.linalg.eigh((M + M.T) / 2)
    return V @ np.diag(lam ** -0.5) @ V.T


def _rank_deficient(M, tol=1e-10):
    s = np.linalg.svd(M, compute_uv=False) if M.size else np.zeros(0)
    return int(np.sum(s > tol * max(s.max(initial=0.0), 1e-300))) < min(M.shape)


def _pbh(A, M, lam, right, tol=1e-9):
    """True if [A - lam I, M] (right=False) or [A - lam I; M] (right=True) loses rank."""
    n = A.shape[0]
    Z = A - lam * np.eye(n)
    Z = np.vstack([Z, M]) if right else np.hstack([Z, M])
    s = np.linalg.svd(Z, compute_uv=False)
    return bool(s[n - 1] <= tol * max(s[0], 1e-300))


def standard_form(G: GeneralizedPlant) -> StandardForm:
    """Check the standing assumptions (naming the one that fails) and normalise."""
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    scale = max(np.abs(G.system.D).max(initial=0.0), 1e-300)
    if np.any(np.abs(D11) > 1e-12 * scale):
        i, j = np.unravel_index(np.argmax(np.abs(D11)), D11.shape)
        raise RankConditionError(
            f"D11 != 0: performance output {G.performance[i]!r} depends directly on "
            f"disturbance {G.disturbances[j]!r}; this solver needs D11 = 0 (make the "
            "performance path strictly proper, e.g. weight a filtered signal)")
    if _rank_deficient(D12) or D12.shape[0] < D12.shape[1]:
        weak = [G.controls[k] for k in np.flatnonzero(np.linalg.norm(D12, axis=0) == 0)]
        raise RankConditionError(
            "rank condition on D12 (performance from controls) fails: D12 must have full "
            f"column rank {G.ncon}; " + (f"control(s) {', '.join(weak)} reach no performance "
                                         "output directly; " if weak else "")
            + "add a weight on the actuator forces (performance 'force')")
    if _rank_deficient(D21) or D21.shape[1] < D21.shape[0]:
        quiet = [G.measurements[k] for k in np.flatnonzero(np.linalg.norm(D21, axis=1) == 0)]
        raise RankConditionError(
            "rank condition on D21 (measurements from disturbances) fails: D21 must have "
            f"full row rank {G.nmeas}; " + (f"measurement(s) {', '.join(quiet)} carry no "
                                            "noise; " if quiet else "")
            + "give every sensor a noise input")
    T = balance(A)
    A = np.linalg.solve(T, A @ T)
    B1, B2 = np.linalg.solve(T, B1), np.linalg.solve(T, B2)
    C1, C2 = C1 @ T, C2 @ T
    Su = _inv_sqrt(D12.T @ D12)
    Sy = _inv_sqrt(D21 @ D21.T)
    B2, D12 = B2 @ Su, D12 @ Su
    C2, D21, D22 = Sy @ C2, Sy @ D21, Sy @ D22 @ Su
    lam = np.linalg.eigvals(A)
    big = max(np.abs(lam).max(initial=0.0), 1.0)
    for z in lam[lam.real >= -1e-9 * big]:
        if _pbh(A, B2, z, right=False):
            raise RankConditionError(f"(A, B2) is not stabilisable: the mode at {z:.4g} rad/s "
                                     f"is not reached from the controls {', '.join(G.controls)}")
        if _pbh(A, C2, z, right=True):
            raise RankConditionError(f"(C2, A) is not detectable: the mode at {z:.4g} rad/s "
                                     f"is not seen by the measurements")
    At = A - B2 @ D12.T @ C1
    Ct = C1 - D12 @ (D12.T @ C1)
    for z in np.linalg.eigvals(At):
        if abs(z.real) <= 1e-9 * big and _pbh(At, Ct, z, right=True):
            raise RankConditionError(
                "rank condition on [A - jwI, B2; C1, D12] fails at w = "
                f"{abs(z.imag):.4g} rad/s: the control-to-performance channel has an invariant "
                "zero on the imaginary axis")
    Ah = A - B1 @ D21.T @ C2
    Bh = B1 - (B1 @ D21.T) @ D21
    for z in np.linalg.eigvals(Ah):
        if abs(z.real) <= 1e-9 * big and _pbh(Ah, Bh, z, right=False):
            raise RankConditionError(
                "rank condition on [A - jwI, B1; C2, D21] fails at w = "
                f"{abs(z.imag):.4g} rad/s: the disturbance-to-measurement channel has an "
                "invariant zero on the imaginary axis")
    return StandardForm(A, B1, B2, C1, C2, D12, D21, D22, T, Su, Sy)


def care(A, B, Q, R, S):
    """Stabilising solution of A'X + XA - (XB + S) R^-1 (B'X + S') + Q = 0, or None."""
    try:
        X = scipy.linalg.solve_continuous_are(A, B, Q, R, s=S)
    except (np.linalg.LinAlgError, ValueError):
        return None
    if not np.all(np.isfinite(X)):
        return None
    X = (X + X.T) / 2
    K = np.linalg.solve(R, B.T @ X + S.T)
    lam = np.linalg.eigvals(A - B @ K)
    if lam.real.max() >= -1e-9 * max(np.abs(lam).max(), 1.0):
        return None
    res = A.T @ X + X @ A - (X @ B + S) @ K + Q
    ref = max(np.linalg.norm(A.T @ X, 1), np.linalg.norm(Q, 1), np.linalg.norm(X @ B @ K, 1),
              1e-300)
    if np.linalg.norm(res, 1) > 1e-4 * ref:          # a sanity check: garbage is O(1)
        return None
    return X


def hinf_riccati(s: StandardForm, gamma: float):
    """(X, Y, None) if gamma is feasible, else (None, None, reason)."""
    nw, nz = s.B1.shape[1], s.C1.shape[0]
    nu, ny = s.B2.shape[1], s.C2.shape[0]
    R = np.diag(np.r_[-gamma ** 2 * np.ones(nw), np.ones(nu)])
    X = care(s.A, np.hstack([s.B1, s.B2]), s.C1.T @ s.C1, R,
              np.hstack([np.zeros((s.A.shape[0], nw)), s.C1.T @ s.D12]))
    if X is None:
        return None, None, "the X Riccati equation has no stabilising solution"
    Rt = np.diag(np.r_[-gamma ** 2 * np.ones(nz), np.ones(ny)])
    Y = care(s.A.T, np.hstack([s.C1.T, s.C2.T]), s.B1 @ s.B1.T, Rt,
              np.hstack([np.zeros((s.A.shape[0], nz)), s.B1 @ s.D21.T]))
    if Y is None:
        return None, None, "the Y Riccati equation has no stabilising solution"
    for M, label in ((X, "X"), (Y, "Y")):
        ev = np.linalg.eigvalsh(M)
        if ev.min() < -1e-8 * max(np.abs(ev).max(), 1e-300):
            return None, None, f"{label} is not positive semidefinite (min eigenvalue {ev.min():.3g})"
    rho = np.abs(np.linalg.eigvals(X @ Y)).max()
    if rho >= gamma ** 2 * (1 - 1e-9):
        return None, None, f"rho(XY) = {rho:.6g} >= gamma^2 = {gamma ** 2:.6g}"
    return X, Y, None


def central_controller(s: StandardForm, gamma, X, Y):
    """The central controller at ``gamma`` (synthesis coordinates)."""
    g2 = gamma ** -2
    n = s.A.shape[0]
    F = -(s.B2.T @ X + s.D12.T @ s.C1)
    L = -(Y @ s.C2.T + s.B1 @ s.D21.T)
    ZL = np.linalg.solve(np.eye(n) - g2 * Y @ X, L)
    Ak = s.A + g2 * s.B1 @ s.B1.T @ X + s.B2 @ F + ZL @ (s.C2 + g2 * s.D21 @ s.B1.T @ X)
    return Ak, -ZL, F


def bisect_gamma(s: StandardForm, tol: float, gamma_max: float) -> tuple[float, float]:
    """(last infeasible, first feasible) gamma, ``hi / lo - 1 <= tol``."""
    feasible = lambda g: hinf_riccati(s, g)[2] is None          # noqa: E731
    hi = min(1.0, gamma_max)
    while not feasible(hi):
        if hi >= gamma_max:
            raise GammaNotReachedError(f"no stabilising controller reaches gamma <= "
                                       f"gamma_max={gamma_max:g}: {hinf_riccati(s, gamma_max)[2]}")
        hi = min(4.0 * hi, gamma_max)
    lo = hi / 4.0
    while feasible(lo):
        hi, lo = lo, lo / 4.0
        if lo < 1e-12:
            return 0.0, hi
    while hi / lo - 1 > tol:
        mid = math.sqrt(lo * hi)
        if not lo < mid < hi:            # the bracket is two neighbouring floats
            warnings.warn(f"gamma bisection: tol={tol:g} is below the float resolution at "
                          f"gamma = {hi:.17g}; stopped at a bracket of {hi / lo - 1:.1e}",
                          RuntimeWarning, stacklevel=3)
            break
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    return lo, hi
