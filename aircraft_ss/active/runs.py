"""Active landing gear: the taxi runs the designs are compared on.

A :class:`Run` is the runway height (m) under each tyre against time (s),
with the delays of the gears' wheelbase at the taxi speed (m/s):

- :func:`run_from_profile` for any :class:`aircraft_ss.excitation.profiles.Profile`;
- :func:`bump_run` (a 1-cosine bump) and :func:`rough_run` (an ISO 8608
  random runway, of level :func:`roughness_level`);
- :func:`default_runs`, the bump and class C runs of
  :func:`aircraft_ss.active.comparison.compare`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import check_speed, positive
from ..excitation import profiles as _runway
from ..excitation.inputs import runway_geometry, taxi_inputs
from ..results import Result

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = [
    "roughness_level",
    "Run",
    "run_from_profile",
    "bump_run",
    "rough_run",
    "default_runs",
]


def roughness_level(roughness_class) -> float:
    """The ISO 8608 level ``Gd(n0)`` of a class name or a value.

    Parameters
    ----------
    roughness_class : str or float
        ISO 8608 class ``"A"`` ... ``"H"``, or ``Gd(n0)`` itself (m^3).

    Returns
    -------
    float
        ``Gd(n0)`` (m^3) at ``n0 = 0.1`` cycle/m.

    Examples
    --------
    >>> roughness_level("C") == roughness_level(256e-6)
    True
    """
    if isinstance(roughness_class, str):
        return _runway.iso8608_level(roughness_class, "roughness_class")
    return positive("roughness_class: Gd(n0)", roughness_class, "m^3")


@dataclass(frozen=True, eq=False)
class Run(Result):
    """A taxi run: runway heights under each tyre against time.

    Attributes
    ----------
    name : str
    time : ndarray, shape (N,)
        Uniform time points (s).
    inputs : ndarray, shape (n_ground, N)
        Runway height under each tyre (m), rows in ``ground_inputs`` order.
    ground_inputs : tuple of str
        ``("r_n", "r_l", "r_r")``.
    speed : float
        Taxi speed (m/s).
    profile : aircraft_ss.excitation.profiles.Profile
        The runway profile the inputs were made from.
    """

    name: str
    time: np.ndarray
    inputs: np.ndarray
    ground_inputs: tuple[str, ...]
    speed: float
    profile: object = None

    @property
    def description(self) -> str:
        """What the run is (the profile's name).

        Returns
        -------
        str
            ``profile.name`` (e.g. ``"1-cosine 50 mm x 6 m"``), or the run's
            ``name`` if the profile has none.
        """
        return getattr(self.profile, "name", self.name)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return (f"run {self.name!r}: {self.description}; {self.time[-1] - self.time[0]:.1f} s "
                f"at {self.speed:g} m/s, dt = {self.time[1] - self.time[0]:.3g} s")


def _check_run_args(speed, duration, dt):
    check_speed(speed)
    dt = positive("dt", dt, "s")
    if positive("duration", duration, "s") < 10 * dt:
        raise ValueError(f"duration must be at least 10 time steps dt, got {duration!r} s")


def run_from_profile(model: Model, profile, speed: float, duration: float, dt: float = 2e-3,
                     name: str = "run") -> Run:
    r"""A taxi run over a runway profile, each tyre delayed by its distance behind the nose.

    Parameters
    ----------
    model : Model
        Gives the tyre positions (:func:`aircraft_ss.excitation.runway_geometry`).
    profile : aircraft_ss.excitation.profiles.Profile
        The runway (one track).
    speed : float
        Taxi speed (m/s), > 0.
    duration, dt : float
        Record length and time step (s), > 0. Beyond the profile's end the
        runway stays flat at its last height.
    name : str, optional
        Name of the run (default ``"run"``), as used by :func:`~aircraft_ss.active.comparison.compare`.

    Returns
    -------
    Run
        ``inputs`` are the ``.inputs`` of :func:`aircraft_ss.excitation.taxi`.

    Notes
    -----
    :math:`r_i(t) = h(V t - d_i)` with :math:`d_i` the distance of tyre
    :math:`i` behind the leading one (:math:`l_n + l_t` for the mains), zero
    height before the profile.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.excitation import profiles as runway
    >>> bump = runway.one_minus_cosine(0.02, 4.0, start=1.0)
    >>> run = run_from_profile(paper_model(), bump, 10.0, duration=3.0)
    >>> run.inputs.shape, run.ground_inputs
    ((3, 1500), ('r_n', 'r_l', 'r_r'))
    """
    _check_run_args(speed, duration, dt)
    t = np.arange(round(duration / dt)) * dt
    _, U = taxi_inputs(model, profile, speed, t=t, extend=True)
    labels = list(runway_geometry(model).inputs)
    inputs = np.vstack([U[labels.index(g)] if g in labels else np.zeros(t.size)
                        for g in model.ground_inputs])
    return Run(name, t, inputs, tuple(model.ground_inputs), float(speed), profile)


def bump_run(model: Model, height: float = 0.05, length: float = 6.0, speed: float = 10.0,
             start: float = 2.0, duration: float = 8.0, dt: float = 2e-3) -> Run:
    r"""A single 1-cosine bump crossed at constant speed.

    Parameters
    ----------
    model : Model
        Gives the gear positions (wheelbase delay).
    height : float, optional
        Bump height (m); default 0.05.
    length : float, optional
        Bump length (m), > 0; default 6 (a repair-patch-sized bump: at
        10 m/s its 0.6 s passage excites the 1-2 Hz band of the fuselage
        modes).
    speed : float, optional
        Taxi speed (m/s), > 0; default 10.
    start : float, optional
        Distance of the bump ahead of the nose tyre at ``t = 0`` (m), >= 0.
    duration, dt : float, optional
        Record length and step (s); defaults 8 s (the mains cross about 1 s
        after the nose, then everything settles), 2 ms.

    Returns
    -------
    Run

    Notes
    -----
    .. math::

        h(s) = \frac{H}{2}\left(1 - \cos\frac{2\pi (s - s_0)}{L}\right),
        \quad s_0 \le s \le s_0 + L,

    zero elsewhere (:func:`aircraft_ss.excitation.profiles.one_minus_cosine`); the nose
    tyre sees :math:`h(V t)`, a main tyre :math:`h(V t - (l_n + l_t))`.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> run = bump_run(paper_model())
    >>> print(round(run.inputs[0].max(), 4), run.inputs.shape)
    0.05 (3, 4000)
    """
    _check_run_args(speed, duration, dt)
    profile = _runway.one_minus_cosine(height, length, start,
                                       total_length=max(start + length, speed * duration) + 1.0)
    return run_from_profile(model, profile, speed, duration, dt, name="bump")


def rough_run(model: Model, roughness_class: str = "C", speed: float = 10.0,
              duration: float = 30.0, dt: float = 2e-3, seed: int = 8608) -> Run:
    r"""A random ISO 8608 runway crossed at constant speed (one track).

    Parameters
    ----------
    model : Model
        Gives the gear positions (wheelbase delay).
    roughness_class : str, optional
        ISO 8608 class ``"A"`` ... ``"H"``; default ``"C"``.
    speed : float, optional
        Taxi speed (m/s), > 0; default 10.
    duration, dt : float, optional
        Record length and step (s); defaults 30 s and 2 ms.
    seed : int, optional
        Seed of the random phases (fixed by default, so runs repeat).

    Returns
    -------
    Run
        Nose and main tyres on the same track (``r_l = r_r``), the mains
        delayed by the wheelbase; the profile starts at zero height, so the
        aircraft starts at rest.

    Notes
    -----
    The profile is :func:`aircraft_ss.excitation.profiles.iso8608` (random-phase
    harmonics over ISO 8608's band 0.011-2.83 cycles/m, spacing 0.05 m), of
    length :math:`V T + 1` m, with the one-sided displacement PSD

    .. math:: G_d(n) = G_d(n_0) (n / n_0)^{-2},\quad n_0 = 0.1\ \text{cycles/m}.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> run = rough_run(paper_model(), duration=10.0)
    >>> run.name, run.inputs.shape, bool(abs(run.inputs[:, 0]).max() == 0.0)
    ('iso8608_C', (3, 5000), True)
    """
    _check_run_args(speed, duration, dt)
    _runway.iso8608_level(roughness_class, "roughness_class")
    profile = _runway.iso8608(roughness_class, speed * duration + 1.0, seed=seed)
    return run_from_profile(model, profile, speed, duration, dt,
                            name=f"iso8608_{roughness_class.strip().upper()}")


def default_runs(model: Model, dt: float = 2e-3) -> tuple[Run, Run]:
    """The comparison's runs: :func:`bump_run` and :func:`rough_run` with their defaults.

    Parameters
    ----------
    model : Model
        Gives the gear positions (wheelbase delay of the main tyres).
    dt : float, optional
        Time step (s), default 2 ms.

    Returns
    -------
    bump, rough : Run
        ``bump``: a 50 mm x 6 m 1-cosine bump 2 m ahead of the nose tyre,
        crossed at 10 m/s, 8 s (name ``"bump"``); ``rough``: an ISO 8608
        class C runway (one track, seed 8608) at 10 m/s, 30 s (name
        ``"iso8608_C"``), both at the step ``dt``. Inputs are runway heights (m).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> [r.name for r in default_runs(paper_model())]
    ['bump', 'iso8608_C']
    """
    return bump_run(model, dt=dt), rough_run(model, dt=dt)


