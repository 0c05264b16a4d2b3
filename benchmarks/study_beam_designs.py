"""Every design kind on the beam models at the defaults: time, actuator, cut, tries, growth with the lag.

Run from the repository root::

    python benchmarks/study_beam_designs.py [--out benchmarks/beam_designs.json]

For the shipped flexible model and the test models ``beam_cabin`` and ``beam_tail``
(``tests/conftest.py``), builds the skyhook, LQR, LQG, H2 and H-infinity designs at their
defaults (``actuator="auto"``, ``band="auto"``) and, for comparison, the LQR, LQG and H2
designs for an ideal force source (``actuator=None``). Printed per design: the wall time
of its construction, whether it was designed with the actuator, the cut of its design
plant (Hz) and how many design plants the search tried, and the largest real part of its
loop with the 10 ms actuator lag of the nonlinear closed loop
(``aircraft_ss.nonlinear.lagged_loop_growth``; negative: stable). Writes the figures, the
date, the machine, its load average and the versions to the JSON file.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
import warnings
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests"))

from run import environment, load_average  # noqa: E402


def _models():
    from conftest import BEAM_CABIN_TOML, BEAM_TAIL_TOML, model_from_toml

    from aircraft_ss.model import flexible_model

    return {"beam_cabin": model_from_toml(BEAM_CABIN_TOML, "beamcabin"),
            "beam_tail": model_from_toml(BEAM_TAIL_TOML, "beamtail"), "flexible": flexible_model()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(HERE / "beam_designs.json"))
    args = ap.parse_args(argv)

    from aircraft_ss.active import generalized_plant, h2_design, hinf_design, lqg_design, lqr_design, skyhook_design
    from aircraft_ss.nonlinear import lagged_loop_growth

    def build(kind, m):
        ideal = {"actuator": None} if kind.endswith("ideal") else {}
        kind = kind.split()[0]
        if kind == "skyhook":
            return skyhook_design(m)
        if kind in ("lqr", "lqg"):
            return (lqr_design if kind == "lqr" else lqg_design)(m, **ideal)
        return (h2_design if kind == "h2" else hinf_design)(generalized_plant(m, **ideal)).design

    load0 = load_average()
    rows = []
    for name, m in _models().items():
        kinds = ["skyhook", "lqr", "lqg", "h2", "hinf", "lqr ideal", "lqg ideal", "h2 ideal"]
        for kind in kinds:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t0 = time.perf_counter()
                d = build(kind, m)
                wall = time.perf_counter() - t0
            row = {"model": name, "design": kind, "wall_s": wall, "actuator": d.actuator is not None,
                   "cut_hz": d.reduction.f_max if d.reduction is not None else None,
                   "tries": d.parameters.get("design_tries"), "stable": d.stable,
                   "growth_10ms": lagged_loop_growth(d, 0.01)}
            rows.append(row)
            cut = f"{row['cut_hz']:.0f} Hz" if row["cut_hz"] else "-"
            print(f"{name:<11}{kind:<11}{wall:7.2f} s  actuator {'known' if row['actuator'] else 'ideal':<6}"
                  f"cut {cut:<8} tries {row['tries'] or '-':<3} growth with 10 ms {row['growth_10ms']:+.3g} 1/s",
                  flush=True)
    load1 = load_average()
    print(f"load average: start {load0}, end {load1}")
    record = {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
              **environment(), "load_average": {"start": load0, "end": load1}, "rows": rows}
    Path(args.out).write_text(json.dumps(record, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
