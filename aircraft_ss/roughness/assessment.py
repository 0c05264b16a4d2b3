"""One call for the whole assessment: IRI, ISO 8608 class, straightedge and the aircraft's response.

Not included: the Boeing Bump Index. Its allowable bump-height-against-length
curve was not found in a public source that could be cited here (document,
table or figure values), so it is left out rather than invented.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from .._checks import flag
from ..excitation.profiles import Profile
from ..results import Result
from .goldencar import IRIResult, iri
from .iso8608fit import ISO8608Fit, classify
from .response import RunwayResponse, runway_response
from .rollingstraightedge import StraightedgeResult, straightedge

__all__ = ["Assessment", "assess"]


@dataclass(frozen=True, eq=False)
class Assessment(Result):
    """A runway's roughness assessment.

    Attributes
    ----------
    profile : Profile or MeasuredProfile
        The runway profile (m).
    track : int or str
        The track assessed.
    iri : IRIResult
        IRI overall and per segment (m/km).
    fit : ISO8608Fit or None
        ISO 8608 fit and class (None when the profile is too short; see ``notes``).
    straightedge : StraightedgeResult or None
        Straightedge deviations (None without a straightedge length).
    response : RunwayResponse or None
        The aircraft's response (None when not asked for).
    timings : dict
        Wall-clock time of each part (s).
    notes : tuple of str
        What was left out, and why.
    """

    profile: object
    track: object
    iri: IRIResult
    fit: ISO8608Fit | None
    straightedge: StraightedgeResult | None
    response: RunwayResponse | None
    timings: dict = field(default_factory=dict)
    notes: tuple = ()

    @property
    def name(self) -> str:
        """The profile's label."""
        return self.iri.name

    def tables(self) -> dict:
        """Every table of the assessment.

        Returns
        -------
        dict of list of dict
            ``"iri_segments"``, ``"iso8608_bands"``, ``"straightedge_exceedances"``,
            ``"runs"``, ``"pilot_exceedances"``, ``"worst_sections"``, ``"gaps"``
            (empty lists for the parts not computed).
        """
        r = self.response
        gaps = [] if isinstance(self.profile, Profile) else self.profile.table()
        return {"iri_segments": self.iri.table(),
                "iso8608_bands": self.fit.table() if self.fit else [],
                "straightedge_exceedances": self.straightedge.table() if self.straightedge else [],
                "runs": r.table() if r else [],
                "pilot_exceedances": r.exceedance_table() if r else [],
                "worst_sections": r.worst_sections() if r else [],
                "gaps": gaps}

    def table(self) -> list[dict]:
        """The headline figures as rows (the package's ``table()``: rows as dicts).

        Returns
        -------
        list of dict
            ``quantity`` and ``value``, one row per entry of :meth:`summary`
            (timings and notes left out; :meth:`tables` has every table).
        """
        return [{"quantity": k, "value": v} for k, v in self.summary().items()
                if k not in ("timings_s", "notes")]

    def summary(self) -> dict:
        """The headline figures.

        Returns
        -------
        dict
            ``profile``, ``length_m``, ``spacing_m``, ``iri_m_per_km``,
            ``iri_in_per_mi``, ``iso8608_class``, ``gd_n0_m3``, ``waviness``,
            ``straightedge_length_m``, ``straightedge_max_mm``,
            ``straightedge_limit_mm``, ``straightedge_exceedances``,
            ``plant``, ``speeds_m_s``, ``pilot_peak_g``, ``runs_beyond_0_4g``,
            ``timings_s``, ``notes``.
        """
        from ..model.gearlaws import G

        p = self.profile
        se, r, fit = self.straightedge, self.response, self.fit
        return {"profile": self.name, "length_m": float(p.length), "spacing_m": float(p.spacing),
                "iri_m_per_km": self.iri.overall, "iri_in_per_mi": self.iri.overall_in_per_mi,
                "iso8608_class": fit.roughness_class if fit else None,
                "gd_n0_m3": fit.level if fit else None, "waviness": fit.waviness if fit else None,
                "straightedge_length_m": se.length if se else None,
                "straightedge_max_mm": 1e3 * se.max_deviation if se else None,
                "straightedge_limit_mm": 1e3 * se.limit if se and se.limit is not None else None,
                "straightedge_exceedances": len(se.exceedances()) if se else None,
                "plant": r.plant if r else None,
                "speeds_m_s": r.speeds.tolist() if r else [],
                "pilot_peak_g": max(x.pilot_peak for x in r.runs) / G if r else None,
                "runs_beyond_0_4g": sum(1 for x in r.runs if x.pilot_peak > r.limit) if r else None,
                "timings_s": dict(self.timings), "notes": list(self.notes) + list(r.notes if r else ())}

    def text(self) -> str:
        """Every part, readable.

        Returns
        -------
        str
        """
        parts = [str(self.profile) if not isinstance(self.profile, Profile) else str(self.profile),
                 self.iri.text()]
        for part in (self.fit, self.straightedge, self.response):
            if part is not None:
                parts.append(part.text())
        parts += [f"note: {n}" for n in self.notes]
        return "\n\n".join(parts)


def assessment_plot(result, *, ax=None, fig=None):
    """The profile (mm) and the IRI per segment (m/km).

    Parameters
    ----------
    result : Assessment
        The result to draw.
    ax : matplotlib.axes.Axes or sequence of two, optional
        One axes: the profile in it and the IRI on a twin y axis. Two: the
        IRI in the first, the profile in the second. Default: a new figure
        with two panels, the IRI above the profile.
    fig : matplotlib.figure.Figure, optional
        Figure to add the two panels to when ``ax`` is not given.

    Returns
    -------
    control.ControlPlot
    """
    import matplotlib.pyplot as plt

    from ..plotting import control_plot

    created = ax is None
    if created:
        if fig is None:
            fig = plt.figure(figsize=(9, 5.5))
        ax = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [1, 1.6]})
    single = hasattr(ax, "plot")
    if single:                                # one axes: the IRI on a twin y axis
        bottom, top = ax, ax.twinx()
    else:
        top, bottom = ax
    cp_p = result.profile.plot(ax=bottom, lw=0.6) if isinstance(result.profile, Profile) \
        else result.profile.plot(ax=bottom)
    cp_iri = result.iri.plot(ax=top, color="C3")
    if created:
        top.set_xlabel("")
    bottom.set_title("")
    (bottom if single else top).set_title(f"{result.name}: IRI {result.iri.overall:.2f} m/km",
                                          fontsize="medium")
    lines = [list(cp_iri.lines[0][0]), list(cp_p.lines[0][0])]
    return control_plot([[lines[0]], [lines[1]]], [[top], [bottom]], bottom.figure)


def assess(profile, model=None, speeds=None, *, rotation_speed=None, count: int = 20,
           takeoff_acceleration=None, straightedge_length=None, straightedge_limit=None,
           segment: float = 100.0, nonlinear: bool = False, executor=None, response: bool = True,
           bin_length: float = 10.0, track=0, dt: float = 1e-3, tracks: int = 1) -> Assessment:
    """Assess a runway profile: IRI, ISO 8608 class, straightedge and the aircraft's response.

    Parameters
    ----------
    profile : Profile or MeasuredProfile
        The runway (m): a :class:`~aircraft_ss.excitation.profiles.Profile` or a file read by
        :func:`~aircraft_ss.roughness.profiles.read_profile`.
    model : Model, optional
        Any model with gears, a fuselage and occupants; default the paper's.
    speeds : sequence of float, optional
        Constant speeds (m/s); default ``count`` speeds from 10 m/s to ``rotation_speed``.
    rotation_speed : float, optional
        Rotation (lift-off) speed (m/s).
    count : int, optional
        Number of default speeds; default 20.
    takeoff_acceleration : float, optional
        Acceleration of a take-off run (m/s^2); default none.
    straightedge_length, straightedge_limit : float or str, optional
        Straightedge length and deviation limit (m, or ``"12 ft"``, ``"0.25 in"``);
        no FAA default could be confirmed (:mod:`~aircraft_ss.roughness.rollingstraightedge`),
        so without a length there is no straightedge part.
    segment : float, optional
        IRI segment length (m); default 100.
    nonlinear : bool, optional
        Nonlinear gear for the response; default the linear plant.
    executor : concurrent.futures.Executor, optional
        Runs the response's speeds in parallel (e.g. a process pool).
    response : bool, optional
        Compute the aircraft's response; default True.
    bin_length : float, optional
        Distance bins of the response maps (m); default 10.
    track : int or str, optional
        Track of a measured profile.
    dt : float, optional
        Step of the nonlinear runs (s).
    tracks : {1, 2}, optional
        Tracks under the aircraft (:func:`~aircraft_ss.roughness.response.runway_response`);
        the profile measures are of ``track``.

    Returns
    -------
    Assessment

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> p = runway.iso8608("C", 400.0, seed=2, spacing=0.05)
    >>> a = assess(p, speeds=[20.0], straightedge_length="12 ft", straightedge_limit="0.25 in")
    >>> s = a.summary()
    >>> print(s["iso8608_class"], f"{s['iri_m_per_km']:.1f}", s["straightedge_exceedances"] > 0)
    C 8.7 True
    """
    nonlinear = flag("nonlinear", nonlinear)
    response = flag("response", response)
    timings, notes = {}, []
    t0 = time.perf_counter()
    r_iri = iri(profile, segment, track)
    timings["iri"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    try:
        fit = classify(profile, track=track)
    except ValueError as exc:
        fit = None
        notes.append(f"no ISO 8608 class: {exc}")
    timings["iso8608"] = time.perf_counter() - t0
    se = None
    if straightedge_length is not None:
        t0 = time.perf_counter()
        se = straightedge(profile, straightedge_length, straightedge_limit, track)
        timings["straightedge"] = time.perf_counter() - t0
    else:
        notes.append("no straightedge: give its length and limit (no FAA default could be confirmed)")
    resp = None
    if response:
        t0 = time.perf_counter()
        resp = runway_response(profile, model, speeds, rotation_speed=rotation_speed, count=count,
                               takeoff_acceleration=takeoff_acceleration, nonlinear=nonlinear,
                               executor=executor, bin_length=bin_length, track=track, dt=dt,
                               tracks=tracks)
        timings["response"] = time.perf_counter() - t0
    notes.append("no Boeing Bump Index: its allowable curve was not found in a citable public source")
    return Assessment(profile, track, r_iri, fit, se, resp, timings, tuple(notes))
