"""Rolling straightedge: known dips and humps, a grade invariance, and a brute-force reference."""

import numpy as np
import pytest

from aircraft_ss.excitation import profiles as runway
from aircraft_ss.roughness import read_profile, straightedge
from aircraft_ss.roughness.rollingstraightedge import length_value


def brute_force(x, h, n):
    """Deviation under an n-sample straightedge, one position at a time."""
    out = []
    for i in range(x.size - n):
        chord = h[i] + (h[i + n] - h[i]) * np.arange(n + 1) / n
        out.append(np.max(chord - h[i:i + n + 1]))
    return np.array(out)


def test_a_dip_shorter_than_the_straightedge():
    depth, size, start, L = 0.008, 2.0, 20.0, 3.0
    p = runway.one_minus_cosine(-depth, size, start, total_length=50.0, spacing=0.025)
    r = straightedge(p, L, limit=0.5 * depth)
    assert r.length == pytest.approx(L)
    spanning = (r.position <= start + 1e-9) & (r.position + r.length >= start + size - 1e-9)
    assert np.allclose(r.deviation[spanning], depth, rtol=0, atol=1e-12)       # chord flat at 0
    clear = (r.position + r.length < start) | (r.position > start + size)
    assert np.all(r.deviation[clear] == 0) and np.all(r.above[clear] == 0)
    assert r.max_deviation == pytest.approx(depth, abs=1e-12)
    (stretch,) = r.exceedances()
    assert stretch["start_m"] < start + size - L + 1e-9 and stretch["end_m"] > start - 1e-9


def test_a_hump_is_above_the_chord_when_spanned():
    height, size, start = 0.01, 1.0, 10.0
    p = runway.one_minus_cosine(height, size, start, total_length=30.0, spacing=0.025)
    r = straightedge(p, "12 ft")
    spanning = (r.position <= start) & (r.position + r.length >= start + size)
    assert np.allclose(r.above[spanning], height, atol=1e-12)
    # with one end on the hump's crest, the chord leaves a gap on the flat side
    assert r.max_deviation > 0.3 * height


def test_a_grade_does_not_change_the_deviation():
    p = runway.iso8608("C", 200.0, seed=11, spacing=0.05)
    tilted = runway.Profile(p.distance, p.height + 0.015 * p.distance - 0.2)
    a, b = straightedge(p, 4.0), straightedge(tilted, 4.0)
    assert np.allclose(a.deviation, b.deviation, atol=1e-12)


def test_vectorised_equals_brute_force():
    p = runway.iso8608("D", 30.0, seed=2, spacing=0.05)
    r = straightedge(p, 2.5)
    n = int(round(2.5 / p.spacing))
    assert np.allclose(r.deviation, brute_force(p.distance, p.height, n), atol=1e-15)


def test_positions_spanning_a_gap_are_not_evaluated(tmp_path):
    rows = ["distance,elevation"] + [f"{0.1 * i:.1f},{'' if 100 <= i < 110 else 0.0}" for i in range(300)]
    (tmp_path / "p.csv").write_text("\n".join(rows) + "\n")
    m = read_profile(tmp_path / "p.csv")
    r = straightedge(m, 2.0)
    spans = (r.position + r.length > 9.9) & (r.position < 11.0)
    assert np.all(np.isnan(r.deviation[spans])) and np.all(r.deviation[~spans] == 0)


def test_lengths_with_units_and_bad_values():
    assert length_value("12 ft", "length") == pytest.approx(3.6576)
    assert length_value("0.25 in", "limit") == pytest.approx(0.00635)
    assert length_value("3.5", "length") == 3.5
    p = runway.sine(0.01, 5.0, 20.0)
    with pytest.raises(ValueError, match="length"):
        straightedge(p, "12 kg")
    with pytest.raises(ValueError, match="two samples"):
        straightedge(p, 0.01)
    with pytest.raises(ValueError, match="longer than the profile"):
        straightedge(p, 100.0)
