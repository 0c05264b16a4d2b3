"""Benchmark: a 100,000-variant modal sweep against a plain Python loop.

Run with ``python benchmarks/bench_parametric.py`` (options: ``--variants``,
``--loop``, ``--repeat``). It is a script, not a test: timings depend on the
machine and its load.

The sweep varies the seat-suspension stiffness ``k_fs`` and the head mass
``m_h`` of the 11-DOF paper model together (a 1-D ordered path), and computes
the natural frequencies

- with :func:`aircraft_ss.analysis.sweeps.sweep` (one batched assembly, one batched
  eigensolver call; no tracking, no damping, then with tracking);
- with a plain loop of ``scipy.linalg.eigh(K, M)`` over models rebuilt one at
  a time by ``Model.with_values`` -- timed on a subset (``--loop`` variants,
  default 2,000, spread over the whole path) and scaled to the full count;
- with the same loop over matrices assembled beforehand (``eigh`` alone, the
  strictest comparison: it leaves the rebuild out of the loop).

It prints the best of ``--repeat`` runs of each, the ratios, and the largest
difference of the frequencies on the subset.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import scipy.linalg

from aircraft_ss import paper_model
from aircraft_ss.analysis.sweeps import sweep
from aircraft_ss.model.assembly import assemble
from aircraft_ss.model.description import parameter_matrix


def best_of(repeat, func):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = func()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", type=int, default=100_000)
    parser.add_argument("--loop", type=int, default=2_000, help="variants timed in the loop")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each timing (best kept)")
    args = parser.parse_args(argv)

    model = paper_model()
    N = args.variants
    params = {"k_fs": np.linspace(15.5e3, 62e3, N), "m_h": np.linspace(3.0, 6.0, N)}
    print(f"{N} variants of the {model.n}-DOF paper model: k_fs 15.5-62 kN/m and m_h 3-6 kg together")
    print(f"cores: {os.cpu_count()}, OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')}")

    t_ours, ours = best_of(args.repeat, lambda: sweep(model, params, damping_method=None, track=False))
    parts = ", ".join(f"{k} {v:.3f} s" for k, v in ours.timings.items())
    print(f"ours, no tracking      : {t_ours:8.3f} s  ({1e6 * t_ours / N:.2f} us/variant; {parts})")
    t_track, tracked = best_of(args.repeat, lambda: sweep(model, params, damping_method=None, track=True))
    print(f"ours, with MAC tracking: {t_track:8.3f} s  (tracking itself "
          f"{tracked.timings['track']:.3f} s; shapes make the solve "
          f"{tracked.timings['solve']:.3f} s)")
    t_damp, _ = best_of(args.repeat, lambda: sweep(model, params, damping_method="modal", track=True))
    print(f"ours, tracking + modal damping estimate: {t_damp:8.3f} s")

    subset = np.linspace(0, N - 1, min(args.loop, N)).astype(int)
    ks, ms = params["k_fs"][subset], params["m_h"][subset]

    def loop_rebuilt():
        out = np.empty((subset.size, model.n))
        for i, (k, m) in enumerate(zip(ks, ms)):
            variant = model.with_values(k_fs=k, m_h=m)
            w2 = scipy.linalg.eigh(variant.K, variant.M, eigvals_only=True)
            out[i] = np.sqrt(w2) / (2 * np.pi)
        return out

    t_loop, loop_f = best_of(args.repeat, loop_rebuilt)
    per = t_loop / subset.size
    print(f"loop, rebuilt models   : {t_loop:8.3f} s for {subset.size} variants = "
          f"{1e6 * per:.1f} us/variant -> {per * N:.1f} s extrapolated to {N}")

    a = assemble(model.description, ours_values(model, params, subset))

    def loop_eigh_only():
        out = np.empty((subset.size, model.n))
        for i in range(subset.size):
            out[i] = np.sqrt(scipy.linalg.eigh(a.K[i], a.M[i], eigvals_only=True)) / (2 * np.pi)
        return out

    t_eigh, eigh_f = best_of(args.repeat, loop_eigh_only)
    per_eigh = t_eigh / subset.size
    print(f"loop, eigh alone       : {t_eigh:8.3f} s for {subset.size} variants = "
          f"{1e6 * per_eigh:.1f} us/variant -> {per_eigh * N:.1f} s extrapolated")

    diff = np.abs(ours.frequencies_hz[subset] - loop_f).max()
    diff_rel = (np.abs(ours.frequencies_hz[subset] - loop_f) / loop_f).max()
    print(f"ratio (loop of rebuilt models / ours, no tracking): {per * N / t_ours:7.1f}x")
    print(f"ratio (loop of rebuilt models / ours, tracking)   : {per * N / t_track:7.1f}x")
    print(f"ratio (loop of eigh alone / ours, no tracking)    : {per_eigh * N / t_ours:7.1f}x")
    print(f"largest frequency difference on the subset: {diff:.2e} Hz "
          f"(relative {diff_rel:.1e}; eigh alone vs loop {np.abs(eigh_f - loop_f).max():.1e} Hz)")
    target = per * N / t_ours >= 30 and t_ours < 5.0
    print(f"targets (>= 30x the loop, < 5 s for {N}): {'met' if target else 'NOT met'}")


def ours_values(model, params, subset):
    """The parameter rows (N, n_parameters) of the subset, SI."""
    desc = model.description
    values = parameter_matrix(desc, subset.size)
    columns = list(desc.parameters)
    for name, v in params.items():
        for path in desc.resolve(name):
            values[:, columns.index(path)] = v[subset]
    return values


if __name__ == "__main__":
    main()
