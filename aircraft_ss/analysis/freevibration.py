"""Free vibration (the paper's Figs. 5-8) and the damped modes of the plant."""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import flag, positive
from ..algorithms.fastresponse import COND_MAX, ModalForm
from ..results import Result

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = ["free_vibration", "modal_superposition", "DampedModes", "damped_modes",
           "FreeVibrationStudy", "free_vibration_study"]


def _initial_state(model: Model, x0: Mapping[str, float]) -> np.ndarray:
    X0 = np.zeros(2 * model.n)
    for dof, value in x0.items():
        X0[model.index(dof)] = float(value)
    return X0


def free_vibration(model: Model, x0: Mapping[str, float] | None = None, duration: float = 2.0,
                   damping: bool = False, n_samples: int = 2001) -> control.TimeResponseData:
    """Free vibration from an initial displacement, by ``control.initial_response``.

    Parameters
    ----------
    model : Model
        The model.
    x0 : dict of str to float, optional
        Initial displacements by DOF (m, rad); the rest start at rest at zero.
        Default 1 mm at the tyre of the first gear (:attr:`Model.topology`):
        for the paper model the 1 mm nose-tyre displacement of its Figs. 5-8.
    duration : float, optional
        Length of the response (s); the paper shows 2 s.
    damping : bool, optional
        Keep the model's dampers; ``False`` (the default, the paper's case)
        drops every damper.
    n_samples : int, optional
        Number of time samples, uniformly spaced from 0 to ``duration``.

    Returns
    -------
    control.TimeResponseData
        Outputs named as the plant's (the DOFs, their rates and
        accelerations; m, rad, m/s, m/s^2); ``response.outputs[i]`` of
        output ``i``.

    Raises
    ------
    ValueError
        For a bad duration or sample count, or no ``x0`` for a model without
        gears.

    Notes
    -----
    Undamped, the response is the modal superposition
    ``x(t) = sum_i s_i s_i^T M x0 cos(omega_i t)`` (see :func:`modal_superposition`).
    Initial conditions are on displacements only; the velocity states start at zero.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> r = free_vibration(paper_model(), {"y_tn": 0.001}, duration=2.0)
    >>> y = r.outputs[r.output_labels.index("y_tn")]
    >>> print(f"{abs(y).max() * 1e3:.2f} mm")
    1.00 mm
    """
    damping = flag("damping", damping)
    if x0 is None:
        if not model.topology.gears:
            raise ValueError(f"x0: the {model.variant!r} variant has no gear, so no default "
                             "initial tyre displacement; give x0 by DOF")
        x0 = {model.topology.gears[0].tyre: 0.001}
    duration = positive("duration", duration, "s")
    if int(n_samples) < 2:
        raise ValueError(f"n_samples must be at least 2, got {n_samples!r}")
    sys = model.to_statespace(damping=damping)
    t = np.linspace(0.0, duration, int(n_samples))
    return control.initial_response(sys, t, _initial_state(model, x0))


def modal_superposition(model: Model, x0: Mapping[str, float], t) -> np.ndarray:
    """Closed-form undamped free vibration by modal superposition.

    Parameters
    ----------
    model : Model
    x0 : dict of str to float
        Initial displacements by DOF (m, rad), zero initial velocity.
    t : array_like
        Times (s).

    Returns
    -------
    ndarray, shape (n_dofs, len(t))
        Displacements (m, rad).

    Notes
    -----
    ``x(t) = S diag(cos(omega t)) S^T M x0`` with mass-normalised ``S``.
    """
    r = model.modes()
    q0 = r.shapes.T @ model.M @ _initial_state(model, x0)[: model.n]
    return r.shapes @ (q0[:, None] * np.cos(np.outer(r.omega, np.asarray(t, float))))


@dataclass(frozen=True)
class DampedModes(Result):
    """Poles of a damped plant, in pairs (oscillatory) or alone (overdamped).

    The one damped-modes type of the package: :func:`damped_modes` returns it
    and :class:`aircraft_ss.active.ModalTable` extends it with the modal
    controllability and observability.

    Attributes
    ----------
    poles : ndarray of complex, shape (m,)
        One pole per mode (1/s): the upper-half-plane pole of each pair, and
        each real pole; sorted by ``|p|``.
    frequency_hz : ndarray, shape (m,)
        Natural frequency ``|p| / 2 pi`` (Hz); for a real pole its corner
        frequency.
    damped_frequency_hz : ndarray, shape (m,)
        Damped natural frequency ``|Im p| / 2 pi`` (Hz), the frequency at
        which a pair oscillates; 0 for a real pole.
    zeta : ndarray, shape (m,)
        Damping ratio ``-Re p / |p|`` (dimensionless; 1 for a real pole).
    oscillatory : ndarray of bool, shape (m,)
        False for a real (overdamped) pole.
    dominant : tuple of str
        The DOF with the largest share of the mode's kinetic energy (see
        :func:`damped_modes`).
    vectors : ndarray of complex, shape (2n, m)
        Right eigenvectors in the plant's state coordinates (column ``i``
        of pole ``i``).
    left_vectors : ndarray of complex, shape (m, 2n)
        Left eigenvectors, rows scaled so that ``left_vectors[i] @
        vectors[:, i] == 1``.
    condition : float
        Condition number (dimensionless, >= 1) of the eigenvector matrix
        of the balanced state matrix
        (:func:`aircraft_ss.algorithms.fastresponse.eigenvector_condition`).
    """

    poles: np.ndarray
    frequency_hz: np.ndarray
    damped_frequency_hz: np.ndarray
    zeta: np.ndarray
    oscillatory: np.ndarray
    dominant: tuple[str, ...]
    vectors: np.ndarray = field(repr=False)
    left_vectors: np.ndarray = field(repr=False)
    condition: float = 1.0

    def table(self) -> list[dict]:
        """Table rows as dicts (the package's ``table()``: a list of dicts, one per row).

        Returns
        -------
        list of dict
            See :meth:`rows`.
        """
        return self.rows()

    def rows(self) -> list[dict]:
        """Table rows as dicts.

        Returns
        -------
        list of dict
            One per pole (a pair counted once): ``pole`` (1/s, complex),
            ``frequency_hz`` (natural, Hz), ``damped_frequency_hz`` (Hz),
            ``zeta`` (-), ``oscillatory`` (bool), ``dominant`` (DOF name).
        """
        return [{"pole": complex(p), "frequency_hz": float(w), "damped_frequency_hz": float(wd),
                 "zeta": float(z), "oscillatory": bool(o), "dominant": d}
                for p, w, wd, z, o, d in zip(self.poles, self.frequency_hz, self.damped_frequency_hz,
                                             self.zeta, self.oscillatory, self.dominant)]

    def markdown(self) -> str:
        """The table in Markdown.

        Returns
        -------
        str
            A Markdown table: pole (1/s), natural frequency (Hz), damping
            ratio (-), kind (oscillatory or real) and dominant DOF.
        """
        lines = ["| # | pole (1/s) | f_n (Hz) | damping ratio | kind | dominant DOF |",
                 "|---:|---|---:|---:|---|---|"]
        for i, r in enumerate(self.rows(), 1):
            p = r["pole"]
            pole = f"{p.real:.3f} ± {p.imag:.3f}j" if r["oscillatory"] else f"{p.real:.3f}"
            kind = "oscillatory" if r["oscillatory"] else "real (overdamped)"
            lines.append(f"| {i} | {pole} | {r['frequency_hz']:.3f} | {r['zeta']:.3f} | {kind} "
                         f"| {r['dominant']} |")
        return "\n".join(lines)

    def pole_zero_map(self, title: str = "poles of the damped plant"):
        """The poles (both of each pair) as a :class:`~aircraft_ss.analysis.polezero.PoleZeroMap`.

        Parameters
        ----------
        title : str, optional
            What the map is of, in words.

        Returns
        -------
        PoleZeroMap
            Poles (rad/s), each labelled ``"<dominant DOF>, <f_n> Hz"``; no zeros.
        """
        from .polezero import PoleZeroMap

        osc = np.asarray(self.oscillatory)
        poles = np.concatenate([self.poles, np.conj(self.poles[osc])])
        dom = list(self.dominant) + [d for d, o in zip(self.dominant, osc) if o]
        wn = np.concatenate([self.frequency_hz, self.frequency_hz[osc]])
        real = np.concatenate([~osc, np.zeros(int(osc.sum()), bool)])
        labels = tuple(f"{d}, {f:.3g} Hz" + (" (real)" if r else "")
                       for d, f, r in zip(dom, wn, real))
        return PoleZeroMap(poles, np.zeros(0, complex), ("system",) * poles.size, (), labels,
                           title, "poles", "zeros")

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        lines = [f"{'#':>3} {'f_n (Hz)':>9} {'zeta':>7}  kind         dominant"]
        for i, r in enumerate(self.rows(), 1):
            kind = "pair" if r["oscillatory"] else "real pole"
            lines.append(f"{i:>3} {r['frequency_hz']:>9.3f} {r['zeta']:>7.3f}  {kind:<12} {r['dominant']}")
        return "\n".join(lines)

    _units = {"pole": "1/s", "zeta": "-"}

    def headline(self) -> str:
        """One line: how many modes, pairs and real poles.

        Returns
        -------
        str
        """
        osc = int(np.sum(self.oscillatory))
        return (f"{len(self.poles)} damped modes: {osc} oscillatory pairs, {len(self.poles) - osc} real poles "
                f"(eigenvector condition {self.condition:.3g})")


def damped_modes_plot(result, *, ax=None, fig=None, full=False, band_hz=(0.1, 40.0), title=None):
    """Pole map of the damped plant, zoomed on the 0.1-40 Hz modes, each labelled.

    Parameters
    ----------
    result : DampedModes
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in; default a new figure.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    full : bool, optional
        Show every pole (default: the modes of ``band_hz``).
    band_hz : (float, float), optional
        Band of the zoom (Hz), default 0.1-40 Hz.
    title : str, optional

    Returns
    -------
    control.ControlPlot
        Axes in rad/s, damping-ratio rays and natural-frequency arcs in
        Hz, each pair labelled by dominant DOF and frequency.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> cplt = damped_modes(paper_model()).plot()
    >>> cplt.axes[0, 0].get_xlabel()
    'real part σ (rad/s)'
    """
    full = flag("full", full)
    return result.pole_zero_map().plot(ax=ax, fig=fig, full=full, band_hz=band_hz, title=title)


def damped_modes(model: Model, sys: control.StateSpace | None = None) -> DampedModes:
    r"""Natural frequencies, damping ratios and dominant DOFs of the damped plant.

    Parameters
    ----------
    model : Model
        The model (its DOF names and mass matrix).
    sys : control.StateSpace, optional
        A plant whose ``2n`` states are the model's displacements then
        velocities (m, rad, m/s, rad/s), for instance one with a feedback
        law closed around it; default ``model.to_statespace()``.

    Returns
    -------
    DampedModes
        Sorted by natural frequency; complex pairs once, real poles as such.

    Raises
    ------
    ValueError
        If ``sys`` does not have ``2 * model.n`` states.

    Warns
    -----
    RuntimeWarning
        If the eigenvector matrix is ill-conditioned (condition above
        :data:`aircraft_ss.algorithms.fastresponse.COND_MAX`): the poles are still
        right, the eigenvectors and dominant DOFs are not to be trusted.

    Notes
    -----
    One eigen-decomposition of the balanced state matrix
    (:class:`aircraft_ss.algorithms.fastresponse.ModalForm`). As ``control.damp``:
    :math:`\omega_n = |p|` and :math:`\zeta = -\mathrm{Re}\,p/|p|`; the
    damped frequency is :math:`|\mathrm{Im}\,p|`. A real pole has
    :math:`\zeta = 1` and stands for a mode that the heavy gear damping makes
    overdamped (or a first-order motion).

    The dominant DOF of a mode with velocity part :math:`v` of its right
    eigenvector is the one with the largest share of its kinetic energy,
    :math:`e_i = \mathrm{Re}(\bar v_i (M v)_i)` (:math:`\sum_i e_i =
    v^H M v`); for a diagonal mass matrix :math:`e_i = M_{ii} |v_i|^2`, the
    largest mass-weighted motion. The rule is independent of the units of
    the DOFs (m against rad).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> dm = damped_modes(paper_model())
    >>> int((~dm.oscillatory).sum()) > 0      # some modes are overdamped
    True
    >>> print(f"{dm.frequency_hz[7]:.3f} Hz, damped {dm.damped_frequency_hz[7]:.3f} Hz, {dm.dominant[7]}")
    4.918 Hz, damped 4.834 Hz, theta
    """
    sys = model.to_statespace() if sys is None else sys
    n = model.n
    if sys.nstates != 2 * n:
        raise ValueError(f"sys: expected the model's {2 * n} states (displacements then velocities), "
                         f"got {sys.nstates}")
    mf = ModalForm(np.asarray(sys.A, dtype=float))
    if mf.cond > COND_MAX:
        warnings.warn(f"damped_modes: the state matrix is nearly defective (eigenvector condition "
                      f"{mf.cond:.3g} > {COND_MAX:g}); the eigenvectors and dominant DOFs are not "
                      f"reliable", RuntimeWarning, stacklevel=2)
    lam = mf.lam[mf.keep]
    V, W = mf.right_vectors(), mf.left_vectors()
    order = np.argsort(np.abs(lam), kind="stable")
    lam, V, W = lam[order], V[:, order], W[order]
    wn = np.abs(lam)
    zeta = -lam.real / wn
    v = V[n:]
    energy = np.real(np.conj(v) * (model.M @ v))
    dominant = tuple(model.dofs[i] for i in np.argmax(energy, axis=0))
    return DampedModes(lam, wn / (2 * np.pi), np.abs(lam.imag) / (2 * np.pi), zeta, lam.imag != 0,
                       dominant, V, W, mf.cond)


@dataclass(frozen=True, eq=False)
class FreeVibrationStudy(Result):
    """Free vibration from several initial displacements, undamped and damped.

    Attributes
    ----------
    dof : str
        The DOF displaced at ``t = 0``.
    amplitudes : tuple of float
        Its initial displacements (m or rad).
    runs : dict
        ``(amplitude, damped)`` -> ``control.TimeResponseData`` of
        :func:`free_vibration` (outputs in m, rad, m/s, m/s^2 ...).
    units : dict of str to str
        SI unit of each output.
    words : dict of str to str
        Each output in words with its code name in brackets.
    """

    dof: str
    amplitudes: tuple
    runs: dict
    units: dict
    words: dict

    def peak(self, output: str, amplitude: float, damped: bool) -> float:
        """Largest ``|output|`` of one run (SI unit of the output).

        Parameters
        ----------
        output : str
            An output name of the plant.
        amplitude : float
            One of :attr:`amplitudes` (m or rad).
        damped : bool
            The damped run (True) or the undamped one.

        Returns
        -------
        float
        """
        damped = flag("damped", damped)
        r = self.runs[amplitude, damped]
        return float(np.abs(r.outputs[r.output_labels.index(output)]).max())

    def _amp_unit(self):
        from ..plotting import display_scale

        factor, unit = display_scale(np.array(self.amplitudes), self.units.get(self.dof, "m"))
        return unit, factor

    def table(self) -> list[dict]:
        """One row per initial displacement and damping: the largest ``abs(output)`` of each output (its SI unit).

        Returns
        -------
        list of dict
        """
        return [{"amplitude": float(a), "damped": d,
                 **{o: self.peak(o, a, d) for o in self.units if o in self.runs[a, d].output_labels}}
                for a in self.amplitudes for d in (False, True)]

    @property
    def _units(self):
        return {"amplitude": "m or rad", **self.units}

    def headline(self) -> str:
        """One line: which DOF was displaced.

        Returns
        -------
        str
        """
        return (f"free vibration from an initial {self.dof} displacement of "
                f"{', '.join(f'{a:g}' for a in self.amplitudes)} (SI), undamped and damped; peak |output|")


def free_vibration_study_plot(result, output, *, ax=None, fig=None, title=None):
    """Undamped (left) and damped (right) histories of one output.

    Parameters
    ----------
    result : FreeVibrationStudy
        The result to draw.
    output : str
        An output of the plant (``y_f``, ``theta`` ...).
    ax : sequence of two matplotlib.axes.Axes, optional
        The axes to draw the undamped and the damped histories in.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in; default a new one (or the figure of ``ax``).
    title : str, optional
        Figure title (default the output in words).

    Returns
    -------
    control.ControlPlot
        Two axes (1 x 2). Each is in a unit chosen from its data (mm,
        micrometres, mrad ...); they share one scale only when their
        peaks are within a factor 10. Every curve's legend says its
        initial displacement and whether it is damped.
    """
    import matplotlib.pyplot as plt

    from ..plotting import STYLES, control_plot, display_scale

    if output not in result.units:
        raise ValueError(f"output: unknown signal {output!r}; have {', '.join(result.units)}")
    peaks = [max(result.peak(output, a, d) for a in result.amplitudes) for d in (False, True)]
    ratio = max(peaks) / max(min(peaks), 1e-300)
    shared = ratio <= 10
    if ax is not None:
        axes = list(np.ravel(np.asarray(ax, dtype=object)))
        if len(axes) != 2:
            raise ValueError(f"ax: the free-vibration plot draws two axes; got {len(axes)}")
        fig = axes[0].figure
    else:
        if fig is None:
            fig = plt.figure(figsize=(10, 3.3), layout="constrained")
        axes = fig.subplots(1, 2, sharey=shared)
    unit0 = result.units[output]
    lines = []
    both = np.concatenate([result.runs[a, d].outputs[result.runs[a, d].output_labels.index(output)]
                           for a in result.amplitudes for d in (False, True)])
    din_unit, din_scale = result._amp_unit()
    for ax, damped in zip(axes, (False, True)):
        data = [result.runs[a, damped].outputs[result.runs[a, damped].output_labels.index(output)]
                for a in result.amplitudes]
        factor, unit = display_scale(both if shared else np.concatenate(data), unit0)
        kind = "damped" if damped else "undamped"
        mine = []
        for k, (a, y) in enumerate(zip(result.amplitudes, data)):
            color, ls, _ = STYLES[k % len(STYLES)]
            mine.extend(ax.plot(result.runs[a, damped].time, factor * y, color=color, ls=ls,
                                lw=0.9, label=f"{result.dof}(0) = {a * din_scale:g} {din_unit}, "
                                              f"{kind}"))
        lines.append(mine)
        ax.set_title(kind + ("" if shared else f" (own scale; peak {factor * peaks[damped]:.3g} "
                                               f"{unit})"), fontsize="medium")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(f"{result.words[output]} ({unit})")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small", loc="upper right")
    fig.suptitle(title or f"free vibration: {result.words[output]}")
    return control_plot(lines, np.array(axes).reshape(1, 2), fig)


def free_vibration_study(model: Model, dof: str | None = None, amplitudes=(0.001, 0.002),
                         duration: float = 2.0, n_samples: int = 2001) -> FreeVibrationStudy:
    """Free vibration from each initial displacement of one DOF, undamped and damped.

    Parameters
    ----------
    model : Model
    dof : str, optional
        The DOF displaced at ``t = 0`` (default the model's first DOF).
    amplitudes : sequence of float, optional
        Initial displacements (m, or rad for a rotation); default 1 and 2 mm.
    duration : float, optional
        Length of each run (s), default 2 s.
    n_samples : int, optional
        Samples per run.

    Returns
    -------
    FreeVibrationStudy

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> m = paper_model()
    >>> st = free_vibration_study(m, m.dofs[0], (0.001,), duration=0.5)
    >>> print(f"{st.peak(m.dofs[0], 0.001, False) * 1e3:.2f} mm")
    1.00 mm
    """
    from ..plotting import signal_label, signal_unit

    dof = model.dofs[0] if dof is None else dof
    if dof not in model.dofs:
        raise ValueError(f"dof: unknown DOF {dof!r}; the model has {', '.join(model.dofs)}")
    amplitudes = tuple(float(a) for a in np.atleast_1d(amplitudes))
    if not amplitudes or not all(np.isfinite(a) and a != 0 for a in amplitudes):
        raise ValueError(f"amplitudes must be finite and non-zero (m or rad), got {amplitudes!r}")
    runs = {(a, d): free_vibration(model, {dof: a}, duration, damping=d, n_samples=n_samples)
            for a in amplitudes for d in (False, True)}
    outs = runs[amplitudes[0], False].output_labels
    return FreeVibrationStudy(dof, amplitudes, runs, {o: signal_unit(model, o) for o in outs},
                              {o: signal_label(model, o) for o in outs})
