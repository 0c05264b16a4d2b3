"""The report's flexible-fuselage and nonlinear-gear sections: only for the paper's model, a
transmissibility figure whose fuselages agree below the first bending mode, and landing rows whose
loads grow with the sink rate."""

import re

import numpy as np
import pytest

from aircraft_ss.model.shipped import flexible_model, paper_model
from aircraft_ss.reporting import sections
from aircraft_ss.reporting.report import _Subject


class _Writer:
    """What a section needs of the report's writer: the subject, text() and figure()."""

    def __init__(self, subject):
        self.subject = subject
        self.files = {}

    def text(self, name, text):
        self.files[name] = text
        return name

    def figure(self, name, fig):
        import matplotlib.pyplot as plt

        self.files[name] = fig
        plt.close(fig)
        return name


def test_the_flexible_section_on_a_rigid_model_says_which_role_is_missing():
    # another model than the paper's, without a beam: the flexible section is left out,
    # and the reason names the role the model lacks (the report's index lists it)
    w = _Writer(_Subject(paper_model(k_fs=50e3)))
    with pytest.raises(sections.SectionSkipped, match=r"no beam fuselage \(\[fuselage\] beam"):
        sections._section_flexible(w)
    assert w.files == {}


def test_the_flexible_figure_agrees_with_the_rigid_fuselage_below_bending():
    fig = sections._flexible_transmissibility_figure(flexible_model(occupants=["pilot"]))
    try:
        lines = fig.axes[0].lines
        assert len(lines) == 3
        f = lines[0].get_xdata()
        assert f[0] == pytest.approx(0.5) and f[-1] == pytest.approx(40.0)
        rigid, flexible = (np.asarray(line.get_ydata()) for line in lines[:2])
        # at 0.5 Hz the beam moves as a rigid body: the same head response within 1 %;
        # at 40 Hz, above the first bending modes, the fuselages part
        assert flexible[0] == pytest.approx(rigid[0], rel=0.01)
        assert abs(np.log(flexible[-1] / rigid[-1])) > np.log(1.5)
    finally:
        import matplotlib.pyplot as plt

        plt.close(fig)


def test_the_landing_rows_grow_with_the_sink_rate(monkeypatch):
    # the active-gear part is a study of its own: left out here
    monkeypatch.setattr(sections, "_nonlinear_active", lambda plant: {"caption": "ACTIVE", "rows": []})
    w = _Writer(_Subject(None))
    md = sections._section_nonlinear(w)
    assert set(w.files) == {"nonlinear_gear.md", "nonlinear_gear.png"}
    assert md.startswith("## Nonlinear gear") and "ACTIVE" in md and "Speed section" in md
    rows = [line for line in md.splitlines() if re.match(r"\| [123] \|", line)]
    assert len(rows) == 3
    cells = [[c.strip() for c in row.strip("|").split("|")] for row in rows]
    gears = (len(cells[0]) - 4) // 2
    loads = np.array([[float(c) for c in row[1:1 + gears]] for row in cells])
    assert np.all(np.diff(loads, axis=0) > 0)                 # harder landings, larger strut loads
    # about proportional to the sink rate (a damper-dominated gear): 3 m/s within 25 % of 3 x 1 m/s
    np.testing.assert_allclose(loads[2] / loads[0], 3.0, rtol=0.25)
    for row in cells:
        pilot_g, within = float(row[-2]), row[-1]
        assert within == ("yes" if pilot_g <= 0.4 else "no")
