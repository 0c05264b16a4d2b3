"""Runway excitation: delayed runway inputs, Pade systems, taxi runs, landing impact."""

import control
import numpy as np
import pytest

from aircraft_ss import ModelError, paper_model
from aircraft_ss.excitation import (
    landing_impact,
    runway_frequency_response,
    runway_geometry,
    runway_system,
    taxi,
)
from aircraft_ss.excitation import profiles as runway

GROUND = ["r_n", "r_l", "r_r"]


@pytest.fixture(scope="module")
def model():
    return paper_model()


@pytest.fixture(scope="module")
def plant(model):
    return model.to_statespace()


def ground_response(plant, omega):
    """The plant's response to its three runway inputs, by python-control itself."""
    fr = control.frequency_response(plant[:, [0, 1, 2]], omega)
    return np.asarray(fr.complex)


def wheelbase_delay(model, speed):
    d = model.description
    return (d.value("l_n") + d.value("l_t")) / speed


def close(a, b, rtol, scale=None):
    """Agreement to rtol of the largest magnitude of each output channel (or of `scale`)."""
    scale = np.abs(b if scale is None else scale).max(axis=-1, keepdims=True)
    return np.all(np.abs(a - b) <= rtol * np.maximum(scale, 1e-300))


def ground_scale(G):
    """Per-channel scale of a runway response: sum of the three tyres' magnitudes."""
    return np.abs(G).sum(axis=1)


ROLL = ("phi", "phi_dot", "phi_ddot")


# -- geometry -------------------------------------------------------------------


def test_geometry_from_points(model):
    d = model.description
    g = runway_geometry(model)
    assert g.inputs == tuple(GROUND)
    assert g.points == ("nose_gear_mount", "left_gear_mount", "right_gear_mount")
    np.testing.assert_allclose(g.x, [-d.value("l_n"), d.value("l_t"), d.value("l_t")])
    np.testing.assert_allclose(g.z, [0.0, d.value("l_l"), -d.value("l_r")])
    assert g.wheelbase == pytest.approx(9.70)
    np.testing.assert_allclose(g.delays(20.0), [0.0, 9.70 / 20, 9.70 / 20])
    np.testing.assert_array_equal(g.track_weights(2), [[0.5, 0.5], [1, 0], [0, 1]])
    assert "wheelbase 9.700 m" in str(g)


def test_geometry_follows_the_description():
    g = runway_geometry(paper_model(l_n=5.0))
    assert g.wheelbase == pytest.approx(5.0 + 1.94)


@pytest.mark.parametrize("variant", ["vertical", "pilot"])
def test_geometry_needs_pitch_and_runway(variant):
    with pytest.raises(ModelError, match=variant):
        runway_geometry(paper_model(variant))


# -- exact frequency response ---------------------------------------------------


@pytest.mark.parametrize("speed", [5.0, 40.0])
def test_one_track_is_delayed_sum(model, plant, speed):
    w = np.logspace(-1, 2.5, 300)
    H = runway_frequency_response(model, w, speed)
    assert H.input_labels == ["r"] and H.output_labels == plant.output_labels
    np.testing.assert_array_equal(H.omega, w)
    G = ground_response(plant, w)
    e = np.exp(-1j * w * wheelbase_delay(model, speed))
    expected = G[:, 0] + (G[:, 1] + G[:, 2]) * e
    assert close(np.asarray(H.complex)[:, 0], expected, 1e-9, ground_scale(G))


def test_one_track_no_roll(model):
    w = np.logspace(-1, 2, 200)
    H = np.asarray(runway_frequency_response(model, w, 25.0).complex)[:, 0]
    labels = runway_frequency_response(model, w[:1], 25.0).output_labels
    phi, theta = labels.index("phi"), labels.index("theta")
    assert np.abs(H[phi]).max() <= 1e-12 * np.abs(H[theta]).max()
    assert np.abs(H[theta]).max() > 1e-3      # pitch is excited (rad/m)


def test_two_tracks(model, plant):
    w = np.logspace(-1, 2, 200)
    speed = 15.0
    H2 = runway_frequency_response(model, w, speed, tracks=2)
    assert H2.input_labels == ["r_left", "r_right"]
    G = ground_response(plant, w)
    e = np.exp(-1j * w * wheelbase_delay(model, speed))
    c = np.asarray(H2.complex)
    assert close(c[:, 0], 0.5 * G[:, 0] + G[:, 1] * e, 1e-9, ground_scale(G))
    assert close(c[:, 1], 0.5 * G[:, 0] + G[:, 2] * e, 1e-9, ground_scale(G))
    # both tracks together are the one-track runway; opposite tracks roll
    H1 = np.asarray(runway_frequency_response(model, w, speed).complex)[:, 0]
    assert close(c[:, 0] + c[:, 1], H1, 1e-12, ground_scale(G))
    phi = H2.output_labels.index("phi")
    assert np.abs(c[phi, 0]).max() > 1e-3
    assert close(c[phi, 0], -c[phi, 1], 1e-12)


def test_low_frequency_uniform_rise(model):
    H = runway_frequency_response(model, [1e-5], 30.0)
    c = np.asarray(H.complex)[:, 0, 0]
    for dof in model.dofs:
        expected = 0.0 if dof in ("theta", "phi") else 1.0
        assert abs(abs(c[H.output_labels.index(dof)]) - expected) < 1e-6, dof


# -- Pade system ------------------------------------------------------------------


def pade_band(order, tol=1e-3):
    """w*tau up to which |P_n(jx) - exp(-jx)| <= tol, measured on a fine grid."""
    x = np.linspace(1e-4, 20, 400001)
    num, den = control.pade(1.0, order)
    err = np.abs(np.polyval(num, 1j * x) / np.polyval(den, 1j * x) - np.exp(-1j * x))
    return x[np.argmax(err > tol)]


def test_pade_band_as_documented():
    # the docstring of runway_system: order 6 matches to 1e-3 for w*tau < 5.9
    assert 5.9 <= pade_band(6) < 6.0
    assert "w tau < 5.9" in " ".join(runway_system.__doc__.split())


@pytest.mark.parametrize("speed,tracks", [(10.0, 1), (50.0, 1), (30.0, 2)])
def test_pade_matches_exact_within_band(model, plant, speed, tracks):
    tau = wheelbase_delay(model, speed)
    w = np.linspace(1e-3, 5.9 / tau, 400)
    sys = runway_system(model, speed, tracks=tracks)
    assert sys.output_labels == plant.output_labels
    assert sys.nstates == plant.nstates + 6 * tracks
    approx = np.asarray(control.frequency_response(sys, w).complex)
    exact = np.asarray(runway_frequency_response(model, w, speed, tracks=tracks).complex)
    G = ground_response(plant, w)
    delayed = np.abs(G[:, 1]) + np.abs(G[:, 2])
    scale = 1e-3 * delayed + 1e-12 * np.abs(exact).max(axis=(1, 2), keepdims=True)[:, 0]
    for k in range(tracks):
        assert np.all(np.abs(approx[:, k] - exact[:, k]) <= scale)


def test_pade_leaves_band(model):
    """Beyond the band the order-6 system departs from the exact one by more than 1e-3."""
    speed = 30.0
    tau = wheelbase_delay(model, speed)
    w = np.array([7.0 / tau])
    sys = runway_system(model, speed)
    approx = np.asarray(control.frequency_response(sys, w).complex)[:, 0, 0]
    exact = np.asarray(runway_frequency_response(model, w, speed).complex)[:, 0, 0]
    i = sys.output_labels.index("y_f")
    assert abs(approx[i] - exact[i]) > 1e-3 * abs(exact[i])


def test_pade_dc_gain_exact(model):
    sys = runway_system(model, 20.0, pade_order=4)
    dc = sys.dcgain()[:, 0]
    for dof in ("y_f", "y_s", "y_h", "y_tn"):
        assert dc[sys.output_labels.index(dof)] == pytest.approx(1.0, abs=1e-9)
    assert abs(dc[sys.output_labels.index("theta")]) < 1e-12


# -- taxi -------------------------------------------------------------------------


def test_taxi_equals_hand_shifted_forced_response(model, plant):
    speed = 12.0
    bump = runway.one_minus_cosine(0.04, 3.0, start=2.0, total_length=40.0)
    t = np.arange(0, 3.0, 1e-3)
    res = taxi(model, bump, speed, t=t)
    assert res.output_labels == plant.output_labels
    assert res.input_labels == GROUND
    wheelbase = model.description.value("l_n") + model.description.value("l_t")
    x = speed * t
    nose = np.interp(x, bump.distance, bump.height, left=0.0)
    main = np.interp(x - wheelbase, bump.distance, bump.height, left=0.0)
    U = np.zeros((plant.ninputs, t.size))
    U[0], U[1], U[2] = nose, main, main
    ref = control.forced_response(plant, T=t, U=U)
    np.testing.assert_allclose(res.inputs, U[:3], atol=1e-15)
    keep = [i for i, name in enumerate(res.output_labels) if name not in ROLL]
    roll = [res.output_labels.index(name) for name in ROLL]
    assert close(res.outputs[keep], ref.outputs[keep], 1e-9)
    assert np.abs(res.outputs[roll]).max() < 1e-12 and np.abs(ref.outputs[roll]).max() < 1e-12
    # reference: the nose tyre meets the bump at start/V, the mains (l_n + l_t)/V later
    first = [res.time[np.argmax(res.inputs[i] > 0)] for i in range(3)]
    np.testing.assert_allclose(first, [2.0 / speed, (2.0 + wheelbase) / speed,
                                       (2.0 + wheelbase) / speed], atol=1.01e-3)


def test_taxi_two_tracks_roll(model):
    left = runway.one_minus_cosine(0.03, 2.0, total_length=30.0)
    right = runway.one_minus_cosine(0.0, 2.0, total_length=30.0)
    res = taxi(model, (left, right), 15.0, tracks=2)
    phi = res.outputs[res.output_labels.index("phi")]
    assert phi.max() > 1e-4                     # left side raised: positive roll
    np.testing.assert_allclose(res.inputs[0], 0.5 * left.height_at(15.0 * res.time))
    same = taxi(model, (left, left), 15.0, tracks=2)
    one = taxi(model, left, 15.0)
    keep = [i for i, name in enumerate(one.output_labels) if name not in ROLL]
    assert close(same.outputs[keep], one.outputs[keep], 1e-12)


def test_taxi_default_time(model):
    bump = runway.one_minus_cosine(0.02, 4.0, total_length=20.0)
    res = taxi(model, bump, 10.0)
    assert res.time[0] == 0 and res.time[-1] == pytest.approx(2.0)
    steps = np.diff(res.time)
    np.testing.assert_allclose(steps, steps[0])
    fastest = np.abs(np.linalg.eigvals(model.to_statespace().A).imag).max()
    assert steps[0] <= 2 * np.pi / fastest / 20
    ext = taxi(model, bump, 10.0, extend=True)
    assert ext.time[-1] == pytest.approx((20.0 + 9.70) / 10.0)


def test_uniform_rise_lifts_everything(model):
    """A long step under all tyres lifts every vertical DOF by exactly the step."""
    h = 0.03
    profile = runway.step(h, start=1.0, total_length=5.0)
    t = np.arange(0, 45.0, 2e-3)
    res = taxi(model, profile, 8.0, t=t, extend=True)
    final = res.states[:, -1]
    for i, dof in enumerate(model.dofs):
        expected = 0.0 if dof in ("theta", "phi") else h
        assert abs(final[i] - expected) < 1e-7 * h, dof
        assert abs(res.outputs[res.output_labels.index(f"{dof}_dot"), -1]) < 1e-7 * h, dof


# -- landing impact ---------------------------------------------------------------


@pytest.fixture(scope="module")
def landing(model):
    t = np.linspace(0, 4.0, 40001)
    return landing_impact(model, 2.5, t)


def energy(model, res, damping=True):
    n = model.n
    x, v = res.states[:n], res.states[n:]
    kinetic = 0.5 * np.einsum("it,ij,jt->t", v, model.M, v)
    spring = 0.5 * np.einsum("it,ij,jt->t", x, model.K, x)
    return kinetic + spring, v


def test_landing_initial_state(model, landing):
    x0 = landing.states[:, 0]
    np.testing.assert_allclose(x0[:model.n], 0.0, atol=1e-12)
    for i, dof in enumerate(model.dofs):
        assert x0[model.n + i] == pytest.approx(0.0 if dof in ("theta", "phi") else -2.5, abs=1e-12)
    assert landing.output_labels == model.to_statespace().output_labels
    assert np.all(landing.inputs == 0)


def test_landing_settles_to_static_equilibrium(model):
    res = landing_impact(model, 2.5, np.linspace(0, 50.0, 5001))
    peak = np.abs(res.states[:model.n]).max()
    assert np.abs(res.states[:, -1]).max() < 1e-8 * peak
    stroke = res.outputs[res.output_labels.index("stroke_l")]
    assert stroke.max() > 0.01                  # the gear compresses on impact


def test_landing_momentum_balance(model, landing):
    """d/dt (total vertical momentum) = the ground force (tyre springs and dampers)."""
    d = model.description
    n = model.n
    t = landing.time
    v = landing.states[n:]
    trans = np.array([0.0 if dof in ("theta", "phi") else 1.0 for dof in model.dofs])
    p = trans @ model.M @ v
    dpdt = np.gradient(p, t)
    force = np.zeros_like(t)
    for dof, link in (("y_tn", "nose_tyre"), ("y_tl", "left_tyre"), ("y_tr", "right_tyre")):
        i = model.index(dof)
        force -= (d.value(f"links.{link}.k") * landing.states[i]
                  + d.value(f"links.{link}.c") * landing.states[n + i])
    inner = slice(5, -5)
    scale = np.abs(force).max()
    assert np.abs(dpdt[inner] - force[inner]).max() < 1e-3 * scale


def test_landing_energy_dissipated(model, landing):
    E, v = energy(model, landing)
    assert np.all(np.diff(E) <= 1e-12 * E[0])
    assert E[-1] < 0.05 * E[0]
    # what is lost is the damper work, integral of x'^T C x'
    power = np.einsum("it,ij,jt->t", v, model.C, v)
    lost = np.trapezoid(power, landing.time)
    assert E[0] - E[-1] == pytest.approx(lost, rel=1e-5)


def test_landing_energy_conserved_undamped(model):
    res = landing_impact(model, 2.5, np.linspace(0, 2.0, 4001), damping=False)
    E, _ = energy(model, res)
    assert E[0] == pytest.approx(0.5 * 2.5**2 * (np.trace(model.M) - model.M[4, 4] - model.M[5, 5]))
    assert np.abs(E / E[0] - 1).max() < 1e-8


# -- bad input --------------------------------------------------------------------


@pytest.mark.parametrize("speed", [0.0, -5.0, np.nan, np.inf, "fast"])
def test_bad_speed(model, speed):
    with pytest.raises(ValueError, match="speed"):
        runway_frequency_response(model, [1.0], speed)
    with pytest.raises(ValueError, match="speed"):
        runway_system(model, speed)
    with pytest.raises(ValueError, match="speed"):
        taxi(model, runway.sine(0.01, 5.0, 20.0), speed)


@pytest.mark.parametrize("tracks", [0, 4, True, "1"])
def test_bad_tracks(model, tracks):
    with pytest.raises(ValueError, match="tracks"):
        runway_frequency_response(model, [1.0], 10.0, tracks=tracks)


@pytest.mark.parametrize("order", [0, 11, 2.5, True])
def test_bad_pade_order(model, order):
    with pytest.raises(ValueError, match="pade_order"):
        runway_system(model, 10.0, pade_order=order)


@pytest.mark.parametrize("omega", [[-1.0], [np.nan], [[1.0, 2.0]]])
def test_bad_omega(model, omega):
    with pytest.raises(ValueError, match="omega"):
        runway_frequency_response(model, omega, 10.0)


def test_run_longer_than_profile(model):
    bump = runway.one_minus_cosine(0.02, 2.0, total_length=10.0)
    with pytest.raises(ValueError, match="extend=True"):
        taxi(model, bump, 10.0, t=np.linspace(0, 2.0, 201))
    res = taxi(model, bump, 10.0, t=np.linspace(0, 2.0, 201), extend=True)
    assert res.inputs[0, -1] == bump.height[-1]


@pytest.mark.parametrize("t,match", [
    (np.r_[0.0, 0.1, 0.3, 0.4], "uniformly spaced"),
    (np.r_[0.0, 0.1, 0.1, 0.2], "strictly increasing"),
    (np.array([0.0]), "at least 2"),
    (np.r_[0.0, np.nan], "finite"),
])
def test_bad_time(model, t, match):
    bump = runway.one_minus_cosine(0.02, 2.0, total_length=50.0)
    with pytest.raises(ValueError, match=match):
        taxi(model, bump, 10.0, t=t)
    with pytest.raises(ValueError, match=match):
        landing_impact(model, 1.0, t)


def test_bad_profile(model):
    bump = runway.one_minus_cosine(0.02, 2.0, total_length=50.0)
    with pytest.raises(ValueError, match="Profile"):
        taxi(model, bump.height, 10.0)
    with pytest.raises(ValueError, match="pair"):
        taxi(model, bump, 10.0, tracks=2)


@pytest.mark.parametrize("sink", [0.0, -1.0, np.nan, "hard"])
def test_bad_sink_rate(model, sink):
    with pytest.raises(ValueError, match="sink_rate"):
        landing_impact(model, sink, np.linspace(0, 1, 11))


def test_landing_starts_at_touchdown(model):
    with pytest.raises(ValueError, match="touchdown"):
        landing_impact(model, 1.0, np.linspace(0.5, 1, 11))


def test_landing_needs_runway(model):
    with pytest.raises(ModelError, match="runway"):
        landing_impact(paper_model("pilot"), 1.0, np.linspace(0, 1, 11))


def test_default_run_warns_when_the_main_tyres_miss_the_bump(model):
    import warnings

    short = runway.one_minus_cosine(0.05, 2.0)            # no run-out: the mains never reach it
    with pytest.warns(UserWarning, match="extend=True"):
        res = taxi(model, short, 10.0)
    assert np.asarray(res.inputs)[1].max() == 0.0
    full = taxi(model, short, 10.0, extend=True)           # runs until the mains are past it too
    assert np.asarray(full.inputs)[1].max() == pytest.approx(0.05, rel=1e-3)
    roomy = runway.one_minus_cosine(0.05, 2.0, total_length=20.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        taxi(model, roomy, 10.0)                            # flat run-out: nothing missed


def test_step_default_length_ends_after_the_rise(model):
    p = runway.step(0.02, start=1.0)
    assert p.height[-1] == 0.02 and p.length == pytest.approx(1.0 + p.spacing)
    res = taxi(model, p, 5.0, t=np.arange(0.0, 6.0, 1e-3), extend=True)
    # long after the step every tyre is on it: a uniform rise lifts every DOF
    # of the vertical chain by exactly the step (pitch and roll return to 0)
    final = np.asarray(res.outputs)[:, -1]
    for dof in ("y_tn", "y_f", "y_s", "y_h"):
        assert final[res.output_labels.index(dof)] == pytest.approx(0.02, abs=2e-4)


def test_runway_response_unpacks_like_python_control(model):
    from aircraft_ss import seat_to_head

    w = 2 * np.pi * np.array([0.5, 2.0, 8.0])
    mag, phase, omega = runway_frequency_response(model, w, 10.0)
    H = runway_frequency_response(model, w, 10.0)
    np.testing.assert_array_equal(mag, np.abs(H.complex))
    np.testing.assert_array_equal(omega, w)
    mag, phase, omega = seat_to_head(model, w).response
    assert mag.shape == (3,) and np.all(mag > 0)
