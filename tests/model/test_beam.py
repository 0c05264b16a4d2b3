"""Euler-Bernoulli beam elements: closed-form beams, invariants, assembly, bad input."""

import numpy as np
import pytest
import scipy.linalg

from aircraft_ss import ModelError
from aircraft_ss.model.assembly import assemble
from aircraft_ss.model.beam import CANTILEVER_BETA_L, FREE_FREE_BETA_L, element_mass, element_stiffness, hermite
from aircraft_ss.model.description import parameter_matrix
from aircraft_ss.model.reader import parse_description

EI, MPL, LENGTH, X0 = 2.0e9, 500.0, 20.0, -8.0


def beam_text(n_el=10, extra="", EI_text=f'"{EI} N*m^2"', mpl_text=f'"{MPL} kg/m"', stations=None):
    xs = np.linspace(X0, X0 + LENGTH, n_el + 1) if stations is None else stations
    st = ", ".join(f"\"{float(x)!r} m\"" for x in xs)
    return (f'[model]\nname = "beam"\n[fuselage]\nbeam = "b"\n[beams.b]\naft = [{st}]\n'
            f'EI = {EI_text}\nmass_per_length = {mpl_text}\n{extra}')


def matrices(text):
    desc = parse_description(text)
    a = assemble(desc)
    return desc, a.M[0], a.K[0]


def omega_closed(beta_l):
    return np.asarray(beta_l) ** 2 * np.sqrt(EI / (MPL * LENGTH**4))


def test_free_free_frequencies_closed_form():
    desc, M, K = matrices(beam_text(10))
    w = np.sqrt(np.abs(scipy.linalg.eigh(K, M, eigvals_only=True)))
    exact = omega_closed(FREE_FREE_BETA_L[:4])
    assert np.all(np.abs(w[2:6] / exact - 1) < 0.005)
    # the error shrinks with the mesh (cubic elements converge like h^4)
    _, M2, K2 = matrices(beam_text(5))
    w2 = np.sqrt(np.abs(scipy.linalg.eigh(K2, M2, eigvals_only=True)))
    assert abs(w2[4] / exact[2] - 1) > 4 * abs(w[4] / exact[2] - 1)
    # consistent mass over-estimates frequencies (Rayleigh-Ritz upper bound)
    assert np.all(w[2:6] >= exact * (1 - 1e-9))


def test_exactly_two_rigid_body_modes_and_psd():
    desc, M, K = matrices(beam_text(8))
    assert np.array_equal(K, K.T) and np.array_equal(M, M.T)
    ev = np.linalg.eigvalsh(K)
    scale = ev.max()
    assert np.all(ev > -1e-12 * scale)
    assert np.sum(np.abs(ev) < 1e-10 * scale) == 2
    assert np.all(np.linalg.eigvalsh(M) > 0)
    # the two null vectors are rigid translation and rotation
    xs = np.array([desc.parameters[s].value for s in desc.beams[0].stations])
    translation = np.zeros(M.shape[0]); translation[0::2] = 1.0
    rotation = np.zeros(M.shape[0]); rotation[0::2] = xs; rotation[1::2] = 1.0
    for r in (translation, rotation):
        assert np.abs(K @ r).max() < 1e-6 * np.abs(K).max()


def test_mass_matrix_moments_exact():
    desc, M, K = matrices(beam_text(7))
    xs = np.array([desc.parameters[s].value for s in desc.beams[0].stations])
    t = np.zeros(M.shape[0]); t[0::2] = 1.0
    p = np.zeros(M.shape[0]); p[0::2] = xs; p[1::2] = 1.0
    x1 = X0 + LENGTH
    assert t @ M @ t == pytest.approx(MPL * LENGTH, rel=1e-13)
    assert t @ M @ p == pytest.approx(MPL * (x1**2 - X0**2) / 2, rel=1e-12)
    assert p @ M @ p == pytest.approx(MPL * (x1**3 - X0**3) / 3, rel=1e-12)


def test_cantilever_and_simply_supported():
    desc, M, K = matrices(beam_text(12))
    n = M.shape[0]
    free = np.arange(2, n)                       # node 1 clamped: w_1 = psi_1 = 0
    w = np.sqrt(scipy.linalg.eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True))
    assert np.all(np.abs(w[:3] / omega_closed(CANTILEVER_BETA_L[:3]) - 1) < 0.005)
    keep = np.array([i for i in range(n) if i not in (0, n - 2)])   # w_1 = w_n = 0
    w = np.sqrt(scipy.linalg.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)], eigvals_only=True))
    assert np.all(np.abs(w[:3] / omega_closed(np.pi * np.arange(1, 4)) - 1) < 0.005)


def test_element_static_tip_deflection():
    # a cantilever of one element under a tip force P deflects P L^3 / (3 EI)
    k = element_stiffness([EI], [LENGTH])[0]
    tip = np.linalg.solve(k[2:, 2:], [1e3, 0.0])
    assert tip[0] == pytest.approx(1e3 * LENGTH**3 / (3 * EI), rel=1e-12)
    assert tip[1] == pytest.approx(1e3 * LENGTH**2 / (2 * EI), rel=1e-12)


def test_hermite_interpolates_rigid_motion_and_cubics():
    s = np.linspace(0, 1, 7)
    L = np.full_like(s, 2.5)
    N = hermite(s, L)
    a, b = 0.3, -0.7                              # w = a + b x (x from node i)
    assert np.allclose(N @ [a, b, a + b * 2.5, b], a + b * s * 2.5)
    m = element_mass([3.0], [2.5])[0]
    # consistent mass = integral of m N^T N
    xg, wg = np.polynomial.legendre.leggauss(6)
    sg = (xg + 1) / 2
    Ng = hermite(sg, np.full_like(sg, 2.5))
    assert np.allclose(m, 3.0 * 2.5 * np.einsum("g,gi,gj->ij", wg / 2, Ng, Ng))


def test_point_on_beam_moves_with_shape_functions():
    text = beam_text(4, extra='[points.p]\naft = "1.3 m"\n[bodies.y]\nmass = "10 kg"\n'
                     '[links.l]\ntop = "y"\nbottom = "p"\nk = "1 N/m"\nc = "0 N*s/m"\n')
    desc = parse_description(text)
    a = assemble(desc)
    xs = np.array([desc.parameters[s].value for s in desc.beams[0].stations])
    e = np.searchsorted(xs, 1.3) - 1
    L = xs[e + 1] - xs[e]
    row = a.P[0, 0]
    beam = desc.beams[0]
    idx = [desc.dofs.index(d) for d in (beam.w[e], beam.psi[e], beam.w[e + 1], beam.psi[e + 1])]
    assert np.allclose(row[idx], hermite([(1.3 - xs[e]) / L], [L])[0])
    assert np.count_nonzero(row) == 4
    # batched assembly: two rows with different EI give each one's matrices
    values = parameter_matrix(desc, 2)
    values[1, list(desc.parameters).index("beams.b.EI")] *= 3
    b = assemble(desc, values)
    assert np.allclose(b.K[1] - b.K[0], 2 * (a.K[0] - _link_part(desc, a)), atol=1e-6 * abs(a.K[0]).max())


def _link_part(desc, a):
    u = a.U[0, 0]
    return a.k[0, 0] * np.outer(u, u)


@pytest.mark.parametrize("mutate, match", [
    (lambda t: t.replace('aft = [', 'aft = ["-7 m", '), r"beams\.b\.aft: node positions must increase"),
    (lambda t: t.replace('EI = "', 'EI = "-'), r"beams\.b\.EI: bending stiffness must be positive"),
    (lambda t: t.replace('N*m^2"', 'N/m"'), r"beams\.b\.EI: unit 'N/m' is not a bending stiffness"),
    (lambda t: t.replace('mass_per_length = "500.0 kg/m"', 'mass_per_length = ["1 kg/m"]'),
     r"beams\.b\.mass_per_length: expected one value or a list of 4"),
    (lambda t: t + 'node_masses = ["1 kg"]\n', r"beams\.b\.node_masses: expected a list of 5"),
    (lambda t: t + 'colour = "red"\n', r"beams\.b: unknown key 'colour'"),
    (lambda t: t.replace('beam = "b"', 'beam = "wing"'), r"fuselage\.beam: no beam 'wing'"),
    (lambda t: t.replace('beam = "b"', 'beam = "b"\nbounce = "w_1"'), r"fuselage\.bounce: a flexible"),
    (lambda t: t + '[points.p]\naft = "30 m"\n', r"points\.p: at 30 m aft it lies off the beam"),
    (lambda t: t + 'dof_names = ["w", "1x"]\n', r"beams\.b\.dof_names"),
])
def test_bad_beam_input_names_the_entry(mutate, match):
    with pytest.raises(ModelError, match=match):
        parse_description(mutate(beam_text(4)))


# -- scale-aware conditioning (issue 25) ----------------------------------------------------

GEARS = ('[points.p]\naft = "1 m"\n[points.q]\naft = "10 m"\n'
         + "".join(f'[bodies.t{i}]\nmass = "100 kg"\n[links.s{i}]\ntop = "{pt}"\nbottom = "t{i}"\n'
                   f'k = "1e6 N/m"\nc = "1e3 N*s/m"\n[links.ty{i}]\ntop = "t{i}"\n'
                   f'bottom = "ground:r{i}"\nk = "1e6 N/m"\nc = "0 N*s/m"\n'
                   for i, pt in ((1, "p"), (2, "q"))))


def test_a_fine_valid_mesh_loads_and_its_slow_modes_converge():
    import warnings

    from aircraft_ss.model import Model

    coarse = Model(parse_description(beam_text(40, extra=GEARS))).modes().omega[:4]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)        # the state-space resolution note
        fine = Model(parse_description(beam_text(400, extra=GEARS))).modes().omega[:4]
    # nested meshes: the Ritz bound fine <= coarse holds up to the rounding the fine model
    # states (about 2.5e-7 of omega at 400 elements); without the inverse solve of the slow
    # modes the slowest came out 1e-4 low at 400 elements and 7 % low at 1,000
    assert np.all(fine <= coarse * (1 + 1e-6))
    np.testing.assert_allclose(fine, coarse, rtol=1e-5)


def test_a_far_too_short_element_is_named_not_called_a_free_body():
    from aircraft_ss.model import Model

    xs = np.r_[np.linspace(X0, X0 + LENGTH, 11)[:5], X0 + 8 + 1e-10, np.linspace(X0, X0 + LENGTH, 11)[5:]]
    with pytest.raises(ModelError, match=r"shortest beam element, beams\.b element 5 .* is 1e-10 m long"):
        Model(parse_description(beam_text(11, extra=GEARS, stations=xs)))


def test_a_truly_free_beam_is_refused_naming_its_motion():
    from aircraft_ss.model import Model

    one_gear = GEARS.split("[bodies.t2]")[0].replace('[points.q]\naft = "10 m"\n', "")
    with pytest.raises(ModelError, match=r"free body .* the motion involves w_1, .*psi"):
        Model(parse_description(beam_text(10, extra=one_gear)))       # it rotates about the gear
    Model(parse_description(beam_text(10, extra=GEARS)))              # two gears hold it
