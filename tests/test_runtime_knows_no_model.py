"""runtime/ contains no model formula: it reads a robot through its manifest and observables.

Two checks that fail on the mistakes this rules out. The physical one is
tests/scenarios/test_reordered_model.py (paper 000 on a renamed, reordered copy of wmr).
This one reads the source: no file under runtime/ looks up a model parameter by its name
(``p["r"]``, ``pn.get("b")``, ``PARAMS.index("L")``) or names a model's coordinate as a
string, and the pieces of logic that used to exist twice are defined once.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNTIME = ROOT / "runtime"


def _model_names() -> tuple[set[str], set[str], set[str]]:
    """(parameter names, coordinate and speed names, declared observable names: points and
    scalars) of every generated model."""
    params, states, observables = set(), set(), set()
    for man in (ROOT / "generated").glob("*/manifest.json"):
        m = json.loads(man.read_text())
        params |= {p["name"] for p in m["params"]}
        states |= {v["name"] for v in (*m["coordinates"], *m["speeds"])}
        observables |= {o["name"] for o in m["observables"]}
    return params, states, observables


def _sources() -> list[tuple[Path, ast.Module]]:
    return [(p, ast.parse(p.read_text(), str(p))) for p in sorted(RUNTIME.rglob("*.py"))]


def test_no_runtime_file_looks_up_a_model_parameter_by_name():
    params, _, _ = _model_names()
    found = []
    for path, tree in _sources():
        for node in ast.walk(tree):
            if (isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant)
                    and node.slice.value in params):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: [{node.slice.value!r}]")
            # names.index("r"), pn.get("b")
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr in ("index", "get") and node.args
                    and isinstance(node.args[0], ast.Constant) and node.args[0].value in params):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: "
                             f".{node.func.attr}({node.args[0].value!r})")
    assert not found, "model parameters looked up by name:\n" + "\n".join(found)


#: The runtime's readers of a model's declared observables (runtime/package/layout.py
#: ``Observables.require`` and the values' ``point``): a name passed to one is read as an
#: observable of the model, whatever else it may name.
OBSERVABLE_READERS = ("require", "point")


def _observable_reads(tree: ast.Module) -> set[int]:
    """ids of the string constants of ``tree`` that are read as observable names: arguments
    of an observable reader (:data:`OBSERVABLE_READERS`, or a function of the file that
    calls one with its argument, like ``pt(name)`` calling ``v.point(name)``), directly or
    as the items of a literal tuple/list iterated into one (``v.point(n) for n in (...)``)."""
    def reads(call: ast.AST, readers: set[str]) -> bool:
        f = getattr(call, "func", None)
        return isinstance(call, ast.Call) and (
            isinstance(f, ast.Attribute) and f.attr in OBSERVABLE_READERS
            or isinstance(f, ast.Name) and f.id in readers)

    wrappers = {fn.name for fn in ast.walk(tree) if isinstance(fn, ast.FunctionDef)
                and any(reads(c, set()) for c in ast.walk(fn))}
    found: set[int] = set()
    for node in ast.walk(tree):
        if reads(node, wrappers):
            found |= {id(a) for a in node.args if isinstance(a, ast.Constant)}
        if isinstance(node, ast.GeneratorExp | ast.ListComp | ast.SetComp) and any(
                reads(c, wrappers) for c in ast.walk(node.elt)):
            for gen in node.generators:
                if isinstance(gen.iter, ast.Tuple | ast.List):
                    found |= {id(e) for e in gen.iter.elts if isinstance(e, ast.Constant)}
    return found


def test_no_runtime_file_names_a_model_coordinate():
    """A coordinate or speed name as a string (``st["x0"]``, ``names = ("theta_r", ...)``)
    means the runtime assumes one model's state; names come from the manifest.

    The rule for a name that is also something else: it is fine only where the runtime
    reads it as a declared observable or point name of a model (:func:`_observable_reads`:
    paper 001's models declare the point "elbow", which is also a UR5 joint's name), or in
    the few places listed below where it means a runtime name that a model's coordinate
    happens to share."""
    _, states, observables = _model_names()
    # Runtime names that some model's coordinates share: the path-following scenario's start
    # pose [initial] x, y and the sweep axes x0, y0 aliasing it (mobile_ur5's floor base is
    # x, y; wmr's is x0, y0), matplotlib's "x" marker, the sweep digest's version key "v",
    # and the crack-sealing task outputs x_F, y_F (the task family's output names, the
    # runtime's contract with paper 001's models, whose first coordinates share them).
    allowed = {"runtime/sweep/spec.py": {"x0", "y0", "v", "x", "y"},
               "runtime/sweep/figures.py": {"x0", "y0", "x", "y"},
               "runtime/path_following/scenario.py": {"x", "y"},
               "runtime/path_following/figures.py": {"x"},
               "runtime/crack_sealing/planner.py": {"x_F", "y_F"},
               "runtime/crack_sealing/scenario.py": {"x_F", "y_F"}}
    found = []
    for path, tree in _sources():
        rel = str(path.relative_to(ROOT))
        as_observable = _observable_reads(tree)
        for node in ast.walk(tree):
            if (isinstance(node, ast.Constant) and isinstance(node.value, str)
                    and node.value in states - allowed.get(rel, set())
                    and not (node.value in observables and id(node) in as_observable)):
                found.append(f"{rel}:{node.lineno}: {node.value!r}")
    assert not found, "model coordinates named in runtime/:\n" + "\n".join(found)


def test_the_observable_rule_reads_only_reader_arguments():
    """The rule above, on source: "elbow" passed to the readers is an observable read; the
    same name as a state lookup or a plain tuple of names is not."""
    tree = ast.parse('''
obs.require("heading", "elbow")
def pt(name):
    return v.point(name)
arm = [pt("elbow"), *(v.point(n) for n in ("shoulder", "elbow"))]
q = st["elbow"]
names = ("elbow", "wrist_1")
''')
    reads = _observable_reads(tree)
    consts = sorted((n for n in ast.walk(tree) if isinstance(n, ast.Constant)
                     and n.value == "elbow"), key=lambda n: (n.lineno, n.col_offset))
    assert [id(n) in reads for n in consts] == [True, True, True, False, False]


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
