"""Bad spatial input (issue 18, item 7) through `python -m derive --models DIR`: one line
naming the field, exit 2, nothing written. Each case is a reference model file with one
declaration broken."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DISC = (ROOT / "derive" / "models" / "rolling_disc.py").read_text()
PENDULUM = (ROOT / "tests" / "fixtures" / "spatial_models" / "pendulum.py").read_text()

CASES = {
    "inertia not positive semi-definite": (
        "rolling_disc", DISC, "inertia=(m * r**2 / 4, m * r**2 / 2,",
        "inertia=(m * r**2 / 4, -m * r**2 / 2,",
        "model 'rolling_disc': body 'disc' inertia: inertia tensor is not positive semi-definite"),
    "rotation not orthonormal": (
        "rolling_disc", DISC, 'orientation=(("z", psi), ("x", theta), ("y", phi))',
        "orientation=sp.diag(1, 2, 1) * rot_z(psi)",
        "model 'rolling_disc': body 'disc' orientation: not a rotation matrix"),
    "vertical spin axis": (
        "rolling_disc", DISC, 'wheels=(Wheel("disc", "disc", centre, axis, r),)',
        'wheels=(Wheel("disc", "disc", centre, (0, 0, 1), r),)',
        "model 'rolling_disc': wheel 'disc' axis: the spin axis (0.0, 0.0, 1.0) is vertical"),
    "configuration constraint not independent": (
        "pendulum", PENDULUM, "holonomic=(x - length * sp.sin(theta),),",
        "holonomic=(x - length * sp.sin(theta), 2 * x - 2 * length * sp.sin(theta)),",
        "model 'pendulum': configuration constraint 1: not independent of the other "
        "constraints"),
    "configuration constraint without a solution": (
        "pendulum", PENDULUM, "holonomic=(x - length * sp.sin(theta),),",
        "holonomic=(x**2 + length**2,),",
        "model 'pendulum': configuration constraint 0: no solution near the reference "
        "configuration"),
    "dependent coordinate not determined": (
        "pendulum", PENDULUM, 'dependent=("x",),', 'dependent=("s",),',
        "model 'pendulum': dependent coordinate 's': the configuration constraints do not "
        "determine it"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_spatial_input_is_one_line_exit_2_nothing_written(tmp_path, case):
    name, text, old, new, message = CASES[case]
    assert old in text
    text = text.replace(old, new)
    if "rot_z" in new:
        text = text.replace("from derive.spec import ", "from derive.spec import rot_z, ")
    models = tmp_path / "models"
    models.mkdir()
    (models / f"{name}.py").write_text(text)
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                           str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.strip().splitlines()
             if not ln.startswith("derive: ")]  # derive's progress lines aside
    assert len(lines) == 1 and lines[0].startswith(f"error: {message}"), proc.stderr
    assert not out.exists()
