"""Time aircraft_ss.algorithms.fastresponse against python-control on the flexible-fuselage plant.

Run from the repository root::

    python benchmarks/bench_flexible.py [--repeats 3]

The plant is ``aircraft_ss.model.shipped.flexible_model().to_statespace()``: 46 DOF
(92 states; ten beam elements, pilot and three passengers), 6 inputs. Cases
(best of ``--repeats`` runs each, wall clock, ``time.perf_counter``):

- frequency response of every input/output pair at 10,000 frequencies
  (0.01-100 Hz) against ``control.frequency_response``;
- a 100 s run sampled at 1 kHz (100,001 samples, every input random) against
  ``control.forced_response``;
- undamped modes (``Model.modes``, names included) against ``control.damp``
  of the undamped plant.

The difference is the largest difference per channel over the largest
reference magnitude of that channel.
"""

import argparse
import os
import time

import control
import numpy as np

from aircraft_ss.algorithms.fastresponse import (
    COND_MAX,
    eigenvector_condition,
    modal_forced_response,
    modal_frequency_response,
)
from aircraft_ss.model.shipped import flexible_model


def rel_err(a, b):
    """Largest difference per channel over the channel's largest reference magnitude."""
    a, b = np.asarray(a), np.asarray(b)
    a = a.reshape(a.shape[0], -1) if a.ndim > 1 else a[None]
    b = b.reshape(b.shape[0], -1) if b.ndim > 1 else b[None]
    scale = np.abs(b).max(axis=1, keepdims=True)
    scale[scale == 0] = 1.0
    return float(np.max(np.abs(a - b) / scale))


def best_time(func, repeats):
    """Smallest wall time (s) of `repeats` calls, and the last result."""
    best, result = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = func()
        best = min(best, time.perf_counter() - start)
    return best, result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="runs per timing (default 3)")
    args = parser.parse_args(argv)
    model = flexible_model()
    sys = model.to_statespace()
    print(f"plant: flexible_model(), {model.n} DOF, {sys.nstates} states, {sys.ninputs} inputs, "
          f"{sys.noutputs} outputs")
    cond = eigenvector_condition(sys)
    print(f"  cond(V) = {cond:.3g} (modal route if <= {COND_MAX:.0e}: "
          f"{'yes' if cond <= COND_MAX else 'no, fallback'})")
    rows = []
    omega = 2 * np.pi * np.geomspace(0.01, 100.0, 10_000)
    t_ours, ours = best_time(lambda: modal_frequency_response(sys, omega), args.repeats)
    t_ref, ref = best_time(lambda: control.frequency_response(sys, omega), args.repeats)
    rows.append(("frequency response, 10,000 freqs", t_ours, t_ref,
                 rel_err(np.asarray(ours.complex), np.asarray(ref.complex))))
    rng = np.random.default_rng(0)
    T = np.linspace(0.0, 100.0, 100_001)
    U = 1e-2 * rng.standard_normal((sys.ninputs, T.size))
    t_ours, ours = best_time(lambda: modal_forced_response(sys, T, U), args.repeats)
    t_ref, ref = best_time(lambda: control.forced_response(sys, T, U), args.repeats)
    rows.append(("forced response, 100 s at 1 kHz", t_ours, t_ref,
                 max(rel_err(ours.outputs, ref.outputs), rel_err(ours.states, ref.states))))
    undamped = model.to_statespace(damping=False)
    t_ours, modes = best_time(lambda: model.modes(), args.repeats)
    t_ref, ref = best_time(lambda: control.damp(undamped, doprint=False), args.repeats)
    rows.append(("undamped modes, named", t_ours, t_ref,
                 float(np.max(np.abs(np.sort(modes.omega) - np.sort(np.asarray(ref[0]))[::2])
                              / modes.omega.max()))))
    print()
    print(f"load average at the end: {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs "
          f"(wall clock, best of {args.repeats})")
    print(f"{'case':34s} {'ours [ms]':>10s} {'control [ms]':>13s} {'speed-up':>9s} {'max rel diff':>13s}")
    for name, mine, theirs, diff in rows:
        print(f"{name:34s} {1e3 * mine:10.1f} {1e3 * theirs:13.1f} {theirs / mine:8.1f}x {diff:13.1e}")


if __name__ == "__main__":
    main()
