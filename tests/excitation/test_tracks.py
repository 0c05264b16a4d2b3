"""Two runway tracks: coherence closed forms, identical tracks = one track, spectra vs simulation."""

import numpy as np
import pytest
from scipy import integrate, special

from aircraft_ss import comfort, paper_model
from aircraft_ss.comfort.randomrunway import occupant_outputs, random_runway_rms, two_track_rms
from aircraft_ss.excitation import taxi
from aircraft_ss.excitation.profiles import iso8608
from aircraft_ss.excitation.tracks import isotropic_coherence, two_track_profiles

SEAT, HEAD = occupant_outputs(paper_model())
ROLL = "phi_ddot"


@pytest.fixture(scope="module")
def model():
    return paper_model()


def test_coherence_is_the_isotropic_surface_integral():
    # rho(n) = int S2(sqrt(n^2+m^2)) cos(2 pi m d) dm / int S2 dm with S2 ~ k^-(w+1)
    d = 3.0
    for w in (2.0, 2.5):
        for n in (0.02, 0.1, 0.3):
            S2 = lambda m: (n * n + m * m) ** (-(w + 1) / 2)
            num = integrate.quad(S2, 0, np.inf, weight="cos", wvar=2 * np.pi * d)[0]
            den = integrate.quad(S2, 0, np.inf)[0]
            assert isotropic_coherence(n, d, waviness=w) == pytest.approx(num / den, rel=1e-6)
    z = np.linspace(0.1, 5, 7)
    assert np.allclose(isotropic_coherence(z / (2 * np.pi), 1.0), z * special.k1(z))
    assert isotropic_coherence(0.0, 3.0) == 1.0 and isotropic_coherence(0.5, 0.0) == 1.0


def test_identical_tracks_are_todays_one_track_figures(model):
    one = random_runway_rms(model, "C", 10.0)
    two = two_track_rms(model, "C", 10.0, outputs=(SEAT, HEAD, ROLL), coherence="identical")
    assert f"{two.a_w:.2f}" == f"{one.a_w:.2f}"
    assert two.a_w == pytest.approx(one.a_w, rel=1e-12)
    assert two.rms[HEAD] == pytest.approx(one.head_rms, rel=1e-12)
    assert two.rms[ROLL] < 1e-6 * two.rms[SEAT]          # one track excites no roll


def test_independent_tracks_excite_roll_and_isotropic_lies_between(model):
    outs = (SEAT, ROLL)
    ind = two_track_rms(model, "C", 10.0, outputs=outs, coherence="independent")
    iso = two_track_rms(model, "C", 10.0, outputs=outs, coherence="isotropic")
    same = two_track_rms(model, "C", 10.0, outputs=outs, coherence="identical")
    assert ind.rms[ROLL] > 0.1
    assert ind.rms[ROLL] > iso.rms[ROLL] > same.rms[ROLL]
    assert ind.a_w < iso.a_w < same.a_w
    # the output spectrum is linear in the coherence: with one coherence c for every pair
    # of lines it is the mixture c * identical + (1 - c) * independent
    c = 0.3
    mix = two_track_rms(model, "C", 10.0, outputs=outs, coherence=lambda n: c * np.ones_like(n))
    for o in outs:
        assert np.allclose(mix.psd[o], c * same.psd[o] + (1 - c) * ind.psd[o],
                           rtol=1e-9, atol=1e-12 * same.psd[SEAT].max())


def test_profiles_have_the_coherence():
    left, right = two_track_profiles("C", 4000.0, 3.0, seed=3, spacing=0.1)
    assert np.array_equal(left.height, iso8608("C", 4000.0, seed=3, spacing=0.1).height)
    # cross spectrum over auto spectrum from the harmonics, averaged over bands of 400
    # (weighted by the spectrum, as the sums are)
    L, R = np.fft.rfft(left.height), np.fft.rfft(right.height)
    n = np.fft.rfftfreq(left.height.size, 0.1)
    for lo in (0.02, 0.05, 0.1, 0.2):
        sel = (n >= lo) & (n < lo + 400 / 4000.0)
        ratio = np.sum(np.real(L[sel] * np.conj(R[sel]))) / np.sum(np.abs(L[sel]) ** 2)
        expect = np.sum(np.abs(L[sel]) ** 2 * isotropic_coherence(n[sel], 3.0)) / np.sum(np.abs(L[sel]) ** 2)
        assert ratio == pytest.approx(expect, abs=0.06)
        assert np.sum(np.abs(R[sel]) ** 2) / np.sum(np.abs(L[sel]) ** 2) == pytest.approx(1, abs=0.15)
    same = two_track_profiles("C", 100.0, 3.0, seed=3, coherence="identical")
    assert np.array_equal(same[0].height, same[1].height)


@pytest.mark.parametrize("coherence", ["independent", "isotropic"])
def test_spectral_matches_two_track_simulation(model, coherence):
    # one surface sampled at each tyre's lateral offset (the nose on the centre line), as
    # the spectral computation has it
    from aircraft_ss.excitation import runway_geometry
    from aircraft_ss.excitation.tracks import surface_profiles

    V, T = 10.0, 200.0
    lines = surface_profiles("C", V * T, runway_geometry(model).z, seed=7, spacing=0.01,
                             band=(0.5 / V, 80.0 / V), coherence=coherence)
    run = taxi(model, lines, V, tracks=3)
    labels = list(run.output_labels)
    seat, roll = (np.asarray(run.outputs[labels.index(o)]) for o in (SEAT, ROLL))
    keep = run.time >= 10.0
    r = two_track_rms(model, "C", V, outputs=(SEAT, ROLL), coherence=coherence)
    assert comfort.evaluate(run.time, seat, "Wk", settle=10.0).a_w == pytest.approx(r.a_w, rel=0.05)
    assert np.sqrt(np.mean(roll[keep] ** 2)) == pytest.approx(r.rms[ROLL], rel=0.05)


def test_bad_coherence_and_separation(model):
    with pytest.raises(ValueError, match="coherence='wavy'"):
        two_track_rms(model, "C", 10.0, coherence="wavy")
    with pytest.raises(ValueError, match="separation"):
        isotropic_coherence(0.1, -1.0)


# -- the coherence at any waviness without overflow (issue 25) -----------------------------


def _half_integer_reference(m, z):
    """2^(1-nu)/Gamma(nu) z^nu K_nu(z) for nu = m + 1/2 from the finite sum of K_{m+1/2}, in logs."""
    nu = m + 0.5
    k = np.arange(m + 1)
    out = []
    for zi in np.atleast_1d(z):
        terms = (special.gammaln(m + k + 1) - special.gammaln(k + 1) - special.gammaln(m - k + 1)
                 - k * np.log(2 * zi))
        log_k = 0.5 * np.log(np.pi / (2 * zi)) - zi + special.logsumexp(terms)
        out.append(np.exp((1 - nu) * np.log(2) - special.gammaln(nu) + nu * np.log(zi) + log_k))
    return np.array(out)


@pytest.mark.parametrize("m", [0, 1, 2, 7, 60, 200, 400])
def test_coherence_matches_the_half_integer_closed_form_at_every_order(m):
    z = np.array([1e-6, 1e-3, 0.1, 1.0, 5.0, 30.0, 120.0, 700.0])
    got = isotropic_coherence(z / (2 * np.pi), 1.0, waviness=2 * m + 1)
    ref = _half_integer_reference(m, z)
    assert np.all(np.isfinite(got)) and np.all((got >= 0) & (got <= 1))
    np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-300)


@pytest.mark.parametrize("w", [3.0, 40.0, 400.0, 4000.0])
def test_coherence_limits_at_small_and_large_separation(w):
    nu = w / 2
    z = np.array([0.3, 1.0]) * 0.01 * np.sqrt(nu)
    # 1 - z^2 / (4 (nu - 1)) for nu > 1 (the series of z^nu K_nu(z); next term z^3 at nu = 1.5);
    # the log form rounds to about 1e-11 of 1 at nu = 2000
    got = isotropic_coherence(z / (2 * np.pi), 1.0, waviness=w)
    np.testing.assert_allclose(1 - got, z ** 2 / (4 * (nu - 1)), rtol=2e-2)
    far = isotropic_coherence(np.array([1e3, 1e5]), 10.0, waviness=w)
    assert np.all(far >= 0) and far[-1] < 1e-300
    curve = isotropic_coherence(np.linspace(0, 10, 200), 3.0, waviness=w)
    assert np.all(np.diff(curve) <= 1e-15)                       # decreasing with n


def test_the_smooth_surface_is_coherent_where_the_gamma_function_overflowed():
    # issue 25: waviness 400 gave 0 (Gamma(200) overflows and nan_to_num hid it)
    expected = 1 - (2 * np.pi * 0.003) ** 2 / 796
    assert isotropic_coherence(0.001, 3.0, waviness=400.0) == pytest.approx(expected, rel=1e-9)


def test_two_tracks_are_deprecated_for_tracks_3():
    import warnings

    from aircraft_ss import paper_model
    from aircraft_ss.excitation import TWO_TRACKS_DEPRECATED, runway_geometry
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.excitation.inputs import taxi_inputs

    model = paper_model()
    left = runway.one_minus_cosine(0.03, 2.0, total_length=30.0)
    right = runway.one_minus_cosine(0.0, 2.0, total_length=30.0)
    with pytest.warns(DeprecationWarning, match="tracks=3") as caught:
        t, U2 = taxi_inputs(model, (left, right), 15.0, tracks=2)
    assert caught[0].filename == __file__            # pointed at the caller, not the package
    assert "(1 + rho)/2" in TWO_TRACKS_DEPRECATED
    # what it did is still what tracks=3 does with the mean as the nose's profile, explicitly
    g = runway_geometry(model)
    mean = runway.Profile(left.distance, (left.height + right.height) / 2, name="centre")
    by_side = {1.0: left, -1.0: right, 0.0: mean}
    three = tuple(by_side[float(np.sign(np.round(z, 12)))] for z in g.z)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        _, U3 = taxi_inputs(model, three, 15.0, t=t, tracks=3)
    np.testing.assert_allclose(U3, U2, atol=1e-15)
