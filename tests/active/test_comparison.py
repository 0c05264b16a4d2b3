"""Passive against active over taxi runs: a zero controller is the passive plant, the metrics are
linear in the runway, and the passive run is the plain forced response of the model."""

import control
import numpy as np
import pytest

from aircraft_ss.active.comparison import METRICS, ComparisonResult, compare
from aircraft_ss.active.designs import skyhook_design
from aircraft_ss.active.runs import Run, bump_run
from aircraft_ss.model.shipped import paper_model


@pytest.fixture(scope="module")
def model():
    return paper_model()


@pytest.fixture(scope="module")
def runs(model):
    small = bump_run(model, height=0.02, duration=3.0, dt=2e-3)
    big = bump_run(model, height=0.04, duration=3.0, dt=2e-3)
    return (Run("small", small.time, small.inputs, small.ground_inputs, small.speed, small.profile),
            Run("big", big.time, big.inputs, big.ground_inputs, big.speed, big.profile))


@pytest.fixture(scope="module")
def result(model, runs):
    return compare(model, {"sky": skyhook_design(model), "zero": skyhook_design(model, c_sky=0.0, name="zero")},
                   runs)


def test_a_zero_skyhook_is_the_passive_plant(result):
    assert isinstance(result, ComparisonResult) and list(result.designs) == ["passive", "sky", "zero"]
    for run in ("small", "big"):
        for metric in METRICS:
            assert result.value(run, "zero", metric) == pytest.approx(result.value(run, "passive", metric),
                                                                      rel=1e-9, abs=1e-12), metric
        assert result.value(run, "passive", "force_peak") == 0.0
        assert result.reduction(run, "zero") == pytest.approx(0.0, abs=1e-9)


def test_every_metric_doubles_with_the_bump(result):
    # the closed loops are linear and start at rest: twice the runway, twice every r.m.s. and peak
    for design in result.designs:
        for metric in METRICS:
            small, big = result.value("small", design, metric), result.value("big", design, metric)
            if small == 0.0:
                assert big == 0.0
                continue
            assert big / small == pytest.approx(2.0, rel=1e-9), (design, metric)
        assert result.reduction("big", design) == pytest.approx(result.reduction("small", design), abs=1e-9)


def test_the_passive_run_is_the_forced_response_of_the_model(model, runs, result):
    sys = model.to_statespace()
    run = runs[1]
    U = np.zeros((sys.ninputs, run.time.size))
    for k, g in enumerate(run.ground_inputs):
        U[sys.input_labels.index(g)] = run.inputs[k]
    ref = control.forced_response(sys, T=run.time, U=U)
    ours = result.responses["big", "passive"]
    names = [f"{model.topology.fuselage['bounce']}_ddot", *[o for o in sys.output_labels
                                                          if o.startswith(("stroke_", "tyre_"))]]
    assert len(names) > 3
    for name in names:
        y = np.asarray(ours.outputs)[list(ours.output_labels).index(name)]
        r = np.asarray(ref.outputs)[sys.output_labels.index(name)]
        np.testing.assert_allclose(y, r, atol=1e-6 * np.abs(r).max())
    stroke = [o for o in sys.output_labels if o.startswith("stroke_")]
    peak = max(np.abs(np.asarray(ref.outputs)[sys.output_labels.index(o)]).max() for o in stroke)
    assert result.value("big", "passive", "stroke_peak") == pytest.approx(peak, rel=1e-6)


def test_skyhook_damps_the_fuselage_and_pushes(result):
    assert result.value("big", "sky", "force_peak") > 0
    assert result.value("big", "sky", "cg_rms") < result.value("big", "passive", "cg_rms")
    assert result.reduction("big", "sky", "cg_rms") == pytest.approx(
        1 - result.value("big", "sky", "cg_rms") / result.value("big", "passive", "cg_rms"), rel=1e-12)


def test_table_text_and_reduction_refusals(result):
    rows = result.table("big")
    assert [r["metric"] for r in rows] == [*METRICS, "seat_a_w_change"]
    for r in rows[:-1]:
        assert all(r[d] == result.value("big", d, r["metric"]) for d in result.designs)
    assert rows[-1]["sky"] == pytest.approx(-100 * result.reduction("big", "sky"))
    assert "sky" in result.text("big")
    with pytest.raises(ValueError):
        result.reduction("big", "sky", "force_peak")          # passive has no force to reduce
    with pytest.raises(ValueError):
        result.value("rough", "sky", "seat_a_w")
    with pytest.raises(ValueError):
        result.value("big", "sky", "comfort")


def test_compare_refusals(model, runs):
    sky = skyhook_design(model)
    with pytest.raises(ValueError, match="duplicate or reserved name 'passive'"):
        compare(model, {"passive": sky}, runs)
    with pytest.raises(ValueError, match="run names must be unique"):
        compare(model, sky, (runs[0], runs[0]))
    with pytest.raises(ValueError, match="built for another model"):
        compare(paper_model(k_fs=50e3), sky, runs)
    with pytest.raises(ValueError, match="at least one Run"):
        compare(model, sky, ())
    r = runs[0]
    wrong = Run("swapped", r.time, r.inputs, tuple(reversed(r.ground_inputs)), r.speed, r.profile)
    with pytest.raises(ValueError, match="run 'swapped' drives"):
        compare(model, sky, (wrong,))
    coarse = bump_run(model, duration=3.0, dt=0.02)
    with pytest.raises(ValueError, match="aliased"):
        compare(model, sky, (coarse,))
