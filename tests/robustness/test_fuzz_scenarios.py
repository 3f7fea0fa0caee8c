"""Fuzz, the scenario half of issue 30 (Deliver 7): every field set to NaN, inf, 0, -1, a string
and a huge number.

Three closed-loop scenarios -- path following (paper 000 Fig. 5), the crack-sealing control
(paper 001 Fig. 6) and the spatial tip line -- shortened to a few tenths of a second, have each
of their fields (every key of every table, every element of an array) set in turn to each of
:data:`VALUES`, and are run through ``python -m runtime.sim`` (in-process, ``main``). Every
case either

* exits 2 with one ``error:`` line and nothing written, or
* runs (exit 0, or 1 when it stops early -- a singular posture, a state that blew up --
  with ``"completed": false`` and its event), and its summary passes the physics checks of
  its kind: every metric a finite number; the plant's parameters within their declared
  bounds and its reduced mass matrix M' positive definite at the start (a body that can
  exist); path following's nonholonomic constraint |A(q) q'| held at every instant; a field
  that cannot change the physics (a title, a figure switch) gives the unmutated metrics.

No case prints a traceback (an exception escaping ``main`` fails the test). ``make test``
runs every 7th case (~1.5 min on 2 cores); ``make test-all`` every case (marked slow).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import shutil
from unittest import mock

import numpy as np
import pytest
import tomllib
from conftest import ROOT, snapshot
from test_fuzz import dumps

from runtime import estimate, sim
from runtime.config import ScenarioError, check_body
from runtime.package import kernels

#: NaN, inf, 0, -1, a string, huge (what Deliver 7 names)
VALUES = (math.nan, math.inf, 0.0, -1.0, "text", 1e300)

#: scenario -> integrator.duration [s] of the shortened base
BASES = {"paper000/fig5": 0.3, "paper001/fig6": 0.3, "spatial/tip_line": 0.2}

#: Fields that cannot change a run's physics: the mutated run's metrics are the base's.
INERT = {("title",), ("description",), ("output", "figures"), ("output", "log_every")}

#: Metrics that measure the machine, not the run.
TIMINGS = {"wall_time", "total_wall_time"}


def _base(name: str) -> dict:
    doc = tomllib.loads((ROOT / "scenarios" / f"{name}.toml").read_text())
    doc["integrator"]["duration"] = BASES[name]
    return doc


def leaves(doc, prefix: tuple = ()) -> list[tuple]:
    """Every field: each key of each table and each element of each array, by its path."""
    out = []
    items = doc.items() if isinstance(doc, dict) else enumerate(doc)
    for k, v in items:
        if isinstance(v, dict | list) and v:
            out += leaves(v, prefix + (k,))
        else:
            out.append(prefix + (k,))
    return out


def _set(doc: dict, path: tuple, value) -> dict:
    doc = json.loads(json.dumps(doc))  # a deep copy
    parent = doc
    for k in path[:-1]:
        parent = parent[k]
    parent[path[-1]] = value
    return doc


CASES = [(name, path, value) for name in BASES for path in leaves(_base(name))
         for value in VALUES]


def _main(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()), \
            mock.patch.object(estimate, "MAX_SECONDS", 2.0):
        code = sim.main(argv)
    return code, err.getvalue()


@pytest.fixture(scope="module")
def area(tmp_path_factory):
    """A scratch folder and each base scenario's unmutated summary."""
    root = tmp_path_factory.mktemp("fuzz30")
    unmutated = {}
    for name in BASES:
        scen = root / f"{name.replace('/', '_')}.toml"
        scen.write_text(dumps(_base(name)))
        out = root / "base" / name
        code, err = _main([str(scen), "--out", str(out), "--quiet"])
        assert code == 0, err
        unmutated[name] = json.loads((out / "summary.json").read_text())
    return root, unmutated


def _numbers(metrics: dict, where: str = "metrics") -> None:
    """Every metric a finite number (or a list or table of them); None only where a metric
    is undefined for a short or stopped run."""
    for key, v in metrics.items():
        if isinstance(v, dict):
            _numbers(v, f"{where}.{key}")
        elif isinstance(v, list):
            assert all(isinstance(x, int | float) and math.isfinite(x) for x in v
                       if not isinstance(x, list)), (where, key, v)
        elif isinstance(v, int | float) and not isinstance(v, bool):
            assert math.isfinite(v), (where, key, v)


def _physical(summary: dict) -> None:
    """The plant that ran is a body: bounds and M' positive definite at its start."""
    model = summary.get("model") or "wmr"
    params = summary.get("params") or summary["plant"]["params"]
    K = kernels.load(model, "numpy")
    man = kernels.manifest(model)
    bounds = {e["name"]: e.get("bound", "any") for e in man["params"]}
    p = np.array([params[n] for n in K.PARAMS], float)
    assert np.all(np.isfinite(p)), params
    for n, v in params.items():
        assert bounds[n] != "positive" or v > 0, (n, v)
        assert bounds[n] != "nonnegative" or v >= 0, (n, v)
    for q in man.get("configurations", {}).values():
        try:
            check_body(K, p, "params", params, np.asarray(q, float), None)
        except ScenarioError as exc:  # pragma: no cover - the failure this test is for
            pytest.fail(f"an impossible body ran: {exc}")


def check_case(area, name: str, path: tuple, value) -> None:
    root, unmutated = area
    scen = root / "case.toml"
    scen.write_text(dumps(_set(_base(name), path, value)))
    out = root / "out" / "case"
    shutil.rmtree(root / "out", ignore_errors=True)  # each case writes (or not) afresh
    before = snapshot(root)
    code, err = _main([str(scen), "--out", str(out), "--quiet"])
    label = f"{name}: {'.'.join(map(str, path))} = {value!r}: exit {code}\n{err}"
    assert code in (0, 1, 2), label
    assert "Traceback" not in err, label
    if code == 2:
        errors = [ln for ln in err.splitlines() if not ln.startswith("nhgen: ")]
        assert len(errors) == 1 and errors[0].startswith("error: "), label
        assert snapshot(root) == before, label
        return
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is (code == 0), label
    assert code == 0 or summary["events"], label
    _numbers(summary["metrics"])
    _physical(summary)
    if summary["kind"] == "path_following" and summary["metrics"]["steps"]:
        assert summary["metrics"]["max_constraint_residual"] < 1e-6, label
    if path in INERT and code == 0:
        base = {k: v for k, v in unmutated[name]["metrics"].items() if k not in TIMINGS}
        got = {k: v for k, v in summary["metrics"].items() if k not in TIMINGS}
        assert got == base, label


@pytest.mark.parametrize(("name", "path", "value"), CASES[::7],
                         ids=[f"{n}:{'.'.join(map(str, p))}={v!r}" for n, p, v in CASES[::7]])
def test_a_mutated_field_runs_correctly_or_is_refused_in_one_line(area, name, path, value):
    check_case(area, name, path, value)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "path", "value"),
                         [c for i, c in enumerate(CASES) if i % 7],
                         ids=[f"{n}:{'.'.join(map(str, p))}={v!r}"
                              for i, (n, p, v) in enumerate(CASES) if i % 7])
def test_every_mutated_field_runs_correctly_or_is_refused_in_one_line(area, name, path,
                                                                      value):
    check_case(area, name, path, value)


def test_the_cases_cover_every_field_of_the_three_kinds():
    fields = {(n, p) for n, p, _ in CASES}
    assert len(CASES) == 6 * len(fields) and len(fields) > 60
    assert ("spatial/tip_line", ("plant", "initial_offset", "th1_deg")) in fields
    assert ("paper001/fig6", ("task", "end_F", 0)) in fields
