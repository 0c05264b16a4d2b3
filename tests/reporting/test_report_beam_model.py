"""The report on a user's beam model: every section that applies, and why the others are left out."""

import pytest

from aircraft_ss.reporting.report import report_files, write_report


@pytest.fixture(scope="module")
def beam_report(tmp_path_factory, beam_cabin):
    out = tmp_path_factory.mktemp("beam_report")
    lines = []
    write_report(out, model=beam_cabin, progress=lines.append)
    return out, lines


@pytest.mark.slow      # the report on a beam model: every design, its search, the nonlinear runs (minutes)
def test_every_applicable_section_is_written(beam_report, beam_cabin):
    out, _ = beam_report
    index = (out / "index.md").read_text()
    for title in ("## Mass, centre of gravity and inertias", "## Flexible fuselage",
                  "## Nonlinear gear", "## Active landing gear"):
        assert title in index
    for name in report_files(beam_cabin):
        assert (out / name).is_file(), name
    # the comfort run states what its step left out
    assert "residualised" in index and "Stepped at 2 ms" in index
    # every design kind is built, the ones on a residualised plant say so
    assert "Not built on this model" not in index.split("## Active landing gear")[1].split("\n## ")[0]
    assert "Designed on a residualised plant" in index
    # the designs that would be unstable with the actuator are designed with it, and none of the
    # nonlinear runs is unstable with the lag
    assert "Designed with the gear actuator" in index
    nonlinear = index.split("## Nonlinear gear")[1].split("\n## ")[0]
    assert "unstable with" not in nonlinear
    assert "lqr, lqg designed with it, the others for an ideal force source" in nonlinear
    assert "{" not in nonlinear and "join(" not in index          # every f-string formatted


@pytest.mark.slow
def test_the_index_says_why_a_section_is_left_out(beam_report):
    out, lines = beam_report
    index = (out / "index.md").read_text()
    assert "## Sections left out" in index
    assert "- errata: the errata are the reference paper's" in index
    assert any("errata (left out:" in line for line in lines)


def test_the_cli_reads_the_step_and_the_band():
    from aircraft_ss.reporting.cli import build_parser

    args = build_parser().parse_args(["report", "--out", "x", "--dt", "0.001", "--band", "30"])
    assert args.dt == 0.001 and args.band == "30"
