"""Poles and zeros of a channel, each labelled by what it is.

- :func:`channel_zeros`: the finite invariant zeros of a SISO state-space
  channel, without the numerically infinite ones;
- :func:`pole_zero_map`: a :class:`PoleZeroMap` of a system: poles marked as
  the aircraft's or the Pade delay's, each pole pair labelled by its mode
  (dominant DOF and natural frequency); ``.plot()`` draws it zoomed on the ride
  band.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg

from .._checks import flag, positive
from ..results import Result

__all__ = ["ZERO_LIMIT", "PoleZeroMap", "channel_zeros", "pole_zero_map"]

#: Zeros farther from the origin than this multiple of the largest pole
#: modulus are taken as numerically infinite and dropped.
ZERO_LIMIT = 1e3


def channel_zeros(system: control.StateSpace, limit: float = ZERO_LIMIT) -> np.ndarray:
    """Finite invariant zeros (rad/s) of a SISO channel, numerically infinite ones dropped.

    Parameters
    ----------
    system : control.StateSpace
        A SISO system.
    limit : float, optional
        Zeros with ``|z| > limit * max|p|`` are dropped (default
        :data:`ZERO_LIMIT` = 1e3).

    Returns
    -------
    ndarray of complex
        The zeros (rad/s), sorted by modulus.

    Notes
    -----
    ``A`` is balanced first (``scipy.linalg.matrix_balance``: a diagonal
    similarity ``T``, which moves no zero), ``B -> T^-1 B``, ``C -> C T``; the
    zeros are the finite generalised eigenvalues of the Rosenbrock pencil
    ``[[A, B], [C, D]] - s [[I, 0], [0, 0]]``. An ``n``-state channel of
    relative degree ``r`` has ``n - r`` finite zeros; rounding turns the
    ``r`` infinite ones into huge finite values (here up to 1e4 times the
    largest pole), which the ``limit`` removes. A zero that cancels a pole
    (a mode the channel does not see) is kept: it shows as a circle on a cross.

    Examples
    --------
    >>> import control
    >>> sys = control.ss(control.tf([1, 2], [1, 3, 5]))   # one zero at -2
    >>> channel_zeros(sys).round(9)
    array([-2.+0.j])
    """
    limit = positive("limit", limit, "(relative to the largest pole)")
    if system.ninputs != 1 or system.noutputs != 1:
        raise ValueError(f"channel_zeros: need a SISO system, got {system.noutputs} outputs x "
                         f"{system.ninputs} inputs")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    n = A.shape[0]
    if n == 0:
        return np.zeros(0, complex)
    Ab, (s, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
    Bb, Cb = B / s[:, None], C * s[None, :]
    # scale the input and output so that B and C have the size of A
    nb, nc = np.abs(Bb).max(), np.abs(Cb).max()
    na = np.abs(Ab).max() or 1.0
    bs = na / nb if nb > 0 else 1.0
    cs = na / nc if nc > 0 else 1.0
    P = np.block([[Ab, Bb * bs], [Cb * cs, D * bs * cs]])
    E = np.zeros_like(P)
    E[:n, :n] = np.eye(n)
    z = scipy.linalg.eigvals(P, E)
    z = z[np.isfinite(z)]
    pmax = np.abs(np.linalg.eigvals(A)).max()
    z = z[np.abs(z) <= limit * max(pmax, 1e-300)]
    return z[np.argsort(np.abs(z))]


@dataclass(frozen=True)
class PoleZeroMap(Result):
    """Poles and zeros of one system, each with its kind and (poles) its mode label.

    Attributes
    ----------
    poles, zeros : ndarray of complex
        Poles and finite zeros (rad/s).
    pole_kinds, zero_kinds : tuple of str
        ``"system"`` (the aircraft and pilot) or ``"delay"`` (the Pade
        approximant of the wheelbase delay), one per pole / zero.
    pole_labels : tuple of str
        Mode label of each pole (``"y_h, 36.5 Hz"``; real poles
        ``"y_tn, 2.1 Hz (real)"``); empty for delay poles.
    title : str
        What the map is of, in words.
    pole_legend, zero_legend : str
        Legend entries of the system's poles and zeros.
    """

    poles: np.ndarray
    zeros: np.ndarray
    pole_kinds: tuple
    zero_kinds: tuple
    pole_labels: tuple
    title: str = "poles and zeros"
    pole_legend: str = "poles"
    zero_legend: str = "zeros"

    def in_band(self, band_hz=(0.1, 40.0)) -> np.ndarray:
        """The system's poles with natural frequency in a band.

        Parameters
        ----------
        band_hz : (float, float), optional
            Band (Hz), default 0.1-40 Hz.

        Returns
        -------
        ndarray of complex
            Poles (rad/s) of kind ``"system"`` with ``|p|/2pi`` in the band.
        """
        p = np.asarray(self.poles)
        wn = np.abs(p) / (2 * np.pi)
        keep = (np.asarray(self.pole_kinds) == "system") & (wn >= band_hz[0]) & (wn <= band_hz[1])
        return p[keep]

    _units = {"value": "rad/s", "zeta": "-"}

    def table(self) -> list[dict]:
        """One row per pole and zero: its value (rad/s), natural frequency (Hz), damping ratio (-), kind and label.

        Returns
        -------
        list of dict
        """
        rows = []
        for what, values, kinds, labels in (("pole", self.poles, self.pole_kinds, self.pole_labels),
                                            ("zero", self.zeros, self.zero_kinds, ())):
            for i, (p, k) in enumerate(zip(values, kinds)):
                w = abs(complex(p))
                rows.append({"what": what, "kind": k, "value": complex(p), "frequency_hz": w / (2 * np.pi),
                             "zeta": -complex(p).real / w if w > 0 else None,
                             "label": labels[i] if i < len(labels) else ""})
        return rows

    def headline(self) -> str:
        """One line: the title and the counts.

        Returns
        -------
        str
        """
        return f"{self.title}: {len(self.poles)} poles, {len(self.zeros)} finite zeros"


def pole_zero_map_plot(result, *, ax=None, fig=None, full=False, band_hz=(0.1, 40.0), title=None, labels=True):
    """Pole-zero map, zoomed on the ride band unless ``full``.

    Parameters
    ----------
    result : PoleZeroMap
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    full : bool, optional
        Show all poles and zeros (default: the ``band_hz`` modes only).
    band_hz : (float, float), optional
        The band of the zoom (Hz), default 0.1-40 Hz.
    title : str, optional
    labels : bool, optional
        Label the pole pairs by mode (default True).

    Returns
    -------
    control.ControlPlot
        Axes in rad/s, damping-ratio rays and natural-frequency arcs
        labelled in Hz; see :func:`aircraft_ss.plotting.draw_pole_zero_map`.
    """
    full = flag("full", full)
    labels = flag("labels", labels)
    if ax is None and fig is not None:        # a given figure: its first axes, or a new one
        from ..results import plot_axes

        ax = plot_axes(None, fig)
    from ..plotting import draw_pole_zero_map

    return draw_pole_zero_map(result, ax=ax, full=full, band_hz=band_hz, title=title,
                              labels=labels)


def _share(vectors: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Fraction of each column's squared norm in ``rows``."""
    v2 = np.abs(vectors) ** 2
    tot = v2.sum(axis=0)
    return v2[rows].sum(axis=0) / np.where(tot > 0, tot, 1.0)


def pole_zero_map(system: control.StateSpace, modes=None, delay_states=(), *,
                  title: str = "poles and zeros", limit: float = ZERO_LIMIT) -> PoleZeroMap:
    """Poles and zeros of a system, told apart and labelled.

    Parameters
    ----------
    system : control.StateSpace
        The system (SISO for zeros; a MIMO system gives poles only).
    modes : aircraft_ss.analysis.freevibration.DampedModes, optional
        The damped modes of the model the system belongs to: each system pole
        is labelled with the dominant DOF of the nearest of them.
    delay_states : sequence of str, optional
        State names of a Pade delay. Where the delay block is driven by the
        input alone (the case of :func:`~aircraft_ss.excitation.runway_system`)
        its own eigenvalues are the delay poles; a zero (otherwise also a
        pole) is of kind ``"delay"`` when its state direction, in the
        balanced coordinates of :func:`channel_zeros`, has more than half its
        squared norm on these states.
    title : str, optional
    limit : float, optional
        See :func:`channel_zeros`.

    Returns
    -------
    PoleZeroMap

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.analysis.freevibration import damped_modes
    >>> model = paper_model()
    >>> pz = pole_zero_map(model.to_statespace(), damped_modes(model))
    >>> len(pz.in_band()) > 10
    True
    """
    if not isinstance(system, control.StateSpace):
        raise ValueError(f"pole_zero_map: system must be a control.StateSpace, got "
                         f"{type(system).__name__}")
    if control.isdtime(system, strict=True):
        raise ValueError(f"pole_zero_map: system is discrete-time (dt = {system.dt}); the map "
                         f"draws s-plane damping rays and labels poles by rad/s: convert it "
                         f"first (e.g. with control.ss of the continuous plant)")
    limit = positive("limit", limit, "(relative to the largest pole)")
    if modes is not None and not (hasattr(modes, "poles") and hasattr(modes, "dominant")):
        raise ValueError(f"pole_zero_map: modes must be the DampedModes of the model "
                         f"(aircraft_ss.analysis.damped_modes) or None, got {type(modes).__name__}")
    A = np.asarray(system.A, dtype=float)
    n = A.shape[0]
    Ab, (scale, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
    lam = np.linalg.eigvals(A)
    rows = np.array([system.state_labels.index(s) for s in delay_states], dtype=int)
    others = np.setdiff1d(np.arange(n), rows)
    pk = np.full(lam.size, "system", dtype=object)
    if rows.size and not np.any(A[np.ix_(rows, others)]):
        # the delay block runs on its own: its eigenvalues are the delay poles
        free = list(range(lam.size))
        for d in np.linalg.eigvals(A[np.ix_(rows, rows)]):
            j = min(free, key=lambda k: abs(lam[k] - d))
            pk[j] = "delay"
            free.remove(j)
    elif rows.size:
        _, V = np.linalg.eig(Ab)
        pk[_share(V, rows) > 0.5] = "delay"
    labels = []
    for p, kind in zip(lam, pk):
        if kind != "system" or modes is None:
            labels.append("")
            continue
        ref = np.concatenate([modes.poles, np.conj(modes.poles)])
        dom = np.concatenate([modes.dominant, modes.dominant])
        i = int(np.argmin(np.abs(ref - p)))
        f = abs(p) / (2 * np.pi)
        real = abs(p.imag) <= 1e-9 * abs(p)
        labels.append(f"{dom[i]}, {f:.3g} Hz" + (" (real)" if real else ""))
    if system.ninputs == 1 and system.noutputs == 1:
        z = channel_zeros(system, limit)
        zk = np.full(z.size, "system", dtype=object)
        if rows.size and z.size:
            # kind of each zero from its state direction in balanced coordinates
            B, C = np.asarray(system.B) / scale[:, None], np.asarray(system.C) * scale[None, :]
            P = np.block([[Ab, B], [C, np.asarray(system.D)]])
            E = np.zeros_like(P)
            E[:n, :n] = np.eye(n)
            zz, W = scipy.linalg.eig(P, E)
            for k, zi in enumerate(z):
                j = int(np.argmin(np.abs(zz - zi)))
                if _share(W[:n, [j]], rows)[0] > 0.5:
                    zk[k] = "delay"
    else:
        z, zk = np.zeros(0, complex), np.zeros(0, object)
    return PoleZeroMap(lam, z, tuple(pk), tuple(zk), tuple(labels), title)
