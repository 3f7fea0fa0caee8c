"""The crack-sealing runtime computes no model quantity from a parameter name (issue 12).

Every model quantity it needs (the axle centre, the wheel rates, the arm's points, the wheel
base) is an observable the model file declares (runtime/package/layout.py); a subscript such as
``par["l"]`` would be a model formula typed into the runtime again. The source is parsed
with ``ast``: any subscript whose key is a string constant equal to a parameter name of
the DDMM or CLMM manifest fails, and so does a literal-integer subscript or slice of the
result of a generated ``task_output`` call (its entries are read by name).
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest
from mm_helpers import MODELS, ROOT

FILES = sorted([*(ROOT / "runtime" / "crack_sealing").glob("*.py"),
                *(ROOT / "runtime" / "experiments").glob("crack_sealing_*.py")])


def _param_names() -> set[str]:
    names: set[str] = set()
    for model in MODELS:
        manifest = json.loads((ROOT / "generated" / model / "manifest.json").read_text())
        names |= {p["name"] for p in manifest["params"]}
    return names


def _literal_index(node: ast.expr) -> bool:
    """An integer constant, a slice of integer constants, or a tuple of those."""
    if isinstance(node, ast.Tuple):
        return any(_literal_index(e) for e in node.elts)
    if isinstance(node, ast.Slice):
        return any(isinstance(b, ast.Constant) and isinstance(b.value, int)
                   for b in (node.lower, node.upper))
    if isinstance(node, ast.UnaryOp):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, int)


def _kernel_call(node: ast.expr) -> bool:
    """``<anything>.task_output(...)``: a generated kernel's flat result."""
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and node.func.attr == "task_output")


def offences(source: str, params: set[str]) -> list[str]:
    """``line: code`` of every parameter-name subscript and literal kernel-result index."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Subscript):
            continue
        key = node.slice
        by_name = isinstance(key, ast.Constant) and key.value in params
        by_index = _kernel_call(node.value) and _literal_index(key)
        if by_name or by_index:
            out.append(f"{node.lineno}: {ast.unparse(node)}")
    return out


def test_the_checked_files_exist():
    names = {f.name for f in FILES}
    assert {"planner.py", "figures.py", "scenario.py", "control.py",
            "crack_sealing_plan.py", "crack_sealing_control.py"} <= names, names


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_no_parameter_name_subscript_or_literal_kernel_index(path: Path):
    found = offences(path.read_text(), _param_names())
    assert not found, f"{path.relative_to(ROOT)}: model formulas in the runtime: {found}"


@pytest.mark.parametrize("code", ['x = par["l"] * 2', 'G = F - p["d0"]',
                                  "y = k.task_output(q, v, p)[:4]",
                                  "y = k.task_output(q, v, p)[4]"])
def test_the_check_finds_a_formula(code: str):
    assert offences(code, _param_names())


@pytest.mark.parametrize("code", ['m = chk["reach_margin"]', "x = y[F]",
                                  'v = values["wheel_base"]'])
def test_the_check_passes_names_of_other_things(code: str):
    assert not offences(code, _param_names())
