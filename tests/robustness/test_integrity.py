"""Generated code that is what it says (issue 13, item 3).

A copy of ``generated/wmr`` is made its own ``generated`` package (first on ``sys.path`` of a
subprocess), edited the way a user would, and run: the runtime refuses it in one line that
says to run ``make derive``; ``derive`` does not skip it; the C build refuses edited sources
and reports a real compile error.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import QUICK, ROOT

from runtime.config import ScenarioError
from runtime.package import cbuild, integrity, kernels

GENERATED = ROOT / "generated"


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    """tmp/generated/{__init__.py, wmr/} (sources only) and a scenario tmp/s.toml."""
    gen = tmp_path / "generated"
    gen.mkdir()
    shutil.copy(GENERATED / "__init__.py", gen / "__init__.py")
    shutil.copytree(GENERATED / "wmr", gen / "wmr",
                    ignore=shutil.ignore_patterns("_ckernels*", "__pycache__"))
    (tmp_path / "s.toml").write_text(QUICK)
    return tmp_path


def run_on(tree: Path, backend: str = "numpy") -> subprocess.CompletedProcess:
    code = ("import sys; sys.path[:0] = [sys.argv[1], sys.argv[2]]; from runtime import sim; "
            "sys.exit(sim.main([sys.argv[3], '--out', sys.argv[4], '--quiet', '--backend', "
            "sys.argv[5]]))")
    return subprocess.run([sys.executable, "-c", code, str(tree), str(ROOT),
                           str(tree / "s.toml"), str(tree / "out"), backend], cwd=tree,
                          capture_output=True, text=True, timeout=120,
                          env={**os.environ, "CC": "/nonexistent/cc"})


def _inputs(model_dir: Path) -> str:
    return json.loads((model_dir / "manifest.json").read_text())["inputs_hash"]


def test_an_untouched_package_is_up_to_date(tree):
    pkg = tree / "generated" / "wmr"
    assert integrity.up_to_date(pkg, _inputs(pkg))
    assert not integrity.up_to_date(pkg, "0" * 64)  # other inputs: derived again


def error_line(proc) -> str:
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()
             and not ln.startswith("nhgen: C kernels")]
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    return lines[0]


def test_the_checked_in_packages_verify_and_are_not_stale():
    for model in ("wmr", "ddmm", "clmm"):
        assert integrity.problems(GENERATED / model) == []
        assert not integrity.stale(GENERATED / model)


def test_pristine_copy_runs(tree):
    assert run_on(tree).returncode == 0


def test_edited_defaults_in_kernels_py_stop_the_run(tree):
    k = tree / "generated" / "wmr" / "kernels.py"
    text = k.read_text()
    assert "DEFAULTS = np.array([9.6," in text
    k.write_text(text.replace("DEFAULTS = np.array([9.6,", "DEFAULTS = np.array([19.6,"))
    proc = run_on(tree)
    assert proc.returncode == 2
    line = error_line(proc)
    assert "generated/wmr/kernels.py: edited by hand" in line and "make derive" in line
    assert not (tree / "out").exists()
    assert not integrity.up_to_date(k.parent, json.loads(
        (k.parent / "manifest.json").read_text())["inputs_hash"])  # derive will not skip it


def test_edited_kernels_c_is_detected_and_not_compiled(tree):
    c = tree / "generated" / "wmr" / "kernels.c"
    c.write_text(c.read_text().replace("double", "double /* tuned */", 1))
    proc = run_on(tree, backend="c")
    assert proc.returncode == 2 and "generated/wmr/kernels.c: edited by hand" in error_line(proc)
    path, why = cbuild.build(c.parent, force=True)
    assert path is None and why.startswith("C build refused: ") and "make derive" in why
    assert not list(c.parent.glob("_ckernels*"))
    assert not integrity.up_to_date(c.parent, _inputs(c.parent))  # derive re-derives it


def test_edited_and_truncated_manifest_are_detected_naming_the_file(tree):
    man = tree / "generated" / "wmr" / "manifest.json"
    text = man.read_text()
    assert '"bound": "positive"' in text
    man.write_text(text.replace('"bound": "positive"', '"bound": "any"', 1))
    (why,) = integrity.problems(man.parent)
    assert why.startswith("generated/wmr/manifest.json: edited or corrupt")
    assert not integrity.up_to_date(man.parent, json.loads(text)["inputs_hash"])
    man.write_text(text[: len(text) // 2])
    proc = run_on(tree)
    assert proc.returncode == 2 and "generated/wmr/manifest.json" in error_line(proc)


def test_a_file_without_header_is_reported(tree):
    k = tree / "generated" / "wmr" / "kernels.h"
    k.write_text("/* hand-written */\n")
    assert integrity.problems(k.parent) == ["generated/wmr/kernels.h: no generated header "
                                            "(content hash) at the top"]


def test_a_model_file_edited_after_derivation_warns_with_what_to_run(tree, capsys):
    shutil.copytree(ROOT / "derive", tree / "derive",
                    ignore=shutil.ignore_patterns("__pycache__"))
    pkg = tree / "generated" / "wmr"
    assert not integrity.stale(pkg)
    model = tree / "derive" / "models" / "wmr.py"
    model.write_text(model.read_text() + "\n# tweaked the wheel radius\n")
    assert integrity.stale(pkg)
    kernels._verified(pkg)  # warns, does not stop
    err = capsys.readouterr().err
    assert "generated/wmr was derived from other inputs" in err and "make derive" in err
    other = tree / "derive" / "models" / "ddmm.py"  # another model's file is not an input
    model.write_text(model.read_text().replace("\n# tweaked the wheel radius\n", ""))
    other.write_text(other.read_text() + "\n# unrelated\n")
    assert not integrity.stale(pkg)


def test_runtime_recomputes_the_inputs_hash_as_derive_does():
    from derive.emit.render import inputs_hash, tool_versions

    for model in ("wmr", "ddmm", "clmm"):
        assert integrity.inputs_hash(ROOT, model, tool_versions()) == inputs_hash(model)


def test_load_error_is_a_scenario_error(tree):
    (tree / "generated" / "wmr" / "kernels.py").write_text("# nothing\n")
    with pytest.raises(ScenarioError, match="no generated header.*make derive"):
        kernels._verified(tree / "generated" / "wmr")


def _rehash(path: Path, body: str) -> None:
    """Rewrite a generated file with a new body and a matching content hash (a broken
    generator, not a hand edit)."""
    lines = path.read_text().split("\n", 6)
    head = "\n".join(lines[:6]) + "\n"
    digest = hashlib.sha256(body.encode()).hexdigest()
    path.write_text(re.sub(r"content:  sha256:[0-9a-f]{64}", f"content:  sha256:{digest}",
                           head) + body)


def test_a_failing_c_build_fails_make_derive_with_the_first_compiler_error(tree):
    if cbuild.compiler() is None:
        pytest.skip("no C compiler")
    c = tree / "generated" / "wmr" / "kernels.c"
    body = c.read_text().split("\n", 6)[6]
    _rehash(c, "this is not C;\n" + body)
    assert integrity.problems(c.parent, ("kernels.c",)) == []
    proc = subprocess.run([sys.executable, "-m", "runtime.package.cbuild", "--root",
                           str(tree / "generated")], cwd=ROOT, capture_output=True, text=True,
                          timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 1
    (line,) = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: wmr:")]
    assert "kernels.c:7:" in line and "error:" in line.split("C build failed", 1)[1]
    nocc = subprocess.run([sys.executable, "-m", "runtime.package.cbuild", "--root",
                           str(tree / "generated")], cwd=ROOT, capture_output=True, text=True,
                          timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT),
                                            "CC": "/nonexistent/cc"})
    assert nocc.returncode == 0 and "NumPy kernels will be used" in nocc.stdout


@pytest.mark.slow
def test_derive_repairs_a_hand_edited_package(tree):
    """`python -m derive` (what `make derive` runs) re-derives an edited package (~70 s)."""
    k = tree / "generated" / "wmr" / "kernels.py"
    k.write_text(k.read_text().replace("DEFAULTS = np.array([9.6,", "DEFAULTS = np.array([19.6,"))
    proc = subprocess.run([sys.executable, "-m", "derive", "--out", str(tree / "generated"),
                           "--model", "wmr"], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "wmr: derived and emitted" in proc.stdout
    assert k.read_bytes() == (GENERATED / "wmr" / "kernels.py").read_bytes()
    again = subprocess.run([sys.executable, "-m", "derive", "--out", str(tree / "generated"),
                            "--model", "wmr"], cwd=ROOT, capture_output=True, text=True,
                           timeout=600)
    assert "wmr: unchanged, skipped" in again.stdout


def test_a_deleted_kernels_py_is_named_not_an_unknown_model(tree):
    """Issue 30 (cryptic): a package whose kernels.py was deleted by hand was "unknown model
    'wmr'" while its folder and manifest were there; the line names the missing file and the
    command that derives it again, exit 2, nothing written."""
    (tree / "generated" / "wmr" / "kernels.py").unlink()
    proc = run_on(tree)
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error")]
    assert lines == ["error: generated/wmr/kernels.py: missing: run `make derive` to "
                     "regenerate generated/wmr"], proc.stderr
    assert not (tree / "out").exists()
