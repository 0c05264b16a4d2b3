"""The 22-state plant against the second-order model it comes from."""

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.model.statespace import output_groups


@pytest.fixture(scope="module")
def plant(model):
    return model.to_statespace()


def test_states_inputs_outputs(model, plant):
    assert plant.nstates == 22
    assert plant.state_labels == list(model.dofs) + [f"{d}_dot" for d in model.dofs]
    assert plant.input_labels == ["r_n", "r_l", "r_r", "u_n", "u_l", "u_r"]
    out = plant.output_labels
    for d in model.dofs:
        assert d in out and f"{d}_dot" in out
    for d in ("y_tn", "y_tl", "y_tr"):  # not proper: the tyre damper passes r' into them
        assert f"{d}_ddot" not in out
    for d in model.dofs[3:]:
        assert f"{d}_ddot" in out
    for name in ("stroke_n", "stroke_l", "stroke_r", "tyre_n", "tyre_l", "tyre_r", "floor_ddot"):
        assert name in out
    sub = plant["y_h_ddot", "r_n"]
    assert sub.input_labels == ["r_n"] and sub.output_labels == ["y_h_ddot"]


def direct_response(model, w):
    """(-w^2 M + j w C + K)^-1 [j w C_r + K_r, B_u]: displacement per input."""
    Z = -w * w * model.M + 1j * w * model.C + model.K
    rhs = np.hstack([1j * w * model.C_r + model.K_r, model.B_u])
    return np.linalg.solve(Z, rhs)


def test_frequency_response_equals_direct_solution(model, plant):
    omega = np.logspace(-1, 3.2, 60)
    resp = control.frequency_response(plant, omega).complex  # (outputs, inputs, freq)
    out = plant.output_labels
    seat = model.point_vector("seat_mount")
    groups = output_groups(model)
    for k, w in enumerate(omega):
        X = direct_response(model, w)
        expect = {}
        for i, d in enumerate(model.dofs):
            expect[d] = X[i]
            expect[f"{d}_dot"] = 1j * w * X[i]
            expect[f"{d}_ddot"] = -w * w * X[i]
        for name in groups["stroke"] + groups["tyre"]:
            link = {"stroke_n": "nose_gear", "stroke_l": "left_gear", "stroke_r": "right_gear",
                    "tyre_n": "nose_tyre", "tyre_l": "left_tyre", "tyre_r": "right_tyre"}[name]
            u, g = model.link_vector(link)
            expect[name] = -(u @ X - np.r_[g, np.zeros(3)])
        expect["floor_ddot"] = -w * w * (seat @ X)
        for name, value in expect.items():
            if name not in out:
                continue
            got = resp[out.index(name), :, k]
            scale = np.abs(value).max()
            assert np.abs(got - value).max() <= 1e-9 * scale, (name, w)


def test_uniform_runway_rise_lifts_everything(model, plant):
    g = plant.dcgain()
    out, inp = plant.output_labels, plant.input_labels
    runway = [inp.index(r) for r in ("r_n", "r_l", "r_r")]
    rise = g[:, runway].sum(axis=1)
    for d in model.dofs:
        expected = 0.0 if d in ("theta", "phi") else 1.0
        assert rise[out.index(d)] == pytest.approx(expected, abs=1e-12)
    for name in ("stroke_n", "stroke_l", "stroke_r", "tyre_n", "tyre_l", "tyre_r"):
        assert rise[out.index(name)] == pytest.approx(0.0, abs=1e-12)


def test_actuator_sign_convention(model, plant):
    """u_n > 0 extends the nose gear: pushes its mount up and the nose tyre down."""
    g = plant.dcgain()
    out, j = plant.output_labels, plant.input_labels.index("u_n")
    # a tricycle is statically determinate: an internal gear force changes no tyre
    # load, so the gear spring alone takes it: stroke = -u_n / k_ln exactly
    k_ln = model.description.value("k_ln")
    assert g[out.index("stroke_n"), j] == pytest.approx(-1.0 / k_ln, rel=1e-9)
    for tyre in ("tyre_n", "tyre_l", "tyre_r"):
        assert abs(g[out.index(tyre), j]) < 1e-12 / k_ln
    nose = model.point_vector("nose_gear_mount")
    x = g[[out.index(d) for d in model.dofs], j]
    assert nose @ x == pytest.approx(1.0 / k_ln, rel=1e-9)   # the nose rises by the stroke


def test_undamped_plant_poles_are_the_natural_frequencies(model, table2):
    p = paper_model().to_statespace(damping=False).poles()
    assert np.abs(p.real).max() < 1e-9 * np.abs(p).max()
    f = np.sort(np.abs(p.imag))[::2] / (2 * np.pi)
    np.testing.assert_allclose(f, model.modes().frequencies_hz, rtol=1e-9)
    np.testing.assert_allclose(f, table2, atol=0.01)


def test_damped_plant_is_stable(plant):
    assert plant.poles().real.max() < 0


def test_pilot_variant_takes_floor_motion():
    s = paper_model("pilot").to_statespace()
    assert s.input_labels == ["floor"]
    assert s.nstates == 10
    assert "y_s_ddot" not in s.output_labels  # the seat damper passes the floor rate
    g = s.dcgain()
    for d in ("y_s", "y_p", "y_l", "y_u", "y_h"):
        assert g[s.output_labels.index(d), 0] == pytest.approx(1.0)


def test_velocity_outputs_restore_true_velocity(model, plant):
    # at high frequency the tyre velocity per unit runway rate tends to c_t / (m_t * j w) * j w ...:
    # check the feedthrough D equals M^-1 C_r on the tyre velocity rows
    out = plant.output_labels
    i = out.index("y_tn_dot")
    assert plant.D[i, 0] == pytest.approx(model.description.value("c_tn") / model.description.value("m_tn"))
