"""The reproduction report: files, figures, and its care for files it did not write."""

import pytest

from aircraft_ss.reporting.cli import main
from aircraft_ss.reporting.report import MANIFEST, ReportError, write_report

FILES = ["index.md", "table2.md", "table2.csv", "fig5_nose_tyre.png", "fig6_fuselage_bounce.png",
         "fig7_fuselage_pitch.png", "fig8_pilot_head.png", "fig9_mode_shapes.png", "poles.png",
         "damped_modes.md", "errata.md", "transmissibility.png", "comfort_speed_sweep.png",
         "active_bode.png", "active_comparison.txt", "runway_to_head_poles.png",
         "comfort_iso2631.png", "flexible_transmissibility.png", "nonlinear_gear.md",
         "nonlinear_gear.png", "mass.txt", MANIFEST]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    write_report(out)
    return out


def test_files_present_and_not_empty(report):
    for name in FILES:
        path = report / name
        assert path.exists(), name
        assert path.stat().st_size > (5000 if name.endswith(".png") else 50), name
    for name in FILES:
        if name.endswith(".png"):
            assert (report / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_index_links_every_file(report):
    index = (report / "index.md").read_text()
    for name in FILES:
        if name not in ("index.md", MANIFEST):
            assert f"({name})" in index, name


def test_table2_csv_has_eleven_modes_within_tolerance(report):
    import csv

    rows = list(csv.DictReader((report / "table2.csv").open()))
    assert len(rows) == 11
    assert max(abs(float(r["difference_hz"])) for r in rows) < 0.01


def test_rerun_into_an_earlier_report_keeps_foreign_files(report):
    mine = report / "notes.txt"
    mine.write_text("my notes")
    write_report(report)
    assert mine.read_text() == "my notes"


def test_refuses_foreign_non_empty_directory(tmp_path):
    (tmp_path / "thesis.tex").write_text("precious")
    with pytest.raises(ReportError, match="not empty"):
        write_report(tmp_path)
    assert main(["report", "--out", str(tmp_path)]) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["thesis.tex"]


def test_force_writes_beside_but_never_over_foreign_files(tmp_path):
    (tmp_path / "thesis.tex").write_text("precious")
    assert main(["report", "--out", str(tmp_path), "--force"]) == 0
    assert (tmp_path / "thesis.tex").read_text() == "precious"
    assert (tmp_path / "index.md").exists()


def test_force_does_not_overwrite_a_foreign_file_of_the_same_name(tmp_path):
    (tmp_path / "table2.md").write_text("my own table")
    with pytest.raises(ReportError, match="table2.md exists and was not written by a report"):
        write_report(tmp_path, force=True)
    assert (tmp_path / "table2.md").read_text() == "my own table"


def test_refuses_a_file_as_directory(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(ReportError, match="not a directory"):
        write_report(f)


def test_study_sections_carry_the_library_numbers(report):
    from aircraft_ss import paper_model, seat_to_head
    from aircraft_ss.comfort.randomrunway import random_runway_rms

    index = (report / "index.md").read_text()
    model = paper_model()
    top = max(seat_to_head(model).peaks, key=lambda p: p.gain)
    assert f"| seat to head (full model) | largest | {top.frequency_hz:.2f} | {top.gain:.3g} | (m/s²)/(m/s²) |" in index
    rows = [line for line in index.splitlines() if line.startswith("| runway height to head")]
    assert len(rows) == 3 and len(set(rows)) == 3          # three peaks, three distinct rows
    assert f"| {random_runway_rms(model, 'C', 10.0).a_w:.3g} |" in index
    text = (report / "active_comparison.txt").read_text()
    assert "iso8608_C" in text and "lqg" in text and "closed-loop poles" in text


def test_a_failed_run_leaves_its_files_replaceable(tmp_path, monkeypatch):
    from aircraft_ss.reporting import report as report_module

    def broken(w):
        raise RuntimeError("section failed")

    out = tmp_path / "rep"
    monkeypatch.setattr(report_module, "SECTIONS", [report_module._section_table2, broken])
    with pytest.raises(RuntimeError, match="section failed"):
        write_report(out)
    assert (out / "table2.csv").exists() and (out / MANIFEST).exists()
    monkeypatch.setattr(report_module, "SECTIONS", [report_module._section_table2])
    write_report(out)                       # no --force needed: the files are its own
    assert (out / "index.md").exists()


def test_manifest_lists_exactly_the_planned_files_and_is_complete(report):
    import json

    from aircraft_ss.reporting.report import report_files

    manifest = json.loads((report / MANIFEST).read_text())
    assert manifest["complete"] is True
    assert set(manifest["files"]) == set(report_files()) == set(FILES) - {MANIFEST}
    assert not [p.name for p in report.iterdir() if p.name.endswith(".tmp")]


def test_sections_side_by_side_write_the_same_report(report, tmp_path):
    """One process or two forked ones: the same files, byte for byte (figures included)."""
    from aircraft_ss.reporting.report import report_files

    out = tmp_path / "one"
    write_report(out, workers=1)
    assert sorted(p.name for p in out.iterdir()) == sorted([*report_files(), MANIFEST])
    for name in report_files():
        assert (out / name).read_bytes() == (report / name).read_bytes(), name


def test_a_failed_section_among_workers_keeps_the_others_files(tmp_path, monkeypatch):
    from aircraft_ss.reporting import report as report_module

    def broken(w):
        raise RuntimeError("section failed")

    monkeypatch.setattr(report_module, "SECTIONS", [report_module._section_table2, broken,
                                                     report_module._section_mass])
    with pytest.raises(RuntimeError, match="section failed"):
        write_report(tmp_path / "rep", workers=2)
    assert json_manifest(tmp_path / "rep")["complete"] is False


def test_workers_must_be_a_count(tmp_path):
    for bad in (0, -1, 1.5, True, "2"):
        with pytest.raises(ValueError, match="workers"):
            write_report(tmp_path / "rep", workers=bad)
    assert not (tmp_path / "rep").exists()          # refused before anything is written
    assert main(["report", "--out", str(tmp_path / "cli"), "--workers", "0"]) == 2


def test_speed_section_is_the_recorded_run_not_a_timing(report):
    from aircraft_ss.reporting.speed import recorded_benchmarks, speed_table

    index = (report / "index.md").read_text()
    assert "## Speed" in index and speed_table(recorded_benchmarks()) in index


def json_manifest(out):
    import json

    return json.loads((out / MANIFEST).read_text())
