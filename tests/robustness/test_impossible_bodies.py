"""Scenario parameters that make a body impossible are refused (issue 30, Why 6, Deliver 4).

The model file's defaults are checked when the model is derived; a scenario's
``[plant.params]`` (or ``[controller.params]``) can still make the reduced mass matrix
M' = S^T M S indefinite: a kinetic energy eta^T M' eta / 2 below zero for some motion, a body
that cannot exist. ``python -m runtime.sim`` evaluates M' with the generated kernels at the
scenario's start and at the model's named configurations, and refuses such parameters in one
line naming them (exit 2, nothing written). A legal but unusual value runs.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import QUICK, ROOT, run_cli, snapshot

from runtime.config import ScenarioError, check_body
from runtime.package import kernels

TIP_LINE = (ROOT / "scenarios" / "spatial" / "tip_line.toml").read_text()


def _with_params(text: str, table: str, params: str) -> str:
    assert f"[{table}]\n" in text
    return text.replace(f"[{table}]\n", f"[{table}]\nparams = {{ {params} }}\n", 1)


def _short_tip_line(params: str, table: str = "plant") -> str:
    text = _with_params(TIP_LINE, table, params)
    return text.replace("duration = 5.0", "duration = 0.1")


def _refused(tmp_path, text: str) -> str:
    scen = tmp_path / "s.toml"
    scen.write_text(text)
    before = snapshot(tmp_path)
    proc = run_cli("runtime.sim", [str(scen), "--out", str(tmp_path / "o"), "--quiet"],
                   tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    (line,) = proc.stderr.splitlines()
    assert snapshot(tmp_path) == before
    return line


def test_tip_line_with_an_indefinite_link_inertia_is_refused(tmp_path):
    """I1_xy = 50 (the issue's case: M' then has an eigenvalue of about -17)."""
    line = _refused(tmp_path, _short_tip_line("I1_xy = 50.0"))
    assert line.startswith("error: plant.params.I1_xy = 50: not a physical body")
    assert "M'" in line and "eigenvalue -1" in line and "scenario's start" in line


def test_only_the_parameter_at_fault_is_named(tmp_path):
    line = _refused(tmp_path, _short_tip_line("m1 = 3.0, I1_xy = 50.0"))
    assert "plant.params.I1_xy = 50" in line and "m1" not in line


def test_the_controllers_model_is_checked_too(tmp_path):
    line = _refused(tmp_path, _short_tip_line("I2_xz = -40.0", table="controller"))
    assert line.startswith("error: controller.params.I2_xz = -40: not a physical body")


def test_a_legal_product_of_inertia_runs(tmp_path):
    """A small I1_xy (the tensor stays positive definite) is a body, and runs."""
    scen = tmp_path / "s.toml"
    scen.write_text(_short_tip_line("I1_xy = 0.001"))
    proc = run_cli("runtime.sim", [str(scen), "--out", str(tmp_path / "o"), "--quiet"],
                   tmp_path)
    assert proc.returncode == 0, proc.stderr


def test_a_value_outside_its_declared_bound_is_named(tmp_path):
    """The manifest's bounds come first: wmr's yaw inertia I_c is declared positive."""
    text = QUICK.replace('[plant]\nmodel = "wmr"\n',
                         '[plant]\nmodel = "wmr"\nparams = { I_c = -0.5 }\n')
    line = _refused(tmp_path, text)
    assert line == "error: plant.params.I_c = -0.5: must be positive"


def test_named_configurations_are_checked():
    """M' fails at a named configuration that is not the start: reported there."""
    K = kernels.load("spatial_mm", "numpy")
    man = kernels.manifest("spatial_mm")
    p = np.array(K.DEFAULTS, float)
    p[K.PARAMS.index("I1_xy")] = 50.0
    with pytest.raises(ScenarioError, match=r"I1_xy = 50: .* at the model's configuration"):
        check_body(K, p, "plant.params", {"I1_xy": 50.0}, None, man)
    check_body(K, np.array(K.DEFAULTS, float), "plant.params", {}, None, man)  # a body
