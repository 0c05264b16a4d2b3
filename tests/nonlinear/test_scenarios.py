"""Nonlinear ground plant: gear laws, equilibrium, linearisation, energy, runs, integrator."""

import concurrent.futures

import numpy as np
import pytest

from aircraft_ss import ModelError
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.excitation import taxi as linear_taxi
from aircraft_ss.model.gearlaws import G, OleoStrut, Tyre, calibrate_oleo
from aircraft_ss.nonlinear import (
    GroundPlant,
    airborne_state,
    landing_run,
    monte_carlo,
    runway_inputs,
    takeoff_run,
    taxi_reference,
    taxi_run,
    taxi_runs,
)
from aircraft_ss.nonlinear.droptest import drop_test


@pytest.fixture(scope="module")
def plant(ground_plant):
    return ground_plant          # the session's (tests/conftest.py)


def link_kc(model, name):
    link = next(lk for lk in model.description.links if lk.name == name)
    return model.parameters[link.k_parameter], model.parameters[link.c_parameter]


# -- laws and calibration ------------------------------------------------------

def test_strut_calibrated_to_the_linear_gear(model, plant):
    for gear, law in zip(model.topology.gears, plant.laws):
        k, c = link_kc(model, gear.strut)
        s, h = law.static_stroke, 1e-6
        F = law.strut.force
        # two methods: the closed-form stiffness and a central difference of the force law
        assert law.strut.stiffness(s) == pytest.approx(k, rel=1e-12)
        assert (F(s + h, 0.0) - F(s - h, 0.0)) / (2 * h) == pytest.approx(k, rel=1e-6)
        assert (F(s, h) - F(s, -h)) / (2 * h) == pytest.approx(c, rel=1e-6)
        assert float(F(s, 0.0)) == pytest.approx(law.static_load, rel=1e-12)
        assert 0 < s < law.strut.stroke


def test_vectorised_strut_law_is_the_strut_law(plant):
    rng = np.random.default_rng(1)
    s = rng.uniform(-0.01, 0.8, (50, 3))
    v = rng.normal(0.0, 2.0, (50, 3))
    ref = np.column_stack([law.strut.force(s[:, i], v[:, i]) for i, law in enumerate(plant.laws)])
    np.testing.assert_allclose(plant.strut_forces(s, v), ref, rtol=1e-12)
    d = rng.uniform(-0.01, 0.05, (50, 3))
    ref = np.column_stack([law.tyre.force(d[:, i], v[:, i]) for i, law in enumerate(plant.laws)])
    np.testing.assert_allclose(plant.tyre_forces(d, v), ref, rtol=1e-12, atol=1e-9)


def test_gas_spring_stiffens_and_quadratic_damping_is_asymmetric():
    strut = calibrate_oleo(86e3, 408e3, 625e3)
    s = strut.static_stroke(86e3)
    assert strut.stiffness(s + 0.1) > strut.stiffness(s) > strut.stiffness(s - 0.1)
    v = 2.0
    comp = strut.force(s, v) - strut.force(s, 0.0)
    reb = strut.force(s, 0.0) - strut.force(s, -v)
    assert reb - comp == pytest.approx((strut.c_quad_rebound - strut.c_quad_compression) * v ** 2, rel=1e-9)


def test_tyre_never_pulls():
    tyre = Tyre(1.59e6, 4066.0)
    d = np.linspace(-0.05, 0.05, 201)
    for v in (-20.0, -1.0, 0.0, 1.0, 20.0):
        assert np.all(tyre.force(d, v) >= 0)
    assert np.all(tyre.force(d[d <= 0], 5.0) == 0)


def test_gas_volume_that_bottoms_out_is_refused(model, plant):
    law = plant.laws[1]
    small = OleoStrut(area=law.strut.area, inflation_pressure=0.5e6,
                      gas_volume=law.strut.area * 0.3, stroke=0.25, c_linear=1e5,
                      c_quad_compression=1e4, c_quad_rebound=3e4, name="gears.left.oleo")
    with pytest.raises(ModelError, match=r"gears\.left\.oleo.*bottoms out under the static load"):
        GroundPlant(model, struts={"left": small})
    with pytest.raises(ModelError, match="no gear 'tail'"):
        GroundPlant(model, struts={"tail": {}})


# -- equilibrium and linearisation -----------------------------------------------

def test_static_equilibrium_balances_the_weight(model, plant):
    xdd, (s, sd, d, dd, Fs, Ft) = plant.accelerations(np.zeros(2 * model.n), np.zeros(3), np.zeros(3))
    forces = model.M @ xdd
    assert np.abs(forces).max() < 1e-9 * plant.weight
    total_mass = float(plant.rise @ model.M @ plant.rise)
    assert plant.weight == pytest.approx(total_mass * G, rel=1e-12)
    assert Ft.sum() == pytest.approx(plant.weight, rel=1e-9)  # the tyres carry the whole weight
    np.testing.assert_allclose(s, plant.s_eq, rtol=1e-12)


def test_airborne_state_is_an_equilibrium_under_lift(model, plant):
    y0 = airborne_state(plant)
    xdd, q = plant.accelerations(y0, np.zeros(3), np.zeros(3), lift=1.0)
    assert np.abs(model.M @ xdd).max() < 1e-6 * plant.weight
    np.testing.assert_allclose(q[5], 0.0)  # tyres unloaded
    assert np.all(q[0] < 0)  # struts on their top-out stops


def jacobian(fun, z0, steps):
    cols = []
    for i, h in enumerate(steps):
        e = np.zeros(z0.size)
        e[i] = h
        cols.append((fun(z0 + e) - fun(z0 - e)) / (2 * h))
    return np.array(cols).T


def test_linearisation_is_the_linear_plant(model, plant):
    sys = plant.iosystem()
    lin = model.to_statespace()
    assert sys.state_labels == lin.state_labels
    assert sys.input_labels[:lin.ninputs] == lin.input_labels
    assert sys.output_labels[:lin.noutputs] == lin.output_labels
    x0, u0 = np.zeros(sys.nstates), np.zeros(sys.ninputs)
    hx = np.full(sys.nstates, 1e-7)
    hu = np.array([1e-7] * 3 + [1.0] * 3 + [1e-7] * 3)  # m, N, m/s
    A = jacobian(lambda x: sys.updfcn(0, x, u0, {}), x0, hx)
    B = jacobian(lambda u: sys.updfcn(0, x0, u, {}), u0, hu)
    C = jacobian(lambda x: sys.outfcn(0, x, u0, {}), x0, hx)
    D = jacobian(lambda u: sys.outfcn(0, x0, u, {}), u0, hu)
    k, m = lin.noutputs, lin.ninputs
    for got, want in ((A, lin.A), (B[:, :m], lin.B), (C[:k], lin.C), (D[:k, :m], lin.D)):
        assert np.abs(got - want).max() <= 1e-6 * np.abs(want).max()
    # the runway rates enter only while a tyre is airborne
    assert np.abs(B[:, m:]).max() <= 1e-6 * np.abs(lin.B).max()


# -- drop test ---------------------------------------------------------------------

@pytest.mark.parametrize("gear", ["nose", "left"])
def test_drop_test_conserves_energy_with_an_oleo_efficiency(plant, model, gear):
    law = next(l for l in plant.laws if l.name == gear)
    tyre_mass = model.M[model.index(model.topology.gear(gear).tyre)].max()
    test = drop_test(law.strut, law.tyre, law.static_load / G, tyre_mass, 3.0, duration=0.3, dt=1e-4)
    assert test.energy_error < 1e-3
    # oleo-pneumatic strut efficiency, about 0.7-0.9 (see DropTest.efficiency)
    assert 0.7 <= test.efficiency <= 0.9
    assert test.tyre_force.min() >= 0
    assert test.stroke.max() < law.strut.stroke


# -- runs ------------------------------------------------------------------------------

@pytest.mark.slow
def test_landing_loads_grow_with_sink_rate_and_tyres_never_pull(plant):
    runs = [landing_run(plant, vs, duration=0.6) for vs in (1.0, 3.0)]
    for run in runs:
        assert run.tyre_force.min() >= 0
        assert np.all(run.bottom_margin > 0)
        assert "landing" in run.text()
        rows = run.table()                      # the package's table(): rows as dicts, one per gear
        assert [r["gear"] for r in rows] == list(run.gears)
        assert [r["peak_strut_load"] for r in rows] == list(run.peak_strut_load)
    assert runs[1].load_factor > runs[0].load_factor > 1.0
    assert np.all(runs[1].peak_strut_load > runs[0].peak_strut_load)


def test_bump_lifts_the_tyres_off(plant):
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    run = taxi_run(plant, bump, 20.0, dt=5e-4)
    assert np.all(run.airborne_time > 0)
    assert run.tyre_force.min() == 0.0
    assert run.comfort is not None and run.comfort.a_w > 0
    assert run.pilot_exceeds


def test_small_bump_agrees_with_the_linear_plant(model, plant):
    bump = runway.one_minus_cosine(0.001, 5.0, total_length=20.0)
    run = taxi_run(plant, bump, 20.0, duration=1.5, dt=5e-4)
    lin = linear_taxi(model, bump, 20.0, t=run.time, extend=True)
    out = dict(zip(lin.output_labels, lin.outputs))
    pairs = [(run.pilot_acceleration, out["floor_ddot"])]
    for i, gear in enumerate(model.topology.gears):
        name = f"stroke_{gear.actuator[2:]}"
        pairs.append((run.stroke[i] - plant.s_eq[i], out[name]))
    for got, want in pairs:
        assert np.abs(got - want).max() <= 0.01 * np.abs(want).max()
    assert np.all(run.airborne_time == 0)


def test_takeoff_lifts_the_weight_off_the_gear(plant):
    flat = runway.step(0.0, 0.0, total_length=10.0)
    run = takeoff_run(plant, flat, 20.0, 10.0)
    total = run.tyre_force.sum(axis=0) / plant.weight
    assert total[0] == pytest.approx(1.0, rel=1e-9)
    assert total[-1] < 0.05
    with pytest.raises(ValueError, match="liftoff_speed = 5 m/s must exceed start_speed = 10 m/s"):
        takeoff_run(plant, flat, 5.0, 1.0, start_speed=10.0)


def test_a_step_too_coarse_is_refused(plant):
    bump = runway.one_minus_cosine(0.01, 5.0, total_length=20.0)
    # ETDRK4 steps the linear plant exactly: only the stops and tyres of the gear laws limit it
    with pytest.raises(ValueError, match="too coarse for the stiffest mode of the gear laws"):
        taxi_run(plant, bump, 20.0, dt=5e-3)
    # RK4 is limited by the strut-damping pole near -2500 1/s
    lam = plant.stiffest_rate("rk4")
    assert 2000 < lam < 3000 and plant.stiffest_rate("etdrk4") < lam / 2
    with pytest.raises(ValueError, match="too coarse for the stiffest mode"):
        taxi_run(plant, bump, 20.0, dt=1.5e-3, method="rk4")
    taxi_run(plant, bump, 20.0, dt=1.5e-3, method="etdrk4")  # fine for ETDRK4
    taxi_run(plant, bump, 20.0, dt=1.5e-3)  # and for the default
    with pytest.raises(ValueError, match="method must be 'auto' or one of 'etdrk4', 'rk4', 'waveform'"):
        taxi_run(plant, bump, 20.0, method="euler")


#: solve_ivp references (tight RK45, the slowest part of these tests), one per runway
#: and time grid: the tests that compare several integrators with one reference share it
_REFERENCES = {}


def _reference(plant, profile, t):
    key = (id(plant), profile.height.tobytes(), profile.spacing, t[0], t[-1], t.size)
    if key not in _REFERENCES:
        ref = taxi_reference(plant, profile, 20.0, t)
        _REFERENCES[key] = ref, plant.accelerations(ref, *runway_inputs(plant, profile, 20.0 * t, 20.0))
    return _REFERENCES[key]


def _agreement(plant, profile, run, every):
    """Largest difference over peak of strut and tyre loads, strokes, pilot acceleration."""
    t = run.time[::every]
    _, (xdd, q) = _reference(plant, profile, t)
    pv = plant.model.point_vector(plant.model.topology.occupant().point)
    return np.array([np.abs(got - want).max() / np.abs(want).max() for got, want in (
        (run.strut_force[:, ::every], q[4].T), (run.tyre_force[:, ::every], q[5].T),
        (run.stroke[:, ::every], q[0].T), (run.pilot_acceleration[::every], xdd @ pv))])


@pytest.mark.slow
@pytest.mark.parametrize("method, dt, tol", [("etdrk4", 5e-4, 1e-4), ("rk4", 5e-4, 1e-4),
                                             ("etdrk4", 1e-3, 4e-4), ("rk4", 1e-3, 1.5e-3)])
def test_integrators_agree_with_solve_ivp_through_lift_off(plant, method, dt, tol):
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    run = taxi_run(plant, bump, 20.0, duration=0.8, dt=dt, method=method)  # the mains lift off at 0.6 s
    assert _agreement(plant, bump, run, int(round(1e-3 / dt))).max() <= tol
    assert np.all(run.airborne_time > 0)


@pytest.mark.slow
def test_etdrk4_at_1ms_agrees_with_solve_ivp_on_a_rough_runway(plant):
    # ISO 8608 class C at 20 m/s, the tyres in contact: the linear strut-damping pole
    # (-2500 1/s) stepped exactly, ETDRK4 holds 1e-4 of every peak at 1 ms where RK4 misses
    rough = runway.iso8608("C", 40.0, seed=1)
    etd = taxi_run(plant, rough, 20.0, duration=0.5, dt=1e-3)       # 10 m of runway, 500 steps
    classic = taxi_run(plant, rough, 20.0, duration=0.5, dt=1e-3, method="rk4")
    err_etd, err_rk4 = _agreement(plant, rough, etd, 1), _agreement(plant, rough, classic, 1)
    assert err_etd.max() <= 1e-4
    assert err_rk4[0] > 10 * err_etd[0]  # the strut load, where the stiff pole shows


@pytest.mark.slow
def test_waveform_agrees_with_etdrk4_and_solve_ivp(plant):
    from aircraft_ss.algorithms.expint import Waveform
    from aircraft_ss.nonlinear.integrators import _stepper

    rough = runway.iso8608("C", 40.0, seed=1)
    stepper = _stepper(plant, 1e-3, "waveform")
    before = stepper.fallbacks  # the cached stepper counts over every run
    wave = taxi_run(plant, rough, 20.0, duration=0.5, method="waveform")
    etd = taxi_run(plant, rough, 20.0, duration=0.5)
    assert np.abs(wave.strut_force - etd.strut_force).max() <= 2e-5 * etd.peak_strut_load.max()
    assert _agreement(plant, rough, wave, 1).max() <= 1e-4
    assert isinstance(stepper, Waveform) and stepper.fallbacks == before  # every window converged


@pytest.mark.parametrize("steps", [1, 2, 3])
def test_waveform_on_the_shortest_runs(plant, steps):
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    wave = taxi_run(plant, bump, 20.0, duration=steps * 1e-3, method="waveform")
    etd = taxi_run(plant, bump, 20.0, duration=steps * 1e-3)
    assert wave.strut_force.shape == (3, steps + 1)
    assert np.abs(wave.strut_force - etd.strut_force).max() <= 1e-6 * etd.peak_strut_load.max()


def test_waveform_converges_at_high_order_where_the_tyre_damping_ramps(plant):
    # within 2 mm of lifting off, a tyre's damping (and so the remainder) depends on the
    # runway rate: each step's nodes take that step's rate, so halving the step still
    # divides the difference to ETDRK4 by more than 4
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    diff = []
    for dt in (1e-3, 5e-4):
        wave = taxi_run(plant, bump, 20.0, duration=0.4, dt=dt, method="waveform")
        etd = taxi_run(plant, bump, 20.0, duration=0.4, dt=dt)
        diff.append(np.abs(wave.strut_force - etd.strut_force).max() / etd.peak_strut_load.max())
    assert diff[0] < 1e-5 and diff[1] < diff[0] / 4


@pytest.mark.slow
def test_waveform_through_lift_off_and_its_etdrk4_fallback(plant):
    from aircraft_ss.algorithms.expint import Waveform
    from aircraft_ss.nonlinear import etd_matrices, remainder_function

    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    wave = taxi_run(plant, bump, 20.0, duration=0.8, method="waveform")  # every tyre leaves the runway
    assert np.all(wave.airborne_time > 0)
    assert _agreement(plant, bump, wave, 1).max() <= 5e-4
    # several runs at once: the same figures (to the sweeps' tolerance)
    two = taxi_runs(plant, [bump, runway.one_minus_cosine(0.02, 5.0, total_length=30.0)], 20.0,
                    duration=0.8, method="waveform")
    assert np.abs(two[0].strut_force - wave.strut_force).max() <= 1e-5 * wave.peak_strut_load.max()
    # windows that never converge are halved down to the smallest, then stepped by ETDRK4 in
    # stretches twice as long each time (50, 100, 150 = what is left): one-step, so the stretches
    # together are exactly ETDRK4 over the whole run
    dt, N = 1e-3, 300
    th = np.arange(2 * N + 1) * dt / 2
    R = runway_inputs(plant, bump, 20.0 * th, 20.0)[0][:, None]
    RD = (R[2::2] - R[:-2:2]) / dt
    J, Jr, Jd, BN = etd_matrices(plant)
    stubborn = Waveform(J, Jr, Jd, dt, BN, window=200, max_sweeps=1, smallest=50)
    rem = remainder_function(plant, R, RD)
    got = stubborn.run(rem, np.zeros((1, 22)), R, RD, N)
    want = stubborn.etd.run(rem, np.zeros((1, 22)), R, RD, N)
    assert stubborn.fallbacks == 3
    assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


def test_waveform_refuses_what_it_cannot_run(model, plant):
    from aircraft_ss.nonlinear import stack_plants

    bump = runway.one_minus_cosine(0.01, 5.0, total_length=15.0)
    with pytest.raises(ValueError, match="method='waveform' runs one parameter set with the numpy engine"):
        taxi_runs(plant, [bump], 20.0, method="waveform", engine="numba")
    with pytest.raises(ValueError, match="method='waveform' runs one parameter set"):
        taxi_runs(stack_plants([plant, plant]), [bump, bump], 20.0, method="waveform")


def test_etdrk4_is_exact_on_the_linear_part(plant):
    # a tiny runway input leaves the remainder negligible, so ETDRK4 at 2 ms (beyond RK4's
    # stability limit of about 1.1 ms) is the exact first-order-hold discretisation of
    # the linear plant (the heights linear between half steps)
    import scipy.signal

    from aircraft_ss.nonlinear import etd_matrices, integrate

    J, Jr, Jd, _ = etd_matrices(plant)
    assert np.abs(Jd).max() <= 1e-6 * np.abs(Jr).max()  # in contact the runway rate cancels
    dt, N = 2e-3, 200
    t = np.arange(2 * N + 1) * dt / 2
    R = np.zeros((2 * N + 1, 1, 3))
    R[:, 0, 0] = 1e-7 * np.sin(2 * np.pi * 7.0 * t)
    Y = integrate(plant, np.zeros((1, 22)), dt, R)[:, 0]
    sysd = scipy.signal.cont2discrete((J[0], Jr[0], np.eye(22), np.zeros((22, 3))), dt / 2, method="foh")
    _, ref, _ = scipy.signal.dlsim(sysd, R[:, 0])  # its outputs are the states (its own are shifted)
    W = Y.copy()
    W[:, 11:] -= R[::2, 0] @ plant.F.T  # true rates back to the integrator's states
    assert np.abs(W - ref[::2]).max() <= 1e-6 * np.abs(ref).max()


def test_batched_runs_equal_single_runs(plant):
    bumps = [runway.one_minus_cosine(h, 5.0, total_length=15.0) for h in (0.01, 0.03)]
    both = taxi_runs(plant, bumps, 20.0, dt=5e-4)
    for bump, run in zip(bumps, both):
        alone = taxi_run(plant, bump, 20.0, dt=5e-4)
        np.testing.assert_allclose(run.strut_force, alone.strut_force, rtol=1e-12)


def test_monte_carlo_in_a_process_pool_equals_serial(plant):
    profiles = [runway.iso8608("C", 40.0, seed=s) for s in range(4)]
    serial = monte_carlo(plant, profiles, 20.0, duration=1.5, dt=5e-4, batch=2)
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        parallel = monte_carlo(plant, profiles, 20.0, duration=1.5, dt=5e-4, batch=2, executor=pool)
    np.testing.assert_array_equal(serial.peak_strut_load, parallel.peak_strut_load)
    np.testing.assert_array_equal(serial.a_w, parallel.a_w)
    assert serial.load_factor.shape == (4,) and "runs" in serial.text()


@pytest.mark.parametrize("method", ["etdrk4", "rk4"])
@pytest.mark.parametrize("actuated", [False, True])
def test_compiled_kernel_equals_numpy(plant, method, actuated):
    pytest.importorskip("numba")
    from aircraft_ss.nonlinear import integrate

    N, B = 400, 2
    rng = np.random.default_rng(3)
    R = rng.normal(0.0, 2e-3, (2 * N + 1, B, 3))
    lift = np.linspace(0.0, 0.5, 2 * N + 1)[:, None] * np.ones(B)
    U = rng.normal(0.0, 5e3, (2 * N + 1, B, 3)) if actuated else None
    a = integrate(plant, np.zeros((B, 22)), 5e-4, R, lift, U, method=method, engine="numpy")
    b = integrate(plant, np.zeros((B, 22)), 5e-4, R, lift, U, method=method, engine="numba")
    assert np.isfinite(b).all()
    assert np.abs(a - b).max(axis=(0, 1)).max() <= 1e-10 * np.abs(a).max()
    with pytest.raises(ValueError, match="engine must be"):
        integrate(plant, np.zeros((B, 22)), 5e-4, R, engine="fortran")


def test_linear_validity_limit(plant):
    from aircraft_ss.nonlinear import compare_bumps

    cmp = compare_bumps(plant, [0.001, 0.08], dt=5e-4)
    assert cmp.difference[0].max() < 0.01  # small bump: the linear plant holds
    assert cmp.difference[1].max() > 0.1  # a lift-off bump: it does not
    assert cmp.limit == 0.08
    assert "linear model within 10 % except at 0.08" in cmp.text()


def test_linear_landing_holds_at_high_sink_rates_only(plant):
    from aircraft_ss.nonlinear import compare_landings

    cmp = compare_landings(plant, [0.2, 2.0], duration=0.5)
    # the gear picking up the weight through its gas preload matters at a gentle touchdown,
    # the strut damping (the same in both) dominates a firm one
    assert cmp.difference[0].max() > 0.1 > cmp.difference[1].max()


@pytest.mark.slow
def test_iosystem_run_by_python_control_equals_rk4(plant):
    import control

    bump = runway.one_minus_cosine(0.05, 5.0, total_length=30.0)
    t = np.arange(0.0, 0.8 + 1e-9, 5e-4)
    R, RD = runway_inputs(plant, bump, 20.0 * t, 20.0)
    U = np.vstack([R.T, np.zeros((3, t.size)), RD.T])
    resp = control.input_output_response(plant.iosystem(), t, U, solve_ivp_kwargs=dict(
        rtol=1e-8, atol=1e-10, max_step=5e-4))
    y = dict(zip(resp.output_labels, resp.outputs))
    run = taxi_run(plant, bump, 20.0, duration=0.8, dt=5e-4)
    for i, gear in enumerate(plant.gears):
        assert np.abs(y[f"strut_force_{gear.name}"] - run.strut_force[i]).max() \
            <= 1e-3 * run.strut_force[i].max()
        # weight on wheels: off while the tyre carries nothing (to a sample at a switch)
        assert np.mean((y[f"wow_{gear.name}"] == 0) != (run.tyre_force[i] == 0)) < 0.01
    assert np.all(run.airborne_time > 0)  # every tyre leaves the runway in the run
    assert np.abs(y["floor_ddot"] - run.pilot_acceleration).max() <= 1e-3 * run.pilot_peak


@pytest.mark.slow
def test_monte_carlo_on_a_dask_cluster_equals_serial(plant):
    distributed = pytest.importorskip("dask.distributed")
    profiles = [runway.iso8608("C", 40.0, seed=s) for s in range(2)]
    serial = monte_carlo(plant, profiles, 20.0, duration=1.0, dt=5e-4, batch=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = monte_carlo(plant, profiles, 20.0, duration=1.0, dt=5e-4, batch=1,
                             executor=client.get_executor())
        # the client itself: the plant scattered to the workers once
        scattered = monte_carlo(plant, profiles, 20.0, duration=1.0, dt=5e-4, batch=1, executor=client)
    for r in (remote, scattered):
        np.testing.assert_array_equal(serial.peak_strut_load, r.peak_strut_load)
        np.testing.assert_array_equal(serial.a_w, r.a_w)


def test_parameter_sets_stacked_in_one_batch_equal_separate_runs(model):
    from aircraft_ss.nonlinear import stack_plants

    sets = [{}, {"static_pressure": 15e6, "rebound_ratio": 6.0, "friction_ratio": 0.02}]
    plants = [GroundPlant(model, struts={g.name: dict(s) for g in model.topology.gears}) for s in sets]
    bump = runway.one_minus_cosine(0.05, 5.0, total_length=15.0)
    both = taxi_runs(stack_plants(plants), [bump, bump], 20.0, dt=5e-4)
    for p, run in zip(plants, both):
        alone = taxi_run(p, bump, 20.0, dt=5e-4)  # the compiled kernel where numba is installed
        assert np.abs(run.strut_force - alone.strut_force).max() <= 1e-9 * alone.peak_strut_load.max()
        np.testing.assert_allclose(run.stroke_limit, alone.stroke_limit, rtol=1e-15)
    assert not np.allclose(both[0].stroke, both[1].stroke)  # the parameter sets differ
    with pytest.raises(ValueError, match="holds 2 parameter sets"):
        taxi_runs(stack_plants(plants), [bump], 20.0, dt=5e-4)


# -- gear laws in the model description --------------------------------------

PAPER_TOML = __import__("pathlib").Path(__import__("aircraft_ss").__file__).parent / "data" / "paper.toml"


def _with_gear_tables(tmp_path, gear, extra):
    """The paper's file with lines added to the ``[gears.<gear>]`` table."""
    from aircraft_ss.model import load_model

    text = PAPER_TOML.read_text(encoding="utf-8")
    head = f"[gears.{gear}]\n"
    assert head in text
    path = tmp_path / "oleo.toml"
    path.write_text(text.replace(head, head + extra + "\n"), encoding="utf-8")
    return path, load_model


def test_oleo_table_sets_the_strut(tmp_path, model):
    path, load = _with_gear_tables(
        tmp_path, "left",
        'oleo = { static_pressure = "80 bar", pressure_ratio = 3.5, compressed_ratio = 2.5, '
        'polytropic = 1.2, friction = "0.5 kN", friction_velocity = "40 mm/s" }\n'
        'tyre_law = { damping_onset = "3 mm" }')
    from_file = load(path)
    role = next(g for g in from_file.topology.gears if g.name == "left")
    assert role.oleo["static_pressure"] == pytest.approx(8e6) and role.tyre_law == {"damping_onset": 0.003}
    plant = GroundPlant(from_file)
    law = next(l for l in plant.laws if l.name == "left")
    k, c = link_kc(model, "left_gear")
    expected = calibrate_oleo(law.static_load, k, c, static_pressure=8e6, pressure_ratio=3.5,
                              compressed_ratio=2.5, polytropic=1.2, friction=500.0, friction_velocity=0.04)
    for name in ("area", "inflation_pressure", "gas_volume", "stroke", "c_linear", "polytropic", "friction",
                 "friction_velocity", "c_quad_compression"):
        assert getattr(law.strut, name) == pytest.approx(getattr(expected, name), rel=1e-12), name
    assert law.tyre.damping_onset == 0.003
    # still the paper's k and c at the static point
    assert float(law.strut.stiffness(law.static_stroke)) == pytest.approx(k, rel=1e-12)
    assert law.strut.damping == pytest.approx(c, rel=1e-12)
    # the other gears keep the defaults; struts= still overrides the file
    nose = next(l for l in plant.laws if l.name == "nose")
    assert nose.strut.inflation_pressure == GroundPlant(model).laws[0].strut.inflation_pressure
    over = GroundPlant(from_file, struts={"left": {}})
    assert over.laws[1].strut.area == pytest.approx(GroundPlant(model).laws[1].strut.area)
    # variants carry the laws
    aircraft = load(path, "aircraft")
    assert next(g for g in aircraft.topology.gears if g.name == "left").oleo == role.oleo


def test_oleo_table_given_outright(tmp_path, model):
    strut = GroundPlant(model).laws[0].strut
    path, load = _with_gear_tables(
        tmp_path, "nose",
        f'oleo = {{ area = "{strut.area * 1e4!r} cm^2", inflation_pressure = "{strut.inflation_pressure / 1e3!r} kPa", '
        f'gas_volume = "{strut.gas_volume!r} m^3", stroke = "{strut.stroke * 1e3!r} mm", '
        f'c_linear = "{strut.c_linear!r} N*s/m", c_quad_compression = "{strut.c_quad_compression!r} N*s^2/m^2", '
        f'c_quad_rebound = "{strut.c_quad_rebound!r} N*s^2/m^2", friction = "{strut.friction!r} N" }}')
    law = GroundPlant(load(path)).laws[0]
    assert law.strut.area == pytest.approx(strut.area, rel=1e-12)
    assert law.static_stroke == pytest.approx(GroundPlant(model).laws[0].static_stroke, rel=1e-9)


@pytest.mark.parametrize("extra, match", [
    ('oleo = { static_presure = "10 MPa" }', r"gears\.nose\.oleo: unknown key 'static_presure'"),
    ('oleo = { static_pressure = "10 N/m" }', r"gears\.nose\.oleo\.static_pressure: unit 'N/m' is not a pressure"),
    ('oleo = { pressure_ratio = "4" }', r"gears\.nose\.oleo\.pressure_ratio: expected a plain number"),
    ('oleo = { pressure_ratio = 0.5 }', r"gears\.nose\.oleo\.pressure_ratio: must be > 1"),
    ('oleo = { gas_volume = "1 l" }', r"gears\.nose\.oleo: unknown key 'gas_volume' for a calibrated strut"),
    ('oleo = { area = "0.01 m^2", inflation_pressure = "2 MPa" }', r"gears\.nose\.oleo: missing key 'gas_volume'"),
    ('oleo = { area = "0.01 m^2", inflation_pressure = "2 MPa", gas_volume = "1 m^3", stroke = "0.3 m", '
     'c_linear = "1 N*s/m", c_quad_compression = "1 N*s^2/m^2", c_quad_rebound = "1 N*s^2/m^2", '
     'friction = "1 kg" }', r"gears\.nose\.oleo\.friction: unit 'kg' is not a force"),
    ('tyre_law = { onset = "2 mm" }', r"gears\.nose\.tyre_law: unknown key 'onset'"),
])
def test_bad_oleo_table_is_named(tmp_path, extra, match):
    path, load = _with_gear_tables(tmp_path, "nose", extra)
    with pytest.raises(ModelError, match=match):
        load(path)


def test_oleo_gas_volume_that_bottoms_out_is_named(tmp_path, model):
    # a gas volume swept by the stroke before its end: found when the file is read
    path, load = _with_gear_tables(
        tmp_path, "nose",
        'oleo = { area = "0.004 m^2", inflation_pressure = "2 MPa", gas_volume = "0.5 l", stroke = "0.3 m", '
        'c_linear = "600 N*s/m", c_quad_compression = "7 kN*s^2/m^2", c_quad_rebound = "21 kN*s^2/m^2" }')
    with pytest.raises(ModelError, match=r"oleo\.toml: gears\.nose\.oleo\.gas_volume .* used up"):
        load(path)
    # a gas volume that the static load bottoms out: found when the plant is built
    path, load = _with_gear_tables(
        tmp_path, "nose",
        'oleo = { area = "0.004 m^2", inflation_pressure = "2 MPa", gas_volume = "4 l", stroke = "0.3 m", '
        'c_linear = "600 N*s/m", c_quad_compression = "7 kN*s^2/m^2", c_quad_rebound = "21 kN*s^2/m^2" }')
    bad = load(path)
    with pytest.raises(ModelError, match=r"oleo\.toml: gears\.nose\.oleo: the gas volume bottoms out"):
        GroundPlant(bad)


# -- runs that cannot fail silently (issue 25) ----------------------------------------------


@pytest.fixture(scope="module")
def bump():
    return runway.one_minus_cosine(0.05, 5.0, total_length=30.0)


@pytest.mark.parametrize("call, match", [
    (lambda p, b: taxi_run(p, b, 20.0, duration=1e6), r"duration = 1e\+06 s at dt = 0.001 s would need 2e\+09"),
    (lambda p, b: landing_run(p, 2.0, duration=1e7), r"duration = 1e\+07 s at dt = 0.00025 s would need"),
    (lambda p, b: takeoff_run(p, b, 10.0, 1e-6),
     r"the time from 0 to 10 m/s at acceleration = 1e-06 m/s\^2 = 1e\+07 s"),
    (lambda p, b: landing_run(p, 2.0, dt=0), r"dt must be finite and > 0 s, got 0"),
    (lambda p, b: landing_run(p, 2.0, dt=float("nan")), r"dt must be finite and > 0 s, got nan"),
    (lambda p, b: taxi_run(p, b, 20.0, tracks=3), r"tracks=3 needs one profile per runway input, got Profile"),
    (lambda p, b: taxi_run(p, b, 20.0, tracks=4), r"tracks must be 1 .*, 2 .* or 3 .*, got 4"),
    (lambda p, b: taxi_run(p, b, 20.0, tracks=2), r"tracks=2 needs a pair of profiles"),
    (lambda p, b: taxi_run(p, b, 1e6), r"500 m per half step is more than 2 samples .* use dt <= 2e-07 s"),
])
def test_sizes_steps_and_tracks_are_checked_before_allocating(plant, bump, call, match):
    with pytest.raises(ValueError, match=match):
        call(plant, bump)


def test_closed_loop_run_size_is_checked(plant, bump):
    from aircraft_ss import active
    from aircraft_ss.nonlinear.closedloop import closed_loop_run

    design = active.lqr_design(plant.model)
    with pytest.raises(ValueError, match=r"duration = 1e\+07 s at dt = 0.001 s would need"):
        closed_loop_run(plant, design, bump, 20.0, 1e7)


@pytest.mark.parametrize("kw, match", [
    (dict(y0=np.full((1, 22), np.nan)), r"y0\[0, 0\] = nan is not finite"),
    (dict(y0=np.zeros((1, 21))), r"y0 must have shape \(B, 22\)"),
    (dict(R=np.zeros((11, 1, 2))), r"R must have shape \(2N \+ 1, 1, 3\) .* ground inputs r_n, r_l, r_r"),
    (dict(R=np.full((11, 1, 3), np.inf)), r"R\[0, 0, 0\] = inf is not finite \(m\)"),
    (dict(lift=np.ones((10, 1))), r"lift must have shape \(11, 1\)"),
    (dict(U=np.ones((11, 1, 2))), r"U must have shape \(11, 1, 3\) .* actuators u_n, u_l, u_r"),
])
def test_integrate_names_the_wrong_input(plant, kw, match):
    from aircraft_ss.nonlinear.integrators import integrate

    args = dict(y0=np.zeros((1, 22)), R=np.zeros((11, 1, 3)), lift=None, U=None) | kw
    with pytest.raises(ValueError, match=match):
        integrate(plant, args["y0"], 1e-3, args["R"], args["lift"], args["U"])


def test_a_nan_runway_height_is_named(plant):
    # a profile's heights are checked where it is built; one that slips through is named here
    flat = runway.step(0.0, 0.0, total_length=10.0)
    object.__setattr__(flat, "height", np.where(np.arange(flat.height.size) == 5, np.nan, flat.height))
    with pytest.raises(ValueError, match=r"runway heights under the tyres are not finite"):
        taxi_run(plant, flat, 10.0)


def test_a_run_far_beyond_the_gear_stops_with_an_error_not_overflow(plant):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")               # no numpy overflow warnings on the way
        with pytest.raises((FloatingPointError, ValueError), match=r"diverged|through its stop"):
            taxi_run(plant, runway.one_minus_cosine(300.0, 5.0, total_length=30.0), 20.0)


def test_the_gear_limit_check_names_the_gear():
    from aircraft_ss.nonlinear.groundrun import check_gear_limits

    class P:
        gears = [type("G", (), {"name": "nose"})(), type("G", (), {"name": "left"})()]

    t = np.arange(3) * 0.1
    s = np.zeros((3, 1, 2))
    check_gear_limits(P, t, s + 0.39, np.array([[0.2, 0.2]]))         # in the stop, under a stroke
    s[2, 0, 1] = 0.41
    with pytest.raises(ValueError, match=r"gear 'left' \(run 0\) is driven 0.41 m at t = 0.2 s"):
        check_gear_limits(P, t, s, np.array([[0.2, 0.2]]))
