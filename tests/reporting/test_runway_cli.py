"""``aircraft-ss runway`` end to end in a temporary directory, and the report's safe writes."""

import json

import numpy as np
import pytest

from aircraft_ss.reporting.cli import main
from aircraft_ss.reporting.runway import RUNWAY_MANIFEST

SECTIONS = ("## Profile and IRI per segment", "## ISO 8608 classification", "## Straightedge",
            "## The aircraft's response", "### Worst sections", "### Pilot-station exceedances of 0.4 g",
            "## Timings")


def test_synthetic_3_km_runway(tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["runway", "--synthetic", "--out", str(out), "--speeds", "20,60",
                 "--rotation-speed", "60", "--takeoff-acceleration", "2.5",
                 "--straightedge-length", "12 ft", "--straightedge-limit", "0.25 in"]) == 0
    assert "wrote the runway report" in capsys.readouterr().out
    index = (out / "index.md").read_text()
    for section in SECTIONS:
        assert section in index, section
    for name in ("profile_iri.png", "iso8608_fit.png", "straightedge.png", "response_map.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    data = json.loads((out / "assessment.json").read_text())
    assert data["summary"]["length_m"] == pytest.approx(3000.0)
    assert len(data["tables"]["iri_segments"]) == 30 and len(data["tables"]["runs"]) == 3
    runs = (out / "runs.csv").read_text().splitlines()
    assert runs[0].startswith("run,speed_m_s,pilot_peak_g") and len(runs) == 4
    manifest = json.loads((out / RUNWAY_MANIFEST).read_text())
    assert manifest["complete"] and "index.md" in manifest["files"]
    # a rerun replaces its own files
    assert main(["runway", "--synthetic", "--out", str(out), "--speeds", "30", "--no-response"]) == 0


def gappy_file(path):
    """Feet and inches, uneven spacing, a missing value and a distance jump."""
    rng = np.random.default_rng(4)
    d = np.cumsum(rng.uniform(0.2, 0.4, 2400))           # ft, about 700 ft
    d = d[(d < 300.0) | (d > 310.0)]
    e = 0.3 * np.sin(2 * np.pi * d / 40.0)                # in
    rows = ["distance (ft),elevation (in)"] + [f"{x:.4f},{'' if i == 100 else f'{y:.5f}'}"
                                                for i, (x, y) in enumerate(zip(d, e))]
    path.write_text("\n".join(rows) + "\n")
    return path


def test_a_measured_file_with_gaps(tmp_path, capsys):
    src = gappy_file(tmp_path / "measured.csv")
    out = tmp_path / "r"
    assert main(["runway", str(src), "--out", str(out), "--speeds", "15", "--spacing", "0.05",
                 "--straightedge-length", "3.66", "--straightedge-limit", "0.006"]) == 0
    index = (out / "index.md").read_text()
    assert "## Gaps (not filled)" in index and (out / "gaps.csv").exists()
    gaps = (out / "gaps.csv").read_text().splitlines()
    assert len(gaps) == 3 and "distance step" in "".join(gaps) and "missing values" in "".join(gaps)
    assert "run separately" in index


def test_bad_file_is_one_line_naming_the_line(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("distance,elevation\n0,0\n1,zero\n")
    assert main(["runway", str(bad), "--out", str(tmp_path / "o"), "--speeds", "10"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.csv: line 3" in err


def test_foreign_files_are_never_overwritten(tmp_path, capsys):
    out = tmp_path / "busy"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    args = ["runway", "--synthetic", "--out", str(out), "--no-response"]
    assert main(args) == 2 and "not empty" in capsys.readouterr().err
    (out / "index.md").write_text("mine too")
    assert main(args + ["--force"]) == 2 and "not overwriting" in capsys.readouterr().err
    assert (out / "index.md").read_text() == "mine too" and (out / "notes.txt").read_text() == "mine"
    (out / "index.md").unlink()
    assert main(args + ["--force"]) == 0
    assert (out / "notes.txt").read_text() == "mine"


def test_profile_or_synthetic(tmp_path, capsys):
    assert main(["runway", "--out", str(tmp_path / "x")]) == 2
    assert "PROFILE" in capsys.readouterr().err
