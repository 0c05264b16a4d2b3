"""The package's modules for the tests that walk it: recursive, without the deprecated paths."""

from __future__ import annotations

import importlib
import pkgutil
from pathlib import Path

import aircraft_ss

PACKAGE = Path(aircraft_ss.__file__).parent
#: Fewest public modules a walk must see (today's count, rounded down): a move
#: into a subpackage that a walk does not enter fails here, not silently.
MIN_PUBLIC_MODULES = 55


def is_shim(module) -> bool:
    """A deprecated module path of version 0.1 (its names forwarded with a warning)."""
    return hasattr(module, "_MOVED") and not getattr(module, "_EXPORTS", None)


def public_modules(include_packages: bool = False) -> list:
    """Every public module of the package, recursively (no shims; packages only if asked)."""
    out = []
    for info in pkgutil.walk_packages(aircraft_ss.__path__, "aircraft_ss."):
        if any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        module = importlib.import_module(info.name)
        if is_shim(module) or (info.ispkg and not include_packages):
            continue
        out.append(module)
    return sorted(out, key=lambda m: m.__name__)


def module_paths(public_only: bool = False) -> list[Path]:
    """Source files of every module (shims excluded), recursively."""
    out = []
    for p in sorted(PACKAGE.rglob("*.py")):
        if p.parent == PACKAGE and "_MOVED = {" in p.read_text(encoding="utf-8"):
            continue
        if public_only and any(part.startswith("_") and part != "__init__.py"
                               for part in p.relative_to(PACKAGE).parts):
            continue
        out.append(p)
    return out
