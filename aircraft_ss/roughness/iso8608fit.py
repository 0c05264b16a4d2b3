"""ISO 8608 classification of a measured profile: Welch PSD, fitted level and waviness, class.

ISO 8608 describes a road or runway by its one-sided displacement PSD
``G_d(n) = G_d(n0) (n / n0)^-w`` with ``n0 = 0.1`` cycle/m and waviness
``w = 2`` for the classes, whose class means are ``G_d(n0) = 16e-6 * 4^k``
m^3 for classes A..H (:data:`aircraft_ss.excitation.profiles.ISO8608_CLASSES`); the class
limits lie at half and twice the class mean (a factor 4 between classes,
geometric mean between neighbours). The classification band is the ISO 8608
band :data:`aircraft_ss.excitation.profiles.ISO8608_BAND` (0.011-2.83 cycle/m), cut to what
the profile resolves.

Method here (stated, so that it can be rerun): the PSD by Welch's method
(:func:`scipy.signal.welch`: Hann window, 50 % overlap, linear detrend per
segment, one-sided density), segments of ``nperseg`` points (default: the
power of two nearest ``4 / (n_low dx)``, so that the band's lowest frequency
holds four bins, at most the profile); the PSD is averaged in third-octave
bands inside the band; the fits are least squares of ``log10 G_d`` against
``log10(n / n0)`` over those bands: one with the waviness free (level and
``w``), one with ``w = 2`` (the level that sets the class).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..excitation.profiles import ISO8608_BAND, ISO8608_CLASSES, ISO8608_N0, Profile
from ..results import Result
from .profiles import plain_track

__all__ = ["ISO8608Fit", "classify", "iso8608_class"]


def iso8608_class(level: float) -> str:
    """The ISO 8608 class of a level ``G_d(n0)`` (m^3): class mean within a factor 2.

    Parameters
    ----------
    level : float
        ``G_d(n0)`` (m^3), > 0.

    Returns
    -------
    str
        ``"A"`` .. ``"H"``; ``"A"`` below A's upper limit, ``"H"`` above G's.

    Examples
    --------
    >>> iso8608_class(256e-6), iso8608_class(1e-7), iso8608_class(1.0)
    ('C', 'A', 'H')
    """
    if not (isinstance(level, (int, float, np.floating)) and level > 0 and math.isfinite(level)):
        raise ValueError(f"level must be a finite G_d(n0) > 0 (m^3), got {level!r}")
    for letter, mean in ISO8608_CLASSES.items():
        if level < 2.0 * mean:
            return letter
    return "H"


@dataclass(frozen=True, eq=False)
class ISO8608Fit(Result):
    """A profile's displacement PSD and its ISO 8608 fit.

    Attributes
    ----------
    n : ndarray
        Spatial frequencies of the Welch PSD (cycle/m).
    psd : ndarray
        One-sided displacement PSD (m^3).
    band : (float, float)
        The fitting band used (cycle/m).
    band_n, band_psd : ndarray
        Third-octave band centres (cycle/m) and mean PSD (m^3) that were fitted.
    level : float
        ``G_d(n0)`` of the fit with ``w = 2`` (m^3).
    level_free : float
        ``G_d(n0)`` of the fit with the waviness free (m^3).
    waviness : float
        The free fit's waviness ``w`` (-).
    roughness_class : str
        ISO 8608 class of ``level``.
    nperseg : int
        Welch segment length (samples).
    name : str
        Profile label.
    """

    n: np.ndarray
    psd: np.ndarray
    band: tuple
    band_n: np.ndarray
    band_psd: np.ndarray
    level: float
    level_free: float
    waviness: float
    roughness_class: str
    nperseg: int
    name: str = "profile"

    def table(self) -> list[dict]:
        """One row per fitted third-octave band.

        Returns
        -------
        list of dict
            ``n_cycle_per_m``, ``psd_m3``, ``fit_w2_m3``, ``fit_free_m3``.
        """
        r = self.band_n / ISO8608_N0
        return [{"n_cycle_per_m": float(n), "psd_m3": float(g), "fit_w2_m3": float(self.level * x ** -2),
                 "fit_free_m3": float(self.level_free * x ** -self.waviness)}
                for n, g, x in zip(self.band_n, self.band_psd, r)]

    def text(self) -> str:
        """The fitted figures and the class.

        Returns
        -------
        str
        """
        return (f"ISO 8608 fit of {self.name} over {self.band[0]:.3g}-{self.band[1]:.3g} cycle/m "
                f"(Welch, {self.nperseg}-point Hann segments, third-octave averages):\n"
                f"  w = 2:    G_d(n0) = {self.level * 1e6:.1f}e-6 m^3 -> class {self.roughness_class}\n"
                f"  w free:   G_d(n0) = {self.level_free * 1e6:.1f}e-6 m^3, waviness w = {self.waviness:.2f}")


def iso8608_fit_plot(result, *, ax=None, fig=None):
    """The PSD, its band averages, both fits and the class limits, log-log.

    Parameters
    ----------
    result : ISO8608Fit
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    keep = result.n > 0
    lines = ax.loglog(result.n[keep], result.psd[keep], color="0.6", lw=0.6, label="Welch PSD")
    lines += ax.loglog(result.band_n, result.band_psd, "o", color="C0", ms=4, label="third-octave means")
    nn = np.geomspace(*result.band, 50)
    lines += ax.loglog(nn, result.level * (nn / ISO8608_N0) ** -2, color="C3",
                       label=f"w = 2: class {result.roughness_class}")
    lines += ax.loglog(nn, result.level_free * (nn / ISO8608_N0) ** -result.waviness, "--", color="C2",
                       label=f"w = {result.waviness:.2f} (free)")
    for letter, mean in ISO8608_CLASSES.items():
        for bound in (2.0 * mean,) if letter != "H" else ():
            ax.loglog(nn, bound * (nn / ISO8608_N0) ** -2, color="0.8", lw=0.5, zorder=0)
        ax.text(nn[-1], mean * (nn[-1] / ISO8608_N0) ** -2, f" {letter}", fontsize="x-small",
                color="0.5", va="center", ha="left", clip_on=True)
    ax.set_xlabel("spatial frequency (cycle/m)")
    ax.set_ylabel("displacement PSD (m³)")
    ax.set_title(result.name, fontsize="medium")
    ax.set_ylim(result.band_psd.min() / 30, result.band_psd.max() * 30)
    ax.grid(alpha=0.3, which="both")
    legend = ax.legend(loc="lower left", fontsize="small")
    return control_plot([lines], [[ax]], ax.figure, legend)


def classify(profile, band=ISO8608_BAND, nperseg=None, track=0) -> ISO8608Fit:
    """Fit ISO 8608's ``G_d(n0) (n/n0)^-w`` to a profile and give its class.

    Parameters
    ----------
    profile : Profile or MeasuredProfile
        The profile (m). For a measured profile with gaps, the PSD is the
        Welch average over the pieces long enough for one segment (each
        piece's segments count by number); nothing is filled in.
    band : (float, float), optional
        Fitting band (cycle/m); default ISO 8608's 0.011-2.83 cycle/m, cut to
        ``[4 / (nperseg dx), 1 / (4 dx)]``.
    nperseg : int, optional
        Welch segment length (samples); default as the module docstring says.
    track : int or str, optional
        Track of a measured profile.

    Returns
    -------
    ISO8608Fit

    Raises
    ------
    ValueError
        If no piece is long enough, or the band holds fewer than 3 third-octave bands.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> fit = classify(runway.iso8608("C", 3000.0, seed=4, spacing=0.05))
    >>> print(fit.roughness_class, f"{fit.level / 256e-6:.2f}", f"{fit.waviness:.2f}")
    C 1.01 1.99
    """
    import scipy.signal

    if isinstance(profile, Profile):
        plain_track(track)
    pieces = [profile] if isinstance(profile, Profile) else profile.pieces(track)
    name = profile.name if isinstance(profile, Profile) else \
        f"{profile.name} [{profile.tracks[profile.track_index(track)]}]"
    try:
        lo, hi = (float(b) for b in band)
    except (TypeError, ValueError):
        raise ValueError(f"band must be two numbers (low, high) in cycle/m, got {band!r}") from None
    if not 0 < lo < hi:
        raise ValueError(f"band must be 0 < low < high (cycle/m), got {band!r}")
    dx = pieces[0].spacing if pieces else math.nan
    longest = max((p.distance.size for p in pieces), default=0)
    if nperseg is None:
        nperseg = 2 ** int(round(math.log2(max(4.0 / (lo * dx), 16.0)))) if pieces else 0
        nperseg = min(nperseg, longest)
    nperseg = int(nperseg)
    usable = [p for p in pieces if p.distance.size >= nperseg]
    if nperseg < 16 or not usable:
        raise ValueError(f"{name}: no piece of at least {max(nperseg, 16)} points for the Welch PSD")
    total, weight = 0.0, 0
    for p in usable:
        n, g = scipy.signal.welch(p.height, fs=1.0 / dx, window="hann", nperseg=nperseg,
                                  noverlap=nperseg // 2, detrend="linear", scaling="density")
        count = 1 + (p.distance.size - nperseg) // (nperseg - nperseg // 2)
        total = total + g * count
        weight += count
    psd = total / weight
    lo = max(lo, 4.0 / (nperseg * dx))
    hi = min(hi, 1.0 / (4.0 * dx))
    # third-octave bands: centres n0 * 2^(j/3), edges at 2^(+-1/6)
    j = np.arange(math.floor(3 * math.log2(lo / ISO8608_N0)), math.ceil(3 * math.log2(hi / ISO8608_N0)) + 1)
    centres = ISO8608_N0 * 2.0 ** (j / 3)
    bn, bg = [], []
    for c in centres:
        a, b = c * 2 ** (-1 / 6), c * 2 ** (1 / 6)
        if a < lo * (1 - 1e-9) or b > hi * (1 + 1e-9):
            continue
        sel = (n >= a) & (n < b)
        if sel.any():
            bn.append(c)
            bg.append(psd[sel].mean())
    bn, bg = np.array(bn), np.array(bg)
    if bn.size < 3 or np.any(bg <= 0):
        raise ValueError(f"{name}: the band {lo:.3g}-{hi:.3g} cycle/m holds {bn.size} third-octave "
                         "bands with power; at least 3 are needed (a longer or finer profile)")
    xl = np.log10(bn / ISO8608_N0)
    yl = np.log10(bg)
    level = 10 ** float(np.mean(yl + 2 * xl))
    slope, icpt = np.polyfit(xl, yl, 1)
    return ISO8608Fit(n, psd, (lo, hi), bn, bg, level, 10 ** float(icpt), float(-slope),
                      iso8608_class(level), nperseg, name)
