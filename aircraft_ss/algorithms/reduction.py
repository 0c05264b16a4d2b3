"""Model reduction without slycot: balanced truncation and modal truncation.

- :func:`balanced_truncation` -- the square-root method on the Gramians
  from :func:`scipy.linalg.solve_continuous_lyapunov`, with the Hankel
  singular values and the a-priori H-infinity error bound;
- :func:`modal_truncation` -- keep chosen modes of the real modal form.

Both keep the input and output names of the system they reduce.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg

from ..results import Result
from .fastresponse import ModalForm

__all__ = ["ReducedSystem", "Residualised", "balanced_truncation", "modal_truncation", "modal_residualisation",
           "residualisation_errors"]


@dataclass(frozen=True, eq=False)
class ReducedSystem:
    """A reduced model and what it is known to lose.

    Attributes
    ----------
    system : control.StateSpace
        The reduced system; inputs and outputs named as the original's.
    hsv : ndarray
        Hankel singular values of the original (units of the system's
        gain), descending; empty for a modal truncation.
    error_bound : float
        A-priori bound on ``||G - G_r||_inf``, ``2 * sum(hsv[order:])``
        (NaN for a modal truncation, which has none).
    """

    system: control.StateSpace
    hsv: np.ndarray
    error_bound: float


def _check_sys(sys, stable=True):
    if not isinstance(sys, control.StateSpace) or not sys.isctime(strict=True):
        raise ValueError("sys: expected a continuous-time control.StateSpace, got "
                         f"{type(sys).__name__}")
    A = np.asarray(sys.A, dtype=float)
    lam = np.linalg.eigvals(A)
    if stable and lam.size and not np.all(lam.real < 0):
        worst = lam[np.argmax(lam.real)]
        raise ValueError(f"sys: must be asymptotically stable; pole {worst:.4g} rad/s has "
                         "Re >= 0")
    return A, np.asarray(sys.B, float), np.asarray(sys.C, float), np.asarray(sys.D, float)


def _chol_psd(W):
    """A factor L with W = L L^T for a symmetric positive semi-definite W."""
    W = (W + W.T) / 2
    s, U = np.linalg.eigh(W)
    return U * np.sqrt(np.clip(s, 0.0, None))


def _split_unstable(A, B, C):
    """``x = [xs; xu]`` decoupled: (As, Bs, Cs), (Au, Bu, Cu) with As stable."""
    T, Z, ns = scipy.linalg.schur(A, output="real", sort="lhp")
    Bz, Cz = Z.T @ B, C @ Z
    A11, A12, A22 = T[:ns, :ns], T[:ns, ns:], T[ns:, ns:]
    X = scipy.linalg.solve_sylvester(A11, -A22, -A12)      # A11 X - X A22 + A12 = 0
    Bs = Bz[:ns] - X @ Bz[ns:]
    Cu = Cz[:, ns:] + Cz[:, :ns] @ X
    return (A11, Bs, Cz[:, :ns]), (A22, Bz[ns:], Cu)


def balanced_truncation(sys: control.StateSpace, order: int | None = None, *,
                        tol: float | None = None, unstable: str = "raise",
                        name: str | None = None) -> ReducedSystem:
    r"""Balanced truncation by the square-root method, no slycot needed.

    Parameters
    ----------
    sys : control.StateSpace
        A stable continuous-time system (any units).
    order : int, optional
        Number of states kept, ``1 <= order <= nstates``.
    tol : float, optional
        Instead of `order`: keep the smallest order whose a-priori error
        bound ``2 sum(truncated hsv)`` is at most `tol` (units of the
        system's gain).
    unstable : {"raise", "keep"}, optional
        For a system with poles in the closed right half-plane (an LQG
        controller often has some): ``"raise"`` (default) refuses it,
        ``"keep"`` keeps those modes exactly and reduces the stable part
        (additive decomposition by an ordered real Schur form and a
        Sylvester equation); `order` then counts all kept states and the
        Hankel singular values and bound are those of the stable part.
    name : str, optional
        Name of the reduced system (default ``"<sys.name>_bt<order>"``).

    Returns
    -------
    ReducedSystem
        The reduced system (states ``"bt0"``, ``"bt1"``, ..., the balanced
        coordinates), the Hankel singular values and the error bound.

    Raises
    ------
    ValueError
        If `sys` is not stable, both or neither of `order` and `tol` are
        given, or `order` is out of range.

    Notes
    -----
    ``A`` is first balanced by a diagonal similarity of powers of two
    (:func:`scipy.linalg.matrix_balance`), which leaves the Hankel singular
    values unchanged and makes the Lyapunov solutions accurate. Gramians from
    ``A Wc + Wc A' + B B' = 0`` and ``A' Wo + Wo A + C' C = 0``
    (SciPy's Bartels-Stewart solver), factored ``Wc = R R'``, ``Wo = L L'``
    (symmetric eigen-factors, robust to the semi-definite Gramians of an
    uncontrollable mode), ``L' R = U S V'`` (SVD, ``S`` the Hankel singular
    values ``sigma_i``) and the projections ``T = R V_r S_r^{-1/2}``,
    ``T_l = S_r^{-1/2} U_r' L'``; ``A_r = T_l A T``, ``B_r = T_l B``,
    ``C_r = C T``, ``D_r = D``. The result is stable and
    ``||G - G_r||_inf <= 2 sum_{i > r} sigma_i`` (the a-priori bound of balanced truncation).

    Examples
    --------
    >>> import control
    >>> g = control.ss(control.tf([1.0], [1.0, 3.0, 2.0]))  # 1/((s+1)(s+2))
    >>> red = balanced_truncation(g, 1)
    >>> red.system.nstates, bool(red.error_bound < 0.1)
    (1, True)
    """
    if unstable not in ("raise", "keep"):
        raise ValueError(f"unstable: must be 'raise' or 'keep', got {unstable!r}")
    A0, B0, C0, D = _check_sys(sys, stable=unstable == "raise")
    if unstable == "keep" and np.any(np.linalg.eigvals(A0).real >= 0):
        (A0, B0, C0), (Au, Bu, Cu) = _split_unstable(A0, B0, C0)
        nu = Au.shape[0]
        if order is not None and (isinstance(order, bool) or not isinstance(order, (int, np.integer))
                                  or not nu < order <= nu + A0.shape[0]):
            raise ValueError(f"order: must be an integer from {nu + 1} to {sys.nstates} "
                             f"({nu} unstable states are kept), got {order!r}")
        part = control.ss(A0, B0, C0, D, inputs=list(sys.input_labels),
                          outputs=list(sys.output_labels), name=sys.name)
        red = balanced_truncation(part, None if order is None else order - nu, tol=tol)
        r = red.system
        k = r.nstates + nu
        out = control.ss(scipy.linalg.block_diag(r.A, Au), np.vstack([r.B, Bu]),
                         np.hstack([r.C, Cu]), D, states=[f"bt{i}" for i in range(k)],
                         inputs=list(sys.input_labels), outputs=list(sys.output_labels),
                         name=name or f"{sys.name}_bt{k}")
        return ReducedSystem(out, red.hsv, red.error_bound)
    n = A0.shape[0]
    # diagonal balancing (exact powers of two): on the aircraft plant it takes the
    # observability Lyapunov residual from 7e-2 to 6e-9
    _, (d, _) = scipy.linalg.matrix_balance(A0, permute=False, separate=True)
    A, B, C = A0 / d[:, None] * d[None, :], B0 / d[:, None], C0 * d[None, :]
    Wc = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    Wo = scipy.linalg.solve_continuous_lyapunov(A.T, -C.T @ C)
    R, L = _chol_psd(Wc), _chol_psd(Wo)
    U, hsv, Vt = np.linalg.svd(L.T @ R)
    tail = np.r_[np.cumsum(hsv[::-1])[::-1], 0.0]        # tail[r] = sum(hsv[r:])
    if (order is None) == (tol is None):
        raise ValueError("order: give exactly one of order and tol")
    if order is None:
        tol = float(tol)
        if not tol >= 0:
            raise ValueError(f"tol: must be >= 0, got {tol!r}")
        order = int(np.flatnonzero(2 * tail <= tol)[0])
        order = max(order, 1)
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 1 <= order <= n:
        raise ValueError(f"order: must be an integer from 1 to {n} (the number of states), "
                         f"got {order!r}")
    if hsv[order - 1] <= 0:
        raise ValueError(f"order: only {int(np.sum(hsv > 0))} Hankel singular values are "
                         f"nonzero, got order {order}")
    s = hsv[:order] ** -0.5
    T = R @ Vt[:order].T * s
    Tl = (s[:, None] * U[:, :order].T) @ L.T
    red = control.ss(Tl @ A @ T, Tl @ B, C @ T, D, states=[f"bt{i}" for i in range(order)],
                     inputs=list(sys.input_labels), outputs=list(sys.output_labels),
                     name=name or f"{sys.name}_bt{order}")
    return ReducedSystem(red, hsv, float(2 * tail[order]))


def modal_truncation(sys: control.StateSpace, keep=None, *, band=None,
                     name: str | None = None) -> ReducedSystem:
    r"""Keep chosen modes of a system's real modal form.

    Parameters
    ----------
    sys : control.StateSpace
        A stable continuous-time system.
    keep : sequence of int or str, optional
        Modes to keep: 1-based indices in the order of ascending ``|lambda|``
        (a complex pair is one mode), or state names of a realisation from
        ``to_statespace(realization="modal")`` (``"mode4_phi_1.64Hz_re"``,
        either of a pair).
    band : (float, float), optional
        Instead of `keep`: keep the modes with ``|lambda| / 2 pi`` in
        ``[f_lo, f_hi]`` (Hz).
    name : str, optional
        Name of the result (default ``"<sys.name>_modal"``).

    Returns
    -------
    ReducedSystem
        The truncated system, states ``"mode<k>_re"``/``"_im"`` (or
        ``"mode<k>"`` for a real mode) with ``k`` the kept mode's index;
        ``D`` unchanged (no static correction); ``hsv`` empty,
        ``error_bound`` NaN.

    Raises
    ------
    ValueError
        If `sys` is not stable, both or neither of `keep` and `band` are
        given, an index is out of range, a name is not a state of `sys`,
        or no mode is selected.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> g = paper_model().to_statespace()[["y_h_ddot"], ["r_n"]]
    >>> red = modal_truncation(g, band=(0.5, 20.0))
    >>> red.system.nstates, red.system.state_labels[:2]
    (14, ['mode3', 'mode4_re'])
    """
    A, B, C, D = _check_sys(sys)
    mf = ModalForm(A)
    lam = mf.lam[mf.keep]
    order = np.argsort(np.abs(lam), kind="stable")
    nm = order.size
    if (keep is None) == (band is None):
        raise ValueError("keep: give exactly one of keep and band")
    if band is not None:
        lo, hi = (float(b) for b in band)
        f = np.abs(lam[order]) / (2 * np.pi)
        chosen = [k + 1 for k in range(nm) if lo <= f[k] <= hi]
        if not chosen:
            raise ValueError(f"band: no mode between {lo:g} and {hi:g} Hz")
    else:
        chosen = []
        for k in ([keep] if isinstance(keep, (str, int, np.integer)) else list(keep)):
            if isinstance(k, str):
                if k not in sys.state_labels:
                    raise ValueError(f"keep: {k!r} is not a state of {sys.name!r}")
                k = int(k.split("_")[0][len("mode"):]) if k.startswith("mode") else -1
                if k < 1:
                    raise ValueError("keep: state names work only for a modal realisation")
            if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= nm:
                raise ValueError(f"keep: mode index must be from 1 to {nm}, got {k!r}")
            chosen.append(int(k))
        chosen = sorted(set(chosen))
    Vk = mf.from_balanced(mf.Vk)
    cols, blocks, names = [], [], []
    for k in chosen:
        i = order[k - 1]
        v = Vk[:, i]
        if lam[i].imag > 0:
            cols += [v.real, v.imag]
            blocks.append(np.array([[lam[i].real, lam[i].imag], [-lam[i].imag, lam[i].real]]))
            names += [f"mode{k}_re", f"mode{k}_im"]
        else:
            cols.append(v.real)
            blocks.append(np.array([[lam[i].real]]))
            names.append(f"mode{k}")
    # left projection from the full real modal basis (backward-stable solve)
    full = []
    for i in order:
        v = Vk[:, i]
        full += [v.real, v.imag] if lam[i].imag > 0 else [v.real]
    Vfull = np.column_stack(full)
    Z = np.linalg.solve(Vfull, B)
    pos, rows = 0, []
    for k, i in enumerate(order, start=1):
        size = 2 if lam[i].imag > 0 else 1
        if k in chosen:
            rows += list(range(pos, pos + size))
        pos += size
    red = control.ss(scipy.linalg.block_diag(*blocks), Z[rows], C @ np.column_stack(cols), D,
                     states=names, inputs=list(sys.input_labels),
                     outputs=list(sys.output_labels), name=name or f"{sys.name}_modal")
    return ReducedSystem(red, np.zeros(0), float("nan"))


@dataclass(frozen=True, eq=False)
class Residualised(Result):
    """A system with its modes above a frequency replaced by their static response.

    Attributes
    ----------
    system : control.StateSpace
        The residualised system: the kept modes (modal states
        ``"mode<k>..."``) and ``D + C_h (-A_h)^-1 B_h``, the discarded modes'
        static gain; inputs and outputs named as the original's.
    f_max : float
        Oscillatory modes with damped frequency ``Im(lambda) / 2 pi``
        above this (Hz) were residualised (real modes are kept: they do not
        alias).
    removed_hz : ndarray
        Damped frequencies (Hz) of the residualised modes, ascending.
    error : float
        Largest error over the checked band, relative to each output's
        largest response there: ``max_w |G - G_r| / max_w |G|`` over every
        input-output pair (-).
    band : tuple of float
        The band (Hz) the error was measured on.
    errors : dict
        Output name -> its relative error (-), as ``error``.
    judged : tuple of str
        The outputs the residualisation was chosen on (empty: not chosen
        from an error, see :func:`aircraft_ss.excitation.ride_band_plant`).
    tolerance : float
        The relative error (-) the choice had to meet on ``judged`` (NaN: none).
    limit_hz : float
        The highest mode (Hz) the step allowed to keep (``inf``: no step limit;
        NaN: not chosen from an error).
    met : bool or None
        Whether the error on ``judged`` is within ``tolerance`` (None: no
        tolerance).
    """

    system: control.StateSpace
    f_max: float
    removed_hz: np.ndarray
    error: float
    band: tuple
    errors: dict = None
    judged: tuple = ()
    tolerance: float = math.nan
    limit_hz: float = math.nan
    met: bool | None = None

    @property
    def judged_error(self) -> float:
        """Largest relative error (-) over the ``judged`` outputs (``error`` if none are).

        Returns
        -------
        float
        """
        return self.error_of(self.judged) if self.judged else self.error

    def error_of(self, outputs) -> float:
        """Largest relative error (-) over some outputs.

        Parameters
        ----------
        outputs : sequence of str
            Names of the system's outputs.

        Returns
        -------
        float
            The largest of their relative errors (-); 0 for none.
        """
        return max((self.errors or {}).get(o, 0.0) for o in outputs) if outputs else 0.0

    def table(self) -> list[dict]:
        """One row per output: its relative error over the band.

        Returns
        -------
        list of dict
            ``output`` and ``error`` (-, relative to the output's largest
            response in ``band``).
        """
        return [{"output": k, "error": v} for k, v in (self.errors or {}).items()]

    def text(self) -> str:
        """One sentence: what was residualised and the error it makes in the band.

        Returns
        -------
        str
        """
        if self.removed_hz.size == 0:
            return f"no mode above {self.f_max:g} Hz: the system as it is"
        worst = max(self.errors, key=self.errors.get) if self.errors else "?"
        said = (f"{self.removed_hz.size} modes above {self.f_max:.4g} Hz ({self.removed_hz[0]:.4g} .. "
                f"{self.removed_hz[-1]:.4g} Hz) residualised (their static response kept); largest "
                f"error {self.error:.2g} of the largest response in {self.band[0]:g}-{self.band[1]:g} Hz "
                f"(output {worst})")
        if self.judged:
            sub = {o: self.errors.get(o, 0.0) for o in self.judged}
            w = max(sub, key=sub.get)
            said += (f"; on the {len(self.judged)} ride outputs {self.judged_error:.2g} (output {w})")
            if self.met is not None:
                step = ("" if not np.isfinite(self.limit_hz) else
                        f", the step keeping modes up to {self.limit_hz:.4g} Hz")
                said += (f", within the tolerance {self.tolerance:g}" if self.met else
                         f", ABOVE the tolerance {self.tolerance:g}: it cannot be met at this step "
                         f"(the smallest error there{step})")
        return said

    def __str__(self) -> str:
        return self.text()


def modal_residualisation(sys: control.StateSpace, f_max: float, *, band=None,
                          n_check: int = 200) -> Residualised:
    r"""Replace the oscillatory modes above ``f_max`` by their static response (modal residualisation).

    Parameters
    ----------
    sys : control.StateSpace
        A stable continuous-time system.
    f_max : float
        Complex modes with damped frequency ``Im(lambda) / 2 pi`` above this
        (Hz) are residualised; real modes are kept.
    band : (float, float), optional
        Band (Hz) on which the error is measured; default ``(0.1, f_max)``.
    n_check : int, optional
        Log-spaced frequencies of that check.

    Returns
    -------
    Residualised

    Notes
    -----
    In the real modal form ``x_h' = A_h x_h + B_h u`` of the fast modes,
    setting ``x_h' = 0`` leaves ``y = ... + (D + C_h (-A_h)^{-1} B_h) u``:
    exact at zero frequency, with an error that grows as
    ``(f / f_h)^2`` below a mode at ``f_h``; the error is measured, not
    bounded.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> g = paper_model().to_statespace()[["y_h_ddot"], ["r_n"]]
    >>> r = modal_residualisation(g, 20.0, band=(0.1, 5.0))
    >>> r.system.nstates, r.removed_hz.round(2).tolist(), bool(r.error < 0.01)
    (20, [35.27], True)
    """
    from .fastresponse import modal_frequency_response

    A, B, C, D = _check_sys(sys)
    f_max = float(f_max)
    if not f_max > 0:
        raise ValueError(f"f_max must be > 0 Hz, got {f_max!r}")
    mf = ModalForm(A)
    lam = mf.lam[mf.keep]
    order = np.argsort(np.abs(lam), kind="stable")
    f = np.abs(lam[order].imag) / (2 * np.pi)
    out = f > f_max
    removed = np.sort(f[out])
    band = (0.1, f_max) if band is None else tuple(float(b) for b in band)
    if removed.size == 0:
        return Residualised(sys, f_max, removed, 0.0, band, {})
    if out.all():
        raise ValueError(f"f_max: every mode is above {f_max:g} Hz")
    kept = modal_truncation(sys, keep=[k + 1 for k in range(f.size) if not out[k]])
    dropped = modal_truncation(sys, keep=[k + 1 for k in range(f.size) if out[k]])
    h = dropped.system
    static = np.asarray(h.C) @ np.linalg.solve(-np.asarray(h.A), np.asarray(h.B))
    k = kept.system
    red = control.ss(k.A, k.B, k.C, np.asarray(k.D) + static, states=k.state_labels,
                     inputs=list(sys.input_labels), outputs=list(sys.output_labels),
                     name=f"{sys.name}_residualised")
    omega = 2 * np.pi * np.geomspace(band[0], band[1], n_check)
    shape = (sys.noutputs, sys.ninputs, omega.size)
    G = np.asarray(modal_frequency_response(sys, omega).complex).reshape(shape)
    Gr = np.asarray(modal_frequency_response(red, omega).complex).reshape(shape)
    peak = np.abs(G).max(axis=-1, keepdims=True)
    err = (np.abs(G - Gr).max(axis=-1, keepdims=True) / np.where(peak > 0, peak, 1.0))[..., 0]
    errors = {o: float(err[i].max()) for i, o in enumerate(sys.output_labels)}
    return Residualised(red, f_max, removed, float(err.max()), band, errors)


def residualisation_errors(sys: control.StateSpace, cuts, *, band=(0.1, 80.0), outputs=None,
                           n_check: int = 200) -> np.ndarray:
    r"""Relative errors of :func:`modal_residualisation` at several cuts, from one eigen-decomposition.

    Parameters
    ----------
    sys : control.StateSpace
        A stable continuous-time system.
    cuts : sequence of float
        Values of ``f_max`` (Hz): the oscillatory modes with damped frequency
        above each are residualised.
    band : (float, float), optional
        Band (Hz) of the error; default 0.1-80 Hz.
    outputs : sequence of str, optional
        Outputs to judge (default every output).
    n_check : int, optional
        Log-spaced frequencies in ``band``.

    Returns
    -------
    ndarray, shape (len(cuts), len(outputs))
        For each cut and output: ``max_w |G - G_r| / max_w |G|``, the largest
        over the inputs (-), as :attr:`Residualised.errors`.

    Notes
    -----
    With ``A = V diag(lambda) V^-1`` the residualised system differs from
    ``sys`` by the removed modes' terms only,

    .. math:: G - G_r = \sum_{k\ \mathrm{removed}} c_k b_k^T
              \left(\frac{1}{j\omega - \lambda_k} + \frac{1}{\lambda_k}\right),

    so each mode's term is evaluated once and summed from the fastest mode
    down; the same numbers as :func:`modal_residualisation` (to rounding)
    at a fraction of the cost of one reduction per cut.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> g = paper_model().to_statespace()[["y_h_ddot"], ["r_n"]]
    >>> e = residualisation_errors(g, [20.0], band=(0.1, 5.0))
    >>> bool(abs(e[0, 0] - modal_residualisation(g, 20.0, band=(0.1, 5.0)).error) < 1e-9)
    True
    """
    A, B, C, D = _check_sys(sys)
    names = list(sys.output_labels)
    outputs = names if outputs is None else list(outputs)
    rows = [names.index(o) for o in outputs]
    cuts = np.atleast_1d(np.asarray(cuts, dtype=float))
    Ab, T = scipy.linalg.matrix_balance(A, permute=True, scale=True)     # Ab = T^-1 A T
    lam, V = np.linalg.eig(Ab)
    Bt = np.linalg.solve(V, np.linalg.solve(T, B))      # modal inputs
    Ct = C[rows] @ T @ V                                # modal outputs
    omega = 2 * np.pi * np.geomspace(band[0], band[1], n_check)
    s = 1j * omega
    G = np.broadcast_to(D[rows][..., None], (len(rows), B.shape[1], omega.size)).astype(complex)
    terms = Ct[:, :, None, None] * Bt[None, :, :, None]           # (out, mode, in, 1)
    G = G + np.einsum("omi,mw->oiw", terms[..., 0], 1.0 / (s[None, :] - lam[:, None]))
    peak = np.abs(G).max(axis=-1)
    peak = np.where(peak > 0, peak, 1.0)
    f = np.abs(lam.imag) / (2 * np.pi)
    order = np.argsort(-f, kind="stable")
    out = np.zeros((cuts.size, len(rows)))
    diff = np.zeros_like(G)
    done = 0
    for j in np.argsort(-cuts, kind="stable"):          # cuts from the highest down
        while done < order.size and f[order[done]] > cuts[j]:
            k = order[done]
            diff += np.einsum("oi,w->oiw", terms[:, k, :, 0], 1.0 / (s - lam[k]) + 1.0 / lam[k])
            done += 1
        out[j] = (np.abs(diff).max(axis=-1) / peak).max(axis=-1)
    return out
