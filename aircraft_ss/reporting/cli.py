"""Command line: ``aircraft-ss modes | errata | report | comfort | runway``.

Thin on purpose: each command calls the public functions a notebook user calls.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..exceptions import ModelError
from ..model.variants import VARIANTS

#: Fastest ground speed a command accepts (m/s): the speed of sound at sea level
#: in the ISO standard atmosphere (ISO 2533:1975), 340.294 m/s; a taxi run is
#: far slower.
MAX_SPEED = 340.294


def check_args(args) -> str | None:
    """The first empty or absurd option value of a parsed command line, as a message (or None).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`build_parser`).

    Returns
    -------
    str or None
        ``"--occupant: empty name; ..."`` for the first bad value, None when
        every value is usable.

    Examples
    --------
    >>> check_args(argparse.Namespace(occupant="", model=None))
    "--occupant: empty value ''; leave --occupant out for every occupant"
    >>> check_args(argparse.Namespace(speed=1e4)) is None
    False
    """
    import math

    leave_out = {"model": "leave --model out for the paper model",
                 "occupant": "leave --occupant out for every occupant",
                 "out": "give a file or directory name"}
    for key, advice in leave_out.items():
        value = getattr(args, key, None)
        if value is not None and (not value.strip() or value != value.strip() or "\0" in value):
            return f"--{key}: empty value {value!r}; {advice}" if not value.strip() else (
                f"--{key}: {value!r} has leading or trailing spaces or a NUL byte")
    speed = getattr(args, "speed", None)
    if speed is not None and not (math.isfinite(speed) and 0 < speed <= MAX_SPEED):
        return (f"--speed: {speed!r} m/s is not a ground speed (give a finite speed > 0 and at "
                f"most {MAX_SPEED:g} m/s, the speed of sound at sea level)")
    workers = getattr(args, "workers", None)
    if workers is not None and not 1 <= workers <= 64:
        return f"--workers: {workers!r} is not a number of processes (give 1 to 64)"
    dt = getattr(args, "dt", None)
    if dt is not None and not (math.isfinite(dt) and dt > 0):
        return f"--dt: {dt!r} s is not a time step (give a finite step > 0, or leave --dt out)"
    return None


def _model(args):
    from ..model.shipped import load_model, paper_model

    if getattr(args, "model", None) is not None:
        if not args.model.strip():
            raise ModelError("--model: empty file name; leave --model out for the paper model")
        return load_model(args.model, args.variant)
    return paper_model(args.variant)


def cmd_mass(args) -> int:
    """``aircraft-ss mass``: total mass, centre of gravity and inertias, to check a model file.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`build_parser`).

    Returns
    -------
    int
        Exit status, 0.
    """
    from ..model.massprops import mass_properties

    mp = mass_properties(_model(args))
    if args.json:
        print(json.dumps({"model": mp.model, "mass_kg": mp.mass, "x_cg_m": _finite(mp.x_cg),
                          "z_cg_m": _finite(mp.z_cg), "pitch_inertia_kg_m2": _finite(mp.pitch_inertia),
                          "roll_inertia_kg_m2": _finite(mp.roll_inertia),
                          "groups": [{"group": g, "mass_kg": m, "x_cg_m": _finite(x)}
                                     for g, m, x in mp.groups]}, indent=2))
        return 0
    print(mp.text())
    return 0


def _finite(v):
    """A float for JSON, None for NaN."""
    return None if v != v else float(v)


def cmd_modes(args) -> int:
    """``aircraft-ss modes``: natural frequencies (Hz) and dominant DOFs, as a table or JSON.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`build_parser`).

    Returns
    -------
    int
        Exit status, 0.
    """
    from ..model.shipped import paper_results

    model = _model(args)
    reference = None
    if args.variant == "full" and args.model is None:
        reference = paper_results()["table2"]["frequencies_hz"]
    rows = model.modes().table(reference)
    if args.json:
        out = {
            "model": model.description.name,
            "variant": model.variant,
            "dofs": list(model.dofs),
            "frequencies_hz": [r["frequency_hz"] for r in rows],
            "omega_rad_s": [r["omega_rad_s"] for r in rows],
            "dominant_dof": [r["dominant_dof"] for r in rows],
            "mode_names": [r["name"] for r in rows] if all("name" in r for r in rows) else None,
            "paper_hz": None if reference is None else list(reference),
            "modes": rows,
        }
        print(json.dumps(out, indent=2))
        return 0
    print(f"{model.description.title} - variant {model.variant!r} ({model.n} DOF)")
    head = f"{'mode':>4} {'f (Hz)':>9}"
    if reference is not None:
        head += f" {'paper (Hz)':>10} {'diff (Hz)':>9}"
    named = any("name" in r for r in rows)
    width = max((len(r.get("name", "")) for r in rows), default=0)
    print(head + (f"  {'mode name':<{width}}" if named else "") + "  dominant DOF (energy share)")
    for r in rows:
        line = f"{r['mode']:>4} {r['frequency_hz']:>9.3f}"
        if reference is not None:
            line += f" {r['paper_hz']:>10.2f} {r['difference_hz']:>+9.4f}"
        if named:
            line += f"  {r.get('name', ''):<{width}}"
        print(line + f"  {r['dominant_dof']} ({r['dominant_label']}, {100 * r['energy_share']:.0f}%)")
    print("energy share: the dominant DOF's part of the mode's kinetic energy (DOF i has "
          "Re(conj(v_i) (M v)_i) of v^H M v)")
    return 0


def _safe_write(path: Path, text: str, force: bool) -> None:
    from ._safe_io import write_file

    try:
        write_file(path, text, overwrite=force)
    except FileExistsError:
        raise FileExistsError(f"{path} exists; use --force to overwrite it") from None


def cmd_errata(args) -> int:
    """``aircraft-ss errata``: the errata with their frequency tables (Markdown).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`build_parser`).

    Returns
    -------
    int
        Exit status, 0.
    """
    from .errata import errata_markdown

    text = errata_markdown()
    if args.out is not None:
        _safe_write(Path(args.out), text, args.force)
        print(f"wrote {args.out}")
    else:
        print(text)
    return 0


def cmd_report(args) -> int:
    """``aircraft-ss report``: write the paper-reproduction report (:func:`aircraft_ss.reporting.report.write_report`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (see :func:`build_parser`).

    Returns
    -------
    int
        Exit status, 0.
    """
    from ..model.shipped import load_model
    from .report import write_report

    def progress(line: str) -> None:
        print(f"aircraft-ss report: {line}", file=sys.stderr, flush=True)

    progress = None if args.quiet else progress
    band = getattr(args, "band", "auto")
    if band == "all":
        band = None
    elif band != "auto":
        try:
            band = float(band)
        except ValueError:
            raise ValueError(f"--band: expected 'auto', 'all' or a frequency in Hz, got {band!r}") from None
    dt = getattr(args, "dt", None)
    workers = getattr(args, "workers", None)
    if getattr(args, "model", None) is not None:
        index = write_report(args.out, force=args.force, model=load_model(args.model, "full"),
                             progress=progress, dt=dt, band=band, workers=workers)
        print(f"wrote the report on {args.model}: {index}")
        return 0
    index = write_report(args.out, force=args.force, progress=progress, dt=dt, band=band, workers=workers)
    print(f"wrote the reproduction report: {index}")
    return 0


def cmd_comfort(args) -> int:
    """Run ``aircraft-ss comfort``: print the ride-comfort verdict.

    Parameters
    ----------
    args : argparse.Namespace
        ``roughness_class`` (str), ``speed`` (m/s), ``weighting`` (str),
        ``json`` (bool), ``model`` (a description file or None) and
        ``occupant`` (a name or None: every occupant of the model, one
        verdict each).

    Returns
    -------
    int
        Exit status 0.

    Notes
    -----
    The numbers are those of :func:`aircraft_ss.comfort.verdict.comfort_verdict`,
    :math:`a_w = [\\int |W_k H|^2 G_d(f/V)/V\\,df]^{1/2}`.

    Examples
    --------
    >>> args = argparse.Namespace(roughness_class="C", speed=10.0, weighting="Wk",
    ...                           json=False, model=None, occupant=None)
    >>> cmd_comfort(args)             # doctest: +ELLIPSIS
    Ride comfort: ISO 8608 class C runway at 10 m/s ...
    0
    """
    from ..comfort.verdict import comfort_verdict
    from ..model.shipped import load_model, paper_model

    model = load_model(args.model, "full") if getattr(args, "model", None) is not None else paper_model()
    name = getattr(args, "occupant", None)
    names = [model.topology.occupant(name).name] if name is not None else [
        o.name for o in model.topology.occupants] or [None]
    verdicts = [comfort_verdict(model, args.roughness_class, args.speed,
                                getattr(args, "weighting", "Wk"), occupant=o) for o in names]
    if args.json:
        out = verdicts[0][0] if len(verdicts) == 1 else {"occupants": [v for v, _ in verdicts]}
        print(json.dumps(out, indent=2))
        return 0
    for k, (v, bc) in enumerate(verdicts):
        if k:
            print()
        _print_verdict(v, bc, len(verdicts) > 1)
    return 0


def _print_verdict(v, bc, named):
    dom = bc.dominant
    rows = [
        ("ISO 8608 class", v["roughness_class"]),
        ("speed", f"{v['speed_m_s']:g} m/s ({3.6 * v['speed_m_s']:.3g} km/h)"),
        (f"seat a_w ({v['weighting']})", f"{v['seat_a_w_m_s2']:.3g} m/s^2"),
        ("comfort (ISO 2631-1 Annex C)", v["comfort"]),
        ("head r.m.s. (unweighted)", f"{v['head_rms_unweighted_m_s2']:.3g} m/s^2"),
        ("dominant mode", f"{dom.label} ({100 * dom.share:.0f}% of a_w^2, see below)"),
        (f"|{v['weighting']}| >= 1 band", f"{v['band_hz'][0]:.2f}-{v['band_hz'][1]:.2f} Hz"),
        ("undamped modes in band", ", ".join(
            f"#{m}" for m in v["undamped_modes_in_band"]) or "none"),
        ("damped modes in band", ", ".join(
            f"#{m}" for m in v["damped_pairs_in_band"]) or "none"),
    ]
    if v["weighting"] != "Wk":
        rows.append(("note", f"{v['weighting']} on the vertical seat acceleration is not "
                             "ISO 2631-1's choice (Wk is): non-standard"))
    whose = f" of the {v['occupant']}" if named else ""
    print(f"Ride comfort{whose}: ISO 8608 class {v['roughness_class']} runway at "
          f"{v['speed_m_s']:g} m/s (one track, 0.5-80 Hz)")
    for k, val in rows:
        print(f"  {k:<30}{val}")
    print(f"  note: {100 * dom.share:.0f}% of a_w^2 is the dominant mode's share of the "
          f"{v['weighting']}-weighted mean square\n"
          f"        of the seat acceleration (a_w^2 = {v['seat_a_w_m_s2'] ** 2:.3g} m^2/s^4); the "
          "modes' shares sum to 100%,\n        and a share above 100% means other modes cancel part of it")


def add_comfort_parser(subparsers):
    """Add the ``comfort`` command to an ``argparse`` sub-parser set.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The result of ``parser.add_subparsers()``.

    Returns
    -------
    argparse.ArgumentParser
        The ``comfort`` parser (``--class``, ``--speed`` in m/s,
        ``--weighting``, ``--model``, ``--occupant``, ``--json``), bound to
        :func:`cmd_comfort`.

    Notes
    -----
    The command prints :func:`aircraft_ss.comfort.verdict.comfort_verdict`,
    :math:`a_w = [\\int |W_k H|^2 G_d(f/V)/V\\,df]^{1/2}`.

    Examples
    --------
    >>> parser = argparse.ArgumentParser(prog="aircraft-ss")
    >>> p = add_comfort_parser(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["comfort", "--class", "B", "--speed", "20"])
    >>> args.roughness_class, args.speed, args.json
    ('B', 20.0, False)
    """
    from ..comfort import weightings
    from ..excitation.profiles import ISO8608_CLASSES

    p = subparsers.add_parser(
        "comfort", help="ride comfort (ISO 2631-1) taxiing on an ISO 8608 random runway")
    p.add_argument("--class", dest="roughness_class", default="C",
                   choices=sorted(ISO8608_CLASSES) + sorted(c.lower() for c in ISO8608_CLASSES),
                   metavar="CLASS", help="ISO 8608 roughness class A-H (default C)")
    p.add_argument("--speed", type=float, default=10.0, help="taxi speed in m/s (default 10)")
    p.add_argument("--weighting", default="Wk", choices=sorted(weightings.WEIGHTINGS),
                   help="ISO 2631-1 weighting of the seat acceleration (default Wk)")
    p.add_argument("--model", help="a model description file (TOML); default: the paper model")
    p.add_argument("--occupant", metavar="NAME",
                   help="the occupant whose seat is rated (default: every occupant, one verdict each)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_comfort)
    return p


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``aircraft-ss``.

    Returns
    -------
    argparse.ArgumentParser
        With the sub-commands ``modes``, ``mass``, ``errata``, ``report`` and ``comfort``.

    Examples
    --------
    >>> build_parser().parse_args(["modes", "--variant", "pilot"]).variant
    'pilot'
    """
    parser = argparse.ArgumentParser(
        prog="aircraft-ss",
        description="Ride dynamics of an aircraft with its pilot on board (SI units).")
    from .._version import __version__

    parser.add_argument("--version", action="version", version=f"aircraft-ss {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="show the full traceback of an error instead of one line")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("modes", help="natural frequencies and dominant DOFs")
    p.add_argument("--variant", choices=VARIANTS, default="full")
    p.add_argument("--model", help="a model description file (TOML); default: the paper model")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_modes)

    p = sub.add_parser("mass", help="total mass, centre of gravity and inertias (weight and balance)")
    p.add_argument("--variant", choices=VARIANTS, default="full")
    p.add_argument("--model", help="a model description file (TOML); default: the paper model")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_mass)

    p = sub.add_parser("errata", help="the paper's errata with the frequency tables (Markdown)")
    p.add_argument("--out", help="write to this file instead of printing")
    p.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    p.set_defaults(func=cmd_errata)

    p = sub.add_parser("report", help="write the paper-reproduction report")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--force", action="store_true",
                   help="write into a non-empty directory that is not an earlier report")
    p.add_argument("--quiet", action="store_true",
                   help="no progress lines on stderr")
    p.add_argument("--model", help="a model description file (TOML): the same analyses for "
                                   "that model; default: the paper model and its reproduction")
    p.add_argument("--dt", type=float, default=None,
                   help="step (s) of the linear time runs; default 0.002")
    p.add_argument("--band", default="auto",
                   help="modes the time runs keep: 'auto' (default: up to the lowest cut within "
                        "5 %% on the ride outputs over 0.1-80 Hz that the step samples, the rest "
                        "residualised), a frequency in Hz, or 'all'")
    p.add_argument("--workers", type=int, default=None,
                   help="processes computing the sections side by side (1: in this process); "
                        "default the smaller of 2 and the number of cores")
    p.set_defaults(func=cmd_report)

    add_comfort_parser(sub)
    from .runway import add_runway_parser

    add_runway_parser(sub)
    return parser


def main(argv=None) -> int:
    """Entry point of the ``aircraft-ss`` console script.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0, or 2 after a one-line error message on stderr for a
        bad model file, a refused output file or directory, a bad value or
        any other failure (``--debug`` shows the traceback instead).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    problem = check_args(args)
    if problem is not None:
        print(f"aircraft-ss {args.command}: error: {problem}", file=sys.stderr)
        return 2
    if args.debug:
        return args.func(args)
    try:
        return args.func(args)
    except RecursionError:
        print("aircraft-ss: error: input nested too deeply (RecursionError); "
              "rerun with --debug for the traceback", file=sys.stderr)
        return 2
    except Exception as exc:   # every failure is one line and status 2, never a traceback
        text = " ".join(str(exc).split()) or type(exc).__name__
        if not isinstance(exc, (ValueError, OSError)):
            text = f"{type(exc).__name__}: {text} (rerun with --debug for the traceback)"
        print(f"aircraft-ss: error: {text}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
