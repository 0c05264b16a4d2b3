"""Drop tests: the energy balance, a lossless gear returns the sink rate, and the textbook limits of
the strut efficiency."""

import numpy as np
import pytest

from aircraft_ss.model.gearlaws import G, OleoStrut, Tyre, calibrate_oleo
from aircraft_ss.nonlinear.droptest import DropTest, drop_test

W = 86e3          # N, one main gear of the paper aircraft


@pytest.fixture(scope="module")
def strut():
    return calibrate_oleo(W, 408e3, 625e3, name="main")


def test_the_energy_absorbed_is_the_energy_the_masses_lose(strut):
    test = drop_test(strut, Tyre(1.59e6, 4066.0), W / G, 260.0, 3.0, duration=0.25, dt=2e-4)
    assert isinstance(test, DropTest)
    assert test.energy_error < 1e-4
    # the strut and tyre take energy out of the masses; an oleo strut's efficiency is about 0.7-0.9
    ke = 0.5 * (W / G + 260.0) * 3.0 ** 2
    assert 0 < test.energy_lost < 1.1 * ke
    assert 0.6 < test.efficiency < 0.95
    assert test.stroke.max() < strut.stroke      # 3 m/s without bottoming


def test_a_lossless_gear_stores_what_the_masses_lose():
    # no damping anywhere: an isothermal gas spring, the top-out stop and an elastic tyre. What the
    # masses lose is the elastic energy stored at the end, in closed form:
    #   gas: p0 V0 ln(V0 / (V0 - A s)) - p_atm A s for s > 0 (its preload times s below 0),
    #   stop: k_stop s^2 / 2 for s < 0, tyre: k_t d^2 / 2 for d > 0
    from aircraft_ss.model.gearlaws import P_ATM

    strut = OleoStrut(area=0.01, inflation_pressure=1.5e6, gas_volume=4e-3, stroke=0.35, c_linear=0.0,
                      c_quad_compression=0.0, c_quad_rebound=0.0, polytropic=1.0, stop_stiffness=1e7,
                      name="spring")
    tyre = Tyre(1.0e6, 0.0)
    m, mt, vs = 2000.0, 40.0, 1.0
    test = drop_test(strut, tyre, m, mt, vs, duration=0.2, dt=1e-4)

    def stored(s, d):
        sp = max(s, 0.0)
        gas = (strut.inflation_pressure * strut.gas_volume
               * np.log(strut.gas_volume / (strut.gas_volume - strut.area * sp)) - P_ATM * strut.area * sp)
        gas += strut.preload * min(s, 0.0)
        return gas + 0.5 * strut.stop_stiffness * min(s, 0.0) ** 2 + 0.5 * tyre.stiffness * max(d, 0.0) ** 2

    change = stored(test.stroke[-1], test.tyre_deflection[-1]) - stored(test.stroke[0], test.tyre_deflection[0])
    ke = 0.5 * (m + mt) * vs ** 2
    assert test.stroke.max() > 0.05                       # it did compress
    assert test.energy_lost == pytest.approx(change, abs=1e-4 * ke)
    assert test.absorbed == pytest.approx(change, abs=1e-3 * ke)


def test_a_harder_landing_strokes_further_and_loads_more(strut):
    tyre = Tyre(1.59e6, 4066.0)
    soft = drop_test(strut, tyre, W / G, 260.0, 1.5, duration=0.25, dt=2e-4)
    hard = drop_test(strut, tyre, W / G, 260.0, 3.0, duration=0.25, dt=2e-4)
    assert hard.stroke.max() > soft.stroke.max()
    assert hard.strut_force.max() > soft.strut_force.max()
    assert hard.energy_lost > 3.0 * soft.energy_lost      # about (3/1.5)^2 of the kinetic part
    assert "energy absorbed" in str(hard)


def test_refusals(strut):
    tyre = Tyre(1.59e6, 4066.0)
    for kwargs, name in (({"mass": 0.0}, "mass"), ({"sink_rate": -1.0}, "sink_rate"), ({"dt": 0.0}, "dt")):
        args = {"mass": 1e3, "tyre_mass": 50.0, "sink_rate": 2.0, **kwargs}
        with pytest.raises(ValueError, match=name):
            drop_test(strut, tyre, **args)


def test_a_step_too_coarse_for_the_strut_damping_is_substepped_to_the_fine_answer(strut):
    # c / m_t = 625e3 / 50 = 1.25e4 1/s: RK4 needs dt below about 2.8 / 1.25e4 = 0.2 ms; at 1 ms it used
    # to overflow to NaN silently. Now RK4 substeps within each recorded step, and says so.
    from aircraft_ss.nonlinear.droptest import RK4_DROP, drop_step_bound

    tyre = Tyre(1.59e6, 4066.0)
    lam = drop_step_bound(strut, tyre, 1e3, 50.0, 2.0)
    assert lam > strut.c_linear / 50.0                     # at least the linear damping on the tyre mass
    coarse = drop_test(strut, tyre, 1e3, 50.0, 2.0, duration=0.05, dt=1e-3)
    assert coarse.substeps == int(np.ceil(1e-3 * lam / RK4_DROP)) > 1
    assert "RK4 at dt / " in str(coarse)
    fine = drop_test(strut, tyre, 1e3, 50.0, 2.0, duration=0.05, dt=1e-3 / coarse.substeps)
    assert fine.substeps == 1 and "RK4 at" not in str(fine)
    # the same RK4 steps: the recorded samples are the fine run's every substeps-th, to rounding
    np.testing.assert_allclose(coarse.stroke, fine.stroke[::coarse.substeps], rtol=0, atol=1e-12)
    np.testing.assert_allclose(coarse.strut_force, fine.strut_force[::coarse.substeps], rtol=1e-10, atol=1e-6)
    # and a step beyond the bound without substeps would indeed be unstable: the linearised two-mass
    # system's fastest eigenvalue times the unsplit step is outside RK4's stability interval (2.785)
    assert 1e-3 * lam > 2.785


def test_an_absurd_sink_rate_is_refused_before_it_runs():
    # the quadratic damping at 1e150 m/s would need about 1e149 RK4 steps: refused, naming why
    soft = OleoStrut(area=0.01, inflation_pressure=1.5e6, gas_volume=4e-3, stroke=0.35, c_linear=1e3,
                     c_quad_compression=1e3, c_quad_rebound=1e3, name="soft")
    with pytest.raises(ValueError, match=r"RK4 steps for the strut damping at sink_rate = 1e\+150 m/s"):
        drop_test(soft, Tyre(1e6, 0.0), 1e3, 50.0, 1e150, duration=0.01, dt=1e-4)
