"""The simulation of docs/adding-a-robot.md's "From a URDF" chapter runs as printed: the base
drives and turns left (right wheel faster), the arm holds its home posture against gravity."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from urdf_kernels import derived

DOC = Path(__file__).resolve().parents[2] / "docs" / "adding-a-robot.md"


@pytest.mark.skipif(not derived("mobile_ur5"), reason="generated/mobile_ur5 not derived "
                    "(make derive)")
def test_from_a_urdf_simulation_runs():
    text = DOC.read_text().split("## From a URDF", 1)[1].split("### 4. Simulate it", 1)[1]
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    scope: dict = {}
    exec(compile(code, str(DOC), "exec"), scope)  # noqa: S102 - the documented script
    x, home = scope["x"], scope["home"]
    assert np.all(np.isfinite(x))
    np.testing.assert_allclose(x[11:13], [2.0, 3.0], atol=0.01)  # wheel rates reached
    assert x[2] > 0.2  # yaw' = (r/b)(wr' - wl') > 0: turned left
    assert np.hypot(x[0], x[1]) > 0.3  # and drove
    assert np.abs(x[5:11] - home[5:]).max() < 1e-3  # the arm held its posture
