"""The built extensions are artefacts: git-ignored and not compared by `derive --check`."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from ck_helpers import GENERATED, ROOT

from runtime.package import cbuild


def test_check_ignores_built_extensions(tmp_path):
    from derive.__main__ import compare

    a, b = tmp_path / "a", tmp_path / "b"
    for root in (a, b):
        (root / "wmr").mkdir(parents=True)
        (root / "wmr" / "kernels.c").write_text("same\n")
    cbuild.artefact(a / "wmr").write_bytes(b"\x7fELF")
    (a / "wmr" / f".{cbuild.artefact(a / 'wmr').name}.123.tmp").write_bytes(b"partial")
    assert compare(a, b) == []
    (b / "wmr" / "kernels.c").write_text("other\n")
    assert compare(a, b) == ["wmr/kernels.c: content differs"]


def test_built_extensions_are_git_ignored():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    path = cbuild.artefact(GENERATED / "wmr").relative_to(ROOT)
    r = subprocess.run(["git", "check-ignore", "-q", str(path)], cwd=ROOT)
    assert r.returncode == 0, f"{path} is not git-ignored"
