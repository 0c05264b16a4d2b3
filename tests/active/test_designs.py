"""Active landing gear: plant views, skyhook / LQR / LQG designs, comparison."""

import control
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import (
    DEFAULT_WEIGHTS,
    ActiveDesign,
    UnstableDesignError,
    UnstableDesignWarning,
    active_plant,
    bump_run,
    compare,
    default_runs,
    lqg_design,
    lqr_cost,
    lqr_design,
    passive_design,
    realistic_sensors,
    rough_run,
    run_from_profile,
    skyhook_design,
)
from aircraft_ss.algorithms.fastresponse import modal_forced_response, modal_frequency_response
from aircraft_ss.exceptions import ModelError
from aircraft_ss.excitation import runway_geometry

RUNWAY = ["r_n", "r_l", "r_r"]
MOUNTS = ["nose_gear_mount", "left_gear_mount", "right_gear_mount"]


@pytest.fixture(scope="module")
def plant(model):
    return active_plant(model)


@pytest.fixture(scope="module")
def designs(plant):
    return {"skyhook": skyhook_design(plant), "lqr": lqr_design(plant), "lqg": lqg_design(plant)}


@pytest.fixture(scope="module")
def comparison(model, designs):
    return compare(model, list(designs.values()))


def _mount_x_z(model, point):
    pv = model.point_vector(point)
    return pv[model.index("theta")], pv[model.index("phi")]


# -- plant view --------------------------------------------------------------


def test_plant_keeps_names_and_realistic_sensors(model, plant):
    assert plant.system.input_labels == ["r_n", "r_l", "r_r", "u_n", "u_l", "u_r"]
    assert plant.controls == ("u_n", "u_l", "u_r") and plant.disturbances == tuple(RUNWAY)
    assert plant.sensors == ("acc_nose_gear_mount", "acc_left_gear_mount", "acc_right_gear_mount",
                             "stroke_n", "stroke_l", "stroke_r", "floor_ddot")
    assert plant.sensors == realistic_sensors(model)
    base = model.to_statespace()
    # the plant's own outputs are unchanged
    np.testing.assert_array_equal(plant.system[base.output_labels, base.input_labels].C, base.C)
    np.testing.assert_array_equal(plant.system[base.output_labels, base.input_labels].D, base.D)
    # no absolute displacement or velocity among the realistic sensors
    assert not set(plant.sensors) & set(model.dofs)
    assert not any(s.startswith("vel_") or s.endswith("_dot") and not s.endswith("_ddot")
                   for s in plant.sensors)
    meas = plant.measurement
    assert meas.input_labels == list(plant.controls) and meas.output_labels == list(plant.sensors)


@pytest.mark.parametrize("point", MOUNTS)
def test_mount_acceleration_is_rigid_body_combination(model, plant, point):
    """acc_<p> = y_f'' + x theta'' + z phi'' of the plant's own acceleration outputs."""
    x, z = _mount_x_z(model, point)
    s = plant.system
    acc = s[[f"acc_{point}"], s.input_labels]
    parts = s[["y_f_ddot", "theta_ddot", "phi_ddot"], s.input_labels]
    w = np.array([1.0, x, z])
    np.testing.assert_allclose(acc.C[0], w @ parts.C, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(acc.D[0], w @ parts.D, rtol=1e-12, atol=1e-15)


def test_point_acceleration_is_s_squared_displacement(model, plant):
    """Two methods: the acceleration row against (j w)^2 times the displacement of the point."""
    s = plant.system
    pv = model.point_vector("left_gear_mount")
    for w in (3.0, 20.0, 150.0):
        H = s(1j * w)
        disp = pv @ np.array([H[s.output_labels.index(d)] for d in model.dofs])
        acc = H[s.output_labels.index("acc_left_gear_mount")]
        np.testing.assert_allclose(acc, (1j * w) ** 2 * disp, rtol=1e-9)
        vel = H[s.output_labels.index("vel_left_gear_mount")]
        np.testing.assert_allclose(vel, 1j * w * disp, rtol=1e-9)


def test_seat_mount_acceleration_is_floor_output(plant):
    s = plant.system
    i, j = s.output_labels.index("acc_seat_mount"), s.output_labels.index("floor_ddot")
    np.testing.assert_allclose(s.C[i], s.C[j], rtol=1e-14)
    np.testing.assert_allclose(s.D[i], s.D[j], rtol=1e-14)


def test_sensor_errors(model):
    with pytest.raises(ValueError, match="sensors: unknown signal.*'bogus'"):
        active_plant(model, sensors=["stroke_n", "bogus"])
    with pytest.raises(ValueError, match="sensors: unknown sensor set 'ideal'"):
        active_plant(model, sensors="ideal")
    with pytest.raises(ValueError, match="sensors: give at least one"):
        active_plant(model, sensors=[])
    with pytest.raises(ModelError, match="no actuators"):
        active_plant(paper_model("pilot"))
    with pytest.raises(TypeError, match="model"):
        active_plant(model.to_statespace())


def test_custom_sensors_and_vertical_variant():
    vert = active_plant(paper_model("vertical"), sensors=["stroke_n", "floor_ddot"])
    assert vert.sensors == ("stroke_n", "floor_ddot")
    d = lqg_design(vert)                      # no roll output: its weight is dropped
    assert d.stable and d.controller.input_labels == ["stroke_n", "floor_ddot"]
    assert "phi_ddot" not in lqr_cost(vert).outputs


# -- modal controllability / observability -----------------------------------


def test_modal_table_covers_every_pole(plant):
    table = plant.modal_table()
    poles = plant.system.poles()
    assert table.poles.size == np.sum(poles.imag >= 0)
    np.testing.assert_allclose(np.sort(table.frequency_hz),
                               np.sort(np.abs(poles[poles.imag >= 0])) / (2 * np.pi), rtol=1e-10)
    assert table.uncontrollable.size == 0 and table.unobservable.size == 0
    assert np.all((table.controllability > 0) & (table.controllability <= 1 + 1e-12))
    text = str(table)
    assert "f (Hz)" in text and "obsv" in text and len(text.splitlines()) == 3 + table.poles.size


def test_symmetric_signals_miss_exactly_the_antisymmetric_modes(model, plant):
    """The nose gear lies on the centre line: it can neither excite nor see roll modes."""
    sym = plant.modal_table(actuators=["u_n"], sensors=["stroke_n", "floor_ddot"])
    # PBH fails exactly (cosine ~ 1e-16) for the antisymmetric modes: two roll modes and
    # the left-minus-right main tyre mode
    anti = set(sym.uncontrollable)
    assert anti == set(sym.unobservable) and len(anti) == 3
    both = plant.modal_table(actuators=["u_l"], sensors=["stroke_l"])
    assert both.uncontrollable.size == 0 and both.unobservable.size == 0
    # a left-minus-right actuator pair excites them
    assert all(plant.modal_table(actuators=["u_l", "u_r"]).controllability[i] > 1e-4 for i in anti)
    with pytest.raises(ValueError, match="actuators: unknown signal.*'u_x'"):
        plant.modal_table(actuators=["u_x"])
    with pytest.raises(ValueError, match="sensors: unknown signal.*'nope'"):
        plant.modal_table(sensors=["nope"])


# -- LQR cost ----------------------------------------------------------------


def test_lqr_cost_equals_weighted_outputs(plant):
    """X'QX + 2X'Nu + u'Ru = sum (w z)^2 + sum (w u)^2 with z read from the plant outputs by name."""
    weights = dict(seat=3.0, head=0.5, bounce=0.2, pitch=2.0, roll=1.5, stroke=1 / 0.03, tyre=10.0,
                   force=1e-4, u_l=2e-4)
    cost = lqr_cost(plant, weights=weights)
    rng = np.random.default_rng(0)
    s = plant.system
    for _ in range(3):
        X = rng.normal(size=s.nstates)
        u = rng.normal(size=3) * 1e4
        w = np.r_[np.zeros(3), u]
        y = dict(zip(s.output_labels, s.C @ X + s.D @ w))
        ref = ((3.0 * y["y_s_ddot"]) ** 2 + (0.5 * y["y_h_ddot"]) ** 2 + (0.2 * y["y_f_ddot"]) ** 2
               + (2.0 * y["theta_ddot"]) ** 2 + (1.5 * y["phi_ddot"]) ** 2
               + sum((y[f"stroke_{k}"] / 0.03) ** 2 for k in "nlr")
               + sum((10.0 * y[f"tyre_{k}"]) ** 2 for k in "nlr")
               + (1e-4 * u[0]) ** 2 + (2e-4 * u[1]) ** 2 + (1e-4 * u[2]) ** 2)
        J = X @ cost.Q @ X + 2 * X @ cost.N @ u + u @ cost.R @ u
        np.testing.assert_allclose(J, ref, rtol=1e-10)
    assert "y_s_ddot" in str(cost)
    row = next(r for r in cost.table() if r["signal"] == "stroke_n")
    assert row["unit"] == "1/m" and row["costs 1 at"] == pytest.approx(0.03)


def test_lqr_cost_errors(plant):
    with pytest.raises(ValueError, match=r"weights\['seat'\] must be finite and >= 0 s²/m"):
        lqr_cost(plant, weights={"seat": -1.0, "force": 1e-4})
    with pytest.raises(ValueError, match=r"weights\['force'\]"):
        lqr_cost(plant, weights={"seat": 1.0, "force": float("nan")})
    with pytest.raises(ValueError, match="weights: unknown signal 'comfort'"):
        lqr_cost(plant, weights={"comfort": 1.0})
    with pytest.raises(ValueError, match="weights: unknown signal 'sroke'; did you mean 'stroke'"):
        lqr_cost(plant, weights={"sroke": 1.0})
    with pytest.raises(ValueError, match=r"weights\['stroke'\] must be a number"):
        lqr_cost(plant, weights={"stroke": "big"})
    # R from the accelerations alone is definite; without them a force weight is needed
    lqr_cost(plant, weights=dict(DEFAULT_WEIGHTS, force=0.0))
    with pytest.raises(ValueError, match="force: R .* not positive definite"):
        lqr_cost(plant, weights={"stroke": 1e3})
    with pytest.raises(ValueError, match=r"weights\['stroke'\]"):
        lqr_design(plant, weights={"stroke": -5.0})
    with pytest.raises(ValueError, match=r"weights\['tyre'\]"):
        lqg_design(plant, weights={"tyre": -5.0})
    with pytest.raises(ValueError, match="'roll' needs a signal of the fuselage roll"):
        lqr_cost(paper_model("vertical"), weights={"roll": 1.0, "force": 1e-4})


# -- designs -----------------------------------------------------------------


def test_every_design_is_stable_and_keeps_signal_names(plant, designs):
    for d in designs.values():
        assert isinstance(d, ActiveDesign) and d.stable, d.name
        cl = d.closed_loop
        assert cl.input_labels == RUNWAY
        assert cl.output_labels == plant.system.output_labels + list(plant.controls)
        assert cl.state_labels[:22] == plant.system.state_labels
        assert d.controller.output_labels == list(plant.controls)
        assert str(d).startswith(f"{d.kind} design")
    assert designs["lqg"].controller.input_labels == list(plant.sensors)
    assert designs["lqg"].controller.state_labels[-3:] == ["xhat_r_n", "xhat_r_l", "xhat_r_r"]


def _frequency_responses_equal(a, b, omega):
    # LU solves at every frequency (python-control's own evaluator switches to
    # SLICOT tb05ad when slycot is installed, which is less accurate on the
    # 47-state LQG loop with its uncontrollable estimator states)
    Ha = modal_frequency_response(a, omega, method="solve").complex
    Hb = modal_frequency_response(b, omega, method="solve").complex
    scale = np.abs(Hb).max(axis=(1, 2), keepdims=True)     # per output, over inputs and omega
    err = np.abs(Ha - Hb)
    assert np.all(err <= 1e-11 * scale), (err / scale).max()


@pytest.mark.parametrize("make", [
    lambda p: passive_design(p),
    lambda p: skyhook_design(p, c_sky=0.0),
    lambda p: lqr_design(p, gain=np.zeros((3, 22))),
    lambda p: lqg_design(p, gain=np.zeros((3, 22))),
], ids=["passive", "skyhook", "lqr", "lqg"])
def test_zero_gain_reproduces_the_passive_plant(plant, make):
    d = make(plant)
    outputs = plant.system.output_labels
    omega = 2 * np.pi * np.logspace(-1, 2, 40)
    _frequency_responses_equal(d.closed_loop[outputs, RUNWAY], plant.system[outputs, RUNWAY], omega)
    run = bump_run(plant.model, duration=2.0)
    y_cl = modal_forced_response(d.closed_loop, run.time, run.inputs).outputs
    U = np.vstack([run.inputs, np.zeros_like(run.inputs)])
    y_ol = modal_forced_response(plant.system, run.time, U).outputs
    np.testing.assert_allclose(y_cl[:len(outputs)], y_ol, rtol=0,
                               atol=1e-9 * np.abs(y_ol).max())
    np.testing.assert_array_equal(y_cl[len(outputs):], 0.0)


def test_skyhook_force_opposes_mount_velocity(plant):
    c = 2.5e5
    d = skyhook_design(plant, c_sky=c)
    s = plant.system
    X0 = np.zeros(s.nstates)
    X0[s.state_labels.index("y_f_dot")] = 0.1            # fuselage moving up at 0.1 m/s
    X0 = np.r_[X0, np.zeros(d.closed_loop.nstates - s.nstates)]
    y0 = d.closed_loop.C @ X0
    forces = y0[[d.closed_loop.output_labels.index(u) for u in plant.controls]]
    np.testing.assert_allclose(forces, -c * 0.1, rtol=1e-12)   # pushes the fuselage down
    # closed loop A = A - B_u c P_v (interconnect against the explicit formula)
    Cv = s[[f"vel_{p}" for p in MOUNTS], RUNWAY].C
    Bu = s[s.output_labels, list(plant.controls)].B
    np.testing.assert_allclose(d.closed_loop.A, s.A - c * Bu @ Cv, rtol=1e-12, atol=1e-6)


def test_lqr_closed_loop_and_cost_to_go(plant, designs):
    """J = x0' S x0 along the simulated closed loop (the Riccati solution is the cost to go)."""
    d = designs["lqr"]
    cost = lqr_cost(plant)
    s = plant.system
    Bu = s[s.output_labels, list(plant.controls)].B
    K, S, _ = control.lqr(s.A, Bu, cost.Q, cost.R, cost.N, method="scipy")
    np.testing.assert_allclose(d.gain, K, rtol=1e-12)
    np.testing.assert_allclose(np.sort_complex(d.poles()),
                               np.sort_complex(np.linalg.eigvals(s.A - Bu @ K)), rtol=1e-8)
    X0 = np.zeros(s.nstates)
    X0[s.state_labels.index("y_f")] = 0.01
    X0[s.state_labels.index("theta")] = 0.002
    t = np.arange(0.0, 40.0, 2e-4)
    r = modal_forced_response(d.closed_loop, t, 0.0, X0)
    Y = dict(zip(r.output_labels, np.asarray(r.outputs)))
    z = np.array([Y[o] for o in cost.outputs])
    u = np.array([Y[k] for k in plant.controls])
    integrand = np.einsum("it,ij,jt->t", z, cost.W, z) + np.einsum("it,ij,jt->t", u, cost.R_u, u)
    J = np.trapezoid(integrand, t)
    np.testing.assert_allclose(J, X0 @ S @ X0, rtol=1e-3)


def test_lqg_separation_principle(plant, designs):
    """Closed-loop poles = eig(A - B_u K) and eig(A_a - L C_a) of the augmented estimator model."""
    d = designs["lqg"]
    s = plant.system
    Bu = s[s.output_labels, list(plant.controls)].B
    Br = s[s.output_labels, RUNWAY].B
    a = d.parameters["shaping_pole"]
    Aa = np.block([[s.A, Br], [np.zeros((3, 22)), -a * np.eye(3)]])
    sens = s[list(plant.sensors), RUNWAY]
    Ca = np.hstack([sens.C, sens.D])
    expected = np.r_[np.linalg.eigvals(s.A - Bu @ d.gain),
                     np.linalg.eigvals(Aa - d.estimator_gain @ Ca)]
    got = d.poles()
    for p in expected:   # each expected pole is a closed-loop pole
        assert np.min(np.abs(got - p)) <= 1e-6 * max(abs(p), 1.0), p
    assert got.size == expected.size == 47
    np.testing.assert_allclose(d.gain, designs["lqr"].gain, rtol=1e-12)


def test_non_stabilising_gain(plant):
    Cv = plant.system[[f"vel_{p}" for p in MOUNTS], RUNWAY].C
    bad = -1e7 * Cv                       # negative skyhook: feeds energy in
    with pytest.raises(UnstableDesignError, match="gain: the closed loop of lqr design 'mine' is unstable"):
        lqr_design(plant, gain=bad, name="mine")
    with pytest.raises(UnstableDesignError, match="gain: .*lqg design"):
        lqg_design(plant, gain=bad)
    with pytest.warns(UnstableDesignWarning, match="gain: .*unstable"):
        d = lqr_design(plant, gain=bad, allow_unstable=True)
    assert not d.stable and "UNSTABLE" in str(d)
    with pytest.raises(ValueError, match=r"gain: expected shape \(3, 22\)"):
        lqr_design(plant, gain=np.zeros((3, 21)))
    with pytest.raises(ValueError, match="gain: has non-finite"):
        lqg_design(plant, gain=np.full((3, 22), np.nan))


def test_design_argument_errors(plant):
    with pytest.raises(ValueError, match=r"c_sky must be finite and >= 0 N\*s/m"):
        skyhook_design(plant, c_sky=-1.0)
    with pytest.raises(ValueError, match="speed must be finite and > 0"):
        lqg_design(plant, speed=0.0)
    with pytest.raises(ValueError, match="roughness_class: unknown ISO 8608 class 'Z'"):
        lqg_design(plant, roughness_class="Z")
    with pytest.raises(ValueError, match="roughness_class: Gd"):
        lqg_design(plant, roughness_class=-1e-6)
    with pytest.raises(ValueError, match="acc_noise must be finite and > 0 m/s\\^2/sqrt\\(Hz\\)"):
        lqg_design(plant, acc_noise=0.0)
    with pytest.raises(ValueError, match="stroke_noise must be a number"):
        lqg_design(plant, stroke_noise="x")
    with pytest.raises(ValueError, match="c_sky must be a number"):
        skyhook_design(plant, c_sky="big")
    with pytest.raises(ValueError, match="name: "):
        lqr_design(plant, name="has space")
    assert set(DEFAULT_WEIGHTS) == {"seat", "head", "bounce", "pitch", "roll", "stroke", "tyre", "force"}


# -- runs ----------------------------------------------------------------------


def test_runs_delay_main_tyres_by_the_wheelbase(model):
    run = bump_run(model)
    wheelbase = 7.76 + 1.94
    lag = round(wheelbase / run.speed / (run.time[1] - run.time[0]))     # 485 steps
    r_n, r_l, r_r = run.inputs
    np.testing.assert_allclose(r_l[lag:], r_n[:-lag], atol=1e-12)
    np.testing.assert_array_equal(r_l, r_r)
    np.testing.assert_allclose(r_n.max(), 0.05, rtol=1e-5)
    # the bump lasts length / speed at the nose
    assert abs(np.ptp(run.time[r_n > 1e-9]) - 0.6) < 0.005
    rough = rough_run(model)
    np.testing.assert_allclose(rough.inputs[1, lag:], rough.inputs[0, :-lag], atol=1e-12)
    assert np.all(rough.inputs[:, 0] == 0.0)      # starts at rest


def test_runs_use_the_shared_taxi_inputs(model):
    """A run's inputs are exactly excitation.taxi's, and the passive loop reproduces taxi's outputs."""
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.excitation import taxi

    bump = runway.one_minus_cosine(0.03, 5.0, start=1.0, total_length=40.0)
    run = run_from_profile(model, bump, 12.0, duration=3.0)
    ref = taxi(model, bump, 12.0, t=run.time, extend=True)
    np.testing.assert_array_equal(run.inputs, np.asarray(ref.inputs))
    y = modal_forced_response(passive_design(model).closed_loop, run.time, run.inputs)
    labels = list(ref.output_labels)
    for name in ("y_h_ddot", "stroke_l", "theta"):
        a = np.asarray(y.outputs)[y.output_labels.index(name)]
        b = np.asarray(ref.outputs)[labels.index(name)]
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * np.abs(b).max())
    assert "1-cosine" in str(run)


def test_run_errors(model):
    with pytest.raises(ValueError, match="length.*> 0"):
        bump_run(model, length=0.0)
    with pytest.raises(ValueError, match="speed must be finite and > 0"):
        rough_run(model, speed=-1.0)
    with pytest.raises(ValueError, match="roughness_class: unknown ISO 8608 class"):
        rough_run(model, roughness_class="Q")
    assert rough_run(model, roughness_class="a", duration=1.0).name == "iso8608_A"
    with pytest.raises(ValueError, match="dt must be a number"):
        rough_run(model, dt="fast")
    with pytest.raises(ValueError, match="duration must be at least"):
        bump_run(model, duration=0.01)


# -- comparison ----------------------------------------------------------------


def test_lqr_and_lqg_lower_seat_a_w_on_class_c(comparison):
    run = "iso8608_C"
    print()
    print(comparison.text(run))
    m = comparison.metrics
    rows = {r["metric"]: r for r in comparison.table(run)}
    assert rows["seat_a_w"]["lqr"] == m[run, "lqr"]["seat_a_w"] and rows["seat_a_w"]["unit"] == "m/s^2"
    assert rows["seat_a_w_change"]["lqr"] == pytest.approx(-100 * comparison.reduction(run, "lqr"))
    for name, required in (("lqr", 0.25), ("lqg", 0.15)):
        red = comparison.reduction(run, name)
        print(f"{name}: seat a_w {m[run, name]['seat_a_w']:.3f} m/s^2 "
              f"({100 * red:.1f} % lower than passive {m[run, 'passive']['seat_a_w']:.3f}); "
              f"stroke peak {1e3 * m[run, name]['stroke_peak']:.1f} mm, "
              f"rms {1e3 * m[run, name]['stroke_rms']:.1f} mm; "
              f"force peak {1e-3 * m[run, name]['force_peak']:.1f} kN, "
              f"rms {1e-3 * m[run, name]['force_rms']:.1f} kN")
        assert red >= required, (name, red)
        # physically sensible: strokes of cm, forces of tens of kN at most
        assert m[run, name]["stroke_peak"] < 0.15 and m[run, name]["force_rms"] < 1e5
    assert m[run, "passive"]["force_peak"] == 0.0


def test_comparison_result(model, comparison, designs):
    assert list(comparison.designs) == ["passive", "skyhook", "lqr", "lqg"]
    assert [r.name for r in comparison.runs] == [r.name for r in default_runs(model)]
    text = str(comparison)
    assert "seat a_w (Wk)" in text and "closed-loop poles" in text and "bump" in text
    assert all(np.all(p.real < 0) for p in comparison.poles().values())
    # the passive row is the passive plant: its a_w equals a direct simulation's
    from aircraft_ss.comfort import evaluate
    run = comparison.runs[1]
    s = model.to_statespace()
    U = np.vstack([run.inputs, np.zeros_like(run.inputs)])
    y = np.asarray(modal_forced_response(s[["y_s_ddot"], s.input_labels], run.time, U).outputs)[0]
    np.testing.assert_allclose(comparison.value(run.name, "passive", "seat_a_w"),
                               evaluate(run.time, y).a_w, rtol=1e-9)
    with pytest.raises(ValueError, match="run: unknown run 'x'"):
        comparison.value("x", "lqr", "seat_a_w")
    with pytest.raises(ValueError, match="design: unknown design 'hinf'"):
        comparison.value(run.name, "hinf", "seat_a_w")
    with pytest.raises(ValueError, match="metric: unknown metric 'comfort'"):
        comparison.reduction(run.name, "lqr", "comfort")


def test_bode_runway_to_head_with_wheelbase_delay(model, comparison):
    omega = 2 * np.pi * np.array([0.5, 2.0, 8.0])
    cplt = comparison.bode(omega=omega)
    assert isinstance(cplt, control.ControlPlot)
    from aircraft_ss.active.comparison import _runway_frd
    from aircraft_ss.excitation import runway_frequency_response

    tau = (7.76 + 1.94) / 10.0
    s = model.to_statespace()
    row = s.output_labels.index("y_h_ddot")
    frd = _runway_frd(comparison.designs["passive"], "y_h_ddot", omega, 10.0)
    got = np.asarray(frd.complex).reshape(-1)
    shared = runway_frequency_response(model, omega, 10.0)
    np.testing.assert_allclose(got, np.asarray(shared.complex)[row, 0], rtol=1e-9)
    for k, w in enumerate(omega):       # and by hand, evaluating the plant at s = j w
        H = s(1j * w)
        ref = H[row, 0] + (H[row, 1] + H[row, 2]) * np.exp(-1j * w * tau)
        np.testing.assert_allclose(got[k], ref, rtol=1e-9)
    # the LQG design lowers the head response near the pitch/seat band
    lqg = np.abs(np.asarray(_runway_frd(comparison.designs["lqg"], "y_h_ddot", omega, 10.0).complex)).reshape(-1)
    assert lqg[1] < np.abs(got[1])
    with pytest.raises(ValueError, match="output: unknown signal 'y_q'"):
        comparison.bode(output="y_q")
    cplt = comparison.plot("bump")
    assert isinstance(cplt, control.ControlPlot) and len(cplt.lines[0, 0]) == 4
    with pytest.raises(ValueError, match="signal: unknown signal"):
        comparison.plot("bump", signal="zzz")
    import matplotlib.pyplot as plt
    plt.close("all")


def test_compare_errors(model, designs):
    other = paper_model(k_fs=40e3)
    with pytest.raises(ValueError, match="designs\\['lqr'\\]: built for another model"):
        compare(model, [lqr_design(other)], runs=[bump_run(model, duration=1.0)])
    with pytest.raises(ValueError, match="designs: expected ActiveDesign"):
        compare(model, ["lqr"])
    with pytest.raises(ValueError, match="designs: duplicate or reserved name 'passive'"):
        compare(model, {"passive": designs["lqr"]})
    with pytest.raises(ValueError, match="runs: expected Run"):
        compare(model, designs["lqr"], runs=[np.zeros(3)])
    with pytest.raises(ValueError, match="runs: give at least one"):
        compare(model, designs["lqr"], runs=[])


def test_reduction_of_a_metric_passive_lacks(comparison):
    with pytest.raises(ValueError, match="'force_rms' is zero for the passive plant"):
        comparison.reduction("iso8608_C", "lqr", "force_rms")


@pytest.mark.parametrize("name", ["passive", "skyhook", "lqr", "lqg"])
def test_fast_responses_of_every_closed_loop_equal_python_control(plant, designs, name, model,
                                                                  no_slycot):
    # python-control's LU evaluator (with slycot it takes SLICOT tb05ad, whose
    # Hessenberg route loses about 1e-9 on the ill-conditioned LQG loop)
    from aircraft_ss.algorithms.fastresponse import (
        eigenvector_condition,
        modal_forced_response,
        modal_frequency_response,
    )

    cl = (passive_design(plant) if name == "passive" else designs[name]).closed_loop
    omega = 2 * np.pi * np.logspace(-1, 2, 300)
    ours = modal_frequency_response(cl, omega)
    ref = control.frequency_response(cl, omega)
    scale = np.abs(ref.complex).max(axis=(1, 2), keepdims=True)   # per output
    scale[scale == 0] = 1.0          # the passive loop's actuator forces are zero
    assert np.max(np.abs(ours.complex - ref.complex) / scale) < 1e-9
    assert ours.output_labels == ref.output_labels and ours.input_labels == ref.input_labels
    # the LQG loop (cond(V) ~ 1e5) takes the batched-solve route, the others the modal one
    assert (eigenvector_condition(cl) > 1e5) == (name == "lqg")

    run = bump_run(model, duration=3.0)
    U = np.asarray(run.inputs)
    fast = modal_forced_response(cl, run.time, U)
    slow = control.forced_response(cl, run.time, U)
    yscale = np.abs(slow.outputs).max(axis=1)
    # one runway track: roll is zero by symmetry and holds rounding noise only
    # (~1e-11 rad); measure it against pitch, the same unit
    labels = cl.output_labels
    for suffix in ("", "_dot", "_ddot"):
        yscale[labels.index("phi" + suffix)] = yscale[labels.index("theta" + suffix)]
    yscale[yscale == 0] = 1.0
    assert np.max(np.abs(fast.outputs - slow.outputs) / yscale[:, None]) < 1e-9


def test_reductions_hold_on_another_runway_sample(model, designs):
    # the default weights were tuned on the default seed: check a second one
    run = rough_run(model, "C", 10.0, seed=2027)
    res = compare(model, [designs["lqr"], designs["lqg"]], runs=[run])
    assert res.reduction(run.name, "lqr") >= 0.25
    assert res.reduction(run.name, "lqg") >= 0.15


def test_runway_bode_data_with_unsorted_frequencies(comparison, designs, model):
    # frequencies are sorted, as python-control does, and each value belongs to its own
    from aircraft_ss.active.comparison import _runway_frd

    w = np.array([3.0, 30.0, 10.0, 1.0])
    got = _runway_frd(designs["lqr"], "y_h_ddot", w, 10.0)
    ref = _runway_frd(designs["lqr"], "y_h_ddot", np.sort(w), 10.0)
    np.testing.assert_array_equal(got.omega, np.sort(w))
    np.testing.assert_allclose(got.complex, ref.complex, rtol=1e-12)
    # and it is the closed loop's three-input response combined by hand
    cl = designs["lqr"].closed_loop[["y_h_ddot"], ["r_n", "r_l", "r_r"]]
    H = np.asarray(control.frequency_response(cl, np.sort(w)).complex).reshape(3, -1)
    tau = runway_geometry(model).delays(10.0)
    by_hand = (H * np.exp(-1j * np.outer(tau, np.sort(w)))).sum(axis=0)
    np.testing.assert_allclose(np.asarray(ref.complex).ravel(), by_hand, rtol=1e-9)
