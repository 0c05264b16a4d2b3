"""Runway excitation: wheelbase-delayed runway inputs, taxi runs and landing impact.

Rolling at speed ``V`` along a runway of height ``h(s)``, a tyre a distance
``d`` behind the leading tyre meets every feature ``d / V`` later. For the
paper model the nose tyre leads (at ``x = -l_n``, 7.76 m ahead of the centre
of gravity) and the main tyres follow at ``x = +l_t`` (1.94 m aft), so

    r_n(t) = h(V t),    r_l(t) = r_r(t) = h(V t - (l_n + l_t)),

a delay ``tau = (l_n + l_t) / V`` on the main tyres. The tyre positions are
not typed anywhere: :func:`runway_geometry` reads them from the model's gears
(:attr:`~aircraft_ss.model.Model.topology`), as the fuselage point each gear's
strut hangs from, whose vertical motion (bounce + x pitch + z roll) gives its
``x`` aft and ``z`` left of the centre of gravity.

With one track (``tracks=1``) every tyre rolls on the same profile. With
three (``tracks=3``) every tyre rolls on its own line of the surface (the
nose on the centre line, :func:`aircraft_ss.excitation.tracks.surface_profiles`).
Two (``tracks=2``, deprecated: :data:`TWO_TRACKS_DEPRECATED`) put each tyre
left of the centre line (``z > 0``) on the left profile, each tyre right of
it on the right profile, and a tyre on the centre line (the nose tyre) on
their mean.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import control
import numpy as np
import scipy.signal

from .._checks import check_speed, flag, frequencies, positive, uniform_grid
from .._limits import check_samples
from ..algorithms.fastresponse import modal_forced_response, modal_frequency_response
from ..algorithms.signals import subsystem
from ..exceptions import ModelError
from ..results import Result
from .profiles import Profile
from .rideband import ride_band_plant

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = [
    "RunwayGeometry",
    "TWO_TRACKS_DEPRECATED",
    "delayed_runway_response",
    "landing_impact",
    "runway_frequency_response",
    "runway_geometry",
    "runway_system",
    "taxi",
    "taxi_inputs",
]

# Default steps per period of the fastest oscillatory mode in taxi runs.
_STEPS_PER_PERIOD = 20


# ---------------------------------------------------------------------------
# geometry


@dataclass(frozen=True, eq=False)
class RunwayGeometry(Result):
    """Where the tyres of a model touch the runway.

    Attributes
    ----------
    inputs : tuple of str
        The model's runway inputs (``"r_n", "r_l", "r_r"``).
    points : tuple of str
        Fuselage point each tyre hangs from (the bounce body or the beam node
        DOF for a strut attached to one).
    x : ndarray
        Longitudinal position of each tyre (m, aft of the centre of gravity).
    z : ndarray
        Lateral position of each tyre (m, left of the centre line).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import runway_geometry
    >>> g = runway_geometry(paper_model())
    >>> print(f"wheelbase {g.wheelbase:.2f} m, delay at 50 m/s {g.delays(50.0)[1]:.4f} s")
    wheelbase 9.70 m, delay at 50 m/s 0.1940 s
    """

    inputs: tuple
    points: tuple
    x: np.ndarray
    z: np.ndarray

    @property
    def offsets(self) -> np.ndarray:
        """Distance of each tyre behind the leading tyre (m)."""
        return self.x - self.x.min()

    @property
    def wheelbase(self) -> float:
        """Distance from the leading to the last tyre (m), ``l_n + l_t`` for the paper model."""
        return float(self.x.max() - self.x.min())

    def delays(self, speed) -> np.ndarray:
        """Delay of each tyre behind the leading one.

        Parameters
        ----------
        speed : float
            Ground speed ``V`` (m/s), > 0.

        Returns
        -------
        ndarray, shape (n_inputs,)
            ``offset / V`` (s), in the order of :attr:`inputs`.
        """
        return self.offsets / check_speed(speed)

    def track_names(self, tracks) -> list[str]:
        """Input names of the runway tracks.

        Parameters
        ----------
        tracks : {1, 2, 3}
            Number of runway tracks (3: one line per tyre).

        Returns
        -------
        list of str
            ``["r"]``, ``["r_left", "r_right"]``, or ``"r_<input>"`` per tyre.
        """
        ntr = _tracks(tracks)
        if ntr == 3:
            return [f"r_{name}" for name in self.inputs]
        return ["r"] if ntr == 1 else ["r_left", "r_right"]

    def track_weights(self, tracks) -> np.ndarray:
        """Share of each track in each tyre's input.

        Parameters
        ----------
        tracks : {1, 2, 3}
            Number of runway tracks.

        Returns
        -------
        ndarray, shape (n_inputs, tracks)
            One track: all ones. Two tracks (deprecated, see
            :data:`TWO_TRACKS_DEPRECATED`): ``[1, 0]`` for a tyre left of
            the centre line, ``[0, 1]`` right of it, ``[0.5, 0.5]`` on it (-).
            Three: one line of the surface per tyre (the identity; the
            lines at the tyres' offsets, :func:`aircraft_ss.excitation.tracks.surface_profiles`).

        Raises
        ------
        ModelError
            For three tracks on a model without three runway inputs.

        Warns
        -----
        DeprecationWarning
            For two tracks (:data:`TWO_TRACKS_DEPRECATED`).
        """
        ntr = _tracks(tracks)
        if ntr == 1:
            return np.ones((len(self.inputs), 1))
        if ntr == 3:
            if len(self.inputs) != 3:
                raise ModelError(f"tracks=3 is one line per tyre; the model has {len(self.inputs)} "
                                 "runway inputs: give one profile per input with tracks=len(inputs)")
            return np.eye(3)
        _warn_two_tracks()
        side = np.sign(np.round(self.z, 12))
        return np.column_stack([np.where(side > 0, 1.0, np.where(side < 0, 0.0, 0.5)),
                                np.where(side < 0, 1.0, np.where(side > 0, 0.0, 0.5))])

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        rows = [f"{'input':<8}{'point':<20}{'x aft (m)':>10}{'z left (m)':>12}{'offset (m)':>12}"]
        for name, p, x, z, d in zip(self.inputs, self.points, self.x, self.z, self.offsets):
            rows.append(f"{name:<8}{p:<20}{x:>10.3f}{z:>12.3f}{d:>12.3f}")
        rows.append(f"wheelbase {self.wheelbase:.3f} m")
        return "\n".join(rows)

    _units = {"x": "m", "z": "m", "offset": "m"}

    def table(self) -> list[dict]:
        """One row per runway input: the tyre's point, its position and offset from the first tyre (m).

        Returns
        -------
        list of dict
        """
        return [{"input": i, "point": p, "x": float(x), "z": float(z), "offset": float(o)}
                for i, p, x, z, o in zip(self.inputs, self.points, self.x, self.z, self.offsets)]

    def headline(self) -> str:
        """One line: the tyres and the wheelbase (m).

        Returns
        -------
        str
        """
        return f"runway geometry: {len(self.inputs)} tyres, wheelbase {self.wheelbase:.4g} m"


def _runway_inputs(model: Model) -> list[str]:
    """The ground inputs under the gears' tyres, in the order of the model's inputs."""
    under = {g.ground for g in model.topology.gears}
    inputs = [g for g in model.ground_inputs if g in under]
    if not inputs:
        raise ModelError(f"the {model.variant!r} variant has no runway inputs: no gear rolls on "
                         f"any of its ground inputs ({', '.join(model.ground_inputs) or 'none'})")
    return inputs


def runway_geometry(model: Model) -> RunwayGeometry:
    """Positions of the tyres on the runway, read from the model's gears and points.

    Parameters
    ----------
    model : Model
        A model with gears and a pitch DOF (the ``"full"`` and ``"aircraft"``
        variants).

    Returns
    -------
    RunwayGeometry

    Raises
    ------
    ModelError
        If the model has no gears (no runway inputs) or no pitch DOF (its
        points then carry no longitudinal position, as in the ``"vertical"``
        variant).

    Notes
    -----
    Each gear (:attr:`Model.topology`) names its ground input and the
    fuselage point ``p`` its strut hangs from, with vertical motion
    ``p @ x``: the tyre is at ``x = p[pitch]`` aft and ``z = p[roll]`` left
    of the centre of gravity (0 without roll; both 0 for a strut on the
    fuselage bounce body itself); on a flexible (beam) fuselage ``x`` and
    ``z`` are the point's stated position. For the paper model ``x = -l_n``
    (nose), ``+l_t`` (mains), so the wheelbase is ``l_n + l_t``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import runway_geometry
    >>> print(runway_geometry(paper_model()).x)
    [-7.76  1.94  1.94]
    """
    inputs = _runway_inputs(model)
    topo = model.topology
    pitch, roll = topo.fuselage.get("pitch"), topo.fuselage.get("roll")
    beam = topo.fuselage.get("beam")   # flexible fuselage: positions from the points
    if not beam and (not pitch or pitch not in model.dofs):
        fix = ("declare fuselage.pitch and the points' forward/aft positions in the model file"
               if model.variant == "full" else "use the 'full' or 'aircraft' variant")
        raise ModelError(
            f"the {model.variant!r} variant has no pitch DOF, so its fuselage points carry no "
            f"longitudinal position and the wheelbase delay is unknown; {fix}")
    gears = {g.ground: g for g in topo.gears}
    points, xs, zs = [], [], []
    for name in inputs:
        gear = gears[name]
        if gear.node is not None:  # a strut on a beam node: the node's station, on the centre line
            bm = next(b for b in model.description.beams if b.name == beam)
            station = bm.stations[bm.w.index(gear.node)]
            points.append(gear.node)
            xs.append(model.description.parameters[station].value)
            zs.append(0.0)
            continue
        if gear.point is None:
            points.append(topo.fuselage["bounce"])
            xs.append(0.0)
            zs.append(0.0)
            continue
        pv = model.point_vector(gear.point)
        points.append(gear.point)
        if beam:
            pt = model.description.point(gear.point)
            value = model.description.parameters
            xs.append(pt.x_sign * value[pt.x_parameter].value if pt.x_parameter else 0.0)
            zs.append(pt.z_sign * value[pt.z_parameter].value if pt.z_parameter and roll else 0.0)
            continue
        xs.append(pv[model.index(pitch)])
        zs.append(pv[model.index(roll)] if roll and roll in model.dofs else 0.0)
    return RunwayGeometry(tuple(inputs), tuple(points), np.array(xs), np.array(zs))


# ---------------------------------------------------------------------------
# validation


#: Why ``tracks=2`` is deprecated, and what to use instead (the text of its warning).
TWO_TRACKS_DEPRECATED = (
    "tracks=2 puts a tyre on the centre line (the nose tyre) on the mean of the two tracks, "
    "which on an isotropic runway carries only (1 + rho)/2 of the spectrum of the centre line "
    "(rho the coherence of the two main tracks), half of it for independent tracks, and so lowers "
    "the seat a_w; it is deprecated. "
    "For a random runway use tracks=3 with aircraft_ss.excitation.surface_profiles(..., "
    "runway_geometry(model).z) (the nose on the centre line, coherent with each main track); for "
    "a measured pair of wheel paths, where no centre line was measured, give tracks=3 with your "
    "estimate of the centre line as the nose profile (the mean, if that is the choice)")


def _warn_two_tracks() -> None:
    """The deprecation warning of ``tracks=2``, pointed at the first caller outside the package."""
    import sys

    frame, level = sys._getframe(1), 2
    root = __name__.split(".")[0]
    while frame is not None and frame.f_globals.get("__name__", "").split(".")[0] == root:
        frame, level = frame.f_back, level + 1
    warnings.warn(TWO_TRACKS_DEPRECATED, DeprecationWarning, stacklevel=level)


def _tracks(tracks) -> int:
    if tracks not in (1, 2, 3) or isinstance(tracks, bool):
        raise ValueError(f"tracks must be 1, 2 or 3 (one line per tyre), got {tracks!r}")
    return int(tracks)


def _time(t) -> np.ndarray:
    return uniform_grid("t", t, "s", "python-control's forced response needs a uniform grid")[0]


def _ground_plant(model: Model) -> tuple[control.StateSpace, list[str]]:
    """The plant restricted to its runway inputs, with every name kept."""
    plant = model.to_statespace()
    inputs = _runway_inputs(model)
    return subsystem(plant, inputs=inputs), inputs


# ---------------------------------------------------------------------------
# runway transfer functions


def runway_frequency_response(model: Model, omega, speed, tracks=1) -> control.FrequencyResponseData:
    """Exact frequency response from the runway profile to every plant output.

    Parameters
    ----------
    model : Model
        Model with runway inputs and a pitch DOF (see :func:`runway_geometry`).
    omega : array_like
        Frequencies (rad/s), >= 0; sorted.
    speed : float
        Ground speed (m/s), > 0.
    tracks : {1, 2, 3}, optional
        One track (input ``"r"``: every tyre on the same profile), two
        (inputs ``"r_left"``, ``"r_right"``: each main tyre on its own track,
        the nose tyre on their mean), or three (``"r_<input>"``: a line of
        the surface per tyre, see :func:`aircraft_ss.excitation.tracks.surface_profiles`).

    Returns
    -------
    control.FrequencyResponseData
        Outputs named as the plant's (:meth:`Model.to_statespace`), per metre
        of runway height at the leading tyre; ``.omega`` in rad/s.

    Raises
    ------
    ValueError
        For a speed that is not > 0, ``tracks`` other than 1 or 2, or bad
        frequencies; :class:`ModelError` if the model has no runway geometry.

    Notes
    -----
    With ``H_i`` the plant's response to runway input ``i``, ``tau_i`` that
    tyre's delay behind the leading one (:func:`runway_geometry`) and
    ``w_ik`` its share of track ``k``, the delay is applied exactly,

    ``H_k(jw) = sum_i w_ik H_i(jw) exp(-j w tau_i)``;

    for the paper model and one track ``H_r = H_rn + (H_rl + H_rr) exp(-j w tau)``
    with ``tau = (l_n + l_t) / V``.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import runway_frequency_response
    >>> H = runway_frequency_response(paper_model(), [1e-3, 2 * np.pi], speed=30.0)
    >>> H.input_labels
    ['r']
    >>> print(np.round(np.abs(H.complex[H.output_labels.index("y_f"), 0]), 3))
    [1.    0.949]
    """
    speed = check_speed(speed)
    plant, _ = _ground_plant(model)
    return delayed_runway_response(plant, runway_geometry(model), omega, speed, tracks,
                                   name=f"{plant.name}_runway_{speed:g}mps".replace(".", "p"))


def delayed_runway_response(sys, geometry: RunwayGeometry, omega, speed, tracks=1,
                            name=None) -> control.FrequencyResponseData:
    """Exact runway-track response of any system driven by the tyres' runway inputs.

    Parameters
    ----------
    sys : control.StateSpace
        A continuous-time system with (at least) the runway inputs
        ``geometry.inputs`` (m); other inputs are ignored. The plant, a
        closed loop of :mod:`aircraft_ss.active`, a sub-system.
    geometry : RunwayGeometry
        Where the tyres are (:func:`runway_geometry`).
    omega : array_like
        Frequencies (rad/s), >= 0; sorted, as python-control does.
    speed : float
        Ground speed (m/s), > 0.
    tracks : {1, 2, 3}, optional
        One runway track, two (left, right; the nose on their mean), or a
        line per tyre.
    name : str, optional
        System name of the result (default ``sys.name``).

    Returns
    -------
    control.FrequencyResponseData
        Outputs of ``sys``, inputs ``"r"`` (or ``"r_left", "r_right"``),
        output units per metre of runway height;
        ``sum_i w_ik H_i(jw) exp(-j w tau_i)`` over the tyres ``i``.

    Raises
    ------
    ValueError
        If ``sys`` lacks a runway input, or for a bad speed, tracks or omega.
    """
    ntr = _tracks(tracks)
    tau = geometry.delays(speed)
    weights = geometry.track_weights(ntr)
    missing = [g for g in geometry.inputs if g not in sys.input_labels]
    if missing:
        raise ValueError(f"sys: no runway input {', '.join(missing)}; it has "
                         f"{', '.join(sys.input_labels)}")
    sub = subsystem(sys, inputs=list(geometry.inputs))
    fr = modal_frequency_response(sub, frequencies(omega, non_negative=True), squeeze=False)
    w = np.asarray(fr.omega, dtype=float)
    H = np.asarray(fr.complex).reshape(sub.noutputs, sub.ninputs, w.size)
    delay = np.exp(-1j * np.outer(tau, w))                       # (n_inputs, n_w)
    combined = np.einsum("oiw,ik,iw->okw", H, weights, delay)
    name = sys.name if name is None else name
    return control.FrequencyResponseData(
        combined, w, inputs=geometry.track_names(ntr), outputs=sys.output_labels,
        name=name, sysname=name, return_magphase=True, plot_type="bode")


def pade_delay(tau: float, order: int) -> tuple[np.ndarray, ...]:
    """State-space realisation (A, B, C, D) of the [order/order] Pade delay.

    Parameters
    ----------
    tau : float
        The delay (s), > 0.
    order : int
        Order of the Pade approximation.

    Returns
    -------
    A, B, C, D : ndarray
        SciPy's controllable canonical form of ``exp(-s tau)``'s approximant
        (A in 1/s), the same with and without slycot.
    """
    num, den = control.pade(1.0, order)                           # e^{-p} in p = s tau
    # scipy's controllable canonical form, as python-control builds it without
    # slycot (with slycot control.ss(tf) would give another realisation)
    A, B, C, D = scipy.signal.tf2ss(num, den)
    return np.asarray(A) / tau, np.asarray(B) / tau, np.asarray(C), np.asarray(D)


def runway_system(model: Model, speed, pade_order=6, tracks=1) -> control.StateSpace:
    """Runway-to-output plant with the wheelbase delay by Pade approximation.

    Parameters
    ----------
    model : Model
        Model with runway inputs and a pitch DOF (see :func:`runway_geometry`).
    speed : float
        Ground speed (m/s), > 0.
    pade_order : int, optional
        Order of each Pade delay (numerator and denominator), 1-10; default 6.
    tracks : {1, 2, 3}, optional
        As for :func:`runway_frequency_response` (inputs ``"r"`` or
        ``"r_left"``, ``"r_right"``).

    Returns
    -------
    control.StateSpace
        The plant's states, then ``pade_order`` states per delayed track and
        delay (``"r_delay0_0"``, ...); outputs named as the plant's; the
        actuator inputs are not included.

    Raises
    ------
    ValueError
        For a speed that is not > 0, a bad ``pade_order`` or ``tracks``;
        :class:`ModelError` if the model has no runway geometry.

    Notes
    -----
    Each delay ``exp(-s tau)`` is replaced by the all-pass Pade approximant
    ``P_n(s tau)`` (``control.pade``), realised in the scaled variable
    ``s tau`` for conditioning; the runway inputs of the plant are
    ``r_i = sum_k w_ik P_n(s tau_i) r_k``. The approximant has unit gain, so its
    error is in phase only: measured, ``|P_n(j x) - exp(-j x)| <= 1e-3`` for

    =============  ====  ====  ====  ====  ====
    order n        2     4     6     8     10
    w tau below    0.94  3.19  5.95  8.98  12.1
    =============  ====  ====  ====  ====  ====

    so with the default order 6 the system matches the exact response of
    :func:`runway_frequency_response` to 1e-3 of the delayed tyres' response,
    ``|H_pade - H_exact| <= 1e-3 sum_i |H_i|``, for ``w tau < 5.9`` (at 50 m/s
    and the paper's 9.7 m wheelbase: below 30 rad/s, 4.9 Hz). Raise the order
    for higher frequencies or lower speeds. The DC gain is exact.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import runway_system
    >>> sys = runway_system(paper_model(), speed=30.0)
    >>> sys.nstates, sys.input_labels
    (28, ['r'])
    >>> print(np.round(sys["y_h", "r"].dcgain(), 9))   # a uniform rise lifts the head by it
    1.0
    """
    geometry = runway_geometry(model)
    ntr = _tracks(tracks)
    if isinstance(pade_order, bool) or not isinstance(pade_order, (int, np.integer)) or not 1 <= pade_order <= 10:
        raise ValueError(f"pade_order must be an integer from 1 to 10, got {pade_order!r}")
    tau = geometry.delays(speed)
    weights = geometry.track_weights(ntr)
    plant, inputs = _ground_plant(model)
    ng = len(inputs)
    # prefilter: tracks -> runway inputs, one Pade block per (track, delay > 0)
    Df = np.where(np.isclose(tau, 0.0, atol=1e-12 * max(tau.max(), 1e-300))[:, None], weights, 0.0)
    blocks, states = [], []
    for k in range(ntr):
        for j, d in enumerate(np.unique(tau[tau > 0])):
            rows = np.flatnonzero((np.abs(tau - d) <= 1e-12 * d) & (weights[:, k] > 0))
            if rows.size:
                blocks.append((k, rows, *pade_delay(float(d), int(pade_order))))
                states += [f"{geometry.track_names(ntr)[k]}_delay{j}_{i}" for i in range(int(pade_order))]
    nf = sum(b[2].shape[0] for b in blocks)
    Af, Bf, Cf = np.zeros((nf, nf)), np.zeros((nf, ntr)), np.zeros((ng, nf))
    at = 0
    for k, rows, A, B, C, D in blocks:
        m = A.shape[0]
        Af[at:at + m, at:at + m] = A
        Bf[at:at + m, k] = B[:, 0]
        Cf[rows, at:at + m] = weights[rows, k][:, None] * C[0]
        Df[rows, k] += weights[rows, k] * D[0, 0]
        at += m
    Ap, Bp, Cp, Dp = (np.asarray(M) for M in (plant.A, plant.B, plant.C, plant.D))
    n = Ap.shape[0]
    A = np.block([[Ap, Bp @ Cf], [np.zeros((nf, n)), Af]])
    B = np.vstack([Bp @ Df, Bf])
    C = np.hstack([Cp, Dp @ Cf])
    D = Dp @ Df
    return control.ss(A, B, C, D, states=list(plant.state_labels) + states,
                      inputs=geometry.track_names(ntr), outputs=plant.output_labels,
                      name=f"{plant.name}_runway_{speed:g}mps")


# ---------------------------------------------------------------------------
# time responses


def _default_time(plant, duration: float, spacing: float, speed: float) -> np.ndarray:
    """Uniform steps of spacing/V, subdivided to resolve the fastest mode."""
    omega_max = float(np.max(np.abs(np.linalg.eigvals(plant.A).imag), initial=0.0))
    step = spacing / speed
    if omega_max > 0:
        step /= math.ceil(step / (2 * np.pi / omega_max / _STEPS_PER_PERIOD))
    n = max(math.ceil(duration / step * (1 - 1e-12)), 1)
    check_samples(n + 1, "time steps",
                  f"speed = {speed:g} m/s over a {duration * speed:g} m run (steps of {step:.3g} s)",
                  bytes_per_sample=8.0 * (plant.nstates + plant.noutputs))
    return np.arange(n + 1) * step


def _warn_unseen(profiles, geometry) -> None:
    """Warn when a default run ends before the trailing tyres meet anything but flat runway."""
    behind = float(max(geometry.offsets))
    for p in profiles:
        seen = p.distance[0] + p.length - behind
        met = np.r_[0.0, p.height[p.distance <= seen], p.height_at(seen)] if seen > p.distance[0] \
            else np.zeros(1)
        if np.ptp(met) == 0 and np.ptp(np.r_[met, p.height]) > 0:
            warnings.warn(
                f"the run ends when the nose tyre reaches the end of profile {p.name!r}, and the "
                f"tyres {behind:.3g} m behind it meet only flat runway by then; pass "
                "extend=True to run until they are past the end (flat runway beyond it), or a "
                "longer profile", UserWarning, stacklevel=3)
            return


def taxi(model: Model, profile, speed, t=None, tracks=1, extend=False, band="auto") -> control.TimeResponseData:
    """Time response to taxiing over a runway profile, each tyre exactly delayed.

    Parameters
    ----------
    model : Model
        Model with runway inputs and a pitch DOF (see :func:`runway_geometry`).
    profile : Profile or (Profile, Profile)
        The runway: one :class:`~aircraft_ss.excitation.profiles.Profile` for ``tracks=1``,
        a pair (left, right) for ``tracks=2``.
    speed : float
        Ground speed (m/s), > 0, constant.
    t : array_like, optional
        Uniformly spaced, increasing times (s). Default: from 0 until the
        leading tyre reaches the profile's end (with ``extend=True``: until the
        last tyre does; without it a ``UserWarning`` says when the trailing
        tyres would meet only flat runway), in steps of ``spacing / speed`` subdivided to give at
        least 20 steps per period of the fastest oscillatory mode.
    tracks : {1, 2, 3}, optional
        One track, two (deprecated, :data:`TWO_TRACKS_DEPRECATED`: each main
        tyre on its own track, the nose tyre on their mean), or three:
        ``profile`` a line of the surface per tyre,
        in the order of ``runway_geometry(model).inputs``
        (:func:`aircraft_ss.excitation.tracks.surface_profiles` at
        ``runway_geometry(model).z``: the nose on the centre line).
    extend : bool, optional
        Allow a run longer than the profile: beyond its end the runway is flat
        at the last height. Default False (a longer run is an error).
    band : "auto", float or None, optional
        Modes above the ride band (:func:`ride_band_plant`): by default those
        above the lowest cut within the ride-band tolerance that the step
        samples are residualised (a beam fuselage's high element modes),
        with the cut, the error and whether it met the tolerance in
        ``.reduction``; a float keeps the modes up to it (Hz); None keeps
        every mode.

    Returns
    -------
    control.TimeResponseData
        ``.time`` (s); ``.outputs`` named as the plant's outputs; ``.inputs``
        the runway height under each tyre (``r_n, r_l, r_r``, m); the plant
        starts at rest at its static equilibrium (``x = 0``); ``.reduction``
        the :class:`~aircraft_ss.algorithms.reduction.Residualised` of the
        modes left out, or None.

    Raises
    ------
    ValueError
        For a speed that is not > 0, a non-uniform time vector, a run longer
        than the profile without ``extend=True``, a profile that is not a
        Profile (a pair for ``tracks=2``), a time step longer than half the
        period of the plant's fastest mode (the response would be aliased),
        or a default grid of more than ``aircraft_ss._limits.MAX_SAMPLES``
        steps (a speed far too low).

    Warns
    -----
    RuntimeWarning
        For a given ``t`` with fewer than 10 steps per period of the fastest
        mode, or whose steps skip more than two profile spacings: the result
        is approximate.

    Notes
    -----
    Reference: at ``t = 0`` the leading (nose) tyre is at the profile's first
    point; a tyre ``d`` behind it (``d = l_n + l_t`` for the mains) is at
    distance ``s_i(t) = V t - d_i`` from the start, on flat runway of zero
    height until it reaches the profile. Its input is

    ``r_i(t) = sum_k w_ik h_k(V t - d_i)``

    (:meth:`Profile.height_at`, linear interpolation); a profile that does
    not start at zero height (a measured one, say) is met as a step from the
    zero-height runway before it. The plant is
    integrated with python-control's first-order hold
    (:func:`aircraft_ss.algorithms.fastresponse.modal_forced_response`).

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import profiles as runway
    >>> from aircraft_ss.excitation import taxi
    >>> bump = runway.one_minus_cosine(0.05, 5.0, total_length=60.0)
    >>> res = taxi(paper_model(), bump, speed=20.0)
    >>> print(f"{res.time[-1]:.1f} s, peak head acceleration "
    ...       f"{np.abs(res.outputs[res.output_labels.index('y_h_ddot')]).max():.2f} m/s^2")
    3.0 s, peak head acceleration 24.96 m/s^2
    """
    extend = flag("extend", extend)
    given = t is not None
    plant, t, U, red = _taxi_setup(model, profile, speed, t, tracks, extend, band)
    if given:
        dt = float(t[1] - t[0])
        profiles = list(profile) if isinstance(profile, (tuple, list)) else [profile]
        spacing = min(p.spacing for p in profiles)
        V = float(speed)
        if V * dt > 2 * spacing:
            warnings.warn(
                f"t: a step of {dt:.3g} s at {V:g} m/s moves {V * dt:.3g} m, more than twice the "
                f"profile spacing ({spacing:.3g} m): the runway between samples is skipped and the "
                f"result is approximate; use t=None (the default grid) or a step of at most "
                f"{spacing / V:.3g} s", RuntimeWarning, stacklevel=2)
    res = modal_forced_response(plant, t, U)
    res.reduction = red
    return res


def taxi_inputs(model: Model, profile, speed, t=None, tracks=1, extend=False):
    """The runway height under each tyre during a taxi run, without running the plant.

    Parameters
    ----------
    model, profile, speed, t, tracks, extend
        As for :func:`taxi` (speed in m/s, times in s).

    Returns
    -------
    t : ndarray, shape (N,)
        The times (s): ``t`` as given, or :func:`taxi`'s default.
    U : ndarray, shape (n_inputs, N)
        Runway height (m) under each tyre, rows in the order of
        ``runway_geometry(model).inputs`` (``r_n, r_l, r_r``): the inputs
        :func:`taxi` drives the plant with.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import profiles as runway
    >>> t, U = taxi_inputs(paper_model(), runway.step(0.01, 1.0), 10.0,
    ...                    t=[0.0, 0.5, 1.0, 1.5], extend=True)
    >>> U.round(3)     # the nose tyre meets the step first, the mains 9.7 m later
    array([[0.  , 0.01, 0.01, 0.01],
           [0.  , 0.  , 0.  , 0.01],
           [0.  , 0.  , 0.  , 0.01]])
    """
    extend = flag("extend", extend)
    _, t, U, _ = _taxi_setup(model, profile, speed, t, tracks, extend, band=False)
    return t, U


def _taxi_setup(model, profile, speed, t, tracks, extend, band=False):
    """Validated (plant, t, U, reduction) of a taxi run: the plant residualised above ``band``
    (:func:`ride_band_plant`; ``False``: the plant as it is, unchecked)."""
    geometry = runway_geometry(model)
    ntr = _tracks(tracks)
    V = check_speed(speed)
    if ntr == 1:
        profiles = [profile]
    else:
        if not (isinstance(profile, (tuple, list)) and len(profile) == ntr):
            what = "a pair (left, right)" if ntr == 2 else f"one per tyre ({', '.join(geometry.inputs)})"
            raise ValueError(f"profile must be {what} of runway.Profile for tracks={ntr}, "
                             f"got {type(profile).__name__}")
        profiles = list(profile)
    for p in profiles:
        if not isinstance(p, Profile):
            raise ValueError(f"profile must be an aircraft_ss.excitation.profiles.Profile, got {type(p).__name__}")
    length = min(p.length for p in profiles)
    plant, inputs = _ground_plant(model)
    red = None
    if t is None:
        duration = (length + (geometry.wheelbase if extend else 0.0)) / V
        if band is not False:
            plant, red = ride_band_plant(model, plant, None, band)
        t = _default_time(plant, duration, min(p.spacing for p in profiles), V)
        if not extend:
            _warn_unseen(profiles, geometry)
    else:
        t = _time(t)
        if band is not False:
            plant, red = ride_band_plant(model, plant, float(t[1] - t[0]), band)
    if not extend and V * t[-1] > length * (1 + 1e-9) + 1e-12:
        raise ValueError(
            f"t runs to {t[-1]:g} s, but at {V:g} m/s the profile ({length:g} m) ends at "
            f"{length / V:g} s; shorten t or pass extend=True (flat runway beyond the end)")
    weights = geometry.track_weights(ntr)
    U = np.zeros((len(inputs), t.size))
    for k, p in enumerate(profiles):
        for i, d in enumerate(geometry.offsets):
            if weights[i, k]:
                U[i] += weights[i, k] * p.height_at(p.distance[0] + V * t - d)
    return plant, t, U, red


def landing_impact(model: Model, sink_rate, t, damping=True) -> control.TimeResponseData:
    """Linear response to touchdown at a sink rate.

    Parameters
    ----------
    model : Model
        Model with runway inputs (any variant but ``"pilot"``).
    sink_rate : float
        Vertical speed at touchdown (m/s, positive down), > 0.
    t : array_like
        Uniformly spaced times from touchdown (s), ``t[0] = 0``.
    damping : bool, optional
        ``False`` drops every damper (energy is then conserved).

    Returns
    -------
    control.TimeResponseData
        Outputs named as the plant's; ``.states`` the plant states; the
        inputs (runway heights, gear forces) are all zero.

    Raises
    ------
    ValueError
        For a sink rate that is not > 0 or a bad time vector.

    Notes
    -----
    Initial state at touchdown: every spring at its static length, ``x(0) = 0``,
    and every body moving down together, ``x'(0) = -v_s`` for the translational
    DOFs and 0 for pitch and roll; the runway stays at ``r = 0``, so the state
    ``v = x' - M^-1 C_r r`` equals ``x'``. Then ``M x'' + C x' + K x = 0``.

    Limits: the model is linear about the static equilibrium, so the tyres
    never lift off (tension is allowed), the oleo gears are linear
    springs and dampers (no gas-spring stiffening or orifice damping), and the
    wing lift (which carries the weight during touchdown) is not modelled:
    the gears pick up the weight instantly; the motion decays back to ``x = 0``.

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import landing_impact
    >>> res = landing_impact(paper_model(), 2.0, np.linspace(0.0, 3.0, 3001))
    >>> print(f"max nose gear compression {res.outputs[res.output_labels.index('stroke_n')].max():.3f} m")
    max nose gear compression 0.058 m
    """
    damping = flag("damping", damping)
    vs = positive("sink_rate (positive down)", sink_rate, "m/s")
    t = _time(t)
    if t[0] != 0:
        raise ValueError(f"t must start at touchdown, t[0] = 0 s, got {t[0]:g} s")
    _runway_inputs(model)
    plant = model.to_statespace(damping=damping)
    rotational = {b.name for b in model.description.bodies if b.rotational}
    x0 = np.zeros(plant.nstates)
    x0[model.n:] = [0.0 if d in rotational else -vs for d in model.dofs]
    return modal_forced_response(plant, t, np.zeros((plant.ninputs, t.size)), x0)
