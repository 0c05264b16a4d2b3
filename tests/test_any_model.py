"""Every analysis on any valid model: the paper model under other names, and a
model with a second occupant.

``docs/examples/renamed.toml`` is the paper model with other body, input and
actuator names and no role tables: it must give the paper's numbers exactly.
``docs/examples/two_occupants.toml`` adds a passenger 3 m aft and 1 m left
(with the paper's pilot values) to a heavier pilot on a stiffer seat: each
occupant gets its own results, checked against statics, kinematics and the
paper model.
"""

import json
import math
import re
from pathlib import Path

import control
import numpy as np
import pytest

from aircraft_ss import comfort, load_model, paper_model
from aircraft_ss.active import bump_run, compare, lqg_design, lqr_design, skyhook_design
from aircraft_ss.analysis.freevibration import free_vibration
from aircraft_ss.analysis.population import occupant_chain, pilot_population, seat_base_transmissibility
from aircraft_ss.analysis.sweeps import sweep
from aircraft_ss.analysis.transmissibility import floor_to_head, runway_to_head, seat_to_head
from aircraft_ss.comfort.randomrunway import random_runway_rms
from aircraft_ss.comfort.speeds import comfort_speed_sweep
from aircraft_ss.comfort.verdict import band_check
from aircraft_ss.exceptions import ModelError
from aircraft_ss.excitation import runway_geometry
from aircraft_ss.model.naming import floor_outputs
from aircraft_ss.model.sensitivity import frequency_sensitivities, parameter_derivatives
from aircraft_ss.model.statespace import output_groups
from aircraft_ss.reporting.cli import main

ROOT = Path(__file__).resolve().parents[1]
RENAMED = ROOT / "docs" / "examples" / "renamed.toml"
TWO = ROOT / "docs" / "examples" / "two_occupants.toml"
OMEGA = 2 * np.pi * np.geomspace(0.3, 40.0, 60)


@pytest.fixture(scope="module")
def renamed():
    return load_model(RENAMED)


@pytest.fixture(scope="module")
def two():
    return load_model(TWO)


@pytest.fixture(scope="module", params=["paper", "renamed", "two_occupants"])
def any_model(request):
    return {"paper": paper_model, "renamed": lambda: load_model(RENAMED),
            "two_occupants": lambda: load_model(TWO)}[request.param]()


def _response(frd):
    return np.asarray(frd.response.complex).reshape(-1)


# -- the renamed paper model: the paper's numbers, exactly --------------------------------


def test_renamed_model_has_the_paper_matrices_and_predictable_names(model, renamed):
    for name in ("M", "C", "K", "K_r", "C_r", "B_u"):
        assert np.array_equal(getattr(renamed, name), getattr(model, name)), name
    a, b = model.to_statespace(), renamed.to_statespace()
    for name in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    # every output name follows from the DOF, input and actuator names
    dofs = dict(zip(model.dofs, renamed.dofs))
    names = {f"{d}{s}": f"{r}{s}" for d, r in dofs.items() for s in ("", "_dot", "_ddot")}
    names.update({f"{kind}_{p}": f"{kind}_{r}" for kind in ("tyre", "stroke")
                  for p, r in (("n", "nose"), ("l", "left"), ("r", "right"))})
    names["floor_ddot"] = "floor_ddot"
    assert b.output_labels == [names[o] for o in a.output_labels]
    assert b.input_labels == ["runway_nose", "runway_left", "runway_right",
                              "force_nose", "force_left", "force_right"]


def test_renamed_model_gives_the_paper_numbers(model, renamed):
    np.testing.assert_array_equal(renamed.modes().frequencies_hz, model.modes().frequencies_hz)
    for f in (seat_to_head, floor_to_head):
        np.testing.assert_allclose(_response(f(renamed, OMEGA)), _response(f(model, OMEGA)),
                                   rtol=1e-12, atol=0)
    np.testing.assert_allclose(_response(floor_to_head(load_model(RENAMED, "pilot"), OMEGA)),
                               _response(floor_to_head(paper_model("pilot"), OMEGA)), rtol=1e-12)
    np.testing.assert_allclose(_response(runway_to_head(renamed, 10.0, OMEGA)),
                               _response(runway_to_head(model, 10.0, OMEGA)), rtol=1e-12)
    np.testing.assert_array_equal(runway_geometry(renamed).x, runway_geometry(model).x)
    r, p = (random_runway_rms(m, "C", 10.0, n_freq=2048) for m in (renamed, model))
    assert (r.a_w, r.head_rms, r.comfort) == (p.a_w, p.head_rms, p.comfort)
    assert band_check(renamed).dominant.frequency_hz == band_check(model).dominant.frequency_hz
    fr, fp = free_vibration(renamed, duration=0.5, n_samples=101), free_vibration(model, duration=0.5, n_samples=101)
    np.testing.assert_array_equal(fr.outputs, fp.outputs)
    assert fr.outputs[0, 0] == 0.001           # the first gear's tyre starts at 1 mm
    pr, pp = (pilot_population(m, 30, seed=3) for m in (renamed, model))
    np.testing.assert_allclose(pr.peak_gain, pp.peak_gain, rtol=1e-12)
    dr = parameter_derivatives(renamed.description)
    dp = parameter_derivatives(model.description)
    np.testing.assert_array_equal(dr[0], dp[0])
    np.testing.assert_array_equal(dr[1], dp[1])
    sr, sp = frequency_sensitivities(renamed), frequency_sensitivities(model)
    np.testing.assert_allclose(sr.absolute, sp.absolute, rtol=1e-12, atol=0)


def test_renamed_model_gives_the_paper_active_gear_numbers(model, renamed):
    np.testing.assert_allclose(lqr_design(renamed).gain, lqr_design(model).gain, rtol=1e-9)
    res = {}
    for m in (renamed, model):
        run = bump_run(m, duration=2.0)
        res[m] = compare(m, [skyhook_design(m), lqr_design(m)], [run])
    for design in ("passive", "skyhook", "lqr"):
        a, b = res[renamed].metrics["bump", design], res[model].metrics["bump", design]
        assert a.keys() == b.keys()
        for key in a:
            assert math.isfinite(a[key]), (design, key)       # nothing NaN under other names
            assert a[key] == pytest.approx(b[key], rel=1e-9, abs=1e-12), (design, key)


# -- physics on every model ---------------------------------------------------------------


def test_a_uniform_runway_rise_lifts_every_head_by_as_much(any_model):
    """Equal static steps on every ground input lift the whole aircraft rigidly."""
    topo = any_model.topology
    sys = any_model.to_statespace()
    grounds = [g.ground for g in topo.gears]
    for occ in topo.occupants:
        rise = sys[[occ.seat, occ.head], grounds].dcgain().sum(axis=1)
        np.testing.assert_allclose(rise, 1.0, rtol=0, atol=1e-9)
    # the same from the statics K x = K_r r, pitch and roll unchanged
    x = np.linalg.solve(any_model.K, any_model.K_r @ np.ones(len(any_model.ground_inputs)))
    for d in any_model.dofs:
        expected = 0.0 if d in (topo.fuselage.get("pitch"), topo.fuselage.get("roll")) else 1.0
        assert x[any_model.index(d)] == pytest.approx(expected, abs=1e-9), d


def test_each_floor_output_is_the_fuselage_point_kinematics(any_model):
    topo = any_model.topology
    sys = any_model.to_statespace()
    outs = floor_outputs(any_model)
    assert list(outs) == [o.name for o in topo.occupants]
    if len(outs) == 1:
        assert list(outs.values()) == ["floor_ddot"]
    else:
        assert list(outs.values()) == [f"floor_ddot_{o}" for o in outs]
    labels = sys.output_labels
    H = control.frequency_response(sys, OMEGA[::6])
    X = np.asarray(H.complex)
    w = np.asarray(H.omega)
    for name, out in outs.items():
        pv = any_model.point_vector(topo.occupant(name).point)
        fus = [labels.index(f"{d}_ddot") for d in topo.fuselage_dofs]
        weights = np.array([pv[any_model.index(d)] for d in topo.fuselage_dofs])
        row = labels.index(out)
        # the plant's floor row is the point vector applied to the fuselage accelerations
        np.testing.assert_allclose(sys.C[row], weights @ sys.C[fus], rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(sys.D[row], weights @ sys.D[fus], rtol=1e-12, atol=1e-12)
        # and, independently, -w^2 times the point's displacement response
        disp = np.einsum("d,diw->iw", pv, X[[labels.index(d) for d in any_model.dofs]])
        np.testing.assert_allclose(X[row], -(w ** 2) * disp, rtol=1e-7, atol=1e-9)


def test_tyre_and_stroke_outputs_are_the_gear_links(any_model):
    topo = any_model.topology
    groups = output_groups(any_model)
    assert len(groups["tyre"]) == len(topo.gears)
    assert len(groups["stroke"]) == sum(1 for g in topo.gears if g.actuator)
    sys = any_model.to_statespace()
    for gear, out in zip(topo.gears, groups["tyre"]):
        # compression of the tyre: 1 per metre of runway under it, -1 per metre of tyre body
        row = sys.output_labels.index(out)
        assert sys.D[row, sys.input_labels.index(gear.ground)] == 1.0
        assert sys.C[row, any_model.index(gear.tyre)] == -1.0


# -- the model with two occupants ---------------------------------------------------------


def test_two_occupants_each_its_own_transmissibility(two, model):
    topo = two.topology
    assert [o.name for o in topo.occupants] == ["pilot", "passenger"]
    # the passenger has the paper's pilot values: its seat-to-head curve is the paper's
    np.testing.assert_allclose(_response(seat_to_head(two, OMEGA, occupant="passenger")),
                               _response(seat_to_head(model, OMEGA)), rtol=1e-9)
    np.testing.assert_allclose(
        seat_base_transmissibility(two, OMEGA, occupant="passenger").complex.ravel(),
        seat_base_transmissibility(model, OMEGA).complex.ravel(), rtol=1e-9)
    pilot = seat_to_head(two, OMEGA, occupant="pilot")
    assert pilot.response.output_labels == ["y_h_ddot"]
    assert not np.allclose(_response(pilot), _response(seat_to_head(model, OMEGA)))
    pv = load_model(TWO, "pilot")
    for name in ("pilot", "passenger"):
        # the full model's ratio of responses equals the transfer function of the
        # occupant on its own moving floor
        full = floor_to_head(two, OMEGA, occupant=name)
        alone = floor_to_head(pv, OMEGA, occupant=name)
        assert alone.system is not None and full.system is None
        np.testing.assert_allclose(_response(full), _response(alone), rtol=1e-6)
        assert np.isfinite(_response(runway_to_head(two, 10.0, OMEGA, occupant=name))).all()
    with pytest.raises(ValueError, match="no occupant 'copilot'; the model has pilot, passenger"):
        seat_to_head(two, occupant="copilot")


def test_pilot_variant_drives_each_occupant_from_its_own_floor(two):
    pv = load_model(TWO, "pilot")
    sys = pv.to_statespace()
    floors = {o.name: o.floor_input for o in pv.topology.occupants}
    assert floors == {"pilot": "floor_seat_mount", "passenger": "floor_pax_seat_mount"}
    assert sys.input_labels == list(floors.values())
    assert output_groups(pv)["tyre"] == []
    for occ in pv.topology.occupants:
        other = next(o for o in pv.topology.occupants if o is not occ)
        assert sys[occ.head, occ.floor_input].dcgain() == pytest.approx(1.0, abs=1e-12)
        assert sys[occ.head, other.floor_input].dcgain() == pytest.approx(0.0, abs=1e-12)


def test_two_occupants_comfort_and_active_gear_per_occupant(two, model):
    runs = {}
    for name in ("pilot", "passenger"):
        r = random_runway_rms(two, "C", 10.0, n_freq=2048, occupant=name)
        assert r.occupant == name and r.outputs[0] == f"{two.topology.occupant(name).seat}_ddot"
        assert math.isfinite(r.a_w) and r.a_w > 0 and r.comfort == comfort.comfort_label(r.a_w)
        runs[name] = r
    assert runs["pilot"].a_w != runs["passenger"].a_w
    sweep_ = comfort_speed_sweep(two, classes=("C",), speeds=[10.0], n_freq=2048,
                                 occupant="passenger")
    assert sweep_.occupant == "passenger"
    assert sweep_.a_w[0, 0] == pytest.approx(runs["passenger"].a_w, rel=1e-12)
    assert band_check(two, occupant="passenger").runway.a_w == pytest.approx(
        random_runway_rms(two, "C", 10.0, occupant="passenger").a_w, rel=1e-12)
    run = bump_run(two, duration=2.0)
    designs = [skyhook_design(two), lqg_design(two)]
    metric = {}
    for name in ("pilot", "passenger"):
        res = compare(two, designs, [run], occupant=name)
        assert res.occupant == name
        values = res.metrics["bump", "lqg"]
        assert all(math.isfinite(v) for v in values.values())
        metric[name] = values
    assert metric["pilot"]["seat_a_w"] != metric["passenger"]["seat_a_w"]
    assert metric["pilot"]["stroke_peak"] == metric["passenger"]["stroke_peak"]


def test_two_occupants_populations_and_sweeps(two, model):
    # the passenger's default population samples the paper pilot's values: same draws
    pax = pilot_population(two, 40, seed=7, occupant="passenger")
    paper = pilot_population(model, 40, seed=7)
    assert pax.seat == "px_s" and pax.head == "px_h"
    np.testing.assert_allclose(pax.peak_frequency_hz, paper.peak_frequency_hz, rtol=1e-9)
    assert occupant_chain(two, "passenger")[1][-1] == "px_h"
    assert occupant_chain(two)[0] == "y_s"
    res = sweep(two, {"links.px_seat_suspension.k": np.array([2.0e4, 3.1e4, 4.0e4])})
    assert np.isfinite(res.frequencies_hz).all()
    free = free_vibration(two, duration=0.2, n_samples=21)
    assert np.isfinite(free.outputs).all()
    assert free.outputs[free.output_labels.index("y_tn"), 0] == 0.001


# -- the command line and the report --------------------------------------------------------


def test_cli_modes_on_every_example(capsys):
    for path, n in ((RENAMED, 11), (TWO, 16)):
        assert main(["modes", "--model", str(path), "--json"]) == 0
        data = json.loads(capsys.readouterr().out)
        assert len(data["frequencies_hz"]) == n and data["paper_hz"] is None
        assert main(["modes", "--model", str(path), "--variant", "pilot"]) == 0
        assert "pilot" in capsys.readouterr().out


def test_cli_comfort_gives_a_verdict_per_occupant(capsys):
    assert main(["comfort", "--model", str(TWO), "--json"]) == 0
    both = json.loads(capsys.readouterr().out)["occupants"]
    assert [v["occupant"] for v in both] == ["pilot", "passenger"]
    for v in both:
        assert v["comfort"] == comfort.comfort_label(v["seat_a_w_m_s2"])
    assert main(["comfort", "--model", str(TWO), "--occupant", "passenger", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == both[1]
    assert main(["comfort", "--model", str(TWO)]) == 0
    text = capsys.readouterr().out
    assert "Ride comfort of the pilot" in text and "Ride comfort of the passenger" in text
    assert main(["comfort", "--model", str(TWO), "--occupant", "copilot"]) == 2
    assert "no occupant 'copilot'; the model has pilot, passenger" in capsys.readouterr().err
    # the renamed model's verdict is the paper's, but for the occupant's name
    assert main(["comfort", "--json"]) == 0
    paper = json.loads(capsys.readouterr().out)
    assert main(["comfort", "--model", str(RENAMED), "--json"]) == 0
    ren = json.loads(capsys.readouterr().out)
    assert (paper.pop("occupant"), ren.pop("occupant")) == ("pilot", "seat")
    dofs = dict(zip(paper_model().dofs, load_model(RENAMED).dofs))
    paper["dominant_mode"]["dof"] = dofs[paper["dominant_mode"]["dof"]]
    assert ren == paper


@pytest.mark.parametrize("path", [RENAMED, TWO], ids=["renamed", "two_occupants"])
def test_cli_report_on_a_model_file(path, tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["report", "--out", str(out), "--model", str(path)]) == 0
    index = (out / "index.md").read_text()
    model = load_model(path)
    for occ in model.topology.occupants:
        assert f"free_vibration_{occ.name}_head.png" in index or occ.name == "seat"
    for line in index.splitlines():
        if line.startswith("![") or line.startswith("Files:"):
            for name in re.findall(r"\]\(([^)]+)\)", line):
                assert (out / name).stat().st_size > 50, name
    assert "Table 2" not in index and "## Errata" not in index and "errata.md" not in index
    assert "- errata: the errata are the reference paper's" in index  # left out, and why
    assert "nan" not in (out / "active_comparison.txt").read_text()
    if len(model.topology.occupants) > 1:
        assert "| passenger | C | 10 |" in index


# -- the format's own example ----------------------------------------------------------------


def _doc_example() -> str:
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    return re.search(r"```toml\n(.*?)```", text, re.S).group(1)


def test_the_format_example_loads_on_its_own(tmp_path):
    path = tmp_path / "bicycle.toml"
    path.write_text(_doc_example())
    m = load_model(path)
    topo = m.topology
    assert [o.name for o in topo.occupants] == ["seat"]
    assert [(g.name, g.ground, g.actuator) for g in topo.gears] == [
        ("nose_gear", "r_n", "u_n"), ("main_gear", "r_m", None)]
    assert runway_geometry(m).wheelbase == pytest.approx(7.76 + 1.94)
    groups = output_groups(m)
    assert groups["tyre"] == ["tyre_n", "tyre_m"] and groups["stroke"] == ["stroke_n"]
    assert math.isfinite(random_runway_rms(m, "C", 10.0).a_w)
    # its occupant is one body, seat and head at once
    assert comfort_speed_sweep(m, ("C",), [10.0]).a_w[0, 0] == pytest.approx(
        random_runway_rms(m, "C", 10.0).a_w, rel=1e-3)
    np.testing.assert_allclose(_response(seat_to_head(m, OMEGA)), 1.0, rtol=1e-12)


def test_a_model_without_pitch_says_what_to_declare(tmp_path):
    text = _doc_example().replace('pitch = "theta"', "")
    text = re.sub(r"\[bodies\.theta\]\n(.+\n)+?\n", "", text)
    text = re.sub(r'^(forward|aft) = .*\n', "", text, flags=re.M)
    text = text.replace('symbols = { forward = "l_p" }\n', "")
    path = tmp_path / "flat.toml"
    path.write_text(text)
    m = load_model(path)
    assert m.topology.fuselage_dofs == ("y_f",)
    with pytest.raises(ModelError, match="'full' variant has no pitch DOF.*declare fuselage.pitch"):
        runway_geometry(m)
    with pytest.raises(ModelError, match="'vertical' variant.*use the 'full' or 'aircraft'"):
        runway_geometry(paper_model("vertical"))


def test_a_gear_on_the_bounce_body_stands_at_the_centre_of_gravity(tmp_path):
    text = _doc_example().replace('top = "main_gear_mount"', 'top = "y_f"')
    text = re.sub(r"\[points\.main_gear_mount\]\naft = .*\n", "", text)
    path = tmp_path / "cg_gear.toml"
    path.write_text(text)
    m = load_model(path)
    gear = m.topology.gear("main_gear")
    assert gear.point is None
    geom = runway_geometry(m)
    np.testing.assert_allclose(geom.x, [-7.76, 0.0])
    assert geom.points == ("nose_gear_mount", "y_f")
    assert geom.wheelbase == pytest.approx(7.76)


def test_comfort_of_a_model_without_occupant_says_so():
    aircraft = paper_model("aircraft")
    with pytest.raises(ModelError, match="'aircraft' variant has no occupant.*name the outputs"):
        random_runway_rms(aircraft, "C", 10.0)
    r = random_runway_rms(aircraft, "C", 10.0, outputs=["y_f_ddot"], n_freq=2048)
    assert r.a_w is None and r.occupant is None and math.isfinite(r.rms["y_f_ddot"])
    with pytest.raises(ModelError, match="the model has no occupant"):
        band_check(aircraft)
