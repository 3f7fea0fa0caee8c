"""``python -m runtime.sim``: bad input, outputs, --list, --animate (issue 3, items 5 and 7).

Bad input (unknown key, missing field, negative mass, zero radius, unknown model, ...)
gives exit code 2, one error line naming the key and the value, and no output folder.
"""

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from runtime.output import RunOutput

ROOT = Path(__file__).resolve().parents[2]
FIG4 = ROOT / "scenarios" / "paper000" / "fig4.toml"

GOOD = """\
kind = "path_following"
title = "bad-input test"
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
"""


def sim(args, cwd):
    return subprocess.run([sys.executable, "-m", "runtime.sim", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def _write(tmp_path, text):
    p = tmp_path / "case.toml"
    p.write_text(text)
    return p


BAD = {
    "unknown key": (GOOD.replace("speed = 1.0", "speed = 1.0\nspeeed = 2.0"),
                    ["controller.speeed", "unknown key"]),
    "missing field": (GOOD.replace('direction = "ccw"\n', ""),
                      ["path.direction", "missing"]),
    "negative mass": (GOOD.replace('model = "wmr"', 'model = "wmr"\nparams = { m_c = -1.0 }'),
                      ["plant.params.m_c = -1.0", "must be positive"]),
    "zero radius": (GOOD.replace("radius = 1.0", "radius = 0.0"),
                    ["path.radius = 0.0", "must be positive"]),
    "unknown model": (GOOD.replace('model = "wmr"', 'model = "wmx"'),
                      ["model = 'wmx'", "unknown model", "wmr"]),
    "unknown parameter": (GOOD.replace('model = "wmr"', 'model = "wmr"\nparams = { mass = 1.0 }'),
                          ["plant.params.mass", "unknown parameter"]),
    "wrong type": (GOOD.replace("heading_deg = 0.0", 'heading_deg = "north"'),
                   ['initial.heading_deg = "north"', "must be a number"]),
    "bad TOML": (GOOD.replace("[path]", "[path"), ["case.toml", "invalid TOML"]),
    "unknown kind": (GOOD.replace('kind = "path_following"', 'kind = "teleport"'),
                     ["kind = 'teleport'", "unknown scenario kind"]),
    "negative controller inertia": (
        GOOD.replace("speed = 1.0", "speed = 1.0\nparams = { I_c = -0.1 }"),
        ["controller.params.I_c = -0.1", "must be positive"]),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_is_one_clear_error_and_writes_nothing(tmp_path, case):
    text, needles = BAD[case]
    scen = _write(tmp_path, text)
    out = tmp_path / "explicit_out"
    proc = sim([str(scen), "--out", str(out), "--quiet"], cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    # one error line (the C-backend notice, printed once where the extension is not built,
    # is not part of the error)
    lines = [ln for ln in proc.stderr.splitlines()
             if ln.strip() and not ln.startswith("nhgen: C kernels")]
    assert len(lines) == 1, proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
    assert "Traceback" not in proc.stderr
    assert not out.exists()
    assert not (tmp_path / "out").exists()
    assert list(tmp_path.iterdir()) == [scen]


def test_missing_file_and_unknown_backend_are_errors(tmp_path):
    proc = sim([str(tmp_path / "nope.toml")], cwd=tmp_path)
    assert proc.returncode == 2 and "no such scenario file" in proc.stderr
    assert not (tmp_path / "out").exists()
    from runtime.config import ScenarioError
    from runtime.package.kernels import load

    with pytest.raises(ScenarioError, match="backend = 'fortran'"):
        load("wmr", "fortran")
    with pytest.raises(ScenarioError, match="model = 'wmx'.*wmr"):
        load("wmx")


def test_list_shows_every_paper000_scenario(tmp_path):
    proc = sim(["--list"], cwd=tmp_path)
    assert proc.returncode == 0
    lines = proc.stdout.splitlines()
    for name in ("fig4", "fig5", "fig8", "fig9", "fig10", "fig11"):
        (line,) = [ln for ln in lines if ln.split()[0] == f"paper000/{name}"]
        assert "Fig" in line


def test_help_explains():
    proc = sim(["--help"], cwd=ROOT)
    assert proc.returncode == 0
    for word in ("--list", "--out", "--backend", "--animate", "Exit status"):
        assert word in proc.stdout


def test_singular_run_writes_an_incomplete_output_folder(tmp_path):
    proc = sim([str(FIG4), "--animate"], cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    assert "singular decoupling matrix" in proc.stderr
    out = tmp_path / "out" / "paper000" / "fig4"
    files = {p.name for p in out.iterdir()}
    assert {"trajectory.csv", "summary.json", "path.png", "errors.png", "torques.png",
            "det_phi.png", "animation.gif"} <= files
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is False
    assert summary["events"][0]["type"] == "singular_phi"
    with (out / "trajectory.csv").open() as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    for col in ("t", "x0", "y0", "heading", "axle_x", "lookahead_x", "y1", "speed_error", "tau_r",
                "tau_l", "det_phi",
                "cond_phi", "mode"):
        assert col in header
    assert len(rows) > 2
    # no temporary folders left behind
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]


def test_run_output_is_atomic(tmp_path):
    dest = tmp_path / "run"
    with pytest.raises(RuntimeError):
        with RunOutput(dest) as out:
            out.write_summary({"completed": True})
            raise RuntimeError("crash while writing")
    assert not dest.exists()
    assert list(tmp_path.iterdir()) == []
    with RunOutput(dest) as out:
        out.write_summary({"completed": False, "x": float("nan")})
    first = json.loads((dest / "summary.json").read_text())
    assert first == {"completed": False, "x": None}
    with RunOutput(dest) as out:  # a rerun replaces the old folder only at commit
        out.write_summary({"completed": True})
        assert json.loads((dest / "summary.json").read_text())["completed"] is False
    assert json.loads((dest / "summary.json").read_text())["completed"] is True
    assert [p.name for p in tmp_path.iterdir()] == ["run"]
