"""The International Roughness Index (IRI) of a longitudinal profile.

The IRI is the average rectified slope of the "golden car", a quarter-car
model driven over the profile at 80 km/h, in m/km (mm/m) or in/mi.

Source of every constant here: World Bank Technical Paper 46, "Guidelines
for Conducting and Calibrating Road Roughness Measurements" (1986), and
ASTM E1926, "Standard Practice for Computing International Roughness Index of
Roads from Longitudinal Profile Measurements": per unit of sprung mass, tyre
stiffness ``k1 = 653`` 1/s^2, suspension stiffness ``k2 = 63.3`` 1/s^2,
suspension damping ``c = 6.0`` 1/s, unsprung-to-sprung mass ratio
``mu = 0.15``; speed 80 km/h; the profile smoothed by a 250 mm moving
average; the initial state from the slope over the first 11 m.

Discrete-time solution (the ASTM E1926 form, "ZOH on slope"): the golden car
is written with the profile *slope* as its input, so that its states are the
slopes ``dz_s/dx``, ``dz_u/dx`` and their rates. The smoothed slope over the
base of ``k = max(1, round(0.25 m / dx))`` samples,
``s_i = (y_{i+k} - y_i) / (k dx)``, is held constant over each step
``dt = dx / V``, and the state is advanced exactly,
``z_{i+1} = Phi z_i + Gamma s_i`` with ``Phi = expm(A dt)`` and
``Gamma = int_0^dt expm(A t) dt B`` (one matrix exponential of the augmented
matrix ``[[A, B], [0, 0]]``). This is exact for that piecewise-constant slope;
no Euler step. The rectified slope after each step is ``|z_1 - z_3|``; the
IRI of a stretch is its mean over the steps in the stretch, times 1000 for
m/km. The recursion is run as one first-order filter per mode of ``Phi``
(:func:`scipy.signal.lfilter`), not as a Python loop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.signal

from .._checks import positive
from ..excitation.profiles import Profile
from ..results import Result
from .profiles import plain_track

__all__ = ["IRI_K1", "IRI_K2", "IRI_C", "IRI_MU", "IRI_SPEED", "IRI_BASE", "IRI_INITIAL_LENGTH",
           "M_PER_KM_TO_IN_PER_MI", "golden_car", "rectified_slope", "iri", "IRIResult"]

#: Tyre stiffness over sprung mass (1/s^2): World Bank TP 46; ASTM E1926.
IRI_K1 = 653.0
#: Suspension stiffness over sprung mass (1/s^2): World Bank TP 46; ASTM E1926.
IRI_K2 = 63.3
#: Suspension damping over sprung mass (1/s): World Bank TP 46; ASTM E1926.
IRI_C = 6.0
#: Unsprung over sprung mass (-): World Bank TP 46; ASTM E1926.
IRI_MU = 0.15
#: Simulated speed, 80 km/h (m/s): World Bank TP 46; ASTM E1926.
IRI_SPEED = 80.0 / 3.6
#: Base length of the moving average that smooths the profile (m), 250 mm: ASTM E1926.
IRI_BASE = 0.25
#: Length over which the initial slope is taken (m), 11 m (0.5 s at 80 km/h): ASTM E1926.
IRI_INITIAL_LENGTH = 11.0
#: 1 m/km in in/mi: 1 m/km = 1e-3 m/m = 1e-3 * 63 360 in/mi (1 mi = 63 360 in exactly).
M_PER_KM_TO_IN_PER_MI = 63.36


def golden_car(k1: float = IRI_K1, k2: float = IRI_K2, c: float = IRI_C, mu: float = IRI_MU):
    """State matrices of the golden quarter-car, per unit sprung mass.

    Parameters
    ----------
    k1 : float, optional
        Tyre stiffness over sprung mass (1/s^2), default 653.
    k2 : float, optional
        Suspension stiffness over sprung mass (1/s^2), default 63.3.
    c : float, optional
        Suspension damping over sprung mass (1/s), default 6.0.
    mu : float, optional
        Unsprung over sprung mass (-), default 0.15.

    Returns
    -------
    A : ndarray, shape (4, 4)
        For the state ``[z_s, z_s', z_u, z_u']`` (m, m/s) (1/s, 1/s^2).
    B : ndarray, shape (4,)
        Input vector of the road elevation ``y`` (m) (1/s^2).

    Notes
    -----
    ``z_s'' = -k2 (z_s - z_u) - c (z_s' - z_u')`` and
    ``mu z_u'' = k2 (z_s - z_u) + c (z_s' - z_u') - k1 (z_u - y)``. The same
    matrices, with the road slope as input, give the slopes of the states.

    Examples
    --------
    >>> A, B = golden_car()
    >>> print(A[3].round(2).tolist(), B.round(1).tolist())
    [422.0, 40.0, -4775.33, -40.0] [0.0, 0.0, 0.0, 4353.3]
    """
    k1, k2 = positive("k1", k1, "1/s^2"), positive("k2", k2, "1/s^2")
    c, mu = positive("c", c, "1/s"), positive("mu", mu, "-")
    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-k2, -c, k2, c],
                  [0.0, 0.0, 0.0, 1.0],
                  [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]])
    B = np.array([0.0, 0.0, 0.0, k1 / mu])
    return A, B


def _slope_input(h: np.ndarray, dx: float) -> tuple[np.ndarray, int]:
    k = max(1, int(round(IRI_BASE / dx)))
    if h.size <= k + 1:
        raise ValueError(f"a profile of {h.size} points every {dx:g} m is shorter than the "
                         f"{IRI_BASE * 1e3:g} mm moving-average base of the IRI")
    return (h[k:] - h[:-k]) / (k * dx), k


def rectified_slope(height, spacing: float, speed: float = IRI_SPEED) -> np.ndarray:
    """Rectified slope ``|dz_s/dx - dz_u/dx|`` of the golden car after each step (m/m).

    Parameters
    ----------
    height : array_like, shape (N,)
        Profile elevations (m), uniformly spaced, finite.
    spacing : float
        Sample spacing (m).
    speed : float, optional
        Simulated speed (m/s); default 80 km/h (the IRI's).

    Returns
    -------
    ndarray, shape (N - k,)
        Rectified slope (m/m) after step ``i`` (the car at
        ``x_0 + (i + 1) dx``), ``k`` the moving-average base in samples.

    Examples
    --------
    >>> rs = rectified_slope(np.zeros(1000), 0.025)
    >>> float(rs.max())
    0.0
    """
    h = np.asarray(height, dtype=float)
    dx = positive("spacing", spacing, "m")
    V = positive("speed", speed, "m/s")
    if h.ndim != 1 or not np.all(np.isfinite(h)):
        raise ValueError("height must be a 1-D array of finite elevations (m)")
    s, _ = _slope_input(h, dx)
    A, B = golden_car()
    dt = dx / V
    aug = np.zeros((5, 5))
    aug[:4, :4] = A * dt
    aug[:4, 4] = B * dt
    E = scipy.linalg.expm(aug)
    Phi, Gamma = E[:4, :4], E[:4, 4]
    # initial state: both slopes equal to the slope over the first 11 m, rates zero
    k11 = min(int(round(IRI_INITIAL_LENGTH / dx)), h.size - 1)
    z0 = (h[k11] - h[0]) / (k11 * dx)
    x0 = np.array([z0, 0.0, z0, 0.0])
    # modal recursion: w = V^-1 z, w_{i+1} = lam w_i + g s_i, one filter per mode
    lam, Vec = np.linalg.eig(Phi)
    g = np.linalg.solve(Vec, Gamma.astype(complex))
    w0 = np.linalg.solve(Vec, x0.astype(complex))
    out = (Vec[0] - Vec[2])                  # z_1 - z_3 = (V[0] - V[2]) @ w
    rs = np.zeros(s.size)
    for j in range(4):
        y, _ = scipy.signal.lfilter([g[j]], [1.0, -lam[j]], s.astype(complex), zi=[lam[j] * w0[j]])
        rs = rs + (out[j] * y).real
    return np.abs(rs)


@dataclass(frozen=True, eq=False)
class IRIResult(Result):
    """The IRI of a profile, overall and per segment.

    Attributes
    ----------
    overall : float
        IRI of the whole profile (m/km); over several pieces (a profile with
        gaps), their step-weighted mean.
    start, end : ndarray, shape (S,)
        Segment bounds (m).
    segments : ndarray, shape (S,)
        IRI of each segment (m/km); NaN for a segment without data.
    segment_length : float
        Nominal segment length (m).
    name : str
        Profile label.
    """

    overall: float
    start: np.ndarray
    end: np.ndarray
    segments: np.ndarray
    segment_length: float
    name: str = "profile"

    @property
    def overall_in_per_mi(self) -> float:
        """Overall IRI (in/mi)."""
        return self.overall * M_PER_KM_TO_IN_PER_MI

    @property
    def segments_in_per_mi(self) -> np.ndarray:
        """Segment IRIs (in/mi)."""
        return self.segments * M_PER_KM_TO_IN_PER_MI

    def table(self) -> list[dict]:
        """One row per segment.

        Returns
        -------
        list of dict
            ``start_m``, ``end_m``, ``iri_m_per_km``, ``iri_in_per_mi``.
        """
        return [{"start_m": float(a), "end_m": float(b), "iri_m_per_km": float(v),
                 "iri_in_per_mi": float(v * M_PER_KM_TO_IN_PER_MI)}
                for a, b, v in zip(self.start, self.end, self.segments)]

    def text(self) -> str:
        """The overall IRI and the segment table.

        Returns
        -------
        str
        """
        rows = [f"IRI of {self.name}: {self.overall:.3f} m/km ({self.overall_in_per_mi:.1f} in/mi); "
                f"{self.segments.size} segments of {self.segment_length:g} m",
                f"{'from m':>9} {'to m':>9} {'m/km':>8} {'in/mi':>8}"]
        for r in self.table():
            rows.append(f"{r['start_m']:>9.1f} {r['end_m']:>9.1f} {r['iri_m_per_km']:>8.3f} "
                        f"{r['iri_in_per_mi']:>8.1f}")
        return "\n".join(rows)


def iri_result_plot(result, *, ax=None, fig=None, **kwargs):
    """IRI per segment (m/km) as steps along the runway (m).

    Parameters
    ----------
    result : IRIResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    **kwargs
        Passed to ``ax.stairs``.

    Returns
    -------
    control.ControlPlot
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    edges = np.r_[result.start, result.end[-1:]]
    kwargs.setdefault("label", f"IRI per {result.segment_length:g} m")
    kwargs.setdefault("baseline", None)
    art = ax.stairs(result.segments, edges, **kwargs)
    line = ax.axhline(result.overall, color="k", ls=":", lw=1.0, label=f"overall {result.overall:.2f} m/km")
    ax.set_xlabel("distance (m)")
    ax.set_ylabel("IRI (m/km)")
    ax.grid(alpha=0.3)
    legend = ax.legend(loc="best", fontsize="small")
    return control_plot([[art, line]], [[ax]], ax.figure, legend)


def iri(profile, segment: float = 100.0, track=0) -> IRIResult:
    """International Roughness Index of a profile, overall and per segment.

    Parameters
    ----------
    profile : Profile or MeasuredProfile
        The profile (m). A measured profile with gaps is computed piece by
        piece (:meth:`~aircraft_ss.roughness.profiles.MeasuredProfile.pieces`),
        the car restarted on each piece; nothing is filled in.
    segment : float, optional
        Segment length (m); default 100 m. The last segment may be shorter.
    track : int or str, optional
        Track of a measured profile; default the first.

    Returns
    -------
    IRIResult
        In m/km (``*_in_per_mi`` for in/mi).

    Notes
    -----
    Golden-car constants and method: World Bank Technical Paper 46 and ASTM
    E1926 (see the module docstring); ``rectified_slope`` gives the steps.
    A step's rectified slope counts in the segment holding the car's
    position after the step.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> wave = runway.sine(0.005, 5.0, 500.0, spacing=0.025)
    >>> r = iri(wave)
    >>> print(f"{r.overall:.2f} m/km, {r.segments.size} segments")
    4.66 m/km, 5 segments
    """
    seg = positive("segment", segment, "m")
    if isinstance(profile, Profile):
        plain_track(track)
        pieces, name, x0, x1 = [profile], profile.name, profile.distance[0], profile.distance[-1]
    else:
        pieces = profile.pieces(track)
        name = f"{profile.name} [{profile.tracks[profile.track_index(track)]}]"
        x0, x1 = profile.distance[0], profile.distance[-1]
        if not pieces:
            raise ValueError(f"{name}: no piece of at least two points to compute the IRI on")
    n_seg = max(1, int(math.ceil((x1 - x0) / seg - 1e-9)))
    start = x0 + seg * np.arange(n_seg)
    end = np.minimum(start + seg, x1)
    sums = np.zeros(n_seg)
    counts = np.zeros(n_seg)
    total, steps = 0.0, 0
    for p in pieces:
        if p.distance.size <= max(1, int(round(IRI_BASE / p.spacing))) + 1:
            continue
        rs = rectified_slope(p.height, p.spacing)
        pos = p.distance[1:rs.size + 1]
        k = np.clip(((pos - x0) // seg).astype(int), 0, n_seg - 1)
        sums += np.bincount(k, rs, minlength=n_seg)
        counts += np.bincount(k, minlength=n_seg)
        total += rs.sum()
        steps += rs.size
    if steps == 0:
        raise ValueError(f"{name}: every piece is shorter than the IRI's moving-average base")
    with np.errstate(invalid="ignore", divide="ignore"):
        segs = np.where(counts > 0, 1e3 * sums / np.maximum(counts, 1), np.nan)
    return IRIResult(1e3 * total / steps, start, end, segs, seg, name)
