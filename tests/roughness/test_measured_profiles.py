"""The measured-profile reader: gaps, uneven spacing, other length units, bad files."""

import numpy as np
import pytest

from aircraft_ss.reporting.runway import write_profile_csv
from aircraft_ss.roughness import ProfileError, read_profile, synthetic_runway


def uneven_file(tmp_path):
    """Feet and inches, uneven steps, a missing value, a 'nan', a distance jump; elevation linear."""
    rng = np.random.default_rng(1)
    d_ft = np.round(np.cumsum(rng.uniform(0.05, 0.15, 400)), 6)   # uneven, 0.05-0.15 ft
    d_ft = d_ft[(d_ft < 20.0) | (d_ft > 24.0)]               # a 4 ft distance jump
    e_in = 0.5 + 0.02 * d_ft                                 # elevation in inches, linear in distance
    lines = ["# measured with a rod and level", "Station (ft)\tElevation (in)\tleft (in)"]
    for i, (d, e) in enumerate(zip(d_ft, e_in)):
        cell = "" if i == 50 else ("nan" if i == 51 else f"{e:.9f}")
        lines.append(f"{d:.6f}\t{cell}\t{e + 0.1:.9f}")
    path = tmp_path / "runway.tsv"
    path.write_text("\n".join(lines) + "\n")
    return path, d_ft


def test_gaps_uneven_spacing_and_feet(tmp_path):
    path, d_ft = uneven_file(tmp_path)
    p = read_profile(path, spacing=0.01, elevation=["elevation (in)", "left"], offsets=[0.0, 1.5])
    assert p.tracks == ("Elevation (in)", "left (in)") and p.offsets == (0.0, 1.5)
    assert p.spacing == pytest.approx(0.01)
    assert p.distance[0] == pytest.approx(d_ft[0] * 0.3048)
    ok = np.isfinite(p.elevation[0])
    # linear interpolation of linear data is exact: nothing smoothed, nothing invented
    expected = (0.5 + 0.02 * p.distance / 0.3048) * 0.0254
    assert np.allclose(p.elevation[0][ok], expected[ok], atol=1e-10)   # the file has 1e-9 in
    kinds = sorted((g.reason, g.track) for g in p.gaps)
    assert kinds == [("distance step", "all"), ("missing values", "Elevation (in)")]
    jump = next(g for g in p.gaps if g.reason == "distance step")
    assert jump.start < 20.0 * 0.3048 < 24.0 * 0.3048 < jump.end
    assert jump.line_after == jump.line_before + 1
    inside = (p.distance > jump.start + 1e-9) & (p.distance < jump.end - 1e-9)
    assert np.all(np.isnan(p.elevation[:, inside]))           # never filled
    missing = next(g for g in p.gaps if g.reason == "missing values")
    assert missing.line_before == 50 + 2 and missing.line_after == 53 + 2   # rows 50, 51 blank/nan
    assert np.isnan(p.elevation[0][(p.distance > missing.start) & (p.distance < missing.end)]).all()
    assert np.isfinite(p.elevation[1][(p.distance > missing.start) & (p.distance < missing.end)]).all()
    pieces = p.pieces(0)
    assert len(pieces) == 3 and len(p.pieces("left (in)")) == 2
    assert "not filled" in p.text() and "resampling: linear interpolation" in p.text()
    with pytest.raises(ValueError, match="gaps"):
        p.profile(0)


def test_uniform_file_round_trip_in_mm_and_detrend(tmp_path):
    p = synthetic_runway(200.0, 0.05)
    path = write_profile_csv(p, tmp_path / "p.csv", unit="mm")
    back = read_profile(path)
    assert back.resampling.startswith("none") and not back.gaps
    assert np.allclose(back.elevation[0], p.height, atol=1e-12)
    assert np.allclose(back.distance, p.distance, atol=1e-12)
    flat = read_profile(path, detrend="linear")
    coef = np.polyfit(flat.distance, flat.elevation[0], 1)
    assert abs(coef[0]) < 1e-12
    with pytest.raises(FileExistsError):
        write_profile_csv(p, path)


def test_columns_by_number_without_header(tmp_path):
    path = tmp_path / "bare.csv"
    path.write_text("0 ; 9 ; 1\n1 ; 9 ; 2\n2 ; 9 ; 3\n")
    p = read_profile(path, columns=(1, 3), distance_unit="km", elevation_unit="mm")
    assert p.distance.tolist() == [0.0, 1000.0, 2000.0] and p.elevation[0].tolist() == [0.001, 0.002, 0.003]


@pytest.mark.parametrize("text, line, words", [
    ("distance,elevation\n0,0\n1,0\n2,abc\n", 4, "'abc'"),
    ("distance,elevation\n0,0\n2,0\n1,0\n", 4, "distances must increase"),
    ("distance,elevation\n0,0\n0,0\n", 3, "repeats"),
    ("distance,elevation\n0,0\n1\n", 3, "field"),
    ("0,0\n1,0\n", 1, "no header"),
    ("dist,grade\n0,0\n1,0\n", 1, "no elevation column"),
    ("distance (furlong),elevation\n0,0\n1,0\n", 1, "furlong"),
    ("distance,elevation\n0,0\nx,1\n", 3, "distance 'x'"),
])
def test_bad_files_give_one_line_naming_the_line(tmp_path, text, line, words):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ProfileError) as info:
        read_profile(path)
    message = str(info.value)
    assert "\n" not in message and message.startswith(f"bad.csv: line {line}:") and words in message


def test_bad_arguments(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("distance,elevation\n0,0\n1,0\n2,0\n")
    with pytest.raises(ValueError, match="detrend"):
        read_profile(path, detrend="quadratic")
    with pytest.raises(ValueError, match="unit"):
        read_profile(path, distance_unit="kg")
    with pytest.raises(ValueError, match="offsets"):
        read_profile(path, offsets=[0.0, 1.0])
    with pytest.raises(ProfileError, match="fewer than two"):
        (tmp_path / "one.csv").write_text("distance,elevation\n0,0\n")
        read_profile(tmp_path / "one.csv")
