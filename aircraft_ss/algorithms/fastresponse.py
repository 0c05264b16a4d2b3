"""Fast frequency and time responses of continuous-time state-space plants.

Drop-in counterparts of :func:`control.frequency_response` and
:func:`control.forced_response` for a continuous-time
:class:`control.StateSpace` that do one eigen-decomposition of the
(balanced) state matrix and then evaluate every frequency, or every time
step, in compiled code instead of a Python loop:

- :func:`modal_frequency_response` -- ``H(jw) = C V diag(1/(jw - lam)) V^-1 B
  + D`` at all frequencies with one matrix product (batched LU solves of
  ``(jwI - A) X = B`` when V is ill-conditioned);
- :func:`modal_forced_response` -- exact first-order-hold discretisation of
  each modal coordinate, run with :func:`scipy.signal.lfilter`;
- :func:`eigenvector_condition` -- the condition number that decides whether
  the modal route is trusted.

Both return the same python-control objects, with the same signal names,
as the functions they replace, so ``.plot()`` and indexing by name work
unchanged.  When the eigenvector matrix is ill-conditioned (a defective or
nearly defective state matrix) they switch to a backward-stable method
(batched LU solves, or python-control itself).
"""

import math
import warnings

import control
import numpy as np
import scipy.linalg
import scipy.signal

from .._checks import frequencies, time_grid
from .blasthreads import blas_threads
from .expint import foh_step

__all__ = [
    "COND_MAX",
    "AGREEMENT",
    "FLEXIBLE_AGREEMENT",
    "NEAR_POLE",
    "SPREAD",
    "ModalForm",
    "eigenvector_condition",
    "modal_frequency_response",
    "modal_forced_response",
    "eigenvalue_spread",
    "SPREAD_MAX",
]

#: Largest 2-norm condition number of the eigenvector matrix of the balanced
#: state matrix for which the modal methods are used (``method='auto'``).
#: Rounding errors of the modal route grow like ``cond(V) * eps`` times a
#: modest factor: on nearly defective test plants the largest error per
#: channel, relative to the channel's largest response, was about 5e-12 at
#: cond(V) = 1.5e5, 1e-11 at 1.5e6, 3e-10 at 1.5e7 and 2e-9 at 2e8.  1e5
#: keeps a margin of about 100 below the 1e-9 the tests demand.
COND_MAX = 1.0e5

#: The agreement with python-control the fast responses promise and the tests
#: check on random valid models (``tests/test_properties.py``), as a fraction
#: of the scale of each result:
#:
#: * :func:`modal_frequency_response`: ``|H - H_control| <= (AGREEMENT +
#:   NEAR_POLE * eps / delta) * scale`` per input/output channel, with
#:   ``scale`` the channel's largest magnitude (floored at 1e-3 of
#:   ``R_i K_j / G`` for a channel that vanishes by symmetry: the measure of
#:   ``tests/test_fastresponse.py``) and ``delta = min_i |j w - lam_i| /
#:   max(|lam_i|, w)`` the relative distance to the nearest pole. Near an
#:   undamped pole the response itself is conditioned as ``1 / delta``, and
#:   neither method resolves it better (observed: up to about 1.5e3 eps /
#:   delta; 1.25e-9 at 1.4e-5 rad/s from an undamped mode). Known
#:   exception, not met: near a lightly damped pole of a very stiff model
#:   (a 0.1 kg body on 1e7 N/m beside 665 kg bodies: poles from 0.24 to
#:   9.9e4 rad/s, the one at 86.7 rad/s with damping ratio 1.3e-5) the
#:   modal route put one acceleration channel 5 % off where python-control
#:   and ``method='solve'`` agree to 1e-13; its backward error is tiny, so it
#:   is not detected. Use ``method='solve'`` for such models. Known
#:   exception, bounded: on the shipped flexible plant (92 states, poles from
#:   0.1 Hz to 2.6 kHz, stiff beam elements in the acceleration outputs) the
#:   modal route is within :data:`FLEXIBLE_AGREEMENT` (5e-8) of each
#:   channel's own peak against an iteratively refined LU solve, where
#:   python-control is within 2e-9. The worst channel (3e-8) is roll from the
#:   nose-gear actuator, about 2e-9 of the roll row's largest magnitude: the
#:   eigenvectors are accurate normwise, so a nearly vanishing channel is
#:   resolved to its row's scale rather than its own. Use ``method='solve'``
#:   where such a channel matters to 1e-9 (``tests/algorithms/test_fastresponse.py``);
#: * :func:`modal_forced_response`: ``|y_i - y_control,i| <= (AGREEMENT +
#:   SPREAD * eps * max|lam| / min|lam|) * scale_i`` per output, normwise:
#:   ``scale_i = (|C| |Tb| 1)_i max_t ||Tb^-1 x(t)||_inf + max_t (|D| |u|)_i``
#:   with ``Tb`` the balancing of ``A`` (``scipy.linalg.matrix_balance``).
#:   Normwise, because the modal route's rounding is that of the whole
#:   balanced state: an output that is a small part of it (the far end of a
#:   chain that has barely started to move, a gear stroke beside the
#:   fuselage motion, a velocity that is the difference of a state and a
#:   feedthrough) is not resolved better than that relative to its own size
#:   (observed: 4.5e-3 of the far body's own motion in a stiff undamped
#:   chain, 6e-15 normwise). The second term is the rounding of the slowest
#:   eigenvalues beside the fastest (``eps max|lam|`` absolute): a single
#:   overdamped body with poles at -0.01 and -1e5 1/s lost 1.8e-8 of its
#:   state where python-control's matrix exponential loses nothing. On the
#:   paper model and its perturbations 1e-11 normwise is typical.
AGREEMENT = 1.0e-9
#: The bound that holds instead on the shipped flexible plant (see :data:`AGREEMENT`).
FLEXIBLE_AGREEMENT = 5.0e-8
NEAR_POLE = 1.0e4
SPREAD = 1.0e2

#: Largest eigenvalue spread ``max|lam| / min|lam|`` of ``A`` for which
#: :func:`modal_forced_response` with ``method='auto'`` keeps the modal route:
#: up to it the spread term of the agreement, ``SPREAD eps max|lam| / min|lam|``,
#: is at most :data:`AGREEMENT` (the promise is then 2e-9 of each output's
#: normwise scale); beyond it ``'auto'`` calls ``control.forced_response``.
SPREAD_MAX = AGREEMENT / (SPREAD * float(np.finfo(float).eps))




# Samples per block of the modal time recursion (intermediates in cache).
_BLOCK = 8192


# ---------------------------------------------------------------------------
# validation and the shared decomposition
# ---------------------------------------------------------------------------

def _check_system(sys):
    """Return (A, B, C, D) of a continuous-time StateSpace or raise."""
    if not isinstance(sys, control.StateSpace):
        raise ValueError(
            "sys: expected a continuous-time control.StateSpace, got "
            f"{type(sys).__name__}")
    if not (sys.isctime(strict=True) or sys.nstates == 0):
        raise ValueError(
            f"sys: must be continuous-time (dt=0), got dt={sys.dt!r}")
    A, B, C, D = (np.asarray(M, dtype=float)
                  for M in (sys.A, sys.B, sys.C, sys.D))
    for name, M in zip("ABCD", (A, B, C, D)):
        if not np.all(np.isfinite(M)):
            raise ValueError(f"sys: matrix {name} has non-finite entries")
    return A, B, C, D


def _check_method(method, allowed):
    if method not in allowed:
        raise ValueError(
            f"method: must be one of {', '.join(map(repr, allowed))}, "
            f"got {method!r}")


def _check_cond_max(cond_max):
    try:
        ok = float(cond_max) >= 1.0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(
            f"cond_max: must be a number >= 1, got {cond_max!r}")
    return float(cond_max)


class ModalForm:
    """Balanced modal decomposition of ``x' = A x + B u, y = C x + D u``.

    The one eigen-decomposition of a state matrix in the package: the fast
    responses here and the damped modes of
    :func:`aircraft_ss.analysis.freevibration.damped_modes` (with the controllability
    and observability table of :mod:`aircraft_ss.active`) are built on it.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        Real state matrix (1/s).

    Attributes
    ----------
    lam : ndarray of complex, shape (n,)
        Eigenvalues (1/s), as LAPACK returns them.
    cond : float
        2-norm condition number of the eigenvector matrix of the balanced
        ``A`` (see :func:`eigenvector_condition`).
    keep : ndarray of int
        Indices into ``lam`` of one eigenvalue per mode (``Im >= 0``).

    With the balancing similarity ``x = Tb xb`` (``Tb`` a permutation
    times a diagonal of powers of two, so exact in floating point) and
    ``Ab = Tb^-1 A Tb = V diag(lam) V^-1``, the modal coordinates are
    ``z = V^-1 Tb^-1 x``.

    Only one mode of each complex-conjugate pair is kept (``keep``; LAPACK
    returns exactly conjugate eigenvalues and eigenvectors for a real
    matrix): the pair contributes twice the real part of it.  ``x = Tb
    Vreal xi`` with the real basis ``Vreal = [Re Vk, Im Vk[:, cplx]]``
    and ``xi = (z of the real modes, 2 Re z and -2 Im z of the pairs)``.
    """

    def __init__(self, A):
        n = A.shape[0]
        if n:
            self.Ab, (self.scale, self.perm) = scipy.linalg.matrix_balance(
                A, permute=True, scale=True, separate=True)
            with blas_threads(1), np.errstate(all="ignore"):  # small: threads only wait
                self.lam, self.V = np.linalg.eig(self.Ab)
                self.cond = float(np.linalg.cond(self.V))
            if not np.isfinite(self.cond):
                self.cond = math.inf
        else:
            self.Ab = A
            self.scale, self.perm = np.ones(0), np.arange(0)
            self.lam, self.V = np.zeros(0, complex), np.zeros((0, 0), complex)
            self.cond = 1.0
        self.keep = np.flatnonzero(self.lam.imag >= 0)
        self.cplx = self.lam[self.keep].imag > 0
        self.Vk = self.V[:, self.keep]

    def to_balanced(self, X):
        """``Tb^-1 X`` for X with the state index first.

        Parameters
        ----------
        X : ndarray, shape (n, ...)
            Vectors in the original state coordinates.

        Returns
        -------
        ndarray, shape (n, ...)
            The same in the balanced coordinates.
        """
        return X[self.perm] / self.scale.reshape((-1,) + (1,) * (X.ndim - 1))

    def from_balanced(self, Xb):
        """``Tb Xb`` for Xb with the state index first.

        Parameters
        ----------
        Xb : ndarray, shape (n, ...)
            Vectors in the balanced coordinates.

        Returns
        -------
        ndarray, shape (n, ...)
            The same in the original state coordinates.
        """
        X = np.empty_like(Xb)
        X[self.perm] = Xb * self.scale.reshape((-1,) + (1,) * (Xb.ndim - 1))
        return X

    def output_balanced(self, C):
        """``C Tb``: an output matrix acting on the balanced coordinates.

        Parameters
        ----------
        C : ndarray, shape (p, n)
            Output matrix on the original states.

        Returns
        -------
        ndarray, shape (p, n)
        """
        return C[:, self.perm] * self.scale

    def modal_inputs(self, Xb):
        """Rows of ``V^-1 Xb`` for the kept modes, shape (len(keep), ...).

        Solved in the real basis: solving with the complex V and dropping
        the conjugate rows would spoil the backward stability of the solve
        (errors of order eps cond(V)^2 instead of eps cond(V)).

        Parameters
        ----------
        Xb : ndarray, shape (n, ...)
            Vectors (an input matrix, initial states) in the balanced
            coordinates.

        Returns
        -------
        ndarray of complex, shape (len(keep), ...)
            Their modal coordinates.

        Raises
        ------
        ValueError
            If the eigenvector matrix is singular (a defective ``A``).
        """
        Vreal = np.hstack([self.Vk.real, self.Vk.imag[:, self.cplx]])
        try:
            xi = np.linalg.solve(Vreal, Xb)
        except np.linalg.LinAlgError:
            raise ValueError(
                "sys: the eigenvector matrix of A is singular (A is "
                "defective); use method='auto'") from None
        k = self.keep.size
        G = xi[:k].astype(complex)
        G[self.cplx] = 0.5 * (xi[:k][self.cplx] - 1j * xi[k:])
        return G

    def right_vectors(self):
        """Right eigenvectors of the kept modes in the original state coordinates.

        Returns
        -------
        ndarray of complex, shape (n, len(keep))
            ``Tb V[:, keep]``: column ``i`` satisfies ``A v = lam v``
            (unit-norm in the balanced coordinates, not in these).
        """
        return self.from_balanced(self.Vk)

    def left_vectors(self):
        """Left eigenvectors of the kept modes in the original state coordinates.

        Returns
        -------
        ndarray of complex, shape (len(keep), n)
            Rows of ``V^-1 Tb^-1`` for the kept modes: row ``i`` satisfies
            ``w A = lam w`` and ``w v_i = 1`` with the matching column of
            :meth:`right_vectors` (the modal coordinate ``z_i = w x``).
        """
        n = self.lam.size
        return self.modal_inputs(self.to_balanced(np.eye(n)))


def eigenvector_condition(sys):
    """Condition number of the eigenvector matrix used by the modal methods.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous-time plant with state matrix ``A`` (1/s).

    Returns
    -------
    float
        2-norm condition number ``cond(V)`` (dimensionless, >= 1, ``inf``
        if ``V`` is singular) of the unit-column eigenvector matrix of the
        balanced state matrix.  The modal methods are used when it is at
        most ``cond_max`` (default :data:`COND_MAX`).

    Notes
    -----
    ``A`` is first balanced, ``Ab = Tb^-1 A Tb`` with ``Tb`` a permutation
    times a diagonal of powers of two (LAPACK ``gebal``), then decomposed
    as ``Ab = V diag(lam) V^-1``.  Rounding errors of a modal evaluation
    grow like ``cond(V) eps``; a defective ``A`` (a Jordan block) has
    ``cond(V)`` of order ``1/eps`` or ``inf``.

    Examples
    --------
    >>> import control
    >>> osc = control.ss([[0, 1], [-39.48, -1.257]], [[0], [39.48]],
    ...                  [[1, 0]], [[0]])
    >>> eigenvector_condition(osc) < 10
    True
    >>> jordan = control.ss([[-1, 1], [0, -1]], [[0], [1]], [[1, 0]], [[0]])
    >>> eigenvector_condition(jordan) > COND_MAX
    True
    """
    A, _, _, _ = _check_system(sys)
    return ModalForm(A).cond


# ---------------------------------------------------------------------------
# frequency response
# ---------------------------------------------------------------------------

def _modal_fresp(mf, Bb, Cb, D, s):
    """Response array (p, m, F) from the modal form, all s at once.

    Residues ``T_i = (Cb v_i)(w_i^T Bb)`` of the kept modes; a conjugate
    pair contributes ``T/(s - lam) + conj(T)/(s - conj(lam)) = Re T (R1 +
    R2) + Im T j(R1 - R2)``, so H is a real (p m, n + 1) matrix of
    [Re T, Im T of the pairs, D] times a complex (n + 1, F) one, done as
    one real matrix product on the interleaved real view.
    """
    p, m = D.shape
    cplx = mf.cplx
    lam = mf.lam[mf.keep]
    G = mf.modal_inputs(Bb)                       # (k, m)
    CV = Cb @ mf.Vk                               # (p, k)
    T = (CV[:, None, :] * G.T[None, :, :]).reshape(p * m, lam.size)
    real, pair = np.flatnonzero(~cplx), np.flatnonzero(cplx)
    nr, nc = real.size, pair.size
    # columns: real modes, pairs (Re T), pairs (Im T), feedthrough; the rows
    # of ``right`` in the same order, each block a contiguous slice
    left = np.hstack([T.real[:, real], T.real[:, pair], T.imag[:, pair], D.reshape(p * m, 1)])
    lr = lam[real].real[:, None]
    lc = lam[pair][:, None]

    right = np.empty((nr + 2 * nc + 1, s.size), dtype=complex)
    with np.errstate(divide="ignore", invalid="ignore"):
        np.divide(1.0, s[None, :] - lr, out=right[:nr])
        q = 1.0 / ((s[None, :] - lc) * (s[None, :] - lc.conj()))      # R1 R2
        np.multiply(2.0 * (s[None, :] - lc.real), q, out=right[nr:nr + nc])
        np.multiply(-2.0 * lc.imag, q, out=right[nr + nc:nr + 2 * nc])
        right[-1] = 1.0
        with blas_threads(1, when_busy=True):    # a wide product: threads only on idle cores
            H = (left @ right.view(float)).view(complex).reshape(p, m, s.size)
    # jw can only meet an eigenvalue on the imaginary axis
    on_axis = lam[lam.real == 0]
    at_pole = np.zeros(s.size, dtype=bool)
    if on_axis.size:
        at_pole = np.any(s[None, :] == on_axis[:, None], axis=0) | np.any(
            s[None, :] == on_axis[:, None].conj(), axis=0)
    return H, at_pole


#: Frequencies per batched solve of the fallback route (bounds its memory to
#: about this many n x n complex matrices).
_SOLVE_CHUNK = 256


def _solve_fresp(Ab, Bb, Cb, D, s):
    """Response array (p, m, F) by one LU solve per frequency, batched.

    ``H(s) = Cb (sI - Ab)^-1 Bb + D`` with the balanced matrices, the
    systems of a chunk of frequencies solved by one call of
    :func:`numpy.linalg.solve` (LAPACK ``gesv`` with partial pivoting,
    backward stable for any ``A``, as python-control's own loop).
    """
    n = Ab.shape[0]
    p, m = D.shape
    H = np.empty((s.size, p, m), dtype=complex)
    eye = np.eye(n)
    at_pole = np.zeros(s.size, dtype=bool)
    for a in range(0, s.size, _SOLVE_CHUNK):
        sc = s[a:a + _SOLVE_CHUNK]
        M = sc[:, None, None] * eye - Ab
        try:
            X = np.linalg.solve(M, np.broadcast_to(Bb, (sc.size,) + Bb.shape))
        except np.linalg.LinAlgError:
            # a frequency on a pole: solve one at a time and mark it
            X = np.empty((sc.size, n, m), dtype=complex)
            for j in range(sc.size):
                try:
                    X[j] = np.linalg.solve(M[j], Bb)
                except np.linalg.LinAlgError:
                    X[j] = np.nan
                    at_pole[a + j] = True
        H[a:a + sc.size] = Cb @ X
    return np.moveaxis(H, 0, 2) + D[:, :, None], at_pole


def modal_frequency_response(sys, omega, *, method="auto", cond_max=COND_MAX,
                             squeeze=None):
    r"""Frequency response of a continuous-time plant, all frequencies at once.

    Same result as ``control.frequency_response(sys, omega)`` (to rounding:
    agreement to 1e-9 of the largest magnitude of each input/output
    channel is tested, 1e-12 is typical, within a widening margin near an
    undamped pole: see :data:`AGREEMENT`) but vectorised over frequency
    instead of one linear solve per frequency.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous-time (``dt=0``) plant, any number of inputs and outputs.
    omega : float or array_like of float
        Frequencies (rad/s), scalar or 1-D.  Sorted before evaluation, as
        python-control does.  Unlike ``control.frequency_response`` a list
        of two values is two frequencies, not a frequency range.
    method : {'auto', 'modal', 'solve'}, optional
        ``'modal'``: eigen-decomposition (fastest).  ``'solve'``: one LU
        solve per frequency, batched; backward stable for any ``A``.
        ``'auto'`` (default): ``'modal'``
        if :func:`eigenvector_condition` is at most `cond_max`, else
        ``'solve'``.
    cond_max : float, optional
        Condition-number threshold (dimensionless) for ``'auto'``; default
        :data:`COND_MAX` (1e5).
    squeeze : bool, optional
        Squeeze convention of :class:`control.FrequencyResponseData`.

    Returns
    -------
    control.FrequencyResponseData
        ``.omega`` (rad/s), ``.complex`` / ``.magnitude`` / ``.phase`` (rad)
        of shape ``(noutputs, ninputs, nfreq)`` (squeezed for SISO, as
        python-control does), in the units output/input of `sys`; the
        input and output names of `sys`, ``sysname=sys.name`` and
        ``plot_type='bode'`` so that ``.plot()`` draws a Bode plot.
        At a frequency where ``jw`` is exactly an eigenvalue of ``A`` the
        response is ``complex(inf, nan)`` with a ``RuntimeWarning`` (python-
        control returns ``nan`` there instead if ``jw`` is also a zero).

    Raises
    ------
    ValueError
        If `sys` is not a continuous-time StateSpace, `omega` is not a real
        finite scalar or 1-D array, or `method` / `cond_max` are invalid.

    Notes
    -----
    ``A`` is balanced, ``Ab = Tb^-1 A Tb``, ``Bb = Tb^-1 B``, ``Cb = C Tb``
    (exact powers of two), and decomposed once, ``Ab = V diag(lam) V^-1``.
    Then, for all frequencies together,

    .. math::

        H(j\omega) = (C_b V)\,\mathrm{diag}\!\left(
        \frac{1}{j\omega - \lambda_i}\right)(V^{-1} B_b) + D
        = \sum_i \frac{(C_b v_i)(w_i^T B_b)}{j\omega - \lambda_i} + D,

    with ``w_i^T`` the rows of ``V^-1``.  The residues ``T_i = (C_b v_i)
    (w_i^T B_b)`` of a complex-conjugate pair are conjugate, so with
    ``R_1 = 1/(jw - lam)``, ``R_2 = 1/(jw - conj(lam))`` the pair adds
    ``Re(T) (R_1 + R_2) + Im(T) j(R_1 - R_2)``, and the whole response is
    one real ``(p m, n + 1)`` matrix ``[Re T, Im T, D]`` times a complex
    ``(n + 1, nfreq)`` one: O(p m n) real work per frequency, no Python
    loop over frequencies.

    The modal sum is accurate only if ``V`` is well conditioned.  If
    ``cond(V) > cond_max`` (a defective or nearly defective ``A``),
    ``method='auto'`` solves ``(jwI - Ab) X = Bb`` at every frequency by
    LU with partial pivoting (as python-control does, backward stable for
    any ``A``), chunks of frequencies in one batched
    :func:`numpy.linalg.solve` call, and ``H = Cb X + D``: O(n^3) per
    frequency, still without a Python loop over frequencies. (On the
    47-state LQG closed loop of :mod:`aircraft_ss.active`, cond(V) ~ 2e5,
    it is within 5e-10 of an iteratively refined reference, as
    python-control is.)

    Examples
    --------
    A 1-DOF oscillator, 1 Hz natural frequency, 10 % damping; at resonance
    the displacement per unit base input is ``1/(2 zeta) = 5``:

    >>> import numpy as np, control
    >>> wn, zeta = 2 * np.pi, 0.1
    >>> osc = control.ss([[0, 1], [-wn**2, -2 * zeta * wn]], [[0], [wn**2]],
    ...                  [[1, 0]], [[0]], inputs='u', outputs='y', name='osc')
    >>> resp = modal_frequency_response(osc, [0.1 * wn, wn, 10 * wn])
    >>> print(np.round(resp.magnitude, 3))
    [1.01 5.   0.01]
    >>> resp.sysname, resp.input_labels, resp.output_labels
    ('osc', ['u'], ['y'])
    """
    A, B, C, D = _check_system(sys)
    _check_method(method, ("auto", "modal", "solve"))
    cond_max = _check_cond_max(cond_max)
    w = frequencies(omega)
    s = 1j * w

    if A.shape[0] == 0:
        H = np.broadcast_to(D[:, :, None], D.shape + (w.size,)).astype(complex)
        at_pole = np.zeros(w.size, dtype=bool)
    else:
        mf = ModalForm(A)
        Bb, Cb = mf.to_balanced(B), mf.output_balanced(C)
        use_modal = method == "modal" or (
            method == "auto" and mf.cond <= cond_max)
        if use_modal:
            H, at_pole = _modal_fresp(mf, Bb, Cb, D, s)
        else:
            H, at_pole = _solve_fresp(mf.Ab, Bb, Cb, D, s)

    if np.any(at_pole):
        warnings.warn("singular matrix in frequency response: omega = "
                      f"{w[at_pole]} rad/s is a pole of sys", RuntimeWarning,
                      stacklevel=2)
        H[:, :, at_pole] = complex(np.inf, np.nan)

    return control.FrequencyResponseData(
        H, w, return_magphase=True, squeeze=squeeze, dt=sys.dt,
        sysname=sys.name, inputs=sys.input_labels,
        outputs=sys.output_labels, plot_type="bode")


# ---------------------------------------------------------------------------
# time response
# ---------------------------------------------------------------------------

def _check_real_array(name, value):
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf":
        raise ValueError(
            f"{name}: must be real numbers, got dtype {arr.dtype}")
    arr = np.asarray(arr, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: entries must be finite")
    return arr


def _check_inputs(U, ninputs, nsteps):
    u = _check_real_array("U", U)
    if u.ndim == 0:
        return np.full((ninputs, nsteps), float(u))
    if ninputs == 1 and u.shape == (nsteps,):
        return u.reshape(1, nsteps)
    if u.shape != (ninputs, nsteps):
        raise ValueError(
            f"U: expected shape ({ninputs}, {nsteps}) for {ninputs} input(s) "
            f"and {nsteps} time points"
            + (f" (or ({nsteps},))" if ninputs == 1 else "")
            + f", got {u.shape}")
    return u


def _check_initial_state(X0, nstates):
    x0 = _check_real_array("X0", X0)
    if x0.ndim == 0:
        return np.full(nstates, float(x0))
    if x0.shape not in ((nstates,), (nstates, 1)):
        raise ValueError(
            f"X0: expected shape ({nstates},) for {nstates} states, "
            f"got {x0.shape}")
    return x0.reshape(nstates)


def _modal_simulation(mf, B, C, D, h, U, x0):
    """States (n, N) and outputs (p, N) by the modal FOH recursion.

    Run in blocks of ``_BLOCK`` samples, the filter states carried from
    block to block, so that the intermediate arrays stay in cache.
    """
    n, m = B.shape
    nsteps = U.shape[1]
    cplx = mf.cplx
    G = mf.modal_inputs(mf.to_balanced(np.column_stack([B, x0])))
    G, z0 = G[:, :m], G[:, m]                     # (k, m), (k,)
    a, beta0, beta1 = foh_step(mf.lam[mf.keep], h)

    # real modes in real arithmetic, one mode of each pair in complex
    real_modes, pairs = np.flatnonzero(~cplx), np.flatnonzero(cplx)
    nr, nc = real_modes.size, pairs.size
    Gr, Gc = G[real_modes].real, G[pairs]
    filters_r = [(np.array([beta1[i].real, beta0[i].real]),
                  np.array([1.0, -a[i].real])) for i in real_modes]
    filters_c = [(np.array([beta1[i], beta0[i]]), np.array([1.0, -a[i]]))
                 for i in pairs]
    # lfilter state at the first sample: z[0] = beta1 v[0] + zi
    zi_r = [np.array([z]) for z in z0[real_modes].real
            - beta1[real_modes].real * (Gr @ U[:, 0])]
    zi_c = [np.array([z]) for z in z0[pairs] - beta1[pairs] * (Gc @ U[:, 0])]

    # x = Re(Tb Vk diag(weight) z), weight 2 for the pairs; y = [C D][x; u]
    P = mf.from_balanced(mf.Vk)
    Pz = np.hstack([P[:, real_modes].real, 2.0 * P[:, pairs].real,
                    -2.0 * P[:, pairs].imag])
    CD = np.hstack([C, D])
    # outputs that are a state or an input (a unit row of [C D]) are copied,
    # the others computed: one product of the rows that need it
    nonzero = CD != 0
    unit = (nonzero.sum(axis=1) == 1) & (np.abs(CD).max(axis=1, initial=0.0) == 1.0) \
        & ((CD == 1.0).sum(axis=1) == 1)
    copied, source = np.flatnonzero(unit), np.argmax(CD[unit], axis=1)
    computed = np.flatnonzero(~unit)
    CDc = np.ascontiguousarray(CD[computed])

    X = np.empty((n, nsteps))
    Y = np.empty((C.shape[0], nsteps))
    Z = np.empty((nr + 2 * nc, min(_BLOCK, nsteps)))  # [z_r; Re z_c; Im z_c]
    XU = np.empty((n + m, Z.shape[1]))
    with blas_threads(1, when_busy=True):   # wide products: threads only on idle cores
        _modal_blocks(nsteps, U, Gr, Gc, filters_r, filters_c, zi_r, zi_c, Z, XU, Pz, X, Y,
                      copied, source, computed, CDc)
    return X, Y


def _modal_blocks(nsteps, U, Gr, Gc, filters_r, filters_c, zi_r, zi_c, Z, XU, Pz, X, Y,
                  copied, source, computed, CDc):
    """The block loop of :func:`_modal_simulation` (filters, states and outputs)."""
    n = X.shape[0]
    nr, nc = len(filters_r), len(filters_c)
    for start in range(0, nsteps, _BLOCK):
        stop = min(start + _BLOCK, nsteps)
        width = stop - start
        u = U[:, start:stop]
        v = Gr @ u
        for row, (num, den) in enumerate(filters_r):
            Z[row, :width], zi_r[row] = scipy.signal.lfilter(
                num, den, v[row], zi=zi_r[row])
        v = Gc.real @ u + 1j * (Gc.imag @ u)    # two real products, not a complex one
        for row, (num, den) in enumerate(filters_c):
            z, zi_c[row] = scipy.signal.lfilter(num, den, v[row],
                                                zi=zi_c[row])
            Z[nr + row, :width] = z.real
            Z[nr + nc + row, :width] = z.imag
        np.matmul(Pz, Z[:, :width], out=XU[:n, :width])
        XU[n:, :width] = u
        X[:, start:stop] = XU[:n, :width]
        Y[copied, start:stop] = XU[source, :width]
        Y[computed, start:stop] = CDc @ XU[:, :width]


def eigenvalue_spread(lam) -> float:
    """``max|lam| / min|lam|`` of the eigenvalues (-); 1 for none, inf with a zero one.

    Parameters
    ----------
    lam : array_like of complex
        Eigenvalues (1/s).

    Returns
    -------
    float

    Examples
    --------
    >>> eigenvalue_spread([-0.01, -1e5])
    10000000.0
    """
    a = np.abs(np.asarray(lam, dtype=complex))
    if a.size == 0:
        return 1.0
    return float(a.max() / a.min()) if a.min() > 0 else math.inf


def modal_forced_response(sys, T, U=0.0, X0=0.0, *, return_x=None,
                          squeeze=None, method="auto", cond_max=COND_MAX):
    r"""Forced response of a continuous-time plant by exact modal recursion.

    Same result as ``control.forced_response(sys, T, U, X0)`` (same
    first-order-hold assumption; agreement to 1e-9 of the balanced state's
    size, widened by the spread of the eigenvalues, is tested, 1e-11 is
    typical: see :data:`AGREEMENT`) with the time stepping done in compiled code,
    one first-order filter per mode.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous-time (``dt=0``) plant.
    T : array_like of float
        Uniformly spaced, increasing time points (s), shape ``(N,)`` or
        ``(1, N)``, ``N >= 2``; spacing uniform to 1e-6 of the step.
    U : float or array_like of float, optional
        Input values at the time points, in the units of the inputs of
        `sys`, shape ``(ninputs, N)`` (or ``(N,)`` for one input); a scalar
        is held for all inputs and times.  Linear between time points.
        Default 0.
    X0 : float or array_like of float, optional
        State at ``T[0]``, shape ``(nstates,)``, in the state units of
        `sys`; a scalar fills every state.  Default 0.
    return_x : bool, optional
        As ``return_states`` of ``control.forced_response``: whether the
        result unpacks as ``(t, y, x)`` instead of ``(t, y)``; default
        ``control.config.defaults['forced_response.return_x']``.  The
        states are always in ``.states``.
    squeeze : bool, optional
        Squeeze convention of :class:`control.TimeResponseData`.
    method : {'auto', 'modal', 'control'}, optional
        ``'modal'``: the modal recursion.  ``'control'``: call
        ``control.forced_response``.  ``'auto'`` (default): ``'modal'`` if
        :func:`eigenvector_condition` is at most `cond_max` and the
        eigenvalue spread ``max|lam| / min|lam|`` of ``A`` at most
        :data:`SPREAD_MAX` (4.5e4: beyond it the rounding of the slowest
        modes beside the fastest exceeds :data:`AGREEMENT`), else
        ``'control'``.
    cond_max : float, optional
        Condition-number threshold (dimensionless) for ``'auto'``; default
        :data:`COND_MAX` (1e5).

    Returns
    -------
    control.TimeResponseData
        ``.time`` (s), ``.outputs`` (output units, ``(noutputs, N)``,
        squeezed for SISO), ``.states`` (``(nstates, N)``), ``.inputs``,
        with the signal names of `sys`, ``sysname=sys.name`` and the title
        ``"Forced response for <name>"``, exactly as
        ``control.forced_response`` builds them; ``.plot()`` works.

    Raises
    ------
    ValueError
        If `sys` is not a continuous-time StateSpace, `T` is not uniformly
        spaced and increasing, `U` or `X0` have the wrong shape or are not
        real and finite, or `method` / `cond_max` are invalid.

    Notes
    -----
    python-control (``timeresp.py``, continuous case) takes the input as
    linear between samples (first-order hold),
    ``u(t_k + s) = u_k + (u_{k+1} - u_k) s / h`` for ``0 <= s <= h``, and
    advances the exact solution with the matrix exponential of an
    augmented matrix.  Here the same problem is solved per mode.  With the
    balanced, diagonalised ``A`` (see :func:`modal_frequency_response`),
    ``x = Tb V z`` and ``v = V^-1 Tb^-1 B u``, each modal coordinate obeys
    ``z_i' = lam_i z_i + v_i(t)``; integrating exactly over one step

    .. math::

        z_{k+1} = e^{\lambda h} z_k + \beta_0 v_k + \beta_1 v_{k+1},
        \qquad \beta_1 = h\,\varphi_2(\lambda h), \quad
        \beta_0 = h\,[\varphi_1(\lambda h) - \varphi_2(\lambda h)],

    with :math:`\varphi_1(x) = (e^x - 1)/x` and
    :math:`\varphi_2(x) = (e^x - 1 - x)/x^2`, evaluated with ``expm1`` or,
    for ``|lam h| < 0.5``, their Taylor series (so ``lam = 0``, an
    integrator, gives ``beta0 = beta1 = h/2``, the trapezoidal rule, which
    is exact for a linear input).  The recursion is the IIR filter
    ``(beta1 + beta0 q^-1) / (1 - e^{lam h} q^-1)`` run by
    :func:`scipy.signal.lfilter` with initial condition
    ``zi = z_0 - beta1 v_0``, ``h = (T[-1] - T[0]) / (N - 1)`` the step
    (s).  Real modes are filtered in real arithmetic; only one mode of
    each complex-conjugate pair is filtered, ``x = Re(Tb V z)`` counting
    it twice, and its modal input comes from a real solve with the basis
    ``[Re v, Im v]``, which keeps the transformation backward stable.  The
    filters run over blocks of 8192 samples (their states carried over) so
    that the intermediate arrays stay in cache.  Finally ``y = C x + D u``.

    If ``cond(V) > cond_max`` the modal transformation is not trusted and
    ``method='auto'`` returns ``control.forced_response(sys, T, U, X0)``.
    Non-uniform times raise ``ValueError``: python-control 0.10 rejects
    them as well, so there is nothing to fall back to.

    Examples
    --------
    Unit step on a 1-DOF oscillator (1 Hz, 10 % damping): the peak
    overshoot is ``exp(-pi zeta / sqrt(1 - zeta^2)) = 0.729``:

    >>> import numpy as np, control
    >>> wn, zeta = 2 * np.pi, 0.1
    >>> osc = control.ss([[0, 1], [-wn**2, -2 * zeta * wn]], [[0], [wn**2]],
    ...                  [[1, 0]], [[0]], inputs='u', outputs='y',
    ...                  states=['y', 'y_dot'], name='osc')
    >>> t = np.linspace(0, 10, 10001)
    >>> resp = modal_forced_response(osc, t, U=1.0)
    >>> y = np.asarray(resp.outputs)
    >>> print(f"{y.max() - 1:.3f} {y[-1]:.2f}")
    0.729 1.00
    >>> resp.states.shape, resp.state_labels
    ((2, 10001), ['y', 'y_dot'])
    """
    A, B, C, D = _check_system(sys)
    _check_method(method, ("auto", "modal", "control"))
    cond_max = _check_cond_max(cond_max)
    t, h = time_grid("T", T, "control.forced_response 0.10 does not accept "
                     "non-uniform times either: resample the input onto a uniform grid")
    n, m = B.shape
    u = _check_inputs(U, m, t.size)
    x0 = _check_initial_state(X0, n)
    if return_x is None:
        return_x = control.config.defaults["forced_response.return_x"]

    mf = ModalForm(A)
    use_modal = method == "modal" or (method == "auto" and mf.cond <= cond_max
                                      and eigenvalue_spread(mf.lam) <= SPREAD_MAX)
    if not use_modal:
        return control.forced_response(
            sys, t, u if m > 1 else u[0], x0, return_states=return_x,
            squeeze=squeeze)

    if n == 0:
        X, Y = np.zeros((0, t.size)), D @ u
    else:
        X, Y = _modal_simulation(mf, B, C, D, h, u, x0)

    return _response_data(
        t, Y, X, u, issiso=sys.issiso(), output_labels=sys.output_labels,
        input_labels=sys.input_labels, state_labels=sys.state_labels,
        sysname=sys.name, plot_inputs=True,
        title="Forced response for " + sys.name, trace_types=["forced"],
        transpose=False, return_x=return_x, squeeze=squeeze)


def _response_data(t, Y, X, u, **kwargs) -> control.TimeResponseData:
    """``control.TimeResponseData(t, Y, X, u, **kwargs)`` holding ``Y`` and ``X`` themselves.

    The constructor copies every array it is given (``np.array``): on a
    92-state plant over 100,001 samples that is 190 MB copied, 40 % of the
    whole response's time. The arrays here were made for this result and
    nothing else holds them, so the object is built on empty slices (the
    same shapes and checks) and then given them; the inputs, which may be
    the caller's array, are copied as python-control copies them.
    """
    resp = control.TimeResponseData(t[:0], Y[:, :0], X[:, :0], u[:, :0], **kwargs)
    resp.t, resp.y, resp.x, resp.u = np.asarray(t), Y, X, np.array(u)
    return resp
