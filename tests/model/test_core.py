"""The paper model: Table 2, variants, invariants of the assembled matrices."""

import numpy as np
import pytest

from aircraft_ss import VARIANTS, paper_model
from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.assembly import assemble
from aircraft_ss.model.description import parameter_matrix

PAPER_DOFS = ("y_tn", "y_tl", "y_tr", "y_f", "theta", "phi", "y_s", "y_p", "y_l", "y_u", "y_h")


def test_dof_order_is_eq6(model):
    assert model.dofs == PAPER_DOFS


def test_table2_within_a_hundredth_of_a_hertz(model, table2):
    f = model.modes().frequencies_hz
    assert len(f) == 11
    np.testing.assert_allclose(f, table2, atol=0.01, rtol=0)


def test_values_are_si(model):
    p = model.description.parameters
    assert p["bodies.theta.inertia"].value == pytest.approx(1e5)       # 100e9 kg*mm^2
    assert p["links.nose_tyre.k"].value == pytest.approx(1.59e6)        # 1.59e3 N/mm
    assert p["links.nose_tyre.c"].value == pytest.approx(4066.0)        # 4.066 N*s/mm
    assert p["points.nose_gear_mount.forward"].value == pytest.approx(7.76)


@pytest.mark.parametrize("variant", VARIANTS)
def test_matrices_symmetric_and_positive_definite(variant):
    m = paper_model(variant)
    for name in ("M", "K", "C"):
        A = getattr(m, name)
        np.testing.assert_array_equal(A, A.T, err_msg=name)
    assert np.linalg.eigvalsh(m.M).min() > 0
    assert np.linalg.eigvalsh(m.K).min() > 0
    assert np.linalg.eigvalsh(m.C).min() > 0


def test_rigid_lift_stretches_only_ground_links(model):
    # a rigid vertical lift of everything by 1 m, runway lifted too, stretches nothing
    x = np.array([1.0 if d not in ("theta", "phi") else 0.0 for d in model.dofs])
    r = np.ones(len(model.ground_inputs))
    np.testing.assert_allclose(model.U @ x - model.G @ r, 0.0, atol=1e-15)
    # the force balance of that state: K x = K_r r
    np.testing.assert_allclose(model.K @ x, model.K_r @ r, atol=1e-6)


def test_rigid_pitch_moves_points_by_their_arm(model):
    th = np.zeros(model.n)
    th[model.index("theta")] = 1e-3
    nose = model.point_vector("nose_gear_mount") @ th
    seat = model.point_vector("seat_mount") @ th
    left = model.point_vector("left_gear_mount") @ th
    assert nose == pytest.approx(-7.76e-3) and seat == pytest.approx(-7.0e-3)
    assert left == pytest.approx(1.94e-3)
    ph = np.zeros(model.n)
    ph[model.index("phi")] = 1e-3
    assert model.point_vector("left_gear_mount") @ ph == pytest.approx(1.5e-3)
    assert model.point_vector("right_gear_mount") @ ph == pytest.approx(-1.5e-3)


def test_pitch_stiffness_closed_form(model):
    d = model.description
    k = {s: d.value(s) for s in ("k_ln", "k_ll", "k_lr", "k_fs", "l_n", "l_t", "l_l", "l_r", "l_p")}
    th, ph = model.index("theta"), model.index("phi")
    assert model.K[th, th] == pytest.approx(k["k_ln"] * k["l_n"] ** 2 + (k["k_ll"] + k["k_lr"]) * k["l_t"] ** 2
                                            + k["k_fs"] * k["l_p"] ** 2)
    assert model.K[ph, ph] == pytest.approx(k["k_ll"] * k["l_l"] ** 2 + k["k_lr"] * k["l_r"] ** 2)
    assert model.K[th, ph] == pytest.approx(k["k_ll"] * k["l_l"] * k["l_t"] - k["k_lr"] * k["l_r"] * k["l_t"],
                                            abs=1e-6)


def test_actuator_map_is_equal_and_opposite(model):
    # a gear force acts on the tyre and on the fuselage point with opposite signs
    j = model.actuators.index("u_n")
    b = model.B_u[:, j]
    assert b[model.index("y_tn")] == -1.0
    assert b[model.index("y_f")] == 1.0
    assert b[model.index("theta")] == pytest.approx(-7.76)


@pytest.mark.parametrize("variant, dofs", [
    ("full", PAPER_DOFS),
    ("vertical", tuple(d for d in PAPER_DOFS if d not in ("theta", "phi"))),
    ("aircraft", PAPER_DOFS[:6]),
    ("pilot", PAPER_DOFS[6:]),
])
def test_variant_dofs(variant, dofs):
    assert paper_model(variant).dofs == dofs


def test_vertical_is_full_with_pitch_and_roll_held():
    full, vert = paper_model(), paper_model("vertical")
    keep = [full.index(d) for d in vert.dofs]
    np.testing.assert_array_equal(vert.K, full.K[np.ix_(keep, keep)])
    np.testing.assert_array_equal(vert.M, full.M[np.ix_(keep, keep)])


def test_aircraft_is_full_without_pilot_and_seat_link():
    full, ac = paper_model(), paper_model("aircraft")
    K = full.K[:6, :6].copy()
    # removing the seat link takes its k u u^T off the fuselage block
    u = full.link_vector("seat_suspension")[0][:6]
    K -= full.description.value("k_fs") * np.outer(u, u)
    np.testing.assert_allclose(ac.K, K, rtol=1e-13, atol=1e-6)
    assert ac.actuators == full.actuators


def test_pilot_on_rigid_floor_is_the_pilot_block():
    full, pilot = paper_model(), paper_model("pilot")
    np.testing.assert_array_equal(pilot.K, full.K[6:, 6:])
    assert pilot.ground_inputs == ("floor",)
    assert pilot.actuators == ()


def test_pilot_couples_only_with_the_pitch_mode():
    # 75 kg on a 22 t aircraft: aircraft modes shift by less than 1 %, except the pitch
    # mode (2.83 Hz alone), close to the pilot's own mode on a rigid floor (2.67 Hz):
    # the two repel each other, out of the interval they span when uncoupled.
    ac = paper_model("aircraft").modes()
    pilot = paper_model("pilot").modes().frequencies_hz[0]
    full = paper_model().modes().frequencies_hz
    pitch = ac.frequencies_hz[list(ac.dominant).index("theta")]
    for f in ac.frequencies_hz:
        if f != pitch:
            assert np.min(np.abs(full - f) / f) < 0.01
    lo, hi = sorted([pitch, pilot])
    assert not np.any((full > lo) & (full < hi))
    assert np.sum((full > 0.8 * lo) & (full < 1.2 * hi)) == 2


def test_with_values_rebuilds(model):
    stiff = model.with_values(k_fs=2 * model.description.value("k_fs"))
    assert stiff.modes().frequencies_hz[2] > model.modes().frequencies_hz[2]
    assert model.description.value("k_fs") == 31e3  # the original is unchanged


def test_batched_assembly_equals_single(model):
    desc = model.description
    vals = parameter_matrix(desc, 3)
    vals[1, list(desc.parameters).index("links.seat_suspension.k")] *= 2
    a = assemble(desc, vals)
    # the stacked route sums the links in another order (one matrix product):
    # equal to rounding, entries that cancel exactly in one order (the
    # pitch-roll coupling of the symmetric aircraft) at ~1e-16 of the largest
    scale = np.abs(model.K).max()
    np.testing.assert_allclose(a.K[0], model.K, rtol=1e-14, atol=1e-15 * scale)
    np.testing.assert_allclose(a.K[1], model.with_values(k_fs=62e3).K, rtol=1e-14,
                               atol=1e-15 * scale)
    np.testing.assert_array_equal(a.K[2], a.K[0])


def test_assemble_rejects_bad_shape(model):
    with pytest.raises(ValueError, match=r"values must have shape \(N, "):
        assemble(model.description, np.ones((2, 3)))


# -- reliability: symmetry, free bodies, resolution ---------------------------------------


def test_K_and_C_bitwise_symmetric_for_an_awkward_value():
    # 876471.49 N/m made k (u_i u_j) and k (u_j u_i) round apart (|K - K^T| = 4.7e-10)
    m = paper_model(k_tr=876471.49, k_lr=1.234567891e6, c_tr=1234.5678901)
    assert (m.K == m.K.T).all() and (m.C == m.C.T).all()


@pytest.mark.parametrize("values", [dict(k_uh=1e12), dict(k_uh=1e15), dict(l_t=1e6)])
def test_stiff_but_valid_models_are_not_free(values):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)      # approximate, and said so
        m = paper_model(**values)
    f = m.modes().frequencies_hz
    assert np.isfinite(f).all() and f[0] > 0.5


def test_a_stiff_neck_is_measured_resolved_and_does_not_warn():
    """k_uh = 1e15 spans 1e14 in stiffness: the worst-case bound says 1e-6, but the state-space
    eigenvalues resolve the slowest mode to rounding (measured), so nothing warns."""
    import warnings

    from aircraft_ss.model.conditioning import eigenvalue_resolution, state_space_resolution

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        stiff = paper_model(k_uh=1e15)
    assert state_space_resolution(stiff.M, stiff.K) < 1e-12
    w2 = np.sort(stiff.modes().omega ** 2)[None, :]
    assert eigenvalue_resolution(w2)[0] > 1e-6          # the bound alone would have warned
    # the slowest mode is that of an ordinary neck, as physics says (the neck is not in it)
    assert stiff.modes().frequencies_hz[0] == pytest.approx(paper_model().modes().frequencies_hz[0], rel=1e-3)


def test_an_absurd_mass_is_a_named_error_not_a_free_body():
    with pytest.raises(ModelError, match=r"bodies.y_h.mass = 1e-300.*cannot|too wide.*bodies.y_h.mass"):
        paper_model(m_h=1e-300)


def test_free_motions_finds_the_rigid_body_motion_directly():
    from aircraft_ss.model import free_motions

    # two bodies, one spring between them: the rigid motion is (1, 1)/sqrt(2)
    free, motion = free_motions(np.array([[1.0, -1.0]]))
    assert free[0] and abs(abs(motion[0, 0]) - 2 ** -0.5) < 1e-12
    # grounded: not free, however the stiffness would compare
    assert not free_motions(np.array([[1.0, 0.0], [1.0, -1.0]]))[0][0]
