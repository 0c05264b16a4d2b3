"""LQG, H2 and H-infinity on beam models: designed on the residualised plant, stable on the full one."""

import warnings

import numpy as np
import pytest

from aircraft_ss.active import (
    UnstableDesignError,
    active_plant,
    as_design,
    compare,
    design_plant,
    generalized_plant,
    h2_design,
    hinf_design,
    lqg_design,
    lqr_design,
    passive_design,
    rough_run,
    search_design_plants,
    skyhook_design,
)


def _same(a, b):
    for m in "ABCD":
        np.testing.assert_array_equal(np.asarray(getattr(a, m)), np.asarray(getattr(b, m)))


def test_rigid_designs_are_unchanged_bit_for_bit(model, turboprop):
    """No mode above 80 Hz: the designs at the default band are those on the full plant exactly."""
    auto, full = lqg_design(model), lqg_design(model, band=None)
    assert auto.reduction is None and "design_band_hz" not in auto.parameters
    _same(auto.controller, full.controller)
    _same(auto.closed_loop, full.closed_loop)
    for m in (model, turboprop):
        Ga, Gn = generalized_plant(m), generalized_plant(m, band=None)
        assert "design_reduction" not in Ga.parameters
        _same(Ga.system, Gn.system)
    _same(h2_design(generalized_plant(model)).controller,
          h2_design(generalized_plant(model, band=None)).controller)


def _full_loop_max_real(design, full, lag=None):
    """Largest real part of the loop closed by hand: the full plant, a strictly proper controller
    and, with ``lag`` (s), a first-order lag tau f' = u - f between each command u and force f."""
    s, k = full.system, design.controller
    assert np.all(np.asarray(k.D) == 0)
    ui = [s.input_labels.index(u) for u in k.output_labels]
    yi = [s.output_labels.index(y) for y in k.input_labels]
    A, Bu, Cy, Dyu = s.A, s.B[:, ui], s.C[yi], s.D[yi][:, ui]
    if lag is None:
        Acl = np.block([[A, Bu @ k.C], [k.B @ Cy, k.A + k.B @ Dyu @ k.C]])
    else:
        n, nu = A.shape[0], len(ui)
        Acl = np.block([[A, Bu, np.zeros((n, k.nstates))],
                        [np.zeros((nu, n)), -np.eye(nu) / lag, k.C / lag],
                        [k.B @ Cy, k.B @ Dyu, k.A]])
    return np.linalg.eigvals(Acl).real.max()


def test_the_search_keeps_the_first_design_plant_stable_on_the_full_plant(beam_cabin):
    full = active_plant(beam_cabin)
    seen = []

    def build(dp, red, allow_unstable):
        seen.append(red)
        return passive_design(dp)

    d = search_design_plants(full, "auto", build, "passive", "p")
    assert len(seen) == 1 and seen[0] is not None and d.parameters["design_tries"] == 1
    assert seen[0].f_max > 80.0 and seen[0].judged_error <= seen[0].tolerance

    def never(dp, red, allow_unstable):
        seen.append(red)
        raise ValueError("the Riccati equation cannot be solved")

    seen.clear()
    with pytest.raises(UnstableDesignError, match="no design plant gives a closed loop stable"):
        search_design_plants(full, "auto", never, "lqg", "lqg")
    # every cut from the chosen one up, one more mode each time, then the full plant
    f = np.unique(np.abs(np.linalg.eigvals(full.system.A).imag) / (2 * np.pi))
    assert len(seen) == 1 + np.sum(f > seen[0].f_max)
    assert seen[-1] is None
    assert [r.f_max for r in seen[1:-1]] == sorted(r.f_max for r in seen[1:-1])


def test_a_float_band_designs_on_that_plant_only(beam_cabin):
    dp, red = design_plant(beam_cabin, 300.0)
    assert red.f_max == 300.0 and np.abs(np.linalg.eigvals(dp.system.A).imag).max() <= 2 * np.pi * 300.0
    assert red.judged and np.isfinite(red.judged_error)


@pytest.fixture(scope="module")
def beam_designs(beam_cabin):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return {"skyhook": skyhook_design(beam_cabin), "lqr": lqr_design(beam_cabin),
                "lqg": lqg_design(beam_cabin), "h2": h2_design(generalized_plant(beam_cabin)),
                "hinf": hinf_design(generalized_plant(beam_cabin))}


@pytest.mark.slow
def test_every_kind_is_built_on_a_beam_model_and_stable_on_the_full_plant(beam_cabin, beam_designs):
    full = active_plant(beam_cabin)
    for kind in ("lqg", "h2", "hinf"):
        d = beam_designs[kind]
        d = d.design if hasattr(d, "generalized_plant") else d
        red = d.reduction
        assert red is not None and d.parameters["design_band_hz"] == red.f_max
        # the designs for an ideal force source are unstable with the default 10 ms actuator, so
        # each is designed with it, and its closed loop holds it (one state per actuator)
        assert d.actuator is not None and d.parameters["actuator_auto"]
        nq = len(full.controls)
        assert d.closed_loop.nstates == full.system.nstates + nq + d.controller.nstates
        assert d.stable
        lag = 1 / (2 * np.pi * d.actuator.bandwidth_hz)
        assert _full_loop_max_real(d, full, lag) < 0        # an independent closing of the loop
        assert np.isclose(_full_loop_max_real(d, full, lag), d.poles().real.max(), rtol=1e-6, atol=1e-9)
        assert "designed on the plant with" in str(d) and "designed with its actuator" in str(d)
        # the controller has the design plant's states, fewer than the full plant's
        assert d.controller.nstates < full.system.nstates + 60


@pytest.mark.slow
def test_compare_and_the_nonlinear_comparison_take_all_five_on_a_beam_model(beam_cabin, beam_designs):
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.nonlinear import (
        ActuatorLimits,
        GroundPlant,
        closed_loop_run,
        compare_nonlinear,
        lagged_loop_growth,
    )

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = compare(beam_cabin, list(beam_designs.values()), [rough_run(beam_cabin, duration=4.0)])
    assert set(res.designs) == {"passive", "skyhook", "lqr", "lqg", "h2", "hinf"}
    run = res.runs[0].name
    for d in res.designs:
        assert np.isfinite(res.value(run, d, "seat_a_w"))
        red = res.reductions[run, d]
        assert red is None or red.judged
    # the default runs are stepped finely enough for every loop to meet the ride-band tolerance
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = compare(beam_cabin, list(beam_designs.values()))
    assert all(red is None or red.met for red in res.reductions.values())
    assert any(red is not None for red in res.reductions.values())
    profile = runway.iso8608("C", 40.0, seed=2)
    plant = GroundPlant(beam_cabin)
    # a design for an ideal force source: the default 10 ms lag destabilises the beam's lightly
    # damped modes, and the run says so instead of diverging
    ideal = lqr_design(beam_cabin, actuator=None)
    assert ideal.actuator is None and lagged_loop_growth(ideal, 1e-2) > 0
    with pytest.warns(UserWarning, match="unstable with the lag"):
        closed_loop_run(plant, ideal, profile, 10.0, 0.2)
    # the default designs know that actuator: every kind is stable with it and runs on the
    # nonlinear plant at the defaults, without a warning
    assert all(lagged_loop_growth(d, ActuatorLimits().lag) < 0 for d in beam_designs.values())
    with warnings.catch_warnings():
        warnings.simplefilter("error", UserWarning)
        nl = compare_nonlinear(plant, list(beam_designs.values()), profile, 10.0, 1.0)
    assert nl.designs == ("skyhook", "lqr", "lqg", "h2", "hinf")
    assert np.all(np.isfinite(nl.nonlinear)) and np.all(np.isfinite(nl.linear))
    # the four designed with the actuator have it in their linear loops: the nonlinear plant
    # gives their linear prediction (within 1.1 % when measured; the skyhook, whose linear loop
    # lacks the lag, is 64 % off)
    assert not nl.saturated.any()
    known = [i for i, d in enumerate(beam_designs.values()) if as_design(d).actuator is not None]
    assert len(known) == 4
    np.testing.assert_allclose(nl.nonlinear[known], nl.linear[known], rtol=0.03)


@pytest.mark.slow
def test_the_shipped_flexible_model_gets_every_design():
    from aircraft_ss.model import flexible_model

    m = flexible_model()
    full = active_plant(m)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        designs = [lqr_design(m), lqg_design(m), h2_design(generalized_plant(m)).design]
    for d in designs[1:]:
        lag = 1 / (2 * np.pi * d.actuator.bandwidth_hz)      # designed with the default actuator
        assert d.reduction is not None and d.stable and _full_loop_max_real(d, full, lag) < 0
    from aircraft_ss.nonlinear import ActuatorLimits, lagged_loop_growth

    # every one is stable with the nonlinear closed loop's default actuator
    assert all(lagged_loop_growth(d, ActuatorLimits().lag) < 0 for d in designs)
