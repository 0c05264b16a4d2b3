"""Analytic natural-frequency sensitivities (aircraft_ss.model.sensitivity)."""

import numpy as np
import pytest

from aircraft_ss import paper_model, parse_description
from aircraft_ss.model.assembly import assemble
from aircraft_ss.model.description import parameter_matrix
from aircraft_ss.model.sensitivity import frequency_sensitivities, parameter_derivatives

STEP = 1e-6  # relative step of the central differences


def central_differences(model, names):
    """(p/f) df/dp by central differences, one rebuilt model per step (n_modes, P)."""
    f0 = model.modes().frequencies_hz
    out = np.empty((f0.size, len(names)))
    for j, name in enumerate(names):
        p = model.description.value(name)
        h = STEP * p
        up = model.with_values(**{name: p + h}).modes().frequencies_hz
        down = model.with_values(**{name: p - h}).modes().frequencies_hz
        out[:, j] = p * (up - down) / (2 * h) / f0
    return out


@pytest.mark.parametrize("variant", ["full", "pilot", "vertical"])
def test_equal_to_central_differences_for_every_parameter_and_mode(variant):
    model = paper_model(variant)
    sens = frequency_sensitivities(model)
    assert sens.absolute.shape == (model.n, len(sens.names))
    assert set(sens.dimensions) <= {"mass", "inertia", "stiffness", "length"}
    if variant == "full":
        assert {"mass", "inertia", "stiffness", "length"} == set(sens.dimensions)
    fd = central_differences(model, sens.names)
    # relative 1e-5, or absolute 1e-6 (normalised) where the sensitivity is tiny:
    # the eigenvalues carry a rounding error ~ eps * omega_max^2, which the
    # difference quotient turns into ~ eps * (omega_max / omega_i)^2 / STEP,
    # up to ~5e-7 for the roll mode at 0.75 Hz
    np.testing.assert_allclose(sens.normalised, fd, rtol=1e-5, atol=1e-6)
    # absolute = normalised * f / p
    np.testing.assert_allclose(sens.absolute,
                               sens.normalised * sens.frequencies_hz[:, None] / sens.values,
                               rtol=1e-12)


def test_single_oscillator_closed_form():
    desc = parse_description("""
        [model]
        name = "one"
        [bodies.x]
        mass = "2 kg"
        [links.spring]
        top = "x"
        bottom = "ground:r"
        k = "800 N/m"
        c = "3 N*s/m"
    """)
    from aircraft_ss import Model

    sens = frequency_sensitivities(Model(desc), include_damping=True)
    f = np.sqrt(800 / 2) / (2 * np.pi)
    assert sens.names == ("bodies.x.mass", "links.spring.k", "links.spring.c")
    np.testing.assert_allclose(sens.absolute[0], [-f / (2 * 2), f / (2 * 800), 0.0], rtol=1e-12)
    np.testing.assert_allclose(sens.normalised[0], [-0.5, 0.5, 0.0], rtol=1e-12)


def test_homogeneity_invariants(model):
    # omega^2 is of degree 1 in the stiffnesses, -1 in the masses and inertias,
    # and unchanged when all lengths scale by a and the inertias by a^2
    sens = frequency_sensitivities(model)
    dims = np.array(sens.dimensions)
    N = sens.normalised
    np.testing.assert_allclose(N[:, dims == "stiffness"].sum(axis=1), 0.5, rtol=1e-10)
    np.testing.assert_allclose(N[:, np.isin(dims, ["mass", "inertia"])].sum(axis=1), -0.5, rtol=1e-10)
    np.testing.assert_allclose(N[:, dims == "length"].sum(axis=1)
                               + 2 * N[:, dims == "inertia"].sum(axis=1), 0.0, atol=1e-10)


def test_length_derivative_of_K_matches_the_assembly(model):
    # K is quadratic in a length, so a central difference of the assembled K is exact
    desc = model.description
    names = [n for n, p in desc.parameters.items() if p.dimension == "length"]
    dK, dM = parameter_derivatives(desc, names)
    col = list(desc.parameters)
    for j, name in enumerate(names):
        h = 1e-3
        values = parameter_matrix(desc, 2)
        values[0, col.index(name)] += h
        values[1, col.index(name)] -= h
        K = assemble(desc, values).K
        fd = (K[0] - K[1]) / (2 * h)
        np.testing.assert_allclose(dK[j], fd, atol=1e-9 * np.abs(model.K).max())
        assert np.abs(dK[j]).max() > 0 and not dM[j].any()
        np.testing.assert_array_equal(dK[j], dK[j].T)


def test_damping_columns_are_zero_when_included(model):
    sens = frequency_sensitivities(model, include_damping=True)
    damp = np.array(sens.dimensions) == "damping"
    assert damp.sum() == 12 and not sens.absolute[:, damp].any()
    assert len(frequency_sensitivities(model).names) == len(sens.names) - 12


def test_shared_symbol_is_the_sum_of_its_paths(model):
    sens = frequency_sensitivities(model)
    paths = ["points.left_gear_mount.aft", "points.right_gear_mount.aft"]
    both = sens.absolute[:, [sens.names.index(p) for p in paths]].sum(axis=1)
    np.testing.assert_allclose(sens.column("l_t"), both, rtol=1e-12)
    grouped = sens.by_symbol()
    assert grouped.labels.count("l_t") == 1 and len(grouped.names) == len(sens.names) - 1
    np.testing.assert_allclose(grouped.column("l_t"), both, rtol=1e-12)
    fd = central_differences(model, ["l_t"])[:, 0]
    np.testing.assert_allclose(grouped.normalised[:, grouped.labels.index("l_t")], fd,
                               rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError, match="no parameter 'l_q'"):
        sens.column("l_q")


def test_exactly_repeated_frequencies_give_right_derivatives():
    # two identical uncoupled oscillators: omega^2 = 100 twice
    desc = parse_description("""
        [model]
        name = "twins"
        [bodies.a]
        mass = "1 kg"
        [bodies.b]
        mass = "1 kg"
        [links.a]
        top = "a"
        bottom = "ground:r"
        k = "100 N/m"
        c = "0 N*s/m"
        [links.b]
        top = "b"
        bottom = "ground:r"
        k = "100 N/m"
        c = "0 N*s/m"
    """)
    from aircraft_ss import Model

    model = Model(desc)
    sens = frequency_sensitivities(model)
    assert sens.repeated == ((0, 1),)
    assert "repeated" in str(sens)
    # a stiffer spring a raises the upper frequency only: right derivatives
    f0 = model.modes().frequencies_hz
    for name in ("links.a.k", "bodies.b.mass"):
        h = 1e-6 * desc.value(name)
        up = model.with_values(**{name: desc.value(name) + h}).modes().frequencies_hz
        np.testing.assert_allclose(sens.column(name), (up - f0) / h, rtol=1e-4, atol=1e-9)
    j = sens.names.index("links.a.k")
    assert sens.absolute[0, j] == 0 and sens.absolute[1, j] > 0


def test_str_largest_and_plot(model):
    sens = frequency_sensitivities(model)
    text = str(sens)
    assert len(text.splitlines()) == 2 + 11
    assert "I_x -0.500" in text.splitlines()[2]  # the roll mode: f ~ 1/sqrt(I_x)
    assert sens.largest(1, 3)[0][0] in ("l_l", "l_r", "I_x")
    with pytest.raises(ValueError, match="out of range"):
        sens.largest(12)
    image = sens.plot().lines[0, 0][0]
    # one column per distinct label: the two main-gear positions of l_t are one column
    assert image.get_array().shape == (11, len(set(sens.labels))) == (11, len(sens.names) - 1)
    ticks = [t.get_text() for t in image.axes.get_xticklabels()]
    assert ticks[0] == "m_tn" and len(ticks) == len(set(ticks)) and "l_t" in ticks
    full = frequency_sensitivities(model, include_damping=True)
    with pytest.raises(TypeError, match="damping"):        # the name of 0.1, removed in 0.2
        frequency_sensitivities(model, damping=True)
    assert full.plot(skip_zero=False).lines[0, 0][0].get_array().shape == (11, 40)
    assert full.plot().lines[0, 0][0].get_array().shape == (11, 28)


def test_parameter_derivatives_unknown_path(model):
    from aircraft_ss import ModelError

    with pytest.raises(ModelError, match="unknown parameter path 'k_fs'"):
        parameter_derivatives(model.description, ["k_fs"])


def test_model_method_is_the_function():
    model = paper_model()
    via_method = model.frequency_sensitivities()
    np.testing.assert_array_equal(via_method.normalised, frequency_sensitivities(model).normalised)
    assert via_method.names == frequency_sensitivities(model).names
