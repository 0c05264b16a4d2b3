"""The deprecation helpers: one message form, the warning at the user's line, lazy facades."""

import sys
import types
import warnings

import pytest

from aircraft_ss import _deprecation as dep


def _caught(fn, *args, **kwargs):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        out = fn(*args, **kwargs)
    return out, [x for x in w if issubclass(x.category, DeprecationWarning)]


def test_warn_deprecated_message_and_category():
    _, w = _caught(dep.warn_deprecated, "old(x=...)", "new(y=...)", stacklevel=1)
    assert len(w) == 1 and str(w[0].message) == "old(x=...) is deprecated, use new(y=...)"


def _uses_legacy(duration=None, **kwargs):
    return dep.legacy_keyword(kwargs, "_uses_legacy", "T", "duration", duration)


def test_legacy_keyword_takes_the_old_name_and_points_at_the_callers_line():
    kwargs = {"T": 3.0}
    out, w = _caught(_uses_legacy, **kwargs)
    assert out == 3.0
    assert len(w) == 1 and "_uses_legacy(T=...) is deprecated, use _uses_legacy(duration=...)" in str(w[0].message)
    assert w[0].filename == __file__            # the user's line, not the helper's


def test_legacy_keyword_without_the_old_name_is_silent_and_both_is_an_error():
    out, w = _caught(_uses_legacy, duration=2.0)
    assert out == 2.0 and not w
    kw = {"T": 1.0, "other": 5}
    with pytest.raises(TypeError, match="give duration or its deprecated name T, not both"):
        dep.legacy_keyword(kw, "f", "T", "duration", 2.0)
    # the old keyword is consumed, the rest of kwargs left alone
    kw = {"T": 1.0, "other": 5}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        dep.legacy_keyword(kw, "f", "T", "duration")
    assert kw == {"other": 5}


def test_renamed_wraps_keeps_name_and_warns_at_every_call():
    def area(r, *, scale=1.0):
        """Area."""
        return scale * r * r

    old = dep.renamed(area, "pkg.surface", "pkg.area")
    assert old.__name__ == "area" and old.__wrapped__ is area
    assert "pkg.area" in old.__doc__
    for _ in range(2):
        out, w = _caught(old, 3.0, scale=2.0)
        assert out == 18.0 and len(w) == 1
        assert str(w[0].message) == "pkg.surface is deprecated, use pkg.area"
        assert w[0].filename == __file__


@pytest.fixture
def facade(monkeypatch):
    name = "_aircraft_ss_probe_facade"
    mod = types.ModuleType(name)
    mod.__getattr__, mod.__dir__ = dep.lazy_module(
        name, {"sqrt": "math", "dedent": "textwrap"}, moved={"old_sqrt": "math.sqrt"})
    monkeypatch.setitem(sys.modules, name, mod)
    return mod


def test_lazy_module_resolves_and_caches_exports(facade):
    import math

    assert "sqrt" not in vars(facade)
    out, w = _caught(lambda: facade.sqrt)
    assert out is math.sqrt and not w
    assert vars(facade)["sqrt"] is math.sqrt         # cached: later reads are plain attributes
    assert sorted(dir(facade)) == sorted({"sqrt", "dedent", "__doc__", "__name__", "__all__"})


def test_lazy_module_moved_name_warns_every_time_and_is_not_cached(facade):
    import math

    for _ in range(2):
        out, w = _caught(lambda: facade.old_sqrt)
        assert out is math.sqrt and len(w) == 1
        assert str(w[0].message) == "_aircraft_ss_probe_facade.old_sqrt is deprecated, use math.sqrt"
    assert "old_sqrt" not in vars(facade)


def test_lazy_module_unknown_name_is_an_attribute_error(facade):
    with pytest.raises(AttributeError, match="has no attribute 'nope'"):
        _ = facade.nope
    assert not hasattr(facade, "nope")


def test_lazy_module_submodule_export():
    ga, _ = dep.lazy_module("aircraft_ss", {"exceptions": ""})
    from aircraft_ss import exceptions

    assert ga("exceptions") is exceptions


def test_a_real_shim_forwards_every_name_to_its_new_path():
    # a 0.1 module path is a lazy_module over _MOVED; one of them, end to end
    import importlib

    shim = importlib.import_module("aircraft_ss.runway")
    assert shim._MOVED
    for name, new in shim._MOVED.items():
        out, w = _caught(getattr, shim, name)
        path, _, attr = new.rpartition(".")
        assert out is getattr(importlib.import_module(path), attr)
        assert len(w) == 1 and str(w[0].message) == f"aircraft_ss.runway.{name} is deprecated, use {new}"
