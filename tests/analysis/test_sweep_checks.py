"""The sweep's geometry checks: once per distinct geometry, and still protective.

A free body (a motion that deflects no link) depends on the geometry alone;
:func:`aircraft_ss.sweeps.sweep` tests each distinct geometry once. A swept
length that does free a body must still be caught, in every variant that has
it; stiffnesses and masses, which cannot free a body, must cost one test.
"""

import numpy as np
import pytest

from aircraft_ss.analysis import sweeps as sweeps_module
from aircraft_ss.analysis.sweeps import _distinct_rows, sweep
from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.core import Model
from aircraft_ss.model.reader import parse_description

# A bar on two springs, both ahead of the centre of gravity: its bounce and
# pitch are held while the two mounts are apart, and free (a rotation about
# the common point) when they coincide.
BAR = """
[model]
name = "bar"

[fuselage]
bounce = "y_f"
pitch = "theta"

[bodies.y_f]
mass = "1000 kg"

[bodies.theta]
inertia = "2000 kg*m^2"

[bodies.y_s]
mass = "80 kg"

[points.front]
forward = "3 m"

[points.rear]
forward = "1 m"
symbols = { forward = "l_r" }

[points.seat_mount]
forward = "2 m"

[links.front_spring]
top = "front"
bottom = "ground:r_f"
k = "100 kN/m"
c = "1 kN*s/m"

[links.rear_spring]
top = "rear"
bottom = "ground:r_r"
k = "200 kN/m"
c = "1 kN*s/m"

[links.seat]
top = "y_s"
bottom = "seat_mount"
k = "30 kN/m"
c = "0.5 kN*s/m"
"""


@pytest.fixture(scope="module")
def bar():
    return Model(parse_description(BAR, "bar.toml"))


def test_a_swept_length_that_frees_a_body_is_caught_in_every_variant(bar):
    # rear mount moved onto the front one (3 m forward) in variants 1 and 3
    with pytest.raises(ModelError, match=r"sweep variant 1 \(l_r=3\): the model has a free body"
                                         r".*also invalid: variants 3\)"):
        sweep(bar, {"l_r": [1.0, 3.0, 2.0, 3.0, 0.5]}, track=False)
    # and not where the mounts are apart, however close
    r = sweep(bar, {"l_r": [1.0, 2.999, 0.5]}, track=False)
    assert (r.omega > 0).all()


def test_geometry_tested_once_when_only_stiffness_and_mass_are_swept(bar, monkeypatch):
    calls = []
    real = sweeps_module.free_motions

    def counting(U):
        calls.append(np.asarray(U).shape[0])
        return real(U)

    monkeypatch.setattr(sweeps_module, "free_motions", counting)
    N = 500
    sweep(bar, {"links.seat.k": np.linspace(1e4, 5e4, N),
                "bodies.y_s.mass": np.linspace(60, 120, N)}, track=False)
    assert calls == [1]
    calls.clear()
    # three distinct lengths among 600 variants: three geometries tested
    sweep(bar, {"l_r": np.tile([1.0, 0.5, 2.0], 200), "links.seat.k": np.linspace(1e4, 5e4, 600)},
          track=False)
    assert calls == [3]


def test_distinct_rows_are_exact():
    rng = np.random.default_rng(3)
    base = rng.standard_normal((4, 6))
    pick = rng.integers(0, 4, 50)
    X = base[pick]
    rep, group = _distinct_rows(X)
    np.testing.assert_array_equal(X[rep[group]], X)
    assert len(rep) == len(set(pick.tolist()))
    # rows that differ in the last bit are different geometries
    Y = X.copy()
    Y[7, 2] = np.nextafter(Y[7, 2], np.inf)
    rep_y, group_y = _distinct_rows(Y)
    np.testing.assert_array_equal(Y[rep_y[group_y]], Y)
    assert len(rep_y) == len(rep) + 1
    # not finite: one group per row, nothing merged
    Y[0, 0] = np.nan
    assert len(_distinct_rows(Y)[0]) == len(Y)
