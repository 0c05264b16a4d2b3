"""The result base: table, text, rich display, exports and the one plot path."""

import html
import json
import sys
from dataclasses import dataclass

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest
from _package import control_result_instances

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

    def headline(self):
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
    assert lines[0] == osc.headline()
    assert "mass (kg)" in lines[1] and "stiffness (N/m)" in lines[1] and "frequency_hz (Hz)" in lines[1]
    # the frequency cell is the computed one, to four digits
    assert f"{np.sqrt(31e3 / 15.0) / (2 * np.pi):.4g}" in text
    assert lines[-1] == "inside the ride band"
    assert Oscillator(1.0, 1e6).verdicts() == ["outside the ride band"]   # 159 Hz


def test_html_and_markdown_show_names_units_summary_and_verdicts():
    osc = Oscillator(15.0, 31e3)
    page = osc._repr_html_()
    for part in ("<table", "mass (kg)", "stiffness (N/m)", "pole (1/s)", osc.headline(),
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
    assert s.headline() == "silent: 1 row"
    assert "value" in s._repr_html_()


def test_to_pandas_keeps_rows_and_units():
    pd = pytest.importorskip("pandas")
    osc = Oscillator(15.0, 31e3)
    df = osc.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(osc.table()[0])
    assert df["frequency_hz"].iloc[0] == osc.frequency_hz
    assert df.attrs["units"]["stiffness"] == "N/m" and df.attrs["summary"] == osc.headline()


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
    # a subclass draws with its base's function
    sub = type("Louder", (Oscillator,), {})(15.0, 31e3)
    assert type(sub).plot_function() is oscillator_plot
    with pytest.raises(TypeError, match="Silent has no plot"):
        Silent(1.0).plot()
    plt.close("all")


def test_plot_function_names():
    assert results.plot_function_name(Oscillator) == "oscillator_plot"
    assert results.plot_function_name(type("DropTest", (), {})) == "drop_test_plot"
    assert results.plot_function_name(type("ModalTable", (), {})) == "modal_table_plot"


# ---------------------------------------------------------------------------
# every public result class of the package


def _result_classes():
    """Public classes of every module (walked recursively) that report: a table, text, a plot."""
    import inspect

    from _package import public_modules

    found = {}
    for mod in public_modules():
        for name, cls in inspect.getmembers(mod, inspect.isclass):
            if cls.__module__ != mod.__name__ or name.startswith("_") or issubclass(cls, BaseException):
                continue
            if cls is Result or name in ("Model", "Explorer"):
                continue
            if any(a in vars(k) for k in cls.__mro__ if k.__module__.startswith("aircraft_ss")
                   for a in ("plot", "table", "text", "markdown", "__str__")):
                found[name] = cls
    return found


def _instances(model):
    """One instance of every result class, from short computations."""
    from aircraft_ss import active, comfort
    from aircraft_ss.active.robust import generalized_plant, h2_design
    from aircraft_ss.analysis import pilot_population, sweep
    from aircraft_ss.analysis.freevibration import damped_modes, free_vibration_study
    from aircraft_ss.analysis.transmissibility import seat_to_head
    from aircraft_ss.comfort.cabin import cabin_comfort_map, stiffness_sweep
    from aircraft_ss.comfort.randomrunway import random_runway_rms, two_track_rms
    from aircraft_ss.comfort.speeds import comfort_speed_sweep
    from aircraft_ss.comfort.verdict import band_check
    from aircraft_ss.excitation import profiles
    from aircraft_ss.excitation.inputs import runway_geometry
    from aircraft_ss.model.gearlaws import G
    from aircraft_ss.model.sensitivity import frequency_sensitivities
    from aircraft_ss.model.shipped import flexible_model
    from aircraft_ss.nonlinear import GroundPlant, compare_landings, landing_run, monte_carlo
    from aircraft_ss.nonlinear.closedloop import compare_nonlinear
    from aircraft_ss.nonlinear.droptest import drop_test

    t = np.arange(0.0, 10.0, 1e-3)
    sky = active.skyhook_design(model)
    run = active.rough_run(model, duration=2.0)
    rr = random_runway_rms(model, "C", 10.0)
    tr = seat_to_head(model)
    plant = GroundPlant(model)
    law = plant.laws[1]
    rough = [profiles.iso8608("C", 20.0, seed=s) for s in (1, 2, 3)]
    cmp_nl = compare_nonlinear(plant, [sky], rough[0], 10.0, 1.0, dt=1e-3)
    P = generalized_plant(model)
    return {
        "ModalResult": model.modes(),
        "DampedModes": damped_modes(model),
        "ModalTable": active.active_plant(model).modal_table(),
        "ActivePlant": active.active_plant(model),
        "FreeVibrationStudy": free_vibration_study(model, "y_tn", (0.001,), duration=0.5),
        "PoleZeroMap": damped_modes(model).pole_zero_map(),
        "Transmissibility": tr,
        "Peak": tr.peaks[0],
        "ComfortResult": comfort.evaluate(t, np.sin(2 * np.pi * 5 * t), settle=1.0),
        "RandomRunwayResult": rr,
        "ModeShare": rr.mode_shares[0],
        "SpeedSweepResult": comfort_speed_sweep(model, ("C",), [5.0, 10.0]),
        "BandCheck": band_check(model),
        "TwoTrackResult": two_track_rms(model, "C", 10.0, n_freq=2048),
        "Profile": profiles.sine(0.01, 2.0, 10.0),
        "RunwayGeometry": runway_geometry(model),
        "ComparisonResult": active.compare(model, [sky], [run]),
        "ActiveDesign": sky,
        "LQRCost": active.lqr_cost(model),
        "Run": run,
        "GeneralizedPlant": P,
        "RobustDesign": h2_design(P),
        "SweepResult": sweep(model, {"k_fs": np.linspace(2e4, 6e4, 4)}),
        "PopulationResult": pilot_population(model, 30, seed=1),
        "SensitivityResult": frequency_sensitivities(model),
        "CabinMap": cabin_comfort_map(flexible_model(), n_freq=2048, coherences=("identical",)),
        "StiffnessSweep": stiffness_sweep([1.0, 64.0], n_freq=2048),
        "DropTest": drop_test(law.strut, law.tyre, law.static_load / G, 260.0, 3.0, duration=0.05),
        "GroundRun": landing_run(plant, 2.0, duration=0.1),
        "MonteCarloResult": monte_carlo(plant, rough, 10.0, duration=0.3, batch=2, engine="numpy"),
        "LinearComparison": compare_landings(plant, [0.5, 1.0], duration=0.1),
        "NonlinearComparison": cmp_nl,
        "ClosedLoopRun": cmp_nl.runs[0],
        **_roughness_instances(),
        **control_result_instances(model),
    }


def _roughness_instances():
    """The runway-roughness results, on a short profile with a gap."""
    import tempfile
    from pathlib import Path

    from aircraft_ss import roughness
    from aircraft_ss.excitation import profiles

    rough = profiles.iso8608("C", 120.0, seed=2, spacing=0.05)
    path = Path(tempfile.mkdtemp()) / "p.csv"
    path.write_text("distance,elevation\n" + "".join(
        f"{d:g},{'' if 1000 <= i < 1010 else h}\n" for i, (d, h) in enumerate(zip(rough.distance, rough.height))))
    a = roughness.assess(rough, speeds=[10.0, 20.0], straightedge_length=3.0, straightedge_limit=0.005)
    return {"MeasuredProfile": roughness.read_profile(path), "IRIResult": a.iri, "ISO8608Fit": a.fit,
            "StraightedgeResult": a.straightedge, "RunwayResponse": a.response, "Assessment": a}


@pytest.fixture(scope="module")
def instances(model):
    return _instances(model)


def test_every_result_class_has_a_rich_display_and_exports(instances):
    classes = _result_classes()
    assert len(classes) >= 30
    missing = set(classes) - set(instances)
    assert not missing, f"result classes without an instance here: {sorted(missing)}"
    try:
        import pandas as pd
    except ImportError:
        pd = None
    for name, cls in sorted(classes.items()):
        obj = instances[name]
        assert isinstance(obj, cls), name
        assert isinstance(obj, Result), f"{name} does not derive from aircraft_ss.results.Result"
        rows = obj.display_rows()
        assert rows and all(isinstance(r, dict) for r in rows), f"{name}: no table rows"
        page = obj._repr_html_()
        assert "<table" in page and html.escape(obj.headline()) in page, name
        for key in rows[0]:
            assert key in page, f"{name}: column {key!r} not shown"
        md = obj._repr_markdown_()
        assert sum(line.startswith("|") for line in md.splitlines()) == len(rows) + 2, name
        assert str(obj) == obj.text() and obj.text(), name
        d = json.loads(obj.to_json())
        assert len(d["table"]) == len(rows) and d["type"] == name, name
        if pd is not None:
            df = obj.to_pandas()
            assert isinstance(df, pd.DataFrame) and len(df) == len(rows), name
            assert set(df.attrs["units"]) == set(df.columns), name
    plt.close("all")


def test_model_shows_its_dofs_masses_modes_and_roles(model):
    rows = model.table()
    assert [r["dof"] for r in rows] == list(model.dofs)
    for i, r in enumerate(rows):
        value = r["mass"] if r["mass"] is not None else r["inertia"]
        assert value == pytest.approx(model.M[i, i], rel=1e-12)         # lumped bodies: M is diagonal
    occ = model.topology.occupant()
    assert rows[model.index(occ.head)]["role"].endswith("head")
    assert rows[model.index(model.topology.fuselage["pitch"])]["inertia"] is not None
    page = model._repr_html_()
    assert "mass (kg)" in page and "inertia (kg*m^2)" in page and "undamped modes" in page
    for f in model.modes().frequencies_hz:
        assert results.cell_text(float(f)) in page
    for g in model.topology.gears:
        assert g.strut in page
    assert f"{model.n} DOFs" in str(model).splitlines()[0]
    if pytest.importorskip("pandas"):
        assert len(model.to_pandas()) == model.n
