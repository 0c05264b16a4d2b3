"""The package's error type and its version: one ModelError everywhere, one version string."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

import aircraft_ss
from aircraft_ss import _version
from aircraft_ss.exceptions import ModelError

ROOT = Path(__file__).resolve().parents[1]


def test_model_error_is_a_value_error_and_the_facade_gives_the_same_class():
    assert issubclass(ModelError, ValueError)
    assert aircraft_ss.ModelError is ModelError
    from aircraft_ss import model

    assert getattr(model, "ModelError", ModelError) is ModelError


def test_a_bad_description_raises_model_error_naming_the_entry(tmp_path):
    from aircraft_ss.model.reader import parse_description

    text = (ROOT / "docs" / "examples" / "renamed.toml").read_text(encoding="utf-8")
    # a negative mass: the first 'mass = "<number> kg"' in the file
    bad, n = re.subn(r'(?m)^(\s*mass\s*=\s*")([0-9.eE+]+ kg")', r"\1-\2", text, count=1)
    assert n == 1
    with pytest.raises(ModelError) as err:
        parse_description(bad)
    assert "mass" in str(err.value)
    with pytest.raises(ValueError):                      # caught as a ValueError too
        parse_description(bad)


def test_version_is_one_pep440_string_shared_by_package_and_cli(capsys):
    v = _version.__version__
    assert re.fullmatch(r"\d+\.\d+\.\d+((a|b|rc)\d+)?(\.dev\d+)?", v), v
    assert aircraft_ss.__version__ == v
    from aircraft_ss.reporting.cli import main

    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code in (0, None)
    assert capsys.readouterr().out.strip() == f"aircraft-ss {v}"


def test_version_and_exceptions_import_no_floor():
    code = ("import sys, aircraft_ss._version, aircraft_ss.exceptions; "
            "print(sorted(m for m in sys.modules if m.startswith('aircraft_ss.') and m.count('.') == 1))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert out.returncode == 0, out.stderr
    loaded = set(eval(out.stdout))
    assert {"aircraft_ss._version", "aircraft_ss.exceptions"} <= loaded
    floors = {"aircraft_ss." + f for f in ("algorithms", "model", "excitation", "analysis", "comfort",
                                           "active", "nonlinear", "reporting")}
    assert not loaded & floors, loaded & floors


def test_pyproject_declares_the_package_version():
    try:
        import tomllib
    except ModuleNotFoundError:          # Python 3.10
        tomllib = pytest.importorskip("tomli")
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    if "version" in project.get("dynamic", []):      # one source: the attribute setuptools reads
        dynamic = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]["dynamic"]
        assert dynamic["version"] == {"attr": "aircraft_ss._version.__version__"}
    else:
        assert project["version"] == _version.__version__
    from importlib.metadata import version

    assert version("aircraft_ss") == _version.__version__
