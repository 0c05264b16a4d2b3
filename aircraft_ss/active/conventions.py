"""The sign convention of every active-gear controller, and the forms python-control users need.

**The convention.** Every controller the package returns (skyhook, LQR, LQG,
H2, H-infinity, their reduced and sampled forms) *carries its sign*: its
output is the actuator force itself,

    u = K y        (u in N, positive extending the gear; y the sensors, SI),

and the loop is closed by connecting signals of the same name with nothing
added (:func:`aircraft_ss.signals.feedback`, :func:`aircraft_ss.active.closed_loop_design`).
python-control's ``control.feedback(P, K)`` instead applies *negative*
feedback, ``u = -K y``: handing it the package's controller flips the sign
and, for these designs, gives an unstable loop. So:

- :func:`feedback_form`: the plant and controller pair for python-control,
  ``P`` (the plant from the controller's outputs to its inputs) and
  ``K_fb = -K``, so that ``control.feedback(P, K_fb)`` is the design's loop;
- :func:`loop_margins`: the disk, classical and sensitivity margins of a
  design's loop at the plant input or output
  (:mod:`aircraft_ss.algorithms.margins`), sign handled;
- :func:`with_names`: the signal and system names of a controller put back on
  a reduced, ``minreal``'d or otherwise rebuilt one, by the original's input
  and output order (python-control's ``balred``/``minreal`` drop them), so
  that it can go back into :func:`~aircraft_ss.active.closed_loop_design`.
"""

from __future__ import annotations

import control
import numpy as np

from .sampled import _active_design

__all__ = ["SIGN_CONVENTION", "feedback_form", "with_names", "loop_margins"]

#: The sign convention of the package's controllers, in words.
SIGN_CONVENTION = ("u = K y: a controller's output is the actuator force (N, positive extending "
                   "the gear); it carries its own sign, and the loop adds none. "
                   "python-control's control.feedback(P, K) applies u = -K y: pass it -K "
                   "(feedback_form).")


def feedback_form(design) -> tuple[control.StateSpace, control.StateSpace]:
    r"""The plant and the controller in python-control's negative-feedback convention.

    Parameters
    ----------
    design : ActiveDesign or a robust design carrying one (``.design``)
        Continuous or sampled.

    Returns
    -------
    P : control.StateSpace
        The plant from the controller's outputs (the actuator forces, N) to
        its inputs (the sensors, SI; the plant states ``"state_*"`` for a
        full-state LQR), runway inputs left out, with the design's actuator
        (its commands, then) for a design that has one
        (:meth:`~aircraft_ss.active.designs.ActiveDesign.loop_plant`);
        discretised exactly (zero-order hold) for a sampled design.
    K_fb : control.StateSpace
        ``-K``, the design's controller with its sign flipped, names kept:
        ``control.feedback(P, K_fb)`` (``u = -K_fb y``) is the design's loop.

    Examples
    --------
    >>> import control, numpy as np
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import skyhook_design
    >>> P, K_fb = feedback_form(skyhook_design(paper_model()))
    >>> loop = control.feedback(P, K_fb)
    >>> bool(np.all(loop.poles().real < 0)), float(K_fb.D[0, 0])
    (True, 100000.0)
    """
    d = _active_design(design)
    if d is None:
        raise TypeError(f"design: expected an ActiveDesign, got {type(design).__name__}")
    K = d.controller
    sysplant = d.loop_plant()
    P = sysplant[list(K.input_labels), list(K.output_labels)]
    P = control.ss(P.A, P.B, P.C, P.D, states=sysplant.state_labels, inputs=K.output_labels,
                   outputs=K.input_labels, name="plant")
    if d.dt:
        c = control.c2d(control.ss(P.A, P.B, P.C, P.D), d.dt, "zoh")
        P = control.ss(c.A, c.B, c.C, c.D, d.dt, states=P.state_labels, inputs=P.input_labels,
                       outputs=P.output_labels, name="plant")
    K_fb = control.ss(np.asarray(K.A), np.asarray(K.B), -np.asarray(K.C), -np.asarray(K.D),
                      K.dt, states=K.state_labels, inputs=K.input_labels,
                      outputs=K.output_labels, name=f"{K.name}_feedback")
    return P, K_fb


def with_names(controller, like, name: str | None = None) -> control.StateSpace:
    """A controller with the signal names of another, by input and output order.

    Parameters
    ----------
    controller : control.StateSpace or control.TransferFunction
        A controller whose names are gone (``control.balred``,
        ``control.minreal``, a rebuilt state space), with the same number of
        inputs and outputs, in the same order, as ``like``.
    like : control.StateSpace or ActiveDesign
        The original controller (or a design, whose ``controller`` is used).
    name : str, optional
        System name; default that of ``like``.

    Returns
    -------
    control.StateSpace
        ``controller``'s matrices and time base; inputs and outputs named as
        ``like``'s, states ``"x<i>"`` (or ``like``'s state names when the
        count is the same).

    Raises
    ------
    ValueError
        If the input or output counts differ.

    Examples
    --------
    >>> import control
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import closed_loop_design, lqg_design
    >>> lqg = lqg_design(paper_model())
    >>> red = control.ss(*control.ssdata(lqg.controller))          # names lost
    >>> red.input_labels[0]
    'u[0]'
    >>> fixed = with_names(red, lqg)
    >>> fixed.input_labels[0], closed_loop_design("lqg_r", "lqg", lqg.plant, fixed, lqg.gain).stable
    ('acc_nose_gear_mount', True)
    """
    d = _active_design(like)
    ref = d.controller if d is not None else like
    if isinstance(controller, control.TransferFunction):
        controller = control.ss(controller)
    if not isinstance(controller, control.StateSpace):
        raise TypeError(f"controller: expected a control.StateSpace, got {type(controller).__name__}")
    if (controller.ninputs, controller.noutputs) != (ref.ninputs, ref.noutputs):
        raise ValueError(f"controller: {controller.ninputs} inputs and {controller.noutputs} outputs, "
                         f"but the original has {ref.ninputs} and {ref.noutputs}; names go back "
                         "by position only")
    states = (list(ref.state_labels) if controller.nstates == ref.nstates
              else [f"x{i}" for i in range(controller.nstates)])
    return control.ss(controller.A, controller.B, controller.C, controller.D, controller.dt,
                      inputs=ref.input_labels, outputs=ref.output_labels, states=states,
                      name=name or ref.name)


def loop_margins(design, at: str = "input", skew: float = 0.0, omega=None):
    """Disk margins, classical margins and sensitivities of a design's loop.

    Parameters
    ----------
    design : ActiveDesign or a robust design carrying one
        Continuous or sampled.
    at : {"input", "output"}, optional
        Break the loop at the plant input (the actuator forces, default) or
        at its output (the sensors the controller reads).
    skew : float, optional
        Disk skew in [-1, 1] (-); default 0 (symmetric disk).
    omega : array_like, optional
        Frequency grid (rad/s); default around the loop's poles (to the
        Nyquist frequency for a sampled design).

    Returns
    -------
    disk : aircraft_ss.algorithms.margins.DiskMargins
        Loop-at-a-time and multiloop disk margins.
    classical : aircraft_ss.algorithms.loopatpoint.ClassicalMargins
        Gain and phase margins with the loop broken at each signal.
    sensitivity : aircraft_ss.algorithms.margins.LoopSensitivity
        Singular values of S and T.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import skyhook_design
    >>> disk, classical, sens = loop_margins(skyhook_design(paper_model()))
    >>> disk.channels, bool(disk.multiloop_alpha > 0)
    (('u_n', 'u_l', 'u_r'), True)
    """
    from ..algorithms.loopatpoint import classical_margins
    from ..algorithms.margins import disk_margins, loop_transfer, sensitivity_sigma

    P, K_fb = feedback_form(design)
    L = loop_transfer(P, K_fb, at=at, feedback=-1)
    where = f"plant {at}"
    return (disk_margins(L, skew, omega, location=where),
            classical_margins(L, omega=omega, location=where),
            sensitivity_sigma(L, omega, location=where))
