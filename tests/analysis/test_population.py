"""Pilot populations: the occupant chain, the seat-to-head transmissibility (closed form, and as a
ratio of two responses of the whole model), and the Monte Carlo statistics."""

import math

import numpy as np
import pytest

from aircraft_ss.analysis.population import (
    PopulationResult,
    occupant_chain,
    pilot_population,
    seat_base_transmissibility,
)
from aircraft_ss.exceptions import ModelError
from aircraft_ss.model import Model
from aircraft_ss.model.reader import parse_description
from aircraft_ss.model.shipped import paper_model

M_RIDER, K_RIDER, C_RIDER = 60.0, 4.0e4, 600.0

CAB = f"""
[model]
name = "cab"
[fuselage]
bounce = "hull"
[bodies.hull]
mass = "2000 kg"
[bodies.chair]
mass = "10 kg"
[bodies.rider]
mass = "{M_RIDER} kg"
[points.seat_mount]
[links.tyre]
top = "hull"
bottom = "ground:r"
k = "1e6 N/m"
c = "5e3 N*s/m"
[links.mount]
top = "chair"
bottom = "seat_mount"
k = "2e5 N/m"
c = "800 N*s/m"
[links.cushion]
top = "rider"
bottom = "chair"
k = "{K_RIDER} N/m"
c = "{C_RIDER} N*s/m"
"""


@pytest.fixture(scope="module")
def cab():
    return Model(parse_description(CAB))


def test_occupant_chain_of_an_inferred_occupant(cab):
    assert occupant_chain(cab) == ("chair", ("rider",), ("mount", "cushion"))
    with pytest.raises(ModelError, match="no occupant"):
        occupant_chain(paper_model("aircraft"))


def test_seat_to_rider_transmissibility_of_one_carried_mass_is_the_textbook_base_excitation(cab):
    # x_r / x_s = (k + j w c) / (k - w^2 m + j w c)
    w = 2 * np.pi * np.geomspace(0.1, 60.0, 200)
    H = seat_base_transmissibility(cab, w)
    assert H.input_labels == ["chair_ddot"] and H.output_labels == ["rider_ddot"]
    expected = (K_RIDER + 1j * w * C_RIDER) / (K_RIDER - w ** 2 * M_RIDER + 1j * w * C_RIDER)
    np.testing.assert_allclose(np.asarray(H.complex).ravel(), expected, rtol=1e-12)


def test_transmissibility_is_the_ratio_of_head_and_seat_responses_of_the_whole_pilot():
    # the carried bodies touch nothing but the seat: head/floor divided by seat/floor is head/seat
    model = paper_model("pilot")
    seat, carried, _ = occupant_chain(model)
    w = 2 * np.pi * np.array([0.5, 2.0, 4.0, 7.0, 15.0, 30.0])
    sys = model.to_statespace()
    floor = sys.input_labels.index("floor")
    resp = sys(1j * w)                                       # (outputs, inputs, w)
    ratio = resp[sys.output_labels.index(carried[-1]), floor] / resp[sys.output_labels.index(seat), floor]
    H = seat_base_transmissibility(model, w)
    np.testing.assert_allclose(np.asarray(H.complex).ravel(), ratio, rtol=1e-9)
    # and one at rest; the full model gives the same (the aircraft does not matter)
    assert abs(np.asarray(seat_base_transmissibility(model, [0.0]).complex).ravel()[0] - 1) < 1e-12
    np.testing.assert_allclose(np.asarray(seat_base_transmissibility(paper_model(), w).complex),
                               np.asarray(H.complex), rtol=1e-12)


def test_transmissibility_refusals(cab):
    with pytest.raises(ValueError, match="'hull' is not carried by the seat 'chair'; choose one of rider"):
        seat_base_transmissibility(cab, [1.0], response="hull")
    with pytest.raises(ValueError, match="non-negative"):
        seat_base_transmissibility(cab, [-1.0])


def test_population_statistics_follow_the_lognormal_draws(cab):
    pop = pilot_population(cab, 2000, spread=0.2, seed=3, params=["bodies.rider.mass"])
    assert isinstance(pop, PopulationResult) and pop.n_samples == 2000
    m = pop.samples["bodies.rider.mass"]
    assert np.mean(m) == pytest.approx(M_RIDER, rel=0.02)
    assert np.std(m) / np.mean(m) == pytest.approx(0.2, rel=0.06)
    assert np.all(m > 0)
    # each sample's peak is that of its own rider on the cushion: wn sqrt-ish, from the closed form
    i = np.argsort(m)[[0, len(m) // 2, -1]]
    for k in i:
        f = np.geomspace(0.5, 50.0, 4000)
        w = 2 * np.pi * f
        g = np.abs((K_RIDER + 1j * w * C_RIDER) / (K_RIDER - w ** 2 * m[k] + 1j * w * C_RIDER))
        assert pop.peak_frequency_hz[k] == pytest.approx(f[np.argmax(g)], rel=3e-3)
        assert pop.peak_gain[k] == pytest.approx(g.max(), rel=1e-3)
    # heavier riders resonate lower
    assert np.corrcoef(m, pop.peak_frequency_hz)[0, 1] < -0.9
    # frequencies sorted per sample, one per DOF
    assert pop.frequencies_hz.shape == (2000, 3) and np.all(np.diff(pop.frequencies_hz, axis=1) >= 0)


def test_population_is_reproducible_and_zero_spread_is_the_model(cab):
    a = pilot_population(cab, 5, seed=9)
    b = pilot_population(cab, 5, seed=9)
    np.testing.assert_array_equal(a.peak_frequency_hz, b.peak_frequency_hz)
    flat = pilot_population(cab, 3, spread=0.0, seed=1)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(cab.M, cab.K)).real)
    np.testing.assert_allclose(flat.frequencies_hz, np.sqrt(w2)[None].repeat(3, 0) / (2 * math.pi), rtol=1e-10)


@pytest.mark.parametrize("kwargs, message", [
    ({"n": 0}, "positive integer"), ({"n": True}, "positive integer"),
    ({"n": 3, "distribution": "uniform"}, "lognormal' or 'normal"),
    ({"n": 3, "params": "k_fs"}, "the string"), ({"n": 3, "params": []}, "empty"),
    ({"n": 3, "params": {"bodies.rider.mass": -0.1}}, "spread of 'bodies.rider.mass'"),
    ({"n": 3, "frequencies_hz": [1.0, 2.0]}, "at least 3 increasing"),
])
def test_population_refusals(cab, kwargs, message):
    with pytest.raises(ValueError, match=message):
        pilot_population(cab, **kwargs)


def test_normal_draws_that_are_not_positive_are_refused(cab):
    with pytest.raises(ModelError):
        pilot_population(cab, 200, spread=2.0, seed=0, distribution="normal")


def test_population_percentiles_bracket_the_samples_and_the_median_halves_them(cab):
    pop = pilot_population(cab, 101, seed=2)
    pc = pop.percentiles((0, 50, 100))
    f = pop.peak_frequency_hz
    assert pc["peak_frequency_hz"][0] == f.min() and pc["peak_frequency_hz"][2] == f.max()
    assert np.sum(f < pc["peak_frequency_hz"][1]) == 50                # 101 samples: 50 below the median
    assert np.all(np.diff(pc["frequencies_hz"], axis=0) >= 0)
    text = str(pop)
    assert "101 samples" in text and "rider/chair peak frequency (Hz)" in text
