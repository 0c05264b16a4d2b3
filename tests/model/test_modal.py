"""Modal analysis: textbook cases, invariants, the paper's Fig. 9 text."""

import numpy as np
import pytest

from aircraft_ss import modal_analysis, paper_model


def chain_closed_form(m1, m2, k1, k2):
    a = (k1 + k2) / m1 + k2 / m2
    disc = np.sqrt(a * a - 4 * k1 * k2 / (m1 * m2))
    return np.sqrt([(a - disc) / 2, (a + disc) / 2])


def test_two_dof_non_diagonal_mass_closed_form():
    # ground -k1- m1 -k2- m2 in coordinates (x1, q = x2 - x1): M is not diagonal
    m1, m2, k1, k2 = 3.0, 1.5, 2000.0, 800.0
    M = np.array([[m1 + m2, m2], [m2, m2]])
    K = np.diag([k1, k2])
    r = modal_analysis(M, K, ["x1", "q"])
    np.testing.assert_allclose(r.omega, chain_closed_form(m1, m2, k1, k2), rtol=1e-12)
    S = r.shapes
    np.testing.assert_allclose(S.T @ M @ S, np.eye(2), atol=1e-12)
    np.testing.assert_allclose(S.T @ K @ S, np.diag(r.omega ** 2), rtol=1e-10, atol=1e-9)
    # the same modes in absolute coordinates (x1, x2 = x1 + q) are those of the chain
    T = np.array([[1.0, 0.0], [1.0, 1.0]])
    Ma = np.diag([m1, m2])
    Sa = T @ S
    np.testing.assert_allclose(Sa.T @ Ma @ Sa, np.eye(2), atol=1e-12)
    Ka = np.array([[k1 + k2, -k2], [-k2, k2]])
    np.testing.assert_allclose(Ka @ Sa, Ma @ Sa * r.omega ** 2, rtol=1e-10, atol=1e-8)


def test_single_oscillator():
    r = modal_analysis([[2.0]], [[8.0]], ["x"])
    assert r.omega[0] == pytest.approx(2.0)
    assert r.shapes[0, 0] == pytest.approx(1 / np.sqrt(2))


@pytest.mark.parametrize("variant", ["full", "vertical", "aircraft", "pilot"])
def test_mass_normalisation(variant):
    m = paper_model(variant)
    r = m.modes()
    S = r.shapes
    np.testing.assert_allclose(S.T @ m.M @ S, np.eye(m.n), atol=1e-10)
    D = S.T @ m.K @ S
    np.testing.assert_allclose(D, np.diag(r.omega ** 2), atol=1e-8 * r.omega.max() ** 2)
    np.testing.assert_allclose(r.energy_fractions.sum(axis=0), 1.0, rtol=1e-12)
    assert np.all(np.diff(r.omega) > 0)
    np.testing.assert_allclose(r.frequencies_hz, r.omega / (2 * np.pi))


def test_modes_satisfy_eigen_equation(model):
    r = model.modes()
    res = model.K @ r.shapes - model.M @ r.shapes * r.omega ** 2
    assert np.abs(res).max() < 1e-8 * np.abs(model.K).max()


def test_fig9_text_matches_full_model_on_vertical_dofs():
    """Mode 1: main tyres in opposition, rest still; modes 2-3: all nine in phase.

    In mode 3 the main tyres move at well under 1 % of the peak amplitude, against
    the rest: still, at the scale of a figure. Every DOF that moves visibly
    (above 1 % of the peak) moves in phase.
    """
    full = paper_model().modes()
    vertical = [d for d in full.dofs if d not in ("theta", "phi")]
    rel = full.normalized_shapes(vertical)
    i = {d: k for k, d in enumerate(vertical)}
    m1 = rel[:, 0]
    assert m1[i["y_tl"]] == pytest.approx(-m1[i["y_tr"]], rel=1e-6)
    assert abs(m1[i["y_tl"]]) == pytest.approx(1.0)
    others = [i[d] for d in vertical if d not in ("y_tl", "y_tr")]
    assert np.abs(m1[others]).max() < 1e-6
    assert np.all(rel[:, 1] > 0)
    visible = np.abs(rel[:, 2]) > 0.01
    assert visible.sum() >= 6 and np.all(rel[visible, 2] > 0)
    assert full.dominant[0] == "phi"


def test_fig9_text_does_not_describe_the_9dof_model():
    vert = paper_model("vertical").modes()
    rel = vert.normalized_shapes()
    i = vert.dofs.index
    # its first mode moves the fuselage and both main tyres in phase
    assert rel[i("y_tl"), 0] == pytest.approx(rel[i("y_tr"), 0])
    assert abs(rel[i("y_f"), 0]) > 0.1


def test_table_and_str(model, table2):
    r = model.modes()
    rows = r.table(table2)
    assert [row["mode"] for row in rows] == list(range(1, 12))
    assert all(abs(row["difference_hz"]) < 0.01 for row in rows)
    text = str(r)
    assert "phi" in text and "Hz" in text


def test_plot_and_bad_arguments(model):
    r = model.modes()
    ax = r.plot(dofs=["y_tn", "y_f", "y_h"]).axes[0, 0]
    assert len(ax.patches) == 9
    with pytest.raises(ValueError, match="mode 12 out of range"):
        r.plot(modes=[12])
    with pytest.raises(ValueError, match="unknown DOF 'y_x'"):
        r.normalized_shapes(["y_x"])


def test_rejects_bad_matrices():
    with pytest.raises(ValueError, match="must be 2x2"):
        modal_analysis(np.eye(3), np.eye(3), ["a", "b"])
    with pytest.raises(ValueError, match="not positive definite"):
        modal_analysis(np.eye(2), [[1, 1], [1, 1]], ["a", "b"])
