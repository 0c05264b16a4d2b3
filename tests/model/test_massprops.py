"""Mass, centre of gravity and inertias: rigid, renamed and beam models against sums over the bodies."""

import json

import numpy as np
import pytest

from aircraft_ss import ModelError, flexible_model, paper_model
from aircraft_ss.model.massprops import mass_properties


def _lumped(model):
    """Independent sums over a rigid model's description: each body at its role's station."""
    desc, par, topo = model.description, model.parameters, model.topology
    pos = {}
    for name in model.points:
        pt = desc.point(name)
        pos[name] = (pt.x_sign * par[pt.x_parameter] if pt.x_parameter else 0.0,
                     pt.z_sign * par[pt.z_parameter] if pt.z_parameter else 0.0)
    where = {topo.fuselage["bounce"]: (0.0, 0.0)}
    where.update({g.tyre: pos[g.point] for g in topo.gears})
    where.update({b: pos[o.point] for o in topo.occupants for b in o.bodies})
    rot = [d for d in (topo.fuselage.get("pitch"), topo.fuselage.get("roll")) if d]
    mass = {b.name: par[f"bodies.{b.name}.mass"] for b in desc.bodies if b.name not in rot}
    m = sum(mass.values())
    x = sum(mass[b] * where[b][0] for b in mass) / m
    z = sum(mass[b] * where[b][1] for b in mass) / m
    Ip = par[f"bodies.{topo.fuselage['pitch']}.inertia"] + sum(
        mass[b] * (where[b][0] - x) ** 2 for b in mass)
    Ir = par[f"bodies.{topo.fuselage['roll']}.inertia"] + sum(
        mass[b] * (where[b][1] - z) ** 2 for b in mass)
    return m, x, z, Ip, Ir


@pytest.mark.parametrize("which", ["paper", "turboprop"])
def test_rigid_models_equal_the_sums_over_their_bodies(which, turboprop):
    model = paper_model() if which == "paper" else turboprop
    mp = mass_properties(model)
    m, x, z, Ip, Ir = _lumped(model)
    assert mp.mass == pytest.approx(m, rel=1e-12)
    assert mp.x_cg == pytest.approx(x, rel=1e-9, abs=1e-12)
    assert mp.z_cg == pytest.approx(z, abs=1e-9)
    assert mp.pitch_inertia == pytest.approx(Ip, rel=1e-9)
    assert mp.roll_inertia == pytest.approx(Ir, rel=1e-9)
    assert sum(g[1] for g in mp.groups) == pytest.approx(mp.mass, rel=1e-12)


def test_the_flexible_fuselage_carries_the_paper_fuselage_mass_and_inertia():
    # the shipped beam is built to the paper's fuselage mass, CG and pitch inertia (its notes)
    rigid = mass_properties(paper_model())
    flex = mass_properties(flexible_model(occupants=["pilot"]))
    for attr in ("mass", "x_cg", "pitch_inertia", "roll_inertia"):
        assert getattr(flex, attr) == pytest.approx(getattr(rigid, attr), rel=1e-9, abs=1e-9)
    structure = dict((g, (mm, x)) for g, mm, x in flex.groups)["fuselage structure"]
    assert structure[0] == pytest.approx(22e3, rel=1e-12) and abs(structure[1]) < 1e-9


def test_a_beam_model_with_three_occupants(beam_cabin):
    mp = mass_properties(beam_cabin)
    # the beam: 120 kg/m over 18 m plus its node masses, its centre of mass from the same sums
    nodes = np.array([-8, -5, -2, 0, 1, 3, 6, 10.0])
    masses = np.array([0, 0, 300, 2600, 2400, 400, 0, 0.0])
    m_beam = 120 * 18 + masses.sum()
    x_beam = (120 * (10 ** 2 - 8 ** 2) / 2 + masses @ nodes) / m_beam
    groups = {g: (mm, x) for g, mm, x in mp.groups}
    assert groups["fuselage structure"][0] == pytest.approx(m_beam, rel=1e-12)
    assert groups["fuselage structure"][1] == pytest.approx(x_beam, rel=1e-9)
    assert groups["gear nose_strut (tyre)"][1] == pytest.approx(-5.0)  # the beam node v_2
    assert [g for g in groups if g.startswith("occupant")] == [
        "occupant pilot", "occupant row3", "occupant row9"]
    total = m_beam + 70 + 2 * 120 + 64 + 70 + 70
    assert mp.mass == pytest.approx(total, rel=1e-12)
    assert mp.z_cg == pytest.approx((70 * 0.6 - 70 * 0.6 + 120 * 1.8 - 120 * 1.8) / total, abs=1e-9)


def test_a_model_without_fuselage_names_the_role():
    with pytest.raises(ModelError, match="fuselage role"):
        mass_properties(paper_model("pilot"))


def test_the_cli_prints_the_summary(capsys):
    from aircraft_ss.reporting.cli import main

    assert main(["mass"]) == 0
    assert "total mass 22725.7 kg" in capsys.readouterr().out
    assert main(["mass", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["mass_kg"] == pytest.approx(mass_properties(paper_model()).mass)
