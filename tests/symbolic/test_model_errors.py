"""Bad models get a ModelError that names the model and the quantity."""

import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from derive.derivation import derive
from derive.errors import ModelError
from derive.mechanics import constraints, lagrangian, outputs
from derive.models.wmr import MODEL, phi, x0
from derive.spec import Output, OutputFamily, rate


def test_constraint_not_linear_in_velocities():
    bad = dataclasses.replace(MODEL, constraints=(rate(x0) ** 2, *MODEL.constraints[1:]))
    with pytest.raises(ModelError, match=r"model 'wmr': constraint 0: not linear"):
        constraints.constraint_matrix(bad)


def test_constraint_with_velocity_free_term():
    bad = dataclasses.replace(MODEL, constraints=(rate(x0) + 1, *MODEL.constraints[1:]))
    with pytest.raises(ModelError, match="velocity-free term"):
        constraints.constraint_matrix(bad)


def test_null_space_not_annihilated():
    S = MODEL.null_space.copy()
    S[0, 0] = sp.sin(phi)
    bad = dataclasses.replace(MODEL, null_space=S)
    A = constraints.constraint_matrix(bad)
    with pytest.raises(ModelError, match=r"null space S: not in the null space"):
        constraints.check_null_space(bad, A, S)


def test_null_space_rank_deficient():
    S = sp.Matrix.hstack(MODEL.null_space[:, 0], MODEL.null_space[:, 0])
    bad = dataclasses.replace(MODEL, null_space=S)
    A = constraints.constraint_matrix(bad)
    with pytest.raises(ModelError, match="rank deficient"):
        constraints.check_null_space(bad, A, S)


def test_singular_mass_matrix():
    massless = tuple(dataclasses.replace(bd, mass=0, rotations=()) for bd in MODEL.bodies)
    bad = dataclasses.replace(MODEL, bodies=massless)
    with pytest.raises(ModelError, match=r"mass matrix M: singular"):
        lagrangian.mass_matrix(bad)


def test_output_with_undeclared_symbol():
    z = sp.Symbol("zeta", real=True)
    fam = OutputFamily("bad", "uses zeta", (Output("y1", x0 + z, "bad"),
                                            Output("y2", x0, "fine")))
    bad = dataclasses.replace(MODEL, outputs=(fam,))
    with pytest.raises(ModelError, match=r"output bad.y1: uses undeclared symbol\(s\) zeta"):
        outputs.check_symbols(bad, fam)
    with pytest.raises(ModelError, match="model 'wmr'"):
        derive(bad)


# Model files a user writes wrong, through `python -m derive --models DIR --out OUT`: one line
# naming the field and the fix, exit 2, nothing written (never exit 0 with a wrong M).
ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "derive" / "models"
FILE_CASES = {
    "two bodies with one name": (
        "tractor_trailer", 'Body("trailer", m1,', 'Body("tractor", m1,',
        ["body 'tractor'", "the name of bodies 0 and 1", "give each its own name"]),
    "gravity one expression": (
        "rolling_disc", "gravity=(0, 0, -g),", "gravity=-g,",
        ["gravity: -g is not a vector", "gravity=(0, 0, -g)"]),
    "gravity infinite": (
        "rolling_disc", "gravity=(0, 0, -g),", "gravity=(0, 0, -sp.oo),",
        ["gravity: gz -inf m/s^2 is not finite"]),
    "parameter default a bool": (
        "rolling_disc", 'Param("m", 2.0, "kg", "disc mass"),',
        'Param("m", True, "kg", "disc mass"),',
        ["parameter m: default True is not a number", "Param('m', 1.0, 'kg', ...)"]),
    "disc radius negative": (
        "rolling_disc", 'Param("r", 0.3, "m", "disc radius"),',
        'Param("r", -0.3, "m", "disc radius", bound="any"),',
        ["wheel 'disc' radius: radius -0.3 m is not positive at the defaults"]),
    "disc radius zero": (  # was "0 dependent coordinate(s)"
        "rolling_disc", 'Param("r", 0.3, "m", "disc radius"),',
        'Param("r", 0.0, "m", "disc radius", bound="nonnegative"),',
        ["wheel 'disc' radius: radius 0 m is not positive at the defaults"]),
    "principal moments break the triangle inequality": (
        "rolling_disc", "inertia=(m * r**2 / 4, m * r**2 / 2,",
        "inertia=(m * r**2 / 8, m * r**2 / 2,",
        ["body 'disc' inertia", "triangle inequality", "at the defaults"]),
    "M' singular at a named configuration": (  # trailer aligned: its yaw inertia J1 sin^2
        "tractor_trailer", 'Param("m0", 10.0, "kg", "tractor mass"),',
        'Param("m0", 0.0, "kg", "tractor mass", bound="nonnegative"),',
        ["parameter m0, m1", "singular at the model's configuration 'aligned'",
         "m0 = 0, m1 = 0"]),
}


@pytest.mark.parametrize("case", list(FILE_CASES))
def test_bad_model_file_is_one_line_exit_2_nothing_written(tmp_path, case):
    name, old, new, expected = FILE_CASES[case]
    text = (MODELS / f"{name}.py").read_text()
    assert old in text
    text = text.replace(old, new)
    if case.startswith("M' singular"):
        text = text.replace('Param("m1", 5.0, "kg", "trailer mass"),',
                            'Param("m1", 0.0, "kg", "trailer mass", bound="nonnegative"),')
    models = tmp_path / "models"
    models.mkdir()
    (models / f"{name}.py").write_text(text)
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out",
                           str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    lines = [ln for ln in proc.stderr.strip().splitlines()
             if not ln.startswith("derive: ")]  # derive's progress lines aside
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert len(lines) == 1 and lines[0].startswith(f"error: model '{name}': "), proc.stderr
    for piece in expected:
        assert piece in lines[0], lines[0]
    assert not out.exists()


def test_several_problems_are_one_error_with_a_line_each():
    """derive.errors.Problems: every problem found is kept and raised at once, one line each,
    and survives the worker processes of `python -m derive` (pickle)."""
    import pickle

    from derive.errors import Problems

    problems = Problems("m")
    problems.add("robot.urdf:7: link 'a'", "mass -2 kg is negative")
    problems.add("robot.urdf: locked", "'j' is not a joint of the file")
    with pytest.raises(ModelError) as info:
        problems.check()
    lines = ["model 'm': robot.urdf:7: link 'a': mass -2 kg is negative",
             "model 'm': robot.urdf: locked: 'j' is not a joint of the file"]
    assert info.value.lines == lines
    assert pickle.loads(pickle.dumps(info.value)).lines == lines
    assert str(info.value) == "\n".join(lines)
    Problems("m").check()  # nothing found: nothing raised
