"""Time the batched fixed-step integrators of aircraft_ss.nonlinear against scipy's solve_ivp.

Run from the repository root::

    python benchmarks/bench_nonlinear.py [--duration 60] [--reference 3] [--batch 16]

Case: the paper model on its nonlinear gears taxiing at 20 m/s over an
ISO 8608 class C runway (seed 1), ETDRK4 (the default), the waveform method
(numpy only) and RK4 at a fixed step of 1 ms (and 0.5 ms):

- one run with the compiled kernels (numba, the ``[fast]`` extra), if installed;
- one run and a batch of ``--batch`` runs (different seeds) with the numpy engine;
- ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-8, atol 1e-12) on the same
  right-hand side over the first ``--reference`` seconds (it is slow), and
  each method over the same seconds for the agreement (largest difference
  of each output over its peak: strut and tyre loads, strokes,
  pilot-station acceleration).

Ratios are of wall time per simulated second (best of ``--repeats``). The
machine's load changes the absolute times, not much the ratios.
"""

import argparse
import time

import numpy as np

from aircraft_ss import paper_model
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.nonlinear import GroundPlant, integrate, runway_inputs, taxi_reference
from aircraft_ss.nonlinear._kernels import compiled


def best(fun, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fun()
        times.append(time.perf_counter() - t0)
    return min(times), out


def inputs(plant, profile, speed, duration, dt):
    N = int(round(duration / dt))
    th = np.arange(2 * N + 1) * dt / 2
    R, RD = runway_inputs(plant, profile, speed * th, speed)
    return th, R[:, None], RD[:, None]


def agreement(plant, profile, speed, Y, t, ref):
    """Largest difference over peak, per output group, of states Y against solve_ivp's ``ref``."""
    R, RD = runway_inputs(plant, profile, speed * t, speed)
    pv = plant.model.point_vector(plant.model.topology.occupant().point)
    out = {}
    for name, Z in (("run", Y), ("ref", ref)):
        xdd, q = plant.accelerations(Z, R, RD)
        out[name] = {"strut load": q[4], "tyre load": q[5], "stroke": q[0], "pilot acc": xdd @ pv}
    return {k: float(np.abs(out["run"][k] - out["ref"][k]).max() / np.abs(out["ref"][k]).max())
            for k in out["ref"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0, help="RK4 run length (s)")
    ap.add_argument("--reference", type=float, default=3.0, help="solve_ivp run length (s)")
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--repeats", type=int, default=1)
    args = ap.parse_args()
    plant = GroundPlant(paper_model())
    speed = 20.0
    length = speed * args.duration + 20.0
    profiles = [runway.iso8608("C", length, seed=s) for s in range(1, args.batch + 1)]
    rows = []
    n2 = 2 * plant.model.n
    for method in ("etdrk4", "waveform", "rk4"):
        for dt in (1e-3, 5e-4):
            th, R, _ = inputs(plant, profiles[0], speed, args.duration, dt)
            y0 = np.zeros((1, n2))
            if method != "waveform" and compiled(method) is not None:
                integrate(plant, y0, dt, R[:41], method=method, engine="numba")  # compile (cached)
                t_nb, _ = best(lambda y0=y0, dt=dt, R=R, m=method: integrate(
                    plant, y0, dt, R, method=m, engine="numba"), args.repeats)
                rows.append((f"{method} numba, 1 run, dt {dt * 1e3:g} ms", t_nb, 1))
            if dt < 1e-3:
                continue
            t_np, _ = best(lambda y0=y0, dt=dt, R=R, m=method: integrate(
                plant, y0, dt, R, method=m, engine="numpy"), args.repeats)
            rows.append((f"{method} numpy, 1 run, dt {dt * 1e3:g} ms", t_np, 1))
            RB = np.stack([inputs(plant, p, speed, args.duration, dt)[1][:, 0] for p in profiles], axis=1)
            t_b, _ = best(lambda dt=dt, RB=RB, m=method: integrate(
                plant, np.zeros((args.batch, n2)), dt, RB, method=m, engine="numpy"), args.repeats)
            rows.append((f"{method} numpy, {args.batch} runs, dt {dt * 1e3:g} ms", t_b, args.batch))
    tr = np.arange(int(round(args.reference / 1e-3)) + 1) * 1e-3
    t_ref, ref = best(lambda: taxi_reference(plant, profiles[0], speed, tr), 1)
    per_ref = t_ref / args.reference
    print(f"taxi, ISO 8608 class C, {speed:g} m/s; runs over {args.duration:g} s, "
          f"solve_ivp (RK45, rtol 1e-8) over {args.reference:g} s: {t_ref:.2f} s")
    print(f"{'case':<38}{'wall s':>9}{'s per run':>11}{'per sim. s':>12}{'x solve_ivp':>13}")
    for name, t, runs in rows:
        per = t / runs / args.duration
        print(f"{name:<38}{t:>9.3f}{t / runs:>11.3f}{per:>12.4f}{per_ref / per:>13.1f}")
    # how far from the limit: the arithmetic of one ETDRK4 step at the rate of one large numpy
    # matrix product on this machine. Per step: four m x m products (E, E2 twice, F1 E2), six
    # of the remainder (Q three times, f1, f2, f3), six of the runway forcing (Ha, Hb, Hc,
    # twice); per remainder evaluation (four): the true rates (F r) and the strokes and
    # tyre compressions with their rates (2 g coordinates from n displacements and n rates)
    m, p, g2 = n2, 2 * len(plant.laws) + 1 + len(plant.model.actuators), 2 * len(plant.laws)
    ng, n = len(plant.model.ground_inputs), plant.model.n
    flops = 2 * (4 * m * m + 6 * p * m + 6 * ng * m + 4 * (n * ng + 2 * g2 * n))
    A = np.random.default_rng(0).normal(size=(2000, 2000))
    t_mm, _ = best(lambda: A @ A, 3)
    rate = 2 * 2000 ** 3 / t_mm
    t_floor = flops * args.duration / 1e-3 / rate
    t_etd = min(t for name, t, runs in rows if name.startswith("etdrk4 numba, 1 run, dt 1 ms")) \
        if compiled("etdrk4") is not None else float("nan")
    print(f"limit: {flops} flops per ETDRK4 step; at {rate / 1e9:.1f} GFlop/s (a 2000x2000 numpy "
          f"matrix product) the {args.duration:g} s run is {t_floor:.3f} s of arithmetic; the compiled "
          f"kernel takes {t_etd / t_floor:.1f}x that")
    for method in ("etdrk4", "waveform", "rk4"):
        for dt in (1e-3, 5e-4):
            th, R, _ = inputs(plant, profiles[0], speed, args.reference, dt)
            Y = integrate(plant, np.zeros((1, n2)), dt, R, method=method)[:, 0]
            k = int(round(1e-3 / dt))
            err = agreement(plant, profiles[0], speed, Y[::k], tr, ref)
            print(f"agreement with solve_ivp, {method}, dt {dt * 1e3:g} ms (max difference / peak): "
                  + ", ".join(f"{k} {v:.1e}" for k, v in err.items()))


if __name__ == "__main__":
    main()
