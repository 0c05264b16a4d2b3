import os

os.environ.setdefault("MPLBACKEND", "Agg")
if os.environ.get("PYTEST_XDIST_WORKER"):
    # one BLAS thread per worker: the workers already use every core, and threads of the
    # eigen-decompositions of one worker competing with the other's only wait for each other
    for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(_var, "1")

import pytest  # noqa: E402


@pytest.fixture(scope="session")
def model():
    from aircraft_ss import paper_model

    return paper_model()


@pytest.fixture(scope="session")
def ground_plant(model):
    """The paper model on its nonlinear gears, built once (its step matrices cached on it)."""
    from aircraft_ss.nonlinear import GroundPlant

    return GroundPlant(model)


@pytest.fixture(scope="session")
def paper_lqr(model):
    """The LQR design of the paper model, designed once per session."""
    from aircraft_ss.active import lqr_design

    return lqr_design(model)


@pytest.fixture(scope="session")
def paper_lqg(model):
    """The LQG design of the paper model, designed once per session."""
    from aircraft_ss.active import lqg_design

    return lqg_design(model)


@pytest.fixture(scope="session")
def table2():
    import numpy as np

    from aircraft_ss.model.shipped import paper_results

    return np.asarray(paper_results()["table2"]["frequencies_hz"])


@pytest.fixture
def no_slycot(monkeypatch):
    """python-control as it behaves without slycot, whether or not slycot is installed.

    ``import slycot`` (and ``from slycot import ...``) raises ImportError and
    python-control's cached answer to "is slycot installed?" is reset to no.
    """
    import sys

    import control.exception

    monkeypatch.setitem(sys.modules, "slycot", None)
    monkeypatch.setattr(control.exception, "slycot_installed", False)
    yield


# -- models that are not the paper's, written from docs/model-format.md --------------------

#: A rigid turboprop with its own names: bounce "heave", pitch "attitude", roll "bank", a
#: three-body pilot, tyres on the inputs "g_nose", "g_port", "g_starboard" and a gear actuator
#: in every strut. No role tables: occupants and gears are inferred.
TURBOPROP_TOML = """
[model]
name = "turboprop"
title = "Rigid turboprop, renamed bodies, three-body pilot"

[fuselage]
bounce = "heave"
pitch = "attitude"
roll = "bank"

[bodies.nw]
mass = "60 kg"
[bodies.pw]
mass = "110 kg"
[bodies.sw]
mass = "110 kg"
[bodies.heave]
mass = "8500 kg"
[bodies.attitude]
inertia = "6.0e4 kg*m^2"
[bodies.bank]
inertia = "2.5e4 kg*m^2"
[bodies.cushion]
mass = "12 kg"
[bodies.hips]
mass = "38 kg"
[bodies.skull]
mass = "20 kg"

[points.nose_leg]
forward = "5.2 m"
[points.port_leg]
aft = "0.9 m"
left = "2.1 m"
[points.starboard_leg]
aft = "0.9 m"
right = "2.1 m"
[points.cockpit]
forward = "4.5 m"

[links.nose_tyre]
top = "nw"
bottom = "ground:g_nose"
k = "7e5 N/m"
c = "1.5e3 N*s/m"
[links.port_tyre]
top = "pw"
bottom = "ground:g_port"
k = "1.1e6 N/m"
c = "2.5e3 N*s/m"
[links.starboard_tyre]
top = "sw"
bottom = "ground:g_starboard"
k = "1.1e6 N/m"
c = "2.5e3 N*s/m"
[links.nose_leg_strut]
top = "nose_leg"
bottom = "nw"
k = "1.6e5 N/m"
c = "2.0e4 N*s/m"
actuator = "f_nose"
[links.port_leg_strut]
top = "port_leg"
bottom = "pw"
k = "2.4e5 N/m"
c = "4.0e4 N*s/m"
actuator = "f_port"
[links.starboard_leg_strut]
top = "starboard_leg"
bottom = "sw"
k = "2.4e5 N/m"
c = "4.0e4 N*s/m"
actuator = "f_starboard"
[links.seat_spring]
top = "cushion"
bottom = "cockpit"
k = "4e4 N/m"
c = "1e3 N*s/m"
[links.cushion_hips]
top = "hips"
bottom = "cushion"
k = "6e4 N/m"
c = "2e3 N*s/m"
[links.spine]
top = "skull"
bottom = "hips"
k = "1.2e5 N/m"
c = "1.5e3 N*s/m"
"""

#: A beam fuselage of 8 nodes ("v_i", "rot_i"), a roll DOF, the nose strut attached to the
#: beam node v_2 itself (no point), main struts on points with lateral offsets, a pilot of
#: three bodies and two passengers of two bodies (declared).
BEAM_CABIN_TOML = """
[model]
name = "beamcabin"
title = "Eight-node beam fuselage, a pilot and two passengers"

[fuselage]
beam = "body"
roll = "rollangle"

[beams.body]
aft = ["-8 m", "-5 m", "-2 m", "0 m", "1 m", "3 m", "6 m", "10 m"]
EI = "6e7 N*m^2"
mass_per_length = "120 kg/m"
node_masses = ["0 kg", "0 kg", "300 kg", "2600 kg", "2400 kg", "400 kg", "0 kg", "0 kg"]
dof_names = ["v", "rot"]

[bodies.nose_wheel]
mass = "70 kg"
[bodies.left_wheel]
mass = "120 kg"
[bodies.right_wheel]
mass = "120 kg"
[bodies.rollangle]
inertia = "2.2e4 kg*m^2"
[bodies.p_seat]
mass = "14 kg"
[bodies.p_torso]
mass = "45 kg"
[bodies.p_head]
mass = "5 kg"
[bodies.a_seat]
mass = "10 kg"
[bodies.a_body]
mass = "60 kg"
[bodies.b_seat]
mass = "10 kg"
[bodies.b_body]
mass = "60 kg"

[points.left_leg]
aft = "1 m"
left = "1.8 m"
[points.right_leg]
aft = "1 m"
right = "1.8 m"
[points.flight_deck]
forward = "6.5 m"
[points.row_3_mount]
aft = "2 m"
left = "0.6 m"
[points.row_9_mount]
aft = "7.5 m"
right = "0.6 m"

[links.nose_tyre]
top = "nose_wheel"
bottom = "ground:rn"
k = "8e5 N/m"
c = "1.5e3 N*s/m"
[links.left_tyre]
top = "left_wheel"
bottom = "ground:rl"
k = "1.2e6 N/m"
c = "2.5e3 N*s/m"
[links.right_tyre]
top = "right_wheel"
bottom = "ground:rr"
k = "1.2e6 N/m"
c = "2.5e3 N*s/m"
[links.nose_strut]
top = "v_2"
bottom = "nose_wheel"
k = "2.0e5 N/m"
c = "2.5e4 N*s/m"
actuator = "u_nose"
[links.left_strut]
top = "left_leg"
bottom = "left_wheel"
k = "3.0e5 N/m"
c = "4.5e4 N*s/m"
actuator = "u_left"
[links.right_strut]
top = "right_leg"
bottom = "right_wheel"
k = "3.0e5 N/m"
c = "4.5e4 N*s/m"
actuator = "u_right"
[links.p_mount]
top = "p_seat"
bottom = "flight_deck"
k = "4e4 N/m"
c = "1e3 N*s/m"
[links.p_cushion]
top = "p_torso"
bottom = "p_seat"
k = "6e4 N/m"
c = "2e3 N*s/m"
[links.p_neck]
top = "p_head"
bottom = "p_torso"
k = "1.5e5 N/m"
c = "3e2 N*s/m"
[links.a_mount]
top = "a_seat"
bottom = "row_3_mount"
k = "5e4 N/m"
c = "1e3 N*s/m"
[links.a_cushion]
top = "a_body"
bottom = "a_seat"
k = "7e4 N/m"
c = "2e3 N*s/m"
[links.b_mount]
top = "b_seat"
bottom = "row_9_mount"
k = "5e4 N/m"
c = "1e3 N*s/m"
[links.b_cushion]
top = "b_body"
bottom = "b_seat"
k = "7e4 N/m"
c = "2e3 N*s/m"

[occupants.pilot]
bodies = ["p_seat", "p_torso", "p_head"]
point = "flight_deck"
[occupants.row3]
bodies = ["a_seat", "a_body"]
point = "row_3_mount"
[occupants.row9]
bodies = ["b_seat", "b_body"]
point = "row_9_mount"
"""


BEAM_TAIL_TOML = """
[model]
name = "beamtail"
title = "Seven-node beam fuselage without roll (no lateral offsets), gears on points between nodes, three occupants"

[fuselage]
beam = "hull"

[beams.hull]
label = "hull"
aft = ["-9 m", "-6 m", "-3 m", "0 m", "2 m", "5 m", "9 m"]
EI = ["8e7 N*m^2", "9e7 N*m^2", "1.1e8 N*m^2", "1.1e8 N*m^2", "9e7 N*m^2", "6e7 N*m^2"]
mass_per_length = "150 kg/m"
node_masses = ["0 kg", "200 kg", "1800 kg", "3000 kg", "2200 kg", "500 kg", "100 kg"]
node_inertias = ["0 kg*m^2", "0 kg*m^2", "400 kg*m^2", "900 kg*m^2", "600 kg*m^2", "0 kg*m^2", "0 kg*m^2"]
dof_names = ["z", "slope"]

[bodies.nw]
mass = "60 kg"
[bodies.mw_port]
mass = "110 kg"
[bodies.mw_stbd]
mass = "110 kg"
[bodies.cpt_seat]
mass = "12 kg"
[bodies.cpt_pelvis]
mass = "25 kg"
[bodies.cpt_torso]
mass = "30 kg"
[bodies.cpt_head]
mass = "5 kg"
[bodies.pax1_seat]
mass = "9 kg"
[bodies.pax1]
mass = "70 kg"
[bodies.pax2_seat]
mass = "9 kg"
[bodies.pax2]
mass = "75 kg"

[points.nose_leg]
forward = "7.5 m"
[points.port_leg]
aft = "1.2 m"
[points.stbd_leg]
aft = "1.2 m"
[points.cockpit]
forward = "8.2 m"
[points.row_2]
forward = "1.5 m"
[points.row_12]
aft = "6.5 m"

[links.nose_tyre]
top = "nw"
bottom = "ground:g_nose"
k = "7e5 N/m"
c = "1.2e3 N*s/m"
[links.port_tyre]
top = "mw_port"
bottom = "ground:g_port"
k = "1.1e6 N/m"
c = "2.2e3 N*s/m"
[links.stbd_tyre]
top = "mw_stbd"
bottom = "ground:g_stbd"
k = "1.1e6 N/m"
c = "2.2e3 N*s/m"
[links.nose_oleo]
top = "nose_leg"
bottom = "nw"
k = "1.8e5 N/m"
c = "2.2e4 N*s/m"
actuator = "f_nose"
[links.port_oleo]
top = "port_leg"
bottom = "mw_port"
k = "2.8e5 N/m"
c = "4.0e4 N*s/m"
actuator = "f_port"
[links.stbd_oleo]
top = "stbd_leg"
bottom = "mw_stbd"
k = "2.8e5 N/m"
c = "4.0e4 N*s/m"
actuator = "f_stbd"
[links.cpt_mount]
top = "cpt_seat"
bottom = "cockpit"
k = "4.5e4 N/m"
c = "1.1e3 N*s/m"
[links.cpt_cushion]
top = "cpt_pelvis"
bottom = "cpt_seat"
k = "5.5e4 N/m"
c = "1.8e3 N*s/m"
[links.cpt_spine]
top = "cpt_torso"
bottom = "cpt_pelvis"
k = "8e4 N/m"
c = "1.5e3 N*s/m"
[links.cpt_neck]
top = "cpt_head"
bottom = "cpt_torso"
k = "1.4e5 N/m"
c = "3e2 N*s/m"
[links.pax1_mount]
top = "pax1_seat"
bottom = "row_2"
k = "5e4 N/m"
c = "1e3 N*s/m"
[links.pax1_cushion]
top = "pax1"
bottom = "pax1_seat"
k = "6.5e4 N/m"
c = "2e3 N*s/m"
[links.pax2_mount]
top = "pax2_seat"
bottom = "row_12"
k = "5e4 N/m"
c = "1e3 N*s/m"
[links.pax2_cushion]
top = "pax2"
bottom = "pax2_seat"
k = "6.5e4 N/m"
c = "2e3 N*s/m"

[occupants.captain]
bodies = ["cpt_seat", "cpt_pelvis", "cpt_torso", "cpt_head"]
point = "cockpit"
[occupants.front_row]
bodies = ["pax1_seat", "pax1"]
point = "row_2"
[occupants.back_row]
bodies = ["pax2_seat", "pax2"]
point = "row_12"
"""


def model_from_toml(text, name, variant="full"):
    """A model of a TOML description string (see docs/model-format.md)."""
    from aircraft_ss.model.core import Model
    from aircraft_ss.model.reader import parse_description
    from aircraft_ss.model.variants import make_variant

    return Model(make_variant(parse_description(text, f"<{name}>"), variant), variant)


@pytest.fixture(scope="session")
def turboprop():
    """The rigid turboprop of :data:`TURBOPROP_TOML` (renamed bodies, inferred roles)."""
    return model_from_toml(TURBOPROP_TOML, "turboprop")


@pytest.fixture(scope="session")
def beam_cabin():
    """The beam-fuselage model of :data:`BEAM_CABIN_TOML` (a gear on a beam node, three occupants)."""
    return model_from_toml(BEAM_CABIN_TOML, "beamcabin")


@pytest.fixture(scope="session")
def beam_tail():
    """The beam-fuselage model of :data:`BEAM_TAIL_TOML` (no roll, gears on points, three occupants)."""
    return model_from_toml(BEAM_TAIL_TOML, "beamtail")
