"""Time one update of the live explorer (``aircraft_ss.explore``) on the paper model.

Run from the repository root (needs the ``[explore]`` extra, ipywidgets)::

    python benchmarks/bench_explorer.py [--repeats 20] [--threads 2]

An update is what one slider move costs on the kernel: the model
reassembled with the new value (``Model.with_values``), the floor-to-head
transmissibility, the damped modes, the random-runway seat and head figures
(one-track runway response through the batched modal frequency response,
ISO 2631-1 ``Wk``), and the two SVG figures and the readout written. The
slider is moved through ``--repeats`` different values of each of three
names (a seat stiffness, a gear damping, an occupant mass, found from the
model's roles); the table gives the median and the largest update, and the
parts of the median update. The browser's drawing of the SVG is not
counted (it is the browser's, not the kernel's).

``--threads`` caps the BLAS/OpenMP threads (default 2: the 2-core target).
"""

import argparse
import os
import statistics
import sys
import time


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20, help="slider values per name (default 20)")
    parser.add_argument("--threads", type=int, default=2, help="BLAS threads (default 2)")
    args = parser.parse_args(argv)
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = str(args.threads)

    import numpy as np

    from aircraft_ss import paper_model
    from aircraft_ss.analysis.freevibration import damped_modes
    from aircraft_ss.analysis.transmissibility import floor_to_head
    from aircraft_ss.comfort.randomrunway import random_runway_rms
    from aircraft_ss.reporting.explorer import BODE_OMEGA, default_symbols, explore

    model = paper_model()
    groups = default_symbols(model)
    names = [groups["seat"][0], groups["gears"][1], groups["masses"][-1]]
    ex = explore(model)
    times = []
    for name in names:
        s = ex.sliders[name]
        for v in np.geomspace(ex.start[name] / 2, ex.start[name] * 2, args.repeats):
            s.value = float(v)
            times.append(ex.update_seconds)
        s.value = ex.start[name]

    def best(f, n=args.repeats):
        ts = []
        for _ in range(n):
            t0 = time.perf_counter()
            f()
            ts.append(time.perf_counter() - t0)
        return statistics.median(ts)

    m = ex.current_model()
    parts = {
        "with_values": best(lambda: model.with_values(**{names[0]: ex.start[names[0]] * 1.1})),
        "floor_to_head": best(lambda: floor_to_head(m, BODE_OMEGA)),
        "damped_modes": best(lambda: damped_modes(m)),
        "random_runway_rms": best(lambda: random_runway_rms(m, "C", 10.0, attribution="bins")),
        "figures (SVG)": best(ex._draw),
    }
    print(f"explorer update, paper model, {len(ex.sliders)} sliders, {len(times)} slider moves "
          f"({', '.join(names)}), {args.threads} BLAS threads, python {sys.version.split()[0]}")
    print(f"  median {statistics.median(times) * 1e3:7.1f} ms   largest {max(times) * 1e3:7.1f} ms"
          f"   (target: under 100 ms)")
    print("  parts (median):")
    for k, v in parts.items():
        print(f"    {k:<20}{v * 1e3:7.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
