"""Time runs on models with fast, irrelevant modes: residualised above the ride band, error stated."""

import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.excitation import ride_band_plant, taxi


def test_the_paper_model_is_run_as_it_is():
    m = paper_model()
    bump = runway.one_minus_cosine(0.03, 5.0, total_length=40.0)
    t = np.arange(0.0, 3.0, 2e-3)
    auto, full = taxi(m, bump, 10.0, t=t), taxi(m, bump, 10.0, t=t, band=None)
    assert auto.reduction is None
    np.testing.assert_array_equal(auto.outputs, full.outputs)


def test_a_beam_model_runs_at_a_ride_step_and_agrees_with_the_exact_fine_run(beam_cabin):
    bump = runway.one_minus_cosine(0.03, 5.0, total_length=40.0)
    seat = f"{beam_cabin.topology.occupant().seat}_ddot"
    coarse = taxi(beam_cabin, bump, 10.0, t=np.arange(0.0, 2.0, 2e-3))
    red = coarse.reduction
    assert red is not None and red.removed_hz.min() > 80.0
    assert red.error_of([seat]) < 0.1
    # the exact first-order hold of every mode on a step that resolves the fastest one
    fine = taxi(beam_cabin, bump, 10.0, t=np.arange(0.0, 2.0, 2e-3 / 64), band=None)
    a = coarse.outputs[coarse.output_labels.index(seat)]
    b = fine.outputs[fine.output_labels.index(seat)][::64]
    assert np.sqrt(np.mean((a - b) ** 2)) <= 2 * red.error_of([seat]) * np.sqrt(np.mean(b ** 2)) + 1e-9


def test_without_a_band_the_step_check_names_the_mode(beam_cabin):
    with pytest.raises(ValueError, match="bending"):
        taxi(beam_cabin, runway.step(0.01, 1.0, 40.0), 10.0, t=np.arange(0.0, 1.0, 2e-3), band=None)
    plant, red = ride_band_plant(beam_cabin, beam_cabin.to_statespace(), dt=2e-3, band=30.0)
    assert red.f_max == 30.0 and np.abs(np.linalg.eigvals(plant.A).imag).max() <= 2 * np.pi * 30.0


def test_auto_band_is_chosen_from_the_error_on_the_ride_outputs(beam_cabin):
    from aircraft_ss.algorithms.reduction import modal_residualisation
    from aircraft_ss.excitation import RIDE_BAND, RIDE_TOLERANCE, ride_outputs

    g = beam_cabin.to_statespace()
    plant, red = ride_band_plant(beam_cabin, g)          # no step: no limit on the modes kept
    assert red.met and red.band == RIDE_BAND and red.tolerance == RIDE_TOLERANCE
    assert red.judged == ride_outputs(beam_cabin, g)
    assert red.judged_error <= RIDE_TOLERANCE
    # the cut is the lowest that meets the tolerance: one mode fewer kept does not
    f = np.unique(np.abs(np.linalg.eigvals(g.A).imag) / (2 * np.pi))
    candidates = np.r_[80.0, f[f > 80.0]]
    assert red.f_max in candidates and red.f_max > 80.0
    below = modal_residualisation(g, candidates[candidates < red.f_max].max(), band=RIDE_BAND)
    assert below.error_of(red.judged) > RIDE_TOLERANCE
    assert "within the tolerance" in red.text()


def test_auto_band_says_when_the_step_cannot_meet_the_tolerance():
    from aircraft_ss.model import flexible_model

    m = flexible_model()
    with pytest.warns(UserWarning, match="no residualisation meets"):
        plant, red = ride_band_plant(m, m.to_statespace(), dt=2e-3)
    assert red.met is False and red.limit_hz == pytest.approx(250.0)
    assert np.abs(np.linalg.eigvals(plant.A).imag).max() <= 2 * np.pi * 250.0
    assert "ABOVE the tolerance" in red.text()
    # a finer step meets it
    _, fine = ride_band_plant(m, m.to_statespace(), dt=1e-3)
    assert fine.met and fine.judged_error <= fine.tolerance


def test_rigid_models_are_never_residualised(model, turboprop):
    for m in (model, turboprop):
        g = m.to_statespace()
        plant, red = ride_band_plant(m, g)
        assert red is None and plant is g
