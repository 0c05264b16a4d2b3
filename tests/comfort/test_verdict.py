"""The band check and the comfort verdict: modes sorted into the weighting's band of maximum
sensitivity, and the verdict's numbers taken from one random-runway run."""

import json
import re
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss.comfort.iso2631 import comfort_label
from aircraft_ss.comfort.verdict import BandCheck, band_check, comfort_verdict
from aircraft_ss.comfort.weightings import band_of_max_sensitivity
from aircraft_ss.model.shipped import load_model

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bicycle(tmp_path_factory):
    # the format's example; its seat (15 kg on 31 N/mm) resonates near sqrt(k/m)/2pi = 7.2 Hz,
    # inside the Wk band
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    path = tmp_path_factory.mktemp("verdict") / "bicycle.toml"
    path.write_text(re.search(r"```toml\n(.*?)```", text, re.S).group(1), encoding="utf-8")
    return load_model(path)


@pytest.fixture(scope="module")
def check(bicycle):
    return band_check(bicycle)


def test_modes_are_split_by_the_band_and_the_band_is_the_weightings(bicycle, check):
    assert isinstance(check, BandCheck)
    lo, hi = check.band
    assert (lo, hi) == band_of_max_sensitivity("Wk", 1.0)
    f = np.sqrt(scipy.linalg.eigh(bicycle.K, bicycle.M, eigvals_only=True)) / (2 * np.pi)
    np.testing.assert_allclose([m["frequency_hz"] for m in check.modes], f, rtol=1e-9)
    inside = tuple(i + 1 for i, fi in enumerate(f) if lo <= fi <= hi)
    assert check.inside == inside
    assert sorted(check.inside + check.outside) == list(range(1, len(f) + 1))
    assert inside, "the example seat should resonate inside the Wk band"
    seat_mode = check.modes[inside[0] - 1]
    assert seat_mode["dominant_dof"] == "y_s"


def test_damped_pairs_in_band_and_the_dominant_share(check):
    lo, hi = check.band
    pairs = [m for m in check.runway.mode_shares if m.kind == "pair"]
    assert set(check.damped_inside) | set(check.damped_outside) == {m.number for m in pairs}
    for m in pairs:
        assert (m.number in check.damped_inside) == (lo <= m.damped_frequency_hz <= hi)
    assert check.dominant.share == max(m.share for m in check.runway.mode_shares)
    text = str(check)
    assert f"from {lo:.2f} to {hi:.2f} Hz" in text and f"a_w = {check.runway.a_w:.3g} m/s^2" in text


def test_a_lower_level_widens_the_band_and_keeps_every_mode_that_was_in(bicycle, check):
    wide = band_check(bicycle, level=0.6)
    assert wide.band[0] < check.band[0] and wide.band[1] > check.band[1]
    assert set(check.inside) <= set(wide.inside)
    np.testing.assert_allclose(wide.runway.a_w, check.runway.a_w, rtol=1e-12)   # the run is the same


def test_verdict_is_json_and_matches_its_check(bicycle):
    v, bc = comfort_verdict(bicycle, roughness_class="B", speed=12.0)
    back = json.loads(json.dumps(v))
    assert back == v
    assert v["roughness_class"] == "B" and v["speed_m_s"] == 12.0 and v["occupant"] == "seat"
    assert v["seat_a_w_m_s2"] == bc.runway.a_w
    assert v["comfort"] == comfort_label(v["seat_a_w_m_s2"])
    assert v["band_hz"] == list(bc.band)
    assert v["undamped_modes_in_band"] == list(bc.inside)
    assert v["dominant_mode"]["number"] == bc.dominant.number


def test_refusals(bicycle):
    with pytest.raises(ValueError, match="not None"):
        band_check(bicycle, weighting=None)
    with pytest.raises(ValueError, match="above the peak gain"):
        band_check(bicycle, level=2.0)
