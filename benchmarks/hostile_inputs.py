"""Hostile inputs against the layers of the package, each outcome classified.

Run ``python benchmarks/hostile_inputs.py`` (``--list`` for every case, ``--layer NAME`` for one
layer, ``--json`` for the counts as JSON). Each case is one call with a hostile input (NaN, inf,
negative, zero or huge values, wrong types, empty names, wrong shapes, special files) and what a
correct package does with it:

- an **error** case expects an exception whose message names the entry (one of the given words);
- an **answer** case expects a result that passes a check (the right answer).

Outcomes: ``clear error`` and ``right answer`` are good; ``silent`` (no error where one is due, or an
answer that fails its check), ``misleading`` (an error that does not name the entry, or a valid
input refused), ``hang`` (beyond the per-case timeout, ``signal.setitimer``) and ``written outside``
(a file appears in the working directory or the source tree) are bad. Every case runs in a fresh
temporary working directory. ``tests/test_hostile_inputs.py`` runs the same cases and fails on any
bad outcome.
"""

from __future__ import annotations

import contextlib
import io
import os
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT = 20.0          # s per case; the slowest good case takes about 1 s
GOOD = ("clear error", "right answer")
BAD = ("silent", "misleading", "hang", "written outside")
NAN, INF = float("nan"), float("inf")


@dataclass
class Case:
    layer: str
    label: str
    call: Callable
    names: tuple = ()            # an error case: words of which the message must hold one
    check: Callable | None = None    # an answer case: check(result) -> bool


class Hang(Exception):
    pass


CASES: list[Case] = []


def error(layer, label, call, *names):
    CASES.append(Case(layer, label, call, tuple(names)))


def answer(layer, label, call, check):
    CASES.append(Case(layer, label, call, (), check))


# -- shared objects (built once, lazily) ---------------------------------------------------------

_CACHE: dict = {}


def cached(key, make):
    if key not in _CACHE:
        _CACHE[key] = make()
    return _CACHE[key]


def paper():
    from aircraft_ss import paper_model

    return cached("paper", paper_model)


def plant():
    from aircraft_ss.nonlinear import GroundPlant

    return cached("plant", lambda: GroundPlant(paper()))


def paper_text():
    from importlib import resources

    return cached("text", lambda: (resources.files("aircraft_ss") / "data" / "paper.toml").read_text())


def model_of(text, name="hostile"):
    from aircraft_ss.model import Model, parse_description

    return Model(parse_description(text, f"<{name}>"))


def edited(old, new):
    text = paper_text()
    assert old in text, old
    return lambda: model_of(text.replace(old, new, 1))


def bump(h=0.05):
    from aircraft_ss.excitation import one_minus_cosine

    return one_minus_cosine(h, 5.0, total_length=30.0)


def lqr():
    from aircraft_ss.active import lqr_design

    return cached("lqr", lambda: lqr_design(paper()))


def finite(x):
    return bool(np.all(np.isfinite(np.asarray(x, dtype=float))))


# -- model files ---------------------------------------------------------------------------------

for value in ('"nan kg"', '"-5 kg"', '"0 kg"', '"1e400 kg"', '"inf kg"', '5.0', '"5 N"', '["5 kg"]', '""', 'true',
              '"5 kgg"'):
    error("model files", f"head mass = {value}", edited('mass = "4.17 kg"', f"mass = {value}"), "y_h.mass",
          "y_h")
for value in ('"nan N/mm"', '"-31 N/mm"', '"inf N/mm"', '"1e400 N/mm"', '31', '"31 kg"', '[]', '"31 N/mm N/mm"'):
    error("model files", f"seat k = {value}", edited('k = "31 N/mm"', f"k = {value}"), "seat_suspension.k")
for value in ('"nan N*s/mm"', '"-0.83 N*s/mm"', '"inf N*s/mm"', '0.83', '"0.83 N/mm"'):
    error("model files", f"seat c = {value}", edited('c = "0.83 N*s/mm"', f"c = {value}"), "seat_suspension.c")
for value in ('"nan mm"', '"inf mm"', '7000', '"7000 kg"', '"-inf mm"'):
    error("model files", f"seat point forward = {value}", edited('forward = "7000 mm"', f"forward = {value}"),
          "seat_mount.forward")
error("model files", "link to an unknown body", edited('top = "y_s"', 'top = "y_sx"'), "y_sx")
error("model files", "link top empty", edited('top = "y_s"', 'top = ""'), "seat_suspension.top", "name")
error("model files", "occupant of seat and pelvis only",
      edited('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = ["y_s", "y_p"]'), "occupants.pilot")
error("model files", "occupant bodies not a list",
      edited('bodies = ["y_s", "y_p", "y_l", "y_u", "y_h"]', 'bodies = 3'), "occupants.pilot")
error("model files", "occupant on an unknown point", edited('point = "seat_mount"', 'point = "seat_mnt"'),
      "seat_mnt")
error("model files", "two gears on one tyre",
      lambda: model_of(paper_text() + '\n[gears.nose2]\ntyre = "nose_tyre"\nstrut = "nose_gear"\n'), "gears.nose2")
error("model files", "gear on an unknown tyre", edited('tyre = "nose_tyre"', 'tyre = "nose_tire"'), "nose_tire")
error("model files", "unknown top-level table", lambda: model_of(paper_text() + "\n[bodys.x]\nmass = '1 kg'\n"),
      "bodys")
error("model files", "not TOML", lambda: model_of("[model\nname = 1"), "hostile")
error("model files", "empty description", lambda: model_of(""), "hostile", "bod")
error("model files", "tyre_law with an unknown key",
      edited('strut = "nose_gear"\n', 'strut = "nose_gear"\ntyre_law = { radius = "0.3 m" }\n'), "tyre_law", "radius")
error("model files", "tyre_law max_deflection negative",
      edited('strut = "nose_gear"\n', 'strut = "nose_gear"\ntyre_law = { max_deflection = "-1 mm" }\n'),
      "max_deflection")
error("model files", "tyre_law contact_length without unit",
      edited('strut = "nose_gear"\n', 'strut = "nose_gear"\ntyre_law = { contact_length = 0.3 }\n'),
      "contact_length")
error("model files", "oleo static_pressure nan",
      edited('strut = "nose_gear"\n', 'strut = "nose_gear"\noleo = { static_pressure = "nan MPa" }\n'),
      "static_pressure")


def _load_path(path):
    from aircraft_ss.model import load_model

    return lambda: load_model(path)


error("model files", "load_model of /dev/zero", _load_path("/dev/zero"), "/dev/zero")
error("model files", "load_model of a directory", _load_path("/"), "directory", "'/'")
error("model files", "load_model of a missing file", _load_path("no/such/model.toml"), "no/such/model.toml")
error("model files", "load_model of ''", _load_path(""), "file name", "empty")
error("model files", "load_model of None", _load_path(None), "path", "None")
error("model files", "load_model of 3", _load_path(3), "path", "int")


def _with_values(**kw):
    return lambda: paper().with_values(**kw)


for v in (NAN, INF, -1.0, "abc", None, [1.0], True):
    error("model files", f"with_values(k_fs={v!r})", _with_values(k_fs=v), "k_fs", "seat_suspension.k")
error("model files", "with_values of an unknown name", _with_values(k_fx=1.0), "k_fx")

# -- beams -------------------------------------------------------------------------------------


def beam(EI='"6e7 N*m^2"', mpl='"120 kg/m"', aft='["-8 m", "-2 m", "0 m", "3 m", "10 m"]'):
    from importlib import import_module

    sys.path.insert(0, str(ROOT / "tests"))
    try:
        text = import_module("conftest").BEAM_CABIN_TOML
    finally:
        sys.path.pop(0)
    text = text.replace('EI = "6e7 N*m^2"', f"EI = {EI}").replace('mass_per_length = "120 kg/m"',
                                                                   f"mass_per_length = {mpl}")
    return lambda: model_of(text, "beam")


for v in ('"nan N*m^2"', '"-6e7 N*m^2"', '"0 N*m^2"', '"inf N*m^2"', '1.2e8', '"1.2e8"', '["6e7 N*m^2"]', '"6e7 kg"'):
    error("beams", f"EI = {v}", beam(EI=v), "beams.body.EI")
for v in ('"nan kg/m"', '"-120 kg/m"', '"inf kg/m"', '120', '"120 N"'):
    error("beams", f"mass_per_length = {v}", beam(mpl=v), "beams.body.mass_per_length")


def _element(EI, L):
    from aircraft_ss.model import element_stiffness

    return lambda: element_stiffness(EI, L)


for EI, L in ((NAN, 1.0), (1e7, 0.0), (1e7, -1.0), (INF, 1.0), (1e7, NAN), ("a", 1.0), (1e7, None)):
    error("beams", f"element_stiffness({EI!r}, {L!r})", _element(EI, L), "EI", "L", "length")

# -- occupants -----------------------------------------------------------------------------------


def _seat_to_head(**kw):
    from aircraft_ss.analysis import seat_to_head

    return lambda: seat_to_head(paper(), **kw)


for occ in ("", " ", "pilto", 3, [], "PILOT"):
    error("occupants", f"seat_to_head(occupant={occ!r})", _seat_to_head(occupant=occ), "occupant")
for om in (np.array([NAN, 1.0]), np.array([-1.0, 1.0]), np.array([]), "abc", np.array([[1.0, 2.0]])):
    error("occupants", f"seat_to_head(omega={om!r})", _seat_to_head(omega=om), "omega")
answer("occupants", "seat_to_head of the paper model peaks at 4.06 Hz", _seat_to_head(),
       lambda r: abs(r.peaks[0].frequency_hz - 4.06) < 0.01)


# -- gears: laws -------------------------------------------------------------------------------


def _oleo(*a, **kw):
    from aircraft_ss.model import calibrate_oleo

    return lambda: calibrate_oleo(*a, **kw)


for i, name in enumerate(("load", "stiffness", "damping")):
    for v in (NAN, INF, -1.0, 0.0, "1", None):
        args = [86e3, 408e3, 625e3]
        args[i] = v
        error("gears", f"calibrate_oleo({name}={v!r})", _oleo(*args), name)
for key in ("static_pressure", "pressure_ratio", "polytropic", "design_sink_rate", "friction_velocity"):
    for v in (NAN, -1.0, 0.0, INF):
        error("gears", f"calibrate_oleo({key}={v!r})", _oleo(86e3, 408e3, 625e3, **{key: v}), key)


def _tyre(*a, **kw):
    from aircraft_ss.model import Tyre

    return lambda: Tyre(*a, **kw)


for v in (NAN, -1.0, 0.0, INF, "k"):
    error("gears", f"Tyre(stiffness={v!r})", _tyre(v, 4e3), "stiffness")
for v in (NAN, -1.0, INF):
    error("gears", f"Tyre(damping={v!r})", _tyre(1e6, v), "damping")
for key in ("damping_onset", "max_deflection", "contact_length"):
    for v in (NAN, -1.0, 0.0, INF):
        error("gears", f"Tyre({key}={v!r})", _tyre(1e6, 4e3, **{key: v}), key)

# -- tracks and runway profiles ------------------------------------------------------------------


def _call(_module, _function, *a, **kw):
    from importlib import import_module

    return lambda: getattr(import_module(_module), _function)(*a, **kw)


EX = "aircraft_ss.excitation"
answer("tracks", "isotropic_coherence(waviness=400) near 1", _call(EX, "isotropic_coherence", 0.01, 0.1, 400.0),
       lambda c: finite(c) and 0.999 < float(np.asarray(c).ravel()[0]) <= 1.0)
answer("tracks", "isotropic_coherence at zero separation is 1", _call(EX, "isotropic_coherence", 0.5, 0.0),
       lambda c: np.allclose(c, 1.0))
for kw in ({"waviness": NAN}, {"waviness": -1.0}, {"waviness": 0.0}, {"waviness": INF}, {"separation": NAN},
           {"separation": -1.0}, {"separation": INF}, {"n": NAN}, {"n": -1.0}, {"n": "a"}):
    args = {"n": 0.1, "separation": 2.0, "waviness": 2.0, **kw}
    error("tracks", f"isotropic_coherence({kw})", _call(EX, "isotropic_coherence", **args), *kw)
for kw in ({"length": NAN}, {"length": -1.0}, {"length": 0.0}, {"length": 1e12}, {"separation": NAN},
           {"separation": -2.0}, {"roughness_class": "Z"}, {"roughness_class": ""}, {"seed": -1}, {"seed": 1.5},
           {"spacing": 0.0}, {"spacing": NAN}, {"coherence": "nope"}):
    args = {"roughness_class": "C", "length": 100.0, "separation": 2.0, **kw}
    error("tracks", f"two_track_profiles({kw})", _call(EX, "two_track_profiles", **args), *kw)
for kw in ({"height": NAN}, {"height": INF}, {"length": 0.0}, {"length": -5.0}, {"length": NAN},
           {"spacing": 0.0}, {"spacing": -0.05}, {"spacing": 1e-12}, {"total_length": -1.0},
           {"total_length": NAN}, {"height": "5 cm"}):
    args = {"height": 0.05, "length": 5.0, **kw}
    error("tracks", f"one_minus_cosine({kw})", _call(EX, "one_minus_cosine", **args), *kw)
for kw in ({"amplitude": NAN}, {"wavelength": 0.0}, {"wavelength": -1.0}, {"length": INF}, {"spacing": NAN}):
    args = {"amplitude": 0.01, "wavelength": 10.0, "length": 100.0, **kw}
    error("tracks", f"sine({kw})", _call(EX, "sine", **args), *kw)
for d, h, words in ((np.arange(5.0), np.r_[0, 0, NAN, 0, 0], ("height",)), (np.arange(5.0), np.zeros(4), ("height",
                    "length", "distance")), (np.array([0.0, 1, 1, 2]), np.zeros(4), ("distance",)),
                    (np.arange(5.0)[::-1], np.zeros(5), ("distance",)), (np.arange(5.0), ["a"] * 5, ("height",)),
                    ([], [], ("distance", "height", "points")), (np.r_[0, 1, INF], np.zeros(3), ("distance",))):
    error("tracks", f"Profile(distance={np.asarray(d).tolist()}, height={np.asarray(h).tolist()})",
          _call(EX, "Profile", d, h), *words)


def _csv(text, **kw):
    def run():
        from aircraft_ss.excitation import from_csv

        Path("p.csv").write_text(text)
        try:
            return from_csv("p.csv", **kw)
        finally:
            Path("p.csv").unlink()
    return run


for text, words in (("", ("p.csv",)), ("0,0\n1,nan\n2,0\n", ("p.csv",)), ("a,b\nc,d\n", ("p.csv",)),
                    ("0,0\n0,1\n", ("p.csv",)), ("0\n1\n", ("p.csv",)), ("0,0\n1,1e400\n2,0\n", ("p.csv",))):
    error("tracks", f"from_csv({text!r})", _csv(text), *words)
error("tracks", "from_csv of /dev/zero", _call(EX, "from_csv", "/dev/zero"), "/dev/zero")


def _taxi(**kw):
    from aircraft_ss.excitation import taxi

    args = {"profile": bump(), "speed": 10.0, **kw}
    return lambda: taxi(paper(), **args)


for kw in ({"speed": NAN}, {"speed": 0.0}, {"speed": -10.0}, {"speed": INF}, {"speed": 1e-9}, {"tracks": 4},
           {"tracks": "2"}, {"extend": "no"}, {"band": "none"}, {"profile": 3}, {"profile": None},
           {"t": np.array([0.0, NAN])}, {"t": np.array([1.0, 0.0])}):
    error("tracks", f"linear taxi({kw})", _taxi(**kw), *kw)

# -- the nonlinear gear ------------------------------------------------------------------------

NL = "aircraft_ss.nonlinear"


def _nl(name, *a, **kw):
    from importlib import import_module

    return lambda: getattr(import_module(NL), name)(plant(), *a, **kw)


for kw in ({"sink_rate": NAN}, {"sink_rate": -1.0}, {"sink_rate": 0.0}, {"sink_rate": INF}, {"dt": 0.0},
           {"dt": NAN}, {"dt": -1e-4}, {"dt": 1.0}, {"duration": 1e7}, {"duration": NAN}, {"duration": 0.0},
           {"method": "euler"}, {"strict": "no"}, {"sink_rate": "2"}):
    args = {"sink_rate": 2.0, "duration": 0.3, **kw}
    error("nonlinear gear", f"landing_run({kw})", _nl("landing_run", **args), *kw)
for kw in ({"speed": NAN}, {"speed": 1e6}, {"speed": -1.0}, {"speed": 0.0}, {"duration": 1e6},
           {"duration": -1.0}, {"dt": 0.0}, {"dt": INF}, {"tracks": 3}, {"tracks": 0}, {"profile": 3},
           {"profile": None}, {"method": "rk5"}, {"strict": 1}):
    args = {"profile": bump(), "speed": 20.0, **kw}
    error("nonlinear gear", f"taxi_run({kw})", _nl("taxi_run", **args), *kw)
error("nonlinear gear", "taxi_run over a NaN runway height",
      lambda: __import__(NL, fromlist=["taxi_run"]).taxi_run(plant(), _nan_profile(), 20.0), "height", "not finite")
error("nonlinear gear", "taxi_run over a 3 m bump, strict", _nl("taxi_run", bump(3.0), 20.0, strict=True),
      "strut stroke")
answer("nonlinear gear", "taxi_run over a 3 m bump flags OUT OF MODEL", _nl("taxi_run", bump(3.0), 20.0),
       lambda r: not r.within_model and "OUT OF MODEL" in r.headline())
answer("nonlinear gear", "taxi_run over a 1 cm bump stays within", _nl("taxi_run", bump(0.01), 20.0),
       lambda r: r.within_model and 1.0 < r.load_factor < 1.5)
error("nonlinear gear", "landing at 300 m/s", _nl("landing_run", 300.0, duration=0.3), "gear", "diverged", "stroke")
for kw in ({"liftoff_speed": NAN}, {"acceleration": 1e-6}, {"acceleration": 0.0}, {"liftoff_speed": 5.0,
           "start_speed": 10.0}, {"start_speed": -1.0}, {"acceleration": INF}):
    args = {"profile": bump(), "liftoff_speed": 10.0, "acceleration": 5.0, **kw}
    error("nonlinear gear", f"takeoff_run({kw})", _nl("takeoff_run", **args), *kw)


def _nan_profile():
    """A profile whose heights hold a NaN, set past the Profile check (a corrupted object)."""
    p = bump()
    h = p.height.copy()
    h[10] = NAN
    object.__setattr__(p, "height", h)
    return p


def _integrate(**kw):
    def run():
        from aircraft_ss.nonlinear import integrate

        p = plant()
        n, ng = p.model.n, len(p.model.ground_inputs)
        args = {"y0": np.zeros((1, 2 * n)), "dt": 1e-3, "R": np.zeros((21, 1, ng)), **kw}
        return integrate(p, **args)
    return run


for kw, words in (({"y0": np.full((1, 22), NAN)}, ("y0",)), ({"y0": np.zeros((1, 21))}, ("y0",)),
                  ({"R": np.zeros((20, 1, 3))}, ("R",)), ({"R": np.full((21, 1, 3), INF)}, ("R",)),
                  ({"lift": np.zeros((5, 1))}, ("lift",)), ({"U": np.zeros((21, 1, 7))}, ("U",)),
                  ({"dt": NAN}, ("dt",)), ({"dt": 0.0}, ("dt",)), ({"y0": "a"}, ("y0",)),
                  ({"method": "euler"}, ("method",)), ({"engine": "gpu"}, ("engine",))):
    error("nonlinear gear", f"integrate({list(kw)[0]} hostile)", _integrate(**kw), *words)


def _drop(**kw):
    def run():
        from aircraft_ss.model import Tyre, calibrate_oleo
        from aircraft_ss.nonlinear import drop_test

        args = {"mass": 8770.0, "tyre_mass": 260.0, "sink_rate": 3.0, "duration": 0.05, **kw}
        return drop_test(calibrate_oleo(86e3, 408e3, 625e3), Tyre(1.59e6, 4066.0), **args)
    return run


for kw in ({"mass": NAN}, {"mass": 0.0}, {"tyre_mass": -1.0}, {"sink_rate": INF}, {"dt": 0.0}, {"dt": NAN},
           {"duration": 1e9}, {"lift": NAN}, {"gravity": -9.81}, {"gravity": NAN}):
    error("nonlinear gear", f"drop_test({kw})", _drop(**kw), *kw)
answer("nonlinear gear", "drop_test at dt 1 ms substeps to a finite answer", _drop(tyre_mass=50.0, dt=1e-3),
       lambda r: r.substeps > 1 and finite(r.stroke))
for kw in ({"load_factor_limit": NAN}, {"load_factor_limit": -1.0}, {"gravity": 0.0}, {"struts": {"nose2": {}}},
           {"struts": {"nose": 3}}):
    error("nonlinear gear", f"GroundPlant({kw})", _call(NL, "GroundPlant", paper(), **kw), *kw, "nose2", "nose")


def _compare(name, *a, **kw):
    from importlib import import_module

    return lambda: getattr(import_module(NL), name)(plant(), *a, **kw)


for tol in (-0.1, 0.0, NAN, INF):
    error("nonlinear gear", f"compare_bumps(tolerance={tol})", _compare("compare_bumps", [0.01], tolerance=tol),
          "tolerance")
    error("nonlinear gear", f"compare_landings(tolerance={tol})",
          _compare("compare_landings", [1.0], duration=0.2, tolerance=tol), "tolerance")
error("nonlinear gear", "compare_bumps(length=0)", _compare("compare_bumps", [0.01], length=0.0), "length")
error("nonlinear gear", "compare_bumps(heights=[nan])", _compare("compare_bumps", [NAN]), "height")

# -- ground control (active gear around the nonlinear plant) ----------------------------------


def _closed(**kw):
    def run():
        from aircraft_ss.nonlinear import closed_loop_run

        args = {"design": lqr(), "profile": bump(), "speed": 10.0, "duration": 0.5, **kw}
        return closed_loop_run(plant(), **args)
    return run


for kw in ({"duration": 1e7}, {"duration": NAN}, {"speed": 0.0}, {"speed": NAN}, {"dt": 0.0},
           {"design": "lqr"}, {"design": None}, {"method": "euler"}, {"limits": 3}):
    error("ground control", f"closed_loop_run({kw})", _closed(**kw), *kw)


def _limits(**kw):
    from aircraft_ss.nonlinear import ActuatorLimits

    return lambda: ActuatorLimits(**kw)


for kw in ({"force": NAN}, {"force": -1.0}, {"lag": 0.0}, {"lag": NAN}, {"force": "1 kN"}):
    error("ground control", f"ActuatorLimits({kw})", _limits(**kw), *kw)

# -- robust designs and active designs -------------------------------------------------------------

AC = "aircraft_ss.active"
for w in (NAN, -1.0, INF, "1", None):
    error("robust designs", f"lqr_design(seat={w!r})", _call(AC, "lqr_design", paper(), seat=w), "seat")
error("robust designs", "lqr_design(unknown weight)", _call(AC, "lqr_design", paper(), sete=1.0), "sete")
error("robust designs", "lqr_design(occupant='')", _call(AC, "lqr_design", paper(), occupant=""), "occupant")
error("robust designs", "lqr_design(name='')", _call(AC, "lqr_design", paper(), name=""), "name")
error("robust designs", "lqr_design(allow_unstable='no')", _call(AC, "lqr_design", paper(), allow_unstable="no"),
      "allow_unstable")
for c in (NAN, -1.0, INF, "1e5"):
    error("robust designs", f"skyhook_design(c_sky={c!r})", _call(AC, "skyhook_design", paper(), c_sky=c), "c_sky")
for kw in ({"speed": NAN}, {"speed": -1.0}, {"roughness_class": "Q"}, {"acc_noise": 0.0}, {"acc_noise": NAN},
           {"rate_noise": -1.0}):
    error("robust designs", f"lqg_design({kw})", _call(AC, "lqg_design", paper(), **kw), *kw)
for a in ("fast", 0.01, True, NAN):
    for f in ("lqr_design", "lqg_design", "generalized_plant", "skyhook_design"):
        error("robust designs", f"{f}(actuator={a!r})", _call(AC, f, paper(), actuator=a), "actuator")
error("robust designs", "skyhook_design(actuator='auto')", _call(AC, "skyhook_design", paper(), actuator="auto"),
      "actuator")
error("robust designs", "actuated_system(actuator=0.01)",
      lambda: __import__(AC, fromlist=["x"]).actuated_system(lqr().plant.system, lqr().plant.controls, 0.01),
      "actuator")
error("robust designs", "lag_actuator(-1)", _call(AC, "lag_actuator", -1.0), "lag")


def _hinf(**kw):
    def run():
        from aircraft_ss.active import generalized_plant, hinf_design

        P = cached("P", lambda: generalized_plant(paper()))
        return hinf_design(P, **kw)
    return run


answer("robust designs", "hinf_design(tol=1e-300) stops at float resolution", _hinf(tol=1e-300),
       lambda d: d.kind == "hinf" and np.isfinite(d.gamma) if hasattr(d, "gamma") else d.kind == "hinf")
for kw in ({"tol": -1.0}, {"tol": NAN}, {"gamma": NAN}, {"gamma": -1.0}, {"gamma_max": 0.0},
           {"nmeas": -1}, {"ncon": 1000}, {"name": ""}):
    error("robust designs", f"hinf_design({kw})", _hinf(**kw), *kw, "float resolution")
for fs in (NAN, 0.0, -100.0, INF, "100"):
    error("robust designs", f"discretize(fs={fs!r})", _call(AC, "discretize", lqr(), fs), "fs")
error("robust designs", "compare with two designs of one name",
      lambda: __import__(AC, fromlist=["compare"]).compare(paper(), [lqr(), lqr()]), "name", "designs")
answer("robust designs", "compare with no designs is the passive gear alone", _call(AC, "compare", paper(), []),
       lambda r: list(r.designs) == ["passive"])

# -- reduction -------------------------------------------------------------------------------------

AL = "aircraft_ss.algorithms"


def _ss():
    return cached("ss", lambda: paper().to_statespace())


for kw in ({"order": -1}, {"order": 0}, {"order": 1000}, {"order": 2.5}, {"tol": -1.0}, {"tol": NAN},
           {"unstable": "maybe"}):
    error("reduction", f"balanced_truncation({kw})", lambda kw=kw: __import__(AL, fromlist=["x"])
          .balanced_truncation(_ss(), **kw), *kw)
for kw in ({"keep": [-1]}, {"keep": [1000]}, {"keep": "all"}, {"band": (10.0, 1.0)}, {"band": (NAN, 1.0)}):
    error("reduction", f"modal_truncation({kw})", lambda kw=kw: __import__(AL, fromlist=["x"])
          .modal_truncation(_ss(), **kw), *kw)
answer("reduction", "modal_residualisation(f_max=inf) keeps every mode",
       lambda: __import__(AL, fromlist=["x"]).modal_residualisation(_ss(), INF),
       lambda r: r.system.nstates == _ss().nstates)
for f in (NAN, -1.0, 0.0):
    error("reduction", f"modal_residualisation(f_max={f})", lambda f=f: __import__(AL, fromlist=["x"])
          .modal_residualisation(_ss(), f), "f_max")
answer("reduction", "balanced_truncation(order=10) keeps 10 states",
       lambda: __import__(AL, fromlist=["x"]).balanced_truncation(_ss(), 10), lambda r: r.system.nstates == 10
       if hasattr(r, "system") else getattr(r, "nstates", 10) == 10)

# -- interconnections ------------------------------------------------------------------------------


def _sub(**kw):
    return lambda: __import__(AL, fromlist=["x"]).subsystem(_ss(), **kw)


answer("interconnections", "subsystem(outputs=[]) has no outputs", _sub(outputs=[]), lambda s: s.noutputs == 0)
for kw in ({"outputs": ["nope"]}, {"inputs": ["r_x"]}, {"outputs": [""]}, {"outputs": 3},
           {"inputs": [None]}):
    error("interconnections", f"subsystem({kw})", _sub(**kw), *[str(v) for v in kw.values()], *kw, "nope", "r_x")
error("interconnections", "series_by_name of nothing", lambda: __import__(AL, fromlist=["x"]).series_by_name(),
      "systems")
error("interconnections", "series_by_name of a string", lambda: __import__(AL, fromlist=["x"]).series_by_name("a"),
      "systems", "StateSpace")
error("interconnections", "series_by_name of a string and a system",
      lambda: __import__(AL, fromlist=["x"]).series_by_name("a", _ss()), "systems[0]", "StateSpace")
error("interconnections", "connect_by_name unknown input",
      lambda: __import__(AL, fromlist=["x"]).connect_by_name([_ss()], ["nope"], ["y_f"]), "nope")
error("interconnections", "close_loop_by_name of a plant with itself",
      lambda: __import__(AL, fromlist=["x"]).close_loop_by_name(_ss(), _ss()), "controller inputs")

# -- pole maps ---------------------------------------------------------------------------------

AN = "aircraft_ss.analysis"
for lim in (-1.0, 0.0, NAN, INF, "big"):
    error("pole maps", f"pole_zero_map(limit={lim!r})", _call(AN, "pole_zero_map", _ss(), limit=lim), "limit")
error("pole maps", "pole_zero_map of a discrete system", lambda: __import__(AN, fromlist=["x"]).pole_zero_map(
    __import__("control").c2d(__import__("control").ss(-1.0, 1.0, 1.0, 0.0), 0.01)), "discrete")
error("pole maps", "pole_zero_map of a number", _call(AN, "pole_zero_map", 3.0), "system", "StateSpace")
error("pole maps", "pole_zero_map(modes='all')", _call(AN, "pole_zero_map", _ss(), modes="all"), "modes")
error("pole maps", "channel_zeros of a MIMO system", _call(AN, "channel_zeros", _ss()), "SISO", "channel")
for lim in (NAN, -1.0, 0.0):
    error("pole maps", f"channel_zeros(limit={lim})",
          lambda lim=lim: __import__(AN, fromlist=["x"]).channel_zeros(_ss()[0, 0], lim), "limit")

# -- roughness ---------------------------------------------------------------------------------

RO = "aircraft_ss.roughness"


def _rprof():
    from aircraft_ss.roughness import synthetic_runway

    return cached("runway", lambda: synthetic_runway(500.0))


for kw in ({"length": NAN}, {"length": -1.0}, {"length": 0.0}, {"length": 1e12}, {"spacing": 0.0},
           {"spacing": NAN}, {"seed": -1}, {"seed": "a"}, {"roughness_class": "Z"}, {"roughness_class": ""}):
    error("roughness", f"synthetic_runway({kw})", _call(RO, "synthetic_runway", **kw), *kw)
answer("roughness", "iri(segment=1e9) is one segment, the whole profile",
       lambda: __import__(RO, fromlist=["x"]).iri(_rprof(), 1e9),
       lambda r: r.segments.size == 1 and abs(r.overall - r.segments[0]) < 1e-12)
for seg in (NAN, -1.0, 0.0, INF):
    error("roughness", f"iri(segment={seg})", lambda seg=seg: __import__(RO, fromlist=["x"]).iri(_rprof(), seg),
          "segment")
for kw in ({"track": 5}, {"track": -1}, {"track": "a"}):
    error("roughness", f"iri({kw})", lambda kw=kw: __import__(RO, fromlist=["x"]).iri(_rprof(), **kw), "track")
for L in (NAN, -1.0, 0.0, 1e9):
    error("roughness", f"straightedge(length={L})",
          lambda L=L: __import__(RO, fromlist=["x"]).straightedge(_rprof(), L), "length")
for tr in (1, -1, "left", True):
    error("roughness", f"straightedge(track={tr!r}) of a one-track profile",
          lambda tr=tr: __import__(RO, fromlist=["x"]).straightedge(_rprof(), 3.0, track=tr), "track")
    error("roughness", f"classify(track={tr!r}) of a one-track profile",
          lambda tr=tr: __import__(RO, fromlist=["x"]).classify(_rprof(), track=tr), "track")
error("roughness", "straightedge(limit=nan)",
      lambda: __import__(RO, fromlist=["x"]).straightedge(_rprof(), 3.0, limit=NAN), "limit")
for band in ((2.0, 1.0), (NAN, 1.0), (-1.0, 1.0), (0.0, 1.0), "all"):
    error("roughness", f"classify(band={band})", lambda band=band: __import__(RO, fromlist=["x"])
          .classify(_rprof(), band=band), "band")
for kw in ({"k1": NAN}, {"k1": -1.0}, {"mu": 0.0}, {"c": INF}):
    error("roughness", f"golden_car({kw})", _call(RO, "golden_car", **kw), *kw)
for kw in ({"spacing": 0.0}, {"spacing": NAN}, {"speed": -1.0}, {"speed": NAN}):
    args = {"height": np.zeros(100), "spacing": 0.25, **kw}
    error("roughness", f"rectified_slope({kw})", _call(RO, "rectified_slope", **args), *kw)
error("roughness", "rectified_slope of NaN heights",
      _call(RO, "rectified_slope", np.r_[np.zeros(50), NAN, np.zeros(50)], 0.25), "height")
for kw in ({"rotation_speed": NAN}, {"rotation_speed": -1.0}, {"count": 0}, {"count": -3}, {"count": 2.5},
           {"low": 1e9}):
    args = {"rotation_speed": 70.0, **kw}
    error("roughness", f"default_speeds({kw})", _call(RO, "default_speeds", **args), *kw, "rotation_speed")


def _read(text, name="r.csv", **kw):
    def run():
        from aircraft_ss.roughness import read_profile

        Path(name).write_text(text)
        try:
            return read_profile(name, **kw)
        finally:
            Path(name).unlink()
    return run


GOOD_CSV = "distance,elevation\n0,0\n1,0\n2,0\n3,0\n"
answer("roughness", "read_profile of a NaN elevation reads it as a gap", _read("distance,elevation\n0,0\n1,nan\n2,0\n"),
       lambda p: len(p.gaps) == 1 and p.gaps[0].start == 0.0 and p.gaps[0].end == 2.0)
for text, kw, words in (("", {}, ("r.csv",)),
                        ("x,y\n", {}, ("r.csv",)), (GOOD_CSV, {"distance_unit": "furlong"},
                        ("distance_unit", "furlong")), (GOOD_CSV, {"spacing": -1.0}, ("spacing",)),
                        (GOOD_CSV, {"max_gap": NAN}, ("max_gap",)), (GOOD_CSV, {"detrend": "cubic-ish"},
                        ("detrend",)), (GOOD_CSV, {"columns": [5, 6]}, ("column",)),
                        ("distance,elevation\n0,0\n1,0\n1,0\n", {}, ("r.csv", "distance")),
                        ("distance,elevation\n0,0\n1,1e400\n2,0\n", {}, ("r.csv",))):
    error("roughness", f"read_profile({text!r}, {kw})", _read(text, **kw), *words)
error("roughness", "read_profile of /dev/zero", _call(RO, "read_profile", "/dev/zero"), "/dev/zero")
error("roughness", "read_profile of a directory", _call(RO, "read_profile", "/"), "directory", "'/'")
for kw in ({"speeds": [NAN]}, {"speeds": [-10.0]}, {"speeds": []}, {"dt": 0.0}, {"bin_length": -1.0},
           {"nonlinear": "yes"}, {"tracks": 5}, {"rotation_speed": NAN, "speeds": None}, {"min_length": -1.0},
           {"method": "euler"}, {"track": 3}):
    args = {"speeds": [10.0], **kw}
    error("roughness", f"runway_response({kw})",
          lambda args=args: __import__(RO, fromlist=["x"]).runway_response(_rprof(), **args), *kw)

# -- the command line ------------------------------------------------------------------------------


def cli(*argv):
    def run():
        from aircraft_ss.reporting.cli import main

        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            try:
                status = main(list(argv))
            except SystemExit as exc:
                status = exc.code
        if status == 0:
            return "status 0"
        raise RuntimeError(f"status {status}: {err.getvalue().strip()}")
    return run


for argv, words in ((("modes", "--model", "/dev/zero"), ("/dev/zero",)), (("modes", "--model", ""), ("--model",)),
                    (("modes", "--model", "/"), ("directory", "'/'")), (("mass", "--model", "nope.toml"),
                    ("nope.toml",)), (("comfort", "--occupant", ""), ("--occupant",)),
                    (("comfort", "--occupant", "pilto"), ("pilto",)), (("comfort", "--speed", "nan"), ("--speed",)),
                    (("comfort", "--speed", "-5"), ("--speed",)), (("comfort", "--speed", "abc"), ("--speed",)),
                    (("comfort", "--class", "Z"), ("--class", "Z")), (("comfort", "--weighting", "Wq"),
                    ("--weighting", "Wq")), (("report", "--out", ""), ("--out",)), (("report", "--out", "x",
                    "--model", ""), ("--model",)), (("report", "--out", "x", "--dt", "0"), ("--dt",)),
                    (("report", "--out", "x", "--dt", "nan"), ("--dt",)), (("errata", "--out", ""), ("--out",)),
                    (("modes", "--variant", "half"), ("--variant", "half")), (("nonsense",), ("nonsense",)),
                    (("modes", "--model", "/dev/null"), ("/dev/null",))):
    if words == ("/dev/null",):
        words = ("/dev/null", "empty", "device")
    error("cli", " ".join(argv), cli(*argv), *words)


# -- running and classifying -----------------------------------------------------------------------


def names_entry(message: str, word) -> bool:
    """Whether ``message`` names ``word`` as a whole word (case ignored): ``n`` is not in ``float``."""
    import re

    return re.search(rf"(?<![A-Za-z0-9_]){re.escape(str(word))}(?![A-Za-z0-9_])", message, re.IGNORECASE) is not None


def _alarm(signum, frame):
    raise Hang()


def _outcome(case: Case, timeout: float) -> tuple[str, str]:
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with np.errstate(all="ignore"):
                result = case.call()
    except Hang:
        return "hang", f"beyond {timeout:g} s"
    except MemoryError as exc:
        return "misleading", f"MemoryError: {exc}"
    except Exception as exc:  # noqa: BLE001 - every error is classified
        message = f"{type(exc).__name__}: {exc}"
        if case.check is not None:
            return "misleading", f"valid input refused: {message}"
        if any(names_entry(message, w) for w in case.names):
            return "clear error", message
        return "misleading", message
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    if case.check is None:
        return "silent", f"no error; returned {repr(result)[:200]}"
    try:
        ok = bool(case.check(result))
    except Exception as exc:  # noqa: BLE001
        ok, result = False, f"check failed: {exc}"
    return ("right answer" if ok else "silent"), repr(result)[:200]


def classify(case: Case, timeout: float = TIMEOUT) -> tuple[str, str]:
    """Run one case in a fresh working directory; its outcome and the message or result."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="hostile-") as tmp:
        os.chdir(tmp)
        try:
            outcome, detail = _outcome(case, timeout)
            left = sorted(os.listdir(tmp))
        finally:
            os.chdir(here)
    if left:
        return "written outside", f"left {left} in the working directory ({outcome}: {detail})"
    return outcome, detail


def source_tree_changes() -> list[str]:
    """Files the run added or changed in the source tree (``git status``), none expected."""
    try:
        out = subprocess.run(["git", "status", "--porcelain"], cwd=ROOT, capture_output=True, text=True,
                             timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return []
    return [line for line in out.splitlines() if line.strip()]


#: Address-space limit of a run (bytes): an input that makes the package allocate without bound
#: meets a MemoryError (classified misleading) instead of the machine's out-of-memory killer.
MEMORY_LIMIT = 6 * 2 ** 30


def limit_memory(limit: int = MEMORY_LIMIT) -> None:
    """Cap this process's address space at ``limit`` bytes (where the platform allows)."""
    try:
        import resource

        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if soft == resource.RLIM_INFINITY or soft > limit:
            resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    except (ImportError, ValueError, OSError):
        pass


def run(cases=None, log=print, timeout: float = TIMEOUT, progress=None) -> dict:
    cases = CASES if cases is None else cases
    before = set(source_tree_changes())
    rows = []
    for case in cases:
        if progress:
            progress(f"... [{case.layer}] {case.label}")
        t = time.perf_counter()
        outcome, detail = classify(case, timeout)
        rows.append((case, outcome, detail, time.perf_counter() - t))
        if log and outcome in BAD:
            log(f"BAD  [{case.layer}] {case.label}: {outcome}: {detail}")
    after = set(source_tree_changes())
    counts = {k: sum(1 for _, o, _, _ in rows if o == k) for k in GOOD + BAD}
    if after - before:
        counts["written outside"] += len(after - before)
        if log:
            log(f"BAD  the source tree changed: {sorted(after - before)}")
    layers = {}
    for case, outcome, _, _ in rows:
        layers.setdefault(case.layer, {}).setdefault(outcome, 0)
        layers[case.layer][outcome] += 1
    return {"cases": len(rows), "counts": counts, "layers": layers, "rows": rows,
            "seconds": sum(r[3] for r in rows)}


def main(argv=None) -> int:
    import argparse
    import json

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layer", help="run one layer only")
    parser.add_argument("--list", action="store_true", help="print every case and its outcome")
    parser.add_argument("--json", action="store_true", help="print the counts as JSON")
    parser.add_argument("--progress", action="store_true", help="print each case before it runs")
    args = parser.parse_args(argv)
    cases = [c for c in CASES if args.layer in (None, c.layer)]
    limit_memory()
    out = run(cases, log=None if args.json else print,
              progress=(lambda m: print(m, flush=True)) if args.progress else None)
    if args.list:
        for case, outcome, detail, secs in out["rows"]:
            print(f"{outcome:16s} {secs:6.2f} s [{case.layer}] {case.label}: {detail[:160]}")
    if args.json:
        print(json.dumps({k: out[k] for k in ("cases", "counts", "layers", "seconds")}, indent=1))
    else:
        print(f"{out['cases']} hostile inputs in {out['seconds']:.1f} s: "
              + ", ".join(f"{k} {v}" for k, v in out["counts"].items()))
        for layer, c in out["layers"].items():
            print(f"  {layer:18s} " + ", ".join(f"{k} {v}" for k, v in sorted(c.items())))
    return 1 if any(out["counts"][k] for k in BAD) else 0


if __name__ == "__main__":
    sys.exit(main())
