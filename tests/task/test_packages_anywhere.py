"""A package written with ``python -m derive --out DIR`` runs (issue 29, item 2).

``runtime.package.kernels.load(name, folder=DIR)`` imports it under a private name (never the
repository's ``generated.<name>``); a scenario's top-level ``packages = "DIR"`` makes
``python -m runtime.sim`` take its models from there; both are checked as repository
packages are: a hand edit is one error line naming the folder's file (exit 2), a package
derived from other inputs than this checkout's derive/ warns.
"""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from runtime.config import ScenarioError
from runtime.package import kernels

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = """\
packages = "{folder}"
kind = "path_following"
title = "wmr from a package derived with --out"
[plant]
model = "wmr"
[controller]
speed = 0.2
temporary_path = false
modified_output = false
[initial]
x = 0.0
y = -1.05
heading_deg = 0.0
[path]
type = "circle"
center = [0.0, 0.0]
radius = 1.0
direction = "ccw"
[integrator]
duration = 0.5
"""


def _cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope="module")
def packages(tmp_path_factory) -> Path:
    """``python -m derive --model wmr --out DIR`` (the stored derivation makes it quick)."""
    out = tmp_path_factory.mktemp("elsewhere") / "pkgs"
    proc = _cli("-m", "derive", "--model", "wmr", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert (out / "wmr" / "kernels.py").is_file()
    assert not list((out / "wmr").glob("_ckernels*"))  # never loaded from here: not built
    return out


def test_load_with_folder_imports_that_package_not_the_repositorys(packages):
    K = kernels.load("wmr", folder=packages)
    assert Path(K.__file__).resolve().parent == (packages / "wmr").resolve()
    assert not K.__name__.startswith("generated")
    repo = kernels.load("wmr")
    assert repo.__name__.startswith("generated.wmr")
    q, eta = np.array([0.3, -0.2, 0.4, 0.1]), np.array([0.5, -0.7])
    p = np.array(K.DEFAULTS)
    assert np.array_equal(K.reduced_mass_matrix(q, p), repo.reduced_mass_matrix(q, p))
    assert np.array_equal(K.reduced_bias(q, eta, p), repo.reduced_bias(q, eta, p))
    assert kernels.manifest("wmr", folder=packages)["model"] == "wmr"


def test_a_scenario_naming_the_folder_runs_through_the_cli(packages, tmp_path):
    scen = tmp_path / "from_out.toml"
    scen.write_text(SCENARIO.format(folder=packages))
    proc = _cli("-m", "runtime.sim", str(scen), "--out", str(tmp_path / "run"))
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["completed"]
    assert summary["metrics"]["final_time"] == pytest.approx(0.5)


def test_the_folder_is_relative_to_the_scenario_file(packages, tmp_path):
    scen = packages.parent / "beside.toml"
    scen.write_text(SCENARIO.format(folder="pkgs"))
    proc = _cli("-m", "runtime.sim", str(scen), "--out", str(tmp_path / "run"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr


def test_a_hand_edited_package_in_the_folder_is_refused_naming_its_file(packages, tmp_path):
    """The CLI really loads the folder's kernels: an edit there (not in generated/) stops it."""
    copy = tmp_path / "pkgs"
    subprocess.run(["cp", "-r", str(packages), str(copy)], check=True)
    kp = copy / "wmr" / "kernels.py"
    kp.write_text(kp.read_text().replace("import numpy as np", "import numpy as np  # mine", 1))
    scen = tmp_path / "edited.toml"
    scen.write_text(SCENARIO.format(folder=copy))
    proc = _cli("-m", "runtime.sim", str(scen), "--out", str(tmp_path / "run"))
    assert proc.returncode == 2
    line = proc.stderr.strip().splitlines()[-1]
    assert "wmr/kernels.py: edited by hand" in line and str(copy / "wmr") in line
    assert not (tmp_path / "run").exists()


def test_a_package_from_other_inputs_warns_that_it_is_stale(packages, tmp_path, capsys):
    copy = tmp_path / "pkgs"
    subprocess.run(["cp", "-r", str(packages), str(copy)], check=True)
    kp = copy / "wmr" / "kernels.py"
    text = kp.read_text()
    # the header's inputs hash (not covered by the content hash): derived from other inputs
    kp.write_text(re.sub(r"(inputs:   sha256:)[0-9a-f]{64}", r"\g<1>" + "0" * 64, text,
                         count=1))
    kernels.load("wmr", folder=copy)
    err = capsys.readouterr().err
    assert f"{copy / 'wmr'} was derived from other inputs" in err
    assert f"python -m derive --model wmr --out {copy}" in err  # not `make derive`


def test_a_missing_folder_or_model_is_one_clear_error(packages, tmp_path):
    scen = tmp_path / "nowhere.toml"
    scen.write_text(SCENARIO.format(folder=tmp_path / "nothing"))
    proc = _cli("-m", "runtime.sim", str(scen), "--out", str(tmp_path / "run"))
    assert proc.returncode == 2
    assert "packages = " in proc.stderr and "no such folder" in proc.stderr
    with pytest.raises(ScenarioError, match=r"no package ddmm/ in .*it has: wmr"):
        kernels.load("ddmm", folder=packages)


def test_asked_for_c_it_runs_on_numpy_saying_how_to_have_c(packages, capsys, monkeypatch):
    from runtime.package import cbackend

    monkeypatch.setattr(cbackend, "_NOTICED", set())
    K = kernels.load("wmr", backend="c", folder=packages)
    assert Path(K.__file__).resolve().parent == (packages / "wmr").resolve()
    err = capsys.readouterr().err
    assert "is outside generated/" in err and "make derive MODELS=" in err
    assert "runtime.package.cbuild" not in err  # a build there would not be loaded either
