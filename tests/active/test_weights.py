"""One convention for the weights of every design (aircraft_ss.active.weights): per named signal, in inverse units."""

import math
import warnings

import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import (
    DEFAULT_PERFORMANCE,
    DEFAULT_WEIGHTS,
    active_plant,
    generalized_plant,
    inverse_unit,
    lqg_design,
    lqr_cost,
    lqr_design,
    weight_terms,
)
from aircraft_ss.algorithms.synthesis import h2_norm
from aircraft_ss.comfort import random_runway_rms


@pytest.fixture(scope="module")
def plant(model):
    return active_plant(model)


OLD = {"seat": 3.0, "stroke": 4e6, "force": 1e-9}          # weights on squares, version 0.2


def _deprecated(call):
    with pytest.warns(DeprecationWarning, match=r"weights on squares.*is deprecated, use .*weights=dict"):
        return call()


def test_deprecated_squares_give_the_same_lqr_design(plant):
    """lqr_design(stroke=4e6) (1/m^2) is lqr_design(weights={stroke: 2000}) (1/m), the rest at defaults."""
    old = _deprecated(lambda: lqr_design(plant, **OLD))
    new = lqr_design(plant, weights=dict(DEFAULT_WEIGHTS, **{k: math.sqrt(v) for k, v in OLD.items()}))
    np.testing.assert_allclose(old.gain, new.gain, rtol=1e-9, atol=1e-12 * np.abs(new.gain).max())
    # and the squared weights are the cost's W, as the old form stated them
    cost = _deprecated(lambda: lqr_cost(plant, **OLD))
    assert cost.W[cost.outputs.index("stroke_n"), cost.outputs.index("stroke_n")] == pytest.approx(4e6)
    assert cost.R_u[0, 0] == pytest.approx(1e-9)
    # the default design: the same gain as the old default weights on squares
    sq = {"seat": 10.0, "head": 0.0, "bounce": 0.1, "pitch": 1.0, "roll": 1.0, "stroke": 1e6,
          "tyre": 1e2, "force": 1e-8}
    assert {k: v ** 2 for k, v in DEFAULT_WEIGHTS.items()} == pytest.approx(sq, rel=1e-12)
    np.testing.assert_allclose(lqr_design(plant).gain, _deprecated(lambda: lqr_design(plant, **sq)).gain,
                               rtol=1e-9)


def test_deprecated_squares_give_the_same_lqg_design(plant):
    old = _deprecated(lambda: lqg_design(plant, **OLD))
    new = lqg_design(plant, weights=dict(DEFAULT_WEIGHTS, **{k: math.sqrt(v) for k, v in OLD.items()}))
    for a, b in ((old.controller.A, new.controller.A), (old.controller.B, new.controller.B),
                 (old.controller.C, new.controller.C)):
        np.testing.assert_allclose(a, b, rtol=1e-8, atol=1e-10 * np.abs(b).max())


def test_deprecated_keyword_of_the_generalized_plant_gives_the_same_plant(model):
    w = {"seat": 1.0, "stroke": 1 / 0.05, "force": 1 / 1.2e4}
    with pytest.warns(DeprecationWarning, match=r"generalized_plant\(performance=...\) is deprecated"):
        old = generalized_plant(model, performance=w)
    new = generalized_plant(model, weights=w)
    for a, b in zip(old.partition(), new.partition()):
        np.testing.assert_array_equal(a, b)
    with pytest.raises(TypeError, match="not both"):
        lqr_design(model, weights=DEFAULT_WEIGHTS, stroke=1e6)


def test_the_same_weights_mean_the_same_cost_in_lqr_and_h2(model, plant):
    """{stroke_n: 1/0.05} is z = stroke_n / 0.05 in both: the LQR's C row and the H2 plant's z row."""
    w = {"stroke_n": 1 / 0.05, "force": 1e-4}
    cost = lqr_cost(plant, weights=w)
    P = generalized_plant(model, w)
    sysp = plant.system
    k = sysp.output_labels.index("stroke_n")
    np.testing.assert_allclose(math.sqrt(cost.W[0, 0]) * cost.Cz[0], sysp.C[k] / 0.05, rtol=1e-12)
    _, _, _, C1, _, _, D12, _, _ = P.partition()
    z = P.performance.index("z_stroke_n")
    np.testing.assert_allclose(C1[z, :sysp.nstates], sysp.C[k] / 0.05, rtol=1e-12)
    np.testing.assert_allclose(D12[P.performance.index("z_u_n")], [1e-4, 0, 0])
    assert cost.R_u[0, 0] == pytest.approx(1e-8)


def test_the_iso_weighting_is_stated_where_it_applies(model, plant):
    """The seat is Wk-weighted in the generalized plant (its H2 norm is the seat a_w), not in the LQR."""
    terms = {t.signal: t for t in weight_terms(plant, {"seat": 2.0, "stroke": 1.0}, defaults={},
                                               iso_roles=("seat", "head"))}
    assert terms["y_s_ddot"].iso == "Wk" and terms["stroke_n"].iso == ""
    assert terms["y_s_ddot"].unit == "m/s²" and inverse_unit(terms["y_s_ddot"].unit) == "s²/m"
    assert all(not t.iso for t in lqr_cost(plant).terms)
    assert "not ISO-weighted" in lqr_cost(plant).text()
    # 1 per 0.5 m/s^2 of Wk-weighted seat acceleration: the norm is a_w / 0.5
    P = generalized_plant(model, {"seat": 1 / 0.5, "force": 1e-4})
    a_w = random_runway_rms(model, "C", 10.0).a_w
    assert h2_norm(P.system[["z_seat"], ["w_runway"]]) == pytest.approx(a_w / 0.5, rel=0.02)


def test_a_signal_name_overrides_its_role_and_zero_leaves_it_out(plant):
    terms = weight_terms(plant, {"stroke": 20.0, "stroke_n": 40.0, "tyre": 0.0}, defaults={})
    assert [(t.signal, t.weight, t.key) for t in terms] == [
        ("stroke_n", 40.0, "stroke_n"), ("stroke_l", 20.0, "stroke"), ("stroke_r", 20.0, "stroke")]
    # a sequence of names takes the defaults' weights
    seq = weight_terms(plant, ["seat", "force"], defaults=DEFAULT_PERFORMANCE)
    assert [t.weight for t in seq] == [DEFAULT_PERFORMANCE["seat"]] + [DEFAULT_PERFORMANCE["force"]] * 3


def test_defaults_leave_out_what_the_model_lacks_but_a_named_role_is_refused():
    vert = active_plant(paper_model("vertical"))
    assert "phi_ddot" not in lqr_cost(vert).outputs
    with pytest.raises(ValueError, match="'roll' needs a signal.*leave it out"):
        weight_terms(vert, {"roll": 1.0}, defaults={})
    # the defaults, tweaked, with the missing role at 0: accepted
    cost = lqr_cost(vert, weights=dict(DEFAULT_WEIGHTS, pitch=0.0, roll=0.0, seat=5.0))
    assert "phi_ddot" not in cost.outputs and "theta_ddot" not in cost.outputs
    with pytest.raises(ValueError, match="'seat' needs an occupant"):
        weight_terms(active_plant(paper_model("aircraft")), {"seat": 1.0}, defaults={})


def test_new_form_gives_no_warning(plant, model):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        lqr_design(plant, weights=DEFAULT_WEIGHTS)
        generalized_plant(model, DEFAULT_PERFORMANCE)


def test_the_generalized_plant_states_which_signals_are_iso_weighted(model):
    P = generalized_plant(model, {"seat": 1.0, "y_s_ddot": 0.5, "force": 1e-4})
    iso = P.parameters["iso_weighting"]
    assert iso["z_seat"].startswith("Wk") and iso["z_y_s_ddot"] == "none" and iso["z_u_n"] == "none"
    assert P.parameters["performance"]["z_y_s_ddot"] == 0.5


def test_a_role_name_means_the_role_on_a_model_whose_dofs_carry_that_name():
    """The renamed paper model calls its DOFs 'seat', 'bounce', 'pitch', 'roll': the roles still win."""
    from pathlib import Path

    from aircraft_ss.active import active_plant, lqr_cost
    from aircraft_ss.model.shipped import load_model, paper_model

    renamed = load_model(Path(__file__).resolve().parents[2] / "docs" / "examples" / "renamed.toml")
    assert {"seat", "bounce", "pitch", "roll"} <= set(active_plant(renamed).system.output_labels)
    ours, paper = (lqr_cost(active_plant(m)).table() for m in (renamed, paper_model()))
    assert [(r["weight"], r["unit"]) for r in ours] == [(r["weight"], r["unit"]) for r in paper]
    assert all(r["signal"].endswith("_ddot") for r in ours[:4])
