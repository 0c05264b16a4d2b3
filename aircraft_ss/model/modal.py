"""Undamped modal analysis: natural frequencies and mass-normalised shapes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..algorithms.blasthreads import blas_threads
from ..results import Result

__all__ = ["ModalResult", "modal_analysis"]


@dataclass(frozen=True, eq=False)
class ModalResult(Result):
    """Natural frequencies and mode shapes of ``(K - omega^2 M) X = 0``.

    Attributes
    ----------
    omega : ndarray, shape (n,)
        Natural frequencies (rad/s), ascending.
    shapes : ndarray, shape (n, n)
        Mass-normalised mode shapes, one per column
        (``shapes.T @ M @ shapes = I``); translations in m, rotations in rad
        per unit modal coordinate. Each column is signed so that its largest
        kinetic-energy component is positive.
    dofs : tuple of str
        DOF names, the rows of ``shapes``.
    labels : tuple of str
        Human-readable DOF names.
    M, K : ndarray, shape (n, n)
        The mass and stiffness matrices the modes belong to (SI).
    names : tuple of str or None
        A name per mode where the model gives one (``"fuselage bending 1"``
        for a flexible fuselage, see :func:`aircraft_ss.model.beam.beam_mode_names`);
        ``None`` otherwise.
    """

    omega: np.ndarray
    shapes: np.ndarray
    dofs: tuple[str, ...]
    labels: tuple[str, ...]
    M: np.ndarray
    K: np.ndarray
    names: tuple[str, ...] | None = None

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies (Hz), ascending."""
        return self.omega / (2 * np.pi)

    @property
    def energy_fractions(self) -> np.ndarray:
        """Share of each DOF in each mode's kinetic energy, shape (n, n).

        Column ``j`` is ``s_j * (M @ s_j)`` for mass-normalised ``s_j``; it sums
        to one. Unlike raw amplitudes it compares translations and rotations
        on one footing.
        """
        return self.shapes * (self.M @ self.shapes)

    @property
    def dominant(self) -> tuple[str, ...]:
        """The DOF with the largest kinetic-energy share in each mode."""
        return tuple(self.dofs[i] for i in np.argmax(self.energy_fractions, axis=0))

    def normalized_shapes(self, dofs: list[str] | None = None) -> np.ndarray:
        """Mode shapes scaled so each column's largest magnitude is 1.

        Parameters
        ----------
        dofs : list of str, optional
            Rows to keep (and scale over); default all.

        Returns
        -------
        ndarray, shape (len(dofs), n)
            Dimensionless relative amplitudes.
        """
        rows = self._rows(dofs)
        s = self.shapes[rows]
        scale = np.max(np.abs(s), axis=0)
        scale[scale == 0] = 1.0
        return s / scale

    def _rows(self, dofs):
        if dofs is None:
            return np.arange(len(self.dofs))
        unknown = [d for d in dofs if d not in self.dofs]
        if unknown:
            raise ValueError(f"unknown DOF {unknown[0]!r}; the model has {', '.join(self.dofs)}")
        return np.array([self.dofs.index(d) for d in dofs])

    def table(self, reference_hz=None) -> list[dict]:
        """Rows of the mode table: number, Hz, rad/s, dominant DOF and share (and ``name``
        where the model names its modes, see ``names``).

        Parameters
        ----------
        reference_hz : array_like, optional
            Reference frequencies (Hz) to compare with, one per mode.

        Returns
        -------
        list of dict
        """
        if reference_hz is not None:
            if isinstance(reference_hz, (str, bytes)):
                raise ValueError(f"reference_hz must be {len(self.omega)} frequencies (Hz), one per "
                                 f"mode, got {reference_hz!r}")
            try:
                reference_hz = np.asarray(reference_hz, dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"reference_hz must be {len(self.omega)} frequencies (Hz), one per "
                                 f"mode, got {reference_hz!r}") from None
            if reference_hz.shape != self.omega.shape:
                raise ValueError(f"reference_hz has shape {reference_hz.shape}: it must hold one "
                                 f"frequency (Hz) per mode, {len(self.omega)} for this model")
            if not np.isfinite(reference_hz).all():
                raise ValueError("reference_hz must be finite (Hz)")
        fr = self.energy_fractions
        rows = []
        for j in range(len(self.omega)):
            i = int(np.argmax(fr[:, j]))
            row = {
                "mode": j + 1,
                "frequency_hz": float(self.frequencies_hz[j]),
                "omega_rad_s": float(self.omega[j]),
                "dominant_dof": self.dofs[i],
                "dominant_label": self.labels[i],
                "energy_share": float(fr[i, j]),
            }
            if self.names is not None:
                row["name"] = self.names[j]
            if reference_hz is not None:
                row["paper_hz"] = float(reference_hz[j])
                row["difference_hz"] = float(self.frequencies_hz[j] - reference_hz[j])
            rows.append(row)
        return rows

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        lines = [f"{'mode':>4} {'f (Hz)':>9} {'omega (rad/s)':>14}  dominant DOF (energy share)"]
        for r in self.table():
            lines.append(
                f"{r['mode']:>4} {r['frequency_hz']:>9.3f} {r['omega_rad_s']:>14.3f}  "
                f"{r['dominant_dof']} ({r['dominant_label']}, {100 * r['energy_share']:.0f}%)"
                + (f"  {r['name']}" if "name" in r else "")
            )
        return "\n".join(lines)

    _units = {"omega_rad_s": "rad/s", "energy_share": "-"}

    def headline(self) -> str:
        """One line: how many modes over which band.

        Returns
        -------
        str
        """
        f = self.frequencies_hz
        return f"{f.size} undamped modes, {f[0]:.4g} to {f[-1]:.4g} Hz"


def modal_result_plot(result, modes=None, dofs=None, *, ax=None, fig=None, lever_arms=None):
    """Bar chart of the relative mode shapes, rotations as motions at a lever arm.

    Parameters
    ----------
    result : ModalResult
        The result to draw.
    modes : list of int, optional
        1-based mode numbers to draw (default: the first three).
    dofs : list of str, optional
        DOFs to draw (default: all).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is made if omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    lever_arms : dict of str to (float, str), optional
        For a rotational DOF, a lever arm (m) and where it is
        (``{"theta": (7.76, "nose gear mount")}``, see
        :func:`aircraft_ss.plotting.lever_arms`): the rotation is drawn
        as the vertical motion ``angle x arm`` (m) there, on the same
        footing as the translations, and labelled so. Without it the
        rotations are drawn in rad beside metres.

    Returns
    -------
    control.ControlPlot
        One axes: bars per mode (legend: mode, frequency and dominant
        DOF), amplitudes relative to each mode's largest drawn entry.
    """
    from ..plotting import control_plot
    from ..results import plot_axes

    modes = [1, 2, 3] if modes is None else list(modes)
    for m in modes:
        if not 1 <= m <= len(result.omega):
            raise ValueError(f"mode {m} out of range 1..{len(result.omega)}")
    names = list(result.dofs) if dofs is None else list(dofs)
    rows = result._rows(names)
    arms = dict(lever_arms or {})
    unknown = [d for d in arms if d not in result.dofs]
    if unknown:
        raise ValueError(f"lever_arms: unknown DOF {unknown[0]!r}; the model has {', '.join(result.dofs)}")
    factor = np.array([float(arms[d][0]) if d in arms else 1.0 for d in names])
    s = result.shapes[rows] * factor[:, None]
    scale = np.max(np.abs(s), axis=0)
    scale[scale == 0] = 1.0
    rel = s / scale
    ax = plot_axes(ax, fig, figsize=(9, 3.8))
    width = 0.8 / len(modes)
    x = np.arange(len(names))
    bars = []
    dominant = result.dominant
    for i, m in enumerate(modes):
        bars.extend(ax.bar(x + (i - (len(modes) - 1) / 2) * width, rel[:, m - 1], width,
                           label=f"mode {m}: {result.frequencies_hz[m - 1]:.2f} Hz "
                                 f"({dominant[m - 1]})", color=f"C{i}",
                           hatch=("", "//", "..", "xx")[i % 4], edgecolor="white", lw=0.3))
    ax.axhline(0, color="k", lw=0.8)
    ticks = [f"{d}\n× {arms[d][0]:.3g} m" if d in arms else d for d in names]
    ax.set_xticks(x, ticks, fontsize="small")
    drawn = [d for d in names if d in arms]
    if drawn:
        ax.set_xlabel("DOF; rotations as vertical motion (m) at a lever arm: " + ", ".join(
            f"{d} at the {arms[d][1]} ({arms[d][0]:.3g} m)" for d in drawn), fontsize="small")
    else:
        ax.set_xlabel("DOF")
    ax.set_ylabel("relative amplitude (-)")
    ax.set_ylim(-1.1, 1.1)
    legend = ax.legend(fontsize="small")
    ax.grid(axis="y", alpha=0.3)
    return control_plot([bars], [[ax]], ax.figure, legend)


def modal_analysis(M, K, dofs, labels=None) -> ModalResult:
    """Solve the undamped eigenproblem ``(K - omega^2 M) X = 0``.

    Parameters
    ----------
    M : array_like, shape (n, n)
        Symmetric positive-definite mass matrix (kg, kg*m^2); need not be diagonal.
    K : array_like, shape (n, n)
        Symmetric positive-definite stiffness matrix (N/m, N*m/rad, ...).
    dofs : sequence of str
        DOF names.
    labels : sequence of str, optional
        Human-readable DOF names (default: the DOF names).

    Returns
    -------
    ModalResult
        Frequencies ascending, mass-normalised shapes.

    Notes
    -----
    Solved as a symmetric-definite generalised eigenproblem (LAPACK ``sygvd``
    via :func:`scipy.linalg.eigh`), which returns ``S`` with
    ``S.T M S = I`` and ``S.T K S = diag(omega^2)``. Its rounding is about
    ``n eps max(omega^2)`` on every ``omega^2``; where that exceeds 1e-8 of
    the slowest (a fine beam mesh: the range grows as the fourth power of the
    number of elements), the modes below the geometric mean of the range are
    taken from the inverse pencil ``(M, K)`` instead (LAPACK factors ``K``,
    and on assembled element matrices the slow modes keep their relative
    accuracy). Measured on beams of 100, 400 and 1,000 elements against
    coarser nested meshes, every frequency is then resolved to about
    ``n eps sqrt(max / min)`` (see
    :func:`~aircraft_ss.model.conditioning.eigenvalue_resolution`), where the
    direct solve put the slowest of the 1,000-element beam 7 % low.

    Examples
    --------
    Two equal masses between three equal springs (k = m = 1) have
    ``omega = 1`` and ``sqrt(3)`` rad/s:

    >>> import numpy as np
    >>> r = modal_analysis(np.eye(2), [[2, -1], [-1, 2]], ["x1", "x2"])
    >>> np.round(r.omega ** 2, 12)
    array([1., 3.])
    """
    M = np.asarray(M, dtype=float)
    K = np.asarray(K, dtype=float)
    dofs = tuple(dofs)
    n = len(dofs)
    if M.shape != (n, n) or K.shape != (n, n):
        raise ValueError(f"M and K must be {n}x{n} for {n} DOFs, got {M.shape} and {K.shape}")
    with blas_threads(1):     # a small problem: BLAS threads only wait for each other
        w2, S = scipy.linalg.eigh(K, M)
    if w2[0] <= 0:
        raise ValueError(f"K is not positive definite (smallest eigenvalue {w2[0]:.3g})")
    if n * np.finfo(float).eps * w2[-1] / w2[0] > 1e-8:
        mu, V = scipy.linalg.eigh(M, K)              # mu = 1 / omega^2, V.T K V = I
        low = w2 < np.sqrt(w2[0] * w2[-1])
        w2_inv = 1.0 / mu[::-1]
        S_inv = V[:, ::-1] / np.sqrt(mu[::-1])       # mass-normalised
        w2 = np.where(low, w2_inv, w2)
        S = np.where(low[None, :], S_inv, S)
    energy = S * (M @ S)
    lead = np.argmax(energy, axis=0)
    signs = np.sign(S[lead, np.arange(n)])
    signs[signs == 0] = 1.0
    return ModalResult(np.sqrt(w2), S * signs, dofs, tuple(labels or dofs), M, K)
