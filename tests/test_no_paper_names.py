"""No analysis is written for the paper's DOF names: they live in its data file only.

The package asks ``Model.topology`` for roles (occupants, gears, fuselage DOFs).
This test walks the code of every module (docstrings aside: their examples may
show the paper model's outputs) and fails on a paper DOF or input name used as
an identifier or inside a string literal.
"""

import ast
import re
from pathlib import Path

import pytest
from _package import MIN_PUBLIC_MODULES, module_paths

import aircraft_ss

PAPER_NAMES = ("y_tn y_tl y_tr y_f theta phi y_s y_p y_l y_u y_h "
               "r_n r_l r_r u_n u_l u_r").split()
# a name, or its rate or acceleration output (``y_s_ddot``), as a whole word
WORD = re.compile(r"(?<![A-Za-z0-9_])(" + "|".join(PAPER_NAMES) + r")(?:_d?dot)?(?![A-Za-z0-9_])")
PACKAGE = Path(aircraft_ss.__file__).parent
# the errata module's prose quotes the printed equations of the paper itself:
# its strings may name the paper's DOFs, its code may not
PAPER_PROSE = {"errata.py"}


def _docstrings(tree) -> set[int]:
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                ids.add(id(body[0].value))
    return ids


def paper_names_in(source: str, strings: bool = True) -> list[tuple[int, str]]:
    """(line, name) of every paper name in the code of ``source``, docstrings aside
    (and every string literal too, with ``strings=False``)."""
    tree = ast.parse(source)
    skip = _docstrings(tree)
    found = []
    for node in ast.walk(tree):
        texts = []
        if isinstance(node, ast.Name):
            texts = [node.id]
        elif isinstance(node, ast.Attribute):
            texts = [node.attr]
        elif isinstance(node, ast.arg):
            texts = [node.arg]
        elif isinstance(node, ast.keyword) and node.arg:
            texts = [node.arg]
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            texts = [node.name]
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and strings \
                and id(node) not in skip:
            texts = [node.value]
        for text in texts:
            found += [(getattr(node, "lineno", 0), m.group(1)) for m in WORD.finditer(text)]
    return found


def test_the_check_finds_names_in_code_not_in_docstrings():
    code = '''
def f(model, head="y_h"):
    """The head, ``y_h`` of the paper model.

    >>> f(paper_model())
    'y_h'
    """
    theta = model.index("theta")
    return f"{theta} of y_f"
'''
    # the variable, its string, its use in the f-string, and the two string defaults
    assert sorted(name for _, name in paper_names_in(code)) == ["theta"] * 3 + ["y_f", "y_h"]
    assert paper_names_in('x = "y_hh + my_f + y_s_dots"') == []
    assert paper_names_in('SEAT = "y_s_ddot"') == [(1, "y_s")]


def test_the_walk_enters_every_floor():
    assert len(module_paths()) >= MIN_PUBLIC_MODULES
    assert {p.parent.name for p in module_paths()} >= {"model", "nonlinear", "comfort", "active"}


@pytest.mark.parametrize("path", module_paths(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_paper_dof_name_in_package_code(path):
    found = paper_names_in(path.read_text(encoding="utf-8"), strings=path.name not in PAPER_PROSE)
    assert not found, f"{path.name}: paper DOF names in code: {found}"
