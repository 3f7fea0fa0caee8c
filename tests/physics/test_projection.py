"""The runtime keeps configuration constraints f(q) = 0 along every simulation
(runtime/holonomic.py, state_projector, applied by runtime/integrate.py's simulate after
each control period), reading only the generated manifest. The model: the lifted disc of
tests/fixtures/constrained_models/lifted_disc.py (its centre height z is tied to its lean by
the wheel's contact height z - r cos theta = 0), generated into a temporary folder."""

import ast
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from runtime.holonomic import state_projector
from runtime.integrate import IntegratorConfig, simulate

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "constrained_models"


@pytest.fixture(scope="module")
def lifted(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen")
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(FIXTURES),
                           "--model", "lifted_disc", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    spec = importlib.util.spec_from_file_location("lifted_kp", out / "lifted_disc" / "kernels.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod, json.loads((out / "lifted_disc" / "manifest.json").read_text())


class Free:
    """No input: the disc rolls on its own."""

    def step(self, t, x, mem):
        return np.zeros(3), mem, np.zeros(0)


def run(K, man, project, duration=4.0, rate=50.0):
    p = K.DEFAULTS
    x0 = np.array([0.0, 0.0, 0.0, 0.2, 0.3, 0.0, 0.5, 0.0, 7.0])  # z wrong: 0
    if project is not None:
        x0 = project(x0)
    cfg = IntegratorConfig(duration=duration, control_rate=rate)
    res = simulate(lambda t, x, u: K.forward_dynamics(x[:6], x[6:], u, p), Free(), x0, None,
                   cfg, project=project)
    xs = np.vstack([res.x, res.x_final])
    return res, max(float(np.abs(K.holonomic_residual(x[:6], p)).max()) for x in xs)


def test_every_state_of_the_run_keeps_the_contact_height_zero(lifted):
    K, man = lifted
    project = state_projector(K, K.DEFAULTS, man)
    assert project is not None and project.projection.dependent == [2]
    res, worst = run(K, man, project)
    assert res.completed and worst <= 1e-12
    summary = project.projection.summary()
    assert summary["max_residual"] <= 1e-12
    assert summary["max_residual_before_projection"] > 1e-9  # there was drift to remove
    # without the projection the same run drifts off the ground
    _, drift = run(K, man, None, duration=4.0)
    assert drift > 1e-9


def test_a_model_without_configuration_constraints_has_no_projection():
    from runtime.package.kernels import load, manifest

    K = load("rolling_disc")
    assert "holonomic" not in manifest("rolling_disc")
    assert state_projector(K, K.DEFAULTS) is None


def _simulate_calls():
    for path in (ROOT / "runtime").rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "simulate":
                yield path.relative_to(ROOT), node


def test_every_simulation_of_the_runtime_passes_the_projection():
    """Each call of runtime.integrate.simulate in the runtime passes ``project=`` (the
    experiments: path following, task tracking, crack sealing and its planner)."""
    calls = list(_simulate_calls())
    assert len(calls) >= 4
    missing = [f"{path}:{node.lineno}" for path, node in calls
               if "project" not in {kw.arg for kw in node.keywords}]
    assert not missing, missing
