"""The ride band of a model: which fast modes a time run or a controller design may residualise.

A beam fuselage brings element modes far above the ride band (the shipped
flexible model has modes up to 2.6 kHz). A time run at a ride step cannot
resolve them and a Riccati equation on the full plant is badly conditioned
by them; both work on the plant with those modes residualised
(:func:`aircraft_ss.algorithms.reduction.modal_residualisation`), provided
the error that makes in the ride band is small. :func:`ride_band_plant`
chooses the cut from that error and states it.

The ride band is 0.1-80 Hz: ISO 2631-1:1997, clause 1, covers 0.5-80 Hz for
health, comfort and perception and 0.1-0.5 Hz for motion sickness.
"""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import control
import numpy as np

from .._checks import positive
from .._limits import STEPS_ERROR, check_step, fastest_mode, fastest_modes

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = ["ISO2631_F_MAX", "RIDE_BAND", "RIDE_TOLERANCE", "ride_outputs", "ride_band_plant", "ride_band_cut"]

#: Upper end of the frequency range of ISO 2631-1:1997 for health, comfort and perception
#: (0.5 to 80 Hz, clause 1): the modes a ride run must resolve at least up to here.
ISO2631_F_MAX = 80.0

#: The band (Hz) on which a residualisation's error is judged: ISO 2631-1:1997, clause 1
#: (0.1-0.5 Hz for motion sickness, 0.5-80 Hz for health, comfort and perception).
RIDE_BAND = (0.1, ISO2631_F_MAX)

#: Default largest relative error (-) of ``band="auto"`` on the ride outputs over
#: :data:`RIDE_BAND` (the error relative to each output's largest response there).
#: A choice of the package, not a standard's value: 5 % of the peak response.
RIDE_TOLERANCE = 0.05


def ride_outputs(model: Model, system: control.StateSpace) -> tuple[str, ...]:
    """The outputs a ride analysis reads, from the roles: what ``band="auto"`` is judged on.

    Parameters
    ----------
    model : Model
        The model (its :attr:`~aircraft_ss.model.Model.topology`).
    system : control.StateSpace
        Its plant, active plant or a closed loop (outputs named as the plant's).

    Returns
    -------
    tuple of str
        Of ``system``'s outputs: the acceleration of every occupant body and
        of the rigid fuselage DOFs (m/s^2, rad/s^2), every floor acceleration
        under a seat, every gear stroke and tyre deflection (m), every fuselage
        point acceleration ``acc_*`` of an active plant and every actuator force
        ``u_*`` of a closed loop (N); not the beam's node accelerations (their
        rotations above all, whose relative error at a few kHz says nothing of
        the ride). Every output if none of these exists.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> m = paper_model()
    >>> ride_outputs(m, m.to_statespace())[:3]
    ('y_s_ddot', 'y_p_ddot', 'y_l_ddot')
    """
    from ..model.statespace import output_groups

    topo = model.topology
    groups = output_groups(model)
    names = ([f"{b}_ddot" for b in topo.occupant_bodies + topo.fuselage_dofs]
             + groups["floor"] + groups["stroke"] + groups["tyre"])
    have = list(system.output_labels)
    extra = [o for o in have if o.startswith("acc_")] + [o for o in have if o in model.actuators]
    chosen = [o for o in dict.fromkeys(names + extra) if o in have]
    return tuple(chosen) if chosen else tuple(have)


def _auto_cut(model, plant, dt, tol):
    """(f_max, limit_hz, met) of ``band="auto"``: the lowest cut meeting ``tol`` within the step."""
    from ..algorithms.reduction import residualisation_errors

    lam = np.linalg.eigvals(np.asarray(plant.A, dtype=float))
    f = np.unique(np.abs(lam.imag) / (2 * np.pi))
    cuts = np.r_[ISO2631_F_MAX, f[f > ISO2631_F_MAX]]
    # a kept mode must be sampled without aliasing: STEPS_ERROR steps per period at least
    limit = np.inf if dt is None else 1.0 / (STEPS_ERROR * dt)
    allowed = cuts[(cuts <= limit) | (cuts == ISO2631_F_MAX)]
    judged = ride_outputs(model, plant)
    err = residualisation_errors(plant, allowed, band=RIDE_BAND, outputs=judged).max(axis=1)
    ok = np.flatnonzero(err <= tol)
    if ok.size:
        return float(allowed[ok[0]]), judged, limit, True
    return float(allowed[int(np.argmin(err))]), judged, limit, False


def ride_band_cut(model: Model, plant: control.StateSpace, tol: float = RIDE_TOLERANCE) -> float:
    """The cut (Hz) ``band="auto"`` keeps without a step limit: the modes a plant needs for the ride band.

    Parameters
    ----------
    model : Model
        The model (its roles give the ride outputs).
    plant : control.StateSpace
        Its plant, an active plant or a closed loop.
    tol : float, optional
        The tolerance (-), default :data:`RIDE_TOLERANCE`.

    Returns
    -------
    float
        0 for a plant without oscillatory modes above 80 Hz; else the lowest
        cut (80 Hz or a mode frequency above it, Hz) whose residualised plant
        is within ``tol`` on the :func:`ride_outputs` over :data:`RIDE_BAND`
        (the smallest error's cut if none is). A step samples it without
        aliasing at ``dt <= 1 / (2 cut)``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> m = paper_model()
    >>> ride_band_cut(m, m.to_statespace())        # every mode below 80 Hz
    0.0
    """
    tol = positive("tol", tol, "-")
    if fastest_mode(plant.A) / (2 * np.pi) <= ISO2631_F_MAX:
        return 0.0
    return _auto_cut(model, plant, None, tol)[0]


def ride_band_plant(model: Model, plant: control.StateSpace, dt=None, band="auto", *, argument: str = "t",
                    tol: float = RIDE_TOLERANCE):
    """The plant a time run steps (or a controller is designed on): fast modes residualised, chosen and stated.

    Parameters
    ----------
    model : Model
        The model (its roles, and the names of its modes in messages).
    plant : control.StateSpace
        Its plant (or a part of it, an active plant, a closed loop), stepped
        exactly by the modal first-order hold.
    dt : float, optional
        The run's step (s); None for a default grid or a design (no step limit).
    band : "auto", float or None, optional
        ``"auto"`` (default): for a plant with oscillatory modes above 80 Hz
        (the top of ISO 2631-1's range), keep every mode up to the lowest cut
        (80 Hz, or one of those modes) at which the residualised plant's error
        on the :func:`ride_outputs` over :data:`RIDE_BAND` (0.1-80 Hz) is at
        most ``tol``, and residualise the oscillatory modes above. With a step,
        only modes the step samples without aliasing (``STEPS_ERROR`` steps
        per period, ``f <= 1 / (2 dt)``) may be kept: if no such cut meets
        ``tol`` the one with the smallest error is used, a ``UserWarning``
        says so and the reduction's ``met`` is False. A plant without modes
        above 80 Hz (a rigid model) is returned as it is. A float: keep the
        modes up to that frequency (Hz), the error measured up to half of
        it. None: keep every mode.
    argument : str, optional
        What the step belongs to, for the message of a step that cannot
        resolve the kept modes (default "t").
    tol : float, optional
        The error (-) ``"auto"`` must meet, > 0; default :data:`RIDE_TOLERANCE`.

    Returns
    -------
    plant : control.StateSpace
        The plant to step (names kept).
    reduction : aircraft_ss.algorithms.reduction.Residualised or None
        What was residualised and the error it makes in the band (with
        ``"auto"``: ``judged``, ``tolerance``, ``limit_hz``, ``met`` say on
        what, against what and whether it was met); None if nothing was.

    Raises
    ------
    ValueError
        If the step aliases a kept mode; the message names the mode (from
        ``model.modes()``) and says to lower the step or the band.

    Warns
    -----
    UserWarning
        When ``"auto"`` cannot meet ``tol`` at the step.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> m = paper_model()
    >>> plant, red = ride_band_plant(m, m.to_statespace(), dt=2e-3)
    >>> red is None     # every mode of the paper model is below 80 Hz
    True
    """
    import dataclasses

    from ..algorithms.reduction import modal_residualisation

    red = None
    if isinstance(band, str) and band == "auto":
        tol = positive("tol", tol, "-")
        if fastest_mode(plant.A) / (2 * np.pi) > ISO2631_F_MAX:
            f_keep, judged, limit, met = _auto_cut(model, plant, dt, tol)
            if f_keep < fastest_mode(plant.A) / (2 * np.pi):
                red = modal_residualisation(plant, f_keep, band=RIDE_BAND)
                red = dataclasses.replace(red, judged=judged, tolerance=tol, limit_hz=limit, met=met)
                plant = red.system
                if not met:
                    warnings.warn(
                        f"{argument}: at a step of {dt:g} s no residualisation meets the ride-band "
                        f"tolerance {tol:g}: {red.text()}; a finer step keeps more modes",
                        UserWarning, stacklevel=3)
    elif band is not None:
        f_keep = positive("band", band, "Hz")
        if fastest_mode(plant.A) / (2 * np.pi) > f_keep:
            red = modal_residualisation(plant, f_keep, band=(0.1, f_keep / 2))
            plant = red.system
    if dt is not None:
        # modes kept above the ride band are there for their share of the stated error: the
        # step need not resolve their peaks, only not alias them
        fastest, below = fastest_modes(plant.A, ISO2631_F_MAX)
        watched = below if red is not None and red.judged else None
        try:
            check_step(dt, fastest, argument, stacklevel=4, omega_watched=watched)
        except ValueError as exc:
            f = fastest / (2 * np.pi)
            modes = model.modes()
            j = int(np.argmin(np.abs(np.asarray(modes.frequencies_hz) - f)))
            name = modes.names[j] if getattr(modes, "names", None) else f"mode {j + 1}"
            raise ValueError(f"{exc}; the mode is {name!r} ({modes.frequencies_hz[j]:.4g} Hz); an "
                             f"exact step needs no limit but the samples would alias it: lower "
                             f"the step, or give band=<Hz> below it to residualise it") from None
    return plant, red
