"""Cabin comfort maps and fuselage-stiffness studies of flexible models with several occupants."""

from __future__ import annotations

import numpy as np

from .._checks import positive
from ..model.core import Model
from ..model.shipped import flexible_model, rigid_counterpart
from ..results import Result

__all__ = ['cabin_comfort_map', 'CabinMap', 'stiffness_sweep', 'StiffnessSweep']


class CabinMap(Result):
    """Seat ``a_w`` of every occupant on a random runway, flexible against rigid fuselage.

    Parameters
    ----------
    occupants : tuple of str
        Occupant names, in the model's order.
    flexible, rigid : dict
        ``{coherence: {occupant: a_w}}`` (m/s^2), ISO 2631-1 ``Wk``-weighted
        seat accelerations; coherence ``"identical"`` is one track.
    roughness_class : str
    speed : float
        Taxi speed (m/s).
    """

    def __init__(self, occupants, flexible, rigid, roughness_class, speed):
        self.occupants = tuple(occupants)
        self.flexible = flexible
        self.rigid = rigid
        self.roughness_class = roughness_class
        self.speed = speed

    def markdown(self) -> str:
        """A Markdown table: one row per occupant, a_w (m/s^2) and the flexible/rigid ratio."""
        from .iso2631 import comfort_label

        cohs = list(self.flexible)
        head = "| occupant | " + " | ".join(
            f"{'one track' if c == 'identical' else c + ' tracks'}: rigid, flexible (m/s^2)"
            for c in cohs) + " | comfort (flexible, " + cohs[-1] + ") |"
        rows = [head, "|" + "---|" * (len(cohs) + 2)]
        for o in self.occupants:
            cells = [f"{self.rigid[c][o]:.2f}, {self.flexible[c][o]:.2f} "
                     f"({self.flexible[c][o] / self.rigid[c][o]:.2f}x)" for c in cohs]
            rows.append(f"| {o} | " + " | ".join(cells) + f" | {comfort_label(self.flexible[cohs[-1]][o])} |")
        return "\n".join(rows)

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        return self.markdown()

    _units = {k: "m/s^2" for k in ("rigid_one_track", "flexible_one_track", "rigid_isotropic",
                                      "flexible_isotropic")}

    def table(self) -> list[dict]:
        """One row per occupant: seat a_w (m/s^2) on the rigid and the flexible fuselage per track coherence.

        Returns
        -------
        list of dict
        """
        from .iso2631 import comfort_label

        cohs = list(self.flexible)
        rows = []
        for o in self.occupants:
            row = {"occupant": o}
            for c in cohs:
                key = "one_track" if c == "identical" else c
                row[f"rigid_{key}"] = float(self.rigid[c][o])
                row[f"flexible_{key}"] = float(self.flexible[c][o])
            row["comfort"] = comfort_label(self.flexible[cohs[-1]][o])
            rows.append(row)
        return rows

    def headline(self) -> str:
        """One line: the runway and the fuselages compared.

        Returns
        -------
        str
        """
        return (f"seat a_w of {len(self.occupants)} occupants, flexible against rigid fuselage, "
                f"ISO 8608 class {self.roughness_class} at {self.speed:g} m/s")


def cabin_comfort_map(model: Model | None = None, roughness_class: str = "C", speed: float = 10.0,
                      coherences=("identical", "isotropic"), n_freq: int | None = None) -> CabinMap:
    """Seat ``a_w`` per occupant, flexible fuselage against its rigid counterpart.

    Parameters
    ----------
    model : Model, optional
        A beam model (default :func:`flexible_model`).
    roughness_class : str, optional
        ISO 8608 class, default ``"C"``.
    speed : float, optional
        Taxi speed (m/s), default 10.
    coherences : sequence of str, optional
        Track coherences of :func:`aircraft_ss.comfort.randomrunway.two_track_rms`
        (``"identical"``: one track).
    n_freq : int, optional
        Frequency grid size (default automatic).

    Returns
    -------
    CabinMap
        ``a_w`` (m/s^2) for each occupant, coherence and fuselage.
    """
    from .randomrunway import two_track_rms

    model = flexible_model() if model is None else model
    rigid = Model(rigid_counterpart(model.description), model.variant)
    occ = model.topology.occupants
    outs = tuple(o.seat + "_ddot" for o in occ)
    res = {}
    for key, m in (("flexible", model), ("rigid", rigid)):
        res[key] = {}
        for c in coherences:
            r = two_track_rms(m, roughness_class, speed, outputs=outs, coherence=c, n_freq=n_freq)
            res[key][c] = {o.name: r.weighted_rms[s] for o, s in zip(occ, outs)}
    return CabinMap([o.name for o in occ], res["flexible"], res["rigid"], roughness_class, speed)


class StiffnessSweep(Result):
    """An occupant's seat ``a_w`` against the fuselage bending stiffness.

    Parameters
    ----------
    factors : ndarray
        EI over the model's EI (-), ascending.
    EI : ndarray
        Bending stiffness (N*m^2).
    first_bending_hz : ndarray
        Frequency of "fuselage bending 1" (Hz) at each stiffness.
    a_w : ndarray
        Seat ``a_w`` (m/s^2) at each stiffness.
    rigid_a_w : float
        The same on the rigid counterpart (m/s^2).
    occupant : str
    tolerance : float
        Relative excess of ``a_w`` over the rigid one that is accepted (-).
    """

    def __init__(self, factors, EI, first_bending_hz, a_w, rigid_a_w, occupant, tolerance):
        self.factors = np.asarray(factors, dtype=float)
        self.EI = np.asarray(EI, dtype=float)
        self.first_bending_hz = np.asarray(first_bending_hz, dtype=float)
        self.a_w = np.asarray(a_w, dtype=float)
        self.rigid_a_w = float(rigid_a_w)
        self.occupant = occupant
        self.tolerance = float(tolerance)

    @property
    def required_factor(self) -> float:
        """The smallest EI factor from which on every swept stiffness keeps
        ``|a_w / rigid - 1| <= tolerance`` (log-interpolated, -); NaN if none does."""
        excess = np.abs(self.a_w / self.rigid_a_w - 1) - self.tolerance
        ok = excess <= 0
        if not ok[-1]:
            return float("nan")
        i = len(ok) - 1
        while i > 0 and ok[i - 1]:
            i -= 1
        if i == 0:
            return float(self.factors[0])
        a, b = excess[i - 1], excess[i]
        la, lb = np.log(self.factors[i - 1]), np.log(self.factors[i])
        return float(np.exp(la + (lb - la) * a / (a - b)))

    def markdown(self) -> str:
        """A Markdown table of the sweep."""
        rows = [f"| EI / shipped | EI (N*m^2) | bending 1 (Hz) | {self.occupant} a_w (m/s^2) | over rigid |",
                "|---|---|---|---|---|"]
        for f, e, fb, a in zip(self.factors, self.EI, self.first_bending_hz, self.a_w):
            rows.append(f"| {f:.3g} | {e:.3g} | {fb:.2f} | {a:.3f} | {a / self.rigid_a_w - 1:+.1%} |")
        rows.append(f"| rigid | - | - | {self.rigid_a_w:.3f} | 0 |")
        return "\n".join(rows)

    _units = {"EI": "N*m^2", "a_w": "m/s^2", "factor": "-", "over_rigid": "-"}

    def table(self) -> list[dict]:
        """One row per swept stiffness, then the rigid fuselage's.

        Returns
        -------
        list of dict
        """
        rows = [{"factor": float(f), "EI": float(e), "first_bending_hz": float(fb), "a_w": float(a),
                 "over_rigid": float(a / self.rigid_a_w - 1)}
                for f, e, fb, a in zip(self.factors, self.EI, self.first_bending_hz, self.a_w)]
        rows.append({"factor": None, "EI": None, "first_bending_hz": None, "a_w": self.rigid_a_w,
                     "over_rigid": 0.0})
        return rows

    def headline(self) -> str:
        """One line: whose seat, and the stiffness it needs.

        Returns
        -------
        str
        """
        return (f"{self.occupant} seat a_w against the fuselage bending stiffness: within "
                f"{self.tolerance:.0%} of the rigid fuselage from EI x {self.required_factor:.3g}")


#: Default factors on the shipped bending stiffness of :func:`stiffness_sweep` (read-only).
_FACTORS = np.geomspace(0.5, 64, 8)
_FACTORS.flags.writeable = False


def stiffness_sweep(factors=_FACTORS, occupant="pilot", model: Model | None = None,
                    roughness_class="C", speed=10.0, coherence="identical", tolerance=0.10,
                    n_freq=None) -> StiffnessSweep:
    """How stiff the fuselage must be for an occupant's ``a_w`` to stay near the rigid one.

    Parameters
    ----------
    factors : array_like, optional
        Multiples of the model's bending stiffness (all its EI values), > 0.
    occupant : str, optional
        Whose seat ``a_w`` (default the pilot).
    model : Model, optional
        A beam model (default :func:`flexible_model`).
    roughness_class, speed, coherence : optional
        Runway: ISO 8608 class, taxi speed (m/s), track coherence
        (:func:`aircraft_ss.comfort.randomrunway.two_track_rms`; ``"identical"``: one track).
    tolerance : float, optional
        Accepted relative excess over the rigid ``a_w`` (-), default 0.10.
    n_freq : int, optional
        Frequency grid size (default automatic).

    Returns
    -------
    StiffnessSweep
    """
    from .randomrunway import two_track_rms

    tolerance = positive("tolerance", tolerance, "-")
    model = flexible_model() if model is None else model
    desc = model.description
    seat = model.topology.occupant(occupant).seat + "_ddot"
    factors = np.sort(np.asarray(factors, dtype=float))
    paths = sorted({p for b in desc.beams for p in b.EI})
    base = {p: desc.parameters[p].value for p in paths}
    a_w, fb = [], []
    for f in factors:
        m = Model(desc.with_values({p: v * f for p, v in base.items()}), model.variant)
        names = m.modes().names
        fb.append(m.modes().frequencies_hz[names.index(next(n for n in names if n.endswith("bending 1")))])
        a_w.append(two_track_rms(m, roughness_class, speed, outputs=(seat,), coherence=coherence,
                                 n_freq=n_freq).a_w)
    rigid = Model(rigid_counterpart(desc), model.variant)
    r = two_track_rms(rigid, roughness_class, speed, outputs=(seat,), coherence=coherence, n_freq=n_freq).a_w
    EI = factors * base[paths[0]]
    return StiffnessSweep(factors, EI, fb, a_w, r, occupant, tolerance)
