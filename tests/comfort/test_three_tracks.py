"""Each tyre on its own line of an isotropic runway: nose on the centre line, mains at their offsets."""

import numpy as np
import pytest
from scipy import integrate

from aircraft_ss import paper_model
from aircraft_ss.comfort.randomrunway import random_runway_rms, two_track_rms
from aircraft_ss.comfort.weightings import weighting
from aircraft_ss.excitation.profiles import iso8608_psd


@pytest.fixture(scope="module")
def model():
    return paper_model()


def test_identical_tracks_are_the_one_track_figures(model):
    one = random_runway_rms(model, "C", 10.0)
    same = two_track_rms(model, "C", 10.0, coherence="identical")
    seat = f"{model.topology.occupant().seat}_ddot"
    assert same.a_w == pytest.approx(one.weighted_rms[seat], rel=1e-9)


def test_independent_tracks_add_the_tyres_mean_squares(model):
    # written out here: for independent tracks the delays drop out and each tyre's
    # seat response adds its mean square, G_y = |W|^2 G_t sum_i |H_i|^2
    seat = f"{model.topology.occupant().seat}_ddot"
    plant = model.to_statespace()[[seat], list(model.ground_inputs)]
    W = weighting("Wk")
    f = np.geomspace(0.5, 80.0, 20001)
    V = 10.0
    Gt = iso8608_psd(f / V, "C") / V
    s = 2j * np.pi * f
    H = np.array([plant(si) for si in s]).reshape(f.size, -1)
    Wk = np.array([W(si) for si in s]).ravel()
    a_w = np.sqrt(integrate.trapezoid(np.abs(Wk) ** 2 * Gt * (np.abs(H) ** 2).sum(axis=1), f))
    got = two_track_rms(model, "C", V, coherence="independent").a_w
    assert got == pytest.approx(a_w, rel=0.01)


def test_the_isotropic_surface_lies_between_independent_and_identical_tracks(model):
    # the pairs' coherence is between 0 and 1 at every frequency, and here the
    # cross terms add (the one-track a_w is the largest)
    iso = two_track_rms(model, "C", 10.0).a_w
    ind = two_track_rms(model, "C", 10.0, coherence="independent").a_w
    one = two_track_rms(model, "C", 10.0, coherence="identical").a_w
    assert ind < iso < one
