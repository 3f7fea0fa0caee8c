"""Issue 29's acceptance on TIAGo itself: tiago_no_hand.urdf, unedited, with a task declared
by link names (tests/fixtures/tiago/tiago.py: tool point arm_tool_link, base point
base_imu_link, head locked): x = [x_B, y_B, x_T, y_T, z_T], 5 outputs for 10 speeds, a
redundant task. Derived into a folder of the test's own with

    python -m derive --models tests/fixtures/tiago --out OUT

and run through ``python -m runtime.sim`` on the fixture scenarios, whose ``packages =
"pkgs"`` names OUT beside them. Slow (a fresh derivation and emission, ~2 min of CPU, and
three runs).

The checks read the recorded states, not the controller's numbers: the tool and base point
from Pinocchio's forward kinematics of the same unedited file (tests/task/pin_fk.py), J by
central differences of those points along q' = S(q) eta with S written by hand from the
file's wheels (radius r = 0.0985 m, track b = 2 x 0.2022 m, both spin axes +y):

    x' = (r/2)(wr' + wl') cos yaw,  y' = (r/2)(wr' + wl') sin yaw,  yaw' = (r/b)(wr' - wl').
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import pin_fk  # noqa: E402
from pin_fk import Kinematics  # noqa: E402
from test_posture_figure import assert_links_at_forward_kinematics  # noqa: E402

from runtime.config import load_scenario  # noqa: E402
from runtime.crack_sealing.curves import WavyCrack  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests" / "fixtures" / "tiago"
R, B = 0.0985, 2 * 0.2022
TOOL, BASE = "arm_tool_link", "base_imu_link"
NAMES = ("x", "y", "yaw", "wheel_right", "wheel_left", "torso_lift",
         *(f"arm_{k}" for k in range(1, 8)))
#: the figures of each run kind (runtime/task_tracking/figures.py, runtime/crack_sealing/)
FIGURES = {"tip_line": ("tip_path.png", "angles.png", "errors.png", "posture.png",
                        "sigma_J.png"),
           "crack_sealing": ("paths.png", "torques.png", "errors.png", "posture.png",
                             "sigma_J.png")}

pytestmark = pytest.mark.slow


def _cli(*args: str, cwd: Path = ROOT) -> tuple[subprocess.CompletedProcess, float]:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=3600)
    return proc, time.perf_counter() - start


def _columns(out: Path) -> dict[str, np.ndarray]:
    with (out / "trajectory.csv").open() as fh:
        rows = list(csv.reader(fh))
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """The fixture scenarios beside pkgs/, the package the CLI derived from tiago.py."""
    here = tmp_path_factory.mktemp("tiago")
    for scen in FIXTURE.glob("*.toml"):
        shutil.copy(scen, here / scen.name)
    proc, took = _cli("-m", "derive", "--models", str(FIXTURE), "--out", str(here / "pkgs"))
    assert proc.returncode == 0, proc.stderr
    print(f"\npython -m derive --models {FIXTURE} --out pkgs: {took:.1f} s")
    assert (here / "pkgs" / "tiago" / "kernels.py").is_file()
    return here


def run(folder: Path, scenario: str) -> tuple[int, dict, dict[str, np.ndarray], Path]:
    out = folder / "out" / scenario
    proc, took = _cli("-m", "runtime.sim", str(folder / f"{scenario}.toml"), "--out", str(out))
    print(f"\npython -m runtime.sim {scenario}.toml: exit {proc.returncode}, {took:.1f} s")
    assert proc.returncode in (0, 1), proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    return proc.returncode, summary, _columns(out), out


@pytest.fixture(scope="module")
def tip_line(folder):
    return (load_scenario(folder / "tip_line.toml"), *run(folder, "tip_line"))


@pytest.fixture(scope="module")
def K(folder):
    from runtime.package import kernels

    return kernels.load("tiago", folder=folder / "pkgs")


@pytest.fixture(scope="module")
def fk():
    return Kinematics("tiago", NAMES)


def task_by_hand(fk, q: np.ndarray) -> np.ndarray:
    at = fk(q, [BASE, TOOL])
    return np.r_[at[BASE][:2], at[TOOL]]


def S_by_hand(q: np.ndarray) -> np.ndarray:
    """q' = S eta: the base from the wheel rates [wr', wl'], every joint its own rate."""
    S = np.zeros((13, 10))
    c, s = math.cos(q[2]), math.sin(q[2])
    S[0, :2] = R / 2 * c
    S[1, :2] = R / 2 * s
    S[2, :2] = [R / B, -R / B]
    S[3:, :] = np.eye(10)
    return S


def J_by_hand(fk, q: np.ndarray) -> np.ndarray:
    return pin_fk.J_by_hand(lambda x: task_by_hand(fk, x), S_by_hand, q)


def posture_gradient(fk, q: np.ndarray, target: dict[int, float]) -> float:
    return pin_fk.posture_gradient(lambda x: task_by_hand(fk, x), S_by_hand, q, target)


def test_every_file_of_the_package_names_the_model_file_and_its_command(folder):
    pkg = folder / "pkgs" / "tiago"
    for name in ("kernels.py", "kernels.c", "kernels.h", "equations.tex"):
        head = (pkg / name).read_text().splitlines()[:3]
        assert any(f"model:    {FIXTURE / 'tiago.py'}" in line for line in head), (name, head)
        assert any(f"python -m derive --models {FIXTURE} --model tiago --out {folder / 'pkgs'}"
                   in line for line in head), (name, head)


def test_the_packages_task_is_the_urdf_forward_kinematics_and_J(K, fk):
    from runtime.package import layout

    assert layout.state(K).q_names == NAMES
    assert len(layout.state(K).eta_names) == 10
    p = np.array(K.DEFAULTS)
    rng = np.random.default_rng(2904)
    for _ in range(5):
        q = rng.uniform(-math.pi, math.pi, 13)
        eta = rng.standard_normal(10)
        assert np.abs(K.task_output(q, eta, p)[:5] - task_by_hand(fk, q)).max() < 1e-10
        J = K.task_decoupling(q, eta, p)
        assert J.shape == (5, 10)
        assert np.abs(J - J_by_hand(fk, q)).max() < 1e-8
    assert not hasattr(K, "task_det_decoupling")  # a wide J has no determinant


def test_the_tool_follows_its_line_to_1e_6_in_steady_state(tip_line, fk):
    doc, code, summary, cols, _ = tip_line
    assert code == 0 and summary["completed"] and not summary["events"]
    assert summary["metrics"]["redundant"]
    q = np.column_stack([cols[n] for n in NAMES])
    tool = np.array([fk(qi, [TOOL])[TOOL] for qi in q])
    recorded = np.column_stack([cols[f"{a}_{TOOL}"] for a in "xyz"])
    assert np.abs(tool - recorded).max() < 1e-8  # csv: 10 digits
    start = np.array([cols[f"{a}_{TOOL}_d"][0] for a in "xyz"])
    end = np.array([doc["task"]["end"][f"{a}_{TOOL}"] for a in "xyz"])
    d = (end - start) / np.linalg.norm(end - start)
    rel = tool - start
    dist = np.linalg.norm(rel - np.outer(rel @ d, d), axis=1)  # off the straight line
    err = np.linalg.norm(tool - np.column_stack([cols[f"{a}_{TOOL}_d"] for a in "xyz"]), axis=1)
    assert err[0] > 5e-3  # the plant starts 1 deg off
    steady = cols["t"] >= 3.0  # e'' + 20 e' + 100 e = 0 from 1 cm: e^-30 ~ 1e-13 of it
    assert err[steady].max() < 1e-6 and dist[steady].max() < 1e-6
    base = np.array([fk(qi, [BASE])[BASE][:2] for qi in q])
    assert np.abs(base[-1] - [doc["task"]["end"][f"{a}_{BASE}"] for a in "xy"]).max() < 1e-6


def test_the_null_space_posture_error_decays(tip_line, fk):
    doc, _, _, cols, _ = tip_line
    target = {NAMES.index(k.removesuffix("_deg")): math.radians(v) if k.endswith("_deg") else v
              for k, v in doc["redundancy"]["posture"].items()}
    q = np.column_stack([cols[n] for n in NAMES])
    t = cols["t"]
    g = {tk: posture_gradient(fk, q[np.argmin(abs(t - tk))], target)
         for tk in (0.0, 4.0, 4.5, 5.0, 5.5, 6.0)}
    assert g[0.0] > 1e-3  # the start posture is not the posture task's optimum
    late = [g[tk] for tk in (4.0, 4.5, 5.0, 5.5, 6.0)]
    assert all(b < a for a, b in zip(late, late[1:], strict=False))  # decays at rest
    assert late[-1] < 1e-2 * late[0] and late[-1] < 1e-4


def test_a_line_out_of_reach_stops_with_the_singular_value_event(folder, fk):
    code, summary, cols, _ = run(folder, "out_of_reach")
    assert code == 1 and not summary["completed"]
    (ev,) = summary["events"]
    assert ev["type"] == "singular_J" and list(ev["state"]) == list(NAMES)
    for n in NAMES:
        assert f"{n} = " in ev["message"]
    q = np.array([ev["state"][n] for n in NAMES])
    sig = np.linalg.svd(J_by_hand(fk, q), compute_uv=False)[-1]
    assert sig == pytest.approx(ev["sigma_min_bound"], rel=1e-3)  # stopped at its bound
    reach, longest = shoulder_to_wrist(fk, q)
    assert reach > (1 - 1e-3) * longest  # the elbow stretched: the reach at its largest
    start = np.array([cols[n][0] for n in NAMES])
    assert shoulder_to_wrist(fk, start)[0] < 0.95 * longest  # which it was not at first
    assert ev["time"] < 4.0  # before the line's end


def shoulder_to_wrist(fk, q: np.ndarray) -> tuple[float, float]:
    """The distance from the shoulder (arm_2_link's origin) to the wrist centre (arm_6_link's)
    at q, and its largest over the elbow's range (arm_4 from -0.39 to 2.36 rad, the file's
    limits): the elbow singularity of the arm is where the two meet."""
    def reach(qq):
        at = fk(qq, ["arm_2_link", "arm_6_link"])
        return float(np.linalg.norm(at["arm_6_link"] - at["arm_2_link"]))

    elbow = NAMES.index("arm_4")
    scan = [reach(np.r_[q[:elbow], a, q[elbow + 1:]]) for a in np.linspace(-0.39, 2.36, 551)]
    return reach(q), max(scan)


def test_crack_sealing_runs_with_figures(folder):
    doc = load_scenario(folder / "crack_sealing.toml")
    code, summary, cols, out = run(folder, "crack_sealing")
    assert code == 0 and summary["completed"] and summary["metrics"]["redundant"]
    tip = np.column_stack([cols[n] for n in doc["task"]["tip"]])
    base = np.column_stack([cols[n] for n in doc["task"]["base"]])
    assert np.abs(tip[-1] - doc["task"]["end_tip"]).max() < 1e-6
    assert np.abs(base[-1] - doc["task"]["end_base"]).max() < 1e-6
    assert abs(cols["z_arm_tool_link"][-1] - doc["task"]["hold"]["z_arm_tool_link"]) < 1e-6
    # the tool's ground point on the crack (the wavy curve from its start to end_tip)
    crack = WavyCrack(tuple(cols[f"{n}_d"][0] for n in doc["task"]["tip"]),
                      tuple(doc["task"]["end_tip"]), doc["crack"]["amplitude"],
                      doc["crack"]["waves"]).sample(4000)
    late = cols["t"] >= 2.0
    gap = np.min(np.linalg.norm(tip[late][:, None, :] - crack[None], axis=2), axis=1)
    assert gap.max() < 1e-3
    for fig in FIGURES["crack_sealing"]:
        assert (out / fig).stat().st_size > 5_000, fig


def test_the_posture_figure_shows_every_link(K, tip_line):
    """Every kept joint of the unedited file (the casters, sensors, the locked head and
    its camera frames among them) is a segment between the links' origins as Pinocchio
    places them; the tip_line run drew them (posture.png)."""
    assert_links_at_forward_kinematics(K, "tiago")
    *_, out = tip_line
    for fig in FIGURES["tip_line"]:
        assert (out / fig).stat().st_size > 5_000, fig
