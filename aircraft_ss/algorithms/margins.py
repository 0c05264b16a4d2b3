"""Loop analysis of a feedback loop: disk margins, sensitivities, loop-at-a-point margins.

Generic, for any square loop transfer ``L`` (a python-control ``StateSpace``,
continuous or discrete time) closed in *negative* feedback, ``e = r - L e``
(the textbook convention and python-control's ``control.feedback``):

- :func:`loop_transfer`: the loop ``L`` of a plant and a controller broken at
  the plant input (``L = K P``) or output (``L = P K``), the signals matched
  by name, for either sign convention of the controller;
- :func:`disk_margins`: symmetric or skewed disk margins (Seiler, Packard and
  Gahinet, "An introduction to disk margins", IEEE Control Systems Magazine
  40(5), 2020, doi:10.1109/MCS.2020.3005277), loop-at-a-time (one channel
  perturbed, the others closed) and multiloop (every channel perturbed at
  once, independently), with the gain and phase margins the disk implies
  (:class:`DiskMargins`);
- :func:`sensitivity_sigma`: singular values of the sensitivity
  ``S = (I + L)^-1`` and the complementary sensitivity ``T = I - S`` over a
  frequency grid, with their peaks (:class:`LoopSensitivity`);
- :func:`aircraft_ss.algorithms.loopatpoint.loop_at_a_point` and
  :func:`~aircraft_ss.algorithms.loopatpoint.classical_margins` (their own
  module): the SISO loop seen with the loop broken at one named signal and
  every other channel closed, and its classical gain and phase margins.

Frequencies are rad/s in the calls and Hz in tables and plots; margins are
dimensionless gains (also in dB) and degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.optimize

from .._checks import frequencies, text_table
from ..results import Result, plot_axes

__all__ = [
    "DiskMargins",
    "LoopSensitivity",
    "loop_transfer",
    "disk_margins",
    "disk_gain_phase",
    "sensitivity_sigma",
]


# ---------------------------------------------------------------------------
# helpers


def _abcd(sys):
    return tuple(np.asarray(M, dtype=float) for M in (sys.A, sys.B, sys.C, sys.D))


def _check_loop(L, argument="L") -> control.StateSpace:
    if isinstance(L, control.TransferFunction):
        L = control.ss(L)
    if not isinstance(L, control.StateSpace):
        raise TypeError(f"{argument}: expected a control.StateSpace or TransferFunction loop, "
                        f"got {type(L).__name__}")
    if L.ninputs != L.noutputs:
        raise ValueError(f"{argument}: a loop transfer must be square, got {L.noutputs} outputs "
                         f"x {L.ninputs} inputs; build it with loop_transfer(plant, controller)")
    return L


def _skew(skew) -> float:
    s = float(skew)
    if not (math.isfinite(s) and -1.0 <= s <= 1.0):
        raise ValueError(f"skew: the disk skew sigma must be a real number in [-1, 1], got {skew!r}")
    return s


def _response(sys: control.StateSpace, omega: np.ndarray) -> np.ndarray:
    """Frequency response (F, p, m) of a StateSpace at ``omega`` (rad/s), continuous or discrete."""
    A, B, C, D = _abcd(sys)
    n = A.shape[0]
    if sys.isdtime(strict=True):
        s = np.exp(1j * omega * sys.dt)
    else:
        s = 1j * omega
    if n == 0:
        return np.broadcast_to(D.astype(complex), (omega.size,) + D.shape).copy()
    out = np.empty((omega.size,) + D.shape, dtype=complex)
    eye = np.eye(n)
    for start in range(0, omega.size, 256):
        z = s[start:start + 256]
        X = np.linalg.solve(z[:, None, None] * eye - A, np.broadcast_to(B, (z.size,) + B.shape))
        out[start:start + 256] = C @ X + D
    return out


def _closed_loop_poles(L: control.StateSpace) -> np.ndarray:
    """Poles of the negative-feedback loop ``(I + L)^-1``."""
    A, B, C, D = _abcd(L)
    Z = np.eye(D.shape[0]) + D
    if np.linalg.cond(Z) > 1e12:
        raise ValueError("L: I + D is singular, the feedback loop is not well posed")
    return np.linalg.eigvals(A - B @ np.linalg.solve(Z, C)) if A.size else np.zeros(0)


def _stable(poles, dt) -> bool:
    if poles.size == 0:
        return True
    if dt:
        return bool(np.abs(poles).max() < 1.0)
    return bool(poles.real.max() < 0.0)


def _default_grid(L: control.StateSpace, n: int = 1500) -> np.ndarray:
    """Log grid (rad/s) two decades around the loop's poles and zeros; to Nyquist if discrete."""
    A = np.asarray(L.A, dtype=float)
    p = np.linalg.eigvals(A) if A.size else np.zeros(0)
    dt = L.dt if L.isdtime(strict=True) else None
    if dt:
        p = np.log(p[np.abs(p) > 0].astype(complex)) / dt
    mag = np.abs(p)
    mag = mag[mag > 1e-9]
    lo = 0.01 * mag.min() if mag.size else 1e-2
    hi = 100.0 * mag.max() if mag.size else 1e2
    lo = min(lo, 1e-2)
    if dt:
        hi = math.pi / dt
        lo = min(lo, hi * 1e-6)
    w = np.logspace(math.log10(lo), math.log10(hi), n)
    # the static gain, where it is finite (no pole at s = 0 / z = 1)
    ref = np.eye(A.shape[0]) if dt else np.zeros_like(A)
    if A.size == 0 or np.linalg.cond(A - ref) < 1e12:
        w = np.r_[0.0, w]
    return w


def _at_infinity(L: control.StateSpace):
    """``L`` at infinite frequency (its D) for a continuous loop, else None."""
    if L.isdtime(strict=True):
        return None
    return np.asarray(L.D, dtype=complex)[None]


def _grid(L, omega):
    if omega is None:
        return _default_grid(L)
    w = frequencies(omega, "omega", non_negative=True)
    if L.isdtime(strict=True) and w[-1] > math.pi / L.dt * (1 + 1e-12):
        raise ValueError(f"omega: frequencies above the Nyquist frequency {math.pi / L.dt:.6g} "
                         f"rad/s of a loop sampled at dt = {L.dt:g} s")
    return w


def _sensitivity(Lw: np.ndarray) -> np.ndarray:
    eye = np.eye(Lw.shape[-1])
    return np.linalg.inv(eye + Lw)


def _refine_peak(fun, omega: np.ndarray, values: np.ndarray, nyquist=None):
    """Peak of a smooth function of frequency: the grid's largest, refined in log frequency."""
    k = int(np.argmax(values))
    best_w, best_v = float(omega[k]), float(values[k])
    lo = omega[max(k - 1, 0)]
    hi = omega[min(k + 1, omega.size - 1)]
    if hi > lo > 0:
        res = scipy.optimize.minimize_scalar(
            lambda x: -fun(np.array([math.exp(x)]))[0], bounds=(math.log(lo), math.log(hi)),
            method="bounded", options={"xatol": 1e-12})
        if -res.fun > best_v:
            best_w, best_v = math.exp(res.x), float(-res.fun)
    return best_w, best_v


def disk_gain_phase(alpha: float, skew: float = 0.0) -> tuple[float, float, float]:
    r"""The gain and phase margins implied by a disk margin.

    Parameters
    ----------
    alpha : float
        Disk margin (-), >= 0.
    skew : float, optional
        Skew ``sigma`` of the disk in [-1, 1] (-): 0 the symmetric disk
        (balanced gain increase and decrease), 1 the disk of ``S``
        (``alpha = 1/||S||_inf``), -1 that of ``T``.

    Returns
    -------
    gain_low, gain_high : float
        The gain interval (-): every real loop gain factor in
        ``[gain_low, gain_high]`` keeps the loop stable (``gain_high = inf``
        when the disk contains infinity; ``gain_low`` is floored at 0).
    phase : float
        Phase margin (deg): every phase change up to ``+-phase`` at unit
        gain keeps the loop stable (180 when the disk holds the whole unit
        circle).

    Notes
    -----
    The disk is :math:`D(\alpha, \sigma) = \{(1 + \tfrac{1-\sigma}{2}\delta) /
    (1 - \tfrac{1+\sigma}{2}\delta) : |\delta| \le \alpha\}`; its real-axis
    ends are the gains :math:`\delta = \mp\alpha`, and a unit-circle point
    :math:`e^{j\theta}` lies in it while
    :math:`\cos\theta \ge (2 - \alpha^2(a^2 + b^2)) / (2 + 2\alpha^2 a b)`,
    :math:`a = (1-\sigma)/2`, :math:`b = (1+\sigma)/2` (doi:10.1109/MCS.2020.3005277).
    For :math:`\sigma = 0`, :math:`\tan(\phi/2) = \alpha/2`.

    Examples
    --------
    >>> lo, hi, pm = disk_gain_phase(0.5)
    >>> print(f"{lo:.4f} {hi:.4f} {pm:.4f}")
    0.6000 1.6667 28.0725
    """
    if not (math.isfinite(alpha) and alpha >= 0):
        raise ValueError(f"alpha: a disk margin must be finite and >= 0, got {alpha!r}")
    s = _skew(skew)
    a, b = (1 - s) / 2, (1 + s) / 2
    low = max((1 - a * alpha) / (1 + b * alpha), 0.0)
    high = (1 + a * alpha) / (1 - b * alpha) if b * alpha < 1 else math.inf
    c = (2 - alpha ** 2 * (a * a + b * b)) / (2 + 2 * alpha ** 2 * a * b)
    phase = math.degrees(math.acos(min(max(c, -1.0), 1.0)))
    return low, high, phase


def _db(g):
    return 20 * math.log10(g) if g > 0 else -math.inf


def _mu_upper(M: np.ndarray, refine: bool = False) -> np.ndarray:
    """Upper bound of mu for independent complex scalar perturbations, per frequency.

    ``inf_D sigma_max(D M D^-1)`` over positive diagonal D, a convex function of
    ``log D``: Osborne balancing on the whole grid, then (``refine``) a local
    minimisation (golden section for two channels, Nelder-Mead restarted for
    more); the infimum equals mu for up to three channels (three full 1x1
    blocks, 2S + F <= 3)."""
    F, n, _ = M.shape
    if n == 1:
        return np.abs(M[:, 0, 0])
    d = np.ones((F, n))
    absM = np.abs(M)
    off = 1 - np.eye(n)
    for _ in range(40):
        S = absM * d[:, :, None] / d[:, None, :] * off
        r = np.sqrt((S ** 2).sum(axis=2))
        c = np.sqrt((S ** 2).sum(axis=1))
        tiny = 1e-300 + 1e-14 * (r + c)
        d = d * np.clip(np.sqrt((c + tiny) / (r + tiny)), 0.25, 4.0)
        d = np.clip(d / d[:, :1], 1e-17, 1e17)
    ub = np.linalg.svd(M * d[:, :, None] / d[:, None, :], compute_uv=False)[:, 0]
    if not refine:
        return ub
    for k in range(F):
        def smax(x, k=k):
            dd = np.exp(np.clip(np.r_[0.0, x], -40.0, 40.0))
            return np.linalg.svd(M[k] * dd[:, None] / dd[None, :], compute_uv=False)[0]

        x0 = np.log(d[k, 1:])
        if n == 2:
            res = scipy.optimize.minimize_scalar(lambda x: smax(np.array([x])),
                                                 bounds=(x0[0] - 40, x0[0] + 40), method="bounded",
                                                 options={"xatol": 1e-10})
            val = float(res.fun)
        else:
            val, x = ub[k], x0
            for _ in range(4):
                res = scipy.optimize.minimize(smax, x, method="Nelder-Mead",
                                              options={"xatol": 1e-9, "fatol": 1e-14,
                                                       "maxiter": 2000, "initial_simplex":
                                                       x + np.vstack([np.zeros(n - 1), np.eye(n - 1)])})
                if res.fun > val - 1e-13 * max(val, 1e-300):
                    val = min(val, float(res.fun))
                    break
                val, x = float(res.fun), res.x
        ub[k] = min(ub[k], val)
    return ub


# ---------------------------------------------------------------------------
# loop transfer


def loop_transfer(plant: control.StateSpace, controller: control.StateSpace, at: str = "input",
                  feedback: int = -1) -> control.StateSpace:
    r"""The loop transfer of a plant and a controller, broken at the plant input or output.

    Parameters
    ----------
    plant : control.StateSpace
        The plant; it must have an output named after every controller input
        and an input named after every controller output (other signals are
        left out).
    controller : control.StateSpace
        The controller, same time base as the plant.
    at : {"input", "output"}, optional
        Where the loop is broken: at the plant input (the controller's
        outputs, ``L = K P``, default) or at the plant output (the
        controller's inputs, ``L = P K``).
    feedback : {-1, +1}, optional
        The controller's sign convention: -1 (default, python-control's
        ``control.feedback``) for ``u = -K y``; +1 for ``u = +K y`` (a
        controller that carries its sign, as every controller of the active
        gear does).

    Returns
    -------
    control.StateSpace
        The loop ``L`` for *negative* feedback (``e = r - L e``), square;
        inputs and outputs named after the signals at the break (e.g.
        ``"u_n"`` ... at the input); for ``feedback=+1`` the sign is folded
        in, ``L = -K P``.

    Raises
    ------
    ValueError
        For a controller signal the plant lacks, a bad ``at`` or ``feedback``.

    Examples
    --------
    >>> import control
    >>> P = control.ss(-1.0, 1.0, 1.0, 0.0, inputs="u", outputs="y")
    >>> K = control.ss([], [], [], [[-2.0]], inputs="y", outputs="u")   # u = -2 y, sign carried
    >>> L = loop_transfer(P, K, feedback=+1)
    >>> L.input_labels, float(L.dcgain())
    (['u'], 2.0)
    """
    if at not in ("input", "output"):
        raise ValueError(f"at: must be 'input' or 'output', got {at!r}")
    if feedback not in (-1, 1):
        raise ValueError(f"feedback: must be -1 (u = -K y) or +1 (u = +K y), got {feedback!r}")
    missing = [y for y in controller.input_labels if y not in plant.output_labels]
    missing += [u for u in controller.output_labels if u not in plant.input_labels]
    if missing:
        raise ValueError(f"controller: signal(s) {', '.join(map(repr, missing))} are not plant "
                         f"signals; the plant has inputs {', '.join(plant.input_labels)} and "
                         f"outputs {', '.join(plant.output_labels)}")
    ys, us = list(controller.input_labels), list(controller.output_labels)
    P = plant[ys, us]
    K = controller if feedback == -1 else -controller
    if at == "input":
        L = control.series(P, K)
        labels = us
    else:
        L = control.series(K, P)
        labels = ys
    A, B, C, D = _abcd(L)
    return control.ss(A, B, C, D, L.dt, inputs=labels, outputs=labels,
                      name=f"L_{at}")


# ---------------------------------------------------------------------------
# disk margins


@dataclass(frozen=True, eq=False)
class DiskMargins(Result):
    """Disk margins of a loop: loop-at-a-time per channel and multiloop.

    Attributes
    ----------
    channels : tuple of str
        The loop's channels (the signals at the break).
    skew : float
        The disk skew ``sigma`` (-).
    alpha : ndarray, shape (m,)
        Loop-at-a-time disk margin of each channel (-): that channel alone
        perturbed, the others closed.
    gain_margin : ndarray, shape (m, 2)
        The gain interval (-) each channel's disk implies.
    phase_margin : ndarray, shape (m,)
        The phase margin (deg) each channel's disk implies.
    frequency : ndarray, shape (m,)
        Where each channel's margin is smallest (rad/s).
    multiloop_alpha : float
        Multiloop disk margin (-): independent perturbations in all
        channels at once (a guaranteed lower bound, from an upper bound of
        mu; exact for up to three channels).
    multiloop_gain_margin : tuple of float
    multiloop_phase_margin : float
        deg.
    multiloop_frequency : float
        rad/s.
    location : str
        What the loop is (``"input"``, ``"output"``, ``"loop"``), for titles.
    stable : bool
        Whether the nominal closed loop is stable (margins are zero if not).
    omega : ndarray
        The grid (rad/s) of the curves.
    channel_curves : ndarray, shape (m, F)
        ``1 / |S_ii + (sigma - 1)/2|`` over ``omega``: each channel's disk
        margin at each frequency.
    multiloop_curve : ndarray, shape (F,)
        ``1 / mu(S + (sigma - 1)/2 I)`` over ``omega``.
    """

    channels: tuple
    skew: float
    alpha: np.ndarray
    gain_margin: np.ndarray
    phase_margin: np.ndarray
    frequency: np.ndarray
    multiloop_alpha: float
    multiloop_gain_margin: tuple
    multiloop_phase_margin: float
    multiloop_frequency: float
    location: str = "loop"
    stable: bool = True
    omega: np.ndarray = field(default=None, repr=False)
    channel_curves: np.ndarray = field(default=None, repr=False)
    multiloop_curve: np.ndarray = field(default=None, repr=False)

    def table(self) -> list[dict]:
        """One row per channel, then the multiloop row.

        Returns
        -------
        list of dict
            ``channel``, ``alpha`` (-), ``gain_low``, ``gain_high`` (-),
            ``gain_low_db``, ``gain_high_db`` (dB), ``phase_deg`` (deg),
            ``frequency_hz`` (Hz); the last row has ``channel = "multiloop"``.
        """
        rows = []
        items = [(c, a, g, p, w) for c, a, g, p, w in zip(
            self.channels, self.alpha, self.gain_margin, self.phase_margin, self.frequency)]
        items.append(("multiloop", self.multiloop_alpha, self.multiloop_gain_margin,
                      self.multiloop_phase_margin, self.multiloop_frequency))
        for c, a, g, p, w in items:
            rows.append({"channel": c, "alpha": float(a), "gain_low": float(g[0]),
                         "gain_high": float(g[1]), "gain_low_db": _db(g[0]),
                         "gain_high_db": _db(g[1]), "phase_deg": float(p),
                         "frequency_hz": float(w) / (2 * math.pi)})
        return rows

    def text(self) -> str:
        """The margins as a text table (dB, deg, Hz).

        Returns
        -------
        str
        """
        rows = [(r["channel"], f"{r['alpha']:.4f}", f"{r['gain_low_db']:+.2f}",
                 f"{r['gain_high_db']:+.2f}", f"{r['phase_deg']:.2f}", f"{r['frequency_hz']:.3g}")
                for r in self.table()]
        head = (f"disk margins at the {self.location} (skew {self.skew:g})"
                + ("" if self.stable else " -- the nominal loop is UNSTABLE") + "\n")
        return head + text_table(("channel", "alpha", "gain low (dB)", "gain high (dB)",
                                  "phase (deg)", "at (Hz)"), rows)


def disk_margins_plot(result, *, ax=None, fig=None):
    """The disk margin against frequency: each channel and the multiloop.

    Parameters
    ----------
    result : DiskMargins
        What to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
        The disk margin (-) at each frequency (Hz), log-log, one line per
        channel (loop-at-a-time) and a black line for the multiloop
        margin; the smallest values marked.
    """
    from ..plotting import STYLES, control_plot

    ax = plot_axes(ax, fig)
    f = result.omega / (2 * math.pi)
    lines = []
    for k, c in enumerate(result.channels):
        color, ls, _ = STYLES[k % len(STYLES)]
        lines.extend(ax.loglog(f, result.channel_curves[k], color=color, ls=ls, lw=1.0, label=c))
        lines.extend(ax.plot([result.frequency[k] / (2 * math.pi)], [result.alpha[k]], "o",
                             color=color, ms=4))
    lines.extend(ax.loglog(f, result.multiloop_curve, color="k", lw=1.5, label="multiloop"))
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("disk margin alpha (-)")
    ax.set_title(f"disk margins at the {result.location}, skew {result.skew:g} [disk_margins]",
                 fontsize="medium")
    ax.grid(alpha=0.3, which="both")
    legend = ax.legend(fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def disk_margins(L, skew: float = 0.0, omega=None, *, location: str = "loop") -> DiskMargins:
    r"""Disk margins of a negative-feedback loop, loop-at-a-time and multiloop.

    Parameters
    ----------
    L : control.StateSpace or control.TransferFunction
        Square loop transfer, negative feedback (:func:`loop_transfer`);
        continuous or discrete time.
    skew : float, optional
        Disk skew ``sigma`` in [-1, 1] (-); default 0 (the symmetric disk).
    omega : array_like, optional
        Frequency grid (rad/s); default 1500 log-spaced points from two
        decades below the slowest to two above the fastest pole (to the
        Nyquist frequency for a discrete loop). Each peak is refined between
        its grid neighbours.
    location : str, optional
        A word for the break point (``"input"``, ``"output"``), for tables.

    Returns
    -------
    DiskMargins

    Raises
    ------
    ValueError
        For a non-square loop, a skew outside [-1, 1] or a bad grid.

    Notes
    -----
    With :math:`S = (I + L)^{-1}`, the loop stays stable for every
    multiplicative perturbation of the channel gains in the disk
    :math:`D(\alpha, \sigma)` (:func:`disk_gain_phase`) while
    :math:`\alpha < \alpha_{max}`,

    .. math::

        \alpha_{max} = 1 \Big/ \sup_\omega \mu_\Delta\big(S(j\omega) + \tfrac{\sigma - 1}{2} I\big),

    :math:`\mu_\Delta` the structured singular value for a diagonal
    complex perturbation (doi:10.1109/MCS.2020.3005277). One channel at a
    time the structure is a single scalar and
    :math:`\mu = |S_{ii} + (\sigma - 1)/2|`; for a SISO loop
    :math:`\alpha_{max} = 1/\|S + (\sigma-1)/2\|_\infty`. The multiloop
    :math:`\mu` is bounded above by :math:`\min_D \bar\sigma(D M D^{-1})`
    (balancing, then a local minimisation at the worst frequencies), so the
    reported multiloop margin is a guaranteed lower bound, exact for up to
    three channels. An unstable nominal loop has zero margins.

    Examples
    --------
    ``L = 4 / (s (s + 1))``: :math:`\alpha = 2/\sqrt{1 + 4k}` with
    :math:`k = 4`, at :math:`\omega = \sqrt k`:

    >>> import control
    >>> dm = disk_margins(control.tf(4, [1, 1, 0]))
    >>> print(f"{dm.alpha[0]:.6f} {2 / 17 ** 0.5:.6f} {dm.frequency[0]:.4f}")
    0.485071 0.485071 2.0000
    """
    L = _check_loop(L)
    sigma = _skew(skew)
    w = _grid(L, omega)
    m = L.ninputs
    channels = tuple(L.input_labels)
    dt = L.dt if L.isdtime(strict=True) else None
    stable = _stable(_closed_loop_poles(L), dt)
    shift = (sigma - 1) / 2

    def Mw(omega_):
        return _sensitivity(_response(L, omega_)) + shift * np.eye(m)

    M = Mw(w)
    curves = 1.0 / np.maximum(np.abs(np.diagonal(M, axis1=1, axis2=2)).T, 1e-300)
    alpha, freq = np.zeros(m), np.zeros(m)
    for i in range(m):
        wi, peak = _refine_peak(lambda x, i=i: np.abs(Mw(x)[:, i, i]), w, 1.0 / curves[i])
        alpha[i], freq[i] = (1.0 / peak, wi) if stable else (0.0, wi)
    mu = _mu_upper(M)
    refined = np.zeros(mu.size, bool)
    for _ in range(100):                      # refine the bound where the peak is, until it stays
        k = int(np.argmax(mu))
        todo = [j for j in (k - 1, k, k + 1) if 0 <= j < mu.size and not refined[j]]
        if not todo:
            break
        mu[todo] = _mu_upper(M[todo], refine=True)
        refined[todo] = True
    wml, peak = _refine_peak(lambda x: _mu_upper(Mw(x), refine=True), w, mu)
    Linf = _at_infinity(L)
    if Linf is not None:                      # the supremum may be approached at infinity
        Minf = _sensitivity(Linf) + shift * np.eye(m)
        for i in range(m):
            if abs(Minf[0, i, i]) > 1.0 / max(alpha[i], 1e-300) and stable:
                alpha[i], freq[i] = 1.0 / abs(Minf[0, i, i]), math.inf
        mu_inf = float(_mu_upper(Minf, refine=True)[0])
        if mu_inf > peak:
            wml, peak = math.inf, mu_inf
    ml = 1.0 / peak if stable else 0.0
    gm = np.array([disk_gain_phase(a, sigma)[:2] for a in alpha])
    pm = np.array([disk_gain_phase(a, sigma)[2] for a in alpha])
    g_lo, g_hi, g_pm = disk_gain_phase(ml, sigma)
    return DiskMargins(channels, sigma, alpha, gm, pm, freq, ml, (g_lo, g_hi), g_pm, wml,
                       location, stable, w, curves, 1.0 / np.maximum(mu, 1e-300))


# ---------------------------------------------------------------------------
# sensitivities


@dataclass(frozen=True, eq=False)
class LoopSensitivity(Result):
    """Singular values of the sensitivity and complementary sensitivity over frequency.

    Attributes
    ----------
    omega : ndarray, shape (F,)
        Frequencies (rad/s).
    sigma_S, sigma_T : ndarray, shape (F, m)
        Singular values of ``S = (I + L)^-1`` and ``T = L (I + L)^-1`` (-),
        largest first.
    peak_S, peak_T : float
        Their peaks (H-infinity norms on the grid, refined; -).
    frequency_S, frequency_T : float
        Where the peaks are (rad/s).
    channels : tuple of str
    location : str
    """

    omega: np.ndarray
    sigma_S: np.ndarray
    sigma_T: np.ndarray
    peak_S: float
    peak_T: float
    frequency_S: float
    frequency_T: float
    channels: tuple = ()
    location: str = "loop"

    def table(self) -> list[dict]:
        """The two peaks as table rows.

        Returns
        -------
        list of dict
            ``function`` (``"S"``, ``"T"``), ``peak`` (-), ``peak_db`` (dB),
            ``frequency_hz`` (Hz).
        """
        return [{"function": k, "peak": float(p), "peak_db": _db(p), "frequency_hz": w / (2 * math.pi)}
                for k, p, w in (("S", self.peak_S, self.frequency_S),
                                ("T", self.peak_T, self.frequency_T))]

    def text(self) -> str:
        """The peaks as text.

        Returns
        -------
        str
        """
        rows = [(r["function"], f"{r['peak']:.4f}", f"{r['peak_db']:+.2f}", f"{r['frequency_hz']:.3g}")
                for r in self.table()]
        return (f"sensitivity peaks at the {self.location}\n"
                + text_table(("", "peak (-)", "peak (dB)", "at (Hz)"), rows))


def loop_sensitivity_plot(result, *, ax=None, fig=None):
    """Singular values of S and T (dB) against frequency (Hz).

    Parameters
    ----------
    result : LoopSensitivity
        What to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
        Largest and smallest singular value of ``S`` (solid, dashed) and
        ``T`` (second colour), in dB, against frequency in Hz.
    """
    from ..plotting import control_plot

    ax = plot_axes(ax, fig)
    f = result.omega / (2 * math.pi)
    lines = []
    for sv, color, name in ((result.sigma_S, "C0", "S"), (result.sigma_T, "C1", "T")):
        db = 20 * np.log10(np.maximum(sv, 1e-300))
        lines.extend(ax.semilogx(f, db[:, 0], color=color, lw=1.2, label=f"max sigma({name})"))
        if sv.shape[1] > 1:
            lines.extend(ax.semilogx(f, db[:, -1], color=color, ls="--", lw=0.8,
                                     label=f"min sigma({name})"))
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("singular value (dB)")
    ax.set_title(f"sensitivity S and complementary sensitivity T at the {result.location} "
                 "[sensitivity_sigma]", fontsize="medium")
    ax.grid(alpha=0.3, which="both")
    legend = ax.legend(fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def sensitivity_sigma(L, omega=None, *, location: str = "loop") -> LoopSensitivity:
    r"""Singular values of ``S = (I + L)^-1`` and ``T = I - S`` over a frequency grid.

    Parameters
    ----------
    L : control.StateSpace or control.TransferFunction
        Square loop transfer, negative feedback.
    omega : array_like, optional
        Frequencies (rad/s); default as :func:`disk_margins`.
    location : str, optional
        A word for the break point, for tables and titles.

    Returns
    -------
    LoopSensitivity

    Examples
    --------
    ``L = 1/s``: :math:`|S| = \omega/\sqrt{1+\omega^2}` and
    :math:`|T| = 1/\sqrt{1+\omega^2}`, both at most 1:

    >>> import control
    >>> r = sensitivity_sigma(control.tf(1, [1, 0]), omega=[1.0])
    >>> print(f"{r.sigma_S[0, 0]:.6f} {r.sigma_T[0, 0]:.6f}")
    0.707107 0.707107
    """
    L = _check_loop(L)
    w = _grid(L, omega)
    m = L.ninputs

    def sv(x, which):
        S = _sensitivity(_response(L, x))
        return np.linalg.svd(S if which == "S" else np.eye(m) - S, compute_uv=False)

    sS, sT = sv(w, "S"), sv(w, "T")
    if omega is None:
        wS, pS = _refine_peak(lambda x: sv(x, "S")[:, 0], w, sS[:, 0])
        wT, pT = _refine_peak(lambda x: sv(x, "T")[:, 0], w, sT[:, 0])
    else:
        wS, pS = float(w[sS[:, 0].argmax()]), float(sS[:, 0].max())
        wT, pT = float(w[sT[:, 0].argmax()]), float(sT[:, 0].max())
    return LoopSensitivity(w, sS, sT, pS, pT, wS, wT, tuple(L.input_labels), location)
