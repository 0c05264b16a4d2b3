"""Gear laws: the polytropic gas spring in closed form, its linearisation, statics, tyres that never pull."""

import math

import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.gearlaws import P_ATM, OleoStrut, Tyre, calibrate_oleo


def _strut(**kw):
    args = dict(area=0.01, inflation_pressure=2.0e6, gas_volume=3.0e-3, stroke=0.25, c_linear=1.0e4,
                c_quad_compression=2.0e4, c_quad_rebound=6.0e4, polytropic=1.3, name="test.oleo")
    args.update(kw)
    return OleoStrut(**args)


def test_gas_force_is_the_polytropic_law():
    # p V^n = p0 V0^n with V = V0 - A s; force = (p - p_atm) A
    st = _strut()
    s = np.array([0.0, 0.05, 0.1, 0.2, 0.25])
    V = st.gas_volume - st.area * s
    p = st.inflation_pressure * (st.gas_volume / V) ** st.polytropic
    np.testing.assert_allclose(st.gas_force(s), (p - P_ATM) * st.area, rtol=1e-14)
    assert st.gas_force(0.0) == pytest.approx(st.preload)
    assert st.gas_force(-0.1) == st.gas_force(0.0)              # held at full extension
    # isothermal n = 1: p V constant, halving the volume doubles the pressure
    iso = _strut(polytropic=1.0)
    half = iso.gas_volume / 2 / iso.area
    assert iso.gas_force(half) == pytest.approx((2 * iso.inflation_pressure - P_ATM) * iso.area, rel=1e-14)


def test_stiffness_is_the_derivative_of_the_gas_force():
    st = _strut()
    s = np.linspace(0.01, 0.24, 12)
    h = 1e-6
    fd = (st.gas_force(s + h) - st.gas_force(s - h)) / (2 * h)
    np.testing.assert_allclose(st.stiffness(s), fd, rtol=1e-7)
    assert np.all(np.diff(st.stiffness(s)) > 0)                  # a hardening spring


def test_damping_is_the_slope_of_the_force_at_rest():
    st = _strut(friction=500.0, friction_velocity=0.02)
    s, h = 0.1, 1e-7
    slope = (st.force(s, h) - st.force(s, -h)) / (2 * h)
    assert float(slope) == pytest.approx(st.damping, rel=1e-6)
    assert st.damping == pytest.approx(1.0e4 + 500.0 / 0.02)


def test_force_parts_quadratic_orifice_asymmetric_and_stops():
    st = _strut()
    s, v = 0.1, 0.5
    gas = float(st.gas_force(s))
    assert float(st.force(s, v)) == pytest.approx(gas + 1e4 * v + 2e4 * v * v)
    assert float(st.force(s, -v)) == pytest.approx(gas - 1e4 * v - 6e4 * v * v)
    # beyond the stroke and above full extension the stop's penalty spring
    assert float(st.force(st.stroke + 1e-3, 0.0)) == pytest.approx(float(st.gas_force(st.stroke + 1e-3)) + 1e8 * 1e-3)
    assert float(st.force(-1e-3, 0.0)) == pytest.approx(st.preload - 1e5)


def test_static_stroke_carries_the_load_and_refuses_what_it_cannot():
    st = _strut()
    for load in (0.3 * st.gas_force(st.stroke), 0.9 * st.gas_force(st.stroke)):
        assert load > st.preload
        s = st.static_stroke(load)
        assert 0 < s < st.stroke
        assert float(st.gas_force(s)) == pytest.approx(load, rel=1e-12)
    with pytest.raises(ModelError, match="test.oleo: the gas volume bottoms out"):
        st.static_stroke(1.01 * float(st.gas_force(st.stroke)))
    with pytest.raises(ModelError, match="does not compress the strut"):
        st.static_stroke(0.5 * st.preload)


@pytest.mark.parametrize("load, k, c", [(44e3, 673e3, 143e3), (88e3, 408e3, 625e3), (5e3, 2e5, 1e4)])
def test_calibrated_strut_linearises_to_the_target_spring_and_damper(load, k, c):
    st = calibrate_oleo(load, k, c, name="g")
    s = st.static_stroke(load)
    assert float(st.stiffness(s)) == pytest.approx(k, rel=1e-10)
    assert st.damping == pytest.approx(c, rel=1e-12)
    # the design pressures: static gauge 10 MPa, extended 1/4 of static absolute, full stroke 3x static
    p_static = load / st.area + P_ATM
    assert p_static - P_ATM == pytest.approx(10e6, rel=1e-12)
    assert st.inflation_pressure == pytest.approx(p_static / 4, rel=1e-12)
    p_full = st.inflation_pressure * (st.gas_volume / (st.gas_volume - st.area * st.stroke)) ** st.polytropic
    assert p_full == pytest.approx(3 * p_static, rel=1e-10)
    # orifice sizing: the quadratic force at the design sink rate is 1.5 times the load
    assert st.c_quad_compression * 3.048 ** 2 == pytest.approx(1.5 * load)
    assert st.orifice_area() == pytest.approx(math.sqrt(850 * st.area ** 3 / (2 * 0.81 * st.c_quad_compression)))


def test_calibration_refusals():
    with pytest.raises(ModelError, match="friction slope"):
        calibrate_oleo(44e3, 673e3, 100.0, name="nose")
    with pytest.raises(ModelError, match="pressure_ratio must be > 1"):
        calibrate_oleo(44e3, 673e3, 143e3, pressure_ratio=1.0)
    with pytest.raises(ModelError, match="gas_volume .* is used up"):
        _strut(gas_volume=0.002)
    with pytest.raises(ModelError, match="must exceed the atmospheric"):
        _strut(inflation_pressure=P_ATM)
    with pytest.raises(ModelError, match="c_linear must be >= 0"):
        _strut(c_linear=-1.0)


def test_tyre_spring_damper_in_contact_never_pulls_and_continuous_at_touchdown():
    t = Tyre(1.0e6, 5.0e3, damping_onset=0.002)
    assert float(t.force(0.01, 0.2)) == pytest.approx(1e6 * 0.01 + 5e3 * 0.2)
    assert float(t.force(0.001, 0.2)) == pytest.approx(1e6 * 0.001 + 5e3 * 0.5 * 0.2)   # half the onset
    assert float(t.force(-0.01, 1.0)) == 0.0
    assert float(t.force(0.005, -100.0)) == 0.0                                         # no tension
    d = np.linspace(-1e-3, 1e-3, 2001)
    f = t.force(d, 1.0)
    assert np.max(np.abs(np.diff(f))) < 2 * 1e6 * 1e-6 + 5e3 * 1e-6 / 0.002 * 1.01    # no jump
    with pytest.raises(ModelError, match="tyre.damping must be >= 0"):
        Tyre(1e6, -1.0)
