"""Runway tracks: every tyre on its own line of one random surface, partly correlated.

A random runway is a two-dimensional surface; the left and right main tyres,
``2 l_l`` apart, roll on two parallel lines of it, and the nose tyre on the
centre line between them: a third line, with the full spectrum, coherent with
each main line by the coherence at ``l_l`` (:func:`surface_profiles` and
``tracks=3`` of :func:`aircraft_ss.excitation.taxi`;
:func:`aircraft_ss.comfort.randomrunway.two_track_rms` spectrally). The
older ``tracks=2`` of ``taxi`` puts the nose tyre on the mean of the two main
tracks, which carries only ``(1 + rho) / 2`` of the spectrum; it is deprecated
(a ``DeprecationWarning``, :data:`aircraft_ss.excitation.inputs.TWO_TRACKS_DEPRECATED`). For a homogeneous and
isotropic surface whose track spectrum is ``G_d(n) ~ n^-w`` the cross
spectrum of two parallel tracks a distance ``d`` apart is real and equals
``rho(n) G_d(n)`` with the coherence function

    rho(n) = 2^(1 - nu) / Gamma(nu) * z^nu K_nu(z),   z = 2 pi n d,   nu = w / 2

(K_nu the modified Bessel function of the second kind), so ``rho -> 1`` for
wavelengths long against ``d`` and ``rho -> 0`` for short ones; for the ISO
8608 waviness ``w = 2``, ``rho = z K_1(z)``. Reference: "The description of
road surface roughness", Journal of Sound and Vibration 31(2), 1973, 175-183
(the isotropic surface model).

:func:`isotropic_coherence`
    ``rho(n)`` for a track separation;
:func:`two_track_profiles`
    a pair of correlated ISO 8608 profiles (left, right) for simulations;
:func:`two_track_rms`
    the analytic (spectral) r.m.s. responses and ISO 2631-1 ``a_w`` of a
    taxi on two tracks, identical, independent or isotropically correlated.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

from .._checks import positive
from .profiles import DEFAULT_SPACING, ISO8608_BAND, ISO8608_N0, Profile, iso8608_level, profile_grid, random_generator

__all__ = ["COHERENCES", "isotropic_coherence", "track_coherence", "two_track_profiles",
           "surface_profiles"]

#: Named coherence models between the two tracks.
COHERENCES = ("isotropic", "identical", "independent")


def isotropic_coherence(n, separation, waviness=2.0) -> np.ndarray:
    """Coherence of two parallel tracks of an isotropic random surface.

    Parameters
    ----------
    n : float or array_like
        Spatial frequencies (cycle/m), >= 0.
    separation : float
        Distance between the tracks (m), >= 0.
    waviness : float, optional
        Exponent ``w`` of the track spectrum ``G_d(n) ~ n^-w`` (-), > 0;
        default 2 (ISO 8608).

    Returns
    -------
    ndarray
        ``rho(n)`` (-), the cross spectrum over the track spectrum, in [0, 1].

    Examples
    --------
    >>> from aircraft_ss.excitation.tracks import isotropic_coherence
    >>> print(isotropic_coherence([0.0, 0.1, 1.0], 3.0).round(4))
    [1.     0.3071 0.    ]
    """
    try:
        n = np.asarray(n, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"n must be spatial frequencies (cycle/m), got {n!r}") from None
    if not np.all(np.isfinite(n) & (n >= 0)):
        raise ValueError("n must be finite and >= 0 cycle/m")
    d = float(separation)
    if not (math.isfinite(d) and d >= 0):
        raise ValueError(f"separation must be finite and >= 0 m, got {separation!r}")
    w = positive("waviness", waviness, "-")
    nu = w / 2
    z = 2 * np.pi * n * d
    out = np.ones_like(z)
    pos = z > 0
    out[pos] = np.clip(np.exp(_log_matern(nu, z[pos])), 0.0, 1.0)
    return out


def _log_kv(nu: float, z: np.ndarray) -> np.ndarray:
    """``log K_nu(z)`` for z > 0 without overflow, by the upward recurrence from order < 1.

    ``K_{mu+1} = K_{mu-1} + (2 mu / z) K_mu`` is stable upwards (K grows with
    the order); it runs on the logarithms of the ratios ``r_mu = K_{mu+1} / K_mu``
    (``r_mu = 1 / r_{mu-1} + 2 mu / z``) and adds them, from the scaled ``kve``
    of the fractional order and the next: nothing overflows at any order or
    argument (where ``gamma(nu) * kv(nu, z)`` overflowed beyond about nu = 170).
    """
    m = int(math.floor(nu))
    mu0 = nu - m
    with np.errstate(divide="ignore", over="ignore"):
        log_k0 = np.log(special.kve(mu0, z)) - z
        log_k1 = np.log(special.kve(mu0 + 1, z)) - z
    tiny = ~np.isfinite(log_k1) | ~np.isfinite(log_k0)
    if tiny.any():                 # z so small that K overflows: the leading small-z terms
        zt = z[tiny]
        log_k0[tiny] = (np.log(-np.log(zt / 2) - np.euler_gamma) if mu0 == 0
                        else math.lgamma(mu0) + (mu0 - 1) * math.log(2) - mu0 * np.log(zt))
        log_k1[tiny] = math.lgamma(mu0 + 1) + mu0 * math.log(2) - (mu0 + 1) * np.log(zt)
    if m == 0:
        return log_k0
    log_k, log_r, log_z = log_k0.copy(), log_k1 - log_k0, np.log(z)
    for j in range(m):
        log_k += log_r
        log_r = np.logaddexp(-log_r, math.log(2.0 * (mu0 + j + 1)) - log_z)
    return log_k


def _log_matern(nu: float, z: np.ndarray) -> np.ndarray:
    """``log(2^(1-nu) / Gamma(nu) z^nu K_nu(z))``, the log of the isotropic coherence."""
    return ((1 - nu) * math.log(2) - special.gammaln(nu) + nu * np.log(z) + _log_kv(nu, z))


def track_coherence(coherence, n, separation) -> np.ndarray:
    """The coherence between two tracks at spatial frequencies ``n``.

    Parameters
    ----------
    coherence : {"isotropic", "identical", "independent"} or callable
        A named model (:data:`COHERENCES`) or a function of ``n`` (cycle/m)
        returning values in [-1, 1].
    n : ndarray
        Spatial frequencies (cycle/m).
    separation : float
        Distance between the tracks (m), for the isotropic model.

    Returns
    -------
    ndarray
        The coherence (dimensionless), shaped like ``n``.
    """
    if callable(coherence):
        rho = np.asarray(coherence(n), dtype=float) * np.ones_like(n)
        if not np.all(np.isfinite(rho) & (np.abs(rho) <= 1)):
            raise ValueError("coherence(n) must return finite values in [-1, 1]")
        return rho
    if coherence == "isotropic":
        return isotropic_coherence(n, separation)
    if coherence == "identical":
        return np.ones_like(n)
    if coherence == "independent":
        return np.zeros_like(n)
    raise ValueError(f"coherence={coherence!r} is not known; expected one of "
                     f"{', '.join(COHERENCES)} or a function of n (cycle/m)")


def two_track_profiles(roughness_class, length, separation, seed=None, spacing=DEFAULT_SPACING, *,
                       band=ISO8608_BAND, coherence="isotropic") -> tuple[Profile, Profile]:
    """Left and right runway tracks: ISO 8608 profiles with a coherence between them.

    Parameters
    ----------
    roughness_class : {"A", ..., "H"}
        ISO 8608 class (class mean).
    length : float
        Profile length (m).
    separation : float
        Distance between the tracks (m), e.g. ``2 l_l`` (3 m for the paper).
    seed : int or numpy.random.Generator, optional
        Random phases. The left track is the profile
        :func:`aircraft_ss.excitation.profiles.iso8608` gives for the same seed.
    spacing : float, optional
        Sample spacing (m).
    band : (float, float), optional
        Spatial-frequency band (cycle/m) that carries the spectrum.
    coherence : {"isotropic", "identical", "independent"} or callable, optional
        The coherence ``rho(n)`` between the tracks (default the isotropic
        surface, :func:`isotropic_coherence`), or a function of ``n``.

    Returns
    -------
    (Profile, Profile)
        Left and right, both starting at zero height.

    Notes
    -----
    Random-phase synthesis as in :func:`aircraft_ss.excitation.profiles.iso8608`, with a
    second set of independent phases ``phi'_k``: at each ``n_k`` the right
    track's harmonic is ``rho e^{j phi_k} + sqrt(1 - rho^2) e^{j phi'_k}``
    times the left's amplitude, so both have the spectrum ``G_d`` and their
    cross spectrum is ``rho G_d`` (in expectation over the phases).

    Examples
    --------
    >>> from aircraft_ss.excitation.tracks import two_track_profiles
    >>> left, right = two_track_profiles("C", 100.0, 3.0, seed=2, coherence="identical")
    >>> bool((left.height == right.height).all())
    True
    """
    level = iso8608_level(roughness_class)
    length = positive("length", length, "m")
    spacing = positive("spacing", spacing, "m")
    lo, hi = (float(b) for b in band)
    x = profile_grid(length, spacing)
    dx = x[1] - x[0]
    N = x.size
    k = np.arange(N // 2 + 1)
    n = k / (N * dx)
    keep = (n >= lo) & (n <= hi) & (k > 0) & (2 * k < N)
    if not keep.any():
        raise ValueError(f"band {lo:g}-{hi:g} cycle/m holds no frequency of a {length:g} m profile")
    rng = random_generator(seed)
    phase = rng.uniform(0.0, 2 * np.pi, size=k.size)      # as iso8608 draws them
    phase2 = rng.uniform(0.0, 2 * np.pi, size=k.size)
    amp = np.zeros(k.size)
    amp[keep] = np.sqrt(2 * level * (n[keep] / ISO8608_N0) ** -2 / (N * dx))
    rho = np.zeros(k.size)
    rho[keep] = track_coherence(coherence, n[keep], separation)
    left_c = np.exp(1j * phase)
    right_c = rho * left_c + np.sqrt(np.clip(1 - rho**2, 0, None)) * np.exp(1j * phase2)
    cls = roughness_class.strip().upper()
    out = []
    for side, c in (("left", left_c), ("right", right_c)):
        h = np.fft.irfft(0.5 * N * amp * c, n=N)
        out.append(Profile(x, h - h[0], f"ISO 8608 class {cls}, {side} track"))
    return out[0], out[1]


def surface_profiles(roughness_class, length, offsets, seed=None, spacing=DEFAULT_SPACING, *,
                     band=ISO8608_BAND, coherence="isotropic") -> tuple[Profile, ...]:
    """Lines of one random surface at lateral offsets: an ISO 8608 profile each, mutually coherent.

    Parameters
    ----------
    roughness_class : {"A", ..., "H"}
        ISO 8608 class (class mean).
    length : float
        Profile length (m).
    offsets : sequence of float
        Lateral position of each line (m), e.g. ``runway_geometry(model).z``
        (the nose tyre on the centre line, the mains at ``+-l_l``).
    seed : int or numpy.random.Generator, optional
        Random phases.
    spacing : float, optional
        Sample spacing (m).
    band : (float, float), optional
        Spatial-frequency band (cycle/m) that carries the spectrum.
    coherence : {"isotropic", "identical", "independent"} or callable, optional
        Coherence of two lines as a function of their distance
        (:func:`isotropic_coherence` by default).

    Returns
    -------
    tuple of Profile
        One per offset, each starting at zero height.

    Notes
    -----
    At each spatial frequency ``n_k`` the lines' harmonics are ``L_k e_k``
    with ``e_k`` independent unit phasors and ``L_k L_k^T = C_k`` the
    coherence matrix ``C_k[i, j] = rho(n_k, |z_i - z_j|)`` (its symmetric
    square root, which also serves the singular ``"identical"`` case): each
    line has the spectrum ``G_d`` and each pair the cross spectrum
    ``rho G_d``, in expectation over the phases.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss.excitation.tracks import surface_profiles
    >>> nose, left, right = surface_profiles("C", 100.0, [0.0, 1.5, -1.5], seed=2, coherence="identical")
    >>> bool(np.allclose(nose.height, left.height, atol=1e-15) and np.allclose(left.height, right.height, atol=1e-15))
    True
    """
    level = iso8608_level(roughness_class)
    length = positive("length", length, "m")
    spacing = positive("spacing", spacing, "m")
    z = np.asarray(offsets, dtype=float).ravel()
    if z.size < 1 or not np.all(np.isfinite(z)):
        raise ValueError("offsets must be finite lateral positions (m), at least one")
    lo, hi = (float(b) for b in band)
    x = profile_grid(length, spacing)
    dx = x[1] - x[0]
    N = x.size
    k = np.arange(N // 2 + 1)
    n = k / (N * dx)
    keep = (n >= lo) & (n <= hi) & (k > 0) & (2 * k < N)
    if not keep.any():
        raise ValueError(f"band {lo:g}-{hi:g} cycle/m holds no frequency of a {length:g} m profile")
    rng = random_generator(seed)
    phases = np.exp(1j * rng.uniform(0.0, 2 * np.pi, size=(z.size, k.size)))
    amp = np.zeros(k.size)
    amp[keep] = np.sqrt(2 * level * (n[keep] / ISO8608_N0) ** -2 / (N * dx))
    C = np.ones((k.size, z.size, z.size))
    for i in range(z.size):
        for j in range(i + 1, z.size):
            rho = np.zeros(k.size)
            rho[keep] = track_coherence(coherence, n[keep], abs(z[i] - z[j]))
            C[:, i, j] = C[:, j, i] = rho
    w, V = np.linalg.eigh(C)
    L = V * np.sqrt(np.clip(w, 0.0, None))[:, None, :] @ np.swapaxes(V, 1, 2)   # symmetric square root
    coef = np.einsum("kij,jk->ik", L, phases)
    cls = roughness_class.strip().upper()
    out = []
    for i in range(z.size):
        h = np.fft.irfft(0.5 * N * amp * coef[i], n=N)
        out.append(Profile(x, h - h[0], f"ISO 8608 class {cls}, line at {z[i]:+g} m"))
    return tuple(out)
