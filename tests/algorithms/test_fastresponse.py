"""Tests of aircraft_ss.algorithms.fastresponse against python-control and closed forms.

Accuracy measure (``rel_err``): the largest difference over frequency
(time) divided by the largest magnitude of the reference in the same
input/output channel (output channel), required below 1e-9; channels that
vanish by symmetry are measured against a floor, see ``rel_err``.
"""

import control
import numpy as np
import pytest
import scipy.linalg

from aircraft_ss import paper_model
from aircraft_ss.algorithms import fastresponse
from aircraft_ss.algorithms.fastresponse import (
    COND_MAX,
    eigenvector_condition,
    modal_forced_response,
    modal_frequency_response,
)

RTOL = 1e-9


def rel_err(ours, ref):
    """Largest |ours - ref| relative to the largest |ref| of its channel.

    The last axis is frequency or time.  For a (p, m, F) frequency response
    a channel whose largest magnitude is below 1e-3 of ``R_i K_j / G``
    (``R_i`` largest response of output i, ``K_j`` of input j, ``G``
    overall) vanishes by symmetry (roll from the nose gear, say) and holds
    only rounding noise; it is measured against ``1e-3 R_i K_j / G``.
    An identically zero channel is measured against the overall maximum.
    """
    ours, ref = np.asarray(ours), np.asarray(ref)
    assert ours.shape == ref.shape
    scale = np.max(np.abs(ref), axis=-1, keepdims=True)
    if ref.ndim == 3:
        size = (scale.max(axis=1, keepdims=True)
                * scale.max(axis=0, keepdims=True) / scale.max())
        scale = np.maximum(scale, 1e-3 * size)
    scale = np.where(scale > 0, scale, np.max(np.abs(ref)))
    return float(np.max(np.abs(ours - ref) / scale))


def ctrl_freq(sys, omega):
    """control.frequency_response as a (p, m, F) complex array."""
    resp = control.frequency_response(sys, omega, squeeze=False)
    return np.asarray(resp.complex)


# ---------------------------------------------------------------------------
# plants
# ---------------------------------------------------------------------------

def mechanical_plant(ndof=11, ninputs=3, seed=0):
    """Random stable mechanical plant M q'' + C q' + K q = F u.

    M, C, K random symmetric positive definite and full (M not diagonal,
    damping not proportional); natural frequencies 1.0-53 Hz, damping
    ratios 0.5-16 % (sharp resonances).
    Outputs: three displacements, one velocity, two accelerations (the
    accelerations make D nonzero).
    """
    rng = np.random.default_rng(seed)

    def spd(scale, spread):
        Q, _ = np.linalg.qr(rng.standard_normal((ndof, ndof)))
        return scale * Q @ np.diag(np.geomspace(1, spread, ndof)) @ Q.T

    M = spd(10.0, 20.0)
    K = spd(5e3, 1e3)
    C = spd(5.0, 100.0)
    F = rng.standard_normal((ndof, ninputs))
    Minv = np.linalg.inv(M)
    Z, I = np.zeros((ndof, ndof)), np.eye(ndof)
    A = np.block([[Z, I], [-Minv @ K, -Minv @ C]])
    B = np.vstack([np.zeros((ndof, ninputs)), Minv @ F])
    dofs = [f"q{i}" for i in range(ndof)]
    states = dofs + [d + "_dot" for d in dofs]
    pick = [0, 3, 5, ndof + 1]
    Cout = np.vstack([np.eye(2 * ndof)[pick], A[ndof:ndof + 2]])
    D = np.vstack([np.zeros((len(pick), ninputs)), B[ndof:ndof + 2]])
    outputs = [states[i] for i in pick] + ["q0_ddot", "q1_ddot"]
    return control.ss(A, B, Cout, D, states=states, outputs=outputs,
                      inputs=[f"f{j}" for j in range(ninputs)], name="mech")


def oscillator(wn=2 * np.pi, zeta=0.1):
    """Base-excited 1-DOF oscillator y'' + 2 zeta wn y' + wn^2 y = wn^2 u."""
    return control.ss([[0, 1], [-wn**2, -2 * zeta * wn]], [[0], [wn**2]],
                      [[1, 0], [0, 1]], [[0], [0]], inputs="u",
                      outputs=["y", "y_dot"], states=["y", "y_dot"],
                      name="osc")


def rigid_body(mass=2.0, damping=3.0):
    """Free mass on a damper, force input: poles 0 and -damping/mass."""
    return control.ss([[0, 1], [0, -damping / mass]], [[0], [1 / mass]],
                      [[1, 0], [0, 1]], 0, inputs="F", outputs=["x", "v"],
                      name="rigid")


def jordan(a=1.5):
    """Defective A: one 2x2 Jordan block, transfer function 1/(s + a)^2."""
    return control.ss([[-a, 1], [0, -a]], [[0], [1]], [[1, 0]], 0,
                      inputs="u", outputs="y", name="jordan")


@pytest.fixture(scope="module")
def mech():
    return mechanical_plant()


@pytest.fixture(scope="module")
def mech_run(mech):
    """A 10 s run at 1 kHz with random inputs and initial state."""
    rng = np.random.default_rng(1)
    T = np.linspace(0.5, 10.5, 10001)
    U = rng.standard_normal((mech.ninputs, T.size))
    X0 = 1e-2 * rng.standard_normal(mech.nstates)
    return T, U, X0, control.forced_response(mech, T, U, X0)


# ---------------------------------------------------------------------------
# (a) random MIMO mechanical plant against python-control
# ---------------------------------------------------------------------------

def test_mechanical_plant_is_a_fair_test_case(mech):
    # full coupling (non-diagonal M, K, C), stable, nonzero D, modal route
    A21 = mech.A[11:, :11]
    assert np.count_nonzero(np.abs(A21) > 1e-12) == A21.size
    assert np.all(np.linalg.eigvals(mech.A).real < 0)
    assert eigenvector_condition(mech) < COND_MAX
    assert np.any(mech.D != 0)


@pytest.mark.parametrize("method", ["auto", "modal", "solve"])
def test_frequency_response_matches_control_mimo(mech, method):
    omega = np.geomspace(0.1, 2e3, 3000)
    resp = modal_frequency_response(mech, omega, method=method)
    assert resp.complex.shape == (6, 3, omega.size)
    assert rel_err(resp.complex, ctrl_freq(mech, omega)) < RTOL


def test_frequency_response_at_lightly_damped_resonances(mech):
    # frequencies exactly at the damped natural frequencies: largest |H|
    lam = np.linalg.eigvals(mech.A)
    omega = np.sort(lam.imag[lam.imag > 0])
    resp = modal_frequency_response(mech, omega)
    assert rel_err(resp.complex, ctrl_freq(mech, omega)) < RTOL


def test_frequency_response_object_like_control(mech):
    omega = [30.0, 1.0, 10.0]              # unsorted: sorted like control
    ours = modal_frequency_response(mech, omega)
    ref = control.frequency_response(mech, omega)
    np.testing.assert_array_equal(ours.omega, ref.omega)
    assert ours.input_labels == ref.input_labels == mech.input_labels
    assert ours.output_labels == ref.output_labels == mech.output_labels
    assert ours.sysname == ref.sysname == "mech"
    assert ours.magnitude.shape == ref.magnitude.shape == (6, 3, 3)
    np.testing.assert_allclose(ours.phase, ref.phase, atol=1e-9)
    mag, phase, w = ours                   # tuple access like control
    np.testing.assert_allclose(mag, ref.magnitude, rtol=1e-9)
    # indexing by signal name
    sub = ours["q0_ddot", "f2"]
    np.testing.assert_allclose(sub.complex, ref.complex[4, 2], rtol=1e-9)


def test_forced_response_matches_control_mimo(mech, mech_run):
    T, U, X0, ref = mech_run
    ours = modal_forced_response(mech, T, U, X0)
    assert rel_err(ours.outputs, ref.outputs) < RTOL
    assert rel_err(ours.states, ref.states) < RTOL
    np.testing.assert_array_equal(ours.time, ref.time)
    np.testing.assert_array_equal(ours.inputs, ref.inputs)


def test_forced_response_object_like_control(mech, mech_run):
    T, U, X0, ref = mech_run
    ours = modal_forced_response(mech, T, U, X0)
    for attr in ("output_labels", "input_labels", "state_labels", "sysname",
                 "title", "issiso", "trace_types", "plot_inputs"):
        assert getattr(ours, attr) == getattr(ref, attr), attr
    assert ours.outputs.shape == ref.outputs.shape == (6, T.size)
    assert ours.states.shape == ref.states.shape == (22, T.size)
    assert ours.title == "Forced response for mech"
    np.testing.assert_allclose(ours.outputs["q0_ddot"],
                               ref.outputs["q0_ddot"], rtol=0,
                               atol=RTOL * np.abs(ref.outputs[4]).max())


def test_free_response_matches_control(mech):
    # U = 0 takes the matrix-exponential branch of control.forced_response
    T = np.linspace(0, 2, 2001)
    X0 = np.linspace(-1, 1, mech.nstates) * 1e-2
    ours = modal_forced_response(mech, T, X0=X0)
    ref = control.forced_response(mech, T, X0=X0)
    assert rel_err(ours.states, ref.states) < RTOL
    np.testing.assert_allclose(ours.states[:, 0], X0, rtol=1e-12)


# ---------------------------------------------------------------------------
# (b) 1-DOF oscillator against closed forms
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("method", ["modal", "solve"])
def test_oscillator_frequency_response_closed_form(method):
    wn, zeta = 2 * np.pi * 1.5, 0.05
    omega = np.geomspace(0.01, 1000, 4001)
    Hy = wn**2 / (wn**2 - omega**2 + 2j * zeta * wn * omega)
    resp = modal_frequency_response(oscillator(wn, zeta), omega,
                                    method=method)
    closed = np.stack([Hy, 1j * omega * Hy])[:, None, :]
    assert rel_err(resp.complex, closed) < 1e-12
    w_peak = wn * np.sqrt(1 - 2 * zeta**2)        # displacement peak
    peak = modal_frequency_response(oscillator(wn, zeta), w_peak,
                                    method=method).magnitude[0, 0, 0]
    assert peak == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta**2)),
                                 rel=1e-12)


@pytest.mark.parametrize("h", [1e-3, 0.05, 0.3])   # |lam h| = 0.009 ... 2.8
def test_oscillator_step_response_closed_form(h):
    # a step held from t = 0 is linear between samples: the FOH result is
    # exact at any step size
    wn, zeta = 2 * np.pi * 1.5, 0.1
    T = np.arange(0, round(8 / h) + 1) * h
    resp = modal_forced_response(oscillator(wn, zeta), T, U=1.0)
    wd = wn * np.sqrt(1 - zeta**2)
    decay = np.exp(-zeta * wn * T)
    y = 1 - decay * (np.cos(wd * T) + zeta * wn / wd * np.sin(wd * T))
    ydot = wn**2 / wd * decay * np.sin(wd * T)
    assert rel_err(resp.outputs, np.stack([y, ydot])) < 1e-12


@pytest.mark.parametrize("h", [2e-3, 0.07, 0.4])
def test_oscillator_ramp_response_closed_form(h):
    # u = t: exercises both FOH weights beta0 and beta1
    wn, zeta = 2 * np.pi, 0.2
    T = np.arange(0, round(6 / h) + 1) * h
    resp = modal_forced_response(oscillator(wn, zeta), T, U=T)
    wd = wn * np.sqrt(1 - zeta**2)
    decay = np.exp(-zeta * wn * T)
    y = (T - 2 * zeta / wn + decay * (2 * zeta / wn * np.cos(wd * T)
                                      + (2 * zeta**2 - 1) / wd
                                      * np.sin(wd * T)))
    assert rel_err(resp.outputs[0], y) < 1e-12


def test_blocks_carry_the_filter_state(monkeypatch, mech, mech_run):
    T, U, X0, ref = mech_run
    whole = modal_forced_response(mech, T[:50], U[:, :50], X0)
    monkeypatch.setattr(fastresponse, "_BLOCK", 7)
    blocks = modal_forced_response(mech, T[:50], U[:, :50], X0)
    assert rel_err(blocks.states, whole.states) < 1e-13
    assert rel_err(blocks.outputs, ref.outputs[:, :50]) < RTOL


def test_oscillator_siso_squeeze_and_tuple_conventions():
    wn = 2 * np.pi
    siso = control.ss([[0, 1], [-wn**2, -0.1 * wn]], [[0], [wn**2]],
                      [[1, 0]], 0, inputs="u", outputs="y", name="siso")
    T = np.linspace(0, 1, 101)
    U = np.sin(3 * T)
    for kwargs in ({}, {"squeeze": False}, {"squeeze": True}):
        ours = modal_forced_response(siso, T, U, **kwargs)
        ref = control.forced_response(siso, T, U, **kwargs)
        assert ours.outputs.shape == ref.outputs.shape
        assert ours.inputs.shape == ref.inputs.shape
        assert rel_err(ours.outputs, ref.outputs) < RTOL
        omega = np.array([1.0, 2.0])   # a 2-list would be a range to control
        fours = modal_frequency_response(siso, omega, **kwargs)
        fref = control.frequency_response(siso, omega, **kwargs)
        assert fours.magnitude.shape == fref.magnitude.shape
    t, y = modal_forced_response(siso, T, U)
    t, y, x = modal_forced_response(siso, T, U, return_x=True)
    assert x.shape == (2, T.size) and y.shape == (T.size,)
    # U of shape (1, N) is accepted for a single input
    one_row = modal_forced_response(siso, T, U[None, :])
    np.testing.assert_array_equal(one_row.outputs, modal_forced_response(
        siso, T, U).outputs)


def test_foh_coefficients_against_augmented_expm():
    # z' = lam z + v, v linear over [0, h]: exact step from the matrix
    # exponential of [[lam h, h, 0], [0, 0, 1], [0, 0, 0]]
    h = 0.01
    lams = np.array([0, 1e-14, -1e-9 + 2e-9j, -3.0, 49.99 + 0.01j,
                     -50.001, -20 + 45.8j, -2e3, -1.0 + 3e3j])
    a, beta0, beta1 = fastresponse.foh_step(lams, h)
    for lam, ai, b0, b1 in zip(lams, a, beta0, beta1):
        M = np.array([[lam * h, h, 0], [0, 0, 1], [0, 0, 0]], dtype=complex)
        E = scipy.linalg.expm(M)
        assert ai == pytest.approx(E[0, 0], rel=1e-13, abs=1e-300)
        assert b1 == pytest.approx(E[0, 2], rel=1e-12, abs=1e-300)
        assert b0 == pytest.approx(E[0, 1] - E[0, 2], rel=1e-12,
                                   abs=1e-300)
    assert beta0[0] == beta1[0] == h / 2           # trapezoidal limit


# ---------------------------------------------------------------------------
# (c) pole at zero
# ---------------------------------------------------------------------------

def test_integrator_frequency_response():
    integ = control.ss(0, 1, 1, 0, name="integ")
    omega = np.geomspace(1e-3, 1e3, 61)
    resp = modal_frequency_response(integ, omega)
    np.testing.assert_allclose(resp.complex, 1 / (1j * omega), rtol=1e-14)
    mass, damping = 2.0, 3.0
    rigid = rigid_body(mass, damping)
    resp = modal_frequency_response(rigid, omega)
    s = 1j * omega
    closed = np.stack([1 / (s * (mass * s + damping)),
                       1 / (mass * s + damping)])[:, None, :]
    assert rel_err(resp.complex, closed) < 1e-13
    assert rel_err(resp.complex, ctrl_freq(rigid, omega)) < RTOL


def test_frequency_response_at_a_pole_warns_and_is_infinite():
    rigid = rigid_body()
    for method in ("modal", "solve"):
        with pytest.warns(RuntimeWarning, match="pole"):
            resp = modal_frequency_response(rigid, [0.0, 1.0], method=method)
        assert np.all(np.isinf(resp.complex[:, :, 0].real))
        assert np.all(np.isfinite(resp.complex[:, :, 1]))


def test_integrator_ramp_and_rigid_body_step():
    integ = control.ss(0, 1, 1, 0, name="integ")
    T = np.linspace(0, 3, 31)
    resp = modal_forced_response(integ, T, U=T, X0=0.25)
    np.testing.assert_allclose(resp.outputs, 0.25 + T**2 / 2, rtol=1e-14)
    mass, damping, force = 2.0, 3.0, 4.0
    T = np.linspace(0, 5, 501)
    resp = modal_forced_response(rigid_body(mass, damping), T, U=force)
    tau = mass / damping
    v = force / damping * (1 - np.exp(-T / tau))
    x = force / damping * (T - tau * (1 - np.exp(-T / tau)))
    assert rel_err(resp.outputs, np.stack([x, v])) < 1e-12
    ref = control.forced_response(rigid_body(mass, damping), T, U=force)
    assert rel_err(resp.outputs, ref.outputs) < RTOL


# ---------------------------------------------------------------------------
# (d) defective A: the fallback
# ---------------------------------------------------------------------------

def test_jordan_block_triggers_fallback():
    assert eigenvector_condition(jordan()) > COND_MAX


def test_jordan_frequency_response_uses_solve_and_is_exact():
    a = 1.5
    omega = np.geomspace(0.01, 100, 401)
    auto = modal_frequency_response(jordan(a), omega)
    solved = modal_frequency_response(jordan(a), omega, method="solve")
    np.testing.assert_array_equal(auto.complex, solved.complex)
    np.testing.assert_allclose(auto.complex, 1 / (1j * omega + a)**2,
                               rtol=1e-13)
    assert rel_err(auto.complex, ctrl_freq(jordan(a), omega)[0, 0]) < RTOL
    # the guard matters: the eigenvector route is useless here
    forced = modal_frequency_response(jordan(a), omega, method="modal")
    assert rel_err(forced.complex, auto.complex) > 1e-3


def test_jordan_forced_response_uses_control_and_is_exact():
    a = 1.5
    T = np.linspace(0, 8, 801)
    auto = modal_forced_response(jordan(a), T, U=1.0)
    ref = control.forced_response(jordan(a), T, U=1.0)
    np.testing.assert_array_equal(auto.outputs, ref.outputs)
    np.testing.assert_array_equal(auto.states, ref.states)
    closed = (1 - np.exp(-a * T) * (1 + a * T)) / a**2
    assert rel_err(auto.outputs, closed) < 1e-12
    forced = modal_forced_response(jordan(a), T, U=1.0, method="modal")
    assert rel_err(forced.outputs, closed) > 1e-3


def test_defective_block_inside_mimo_plant(mech):
    # Jordan block appended to the 22-state plant: 24 states, auto is exact
    J = control.ss([[-4.0, 1.0], [0.0, -4.0]], [[0, 0, 0], [1, 0, 0]],
                   np.zeros((6, 2)) + 0.5, 0)
    plant = control.parallel(mech, J)
    assert eigenvector_condition(plant) > COND_MAX
    omega = np.geomspace(0.1, 2e3, 500)
    resp = modal_frequency_response(plant, omega)
    assert rel_err(resp.complex, ctrl_freq(plant, omega)) < RTOL


def test_explicit_cond_max_selects_the_method(mech):
    omega = np.geomspace(1, 100, 20)
    strict = modal_frequency_response(mech, omega, cond_max=1.0)
    solved = modal_frequency_response(mech, omega, method="solve")
    np.testing.assert_array_equal(strict.complex, solved.complex)


def test_singular_eigenvectors_with_forced_modal_raise(monkeypatch):
    osc = oscillator()

    def singular_eig(A):
        return np.array([-1.0, -1.0]), np.array([[1.0, 1.0], [0.0, 0.0]])

    monkeypatch.setattr(fastresponse.np.linalg, "eig", singular_eig)
    with pytest.raises(ValueError, match="sys: the eigenvector matrix"):
        modal_frequency_response(osc, [1.0], method="modal")
    with pytest.raises(ValueError, match="sys: the eigenvector matrix"):
        modal_forced_response(osc, [0.0, 0.1], 1.0, method="modal")


# ---------------------------------------------------------------------------
# X0, static systems, plots
# ---------------------------------------------------------------------------

def test_initial_state_forms(mech):
    T = np.linspace(0, 0.5, 501)
    ref = control.forced_response(mech, T, 0.5, X0=0.01)
    scalar = modal_forced_response(mech, T, 0.5, X0=0.01)
    column = modal_forced_response(mech, T, 0.5,
                                   X0=np.full((mech.nstates, 1), 0.01))
    assert rel_err(scalar.states, ref.states) < RTOL
    np.testing.assert_array_equal(scalar.states, column.states)
    np.testing.assert_allclose(scalar.states[:, 0], 0.01, rtol=1e-13)


def test_static_gain_system():
    static = control.ss([], [], [], [[2.0, -1.0]], inputs=["a", "b"],
                        outputs="y", name="gain")
    T = np.linspace(0, 1, 11)
    U = np.vstack([T, np.ones_like(T)])
    resp = modal_forced_response(static, T, U)
    np.testing.assert_allclose(resp.outputs[0], 2 * T - 1, rtol=1e-15)
    np.testing.assert_array_equal(
        resp.outputs, control.forced_response(static, T, U).outputs)
    assert resp.states.shape == (0, 11)
    fresp = modal_frequency_response(static, [1.0, 10.0])
    np.testing.assert_allclose(fresp.complex[0, :, 0], [2.0, -1.0])


def test_plots_work():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg", force=True)
    import matplotlib.pyplot as plt
    osc = oscillator()
    cplt = modal_frequency_response(osc, np.geomspace(1, 100, 50)).plot()
    assert isinstance(cplt, control.ControlPlot)
    assert cplt.axes.shape == (4, 1)            # magnitude and phase, y, y_dot
    T = np.linspace(0, 2, 201)
    cplt = modal_forced_response(osc, T, np.sin(5 * T)).plot()
    assert isinstance(cplt, control.ControlPlot)
    assert cplt.axes.shape == (3, 1)            # y, y_dot, u
    plt.close("all")


# ---------------------------------------------------------------------------
# error paths
# ---------------------------------------------------------------------------

def test_bad_system_is_rejected():
    tf = control.tf([1], [1, 1])
    with pytest.raises(ValueError, match="sys: expected a continuous-time"):
        modal_frequency_response(tf, [1.0])
    with pytest.raises(ValueError, match="sys: expected a continuous-time"):
        modal_forced_response(tf, [0, 1])
    with pytest.raises(ValueError, match="sys: expected a continuous-time"):
        eigenvector_condition(tf)
    discrete = control.ss([[0.5]], [[1]], [[1]], 0, dt=0.1)
    with pytest.raises(ValueError, match=r"sys: must be continuous-time"):
        modal_frequency_response(discrete, [1.0])
    with pytest.raises(ValueError, match=r"sys: must be continuous-time"):
        modal_forced_response(discrete, [0, 0.1])
    unspecified = control.ss([[-1.0]], [[1]], [[1]], 0, dt=None)
    with pytest.raises(ValueError, match=r"dt=None"):
        modal_forced_response(unspecified, [0, 0.1])


def test_non_finite_system_is_rejected():
    bad = control.ss([[-1.0, 0], [0, -2]], [[1], [1]], [[1, 1]], 0)
    bad.A[0, 0] = np.nan
    with pytest.raises(ValueError, match="sys: matrix A has non-finite"):
        modal_frequency_response(bad, [1.0])


@pytest.mark.parametrize("omega, match", [
    (np.ones((2, 2)), "omega: must be a scalar or 1-D"),
    ([], "omega: needs at least one"),
    ([1.0, np.nan], "omega: frequencies must be finite"),
    ([1.0 + 1j], "omega: frequencies must be real"),
    ("fast", "omega: must be a real scalar"),
])
def test_bad_omega(omega, match):
    with pytest.raises(ValueError, match=match):
        modal_frequency_response(oscillator(), omega)


@pytest.mark.parametrize("kwargs, match", [
    ({"method": "laub"}, "method: must be one of"),
    ({"cond_max": 0.5}, "cond_max: must be a number >= 1"),
    ({"cond_max": "big"}, "cond_max: must be a number >= 1"),
])
def test_bad_method_or_threshold(kwargs, match):
    with pytest.raises(ValueError, match=match):
        modal_frequency_response(oscillator(), [1.0], **kwargs)
    with pytest.raises(ValueError, match=match):
        modal_forced_response(oscillator(), [0.0, 0.1], **kwargs)


def test_forced_method_names():
    with pytest.raises(ValueError, match="method: must be one of"):
        modal_forced_response(oscillator(), [0.0, 0.1], method="solve")
    with pytest.raises(ValueError, match="method: must be one of"):
        modal_frequency_response(oscillator(), [1.0], method="control")


@pytest.mark.parametrize("T, match", [
    ([0.0, 0.1, 0.25, 0.3], "T must be uniformly spaced"),
    (np.r_[np.linspace(0, 1, 1001)[:-1], 1.0 + 1e-5],
     "T must be uniformly spaced"),
    ([0.3, 0.2, 0.1], "T must be strictly increasing"),
    ([0.0, 0.1, 0.1, 0.3], "T must be strictly increasing"),
    ([0.0], "T needs at least 2 samples"),
    (np.zeros((2, 3)), r"T must be a 1-D array \(s\), got shape \(2, 3\)"),
    ([0.0, np.inf], "T\\[1\\] = inf is not finite"),
    ([0.0, 1j], "T must be real"),
    (["a", "b"], "T must be a 1-D array"),
])
def test_bad_time_vector(T, match):
    with pytest.raises(ValueError, match=match):
        modal_forced_response(oscillator(), T, 1.0)


def test_row_time_vector_is_accepted():
    T = np.linspace(0, 1, 11)
    resp = modal_forced_response(oscillator(), T[None, :], 1.0)
    np.testing.assert_array_equal(resp.time, T)


@pytest.mark.parametrize("U, match", [
    (np.ones((2, 11)), r"U: expected shape \(1, 11\) for 1 input"),
    (np.ones(10), r"U: expected shape \(1, 11\)"),
    (np.ones(11) * 1j, "U: must be real numbers"),
    (np.r_[np.ones(10), np.nan], "U: entries must be finite"),
])
def test_bad_inputs(U, match):
    with pytest.raises(ValueError, match=match):
        modal_forced_response(oscillator(), np.linspace(0, 1, 11), U)


def test_bad_inputs_mimo(mech):
    with pytest.raises(ValueError, match=r"U: expected shape \(3, 11\) for "
                                         r"3 input\(s\) and 11 time points"):
        modal_forced_response(mech, np.linspace(0, 1, 11), np.ones((11, 3)))


@pytest.mark.parametrize("X0, match", [
    (np.ones(3), r"X0: expected shape \(2,\) for 2 states"),
    (np.ones((1, 2)), r"X0: expected shape \(2,\)"),
    (np.array([1j, 0]), "X0: must be real numbers"),
    ([np.nan, 0], "X0: entries must be finite"),
])
def test_bad_initial_state(X0, match):
    with pytest.raises(ValueError, match=match):
        modal_forced_response(oscillator(), np.linspace(0, 1, 11), 0.0, X0)


# ---------------------------------------------------------------------------
# the paper plant
# ---------------------------------------------------------------------------

def test_paper_plant_matches_control():
    plant = paper_model().to_statespace()
    assert plant.nstates == 22
    omega = 2 * np.pi * np.geomspace(0.05, 100, 1500)
    resp = modal_frequency_response(plant, omega)
    assert rel_err(resp.complex, ctrl_freq(plant, omega)) < RTOL
    assert resp.input_labels == plant.input_labels
    rng = np.random.default_rng(7)
    T = np.linspace(0, 4, 4001)
    U = 1e-2 * rng.standard_normal((plant.ninputs, T.size))
    ours = modal_forced_response(plant, T, U)
    ref = control.forced_response(plant, T, U)
    assert rel_err(ours.outputs, ref.outputs) < RTOL
    assert rel_err(ours.states, ref.states) < RTOL
    assert ours.output_labels == ref.output_labels


def test_auto_switches_to_python_control_beyond_the_eigenvalue_spread_it_resolves():
    # one overdamped body with poles at -0.01 and -1e5 1/s (the documented hard case): the
    # modal route loses about 1.8e-8 of its state, beyond AGREEMENT; 'auto' must not use it
    import control

    from aircraft_ss.algorithms.fastresponse import SPREAD_MAX, eigenvalue_spread, modal_forced_response

    A = np.array([[0.0, 1.0], [-1e3, -1e5 - 0.01]])
    sys = control.ss(A, [[0.0], [1e3]], [[1.0, 0.0]], [[0.0]])
    assert eigenvalue_spread(np.linalg.eigvals(A)) > SPREAD_MAX
    t = np.arange(2000) * 1e-5
    U = np.cumsum(np.random.default_rng(1).standard_normal(t.size)) * 1e-3
    ref = np.asarray(control.forced_response(sys, t, U).outputs)
    np.testing.assert_array_equal(np.asarray(modal_forced_response(sys, t, U).outputs), ref)
    # and within the spread the modal route is kept (the paper model)
    from aircraft_ss import paper_model

    assert eigenvalue_spread(paper_model().to_statespace().poles()) < SPREAD_MAX


def _refined_frequency_response(sys, omega):
    """H(jw) by LU with iterative refinement, residuals in extended precision (a reference)."""
    A, B, C, D = (np.asarray(M, dtype=float) for M in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    AL, BL, CL = (M.astype(np.longdouble) for M in (A, B, C))
    H = np.empty((C.shape[0], B.shape[1], len(omega)), dtype=complex)
    for k, w in enumerate(omega):
        M = 1j * w * np.eye(n) - A
        ML = 1j * np.longdouble(w) * np.eye(n, dtype=np.clongdouble) - AL
        X = np.linalg.solve(M, B).astype(np.clongdouble)
        for _ in range(4):
            X = X + np.linalg.solve(M, (BL - ML @ X).astype(complex))
        H[:, :, k] = (CL @ X + D).astype(complex)
    return H


def test_frequency_response_on_the_flexible_plant_meets_its_documented_exception():
    """The documented exception of AGREEMENT: the shipped flexible plant (92 states, 0.1 Hz to 2.6 kHz).

    Against an iteratively refined LU solve (residuals in extended precision)
    the modal route is within FLEXIBLE_AGREEMENT (5e-8) of each channel's own
    peak there, worst (about 3e-8) on roll from the nose-gear actuator, a
    channel about 2e-9 of the roll row's largest (the cabin's occupants make
    the model slightly asymmetric), and within AGREEMENT of its own peak on
    most channels; python-control's LU solve is within 2e-9 everywhere.
    """
    from aircraft_ss.algorithms.fastresponse import AGREEMENT, FLEXIBLE_AGREEMENT
    from aircraft_ss.model import flexible_model

    sys = flexible_model().to_statespace()
    omega = 2 * np.pi * np.geomspace(0.01, 100.0, 25)
    ref = _refined_frequency_response(sys, omega)
    ours = np.asarray(modal_frequency_response(sys, omega, squeeze=False).complex)
    theirs = np.asarray(control.frequency_response(sys, omega, squeeze=False).complex)
    peak = np.abs(ref).max(axis=-1)
    size = peak.max(axis=1, keepdims=True) * peak.max(axis=0, keepdims=True) / peak.max()
    scale = np.maximum(peak, 1e-3 * size)                 # the per-channel measure of the docs
    own = np.abs(ours - ref).max(axis=-1) / scale
    assert own.max() <= FLEXIBLE_AGREEMENT
    assert own.max() > AGREEMENT                          # the exception is real: the docs say so
    assert np.mean(own <= AGREEMENT) > 0.8                # most channels meet the general promise
    i, j = np.unravel_index(np.argmax(own), own.shape)
    assert peak[i, j] < 1e-6 * peak[i].max()              # the worst is a nearly vanishing channel
    assert (np.abs(theirs - ref).max(axis=-1) / scale).max() < 2e-9


def test_forced_response_result_is_laid_out_as_control_and_does_not_alias_the_inputs(mech, mech_run):
    """The result built around its own arrays is python-control's object, shaped as it shapes it,
    and its inputs are a copy of the caller's array (the outputs' values are checked elsewhere)."""
    sys_, (T, U) = mech, mech_run[:2]
    ours = modal_forced_response(sys_, T, U, return_x=True)
    theirs = control.forced_response(sys_, T, U, return_x=True)
    for name in ("t", "y", "x", "u"):
        assert getattr(ours, name).shape == getattr(theirs, name).shape, name
    assert ours.outputs.shape == theirs.outputs.shape and ours.states.shape == theirs.states.shape
    assert ours.ninputs == theirs.ninputs and ours.noutputs == theirs.noutputs
    assert ours.nstates == theirs.nstates and ours.ntraces == theirs.ntraces
    t, y, x = ours                                   # the legacy tuple form still works
    assert y.shape == theirs.outputs.shape
    # the inputs are the caller's array copied, not aliased
    U_arr = np.asarray(U, dtype=float)
    resp = modal_forced_response(sys_, T, U_arr)
    assert not np.shares_memory(resp.u, U_arr)
