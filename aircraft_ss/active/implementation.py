"""Implementation in the generalized plant: computation delay, actuator, roll-off.

A controller computed on the generalized plant of
:func:`aircraft_ss.active.robust.generalized_plant` meets, on the aircraft, a
computer that delays its command and an actuator that delivers the force
with a lag and within limits. :func:`with_implementation` puts them in the
design model, at the control input: each command goes through a Pade
approximant of the computation delay, then the actuator (:class:`Actuator`,
first or second order), and the delivered force's rate (and force) become
weighted performance outputs; a weight rising with frequency on each command
(:class:`Rolloff`) makes the control sensitivity roll off. All quantities are
SI (N, N/s, s); bandwidths and corners in Hz.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from .._checks import number, positive
from ..algorithms.synthesis import GeneralizedPlant, balance
from ..excitation.inputs import pade_delay

__all__ = ["Actuator", "Rolloff", "Load", "with_implementation", "actuated_system", "lag_actuator",
           "design_actuator"]


@dataclass(frozen=True)
class Actuator:
    r"""The actuator of each gear: its bandwidth, force and rate limits (as weights).

    Parameters
    ----------
    bandwidth_hz : float
        Corner frequency (Hz), > 0; default :math:`1/(2\pi \cdot 10\,ms)`
        = 15.9 Hz, the 10 ms lag of the actuator that
        :class:`aircraft_ss.nonlinear.closedloop.ActuatorLimits` puts in the
        nonlinear closed loop, so that a design sees the actuator its
        nonlinear check meets; a servo-hydraulic or electromechanical gear
        actuator is usually credited with some 10-30 Hz (no published
        figure for a gear actuator is cited here: set yours).
    order : {1, 2}
        First-order lag :math:`\omega_a / (s + \omega_a)` or second-order
        :math:`\omega_a^2 / (s^2 + 2\zeta\omega_a s + \omega_a^2)`; default 1.
    damping : float
        Damping ratio :math:`\zeta` of the second-order model (-); default 0.7.
    force_limit : float
        Force (N) that counts as one unit of the delivered force, when the
        performance has no ``"force"`` weight; default 30 kN (the limit of
        :class:`~aircraft_ss.nonlinear.closedloop.ActuatorLimits`).
    rate_limit : float
        Force rate (N/s) that counts as one unit of the output ``z_rate_*``;
        default 3e6 N/s, the largest rate of that actuator (30 kN in 10 ms).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active.robust import generalized_plant
    >>> P = generalized_plant(paper_model(), actuator=Actuator(), rolloff=Rolloff(), delay=1.5e-3)
    >>> P.performance[-6:-3], P.controls
    (('z_rate_u_n', 'z_rate_u_l', 'z_rate_u_r'), ('u_n', 'u_l', 'u_r'))
    >>> round(Actuator().bandwidth_hz, 2)
    15.92
    """

    bandwidth_hz: float = 1.0 / (2 * math.pi * 0.01)
    order: int = 1
    damping: float = 0.7
    force_limit: float = 30e3
    rate_limit: float = 3e6

    def __post_init__(self):
        positive("Actuator.bandwidth_hz", self.bandwidth_hz, "Hz")
        if self.order not in (1, 2) or isinstance(self.order, bool):
            raise ValueError(f"Actuator.order: must be 1 or 2, got {self.order!r}")
        positive("Actuator.damping", self.damping, "-")
        positive("Actuator.force_limit", self.force_limit, "N")
        positive("Actuator.rate_limit", self.rate_limit, "N/s")

    def system(self):
        """The actuator as (A, B, C, D) from command (N) to delivered force (N).

        Returns
        -------
        tuple of ndarray
            Companion-form matrices (A in 1/s).

        Examples
        --------
        >>> A, B, C, D = Actuator(bandwidth_hz=10.0).system()
        >>> round(float(-A[0, 0]), 4)       # 2 pi 10 rad/s
        62.8319
        """
        w = 2 * math.pi * self.bandwidth_hz
        if self.order == 1:
            return np.array([[-w]]), np.array([[w]]), np.array([[1.0]]), np.zeros((1, 1))
        return (np.array([[0.0, 1.0], [-w * w, -2 * self.damping * w]]), np.array([[0.0], [w * w]]),
                np.array([[1.0, 0.0]]), np.zeros((1, 1)))


def lag_actuator(lag: float) -> Actuator:
    """The first-order actuator of a lag: ``Actuator(bandwidth_hz=1 / (2 pi lag))``.

    Parameters
    ----------
    lag : float
        Time constant (s), > 0 (the ``lag`` of
        :class:`aircraft_ss.nonlinear.closedloop.ActuatorLimits`).

    Returns
    -------
    Actuator

    Examples
    --------
    >>> lag_actuator(0.01) == Actuator()
    True
    """
    return Actuator(bandwidth_hz=1.0 / (2 * math.pi * positive("lag", lag, "s")))


def design_actuator(actuator):
    """Check a design's ``actuator`` argument: None, ``"auto"`` or an :class:`Actuator`.

    Parameters
    ----------
    actuator : None, "auto" or Actuator
        None designs for an ideal force source (the command is the force);
        ``"auto"`` does so unless that design's loop is unstable with the
        default :class:`Actuator` (the 10 ms lag of the nonlinear closed
        loop), and then designs with it; an :class:`Actuator` designs with it.

    Returns
    -------
    None, "auto" or Actuator

    Raises
    ------
    TypeError, ValueError
        For anything else (the message names the argument).

    Examples
    --------
    >>> design_actuator("auto"), design_actuator(None)
    ('auto', None)
    """
    if actuator is None or isinstance(actuator, Actuator):
        return actuator
    if isinstance(actuator, str):
        if actuator == "auto":
            return actuator
        raise ValueError(f"actuator: must be None, 'auto' or an Actuator, got {actuator!r}")
    raise TypeError(f"actuator: expected None, 'auto' or an Actuator, got {type(actuator).__name__}")


def actuated_system(system, controls, actuator: Actuator):
    r"""A plant with an actuator between each command and its force: ``system`` after ``actuator``.

    Parameters
    ----------
    system : control.StateSpace
        A continuous plant whose inputs include ``controls`` (forces, N).
    controls : sequence of str
        The inputs that become commands (N).
    actuator : Actuator
        The actuator of each control (strictly proper).

    Returns
    -------
    control.StateSpace
        Same inputs and outputs, by name: each control input is now the
        command, the force the plant receives is the actuator's output
        (extra states ``"<u>_act<i>"``, N for the first, after the plant's).

    Notes
    -----
    With the plant :math:`\dot x = A x + B_r r + B_u f`,
    :math:`y = C x + D_r r + D_u f` and per control the actuator
    :math:`\dot q = A_a q + B_a u`, :math:`f = C_a q`:

    .. math::

        \begin{bmatrix}\dot x \\ \dot q\end{bmatrix} =
        \begin{bmatrix} A & B_u C_q \\ 0 & A_q \end{bmatrix}
        \begin{bmatrix} x \\ q\end{bmatrix} +
        \begin{bmatrix} B_r \\ 0 \end{bmatrix} r +
        \begin{bmatrix} 0 \\ B_q \end{bmatrix} u,\quad
        y = [C\;\; D_u C_q] \begin{bmatrix} x \\ q\end{bmatrix} + D_r r.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import active_plant
    >>> p = active_plant(paper_model())
    >>> s = actuated_system(p.system, p.controls, Actuator())
    >>> s.nstates, s.state_labels[-1], s.input_labels == p.system.input_labels
    (25, 'u_r_act0', True)
    """
    if not isinstance(actuator, Actuator):
        raise TypeError(f"actuator: expected an Actuator, got {type(actuator).__name__}")
    Aa, Ba, Ca, Da = actuator.system()
    if np.any(Da):
        raise ValueError("actuator: must be strictly proper")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    ui = [system.input_labels.index(u) for u in controls]
    nu, na, n = len(ui), Aa.shape[0], A.shape[0]
    Aq, Bq, Cq = (np.kron(np.eye(nu), M) for M in (Aa, Ba, Ca))
    nq = Aq.shape[0]
    An = np.block([[A, B[:, ui] @ Cq], [np.zeros((nq, n)), Aq]])
    Bn = np.vstack([B, np.zeros((nq, B.shape[1]))])
    Bn[:n, ui] = 0.0
    Bn[n:, ui] = Bq
    Cn = np.hstack([C, D[:, ui] @ Cq])
    Dn = D.copy()
    Dn[:, ui] = 0.0
    states = list(system.state_labels) + [f"{u}_act{i}" for u in controls for i in range(na)]
    return control.ss(An, Bn, Cn, Dn, states=states, inputs=list(system.input_labels),
                      outputs=list(system.output_labels), name=system.name)


@dataclass(frozen=True)
class Rolloff:
    r"""A roll-off weight on each command: ``W(s) = (s/w_c + 1) / (s/(ratio w_c) + 1) / reference``.

    Parameters
    ----------
    corner_hz : float
        Where the weight starts to rise (Hz), > 0; default 10 Hz.
    ratio : float
        High- to low-frequency gain of the weight (-), > 1; default 100
        (40 dB: the control sensitivity must fall 20 dB/decade over two
        decades above the corner).
    reference : float
        Command (N) that counts as one unit at low frequency; default 120 kN,
        ten times the ``"force"`` weight of :data:`aircraft_ss.active.robust.DEFAULT_PERFORMANCE`, so
        that the weight matters only above its corner.

    Notes
    -----
    The defaults are a tuning, not a standard: with :class:`Actuator` and a
    1.5 ms computation delay they keep the H2 and H-infinity designs of
    :func:`~aircraft_ss.active.robust.generalized_plant`'s defaults stable when run at 1 kHz with one
    sample of delay (with a 15 Hz corner, or a 300 kN reference, the
    H-infinity design is not), at the cost of 3 % (H-infinity) and 5 % (H2)
    of their seat ``a_w`` on the class C runway (``benchmarks/study_buildable.py``).
    """

    corner_hz: float = 10.0
    ratio: float = 100.0
    reference: float = 1.2e5

    def __post_init__(self):
        positive("Rolloff.corner_hz", self.corner_hz, "Hz")
        if not number("Rolloff.ratio", self.ratio, "-") > 1:
            raise ValueError(f"Rolloff.ratio: must be > 1, got {self.ratio!r}")
        positive("Rolloff.reference", self.reference, "N")

    def system(self):
        """The weight as (A, B, C, D) from command (N) to the weighted output (-).

        Returns
        -------
        tuple of ndarray
            First-order realisation (A in 1/s; D the high-frequency gain, 1/N).

        Examples
        --------
        >>> A, B, C, D = Rolloff(reference=1e4).system()
        >>> float(D[0, 0]), float((D - C @ np.linalg.solve(A, B))[0, 0])     # ratio/ref, 1/ref
        (0.01, 0.0001)
        """
        wc = 2 * math.pi * self.corner_hz
        p = self.ratio * wc                       # W = ratio (s + wc) / (s + p) / reference
        k = self.ratio / self.reference
        return np.array([[-p]]), np.array([[1.0]]), np.array([[k * (wc - p)]]), np.array([[k]])


@dataclass(frozen=True)
class Load:
    r"""A slowly varying force at each gear: ``d = force * w_l / (s + w_l) * w``, ``w`` unit noise.

    A payload or fuel change, a slope, a gust: a force on the struts that
    varies slowly. In the design model it makes the controller keep the
    struts' static stiffness. Without it the weights leave the static
    stiffness free (a white-noise runway has no static part) and the H2 and
    H-infinity controllers nearly cancel it: a loop whose disk margin at the
    actuators vanishes near 0 Hz and that depends on the static strut
    stiffness being the linear model's.

    Parameters
    ----------
    force : float
        Size of the load (N), > 0 (the gain of the low-pass on unit-intensity
        white noise / unit-energy signals); default 5 kN.
    corner_hz : float
        Corner of the low-pass (Hz), > 0; default 0.1 Hz (below the ride
        band, 0.5-80 Hz, and below the fuselage modes).

    Notes
    -----
    The defaults are a tuning, not a standard: with :class:`Actuator`,
    :class:`Rolloff` and a 1.5 ms delay they raise the multiloop disk margin
    at the plant input of the default H-infinity design at 1 kHz from 0.03
    (at 2e-4 Hz) to about 0.4 (now near 220 Hz), its seat ``a_w`` on the
    class C runway from 1.12 to 1.10 m/s^2 (``benchmarks/study_buildable.py``).

    Examples
    --------
    >>> A, B, C, D = Load(force=1e3, corner_hz=1.0).system()
    >>> round(float((D - C @ np.linalg.solve(A, B))[0, 0]), 6)      # static gain, N
    1000.0
    """

    force: float = 5e3
    corner_hz: float = 0.1

    def __post_init__(self):
        positive("Load.force", self.force, "N")
        positive("Load.corner_hz", self.corner_hz, "Hz")

    def system(self):
        """The load filter as (A, B, C, D) from unit noise to force (N).

        Returns
        -------
        tuple of ndarray
            First-order low-pass (A in 1/s).

        Examples
        --------
        >>> float(Load().system()[0][0, 0]) < 0
        True
        """
        wl = 2 * math.pi * self.corner_hz
        return np.array([[-wl]]), np.array([[wl * self.force]]), np.array([[1.0]]), np.zeros((1, 1))


def with_implementation(G: GeneralizedPlant, actuator, rolloff, delay, delay_order,
                        load=None) -> GeneralizedPlant:
    """A generalized plant with each command through a delay and an actuator, and roll-off outputs.

    Parameters
    ----------
    G : GeneralizedPlant
        Its controls are the forces (N) the actuators deliver.
    actuator : Actuator or None
        The actuator (its rate, and its force when ``G`` weighs none, become
        performance outputs).
    rolloff : Rolloff or None
        A roll-off weight on each command.
    delay : float
        Computation delay (s), >= 0, by a Pade approximant.
    delay_order : int
        Order of that approximant, 1-6.
    load : Load, optional
        A slowly varying force at each gear, added to the delivered force
        (extra disturbance inputs ``"d_<u>"``, states ``"load_<u>"``).

    Returns
    -------
    GeneralizedPlant
        Controls the commands (same names, N); ``u_c -> Pade(delay) ->
        actuator -> f``; extra outputs ``z_rate_<u>`` (the delivered force's
        rate over the rate limit), ``z_force_<u>`` (the force over its limit,
        when ``G`` has no force output) and ``z_roll_<u>`` (the roll-off
        weight on the command); extra states ``"<u>_delay<i>"``,
        ``"<u>_act<i>"``, ``"<u>_roll"``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active.robust import generalized_plant
    >>> G = generalized_plant(paper_model())
    >>> with_implementation(G, Actuator(), None, 0.0, 2).performance[-3:]
    ('z_rate_u_n', 'z_rate_u_l', 'z_rate_u_r')
    """
    if actuator is not None and not isinstance(actuator, Actuator):
        raise TypeError(f"actuator: expected an Actuator, got {type(actuator).__name__}")
    if load is not None and not isinstance(load, Load):
        raise TypeError(f"load: expected a Load, got {type(load).__name__}")
    if rolloff is not None and not isinstance(rolloff, Rolloff):
        raise TypeError(f"rolloff: expected a Rolloff, got {type(rolloff).__name__}")
    delay = number("delay", delay, "s")
    if delay < 0:
        raise ValueError(f"delay: must be >= 0 s, got {delay!r}")
    if isinstance(delay_order, bool) or not isinstance(delay_order, (int, np.integer)) \
            or not 1 <= delay_order <= 6:
        raise ValueError(f"delay_order: must be an integer from 1 to 6, got {delay_order!r}")
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    nu = len(G.controls)
    # one channel's chain u_c -> f: Pade, then the actuator
    chain = (np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.eye(1))
    cstates = []
    if delay > 0:
        Ad, Bd, Cd, Dd = pade_delay(delay, int(delay_order))
        Td = balance(Ad)
        chain = (np.linalg.solve(Td, Ad @ Td), np.linalg.solve(Td, Bd), Cd @ Td, Dd)
        cstates += [f"delay{i}" for i in range(int(delay_order))]
    if actuator is not None:
        Aa, Ba, Ca, Da = actuator.system()
        Aq, Bq, Cq, Dq = chain
        chain = (np.block([[Aq, np.zeros((Aq.shape[0], Aa.shape[0]))], [Ba @ Cq, Aa]]),
                 np.vstack([Bq, Ba @ Dq]), np.hstack([Da @ Cq, Ca]), Da @ Dq)
        cstates += [f"act{i}" for i in range(Aa.shape[0])]
    Aq, Bq, Cq, Dq = (np.kron(np.eye(nu), M) for M in chain)     # every channel
    nq = Aq.shape[0]
    qnames = [f"{u}_{c}" for u in G.controls for c in cstates]
    zc = list(G.performance)
    n = A.shape[0]
    C1n = np.hstack([C1, D12 @ Cq])
    rowsC, rowsD = [C1n], [D12 @ Dq]
    rnames = []
    if actuator is not None:                        # force rate: d/dt (Cq q) with Dq = 0
        if np.any(Dq):
            raise ValueError("actuator: must be strictly proper")
        rowsC.append(np.hstack([np.zeros((nu, n)), Cq @ Aq]) / actuator.rate_limit)
        rowsD.append(Cq @ Bq / actuator.rate_limit)
        rnames += [f"z_rate_{u}" for u in G.controls]
        if not any(z.startswith("z_") and z[2:] in G.controls for z in zc):
            rowsC.append(np.hstack([np.zeros((nu, n)), Cq]) / actuator.force_limit)
            rowsD.append(np.zeros((nu, nu)))
            rnames += [f"z_force_{u}" for u in G.controls]
    Aw = np.zeros((0, 0))
    Bw = np.zeros((0, nu))
    if rolloff is not None:
        a, b, c, d = rolloff.system()
        Aw, Bw, Cw, Dw = (np.kron(np.eye(nu), M) for M in (a, b, c, d))
        rnames += [f"z_roll_{u}" for u in G.controls]
    nw_ = Aw.shape[0]
    Anew = np.block([[A, B2 @ Cq, np.zeros((n, nw_))],
                     [np.zeros((nq, n)), Aq, np.zeros((nq, nw_))],
                     [np.zeros((nw_, n + nq)), Aw]])
    B1n = np.vstack([B1, np.zeros((nq + nw_, B1.shape[1]))])
    B2n = np.vstack([B2 @ Dq, Bq, Bw])
    Cz = [np.hstack([r, np.zeros((r.shape[0], nw_))]) for r in rowsC]
    Dz = list(rowsD)
    if rolloff is not None:
        Cz.append(np.hstack([np.zeros((nu, n + nq)), Cw]))
        Dz.append(Dw)
    C1n, D12n = np.vstack(Cz), np.vstack(Dz)
    C2n = np.hstack([C2, D22 @ Cq, np.zeros((C2.shape[0], nw_))])
    D22n = D22 @ Dq
    nz = C1n.shape[0]
    D11n = np.vstack([D11, np.zeros((nz - D11.shape[0], D11.shape[1]))])
    s = G.system
    states = list(s.state_labels) + qnames + [f"{u}_roll" for u in G.controls][:nw_]
    dnames = []
    D21n = D21
    if load is not None:                            # d_u adds to each delivered force
        al, bl, cl, _ = load.system()
        nt = Anew.shape[0]
        Anew = np.block([[Anew, np.zeros((nt, nu))], [np.zeros((nu, nt)), al[0, 0] * np.eye(nu)]])
        Anew[:n, nt:] = B2 * cl[0, 0]
        B1n = np.block([[B1n, np.zeros((nt, nu))], [np.zeros((nu, B1n.shape[1])), bl[0, 0] * np.eye(nu)]])
        B2n = np.vstack([B2n, np.zeros((nu, nu))])
        force_rows = [i for i, z in enumerate(zc) if z.startswith("z_") and z[2:] in G.controls]
        Dz_old = D12.copy()
        Dz_old[force_rows] = 0.0                    # the force weights count the actuator's force only
        C1n = np.hstack([C1n, np.vstack([Dz_old, np.zeros((nz - Dz_old.shape[0], nu))]) * cl[0, 0]])
        C2n = np.hstack([C2n, D22 * cl[0, 0]])
        D11n = np.hstack([D11n, np.zeros((nz, nu))])
        D21n = np.hstack([D21, np.zeros((D21.shape[0], nu))])
        states += [f"load_{u}" for u in G.controls]
        dnames = [f"d_{u}" for u in G.controls]
    system = control.ss(Anew, np.hstack([B1n, B2n]), np.vstack([C1n, C2n]),
                        np.block([[D11n, D12n], [D21n, D22n]]), states=states,
                        inputs=list(G.disturbances) + dnames + list(G.controls),
                        outputs=zc + rnames + list(G.measurements), name=s.name)
    params = dict(G.parameters, delay=delay, delay_order=int(delay_order))
    if actuator is not None:
        params.update(actuator_bandwidth_hz=actuator.bandwidth_hz, actuator_order=actuator.order,
                      force_limit=actuator.force_limit, rate_limit=actuator.rate_limit,
                      actuator_choice=actuator)
    if rolloff is not None:
        params.update(rolloff_corner_hz=rolloff.corner_hz, rolloff_ratio=rolloff.ratio,
                      rolloff_reference=rolloff.reference)
    if load is not None:
        params.update(load_force=load.force, load_corner_hz=load.corner_hz)
    return GeneralizedPlant(system, tuple(G.disturbances) + tuple(dnames), G.controls,
                            tuple(zc + rnames), G.measurements, G.plant, params)
