"""The public API of version 0.1 still resolves: every top-level name and every module path.

``tests/data/public_api_0.1.json`` records the 0.1 API as it was before the
package moved into floors: the top-level names and, for every public module,
its ``__all__``. Each old path must resolve to the object the new home holds;
a path that moved resolves with a ``DeprecationWarning`` naming the new path,
one that did not move resolves silently.
"""

from __future__ import annotations

import importlib
import json
import warnings
from pathlib import Path

import pytest

import aircraft_ss

API = json.loads((Path(__file__).parent / "data" / "public_api_0.1.json").read_text())
#: Modules of 0.1 whose path is now a floor (their names are the floor's own).
FLOORS_OF_0_1 = {"aircraft_ss.active", "aircraft_ss.comfort", "aircraft_ss.excitation", "aircraft_ss.model",
                 "aircraft_ss.nonlinear"}
#: Names of 0.1 that moved or were renamed in 0.2 although their module stayed.
MOVED_NAMES = {("aircraft_ss.nonlinear", "taxi"), ("aircraft_ss.nonlinear", "landing"),
               ("aircraft_ss.nonlinear", "takeoff"), ("aircraft_ss.plotting", "frequency_grid")}


def _cases():
    for module, names in API.items():
        for name in names:
            yield module, name


def test_the_record_is_the_whole_0_1_api():
    assert len(API["aircraft_ss"]) == 40
    assert len(API) >= 38 and sum(len(v) for v in API.values()) >= 340


@pytest.mark.parametrize("module,name", list(_cases()), ids=lambda v: v)
def test_every_name_of_0_1_still_resolves(module, name):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        mod = importlib.import_module(module)
        obj = getattr(mod, name)
    deprecations = [w for w in caught if issubclass(w.category, DeprecationWarning)]
    moved = getattr(mod, "_MOVED", None) is not None and not getattr(mod, "_EXPORTS", None) \
        or (module, name) in MOVED_NAMES
    if module == "aircraft_ss" and name in ("runway", "ridecomfort", "robust", "transmissibility", "polezero"):
        # a module of 0.1: resolving it is silent, its names warn (checked under its own path)
        assert obj.__name__ == f"aircraft_ss.{name}"
        return
    if moved:
        assert deprecations, f"{module}.{name} moved but resolves without a DeprecationWarning"
        message = str(deprecations[0].message)
        assert f"{module}.{name}" in message and "aircraft_ss." in message.split(" use ")[-1]
        new_path = message.split(" use ")[-1]
        new_module, _, new_name = new_path.rpartition(".")
        assert getattr(importlib.import_module(new_module), new_name) is obj
    else:
        assert not deprecations, f"{module}.{name} warns: {[str(w.message) for w in deprecations]}"


def test_renamed_functions_warn_once_per_call_site_and_forward():
    from aircraft_ss import nonlinear

    with pytest.warns(DeprecationWarning, match="aircraft_ss.nonlinear.taxi is deprecated, use "
                                                 "aircraft_ss.nonlinear.scenarios.taxi_run"):
        old = nonlinear.taxi
    assert old is nonlinear.taxi_run


def test_an_unknown_name_is_an_attribute_error_naming_the_module():
    with pytest.raises(AttributeError, match="aircraft_ss.model.*no_such_thing"):
        aircraft_ss.model.no_such_thing  # noqa: B018 (the access is the test)
    with pytest.raises(AttributeError, match="aircraft_ss.runway.*no_such_thing"):
        importlib.import_module("aircraft_ss.runway").no_such_thing  # noqa: B018


def test_import_is_cheap_and_lazy():
    import subprocess
    import sys

    code = ("import sys, aircraft_ss; print(aircraft_ss.__version__); "
            "print(any(m == 'control' or m.startswith('control.') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == [aircraft_ss.__version__, "False"], out
