"""A sweep's identity is every input of its result (issue 30, Why 1 and Deliver 2).

The chunks of a sweep are keyed by a digest of the scenario, the axes, the chunking and
backend, each model's inputs hash (``generated/<model>/manifest.json``) and the runtime code
that computes the rows. Here a scratch copy of the runtime and of ``generated/wmr`` is swept
through ``python -m runtime.sweep``; the package is then derived "again" with the platform
mass tripled (its default, its manifest and its inputs hash changed, every content hash
consistent, as ``make derive`` would leave it) and the same command rerun: it says in one line
that the model changed and starts afresh, and its table is the new model's -- equal to a fresh
sweep of the new model, different from the old one's.
"""

from __future__ import annotations

import hashlib
import re
import shutil
from pathlib import Path

import pyarrow.parquet as pq
import pytest

ROOT = Path(__file__).resolve().parents[2]
BASIN = ROOT / "scenarios" / "paper000" / "sweep_basin.toml"
ARGS = ["--vary", "x0=-1:1:2", "--vary", "y0=-1.5:-1:2", "--duration", "0.5", "--chunk", "2",
        "--backend", "numpy", "--no-figures", "--workers", "1", "--threads"]


def _tree(tmp_path: Path) -> Path:
    tree = tmp_path / "tree"
    shutil.copytree(ROOT / "runtime", tree / "runtime",
                    ignore=shutil.ignore_patterns("__pycache__"))
    (tree / "generated").mkdir()
    shutil.copy(ROOT / "generated" / "__init__.py", tree / "generated")
    shutil.copytree(ROOT / "generated" / "wmr", tree / "generated" / "wmr",
                    ignore=shutil.ignore_patterns("__pycache__", "*.so", "_ckernels*"))
    return tree


_CONTENT = re.compile(r"^([#/%]+ content:  sha256:)[0-9a-f]{64}$", re.M)


def _seal(path: Path) -> None:
    """Recompute a generated file's content hash (the text after its 6 header lines)."""
    lines = path.read_text().split("\n")
    body = "\n".join(lines[6:])
    digest = hashlib.sha256(body.encode()).hexdigest()
    header = _CONTENT.sub(lambda m: m.group(1) + digest, "\n".join(lines[:6]))
    path.write_text(header + "\n" + body)


def rederive_heavier(pkg: Path, factor: float = 3.0) -> None:
    """``generated/wmr`` as derived from a model file whose platform mass m_c is ``factor``
    times the original's: the default in kernels.py and manifest.json, a new inputs hash in
    every header and the manifest, every content hash and the manifest's sha256 recomputed."""
    old = re.search(r"inputs:   sha256:([0-9a-f]{64})", (pkg / "kernels.py").read_text())[1]
    new = hashlib.sha256(f"{old} m_c x {factor}".encode()).hexdigest()
    kern = (pkg / "kernels.py").read_text()
    kern, n = re.subn(r"^DEFAULTS = np\.array\(\[9\.6,", f"DEFAULTS = np.array([{9.6 * factor!r},",
                      kern, flags=re.M)
    assert n == 1
    (pkg / "kernels.py").write_text(kern)
    man = (pkg / "manifest.json").read_text()
    man, n = re.subn(r'"default": 9\.6,', f'"default": {9.6 * factor!r},', man)
    assert n == 1
    (pkg / "manifest.json").write_text(man.replace(old, new))
    for name in ("kernels.py", "kernels.c", "kernels.h", "equations.tex", "__init__.py"):
        path = pkg / name
        if path.is_file():
            path.write_text(path.read_text().replace(old, new))
    init = (pkg / "__init__.py").read_text()
    sha = hashlib.sha256((pkg / "manifest.json").read_bytes()).hexdigest()
    (pkg / "__init__.py").write_text(re.sub(r'MANIFEST_SHA256 = "[0-9a-f]{64}"',
                                            f'MANIFEST_SHA256 = "{sha}"', init))
    for name in ("kernels.py", "kernels.c", "kernels.h", "equations.tex", "__init__.py"):
        if (pkg / name).is_file():
            _seal(pkg / name)


def _sweep(tree: Path, cwd: Path, out: Path):
    import os
    import subprocess
    import sys

    shutil.copy(BASIN, cwd / "basin.toml")
    proc = subprocess.run([sys.executable, "-m", "runtime.sweep", "basin.toml", *ARGS, "--out",
                           str(out)], cwd=cwd, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(tree)})
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    return pq.read_table(out / "sweep" / "basin" / "results.parquet").to_pydict(), proc.stderr


@pytest.fixture
def tree(tmp_path):
    return _tree(tmp_path)


def test_a_rederived_model_starts_the_sweep_afresh(tree, tmp_path):
    out = tmp_path / "out"
    old, _ = _sweep(tree, tmp_path, out)
    again, err = _sweep(tree, tmp_path, out)  # the same inputs: resumed, nothing said
    assert again == old and "afresh" not in err
    rederive_heavier(tree / "generated" / "wmr")
    new, err = _sweep(tree, tmp_path, out)
    (line,) = [ln for ln in err.splitlines() if "afresh" in ln]
    assert "generated/wmr changed (inputs hash" in line and "2 chunk(s)" in line
    fresh, _ = _sweep(tree, tmp_path, tmp_path / "fresh")
    assert new == fresh  # the heavier model's rows, none of the old ones
    assert new["peak_torque"] != old["peak_torque"]
    assert new["peak_torque"][0] > 2 * old["peak_torque"][0]  # three times the mass: 58 vs 22
    chunks = sorted(p.name for p in (out / "sweep" / "basin" / "chunks").iterdir())
    assert len(chunks) == 2 and len({c.rsplit("-", 1)[1] for c in chunks}) == 1


def test_the_runtime_code_is_part_of_the_identity(tree, tmp_path):
    out = tmp_path / "out"
    _sweep(tree, tmp_path, out)
    metrics = tree / "runtime" / "metrics.py"
    metrics.write_text(metrics.read_text() + "\n# an edit to the code that computes the rows\n")
    _, err = _sweep(tree, tmp_path, out)
    (line,) = [ln for ln in err.splitlines() if "afresh" in ln]
    assert "the runtime code that computes the rows changed" in line
    figures = tree / "runtime" / "sweep" / "figures.py"  # drawing only: chunks still valid
    figures.write_text(figures.read_text() + "\n# a comment\n")
    _, err = _sweep(tree, tmp_path, out)
    assert "afresh" not in err
