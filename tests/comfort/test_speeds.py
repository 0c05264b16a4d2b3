"""Comfort against taxi speed: the ISO 8608 class law, and the sweep against one run at a time."""

import re
from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.comfort.iso2631 import comfort_label
from aircraft_ss.comfort.randomrunway import random_runway_rms
from aircraft_ss.comfort.speeds import SpeedSweepResult, comfort_speed_sweep
from aircraft_ss.model.shipped import load_model

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bicycle(tmp_path_factory):
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    path = tmp_path_factory.mktemp("speeds") / "bicycle.toml"
    path.write_text(re.search(r"```toml\n(.*?)```", text, re.S).group(1), encoding="utf-8")
    return load_model(path)


@pytest.fixture(scope="module")
def sweep(bicycle):
    return comfort_speed_sweep(bicycle, classes=("A", "B", "D"), speeds=[4.0, 15.0, 30.0])


def test_each_iso8608_class_doubles_the_rms(sweep):
    # ISO 8608: the displacement PSD G_d(n0) grows by 4 from one class to the next, so every r.m.s.
    # (linear in the profile) by 2; A -> B one step, B -> D two
    np.testing.assert_allclose(sweep.a_w[1] / sweep.a_w[0], 2.0, rtol=1e-12)
    np.testing.assert_allclose(sweep.a_w[2] / sweep.a_w[1], 4.0, rtol=1e-12)
    np.testing.assert_allclose(sweep.head_rms[2] / sweep.head_rms[0], 8.0, rtol=1e-12)


def test_the_sweep_is_random_runway_rms_speed_by_speed(bicycle, sweep):
    for i, c in enumerate(sweep.classes):
        for j, v in enumerate(sweep.speeds):
            one = random_runway_rms(bicycle, c, float(v))
            assert sweep.a_w[i, j] == pytest.approx(one.a_w, rel=1e-9)
            assert sweep.head_rms[i, j] == pytest.approx(one.head_rms, rel=1e-9)


def test_result_labels_text_and_shape(sweep):
    assert isinstance(sweep, SpeedSweepResult)
    assert sweep.a_w.shape == sweep.head_rms.shape == (3, 3)
    assert np.all(sweep.a_w > 0) and sweep.weighting == "Wk" and sweep.occupant == "seat"
    assert sweep.comfort("D", 2) == comfort_label(sweep.a_w[2, 2])
    lines = str(sweep).splitlines()
    assert len(lines) == 2 + 3 and "class A" in lines[1]
    assert float(lines[2].split()[0]) == 4.0


def test_the_weighting_changes_a_w_and_not_the_unweighted_head(bicycle):
    wk = comfort_speed_sweep(bicycle, classes=("C",), speeds=[20.0])
    wd = comfort_speed_sweep(bicycle, classes=("C",), speeds=[20.0], weighting="Wd")
    assert wd.weighting == "Wd"
    assert wd.head_rms[0, 0] == pytest.approx(wk.head_rms[0, 0], rel=1e-12)   # unweighted: the same
    assert wd.a_w[0, 0] != pytest.approx(wk.a_w[0, 0], rel=1e-3)


@pytest.mark.parametrize("kwargs, message", [
    ({"classes": ()}, "at least one"), ({"classes": ("Z",)}, "Z"),
    ({"speeds": []}, "non-empty"), ({"speeds": [5.0, 0.0]}, r"speeds\[1\] must be finite and > 0"),
    ({"speeds": "fast"}, "speeds"), ({"weighting": None}, "not None"),
])
def test_refusals(bicycle, kwargs, message):
    with pytest.raises(ValueError, match=message):
        comfort_speed_sweep(bicycle, **kwargs)
