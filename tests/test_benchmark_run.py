"""benchmarks/run.py: its checker catches a slowed sweep, and the README table is its JSON.

The checker is tested on itself: the quick sweep case is measured, floors are
set at a third of the measured ratio (so a loaded machine still passes), and
the same case run with a sweep slowed eightfold (monkeypatched) must fall
below its floor and make ``--check`` exit 1.
"""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from _package import benchmark_script

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench():
    yield benchmark_script("run.py", "benchmarks_run")
    sys.modules.pop("benchmarks_run", None)


@pytest.mark.slow
def test_check_fails_on_a_deliberately_slowed_sweep(bench, monkeypatch, tmp_path):
    from aircraft_ss.analysis import sweeps

    monkeypatch.setattr(bench, "QUICK_VARIANTS", 5000)     # the checker, not the sweep, on trial
    quiet = bench.run_cases(["sweep"], quick=True, repeats=2, only={"sweep"}, log=lambda *a: None)
    ratio = quiet["cases"]["sweep"]["ratio"]
    floors = tmp_path / "floors.toml"
    floors.write_text(f"[quick]\nsweep = {ratio / 3!r}\n")
    assert bench.check(quiet, bench.read_floors(floors)) == []

    real = sweeps.sweep

    def slowed(*args, **kwargs):
        for _ in range(7):
            real(*args, **kwargs)
        return real(*args, **kwargs)

    monkeypatch.setattr(sweeps, "sweep", slowed)
    slow = bench.run_cases(["sweep"], quick=True, repeats=1, only={"sweep"}, log=lambda *a: None)
    failed = bench.check(slow, bench.read_floors(floors))
    assert len(failed) == 1 and failed[0].startswith("sweep: ratio")
    # the command line says so by its exit code
    assert bench.main(["--check", "--quick", "--groups", "sweep", "--cases", "sweep", "--repeats", "1",
                       "--floors", str(floors)]) == 1


def test_check_reads_both_tables_and_skips_absent_cases(bench):
    results = {"quick": False, "cases": {"sweep": {"ratio": 0.5, "what": "w"},
                                         "frf22": {"ratio": 30.0, "what": "w"}}}
    floors = {"quick": {"sweep": 0.9}, "full": {"sweep": 0.4, "frf22": 40.0, "taxi_numba": 10.0}}
    assert bench.check(results, floors) == ["frf22: ratio 30 below its floor 40 (w)"]
    results["quick"] = True
    assert [m.split(":")[0] for m in bench.check(results, floors)] == ["sweep"]


def test_floors_name_every_case_and_only_cases(bench):
    floors = bench.read_floors()
    assert set(floors) == {"quick", "full"}
    for table in floors.values():
        assert set(table) <= set(bench.CASES)
        assert all(value > 0 for value in table.values())
    assert set(floors["full"]) == set(bench.CASES)
    # full size only: solve_ivp, the whole report, the nonlinear roughness run
    assert set(floors["quick"]) == set(bench.CASES) - {"taxi_solve_ivp", "report", "roughness_nonlinear"}


def test_readme_speed_table_is_the_recorded_json(bench):
    results = json.loads((ROOT / "benchmarks" / "results.json").read_text())
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert bench.readme_section(readme) == bench.readme_table(results)
    # and the table holds every recorded case with its ratio
    for case in results["cases"].values():
        assert f"| {case['ratio']:.3g}x |" in bench.readme_table(results)
    la = results["load_average"]
    loaded = max(la["start"][0], la["end"][0]) > results["machine"]["cores"]
    assert ("measured under load" in bench.readme_table(results)) == loaded


def test_rel_err_measures_each_channel_against_its_own_peak(bench):
    ref = np.array([[1.0, -2.0, 0.5], [1e-3, 0.0, 2e-3]])
    ours = ref + np.array([[2e-9, 0.0, 0.0], [0.0, 2e-12, 0.0]])
    assert bench.rel_err(ours, ref) == pytest.approx(1e-9)
