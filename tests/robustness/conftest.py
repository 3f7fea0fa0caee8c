"""Helpers of the robustness tests (issue 13): a fast scenario, CLI runners, folder snapshots."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BASIN = ROOT / "scenarios" / "paper000" / "sweep_basin.toml"

#: A path-following scenario of 50 control steps (completes, no figures): ~0.1 s.
QUICK = """\
kind = "path_following"
title = "robustness test"
[plant]
model = "wmr"
[controller]
speed = 1.0
temporary_path = false
modified_output = false
[initial]
x = 0.0
y = -1.1
heading_deg = 0.0
[path]
type = "circle"
center = [0.0, 0.0]
radius = 1.0
direction = "ccw"
[integrator]
duration = 0.05
[output]
figures = false
"""


def run_cli(module: str, args: list[str], cwd: Path, timeout: float = 180,
            **env: str) -> subprocess.CompletedProcess:
    """``python -m module args`` in ``cwd`` with this tree first on the path."""
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout,
                          env={**os.environ, "PYTHONPATH": str(ROOT), **env})


def snapshot(root: Path) -> dict[str, bytes]:
    """Every file under ``root`` (relative path -> bytes), hidden ones included."""
    return {p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted(Path(root).rglob("*")) if p.is_file()}


@pytest.fixture
def quick(tmp_path: Path) -> Path:
    p = tmp_path / "quick.toml"
    p.write_text(QUICK)
    return p
