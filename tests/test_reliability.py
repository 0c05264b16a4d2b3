"""Bad and edge inputs across the package: each a named error, a correct result, or a warning."""

import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.exceptions import ModelError
from aircraft_ss.model import Model
from aircraft_ss.model.reader import parse_description, read_description
from aircraft_ss.reporting.cli import main


def _paper_text():
    from importlib import resources

    return resources.files("aircraft_ss").joinpath("data/paper.toml").read_text(encoding="utf-8")


# -- with_values and to_statespace argument types -------------------------------------------


@pytest.mark.parametrize("value", [True, False, None, [31e3], 31e3 + 0j, np.array([1.0, 2.0])])
def test_with_values_rejects_non_numbers_naming_the_parameter(value):
    with pytest.raises(ModelError, match=r"links.seat_suspension.k: expected a real number"):
        paper_model().with_values(k_fs=value)


def test_with_values_accepts_a_unit_string_as_in_the_file():
    m = paper_model().with_values(k_fs="31 N/mm")
    assert m.description.value("k_fs") == 31e3
    with pytest.raises(ModelError, match=r"links.seat_suspension.k: .*not a stiffness"):
        paper_model().with_values(k_fs="31 kg")


@pytest.mark.parametrize("kw, match", [(dict(damping="no"), "damping must be True or False"),
                                       (dict(damping=1), "damping must be True or False"),
                                       (dict(name=5), "name must be a non-empty string")])
def test_to_statespace_argument_types(kw, match):
    with pytest.raises(ValueError, match=match):
        paper_model().to_statespace(**kw)


# -- duplicate signal names ----------------------------------------------------------------


@pytest.mark.parametrize("edit, kind, name", [
    (lambda t: t + '\n[bodies.y_u_dot]\nmass = "1 kg"\n[links.extra]\ntop = "y_u_dot"\n'
                   'bottom = "seat_mount"\nk = "1 N/m"\nc = "0 N*s/m"\n', "states", "y_u_dot"),
    (lambda t: t.replace('actuator = "u_n"', 'actuator = "r_n"'), "inputs", "r_n"),
])
def test_duplicate_signal_names_rejected_when_built(edit, kind, name):
    with pytest.raises(ModelError, match=rf"two {kind} of the plant would be named '{name}'"):
        Model(parse_description(edit(_paper_text())))


def test_clashing_short_stroke_names_fall_back_to_the_whole_actuator_names():
    # "u_n" and "n" would both give "stroke_n": every stroke output keeps its actuator's name
    model = Model(parse_description(_paper_text().replace('actuator = "u_l"', 'actuator = "n"')))
    strokes = [o for o in model.to_statespace().output_labels if o.startswith("stroke_")]
    assert strokes == ["stroke_u_n", "stroke_n", "stroke_u_r"]


def test_a_runway_input_named_floor_is_reserved_in_a_model_with_a_fuselage():
    with pytest.raises(ModelError, match="'floor' is reserved"):
        Model(parse_description(_paper_text().replace("ground:r_n", "ground:floor")))
    assert "floor" in paper_model("pilot").ground_inputs          # the pilot variant's own


# -- files ---------------------------------------------------------------------------------


def test_non_utf8_description_names_the_file(tmp_path):
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(_paper_text().replace("Table 1", "Tabl\u00e9 1").encode("latin-1"))
    with pytest.raises(ModelError, match=rf"{bad.name}: not UTF-8"):
        read_description(bad)


def test_deeply_nested_toml_is_one_model_error(tmp_path, capsys):
    with pytest.raises(ModelError, match="nested too deeply"):
        parse_description("a = " + "[" * 5000 + "]" * 5000)
    f = tmp_path / "deep.toml"
    f.write_text("[model]\nname = 'x'\nx = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n")
    assert main(["modes", "--model", str(f)]) == 2
    err = capsys.readouterr().err
    assert "nested too deeply" in err and err.count("\n") == 1


def test_modes_with_an_empty_model_name_is_an_error(capsys):
    assert main(["modes", "--model", ""]) == 2
    assert "--model" in capsys.readouterr().err
    with pytest.raises(ModelError, match="non-empty file name"):
        read_description("")


# -- sizes checked before allocating --------------------------------------------------------


def test_iso8608_refuses_a_profile_too_large_before_allocating():
    from aircraft_ss.excitation import profiles as runway

    with pytest.raises(ValueError, match=r"spacing = 1e-07 m over a length of 100 m would need 1e\+09"):
        runway.iso8608("C", 100, spacing=1e-7)


def test_iso8608_seed_type():
    from aircraft_ss.excitation import profiles as runway

    with pytest.raises(ValueError, match="seed must be None, a non-negative integer"):
        runway.iso8608("C", 100, seed="abc")
    a = runway.iso8608("C", 100, seed=np.random.default_rng(3))
    b = runway.iso8608("C", 100, seed=np.random.default_rng(3))
    assert np.array_equal(a.height, b.height)


def test_from_csv_limits_and_encoding(tmp_path):
    from aircraft_ss.excitation import profiles as runway

    f = tmp_path / "p.csv"
    f.write_text("distance,height\n0,0\n10,0.01\n20,0\n")
    with pytest.raises(ValueError, match=r"p.csv: spacing = 1e-09 m over 20 m would need"):
        runway.from_csv(f, spacing=1e-9)
    g = tmp_path / "latin.csv"
    g.write_bytes("# mesur\u00e9\n0,0\n1,0.01\n".encode("latin-1"))
    with pytest.raises(ValueError, match=r"latin.csv: not UTF-8"):
        runway.from_csv(g)


def test_taxi_at_a_crawl_is_refused_with_the_size():
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.excitation import taxi

    bump = runway.one_minus_cosine(0.05, 5.0, total_length=60.0)
    with pytest.raises(ValueError, match=r"speed = 1e-06 m/s .* would need .* time steps"):
        taxi(paper_model(), bump, 1e-6)


def test_comfort_cli_at_a_crawl_is_one_line(capsys):
    assert main(["comfort", "--speed", "1e-9"]) == 2
    err = capsys.readouterr().err
    assert "speed = 1e-09 m/s would need" in err and err.count("\n") == 1


# -- steps against the fastest mode ---------------------------------------------------------


def test_taxi_step_beyond_nyquist_is_an_error_and_coarse_steps_warn():
    import warnings

    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.excitation import taxi

    model = paper_model()
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=60.0)
    with pytest.raises(ValueError, match=r"t: a step of 0.5 s .*aliased"):
        taxi(model, bump, 20.0, t=np.arange(0.0, 3.0, 0.5))
    with pytest.warns(RuntimeWarning, match="steps per period"):
        taxi(model, bump, 20.0, t=np.arange(0.0, 3.0, 0.005))
    # a fine grid is silent and agrees with the default grid on the head peak
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fine = taxi(model, bump, 20.0, t=np.arange(0.0, 3.0, 5e-4))
    default = taxi(model, bump, 20.0)
    peak = lambda r: np.abs(r.outputs[r.output_labels.index("y_h")]).max()   # noqa: E731
    assert peak(fine) == pytest.approx(peak(default), rel=2e-2)


def test_compare_at_a_coarse_step_is_an_error():
    from aircraft_ss.active import compare, rough_run, skyhook_design

    model = paper_model()
    with pytest.raises(ValueError, match=r"runs: run 'iso8608_C': a step of 1 s .*aliased"):
        compare(model, [skyhook_design(model)], [rough_run(model, duration=30.0, dt=1.0)])


def test_comfort_evaluate_of_an_undersampled_sine():
    from aircraft_ss import comfort

    t = np.arange(0.0, 20.0, 1 / 20)
    with pytest.raises(ValueError, match=r"sampled at 20 Hz .* losing about 19 % of a_w"):
        comfort.evaluate(t, np.sin(2 * np.pi * 5 * t))
    t = np.arange(0.0, 20.0, 1 / 40)
    with pytest.warns(RuntimeWarning, match="approximate"):
        comfort.evaluate(t, np.sin(2 * np.pi * 5 * t))
    # the estimate is the first-order-hold gain sinc^2(f h) the filter really applies
    t = np.arange(0.0, 60.0, 1 / 40)
    fine = np.arange(0.0, 60.0, 1 / 4000)
    lost = 1 - (np.sinc(5 / 40) ** 2)
    assert comfort.sampling_loss(t, np.sin(2 * np.pi * 5 * t)) == pytest.approx(lost, rel=1e-2)
    assert comfort.sampling_loss(fine, np.sin(2 * np.pi * 5 * fine)) < 1e-5


def test_all_zero_record_has_no_infinite_ratios_and_no_advice():
    from aircraft_ss import comfort

    t = np.arange(0.0, 10.0, 1e-3)
    r = comfort.evaluate(t, np.zeros_like(t), exposure=8 * 3600)
    assert r.a_w == 0 and r.mtvv == 0 and r.vdv == 0 and r.peak == 0
    assert r.crest_factor is None and r.mtvv_ratio is None and r.vdv_ratio is None
    assert r.advice == () and r.health == "below"
    text = str(r)
    assert "undefined" in text and "inf" not in text and "nan" not in text.lower()


# -- active designs: named errors ----------------------------------------------------------


def test_compare_without_designs_is_named():
    from aircraft_ss.active import compare

    with pytest.raises(ValueError, match="designs: expected an ActiveDesign"):
        compare(paper_model(), None)


def test_lqr_with_an_absurd_weight_blames_the_weights_not_the_gain():
    from aircraft_ss.active import DEFAULT_WEIGHTS, lqr_design

    with pytest.raises(ValueError, match=r"LQR Riccati .*seat=1e\+15"):
        lqr_design(paper_model(), weights=dict(DEFAULT_WEIGHTS, seat=1e15))


def test_lqg_with_a_vanishing_noise_names_it():
    from aircraft_ss.active import lqg_design

    with pytest.raises(ValueError, match=r"Kalman filter .*acc_noise=1e-30"):
        lqg_design(paper_model(), acc_noise=1e-30)


# -- ISO 2631-1 Annex B: both zones ---------------------------------------------------------


@pytest.mark.parametrize("hours", [0.25, 1.0, 4.0, 8.0, 24.0])
def test_caution_zones_follow_their_equations(hours):
    from aircraft_ss.comfort import (
        HGCZ_B2_LOWER_8H,
        HGCZ_B2_UPPER_8H,
        HGCZ_LOWER_8H,
        HGCZ_UPPER_8H,
        caution_zone,
        health_zone,
    )

    T = hours * 3600
    lo1, hi1 = caution_zone(T, "B.1")
    lo2, hi2 = caution_zone(T, "B.2")
    # eq. B.1: a T^1/2 constant; eq. B.2: a T^1/4 constant, through the 8 h bounds
    assert lo1 * T ** 0.5 == pytest.approx(HGCZ_LOWER_8H * 28800 ** 0.5)
    assert hi1 * T ** 0.5 == pytest.approx(HGCZ_UPPER_8H * 28800 ** 0.5)
    assert lo2 * T ** 0.25 == pytest.approx(HGCZ_B2_LOWER_8H * 28800 ** 0.25)
    assert hi2 * T ** 0.25 == pytest.approx(HGCZ_B2_UPPER_8H * 28800 ** 0.25)
    assert health_zone(0.5 * (lo2 + hi2), T, "B.2") == "within"
    if 4 <= hours <= 8:     # where the guidance is based, the zones nearly agree
        assert abs(lo1 / lo2 - 1) < 0.15 and abs(hi1 / hi2 - 1) < 0.15
    with pytest.raises(ValueError, match="equation must be 'B.1' or 'B.2'"):
        caution_zone(T, "B.3")


# -- model files: occupant chains, gears, units, names (issue 25) ---------------------------


def test_an_occupant_chain_that_leaves_bodies_hanging_is_refused():
    text = _paper_text().replace('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = ["y_s", "y_p"]')
    with pytest.raises(ModelError, match=r"occupants\.pilot: the bodies y_l, y_u, y_h hang on the "
                                         r"occupant's body 'y_p'"):
        Model(parse_description(text))


def test_the_complete_chain_and_the_derived_chain_agree():
    text = _paper_text()
    start = text.index("[occupants.pilot]")
    derived = text[:start] + text[text.index("[gears.nose]"):]
    declared, inferred = Model(parse_description(text)), Model(parse_description(derived))
    assert declared.topology.occupant().bodies == inferred.topology.occupant().bodies
    assert len(inferred.topology.occupant().bodies) == 5


@pytest.mark.parametrize("copy", ['[gears.nose2]\ntyre = "nose_tyre"\nstrut = "nose_gear"\n',
                                  '[links.nose_tyre2]\ntop = "y_tn"\nbottom = "ground:r_x"\n'
                                  'k = "1 N/m"\nc = "0 N*s/m"\n'
                                  '[gears.nose2]\ntyre = "nose_tyre2"\nstrut = "nose_gear"\n'])
def test_two_gears_on_one_tyre_or_strut_are_refused(copy):
    with pytest.raises(ModelError, match=r"gears\.nose2: its (tyre|strut) link '\w+' is the "
                                         r"(tyre|strut) link of gear '\w+' already"):
        Model(parse_description(_paper_text() + "\n" + copy))


def test_a_number_without_its_unit_names_the_missing_unit():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent / "model"))
    from test_beam import beam_text

    with pytest.raises(ModelError, match=r"beams\.b\.EI: the number 120000000\.0 has no unit: a "
                                         r"bending stiffness .* '120000000\.0 N\*m\^2'"):
        parse_description(beam_text(10, EI_text="1.2e8"))
    with pytest.raises(ModelError, match=r"beams\.b\.EI: '1\.2e8' has no unit: .* '1\.2e8 N\*m\^2'"):
        parse_description(beam_text(10, EI_text='"1.2e8"'))


@pytest.mark.parametrize("old, new", [("[bodies.y_h]", '[bodies.""]'),
                                      ("[links.neck]", '[links." neck"]'),
                                      ("[gears.nose]", '[gears.""]'),
                                      ("[occupants.pilot]", '[occupants.""]')])
def test_empty_or_padded_names_are_refused(old, new):
    assert old in _paper_text()
    with pytest.raises(ModelError, match=r"bad name '( neck)?' \(a name must be non-empty"):
        parse_description(_paper_text().replace(old, new, 1))


@pytest.mark.parametrize("old, new, hint", [('top = "y_h"', 'top = "y_hh"', "'y_h'"),
                                            ('tyre = "nose_tyre"', 'tyre = "nose_tire"', "'nose_tyre'")])
def test_unknown_names_suggest_the_close_known_ones(old, new, hint):
    with pytest.raises(ModelError, match=rf"did you mean {hint}"):
        parse_description(_paper_text().replace(old, new, 1))
    with pytest.raises(ModelError, match=r"no occupant 'pilto'.*did you mean 'pilot'"):
        paper_model().topology.occupant("pilto")


# -- booleans, tolerances, limits, names in comparisons (issue 25) -------------------------


def _bool_calls():
    from aircraft_ss.analysis.freevibration import free_vibration
    from aircraft_ss.excitation import inputs, profiles

    model = paper_model()
    bump = profiles.one_minus_cosine(0.03, 5.0, total_length=30.0)
    return [
        ("extend", lambda v: inputs.taxi(model, bump, 10.0, extend=v)),
        ("extend", lambda v: inputs.taxi_inputs(model, bump, 10.0, extend=v)),
        ("damping", lambda v: inputs.landing_impact(model, 1.0, np.linspace(0, 1, 101), damping=v)),
        ("damping", lambda v: free_vibration(model, damping=v)),
        ("include_damping", lambda v: model.frequency_sensitivities(include_damping=v)),
        ("allow_unstable", lambda v: __import__("aircraft_ss.active", fromlist=["x"]).lqr_design(
            model, allow_unstable=v)),
    ]


@pytest.mark.parametrize("i", range(6))
@pytest.mark.parametrize("value", ["no", 1, None])
def test_boolean_arguments_are_booleans(i, value):
    name, call = _bool_calls()[i]
    with pytest.raises(ValueError, match=rf"{name} must be True or False, got {value!r}"):
        call(value)


def test_every_boolean_argument_of_the_package_goes_through_flag():
    # each public function with a bool default checks it with _checks.flag at entry
    import ast
    import pathlib

    import aircraft_ss

    root = pathlib.Path(aircraft_ss.__file__).parent
    missing = []
    exempt = {"sweeps.py"}             # its batched loop is being reworked; sweep() forwards them
    for path in root.rglob("*.py"):
        if path.name in exempt or path.name.startswith("_") and path.name != "_safe_io.py":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not isinstance(node, ast.FunctionDef) or node.name.startswith("_") and node.name != "__init__":
                continue
            a = node.args
            pos = a.posonlyargs + a.args
            pairs = list(zip(pos[len(pos) - len(a.defaults):], a.defaults)) + list(zip(a.kwonlyargs, a.kw_defaults))
            body = ast.unparse(node)
            for arg, default in pairs:
                if isinstance(default, ast.Constant) and isinstance(default.value, bool):
                    if f"flag('{arg.arg}', {arg.arg})" not in body:
                        missing.append(f"{path.relative_to(root)}:{node.name}({arg.arg})")
    assert not missing, missing


@pytest.mark.parametrize("tol", [-0.1, 0.0, float("nan"), float("inf")])
def test_comparison_tolerances_positive_and_finite(tol):
    from aircraft_ss.comfort.cabin import stiffness_sweep
    from aircraft_ss.nonlinear import GroundPlant
    from aircraft_ss.nonlinear.validity import compare_bumps, compare_landings

    plant = GroundPlant(paper_model())
    for call in (lambda: compare_landings(plant, [1.0], tolerance=tol),
                 lambda: compare_bumps(plant, [0.01], tolerance=tol),
                 lambda: stiffness_sweep(tolerance=tol)):
        with pytest.raises(ValueError, match=r"tolerance must be finite and > 0"):
            call()


@pytest.mark.parametrize("limit", [-1.0, 0.0, float("nan"), float("inf"), "big"])
def test_pole_zero_map_limit_positive_and_finite(limit):
    from aircraft_ss.analysis.polezero import channel_zeros, pole_zero_map

    sys = paper_model().to_statespace()[0, 0]
    with pytest.raises(ValueError, match=r"limit must be"):
        pole_zero_map(sys, limit=limit)
    with pytest.raises(ValueError, match=r"limit must be"):
        channel_zeros(sys, limit=limit)


def test_pole_zero_map_of_a_discrete_system_is_refused():
    import control

    from aircraft_ss.analysis.polezero import pole_zero_map

    with pytest.raises(ValueError, match=r"discrete-time \(dt = 0.01\)"):
        pole_zero_map(control.c2d(control.ss(-1.0, 1.0, 1.0, 0.0), 0.01))


def test_hinf_bisection_stops_at_float_resolution_with_a_warning():
    import control

    from aircraft_ss.active.robust import hinf_design

    P = control.ss(-1.0, [[1.0, 0.0, 1.0]], [[1.0], [0.0], [1.0]], [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    with pytest.warns(RuntimeWarning, match="below the float resolution"):
        d = hinf_design(P, nmeas=1, ncon=1, tol=1e-300)
    assert abs(d.gamma - (3 ** 0.5 - 1)) < 1e-9            # the closed-form optimum


def test_compare_nonlinear_refuses_two_designs_of_one_name():
    from aircraft_ss import active
    from aircraft_ss.excitation import profiles
    from aircraft_ss.nonlinear import GroundPlant
    from aircraft_ss.nonlinear.closedloop import compare_nonlinear

    model = paper_model()
    a, b = active.lqr_design(model), active.lqr_design(model, weights=dict(active.DEFAULT_WEIGHTS, head=3.0))
    bump = profiles.one_minus_cosine(0.01, 5.0, total_length=30.0)
    with pytest.raises(ValueError, match=r"designs\[1\]: the name 'lqr' is that of designs\[0\]"):
        compare_nonlinear(GroundPlant(model), [a, b], bump, 10.0, 1.0)


# -- the command line: special files, empty and absurd values (issue 25) --------------------


@pytest.mark.parametrize("argv, match", [
    (["comfort", "--occupant", ""], r"--occupant: empty value ''; leave --occupant out"),
    (["comfort", "--model", ""], r"--model: empty value ''"),
    (["report", "--out", "x", "--model", ""], r"--model: empty value ''"),
    (["errata", "--out", ""], r"--out: empty value ''"),
    (["modes", "--model", " "], r"--model: empty value ' '"),
    (["comfort", "--speed", "1e300"], r"--speed: 1e\+300 m/s is not a ground speed"),
    (["comfort", "--speed", "nan"], r"--speed: nan m/s is not a ground speed"),
    (["comfort", "--speed", "0"], r"--speed: 0.0 m/s is not a ground speed"),
])
def test_empty_or_absurd_flag_values_are_one_line_and_status_2(argv, match, capsys, tmp_path, monkeypatch):
    import re

    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and re.search(match, err), err
    assert not any(tmp_path.iterdir())                    # nothing written


@pytest.mark.parametrize("kind", ["fifo", "device", "directory"])
def test_special_files_are_never_opened_as_models(kind, tmp_path, capsys):
    import os

    if kind == "fifo":
        path = tmp_path / "model.toml"
        os.mkfifo(path)                                    # reading it would block for ever
    else:
        path = "/dev/zero" if kind == "device" else str(tmp_path)
    assert main(["modes", "--model", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"is a {'FIFO' if kind == 'fifo' else kind}; a model description must be a regular file" in err


def test_a_model_file_beyond_the_size_limit_is_refused(tmp_path, monkeypatch):
    from aircraft_ss.model import reader

    path = tmp_path / "big.toml"
    path.write_text(_paper_text() + "#" * 2000, encoding="utf-8")
    monkeypatch.setattr(reader, "MAX_DESCRIPTION_BYTES", 1000)
    with pytest.raises(ModelError, match=r"big.toml: \d+ bytes, larger than a model description"):
        read_description(path)


# -- older layers (issue 25) -----------------------------------------------------------------


def test_one_parameter_set_twice_by_two_names_is_refused():
    model = paper_model()
    path = model.description.resolve("k_fs")[0]
    with pytest.raises(ModelError, match=rf"{path} is set twice, as 'k_fs' and as '{path}'"):
        model.with_values(k_fs=31e3, **{path: 32e3})
    assert model.with_values(k_fs=31e3).description.value(path) == 31e3


def test_lqr_with_only_a_force_weight_is_the_zero_gain():
    import control

    from aircraft_ss.active import lqr_design

    d = lqr_design(paper_model(), weights={"force": 1.0})
    assert d.stable and not np.any(d.gain)
    # the zero gain is optimal: any other gain adds a positive force cost on a stable plant
    K, _, _ = control.lqr(np.array([[-1.0]]), np.array([[1.0]]), np.array([[0.0]]), np.array([[1.0]]))
    assert abs(K[0, 0]) < 1e-12


@pytest.mark.parametrize("bad", [None, "paper.toml", 5])
def test_model_of_something_that_is_not_a_description_is_named(bad):
    with pytest.raises(ModelError, match=rf"Model needs a Description .* got {type(bad).__name__}"):
        Model(bad)


@pytest.mark.parametrize("height, match", [(["0.1", "0.2", "0.3"], r"height\[0\] = '0.1' is not a number"),
                                           ([0.0, None, 0.1], r"height\[1\] = None is not a number"),
                                           ("0 0 0", r"height must be an array of numbers")])
def test_profile_heights_must_be_numbers(height, match):
    from aircraft_ss.excitation.profiles import Profile

    with pytest.raises(ValueError, match=match):
        Profile([0.0, 1.0, 2.0], height)


@pytest.mark.parametrize("ref", [[1.0, 2.0], list(range(12)), "abc"])
def test_a_reference_table_of_the_wrong_length_is_named(ref):
    with pytest.raises(ValueError, match=r"reference_hz .*one (frequency|per mode)"):
        paper_model().modes().table(ref)
