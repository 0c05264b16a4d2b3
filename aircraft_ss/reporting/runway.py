"""The runway report: ``aircraft-ss runway PROFILE.csv --out DIR`` and :func:`write_runway_report`.

The assessment itself is :func:`aircraft_ss.roughness.assess`; this module writes it.

Writes ``index.md`` (the summary, the tables in Markdown, the figures), PNG
figures (profile with IRI per segment, ISO 8608 fit, straightedge map, the
distance-by-speed map of the pilot-station acceleration with the 0.4 g
exceedances marked), every table as CSV and all of them in one JSON file.

Safety, as the main report (:mod:`aircraft_ss.reporting.report`): every file goes
through :mod:`aircraft_ss.reporting._safe_io` (temporary name and rename, never through
a symlink); a manifest (``.aircraft_ss_runway.json``) records what the report
wrote, and is written (``"complete": false``) before any other file; a
directory that is not empty and holds no such manifest is refused unless
``force=True``, and even then no file that the report did not write is ever
overwritten. Nothing is deleted.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from pathlib import Path

import numpy as np

from .._checks import flag
from ._safe_io import DirectoryHandle, UnsafeWriteError, check_directory, write_file

__all__ = ["RUNWAY_MANIFEST", "RunwayReportError", "write_runway_report", "runway_report_files",
           "write_profile_csv", "add_runway_parser", "cmd_runway"]

RUNWAY_MANIFEST = ".aircraft_ss_runway.json"


class RunwayReportError(ValueError):
    """The output directory cannot take the runway report."""


def runway_report_files(assessment) -> tuple:
    """The files :func:`write_runway_report` writes for an assessment (besides the manifest).

    Parameters
    ----------
    assessment : Assessment

    Returns
    -------
    tuple of str
    """
    names = ["profile_iri.png", "iri_segments.csv"]
    if assessment.fit is not None:
        names += ["iso8608_fit.png", "iso8608_bands.csv"]
    if assessment.straightedge is not None:
        names += ["straightedge.png", "straightedge_exceedances.csv"]
    if assessment.response is not None:
        names += ["response_map.png", "runs.csv", "pilot_exceedances.csv", "worst_sections.csv"]
    if not hasattr(assessment.profile, "height"):
        names += ["gaps.csv"]
    return (*names, "assessment.json", "index.md")


def _clean(x):
    """JSON-safe copy: NaN and inf as None, numpy scalars as Python numbers."""
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def _csv(rows) -> str:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None or (isinstance(v, float) and not math.isfinite(v)) else v)
                        for k, v in r.items()})
    return buf.getvalue()


def _md(rows, fmt=None, limit=None) -> list[str]:
    if not rows:
        return ["(none)", ""]
    fmt = fmt or {}
    keys = list(rows[0])
    out = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows[:limit]:
        cells = []
        for k in keys:
            v = r[k]
            if isinstance(v, float):
                cells.append("-" if not math.isfinite(v) else format(v, fmt.get(k, ".4g")))
            else:
                cells.append("-" if v is None else str(v))
        out.append("| " + " | ".join(cells) + " |")
    if limit is not None and len(rows) > limit:
        out.append(f"\n({len(rows) - limit} more rows in the CSV file)")
    return out + [""]


class _Writer:
    def __init__(self, out: Path, force: bool, planned):
        self.out = out
        try:
            check_directory(out, create=True)
            self.dir = DirectoryHandle(out)
        except UnsafeWriteError as exc:
            raise RunwayReportError(str(exc)) from None
        try:
            previous = self._previous(force)
            for name in planned:
                kind = self.dir.kind(name)
                if kind == "symlink":
                    raise RunwayReportError(f"{out / name} is a symlink; not writing through it")
                if kind == "other":
                    raise RunwayReportError(f"{out / name} exists and is not a regular file")
                if kind == "file" and name not in previous:
                    raise RunwayReportError(f"{out / name} exists and was not written by a runway "
                                            "report; not overwriting it")
            self.files = sorted(set(previous) | set(planned))
            self.manifest(False)
        except BaseException:
            self.dir.close()
            raise

    def _previous(self, force):
        kind = self.dir.kind(RUNWAY_MANIFEST)
        if kind in ("symlink", "other"):
            raise RunwayReportError(f"{self.out / RUNWAY_MANIFEST} is not a runway-report manifest; "
                                    f"not touching {self.out}")
        if kind == "file":
            try:
                data = json.loads(self.dir.read_text(RUNWAY_MANIFEST))
                files = data["files"]
                if not str(data.get("generator", "")).startswith("aircraft_ss") or \
                        not all(isinstance(f, str) for f in files):
                    raise TypeError
                return set(files)
            except (ValueError, KeyError, TypeError, AttributeError, OSError):
                raise RunwayReportError(f"{self.out / RUNWAY_MANIFEST} is not a runway-report manifest; "
                                        f"not touching {self.out}") from None
        if any(os.scandir(self.dir.fd)) and not force:
            raise RunwayReportError(f"{self.out} is not empty and holds no earlier runway report; choose "
                                    "another directory or pass --force (files there are never overwritten)")
        return set()

    def manifest(self, complete: bool):
        from .._version import __version__

        text = json.dumps({"generator": f"aircraft_ss {__version__} runway report", "complete": complete,
                           "files": self.files}, indent=1)
        self.dir.write(RUNWAY_MANIFEST, text.encode("utf-8"), overwrite=True)

    def text(self, name: str, text: str) -> str:
        try:
            self.dir.write(name, text.encode("utf-8"), overwrite=True)
        except UnsafeWriteError as exc:
            raise RunwayReportError(str(exc)) from None
        return name

    def figure(self, name: str, fig) -> str:
        import matplotlib.pyplot as plt

        buf = io.BytesIO()
        fig.savefig(buf, dpi=110, format="png")
        plt.close(fig)
        try:
            self.dir.write(name, buf.getvalue(), overwrite=True)
        except UnsafeWriteError as exc:
            raise RunwayReportError(str(exc)) from None
        return name


def write_runway_report(assessment, out, force: bool = False) -> Path:
    """Write the runway report of an assessment into a directory.

    Parameters
    ----------
    assessment : Assessment
        From :func:`aircraft_ss.roughness.assess`.
    out : str or pathlib.Path
        Output directory (created if missing).
    force : bool, optional
        Write into a non-empty directory that holds no earlier runway report
        (its files are still never overwritten). Default False.

    Returns
    -------
    pathlib.Path
        The ``index.md`` written.

    Raises
    ------
    RunwayReportError
        For a directory or file that cannot be written safely.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from aircraft_ss.excitation import profiles as runway
    >>> from aircraft_ss.roughness import assess
    >>> a = assess(runway.iso8608("C", 200.0, seed=1), response=False)
    >>> index = write_runway_report(a, pathlib.Path(tempfile.mkdtemp()) / "rw")
    >>> index.name, (index.parent / "iri_segments.csv").exists()
    ('index.md', True)
    """
    force = flag("force", force)
    import matplotlib.pyplot as plt

    from ..model.gearlaws import G

    out = Path(out)
    planned = runway_report_files(assessment)
    w = _Writer(out, force, planned)
    try:
        tables = assessment.tables()
        s = assessment.summary()
        md = [f"# Runway roughness: {assessment.name}", ""]
        md += [f"- length {s['length_m']:.1f} m, spacing {1e3 * s['spacing_m']:.1f} mm",
               f"- IRI {s['iri_m_per_km']:.3f} m/km ({s['iri_in_per_mi']:.1f} in/mi) overall "
               f"(golden car, ASTM E1926 / World Bank TP 46)"]
        if assessment.fit is not None:
            f = assessment.fit
            md.append(f"- ISO 8608 class {f.roughness_class}: G_d(n0) = {f.level * 1e6:.1f}e-6 m^3 "
                      f"(w = 2), free fit w = {f.waviness:.2f}, band {f.band[0]:.3g}-{f.band[1]:.3g} cycle/m")
        if assessment.straightedge is not None:
            se = assessment.straightedge
            lim = "no limit given" if se.limit is None else \
                f"{len(se.exceedances())} stretch(es) over the {1e3 * se.limit:.2f} mm limit"
            md.append(f"- straightedge {se.length:.3f} m: largest deviation {1e3 * se.max_deviation:.2f} mm, {lim}")
        r = assessment.response
        if r is not None:
            md.append(f"- aircraft ({r.plant} plant, model {r.model_name!r}): pilot-station peak "
                      f"{s['pilot_peak_g']:.3f} g; {s['runs_beyond_0_4g']} of {len(r.runs)} runs beyond "
                      "the +-0.4 g cockpit criterion")
        md += [f"- note: {n}" for n in assessment.notes] + [""]

        cp = assessment.plot()
        fig = cp.figure
        fig.tight_layout()
        w.figure("profile_iri.png", fig)
        w.text("iri_segments.csv", _csv(tables["iri_segments"]))
        md += ["## Profile and IRI per segment", "", "![profile and IRI](profile_iri.png)", "",
               *_md(tables["iri_segments"], {"start_m": ".1f", "end_m": ".1f", "iri_m_per_km": ".3f",
                                             "iri_in_per_mi": ".1f"}, limit=40)]
        if "gaps.csv" in planned:
            w.text("gaps.csv", _csv(tables["gaps"]))
            md += ["## Gaps (not filled)", "", *_md(tables["gaps"], limit=40)]
        if assessment.fit is not None:
            fig, ax = plt.subplots(figsize=(7, 4.5))
            assessment.fit.plot(ax=ax)
            fig.tight_layout()
            w.figure("iso8608_fit.png", fig)
            w.text("iso8608_bands.csv", _csv(tables["iso8608_bands"]))
            md += ["## ISO 8608 classification", "", "```", assessment.fit.text(), "```", "",
                   "![ISO 8608 fit](iso8608_fit.png)", ""]
        if assessment.straightedge is not None:
            fig, ax = plt.subplots(figsize=(9, 3.5))
            assessment.straightedge.plot(ax=ax)
            fig.tight_layout()
            w.figure("straightedge.png", fig)
            w.text("straightedge_exceedances.csv", _csv(tables["straightedge_exceedances"]))
            md += ["## Straightedge", "", "```", assessment.straightedge.text(), "```", "",
                   "![straightedge](straightedge.png)", ""]
        if r is not None:
            fig, ax = plt.subplots(figsize=(9, 4.5))
            r.plot(ax=ax)
            fig.tight_layout()
            w.figure("response_map.png", fig)
            for name in ("runs", "pilot_exceedances", "worst_sections"):
                w.text(f"{name}.csv", _csv(tables[name]))
            md += ["## The aircraft's response", "",
                   f"Pilot station (floor under the first occupant) and CG vertical acceleration about "
                   f"1 g; limit +-0.4 g = {r.limit:.3f} m/s^2 (the cockpit criterion cited at "
                   "`aircraft_ss.nonlinear.PILOT_LIMIT`); ISO 2631-1 a_w and MTVV (m/s^2) at each seat. "
                   "Distances are the leading tyre's.", "",
                   *[f"- note: {n}" for n in r.notes], "",
                   "![pilot-station map](response_map.png)", "",
                   *_md(tables["runs"], {"speed_m_s": ".1f", "pilot_peak_g": ".3f", "cg_peak_g": ".3f",
                                         "first_exceedance_m": ".1f"}),
                   "### Worst sections", "",
                   *_md(tables["worst_sections"], {"start_m": ".0f", "end_m": ".0f", "pilot_peak_g": ".3f",
                                                   "speed_m_s": ".1f", "cg_peak_g": ".3f"}),
                   "### Pilot-station exceedances of 0.4 g", "",
                   *_md(tables["pilot_exceedances"], {"start_m": ".1f", "end_m": ".1f", "peak_g": ".3f"},
                        limit=30)]
        timing = ", ".join(f"{k} {v:.2f} s" for k, v in s["timings_s"].items())
        md += ["## Timings", "", f"{timing} (wall clock on the machine that wrote this report).", ""]
        w.text("assessment.json", json.dumps(_clean({"summary": s, "tables": tables,
                                                     "g": G}), indent=1))
        w.text("index.md", "\n".join(md))
        w.manifest(True)
    finally:
        w.dir.close()
    return out / "index.md"


def write_profile_csv(profile, path, unit: str = "m", overwrite: bool = False):
    """Write a profile as a two-column CSV (``distance (unit)``, ``elevation (unit)``), safely.

    Parameters
    ----------
    profile : Profile
        The profile (m).
    path : str or pathlib.Path
        Target file; written by :func:`aircraft_ss.reporting._safe_io.write_file`.
    unit : str, optional
        Length unit of both columns; default m.
    overwrite : bool, optional
        Replace an existing regular file; default False.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from aircraft_ss.excitation import profiles as runway
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> path = write_profile_csv(runway.step(0.01, 1.0, 2.0, spacing=0.5), d / "p.csv", unit="mm")
    >>> print(path.read_text().splitlines()[:3])
    ['distance (mm),elevation (mm)', '0,0', '500,0']
    """
    overwrite = flag("overwrite", overwrite)
    from ..roughness.profiles import length_unit

    f = length_unit(unit)
    rows = [f"distance ({unit}),elevation ({unit})"]
    rows += [f"{d / f:.10g},{h / f:.10g}" for d, h in zip(profile.distance, profile.height)]
    return write_file(path, "\n".join(rows) + "\n", overwrite=overwrite)


# ---------------------------------------------------------------------------
# command line


def _floats(text: str, what: str) -> list[float]:
    try:
        values = [float(x) for x in text.replace(";", ",").split(",") if x.strip()]
    except ValueError:
        raise ValueError(f"{what}: expected numbers separated by commas, got {text!r}") from None
    if not values:
        raise ValueError(f"{what}: no numbers in {text!r}")
    return values


def cmd_runway(args) -> int:
    """``aircraft-ss runway``: assess a runway profile and write its report.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`add_runway_parser`).

    Returns
    -------
    int
        Exit status, 0.
    """
    import sys

    from ..model.shipped import load_model, paper_model
    from ..roughness.assessment import assess
    from ..roughness.profiles import read_profile, synthetic_runway

    if args.synthetic == (args.profile is not None):
        raise ValueError("give a PROFILE file or --synthetic (not both)")
    if args.synthetic:
        profile = synthetic_runway(spacing=args.spacing or 0.025)
    else:
        columns = None if args.columns is None else [int(c) for c in _floats(args.columns, "--columns")]
        elevation = None if args.elevation is None else args.elevation.split(",")
        offsets = None if args.offsets is None else _floats(args.offsets, "--offsets")
        profile = read_profile(args.profile, distance=args.distance, elevation=elevation, columns=columns,
                               distance_unit=args.distance_unit, elevation_unit=args.elevation_unit,
                               spacing=args.spacing, max_gap=args.max_gap, detrend=args.detrend,
                               offsets=offsets)
    model = paper_model() if not args.model else load_model(args.model, "full")
    speeds = None if args.speeds is None else _floats(args.speeds, "--speeds")
    executor = None
    if args.workers and args.workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        executor = ProcessPoolExecutor(args.workers)
    try:
        a = assess(profile, model, speeds, rotation_speed=args.rotation_speed, count=args.count,
                   takeoff_acceleration=args.takeoff_acceleration,
                   straightedge_length=args.straightedge_length, straightedge_limit=args.straightedge_limit,
                   segment=args.segment, nonlinear=args.nonlinear, executor=executor,
                   response=not args.no_response, track=args.track, tracks=args.tracks)
    finally:
        if executor is not None:
            executor.shutdown()
    index = write_runway_report(a, args.out, force=args.force)
    s = a.summary()
    print(f"IRI {s['iri_m_per_km']:.3f} m/km; ISO 8608 class {s['iso8608_class'] or '-'}"
          + (f"; pilot-station peak {s['pilot_peak_g']:.3f} g" if s["pilot_peak_g"] is not None else ""))
    print(f"wrote the runway report: {index}", file=sys.stdout)
    return 0


def add_runway_parser(subparsers):
    """Add the ``runway`` subcommand to an ``argparse`` subparsers object.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The result of ``parser.add_subparsers()``.

    Returns
    -------
    argparse.ArgumentParser
        The ``runway`` parser.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser()
    >>> p = add_runway_parser(parser.add_subparsers(dest="command"))
    >>> parser.parse_args(["runway", "p.csv", "--out", "d", "--speeds", "10,20"]).speeds
    '10,20'
    """
    p = subparsers.add_parser(
        "runway", help="assess a measured runway profile: IRI, ISO 8608, straightedge, aircraft response",
        description="Read a measured profile (CSV/TSV), compute its IRI per segment, ISO 8608 class, "
                    "straightedge deviations and the aircraft's response along it, and write a report.")
    p.add_argument("profile", nargs="?", help="profile file (CSV or TSV with distance and elevation)")
    p.add_argument("--synthetic", action="store_true", help="use the synthetic 3 km runway instead of a file")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--force", action="store_true",
                   help="write into a non-empty directory that is not an earlier runway report")
    p.add_argument("--model", help="a model description file (TOML); default the paper model")
    p.add_argument("--speeds", help="constant speeds in m/s, e.g. 10,20,30")
    p.add_argument("--rotation-speed", type=float, help="rotation speed (m/s): default sweep top, take-off")
    p.add_argument("--count", type=int, default=20, help="number of default speeds (default 20)")
    p.add_argument("--takeoff-acceleration", type=float, help="take-off run acceleration (m/s^2)")
    p.add_argument("--nonlinear", action="store_true", help="nonlinear gear (tyre lift-off, strut stops)")
    p.add_argument("--workers", type=int, default=1, help="processes for the speeds (default 1)")
    p.add_argument("--no-response", action="store_true", help="profile measures only, no aircraft runs")
    p.add_argument("--distance", help="distance column name")
    p.add_argument("--elevation", help="elevation column name(s), comma separated (one per track)")
    p.add_argument("--columns", help="1-based column numbers, distance first, e.g. 1,2")
    p.add_argument("--distance-unit", help="length unit of the distances (m, mm, ft, in, ...)")
    p.add_argument("--elevation-unit", help="length unit of the elevations (m, mm, ft, in, ...)")
    p.add_argument("--spacing", type=float, help="resampling spacing (m)")
    p.add_argument("--max-gap", type=float, help="a distance step longer than this (m) is a gap")
    p.add_argument("--detrend", choices=("mean", "linear"), help="remove the mean or a line")
    p.add_argument("--offsets", help="lateral offset of each track (m, left positive), comma separated")
    p.add_argument("--track", type=int, default=0, help="track assessed (0-based, default 0)")
    p.add_argument("--tracks", type=int, choices=(1, 2), default=1,
                   help="tracks under the aircraft: 1, or 2 (left and right by --offsets)")
    p.add_argument("--segment", type=float, default=100.0, help="IRI segment length (m, default 100)")
    p.add_argument("--straightedge-length", help="straightedge length, e.g. '12 ft' or 3.66 (m)")
    p.add_argument("--straightedge-limit", help="straightedge deviation limit, e.g. '0.25 in' or 0.006 (m)")
    p.set_defaults(func=cmd_runway)
    return p
