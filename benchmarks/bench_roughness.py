"""Time the runway roughness assessment on a 3 km profile sampled at 25 mm (120 001 points).

Run from the repository root::

    python benchmarks/bench_roughness.py [--speeds 20] [--workers 2] [--repeats 3] [--skip-nonlinear]

Cases (the issue's targets in brackets), the synthetic runway of
``aircraft_ss.roughness.synthetic_runway`` (ISO 8608 class A with a bump, a
dip and a ramp) and the paper model:

- IRI per 100 m plus a 12 ft straightedge [< 1 s together];
- the ISO 8608 fit (no target);
- the linear aircraft response at ``--speeds`` constant speeds from 10 to
  70 m/s, serial [< 5 s for 20 speeds];
- the nonlinear response (ETDRK4, 1 ms) at the same speeds on a process pool
  of ``--workers`` workers, as ``aircraft_ss.nonlinear.monte_carlo`` takes
  one [< 60 s for 20 speeds on 2 cores]; the pool is started and warmed
  (numba compiled in each worker) before the clock starts.

Printed: best wall time of ``--repeats`` (the nonlinear case once), its
ratio to the target (below 1 meets it), the CPU time of this process for the
serial cases (on a loaded machine the wall time is several times the CPU
time), the CPU time of the pool's workers (over all pooled cases, so an
upper bound of each), and the simulated time of the runs. The load average is
printed too.
The machine's load changes the absolute times; say "measured under load"
when quoting them. BLAS is limited to one thread per process (set before
numpy is imported): on a shared, loaded machine BLAS threads contend and the
linear runs' matrix products were four times slower with two threads.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402

import numpy as np  # noqa: E402

from aircraft_ss import paper_model  # noqa: E402
from aircraft_ss.excitation import runway_geometry  # noqa: E402
from aircraft_ss.roughness import classify, iri, runway_response, straightedge, synthetic_runway  # noqa: E402

CPU = {}


def best(fun, repeats):
    """Best wall time of ``repeats`` calls (s); the CPU time of this process for it in ``CPU``."""
    times = []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fun()
        times.append((time.perf_counter() - t0, time.process_time() - c0))
    wall, cpu = min(times)
    CPU[id(out)] = cpu
    return wall, out


def _warm(_):
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.nonlinear import GroundPlant, taxi_run

    taxi_run(GroundPlant(paper_model()), runway.step(0.0, 0.0, total_length=5.0), 10.0, duration=0.05)
    return 0


def row(name, seconds, target=None, extra="", cpu=None):
    ratio = f"{seconds / target:6.2f} of {target:g} s" if target else " " * 14
    cpu = f"cpu {cpu:7.3f} s" if cpu is not None else " " * 13
    print(f"{name:<44}{seconds:>9.3f} s   {ratio}   {cpu}   {extra}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=20)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--skip-nonlinear", action="store_true")
    args = ap.parse_args()

    profile = synthetic_runway(3000.0, 0.025)
    model = paper_model()
    speeds = np.linspace(10.0, 70.0, args.speeds)
    wheelbase = runway_geometry(model).wheelbase
    simulated = float(np.sum((profile.length + wheelbase) / speeds))
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"{profile.distance.size} points every {profile.spacing * 1e3:g} mm over {profile.length:g} m; "
          f"{args.speeds} speeds 10-70 m/s, {simulated:.0f} s simulated")

    t_iri, r = best(lambda: iri(profile, 100.0), args.repeats)
    t_se, s = best(lambda: straightedge(profile, "12 ft", "0.25 in"), args.repeats)
    row("IRI (per 100 m)", t_iri, extra=f"IRI {r.overall:.3f} m/km", cpu=CPU[id(r)])
    row("straightedge 12 ft", t_se, extra=f"max {s.max_deviation * 1e3:.2f} mm", cpu=CPU[id(s)])
    row("IRI + straightedge", t_iri + t_se, 1.0, cpu=CPU[id(r)] + CPU[id(s)])
    t_fit, f = best(lambda: classify(profile), args.repeats)
    row("ISO 8608 fit", t_fit, extra=f"class {f.roughness_class}", cpu=CPU[id(f)])

    t_lin, lin = best(lambda: runway_response(profile, model, speeds), args.repeats)
    row(f"linear response, {args.speeds} speeds, serial", t_lin, 5.0 * args.speeds / 20,
        extra=f"peak {max(x.pilot_peak for x in lin.runs) / 9.80665:.2f} g", cpu=CPU[id(lin)])
    before = os.times()
    with ProcessPoolExecutor(args.workers) as pool:
        list(pool.map(_warm, range(args.workers)))
        warm = os.times()
        t_pool, pooled = best(lambda: runway_response(profile, model, speeds, executor=pool), args.repeats)
        same = [x.pilot_peak for x in pooled.runs] == [x.pilot_peak for x in lin.runs]
        row(f"linear response, {args.speeds} speeds, {args.workers} workers", t_pool, 5.0 * args.speeds / 20,
            extra=f"same peaks as serial: {same}")

        if not args.skip_nonlinear:
            t0 = time.perf_counter()
            non = runway_response(profile, model, speeds, nonlinear=True, executor=pool)
            t_non = time.perf_counter() - t0
            row(f"nonlinear response, {args.speeds} speeds, {args.workers} workers", t_non,
                60.0 * args.speeds / 20, extra=f"peak {max(x.pilot_peak for x in non.runs) / 9.80665:.2f} g, "
                                               f"{1e3 * t_non / simulated:.1f} ms per simulated s")
    after = os.times()
    workers_cpu = (after.children_user + after.children_system) - (before.children_user + before.children_system)
    print(f"CPU time of the {args.workers} workers over all pooled cases (warm-up included): {workers_cpu:.1f} s "
          f"({workers_cpu / args.workers:.1f} s per worker; started {warm.elapsed - before.elapsed:.1f} s "
          "before the clock)")


if __name__ == "__main__":
    main()
