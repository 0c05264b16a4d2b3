"""The floors of the package: who may import whom, read from the source of every module.

Each floor imports only from the floors before it (imports inside functions
count; only ``if TYPE_CHECKING:`` blocks are exempt), no module imports a
private name of another floor, and no two modules import each other, directly
or round a circle. The walk is recursive over the whole package, and it must
find at least as many modules as the package has today, so that a move into a
new subpackage cannot silently shrink it. And the tests mirror the layout: every module has its
test file ``tests/<floor>/test_<module>.py`` (or ``test_<floor>_<module>.py``, test basenames
being unique).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import aircraft_ss

PACKAGE = Path(aircraft_ss.__file__).parent

#: The floors in order; a module may import from its own floor and those before it.
#: ``plotting`` and ``results`` sit beside ``algorithms`` and may also import the
#: model's naming (labels and units of signals).
FLOORS = ("base", "algorithms", "model", "excitation", "analysis", "comfort", "active", "nonlinear",
          "roughness", "reporting")
BASE = {"_checks", "exceptions", "_limits", "_deprecation", "_version"}
BESIDE_ALGORITHMS = {"plotting", "results"}
#: What plotting and results may take from the model floor.
PLOTTING_MAY_IMPORT = {"model.naming", "model.units"}
#: Deprecated paths of version 0.1 (module shims) and the facade: they point anywhere.
FACADES = {"__init__", "__main__"}

#: Fewest modules the walk must see (today's count, rounded down).
MIN_MODULES = 90
#: Largest module, lines.
MAX_LINES = 900


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts)


def all_modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def is_shim(path: Path) -> bool:
    """A deprecated module path of version 0.1: a ``lazy_module`` over ``_MOVED`` names only."""
    return path.parent == PACKAGE and "_MOVED = {" in path.read_text(encoding="utf-8")


def floor_of(mod: str) -> str:
    top = mod.split(".")[0]
    if top in BASE:
        return "base"
    if top in BESIDE_ALGORITHMS:
        return "algorithms"
    return top


def _type_checking_nodes(tree) -> set[int]:
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for child in node.body:
                skip.update(id(n) for n in ast.walk(child))
    return skip


def resolve(mod: str, is_package: bool, level: int, target: str | None) -> str:
    """Absolute module (without ``aircraft_ss.``) of a relative import in ``mod``."""
    parts = mod.split(".")
    base = parts if is_package else parts[:-1]
    if level - 1 > len(base):
        raise ValueError(f"{mod}: relative import beyond the package")
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


def imports_of(path: Path) -> list[tuple[str, str, int]]:
    """(imported module, imported name or '', line) of every package import, TYPE_CHECKING excluded."""
    mod = module_name(path)
    is_package = path.name == "__init__.py"
    if is_package:
        mod = mod.removesuffix(".__init__") if mod != "__init__" else ""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skip = _type_checking_nodes(tree)
    out = []
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                target = resolve(mod, is_package, node.level, node.module)
            elif node.module and (node.module == "aircraft_ss" or node.module.startswith("aircraft_ss.")):
                target = node.module.removeprefix("aircraft_ss").lstrip(".")
            else:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}".lstrip(".")
                if (PACKAGE / (sub.replace(".", "/") + ".py")).exists() or (PACKAGE / sub.replace(".", "/")).is_dir():
                    out.append((sub, "", node.lineno))       # a module imported as a name
                else:
                    out.append((target, alias.name, node.lineno))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("aircraft_ss."):
                    out.append((alias.name.removeprefix("aircraft_ss."), "", node.lineno))
    return out


def checked_modules():
    return {m: p for m, p in all_modules().items() if m.split(".")[-1] not in FACADES and not is_shim(p)}


def test_the_walk_sees_the_whole_package():
    mods = all_modules()
    assert len(mods) >= MIN_MODULES, f"only {len(mods)} modules found: the walk lost a subpackage"
    assert any("." in m for m in mods), "no module inside a subpackage: the walk is not recursive"


@pytest.mark.parametrize("source", [
    "from ..comfort.iso2631 import evaluate\n",
    "def f():\n    from ..comfort import iso2631\n",
])
def test_the_layer_check_catches_an_upward_import(tmp_path, source):
    # a model-floor module importing the comfort floor, at module level or inside a function
    fake = PACKAGE / "model" / "_upward_probe.py"
    fake.write_text(source)
    try:
        found = layer_violations({"model._upward_probe": fake})
    finally:
        fake.unlink()
    assert found and "model._upward_probe" in found[0]


def layer_violations(mods) -> list[str]:
    order = {f: i for i, f in enumerate(FLOORS)}
    found = []
    for mod, path in mods.items():
        mine = floor_of(mod)
        for target, _, line in imports_of(path):
            if not target:
                found.append(f"{mod}:{line} imports the top-level facade")
                continue
            theirs = floor_of(target)
            if mine == "algorithms" and mod.split(".")[0] in BESIDE_ALGORITHMS and theirs == "model":
                if target in PLOTTING_MAY_IMPORT:
                    continue
            if order[theirs] > order[mine]:
                found.append(f"{mod}:{line} ({mine}) imports {target} ({theirs})")
    return found


def test_every_import_points_down_the_floors():
    found = layer_violations(checked_modules())
    assert not found, "imports against the floors:\n" + "\n".join(found)


def test_no_private_name_crosses_a_floor():
    found = []
    for mod, path in checked_modules().items():
        for target, name, line in imports_of(path):
            if name.startswith("_") and not name.startswith("__") and floor_of(target) != floor_of(mod):
                found.append(f"{mod}:{line} takes {target}.{name}")
            if not name and target.split(".")[-1].startswith("_") and floor_of(target) != floor_of(mod) \
                    and target.split(".")[0] not in BASE:
                found.append(f"{mod}:{line} imports the private module {target}")
    assert not found, "private names imported across floors:\n" + "\n".join(found)


def test_no_import_circle():
    mods = checked_modules()
    graph = {}
    for mod, path in mods.items():
        deps = set()
        for target, _, _ in imports_of(path):
            if target in mods and target != mod:
                deps.add(target)
        graph[mod] = deps
    # Tarjan's strongly connected components
    index, low, stack, on, circles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                circles.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    assert not circles, f"import circles: {circles}"


def test_no_module_is_a_giant():
    big = {m: n for m, p in all_modules().items() if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert not big, f"modules over {MAX_LINES} lines: {big}"


def test_at_least_five_floors():
    floors = {p.parent.name for p in PACKAGE.rglob("__init__.py") if p.parent != PACKAGE}
    assert len(floors & set(FLOORS)) >= 5, floors


# -- tests mirror the layout: a test file for every module ---------------------------------------

TESTS = Path(__file__).resolve().parent
#: Modules whose tests live in another module's file (the version string is checked with the
#: package's error type, both of the base floor and both imported by nothing else).
TESTED_WITH = {"_version": "test_exceptions.py"}
#: Fewest modules the test-file check must look at (today's count, 63, rounded down).
MIN_TESTED_MODULES = 60


def expected_test_files(package: Path, tests: Path, path: Path) -> tuple[Path, ...]:
    """The test file a module may have: ``tests/<floor>/test_<module>.py`` (a leading underscore
    dropped), or ``tests/<floor>/test_<floor>_<module>.py``.

    Test files need unique basenames (``tests/`` has no ``__init__.py``), so where two floors
    have a module of one name (``active/plant.py``, ``nonlinear/plant.py``) at most one of them can
    take the plain name; the other takes its floor's name too.
    """
    rel = path.relative_to(package)
    if rel.parent == Path(".") and path.stem in TESTED_WITH:
        return (tests / TESTED_WITH[path.stem],)
    stem = path.stem.lstrip("_")
    floor = tests.joinpath(*rel.parts[:-1])
    names = [f"test_{stem}.py"] + ([f"test_{rel.parts[-2]}_{stem}.py"] if len(rel.parts) > 1 else [])
    return tuple(floor / name for name in names)


def _modules(package: Path) -> list[Path]:
    return [p for p in sorted(package.rglob("*.py")) if p.name != "__init__.py"
            and "__pycache__" not in p.parts
            and not (p.parent == package and "_MOVED = {" in p.read_text(encoding="utf-8"))]


def modules_without_tests(package: Path, tests: Path) -> list[str]:
    """Modules of ``package`` (no ``__init__.py``, no top-level 0.1 shim) without their test file."""
    missing = []
    for path in _modules(package):
        want = expected_test_files(package, tests, path)
        if not any(w.is_file() for w in want):
            missing.append(f"{path.relative_to(package)} -> {want[0].relative_to(tests.parent)}")
    return missing


def test_every_module_has_its_test_file():
    missing = modules_without_tests(PACKAGE, TESTS)
    assert not missing, "modules without their test file:\n" + "\n".join(missing)
    # not vacuous: every module of the walk was looked at, subpackages included
    checked = _modules(PACKAGE)
    assert len(checked) >= MIN_TESTED_MODULES and any(p.parent != PACKAGE for p in checked)
    # and the names the check asks for can live side by side: no two test files share a basename
    names = [p.name for p in TESTS.rglob("test_*.py")]
    assert len(names) == len(set(names)), sorted({n for n in names if names.count(n) > 1})


def test_the_test_file_check_catches_a_module_without_tests(tmp_path):
    package, tests = tmp_path / "pkg", tmp_path / "tests"
    for f in ("__init__.py", "model/__init__.py", "model/tested.py", "model/untested.py", "_base.py",
              "_version.py", "old.py", "model/plant.py", "active/plant.py"):
        (package / f).parent.mkdir(parents=True, exist_ok=True)
        (package / f).write_text("")
    (package / "old.py").write_text("_MOVED = {\n}\n")                 # a 0.1 shim: exempt
    for f in ("model/test_tested.py", "test_exceptions.py", "test_untested.py", "model/test_base.py",
              "model/test_model_plant.py", "active/test_plant.py"):
        (tests / f).parent.mkdir(parents=True, exist_ok=True)
        (tests / f).write_text("")
    missing = modules_without_tests(package, tests)
    # a test file of the right name on the wrong floor does not count; the shim and __init__ are exempt
    # the floor's name in the test file's name is accepted too (a module name two floors share)
    assert missing == ["_base.py -> tests/test_base.py", "model/untested.py -> tests/model/test_untested.py"]
    (tests / "active" / "test_plant.py").rename(tests / "active" / "test_active_plant.py")
    assert modules_without_tests(package, tests) == missing
    (tests / "test_base.py").write_text("")
    (tests / "model" / "test_untested.py").write_text("")
    assert modules_without_tests(package, tests) == []
