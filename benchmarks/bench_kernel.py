"""The compiled ETDRK4 kernel of aircraft_ss.nonlinear against its arithmetic limit.

Run from the repository root (numba installed, the ``[fast]`` extra)::

    python benchmarks/bench_kernel.py [--seconds 20] [--runs 16] [--repeats 3] [--closed-loop-seconds 5]

A taxi run of the paper model (ISO 8608 class C at 20 m/s, 1 ms steps) by
the fused kernel (``aircraft_ss.nonlinear._kernels.run_fused``): one run,
and ``--runs`` runs in one call (8 in lockstep), time per run and step.

The arithmetic limit it is compared with is what the step must compute at
the best rate this machine reaches on it, measured in the same process:

- the flops of the step's products (the fused matrices as the kernel
  multiplies them; the count of the chain of products that ETDRK4 on numpy
  computes is printed beside it) at the rate of one batched BLAS call on
  the same data (the state and runway of 8192 steps times the fused
  (34, 58) matrix: ``dgemm`` on one thread);
- the gear laws' transcendental functions (one power and one tanh per gear
  and stage: 4 stages of 3 gears) at their throughput in a tight compiled
  loop.

Then ``closed_loop_run`` of an LQR design saturating at 10 kN over
``--closed-loop-seconds`` (default 5 s), whole call (step matrices and
post-processing included): ETDRK4 by the kernel, ETDRK4 on numpy, and the
waveform method (the default without numba).

Times are CPU times of this process (best of ``--repeats``; the wall times
are printed too): on a loaded machine the wall time counts the time other
processes hold the core, the CPU time much less of it. Writes
``benchmarks/kernel.json`` with the date, machine, load average and
versions. Say "measured under load" when quoting a loaded run.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run import environment, load_average  # noqa: E402


def best(fun, repeats):
    """Best CPU time and best wall time (s) of ``repeats`` calls."""
    cpu, wall = math.inf, math.inf
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        fun()
        cpu, wall = min(cpu, time.process_time() - c0), min(wall, time.perf_counter() - t0)
    return cpu, wall


def transcendental_pair_time(repeats):
    """CPU time (s) of one power and one tanh in a tight compiled loop, as the gear law takes them."""
    import numba

    @numba.njit
    def loop(it, x, e):
        s = 0.0
        for _ in range(it):
            for j in range(x.size):
                s += (1.0 / x[j]) ** e[j] + math.tanh(x[j] - 1.0)
        return s

    x, e = np.linspace(1.01, 1.5, 12), np.full(12, 1.3)
    loop(10, x, e)
    it = 50_000
    cpu, _ = best(lambda: loop(it, x, e), repeats)
    return cpu / (it * x.size)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0, help="simulated time per run (s)")
    ap.add_argument("--runs", type=int, default=16, help="runs in the batched call")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--closed-loop-seconds", type=float, default=5.0,
                    help="simulated time of the closed-loop runs (s); 0 skips them")
    ap.add_argument("--out", default=str(HERE / "kernel.json"))
    args = ap.parse_args(argv)

    from aircraft_ss.excitation import iso8608
    from aircraft_ss.model import paper_model
    from aircraft_ss.nonlinear import GroundPlant
    from aircraft_ss.nonlinear import _kernels as K
    from aircraft_ss.nonlinear import integrators as I
    from aircraft_ss.nonlinear.scenarios import runway_inputs

    if K.compiled("etdrk4") is None:
        sys.exit("numba is not installed (pip install 'aircraft_ss[fast]')")
    env = environment()
    load0 = load_average()
    print(f"{env['machine']['cpu']}, {env['machine']['cores']} cores; load average {load0}")
    plant = GroundPlant(paper_model())
    V, dt, T, B = 20.0, 1e-3, args.seconds, args.runs
    N = int(round(T / dt))
    th = np.arange(2 * N + 1) * dt / 2
    R = np.stack([runway_inputs(plant, iso8608("C", V * T + 50.0, seed=s), V * th, V)[0] for s in range(B)],
                 axis=1)
    RD = np.ascontiguousarray((R[2::2] - R[:-2:2]) / dt)
    n, g, ng = plant.model.n, len(plant.laws), R.shape[-1]
    m = 2 * n
    st = I._stepper(plant, dt)
    Pw, Pwr, Pwrd, off, G = I._gear_projections(plant, m)
    M = K.fused_matrices(I._Columns(st, 2 * g), Pw, Pwr, Pwrd)
    MY, MS, Mu, Ma, Mb, Mc = M
    EX = np.zeros(R.shape[:2] + (0,))
    CdF = np.zeros((2 * g, 0))
    nw, p = off.size, Mu.shape[0]

    def kernel(b):
        out = np.zeros((N + 1, b, m))
        return lambda: K.run_fused(np.zeros((b, m)), R[:, :b], RD[:, :b], EX[:, :b], M, off, G, CdF, 0.0, out)

    kernel(1)()                                         # compile (cached)
    one_cpu, one_wall = best(kernel(1), args.repeats)
    many_cpu, many_wall = best(kernel(B), args.repeats)
    one, many = one_cpu / N, many_cpu / (N * B)

    # numpy ETDRK4 on the same run, for reference (2 s of it)
    Nn = min(N, 2000)
    Rn = R[:2 * Nn + 1, :1]
    np_cpu, _ = best(lambda: I.integrate(plant, np.zeros((1, m)), dt, Rn, method="etdrk4", engine="numpy"),
                     1)
    numpy_step = np_cpu / Nn

    # the step's flops: the fused products as the kernel multiplies them ...
    mac_fused = MY.size + MS.size + Mu.size + nw * p + Ma.size + Mb.size + Mc.size
    # ... and the chain ETDRK4 on numpy computes (aircraft_ss.algorithms.expint.ETDRK4._run):
    # Ha, Hb, Hc twice; Y E2, a E2, Y E, F1 E2; Nu Q, Na Q, (2 Nb - Nu) Q; Nu f1, (Na + Nb) f2, Nc f3;
    # each of the 4 remainders: v = w + F r, then the gear kinematics (4 g products of n, 4 g of ng)
    mac_chain = 6 * ng * m + 4 * m * m + 6 * p * m + 4 * (n * ng + 4 * g * (n + ng))
    flops_fused, flops_chain = 2 * mac_fused, 2 * mac_chain

    # the rate of one batched BLAS call on the same data, and the laws' transcendentals
    Z = np.random.default_rng(1).normal(size=(8192, MY.shape[0] + MS.shape[0]))
    W = np.vstack([MY, MS])
    gemm_cpu, _ = best(lambda: Z @ W, max(5, args.repeats))
    gemm_rate = 2 * Z.shape[0] * W.shape[0] * W.shape[1] / gemm_cpu
    pair = transcendental_pair_time(args.repeats)
    n_pairs = 4 * g
    limit = flops_fused / gemm_rate + n_pairs * pair
    limit_flops_only = flops_fused / gemm_rate

    # the closed loop (an LQR design, saturating at 10 kN) by the kernel, by ETDRK4 on numpy, by waveform
    closed = {}
    if args.closed_loop_seconds > 0:
        from aircraft_ss.active import lqr_design
        from aircraft_ss.nonlinear import ActuatorLimits, closed_loop_run

        design, lim = lqr_design(plant.model), ActuatorLimits(force=10e3)
        rough = iso8608("C", V * args.closed_loop_seconds + 50.0, seed=8608)
        Tc = args.closed_loop_seconds
        for name, kw in (("numba", dict(method="etdrk4", engine="numba")),
                         ("numpy", dict(method="etdrk4", engine="numpy")), ("waveform", dict(method="waveform"))):
            closed_loop_run(plant, design, rough, V, 0.05, limits=lim, **kw)
            closed[name] = best(lambda kw=kw: closed_loop_run(plant, design, rough, V, Tc, limits=lim, **kw),
                                1 if name != "numba" else args.repeats)

    load1 = load_average()
    rows = [
        ("flops per step, fused (as the kernel multiplies)", f"{flops_fused}"),
        ("flops per step, the chain of ETDRK4 on numpy", f"{flops_chain}"),
        ("power + tanh pairs per step", f"{n_pairs}"),
        ("batched dgemm (8192 x 34) @ (34 x 58), one thread", f"{gemm_rate / 1e9:.1f} GFLOP/s"),
        ("one power + one tanh, tight compiled loop", f"{pair * 1e9:.1f} ns"),
        ("arithmetic limit per step (flops + transcendentals)", f"{limit * 1e9:.0f} ns"),
        ("  of which the flops", f"{limit_flops_only * 1e9:.0f} ns"),
        ("kernel, 1 run", f"{one * 1e9:.0f} ns per step = {one / limit:.1f}x the limit"),
        (f"kernel, {B} runs in one call", f"{many * 1e9:.0f} ns per run-step = {many / limit:.1f}x the limit"),
        ("ETDRK4 on numpy, 1 run", f"{numpy_step * 1e9:.0f} ns per step = {numpy_step / one:.0f}x the kernel"),
        (f"wall time: kernel 1 run, {T:g} s", f"{one_wall:.3f} s"),
        (f"wall time: kernel {B} runs, {T:g} s each", f"{many_wall:.3f} s"),
    ]
    for name, (cpu, wall) in closed.items():
        rows.append((f"closed_loop_run, LQR, {args.closed_loop_seconds:g} s, {name}",
                     f"{cpu:.3f} s CPU, {wall:.3f} s wall"))
    width = max(len(a) for a, _ in rows)
    print(f"paper model, {N} steps of {dt * 1e3:g} ms, CPU times (best of {args.repeats}):")
    for a, b in rows:
        print(f"  {a:<{width}}  {b}")
    print(f"load average at the end {load1}" + ("  (measured under load)" if max(load0[0], load1[0]) >
                                                   0.5 * (os.cpu_count() or 1) else ""))
    record = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        **env, "load_average": {"start": load0, "end": load1},
        "case": {"model": "paper", "steps": N, "dt_s": dt, "runs_batched": B, "runway": "ISO 8608 C, 20 m/s"},
        "flops_per_step_fused": flops_fused, "flops_per_step_chain": flops_chain,
        "transcendental_pairs_per_step": n_pairs,
        "gemm_flops_per_s": gemm_rate, "transcendental_pair_s": pair,
        "limit_step_s": limit, "limit_flops_only_step_s": limit_flops_only,
        "kernel_one_run_step_s": one, "kernel_batched_run_step_s": many,
        "numpy_etdrk4_step_s": numpy_step,
        "ratio_one_run_to_limit": one / limit, "ratio_batched_to_limit": many / limit,
        "wall_one_run_s": one_wall, "wall_batched_s": many_wall,
        "closed_loop_lqr": {"seconds_simulated": args.closed_loop_seconds,
                            **{k: {"cpu_s": c, "wall_s": w} for k, (c, w) in closed.items()}},
        "timing": "CPU time of this process, best of repeats",
    }
    Path(args.out).write_text(json.dumps(record, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
