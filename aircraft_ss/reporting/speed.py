"""The recorded speed of aircraft_ss: one benchmark run, as a table.

Every speed figure the project states comes from one run of
``python benchmarks/run.py`` on a quiet machine: it writes
``benchmarks/results.json`` and the copy shipped with the package,
``aircraft_ss/data/benchmarks.json``, which the report reads. Nothing here
times anything: a table says when, where and under what load it was
measured, and which command measures it again.
"""

from __future__ import annotations

import json
from importlib import resources

__all__ = ["recorded_benchmarks", "speed_table"]

#: The benchmark run repeats a case until its rounds have taken this long (s) in all.
SHORT = 0.5


def recorded_benchmarks() -> dict | None:
    """The benchmark run shipped with the package, or None if there is none.

    Returns
    -------
    dict or None
        The results of ``python benchmarks/run.py`` as it recorded them: its
        ``date`` (ISO 8601, UTC), ``machine``, library ``versions``,
        ``load_average`` at the start and end, the ``repeats`` and, per case,
        the times ``ours_s`` and ``counterpart_s`` (s), their ``ratio``
        (counterpart over ours, -) and the largest ``agreement`` difference.

    Examples
    --------
    >>> results = recorded_benchmarks()
    >>> results is None or sorted(results)[:3] == ["cases", "date", "load_average"]
    True
    """
    try:
        text = resources.files("aircraft_ss").joinpath("data", "benchmarks.json").read_text("utf-8")
    except FileNotFoundError:
        return None
    return json.loads(text)


def _seconds(t: float) -> str:
    return f"{t * 1e3:.3g} ms" if t < 1.0 else f"{t:.3g} s"


def speed_table(results: dict) -> str:
    """The speed table (Markdown) of one benchmark run, with where and when it ran.

    Parameters
    ----------
    results : dict
        One run of ``python benchmarks/run.py``, as :func:`recorded_benchmarks`
        returns it.

    Returns
    -------
    str
        A sentence naming the command, date, machine, library versions, the
        repeats and the load average (and "measured under load" when it was
        above one per core), then one row per case: our time, the
        counterpart's time (ms or s), the ratio (counterpart over ours) and the
        largest difference between the two results.

    Examples
    --------
    >>> results = {"date": "2026-01-01T00:00:00+00:00", "quick": False, "repeats": 3,
    ...            "machine": {"cpu": "x86", "cores": 2},
    ...            "versions": {"python": "3.11", "numpy": "2", "scipy": "1", "control": "0.10"},
    ...            "load_average": {"start": [0.5], "end": [0.6]},
    ...            "cases": {"a": {"what": "a case", "ours": "ours", "counterpart": "theirs",
    ...                            "ours_s": 0.01, "counterpart_s": 0.2, "ratio": 20.0,
    ...                            "agreement": 1e-12, "agreement_measure": "relative"}}}
    >>> print(speed_table(results).splitlines()[-1])
    | a case | ours: 10 ms | theirs: 200 ms | 20x | 1.0e-12 (relative) |
    """
    env = results["machine"]
    v = results["versions"]
    la = results["load_average"]
    loaded = max(la["start"][0], la["end"][0]) > (env["cores"] or 1)
    lines = [f"Measured by `python benchmarks/run.py{' --quick' if results['quick'] else ''}` on "
             f"{results['date'][:10]}: {env['cpu']}, {env['cores']} cores; Python {v['python']}, "
             f"NumPy {v['numpy']}, SciPy {v['scipy']}, python-control {v['control']}"
             + (f", numba {v['numba']}" if v.get("numba") else "")
             + f"; best of {results['repeats']} (more for cases under {SHORT:g} s), each case interleaved "
             "with its counterpart in one run; "
             f"load average {la['start'][0]:g} at the start, {la['end'][0]:g} at the end"
             + (" (measured under load: recorded with --force)." if loaded else ".")
             + " The ratio is the counterpart's time over ours, or a target's over ours (at least 1 "
               "meets it).",
             "",
             "| case | aircraft_ss | counterpart | ratio | largest difference |",
             "|---|---:|---:|---:|---:|"]
    for c in results["cases"].values():
        diff = "" if c["agreement"] is None else f"{c['agreement']:.1e} ({c['agreement_measure']})"
        other = (f"target: under {_seconds(c['counterpart_s'])}" if c.get("kind") == "target"
                 else f"{c['counterpart']}: {_seconds(c['counterpart_s'])}")
        lines.append(f"| {c['what']} | {c['ours']}: {_seconds(c['ours_s'])} | {other} | "
                     f"{c['ratio']:.3g}x | {diff} |")
    return "\n".join(lines)
