"""The aircraft's own response along a runway: constant-speed runs and a take-off run.

For each run the vertical accelerations at the **pilot station** (the
fuselage point under the first occupant's seat, the ``floor`` output of
:func:`aircraft_ss.model.naming.floor_outputs`, as
:attr:`aircraft_ss.nonlinear.GroundRun.pilot_acceleration`) and at the **CG**
(the fuselage bounce DOF of the model's topology), both about 1 g, their
peaks against the +-0.4 g cockpit criterion
(:data:`aircraft_ss.nonlinear.PILOT_LIMIT`, cited there), ISO 2631-1 ``a_w``
and MTVV at every occupant's seat (:func:`aircraft_ss.comfort.evaluate`),
and where along the runway each exceedance happens, as the distance of the
leading tyre from the profile's first point.

Plants: the linear plant by default (:func:`aircraft_ss.excitation.taxi_inputs`
and :func:`aircraft_ss.algorithms.fastresponse.modal_forced_response` on the
sub-plant of these outputs: the same inputs, grid and integration as
:func:`aircraft_ss.excitation.taxi`), or the nonlinear gear on request
(:func:`aircraft_ss.nonlinear.taxi_run` and :func:`aircraft_ss.nonlinear.takeoff_run`:
tyre lift-off, strut stops; lift ``W (V / V_lo)^2`` on the take-off).
The linear take-off has no lift (the linear plant has no lift input).
Every name comes from the model's roles, so any model file with gears, a
fuselage and occupants works.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._checks import flag, number, positive
from ..excitation.profiles import Profile
from ..results import Result
from .profiles import plain_track

__all__ = ["RunResponse", "RunwayResponse", "runway_response", "default_speeds", "response_outputs"]


def default_speeds(rotation_speed, count: int = 20, low: float = 10.0) -> np.ndarray:
    """The constant speeds of a sweep: ``count`` speeds from ``low`` to the rotation speed.

    Parameters
    ----------
    rotation_speed : float
        Rotation speed (m/s) of the aircraft: not in a model description, so
        the caller gives it.
    count : int, optional
        Number of speeds; default 20.
    low : float, optional
        Lowest speed (m/s); default 10.

    Returns
    -------
    ndarray
        Evenly spaced speeds (m/s).

    Examples
    --------
    >>> default_speeds(70.0, 4).tolist()
    [10.0, 30.0, 50.0, 70.0]
    """
    vr = positive("rotation_speed", rotation_speed, "m/s")
    lo = positive("low", low, "m/s")
    if not (isinstance(count, (int, np.integer)) and count >= 1):
        raise ValueError(f"count must be a positive integer, got {count!r}")
    if vr <= lo:
        raise ValueError(f"rotation_speed ({vr:g} m/s) must exceed the lowest speed ({lo:g} m/s)")
    return np.linspace(lo, vr, int(count))


def response_outputs(model) -> dict:
    """The plant outputs the runway response reads, from the model's roles.

    Parameters
    ----------
    model : Model
        A model with gears, a fuselage and at least one occupant on it.

    Returns
    -------
    dict
        ``"pilot"``: the floor output under the first occupant (m/s^2);
        ``"cg"``: the fuselage bounce acceleration output (m/s^2);
        ``"seats"``: ``{occupant: seat acceleration output}`` (m/s^2).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> response_outputs(paper_model())
    {'pilot': 'floor_ddot', 'cg': 'y_f_ddot', 'seats': {'pilot': 'y_s_ddot'}}
    """
    from ..comfort.randomrunway import occupant_outputs
    from ..exceptions import ModelError
    from ..model.naming import floor_outputs

    topo = model.topology
    if not topo.gears:
        raise ModelError("the model has no gears: nothing rolls on the runway")
    if not topo.fuselage.get("bounce"):
        raise ModelError("the model has no fuselage bounce DOF: no CG or pilot-station acceleration")
    first = topo.occupant()
    floors = floor_outputs(model)
    if first.name not in floors:
        raise ModelError(f"occupant {first.name!r} is not seated on the fuselage: no pilot station")
    return {"pilot": floors[first.name], "cg": f"{topo.fuselage['bounce']}_ddot",
            "seats": {o.name: occupant_outputs(model, o.name)[0] for o in topo.occupants}}


@dataclass(frozen=True, eq=False)
class RunResponse:
    """Figures of one run along the runway.

    Attributes
    ----------
    kind : str
        ``"taxi"`` (constant speed) or ``"take-off"``.
    speed : float
        The constant speed, or the lift-off speed of a take-off (m/s).
    label : str
        Description of the run.
    duration : float
        Simulated time (s).
    pilot_peak, cg_peak : float
        Largest absolute vertical acceleration at the pilot station and the CG (m/s^2).
    pilot_bins, cg_bins : ndarray, shape (n_bins,)
        The same largest values per distance bin of the leading tyre (m/s^2);
        NaN in bins the run did not reach.
    exceedances : tuple of (float, float, float)
        ``(start, end, peak)``: leading-tyre distances (m) between which the
        pilot station is beyond the limit, and the peak there (m/s^2).
    a_w, mtvv : dict
        ISO 2631-1 ``a_w`` and MTVV (m/s^2) at each occupant's seat (NaN for
        a run under 1 s).
    gear_limits : tuple of str
        Where a nonlinear run left the gear model (a strut on its bottoming
        stop, a tyre beyond its ``max_deflection``, a load factor beyond the
        plant's limit: :attr:`aircraft_ss.nonlinear.GroundRun.exceedances`),
        in words; empty within it and for the linear plant.
    """

    kind: str
    speed: float
    label: str
    duration: float
    pilot_peak: float
    cg_peak: float
    pilot_bins: np.ndarray = field(repr=False)
    cg_bins: np.ndarray = field(repr=False)
    exceedances: tuple
    a_w: dict
    mtvv: dict
    gear_limits: tuple = ()


def _bins_max(s, a, edges):
    k = np.searchsorted(edges, s, side="right") - 1
    ok = (k >= 0) & (k < edges.size - 1)
    out = np.full(edges.size - 1, -np.inf)
    np.maximum.at(out, k[ok], np.abs(a[ok]))
    out[np.isneginf(out)] = np.nan
    return out


def _exceedances(s, a, limit):
    over = np.abs(a) > limit
    edges = np.flatnonzero(np.diff(np.r_[0, over.astype(np.int8), 0]))
    return tuple((float(s[i]), float(s[j - 1]), float(np.abs(a[i:j]).max()))
                 for i, j in zip(edges[::2], edges[1::2]))


def _summary(kind, speed, label, t, s, pilot, cg, seats, edges, limit, gear_limits=()):
    from ..comfort.iso2631 import evaluate

    a_w, mtvv = {}, {}
    n = t.size
    step = t[1] - t[0]
    if n > 2 and abs((t[-1] - t[-2]) - step) > 1e-6 * step:
        n -= 1                        # a run cut at lift-off ends with a shorter step: comfort without it
    for name, a in seats.items():
        if t[n - 1] - t[0] >= 1.0:
            c = evaluate(t[:n], a[:n])
            a_w[name], mtvv[name] = float(c.a_w), float(c.mtvv)
        else:
            a_w[name], mtvv[name] = math.nan, math.nan
    return RunResponse(kind, float(speed), label, float(t[-1] - t[0]), float(np.abs(pilot).max()),
                       float(np.abs(cg).max()), _bins_max(s, pilot, edges), _bins_max(s, cg, edges),
                       _exceedances(s, pilot, limit), a_w, mtvv, tuple(gear_limits))


# ---------------------------------------------------------------------------
# the runs


def _linear_plant(model):
    from ..excitation.inputs import runway_geometry

    names = response_outputs(model)
    sys = model.to_statespace()
    outs = [names["pilot"], names["cg"], *names["seats"].values()]
    sub = sys[outs, list(runway_geometry(model).inputs)]
    return (sub.A, sub.B, sub.C, sub.D), names      # matrices: they pickle for a process pool


def _plant(mats):
    import control

    return control.ss(*mats)


def _lead(piece):
    """The (left) profile of a piece: one Profile, or a (left, right) pair."""
    return piece[0] if isinstance(piece, tuple) else piece


def _linear_taxi(model, sub, names, profile, speed, x0, edges, limit):
    from ..algorithms.fastresponse import modal_forced_response
    from ..excitation.inputs import taxi_inputs

    tracks = 2 if isinstance(profile, tuple) else 1
    t, U = taxi_inputs(model, profile, speed, tracks=tracks, extend=True)
    Y = np.asarray(modal_forced_response(_plant(sub), t, U).outputs)
    seats = {o: Y[2 + i] for i, o in enumerate(names["seats"])}
    s = _lead(profile).distance[0] - x0 + speed * t
    return _summary("taxi", speed, f"taxi at {speed:g} m/s", t, s, Y[0], Y[1], seats, edges, limit)


def _takeoff_grid(duration, spacing, top_speed, A):
    omega = float(np.max(np.abs(np.linalg.eigvals(A).imag), initial=0.0))
    step = spacing / top_speed
    if omega > 0:
        step /= math.ceil(step / (2 * np.pi / omega / 20))
    n = max(int(math.ceil(duration / step - 1e-9)), 1)
    return np.minimum(np.arange(n + 1) * step, duration)


def _linear_takeoff(model, sub, names, profile, vr, accel, x0, edges, limit):
    from ..algorithms.fastresponse import modal_forced_response
    from ..excitation.inputs import runway_geometry

    geometry = runway_geometry(model)
    T = vr / accel
    tracks = list(profile) if isinstance(profile, tuple) else [profile]
    lead = tracks[0]
    t = _takeoff_grid(T, lead.spacing, vr, sub[0])
    t = np.arange(t.size) * (T / (t.size - 1))
    s_lead = accel * t ** 2 / 2
    weights = geometry.track_weights(len(tracks))
    U = np.array([sum(w[k] * p.height_at(p.distance[0] + s_lead - d) for k, p in enumerate(tracks))
                  for w, d in zip(weights, geometry.offsets)])
    Y = np.asarray(modal_forced_response(_plant(sub), t, U).outputs)
    seats = {o: Y[2 + i] for i, o in enumerate(names["seats"])}
    s = lead.distance[0] - x0 + s_lead
    return _summary("take-off", vr, f"take-off 0 to {vr:g} m/s at {accel:g} m/s^2 (no lift)", t, s,
                    Y[0], Y[1], seats, edges, limit)


def _nonlinear_accelerations(plant, run, R, RD, lift=None):
    xdd, _ = plant.accelerations(run.states, R, RD, lift=lift)
    topo = plant.model.topology
    cg = xdd[:, plant.model.index(topo.fuselage["bounce"])]
    seats = {o.name: xdd[:, plant.model.index(o.seat)] for o in topo.occupants}
    return cg, seats


def _nonlinear_taxi(plant, profile, speed, dt, x0, edges, limit, method):
    from ..nonlinear.scenarios import runway_inputs, taxi_run

    tracks = 2 if isinstance(profile, tuple) else 1
    run = taxi_run(plant, profile, speed, dt=dt, tracks=tracks, method=method)
    R, RD = runway_inputs(plant, profile, speed * run.time, speed, tracks)
    cg, seats = _nonlinear_accelerations(plant, run, R, RD)
    s = _lead(profile).distance[0] - x0 + speed * run.time
    return _summary("taxi", speed, f"taxi at {speed:g} m/s (nonlinear gear)", run.time, s,
                    run.pilot_acceleration, cg, seats, edges, limit,
                    [e.describe() for e in run.exceedances])


def _nonlinear_takeoff(plant, profile, vr, accel, dt, x0, edges, limit, method):
    from ..nonlinear.scenarios import runway_inputs, takeoff_run

    tracks = 2 if isinstance(profile, tuple) else 1
    run = takeoff_run(plant, profile, vr, accel, dt=dt, tracks=tracks, method=method)
    V = accel * run.time
    R, RD = runway_inputs(plant, profile, accel * run.time ** 2 / 2, V, tracks)
    cg, seats = _nonlinear_accelerations(plant, run, R, RD, lift=(V / vr) ** 2)
    s = _lead(profile).distance[0] - x0 + accel * run.time ** 2 / 2
    return _summary("take-off", vr, f"take-off 0 to {vr:g} m/s at {accel:g} m/s^2 (nonlinear gear, lift)",
                    run.time, s, run.pilot_acceleration, cg, seats, edges, limit,
                    [e.describe() for e in run.exceedances])


def _merge(runs):
    """One RunResponse from the runs of one speed over several pieces."""
    if len(runs) == 1:
        return runs[0]
    first = runs[0]
    T = np.array([r.duration for r in runs])
    pb = np.fmax.reduce([r.pilot_bins for r in runs])
    cb = np.fmax.reduce([r.cg_bins for r in runs])
    a_w = {o: float(np.sqrt(np.nansum([r.a_w[o] ** 2 * d for r, d in zip(runs, T)]) / T.sum()))
           for o in first.a_w}
    mtvv = {o: float(np.nanmax([r.mtvv[o] for r in runs])) if any(np.isfinite(r.mtvv[o]) for r in runs)
            else math.nan for o in first.mtvv}
    return RunResponse(first.kind, first.speed, first.label + f" ({len(runs)} pieces)", float(T.sum()),
                       max(r.pilot_peak for r in runs), max(r.cg_peak for r in runs), pb, cb,
                       tuple(e for r in runs for e in r.exceedances), a_w, mtvv,
                       tuple(e for r in runs for e in r.gear_limits))


@dataclass(frozen=True, eq=False)
class RunwayResponse(Result):
    """The aircraft's response along a runway, run by run.

    Attributes
    ----------
    runs : tuple of RunResponse
        The constant-speed runs (by speed), then the take-off run if any.
    edges : ndarray
        Distance bins of the leading tyre (m).
    limit : float
        Pilot-station limit (m/s^2), 0.4 g.
    occupants : tuple of str
        Occupant names (the seats of ``a_w`` and MTVV).
    plant : str
        ``"linear"`` or ``"nonlinear"``.
    model_name : str
        The model's name.
    notes : tuple of str
        What the runs assume (pieces of a profile with gaps, no lift, ...).
    """

    runs: tuple
    edges: np.ndarray
    limit: float
    occupants: tuple
    plant: str
    model_name: str
    notes: tuple = ()

    def verdicts(self) -> list[str]:
        """``OUT OF MODEL`` and the runs that left the gear model (nonlinear plant), or nothing.

        Returns
        -------
        list of str
        """
        bad = [r for r in self.runs if r.gear_limits]
        if not bad:
            return []
        return ([f"OUT OF MODEL: {len(bad)} of {len(self.runs)} runs exceeded a gear limit; "
                 "their loads are not those of a real gear"]
                + [f"  {r.label}: {r.gear_limits[0]}" + (f" (and {len(r.gear_limits) - 1} more)"
                                                         if len(r.gear_limits) > 1 else "")
                   for r in bad])

    @property
    def taxi_runs(self) -> tuple:
        """The constant-speed runs."""
        return tuple(r for r in self.runs if r.kind == "taxi")

    @property
    def speeds(self) -> np.ndarray:
        """Speeds of the constant-speed runs (m/s)."""
        return np.array([r.speed for r in self.taxi_runs])

    def table(self) -> list[dict]:
        """One row per run.

        Returns
        -------
        list of dict
            ``run``, ``speed_m_s``, ``pilot_peak_g``, ``cg_peak_g``,
            ``within_limit``, ``exceedances``, ``first_exceedance_m``,
            ``gear_limits`` (gear limits exceeded) and ``a_w_<occupant>``,
            ``mtvv_<occupant>`` (m/s^2).
        """
        from ..model.gearlaws import G

        rows = []
        for r in self.runs:
            row = {"run": r.label, "speed_m_s": r.speed, "pilot_peak_g": r.pilot_peak / G,
                   "cg_peak_g": r.cg_peak / G, "within_limit": r.pilot_peak <= self.limit,
                   "exceedances": len(r.exceedances),
                   "first_exceedance_m": r.exceedances[0][0] if r.exceedances else None,
                   "gear_limits": len(r.gear_limits)}
            for o in self.occupants:
                row[f"a_w_{o}"] = r.a_w[o]
                row[f"mtvv_{o}"] = r.mtvv[o]
            rows.append(row)
        return rows

    def exceedance_table(self) -> list[dict]:
        """Every stretch where the pilot station is beyond the limit.

        Returns
        -------
        list of dict
            ``run``, ``start_m``, ``end_m`` (leading-tyre distance, m), ``peak_g``.
        """
        from ..model.gearlaws import G

        return [{"run": r.label, "start_m": a, "end_m": b, "peak_g": p / G}
                for r in self.runs for a, b, p in r.exceedances]

    def worst_sections(self, count: int = 10) -> list[dict]:
        """The distance bins with the largest pilot-station peak over the constant-speed runs.

        Parameters
        ----------
        count : int, optional
            Number of sections; default 10.

        Returns
        -------
        list of dict
            ``start_m``, ``end_m``, ``pilot_peak_g``, ``speed_m_s`` (of that
            peak), ``cg_peak_g``, ``beyond_limit``, largest first.
        """
        from ..model.gearlaws import G

        runs = self.taxi_runs or self.runs
        P = np.vstack([r.pilot_bins for r in runs])
        Cg = np.vstack([r.cg_bins for r in runs])
        worst = np.nanmax(np.where(np.isfinite(P), P, -np.inf), axis=0)
        order = [k for k in np.argsort(-worst) if np.isfinite(worst[k])][:count]
        rows = []
        for k in order:
            j = int(np.nanargmax(P[:, k]))
            rows.append({"start_m": float(self.edges[k]), "end_m": float(self.edges[k + 1]),
                         "pilot_peak_g": float(worst[k] / G), "speed_m_s": runs[j].speed,
                         "cg_peak_g": float(np.nanmax(Cg[:, k]) / G), "beyond_limit": bool(worst[k] > self.limit)})
        return rows

    def text(self) -> str:
        """The run table, readable.

        Returns
        -------
        str
        """
        from ..model.gearlaws import G

        head = f"{'run':<58}{'pilot g':>9}{'CG g':>8}{'>0.4 g':>8}"
        for o in self.occupants:
            head += f"{'a_w ' + o:>14}{'MTVV':>8}"
        rows = [f"Aircraft response along the runway ({self.plant} plant, model {self.model_name!r}); "
                f"pilot station against +-0.4 g = {self.limit:.3f} m/s^2", head]
        for r in self.runs:
            line = (f"{r.label:<58}{r.pilot_peak / G:>9.3f}{r.cg_peak / G:>8.3f}"
                    f"{len(r.exceedances):>8d}")
            for o in self.occupants:
                line += f"{r.a_w[o]:>14.3f}{r.mtvv[o]:>8.3f}"
            rows.append(line)
        rows += [f"note: {n}" for n in self.notes]
        rows += self.verdicts()
        return "\n".join(rows)


def runway_response_plot(result, *, ax=None, fig=None):
    """Map of the pilot-station peak (g) by distance (m) and speed (m/s), 0.4 g marked.

    Parameters
    ----------
    result : RunwayResponse
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw in (default: a new figure).
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One axes: the constant-speed runs as rows, coloured by the
        largest pilot-station acceleration in each distance bin: green
        below 0.4 g, red beyond (the colour scale turns at 0.4 g, marked
        on the colour bar).
    """
    from ..model.gearlaws import G
    from ..plotting import control_plot
    from ..results import plot_axes

    ax = plot_axes(ax, fig)
    runs = sorted(result.taxi_runs or result.runs, key=lambda r: r.speed)
    P = np.vstack([r.pilot_bins for r in runs]) / G
    v = np.array([r.speed for r in runs])
    if v.size > 1 and np.all(np.diff(v) > 0):
        dv = np.diff(v)
        vedges = np.r_[v[0] - dv[0] / 2, v[:-1] + dv / 2, v[-1] + dv[-1] / 2]
    else:
        vedges = np.array([v[0] - 1.0, v[0] + 1.0])
    from matplotlib.colors import TwoSlopeNorm

    lim = result.limit / G
    top = max(float(np.nanmax(P)) if np.isfinite(P).any() else 0.0, 1.05 * lim)
    mesh = ax.pcolormesh(result.edges, vedges, np.ma.masked_invalid(P), cmap="RdYlGn_r",
                         norm=TwoSlopeNorm(vmin=0.0, vcenter=lim, vmax=top), shading="flat")
    cbar = ax.figure.colorbar(mesh, ax=ax)
    cbar.set_label("pilot-station peak |a|, red beyond 0.4 g (g)")
    cbar.ax.axhline(lim, color="k", lw=1.5)
    ax.set_xlabel("leading-tyre distance (m)")
    ax.set_ylabel("speed (m/s)")
    ax.set_title(f"pilot station, {result.plant} plant", fontsize="medium")
    return control_plot([[mesh]], [[ax]], ax.figure)


def _zeroed(p):
    return p if p.height[0] == 0 else Profile(p.distance, p.height - p.height[0], p.name)


def _pieces(profile, track, tracks, min_length, notes):
    """The pieces run (Profiles, or (left, right) pairs), each starting at zero height; x0, x1 (m)."""
    if tracks not in (1, 2) or isinstance(tracks, bool):
        raise ValueError(f"tracks must be 1 or 2, got {tracks!r}")
    if isinstance(profile, Profile):
        if tracks == 2:
            raise ValueError("tracks=2 needs a (left, right) pair of Profiles or a measured profile "
                             "with two tracks")
        plain_track(track)
        return [_zeroed(profile)], profile.distance[0], profile.distance[-1]
    if isinstance(profile, (tuple, list)):
        if tracks != 2 or len(profile) != 2 or not all(isinstance(p, Profile) for p in profile):
            raise ValueError("a pair of profiles is (left, right) Profiles, with tracks=2")
        left, right = profile
        if left.distance.size != right.distance.size or not np.allclose(left.distance, right.distance):
            raise ValueError("the left and right profiles must share their distances")
        return [(_zeroed(left), _zeroed(right))], left.distance[0], left.distance[-1]
    x0, x1 = profile.distance[0], profile.distance[-1]
    if tracks == 1:
        pieces = [_zeroed(p) for p in profile.pieces(track, min_length)]
        kept = pieces
    else:
        if len(profile.tracks) < 2:
            raise ValueError(f"{profile.name}: tracks=2 needs two tracks, the profile has {len(profile.tracks)}")
        off = np.array(profile.offsets)
        li, ri = int(np.argmax(off)), int(np.argmin(off))
        if off[li] == off[ri]:
            raise ValueError(f"{profile.name}: tracks=2 needs the tracks' lateral offsets (left positive) "
                             "to tell left from right; give offsets=")
        both = np.isfinite(profile.elevation[li]) & np.isfinite(profile.elevation[ri])
        edges = np.flatnonzero(np.diff(np.r_[0, both.astype(np.int8), 0]))
        pieces = []
        for a, b in zip(edges[::2], edges[1::2]):
            if b - a >= 2 and profile.distance[b - 1] - profile.distance[a] >= min_length:
                d = profile.distance[a:b]
                pieces.append((_zeroed(Profile(d, profile.elevation[li, a:b], f"{profile.name} [left]")),
                               _zeroed(Profile(d, profile.elevation[ri, a:b], f"{profile.name} [right]"))))
        notes.append(f"two tracks: left {profile.tracks[li]!r} ({off[li]:+g} m), right "
                     f"{profile.tracks[ri]!r} ({off[ri]:+g} m)")
        kept = pieces
    if not kept:
        raise ValueError(f"{profile.name}: no piece of at least {min_length:g} m to run on")
    if len(kept) > 1 or profile.gaps:
        notes.append(f"profile with gaps: {len(kept)} piece(s) of at least {min_length:g} m run "
                     "separately, each from rest; gaps not filled")
    return kept, x0, x1


def runway_response(profile, model=None, speeds=None, *, rotation_speed=None, count: int = 20,
                    takeoff_acceleration=None, nonlinear: bool = False, executor=None,
                    bin_length: float = 10.0, dt: float = 1e-3, method: str = "etdrk4", track=0,
                    min_length: float = 50.0, tracks: int = 1) -> RunwayResponse:
    """The aircraft's response along a runway at constant speeds and on a take-off run.

    Parameters
    ----------
    profile : Profile, MeasuredProfile or (Profile, Profile)
        The runway (m). A measured profile with gaps is run piece by piece
        (pieces of at least ``min_length``), the aircraft at rest at each
        piece's start; nothing is filled in. Each piece is shifted by a
        constant to start at zero height, so that the aircraft starts at rest
        at its static equilibrium on the runway there (a profile's absolute
        level is not met as a step).
    model : Model, optional
        Any model with gears, a fuselage and occupants; default the paper's.
    speeds : sequence of float, optional
        Constant speeds (m/s). Default :func:`default_speeds` (``count``
        speeds from 10 m/s to ``rotation_speed``).
    rotation_speed : float, optional
        Rotation speed (m/s): the top of the default sweep and the lift-off
        speed of the take-off run. Not in a model file, so it is given here.
    count : int, optional
        Number of default speeds; default 20.
    takeoff_acceleration : float, optional
        Longitudinal acceleration (m/s^2) of a take-off run from rest to
        ``rotation_speed``; default no take-off run.
    nonlinear : bool, optional
        Use the nonlinear gear (:class:`aircraft_ss.nonlinear.GroundPlant`);
        default the linear plant.
    executor : concurrent.futures.Executor, optional
        Runs the speeds (``executor.map``), e.g. a process pool, as
        :func:`aircraft_ss.nonlinear.monte_carlo`; default serial.
    bin_length : float, optional
        Length of the distance bins of the maps and worst sections (m); default 10.
    dt : float, optional
        Step of the nonlinear runs (s); default 1 ms. The linear runs use
        :func:`aircraft_ss.excitation.taxi`'s grid.
    method : {"etdrk4", "rk4", "waveform"}, optional
        Integrator of the nonlinear runs.
    track : int or str, optional
        Track of a measured profile.
    min_length : float, optional
        Shortest piece of a profile with gaps that is run (m); default 50.
    tracks : {1, 2}, optional
        One track (``track``) under every tyre, or two: the left and right
        tracks of a measured profile (by their lateral offsets, left
        positive), or a ``(left, right)`` pair of Profiles, each tyre on its
        side's track and a tyre on the centre line on their mean
        (:meth:`aircraft_ss.excitation.RunwayGeometry.track_weights`): no
        centre line is measured, so the mean is the estimate used here, and
        the deprecation warning of ``tracks=2`` (meant for random runways,
        where ``tracks=3`` puts the nose on the surface's centre line) is
        not given.

    Returns
    -------
    RunwayResponse

    Raises
    ------
    ValueError
        Without ``speeds`` and ``rotation_speed``, for a bad speed, or a
        take-off acceleration without a rotation speed.

    Examples
    --------
    >>> from aircraft_ss.excitation import profiles as runway
    >>> bump = runway.one_minus_cosine(0.03, 6.0, 20.0, total_length=60.0)
    >>> r = runway_response(bump, speeds=[10.0, 30.0])
    >>> print([f"{x['pilot_peak_g']:.2f}" for x in r.table()])
    ['0.24', '2.00']
    """
    nonlinear = flag("nonlinear", nonlinear)
    from ..model.shipped import paper_model
    from ..nonlinear.groundrun import PILOT_LIMIT
    from ..nonlinear.integrators import METHODS

    dt = positive("dt", dt, "s")                          # checked whether or not the run is nonlinear
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}, got {method!r}")
    if number("min_length", min_length, "m") < 0:
        raise ValueError(f"min_length must be >= 0 m, got {min_length!r}")

    model = paper_model() if model is None else model
    if speeds is None:
        if rotation_speed is None:
            raise ValueError("give speeds, or rotation_speed for the default sweep (10 m/s to the "
                             "rotation speed): a model file holds no rotation speed")
        speeds = default_speeds(rotation_speed, count)
    speeds = [positive("speeds", v, "m/s") for v in np.atleast_1d(np.asarray(speeds, dtype=float))]
    if not speeds:
        raise ValueError("speeds must hold at least one speed (m/s)")
    if takeoff_acceleration is not None:
        accel = positive("takeoff_acceleration", takeoff_acceleration, "m/s^2")
        if rotation_speed is None:
            raise ValueError("takeoff_acceleration needs rotation_speed (the lift-off speed, m/s)")
        vr = positive("rotation_speed", rotation_speed, "m/s")
    bins = positive("bin_length", bin_length, "m")
    notes = []
    pieces, x0, x1 = _pieces(profile, track, tracks, min_length, notes)
    from ..excitation.inputs import runway_geometry

    wheelbase = runway_geometry(model).wheelbase
    names = response_outputs(model)
    reach = x1 - x0 + wheelbase
    if takeoff_acceleration is not None:
        reach = max(reach, vr ** 2 / (2 * accel))
    edges = np.arange(0.0, reach + bins, bins)

    tasks = []
    if nonlinear:
        from ..nonlinear.plant import GroundPlant

        plant = GroundPlant(model)
        fn = _nonlinear_taxi
        for v in speeds:
            tasks.append([(plant, p, v, dt, x0, edges, PILOT_LIMIT, method) for p in pieces])
        if takeoff_acceleration is not None:
            tasks.append([(plant, p, vr, accel, dt, x0, edges, PILOT_LIMIT, method) for p in pieces])
    else:
        sub, names = _linear_plant(model)
        for v in speeds:
            tasks.append([(model, sub, names, p, v, x0, edges, PILOT_LIMIT) for p in pieces])
        if takeoff_acceleration is not None:
            tasks.append([(model, sub, names, p, vr, accel, x0, edges, PILOT_LIMIT) for p in pieces])
            notes.append("linear take-off: no lift (the linear plant has no lift input)")
        fn = _linear_taxi
    flat = [(i, a) for i, group in enumerate(tasks) for a in group]
    nt = len(speeds)
    kinds = [fn if i < nt else (_nonlinear_takeoff if nonlinear else _linear_takeoff) for i, _ in flat]
    if executor is None:
        results = [_call(k, a) for k, (_, a) in zip(kinds, flat)]
    else:
        results = list(executor.map(_call, kinds, [a for _, a in flat]))
    grouped = [[r for (i, _), r in zip(flat, results) if i == g] for g in range(len(tasks))]
    runs = tuple(_merge(g) for g in grouped)
    if takeoff_acceleration is not None and vr ** 2 / (2 * accel) > x1 - x0:
        notes.append(f"the take-off run ({vr ** 2 / (2 * accel):.0f} m) is longer than the profile "
                     f"({x1 - x0:.0f} m): flat runway at the last height beyond its end")
    return RunwayResponse(runs, edges, PILOT_LIMIT, tuple(names["seats"]),
                          "nonlinear" if nonlinear else "linear", model.description.name, tuple(notes))


def _call(fn, args):
    import warnings

    with warnings.catch_warnings():
        # a measured pair of wheel paths has no centre line: the mean is this function's stated
        # choice for the nose tyre, not the deprecated stand-in for a random runway's centre line
        warnings.filterwarnings("ignore", message="tracks=2", category=DeprecationWarning)
        return fn(*args)
