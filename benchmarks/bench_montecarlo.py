"""Monte Carlo of sixty-second nonlinear taxi runs: serial, on a process pool, on a dask cluster.

Run from the repository root::

    python benchmarks/bench_montecarlo.py [--runs 1000] [--duration 60] [--workers 2] [--no-dask]

``aircraft_ss.nonlinear.monte_carlo`` of the paper model over ``--runs``
ISO 8608 class C runways (one seed each) at 20 m/s, 1 ms steps, at its
defaults (``method="auto"``: the compiled ETDRK4 kernel where numba is
installed, batches of 16 runs per task), timed

- serially (``executor=None``);
- on a ``concurrent.futures.ProcessPoolExecutor`` of ``--workers`` processes;
- on a dask ``LocalCluster`` of ``--workers`` worker processes of one thread
  each, through ``client.get_executor()`` and through the client itself (the
  plant scattered once, the runways sent to the workers directly); needs the
  ``[dask]`` extra; skipped with ``--no-dask`` or when dask is not installed.

The pool and the cluster are started and warmed (imports, numba's cached
kernel loaded, in every worker) before the clock starts; the runways are
made once beforehand (their time is printed). Each parallel result is
checked against the serial one (they must be equal: the batches are the
same). Printed: wall time, runs per second, the speed-up over the serial run
and its share of the ideal (the number of workers), and the load average.
With fewer than 1,000 runs the time of 1,000 is extrapolated linearly from
the measured rate (the runs are independent and alike), and says so.
Writes ``benchmarks/montecarlo.json`` with the date, machine, load average
and versions. On a machine that other work keeps busy a pool of 2 on 2
cores cannot reach 2x: say "measured under load" when quoting such a run.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run import environment, load_average  # noqa: E402

SPEED = 20.0


def _plant():
    from aircraft_ss.model import paper_model
    from aircraft_ss.nonlinear import GroundPlant

    return GroundPlant(paper_model())


def warm():
    """Import the package and run a short taxi in this process (numba's kernel loaded from its cache)."""
    from aircraft_ss.excitation import iso8608
    from aircraft_ss.nonlinear import monte_carlo

    monte_carlo(_plant(), [iso8608("C", 60.0, seed=0)], SPEED, 0.2)
    return os.getpid()


def figures(res):
    return np.column_stack([res.load_factor, res.pilot_peak, res.a_w, res.peak_strut_load])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--duration", type=float, default=60.0, help="run length (s)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--batch", type=int, default=16, help="runs per task (monte_carlo's batch)")
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--out", default=str(HERE / "montecarlo.json"))
    args = ap.parse_args(argv)

    from aircraft_ss.excitation import iso8608
    from aircraft_ss.nonlinear import monte_carlo

    env = environment()
    try:
        import dask

        env["versions"]["dask"] = dask.__version__
    except ImportError:
        env["versions"]["dask"] = None
    load0 = load_average()
    print(f"{env['machine']['cpu']}, {env['machine']['cores']} cores; load average {load0}")
    plant = _plant()
    warm()
    t0 = time.perf_counter()
    profiles = [iso8608("C", SPEED * args.duration + 50.0, seed=s) for s in range(args.runs)]
    t_profiles = time.perf_counter() - t0
    print(f"{args.runs} runways made in {t_profiles:.2f} s (not timed below)")

    def run(executor=None):
        t0 = time.perf_counter()
        res = monte_carlo(plant, profiles, SPEED, args.duration, batch=args.batch, executor=executor)
        return time.perf_counter() - t0, res

    rows = []
    t_serial, serial = run()
    rows.append({"how": "serial", "workers": 1, "wall_s": t_serial})
    print(f"serial: {t_serial:.1f} s ({serial.method})")
    ref = figures(serial)

    def agree(res):
        return float(np.abs(figures(res) - ref).max() / np.abs(ref).max())

    with ProcessPoolExecutor(args.workers, initializer=warm) as pool:
        list(pool.map(time.sleep, [0.5] * args.workers))       # every worker started and warmed
        t, res = run(pool)
    rows.append({"how": "process pool", "workers": args.workers, "wall_s": t, "difference": agree(res)})
    print(f"process pool of {args.workers}: {t:.1f} s")

    if not args.no_dask:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            print("dask.distributed is not installed (pip install 'aircraft_ss[dask]'): skipped")
        else:
            with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                client.run(warm)
                t, res = run(client.get_executor())
                rows.append({"how": "dask LocalCluster", "workers": args.workers, "wall_s": t,
                             "difference": agree(res)})
                print(f"dask LocalCluster of {args.workers}: {t:.1f} s")
                t, res = run(client)                # the plant scattered once, the runways direct
                rows.append({"how": "dask Client", "workers": args.workers, "wall_s": t,
                             "difference": agree(res)})
                print(f"dask Client of {args.workers} (scattered): {t:.1f} s")

    load1 = load_average()
    for r in rows:
        r["runs_per_s"] = args.runs / r["wall_s"]
        r["speedup"] = t_serial / r["wall_s"]
        r["efficiency"] = r["speedup"] / r["workers"]
        r["wall_1000_runs_s"] = r["wall_s"] * 1000 / args.runs
    busy = max(load0[0], load1[0]) > 0.5 * (os.cpu_count() or 1)
    print(f"\n{args.runs} taxi runs of {args.duration:g} s at 1 ms (paper model, ISO 8608 C, {SPEED:g} m/s), "
          f"{serial.method}, batches of {args.batch}:")
    print(f"{'':<20}{'workers':>8}{'wall s':>9}{'runs/s':>9}{'speed-up':>10}{'of ideal':>10}"
          f"{'1000 runs s':>13}{'differs':>10}")
    for r in rows:
        print(f"{r['how']:<20}{r['workers']:>8}{r['wall_s']:>9.1f}{r['runs_per_s']:>9.2f}{r['speedup']:>10.2f}"
              f"{100 * r['efficiency']:>9.0f}%{r['wall_1000_runs_s']:>13.0f}"
              f"{r.get('difference', 0.0):>10.1e}")
    if args.runs != 1000:
        print(f"(1000 runs: extrapolated linearly from {args.runs} measured runs)")
    print(f"load average: start {load0}, end {load1}" + ("  (measured under load)" if busy else ""))
    record = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        **env, "load_average": {"start": load0, "end": load1}, "measured_under_load": busy,
        "case": {"model": "paper", "runs": args.runs, "duration_s": args.duration, "dt_s": 1e-3,
                 "speed_m_s": SPEED, "runway": "ISO 8608 class C, one seed per run", "batch": args.batch,
                 "method": serial.method},
        "runways_made_s": t_profiles,
        "extrapolated_to_1000": args.runs != 1000,
        "rows": rows,
    }
    Path(args.out).write_text(json.dumps(record, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
