"""Conditioning checks: free bodies found from the geometry alone and named; eigenvalue resolution."""

import warnings

import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model import Model
from aircraft_ss.model.conditioning import (
    FREE_BODY_TOL,
    RESOLUTION_ERROR,
    RESOLUTION_WARNING,
    eigenvalue_resolution,
    free_motions,
    state_space_resolution,
)
from aircraft_ss.model.reader import parse_description


def _chain(masses, links):
    """A description of bodies ``masses`` {name: kg} and links [(top, bottom, k N/m)]."""
    text = '[model]\nname = "chain"\n'
    for name, m in masses.items():
        text += f'[bodies.{name}]\nmass = "{m} kg"\n'
    for i, (top, bottom, k) in enumerate(links):
        text += f'[links.l{i}]\ntop = "{top}"\nbottom = "{bottom}"\nk = "{k} N/m"\nc = "1 N*s/m"\n'
    return parse_description(text)


def test_a_free_pair_is_found_and_named():
    # a on the ground; b and c joined to each other only: they float together
    desc = _chain({"a": 10, "b": 2, "c": 3}, [("a", "ground:r", 1e4), ("b", "c", 5e3)])
    with pytest.raises(ModelError, match=r"free body .*involves b, c: link it to the ground"):
        Model(desc)


def test_grounded_bodies_and_chains_to_the_ground_are_not_free():
    desc = _chain({"a": 10, "lonely": 2}, [("a", "ground:r", 1e4), ("lonely", "ground:r", 1e3)])
    Model(desc)                                                    # both grounded: fine
    desc = _chain({"a": 10, "lonely": 2, "b": 1}, [("a", "ground:r", 1e4), ("b", "a", 1e3), ("lonely", "b", 1.0)])
    Model(desc)                                                    # a chain to the ground: fine


def test_free_motions_is_geometry_only_and_returns_the_motion():
    # two bodies and one spring between them: the common translation is free, whatever k and m
    free, motion = free_motions(np.array([[1.0, -1.0]]))
    assert free.tolist() == [True]
    np.testing.assert_allclose(np.abs(motion[0]), [1 / np.sqrt(2)] * 2, rtol=1e-12)
    assert motion[0, 0] * motion[0, 1] > 0                        # they move together
    # a lever: bounce and pitch held by one link at 2 m aft of the centre: pitching about it is free
    free, motion = free_motions(np.array([[1.0, 2.0]]))
    assert free[0]
    U = np.array([[1.0, 2.0]])
    Un = U / np.linalg.norm(U, axis=0)
    assert abs(float((Un @ motion[0])[0])) < 1e-12
    # a second link elsewhere fixes it; a stack is tested row by row
    stack = np.array([[[1.0, 2.0], [1.0, -3.0]], [[1.0, 2.0], [2.0, 4.0]]])
    assert free_motions(stack)[0].tolist() == [False, True]
    # a DOF that no link touches is free
    assert free_motions(np.array([[1.0, 0.0]]))[0].tolist() == [True]


def test_free_motion_tolerance_is_relative_to_the_geometry():
    eps = FREE_BODY_TOL
    near = np.array([[1.0, 1.0], [1.0, 1.0 + 100 * eps]])          # nearly parallel rows: just not free
    assert free_motions(near)[0].tolist() == [False]
    assert free_motions(1e6 * near)[0].tolist() == [False]        # scaling the lengths changes nothing
    assert free_motions(np.array([[1.0, 1.0], [1.0, 1.0 + 0.01 * eps]]))[0].tolist() == [True]


def test_eigenvalue_resolution_closed_form():
    w2 = np.array([[2.0, 5.0, 8e6], [0.0, 1.0, 2.0], [1.0, np.nan, 2.0]])
    out = eigenvalue_resolution(w2)
    assert out[0] == pytest.approx(3 * np.finfo(float).eps * 8e6 / 2.0, rel=1e-15)
    assert np.isinf(out[1]) and np.isinf(out[2])


def test_a_model_with_too_wide_a_frequency_range_warns_then_is_refused():
    eps = np.finfo(float).eps
    # two equal masses, a soft spring to the ground and a stiff one between them: the slow mode
    # (both together, omega^2 ~ 1/2) is coupled to the stiff one, and the first-order matrix's
    # eigensolver really loses it to about n eps span (checked by state_space_resolution)
    def model(span):
        return _chain({"a": 1, "b": 1}, [("a", "ground:r", 1.0), ("b", "a", span / 4)])

    ok = 0.1 * RESOLUTION_WARNING / (2 * eps)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Model(model(ok))
    with pytest.warns(RuntimeWarning, match=r"resolved only to about .* \(measured; bound"):
        Model(model(1e14))
    # Model.modes() solves the slow modes from the inverse pencil: resolved to n eps sqrt(span),
    # so a model is refused only where even that bound passes RESOLUTION_ERROR
    with pytest.warns(RuntimeWarning, match="resolved only to about"):
        Model(model(10 * RESOLUTION_ERROR / (2 * eps)))
    with pytest.raises(ModelError, match="span too wide a range.*bodies.a.mass"):
        Model(model((10 * RESOLUTION_ERROR / (2 * eps)) ** 2))


def test_a_graded_model_past_the_bound_but_resolved_gives_no_warning():
    """A heavy body on a soft spring, a light one on a stiff one: the bound says 1e-4, the
    eigensolver (balanced) resolves the slow mode to rounding, so there is nothing to warn of."""
    eps = np.finfo(float).eps
    span = 1e4 * RESOLUTION_WARNING / (2 * eps)
    desc = _chain({"heavy": 1000, "light": 1}, [("heavy", "ground:r", 1.0), ("light", "ground:r", 1e-3 * span)])
    assert eigenvalue_resolution(np.array([[1e-3, span * 1e-3]]))[0] > 100 * RESOLUTION_WARNING
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        m = Model(desc)
    assert state_space_resolution(m.M, m.K) < 1e-3 * RESOLUTION_WARNING
    # the two methods agree: the poles of the state space and the modes of the inverse pencil
    poles = np.sort(np.abs(m.to_statespace(damping=False).poles()))[0]
    assert poles == pytest.approx(m.modes().omega[0], rel=1e-9)
    # the shipped flexible fuselage made 1e4 stiffer: the same, and no warning
    from aircraft_ss.model.shipped import flexible_description, flexible_model

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        stiff = flexible_model(occupants=["pilot"], EI_f=1e4 * flexible_description().value("EI_f"))
    assert state_space_resolution(stiff.M, stiff.K) < 1e-9
