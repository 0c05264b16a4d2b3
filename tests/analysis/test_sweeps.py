"""Batched sweeps, mode tracking and pilot populations (aircraft_ss.analysis.sweeps)."""

import itertools
import json

import control
import numpy as np
import pytest
import scipy.linalg

from aircraft_ss import ModelError, paper_model, parse_description
from aircraft_ss.algorithms.eigen import mac_matrix
from aircraft_ss.analysis.population import occupant_chain, pilot_population, seat_base_transmissibility
from aircraft_ss.analysis.sweeps import batched_eigh, sweep, track_modes

# Two bodies on springs to the ground, joined by a coupling spring: with
# k_c -> 0 they are two independent oscillators whose frequencies can cross.
TWO = """
[model]
name = "two"
[bodies.a]
mass = "1 kg"
[bodies.b]
mass = "2 kg"
[links.a_ground]
top = "a"
bottom = "ground:r"
k = "100 N/m"
c = "{c_a} N*s/m"
symbols = {{ k = "k_a" }}
[links.b_ground]
top = "b"
bottom = "ground:r"
k = "{k_b} N/m"
c = "{c_b} N*s/m"
[links.coupling]
top = "a"
bottom = "b"
k = "{k_c} N/m"
c = "{c_c} N*s/m"
symbols = {{ k = "k_c" }}
"""


def two(k_b=400.0, k_c=1e-9, beta=0.0):
    """The two-body description; damping proportional to stiffness (C = beta K) if beta > 0."""
    return parse_description(TWO.format(k_b=k_b, k_c=k_c, c_a=beta * 100, c_b=beta * k_b,
                                        c_c=beta * k_c))


@pytest.fixture(scope="module")
def design():
    """Six variants of the full model with stiffness, mass and two lengths changed together."""
    rng = np.random.default_rng(7)
    return {"k_fs": rng.uniform(15e3, 60e3, 6), "m_h": rng.uniform(3, 6, 6),
            "points.seat_mount.forward": rng.uniform(5, 9, 6), "l_t": rng.uniform(1.5, 2.5, 6),
            "links.nose_gear.c": rng.uniform(1e5, 2e5, 6)}


# -- agreement with one-at-a-time modal analysis ------------------------------


def test_sweep_equals_one_model_at_a_time(model, design):
    r = sweep(model, design, modes=True, track=False)
    assert r.frequencies_hz.shape == (6, 11) and r.shapes.shape == (6, 11, 11)
    for k in range(6):
        one = paper_model(**{name: v[k] for name, v in design.items()}).modes()
        np.testing.assert_allclose(r.omega[k], one.omega, rtol=1e-10)
        scale = np.abs(one.shapes).max(axis=0)
        # same sign convention, except where two DOFs tie for the largest energy
        # share (the antisymmetric tyre mode): compare those up to sign
        signs = np.sign(np.sum(r.shapes[k] * (model.M @ one.shapes), axis=0))
        energy = np.sort(one.energy_fractions, axis=0)
        tie = np.isclose(energy[-1], energy[-2], rtol=1e-9)
        assert (signs[~tie] == 1).all()
        np.testing.assert_allclose(r.shapes[k] * signs / scale, one.shapes / scale, atol=1e-8)


def test_tracked_sweep_has_the_same_frequencies_reordered(model, design):
    tracked = sweep(model, design)
    plain = sweep(model, design, track=False)
    np.testing.assert_allclose(np.sort(tracked.omega, axis=1), plain.omega, rtol=1e-12)
    np.testing.assert_allclose(np.sort(tracked.damping_ratios, axis=1),
                               np.sort(plain.damping_ratios, axis=1), rtol=1e-10)


def test_sweep_of_a_variant_and_of_a_description():
    pilot = paper_model("pilot")
    k = np.linspace(20e3, 40e3, 3)
    r = sweep(pilot, {"k_fs": k}, damping_method=None)
    r2 = sweep(pilot.description, {"k_fs": k}, damping_method=False)
    np.testing.assert_array_equal(r.omega, r2.omega)
    assert r.dofs == pilot.dofs and r.damping_ratios is None and r.shapes is None
    np.testing.assert_allclose(r.omega[1], paper_model("pilot", k_fs=30e3).modes().omega, rtol=1e-10)


def test_scalar_is_used_for_every_variant(model):
    r = sweep(model, {"k_fs": [20e3, 30e3], "m_h": 5.0}, track=False)
    np.testing.assert_array_equal(r.params["m_h"], [5.0, 5.0])
    np.testing.assert_allclose(r.omega[1], paper_model(k_fs=30e3, m_h=5.0).modes().omega, rtol=1e-10)


# -- the batched solver, including non-diagonal mass matrices ------------------


def random_spd(rng, N, n, scale=1.0):
    A = rng.standard_normal((N, n, n))
    return scale * (A @ A.transpose(0, 2, 1) + n * np.eye(n))


def test_batched_eigh_non_diagonal_mass_matches_scipy():
    rng = np.random.default_rng(3)
    N, n = 20, 6
    M, K = random_spd(rng, N, n), random_spd(rng, N, n, 1e3)
    assert np.abs(M - np.diagonal(M, axis1=1, axis2=2)[:, :, None] * np.eye(n)).max() > 0.1
    w2, S = batched_eigh(K, M)
    for k in range(N):
        ref_w2, ref_S = scipy.linalg.eigh(K[k], M[k])
        np.testing.assert_allclose(w2[k], ref_w2, rtol=1e-11)
        np.testing.assert_allclose(S[k].T @ M[k] @ S[k], np.eye(n), atol=1e-11)
        np.testing.assert_allclose(S[k].T @ K[k] @ S[k], np.diag(ref_w2), atol=1e-9 * ref_w2[-1])
        signs = np.sign(np.sum(S[k] * ref_S, axis=0))
        np.testing.assert_allclose(S[k], ref_S * signs, atol=1e-10)
    w2_only, none = batched_eigh(K, M, vectors=False)
    assert none is None
    np.testing.assert_allclose(w2_only, w2, rtol=1e-11)


def test_batched_eigh_diagonal_and_general_paths_agree():
    rng = np.random.default_rng(4)
    K = random_spd(rng, 5, 4)
    Md = np.eye(4) * rng.uniform(1, 5, (5, 1, 4))
    w2d, Sd = batched_eigh(K, Md)  # diagonal route
    eps = np.zeros((4, 4))
    eps[0, 1] = eps[1, 0] = 1e-300  # non-zero off-diagonal: general (Cholesky) route
    w2g, Sg = batched_eigh(K, Md + eps)
    np.testing.assert_allclose(w2d, w2g, rtol=1e-12)
    np.testing.assert_allclose(Sd, Sg, atol=1e-12)


def test_batched_eigh_sign_convention_and_single_pair():
    w2, S = batched_eigh(np.array([[2.0, -1], [-1, 2]]), np.eye(2))
    assert w2.shape == (1, 2)
    energy = S[0] * S[0]
    lead = np.argmax(energy, axis=0)
    assert (S[0][lead, [0, 1]] > 0).all()


def test_batched_eigh_errors():
    with pytest.raises(ValueError, match="square matrices"):
        batched_eigh(np.zeros((2, 3, 4)), np.eye(3))
    with pytest.raises(ValueError, match=r"M\[1\] is not positive definite"):
        batched_eigh(np.stack([np.eye(2)] * 2), np.array([np.eye(2), np.diag([1.0, -1.0])]))
    with pytest.raises(ValueError, match="Cholesky"):
        batched_eigh(np.eye(2), np.array([[1.0, 2.0], [2.0, 1.0]]))


# -- MAC and tracking ---------------------------------------------------------


def test_mac_of_modes_of_one_system_is_identity(model):
    S = model.modes().shapes
    np.testing.assert_allclose(mac_matrix(S, S, model.M), np.eye(11), atol=1e-10)
    # scale invariant, and not unity without the mass weight for M != I
    np.testing.assert_allclose(np.diag(mac_matrix(S, -3.0 * S, model.M)), 1.0, rtol=1e-12)
    assert mac_matrix(S, S).max(initial=0, where=~np.eye(11, dtype=bool)) > 1e-3


def test_tracking_through_a_crossing_of_two_oscillators():
    # k_a from 100 to 1600 N/m: omega_a^2 = k_a / 1 kg crosses omega_b^2 = 400 / 2 = 200
    k_a = np.linspace(100, 1600, 31) + 0.37  # never exactly at the crossing
    r = sweep(two(), {"k_a": k_a}, modes=True)
    plain = sweep(two(), {"k_a": k_a}, modes=True, track=False)
    # the sorted order swaps: column 0 is body a below the crossing, body b above it
    assert np.abs(plain.shapes[0, 0, 0]) > 0.99 and np.abs(plain.shapes[-1, 0, 1]) > 0.99
    # the tracked column 0 is body a all along (identity checked by the shape)
    np.testing.assert_allclose(np.abs(r.shapes[:, 0, 0]), 1.0, atol=1e-6)
    np.testing.assert_allclose(r.omega[:, 0], np.sqrt(k_a), rtol=1e-6)
    np.testing.assert_allclose(r.omega[:, 1], np.sqrt(200.0), rtol=1e-6)
    assert r.mac[1:].min() > 0.999


def test_tracking_through_a_veering_follows_the_branches():
    # with a coupling spring the two frequencies veer instead of crossing:
    # the branches stay apart by the closed-form gap, and tracking keeps them
    # in order (no spurious swap) while the shapes rotate through the veering
    k_c = 50.0
    k_a = np.linspace(100, 1600, 301) + 0.37
    r = sweep(two(k_c=k_c), {"k_a": k_a}, modes=True)
    # closed form: det(K - w2 M) = 0 with M = diag(1, 2)
    a11, a22, a12 = k_a + k_c, 400.0 + k_c, -k_c
    tr, det = a11 / 1.0 + a22 / 2.0, (a11 * a22 - a12 ** 2) / 2.0
    disc = np.sqrt(tr ** 2 - 4 * det)
    np.testing.assert_allclose(r.omega[:, 0] ** 2, (tr - disc) / 2, rtol=1e-9)
    np.testing.assert_allclose(r.omega[:, 1] ** 2, (tr + disc) / 2, rtol=1e-9)
    assert (r.omega[:, 1] - r.omega[:, 0]).min() > 0.5          # the veering gap (rad/s)
    assert r.mac[1:].min() > 0.9
    # body a dominates the lower branch before the veering and the upper one after it
    assert abs(r.shapes[0, 0, 0]) > abs(r.shapes[0, 1, 0])
    assert abs(r.shapes[-1, 0, 0]) < abs(r.shapes[-1, 1, 0])


def test_roll_mode_keeps_its_identity_through_three_crossings(model):
    # the roll mode (antisymmetric, decoupled from bounce, pelvis and pitch by
    # symmetry) sweeps from 3.5 Hz to 0.4 Hz as the roll inertia grows
    I_x = np.geomspace(3e3, 2e5, 120)
    r = sweep(model, {"I_x": I_x}, modes=True)
    plain = sweep(model, {"I_x": I_x}, modes=True, track=False)
    phi = model.index("phi")

    def roll_column(res):
        share = res.shapes[:, phi, :] ** 2 * I_x[:, None]  # kinetic-energy share of phi
        return np.argmax(share, axis=1)

    assert len(set(roll_column(plain))) == 4  # untracked: the roll mode is in 4 columns
    assert set(roll_column(r)) == {roll_column(r)[0]}  # tracked: one column
    col = roll_column(r)[0]
    assert r.frequencies_hz[0, col] > 3.4 and r.frequencies_hz[-1, col] < 0.5
    # the other tracked columns change little: they do not see the roll inertia
    others = [i for i in range(4) if i != col]
    np.testing.assert_allclose(r.frequencies_hz[-1, others], r.frequencies_hz[0, others], rtol=1e-9)


def test_track_modes_recovers_shuffled_columns():
    rng = np.random.default_rng(5)
    Q = np.linalg.qr(rng.standard_normal((6, 6)))[0]
    perms = [rng.permutation(6) for _ in range(40)]
    shapes = np.array([Q[:, p] for p in perms])
    order, mac = track_modes(shapes)
    for k in range(len(perms)):
        # tracked mode i is the column of Q that variant 0 had in column i
        np.testing.assert_allclose(shapes[k][:, order[k]], Q[:, perms[0]], atol=1e-14)
    np.testing.assert_allclose(mac, 1.0, atol=1e-12)


def test_track_modes_step_assignment_maximises_total_mac():
    # random non-orthogonal shapes: row-wise maxima often collide, so the
    # Hungarian fallback is exercised; each step must be the best permutation
    rng = np.random.default_rng(6)
    shapes = rng.standard_normal((60, 4, 4))
    order, _ = track_modes(shapes)
    mac = mac_matrix(shapes[:-1], shapes[1:])
    rows = np.arange(4)
    collisions = 0
    for k in range(59):
        step = np.empty(4, int)
        step[order[k]] = order[k + 1]  # sorted column at k -> sorted column at k+1
        best = max(mac[k][rows, list(p)].sum() for p in itertools.permutations(range(4)))
        assert mac[k][rows, step].sum() == pytest.approx(best, rel=1e-12)
        collisions += len(set(np.argmax(mac[k], axis=1))) < 4
    assert collisions > 5


def test_track_modes_errors():
    with pytest.raises(ValueError, match="shape"):
        track_modes(np.eye(3))
    with pytest.raises(ValueError, match="empty"):
        track_modes(np.zeros((0, 3, 3)))


# -- damping ratios --------------------------------------------------------------


@pytest.mark.parametrize("beta", [0.01, 0.2])  # 0.2: one mode overdamped (real poles)
def test_damping_ratios_for_proportional_damping(beta):
    desc = two(k_c=50.0, beta=beta)
    k_a = np.linspace(80.0, 300.0, 7)
    params = {"k_a": k_a, "links.a_ground.c": beta * k_a}  # keep C = beta K
    modal = sweep(desc, params, damping_method=True)
    exact = sweep(desc, params, damping_method="exact")
    closed = beta * modal.omega / 2  # C = beta K: zeta_i = beta omega_i / 2
    np.testing.assert_allclose(modal.damping_ratios, closed, rtol=1e-10)
    np.testing.assert_allclose(exact.damping_ratios, closed, rtol=1e-8)
    assert exact.damping_method == "exact" and modal.damping_method == "modal"
    with pytest.raises(TypeError, match="damping"):        # the name of 0.1, removed in 0.2
        sweep(desc, params, damping="exact")
    if beta > 0.1:
        assert (exact.poles.imag == 0).any() and (closed > 1).any()


def test_exact_poles_are_the_poles_of_the_plant(model):
    r = sweep(model, {"k_fs": [31e3, 45e3]}, damping_method="exact")
    for k, value in enumerate([31e3, 45e3]):
        plant = model.with_values(k_fs=value).to_statespace()
        ref = np.sort_complex(np.linalg.eigvals(plant.A))
        ours = np.sort_complex(r.poles[k].ravel())
        np.testing.assert_allclose(ours, ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max())
        # each mode's pair is conjugate or real
        a, b = r.poles[k, :, 0], r.poles[k, :, 1]
        assert np.all((a.imag == 0) & (b.imag == 0) | np.isclose(a, b.conj()))
    assert (r.damping_ratios > 1).any()  # the paper model has overdamped modes


# -- bad input ---------------------------------------------------------------


def test_unknown_parameter_lists_the_known(model):
    with pytest.raises(ModelError, match=r"unknown parameter 'k_xx'.*k_fs"):
        sweep(model, {"k_xx": [1.0, 2.0]})


def test_parameter_of_another_variant_is_unknown():
    with pytest.raises(ModelError, match="'m_f'"):
        sweep(paper_model("pilot"), {"m_f": [2e4]})


def test_arrays_of_different_lengths(model):
    with pytest.raises(ValueError, match=r"same length.*k_fs: 3.*m_h: 2"):
        sweep(model, {"k_fs": [1e4, 2e4, 3e4], "m_h": [4.0, 5.0]})


@pytest.mark.parametrize("params", [{}, {"k_fs": []}])
def test_empty_sweep(model, params):
    with pytest.raises(ValueError, match="empty"):
        sweep(model, params)


@pytest.mark.parametrize("value, need", [(-1.0, "positive"), (0.0, "positive"),
                                         (np.nan, "finite"), (np.inf, "finite")])
def test_invalid_value_reported_by_variant_index(model, value, need):
    k = np.full(5, 31e3)
    k[3] = value
    with pytest.raises(ModelError, match=rf"variant 3: k_fs \(links.seat_suspension.k\).*{need}"):
        sweep(model, {"k_fs": k})


def test_negative_damping_rejected_but_zero_accepted(model):
    with pytest.raises(ModelError, match=r"variant 1: c_fs .*not negative"):
        sweep(model, {"c_fs": [0.0, -1.0]})
    r = sweep(model, {"c_fs": [0.0, 830.0]}, track=False)
    assert np.isfinite(r.damping_ratios).all()


def test_unresolvable_stiffness_reported_by_variant_index(model):
    # k_fs = 1e-12 N/m is not a free body (the seat spring is there) but its
    # omega^2 ~ 1e-14 is below the rounding of the fastest mode's 5e4
    with pytest.raises(ModelError, match=r"variant 2 \(k_fs=1e-12\): the slowest mode cannot be resolved"):
        sweep(model, {"k_fs": [31e3, 20e3, 1e-12, 1e-12]})


def test_stiff_but_valid_sweep_is_not_free(model):
    with pytest.warns(RuntimeWarning, match=r"variant 1 \(l_t=1e\+06\): the slowest natural frequency"):
        r = sweep(model, {"l_t": [12.0, 1e6]}, track=False)
    assert np.isfinite(r.frequencies_hz).all() and (r.frequencies_hz > 0).all()


def test_other_bad_arguments(model):
    with pytest.raises(ValueError, match="both set links.seat_suspension.k"):
        sweep(model, {"k_fs": [1e4], "links.seat_suspension.k": [2e4]})
    with pytest.raises(ValueError, match="1-D"):
        sweep(model, {"k_fs": [[1e4, 2e4]]})
    with pytest.raises(ValueError, match="expected numbers"):
        sweep(model, {"k_fs": ["stiff"]})
    with pytest.raises(ValueError, match="mapping"):
        sweep(model, [("k_fs", [1e4])])
    with pytest.raises(ValueError, match="damping_method must be"):
        sweep(model, {"k_fs": [1e4]}, damping_method="rayleigh")
    with pytest.raises(ValueError, match="Model or a Description"):
        sweep(model.K, {"k_fs": [1e4]})


# -- the result object ----------------------------------------------------------


def test_result_str_dict_and_plot(model):
    r = sweep(model, {"k_fs": np.linspace(15e3, 60e3, 8), "m_h": np.linspace(3, 6, 8)}, modes=True)
    text = str(r)
    assert "8 variants" in text and "k_fs (links.seat_suspension.k)" in text
    assert "tracked by MAC" in text and "proportional-damping estimate" in text
    assert len(text.splitlines()) == 1 + 2 + 1 + 11 + 1
    d = json.loads(json.dumps(r.to_dict()))
    assert np.array(d["frequencies_hz"]).shape == (8, 11) and d["params"]["m_h"][-1] == 6.0
    ax = r.plot("m_h", modes=[1, 3]).axes[0, 0]
    assert len(ax.lines) == 2 and "m_h (kg)" == ax.get_xlabel()
    np.testing.assert_allclose(ax.lines[1].get_ydata(), r.frequencies_hz[:, 2])
    with pytest.raises(ValueError, match="was not swept"):
        r.plot("k_tn")
    with pytest.raises(ValueError, match="out of range"):
        r.plot(modes=[12])
    assert set(r.timings) == {"assemble", "solve", "damping", "track"}


# -- transmissibility and pilot populations -------------------------------------------


def test_occupant_of_the_paper_model():
    seat, carried, links = occupant_chain(paper_model())
    assert seat == "y_s" and carried == ("y_p", "y_l", "y_u", "y_h")
    assert links[0] == "seat_suspension" and links[-1] == "neck" and len(links) == 6
    assert occupant_chain(paper_model("pilot"))[:2] == (seat, carried)
    with pytest.raises(ModelError, match="no occupant"):
        occupant_chain(paper_model("aircraft"))


def test_transmissibility_matches_python_control():
    pilot = paper_model("pilot")
    omega = 2 * np.pi * np.geomspace(0.3, 60, 50)
    H = seat_base_transmissibility(pilot, omega)
    assert H.output_labels == ["y_h_ddot"] and H.input_labels == ["y_s_ddot"]
    assert H.frdata.shape == (1, 1, omega.size)
    plant = pilot.to_statespace()
    resp = control.frequency_response(plant[["y_h", "y_s"], "floor"], omega)
    ratio = resp.frdata[0, 0] / resp.frdata[1, 0]
    np.testing.assert_allclose(H.frdata[0, 0], ratio, rtol=1e-8)
    # the same from the full model (the seat as prescribed base cuts the aircraft off)
    np.testing.assert_allclose(seat_base_transmissibility(paper_model(), omega).frdata, H.frdata, rtol=1e-12)
    # and the ratio of the full plant's runway responses (aircraft_ss.seat_to_head)
    from aircraft_ss import seat_to_head

    np.testing.assert_allclose(seat_to_head(paper_model(), omega).response.complex.ravel(),
                               H.frdata[0, 0], rtol=1e-8)
    np.testing.assert_allclose(np.abs(seat_base_transmissibility(pilot, [0.0]).frdata), 1.0, rtol=1e-12)
    pelvis = seat_base_transmissibility(pilot, omega, response="y_p")
    assert pelvis.output_labels == ["y_p_ddot"]
    with pytest.raises(ValueError, match="not carried by the seat"):
        seat_base_transmissibility(pilot, omega, response="y_s")
    with pytest.raises(ValueError, match="omega"):
        seat_base_transmissibility(pilot, [-1.0])


@pytest.fixture(scope="module")
def population():
    return pilot_population(paper_model(), 2000, seed=11)


def test_population_samples_have_the_requested_spread(population):
    pop = population
    assert list(pop.samples) == ["m_s", "m_p", "m_l", "m_u", "m_h",
                                 "k_fs", "k_sp", "k_pl", "k_pu", "k_lu", "k_uh"]
    model = paper_model()
    for name, values in pop.samples.items():
        nominal = model.description.value(name)
        assert values.mean() == pytest.approx(nominal, rel=0.01)
        assert values.std() / values.mean() == pytest.approx(0.1, abs=0.01)
        assert (values > 0).all()
    # independent draws
    assert abs(np.corrcoef(pop.samples["m_h"], pop.samples["k_uh"])[0, 1]) < 0.1
    again = pilot_population(paper_model(), 2000, seed=11)
    np.testing.assert_array_equal(again.peak_gain, pop.peak_gain)


def test_population_frequencies_are_the_sorted_sweep(population):
    r = sweep(paper_model(), population.samples, track=False, damping_method=None)
    np.testing.assert_array_equal(population.frequencies_hz, r.frequencies_hz)
    assert (np.diff(population.frequencies_hz, axis=1) > 0).all()


def test_population_peak_against_a_fine_grid_one_sample_at_a_time(population):
    model = paper_model()
    f = np.linspace(2.0, 8.0, 6001)
    for k in (0, 1, 2):
        one = model.with_values(**{name: v[k] for name, v in population.samples.items()})
        gain = np.abs(seat_base_transmissibility(one, 2 * np.pi * f).frdata[0, 0])
        i = np.argmax(gain)
        assert population.peak_frequency_hz[k] == pytest.approx(f[i], abs=2e-3)
        assert population.peak_gain[k] == pytest.approx(gain[i], rel=1e-5)
    # the peak depends on the carried bodies only, not on seat mass or seat stiffness
    nominal = pilot_population(paper_model(), 1, spread=0.0)
    seat_only = pilot_population(paper_model(), 50, seed=2, params=["m_s", "k_fs"])
    np.testing.assert_allclose(seat_only.peak_gain, nominal.peak_gain[0], rtol=1e-12)


def test_population_str_percentiles_and_plot(population):
    text = str(population)
    assert "2000 samples" in text and "50 %" in text and "y_h/y_s peak gain" in text
    p = population.percentiles()
    assert p["frequencies_hz"].shape == (3, 11)
    assert p["peak_frequency_hz"][0] < p["peak_frequency_hz"][1] < p["peak_frequency_hz"][2]
    axes = population.plot(bins=20).axes.ravel()
    assert len(axes) == 2 and len(axes[0].patches) == 20


def test_population_options_and_errors():
    pilot = paper_model("pilot")
    pop = pilot_population(pilot, 400, seed=3, params={"m_h": 0.2}, distribution="normal")
    assert list(pop.samples) == ["m_h"] and pop.spread == {"m_h": 0.2}
    assert pop.samples["m_h"].std() / 4.17 == pytest.approx(0.2, rel=0.15)
    assert pop.frequencies_hz.shape == (400, 5)
    with pytest.raises(ModelError, match=r"sample \d+: m_h .*positive"):
        pilot_population(pilot, 2000, seed=3, params={"m_h": 0.6}, distribution="normal")
    for bad in (0, -3, 2.5, True):
        with pytest.raises(ValueError, match="positive integer"):
            pilot_population(pilot, bad)
    with pytest.raises(ValueError, match="spread"):
        pilot_population(pilot, 10, spread=-0.1)
    with pytest.raises(ValueError, match="distribution"):
        pilot_population(pilot, 10, distribution="uniform")
    with pytest.raises(ModelError, match="unknown parameter"):
        pilot_population(pilot, 10, params=["m_xx"])
    with pytest.raises(ValueError, match="empty"):
        pilot_population(pilot, 10, params=[])
    with pytest.raises(ValueError, match="string"):
        pilot_population(pilot, 10, params="m_h")
    with pytest.raises(ValueError, match="frequencies_hz"):
        pilot_population(pilot, 10, frequencies_hz=[3.0, 2.0, 1.0])
    with pytest.raises(ModelError, match="no occupant"):
        pilot_population(paper_model("aircraft"), 10)


def test_tall_stack_split_over_threads_equals_one_call():
    from aircraft_ss.algorithms import eigen as eigen_module

    rng = np.random.default_rng(11)
    n_tall = eigen_module._THREADED_STACK + 7
    K = random_spd(rng, n_tall, 5)
    w2, S = batched_eigh(K, np.eye(5))
    w2_one = np.linalg.eigvalsh(K)
    np.testing.assert_array_equal(w2, np.linalg.eigh(K)[0])
    np.testing.assert_allclose(w2, w2_one, rtol=1e-12)
    assert w2.shape == (n_tall, 5) and S.shape == (n_tall, 5, 5)
    np.testing.assert_allclose(np.einsum("nki,nkj->nij", S, S), np.broadcast_to(np.eye(5), S.shape),
                               atol=1e-12)


def test_assembly_with_shared_geometry_equals_row_by_row(model):
    from aircraft_ss.model.assembly import assemble
    from aircraft_ss.model.description import parameter_matrix

    desc = model.description
    rng = np.random.default_rng(5)
    values = parameter_matrix(desc, 4) * rng.uniform(0.8, 1.2, (4, len(desc.parameters)))
    lengths = [j for j, p in enumerate(desc.parameters.values()) if p.dimension == "length"]
    values[:, lengths] = values[0, lengths]       # same geometry: the shared-geometry route
    stacked = assemble(desc, values)
    for i in range(4):
        one = assemble(desc, values[i:i + 1])      # N = 1: the general route
        for name in ("M", "K", "C", "K_r", "C_r", "B_u", "U", "P"):
            a, b = getattr(stacked, name)[i], getattr(one, name)[0]
            np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-13 * np.abs(b).max(), err_msg=name)


def test_every_invalid_variant_is_named(model):
    k = np.full(30, 31e3)
    k[[3, 7, 8]] = -1.0
    with pytest.raises(ModelError, match=r"variant 3: .*also invalid: variants 7, 8\)"):
        sweep(model, {"k_fs": k})
    k[10:25] = np.nan
    with pytest.raises(ModelError, match=r"variants 7, 8, 10, 11, .*, 17, \.\.\. \(17 in all\)"):
        sweep(model, {"k_fs": k})
    with pytest.raises(ModelError, match=r"variant 2 .*also invalid: variants 3\)"):
        sweep(model, {"k_fs": [31e3, 20e3, 1e-12, 1e-12]})
