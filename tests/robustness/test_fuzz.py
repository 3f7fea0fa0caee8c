"""Fuzz: the paper scenarios with keys and values mutated (issue 13, acceptance).

Each example takes one of the paper's figure scenarios (shortened to 0.5 s, figures off
where the scenario allows it), applies one or two mutations (delete a key, set a value of
any TOML type, add an unknown key, misspell a key) and runs ``python -m runtime.sim``
in-process on it, into an output folder that holds an earlier complete result of the same
scenario. Invariants: exit status 0, 1 or 2 only; no traceback (an exception escaping
``main`` fails the test); on exit 2 one error line and nothing written; after any non-zero
exit the earlier complete result byte-identical (fig4's own result is incomplete by design,
singular Phi: an incomplete result may be replaced by another, never a complete one). Runs
estimated over 0.5 s are refused (exit 2), so every example is cheap; derandomized, 100
examples (~15 s).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
from unittest import mock

import pytest
import tomllib
from conftest import ROOT, snapshot
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from runtime import estimate, sim

SCENARIOS = sorted((ROOT / "scenarios").glob("paper00*/fig*.toml"))


def _short(doc: dict) -> dict:
    integ = doc.get("integrator", {})
    integ["duration"] = min(float(integ.get("duration", 0.5)), 0.5)
    if doc.get("kind") == "path_following":
        doc.setdefault("output", {})["figures"] = False
    return doc


BASES = {p.relative_to(ROOT / "scenarios").with_suffix("").as_posix():
         _short(tomllib.loads(p.read_text())) for p in SCENARIOS}


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return ("nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")) \
            if not math.isfinite(v) else repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{json.dumps(k)} = {_value(x)}" for k, x in v.items()) + "}"


def dumps(doc: dict) -> str:
    """TOML text of a document (every table inline: enough for any mutated value)."""
    return "".join(f"{json.dumps(k)} = {_value(v)}\n" for k, v in doc.items())


def _paths(doc: dict, prefix: tuple = ()) -> list[tuple]:
    out = []
    for k, v in doc.items():
        out.append(prefix + (k,))
        if isinstance(v, dict):
            out += _paths(v, prefix + (k,))
    return out


def mutate(doc: dict, op: str, path: tuple, value) -> None:
    parent = doc
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1]
    if op == "delete":
        del parent[key]
    elif op == "set":
        parent[key] = value
    elif op == "typo":
        parent[key + "x"] = parent.pop(key)
    elif op == "add":
        target = parent[key] if isinstance(parent[key], dict) else parent
        target["unexpected"] = value


VALUES = st.one_of(
    st.booleans(), st.integers(-10**6, 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e300, 1e-300, 1e6, 2.0, 0.5]),
    st.text(max_size=6), st.lists(st.floats(-5, 5), max_size=4), st.just({}),
    st.sampled_from(["wmr", "ddmm", "rk4", "RK45", "circle", "line", "ccw"]))
OPS = st.sampled_from(["set"] * 5 + ["delete", "typo", "add"])


def NEAR(old: float):  # noqa: N802 - a strategy
    """A number near, or far from, a numeric value: scaled, negated, zero, huge, NaN, any."""
    return st.one_of(st.sampled_from([old * 1.1, old / 2, 2 * old, 10 * old, -old, 0.0, 1e308,
                                      math.nan]), st.floats(-10, 10))


def _get(doc: dict, path: tuple):
    for k in path:
        doc = doc[k]
    return doc


@pytest.fixture(scope="module")
def area(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz"), {}


def _main(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()), \
            mock.patch.object(estimate, "MAX_SECONDS", 0.5):
        code = sim.main(argv)
    return code, err.getvalue()


@settings(max_examples=100, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(name=st.sampled_from(sorted(BASES)), data=st.data())
def test_mutated_paper_scenarios_never_crash_or_destroy(area, name, data):
    root, earlier = area
    out = root / "out" / name
    if name not in earlier:  # an earlier complete result of the unmodified scenario
        base = root / "in" / f"{name.replace('/', '_')}.toml"
        base.parent.mkdir(parents=True, exist_ok=True)
        base.write_text(dumps(BASES[name]))
        code, err = _main([str(base), "--out", str(out), "--quiet"])
        assert code in (0, 1), err  # fig4 stops early by design (singular Phi at 0.03 s)
        earlier[name] = code == 0
    doc = json.loads(json.dumps(BASES[name]))  # deep copy
    for _ in range(data.draw(st.integers(1, 2), label="mutations")):
        paths = _paths(doc)
        numbers = [q for q in paths if isinstance(_get(doc, q), int | float)
                   and not isinstance(_get(doc, q), bool)]
        if data.draw(st.integers(0, 9), label="numeric") < 6 and numbers:
            op, path = "set", data.draw(st.sampled_from(numbers))  # most runs get simulated
        elif paths:
            op, path = data.draw(OPS), data.draw(st.sampled_from(paths))
        if paths:
            old = _get(doc, path)
            numeric = isinstance(old, int | float) and not isinstance(old, bool)
            value = data.draw(NEAR(old) if numeric and op == "set" else VALUES)
            mutate(doc, op, path, value)
    scen = root / "in" / "case.toml"
    scen.write_text(dumps(doc))
    before_all = snapshot(root / "out")
    before = snapshot(out)
    code, err = _main([str(scen), "--out", str(out), "--quiet"])
    assert code in (0, 1, 2), (code, err)
    assert "Traceback" not in err
    if code == 2:
        errors = [ln for ln in err.splitlines() if not ln.startswith("nhgen: ")]
        assert len(errors) == 1 and errors[0].startswith("error: "), err
        assert snapshot(root / "out") == before_all
    if code != 0 and earlier[name]:
        assert snapshot(out) == before
