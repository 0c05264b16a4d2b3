"""Sampled-data active-gear designs: the controller run at a sample rate.

A controller runs on a computer: it reads the sensors every ``1/fs`` seconds,
computes for a while, and holds its command until the next one. This module
turns any design of :mod:`aircraft_ss.active` (skyhook, LQR, LQG, H2,
H-infinity, a user controller) into that sampled-data design:

- :func:`discretize`: the controller discretised (zero-order hold or Tustin),
  a computation delay of whole samples appended to its outputs, and the loop
  closed around the *continuous* plant discretised exactly for held inputs
  (zero-order hold, ``control.c2d``); the result is an
  :class:`~aircraft_ss.active.ActiveDesign` with ``dt = 1/fs`` that
  :func:`~aircraft_ss.active.compare`,
  :func:`~aircraft_ss.nonlinear.closedloop.compare_nonlinear` and the nonlinear
  :func:`~aircraft_ss.nonlinear.closedloop.closed_loop_run` accept;
- :func:`delay_line`: the delay of whole samples as a discrete system;
- :func:`sampled_response`: a discrete closed loop's response to runway
  inputs given on any time grid (the inputs resampled at the sample times).

Every controller of the package has one sign convention: its output *is* the
actuator force, ``u = K y`` (see :mod:`aircraft_ss.active.conventions`).
All quantities are SI; sample rates in Hz, sample times in s.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import flag

if TYPE_CHECKING:
    from .designs import ActiveDesign


__all__ = ["discretize", "delay_line", "sampled_response"]

_METHODS = ("zoh", "tustin")


def delay_line(names, delay: int, dt: float) -> control.StateSpace:
    """A delay of ``delay`` samples on each of several signals.

    Parameters
    ----------
    names : sequence of str
        The signals (input and output names alike).
    delay : int
        Samples of delay, >= 0.
    dt : float
        Sample time (s), > 0.

    Returns
    -------
    control.StateSpace
        ``y[k] = u[k - delay]`` channel by channel; states
        ``"<name>_delay<i>"`` (the values of the last samples); a static
        identity for ``delay = 0``.

    Examples
    --------
    >>> d = delay_line(["u"], 2, 1e-3)
    >>> d.nstates, float(d.dcgain())
    (2, 1.0)
    """
    names = list(names)
    m = len(names)
    if delay == 0:
        return control.ss(np.zeros((0, 0)), np.zeros((0, m)), np.zeros((m, 0)), np.eye(m), dt,
                          inputs=names, outputs=names)
    shift = np.eye(delay, k=-1)                    # x_{i+1}[k+1] = x_i[k]
    A = np.kron(np.eye(m), shift)
    B = np.kron(np.eye(m), np.eye(delay)[:, :1])
    C = np.kron(np.eye(m), np.eye(delay)[-1:])
    return control.ss(A, B, C, np.zeros((m, m)), dt, inputs=names, outputs=names,
                      states=[f"{n}_delay{i}" for n in names for i in range(delay)])


def _check_fs(fs) -> float:
    if isinstance(fs, (bool, str, bytes)):   # "100" is not taken for 100 Hz: a number is asked for
        raise ValueError(f"fs: a sample rate in Hz, got {fs!r}")
    try:
        f = float(fs)
    except (TypeError, ValueError):
        raise ValueError(f"fs: a sample rate in Hz, got {fs!r}") from None
    if not (math.isfinite(f) and f > 0):
        raise ValueError(f"fs: the sample rate must be finite and > 0 Hz, got {fs!r}")
    return f


def discretize(design, fs: float, method: str = "zoh", delay: int = 1,
               name: str | None = None, allow_unstable: bool = False) -> ActiveDesign:
    r"""A design's controller run at ``fs`` with a computation delay, around the sampled plant.

    Parameters
    ----------
    design : ActiveDesign or a robust design carrying one (``.design``)
        Any continuous design of the active gear (skyhook, LQR, LQG, H2,
        H-infinity, :func:`~aircraft_ss.active.closed_loop_design` of a user
        controller).
    fs : float
        Sample rate (Hz), > 0.
    method : {"zoh", "tustin"}, optional
        The controller's discretisation: ``"zoh"`` (exact for the sampled
        sensors held over a sample, default) or ``"tustin"`` (bilinear).
    delay : int, optional
        Computation delay in whole samples, >= 0; default 1 (the command
        computed from the samples of step ``k`` is applied at step ``k+1``).
    name : str, optional
        Name of the sampled design (an identifier); default
        ``"<name>_<fs>Hz"``.
    allow_unstable : bool, optional
        Warn instead of raising for an unstable sampled loop.

    Returns
    -------
    ActiveDesign
        The same ``kind``; ``controller`` discrete (``dt = 1/fs``, the delay
        states ``"u_*_delay<i>"`` after the controller's own); ``closed_loop``
        the plant discretised exactly (zero-order hold on the runway inputs
        and the forces) closed by it; ``parameters`` adds ``fs``,
        ``method``, ``delay`` and ``continuous`` (the continuous design's name).

    Raises
    ------
    ValueError
        For a bad sample rate, method or delay, or a design already sampled.
    UnstableDesignError
        If the sampled loop is unstable (unless ``allow_unstable``).

    Notes
    -----
    With :math:`T = 1/f_s`, the plant :math:`\dot X = A X + B w` seen through
    a zero-order hold is exactly :math:`X_{k+1} = e^{AT} X_k + \int_0^T
    e^{A\tau} d\tau\, B\, w_k`. The controller is discretised by
    ``control.c2d`` (``"zoh"`` or ``"tustin"``); a static controller is
    unchanged. The delay :math:`u_k = v_{k-d}` is a shift register of
    :math:`d` states per actuator. The sampled closed loop is stable when
    every pole lies inside the unit circle (:attr:`ActiveDesign.stable`).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import lqr_design
    >>> d = discretize(lqr_design(paper_model()), 1000.0)
    >>> d.dt, d.stable, d.controller.nstates
    (0.001, True, 3)
    """
    allow_unstable = flag("allow_unstable", allow_unstable)
    d = _active_design(design)
    if d is None:
        raise TypeError(f"design: expected an ActiveDesign (or a robust design carrying one), "
                        f"got {type(design).__name__}")
    if d.dt:
        raise ValueError(f"design: {d.name!r} is already sampled (dt = {d.dt:g} s)")
    fs = _check_fs(fs)
    if method not in _METHODS:
        raise ValueError(f"method: must be one of {', '.join(map(repr, _METHODS))}, got {method!r}")
    if isinstance(delay, bool) or not isinstance(delay, (int, np.integer)) or delay < 0:
        raise ValueError(f"delay: a whole number of samples >= 0, got {delay!r}")
    dt = 1.0 / fs
    if name is None:
        name = f"{d.name}_{fs:g}Hz".replace(".", "p")
    K = d.controller
    if K.nstates:
        Kd = control.c2d(control.ss(K.A, K.B, K.C, K.D), dt, method)
        Kd = control.ss(Kd.A, Kd.B, Kd.C, Kd.D, dt, states=K.state_labels,
                        inputs=K.input_labels, outputs=K.output_labels)
    else:
        Kd = control.ss(np.zeros((0, 0)), np.zeros((0, K.ninputs)), np.zeros((K.noutputs, 0)),
                        np.asarray(K.D), dt, inputs=K.input_labels, outputs=K.output_labels)
    Kd = _series_named(Kd, delay_line(K.output_labels, int(delay), dt), name)
    params = dict(fs=fs, method=method, delay=int(delay), continuous=d.name)
    return d.with_controller(name, Kd, parameters=params, argument="fs",
                             allow_unstable=allow_unstable)


def _active_design(design):
    """The ActiveDesign of a design or of a robust design carrying one (duck-typed), else None."""
    for d in (getattr(design, "design", None), design):
        if all(hasattr(d, a) for a in ("controller", "closed_loop", "plant", "with_controller")):
            return d
    return None


def _series_named(K: control.StateSpace, D: control.StateSpace, name: str) -> control.StateSpace:
    """``D`` after ``K`` (both discrete, same dt), names kept: K's states then D's."""
    A = np.block([[np.asarray(K.A), np.zeros((K.nstates, D.nstates))],
                  [np.asarray(D.B) @ np.asarray(K.C), np.asarray(D.A)]])
    B = np.vstack([np.asarray(K.B), np.asarray(D.B) @ np.asarray(K.D)])
    C = np.hstack([np.asarray(D.D) @ np.asarray(K.C), np.asarray(D.C)])
    Dm = np.asarray(D.D) @ np.asarray(K.D)
    return control.ss(A, B, C, Dm, K.dt, states=list(K.state_labels) + list(D.state_labels),
                      inputs=K.input_labels, outputs=K.output_labels, name=name)


def sampled_response(closed_loop: control.StateSpace, t, U) -> control.TimeResponseData:
    """Response of a discrete closed loop to inputs given on any time grid.

    Parameters
    ----------
    closed_loop : control.StateSpace
        Discrete time (``dt`` set, s).
    t : array_like, shape (N,)
        Times of the input samples (s), increasing.
    U : array_like, shape (n_inputs, N)
        The inputs at ``t`` (SI), linearly interpolated to the sample times
        ``0, dt, 2 dt, ... <= t[-1]``.

    Returns
    -------
    control.TimeResponseData
        At the sample times; outputs named as the loop's (not squeezed:
        ``outputs`` has shape (n_outputs, n_samples)).

    Examples
    --------
    >>> import control, numpy as np
    >>> g = control.ss(0.5, 1.0, 1.0, 0.0, 0.1)
    >>> r = sampled_response(g, np.linspace(0, 1, 11), np.ones((1, 11)))
    >>> float(r.outputs[0, -1])      # 1 + 0.5 + ... + 0.5**9
    1.998046875
    """
    dt = closed_loop.dt
    t = np.asarray(t, dtype=float)
    U = np.atleast_2d(np.asarray(U, dtype=float))
    n = int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    ts = t[0] + dt * np.arange(n)
    Us = np.vstack([np.interp(ts, t, u) for u in U])
    r = control.forced_response(closed_loop, ts, Us)
    return control.TimeResponseData(ts, np.asarray(r.outputs), np.asarray(r.states), Us,
                                    output_labels=closed_loop.output_labels,
                                    input_labels=closed_loop.input_labels,
                                    state_labels=closed_loop.state_labels, squeeze=False)
