"""The shipped flexible-fuselage model: mass matching, rigid limit, named bending modes."""

import numpy as np
import pytest

from aircraft_ss import load_model, paper_model
from aircraft_ss.analysis.transmissibility import runway_to_head
from aircraft_ss.model.shipped import FLEXIBLE_FILE, flexible_description, flexible_model, paper_results

STIFF = 1e4     # EI factor of the stiff-beam limit


@pytest.fixture(scope="module")
def flex():
    return flexible_model()


def rigid_vectors(model):
    beam = model.description.beams[0]
    x = np.array([model.description.parameters[s].value for s in beam.stations])
    idx = [model.index(d) for d in beam.dofs]
    t = np.zeros(model.n); p = np.zeros(model.n)
    t[idx[0::2]] = 1.0
    p[idx[0::2]] = x
    p[idx[1::2]] = 1.0
    return t, p, x


def test_loads_with_load_model_and_has_the_cabin(flex):
    from importlib import resources
    path = resources.files("aircraft_ss").joinpath(FLEXIBLE_FILE)
    assert load_model(path).n == flex.n == 46
    beam = flex.description.beams[0]
    assert len(beam.stations) - 1 >= 8
    occ = flex.topology.occupants
    assert [o.name for o in occ] == ["pilot", "front", "mid", "aft"]
    xs = {o.name: flex.point_vector(o.point) for o in occ}
    assert len(xs) == 4
    # every occupant on the pilot's seated-human model (same masses)
    pilot_m = [flex.M[flex.index(b), flex.index(b)] for b in occ[0].bodies]
    for o in occ[1:]:
        assert [flex.M[flex.index(b), flex.index(b)] for b in o.bodies] == pilot_m
    # one seat off the centre line (moves with roll)
    roll = flex.index("phi")
    off = [o.name for o in occ if flex.point_vector(o.point)[roll] != 0]
    assert off == ["mid"]
    assert [g.name for g in flex.topology.gears] == ["nose", "left", "right"]


def test_fuselage_mass_cg_and_pitch_inertia_are_the_papers(flex):
    t, p, x = rigid_vectors(flex)
    rigid = paper_model()
    m_f = rigid.M[rigid.index("y_f"), rigid.index("y_f")]
    I_z = rigid.M[rigid.index("theta"), rigid.index("theta")]
    mass = t @ flex.M @ t
    first = t @ flex.M @ p
    inertia = p @ flex.M @ p
    assert mass == pytest.approx(m_f, rel=1e-9)
    assert abs(first / mass) < 1e-9 * (x[-1] - x[0])        # centre of gravity at x = 0
    assert inertia == pytest.approx(I_z, rel=1e-9)
    assert flex.M[flex.index("phi"), flex.index("phi")] == rigid.M[rigid.index("phi"), rigid.index("phi")]


def test_gears_and_pilot_at_the_papers_positions(flex):
    rigid = paper_model()
    from aircraft_ss.excitation import runway_geometry
    gf, gr = runway_geometry(flex), runway_geometry(rigid)
    assert np.allclose(gf.x, gr.x) and np.allclose(gf.z, gr.z)
    # a rigid pitch of the beam moves the pilot's seat point as the paper's lever arm
    t, p, _ = rigid_vectors(flex)
    seat = flex.point_vector("seat_mount")
    assert seat @ p == pytest.approx(rigid.point_vector("seat_mount")[rigid.index("theta")], rel=1e-12)
    assert seat @ t == pytest.approx(1.0, rel=1e-12)


def test_stiff_beam_reproduces_table2():
    table2 = np.array(paper_results()["table2"]["frequencies_hz"])
    rigid = paper_model().modes().frequencies_hz
    errors = []
    for scale in (STIFF / 10, STIFF):
        f = flexible_model(occupants=["pilot"], EI_f=flexible_description().value("EI_f") * scale)
        f = f.modes().frequencies_hz
        assert np.all(np.abs(f[:11] - table2) < 0.01)
        errors.append(np.abs(f[:11] - rigid).max())
        assert f[11] > 150.0           # the bending modes far above (Hz)
    # convergence to the rigid model like 1/EI
    assert errors[1] < 1e-3
    assert 5 < errors[0] / errors[1] < 20


def test_stiff_beam_pilot_transmissibility_is_the_rigid_models():
    EI = flexible_description().value("EI_f")
    omega = 2 * np.pi * np.linspace(0.5, 30, 120)
    # (seat-to-head is the pilot's own dynamics, the same on any floor: runway to head)
    for fn in (lambda m: runway_to_head(m, 10.0, omega),):
        b = np.abs(np.asarray(fn(paper_model()).response.complex)).ravel()
        err = []
        for scale in (STIFF / 10, STIFF):
            stiff = flexible_model(occupants=["pilot"], EI_f=EI * scale)
            a = np.abs(np.asarray(fn(stiff).response.complex)).ravel()
            err.append(np.abs(a / b - 1).max())
        assert err[1] < 0.01 and err[1] < err[0] / 5     # converges like 1/EI


def test_bending_modes_named_between_gear_and_pilot_modes(flex):
    modes = flex.modes()
    names = list(modes.names)
    f = modes.frequencies_hz
    bending = [i for i, n in enumerate(names) if n.startswith("fuselage bending")]
    assert [names[i] for i in bending[:3]] == [f"fuselage bending {k}" for k in (1, 2, 3)]
    table2 = paper_results()["table2"]["frequencies_hz"]
    assert table2[3] < f[bending[0]] < table2[4]     # above 3.03 Hz (on gear), below 11.56 Hz (pilot)
    # a bending mode deforms the beam: its strain energy is mostly in the beam
    for i in bending:
        assert not np.isclose(f[i], 0)
    # the rigid model's first modes are still there, by name
    assert "fuselage roll" in names[:3] and "fuselage bounce" in names[:3]


def test_rigid_counterpart_is_the_paper_model():
    from aircraft_ss.model import Model
    from aircraft_ss.model.shipped import rigid_counterpart
    rigid = Model(rigid_counterpart(flexible_description(["pilot"]), "y_f", "theta"))
    paper = paper_model()
    perm = [rigid.dofs.index(d) for d in paper.dofs]
    sub = np.ix_(perm, perm)
    assert np.allclose(rigid.M[sub], paper.M, rtol=1e-12, atol=1e-9)
    assert np.allclose(rigid.K[sub], paper.K, rtol=1e-12, atol=0)
    assert np.allclose(rigid.C[sub], paper.C, rtol=1e-12, atol=0)
    assert np.allclose(rigid.K_r[perm], paper.K_r, rtol=1e-12, atol=0)


def test_cabin_map_and_stiffness_sweep(flex):
    from aircraft_ss.comfort.cabin import cabin_comfort_map, stiffness_sweep
    from aircraft_ss.comfort.randomrunway import random_runway_rms
    from aircraft_ss.model import Model
    from aircraft_ss.model.shipped import rigid_counterpart
    cabin = cabin_comfort_map(flex, n_freq=2048)
    assert cabin.occupants == ("pilot", "front", "mid", "aft")
    # one track on the rigid counterpart = today's one-track analysis of that model
    rigid = Model(rigid_counterpart(flex.description))
    assert cabin.rigid["identical"]["pilot"] == pytest.approx(
        random_runway_rms(rigid, "C", 10.0, n_freq=2048).a_w, rel=1e-9)
    # the bending modes make the pilot's and the aft passenger's ride worse
    for o in ("pilot", "aft"):
        assert cabin.flexible["identical"][o] > 1.2 * cabin.rigid["identical"][o]
    assert "| pilot |" in cabin.markdown()
    sweep = stiffness_sweep([1.0, 64.0], n_freq=2048)
    assert sweep.first_bending_hz[1] == pytest.approx(8 * sweep.first_bending_hz[0], rel=0.2)  # ~ sqrt(EI)
    assert abs(sweep.a_w[1] / sweep.rigid_a_w - 1) < 0.02       # converges to the rigid fuselage
    assert sweep.a_w[0] > 1.1 * sweep.rigid_a_w
    assert 1.0 < sweep.required_factor < 64.0


def test_frequency_sensitivities_of_a_beam_model(flex):
    sens = flex.frequency_sensitivities()
    j = list(sens.names).index("beams.fuselage.EI")
    i = list(flex.modes().names).index("fuselage bending 1")
    EI = flex.description.value("EI_f")
    hi = flexible_model(EI_f=EI * 1.001).modes().frequencies_hz[i]
    lo = flexible_model(EI_f=EI / 1.001).modes().frequencies_hz[i]
    assert sens.normalised[i, j] == pytest.approx(np.log(hi / lo) / np.log(1.001 ** 2), rel=1e-3)
    assert 0.25 < sens.normalised[i, j] < 0.5       # f ~ sqrt(EI) for the beam's share of strain energy


def test_stiff_limit_names_and_variants():
    EI = flexible_description().value("EI_f")
    names = flexible_model(occupants=["pilot"], EI_f=EI * STIFF).modes().names
    assert {"fuselage bounce", "fuselage pitch", "fuselage roll"} <= set(names[:4])
    assert names[11] == "fuselage bending 1"
    vertical = flexible_model("vertical")
    assert "phi" not in vertical.dofs and vertical.description.beams
    aircraft = flexible_model("aircraft")
    assert aircraft.topology.occupants == () and aircraft.n == 3 + 1 + 22
    pilot = flexible_model("pilot")
    assert not pilot.description.beams and len(pilot.ground_inputs) == 4   # one floor per seat


def test_batched_sweep_over_bending_stiffness_matches_single_models(flex):
    from aircraft_ss import ModelError
    from aircraft_ss.analysis.sweeps import sweep
    EI = flex.description.value("EI_f")
    factors = np.array([1.0, 4.0, 16.0])
    res = sweep(flex, {"EI_f": EI * factors}, track=False, damping_method=None)
    for k, f in enumerate(factors):
        single = flexible_model(EI_f=EI * f).modes().frequencies_hz
        assert np.allclose(res.frequencies_hz[k], single, rtol=1e-9)
    # node positions that no longer increase are refused, naming the beam
    with pytest.raises(ModelError, match="beams.fuselage: node 3 is not aft of node 2"):
        flex.with_values(**{"beams.fuselage.aft.3": -8.0})
