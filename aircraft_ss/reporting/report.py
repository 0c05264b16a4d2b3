"""The paper-reproduction report: ``aircraft-ss report --out DIR``.

Writes the Table 2 comparison (Markdown and CSV), Figs. 5-9 as PNG, a pole map
and the damped-modes table of the damped plant, the pilot-head
transmissibility, the ride-comfort section (ISO 2631-1 on ISO 8608 runways),
the passive-versus-active gear comparison, the errata, the flexible fuselage
with its cabin (modes by name, seat ``a_w`` per occupant rigid against
flexible, a bending-stiffness sweep, runway-to-head transmissibility), the
nonlinear gear (landings at 1-3 m/s, the bump heights and sink rates where
the linear model stops being valid), and an ``index.md`` that ties them
together. Given another model (``write_report(out, model=...)``,
``aircraft-ss report --model FILE``) it writes the same analyses for that
model, from its roles: per occupant where it has several, without the
comparisons with the paper. The report never deletes a file, and never
overwrites one it did not write: it keeps a manifest
(``.aircraft_ss_report.json``) of what it wrote, and refuses a non-empty
directory without one unless ``force=True``, even then leaving every
foreign file untouched.

Safety of the writes:

* every name the report writes is checked before the first write: a symlink
  (dangling or not), a directory, or a file not recorded in a manifest of
  ours stops the run before anything is written;
* the output directory must be a real directory: a symlink as its last path
  component is refused (the parents may be links); the files are written
  relative to a descriptor of it opened without following links;
* each file is written to a temporary name in the directory and renamed
  onto its name (:mod:`aircraft_ss.reporting._safe_io`), never through a link;
* the manifest is written first and rewritten before each new file, with
  ``"complete": false`` until the run ends, so a run killed by SIGKILL or
  SIGTERM part-way leaves only recorded files (and at most one hidden
  ``.<name>.<pid>.tmp``): a rerun, with or without ``force``, replaces them.
"""

from __future__ import annotations

import csv
import io
import json
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .._checks import flag
from .._version import __version__
from ..exceptions import ModelError
from ..model.core import Model
from ..model.shipped import paper_model, paper_results
from ..model.variants import make_variant
from ._safe_io import DirectoryHandle, UnsafeWriteError, check_directory
from .sections import SectionSkipped, _section_flexible, _section_mass, _section_nonlinear, _section_speed

__all__ = ["write_report", "ReportError", "MANIFEST", "comfort_summary_markdown"]

MANIFEST = ".aircraft_ss_report.json"


class ReportError(ValueError):
    """The output directory cannot take the report."""


def report_files(model: Model | None = None) -> tuple[str, ...]:
    """Every file the report writes (besides the manifest), checked before the first write.

    Parameters
    ----------
    model : Model, optional
        The model of :func:`write_report`; default the paper model.

    Returns
    -------
    tuple of str
        File names relative to the output directory.

    Examples
    --------
    >>> report_files()[:4]
    ('table2.csv', 'table2.md', 'mass.txt', 'fig5_nose_tyre.png')
    """
    subject = _Subject(model)
    paper = subject.paper
    topo = subject.model.topology
    names = ["table2.csv", "table2.md"] if paper else ["frequencies.csv", "frequencies.md"]
    if topo.structure_dofs:
        names.append("mass.txt")
    if subject.model.topology.gears:
        names += [name for name, _, _ in _figures(subject.model, paper)]
    names += ["fig9_mode_shapes.png", "damped_modes.md", "poles.png", "transmissibility.png",
              "runway_to_head_poles.png", "comfort_speed_sweep.png", "comfort_iso2631.png"]
    if subject.model.actuators:
        names += ["active_bode.png", "active_comparison.txt"]
    if paper:
        names += ["errata.md", "flexible_transmissibility.png", "nonlinear_gear.md", "nonlinear_gear.png"]
    else:
        if topo.has_beam:
            names.append("flexible_transmissibility.png")
        if topo.gears and topo.occupants:
            names += ["nonlinear_gear.md", "nonlinear_gear.png"]
    return (*names, "index.md")


class _Writer:
    """Writes files into the report directory, never over a foreign file.

    The manifest is written before any other file and rewritten, listing the
    next file, before each one is written (``"complete": false`` until the
    end), so that whatever a killed run leaves behind is recorded as the
    report's own and a rerun may replace it. Every file goes through
    :mod:`aircraft_ss.reporting._safe_io` (temporary name and rename, no symlinks).
    """

    def __init__(self, out: Path, force: bool, planned=()):
        self.out = out
        self.subject: _Subject | None = None   # the model the sections report on (write_report)
        self.dt: float | None = None           # the step of the linear time runs (None: 2 ms)
        self.band = "auto"                     # the modes they keep (excitation.ride_band_plant)
        self.written: list[str] = []
        self.previous: set[str] = set()
        try:
            check_directory(out, create=True)
            self.dir = DirectoryHandle(out)
        except UnsafeWriteError as exc:
            raise ReportError(str(exc)) from None
        try:
            self._check(force, planned)
            self.files = set(self.previous)
            self._manifest(complete=False)
        except BaseException:
            self.dir.close()
            raise

    def _check(self, force: bool, planned) -> None:
        kind = self.dir.kind(MANIFEST)
        manifest = self.out / MANIFEST
        if kind == "symlink":
            raise ReportError(f"{manifest} is a symlink; not following it, not touching {self.out}")
        if kind == "other":
            raise ReportError(f"{manifest} is not a report manifest; not touching {self.out}")
        if kind == "file":
            try:
                data = json.loads(self.dir.read_text(MANIFEST))
                files = data["files"]
                if (not str(data.get("generator", "")).startswith("aircraft_ss")
                        or not all(isinstance(f, str) for f in files)):
                    raise TypeError
                self.previous = set(files)
            except (ValueError, KeyError, TypeError, AttributeError, OSError):
                raise ReportError(f"{manifest} is not a report manifest; not touching {self.out}") from None
        elif any(os.scandir(self.dir.fd)) and not force:
            raise ReportError(
                f"{self.out} is not empty and holds no earlier report; choose another directory "
                f"or pass --force (files already there are never overwritten)")
        for name in planned:
            self._check_name(name)

    def _check_name(self, name: str) -> None:
        path = self.out / name
        kind = self.dir.kind(name)
        if kind == "symlink":
            raise ReportError(f"{path} is a symlink; not writing through it (remove it first)")
        if kind == "other":
            raise ReportError(f"{path} exists and is not a regular file; not overwriting it")
        if kind == "file" and name not in self.previous:
            raise ReportError(f"{path} exists and was not written by a report; not overwriting it")

    def _manifest(self, complete: bool) -> None:
        text = json.dumps({"generator": f"aircraft_ss {__version__}", "complete": complete,
                           "files": sorted(self.files)}, indent=1)
        try:
            self.dir.write(MANIFEST, text.encode("utf-8"), overwrite=True)
        except UnsafeWriteError as exc:
            raise ReportError(str(exc)) from None

    def _write(self, name: str, data: bytes) -> None:
        self._check_name(name)
        if name not in self.files:
            self.files.add(name)
            self._manifest(complete=False)     # recorded before it exists
        try:
            self.dir.write(name, data, overwrite=True)
        except UnsafeWriteError as exc:
            raise ReportError(str(exc)) from None
        self.written.append(name)

    def text(self, name: str, text: str) -> str:
        self._write(name, text.encode("utf-8"))
        return name

    def figure(self, name: str, fig) -> str:
        import matplotlib.pyplot as plt

        buf = io.BytesIO()
        fig.savefig(buf, dpi=110, format=Path(name).suffix[1:])
        plt.close(fig)
        self._write(name, buf.getvalue())
        return name

    def close(self, complete: bool = True) -> None:
        complete = flag("complete", complete)
        try:
            self._manifest(complete=complete)
        finally:
            self.dir.close()


class _Subject:
    """The model a report is about: its variants, and whether it is the paper's."""

    def __init__(self, model: Model | None):
        self.paper = model is None
        self.model = paper_model() if model is None else model

    def variant(self, name: str) -> Model:
        if self.paper:
            return paper_model(name)
        return Model(make_variant(self.model.description, name), name)


# ---------------------------------------------------------------------------
# sections: each writes its files and returns its Markdown


def _section_table2(w: _Writer) -> str:
    subject = w.subject
    model = subject.model
    if not subject.paper:
        return _section_frequencies(w, model)
    table2 = paper_results()["table2"]["frequencies_hz"]
    rows = model.modes().table(table2)
    buf = io.StringIO()
    fields = ["mode", "frequency_hz", "paper_hz", "difference_hz", "omega_rad_s",
              "dominant_dof", "energy_share"]
    writer = csv.DictWriter(buf, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    w.text("table2.csv", buf.getvalue())
    md = ["| mode | this model (Hz) | Table 2 (Hz) | difference (Hz) | dominant DOF |",
          "|---:|---:|---:|---:|---|"]
    for r in rows:
        md.append(f"| {r['mode']} | {r['frequency_hz']:.3f} | {r['paper_hz']:.2f} | "
                  f"{r['difference_hz']:+.4f} | {r['dominant_dof']} ({r['dominant_label']}) |")
    w.text("table2.md", "\n".join(md) + "\n")
    worst = max(abs(r["difference_hz"]) for r in rows)
    return "\n".join([
        "## Natural frequencies (Table 2)", "",
        f"The 11-DOF model assembled from `aircraft_ss/data/paper.toml` against the paper's "
        f"Table 2; largest difference {worst:.4f} Hz. "
        "Files: [table2.md](table2.md), [table2.csv](table2.csv).", "", *md, ""])


def _section_frequencies(w: _Writer, model: Model) -> str:
    rows = model.modes().table()
    buf = io.StringIO()
    fields = ["mode", "frequency_hz", "omega_rad_s", "dominant_dof", "energy_share"]
    writer = csv.DictWriter(buf, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    w.text("frequencies.csv", buf.getvalue())
    md = ["| mode | frequency (Hz) | dominant DOF |", "|---:|---:|---|"]
    for r in rows:
        md.append(f"| {r['mode']} | {r['frequency_hz']:.3f} | {r['dominant_dof']} ({r['dominant_label']}) |")
    w.text("frequencies.md", "\n".join(md) + "\n")
    return "\n".join([
        "## Natural frequencies", "",
        f"The {model.n}-DOF model, undamped. "
        "Files: [frequencies.md](frequencies.md), [frequencies.csv](frequencies.csv).", "", *md, ""])


def _figures(model: Model, paper: bool):
    """(file, output, figure number) of the free-vibration figures, from the roles:
    the first gear's tyre, the fuselage bounce and pitch, each occupant's head."""
    import re

    topo = model.topology
    bodies = {b.name: b for b in model.description.bodies}
    rows = [(topo.gears[0].tyre, "")] if topo.gears else []
    rows += [(topo.fuselage[r], "") for r in ("bounce", "pitch") if topo.fuselage.get(r)]
    rows += [(occ.head, occ.name) for occ in topo.occupants]
    out = []
    for num, (dof, who) in enumerate(rows, start=5):
        words = bodies[dof].label or dof
        if who and who not in words:
            words = f"{who} {words}"
        name = re.sub(r"[^0-9A-Za-z]+", "_", words).strip("_")
        out.append((f"fig{num}_{name}.png" if paper else f"free_vibration_{name}.png", dof, num))
    return out


def _amount(value: float, unit: str) -> str:
    from ..plotting import display_scale

    factor, shown = display_scale([value], unit)
    return f"{value * factor:.3g} {shown}"


def _section_free_vibration(w: _Writer) -> str:
    from ..analysis.freevibration import free_vibration_study

    subject = w.subject

    model = subject.model
    spec = paper_results()["free_vibration"]
    if not model.topology.gears:
        raise SectionSkipped("no gear role: the free vibration starts from a tyre displacement")
    tyre = model.topology.gears[0].tyre
    amps = tuple(spec["initial_nose_tyre_displacement_m"])
    study = free_vibration_study(model, tyre, amps, duration=spec["duration_s"])
    nstates = 2 * model.n
    lines = ["## Free vibration (Figs. 5-8)" if subject.paper else "## Free vibration", "",
             ("Initial nose-tyre displacement of 1 mm and 2 mm, 2 s, from "
              f"`control.initial_response` of the {nstates}-state plant: undamped as in the paper "
              "(left) and with Table 1's damping (right).") if subject.paper else
             (f"Initial displacement of 1 mm and 2 mm of the {model.topology.gears[0].title} "
              f"tyre `{tyre}`, 2 s, from `control.initial_response` of the {nstates}-state "
              "plant: undamped (left) and damped (right).") +
             " Each panel is in a unit chosen from its data, and has its own scale where the "
             "two peaks differ by more than 10x.", "",
             "| output | peak, 1 mm, undamped | peak, 2 mm, undamped | peak, 1 mm, damped |",
             "|---|---:|---:|---:|"]
    figures = []
    for name, out, num in _figures(model, subject.paper):
        title = (f"Fig. {num}: free vibration, {study.words[out]}" if subject.paper
                 else f"free vibration, {study.words[out]}")
        cplt = study.plot(out, title=title)
        w.figure(name, cplt.figure)
        unit = study.units[out]
        peaks = [study.peak(out, a, d) for a, d in ((amps[0], False), (amps[-1], False),
                                                     (amps[0], True))]
        lines.append(f"| {study.words[out]} | " + " | ".join(_amount(v, unit) for v in peaks) + " |")
        figures.append(f"![Fig. {num}]({name})" if subject.paper else f"![{out}]({name})")
    lines[3:3] = [*figures, ""]
    if not subject.paper:
        return "\n".join([*lines, ""])
    yf = study.peak(model.topology.fuselage["bounce"], amps[0], False)
    yh = study.peak(model.topology.occupant().head, amps[0], False)
    lines += ["", f"The paper states the fuselage amplitude is of order 1e-7 m and the nose tyre "
              f"and head of order 1e-3 m. This model gives {_amount(yf, 'm')} ({yf:.2g} m) for the "
              f"fuselage and {_amount(yh, 'm')} for the head after a 1 mm nose-tyre displacement "
              f"(the nose tyre itself starts at 1 mm): see docs/errata.md. Amplitudes scale "
              f"exactly with the initial displacement, as the paper observes.", ""]
    return "\n".join(lines)


def _section_modes(w: _Writer) -> str:
    subject = w.subject
    import matplotlib.pyplot as plt

    from ..plotting import lever_arms

    model = subject.model
    full = model.modes()
    vert = subject.variant("vertical").modes()
    arms = lever_arms(model)
    fig, axes = plt.subplots(2, 1, figsize=(10, 7.5), layout="constrained")
    full.plot(modes=[1, 2, 3], ax=axes[0], lever_arms=arms)
    axes[0].set_title(f"full {model.n}-DOF model, modes 1-3 on all DOFs (pitch and roll as the "
                      "vertical motion they give at their farthest attachment point)",
                      fontsize="medium")
    vert.plot(modes=[1, 2, 3], ax=axes[1])
    axes[1].set_title(f"{len(vert.dofs)}-DOF model with pitch and roll held at zero",
                      fontsize="medium")
    fig.suptitle("Fig. 9: mode shapes" if subject.paper else "mode shapes")
    w.figure("fig9_mode_shapes.png", fig)
    said = ", ".join(f"{d} times {a:.3g} m ({where})" for d, (a, where) in arms.items())
    if not subject.paper:
        return "\n".join([
            "## Mode shapes", "",
            "The first three modes of the full model on all its DOFs"
            + (f" (rotations drawn as vertical motions: {said})" if said else "")
            + ", and of the model with pitch and roll held at zero (first mode at "
            f"{vert.frequencies_hz[0]:.2f} Hz).", "",
            "![mode shapes](fig9_mode_shapes.png)", ""])
    return "\n".join([
        "## Mode shapes (Fig. 9)", "",
        "The paper's text for Fig. 9 (mode 1: main tyres in opposition, the rest still; "
        "modes 2 and 3: all nine masses in phase) is what the full 11-DOF model's first "
        "three modes look like on its nine vertical DOFs: mode 1 is the roll mode, drawn here "
        f"with its dominant coordinate. Rotations are drawn as vertical motions: {said}. The "
        "9-DOF model with pitch and roll held at zero has no such mode: its first mode "
        f"is the bounce mode at {vert.frequencies_hz[0]:.2f} Hz. Both are drawn.", "",
        "![Fig. 9](fig9_mode_shapes.png)", ""])


def _section_poles(w: _Writer) -> str:
    from ..analysis.freevibration import damped_modes

    subject = w.subject
    model = subject.model
    nstates = 2 * model.n
    dm = damped_modes(model)
    w.text("damped_modes.md", dm.markdown() + "\n")
    cplt = dm.plot(title=f"Poles of the damped {nstates}-state plant, each pair labelled by its "
                         "dominant DOF\n(zoom on the 0.1-40 Hz modes)")
    w.figure("poles.png", cplt.figure)
    over = [r for r in dm.rows() if not r["oscillatory"]]
    said = (f"With Table 1's damping, {len(over)} of the {nstates} poles are real: the heavy "
            "landing-gear damping (143 and 625 N*s/mm) leaves those motions overdamped, and "
            "the tyre masses on their dampers relax as first-order motions. Table: "
            "[damped_modes.md](damped_modes.md).") if subject.paper else (
            f"{len(over)} of the {nstates} poles are real (overdamped or first-order "
            "motions). Table: [damped_modes.md](damped_modes.md).")
    return "\n".join([
        "## Damped plant: poles and damping ratios", "",
        said + " The map shows the poles of the 0.1-40 Hz band (the fast poles beyond it are "
        "counted in its legend; `damped_modes(model).plot(full=True)` draws them), the slow "
        "modes enlarged in the inset.", "",
        "![poles](poles.png)", "", dm.markdown(), ""])


def _section_transmissibility(w: _Writer) -> str:
    subject = w.subject
    import matplotlib.pyplot as plt

    from ..analysis.transmissibility import floor_to_head, runway_to_head, seat_to_head

    model = subject.model
    pilot = subject.variant("pilot")
    speed = 10.0
    occupants = [o.name for o in model.topology.occupants]
    ratios, labels = [], []
    for name in occupants:
        who = f"{name}: " if len(occupants) > 1 else ""
        ratios += [seat_to_head(model, occupant=name), floor_to_head(model, occupant=name),
                   floor_to_head(pilot, occupant=name)]
        labels += [f"{who}seat to head (full model)", f"{who}floor to head (full model)",
                   f"{who}floor to head ({'pilot' if subject.paper else 'occupant'} on a moving floor)"]
    runways = [runway_to_head(model, speed, occupant=name) for name in occupants]
    runway = runways[0]
    runway_labels = [(f"{name}: " if len(occupants) > 1 else "") + r.label
                     for name, r in zip(occupants, runways)]
    fig = plt.figure(figsize=(12, 6.5), layout="constrained")
    left, right = fig.subfigures(1, 2)
    ratios[0].plot(left, others=ratios[1:], labels=labels,
                   title="acceleration ratios (the two floor-to-head curves coincide)")
    runway.plot(right, others=runways[1:], labels=runway_labels, title=runway.label)
    fig.suptitle(("Pilot" if subject.paper else "Occupant") + "-head transmissibility (damped plant)")
    w.figure("transmissibility.png", fig)
    w.figure("runway_to_head_poles.png", runway.pole_zero_plot().figure)
    rows = ["| transmissibility | peak | peak frequency (Hz) | peak gain | gain unit |",
            "|---|---|---:|---:|---|"]
    ordinal = ["largest", "2nd largest", "3rd largest"]
    for tr, label in zip([*ratios, *runways], [*labels, *runway_labels]):
        unit = tr.units.replace("^2", "²")
        # the wheelbase delay ripples the runway curve: its three largest peaks
        top = sorted(tr.peaks, key=lambda p: -p.gain)[:3]
        for pk in sorted(top, key=lambda p: p.frequency_hz):
            rank = ordinal[top.index(pk)]
            rows.append(f"| {label} | {rank} | {pk.frequency_hz:.2f} | {pk.gain:.3g} | {unit} |")
    return "\n".join([
        "## Pilot-head transmissibility" if subject.paper else "## Occupant-head transmissibility", "",
        "Head acceleration over seat acceleration, over floor acceleration at the seat mount "
        "(full model, and the pilot alone on a moving floor), and over runway height for a "
        f"runway met by the nose tyre and, after the wheelbase delay, by the main tyres at "
        f"{speed:g} m/s (exact delay; gain in (m/s²)/m). Damped plant." if subject.paper else
        "Head acceleration of each occupant over its seat acceleration, over the floor "
        "acceleration at its seat mount (full model, and the occupants alone on moving floors), "
        f"and over runway height for a runway met by every tyre in turn at {speed:g} m/s "
        "(exact wheelbase delay; gain in (m/s²)/m). Damped plant.",
        " Phases of one panel share one branch, so curves never differ by 360 degrees.", "",
        "![transmissibility](transmissibility.png)", "", *rows, "",
        "Poles and zeros of the runway-to-head channel (Pade delay of order 6, its poles and "
        "the zeros tied to it in their own markers; numerically infinite zeros dropped):", "",
        "![runway-to-head poles and zeros](runway_to_head_poles.png)", ""])


def _section_comfort(w: _Writer) -> str:
    import matplotlib.pyplot as plt

    from ..comfort import iso2631 as comfort
    from ..comfort.speeds import speed_sweep_figure
    from ..excitation import profiles as runway
    from ..excitation.inputs import taxi

    subject = w.subject
    model = subject.model
    if not model.topology.occupants:
        raise SectionSkipped("no occupant role: comfort is the seat's ([occupants.<name>])")
    if not model.topology.gears:
        raise SectionSkipped("no gear role: comfort is from the runway under the tyres")
    w.figure("comfort_speed_sweep.png", speed_sweep_figure(model, speeds=np.linspace(2.0, 40.0, 12)))
    speed, duration = 10.0, 60.0
    dt = w.dt or 2e-3
    profile = runway.iso8608("C", speed * (duration + 10.0), seed=3, spacing=0.02)
    run = taxi(model, profile, speed, t=np.arange(0.0, duration, dt), band=w.band)
    seat_name = f"{model.topology.occupant().seat}_ddot"
    seat = run.outputs[run.output_labels.index(seat_name)]
    red = run.reduction
    stepped = (f"Stepped at {dt * 1e3:g} ms by the exact modal first-order hold; "
               + ("every mode kept." if red is None else
                  f"{red.text()}; on the seat acceleration {red.error_of([seat_name]):.2g}."))
    ev = comfort.evaluate(run.time, seat, "Wk", settle=5.0)
    fig, axes = plt.subplots(2, 1, figsize=(9, 8.5), layout="constrained")
    ev.plot(ax=axes[0])
    ev.plot_spectrum(ax=axes[1])
    fig.suptitle(f"Seat acceleration on a simulated ISO 8608 class C runway at {speed:g} m/s "
                 f"({duration:g} s)")
    w.figure("comfort_iso2631.png", fig)
    return "\n".join([
        comfort_summary_markdown(model, "C", speed), "",
        "Seat `a_w` (ISO 2631-1 `Wk`) against taxi speed for ISO 8608 classes A-E, from the "
        "runway spectra through the exact delayed runway response, over the Annex C comfort "
        "bands:", "", "![comfort speed sweep](comfort_speed_sweep.png)", "",
        f"A simulated {duration:g} s taxi run over a class C profile at {speed:g} m/s: the 1 s "
        f"running r.m.s. of the weighted seat acceleration (its maximum, the MTVV, "
        f"{ev.mtvv:.3g} m/s², is marked; MTVV/a_w = {ev.mtvv_ratio:.2f}) and the "
        f"one-third-octave spectrum, weighted and unweighted, against the Annex C levels "
        f"(a_w = {ev.a_w:.3g} m/s², {ev.comfort}). {stepped}", "",
        "![ISO 2631 running r.m.s. and one-third-octave spectrum](comfort_iso2631.png)", ""])


def comfort_summary_markdown(model, roughness_class="C", speed=10.0) -> str:
    r"""A short Markdown section on ride comfort for the report.

    Parameters
    ----------
    model : Model
        Model with runway inputs, a pitch DOF and at least one occupant.
    roughness_class : str, optional
        ISO 8608 class, default ``"C"``.
    speed : float, optional
        Taxi speed (m/s), default 10.

    Returns
    -------
    str
        A heading, a verdict table (class, speed, seat ``a_w`` with ``Wk``
        in m/s^2, comfort label, unweighted head r.m.s. in m/s^2, dominant
        mode; one row per occupant, with an occupant column, where the model
        has several) and one sentence on the band check (of the first).

    Notes
    -----
    Numbers from :func:`aircraft_ss.comfort.verdict.comfort_verdict`:
    :math:`a_w = [\int |W_k H|^2 G_d(f/V)/V\,df]^{1/2}` over 0.5-80 Hz.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.reporting.report import comfort_summary_markdown
    >>> text = comfort_summary_markdown(paper_model())
    >>> text.splitlines()[0]
    '## Ride comfort on a random runway (ISO 2631-1)'
    """
    from ..comfort.verdict import comfort_verdict

    verdicts = [comfort_verdict(model, roughness_class, speed, occupant=o.name)
                for o in model.topology.occupants]
    v, bc = verdicts[0]
    dom = bc.dominant
    lo, hi = bc.band
    inside = ", ".join(f"{m['frequency_hz']:.2f} Hz" for m in bc.modes if m["inside"])
    paper = (f"the undamped natural frequencies {inside} lie inside it" if inside
             else "none of the undamped natural frequencies lies inside it (the paper's check)")
    where = "inside" if dom.kind == "pair" and lo <= dom.damped_frequency_hz <= hi else "outside"
    several = len(verdicts) > 1
    rows = []
    for vo, bco in verdicts:
        first = f"| {bco.runway.occupant} " if several else ""
        rows.append(
            first + f"| {vo['roughness_class']} | {vo['speed_m_s']:g} | {vo['seat_a_w_m_s2']:.3g} "
            f"| {vo['comfort']} | {vo['head_rms_unweighted_m_s2']:.3g} "
            f"| {bco.dominant.label} ({100 * bco.dominant.share:.0f}%) |")
    whose = f"{v['occupant']}'s seat's" if several else "seat's"
    lines = [
        "## Ride comfort on a random runway (ISO 2631-1)",
        "",
        ("| occupant " if several else "") +
        "| ISO 8608 class | speed (m/s) | seat a_w, Wk (m/s²) | comfort (Annex C) "
        "| head r.m.s., unweighted (m/s²) | dominant mode (share of a_w²) |",
        ("|---" if several else "") + "|---|---:|---:|---|---:|---|",
        *rows,
        "",
        f"|Wk| ≥ 1 from {lo:.2f} to {hi:.2f} Hz: {paper}, but the {whose} weighted "
        f"mean square is dominated ({100 * dom.share:.0f}%) by mode {dom.label} of the damped "
        f"plant, {where} that band (one runway track, 0.5-80 Hz, exact wheelbase delay).",
        "",
    ]
    return "\n".join(lines)


def _section_active(w: _Writer) -> str:
    from ..active import compare, lqg_design, lqr_design, skyhook_design
    from ..active.robust import generalized_plant, h2_design, hinf_design

    subject = w.subject
    model = subject.model
    if not model.actuators:
        raise SectionSkipped("no gear actuator (an `actuator` on a gear's strut link)")
    if not model.topology.occupants:
        raise SectionSkipped("no occupant role: the designs weigh the seat acceleration")
    built, failed, hinf = [], [], None
    makers = [("skyhook", lambda: skyhook_design(model)), ("LQR", lambda: lqr_design(model)),
              ("LQG", lambda: lqg_design(model)), ("H2", lambda: h2_design(generalized_plant(model))),
              ("H-infinity", lambda: hinf_design(generalized_plant(model)))]
    for label, make in makers:
        try:
            d = make()
        except (ValueError, ModelError) as exc:   # a design that cannot be built on this model
            failed.append(f"{label}: {' '.join(str(exc).split())}")
            continue
        built.append(d)
        if label == "H-infinity":
            hinf = d
    if not built:
        raise SectionSkipped("no active design could be built: " + "; ".join(failed))
    cmp = compare(model, built)
    cplt = cmp.bode()
    w.figure("active_bode.png", cplt.figure)
    text = str(cmp)
    w.text("active_comparison.txt", text + "\n")
    rough = cmp.runs[-1].name
    planned = [f"{d.name} on the plant residualised above {d.reduction.f_max:.4g} Hz (error "
               f"{d.reduction.judged_error:.2g} of the largest response on the ride outputs, "
               f"0.1-80 Hz)" for d in cmp.designs.values() if getattr(d, "reduction", None) is not None]
    knows = [f"{d.name} ({d.actuator.bandwidth_hz:.3g} Hz)" for d in cmp.designs.values() if d.actuator]
    red = {d: 100 * cmp.reduction(rough, d) for d in cmp.designs if d != "passive"}
    said = ", ".join(f"{d} {v:.0f} %" for d, v in red.items())
    return "\n".join([
        "## Active landing gear: passive against skyhook, LQR, LQG, H2 and H-infinity", "",
        f"The plant's gear actuator inputs `{', '.join(model.actuators)}` closed by three baseline designs "
        "(`aircraft_ss.active`) and by H2 and H-infinity designs on the generalized plant of "
        "`aircraft_ss.active.robust`"
        + (f" (H-infinity gamma = {hinf.gamma:.4f}), " if hinf is not None else ", ")
        +
        "over a 1-cosine bump and an ISO 8608 class C runway at 10 m/s. "
        f"Seat `a_w` reduction on the class C run: {said}; strokes and forces beside them. "
        "The LQG, H2 and H-infinity designs measure fuselage accelerations at the gear mounts, "
        "gear strokes and the seat-floor acceleration only. Text: [active_comparison.txt](active_comparison.txt).",
        *([""] + [f"Not built on this model: {', '.join(failed)}."] if failed else []),
        *([""] + ["Designed on a residualised plant (the fast element modes make the Riccati "
                  "equations on the full plant inaccurate) and closed around the full plant, where "
                  f"every loop is stable: {'; '.join(planned)}."] if planned else []),
        *([""] + ["Designed with the gear actuator (in their closed loops here), being unstable with its "
                  f"10 ms lag when designed for an ideal force source: {', '.join(knows)}."] if knows else []),
        "",
        "```", text, "```", "",
        "Runway height to head acceleration, open loop against each closed loop (one line "
        "style per design; phases on one branch):", "",
        "![active bode](active_bode.png)", ""])


def _section_errata(w: _Writer) -> str:
    subject = w.subject
    from .errata import errata_markdown

    if not subject.paper:
        raise SectionSkipped("the errata are the reference paper's, for the paper model only")
    w.text("errata.md", errata_markdown())
    return "\n".join(["## Errata", "",
                      "Every correction to the printed paper, with the frequency table with and "
                      "without each: [errata.md](errata.md).", ""])


SECTIONS: list[Callable[[_Writer], str]] = [
    _section_table2, _section_mass, _section_free_vibration, _section_modes, _section_poles,
    _section_transmissibility, _section_comfort, _section_active, _section_errata,
    _section_flexible, _section_nonlinear, _section_speed,
]


#: The order in which a pool starts the sections: the longest first, so that two workers finish together.
_LONGEST_FIRST = ("nonlinear", "active", "flexible", "free_vibration", "transmissibility", "comfort",
                  "poles", "modes", "errata", "table2", "mass", "speed")


def _section_name(section) -> str:
    return section.__name__.removeprefix("_section_").replace("_", " ")


class _Collector(_Writer):
    """A section's writer in a worker process: it keeps the files for the parent to write."""

    def __init__(self, subject: _Subject, dt, band):
        self.subject, self.dt, self.band = subject, dt, band
        self.collected: list[tuple[str, bytes]] = []

    def _check_name(self, name: str) -> None:
        """Nothing here: the parent checks each name as it writes the file."""

    def _write(self, name: str, data: bytes) -> None:
        self.collected.append((name, data))


_FORKED: dict = {}   # what a forked worker inherits: the subject and the run's settings


def _run_section(k: int):
    """Section ``k`` in a worker: (Markdown, reason it was left out or None, files, time in s)."""
    import contextlib

    from ..algorithms.blasthreads import blas_threads

    state = _FORKED
    w = _Collector(state["subject"], state["dt"], state["band"])
    t0 = time.perf_counter()
    # side by side, each worker's BLAS gets its share of the cores (threads waiting for each other otherwise)
    shared = blas_threads(state["threads"]) if state["threads"] else contextlib.nullcontext()
    try:
        with shared:
            part, why = SECTIONS[k](w), None
    except SectionSkipped as reason:
        part, why = "", str(reason)
    return part, why, w.collected, time.perf_counter() - t0


def _die_with_parent() -> None:
    """A worker's start: it ends with the report's process (Linux), never computing for nobody.

    ``prctl(PR_SET_PDEATHSIG, SIGTERM)`` makes the kernel stop the worker when
    the process that forked it dies (a killed report); elsewhere nothing is done
    and a worker ends when it finds the pipe to its parent closed.
    """
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM), 0, 0, 0)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError, TypeError):
        return
    if os.getppid() != _FORKED.get("parent"):      # the parent died before the call: end now
        os._exit(1)


def _workers(workers) -> int:
    """Worker processes for the sections: 1 (in this process) unless ``fork`` is available."""
    import multiprocessing

    if workers is None:
        workers = min(2, os.cpu_count() or 1)
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise ValueError(f"workers must be a whole number >= 1, got {workers!r}")
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    return int(workers)


def _run_sections(w: _Writer, workers: int, progress) -> dict:
    """Every section's result by its index, in this process or in ``workers`` forked ones.

    Each section's files are written (in this process) as soon as it ends.
    """
    n = len(SECTIONS)

    def finish(k, result):
        for name, data in result[2]:     # written as each section ends: a failed run keeps the others
            w._write(name, data)
        if progress is not None:
            how = f"left out: {result[1]}" if result[1] is not None else f"{result[3]:.1f} s"
            progress(f"[{k + 1}/{n}] {_section_name(SECTIONS[k])} ({how})")

    _FORKED.update(subject=w.subject, dt=w.dt, band=w.band, parent=os.getpid(),
                   threads=None if workers == 1 else max(1, (os.cpu_count() or 1) // workers))
    done = {}
    try:
        if workers == 1:
            for k in range(n):
                done[k] = _run_section(k)
                finish(k, done[k])
            return done
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        rank = {name: i for i, name in enumerate(_LONGEST_FIRST)}
        order = sorted(range(n), key=lambda k: rank.get(SECTIONS[k].__name__.removeprefix("_section_"), -1))
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                                 initializer=_die_with_parent) as pool:
            futures = {pool.submit(_run_section, k): k for k in order}
            failed = None
            for future in as_completed(futures):
                if future.cancelled():
                    continue
                k = futures[future]
                try:
                    done[k] = future.result()
                except BaseException as exc:   # the first failure: start no other section, keep the running ones'
                    failed = failed or exc
                    for other in futures:
                        other.cancel()
                    continue
                finish(k, done[k])
        if failed is not None:
            raise failed
        return done
    finally:
        _FORKED.clear()


def write_report(out, force: bool = False, progress: Callable[[str], None] | None = None, *,
                 model: Model | None = None, dt: float | None = None, band="auto",
                 workers: int | None = None) -> Path:
    """Write the paper-reproduction report (or the report on another model) into a directory.

    Parameters
    ----------
    out : str or pathlib.Path
        Output directory; created if missing. It must be empty, or hold an
        earlier report (its manifest), unless ``force``.
    force : bool, optional
        Write into a non-empty directory that holds no earlier report. Files
        already there are still never overwritten.
    progress : callable, optional
        Called with one short line per section (its name and time in s)
        as the report is written; default silent.
    model : Model, optional
        The ``"full"`` variant of another model: the same analyses from its
        roles (every occupant, its gears and actuators), without the
        comparisons with the paper; default the paper model and its
        reproduction.
    dt : float, optional
        Step (s) of the linear time runs (the comfort run); default 2 ms.
    band : "auto", float or None, optional
        The modes those runs keep (:func:`aircraft_ss.excitation.ride_band_plant`):
        ``"auto"`` keeps the modes up to the lowest cut whose residualised
        plant is within :data:`aircraft_ss.excitation.RIDE_TOLERANCE` on the
        ride outputs over 0.1-80 Hz (ISO 2631-1) and that the step samples,
        and residualises the rest (the comfort section says which, the error,
        and whether the tolerance was met); a frequency (Hz); None keeps
        every mode.
        The index states what was used; a section that does not apply to
        the model is listed there with the reason.
    workers : int, optional
        Processes that compute the sections side by side (forked, where the
        platform can fork; elsewhere one); default the smaller of 2 and the
        number of cores. The files and the index do not depend on it.

    Returns
    -------
    pathlib.Path
        The report's ``index.md``.

    Raises
    ------
    ReportError
        If the directory is refused (a symlink, not a directory, cannot be
        created, not empty without a manifest and without ``force``), or a
        file the report needs to write is a symlink (dangling or not), not a
        regular file, or exists and was not written by a report. Nothing is
        written then.
    """
    force = flag("force", force)
    import matplotlib

    if not isinstance(force, (bool, np.bool_)):
        raise ReportError(f"force must be True or False, got {force!r}")
    if model is not None and (not isinstance(model, Model) or model.variant != "full"):
        raise ValueError(f"model: the report needs the 'full' variant of a Model, got {model!r}")
    subject = _Subject(model)
    out = Path(out)
    if dt is not None:
        dt = float(dt)
        if not dt > 0:
            raise ValueError(f"dt must be > 0 s, got {dt!r}")
    workers = _workers(workers)
    w = _Writer(out, force, planned=report_files(model))
    w.subject = subject
    w.dt, w.band = dt, band
    skipped = []
    try:
        with matplotlib.rc_context({"figure.max_open_warning": 0}):
            done = _run_sections(w, workers, progress)
            parts = []
            for k, section in enumerate(SECTIONS):
                part, why, _, _ = done[k]
                if why is not None:
                    skipped.append((_section_name(section), why))
                elif part:
                    parts.append(part)
    except BaseException:
        w.close(complete=False)   # a failed run still owns what it wrote: a rerun may replace it
        raise
    band_said = {"auto": "modes above the lowest cut within 5 % on the ride outputs over 0.1-80 Hz "
                         "(ISO 2631-1) that the step samples residualised where there are any",
                 None: "every mode kept"}.get(band, f"modes above {band} Hz residualised") \
        if isinstance(band, (str, type(None))) else f"modes above {band:g} Hz residualised"
    settings = (f"Linear time runs at a step of {(dt or 2e-3) * 1e3:g} ms, {band_said} "
                "(`--dt`, `--band`).")
    left = ["## Sections left out", "", *[f"- {n}: {why}" for n, why in skipped], ""] if skipped else []
    parts = [*parts, *left]
    if not subject.paper:
        d = subject.model.description
        index = "\n".join([
            f"# aircraft_ss: {d.title or d.name}", "",
            f"Everything below is computed by aircraft_ss {__version__} from the model "
            f"description `{d.source}`; SI units, frequencies in Hz. {settings}", "", *parts])
        w.text("index.md", index)
        w.close()
        return out / "index.md"
    index = "\n".join([
        "# aircraft_ss: reproduction of the reference paper", "",
        "Free vibration analysis of a discretized aircraft with an integrated biodynamic "
        "pilot model - modal approach (2020), doi:10.21595/vp.2020.21394. Everything "
        f"below is computed by aircraft_ss {__version__} from the model description "
        f"`aircraft_ss/data/paper.toml`; SI units, frequencies in Hz. {settings}", "", *parts])
    w.text("index.md", index)
    w.close()
    return out / "index.md"
