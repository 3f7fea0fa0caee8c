"""Import options a user meets through ``python -m derive --models DIR --out OUT``: a URDF
named relative to the model file (resolved against the model file's folder, not the current
one) and ``actuated`` naming some joints (E' is then not square: the forward dynamics solve
M' eta' = E' tau - V' - G'), checked against Pinocchio's ABA with the unactuated joint's
torque 0."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from derive.urdf import packaged

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).resolve().parents[2]
PENDULUM = "double_pendulum_description/urdf/double_pendulum.urdf"


def test_relative_urdf_and_actuated_subset(tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    text = packaged(PENDULUM).read_text()
    (models / "pendulum.urdf").write_text(text)
    (models / "half_actuated.py").write_text(
        "from derive.urdf import from_urdf\n"
        "MODEL = from_urdf('pendulum.urdf', name='half_actuated', base='fixed', "
        "actuated=('joint1',))\n")
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                          str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    assert not (ROOT / "pendulum.urdf").exists()
    sys.path.insert(0, str(out.parent))
    try:
        import importlib

        k = importlib.import_module(f"{out.name}.half_actuated.kernels")
    finally:
        sys.path.remove(str(out.parent))
    p = np.array([9.81])
    pm = pin.buildModelFromXML(text)
    pm.gravity = pin.Motion(np.array([0, 0, -9.81, 0, 0, 0.0]))
    data = pm.createData()
    rng = np.random.default_rng(3000)
    for _ in range(10):
        q, qd, tau = rng.uniform(-3, 3, 2), rng.uniform(-2, 2, 2), rng.uniform(-1, 1, 1)
        ours = k.forward_dynamics(q, qd, tau, p)[2:]
        theirs = pin.aba(pm, data, q, qd, np.array([tau[0], 0.0]))
        np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-9 * np.abs(theirs).max())
