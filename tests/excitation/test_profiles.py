"""Runway profiles: shapes, ISO 8608 spectra, CSV input."""

import numpy as np
import pytest
import scipy.signal

from aircraft_ss.excitation import profiles as runway
from aircraft_ss.excitation.profiles import Profile

# -- the Profile --------------------------------------------------------------


def test_profile_basics():
    p = Profile(np.linspace(2.0, 4.0, 11), np.linspace(0.0, 0.1, 11), "slope")
    assert p.spacing == pytest.approx(0.2)
    assert p.length == pytest.approx(2.0)
    np.testing.assert_allclose(p.height_at([1.0, 2.0, 3.1, 4.0, 9.0]), [0.0, 0.0, 0.055, 0.1, 0.1])
    assert "slope" in str(p) and "11 points" in str(p)
    with pytest.raises(ValueError):
        p.height[0] = 1.0                      # read-only


@pytest.mark.parametrize("distance,height,match", [
    ([0, 1, 2], [0, 1], "same length"),
    ([0], [0], "at least 2"),
    ([0, 1, 1], [0, 0, 0], "strictly increasing"),
    ([0, 1, 3], [0, 0, 0], "uniformly spaced"),
    ([0, 1, 2], [0, np.nan, 0], "height must be finite"),
    ([[0, 1]], [[0, 1]], "1-D"),
])
def test_profile_rejects(distance, height, match):
    with pytest.raises(ValueError, match=match):
        Profile(distance, height)


def test_profile_plot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax = runway.sine(0.01, 2.0, 10.0).plot().axes[0, 0]
    line = ax.get_lines()[0]
    assert np.abs(line.get_ydata()).max() == pytest.approx(10.0, rel=1e-3)   # mm
    plt.close(ax.figure)


# -- shapes ------------------------------------------------------------------


def test_one_minus_cosine():
    p = runway.one_minus_cosine(0.04, 2.0, start=1.0, total_length=5.0, spacing=0.01)
    x = p.distance
    expected = np.where((x >= 1) & (x <= 3), 0.02 * (1 - np.cos(np.pi * (x - 1))), 0.0)
    np.testing.assert_allclose(p.height, expected, atol=1e-15)
    assert p.length == pytest.approx(5.0)
    assert p.height.max() == pytest.approx(0.04)
    # area under a 1-cosine bump = H L / 2
    assert np.trapezoid(p.height, x) == pytest.approx(0.04 * 2.0 / 2, rel=1e-6)
    assert runway.one_minus_cosine(0.04, 2.0).length == pytest.approx(2.0)


def test_step_ramp_sine():
    s = runway.step(0.02, start=1.0, total_length=2.0, spacing=0.1)
    assert s.height[s.distance <= 1.0 + 1e-12].max() == 0
    assert np.all(s.height[s.distance > 1.0 + 1e-9] == 0.02)
    r = runway.ramp(0.1, 2.0, start=1.0, total_length=4.0, spacing=0.1)
    np.testing.assert_allclose(r.height_at([0.5, 1.5, 2.0, 3.5]), [0.0, 0.025, 0.05, 0.1])
    w = runway.sine(0.01, 4.0, 40.0, spacing=0.01)
    np.testing.assert_allclose(w.height, 0.01 * np.sin(2 * np.pi * w.distance / 4.0), atol=1e-15)
    assert w.rms() == pytest.approx(0.01 / np.sqrt(2), rel=1e-3)


@pytest.mark.parametrize("call,match", [
    (lambda: runway.one_minus_cosine(0.01, 0.0), "length"),
    (lambda: runway.one_minus_cosine(0.01, 2.0, start=-1.0), "start"),
    (lambda: runway.one_minus_cosine(0.01, 2.0, start=1.0, total_length=2.0), "total_length"),
    (lambda: runway.one_minus_cosine(np.nan, 2.0), "height"),
    (lambda: runway.one_minus_cosine(0.01, 2.0, spacing=-0.1), "spacing"),
    (lambda: runway.step(0.01, start=3.0, total_length=2.0), "total_length"),
    (lambda: runway.ramp(0.01, 1.0, total_length=0.5), "total_length"),
    (lambda: runway.sine(0.01, 0.0, 10.0), "wavelength"),
    (lambda: runway.sine(0.01, 1.0, 0.01, spacing=0.1), "total_length"),
])
def test_shape_errors(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# -- ISO 8608 ------------------------------------------------------------------


def test_iso8608_psd_levels():
    n0 = 0.1
    levels = [runway.iso8608_psd(n0, c) for c in "ABCDEFGH"]
    np.testing.assert_allclose(levels, [16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6,
                                        16384e-6, 65536e-6, 262144e-6])
    # Gd ~ n^-2: a decade in n is a factor 100 in PSD
    assert runway.iso8608_psd(1.0, "C") == pytest.approx(256e-6 / 100)
    assert runway.iso8608_psd(0.1, "c") == runway.iso8608_psd(0.1, "C")


@pytest.mark.parametrize("seed", [0, 7])
@pytest.mark.parametrize("cls", ["A", "D"])
def test_iso8608_spectrum_matches_class(cls, seed):
    """Welch PSD over 0.05-1 cycle/m: geometric-mean ratio to the class within 10 %."""
    p = runway.iso8608(cls, 1000.0, seed=seed, spacing=0.05)
    n, G = scipy.signal.welch(p.height, fs=1 / p.spacing, nperseg=4096)
    band = (n >= 0.05) & (n <= 1.0)
    ratio = G[band] / runway.iso8608_psd(n[band], cls)
    assert abs(np.exp(np.mean(np.log(ratio))) - 1) < 0.10
    assert np.all((ratio > 0.2) & (ratio < 3))       # no narrow-band hole or spike


def test_iso8608_variance_is_band_integral():
    """Parseval: the variance equals the integral of Gd over the synthesised band."""
    p = runway.iso8608("B", 500.0, seed=3, spacing=0.1, band=(0.05, 2.0))
    N = p.distance.size
    dn = 1 / (N * p.spacing)
    n = np.arange(1, N // 2) * dn
    n = n[(n >= 0.05) & (n <= 2.0)]
    assert np.var(p.height) == pytest.approx(np.sum(runway.iso8608_psd(n, "B")) * dn, rel=1e-9)


def test_iso8608_seed_and_class_scaling():
    a = runway.iso8608("C", 200.0, seed=42)
    b = runway.iso8608("C", 200.0, seed=42)
    np.testing.assert_array_equal(a.height, b.height)
    assert not np.allclose(a.height, runway.iso8608("C", 200.0, seed=43).height)
    d = runway.iso8608("D", 200.0, seed=42)
    np.testing.assert_allclose(d.height, 2 * a.height, rtol=1e-12, atol=1e-15)   # PSD x 4
    assert a.height[0] == 0 and a.distance[0] == 0
    assert a.length == pytest.approx(200.0)


@pytest.mark.parametrize("cls", ["I", "", None, 3, "AB"])
def test_iso8608_unknown_class(cls):
    with pytest.raises(ValueError, match="roughness_class"):
        runway.iso8608(cls, 100.0)
    with pytest.raises(ValueError, match="roughness_class"):
        runway.iso8608_psd(0.1, cls)


def test_iso8608_bad_arguments():
    with pytest.raises(ValueError, match="length"):
        runway.iso8608("A", -1.0)
    with pytest.raises(ValueError, match="band"):
        runway.iso8608("A", 10.0, band=(1.0, 0.5))
    with pytest.raises(ValueError, match="holds no frequency"):
        runway.iso8608("A", 10.0, band=(20.0, 30.0))
    with pytest.raises(ValueError, match="n must be"):
        runway.iso8608_psd(0.0, "A")


# -- CSV ----------------------------------------------------------------------------


def write(tmp_path, text, name="profile.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_csv_with_header(tmp_path):
    path = write(tmp_path, "distance_m,height_m\n# measured\n10,0\n10.5,0.002\n\n11.0,-0.001\n")
    p = runway.from_csv(path)
    np.testing.assert_allclose(p.distance, [10, 10.5, 11])
    np.testing.assert_allclose(p.height, [0, 0.002, -0.001])
    assert p.name == "profile.csv"


def test_csv_whitespace_and_semicolon(tmp_path):
    a = runway.from_csv(write(tmp_path, "0 0\n1 0.01\n2 0\n", "a.txt"))
    b = runway.from_csv(write(tmp_path, "0;0\n1;0.01\n2;0\n", "b.csv"))
    np.testing.assert_array_equal(a.height, b.height)


def test_csv_resampled_with_warning(tmp_path):
    path = write(tmp_path, "0,0\n0.1,0.01\n0.3,0.03\n0.4,0.04\n")
    with pytest.warns(UserWarning, match="resampled"):
        p = runway.from_csv(path)
    assert p.spacing == pytest.approx(0.1)
    np.testing.assert_allclose(p.height, [0, 0.01, 0.02, 0.03, 0.04])
    q = runway.from_csv(path, spacing=0.05)
    np.testing.assert_allclose(q.height_at(0.25), 0.025)


@pytest.mark.parametrize("text,row,what", [
    ("d,h\n0,0\n1,x\n", 3, "two numbers"),
    ("0,0\n1,0,5\n", 2, "two numbers"),
    ("0,0\n2,0\n1,0\n", 3, "unsorted"),
    ("0,0\n1,0\n1,0.1\n", 3, "duplicate"),
    ("0,0\n1,nan\n", 2, "finite"),
    ("0,abc\n1,0\n", 1, "two numbers"),
])
def test_csv_malformed_rows_named(tmp_path, text, row, what):
    path = write(tmp_path, text)
    with pytest.raises(ValueError, match=rf"row {row}: .*{what}|row {row}: {what}"):
        runway.from_csv(path)


def test_csv_too_short(tmp_path):
    with pytest.raises(ValueError, match="at least 2"):
        runway.from_csv(write(tmp_path, "d,h\n0,0\n"))
