"""The shared argument checks: what each accepts, what it refuses, and what the message names."""

import math

import numpy as np
import pytest

from aircraft_ss import _checks


@pytest.mark.parametrize("value", ["1.0", b"1", True, None, [1.0, 2.0], object()])
def test_number_refuses_what_is_not_one_number_and_names_argument_and_unit(value):
    with pytest.raises(ValueError, match=r"^stroke must be a number \(m\)"):
        _checks.number("stroke", value, "m")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_number_refuses_non_finite(value):
    with pytest.raises(ValueError, match="must be finite"):
        _checks.number("stroke", value, "m")


def test_number_accepts_numpy_scalars_and_ints_as_float():
    for v in (np.float32(0.25), np.int64(3), 7):
        out = _checks.number("x", v, "m")
        assert type(out) is float and out == float(v)


@pytest.mark.parametrize("value", [0.0, -1e-300, math.nan, -math.inf, math.inf])
def test_positive_refuses_zero_negative_and_non_finite_with_one_message(value):
    with pytest.raises(ValueError, match=r"^speed must be finite and > 0 m/s"):
        _checks.positive("speed", value, "m/s")


def test_positive_and_non_negative_boundaries():
    assert _checks.positive("x", 5e-324, "m") == 5e-324      # the smallest positive double
    assert _checks.non_negative("x", 0, "m") == 0.0
    assert _checks.non_negative("x", -0.0, "m") == 0.0
    with pytest.raises(ValueError, match=">= 0"):
        _checks.non_negative("x", -5e-324, "m")
    with pytest.raises(ValueError, match="must be a number"):
        _checks.positive("x", "3", "m")                      # type error keeps its own message


def test_check_speed_is_positive_in_metres_per_second():
    assert _checks.check_speed(np.float64(12.5)) == 12.5
    with pytest.raises(ValueError, match=r"speeds\[3\] must be finite and > 0 m/s"):
        _checks.check_speed(-1.0, name="speeds[3]")


def test_singular_stiffness_threshold_and_broadcasting():
    big = 4.0e4
    at = [_checks.SINGULAR_K * big, big]
    above = [_checks.SINGULAR_K * big * 10, big]
    assert bool(_checks.singular_stiffness(at))
    assert not bool(_checks.singular_stiffness(above))
    assert bool(_checks.singular_stiffness([1.0, np.nan]))
    stacked = _checks.singular_stiffness(np.array([at, above, [0.0, 0.0]]))
    assert stacked.tolist() == [True, False, True]


def test_singular_stiffness_finds_a_free_body_of_a_real_chain():
    # two masses joined by one spring and free in space: a rigid-body mode at omega^2 = 0,
    # and the relative mode at k (1/m1 + 1/m2)
    import scipy.linalg

    k, m1, m2 = 1.0e5, 10.0, 40.0
    K = np.array([[k, -k], [-k, k]])
    M = np.diag([m1, m2])
    w2 = scipy.linalg.eigh(K, M, eigvals_only=True)
    assert w2[-1] == pytest.approx(k * (1 / m1 + 1 / m2))
    assert bool(_checks.singular_stiffness(w2))
    K[0, 0] += k                                             # ground the first mass
    assert not bool(_checks.singular_stiffness(scipy.linalg.eigh(K, M, eigvals_only=True)))


def test_frequencies_sorted_1d_and_refusals():
    assert _checks.frequencies(2.0).shape == (1,)
    np.testing.assert_array_equal(_checks.frequencies([3.0, -1.0, 2.0]), [-1.0, 2.0, 3.0])
    for bad, msg in (([1j], "real"), ([[1.0, 2.0]], "1-D"), ([], "at least one"),
                     ([1.0, np.inf], "finite"), (["a"], "real scalar")):
        with pytest.raises(ValueError, match=msg):
            _checks.frequencies(bad, name="w")
    with pytest.raises(ValueError, match="w must be >= 0 rad/s"):
        _checks.frequencies([1.0, -0.5], name="w", non_negative=True)


def test_uniform_grid_step_and_every_refusal():
    x, step = _checks.uniform_grid("d", np.linspace(2.0, 5.0, 31), "m")
    assert step == pytest.approx(0.1, rel=1e-15)
    assert x.dtype == float
    # a jitter just inside the tolerance passes, just outside fails
    g = np.arange(11.0)
    g[5] += 0.5 * _checks.UNIFORM_RTOL
    _checks.uniform_grid("d", g, "m")
    g[5] += 2 * _checks.UNIFORM_RTOL
    with pytest.raises(ValueError, match="step 4 is .*resample"):
        _checks.uniform_grid("d", g, "m", hint="resample")
    for bad, msg in (([0.0], "at least 2"), ([[0.0, 1.0]], "1-D array"), ([0.0, np.nan], r"d\[1\]"),
                     ([0.0, 1.0, 1.0], "strictly increasing; step 1"), ([0j, 1j], "real"),
                     (["a", "b"], "numbers")):
        with pytest.raises(ValueError, match=msg):
            _checks.uniform_grid("d", bad, "m")


def test_time_grid_takes_one_row_and_checks_duration():
    t, dt = _checks.time_grid("t", np.linspace(0.0, 1.0, 11)[None, :])
    assert t.shape == (11,) and dt == pytest.approx(0.1)
    _checks.time_grid("t", np.linspace(0.0, 1.0, 11), minimum_duration=1.0)   # exactly long enough
    with pytest.raises(ValueError, match="spans 1 s, shorter than the 1.01 s"):
        _checks.time_grid("t", np.linspace(0.0, 1.0, 11), minimum_duration=1.01)


def test_flag_text_identifier():
    assert _checks.flag("f", np.bool_(True)) is True
    for bad in (0, 1, "yes", None):
        with pytest.raises(ValueError, match="f must be True or False"):
            _checks.flag("f", bad)
    assert _checks.text("label", None) is None
    with pytest.raises(ValueError, match="label must be a non-empty string"):
        _checks.text("label", None, allow_none=False)
    with pytest.raises(ValueError, match="label must be a non-empty string"):
        _checks.text("label", "")
    assert _checks.identifier("n", "lqr_2") == "lqr_2"
    for bad in ("2lqr", "a-b", "", 3):
        with pytest.raises(ValueError, match="n: must be an identifier"):
            _checks.identifier("n", bad)


def test_text_table_columns_align_and_rule_spans_the_header():
    out = _checks.text_table(("a", "long title"), [("12345", "x"), ("1", "yy")]).splitlines()
    assert len(out) == 4
    assert set(out[1]) == {"-"} and len(out[1]) == len(out[0])
    assert len({len(line) for line in out}) == 1                 # every line as wide
    # right-aligned: each cell ends where its column ends
    end_a = out[0].index("a") + 1
    assert out[0].index("a") + 1 == max(len("a"), len("12345"))
    assert out[2][:end_a] == "12345" and out[3][:end_a].strip() == "1"
    assert out[2].endswith("x") and out[3].endswith("yy")
