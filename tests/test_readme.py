"""The README's Python examples run as written."""

import re
import warnings
from pathlib import Path

import matplotlib
import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_readme_has_examples():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_example_runs(index, capsys):
    import matplotlib.pyplot as plt

    plt.close("all")
    namespace = {}
    # quiet by default: every example runs with any warning an error (deprecated names included)
    with matplotlib.rc_context({"figure.max_open_warning": 0}), warnings.catch_warnings():
        warnings.simplefilter("error")
        # one namespace for all blocks up to this one: later blocks use earlier names
        for block in BLOCKS[: index + 1]:
            exec(compile(block, f"README.md python block {index}", "exec"), namespace)
    plt.close("all")
