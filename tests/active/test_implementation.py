"""Actuator, computation delay and roll-off in the generalized plant (active.implementation)."""


import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active.implementation import Actuator, Rolloff
from aircraft_ss.active.robust import generalized_plant


@pytest.fixture(scope="module")
def model():
    return paper_model()


def response(G, out, inp, w):
    sys = G.system
    i, j = sys.input_labels.index(inp), sys.output_labels.index(out)
    A, B, C, D = (np.asarray(M) for M in (sys.A, sys.B, sys.C, sys.D))
    return np.array([C[j] @ np.linalg.solve(1j * x * np.eye(A.shape[0]) - A, B[:, i])
                     + D[j, i] for x in w])


def pade(tau, order, s):
    num, den = control.pade(tau, order)
    return np.polyval(num, s) / np.polyval(den, s)


@pytest.mark.parametrize("order", [1, 2])
def test_command_to_delivered_force_is_delay_then_actuator(model, order):
    act = Actuator(bandwidth_hz=20.0, order=order, damping=0.6)
    G = generalized_plant(model, actuator=act, delay=2e-3, delay_order=3)
    w = 2 * np.pi * np.array([0.5, 5.0, 20.0, 80.0])
    s = 1j * w
    wa = 2 * np.pi * 20.0
    Ga = wa / (s + wa) if order == 1 else wa ** 2 / (s ** 2 + 2 * 0.6 * wa * s + wa ** 2)
    expect = pade(2e-3, 3, s) * Ga / 1.2e4                 # the default force weight, on the force
    np.testing.assert_allclose(response(G, "z_u_n", "u_n", w), expect, rtol=1e-9)
    rate = response(G, "z_rate_u_l", "u_l", w)
    np.testing.assert_allclose(rate, s * pade(2e-3, 3, s) * Ga / act.rate_limit, rtol=1e-9)
    # the command of one gear moves no other gear's force
    assert np.abs(response(G, "z_u_r", "u_n", w)).max() < 1e-14


def test_rolloff_weight(model):
    ro = Rolloff(corner_hz=10.0, ratio=50.0, reference=2e4)
    G = generalized_plant(model, rolloff=ro)
    w = 2 * np.pi * np.array([0.1, 10.0, 1e3, 1e5])
    s = 1j * w
    wc = 2 * np.pi * 10.0
    expect = (s / wc + 1) / (s / (50 * wc) + 1) / 2e4
    np.testing.assert_allclose(response(G, "z_roll_u_l", "u_l", w), expect, rtol=1e-9)


def test_force_limit_weight_without_force_performance(model):
    G = generalized_plant(model, {"seat": 1.0, "stroke": 20.0}, actuator=Actuator(force_limit=25e3),
                          rolloff=Rolloff())
    w = np.array([1.0])
    wa = 2 * np.pi * Actuator().bandwidth_hz
    np.testing.assert_allclose(response(G, "z_force_u_n", "u_n", w), wa / (1j + wa) / 25e3, rtol=1e-9)


def test_without_options_the_plant_is_unchanged(model):
    a, b = generalized_plant(model), generalized_plant(model, delay=0.0)
    for M in ("A", "B", "C", "D"):
        np.testing.assert_array_equal(getattr(a.system, M), getattr(b.system, M))


def test_bad_options(model):
    with pytest.raises(ValueError, match="order"):
        Actuator(order=3)
    with pytest.raises(ValueError, match="ratio"):
        Rolloff(ratio=0.5)
    with pytest.raises(ValueError, match="delay"):
        generalized_plant(model, delay=-1e-3)
    with pytest.raises(TypeError, match="Actuator"):
        generalized_plant(model, actuator=0.01)


def test_load_enters_with_the_delivered_force(model):
    from aircraft_ss.active.implementation import Load

    G0 = generalized_plant(model)
    G = generalized_plant(model, actuator=Actuator(), load=Load(force=2e3, corner_hz=0.5))
    assert G.disturbances[-3:] == ("d_u_n", "d_u_l", "d_u_r")
    w = 2 * np.pi * np.array([0.05, 0.5, 3.0])
    low = 2e3 * (2 * np.pi * 0.5) / (1j * w + 2 * np.pi * 0.5)
    for out in ("stroke_n", "z_seat", "acc_nose_gear_mount"):
        np.testing.assert_allclose(response(G, out, "d_u_n", w), low * response(G0, out, "u_n", w),
                                   rtol=1e-8)
    # the force weights count the actuator's force, not the load
    assert np.abs(response(G, "z_u_n", "d_u_n", w)).max() == 0.0
    with pytest.raises(TypeError, match="Load"):
        generalized_plant(model, load=5e3)
