"""Every public function and method documents all its parameters (numpydoc).

Walks the public modules of the package (no leading underscore), their public
names (``__all__``) and the public methods of the public classes, reads the
``Parameters`` section of each docstring and fails naming every parameter of
the signature that it does not list.  ``self``/``cls`` are not parameters; a
``*args`` or ``**kwargs`` is listed as ``*args`` / ``**kwargs``.
"""

import inspect
import re

import pytest
from _package import MIN_PUBLIC_MODULES, public_modules

_HEADER = re.compile(r"^(\w[\w ]*)\n-{3,}$", re.MULTILINE)


def _sections(doc: str) -> dict:
    """Section title -> body of a numpydoc docstring."""
    doc = inspect.cleandoc(doc)
    heads = list(_HEADER.finditer(doc))
    return {h.group(1).strip(): doc[h.end():(heads[i + 1].start() if i + 1 < len(heads) else len(doc))]
            for i, h in enumerate(heads)}


def documented_parameters(doc: str | None) -> set:
    """Names listed in the ``Parameters`` (and ``Other Parameters``) sections."""
    names = set()
    if not doc:
        return names
    sections = _sections(doc)
    for title in ("Parameters", "Other Parameters"):
        for line in sections.get(title, "").splitlines():
            if not line or line[0].isspace():
                continue                        # a description line
            for name in line.split(" : ")[0].split(","):
                names.add(name.strip())
    return names


def _required(func) -> list:
    """Parameter names of ``func`` as a docstring must list them."""
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return []
    out = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        prefix = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        out.append(prefix + p.name)
    return out


def _missing(func, doc) -> list:
    listed = documented_parameters(doc)
    return [p for p in _required(func) if p not in listed and p.lstrip("*") not in listed]


def _public_callables():
    """(qualified name, callable, docstring) of every public function and method."""
    seen = set()
    modules = public_modules()
    assert len(modules) >= MIN_PUBLIC_MODULES, f"the walk found only {len(modules)} modules"
    for module in modules:
        names = getattr(module, "__all__", None)
        if names is None:                       # no __all__: the public names defined there
            names = [n for n, v in vars(module).items()
                     if not n.startswith("_") and getattr(v, "__module__", None) == module.__name__]
        for name in names:
            obj = getattr(module, name)
            if getattr(obj, "__module__", "").split(".")[0] != "aircraft_ss" or id(obj) in seen:
                continue
            seen.add(id(obj))
            qual = f"{obj.__module__}.{name}"
            if inspect.isclass(obj):
                init = obj.__dict__.get("__init__")
                if init is not None and not getattr(obj, "__dataclass_fields__", None):
                    yield f"{qual}.__init__", init, obj.__doc__
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if inspect.isfunction(member):
                        yield f"{qual}.{attr}", member, member.__doc__
            elif inspect.isfunction(obj):
                yield qual, obj, obj.__doc__


_CALLABLES = list(_public_callables())


def test_the_walk_finds_the_public_api():
    names = {q for q, _, _ in _CALLABLES}
    assert "aircraft_ss.model.shipped.load_model" in names
    assert "aircraft_ss.model.core.Model.to_statespace" in names
    assert "aircraft_ss.nonlinear.scenarios.landing" in names or "aircraft_ss.nonlinear.scenarios.landing_run" in names
    assert len(names) > 100


def test_the_parser_reads_numpydoc_parameters():
    doc = """Summary.

    Parameters
    ----------
    a, b : float
        Two lengths (m).
    c
        No type.
    **kwargs
        Passed on.

    Returns
    -------
    x : float
        Not a parameter.
    """
    assert documented_parameters(doc) == {"a", "b", "c", "**kwargs"}

    def f(a, b, c, d, **kwargs):
        pass

    assert _missing(f, doc) == ["d"]


@pytest.mark.parametrize("qualname, func, doc", _CALLABLES, ids=[q for q, _, _ in _CALLABLES])
def test_every_parameter_is_documented(qualname, func, doc):
    missing = _missing(func, doc)
    assert not missing, f"{qualname}: parameter(s) {', '.join(missing)} not in its Parameters section"
