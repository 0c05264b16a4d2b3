"""The report's speed table: the recorded benchmark run, shipped with the package, never a stale copy."""

import json
from pathlib import Path

from aircraft_ss.reporting.speed import recorded_benchmarks, speed_table

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_results_are_the_recorded_json():
    """The report reads the copy in the package: it must be the run in benchmarks/results.json."""
    recorded = (ROOT / "benchmarks" / "results.json").read_bytes()
    assert (ROOT / "aircraft_ss" / "data" / "benchmarks.json").read_bytes() == recorded
    assert recorded_benchmarks() == json.loads(recorded)


def test_table_has_a_row_per_case_with_its_ratio_and_says_when_loaded():
    results = recorded_benchmarks()
    table = speed_table(results)
    rows = [line for line in table.splitlines() if line.startswith("| ") and "---" not in line][1:]
    assert len(rows) == len(results["cases"])
    for row, case in zip(rows, results["cases"].values()):
        assert row.startswith(f"| {case['what']} |") and f"| {case['ratio']:.3g}x |" in row
        if case.get("kind") == "target":
            assert "target: under" in row
    loaded = max(results["load_average"]["start"][0], results["load_average"]["end"][0]) \
        > results["machine"]["cores"]
    assert ("measured under load" in table) == loaded
    quiet = json.loads(json.dumps(results))
    quiet["load_average"] = {"start": [0.1], "end": [0.2]}
    busy = json.loads(json.dumps(results))
    busy["load_average"] = {"start": [9.0], "end": [0.2]}
    assert "measured under load" not in speed_table(quiet) and "measured under load" in speed_table(busy)
