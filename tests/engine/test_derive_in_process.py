"""``python -m derive``'s main() called in this (pytest's) process, not as a subprocess.

Its models are derived in spawned worker processes (a forked one died here: it inherits the
state of pytest's threads), one model in this process; either way main() returns 0 and
writes a package per model that imports and runs.
"""

from __future__ import annotations

import importlib.util
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from derive.__main__ import main

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "spatial_models"


def _kernels(package: Path):
    spec = importlib.util.spec_from_file_location(f"k_{package.name}", package / "kernels.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("names", [("arm", "pendulum"), ("arm",)])
def test_main_derives_an_external_model_dir_in_process(tmp_path, capsys, names):
    models = tmp_path / "models"
    models.mkdir()
    for name in names:
        shutil.copy(FIXTURES / f"{name}.py", models / f"{name}.py")
    out = tmp_path / "gen"
    assert main(["--models", str(models), "--out", str(out), "--force"]) == 0
    said = capsys.readouterr().out
    for name in names:
        assert f"{name}: derived and emitted" in said
        manifest = json.loads((out / name / "manifest.json").read_text())
        assert Path(manifest["model_file"]) == (models / f"{name}.py").resolve()
    # the arm's package runs: at rest with its weight held (tau = S^T G), it stays at rest
    K = _kernels(out / "arm")
    q = np.array([0.3, 0.4])
    tau = K.reduced_gravity(q, K.DEFAULTS)
    assert np.abs(tau).max() > 0.1  # a weight to hold
    np.testing.assert_allclose(K.forward_dynamics(q, np.zeros(2), tau, K.DEFAULTS)[2:], 0.0,
                               atol=1e-12)
    assert sorted(p.name for p in out.iterdir() if (p / "manifest.json").is_file()) == \
        sorted(names)
