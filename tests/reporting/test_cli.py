import json

import pytest

from aircraft_ss.reporting.cli import main


def test_modes_table(capsys, table2):
    assert main(["modes"]) == 0
    out = capsys.readouterr().out
    assert "paper (Hz)" in out and "phi" in out
    assert len([l for l in out.splitlines() if l.strip()[:2].strip().isdigit()]) == 11


def test_modes_json(capsys, table2):
    assert main(["modes", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["frequencies_hz"]) == 11
    assert max(abs(a - b) for a, b in zip(data["frequencies_hz"], table2)) < 0.01
    assert data["dominant_dof"][0] == "phi"


@pytest.mark.parametrize("variant, n", [("vertical", 9), ("aircraft", 6), ("pilot", 5)])
def test_modes_variants(capsys, variant, n):
    assert main(["modes", "--variant", variant, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["frequencies_hz"]) == n and data["paper_hz"] is None


def test_model_file_error_is_reported(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[model]\nname = 'x'\n[bodies.a]\nmass = '1 N'\n[links]\n")
    assert main(["modes", "--model", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bodies.a.mass" in err and str(bad) in err


def test_errata_refuses_to_overwrite(tmp_path, capsys):
    out = tmp_path / "errata.md"
    out.write_text("mine")
    assert main(["errata", "--out", str(out)]) == 2
    assert out.read_text() == "mine"
    assert main(["errata", "--out", str(out), "--force"]) == 0
    assert out.read_text().startswith("# Errata")


def test_comfort_command_through_main(capsys):
    from aircraft_ss import paper_model
    from aircraft_ss.comfort.randomrunway import random_runway_rms

    assert main(["comfort", "--class", "C", "--speed", "10", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # the CLI answers with the library's numbers; class D is twice class C
    # in r.m.s. (four times the PSD level), a linear-system invariant
    assert out["seat_a_w_m_s2"] == pytest.approx(random_runway_rms(paper_model(), "C", 10.0).a_w)
    assert main(["comfort", "--class", "D", "--speed", "10", "--json"]) == 0
    out_d = json.loads(capsys.readouterr().out)
    assert out_d["seat_a_w_m_s2"] == pytest.approx(2 * out["seat_a_w_m_s2"], rel=1e-9)


def test_comfort_bad_speed_is_a_clean_error(capsys):
    assert main(["comfort", "--speed", "0"]) == 2
    assert "speed" in capsys.readouterr().err


def test_version(capsys):
    import aircraft_ss

    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"aircraft-ss {aircraft_ss.__version__}"


def test_report_progress_on_stderr_and_quiet(tmp_path, capsys, monkeypatch):
    from aircraft_ss.reporting import report

    monkeypatch.setattr(report, "SECTIONS", [report._section_table2, report._section_errata])
    assert main(["report", "--out", str(tmp_path / "a")]) == 0
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 2 and lines[0].startswith("aircraft-ss report: [1/2] table2 (")
    assert lines[1].startswith("aircraft-ss report: [2/2] errata (") and lines[1].endswith(" s)")
    assert "wrote the reproduction report" in captured.out and "[1/2]" not in captured.out
    assert main(["report", "--out", str(tmp_path / "b"), "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_mode_names_are_the_ones_python_gives(capsys):
    """The CLI's mode table names the modes as model.modes() does (a flexible fuselage's bending)."""
    from pathlib import Path

    import aircraft_ss
    from aircraft_ss import load_model

    path = str(Path(aircraft_ss.__file__).parent / "data" / "flexible.toml")
    rows = load_model(path).modes().table()
    assert any(r["name"].startswith("fuselage bending") for r in rows)
    assert main(["modes", "--model", path]) == 0
    lines = {int(l.split()[0]): l for l in capsys.readouterr().out.splitlines() if l.split()[:1]
             and l.split()[0].isdigit()}
    assert sorted(lines) == [r["mode"] for r in rows]
    for r in rows:
        assert f"  {r['name']}  " in lines[r["mode"]], (r, lines[r["mode"]])
    assert main(["modes", "--model", path, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mode_names"] == [r["name"] for r in rows]
    # a model without mode names keeps the table without the column
    assert main(["modes", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mode_names"] is None


def test_comfort_explains_its_percentage(capsys):
    """The share printed is the dominant mode's share of a_w^2 from the Python API, and it says so."""
    import re

    from aircraft_ss import paper_model
    from aircraft_ss.comfort.verdict import comfort_verdict

    assert main(["comfort"]) == 0
    out = capsys.readouterr().out
    v, bc = comfort_verdict(paper_model(), "C", 10.0, "Wk")
    pct = f"{100 * bc.dominant.share:.0f}% of a_w^2"
    assert f"({pct}, see below)" in out
    assert f"note: {pct} is the dominant mode's share of the Wk-weighted mean square" in out
    a2 = float(re.search(r"a_w\^2 = ([0-9.e+-]+) m\^2/s\^4", out).group(1))
    assert a2 == pytest.approx(v["seat_a_w_m_s2"] ** 2, rel=5e-3)
    assert "sum to 100%" in out
