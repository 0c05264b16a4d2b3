"""Hypothesis properties of random model files, gear laws and runways (issue 25).

Random beam fuselages on two gears, random occupant chains, random oleo struts and
random runway profiles: symmetry and positive definiteness, static equilibrium, the
stiff-beam limit (the rigid counterpart),
rigid translation, the linearisation of the nonlinear plant, the drop-test energy
balance, chains derived as declared.

Examples per property: the ``ci`` profile runs 200, the ``dev`` profile 25. CI
(``CI`` set in the environment, as ``.ci/run`` runs) takes ``ci``, a developer's
run ``dev``; ``AIRCRAFT_SS_HYPOTHESIS=ci`` or ``=dev`` chooses either.
"""

import os
import warnings

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from aircraft_ss.exceptions import ModelError  # noqa: E402
from aircraft_ss.model import Model  # noqa: E402
from aircraft_ss.model.reader import parse_description  # noqa: E402

settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=25, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
profile = settings.get_profile(os.environ.get("AIRCRAFT_SS_HYPOTHESIS", "ci" if os.environ.get("CI") else "dev"))


def _gear(i, point, k, c, m):
    return (f'[bodies.t{i}]\nmass = "{m!r} kg"\n[links.s{i}]\ntop = "{point}"\nbottom = "t{i}"\n'
            f'k = "{k!r} N/m"\nc = "{c!r} N*s/m"\n[links.ty{i}]\ntop = "t{i}"\n'
            f'bottom = "ground:r{i}"\nk = "{10 * k!r} N/m"\nc = "0 N*s/m"\n')


def _point(name, x):
    """A fuselage point ``x`` m aft of the reference (forward where negative)."""
    where = "" if x == 0 else f'aft = "{x!r} m"\n' if x > 0 else f'forward = "{-x!r} m"\n'
    return f"[points.{name}]\n{where}"


@st.composite
def beam_models(draw):
    """A free-free beam of 2-6 elements, random stiffness and mass, on two gears."""
    n_el = draw(st.integers(2, 6))
    length = draw(st.floats(5.0, 40.0))
    xs = [float(x) for x in np.linspace(-length / 3, 2 * length / 3, n_el + 1)]
    EI = [10.0 ** draw(st.floats(7.0, 10.0)) for _ in range(n_el)]
    mpl = [10.0 ** draw(st.floats(1.5, 3.5)) for _ in range(n_el)]
    a, b = sorted(draw(st.lists(st.floats(0.05, 0.95), min_size=2, max_size=2, unique=True)))
    pa, pb = float(xs[0] + a * length), float(xs[0] + b * length)
    if pb - pa < 0.05 * length:
        pb = min(pa + 0.05 * length, xs[-1])
    q = chr(34)
    text = ('[model]\nname = "beam"\n[fuselage]\nbeam = "b"\n[beams.b]\n'
            + f'aft = [{", ".join(q + f"{x!r} m" + q for x in xs)}]\n'
            + f'EI = [{", ".join(chr(34) + f"{e!r} N*m^2" + chr(34) for e in EI)}]\n'
            + f'mass_per_length = [{", ".join(chr(34) + f"{m!r} kg/m" + chr(34) for m in mpl)}]\n'
            + _point("p", pa) + _point("q", pb)
            + _gear(1, "p", 10.0 ** draw(st.floats(5.0, 6.5)), 1e4, 100.0)
            + _gear(2, "q", 10.0 ** draw(st.floats(5.0, 6.5)), 1e4, 100.0))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return Model(parse_description(text, "<beam>"))


@profile
@given(beam_models())
def test_random_beams_symmetric_definite_and_rigidly_lifted(model):
    for A in (model.M, model.K):
        assert (A == A.T).all()
    np.linalg.cholesky(model.M)
    np.linalg.cholesky(model.K)
    # a uniform runway rise lifts every deflection by it and turns no rotation
    x = np.linalg.solve(model.K, model.K_r.sum(axis=1))
    rotational = {b.name for b in model.description.bodies if b.rotational}
    expect = np.array([0.0 if d in rotational else 1.0 for d in model.dofs])
    np.testing.assert_allclose(x, expect, atol=1e4 * np.linalg.cond(model.K) * np.finfo(float).eps)
    modes = model.modes()
    S = modes.shapes
    np.testing.assert_allclose(S.T @ model.M @ S, np.eye(model.n), atol=1e-8)


@st.composite
def seated_chains(draw):
    """A fuselage on two tyres with a seat point, and a chain of 1-5 bodies on the seat."""
    n = draw(st.integers(1, 5))
    mass = [10.0 ** draw(st.floats(0.0, 2.0)) for _ in range(n)]
    k = [10.0 ** draw(st.floats(3.0, 6.0)) for _ in range(n)]
    lines = ['[model]\nname = "seat"\n[fuselage]\nbounce = "z"\npitch = "th"\n',
             '[bodies.z]\nmass = "5000 kg"\n[bodies.th]\ninertia = "5e4 kg*m^2"\n',
             '[points.seat_mount]\nforward = "3 m"\n[points.front]\nforward = "5 m"\n'
             '[points.back]\naft = "2 m"\n', _gear(1, "front", 3e5, 1e4, 50.0), _gear(2, "back", 6e5, 2e4, 100.0)]
    names = [f"c{i}" for i in range(n)]
    for i, name in enumerate(names):
        below = "seat_mount" if i == 0 else names[i - 1]
        lines.append(f'[bodies.{name}]\nmass = "{mass[i]!r} kg"\n[links.l{i}]\ntop = "{name}"\n'
                     f'bottom = "{below}"\nk = "{k[i]!r} N/m"\nc = "100 N*s/m"\n')
    return "".join(lines), names


@profile
@given(seated_chains(), st.data())
def test_random_chains_are_derived_whole_and_a_partial_declaration_is_refused(chain, data):
    text, names = chain
    model = Model(parse_description(text, "<seat>"))
    occ = model.topology.occupant()
    assert occ.bodies == tuple(names) and occ.point == "seat_mount" and occ.head == names[-1]
    declared = text + (f'[occupants.pilot]\nbodies = [{", ".join(chr(34) + b + chr(34) for b in names)}]\n'
                       'point = "seat_mount"\n')
    assert Model(parse_description(declared, "<seat>")).topology.occupant().bodies == tuple(names)
    if len(names) > 1:
        k = data.draw(st.integers(1, len(names) - 1))
        partial = text + (f'[occupants.pilot]\nbodies = [{", ".join(chr(34) + b + chr(34) for b in names[:k])}]\n'
                          'point = "seat_mount"\n')
        with pytest.raises(ModelError, match=rf"bodies {', '.join(names[k:])} hang on the occupant's body"):
            Model(parse_description(partial, "<seat>"))


@profile
@given(st.floats(1e4, 5e5), st.floats(0.5, 2.0), st.floats(0.0, 1.5))
def test_random_oleo_laws_carry_their_load_with_their_stiffness(load, log_k, log_c):
    from aircraft_ss.model.gearlaws import calibrate_oleo

    # stiffness from 3 to 100 per metre of load, damping above the seal friction's slope
    stiffness, damping = load * 10.0 ** log_k, load * 10.0 ** log_c
    strut = calibrate_oleo(load, stiffness, damping)
    s = strut.static_stroke(load)
    assert 0 < s < strut.stroke
    assert strut.gas_force(s) == pytest.approx(load, rel=1e-9)
    h = 1e-6 * strut.stroke
    slope = (strut.gas_force(s + h) - strut.gas_force(s - h)) / (2 * h)
    assert strut.stiffness(s) == pytest.approx(slope, rel=1e-5)
    assert strut.stiffness(s) == pytest.approx(stiffness, rel=1e-6)


@settings(parent=profile, max_examples=min(profile.max_examples, 8))         # 1.4 s each under load
@given(st.floats(0.5, 3.0), st.floats(0.5, 1.0))
def test_random_drops_balance_their_energy(sink_rate, lift):
    from aircraft_ss.model.gearlaws import Tyre, calibrate_oleo
    from aircraft_ss.nonlinear.droptest import drop_test

    strut = calibrate_oleo(80e3, 700e3, 150e3)
    test = drop_test(strut, Tyre(1.5e6, 4e3), 80e3 / 9.81, 100.0, sink_rate, lift=lift, duration=0.3)
    assert abs(test.energy_error) < 1e-3


@st.composite
def profiles(draw):
    from aircraft_ss.excitation.profiles import Profile

    n = draw(st.integers(2, 200))
    spacing = draw(st.floats(0.01, 0.5))
    heights = draw(st.lists(st.floats(-0.1, 0.1), min_size=n, max_size=n))
    return Profile(np.arange(n) * spacing, heights)


@profile
@given(profiles())
def test_random_profiles_are_read_back_at_their_samples(p):
    np.testing.assert_array_equal(p.height_at(p.distance), p.height)
    mid = p.distance[:-1] + p.spacing / 2
    # the interpolation weight (x - x_k) / (x_k+1 - x_k) rounds to about n eps (x up to n samples
    # of spacing), times the step in height it weighs
    step = np.abs(np.diff(p.height)).max(initial=0.0)
    tol = 4 * np.finfo(float).eps * len(p.distance) * step + 1e-300
    np.testing.assert_allclose(p.height_at(mid), (p.height[:-1] + p.height[1:]) / 2, rtol=0, atol=tol)


_PLANTS = {}


def _plant(which="paper"):
    """The ground plant of the paper model or of a fixture model that is not the paper's (cached)."""
    from aircraft_ss.nonlinear import GroundPlant

    if which not in _PLANTS:
        if which == "paper":
            from aircraft_ss import paper_model

            model = paper_model()
        else:
            from conftest import BEAM_CABIN_TOML, TURBOPROP_TOML, model_from_toml

            model = model_from_toml({"turboprop": TURBOPROP_TOML, "beam_cabin": BEAM_CABIN_TOML}[which], which)
        plant = GroundPlant(model)
        _PLANTS[which] = plant, plant.iosystem(), model.to_statespace()
    return _PLANTS[which]


def _central_jacobians(f, x0, u0, hx, hu):
    """``df/dx`` and ``df/du`` of ``f(x, u)`` at ``(x0, u0)`` by central differences of steps hx, hu."""
    fx = np.column_stack([(f(x0 + e, u0) - f(x0 - e, u0)) / (2 * h)
                          for h, e in ((hx, hx * v) for v in np.eye(len(x0)))])
    fu = np.column_stack([(f(x0, u0 + e) - f(x0, u0 - e)) / (2 * h)
                          for h, e in ((hu, hu * v) for v in np.eye(len(u0)))])
    return fx, fu


def _assert_rows_close(got, want, rtol, what):
    """Each row within ``rtol`` of that row's largest entry (rows carry different units)."""
    scale = np.maximum(np.abs(want).max(axis=1, initial=0.0), 1e-300)[:, None]
    bad = np.abs(got - want) > rtol * scale
    assert not bad.any(), (f"{what}[{tuple(int(i) for i in np.argwhere(bad)[0])}]: "
                           f"{got[bad][0]!r} against {want[bad][0]!r}")


@profile
@given(st.floats(-0.05, 0.05), st.sampled_from(["paper", "turboprop", "beam_cabin"]))
def test_the_nonlinear_plant_rests_on_any_level_runway_and_linearises_to_the_model(height, which):
    plant, sys, lin = _plant(which)
    m = plant.model
    n = m.n
    ng, na = len(m.ground_inputs), len(m.actuators)
    r = np.full((1, ng), height)
    # a level runway at any height: the plant lifted rigidly by it is in equilibrium
    y = np.zeros((1, 2 * n))
    y[0, :n] = height * plant.rise
    xdd, _ = plant.accelerations(y, r, np.zeros_like(r))
    assert np.abs(xdd).max() < 1e-9 * max(1.0, np.abs(plant._c0).max())     # of the static accelerations
    # linearised there, the python-control plant is the whole of to_statespace(): A, B, C and D, each
    # row within 1e-6 of its largest entry (the runway-rate inputs, which cancel in contact, give zero
    # columns). Central differences of 1e-9: the orifice damping c_q v |v| differs in compression and
    # rebound, a kink at v = 0 that leaves central differences an error of order (c_q v) / c, 5e-6 at
    # 1e-6; rounding at 1e-9 stays near 1e-8 of a row.
    x0 = np.r_[height * plant.rise, -plant.F @ r[0]]      # at rest: x' = 0, so x' - M^-1 C_r r = -F r
    u0 = np.r_[r[0], np.zeros(na), np.zeros(ng)]
    hx, hu = 1e-9, 1e-9
    A, B = _central_jacobians(lambda x, u: sys.updfcn(0.0, x, u, {}), x0, u0, hx, hu)
    C, D = _central_jacobians(lambda x, u: sys.outfcn(0.0, x, u, {})[:lin.noutputs], x0, u0, hx, hu)
    k = ng + na
    for name, got, want in (("A", A, lin.A), ("B", B[:, :k], lin.B), ("C", C, lin.C), ("D", D[:, :k], lin.D)):
        _assert_rows_close(got, np.asarray(want), 1e-6, name)
    scale = max(np.abs(lin.A).max(), np.abs(lin.B).max())
    assert np.abs(B[:, k:]).max() < 1e-6 * scale and np.abs(D[:, k:]).max() < 1e-6 * np.abs(lin.D).max(initial=1.0)


@profile
@given(st.integers(2, 6), st.floats(5.0, 20.0), st.floats(100.0, 1000.0), st.floats(0.05, 0.45),
       st.floats(0.55, 0.95), st.floats(5.0, 6.5), st.floats(5.0, 6.5))
def test_a_stiff_beam_converges_to_its_rigid_counterpart(n_el, length, mpl, a, b, log_k1, log_k2):
    from aircraft_ss.model.shipped import rigid_counterpart

    q = chr(34)
    xs = [float(x) for x in np.linspace(-length / 2, length / 2, n_el + 1)]   # centre of mass at 0
    pa, pb = xs[0] + a * length, xs[0] + b * length
    EI = 1e4 * mpl * length ** 4                  # bending about 2e3 rad/s, gears about 10 rad/s
    text = ('[model]\nname = "beam"\n[fuselage]\nbeam = "b"\n[beams.b]\n'
            + f'aft = [{", ".join(q + f"{x!r} m" + q for x in xs)}]\n'
            + f'EI = "{EI!r} N*m^2"\nmass_per_length = "{mpl!r} kg/m"\n'
            + _point("p", pa) + _point("q", pb)
            + _gear(1, "p", 10.0 ** log_k1, 1e3, 100.0) + _gear(2, "q", 10.0 ** log_k2, 1e3, 100.0))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        desc = parse_description(text, "<beam>")
        flexible = Model(desc).modes().omega
        rigid = Model(rigid_counterpart(desc)).modes().omega
    # the rigid model's modes are the beam's below its bending, to (omega / omega_bend)^2
    # (omega_bend: the first mode the rigid model does not have)
    bend = flexible[rigid.size]
    assert bend > 3 * rigid.max()
    rel = np.abs(flexible[:rigid.size] - rigid) / rigid
    assert np.all(rel <= 2 * (rigid / bend) ** 2 + 1e-9), (rel, (rigid / bend) ** 2)
