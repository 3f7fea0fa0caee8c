"""Bad models are ModelErrors naming the model, the quantity and the fix: in-process, and
through ``python -m derive`` (exit 2, one message, no traceback, nothing written).

Each bad model is the tractor-trailer (derive/models/tractor_trailer.py) with one change.
"""

from __future__ import annotations

import dataclasses
import pickle
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from derive.derivation import derive
from derive.errors import ModelError
from derive.models import NAMES, load
from derive.models.tractor_trailer import MODEL

ROOT = Path(__file__).resolve().parents[2]

#: name -> (source of the keyword arguments of dataclasses.replace, expected message part)
TRAPS = {
    "body_symbol": ("bodies=(dataclasses.replace(tractor, mass=tractor.mass + a), trailer)",
                    r"body 'tractor' mass: uses undeclared symbol\(s\) a; declare it in params"),
    "position_symbol": ("bodies=(tractor, dataclasses.replace(trailer, position=(x0 + a, "
                        "trailer.position[1])))",
                        r"body 'trailer' position: uses undeclared symbol\(s\) a"),
    "constraint_symbol": ("constraints=(c0, c1 + a * xd)",
                          r"constraint 1: uses undeclared symbol\(s\) a"),
    "rate_symbol": ("actuated_rates=(xd + a * yd, MODEL.actuated_rates[1])",
                    r"actuated rate 0: uses undeclared symbol\(s\) a"),
    "output_symbol": ("outputs=(OutputFamily('f', 'x', (Output('y1', x0 + a, 'x'), "
                      "Output('y2', th0, 'x'))),)",
                      r"output f.y1: uses undeclared symbol\(s\) a"),
    "non_real": ("constraints=(c0, c1.subs(d1, sp.Symbol('d1')))",
                 r"constraint 1: symbol d1 is not the declared one .*real=True"),
    "default_bound": ("params=(Param('m0', -1.0, 'kg', 'mass'), *MODEL.params[1:])",
                      r"parameter m0: default -1.0 is not positive"),
    # a speed output (relative degree 1): fewer outputs of q alone would be a redundant task
    "phi_not_square": ("outputs=(OutputFamily('f', 'x', (Output('y1', v, 'x'),)),)",
                       r"output family f: 1 outputs for 2 inputs: Phi is not square"),
    "phi_singular": ("outputs=(OutputFamily('f', 'x', (Output('y1', th1, 'x'), "
                     "Output('y2', v, 'x'))),)",
                     r"output family f: Phi is singular at every state \(rank 1 < 2\)"),
    "null_space_pole": ("null_space=MODEL.null_space.applyfunc(lambda e: e / sp.cos(th0))",
                        r"null space S: .* has a pole where cos\(theta0\) = 0"),
    "duplicate_name": ("params=(*MODEL.params, Param('x0', 1.0, 'm', 'clash'))",
                       r"parameter 'x0': the name is also a coordinate"),
    "rank_deficient_A": ("constraints=(c0, 2 * c0)",
                         r"constraints: rank deficient: 2 constraints but A\(q\) has rank 1"),
    "reserved_name": ("speeds=(Var('sqrt', 'm/s', 'x'), MODEL.speeds[1])",
                      r"speed 'sqrt': the name is a Python/C keyword or a function"),
    "underscore_name": ("speeds=(Var('_v', 'm/s', 'x'), MODEL.speeds[1])",
                        r"speed '_v': not a valid name"),
}


HEADER = """\
import dataclasses
import sympy as sp
from derive.models.tractor_trailer import MODEL, d1, th0, th1, v, x0, xd, yd
from derive.spec import Body, Output, OutputFamily, Param, Var
a = sp.Symbol("a", real=True)
tractor, trailer = MODEL.bodies
c0, c1 = MODEL.constraints
"""


def bad_model(name: str):
    """The bad model as its model file would build it (HEADER, then the change)."""
    namespace: dict = {}
    exec(HEADER, namespace)  # noqa: S102
    return eval(f"dataclasses.replace(MODEL, name={name!r}, {TRAPS[name][0]})",  # noqa: S307
                namespace)


@pytest.mark.parametrize("name", sorted(TRAPS))
def test_trap_is_a_model_error(name):
    with pytest.raises(ModelError, match=f"model '{name}': " + TRAPS[name][1]):
        derive(bad_model(name))


def test_model_error_pickles_with_its_message():
    err = ModelError("m", "parameter p", "default -1 is not positive")
    back = pickle.loads(pickle.dumps(err))
    assert (type(back), str(back), back.quantity) == (ModelError, str(err), "parameter p")


def _write(folder: Path, name: str, body: str) -> None:
    (folder / f"{name}.py").write_text(textwrap.dedent(body))




@pytest.fixture(scope="module")
def bad_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("models")
    for name, (change, _) in TRAPS.items():
        _write(folder, name, HEADER + f"MODEL = dataclasses.replace(MODEL, name={name!r}, "
               f"{change})\n")
    _write(folder, "misnamed", HEADER + "MODEL = dataclasses.replace(MODEL, name='other')\n")
    _write(folder, "broken", "import sympy as sp\nMODEL = sp.Symbol('x') + undefined_name\n")
    _write(folder, "good", HEADER + "MODEL = dataclasses.replace(MODEL, name='good')\n")
    return folder


def run_cli(folder: Path, out: Path, *names: str) -> subprocess.CompletedProcess:
    args = [sys.executable, "-m", "derive", "--models", str(folder), "--out", str(out)]
    for n in names:
        args += ["--model", n]
    return subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=300)


CLI_CASES = {**{n: m for n, (_, m) in TRAPS.items()},
             "misnamed": r"name: name='other' but the file is misnamed.py",
             "broken": r"broken.py: fails to import: NameError: name .undefined_name."}


@pytest.mark.parametrize("name", sorted(CLI_CASES))
def test_trap_through_the_cli(bad_folder, tmp_path, name):
    """Exit 2, the ModelError's own line (not BrokenProcessPool), no traceback, and the good
    model derived alongside is not written either (all derived before any is written)."""
    res = run_cli(bad_folder, tmp_path, name, "good")
    assert res.returncode == 2, res.stdout + res.stderr
    assert "Traceback" not in res.stderr
    lines = [ln for ln in res.stderr.strip().splitlines()
             if not ln.startswith("derive: ")]  # derive's progress lines aside
    assert len(lines) == 1, res.stderr  # one message
    first = lines[0]
    assert first.startswith(f"error: model '{name}': ")
    import re

    assert re.search(CLI_CASES[name], first), first
    assert not (tmp_path / "good").exists()


def test_unknown_model_lists_the_known_ones(tmp_path):
    res = run_cli(ROOT / "derive" / "models", tmp_path, "nosuch")
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert f"unknown model(s) nosuch; known: {', '.join(NAMES)}" in res.stderr
    assert {"clmm", "ddmm", "rolling_disc", "tractor_trailer", "wmr"} <= set(NAMES)


def test_computed_null_space_has_no_poles():
    """Without null_space= the engine's basis of ker A is pole-free (columns multiplied by
    their denominators) and spans ker A."""
    from derive.mechanics import constraints
    from derive.mechanics.checks import state_poles

    model = dataclasses.replace(MODEL, null_space=None)
    A = constraints.constraint_matrix(model)
    S = constraints.null_space(model, A)
    assert not [e for e in S if state_poles(model, e)], S
    constraints.check_null_space(model, A, S)  # A S = 0, full rank
    assert load("tractor_trailer").null_space is not None


@pytest.mark.parametrize("kind", ["missing", "empty"])
def test_a_models_folder_that_is_missing_or_holds_no_model_is_exit_2(tmp_path, kind):
    folder = tmp_path / "models"
    if kind == "empty":
        folder.mkdir()
    res = run_cli(folder, tmp_path / "out")
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert f"--models {folder}" in res.stderr
    assert not (tmp_path / "out").exists()


def test_a_syntax_error_names_the_file_and_line(tmp_path):
    folder = tmp_path / "models"
    folder.mkdir()
    _write(folder, "syntax", "import sympy as sp\nMODEL = dict((\n")
    res = run_cli(folder, tmp_path / "out")
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert "syntax.py: fails to import: SyntaxError" in res.stderr
    assert "(syntax.py, line 2)" in res.stderr
    assert not (tmp_path / "out").exists()
