"""Force laws of the landing gear: the oleo-pneumatic strut and the tyre that can leave the ground."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import number, positive
from ..exceptions import ModelError

__all__ = ['P_ATM', 'G', 'OleoStrut', 'Tyre', 'calibrate_oleo', 'DESIGN_SINK_RATE']

#: Atmospheric pressure (Pa).
P_ATM = 101_325.0
#: Standard gravity (m/s^2).
G = 9.80665
#: Limit descent velocity at touchdown of CS/FAR 25.473 (m/s), 10 ft/s.
DESIGN_SINK_RATE = 3.048


@dataclass(frozen=True)
class OleoStrut:
    """An oleo-pneumatic strut (NACA Report 1154 model, see the module notes).

    Parameters
    ----------
    area : float
        Piston (pneumatic) area ``A`` (m^2).
    inflation_pressure : float
        Absolute gas pressure at full extension ``p0`` (Pa).
    gas_volume : float
        Gas volume at full extension ``V0`` (m^3).
    stroke : float
        Usable stroke (m): the bottoming stop engages beyond it.
    c_linear : float
        Linear hydraulic damping ``c_l`` (N*s/m), compression and rebound.
    c_quad_compression, c_quad_rebound : float
        Quadratic orifice damping ``c_q`` (N*s^2/m^2) in compression
        (``v > 0``) and rebound.
    polytropic : float, optional
        Polytropic exponent ``n`` (-); default 1.1.
    friction : float, optional
        Seal friction amplitude ``F_f`` (N); default 0.
    friction_velocity : float, optional
        Stroke rate ``v_f`` (m/s) of the tanh smoothing; default 0.05.
    stop_stiffness : float, optional
        Penalty stiffness of the stops (N/m); default 1e8.
    stop_damping : float, optional
        Damping while a stop is engaged (N*s/m); default 0.
    name : str, optional
        Where the strut comes from, for messages (``"gears.nose.oleo"``).

    Examples
    --------
    >>> strut = calibrate_oleo(44e3, 673e3, 143e3, name="gears.nose.oleo")
    >>> s = strut.static_stroke(44e3)
    >>> print(f"{s:.3f} m of {strut.stroke:.3f} m; k = {strut.stiffness(s) / 1e3:.1f} kN/m")
    0.184 m of 0.229 m; k = 673.0 kN/m
    """

    area: float
    inflation_pressure: float
    gas_volume: float
    stroke: float
    c_linear: float
    c_quad_compression: float
    c_quad_rebound: float
    polytropic: float = 1.1
    friction: float = 0.0
    friction_velocity: float = 0.05
    stop_stiffness: float = 1e8
    stop_damping: float = 0.0
    name: str = "oleo"

    def __post_init__(self):
        for field in ("area", "inflation_pressure", "gas_volume", "stroke", "polytropic",
                      "friction_velocity", "stop_stiffness"):
            positive(f"{self.name}.{field}", getattr(self, field), "SI")
        for field in ("c_linear", "c_quad_compression", "c_quad_rebound", "friction", "stop_damping"):
            v = number(f"{self.name}.{field}", getattr(self, field), "SI")
            if v < 0:
                raise ModelError(f"{self.name}.{field} must be >= 0, got {v!r}")
        if self.inflation_pressure <= P_ATM:
            raise ModelError(f"{self.name}.inflation_pressure = {self.inflation_pressure:g} Pa must exceed "
                             f"the atmospheric {P_ATM:g} Pa")
        if self.area * self.stroke >= self.gas_volume:
            raise ModelError(
                f"{self.name}.gas_volume = {self.gas_volume:.4g} m^3 is used up before the end of the stroke "
                f"({self.name}.stroke = {self.stroke:.4g} m sweeps {self.area * self.stroke:.4g} m^3)")

    # -- laws ---------------------------------------------------------------
    def gas_force(self, s):
        """Gas-spring force ``p0 A (V0 / (V0 - A s))^n - p_atm A`` (N) at stroke ``s`` (m).

        Below ``s = 0`` the gas is held at its full-extension state (the
        top-out stop takes over); the volume is clipped at 1 % of ``V0``.

        Parameters
        ----------
        s : array_like
            Stroke (m): 0 at full extension, positive in compression.

        Returns
        -------
        ndarray
            Gas-spring force (N).
        """
        s = np.asarray(s, dtype=float)
        vol = np.maximum(self.gas_volume - self.area * np.maximum(s, 0.0), 0.01 * self.gas_volume)
        return self.inflation_pressure * self.area * (self.gas_volume / vol) ** self.polytropic \
            - P_ATM * self.area

    def force(self, s, v):
        """Axial strut force (N, positive in compression) at stroke ``s`` (m) and rate ``v`` (m/s).

        Parameters
        ----------
        s : array_like
            Stroke (m): 0 at full extension, positive in compression.
        v : array_like
            Stroke rate (m/s), positive in compression.

        Returns
        -------
        ndarray
            Gas + hydraulic + friction + stop force (N).
        """
        s = np.asarray(s, dtype=float)
        v = np.asarray(v, dtype=float)
        cq = np.where(v > 0, self.c_quad_compression, self.c_quad_rebound)
        f = self.gas_force(s) + self.c_linear * v + cq * v * np.abs(v)
        if self.friction:
            f = f + self.friction * np.tanh(v / self.friction_velocity)
        over = np.minimum(s, 0.0) + np.maximum(s - self.stroke, 0.0)
        f = f + self.stop_stiffness * over
        if self.stop_damping:
            f = f + self.stop_damping * v * (over != 0)
        return f

    def stiffness(self, s):
        """Small-signal gas stiffness ``dF_gas/ds = n p0 A^2 V0^n / (V0 - A s)^(n+1)`` (N/m) at ``s`` (m).

        Parameters
        ----------
        s : array_like
            Stroke (m): 0 at full extension, positive in compression.

        Returns
        -------
        ndarray
            Gas stiffness (N/m).
        """
        s = np.asarray(s, dtype=float)
        vol = self.gas_volume - self.area * s
        return self.polytropic * self.inflation_pressure * self.area ** 2 \
            * self.gas_volume ** self.polytropic / vol ** (self.polytropic + 1)

    @property
    def damping(self) -> float:
        """Small-signal damping at ``v = 0``: ``c_l + F_f / v_f`` (N*s/m)."""
        return self.c_linear + self.friction / self.friction_velocity

    @property
    def preload(self) -> float:
        """Gas force at full extension ``(p0 - p_atm) A`` (N)."""
        return (self.inflation_pressure - P_ATM) * self.area

    def orifice_area(self, density=850.0, discharge=0.9) -> float:
        """Orifice area (m^2) of the orifice equation ``c_q = rho A^3 / (2 C_d^2 A_o^2)``.

        Parameters
        ----------
        density : float, optional
            Oil density (kg/m^3); default 850.
        discharge : float, optional
            Discharge coefficient (-); default 0.9.

        Returns
        -------
        float
            ``A_o`` (m^2) giving :attr:`c_quad_compression` with the hydraulic
            area taken equal to the piston area.
        """
        return math.sqrt(density * self.area ** 3 / (2 * discharge ** 2 * self.c_quad_compression))

    def static_stroke(self, load) -> float:
        """Stroke (m) at which the strut carries ``load`` (N) at rest.

        Parameters
        ----------
        load : float
            Static strut load (N), positive in compression.

        Returns
        -------
        float
            Static stroke (m).

        Raises
        ------
        ModelError
            If the load is below the gas preload (the strut stays topped out)
            or above the gas force at full stroke (the gas volume bottoms out
            under the static load); the message names the strut.
        """
        load = float(load)
        full = float(self.gas_force(self.stroke))
        if load >= full:
            raise ModelError(
                f"{self.name}: the gas volume bottoms out under the static load {load / 1e3:.4g} kN "
                f"(gas force at full stroke {self.stroke:.4g} m is {full / 1e3:.4g} kN); raise "
                f"{self.name}.gas_volume, inflation_pressure or area")
        if load <= self.preload:
            raise ModelError(
                f"{self.name}: the static load {load / 1e3:.4g} kN does not compress the strut "
                f"(gas preload {self.preload / 1e3:.4g} kN at full extension); lower "
                f"{self.name}.inflation_pressure")
        # closed form: p0 (V0/(V0 - A s))^n = load/A + p_atm
        p = load / self.area + P_ATM
        return (self.gas_volume - self.gas_volume * (self.inflation_pressure / p) ** (1 / self.polytropic)) \
            / self.area


@dataclass(frozen=True)
class Tyre:
    """A tyre that lifts off and never pulls: ``F = max(0, k d + c w(d) d')`` for ``d > 0``, else 0 (N).

    Parameters
    ----------
    stiffness : float
        Radial stiffness ``k`` (N/m).
    damping : float
        Radial damping ``c`` (N*s/m).
    damping_onset : float, optional
        Compression ``d_c`` (m) over which the damping builds up,
        ``w(d) = min(1, d / d_c)``, so that the force is continuous at
        touchdown (a damper acting at zero compression would make it jump);
        default 2 mm. Above ``d_c`` the tyre is the linear model's spring and
        damper.
    max_deflection : float, optional
        Largest compression (m) the tyre's data describe, e.g. its bottoming
        deflection (tyre on its rim) from the tyre maker's data book; default
        None: not known, and the linear law is then unbounded. Nonlinear runs
        flag a compression beyond it (:attr:`GroundRun.exceedances`).
    contact_length : float, optional
        Length of the tyre's footprint along the runway (m) at its static
        load, from the tyre's data; default None: not known. A point contact
        does not describe a runway feature shorter than the footprint (the
        tyre envelops it), nor a step that carries the tyre further than its
        footprint; runs check both where it is given.
    name : str, optional
        For messages.

    Examples
    --------
    >>> tyre = Tyre(1.59e6, 4066.0)
    >>> tyre.force([0.01, -0.01, 0.001], [0.0, 0.0, -5.0]).tolist()   # no tension
    [15900.0, 0.0, 0.0]
    """

    stiffness: float
    damping: float
    damping_onset: float = 0.002
    max_deflection: float | None = None
    contact_length: float | None = None
    name: str = "tyre"

    def __post_init__(self):
        positive(f"{self.name}.stiffness", self.stiffness, "N/m")
        positive(f"{self.name}.damping_onset", self.damping_onset, "m")
        for key in ("max_deflection", "contact_length"):
            if getattr(self, key) is not None:
                positive(f"{self.name}.{key}", getattr(self, key), "m")
        if self.max_deflection is not None and self.max_deflection <= self.damping_onset:
            raise ModelError(f"{self.name}.max_deflection = {self.max_deflection!r} m must exceed the "
                             f"damping onset {self.damping_onset!r} m")
        if number(f"{self.name}.damping", self.damping, "N*s/m") < 0:
            raise ModelError(f"{self.name}.damping must be >= 0, got {self.damping!r}")

    def force(self, d, v):
        """Tyre force (N, >= 0) at compression ``d`` (m) and compression rate ``v`` (m/s).

        Parameters
        ----------
        d : array_like
            Tyre compression (m), positive in contact.
        v : array_like
            Compression rate (m/s), positive in compression.

        Returns
        -------
        ndarray
            Tyre force (N), zero off the ground and never pulling.
        """
        d = np.asarray(d, dtype=float)
        v = np.asarray(v, dtype=float)
        w = np.clip(d / self.damping_onset, 0.0, 1.0)
        return np.where(d > 0, np.maximum(self.stiffness * d + self.damping * w * v, 0.0), 0.0)


def calibrate_oleo(load, stiffness, damping, *, static_pressure=10e6, pressure_ratio=4.0,
                   compressed_ratio=3.0, polytropic=1.1, design_sink_rate=DESIGN_SINK_RATE,
                   hydraulic_load_ratio=1.5, rebound_ratio=3.0, friction_ratio=0.01,
                   friction_velocity=0.05, stop_factor=100.0, friction=None, name="oleo") -> OleoStrut:
    """An oleo strut whose small-signal stiffness and damping at ``load`` are the given ones.

    Parameters
    ----------
    load : float
        Static strut load ``W`` (N), > 0.
    stiffness : float
        Target small-signal stiffness ``k`` at the static stroke (N/m).
    damping : float
        Target small-signal damping ``c`` at rest (N*s/m).
    static_pressure : float, optional
        Design static gas pressure, gauge (Pa); default 10 MPa.
    pressure_ratio : float, optional
        Static over extended absolute pressure (-); default 4.
    compressed_ratio : float, optional
        Pressure at full stroke over static (-); default 3.
    polytropic : float, optional
        Polytropic exponent (-); default 1.1.
    design_sink_rate : float, optional
        Descent velocity (m/s) of the orifice sizing rule; default 3.048.
    hydraulic_load_ratio : float, optional
        Quadratic orifice force at ``design_sink_rate`` over ``load`` (-); default 1.5.
    rebound_ratio : float, optional
        Rebound over compression ``c_q`` (-); default 3.
    friction_ratio : float, optional
        Seal friction over ``load`` (-); default 0.01.
    friction_velocity : float, optional
        Friction smoothing rate (m/s); default 0.05.
    stop_factor : float, optional
        Stop stiffness over ``stiffness`` (-); default 100.
    friction : float, optional
        Seal friction amplitude (N), in place of ``friction_ratio * load``;
        default None (the ratio).
    name : str, optional
        For messages.

    Returns
    -------
    OleoStrut

    Raises
    ------
    ModelError
        If the friction alone exceeds the target damping, or a ratio is not > 1.

    Examples
    --------
    >>> strut = calibrate_oleo(88e3, 408e3, 625e3)
    >>> s = strut.static_stroke(88e3)
    >>> round(float(strut.stiffness(s)) / 408e3, 12), round(strut.damping / 625e3, 12)
    (1.0, 1.0)
    """
    W = positive(f"{name} static load", load, "N")
    k = positive(f"{name} stiffness", stiffness, "N/m")
    c = number(f"{name} damping", damping, "N*s/m")
    ps_gauge = positive(f"{name} static_pressure", static_pressure, "Pa")
    for label, value in (("pressure_ratio", pressure_ratio), ("compressed_ratio", compressed_ratio)):
        if not number(f"{name} {label}", value, "-") > 1:
            raise ModelError(f"{name} {label} must be > 1, got {value!r}")
    n = positive(f"{name} polytropic", polytropic, "-")
    friction_velocity = positive(f"{name} friction_velocity", friction_velocity, "m/s")
    ps = ps_gauge + P_ATM
    A = W / ps_gauge
    Vs = n * ps * A ** 2 / k
    p0 = ps / pressure_ratio
    V0 = Vs * pressure_ratio ** (1 / n)
    Vc = Vs * compressed_ratio ** (-1 / n)
    stroke = (V0 - Vc) / A
    F_f = friction_ratio * W if friction is None else number(f"{name} friction", friction, "N")
    if F_f < 0:
        raise ModelError(f"{name} friction must be >= 0, got {F_f!r}")
    c_l = c - F_f / friction_velocity
    if c_l < 0:
        raise ModelError(f"{name}: the friction slope {F_f / friction_velocity:.4g} N*s/m exceeds the "
                         f"damping {c:.4g} N*s/m; lower friction (friction_ratio) or raise "
                         f"friction_velocity")
    cq = hydraulic_load_ratio * W / positive(f"{name} design_sink_rate", design_sink_rate, "m/s") ** 2
    return OleoStrut(area=A, inflation_pressure=p0, gas_volume=V0, stroke=stroke, c_linear=c_l,
                     c_quad_compression=cq, c_quad_rebound=rebound_ratio * cq, polytropic=n,
                     friction=F_f, friction_velocity=friction_velocity,
                     stop_stiffness=stop_factor * k, name=name)
