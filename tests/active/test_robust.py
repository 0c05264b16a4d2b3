"""Generalized plant, H2 and H-infinity designs: closed forms, independent norms, LQG."""

import math

import control
import numpy as np
import pytest

from aircraft_ss import paper_model, random_runway_rms
from aircraft_ss.active import active_plant, compare, lqg_design, lqr_design, rough_run, skyhook_design
from aircraft_ss.active.robust import (
    DEFAULT_PERFORMANCE,
    GammaNotReachedError,
    _performance_loop,
    generalized_plant,
    h2_design,
    h2_norm,
    hinf_design,
    hinf_norm,
)
from aircraft_ss.algorithms.synthesis import RankConditionError


def first_order_plant():
    """x' = -x + w1 + u, z = [x; u], y = x + w2: gamma_opt = sqrt(3) - 1 (see below)."""
    return control.ss(-1.0, [[1.0, 0.0, 1.0]], [[1.0], [0.0], [1.0]],
                      [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])


def quarter_car():
    """A quarter car with an active suspension: D12, D21 not normalised, D22 != 0.

    States ``x_s, x_u, r, v_s, v_u``; the road height ``r`` is first-order
    filtered white noise; z = [sprung acceleration, 20 * stroke, 1e-3 u],
    y = [sprung acceleration, stroke] with noise.
    """
    ms, mu, k, c, kt = 300.0, 40.0, 2e4, 1.5e3, 2e5
    A = np.zeros((5, 5))
    A[0, 3] = A[1, 4] = 1.0
    A[3] = [-k / ms, k / ms, 0, -c / ms, c / ms]
    A[4] = [k / mu, -(k + kt) / mu, kt / mu, c / mu, -c / mu]
    A[2, 2] = -0.5
    Bw = np.zeros((5, 3))
    Bw[2, 0] = 0.05
    Bu = np.array([[0], [0], [0], [1 / ms], [-1 / mu]])
    acc, stroke = A[3], np.array([1.0, -1, 0, 0, 0])
    C1 = np.vstack([acc, 20 * stroke, np.zeros(5)])
    D12 = np.array([[1 / ms], [0.0], [1e-3]])
    C2 = np.vstack([acc, stroke])
    D21 = np.array([[0, 1e-2, 0], [0, 0, 1e-4]])
    D22 = np.array([[1 / ms], [0.0]])
    return control.ss(A, np.hstack([Bw, Bu]), np.vstack([C1, C2]),
                      np.block([[np.zeros((3, 3)), D12], [D21, D22]]))


def grid_peak(sys, lo=-3, hi=4, n=4000):
    """Largest singular value on a grid, by direct solves of (jw I - A) X = B: python-control's
    own evaluation takes SLICOT's tb05ad when slycot is installed, whose Hessenberg route loses
    every digit on these closed loops (fast controller poles against slow aircraft modes)."""
    A, B, C, D = (np.asarray(M) for M in (sys.A, sys.B, sys.C, sys.D))
    eye = np.eye(A.shape[0])
    return max(np.linalg.norm(C @ np.linalg.solve(1j * x * eye - A, B) + D, 2)
               for x in np.logspace(lo, hi, n))


def lqg_norm(G):
    """H2 norm of the LQG controller built by python-control (lqr + lqe) on the same plant."""
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    K, _, _ = control.lqr(A, B2, C1.T @ C1, D12.T @ D12, C1.T @ D12, method="scipy")
    # Kalman filter with correlated noises (process B1 w, measurement D21 w): the dual
    # Riccati equation with its cross term (control.lqe has no cross-covariance here)
    _, _, Lt = control.care(A.T, C2.T, B1 @ B1.T, D21 @ D21.T, B1 @ D21.T, method="scipy")
    K, L = np.asarray(K), np.asarray(Lt).T
    Ak = A - B2 @ K - L @ (C2 - D22 @ K)
    Kss = control.ss(Ak, L, -K, np.zeros((K.shape[0], L.shape[1])),
                     inputs=list(G.measurements), outputs=list(G.controls),
                     states=[f"k{i}" for i in range(A.shape[0])], name="lqg")
    return h2_norm(_performance_loop(G, Kss))


@pytest.fixture(scope="module")
def P(model):
    return generalized_plant(model)


@pytest.fixture(scope="module")
def h2(P):
    return h2_design(P)


@pytest.fixture(scope="module")
def hinf(P):
    return hinf_design(P)


# -- norms -------------------------------------------------------------------


def test_norms_closed_forms():
    a = 3.0
    assert h2_norm(control.ss(-a, 1.0, 1.0, 0.0)) == pytest.approx(1 / math.sqrt(2 * a), rel=1e-12)
    for zeta in (0.05, 0.2, 0.5):
        g = control.ss(control.tf([100.0], [1.0, 20 * zeta, 100.0]))
        peak, w = hinf_norm(g, return_frequency=True)
        assert peak == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta ** 2)), rel=1e-6)
        assert w == pytest.approx(10 * math.sqrt(1 - 2 * zeta ** 2), rel=1e-3)
    assert hinf_norm(control.ss(control.tf([1.0, 0.0], [1.0, 1.0]))) == pytest.approx(1.0, rel=1e-6)
    with pytest.raises(ValueError, match="unstable"):
        hinf_norm(control.ss(1.0, 1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="D is not zero"):
        h2_norm(control.ss(-1.0, 1.0, 1.0, 1.0))


# -- generalized plant ---------------------------------------------------------


def test_generalized_plant_names_and_structure(model, P):
    plant = active_plant(model)
    s = P.system
    assert s.input_labels == ["w_runway"] + [f"n_{y}" for y in plant.sensors] + ["u_n", "u_l", "u_r"]
    assert s.output_labels[-P.nmeas:] == list(plant.sensors)
    assert P.performance == ("z_seat", "z_stroke_n", "z_stroke_l", "z_stroke_r",
                             "z_tyre_n", "z_tyre_l", "z_tyre_r", "z_u_n", "z_u_l", "z_u_r")
    assert s.state_labels[:22] == plant.system.state_labels       # state names kept
    assert "runway" in s.state_labels and "seat_wk0" in s.state_labels
    A, B1, B2, C1, C2, D11, D12, D21, D22 = P.partition()
    assert not D11.any()
    # the plant part is the active plant itself
    np.testing.assert_array_equal(A[:22, :22], plant.system.A)
    np.testing.assert_array_equal(D22, plant.measurement.D)
    # force weight: z_u = u / 10 kN
    np.testing.assert_allclose(D12[-3:], np.eye(3) * DEFAULT_PERFORMANCE["force"])
    assert np.linalg.eigvals(A).real.max() < 0


def test_passive_h2_norm_is_the_seat_a_w_of_the_spectral_integral(model):
    """||w -> z_seat||_2 with u = 0 is the Wk-weighted seat r.m.s. (exact delay: another method)."""
    P = generalized_plant(model, {"seat": 1.0, "force": 1e-4})
    a_w = h2_norm(P.system[["z_seat"], ["w_runway"]])
    exact = random_runway_rms(model, "C", 10.0).a_w
    assert a_w == pytest.approx(exact, rel=0.02)
    # the weight scales the norm; a rougher class scales it by sqrt(Gd)
    P2 = generalized_plant(model, {"seat": 2.0, "force": 1e-4}, roughness_class="D")
    assert h2_norm(P2.system[["z_seat"], ["w_runway"]]) == pytest.approx(2 * 2 * a_w, rel=1e-9)


def test_uniform_rise_compresses_nothing(P):
    """At DC the runway lifts every tyre equally: no stroke, no tyre deflection."""
    S = P.system
    outs = [z for z in P.performance if z.startswith(("z_stroke", "z_tyre"))]
    sub = S[outs, ["w_runway"]]
    dc = -np.asarray(sub.C) @ np.linalg.solve(np.asarray(sub.A), np.asarray(sub.B))
    ref = np.abs(S[["z_tyre_n"], ["w_runway"]](1j * 10.0))
    assert np.abs(dc).max() < 1e-8 * ref.max()


def test_performance_by_name_and_errors(model):
    P = generalized_plant(model, ["head", "theta_ddot", "force"])
    assert P.performance == ("z_head", "z_theta_ddot", "z_u_n", "z_u_l", "z_u_r")
    with pytest.raises(ValueError, match="unknown signal 'pilot_comfort'.*seat"):
        generalized_plant(model, {"pilot_comfort": 1.0})
    with pytest.raises(ValueError, match=r"weights\['stroke'\].*>= 0"):
        generalized_plant(model, {"stroke": -1.0, "force": 1e-4})
    with pytest.raises(ValueError, match="pade_order"):
        generalized_plant(model, pade_order=0)
    with pytest.raises(ValueError, match="speed"):
        generalized_plant(model, speed=0.0)
    with pytest.raises(ValueError, match="'seat'.*'aircraft'"):
        generalized_plant(paper_model("aircraft"), {"seat": 1.0})


# -- rank conditions -----------------------------------------------------------


def test_rank_conditions_are_named(model):
    P = generalized_plant(model, {"seat": 1.0, "stroke": 20.0})        # no force weight
    with pytest.raises(RankConditionError, match="D12.*u_n, u_l, u_r.*force"):
        h2_design(P)
    with pytest.raises(RankConditionError, match="D12"):
        hinf_design(P)
    S = first_order_plant()
    noiseless = control.ss(S.A, S.B, S.C, [[0, 0, 0], [0, 0, 1.0], [0, 0, 0]])
    with pytest.raises(RankConditionError, match="D21"):
        hinf_design(noiseless, nmeas=1, ncon=1)
    d11 = control.ss(S.A, S.B, S.C, [[0.5, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    with pytest.raises(RankConditionError, match="D11"):
        h2_design(d11, nmeas=1, ncon=1)
    # an undamped oscillator that z does not see: A3 fails at w = 2 rad/s
    A = np.array([[0.0, 1.0], [-4.0, 0.0]])
    osc = control.ss(A, [[1.0, 0, 0], [0, 0, 1.0]], [[0, 0], [0, 0], [1.0, 0]],
                     [[0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])
    with pytest.raises(RankConditionError, match=r"\[A - jwI, B2; C1, D12\].*w = 2 rad/s"):
        hinf_design(osc, nmeas=1, ncon=1)
    with pytest.raises(ValueError, match="nmeas"):
        h2_design(S, nmeas=3, ncon=1)


# -- textbook cases ------------------------------------------------------------


def test_first_order_closed_forms():
    """X = Y = 1/(1 + sqrt(2 - gamma^-2)); rho(XY) < gamma^2 binds: gamma_opt = sqrt(3) - 1.

    H2: X = Y = sqrt(2) - 1, ||T||_2^2 = X + X^3.
    """
    S = first_order_plant()
    d = hinf_design(S, nmeas=1, ncon=1, tol=1e-7)
    g_opt = math.sqrt(3) - 1
    lo, hi = d.gamma_bounds
    assert lo <= g_opt <= hi and hi / lo - 1 <= 1e-7
    assert d.hinf_norm <= d.gamma * (1 + 1e-6)
    assert grid_peak(d.performance_loop) <= d.gamma * (1 + 1e-6)
    assert d.stable
    x = math.sqrt(2) - 1
    h = h2_design(S, nmeas=1, ncon=1)
    assert h.h2_norm == pytest.approx(math.sqrt(x + x ** 3), rel=1e-9)
    assert h.h2_riccati_norm == pytest.approx(math.sqrt(x + x ** 3), rel=1e-9)


def test_requested_gamma(P, hinf):
    with pytest.raises(GammaNotReachedError, match=r"gamma=0.3 cannot be reached.*optimum is about"):
        hinf_design(P, gamma=0.3)
    d = hinf_design(P, gamma=1.5 * hinf.gamma)
    assert d.stable and hinf.gamma <= d.hinf_norm < 1.5 * hinf.gamma
    with pytest.raises(GammaNotReachedError, match="gamma_max=0.5"):
        hinf_design(P, gamma_max=0.5)


def test_general_d_matrices_quarter_car():
    """Non-normalised D12, D21 and D22 != 0: the loop shift and scalings."""
    S = quarter_car()
    d = hinf_design(S, nmeas=2, ncon=1)
    assert d.stable
    peak = grid_peak(d.performance_loop, -2, 4)
    assert peak <= d.gamma * (1 + 1e-6) and peak >= 0.99 * d.gamma
    h = h2_design(S, nmeas=2, ncon=1)
    assert h.h2_norm == pytest.approx(h.h2_riccati_norm, rel=1e-7)
    G = h.generalized_plant
    assert h.h2_norm == pytest.approx(lqg_norm(G), rel=1e-6)
    assert h.h2_norm <= d.h2_norm and d.hinf_norm <= h.hinf_norm


# -- the active gear -----------------------------------------------------------


def test_h2_design_is_the_lqg_optimum(P, h2):
    assert h2.stable and h2.design.stable
    assert h2.h2_norm == pytest.approx(h2.h2_riccati_norm, rel=1e-5)   # Lyapunov vs Riccati
    assert h2.h2_norm == pytest.approx(lqg_norm(P), rel=1e-5)         # python-control LQG
    # optimality: any other stabilising controller does worse
    K = h2.controller
    for f in (0.8, 1.25):
        other = control.ss(K.A, K.B, f * np.asarray(K.C), K.D, inputs=K.input_labels,
                           outputs=K.output_labels, states=K.state_labels, name="other")
        cl = _performance_loop(P, other)
        if np.linalg.eigvals(cl.A).real.max() < 0:
            assert h2_norm(cl) > h2.h2_norm


def test_hinf_design_peak_on_a_dense_grid(P, h2, hinf):
    assert hinf.stable and hinf.design.stable
    peak = grid_peak(hinf.performance_loop, -3, 4, 6000)
    assert peak <= hinf.gamma * (1 + 1e-6)
    assert peak >= 0.98 * hinf.gamma
    assert hinf.hinf_norm == pytest.approx(peak, rel=1e-2)
    # the bracket's lower end is no better than what the controller achieves
    assert hinf.hinf_norm >= hinf.gamma_bounds[0] * (1 - 1e-6)
    # each design is best in its own norm
    assert hinf.hinf_norm < h2.hinf_norm and h2.h2_norm < hinf.h2_norm
    lo, hi = hinf.gamma_bounds
    assert hinf.gamma == hi and hi / lo - 1 <= 1e-4


def test_controllers_keep_names(P, hinf, h2):
    for d in (h2, hinf):
        K = d.controller
        assert K.input_labels == list(P.measurements) and K.output_labels == list(P.controls)
        assert K.state_labels == [f"xhat_{x}" for x in P.system.state_labels]
        assert d.design.controller is K and d.design.kind == d.kind


def test_compare_with_robust_designs(model, h2, hinf):
    res = compare(model, [skyhook_design(model), lqr_design(model), lqg_design(model), h2, hinf],
                  [rough_run(model, dt=1e-3)])
    assert list(res.designs) == ["passive", "skyhook", "lqr", "lqg", "h2", "hinf"]
    assert all(d.stable for d in res.designs.values())
    table = res.text("iso8608_C")
    assert "h2" in table and "hinf" in table
    for name in ("h2", "hinf"):
        assert res.reduction("iso8608_C", name) > 0.45                # seat a_w down > 45 %
        # at a realistic stroke and force: less stroke than LQG, about its force
        assert res.value("iso8608_C", name, "stroke_peak") < res.value("iso8608_C", "lqg", "stroke_peak")
        assert res.value("iso8608_C", name, "force_rms") < 1.1 * res.value("iso8608_C", "lqg", "force_rms")


# -- slycot cross-checks -------------------------------------------------------


def test_gamma_matches_hinfsyn_on_the_textbook_case():
    pytest.importorskip("slycot")
    _, _, gam, _ = control.hinfsyn(first_order_plant(), 1, 1)
    d = hinf_design(first_order_plant(), nmeas=1, ncon=1)
    assert d.gamma == pytest.approx(gam, rel=0.01)


def _lft(G, Ak, Bk, Ck, Dk):
    """w -> z of the plant G with u = K y, K = (Ak, Bk, Ck, Dk) (D22 != 0 allowed)."""
    A, B1, B2, C1, C2, D11, D12, D21, D22 = G.partition()
    M = np.linalg.inv(np.eye(Dk.shape[0]) - Dk @ D22)
    Acl = np.block([[A + B2 @ M @ Dk @ C2, B2 @ M @ Ck],
                    [Bk @ (C2 + D22 @ M @ Dk @ C2), Ak + Bk @ D22 @ M @ Ck]])
    Bcl = np.vstack([B1 + B2 @ M @ Dk @ D21, Bk @ (D21 + D22 @ M @ Dk @ D21)])
    Ccl = np.hstack([C1 + D12 @ M @ Dk @ C2, D12 @ M @ Ck])
    return control.ss(Acl, Bcl, Ccl, D11 + D12 @ M @ Dk @ D21)


def test_no_slicot_controller_beats_our_optimum_on_the_quarter_car():
    """SLICOT's fixed-gamma synthesis (sb10fd) reaches 1.01 gamma, and nothing below gamma_opt.

    ``control.hinfsyn`` (sb10ad, a bisection on closed-loop stability from
    gamma = 1e100) reports 0.28 here, which its own controller does not reach (its
    closed loop peaks at 1.6); it does not finish at all on the active-gear plant.
    So the check is on what SLICOT's controllers achieve.
    """
    slycot = pytest.importorskip("slycot")
    S = quarter_car()
    d = hinf_design(S, nmeas=2, ncon=1)
    G = d.generalized_plant
    lo = d.gamma_bounds[0]
    for factor in (1.01, 0.99):
        g = factor * d.gamma
        Ak, Bk, Ck, Dk = slycot.sb10fd(5, 4, 5, 1, 2, g, S.A, S.B, S.C, S.D)[:4]
        cl = _lft(G, Ak, Bk, Ck, Dk)
        assert np.linalg.eigvals(cl.A).real.max() < 0
        norm = hinf_norm(cl)
        assert norm >= lo * (1 - 1e-6)          # nothing beats the optimum
        if factor > 1:
            assert norm < g                     # and SLICOT agrees 1 % above it
    K, _, _, _ = control.hinfsyn(S, 2, 1)
    assert hinf_norm(_lft(G, *(np.asarray(M) for M in (K.A, K.B, K.C, K.D)))) >= lo
