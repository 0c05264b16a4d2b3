"""Taxi runs: the bump under each tyre in closed form, the wheelbase delay, and the ISO 8608 level
of a random run."""

import re
from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.active.runs import Run, bump_run, default_runs, rough_run, roughness_level, run_from_profile
from aircraft_ss.excitation import profiles
from aircraft_ss.excitation.inputs import runway_geometry
from aircraft_ss.model.shipped import load_model, paper_model

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bicycle(tmp_path_factory):
    text = (ROOT / "docs" / "model-format.md").read_text(encoding="utf-8")
    path = tmp_path_factory.mktemp("runs") / "bicycle.toml"
    path.write_text(re.search(r"```toml\n(.*?)```", text, re.S).group(1), encoding="utf-8")
    return load_model(path)


def test_iso8608_class_levels():
    # ISO 8608: class means of G_d(n0) at n0 = 0.1 cycle/m, 16e-6 m^3 for A, times 4 per class
    for i, c in enumerate("ABCDEFGH"):
        assert roughness_level(c) == pytest.approx(16e-6 * 4 ** i, rel=1e-12)
    assert roughness_level(3e-4) == 3e-4
    with pytest.raises(ValueError):
        roughness_level(-1.0)


@pytest.mark.parametrize("which", ["paper", "bicycle"])
def test_bump_under_each_tyre_is_the_one_minus_cosine_delayed_by_its_distance(which, bicycle):
    model = paper_model() if which == "paper" else bicycle
    H, L, V, s0 = 0.04, 5.0, 8.0, 1.5
    run = bump_run(model, height=H, length=L, speed=V, start=s0, duration=4.0, dt=1e-3)
    geom = runway_geometry(model)
    behind = geom.x - geom.x.min()                  # distance of each tyre behind the leading one (m)
    assert isinstance(run, Run) and run.ground_inputs == tuple(model.ground_inputs)
    for row, g in enumerate(run.ground_inputs):
        d = behind[list(geom.inputs).index(g)]
        s = V * run.time - d - s0
        expected = np.where((s >= 0) & (s <= L), H / 2 * (1 - np.cos(2 * np.pi * s / L)), 0.0)
        # the profile is sampled every DEFAULT_SPACING and interpolated linearly: the error of a
        # chord is at most max|h''| dx^2 / 8 = (H / 2) (2 pi / L)^2 dx^2 / 8
        dx = profiles.DEFAULT_SPACING
        bound = H / 2 * (2 * np.pi / L) ** 2 * dx ** 2 / 8
        np.testing.assert_allclose(run.inputs[row], expected, atol=1.01 * bound)
        # the area under each tyre's bump: H L / (2 V), in m*s
        assert np.trapezoid(run.inputs[row], run.time) == pytest.approx(H * L / (2 * V), rel=1e-4)


def test_run_from_profile_holds_the_last_height_and_names_the_run(bicycle):
    ramp = profiles.ramp(0.1, 2.0, start=0.5)
    run = run_from_profile(bicycle, ramp, 5.0, duration=6.0, dt=5e-3, name="ramp")
    assert run.name == "ramp" and run.time.size == 1200
    np.testing.assert_allclose(run.inputs[:, -1], 0.1, rtol=1e-12)   # every tyre past the ramp
    assert "ramp" in str(run) and "at 5 m/s" in str(run)


def test_rough_run_mains_follow_the_nose_by_the_wheelbase_and_have_the_iso_level():
    model = paper_model()
    V, T, dt = 10.0, 30.0, 2e-3
    run = rough_run(model, "C", speed=V, duration=T, dt=dt, seed=11)
    geom = runway_geometry(model)
    behind = dict(zip(geom.inputs, geom.x - geom.x.min()))
    lead = min(behind, key=behind.get)
    r = dict(zip(run.ground_inputs, run.inputs))
    for g, d in behind.items():
        if g == lead:
            continue
        late = run.time >= d / V
        np.testing.assert_allclose(r[g][late], np.interp(run.time[late] - d / V, run.time, r[lead]),
                                   atol=2e-3 * np.abs(r[lead]).max())
    assert np.array_equal(*[r[g] for g in behind if behind[g] > 0][:2])     # one track: both mains alike
    # the nose's mean square: the sum over the harmonics of G_d(n) dn, G_d = G_d(n0) (n / n0)^-2
    length = V * T + 1.0
    N = round(length / 0.05) + 1
    dn = 1 / (N * 0.05)
    n = np.arange(1, N // 2 + 1) * dn
    n = n[(n >= 0.011) & (n <= 2.83)]
    expected = np.sum(256e-6 * (n / 0.1) ** -2 * dn)
    assert np.var(r[lead]) == pytest.approx(expected, rel=0.03)
    assert run.name == "iso8608_C"


def test_default_runs_and_refusals(bicycle):
    bump, rough = default_runs(bicycle, dt=5e-3)
    assert (bump.name, rough.name) == ("bump", "iso8608_C")
    assert bump.speed == rough.speed == 10.0
    assert bump.inputs.max() == pytest.approx(0.05, rel=1e-6)
    with pytest.raises(ValueError, match="at least 10 time steps"):
        bump_run(bicycle, duration=0.01, dt=2e-3)
    with pytest.raises(ValueError, match="speed"):
        bump_run(bicycle, speed=0.0)
    with pytest.raises(ValueError):
        rough_run(bicycle, "Z")
