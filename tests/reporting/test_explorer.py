"""The live explorer, driven through its widgets: each number shown is the one an
independent call of the package gives for the same values."""

import re
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

from aircraft_ss import load_model, paper_model  # noqa: E402
from aircraft_ss.analysis.freevibration import damped_modes  # noqa: E402
from aircraft_ss.analysis.transmissibility import floor_to_head  # noqa: E402
from aircraft_ss.comfort.randomrunway import random_runway_rms  # noqa: E402
from aircraft_ss.exceptions import ModelError  # noqa: E402
from aircraft_ss.reporting import explorer as explorer_module  # noqa: E402
from aircraft_ss.reporting.explorer import Explorer, default_symbols, explore  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
RENAMED = ROOT / "docs" / "examples" / "renamed.toml"
TWO = ROOT / "docs" / "examples" / "two_occupants.toml"


@pytest.fixture(scope="module")
def ex():
    return explore(paper_model())


def _polyline(svg, cls):
    m = re.search(rf'class="{cls}" points="([^"]*)"', svg)
    return np.array([[float(v) for v in p.split(",")] for p in m.group(1).split()])


def test_default_sliders_come_from_the_roles():
    model = paper_model()
    groups = default_symbols(model)
    occ = model.topology.occupant()
    desc = model.description
    seat_link = desc.link(occ.seat_link)
    assert groups["seat"] == (desc.parameters[seat_link.k_parameter].symbol,
                              desc.parameters[seat_link.c_parameter].symbol)
    # the torso links join bodies of the occupant strictly between its seat and its head
    inner = set(occ.bodies[1:-1])
    for name in groups["torso"]:
        path, = desc.resolve(name)
        link = desc.link(path.split(".")[1])
        assert link.top in inner and link.bottom in inner
    assert len(groups["gears"]) == 2 * len(model.topology.gears)
    assert {desc.resolve(n)[0] for n in groups["masses"]} == {f"bodies.{b}.mass" for b in occ.bodies}


def test_default_sliders_of_a_model_with_other_names():
    """The renamed paper model has no role tables and no paper names: same roles, its own names."""
    renamed, paper = load_model(RENAMED), paper_model()
    g_r, g_p = default_symbols(renamed), default_symbols(paper)
    assert {k: len(v) for k, v in g_r.items()} == {k: len(v) for k, v in g_p.items()}
    value = {n: renamed.description.value(renamed.description.resolve(n)[0]) for v in g_r.values() for n in v}
    value_p = {n: paper.description.value(paper.description.resolve(n)[0]) for v in g_p.values() for n in v}
    assert sorted(value.values()) == pytest.approx(sorted(value_p.values()), rel=1e-12)
    # the second occupant of another model: its own seat link
    two = load_model(TWO)
    occ = two.topology.occupants[1]
    g = default_symbols(two, occ.name)
    assert two.description.resolve(g["seat"][0])[0] == two.description.link(occ.seat_link).k_parameter


def test_a_slider_moves_every_figure_by_what_an_independent_call_gives(ex):
    base = paper_model()
    svg0 = ex.figures.value
    line0 = _polyline(svg0, "ass-bode-magnitude")
    k = ex.sliders["k_fs"]
    new = k.value * 1.7
    k.value = new                                             # the widget API: as a user's drag does
    assert ex.changed() == {"k_fs": new}
    ref_model = base.with_values(k_fs=new)
    ref = random_runway_rms(ref_model, "C", 10.0)
    assert ex.seat_a_w == ref.a_w
    assert ex.head_a_w == ref.head_wk_nonstandard
    shown = float(re.search(r"class='ass-seat-aw' data-value='([^']*)'", ex.readout.value).group(1))
    assert shown == ref.a_w
    assert ref.comfort in ex.readout.value
    # the plotted transmissibility is the one floor_to_head gives for those values
    tr = floor_to_head(ref_model, explorer_module.BODE_OMEGA)
    f, mag, _ = ex.bode_data
    np.testing.assert_array_equal(mag, tr.magnitude)
    np.testing.assert_array_equal(f, tr.frequencies_hz)
    line = _polyline(ex.figures.value, "ass-bode-magnitude")
    assert line.shape == line0.shape and np.abs(line - line0).max() > 1.0     # pixels moved
    # ... and the drawn points are those numbers: pixels back to magnitudes (0.05 px rounding)
    a = explorer_module._Axes(60, 24, 330, 150, (f[0], f[-1]),
                              explorer_module._limits(np.r_[mag, ex._base_curve[1]], floor=1e-3),
                              xlog=True, ylog=True)
    X, Y = a.px(f, mag)
    ok = (Y >= 0) & np.isfinite(Y)
    np.testing.assert_allclose(line[:, 1], Y[ok], atol=0.051)
    np.testing.assert_allclose(line[:, 0], X[ok], atol=0.051)
    # the pole map shows the damped modes of those values in the ride band
    modes = damped_modes(ref_model)
    zeta, fn, labels = ex.pole_data
    band = (modes.frequency_hz >= 0.1) & (modes.frequency_hz <= 40.0)
    np.testing.assert_array_equal(fn, modes.frequency_hz[band])
    np.testing.assert_array_equal(zeta, modes.zeta[band])
    assert ex.figures.value.count('class="ass-pole"') == band.sum() == len(labels)
    assert all(lab in ex.figures.value for lab in labels)
    k.value = ex.start["k_fs"]
    assert ex.changed() == {}


def test_speed_and_roughness_controls(ex):
    """ISO 8608 classes step by a factor 4 in displacement PSD: a_w doubles from C to D."""
    a_c = ex.seat_a_w
    ex.roughness.value = "D"
    assert ex.seat_a_w == pytest.approx(2 * a_c, rel=1e-12)
    ex.roughness.value = "C"
    ex.speed.value = 20.0
    assert ex.seat_a_w == random_runway_rms(paper_model(), "C", 20.0).a_w
    ex.speed.value = 10.0
    assert ex.seat_a_w == a_c


def test_the_button_writes_a_call_that_gives_the_same_model(ex):
    model = paper_model()
    ex.sliders["m_h"].value = 5.0
    ex.sliders["c_ln"].value = ex.start["c_ln"] * 2
    ex.button.click()
    call = re.search(r"<pre class='ass-call'>(.*)</pre>", ex.code.value).group(1)
    assert call.startswith("model.with_values(") and "m_h=5.0" in call
    again = eval(call, {"model": model})                     # noqa: S307 - the explorer's own text
    assert random_runway_rms(again, "C", 10.0).a_w == ex.seat_a_w
    for name in ("m_h", "c_ln"):
        ex.sliders[name].value = ex.start[name]


def test_paths_and_named_symbols(ex):
    e = Explorer(paper_model(), {"seat": ["links.seat_suspension.k"], "gear": ["k_ln"]})
    assert list(e.sliders) == ["links.seat_suspension.k", "k_ln"]
    e.sliders["links.seat_suspension.k"].value = 40e3
    assert e.with_values_call() == "model.with_values(**{'links.seat_suspension.k': 40000.0})"
    assert e.seat_a_w == random_runway_rms(paper_model(k_fs=40e3), "C", 10.0).a_w
    with pytest.raises(ModelError, match=r"no value 'k_sf'.*did you mean .*'k_fs'"):
        explore(paper_model(), ["k_sf"])
    with pytest.raises(ValueError, match="roughness_class"):
        explore(paper_model(), ["k_fs"], roughness_class="Z")


def test_update_is_timed(ex):
    seconds = ex.update()
    assert seconds == ex.update_seconds and 0 < seconds < 10


def test_without_ipywidgets_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "ipywidgets", None)
    with pytest.raises(ImportError, match=r"aircraft_ss\[explore\]"):
        explore(paper_model())


def test_top_level_explore_is_lazy():
    import aircraft_ss

    assert aircraft_ss.explore is explore
