"""ISO 2631-1 comfort evaluation of an acceleration record: a_w, crest factor, MTVV, VDV, labels and health zones."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import control
import numpy as np
from scipy import integrate

from .._checks import non_negative, number, suggest, time_grid, uniform_grid
from ..results import Result
from .weightings import _HEALTH_K, _canonical_name, _check_signal, _gain, running_rms, weighted_response

__all__ = ['sampling_loss', 'COMFORT_SCALE', 'HGCZ_LOWER_8H', 'HGCZ_UPPER_8H', 'HGCZ_B2_LOWER_8H', 'HGCZ_B2_UPPER_8H',
           'caution_zone', 'ComfortResult', 'third_octave_bands', 'evaluate', 'comfort_label', 'health_zone']


@dataclass(frozen=True)
class ComfortResult(Result):
    """Weighted metrics of one acceleration record (ISO 2631-1).

    Attributes
    ----------
    weighting : str
        Weighting used (``"Wk"`` or ``"Wd"``).
    a_w : float
        Frequency-weighted r.m.s. acceleration (m/s^2), eq. (1).
    mtvv : float
        Maximum transient vibration value (m/s^2): maximum of the 1 s
        running r.m.s., eqs. (4), (5).
    vdv : float
        Fourth-power vibration dose value (m/s^1.75), eq. (6).
    peak : float
        Largest absolute weighted acceleration (m/s^2).
    crest_factor : float or None
        ``peak / a_w`` (dimensionless); None (undefined) for a record whose
        weighted acceleration is zero, as are ``mtvv_ratio`` and ``vdv_ratio``.
    duration : float
        Length T (s) of the evaluated part of the record.
    settle : float
        Time (s) left out at the start of the record.
    advice : tuple of str
        Reasons, if any, to report MTVV or VDV besides ``a_w`` (6.2.1,
        6.3.3); empty when the basic method suffices.
    comfort : str
        Annex C verbal label of ``a_w``, see :func:`comfort_label`.
    exposure : float or None
        Daily exposure duration (s) given to :func:`evaluate`.
    health_k : float
        Multiplying factor k applied to ``a_w`` for health (1.0 for ``Wk``,
        1.4 for ``Wd``).
    health : str or None
        Annex B caution zone of ``health_k * a_w`` for ``exposure``
        (``"below"``, ``"within"``, ``"above"``), ``None`` without exposure.
    response : control.TimeResponseData
        The weighted signal (not shown in ``repr``).
    running : control.TimeResponseData
        The 1 s running r.m.s. (not shown in ``repr``).
    unweighted : control.TimeResponseData
        The evaluated part of the unweighted record (not shown in ``repr``).
    """

    weighting: str
    a_w: float
    mtvv: float
    vdv: float
    peak: float
    crest_factor: float
    duration: float
    settle: float
    advice: tuple[str, ...]
    comfort: str
    exposure: float | None = None
    health_k: float = 1.0
    health: str | None = None
    response: control.TimeResponseData | None = field(
        default=None, repr=False, compare=False)
    running: control.TimeResponseData | None = field(
        default=None, repr=False, compare=False)
    unweighted: control.TimeResponseData | None = field(
        default=None, repr=False, compare=False)

    @property
    def mtvv_ratio(self):
        """MTVV / a_w (dimensionless); ISO 2631-1 eq. (7) limit 1.5; None when a_w = 0."""
        return self.mtvv / self.a_w if self.a_w > 0 else None

    @property
    def vdv_ratio(self):
        """VDV / (a_w T^(1/4)) (dimensionless); eq. (8) limit 1.75; None when a_w = 0."""
        d = self.a_w * self.duration ** 0.25
        return self.vdv / d if d > 0 else None

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        if self.a_w == 0:
            return "\n".join([
                f"ISO 2631-1 evaluation ({self.weighting}, T = {self.duration:.4g} s)",
                "  a_w                    0 m/s^2   (the weighted record is zero)",
                "  MTVV, VDV, peak        0",
                "  crest factor, MTVV/a_w, VDV/(a_w T^1/4): undefined (a_w = 0)",
                *([f"  health        {self.health} the caution zone", self._zones()]
                  if self.health else []),
                "  advice:       none (nothing to evaluate)"])
        lines = [
            f"ISO 2631-1 evaluation ({self.weighting}, T = "
            f"{self.duration:.4g} s"
            + (f" after {self.settle:.4g} s settling)" if self.settle
               else ")"),
            f"  a_w           {self.a_w:10.4g} m/s^2   ({self.comfort})",
            f"  MTVV          {self.mtvv:10.4g} m/s^2   "
            f"(MTVV/a_w = {self.mtvv_ratio:.2f})",
            f"  VDV           {self.vdv:10.4g} m/s^1.75 "
            f"(VDV/(a_w T^1/4) = {self.vdv_ratio:.2f})",
            f"  peak          {self.peak:10.4g} m/s^2   "
            f"(crest factor {self.crest_factor:.2f})",
        ]
        if self.health is not None:
            lines.append(
                f"  health        {self.health} the caution zone "
                f"(k = {self.health_k:g}, exposure "
                f"{self.exposure / 3600:.4g} h, Annex B eq. B.1)")
            lines.append(self._zones())
        if self.advice:
            lines.append("  advice:")
            lines.extend(f"    - {a}" for a in self.advice)
        else:
            lines.append("  advice:       basic method (a_w) sufficient")
        return "\n".join(lines)

    def _zones(self):
        """Both Annex B zones at this exposure, and where ``k a_w`` falls."""
        parts = []
        for eq in ("B.1", "B.2"):
            lo, hi = caution_zone(self.exposure, eq)
            parts.append(f"eq. {eq} {lo:.3g}-{hi:.3g} m/s^2 "
                         f"({health_zone(self.health_k * self.a_w, self.exposure, eq)})")
        return "  zones         " + "; ".join(parts) + " (ISO 2631-1 Annex B, Fig. B.1)"

    def third_octave(self):
        """One-third-octave band r.m.s. of the evaluated record, unweighted and weighted.

        Returns
        -------
        f : ndarray
            Band centre frequencies (Hz), ``10^(k/10)``, 0.5-80 Hz.
        unweighted, weighted : ndarray
            Band r.m.s. accelerations (m/s^2); the weighted bands come from
            the weighted signal, so their root sum of squares is ``a_w``
            (up to the energy outside 0.45-90 Hz).

        Raises
        ------
        ValueError
            If the result holds no signals (made by hand).
        """
        if self.unweighted is None or self.response is None:
            raise ValueError("third_octave: this result holds no signals; use evaluate()")
        t = np.asarray(self.unweighted.time)
        start = self.response.time.size - t.size
        f, un = third_octave_bands(t, np.asarray(self.unweighted.outputs).ravel())
        _, wt = third_octave_bands(t, np.asarray(self.response.outputs).ravel()[start:])
        return f, un, wt

    def plot_spectrum(self, ax=None):
        """One-third-octave band spectra, weighted and unweighted, against the comfort bands.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure is made if omitted.

        Returns
        -------
        control.ControlPlot
            Band r.m.s. (m/s^2, log) against band centre frequency (Hz,
            log): unweighted and weighted steps, the overall ``a_w``, and the
            lower limits of the ISO 2631-1 Annex C reactions (a single band
            at such a level alone brings ``a_w`` to it).
        """
        from ..plotting import control_plot, new_axes

        f, un, wt = self.third_octave()
        ax = new_axes(ax, figsize=(8, 4.2))
        lines = []
        lines.extend(ax.step(f, un, where="mid", color="0.4", ls="--", lw=1.1,
                             label="unweighted band r.m.s."))
        lines.extend(ax.step(f, wt, where="mid", color="C0", lw=1.5,
                             label=f"{self.weighting}-weighted band r.m.s."))
        lines.append(ax.axhline(self.a_w, color="k", lw=1.0, ls="-.",
                                label=f"overall a_w = {self.a_w:.3g} m/s²"))
        for k, (lo, _, label) in enumerate(COMFORT_SCALE[1:]):
            lines.append(ax.axhline(lo, color="C3", lw=0.6, ls=":", alpha=0.5 + 0.1 * k))
            ax.text(f[0] / 1.15, lo, f"{lo:g} m/s²: {label}", fontsize=7, va="bottom",
                    color="C3")
        ax.set_xscale("log")
        ax.set_yscale("log")
        positive = np.concatenate([un[un > 0], wt[wt > 0]])
        low = float(positive.min()) if positive.size else 1e-3
        ax.set_ylim(max(low / 2, 1e-4), max(3.0, float(np.max(un, initial=0)) * 2))
        ax.set_xlim(f[0] / 1.2, f[-1] * 1.2)
        ax.set_xlabel("one-third-octave band centre frequency (Hz)")
        ax.set_ylabel("band r.m.s. acceleration (m/s²)")
        ax.set_title("one-third-octave spectrum against the ISO 2631-1 Annex C comfort levels",
                     fontsize="medium")
        ax.grid(True, which="both", alpha=0.3)
        legend = ax.legend(loc="lower left", fontsize="small")
        return control_plot([lines], [[ax]], ax.figure, legend)

    _units = {"a_w": "m/s^2", "mtvv": "m/s^2", "vdv": "m/s^1.75", "peak": "m/s^2", "crest_factor": "-",
              "duration": "s", "settle": "s", "exposure": "s", "health_k": "-"}

    def verdicts(self) -> list[str]:
        """The comfort label (Annex C), the health zone (Annex B) where an exposure was given, the advice.

        Returns
        -------
        list of str
        """
        out = [f"comfort: {self.comfort} (ISO 2631-1 Annex C)"]
        if self.health is not None:
            out.append(f"health: {self.health} the caution zone (ISO 2631-1 Annex B)")
        return out + list(self.advice)


def comfort_result_plot(result, *, ax=None, fig=None):
    """The running r.m.s. (MTVV history) with the MTVV marked.

    Parameters
    ----------
    result : ComfortResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; a new figure is made if omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One axes, time (s) against acceleration (m/s^2): the weighted
        signal (faint), its 1 s running r.m.s. (eq. (4)), the MTVV marked
        where it occurs, ``a_w`` as a dashed line and the end of the
        settling time, if any, as a vertical line.
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig, figsize=(9, 4.4))
    lines = []
    if result.response is not None:
        lines.extend(ax.plot(result.response.time, np.asarray(result.response.outputs).ravel(),
                             lw=0.4, color="0.7",
                             label=f"{result.weighting}-weighted acceleration"))
    if result.running is not None:
        t0, r = result.running.time, np.asarray(result.running.outputs).ravel()
        lines.extend(ax.plot(t0, r, color="C0", lw=1.4, label="1 s running r.m.s. a_w(t0)"))
        k = int(np.argmax(r))
        lines.extend(ax.plot([t0[k]], [r[k]], "v", color="C3", ms=9,
                             label=f"MTVV = {result.mtvv:.3g} m/s² at t0 = {t0[k]:.3g} s"))
    if result.settle and result.response is not None:
        lines.append(ax.axvline(result.response.time[0] + result.settle, color="0.5",
                                lw=0.8, label=f"end of {result.settle:g} s settling"))
    lines.append(ax.axhline(result.a_w, ls="--", color="k",
                            label=f"a_w = {result.a_w:.3g} m/s² ({result.comfort})"))
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{result.weighting}-weighted acceleration (m/s²)")
    ax.set_title(f"ISO 2631-1 running r.m.s. (MTVV/a_w = {result.mtvv_ratio:.2f})",
                 fontsize="medium")
    ax.grid(alpha=0.3)
    legend = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3,
                       fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def third_octave_bands(t, a, f_range=(0.5, 80.0)):
    r"""One-third-octave band r.m.s. of a record, from its discrete Fourier transform.

    Parameters
    ----------
    t : array_like
        Uniformly spaced, increasing sample times (s).
    a : array_like
        Signal (any unit; m/s^2 here) at those times.
    f_range : (float, float), optional
        Lowest and highest band centre (Hz), default 0.5-80 Hz (the range of
        ISO 2631-1 for comfort).

    Returns
    -------
    f : ndarray
        Band centres ``10^(k/10)`` (Hz), base-10 one-third octaves.
    rms : ndarray
        r.m.s. of the signal in each band (unit of ``a``).

    Notes
    -----
    By Parseval, the mean square of the record is the sum of its one-sided
    periodogram; band ``k`` holds the bins with ``f_c 10^{-1/20} <= f <
    f_c 10^{1/20}``, so the bands tile the axis and the root sum of squares
    of all bands is the r.m.s. within them. Resolution is ``1/T``: bands
    narrower than a few bins (below about ``5/T`` Hz) are coarse.

    Examples
    --------
    >>> t = np.arange(0.0, 20.0, 1e-3)
    >>> f, rms = third_octave_bands(t, np.sin(2 * np.pi * 5.0 * t))
    >>> round(float(f[np.argmax(rms)]), 3), round(float(rms.max()), 3)
    (5.012, 0.707)
    """
    t, dt = uniform_grid("t", t, "s", "a one-third-octave spectrum needs a uniform grid")
    a = _check_signal(a, t.size)
    lo, hi = (float(v) for v in f_range)
    if not (0 < lo < hi):
        raise ValueError(f"f_range must be (low, high) with 0 < low < high (Hz), got {f_range!r}")
    k = np.arange(math.ceil(10 * math.log10(lo) - 1e-9), math.floor(10 * math.log10(hi) + 1e-9) + 1)
    fc = 10.0 ** (k / 10)
    n = a.size
    spec = np.abs(np.fft.rfft(a)) ** 2 / n ** 2
    spec[1:] *= 2
    if n % 2 == 0:
        spec[-1] /= 2
    freqs = np.fft.rfftfreq(n, dt)
    edges = np.concatenate([fc * 10 ** (-1 / 20), [fc[-1] * 10 ** (1 / 20)]])
    idx = np.searchsorted(edges, freqs, side="right") - 1
    ok = (idx >= 0) & (idx < fc.size)
    ms = np.bincount(idx[ok], weights=spec[ok], minlength=fc.size)
    return fc, np.sqrt(ms)


#: Thresholds of ISO 2631-1 above which the basic method may underestimate
#: the effects: crest factor (6.2.1), eq. (7) MTVV ratio, eq. (8) VDV ratio.
_CREST_LIMIT, _MTVV_LIMIT, _VDV_LIMIT = 9.0, 1.5, 1.75


#: Estimated loss of a_w to the linear interpolation between samples above
#: which :func:`evaluate` warns, and above which it refuses the record.
SAMPLING_LOSS_WARNING, SAMPLING_LOSS_ERROR = 0.01, 0.10


def sampling_loss(t, a, weighting="Wk"):
    r"""Estimated fraction of ``a_w`` lost to the linear interpolation between samples.

    Parameters
    ----------
    t : array_like
        Uniformly spaced sample times (s).
    a : array_like
        Acceleration (m/s^2) at ``t``.
    weighting : {"Wk", "Wd"}, optional

    Returns
    -------
    float
        ``1 - sqrt(sum P sinc^4(f h) / sum P)`` (-), with ``P`` the weighted
        power spectrum of the record (its DFT times :math:`|W|^2`) and ``h``
        the step: the first-order hold passes a sine of frequency ``f`` with
        gain :math:`\mathrm{sinc}^2(f h)` (see :func:`weighted_response`). 0 for a
        record without weighted power.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 1 / 20)                    # 20 Hz sampling
    >>> round(sampling_loss(t, np.sin(2 * np.pi * 5.0 * t)), 2)   # sinc^2(1/4) = 0.81
    0.19
    """
    name = _canonical_name(weighting, "weighting")
    t, dt = time_grid("t", t)
    a = _check_signal(a, t.size)
    spec = np.fft.rfft(a - a.mean())
    f = np.fft.rfftfreq(a.size, dt)
    P = np.abs(spec) ** 2 * _gain(name, f) ** 2
    total = float(P.sum())
    if not total > 0:
        return 0.0
    return float(1.0 - math.sqrt(float((P * np.sinc(f * dt) ** 4).sum()) / total))


def _check_sampling(name, dt, a):
    loss = sampling_loss(np.arange(a.size) * dt, a, name)
    if loss <= SAMPLING_LOSS_WARNING:
        return
    # the rate at which the loss would fall to the warning level: loss ~ (pi f h)^2 / 3 * 2
    need = 1.0 / dt * math.sqrt(loss / SAMPLING_LOSS_WARNING)
    text = (f"t: sampled at {1 / dt:.4g} Hz the record's {name}-weighted content is "
            f"interpolated between samples, losing about {100 * loss:.2g} % of a_w")
    if loss > SAMPLING_LOSS_ERROR:
        raise ValueError(f"{text}: the result would be meaningless; sample at {need:.3g} Hz "
                         f"or faster")
    warnings.warn(f"{text}: the result is approximate; sample at {need:.3g} Hz or faster",
                  RuntimeWarning, stacklevel=3)


def _advice(crest, mtvv_ratio, vdv_ratio):
    if crest is None:
        return ()
    out = []
    if crest > _CREST_LIMIT:
        out.append(f"crest factor {crest:.3g} > {_CREST_LIMIT:g}: the basic "
                   "method may underestimate the effects; report MTVV or "
                   "VDV as well (ISO 2631-1, 6.2.1)")
    if mtvv_ratio > _MTVV_LIMIT:
        out.append(f"MTVV/a_w = {mtvv_ratio:.3g} > {_MTVV_LIMIT:g}: report "
                   "MTVV as well (ISO 2631-1, 6.3.3, eq. (7))")
    if vdv_ratio > _VDV_LIMIT:
        out.append(f"VDV/(a_w T^1/4) = {vdv_ratio:.3g} > {_VDV_LIMIT:g}: "
                   "report VDV as well (ISO 2631-1, 6.3.3, eq. (8))")
    return tuple(out)


def _record(t, a):
    """``(t, a)`` of a record given as arrays or as a time response and an output name."""
    if not (hasattr(t, "time") and hasattr(t, "output_labels")):
        if a is None:
            raise TypeError("evaluate: give the times t and the acceleration a (m/s^2), or a time "
                            "response and the name of its output")
        return t, a
    labels = list(t.output_labels)
    y = np.asarray(t.y)
    if y.ndim == 3:
        if y.shape[1] != 1:
            raise ValueError(f"a: the response has {y.shape[1]} traces; evaluate one "
                             f"(response.y[i, k, :] with its time)")
        y = y[:, 0, :]
    y = y.reshape(len(labels), -1)
    if a is None:
        if len(labels) != 1:
            raise ValueError(f"a: the response has {len(labels)} outputs; name the one to "
                             f"evaluate ({', '.join(labels)})")
        return t.time, y[0]
    if not isinstance(a, str):
        raise TypeError(f"a: with a time response, give the name of an output, got "
                        f"{type(a).__name__}")
    if a not in labels:
        raise ValueError(f"a: the response has no output {a!r}{suggest(a, labels)}; it has "
                         f"{', '.join(labels)}")
    return t.time, y[labels.index(a)]


def evaluate(t, a=None, weighting="Wk", exposure=None, settle=0.0):
    r"""Evaluate an acceleration record after ISO 2631-1.

    Parameters
    ----------
    t : array_like or control.TimeResponseData
        Uniformly spaced, increasing sample times (s), spanning at least
        the 1 s running-r.m.s. window; or a time response (a taxi run,
        ``control.forced_response``) whose output ``a`` names the record.
    a : array_like or str
        Unweighted acceleration (m/s^2) at the times ``t``; with a time
        response, the name of its output (``"y_s_ddot"``), which may be
        left out for a response of one output.
    weighting : {"Wk", "Wd"}, optional
        ``"Wk"`` (vertical, default) or ``"Wd"`` (horizontal).
    exposure : float, optional
        Daily exposure duration (s, not hours) for the Annex B health
        guidance, between 600 s and 86 400 s; omit for no health zone.
    settle : float, optional
        Time (s) at the start of the record left out of every metric, to
        drop the start-up transient of the weighting filter (which still
        runs over it); default 0, the whole record. At least 1 s must
        remain.

    Returns
    -------
    result : ComfortResult
        ``a_w``, ``mtvv``, ``vdv``, ``peak``, ``crest_factor``,
        ``duration``, ``advice``, ``comfort`` and ``health``; printable and
        plottable.

    Raises
    ------
    ValueError
        For a non-uniform, non-increasing or too short ``t`` (shorter than
        1 s), non-finite samples in ``t`` or ``a``, a length mismatch, an
        unknown ``weighting``, an ``exposure`` out of range, a
        ``settle`` that is negative or leaves less than 1 s, or a record
        sampled so coarsely that the interpolation between samples would
        lose more than 10 % of ``a_w`` (:func:`sampling_loss`).

    Warns
    -----
    RuntimeWarning
        When that estimated loss is between 1 % and 10 %: the result is
        approximate.

    Notes
    -----
    The record is filtered from rest by :func:`weighted_response`; every
    metric is over the evaluated part, from ``t[0] + settle`` to the end,
    of length :math:`T` (the ``duration``), integrals by the trapezoidal
    rule:

    .. math::

        a_w = \left[\frac{1}{T}\int_0^T a_w^2(t)\,dt\right]^{1/2},\quad
        \mathrm{MTVV} = \max_{t_0} a_w(t_0),\quad
        \mathrm{VDV} = \left[\int_0^T a_w^4(t)\,dt\right]^{1/4},

    (eqs. (1), (5), (6)), :math:`a_w(t_0)` the running r.m.s. with
    :math:`\tau` = 1 s (:func:`running_rms`, full windows inside the
    evaluated part only). With ``settle = 0`` the start-up transient of the
    filter from rest is included; it decays as :math:`e^{-1.78 t}` (the
    0.4 Hz band limit) and raises the peak, crest factor and MTVV of a
    steady signal, so ``settle`` of about 5 s removes it. ``advice`` lists the
    criteria of 6.2.1 and 6.3.3 that are exceeded: crest factor > 9,
    MTVV/a_w > 1.5, VDV/(a_w T^(1/4)) > 1.75. ``comfort`` is
    :func:`comfort_label` of ``a_w``; ``health`` is :func:`health_zone` of
    ``k a_w`` with k = 1.4 for ``Wd`` (x, y) and 1.0 for ``Wk`` (z), 7.2.3.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 60.0, 1e-3)
    >>> a = 0.5 * np.sin(2 * np.pi * 5.0 * t)      # |Wk(5 Hz)| = 1.039
    >>> r = evaluate(t, a, exposure=8 * 3600, settle=5.0)
    >>> print(round(r.a_w, 3), round(r.crest_factor, 3), r.comfort)
    0.367 1.414 a little uncomfortable
    >>> r.health, r.advice
    ('below', ())

    A time response and the name of its output:

    >>> import aircraft_ss as ass
    >>> from aircraft_ss.excitation import profiles
    >>> model = ass.paper_model()
    >>> run = ass.taxi(model, profiles.iso8608("C", 120.0, seed=1), speed=10.0,
    ...                t=np.arange(0.0, 10.0, 2e-3))
    >>> evaluate(run, "y_s_ddot").a_w == evaluate(run.time, run.outputs["y_s_ddot"]).a_w
    True
    """
    t, a = _record(t, a)
    name = _canonical_name(weighting, "weighting")
    t, _ = time_grid("t", t, minimum_duration=1.0)
    a = _check_signal(a, t.size)
    if exposure is not None:
        _check_exposure(exposure)
    settle = non_negative("settle", settle, "s")
    start = int(np.searchsorted(t, t[0] + settle * (1 - 1e-12)))
    if start >= t.size or t[-1] - t[start] < 1.0 * (1 - 1e-12):
        raise ValueError(
            f"settle={settle:g} s leaves less than the 1 s running-r.m.s. "
            f"window of the {t[-1] - t[0]:.6g} s record")
    _check_sampling(name, float(t[1] - t[0]), a)
    response = weighted_response(t, a, name)
    y = np.asarray(response.outputs)[start:]
    t = t[start:]
    duration = float(t[-1] - t[0])
    a_w = math.sqrt(integrate.trapezoid(y * y, t) / duration)
    vdv = float(integrate.trapezoid(y ** 4, t)) ** 0.25
    running = running_rms(t, y, 1.0)
    mtvv = float(np.max(np.asarray(running.outputs)))
    peak = float(np.max(np.abs(y)))
    # a zero weighted record has no ratios: None, and no advice about them
    crest = peak / a_w if a_w > 0 else None
    mtvv_ratio = mtvv / a_w if a_w > 0 else None
    vdv_ratio = vdv / (a_w * duration ** 0.25) if a_w > 0 else None
    k = _HEALTH_K[name]
    return ComfortResult(
        weighting=name, a_w=a_w, mtvv=mtvv, vdv=vdv, peak=peak,
        crest_factor=crest, duration=duration, settle=settle,
        advice=_advice(crest, mtvv_ratio, vdv_ratio),
        comfort=comfort_label(a_w),
        exposure=None if exposure is None else float(exposure),
        health_k=k,
        health=None if exposure is None else health_zone(k * a_w, exposure),
        response=response, running=running,
        unweighted=control.TimeResponseData(t, a[start:], output_labels=["a"], issiso=True,
                                            sysname="unweighted"))


# ---------------------------------------------------------------------------
# Verbal scales and guidance (ISO 2631-1 Annexes B and C)
# ---------------------------------------------------------------------------

#: Annex C (C.2.3) reactions to vibration in public transport, as
#: ``(lower, upper, label)`` ranges of a_w in m/s^2; the ranges overlap as in
#: the standard. A range holds lower <= a_w < upper.
COMFORT_SCALE: tuple[tuple[float, float, str], ...] = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
)


def _check_magnitude(a_w, argument="a_w"):
    return non_negative(argument, a_w, "m/s^2")


def comfort_label(a_w):
    r"""Verbal comfort label of a weighted acceleration (ISO 2631-1 Annex C).

    Parameters
    ----------
    a_w : float
        Frequency-weighted r.m.s. acceleration (m/s^2), >= 0 (the overall
        vibration total value, or one axis).

    Returns
    -------
    label : str
        The labels of every range of :data:`COMFORT_SCALE` that holds
        ``a_w``, joined by ``" / "`` where the standard's ranges overlap.

    Raises
    ------
    ValueError
        If ``a_w`` is negative, not finite or not a number.

    Notes
    -----
    Annex C, C.2.3: less than 0.315 m/s^2 not uncomfortable; 0.315 to
    0.63 a little uncomfortable; 0.5 to 1 fairly uncomfortable; 0.8 to 1.6
    uncomfortable; 1.25 to 2.5 very uncomfortable; greater than 2
    extremely uncomfortable. Each range is taken as
    :math:`\text{lower} \le a_w < \text{upper}`, so a boundary value
    belongs to the range it opens (0.63 is "fairly uncomfortable" only).

    Examples
    --------
    >>> comfort_label(0.2)
    'not uncomfortable'
    >>> comfort_label(0.55)
    'a little uncomfortable / fairly uncomfortable'
    """
    a_w = _check_magnitude(a_w)
    return " / ".join(label for lo, hi, label in COMFORT_SCALE
                      if lo <= a_w < hi)


#: Annex B health guidance caution zone for eq. (B.1), at 8 h (m/s^2):
#: the dashed B.1 lines of Figure B.1 (about 3 and 6 m/s^2 at 10 min).
HGCZ_LOWER_8H = 0.43
HGCZ_UPPER_8H = 0.87

#: The zone of the alternative fourth-power relation, eq. (B.2),
#: :math:`a_{w1} T_1^{1/4} = a_{w2} T_2^{1/4}`, at 8 h (m/s^2): the dotted
#: B.2 lines of Figure B.1, which meet the B.1 zone over the 4 h to 8 h
#: exposures the guidance is mainly based on (B.3.1).
HGCZ_B2_LOWER_8H = 0.45
HGCZ_B2_UPPER_8H = 0.90

#: ``equation -> (lower at 8 h, upper at 8 h, exponent of T)``.
_HGCZ = {"B.1": (HGCZ_LOWER_8H, HGCZ_UPPER_8H, 0.5),
         "B.2": (HGCZ_B2_LOWER_8H, HGCZ_B2_UPPER_8H, 0.25)}

_EIGHT_HOURS = 8 * 3600.0
_EXPOSURE_RANGE = (600.0, 86400.0)


def _check_exposure(exposure, argument="exposure"):
    exposure = number(argument, exposure, "s")
    lo, hi = _EXPOSURE_RANGE
    if not (math.isfinite(exposure) and lo <= exposure <= hi):
        raise ValueError(
            f"{argument}={exposure!r} s is outside the {lo:g} s to {hi:g} s "
            f"(10 min to 24 h) range of the Annex B guidance; give the "
            f"daily exposure in seconds")
    return exposure


def caution_zone(exposure, equation="B.1"):
    r"""Bounds of the Annex B health guidance caution zone at a daily exposure.

    Parameters
    ----------
    exposure : float
        Daily exposure duration (s), 600 s to 86 400 s.
    equation : {"B.1", "B.2"}, optional
        ``"B.1"`` (default): :math:`a_w T^{1/2}` constant, through
        :data:`HGCZ_LOWER_8H`, :data:`HGCZ_UPPER_8H` at 8 h; ``"B.2"``:
        :math:`a_w T^{1/4}` constant, through :data:`HGCZ_B2_LOWER_8H`,
        :data:`HGCZ_B2_UPPER_8H` at 8 h.

    Returns
    -------
    lower, upper : float
        The zone (m/s^2), for ``k a_w``.

    Notes
    -----
    Source: ISO 2631-1:1997, Annex B (informative), B.3.1 and Figure B.1,
    whose two pairs of lines are eqs. (B.1) and (B.2); the 8 h values are
    read from the figure (B.1 reaches about 3 and 6 m/s^2 at 10 min). The
    standard bases the zone mainly on 4 h to 8 h exposures, where the two
    equations nearly agree; they differ most for short exposures.

    Examples
    --------
    >>> [round(b, 2) for b in caution_zone(4 * 3600)]            # eq. B.1 at 4 h
    [0.61, 1.23]
    >>> [round(b, 2) for b in caution_zone(4 * 3600, "B.2")]
    [0.54, 1.07]
    """
    exposure = _check_exposure(exposure)
    if equation not in _HGCZ:
        raise ValueError(f"equation must be 'B.1' or 'B.2' (ISO 2631-1 Annex B), got {equation!r}")
    lo, hi, p = _HGCZ[equation]
    scale = (_EIGHT_HOURS / exposure) ** p
    return lo * scale, hi * scale


def health_zone(a_w, exposure, equation="B.1"):
    r"""Annex B health guidance caution zone of a daily exposure.

    Parameters
    ----------
    a_w : float
        Frequency-weighted r.m.s. acceleration (m/s^2), >= 0, already
        multiplied by the factor k of ISO 2631-1 7.2.3 (1.4 for x, y;
        1.0 for z).
    exposure : float
        Daily exposure duration (s), 600 s (10 min) to 86 400 s (24 h),
        the span of Figure B.1.
    equation : {"B.1", "B.2"}, optional
        Which zone of Figure B.1 (see :func:`caution_zone`); default B.1.

    Returns
    -------
    zone : {"below", "within", "above"}
        ``"below"`` the zone (health effects not clearly documented),
        ``"within"`` (caution with respect to potential health risks),
        ``"above"`` (health risks likely).

    Raises
    ------
    ValueError
        If ``a_w`` is negative or not finite, or ``exposure`` is outside
        10 min to 24 h (or not in seconds, e.g. 8 for 8 h).

    Notes
    -----
    Equation (B.1), :math:`a_{w1} T_1^{1/2} = a_{w2} T_2^{1/2}`, carries
    the zone bounds at 8 h, :data:`HGCZ_LOWER_8H` = 0.43 m/s^2 and
    :data:`HGCZ_UPPER_8H` = 0.87 m/s^2 (the B.1 lines of Figure B.1), to
    any duration:

    .. math::

        a_{lower}(T) = 0.43 \sqrt{8\,h / T}, \qquad
        a_{upper}(T) = 0.87 \sqrt{8\,h / T}.

    ``"within"`` means :math:`a_{lower} \le a_w \le a_{upper}`. The
    standard bases the zone mainly on 4 h to 8 h exposures; shorter ones
    deserve extreme caution. ``equation="B.2"`` uses the fourth-power
    relation's zone instead (:func:`caution_zone`).

    Examples
    --------
    >>> health_zone(0.3, 8 * 3600), health_zone(0.6, 8 * 3600)
    ('below', 'within')
    >>> health_zone(0.6, 2 * 3600)     # bounds 0.86 to 1.74 m/s^2 at 2 h
    'below'
    """
    a_w = _check_magnitude(a_w)
    lower, upper = caution_zone(exposure, equation)
    if a_w < lower:
        return "below"
    if a_w > upper:
        return "above"
    return "within"
