"""Transmissibility from seat, floor or runway to an occupant's head, with its peaks and pole-zero maps."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import flag, frequencies
from ..algorithms.fastresponse import modal_frequency_response
from ..algorithms.grids import omega_grid
from ..algorithms.peaks import find_peaks
from ..algorithms.signals import subsystem
from ..excitation.inputs import runway_frequency_response, runway_system
from ..model.naming import floor_outputs
from ..results import Result

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = ['DEFAULT_OMEGA', 'Transmissibility', 'base_transmissibility', 'carried_bodies', 'floor_to_head',
           'runway_to_head', 'seat_to_head']

#: Default frequencies (rad/s): 1000 points log-spaced over 0.1-100 Hz.
DEFAULT_OMEGA = omega_grid()


def carried_bodies(model: Model, seat: str, head: str) -> tuple[str, ...]:
    """The bodies a seat carries up to a head, when the seat is their only support.

    Parameters
    ----------
    model : Model
        The model.
    seat : str
        DOF of the seat (the base whose motion is prescribed).
    head : str
        DOF of the response, carried by the seat.

    Returns
    -------
    tuple of str
        The DOFs coupled to ``head`` (through masses, springs or dampers)
        once ``seat`` is held, in model order, ``head`` among them.

    Raises
    ------
    ValueError
        If ``head`` is ``seat``, not a DOF, or also supported otherwise than
        through the seat (a link to the ground, or to the fuselage other
        than through the seat).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> carried_bodies(paper_model(), "y_s", "y_h")
    ('y_p', 'y_l', 'y_u', 'y_h')
    """
    for d, what in ((head, "head"), (seat, "seat")):
        _require_dof(model, d, what)
    if head == seat:
        raise ValueError(f"head: {head!r} is the seat itself")
    s = model.index(seat)
    coupled = (np.abs(model.M) + np.abs(model.C) + np.abs(model.K)) > 0
    coupled[s, :] = coupled[:, s] = False
    group = {model.index(head)}
    frontier = list(group)
    while frontier:
        new = set(np.flatnonzero(coupled[frontier].any(axis=0))) - group
        group |= new
        frontier = list(new)
    rows = sorted(group)
    grounded = np.abs(np.hstack([model.K_r, model.C_r])[rows]).sum(axis=1) > 0
    fuselage = {d for d in (model.description.fuselage or {}).values() if d}
    others = [model.dofs[i] for i in rows if model.dofs[i] in fuselage]
    if grounded.any() or others:
        bad = [model.dofs[r] for r, g in zip(rows, grounded) if g] + others
        raise ValueError(f"{head!r} is not carried by the seat {seat!r} alone: "
                         f"{', '.join(bad)} also rest(s) on the ground or the fuselage")
    return tuple(model.dofs[i] for i in rows)


def base_transmissibility(M, C, K, i_base: int, i_carried, i_response: int, omega, chunk: int = 2048):
    r"""Complex ratio ``X[i_response] / X[i_base]`` with the base motion prescribed, batched.

    The package's one seat-to-head kernel: :func:`seat_to_head` uses it for
    one model, :func:`aircraft_ss.analysis.population.pilot_population` for a stack
    of sampled pilots.

    Parameters
    ----------
    M, C, K : ndarray, shape (n, n) or (N, n, n)
        Mass (kg, kg*m^2), damping (N*s/m) and stiffness (N/m) matrices.
    i_base : int
        Index of the prescribed DOF (the seat).
    i_carried : array_like of int
        Indices of the DOFs it carries (``p``), ``i_response`` among them.
    i_response : int
        Index of the response DOF (the head).
    omega : array_like, shape (F,)
        Angular frequencies (rad/s).
    chunk : int, optional
        Variants solved per batch (memory bound), default 2048.

    Returns
    -------
    ndarray of complex, shape (N, F)
        The ratio, dimensionless; equal to that of the accelerations. One
        row for 2-D matrices.

    Notes
    -----
    With ``Z(w) = -w^2 M + j w C + K`` and the base ``s`` prescribed,
    :math:`X_p = -Z_{pp}^{-1} (j\omega C + K)_{ps} X_s` (the carried bodies
    are linked to nothing but each other and the base, which the mass-spring
    graph of :func:`carried_bodies` checks), solved by batched
    :func:`numpy.linalg.solve` for every variant and frequency.

    Examples
    --------
    >>> import numpy as np
    >>> M, K, C = np.diag([1.0, 1.0]), np.array([[1e4, -1e4], [-1e4, 1e4]]), np.zeros((2, 2))
    >>> H = base_transmissibility(M, C, K, 0, [1], 1, [0.0, 50.0])    # undamped, wn = 100 rad/s
    >>> print(np.round(H.real, 4))
    [[1.     1.3333]]
    """
    M, C, K = (np.asarray(X, dtype=float) for X in (M, C, K))
    if M.ndim == 2:
        M, C, K = M[None], C[None], K[None]
    rest, base = np.asarray(i_carried, dtype=int), int(i_base)
    omega = np.asarray(omega, dtype=float)
    N = M.shape[0]
    H = np.empty((N, omega.size), dtype=complex)
    j = int(np.flatnonzero(rest == i_response)[0])
    w = omega[None, :, None, None]
    ix = np.ix_(np.arange(N), rest, rest)
    Mpp, Cpp, Kpp = M[ix][:, None], C[ix][:, None], K[ix][:, None]
    Cps, Kps = C[:, rest, base][:, None, :, None], K[:, rest, base][:, None, :, None]
    for s in range(0, N, chunk):
        sl = slice(s, s + chunk)
        Z = -w ** 2 * Mpp[sl] + 1j * w * Cpp[sl] + Kpp[sl]
        X = np.linalg.solve(Z, -(1j * w * Cps[sl] + Kps[sl]))
        H[sl] = X[:, :, j, 0]
    return H


@dataclass(frozen=True)
class Transmissibility(Result):
    """A transmissibility, its peaks and, where it is one, its transfer function.

    Attributes
    ----------
    name : str
        What it is, e.g. ``"seat-to-head"``.
    response : control.FrequencyResponseData
        SISO response (``.omega`` rad/s), input and output named.
    units : str
        Units of the gain, e.g. ``"(m/s^2)/(m/s^2)"``.
    system : control.StateSpace or None
        The SISO state-space system whose response this is, when there is
        one (pole-zero map); None for a ratio of two responses.
    note : str
        How it was computed.
    map : aircraft_ss.analysis.polezero.PoleZeroMap or None
        Poles (labelled by mode, Pade delay poles apart) and finite zeros of
        ``system``, when there is one.
    title : str
        What it is in words, with the code name of the channel in brackets,
        for plot titles and tables.
    """

    name: str
    response: control.FrequencyResponseData
    units: str
    system: control.StateSpace | None = None
    note: str = ""
    map: object = None
    title: str = ""

    @property
    def peaks(self) -> tuple:
        """Resonance peaks (:func:`find_peaks` with its defaults)."""
        return find_peaks(self.response)

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Frequencies of the response (Hz)."""
        return np.asarray(self.response.omega) / (2 * np.pi)

    @property
    def magnitude(self) -> np.ndarray:
        """Magnitude of the response (units of :attr:`units`)."""
        return np.abs(np.asarray(self.response.complex).reshape(-1))

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        f = self.frequencies_hz
        lines = [f"{self.name} transmissibility, {self.units}, {f[0]:.3g}-{f[-1]:.3g} Hz"]
        if self.note:
            lines.append(f"  {self.note}")
        lines.append(f"  {'peak':>4}  {'frequency (Hz)':>14}  {'gain':>10}")
        for k, p in enumerate(self.peaks, start=1):
            lines.append(f"  {k:>4}  {p.frequency_hz:>14.3f}  {p.gain:>10.4g}")
        if not self.peaks:
            lines.append("  (no peak)")
        return "\n".join(lines)

    @property
    def label(self) -> str:
        """The title in words (:attr:`title`, else :attr:`name`)."""
        return self.title or f"{self.name} transmissibility"

    def pole_zero_plot(self, ax=None, *, full: bool = False, band_hz=(0.1, 40.0), title=None):
        """Pole-zero map of :attr:`system`, zoomed on the 0.1-40 Hz modes.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; default a new figure.
        full : bool, optional
            Show every pole and zero (default: the modes of ``band_hz``).
        band_hz : (float, float), optional
            Band of the zoom (Hz), default 0.1-40 Hz.
        title : str, optional

        Returns
        -------
        control.ControlPlot
            Axes in rad/s with a damping-ratio and natural-frequency (Hz)
            grid, each pole pair labelled by its mode, the Pade delay's poles
            and zeros in their own markers (:meth:`PoleZeroMap.plot`).

        Raises
        ------
        ValueError
            If this transmissibility is a ratio of responses (no system).
        """
        full = flag("full", full)
        if self.system is None:
            raise ValueError(
                f"the {self.name} transmissibility is a ratio of two responses, not one transfer "
                "function: no pole-zero map (use floor_to_head of the 'pilot' variant or runway_to_head)")
        from .polezero import pole_zero_map

        pz = self.map if self.map is not None else pole_zero_map(self.system, title=self.label)
        return pz.plot(ax=ax, full=full, band_hz=band_hz, title=title)

    def table(self) -> list[dict]:
        """One row per resonance peak: frequency (Hz) and gain (the transmissibility's units).

        Returns
        -------
        list of dict
        """
        rows = [{"peak": k, "frequency_hz": p.frequency_hz, "gain": p.gain}
                for k, p in enumerate(self.peaks, start=1)]
        return rows or [{"peak": None, "frequency_hz": None, "gain": float(self.magnitude.max())}]

    @property
    def _units(self):
        return {"gain": self.units}


def transmissibility_plot(result, *, ax=None, fig=None, others=(), labels=None, title=None, phase=True):
    """Bode plot in Hz: magnitude with its unit, and phase (deg).

    Parameters
    ----------
    result : Transmissibility
        The result to draw.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in; default a new one.
    ax : matplotlib.axes.Axes or array of two, optional
        Magnitude and phase axes to draw in; one Axes draws the
        magnitude only.
    others : sequence of Transmissibility, optional
        More curves of the same units for the same figure.
    labels : sequence of str, optional
        Legend labels (default the titles).
    title : str, optional
        Figure title (default this one's title).
    phase : bool, optional
        Draw the phase panel (default True).

    Returns
    -------
    control.ControlPlot
        See :func:`aircraft_ss.plotting.bode`: the phases of all curves
        on consistent branches, curves told apart by line style.
    """
    phase = flag("phase", phase)
    from ..plotting import bode

    if ax is not None and np.size(np.asarray(ax, dtype=object)) == 1:
        phase = False
    curves = [result, *others]
    bad = [c.name for c in curves if c.units != result.units]
    if bad:
        raise ValueError(f"others: {bad[0]!r} is in different units from {result.units}")
    labels = [c.label for c in curves] if labels is None else list(labels)
    out, inp = result.response.output_labels[0], result.response.input_labels[0]
    return bode([(c.frequencies_hz, np.asarray(c.response.complex).reshape(-1), lab)
                 for c, lab in zip(curves, labels)],
                magnitude_label=f"|{out} / {inp}| ({_pretty(result.units)})",
                title=title or (result.label if not others else None), fig=fig, ax=ax,
                phase=phase)


def _pretty(units: str) -> str:
    return units.replace("^2", "²")


# ---------------------------------------------------------------------------
# helpers


def _siso(sys: control.StateSpace, output: str, input: str) -> control.StateSpace:
    """One channel of a plant, keeping the state names."""
    return subsystem(sys, [output], [input], name=f"{sys.name}_{output}_{input}")


def _map(model: Model, system, delay, title):
    from .freevibration import damped_modes
    from .polezero import pole_zero_map

    pz = pole_zero_map(system, damped_modes(model), delay, title=title)
    return type(pz)(pz.poles, pz.zeros, pz.pole_kinds, pz.zero_kinds, pz.pole_labels, title,
                    "aircraft and pilot poles", f"zeros of {system.input_labels[0]} -> "
                    f"{system.output_labels[0]}")


def _require_dof(model: Model, name: str, what: str) -> None:
    if name not in model.dofs:
        raise ValueError(f"{what}: the {model.variant!r} variant has no DOF {name!r} "
                         f"(its DOFs: {', '.join(model.dofs)})")


def _occupant(model: Model, occupant, what: str):
    """The occupant of that name (default the first), with an error naming the variant."""
    if not model.topology.occupants:
        raise ValueError(f"{what}: the {model.variant!r} variant has no occupant "
                         f"(its DOFs: {', '.join(model.dofs)}); use a variant that keeps one")
    return model.topology.occupant(occupant)


def _who(model: Model, occ) -> str:
    """``"<occupant>: "`` in notes where the model has several occupants."""
    return f"{occ.name}: " if len(model.topology.occupants) > 1 else ""


def _ratio(model: Model, omega, numerator: np.ndarray, denominator: np.ndarray):
    """``(numerator @ x) / (denominator @ x)`` over the model's ground inputs, least squares.

    ``numerator`` and ``denominator`` weight the DOF displacements ``x``.
    Both motions respond to every ground input ``i`` (``N_i``, ``D_i``);
    where the ratio is the same for all, ``R = sum conj(D_i) N_i / sum |D_i|^2``
    returns it, and stays defined where one ``D_i`` has a zero.
    Displacements rather than accelerations keep the ratio accurate as
    ``w -> 0`` (both accelerations vanish like ``w^2``).
    """
    plant = model.to_statespace()
    sub = subsystem(plant, list(model.dofs), list(model.ground_inputs))
    fr = modal_frequency_response(sub, frequencies(omega, non_negative=True))
    H = np.asarray(fr.complex).reshape(sub.noutputs, sub.ninputs, -1)
    N = np.einsum("d,diw->iw", numerator, H)
    D = np.einsum("d,diw->iw", denominator, H)
    return np.asarray(fr.omega, dtype=float), (np.conj(D) * N).sum(axis=0) / (np.abs(D) ** 2).sum(axis=0)


def _frd(values, omega, output, input, name):
    return control.FrequencyResponseData(np.asarray(values).reshape(1, 1, -1), omega,
                                         inputs=[input], outputs=[output], name=name,
                                         sysname=name, return_magphase=True, plot_type="bode")


# ---------------------------------------------------------------------------
# the transmissibilities


def seat_to_head(model: Model, omega=None, *, occupant: str | None = None) -> Transmissibility:
    """Seat-to-head acceleration transmissibility of an occupant (head'' / seat'').

    Parameters
    ----------
    model : Model
        Any variant with the occupant (``"full"``, ``"vertical"``, ``"pilot"``).
    omega : array_like, optional
        Frequencies (rad/s), default :data:`DEFAULT_OMEGA` (0.1-100 Hz).
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.
        Its seat and head bodies are the ratio's denominator and numerator.

    Returns
    -------
    Transmissibility
        Dimensionless; ``system`` is None (the seat motion is prescribed,
        not an input of the plant).

    Raises
    ------
    ValueError
        If the model has no occupant (of that name), the head is not carried
        by the seat alone (:func:`carried_bodies`), or bad frequencies.

    Notes
    -----
    ``T(jw) = Y_h''(jw) / Y_s''(jw) = Y_h(jw) / Y_s(jw)`` (``Y'' = -w^2 Y``
    for both) with the seat motion prescribed: the bodies ``p`` it carries
    obey ``X_p = -Z_pp^-1 (j w C + K)_ps X_s`` with ``Z = -w^2 M + j w C +
    K`` (:func:`base_transmissibility`). It depends on the carried bodies
    only, not on what moves the seat, and ``T -> 1`` as ``w -> 0``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.analysis.transmissibility import seat_to_head
    >>> T = seat_to_head(paper_model("pilot"))
    >>> print(T.peaks[0])
    4.055 Hz: 1.394
    """
    occ = _occupant(model, occupant, "seat-to-head")
    head, seat = occ.head, occ.seat
    w = frequencies(DEFAULT_OMEGA if omega is None else omega, non_negative=True)
    if head == seat:                      # a one-body occupant: its seat is its head
        R = np.ones(w.size, complex)
    else:
        carried = carried_bodies(model, seat, head)
        R = base_transmissibility(model.M, model.C, model.K, model.index(seat),
                                  [model.index(d) for d in carried], model.index(head), w)[0]
    name = f"{model.description.name}_{model.variant}"
    return Transmissibility(
        "seat-to-head", _frd(R, w, f"{head}_ddot", f"{seat}_ddot", f"{name}_seat_to_head"),
        "(m/s^2)/(m/s^2)", None, f"{_who(model, occ)}{head} / {seat} of the {model.variant!r} variant",
        title=f"{_who(model, occ)}seat to head acceleration, {model.variant} model "
              f"[{head}_ddot / {seat}_ddot]")


def floor_to_head(model: Model, omega=None, *, occupant: str | None = None) -> Transmissibility:
    """Floor-to-head acceleration transmissibility of an occupant (head'' / floor'').

    Parameters
    ----------
    model : Model
        The full model (the fuselage point under the seat, output
        ``floor_ddot``) or the ``"pilot"`` variant (the seat on a moving
        floor, the occupant's floor input).
    omega : array_like, optional
        Frequencies (rad/s), default :data:`DEFAULT_OMEGA` (0.1-100 Hz).
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    Transmissibility
        Dimensionless. For the ``"pilot"`` variant ``system`` is its SISO
        plant from the occupant's floor input to the head (a pole-zero map is
        available).

    Raises
    ------
    ValueError
        If the model has no occupant (of that name), e.g. the ``"aircraft"``
        variant.

    Notes
    -----
    Pilot variant: the plant's input is the floor displacement ``z``, so the
    floor acceleration is ``-w^2 Z`` and, the head's being ``-w^2 Y_h``,
    ``T = Y_h(jw) / Z(jw)``: one transfer function. Full model:
    ``T = Y_h''(jw) / F''(jw) = Y_h / F`` with the floor motion ``F = p @ X``
    of the seat's fuselage point, a ratio of two responses of the plant
    (combined over the runway inputs by least squares, as in
    :func:`seat_to_head`); both give the same curve since the occupant is
    driven through the floor alone.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.analysis.transmissibility import floor_to_head
    >>> print(floor_to_head(paper_model()).peaks[0])
    2.568 Hz: 2.268
    """
    occ = _occupant(model, occupant, "floor-to-head")
    head = occ.head
    plant = model.to_statespace()
    omega = DEFAULT_OMEGA if omega is None else omega
    if occ.floor_input is not None:
        system = _siso(plant, head, occ.floor_input)
        fr = modal_frequency_response(system, frequencies(omega, non_negative=True))
        return Transmissibility(
            "floor-to-head", _frd(fr.complex, np.asarray(fr.omega), f"{head}_ddot",
                                  f"{occ.floor_input}_ddot", f"{plant.name}_floor_to_head"),
            "(m/s^2)/(m/s^2)", system,
            f"{_who(model, occ)}{head} / {occ.floor_input} of the {model.variant!r} variant "
            "(one transfer function)",
            _map(model, system, (), f"{_who(model, occ)}floor to head, occupant on a moving floor "
                                    f"[{occ.floor_input} -> {head}_ddot]"),
            f"{_who(model, occ)}floor to head acceleration, occupant on a moving floor "
            f"[{occ.floor_input} -> {head}_ddot]")
    w, R = _ratio(model, omega, np.eye(model.n)[model.index(head)], model.point_vector(occ.point))
    floor = floor_outputs(model)[occ.name]
    return Transmissibility(
        "floor-to-head", _frd(R, w, f"{head}_ddot", floor, f"{plant.name}_floor_to_head"),
        "(m/s^2)/(m/s^2)", None,
        f"{_who(model, occ)}{head} / floor ({occ.point}) of the {model.variant!r} variant",
        title=f"{_who(model, occ)}floor to head acceleration, {model.variant} model "
              f"[{head}_ddot / {floor}]")


def runway_to_head(model: Model, speed, omega=None, *, occupant: str | None = None,
                   pade_order=6) -> Transmissibility:
    """Runway-to-head transmissibility of an occupant (head'' / r) while taxiing (one track).

    Parameters
    ----------
    model : Model
        A model with runway geometry (the full model).
    speed : float
        Ground speed (m/s), > 0.
    omega : array_like, optional
        Frequencies (rad/s), default :data:`DEFAULT_OMEGA` (0.1-100 Hz).
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.
    pade_order : int, optional
        Order of the Pade delay in :attr:`Transmissibility.system`.

    Returns
    -------
    Transmissibility
        Units (m/s^2)/m; ``response`` with the exact delay
        (:func:`~aircraft_ss.excitation.runway_frequency_response`), ``system``
        the SISO channel of :func:`~aircraft_ss.excitation.runway_system`
        (Pade delay; valid below ``w tau`` of its stated band) for pole-zero maps.

    Raises
    ------
    ValueError
        For a speed that is not > 0, a model without gears or without the
        occupant.

    Notes
    -----
    ``T(jw) = H_n(jw) + (H_l(jw) + H_r(jw)) exp(-j w tau)``, ``tau = (l_n + l_t)/V``,
    for the head acceleration ``H_i`` per metre of runway at each tyre. The
    delay makes a comb: notches where nose and main inputs cancel, near
    ``f = (k + 1/2) V / (l_n + l_t)``.

    The pole-zero map of ``system`` shows the Pade approximant's poles and
    zeros beside the aircraft's: order 6 holds to 1e-3 only for
    ``w tau < 5.9`` (at 30 m/s, up to about 2.9 Hz); read the map's aircraft
    poles, not its delay artefacts, and the ``response`` for gains.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.analysis.transmissibility import runway_to_head
    >>> T = runway_to_head(paper_model(), speed=30.0)
    >>> print(max(T.peaks, key=lambda p: p.gain))
    4.644 Hz: 2158
    """
    out = f"{_occupant(model, occupant, 'runway-to-head').head}_ddot"
    omega = DEFAULT_OMEGA if omega is None else omega
    H = runway_frequency_response(model, omega, speed)
    values = np.asarray(H.complex)[H.output_labels.index(out), 0]
    full = runway_system(model, speed, pade_order=pade_order)
    system = _siso(full, out, "r")
    plant_states = model.to_statespace().state_labels
    delay = [s for s in system.state_labels if s not in plant_states]
    title = f"runway height to head acceleration at {float(speed):g} m/s [r -> {out}]"
    return Transmissibility(
        f"runway-to-head ({float(speed):g} m/s)",
        _frd(values, np.asarray(H.omega), out, "r", f"{H.sysname}_to_head"),
        "(m/s^2)/m", system, f"exact wheelbase delay; system: Pade order {pade_order}",
        _map(model, system, delay, title + f", Pade order {pade_order}"), title)
