"""Sphinx configuration of the API reference.

Build (the output goes to a directory outside the repository)::

    sphinx-build -W -b html docs "$(mktemp -d)"

The pages are the README, the model format and the errata (Markdown, through
myst-parser) and the API reference: an autosummary table and the numpydoc
documentation of every public name of every public module, generated at build
time from the modules' ``__all__`` so that no list of names is kept by hand.
"""

import importlib
import pkgutil

import aircraft_ss

project = "aircraft_ss"
author = "aircraft_ss contributors"
release = aircraft_ss.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build"]

# autosummary tables only: the documentation itself is the automodule below
# each table, so no stub files are written into the source tree
autosummary_generate = False
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": True}
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

myst_heading_anchors = 3
html_theme = "alabaster"


#: Floors of the package, in import order (README, Layout).
FLOORS = ("algorithms", "model", "excitation", "analysis", "comfort", "active", "nonlinear", "roughness",
          "reporting")


def _is_shim(name):
    module = importlib.import_module(f"aircraft_ss.{name}")
    return hasattr(module, "_MOVED") and not getattr(module, "_EXPORTS", None)


def public_modules():
    """Dotted names (below ``aircraft_ss``) of the public modules, recursively, floors first.

    The deprecated module paths of version 0.1 are left out: each resolves to
    a documented name of its floor.
    """
    names = [m.name.removeprefix("aircraft_ss.") for m in pkgutil.walk_packages(aircraft_ss.__path__, "aircraft_ss.")]
    names = [n for n in names if not any(part.startswith("_") for part in n.split(".")) and not _is_shim(n)]
    floor = {f: i for i, f in enumerate(FLOORS)}
    return sorted(names, key=lambda n: (floor.get(n.split(".")[0], -1), n.count("."), n))


def public_names(module):
    """Public names of a module: its ``__all__``, without the submodules it re-exports."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n, v in vars(module).items()
                 if not n.startswith("_") and getattr(v, "__module__", None) == module.__name__]
    return [n for n in names if not hasattr(getattr(module, n), "__path__")
            and type(getattr(module, n)).__name__ != "module"]


def _defined_elsewhere(module, name):
    """Whether the class or function ``module.name`` is defined in another module."""
    obj = getattr(module, name)
    home = getattr(obj, "__module__", None)
    return (isinstance(obj, type) or callable(obj)) and home is not None and home != module.__name__


def gathered_names(module, modules):
    """Full names of the public names of a gathering module, by the module defining each.

    A gathering module (``aircraft_ss.active``, ``aircraft_ss.analysis.sweeps``)
    only re-exports names of the modules that own them: its section lists them
    with links to their documentation there, instead of documenting them twice.
    Empty for any other module.
    """
    names = public_names(module)
    code = [n for n in names if isinstance(getattr(module, n), type) or callable(getattr(module, n))]
    if not code or not all(_defined_elsewhere(module, n) for n in code):
        return {}
    out = {}
    for n in names:
        obj = getattr(module, n)
        if _defined_elsewhere(module, n):
            out[n] = f"{obj.__module__}.{n}"
        else:                                   # data: the owning module that lists it too
            owners = [m for m in modules if m is not module and n in public_names(m)
                      and getattr(m, n) is obj and not gathered_names(m, ())]
            out[n] = f"{owners[0].__name__}.{n}" if owners else f"{module.__name__}.{n}"
    return out


#: Fewest public modules the walk must find: a move into a subpackage the walk
#: does not enter fails the build instead of shrinking the reference.
MIN_MODULES = 55


def _all_modules():
    names = public_modules()
    if len(names) < MIN_MODULES:
        raise RuntimeError(f"the API walk found only {len(names)} public modules (at least {MIN_MODULES} expected)")
    return [importlib.import_module(f"aircraft_ss.{m}") for m in names]


def api_text():
    """The reStructuredText of the API page, one section per module."""
    parts = []
    modules = _all_modules()
    for name, module in zip(public_modules(), modules):
        full = f"aircraft_ss.{name}"
        underline = "-" if "." not in name and hasattr(module, "__path__") else "~"
        parts += [full, underline * len(full), "", f".. automodule:: {full}",
                  "   :no-members:", "", f".. currentmodule:: {full}", "", ".. autosummary::", ""]
        gathered = gathered_names(module, modules)
        if gathered:
            parts += [f"   ~{target.removeprefix(full + '.')}" for target in gathered.values()] + [""]
            continue
        parts += [f"   {n}" for n in public_names(module)]
        parts += [""]
        for n in public_names(module):
            obj = getattr(module, n)
            if isinstance(obj, type):
                parts += [f".. autoclass:: {n}", "   :members:", ""]
            elif callable(obj):
                parts += [f".. autofunction:: {n}", ""]
            else:
                parts += [f".. autodata:: {n}", "   :no-value:", ""]
    return "\n".join(parts)


def _inject_api(app, docname, source):
    if docname == "api":
        source[0] += "\n" + api_text() + "\n"


def _resolve_gathered(app, env, node, contnode):
    """Resolve a reference to a gathering module's name (``aircraft_ss.active.compare``,
    or ``compare`` in that module's docstrings) to its documentation in the owning module."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    module, _, name = target.rpartition(".")
    if not module:
        module, name = node.get("py:module") or "", target
    if not module.startswith("aircraft_ss."):
        return None
    modules = _all_modules()
    gathered = gathered_names(importlib.import_module(module), modules) if module in (
        m.__name__ for m in modules) else {}
    if name not in gathered:
        return None
    return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"],
                                             gathered[name], node, contnode)


def setup(app):
    app.connect("source-read", _inject_api)
    app.connect("missing-reference", _resolve_gathered)
