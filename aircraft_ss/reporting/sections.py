"""The report's flexible-fuselage and nonlinear-gear sections (each a function of the report's writer)."""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np

from ..model.shipped import paper_model

if TYPE_CHECKING:
    from .report import _Writer


class SectionSkipped(Exception):
    """A report section that does not apply to the model; its message says why (the index lists it)."""


def _section_mass(w: _Writer) -> str:
    """Mass, centre of gravity and inertias (a weight-and-balance check of the model file)."""
    from ..model.massprops import mass_properties

    model = w.subject.model
    if not model.topology.structure_dofs:
        raise SectionSkipped("no fuselage role ([fuselage] bounce/pitch/roll or beam)")
    mp = mass_properties(model)
    w.text("mass.txt", mp.text() + "\n")
    return "\n".join(["## Mass, centre of gravity and inertias", "",
                       "From the model's rigid-body motions and its mass matrix "
                       "(`aircraft_ss.model.massprops`), every body counted; to check the file "
                       "against the aircraft's weight-and-balance sheet. Text: [mass.txt](mass.txt).",
                       "", "```", mp.text(), "```", ""])


def _section_flexible(w: _Writer) -> str:
    from ..comfort.cabin import cabin_comfort_map, stiffness_sweep
    from ..model.shipped import flexible_model

    if not w.subject.paper:
        if not w.subject.model.topology.has_beam:
            raise SectionSkipped("the model has no beam fuselage ([fuselage] beam = ...)")
        return _section_beam_model(w)
    model = flexible_model()
    modes = model.modes()
    rows = ["| mode | f (Hz) | name |", "|---|---|---|"]
    for j, (f, name) in enumerate(zip(modes.frequencies_hz, modes.names)):
        if f < 40.0:
            rows.append(f"| {j + 1} | {f:.2f} | {name} |")
    cabin = cabin_comfort_map(model, n_freq=2048)
    sweep = stiffness_sweep(2.0 ** np.arange(0, 6), model=model, n_freq=2048)
    w.figure("flexible_transmissibility.png", _flexible_transmissibility_figure(model))
    speeds = (5.0, 10.0, 20.0, 30.0)
    outs = tuple(o.seat + "_ddot" for o in model.topology.occupants)
    from ..comfort.randomrunway import two_track_rms

    table = ["| speed (m/s) | " + " | ".join(o.name for o in model.topology.occupants) + " |",
             "|---|" + "---|" * len(outs)]
    for V in speeds:
        r = two_track_rms(model, "C", V, outputs=outs, coherence="isotropic", n_freq=1024)
        table.append(f"| {V:g} | " + " | ".join(f"{r.weighted_rms[o]:.2f}" for o in outs) + " |")
    return "\n".join([
        "## Flexible fuselage and a cabin of occupants", "",
        f"`aircraft_ss/data/flexible.toml` ({model.n} DOF): the paper's aircraft with its fuselage "
        f"as {len(model.description.beams[0].stations) - 1} Euler-Bernoulli beam elements (mass, "
        "centre of gravity and pitch inertia of the paper's fuselage matched exactly; bending "
        "stiffness an assumption, see the file's notes), the pilot and three passengers on the "
        "pilot's seated-human model. Modes below 40 Hz:", "", *rows, "",
        "Seat `a_w` (ISO 2631-1 `Wk`, m/s^2) on an ISO 8608 class C runway at 10 m/s, the rigid "
        "counterpart (the beam's EI -> infinity limit) against the flexible fuselage; one track, "
        "and two tracks 2 l_l apart with the isotropic-surface coherence ("
        "\"The description of road surface roughness\", J. Sound Vib. 31, 1973):", "", cabin.markdown(), "",
        f"The pilot's `a_w` (one track) against the bending stiffness; it stays within "
        f"{sweep.tolerance:.0%} of the rigid fuselage's from about {sweep.required_factor:.1f} "
        "times the shipped EI:", "", sweep.markdown(), "",
        "Seat `a_w` (m/s^2) of the flexible model over taxi speed, class C, two isotropic "
        "tracks:", "", *table, "",
        "Pilot head, runway to head at 10 m/s (one track), rigid against flexible fuselage:", "",
        "![flexible transmissibility](flexible_transmissibility.png)", ""])


def _section_beam_model(w: _Writer) -> str:
    """The flexible-fuselage section on a user's beam model: its modes, seat a_w on two tracks."""
    from ..comfort.randomrunway import two_track_rms

    model = w.subject.model
    modes = model.modes()
    rows = ["| mode | f (Hz) | name |", "|---|---|---|"]
    for j, (f, name) in enumerate(zip(modes.frequencies_hz, modes.names)):
        if f < 40.0:
            rows.append(f"| {j + 1} | {f:.2f} | {name} |")
    w.figure("flexible_transmissibility.png", _beam_transmissibility_figure(model))
    outs = tuple(o.seat + "_ddot" for o in model.topology.occupants)
    table = []
    if outs and len(model.topology.gears) == 3:
        table = ["| speed (m/s) | " + " | ".join(o.name for o in model.topology.occupants) + " |",
                 "|---|" + "---|" * len(outs)]
        for V in (5.0, 10.0, 20.0, 30.0):
            r = two_track_rms(model, "C", V, outputs=outs, coherence="isotropic", n_freq=1024)
            table.append(f"| {V:g} | " + " | ".join(f"{r.weighted_rms[o]:.2f}" for o in outs) + " |")
        table = ["Seat `a_w` (ISO 2631-1 `Wk`, m/s^2) over taxi speed, class C, two isotropic "
                 "tracks:", "", *table, ""]
    beam = next(b for b in model.description.beams if b.name == model.topology.fuselage["beam"])
    return "\n".join([
        "## Flexible fuselage", "",
        f"The fuselage beam `{beam.name}` ({len(beam.stations) - 1} Euler-Bernoulli elements, "
        f"{model.n} DOF in all). Modes below 40 Hz:", "", *rows, "", *table,
        "Runway to each occupant's head at 10 m/s (one track):", "",
        "![flexible transmissibility](flexible_transmissibility.png)", ""])


def _beam_transmissibility_figure(model):
    import matplotlib.pyplot as plt

    from ..analysis.transmissibility import runway_to_head

    omega = 2 * np.pi * np.geomspace(0.5, 40.0, 400)
    fig, ax = plt.subplots(figsize=(8, 4))
    for occ in model.topology.occupants:
        T = runway_to_head(model, 10.0, omega, occupant=occ.name)
        ax.loglog(omega / (2 * np.pi), np.abs(np.asarray(T.response.complex)).ravel(), label=occ.title)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("|head acceleration / runway height| (1/s^2)")
    ax.grid(True, which="both")
    if model.topology.occupants:
        ax.legend()
    return fig


def _section_nonlinear(w: _Writer) -> str:
    """Landings at 1, 2 and 3 m/s on the nonlinear gear, and where the linear model stops being valid."""
    import matplotlib.pyplot as plt

    from ..model.gearlaws import G
    from ..nonlinear.groundrun import PILOT_LIMIT
    from ..nonlinear.plant import GroundPlant
    from ..nonlinear.scenarios import landing_run
    from ..nonlinear.validity import compare_bumps, compare_landings

    model = w.subject.model
    if not model.topology.gears:
        raise SectionSkipped("no gear role (a tyre link and a strut, [gears.<name>])")
    if not model.topology.occupants:
        raise SectionSkipped("no occupant role: the landings report the pilot station")
    plant = GroundPlant(model)
    dt = 1e-3   # ETDRK4: the linear plant stepped exactly; peaks within 1e-3 of a 0.25 ms run
    runs = [landing_run(plant, vs, duration=0.6, dt=dt) for vs in (1.0, 2.0, 3.0)]
    gears = runs[0].gears
    head = ("| sink rate (m/s) | " + " | ".join(f"{g} strut (kN)" for g in gears)
            + " | load factor (-) | " + " | ".join(f"{g} stroke / margin (m)" for g in gears)
            + " | pilot peak (g) | within 0.4 g |")
    rows = [head, "|---" * (4 + 2 * len(gears)) + "|"]
    for vs, run in zip((1, 2, 3), runs):
        rows.append(
            f"| {vs} | " + " | ".join(f"{f / 1e3:.1f}" for f in run.peak_strut_load)
            + f" | {run.load_factor:.2f} | "
            + " | ".join(f"{run.stroke[i].max():.3f} / {run.bottom_margin[i]:.3f}" for i in range(len(gears)))
            + f" | {run.pilot_peak / G:.2f} | {'no' if run.pilot_exceeds else 'yes'} |")
    bumps = compare_bumps(plant, [0.005, 0.01, 0.02, 0.05, 0.1], dt=dt)
    sinks = compare_landings(plant, [0.5, 1.0, 2.0, 3.0], duration=0.6, dt=dt)

    def limit(c, unit):
        bad = c.difference > c.tolerance
        if not bad.any():
            return f"they stay within {100 * c.tolerance:g} % up to {c.amplitude.max():g} {unit}"
        what = ("peak dynamic strut load", "peak pilot-station acceleration")
        parts = [f"{a:g} {unit} (" + " and ".join(f"{what[k]} {100 * c.difference[i, k]:.0f} %"
                                                   for k in range(2) if bad[i, k]) + ")"
                 for i, a in enumerate(c.amplitude) if bad[i].any()]
        return (f"they part by more than {100 * c.tolerance:g} % at " + ", ".join(parts)
                + f", and agree within it at the others of {', '.join(f'{a:g}' for a in c.amplitude)} {unit}")

    active = _nonlinear_active(plant) if model.actuators else {
        "caption": "No gear actuator (no `actuator` on a strut link): no active gear on the nonlinear plant.",
        "rows": []}
    w.text("nonlinear_gear.md", "\n".join([
        "# Nonlinear gear: landings and the limits of the linear model", "",
        "Landings (lift equal to weight, gear extended, tyres unloaded at touchdown):", "", *rows, "",
        "Taxi at 20 m/s over a 5 m 1-cosine bump, nonlinear against linear:", "",
        "```", bumps.text(), "```", "",
        "Landings, nonlinear against the linear `landing_impact`:", "",
        "```", sinks.text(), "```", "",
        active["caption"], "", *active["rows"], "",
        "The integrators' speed is in the report's Speed section (`benchmarks/run.py`).", ""]))
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    bumps.plot(ax=axes[0])
    axes[0].set_title("1-cosine bump at 20 m/s", fontsize="medium")
    sinks.plot(ax=axes[1])
    axes[1].set_title("landing", fontsize="medium")
    runs[-1].plot(ax=axes[2])
    fig.tight_layout()
    w.figure("nonlinear_gear.png", fig)
    return "\n".join([
        "## Nonlinear gear: landings and the limits of the linear model", "",
        "`aircraft_ss.nonlinear.GroundPlant`: oleo-pneumatic struts (NACA Report 1154: polytropic gas "
        "spring, orifice damping in v|v|, seal friction, stops), calibrated so that their small-signal "
        "stiffness and damping at the static load are the paper's, and tyres that lift off. "
        f"ETDRK4 at {dt * 1e3:g} ms (the linear plant stepped exactly), numpy or numba engine. "
        "Landings at 1-3 m/s "
        "(lift equal to weight; strokes with their margin to the bottoming stop; pilot station "
        f"against the +-0.4 g ({PILOT_LIMIT:.2f} m/s^2) rough-runway criterion):", "", *rows, "",
        f"Linear against nonlinear (peak dynamic strut load and pilot-station acceleration): over a "
        f"5 m 1-cosine bump at 20 m/s {limit(bumps, 'm')}; in landings {limit(sinks, 'm/s')}. "
        "Tables: [nonlinear_gear.md](nonlinear_gear.md).", "",
        active["caption"], "", *active["rows"], "",
        "The integrators' speed against `solve_ivp`: the Speed section.", "",
        "![nonlinear gear](nonlinear_gear.png)", ""])


def _nonlinear_active(plant) -> dict:
    """Skyhook, LQR and LQG closed around the nonlinear plant with actuator limits, as Markdown rows."""
    from .. import active
    from ..excitation import profiles as runway
    from ..nonlinear.closedloop import ActuatorLimits, compare_nonlinear

    model = plant.model
    speed, duration, seed, limits = 10.0, 6.0, 8608, ActuatorLimits()
    rough = runway.iso8608("C", speed * duration + 40.0, seed=seed)
    from ..exceptions import ModelError

    designs, failed = [], []
    for label, make in (("skyhook", active.skyhook_design), ("LQR", active.lqr_design),
                        ("LQG", active.lqg_design)):
        try:
            designs.append(make(model))
        except (ValueError, ModelError) as exc:   # a design that cannot be built on this model
            failed.append(f"{label}: {' '.join(str(exc).split())}")
    if not designs:
        return {"caption": "No active design could be built on this model: " + "; ".join(failed) + ".",
                "rows": []}
    from ..nonlinear.closedloop import lagged_loop_growth

    lagged = {d.name: lagged_loop_growth(d, limits.lag) for d in designs}
    unstable = [f"{k} (largest real part {v:.3g} 1/s)" for k, v in lagged.items() if v >= 0]
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*unstable with the", category=UserWarning)
        cmp = compare_nonlinear(plant, designs, rough, speed, duration, limits=limits)   # the fastest installed
    methods = sorted({r.run.method for r in cmp.runs})
    rows = ["| design | seat a_w nonlinear (m/s^2) | reduction | linear prediction (m/s^2) | reduction "
            "| peak force (kN) | saturated (share of time) |", "|---|---:|---:|---:|---:|---:|---:|"]
    for r in cmp.table():
        if r["design"] == "passive":
            rows.append(f"| passive | {r['a_w_nonlinear']:.3f} | | {r['a_w_linear']:.3f} | | | |")
            continue
        red_n = 1 - r["a_w_nonlinear"] / cmp.passive_nonlinear
        red_l = 1 - r["a_w_linear"] / cmp.passive_linear
        sat = f"{r['saturated']:.1%} (saturates)" if r["saturated"] > 0 else "0"
        rows.append(f"| {r['design']} | {r['a_w_nonlinear']:.3f} | {red_n:.0%} | {r['a_w_linear']:.3f} "
                    f"| {red_l:.0%} | {r['peak_force'] / 1e3:.1f} | {sat} |")
    knows = [d.name for d in designs if d.actuator is not None]
    knows = (f"{', '.join(knows)} designed with it, the others for an ideal force source" if knows
             else "none, every design is for an ideal force source")
    caption = (f"Active gear on the nonlinear plant (`aircraft_ss.nonlinear.compare_nonlinear`): ISO 8608 class C at "
               f"{speed:g} m/s, {duration:g} s, seed {seed}, actuators saturating at "
               f"{limits.force / 1e3:g} kN with a {limits.lag * 1e3:g} ms lag; the linear prediction is the "
               f"linear closed loop without limits (with the design's actuator: {knows}); integrated by "
               f"{', '.join(methods)} at 1 ms. Seat `a_w` after 2 s settling"
               + (f" (not built on this model: {'; '.join(failed)})" if failed else "")
               + (f". UNSTABLE with the actuator lag (the designs assume another actuator; their "
                  f"nonlinear figures are bounded by the saturation, not predictions): "
                  f"{', '.join(unstable)}" if unstable else "") + ":")
    return {"caption": caption, "rows": rows}


def _flexible_transmissibility_figure(model):
    import matplotlib.pyplot as plt

    from ..analysis.transmissibility import runway_to_head
    from ..model.shipped import flexible_model

    omega = 2 * np.pi * np.geomspace(0.5, 40.0, 400)
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, m in (("rigid fuselage (paper)", paper_model()),
                     ("flexible fuselage, pilot only", flexible_model(occupants=["pilot"])),
                     ("flexible fuselage, pilot and cabin", model)):
        T = runway_to_head(m, 10.0, omega)
        ax.loglog(omega / (2 * np.pi), np.abs(np.asarray(T.response.complex)).ravel(), label=label)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("|head acceleration / runway height| (1/s^2)")
    ax.grid(True, which="both")
    ax.legend()
    return fig


def _section_speed(w: _Writer) -> str:
    """The recorded benchmark run: how fast the methods of this report are, against their counterparts."""
    from .speed import recorded_benchmarks, speed_table

    results = recorded_benchmarks()
    if results is None:
        raise SectionSkipped("no recorded benchmark run in this installation "
                             "(aircraft_ss/data/benchmarks.json; `python benchmarks/run.py` writes it)")
    return "\n".join([
        "## Speed", "",
        "Not timed by this report (a report's run is no benchmark): the table is the recorded run of "
        "`python benchmarks/run.py`, shipped with the package. Rerun that script in a source checkout "
        "to measure this machine.", "", speed_table(results), ""])
