"""The shipped models and the loader: two routes to one model, changed values, the rigid limit of the beam."""

import warnings
from importlib import resources

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model import Model
from aircraft_ss.model.shipped import (
    flexible_description,
    flexible_model,
    load_model,
    paper_description,
    paper_model,
    paper_results,
    rigid_counterpart,
)
from aircraft_ss.model.variants import VARIANTS


def test_paper_model_is_the_shipped_file_loaded_as_any_other(tmp_path):
    text = resources.files("aircraft_ss").joinpath("data/paper.toml").read_text(encoding="utf-8")
    path = tmp_path / "copy.toml"
    path.write_text(text, encoding="utf-8")
    for variant in ("full", "pilot"):
        a, b = paper_model(variant), load_model(path, variant)
        assert a.dofs == b.dofs
        for name in ("M", "C", "K", "K_r", "C_r", "B_u"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_a_changed_seat_stiffness_changes_k_by_that_link_alone():
    base = paper_model()
    k0 = base.description.value("k_fs")
    stiffer = paper_model(k_fs=2 * k0)
    j = [link.k_parameter for link in base.description.links].index(base.description.resolve("k_fs")[0])
    u = base.U[j]
    np.testing.assert_allclose(stiffer.K - base.K, k0 * np.outer(u, u), rtol=1e-12, atol=1e-6)
    np.testing.assert_array_equal(stiffer.M, base.M)
    np.testing.assert_array_equal(stiffer.C, base.C)
    # the same through a unit string
    np.testing.assert_array_equal(paper_model(k_fs=f"{2 * k0 / 1e3!r} N/mm").K, stiffer.K)


def test_paper_results_are_the_published_table_in_hz():
    table = np.asarray(paper_results()["table2"]["frequencies_hz"])
    assert table.ndim == 1 and table.size == len(paper_model().dofs)
    assert np.all(table > 0) and np.all(table < 100)             # ride dynamics: below 100 Hz


def test_load_model_names_the_file_of_a_bad_description(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text('[model]\nname = "x"\n[bodies.a]\nmass = "-1 kg"\n', encoding="utf-8")
    with pytest.raises(ModelError, match="broken.toml"):
        load_model(path)


def test_flexible_description_keeps_the_asked_occupants_and_names_unknown_ones():
    full = flexible_description()
    pilot = flexible_description(["pilot"])
    assert [o.name for o in pilot.occupants] == ["pilot"]
    kept = set(pilot.dofs)
    dropped = {b for o in full.occupants if o.name != "pilot" for b in o.bodies}
    assert dropped and not kept & dropped and kept == set(full.dofs) - dropped
    with pytest.raises(ModelError, match="no occupant 'cabin'; the model has pilot, front, mid, aft"):
        flexible_description(["cabin"])


def test_rigid_counterpart_has_the_beams_mass_and_pitch_inertia():
    desc = flexible_description(["pilot"])
    rigid = rigid_counterpart(desc)
    beam = desc.beams[0]
    x = np.array([desc.parameters[s].value for s in beam.stations])
    mu = np.array([desc.parameters[m].value for m in beam.mass_per_length])
    body = {b.name: desc.parameters[b.parameter].value for b in desc.bodies}
    m_node = np.array([body[w] for w in beam.w])
    j_node = np.array([body[p] for p in beam.psi])
    # uniform mass per length on each element plus the node masses and inertias, about x = 0:
    # m = sum mu L + sum m_i,  I = sum mu (x1^3 - x0^3) / 3 + sum (m_i x_i^2 + J_i)
    assert m_node.max() > 0
    mass = np.sum(mu * np.diff(x)) + m_node.sum()
    inertia = np.sum(mu * (x[1:] ** 3 - x[:-1] ** 3) / 3) + np.sum(m_node * x ** 2 + j_node)
    assert rigid.value("m_f") == pytest.approx(mass, rel=1e-12)
    assert rigid.value("I_z") == pytest.approx(inertia, rel=1e-12)
    assert not rigid.beams and rigid.fuselage["bounce"] == "bounce" and rigid.fuselage["pitch"] == "pitch"
    with pytest.raises(ModelError):
        rigid_counterpart(paper_description())


def test_the_beam_model_converges_to_its_rigid_counterpart_as_ei_grows():
    desc = flexible_description(["pilot"])
    rigid = Model(rigid_counterpart(desc))
    w_rigid = np.sqrt(scipy.linalg.eigh(rigid.K, rigid.M, eigvals_only=True))
    errors = []
    for scale in (1.0, 300.0):
        ei = {p: scale * desc.parameters[p].value for b in desc.beams for p in set(b.EI)}
        with warnings.catch_warnings():
            warnings.simplefilter("error")       # a stiff beam is resolved (measured): no warning
            m = Model(desc.with_values(ei))
        w = np.sqrt(scipy.linalg.eigh(m.K, m.M, eigvals_only=True))[:rigid.n]
        errors.append(np.max(np.abs(w / w_rigid - 1)))
    assert errors[1] < 1e-3 < errors[0]


@pytest.mark.parametrize("variant", VARIANTS)
def test_the_shipped_models_are_quiet(variant):
    """No warning from the shipped files, in every variant, nor from their first uses (cheap ones)."""
    from aircraft_ss.comfort import random_runway_rms

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for model in (paper_model(variant), flexible_model(variant)):
            model.modes()
            poles = model.to_statespace().poles()
            assert np.all(poles.real < 0)
            if variant == "full":              # a runway needs the gears and the pitch DOF
                assert random_runway_rms(model, "C", 10.0, n_freq=256).a_w > 0
        # and notebook 09's studies of a stiffer beam (up to 1e4 times)
        for scale in (64.0, 1e4):
            flexible_model(variant, EI_f=scale * flexible_description().value("EI_f")).modes()
