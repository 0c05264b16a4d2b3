"""One random surface sampled at the tyres' lateral offsets, and taxi runs on it (tracks=3)."""

import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.excitation import profiles as runway
from aircraft_ss.excitation import runway_geometry, taxi
from aircraft_ss.excitation.tracks import isotropic_coherence, surface_profiles


def _cross(a, b, spacing):
    """One-sided cross spectrum of two profiles (m^2 per cycle/m) by the periodogram."""
    A, B = np.fft.rfft(a), np.fft.rfft(b)
    return 2 * (A * np.conj(B)).real * spacing / a.size


def test_the_lines_have_the_spectrum_and_the_cited_coherence():
    z = [0.0, 1.5, -1.5]
    n_lines = [surface_profiles("C", 2000.0, z, seed=s, spacing=0.1) for s in range(12)]
    x = n_lines[0][0]
    n = np.fft.rfftfreq(x.height.size, x.spacing)
    band = (n > 0.05) & (n < 0.3)
    S = {(i, j): np.mean([_cross(ls[i].height, ls[j].height, x.spacing) for ls in n_lines], axis=0)
         for i in range(3) for j in range(3)}
    for i in range(3):
        ratio = S[i, i][band].mean() / runway.iso8608_psd(n[band], "C").mean()
        assert ratio == pytest.approx(1.0, rel=0.1)  # each line: the class's spectrum
    for (i, j), d in (((0, 1), 1.5), ((1, 2), 3.0)):
        got = S[i, j][band].sum() / np.sqrt(S[i, i][band].sum() * S[j, j][band].sum())
        want = np.sum(isotropic_coherence(n[band], d) * runway.iso8608_psd(n[band], "C")) / np.sum(
            runway.iso8608_psd(n[band], "C"))
        assert got == pytest.approx(want, abs=0.05)


def test_identical_lines_in_a_taxi_are_the_one_track_run():
    model = paper_model()
    geo = runway_geometry(model)
    lines = surface_profiles("C", 200.0, geo.z, seed=4, coherence="identical")
    t = np.arange(0.0, 10.0, 2e-3)
    three = taxi(model, lines, 10.0, t=t, tracks=3)
    one = taxi(model, lines[0], 10.0, t=t)
    np.testing.assert_allclose(three.outputs, one.outputs, rtol=1e-9, atol=1e-12)


def test_the_nonlinear_taxi_runs_on_the_lines():
    from aircraft_ss.nonlinear import GroundPlant, taxi_run

    model = paper_model()
    plant = GroundPlant(model)
    same = surface_profiles("C", 100.0, runway_geometry(model).z, seed=1, coherence="identical")
    a = taxi_run(plant, same, 10.0, duration=2.0, tracks=3)
    b = taxi_run(plant, same[0], 10.0, duration=2.0)
    np.testing.assert_allclose(a.seat_acceleration, b.seat_acceleration, atol=1e-9)
