"""Robustness over a parameter box (aircraft_ss.active.uncertainty), checked point by point."""

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from aircraft_ss import load_model, paper_model, random_runway_rms
from aircraft_ss.active import (
    UnstableDesignWarning,
    active_plant,
    closed_loop_design,
    lqg_design,
    lqr_design,
    skyhook_design,
)
from aircraft_ss.active.uncertainty import (
    ParameterBox,
    parameter_box,
    robustness_study,
)
from aircraft_ss.algorithms.signals import subsystem
from aircraft_ss.comfort.weightings import weighting
from aircraft_ss.exceptions import ModelError
from aircraft_ss.excitation.inputs import delayed_runway_response, runway_geometry
from aircraft_ss.excitation.profiles import iso8608_psd

EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples"


@pytest.fixture(scope="module")
def nominal():
    return paper_model()


@pytest.fixture(scope="module")
def box(nominal):
    m_f = nominal.description.value("bodies.y_f.mass")
    return parameter_box(nominal, {"k_fs": (25e3, 45e3), "m_h": (4.0, 7.0),
                                   "m_f": (0.85 * m_f, 1.15 * m_f),
                                   "strut_c": (0.7, 1.3, ("c_ll", "c_lr", "c_ln"))})


@pytest.fixture(scope="module")
def designs(nominal):
    return {"skyhook": skyhook_design(nominal), "lqr": lqr_design(nominal), "lqg": lqg_design(nominal)}


@pytest.fixture(scope="module")
def studies(designs, box):
    return {k: robustness_study(d, box) for k, d in designs.items()}


def direct(design, model, speed=10.0, cls="C"):
    """The design's controller closed around the plant of ``model``, its poles and seat a_w,
    by the package's closed loop and the exact-delay runway response (another code path)."""
    from aircraft_ss.active.designs import _with_state_outputs

    plant = active_plant(model, design.plant.sensors)
    sysplant = _with_state_outputs(plant) if design.kind == "lqr" else None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnstableDesignWarning)
        d = closed_loop_design("check", design.kind, plant, design.controller, design.gain,
                               allow_unstable=True, sysplant=sysplant)
    poles = d.poles()
    if poles.real.max() >= 0:
        return poles.real.max(), math.nan
    f = np.logspace(math.log10(0.5), math.log10(80.0), 6000)
    seat = f"{model.topology.occupant().seat}_ddot"
    fr = delayed_runway_response(subsystem(d.closed_loop, [seat]), runway_geometry(model),
                                 2 * np.pi * f, speed)
    H = np.asarray(fr.complex).reshape(-1)
    y = np.abs(weighting("Wk")(2j * np.pi * f)) ** 2 * np.abs(H) ** 2 * iso8608_psd(f / speed, cls) / speed
    return poles.real.max(), math.sqrt(np.trapezoid(y, f))


def test_points_include_nominal_vertices_and_grid(box, studies):
    r = studies["lqr"]
    assert r.kind[0] == "nominal" and r.kind.count("vertex") == 16
    assert len(r.kind) == 3 ** 4 + 1
    for v in box.vertices():
        assert np.any(np.all(np.isclose(r.points, v), axis=1))
    np.testing.assert_allclose(r.points[0], box.nominal_point)


def test_passive_over_the_box_matches_random_runway_rms(box, studies):
    r = studies["skyhook"]
    ref = random_runway_rms(box.model, "C", 10.0).a_w
    assert r.passive_a_w[r.nominal] == pytest.approx(ref, rel=2e-3)
    i = int(np.argmax(r.passive_a_w))
    assert r.passive_a_w[i] == pytest.approx(random_runway_rms(box.model_at(r.points[i]), "C", 10.0).a_w,
                                             rel=2e-3)


@pytest.mark.parametrize("name", ["skyhook", "lqr"])
def test_worst_case_checked_directly(name, designs, box, studies):
    r = studies[name]
    assert r.stable.all()
    w = r.worst
    assert r.a_w[w] == np.nanmax(r.a_w)
    re_max, aw = direct(designs[name], box.model_at(r.points[w]))
    assert r.max_real_pole[w] == pytest.approx(re_max, rel=1e-6)
    assert r.a_w[w] == pytest.approx(aw, rel=2e-3)
    re_nom, aw_nom = direct(designs[name], box.model)
    assert r.a_w[r.nominal] == pytest.approx(aw_nom, rel=2e-3)


def test_lqg_loses_stability_in_the_box(designs, box, studies):
    r = studies["lqg"]
    assert r.stable[r.nominal]
    assert not r.stable.all()                    # its loop margins at the plant input are tiny
    w = r.worst
    re_max, aw = direct(designs["lqg"], box.model_at(r.points[w]))
    assert re_max > 0 and re_max == pytest.approx(r.max_real_pole[w], rel=1e-6)
    assert math.isnan(r.a_w[w]) and "NO" in r.text()



def test_another_model(tmp_path):
    model = load_model(EXAMPLES / "two_occupants.toml")
    topo = model.topology
    strut = topo.gears[0].strut
    bounce = topo.fuselage["bounce"]
    mass = model.description.value(f"bodies.{bounce}.mass")
    box = parameter_box(model, {f"bodies.{bounce}.mass": (0.9 * mass, 1.1 * mass),
                                f"links.{strut}.c": (0.5 * model.description.value(f"links.{strut}.c"),
                                                     1.5 * model.description.value(f"links.{strut}.c"))})
    d = skyhook_design(model)
    r = robustness_study(d, box, levels=None, samples=3, seed=1)
    assert r.kind.count("sample") == 3 and r.stable.all()
    _, aw = direct(d, box.model_at(r.points[r.worst]))
    assert r.a_w[r.worst] == pytest.approx(aw, rel=2e-3)


def test_bad_boxes(nominal):
    with pytest.raises(ModelError, match="k_nope"):
        parameter_box(nominal, {"k_nope": (1.0, 2.0)})
    with pytest.raises(ValueError, match="length"):
        parameter_box(nominal, {"l_t": (7.0, 8.0)})
    with pytest.raises(ValueError, match="low <= high"):
        parameter_box(nominal, {"k_fs": (4e4, 3e4)})
    with pytest.raises(ValueError, match="both set"):
        parameter_box(nominal, {"c_ll": (1e3, 2e3), "s": (0.5, 1.5, ("c_ll",))})
    assert isinstance(parameter_box(nominal, {"m_h": (4.0, 7.0)}), ParameterBox)


def test_result_table_and_plot(studies):
    import control
    import matplotlib

    matplotlib.use("Agg")
    r = studies["skyhook"]
    rows = r.table()
    assert [x["point"] for x in rows] == ["nominal", "worst"]
    assert rows[1]["a_w"] >= rows[0]["a_w"]
    assert isinstance(r.plot(), control.ControlPlot)
    assert "vertices" in str(r)


def test_sampled_design_over_the_box(designs, box, studies):
    from aircraft_ss.active.sampled import discretize

    d = discretize(designs["lqr"], 1000.0)
    r = robustness_study(d, box, levels=None)
    cont = studies["lqr"]
    n = len(r.kind)
    # a 1 kHz loop is close to the continuous one at every vertex
    np.testing.assert_allclose(r.a_w, cont.a_w[:n], rtol=0.02)
    w = r.worst
    m = box.model_at(r.points[w])
    from aircraft_ss.active.designs import _with_state_outputs

    plant = active_plant(m)
    direct_d = closed_loop_design("check", "lqr", plant, d.controller, d.gain,
                                  sysplant=_with_state_outputs(plant))
    z = np.abs(direct_d.poles()).max()
    assert r.max_real_pole[w] == pytest.approx(math.log(z) / 1e-3, rel=1e-6)
