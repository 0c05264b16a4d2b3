"""The runway report: exactly the files it announces, a manifest of them, tables that hold the
assessment's numbers, and no write over a file it did not write."""

import csv
import json

import pytest

from aircraft_ss.excitation import profiles
from aircraft_ss.reporting.runway import RUNWAY_MANIFEST, RunwayReportError, runway_report_files, write_runway_report
from aircraft_ss.roughness.assessment import assess


@pytest.fixture(scope="module")
def assessment():
    return assess(profiles.iso8608("C", 250.0, seed=1, spacing=0.05), response=False,
                  straightedge_length="12 ft", straightedge_limit="0.25 in", segment=50.0)


def test_the_report_writes_what_it_announces(tmp_path, assessment):
    index = write_runway_report(assessment, tmp_path / "rw")
    out = index.parent
    written = {p.name for p in out.iterdir()}
    assert written == set(runway_report_files(assessment)) | {RUNWAY_MANIFEST}
    manifest = json.loads((out / RUNWAY_MANIFEST).read_text())
    assert set(manifest["files"]) >= set(runway_report_files(assessment)) - {RUNWAY_MANIFEST}
    rows = list(csv.DictReader((out / "iri_segments.csv").open()))
    assert len(rows) == assessment.iri.segments.size
    values = [float(next(v for k, v in r.items() if "m_per_km" in k or "m/km" in k)) for r in rows]
    assert values == pytest.approx(list(assessment.iri.segments), rel=1e-6)


def test_the_report_does_not_write_over_a_foreign_file(tmp_path, assessment):
    out = tmp_path / "taken"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    with pytest.raises(RunwayReportError):
        write_runway_report(assessment, out)
    assert (out / "notes.txt").read_text() == "mine"
