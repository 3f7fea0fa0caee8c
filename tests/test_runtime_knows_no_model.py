"""runtime/ contains no model formula: it reads a robot through its manifest and observables.

Two checks that fail on the mistakes this rules out. The physical one is
tests/scenarios/test_reordered_model.py (paper 000 on a renamed, reordered copy of wmr).
This one reads the source: no file under runtime/ looks up a model parameter by its name
(``p["r"]``, ``pn["b"] * ...``) or names a model's coordinate as a string, and the pieces
of logic that used to exist twice are defined once.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNTIME = ROOT / "runtime"


def _model_names() -> tuple[set[str], set[str]]:
    """(parameter names, coordinate and speed names) of every generated model."""
    params, states = set(), set()
    for man in (ROOT / "generated").glob("*/manifest.json"):
        m = json.loads(man.read_text())
        params |= {p["name"] for p in m["params"]}
        states |= {v["name"] for v in (*m["coordinates"], *m["speeds"])}
    return params, states


def _sources() -> list[tuple[Path, ast.Module]]:
    return [(p, ast.parse(p.read_text(), str(p))) for p in sorted(RUNTIME.rglob("*.py"))]


def test_no_runtime_file_looks_up_a_model_parameter_by_name():
    params, _ = _model_names()
    found = []
    for path, tree in _sources():
        for node in ast.walk(tree):
            if (isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant)
                    and node.slice.value in params):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: [{node.slice.value!r}]")
    assert not found, "model parameters looked up by name:\n" + "\n".join(found)


def test_no_runtime_file_names_a_model_coordinate():
    """A coordinate or speed name as a string (``st["x0"]``, ``names = ("theta_r", ...)``)
    means the runtime assumes one model's state; names come from the manifest."""
    _, states = _model_names()
    # sweep axes x0, y0 (the start's [initial] x, y), the sweep digest's version key "v", and
    # the crack-sealing task outputs x_F, y_F (the task family's output names, the runtime
    # contract of paper 001's models; ddmm's and clmm's first coordinates share them)
    allowed = {"x0", "y0", "v", "x_F", "y_F"}
    found = []
    for path, tree in _sources():
        for node in ast.walk(tree):
            if (isinstance(node, ast.Constant) and isinstance(node.value, str)
                    and node.value in states - allowed):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: {node.value!r}")
    assert not found, "model coordinates named in runtime/:\n" + "\n".join(found)


def _definitions(name: str) -> list[str]:
    return [f"{p.relative_to(ROOT)}:{n.lineno}" for p, tree in _sources() for n in ast.walk(tree)
            if isinstance(n, ast.FunctionDef | ast.ClassDef) and n.name == name]


def test_path_projection_modified_output_monitor_and_rk4_are_each_defined_once():
    """Where each lives: runtime/paths.py ``project`` (every path projection, the
    primitives' ``project`` methods included), runtime/controllers/path_following.py
    ``PathFollowing.decide`` (a1, a2), runtime/singularity.py ``SingularityMonitor.codes``
    (the monitor's test), runtime/integrate.py ``rk4_step`` (single runs and batches; the
    C kernels' one RK4 is the template macro ``rk4``)."""
    # the function, and the wrappers Circle.project, Line.project, Path.project calling it
    assert len(_definitions("project")) == 4
    for name in ("decide", "codes", "rk4_step", "settled", "solve_rows"):
        assert len(_definitions(name)) == 1, (name, _definitions(name))
    src = "\n".join(p.read_text() for p in RUNTIME.rglob("*.py"))
    assert src.count("np.maximum(0.5 * (1.0 +") == 1      # a1 = max((1 + xi.u)/2, a1_min)
    assert src.count("(k1 + 2.0 * k2 + 2.0 * k3 + k4)") == 1   # the RK4 combination: once
    assert not (RUNTIME / "controllers" / "path_following_batch.py").exists()
