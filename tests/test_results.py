"""The result base: table, text, rich display, exports and the one plot path."""

import json
import sys
from dataclasses import dataclass

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest

from aircraft_ss import results
from aircraft_ss.results import Result, finish_plot, plot_axes


@dataclass(frozen=True)
class Oscillator(Result):
    """A spring-mass result made here: its rows are computed, not typed."""

    mass: float
    stiffness: float
    _units = {"mass": "kg", "stiffness": "N/m", "pole": "1/s"}

    @property
    def frequency_hz(self):
        return float(np.sqrt(self.stiffness / self.mass) / (2 * np.pi))

    def table(self):
        w = np.sqrt(self.stiffness / self.mass)
        return [{"mass": self.mass, "stiffness": self.stiffness, "frequency_hz": self.frequency_hz,
                 "pole": complex(0.0, w), "note": "<undamped>"}]

    def summary(self):
        return f"oscillator at {self.frequency_hz:.4g} Hz"

    def verdicts(self):
        return ["inside the ride band" if 0.1 <= self.frequency_hz <= 40 else "outside the ride band"]


def oscillator_plot(result, *, ax=None, fig=None, title=None):
    """The plot function of Oscillator, found by name through the base."""
    ax = plot_axes(ax, fig)
    t = np.linspace(0, 2 / result.frequency_hz, 200)
    lines = ax.plot(t, np.cos(2 * np.pi * result.frequency_hz * t), label="free response")
    return finish_plot(ax, lines, xlabel="time (s)", ylabel="x / x0 (-)", title=title)


@dataclass(frozen=True)
class Silent(Result):
    value: float
    name: str = "x"


def test_text_table_units_and_verdicts():
    osc = Oscillator(15.0, 31e3)
    text = str(osc)
    assert text == osc.text()
    lines = text.splitlines()
    assert lines[0] == osc.summary()
    assert "mass (kg)" in lines[1] and "stiffness (N/m)" in lines[1] and "frequency_hz (Hz)" in lines[1]
    # the frequency cell is the computed one, to four digits
    assert f"{np.sqrt(31e3 / 15.0) / (2 * np.pi):.4g}" in text
    assert lines[-1] == "inside the ride band"
    assert Oscillator(1.0, 1e6).verdicts() == ["outside the ride band"]   # 159 Hz


def test_html_and_markdown_show_names_units_summary_and_verdicts():
    osc = Oscillator(15.0, 31e3)
    page = osc._repr_html_()
    for part in ("<table", "mass (kg)", "stiffness (N/m)", "pole (1/s)", osc.summary(),
                 "inside the ride band", "Oscillator"):
        assert part in page
    assert "&lt;undamped&gt;" in page and "<undamped>" not in page     # escaped
    md = osc._repr_markdown_()
    assert md == osc.markdown()
    rows = [line for line in md.splitlines() if line.startswith("|")]
    assert len(rows) == 2 + len(osc.table())
    assert "- inside the ride band" in md


def test_long_tables_are_cut_in_html_with_a_count():
    rows = [{"i": i} for i in range(75)]
    page = results.html_table(rows, max_rows=60)
    assert page.count("<tr>") == 1 + 60 + 1 and "15 more rows" in page


def test_to_dict_and_json_round_trip_the_rows():
    osc = Oscillator(15.0, 31e3)
    d = json.loads(osc.to_json())
    assert d == osc.to_dict()
    row, = d["table"]
    w = np.sqrt(31e3 / 15.0)
    assert row["pole"] == {"re": 0.0, "im": pytest.approx(w, rel=1e-15)}
    assert row["frequency_hz"] == pytest.approx(w / (2 * np.pi), rel=1e-15)
    assert d["units"]["frequency_hz"] == "Hz" and d["units"]["note"] == ""
    assert d["verdicts"] == osc.verdicts() and d["type"] == "Oscillator"
    assert results.to_jsonable(np.array([np.nan, np.inf, 1.0])) == [None, None, 1.0]


def test_default_table_is_the_scalar_fields():
    s = Silent(2.5)
    assert s.table() == [{"value": 2.5, "name": "x"}]
    assert s.summary() == "silent: 1 row"
    assert "value" in s._repr_html_()


def test_to_pandas_keeps_rows_and_units():
    pd = pytest.importorskip("pandas")
    osc = Oscillator(15.0, 31e3)
    df = osc.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(osc.table()[0])
    assert df["frequency_hz"].iloc[0] == osc.frequency_hz
    assert df.attrs["units"]["stiffness"] == "N/m" and df.attrs["summary"] == osc.summary()


def test_to_pandas_without_pandas_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match=r"aircraft_ss\[pandas\]"):
        Oscillator(1.0, 1.0).to_pandas()


def test_plot_hands_off_to_the_named_function():
    osc = Oscillator(15.0, 31e3)
    assert Oscillator.plot_function() is oscillator_plot
    fig, ax = plt.subplots()
    for cplt in (osc.plot(ax=ax), osc.plot(ax)):            # keyword or leading positional axes
        assert isinstance(cplt, control.ControlPlot) and cplt.axes[0, 0] is ax and cplt.figure is fig
    line = cplt.lines[0, 0][0]
    t, x = line.get_data()
    # the drawn curve is the free response: one full period at 1/f_n
    assert x[np.argmin(abs(t - 1 / osc.frequency_hz))] == pytest.approx(1.0, abs=1e-3)
    fig2 = plt.figure()
    assert osc.plot(fig=fig2).figure is fig2                 # a figure without axes gets one
    assert osc.plot(title="free").axes[0, 0].get_title() == "free"
    with pytest.raises(ValueError, match="another figure"):
        osc.plot(ax=ax, fig=fig2)
    with pytest.raises(TypeError, match="Silent has no plot"):
        Silent(1.0).plot()
    plt.close("all")


def test_plot_function_names():
    assert results.plot_function_name(Oscillator) == "oscillator_plot"
    assert results.plot_function_name(type("DropTest", (), {})) == "drop_test_plot"
    assert results.plot_function_name(type("ModalTable", (), {})) == "modal_table_plot"
