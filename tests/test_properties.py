"""Property tests on random valid models (hypothesis).

Models: the paper model with every parameter scaled by a random factor
(masses, stiffnesses and dampings by 10^[-1, 1], lengths by 2^[-1, 1]), and
random chains of 1-5 bodies on a spring to the ground. Invariants that must
hold for every valid model: bitwise symmetry of M, C, K; positive definite M
and K; mass-normalised modes; a uniform runway rise lifting everything by
exactly that much; a stable damped plant; and the fast responses agreeing
with python-control within the bound they state
(:data:`aircraft_ss.algorithms.fastresponse.AGREEMENT`, with ``NEAR_POLE`` and ``SPREAD``).
"""

import warnings

import control
import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
import scipy.linalg  # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from aircraft_ss import paper_model  # noqa: E402
from aircraft_ss.algorithms.fastresponse import (  # noqa: E402
    AGREEMENT,
    NEAR_POLE,
    SPREAD,
    SPREAD_MAX,
    eigenvalue_spread,
    modal_forced_response,
    modal_frequency_response,
)
from aircraft_ss.model import Model  # noqa: E402
from aircraft_ss.model.reader import parse_description  # noqa: E402

# fast and reproducible: a few derandomized examples per property (no global profile, so
# other hypothesis tests keep their own settings)
ci = settings(max_examples=12, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow])

_PAPER = paper_model()
_PATHS = list(_PAPER.description.parameters)


@st.composite
def paper_variants(draw):
    """The paper model with every parameter scaled by its own random factor."""
    values = {}
    for path in _PATHS:
        p = _PAPER.description.parameters[path]
        if p.dimension == "length":
            f = 2.0 ** draw(st.floats(-1.0, 1.0))
        else:
            f = 10.0 ** draw(st.floats(-1.0, 1.0))
        values[path] = p.value * f
    # lengths shared by a symbol (both main gears aft) must stay equal
    for paths in _PAPER.description.symbols.values():
        for q in paths[1:]:
            values[q] = values[paths[0]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return _PAPER.with_values(**values)


@st.composite
def chains(draw):
    """A chain ground - b0 - b1 - ... of 1-5 bodies, random masses, springs, dampers."""
    n = draw(st.integers(1, 5))
    mass = [10.0 ** draw(st.floats(-1.0, 3.0)) for _ in range(n)]
    k = [10.0 ** draw(st.floats(2.0, 7.0)) for _ in range(n)]
    c = [10.0 ** draw(st.floats(0.0, 4.0)) for _ in range(n)]
    lines = ["[model]", 'name = "chain"', "[bodies]"]
    lines += [f'b{i} = {{ mass = "{mass[i]!r} kg" }}' for i in range(n)]
    lines += ["[links]"]
    for i in range(n):
        bottom = "ground:r" if i == 0 else f"b{i - 1}"
        lines.append(f'l{i} = {{ top = "b{i}", bottom = "{bottom}", k = "{k[i]!r} N/m", '
                     f'c = "{c[i]!r} N*s/m" }}')
    return Model(parse_description("\n".join(lines), "<chain>"))


models = st.one_of(paper_variants(), chains())


@ci
@given(models)
def test_matrices_bitwise_symmetric_and_positive_definite(model):
    for A in (model.M, model.C, model.K):
        assert (A == A.T).all()
    np.linalg.cholesky(model.M)
    np.linalg.cholesky(model.K)


@ci
@given(models)
def test_modes_are_mass_normalised(model):
    modes = model.modes()
    S = modes.shapes
    n = model.n
    np.testing.assert_allclose(S.T @ model.M @ S, np.eye(n), atol=1e-9)
    Kd = S.T @ model.K @ S
    np.testing.assert_allclose(np.diag(Kd), modes.omega ** 2, rtol=1e-8)


@ci
@given(models)
def test_a_uniform_runway_rise_lifts_everything_by_that_much(model):
    # static response to equal unit steps on every ground input: K x = K_r 1
    x = np.linalg.solve(model.K, model.K_r.sum(axis=1))
    rotational = {b.name for b in model.description.bodies if b.rotational}
    expect = np.array([0.0 if d in rotational else 1.0 for d in model.dofs])
    cond = np.linalg.cond(model.K)
    np.testing.assert_allclose(x, expect, atol=1e3 * cond * np.finfo(float).eps)
    sys = model.to_statespace()
    rise = sys[list(model.dofs), list(model.ground_inputs)].dcgain().reshape(model.n, -1).sum(axis=1)
    np.testing.assert_allclose(rise, expect, atol=1e3 * cond * np.finfo(float).eps)


@ci
@given(models)
def test_passive_damped_plant_is_stable(model):
    poles = model.to_statespace().poles()
    assert poles.real.max() < 0


def _channel_scale(ref):
    """The per-channel scale of ``tests/test_fastresponse.py``'s ``rel_err``."""
    scale = np.max(np.abs(ref), axis=-1, keepdims=True)
    size = scale.max(axis=1, keepdims=True) * scale.max(axis=0, keepdims=True) / scale.max()
    scale = np.maximum(scale, 1e-3 * size)
    return np.where(scale > 0, scale, np.max(np.abs(ref)))


@ci
@given(models, st.booleans(), st.floats(-7.0, -2.0))
def test_fast_frequency_response_agrees_with_python_control(model, damping, log_delta):
    sys = model.to_statespace(damping=damping)
    om = model.modes().omega
    # a broad grid, and frequencies 10^log_delta (relative) beside each undamped frequency
    w = np.unique(np.r_[np.geomspace(0.3 * om[0], 3 * om[-1], 40), om * (1 + 10.0 ** log_delta)])
    ref = np.asarray(control.frequency_response(sys, w, squeeze=False).complex)
    ours = np.asarray(modal_frequency_response(sys, w, squeeze=False).complex)
    lam = np.linalg.eigvals(sys.A)
    delta = np.min(np.abs(1j * w[:, None] - lam[None, :]) / np.maximum(np.abs(lam)[None, :], w[:, None]),
                   axis=1)
    bound = AGREEMENT + NEAR_POLE * np.finfo(float).eps / delta
    assert (np.abs(ours - ref) / _channel_scale(ref) <= bound).all()


@ci
@given(models, st.booleans(), st.floats(3.0, 40.0))
def test_fast_forced_response_agrees_with_python_control(model, damping, steps_per_period):
    sys = model.to_statespace(damping=damping)
    dt = 2 * np.pi / model.modes().omega[-1] / steps_per_period
    t = np.arange(1500) * dt
    rng = np.random.default_rng(0)
    U = np.cumsum(rng.standard_normal((sys.ninputs, t.size)), axis=1) * 1e-3
    ref = control.forced_response(sys, t, U, return_x=True)
    ours = np.asarray(modal_forced_response(sys, t, U).outputs)
    A = np.asarray(sys.A)
    _, Tb = scipy.linalg.matrix_balance(A, permute=True, scale=True, separate=False)
    xb = np.linalg.solve(Tb, np.asarray(ref.states))
    scale = ((np.abs(sys.C) @ np.abs(Tb)).sum(axis=1) * np.abs(xb).max()
             + (np.abs(sys.D) @ np.abs(U)).max(axis=1))
    lam = np.abs(np.linalg.eigvals(A))
    bound = AGREEMENT + SPREAD * np.finfo(float).eps * lam.max() / lam.min()
    assert (np.abs(ours - np.asarray(ref.outputs)).max(axis=1) <= bound * scale).all()


def test_forced_response_bound_on_the_two_known_hard_cases():
    """The two cases the bound is written for: both inside it, and both outside
    the simpler per-output measure (so the normwise form is needed)."""
    cases = [([0.1], [100.0], [1e4], True, 3.0),                 # poles -0.01 and -1e5 1/s
             ([0.1, 1000, 1000, 158.770681, 158.770681],         # stiff undamped chain
              [1e7, 100, 427.426038, 427.426038, 427.426038], [1e4, 3.485, 3.485, 1e4, 1e4],
              False, 10.972)]
    for mass, k, c, damping, per in cases:
        lines = ["[model]", 'name = "chain"', "[bodies]"]
        lines += [f'b{i} = {{ mass = "{m!r} kg" }}' for i, m in enumerate(mass)] + ["[links]"]
        for i in range(len(mass)):
            bottom = "ground:r" if i == 0 else f"b{i - 1}"
            lines.append(f'l{i} = {{ top = "b{i}", bottom = "{bottom}", k = "{k[i]!r} N/m", '
                         f'c = "{c[i]!r} N*s/m" }}')
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)   # its slowest mode: 1.4e-6, said so
            model = Model(parse_description("\n".join(lines), "<chain>"))
        sys = model.to_statespace(damping=damping)
        t = np.arange(1500) * 2 * np.pi / model.modes().omega[-1] / per
        U = np.cumsum(np.random.default_rng(0).standard_normal((1, t.size)), axis=1) * 1e-3
        ref = control.forced_response(sys, t, U, return_x=True)
        ours = np.asarray(modal_forced_response(sys, t, U, method="modal").outputs)
        A = np.asarray(sys.A)
        if eigenvalue_spread(np.linalg.eigvals(A)) > SPREAD_MAX:      # 'auto' switches
            auto = np.asarray(modal_forced_response(sys, t, U).outputs)
            np.testing.assert_array_equal(auto, np.asarray(ref.outputs))
        _, Tb = scipy.linalg.matrix_balance(A, permute=True, scale=True, separate=False)
        xb = np.linalg.solve(Tb, np.asarray(ref.states))
        scale = ((np.abs(sys.C) @ np.abs(Tb)).sum(axis=1) * np.abs(xb).max()
                 + (np.abs(sys.D) @ np.abs(U)).max(axis=1))
        lam = np.abs(np.linalg.eigvals(A))
        err = np.abs(ours - np.asarray(ref.outputs)).max(axis=1)
        assert (err <= (AGREEMENT + SPREAD * np.finfo(float).eps * lam.max() / lam.min()) * scale).all()
        own = np.abs(np.asarray(ref.outputs)).max(axis=1)
        assert (err / own).max() > AGREEMENT          # per output, 1e-9 does not hold


@pytest.mark.xfail(strict=True, reason="known limit of the modal route, documented at "
                   "aircraft_ss.algorithms.fastresponse.AGREEMENT: a lightly damped pole of a very stiff chain")
def test_modal_frequency_response_near_a_lightly_damped_pole_of_a_stiff_chain():
    mass = [0.1, 665.4775043283998, 665.4775043283998, 1000.0, 0.1]
    k = [1e7, 1e7, 100.0, 573.4284684489274, 1e7]
    c = [1.0, 1.0, 1.0, 7.217475013663623, 1e4]
    lines = ["[model]", 'name = "chain"', "[bodies]"]
    lines += [f'b{i} = {{ mass = "{m!r} kg" }}' for i, m in enumerate(mass)] + ["[links]"]
    for i in range(len(mass)):
        bottom = "ground:r" if i == 0 else f"b{i - 1}"
        lines.append(f'l{i} = {{ top = "b{i}", bottom = "{bottom}", k = "{k[i]!r} N/m", '
                     f'c = "{c[i]!r} N*s/m" }}')
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        sys = Model(parse_description("\n".join(lines), "<chain>")).to_statespace()
    w = np.array([86.70282674773398])
    ref = np.asarray(control.frequency_response(sys, w, squeeze=False).complex)
    solve = np.asarray(modal_frequency_response(sys, w, squeeze=False, method="solve").complex)
    assert np.abs(solve - ref).max() <= 1e-9 * np.abs(ref).max()      # the direct route is right
    ours = np.asarray(modal_frequency_response(sys, w, squeeze=False).complex)
    i = sys.output_labels.index("b4_ddot")
    assert abs(ours[i, 0, 0] - ref[i, 0, 0]) <= AGREEMENT * abs(ref[i, 0, 0])
