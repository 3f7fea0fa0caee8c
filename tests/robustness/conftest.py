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


#: A minimal model file (a unicycle cart: one body, one constraint, two inputs); derives in a
#: few seconds. ``{m}``, ``{J}``: the parameter defaults; ``{name}``: the model name.
CART = '''\
"""A unicycle cart: a point mass m with yaw inertia J, driven by a force and a torque."""

import sympy as sp

from derive.spec import Body, Model, Param, Var, rate

x, y, phi = sp.symbols("x y phi", real=True)
m, J = sp.symbols("m J", real=True)

MODEL = Model(
    name={name!r},
    title="Unicycle cart (robustness test model)",
    source="tests/robustness/conftest.py",
    coordinates=(Var("x", "m", "position x"), Var("y", "m", "position y"),
                 Var("phi", "rad", "heading")),
    speeds=(Var("v", "m/s", "forward speed"), Var("w", "rad/s", "yaw rate")),
    inputs={inputs},
    params=(Param("m", {m}, "kg", "mass", bound="nonnegative"),
            Param("J", {J}, "kg m^2", "yaw inertia", bound="any")),
    bodies=(Body("cart", m, (x, y), ((J, phi),)),),
    constraints=(-rate(x) * sp.sin(phi) + rate(y) * sp.cos(phi),),
    actuated_rates=(rate(x) * sp.cos(phi) + rate(y) * sp.sin(phi), rate(phi)),
    null_space=sp.Matrix([[sp.cos(phi), 0], [sp.sin(phi), 0], [0, 1]]),
)
'''
CART_INPUTS = '(Var("F", "N", "forward force"), Var("T", "N m", "yaw torque"))'


def cart(folder: Path, name: str = "cart", m: str = "2.0", J: str = "0.5",
         inputs: str = CART_INPUTS, file: str | None = None) -> Path:
    """Write the cart model file ``<folder>/<file or name>.py``; returns the file."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{file or name}.py"
    path.write_text(CART.format(name=name, m=m, J=J, inputs=inputs))
    return path


#: Environment of a CLI run that must not compile C (no such compiler: the NumPy fallback).
NO_CC = {"CC": "nhgen-test-no-such-cc"}


def error_line(proc: subprocess.CompletedProcess) -> str:
    """The one ``error: ...`` line of a failed CLI run (notes, warnings and derive's progress
    lines aside); no traceback."""
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines()
             if ln.strip() and not ln.startswith(("nhgen: ", "warning: ", "derive: "))]
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    return lines[0]


def derive_cli(args: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python -m derive args`` without a C compiler (fast; the NumPy kernels suffice)."""
    return run_cli("derive", args, cwd, timeout=timeout, **NO_CC)
