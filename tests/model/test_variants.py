"""Variants derived from one description: each is the full model with parts held or removed."""

from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.exceptions import ModelError
from aircraft_ss.model.assembly import assemble
from aircraft_ss.model.reader import parse_description
from aircraft_ss.model.roles import topology
from aircraft_ss.model.shipped import paper_description
from aircraft_ss.model.variants import FLOOR, VARIANTS, make_variant

ROOT = Path(__file__).resolve().parents[2]


def _two():
    return parse_description((ROOT / "docs" / "examples" / "two_occupants.toml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module", params=["paper", "two_occupants"])
def desc(request):
    return paper_description() if request.param == "paper" else _two()


def _block(a, desc, dofs):
    i = [desc.dofs.index(d) for d in dofs]
    return a.K[0][np.ix_(i, i)], a.M[0][np.ix_(i, i)], a.C[0][np.ix_(i, i)]


def test_full_is_the_description_itself_and_unknown_variants_are_refused(desc):
    assert make_variant(desc, "full") is desc
    with pytest.raises(ModelError, match="unknown variant 'seated'; choose one of full, vertical"):
        make_variant(desc, "seated")
    assert VARIANTS[0] == "full"


def test_pilot_variant_dofs_are_the_occupants_on_a_rigid_floor(desc):
    topo = topology(desc)
    pilot = make_variant(desc, "pilot")
    assert set(pilot.dofs) == set(topo.occupant_bodies)
    assert list(pilot.dofs) == [d for d in desc.dofs if d in set(topo.occupant_bodies)]   # state order kept
    # each occupant's floor is a ground input now; one per seat point ("floor" when only one)
    points = [o.point for o in topo.occupants]
    expected = {FLOOR} if len(set(points)) == 1 else {f"{FLOOR}_{p}" for p in points}
    assert set(pilot.ground_inputs) == expected
    # the occupant block of the full matrices is the pilot variant's: the floor held still
    full, alone = assemble(desc), assemble(pilot)
    for got, want in zip((alone.K[0], alone.M[0], alone.C[0]), _block(full, desc, pilot.dofs)):
        np.testing.assert_allclose(got, want, rtol=1e-14, atol=0)


def test_pilot_variant_rises_with_its_floor(desc):
    a = assemble(make_variant(desc, "pilot"))
    x = np.linalg.solve(a.K[0], a.K_r[0] @ np.full(a.K_r.shape[2], 0.02))
    np.testing.assert_allclose(x, 0.02, rtol=1e-12)


def test_vertical_variant_is_the_full_model_with_pitch_and_roll_held(desc):
    vertical = make_variant(desc, "vertical")
    held = {desc.fuselage["pitch"], desc.fuselage["roll"]} - {None}
    assert held and not held & set(vertical.dofs)
    assert list(vertical.dofs) == [d for d in desc.dofs if d not in held]
    full, v = assemble(desc), assemble(vertical)
    for got, want in zip((v.K[0], v.M[0], v.C[0]), _block(full, desc, vertical.dofs)):
        np.testing.assert_allclose(got, want, rtol=1e-14, atol=0)


def test_aircraft_variant_loses_the_occupants_and_their_seat_springs(desc):
    topo = topology(desc)
    air = make_variant(desc, "aircraft")
    occupant = set(topo.occupant_bodies)
    assert set(air.dofs) == set(desc.dofs) - occupant
    assert topology(air).occupants == ()
    full, a = assemble(desc), assemble(air)
    K_full, M_full, _ = _block(full, desc, air.dofs)
    np.testing.assert_allclose(a.M[0], M_full, rtol=1e-14)
    # what the full model has more on the aircraft DOFs: k p p^T of each link to an occupant
    idx = [desc.dofs.index(d) for d in air.dofs]
    extra = np.zeros_like(K_full)
    for j, link in enumerate(desc.links):
        if {link.top, link.bottom} & occupant:
            u = full.U[0, j, idx]
            extra += full.k[0, j] * np.outer(u, u)
    assert np.abs(extra).max() > 0
    np.testing.assert_allclose(a.K[0] + extra, K_full, rtol=1e-12, atol=1e-9 * np.abs(K_full).max())
    # its gears are those of the full model
    assert [g.name for g in topology(air).gears] == [g.name for g in topo.gears]


def test_occupant_variants_of_a_model_without_occupant_are_refused():
    air = make_variant(paper_description(), "aircraft")
    for variant in ("pilot", "aircraft"):
        with pytest.raises(ModelError, match=f"variant '{variant}' needs an occupant"):
            make_variant(air, variant)
