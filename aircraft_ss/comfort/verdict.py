"""Comfort verdicts: the band of the weighting that matters and the per-occupant ISO 2631-1 verdict."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ..results import Result
from . import weightings
from .randomrunway import _weighting, random_runway_rms

if TYPE_CHECKING:
    from .randomrunway import ModeShare, RandomRunwayResult

__all__ = ['BandCheck', 'band_check', 'comfort_verdict']


# ---------------------------------------------------------------------------
# band check


@dataclass(frozen=True, eq=False)
class BandCheck(Result):
    """Natural frequencies against the band of maximum sensitivity of a weighting.

    Attributes
    ----------
    weighting : str
        ISO 2631-1 weighting (``"Wk"``).
    level : float
        Gain level (dimensionless) defining the band.
    band : (float, float)
        Band (Hz) where ``|W| >= level``
        (:func:`aircraft_ss.comfort.band_of_max_sensitivity`).
    modes : tuple of dict
        Undamped modes: ``mode`` (1-based), ``frequency_hz``,
        ``dominant_dof``, ``inside`` (bool).
    inside, outside : tuple of int
        Undamped mode numbers inside / outside the band (the paper's check).
    damped_inside, damped_outside : tuple of int
        Damped pairs (rows of :func:`aircraft_ss.analysis.freevibration.damped_modes`)
        whose damped natural frequency is inside / outside the band; real
        poles are in neither (they do not resonate).
    runway : RandomRunwayResult
        The seat response at the chosen class and speed, with the mode
        shares.
    """

    weighting: str
    level: float
    band: tuple[float, float]
    modes: tuple
    inside: tuple[int, ...]
    outside: tuple[int, ...]
    damped_inside: tuple[int, ...]
    damped_outside: tuple[int, ...]
    runway: RandomRunwayResult = field(repr=False)

    @property
    def dominant(self) -> ModeShare:
        """The mode with the largest share in the seat's weighted mean square."""
        return self.runway.dominant_mode

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        lo, hi = self.band
        lines = [f"ISO 2631-1 band check: |{self.weighting}| >= {self.level:g} "
                 f"from {lo:.2f} to {hi:.2f} Hz",
                 "Undamped natural frequencies:",
                 f"  {'mode':>4} {'f (Hz)':>8}  {'dominant':<9} in band"]
        for m in self.modes:
            lines.append(f"  {m['mode']:>4} {m['frequency_hz']:>8.3f}  {m['dominant_dof']:<9} "
                         f"{'yes' if m['inside'] else 'no'}")
        lines.append(f"  inside: {list(self.inside) or 'none'}")
        lines.append("Damped modes (poles of the damped plant):")
        lines.append(f"  {'#':>4} {'f_d (Hz)':>8} {'zeta':>6}  {'dominant':<9} in band  share")
        for m in self.runway.mode_shares:
            fd = f"{m.damped_frequency_hz:8.3f}" if m.kind == "pair" else f"{'real':>8}"
            where = ("yes" if m.number in self.damped_inside else "no") if m.kind == "pair" else "-"
            share = f"{100 * m.share:6.1f}".replace("-0.0", " 0.0")
            lines.append(f"  {m.number:>4} {fd} {m.zeta:>6.3f}  {m.dominant:<9} {where:<7} "
                         f"{share}%")
        r = self.runway
        lines.append(f"Seat on ISO 8608 class {r.roughness_class} at {r.speed:g} m/s: a_w = "
                     f"{r.a_w:.3g} m/s^2 ({r.comfort}); dominant mode {self.dominant} "
                     f"({r.attribution} attribution)")
        return "\n".join(lines)

    def table(self) -> list[dict]:
        """One row per undamped mode: number, frequency (Hz), dominant DOF, inside the band.

        Returns
        -------
        list of dict
        """
        return [dict(m) for m in self.modes]


def band_check(model, weighting="Wk", level=1.0, roughness_class="C", speed=10.0,
               attribution="modal", *, occupant=None) -> BandCheck:
    r"""Which modes fall in the band of maximum sensitivity, and which dominates the seat.

    Parameters
    ----------
    model : Model
        Model with runway inputs, a pitch DOF and an occupant.
    weighting : {"Wk", "Wd"}, optional
        ISO 2631-1 weighting, default ``"Wk"``.
    level : float, optional
        Gain level (dimensionless) of the band, default 1.
    roughness_class : str, optional
        ISO 8608 class of the runway for the mode shares, default ``"C"``.
    speed : float, optional
        Taxi speed (m/s) for the mode shares, default 10.
    attribution : {"modal", "bins"}, optional
        Method of the mode shares, see :func:`random_runway_rms`.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`) whose seat is checked;
        default the first declared.

    Returns
    -------
    BandCheck
        The band (Hz), undamped and damped modes inside/outside it, and the
        seat response with each mode's share; printable.

    Raises
    ------
    ValueError
        For an unknown or None weighting, a level that is not positive or
        above the weighting's peak, and the errors of
        :func:`random_runway_rms`.

    Notes
    -----
    The band is :math:`\{f : |W(j2\pi f)| \ge \text{level}\}`, about
    4.31-9.60 Hz for ``Wk`` at level 1. The reference paper checks the
    undamped natural frequencies :math:`\omega_i/2\pi` of
    :math:`(K - \omega^2 M)X = 0` against it; the damped plant's pairs are
    checked at their damped natural frequency :math:`|\mathrm{Im}\,p|/2\pi`,
    which with the heavy gear damping can differ a lot from any undamped
    one. The dominant mode is the largest share of the seat's weighted mean
    square (:func:`random_runway_rms`, ``attribution``).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> bc = band_check(paper_model())
    >>> bc.inside, bc.dominant.dominant, round(bc.dominant.damped_frequency_hz, 2)
    ((), 'theta', 4.83)
    """
    if weighting is None:
        raise ValueError("weighting must be a weighting name (e.g. 'Wk'), not None")
    name, _ = _weighting(weighting)
    lo, hi = weightings.band_of_max_sensitivity(name, level)
    runway = random_runway_rms(model, roughness_class, speed, weighting=name,
                               attribution=attribution,
                               occupant=model.topology.occupant(occupant).name)
    rows = []
    for r in model.modes().table():
        rows.append({"mode": r["mode"], "frequency_hz": r["frequency_hz"],
                     "dominant_dof": r["dominant_dof"],
                     "inside": bool(lo <= r["frequency_hz"] <= hi)})
    pairs = [m for m in runway.mode_shares if m.kind == "pair"]
    return BandCheck(
        weighting=name, level=float(level), band=(lo, hi), modes=tuple(rows),
        inside=tuple(r["mode"] for r in rows if r["inside"]),
        outside=tuple(r["mode"] for r in rows if not r["inside"]),
        damped_inside=tuple(m.number for m in pairs if lo <= m.damped_frequency_hz <= hi),
        damped_outside=tuple(m.number for m in pairs if not lo <= m.damped_frequency_hz <= hi),
        runway=runway)


# ---------------------------------------------------------------------------
# report and command line


def comfort_verdict(model, roughness_class="C", speed=10.0, weighting="Wk", *, occupant=None):
    """The ride-comfort verdict of a taxi run: a dict of numbers and the band check behind it.

    The data behind the ``aircraft-ss comfort`` command and the report's
    comfort section (both render it; this computes it).

    Parameters
    ----------
    model : Model
        Model with runway inputs, a pitch DOF and an occupant.
    roughness_class : str, optional
        ISO 8608 class, default ``"C"``.
    speed : float, optional
        Taxi speed (m/s), default 10.
    weighting : {"Wk", "Wd"}, optional
        ISO 2631-1 weighting of the seat acceleration, default ``"Wk"``.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    verdict : dict
        ``occupant`` (name), ``roughness_class``, ``speed_m_s`` (m/s), ``weighting``,
        ``seat_a_w_m_s2`` (m/s^2), ``comfort`` (Annex C label),
        ``head_rms_unweighted_m_s2`` and ``head_wk_nonstandard_m_s2``
        (m/s^2), ``dominant_mode`` (``number``, ``kind``, ``dof``,
        ``frequency_hz`` natural and ``damped_frequency_hz``, Hz, ``share``),
        ``band_hz`` (Hz), ``undamped_modes_in_band`` and
        ``damped_pairs_in_band`` (mode numbers); JSON-serialisable.
    check : BandCheck
        The band check the numbers come from.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> v, bc = comfort_verdict(paper_model())
    >>> v["comfort"], v["dominant_mode"]["dof"]
    ('very uncomfortable / extremely uncomfortable', 'theta')
    """
    bc = band_check(model, weighting=weighting, roughness_class=roughness_class, speed=speed,
                    occupant=occupant)
    r, dom = bc.runway, bc.dominant
    return {
        "occupant": r.occupant,
        "roughness_class": r.roughness_class,
        "speed_m_s": r.speed,
        "weighting": r.weighting,
        "seat_a_w_m_s2": r.a_w,
        "comfort": r.comfort,
        "head_rms_unweighted_m_s2": r.head_rms,
        "head_wk_nonstandard_m_s2": r.head_wk_nonstandard,
        "dominant_mode": {"number": dom.number, "kind": dom.kind, "dof": dom.dominant,
                          "frequency_hz": dom.frequency_hz,
                          "damped_frequency_hz": dom.damped_frequency_hz, "share": dom.share},
        "band_hz": list(bc.band),
        "undamped_modes_in_band": list(bc.inside),
        "damped_pairs_in_band": list(bc.damped_inside),
    }, bc
