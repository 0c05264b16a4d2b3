"""Time aircraft_ss.algorithms.fastresponse against python-control on the 22-state plant.

Run from the repository root::

    python benchmarks/bench_responses.py [--repeats 5]

Cases (best of ``--repeats`` runs each, ``time.perf_counter``):

- frequency response of every input/output pair at 10,000 frequencies
  (0.01-100 Hz) against ``control.frequency_response``;
- a 100 s run sampled at 1 kHz (100,001 samples, every input random)
  against ``control.forced_response``;
- a 100 s taxi run at 1 kHz over an ISO 8608 class C runway at 10 m/s,
  ``aircraft_ss.taxi`` (delayed tyre inputs built, plant run) against
  ``control.forced_response`` of the same inputs.

The plant is ``aircraft_ss.paper_model().to_statespace()`` when the model
is available, else the random 22-state mechanical plant of the tests.  The
difference column uses the accuracy measure of the tests (largest
difference per channel over the largest reference magnitude of that
channel; see ``rel_err`` in ``tests/test_fastresponse.py``, reused here so
that both speak of the same number).
"""

import argparse
import importlib.util
import os
import pathlib
import time

import control
import numpy as np

from aircraft_ss.algorithms.fastresponse import (
    COND_MAX,
    eigenvector_condition,
    modal_forced_response,
    modal_frequency_response,
)

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _test_helpers():
    """The plant builder and accuracy measure of tests/test_fastresponse.py."""
    path = ROOT / "tests" / "test_fastresponse.py"
    spec = importlib.util.spec_from_file_location("_test_fastresponse", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def plant(which="auto"):
    """(StateSpace, description): the paper plant if available."""
    paper_model = None
    if which != "random":
        try:
            from aircraft_ss import paper_model
        except ImportError:
            try:
                from aircraft_ss.model import paper_model
            except ImportError:
                if which == "paper":
                    raise
    if paper_model is not None:
        return (paper_model().to_statespace(),
                "paper plant, aircraft_ss.paper_model().to_statespace()")
    return (_test_helpers().mechanical_plant(),
            "random 11-DOF mechanical plant of tests/test_fastresponse.py"
            + (" (aircraft_ss.paper_model not available)"
               if which == "auto" else ""))


def best_time(func, repeats):
    """Smallest wall time (s) of `repeats` calls, and the last result."""
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        result = func()
        best = min(best, time.perf_counter() - start)
    return best, result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5,
                        help="runs per timing, best is kept (default 5)")
    parser.add_argument("--plant", choices=("auto", "paper", "random"),
                        default="auto",
                        help="paper plant, random mechanical plant, or the "
                             "paper plant if available (default)")
    args = parser.parse_args(argv)
    rel_err = _test_helpers().rel_err

    sys, what = plant(args.plant)
    print(f"plant: {what}")
    print(f"  {sys.nstates} states, {sys.ninputs} inputs "
          f"({' '.join(sys.input_labels)}), {sys.noutputs} outputs")
    cond = eigenvector_condition(sys)
    print(f"  cond(V) = {cond:.3g} (modal route if <= {COND_MAX:.0e}: "
          f"{'yes' if cond <= COND_MAX else 'no, fallback'})")

    rows = []

    omega = 2 * np.pi * np.geomspace(0.01, 100.0, 10_000)
    t_ours, ours = best_time(
        lambda: modal_frequency_response(sys, omega), args.repeats)
    t_solve, solve = best_time(
        lambda: modal_frequency_response(sys, omega, method="solve"),
        args.repeats)
    t_ref, ref = best_time(
        lambda: control.frequency_response(sys, omega), args.repeats)
    href = np.asarray(ref.complex)
    rows.append(("frequency response, 10,000 freqs", t_ours, t_ref,
                 rel_err(ours.complex, href)))
    rows.append(("  same, method='solve'", t_solve, t_ref,
                 rel_err(solve.complex, href)))

    rng = np.random.default_rng(0)
    T = np.linspace(0.0, 100.0, 100_001)
    U = 1e-2 * rng.standard_normal((sys.ninputs, T.size))
    t_ours, ours = best_time(
        lambda: modal_forced_response(sys, T, U), args.repeats)
    t_ref, ref = best_time(
        lambda: control.forced_response(sys, T, U), args.repeats)
    rows.append(("forced response, 100 s at 1 kHz", t_ours, t_ref,
                 max(rel_err(ours.outputs, ref.outputs),
                     rel_err(ours.states, ref.states))))

    if what.startswith("paper"):
        # the case: a 100 s taxi run at 1 kHz over an ISO 8608 class C
        # runway at 10 m/s, aircraft_ss.taxi (delayed inputs built and the
        # plant run) against control.forced_response of the same inputs
        from aircraft_ss import paper_model, taxi
        from aircraft_ss.excitation import profiles as runway

        model = paper_model()
        profile = runway.iso8608("C", 1010.0, seed=1, spacing=0.01)
        t_ours, ours = best_time(lambda: taxi(model, profile, 10.0, t=T), args.repeats)
        ground = model.to_statespace()[:, ["r_n", "r_l", "r_r"]]
        U = np.asarray(ours.inputs)
        t_ref, ref = best_time(lambda: control.forced_response(ground, T, U), args.repeats)
        # one track: roll is zero by symmetry and holds rounding noise only
        # (~1e-16 rad); it is measured against pitch, the same unit
        y, yref = np.asarray(ours.outputs), np.asarray(ref.outputs)
        scale = np.abs(yref).max(axis=1, keepdims=True)
        labels = list(ours.output_labels)
        for suffix in ("", "_dot", "_ddot"):
            scale[labels.index("phi" + suffix)] = scale[labels.index("theta" + suffix)]
        rows.append(("taxi run, class C, 100 s at 1 kHz", t_ours, t_ref,
                     float(np.max(np.abs(y - yref) / scale))))

    print()
    print(f"load average at the end: {os.getloadavg()[0]:.2f} on "
          f"{os.cpu_count()} CPUs (timings are wall-clock, best of "
          f"{args.repeats})")
    print(f"{'case':34s} {'ours [ms]':>10s} {'control [ms]':>13s} "
          f"{'speed-up':>9s} {'max rel diff':>13s}")
    for name, mine, theirs, diff in rows:
        print(f"{name:34s} {1e3 * mine:10.1f} {1e3 * theirs:13.1f} "
              f"{theirs / mine:8.1f}x {diff:13.1e}")
    ratio = {name: theirs / mine for name, mine, theirs, _ in rows}
    freq = ratio["frequency response, 10,000 freqs"]
    taxi_ratio = ratio.get("taxi run, class C, 100 s at 1 kHz",
                           ratio["forced response, 100 s at 1 kHz"])
    print(f"targets: frequency response >= 10x: {'met' if freq >= 10 else 'NOT met'}; "
          f"100 s taxi run >= 5x: {'met' if taxi_ratio >= 5 else 'NOT met'}; "
          f"differences <= 1e-9: {'met' if max(r[3] for r in rows) <= 1e-9 else 'NOT met'}")


if __name__ == "__main__":
    main()
