"""The package's modules for the tests that walk it: recursive, without the deprecated paths."""

from __future__ import annotations

import importlib
import importlib.util
import pkgutil
import sys
from pathlib import Path

import aircraft_ss

PACKAGE = Path(aircraft_ss.__file__).parent
BENCHMARKS = PACKAGE.parent / "benchmarks"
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


def control_result_instances(model) -> dict:
    """One instance of each result class not built in the walkers themselves (short computations)."""
    import control

    from aircraft_ss.active import lqr_design
    from aircraft_ss.active.uncertainty import parameter_box, robustness_study
    from aircraft_ss.algorithms.loopatpoint import classical_margins
    from aircraft_ss.algorithms.margins import disk_margins, sensitivity_sigma
    from aircraft_ss.algorithms.reduction import modal_residualisation
    from aircraft_ss.model.massprops import mass_properties

    # a loop with known margins: L(s) = 2 / (s (s + 1)), one named signal
    L = control.ss(control.tf([2.0], [1.0, 1.0, 0.0]), inputs="e", outputs="y", name="L")
    box = parameter_box(model, {"k_fs": (25e3, 45e3)})
    return {
        "DiskMargins": disk_margins(L),
        "LoopSensitivity": sensitivity_sigma(L),
        "ClassicalMargins": classical_margins(L),
        "ParameterBox": box,
        "RobustnessResult": robustness_study(lqr_design(model), box, levels=None, n_freq=200),
        "MassProperties": mass_properties(model),
        "Residualised": modal_residualisation(model.to_statespace(), 20.0),
    }


def benchmark_script(script: str, module_name: str):
    """A script of benchmarks/ imported as a module, registered under ``module_name``.

    Its dataclasses look themselves up in ``sys.modules``, so the module is registered there
    before it runs; the caller may pop it when done."""
    spec = importlib.util.spec_from_file_location(module_name, BENCHMARKS / script)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    spec.loader.exec_module(module)
    return module
