"""Measured profiles: units converted exactly, a linear profile resampled exactly, a gap reported and
left empty, detrending removes exactly a line."""

import numpy as np
import pytest

from aircraft_ss.roughness.profiles import MeasuredProfile, ProfileError, length_unit, read_profile


def test_length_units_are_the_exact_definitions():
    # 1 in = 25.4 mm and 1 ft = 12 in exactly (international yard and pound, 1959); 1 mi = 5280 ft
    assert length_unit("in") == pytest.approx(0.0254, rel=1e-15)
    assert length_unit("ft") == pytest.approx(0.3048, rel=1e-15)
    assert length_unit("mi") == pytest.approx(1609.344, rel=1e-15)
    assert (length_unit("mm"), length_unit("cm"), length_unit("km")) == (1e-3, 1e-2, 1e3)
    with pytest.raises(ValueError, match="elevation_unit"):
        length_unit("kg", "elevation_unit")


def test_feet_and_inches_are_read_in_metres(tmp_path):
    path = tmp_path / "ft.csv"
    x = np.arange(0, 101) * 0.5                      # ft
    z = 0.1 * x                                      # in
    path.write_text("distance (ft),elevation (in)\n" + "".join(f"{a},{b}\n" for a, b in zip(x, z)))
    p = read_profile(path)
    assert isinstance(p, MeasuredProfile) and len(p.tracks) == 1
    np.testing.assert_allclose(p.distance, x * 0.3048, rtol=1e-12)
    np.testing.assert_allclose(p.elevation[0], z * 0.0254, rtol=1e-12, atol=1e-15)
    assert p.spacing == pytest.approx(0.5 * 0.3048)


def test_a_gap_is_reported_and_left_empty_and_the_rest_resampled_exactly(tmp_path):
    # a straight line measured at uneven steps, with 3 m missing: linear interpolation is exact on it
    rng = np.random.default_rng(1)
    d = np.sort(np.r_[0.0, rng.uniform(0, 10, 300), 10.0, 13.0, rng.uniform(13, 20, 200), 20.0])
    d = np.unique(d)
    h = 0.002 * d + 0.1
    path = tmp_path / "gap.csv"
    path.write_text("x,z\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(d, h)))
    p = read_profile(path, spacing=0.05, max_gap=1.0)
    assert len(p.gaps) == 1
    inside = (p.distance > 10.0 + 1e-9) & (p.distance < 13.0 - 1e-9)
    assert np.all(np.isnan(p.elevation[0][inside]))
    ok = ~np.isnan(p.elevation[0])
    np.testing.assert_allclose(p.elevation[0][ok], 0.002 * p.distance[ok] + 0.1, atol=1e-12)


def test_linear_detrend_removes_a_line_and_nothing_else(tmp_path):
    x = np.arange(0.0, 50.0, 0.1)
    bump = 0.003 * np.sin(2 * np.pi * x / 7.0)
    path = tmp_path / "trend.csv"
    h = 0.01 * x - 2.0 + bump
    path.write_text("distance,elevation\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(x, h)))
    p = read_profile(path, detrend="linear")
    line = np.polyval(np.polyfit(x, bump, 1), x)                    # what a least-squares line takes
    np.testing.assert_allclose(p.elevation[0], bump - line, atol=1e-12)
    assert p.detrend == "linear"


def test_a_bad_row_is_one_error_naming_the_file_and_line(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("distance,elevation\n0,0\n1,abc\n2,0\n")
    with pytest.raises(ProfileError, match=r"bad\.csv.*line 3"):
        read_profile(path)
