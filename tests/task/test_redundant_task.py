"""A redundant task on an imported mobile manipulator (issue 29, item 4): mobile_ur5, its
task x = [x_B, y_B, x_T, y_T, z_T] declared by link names, 5 outputs for 8 speeds.

The checks read the recorded states, not the controller's numbers: the tool and base point
are recomputed from q by Pinocchio's forward kinematics of the same URDF (tests/task/
pin_fk.py), J by central differences of those points along q' = S(q) eta with S written by
hand from the wheel geometry (r = 0.1 m, track 0.46 m):

    x' = (r/2)(wl' + wr') cos yaw,  y' = (r/2)(wl' + wr') sin yaw,  yaw' = (r/b)(wr' - wl').

- tip_line: the tool follows its line, to 1e-6 in steady state; the posture task's gradient
  left in the null space of J, Z^T S_P^T (q_P^d - q_P) (Z an orthonormal basis of null J),
  decays to zero (W = I there);
- a line out of reach stops with the singular_J event, the posture named by coordinate,
  where J's smallest singular value (by differences) is at its bound and the elbow stretched;
- crack sealing (paper 001's curves) on mobile_ur5 (redundant) and spatial_mm (square).
"""

from __future__ import annotations

import copy
import csv
import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pinocchio")

import pin_fk  # noqa: E402
from pin_fk import Kinematics  # noqa: E402

from runtime import sim
from runtime.config import ScenarioError, load_scenario  # noqa: E402
from runtime.crack_sealing.curves import WavyCrack  # noqa: E402
from runtime.experiments import task_line_control  # noqa: E402
from runtime.package import kernels, layout  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCEN = ROOT / "scenarios"
R, B = 0.1, 0.46
TOOL, BASE = "tool0", "arm_mount"


def _columns(out: Path) -> dict[str, np.ndarray]:
    with (out / "trajectory.csv").open() as fh:
        rows = list(csv.reader(fh))
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


@pytest.fixture(scope="module")
def robot():
    K = kernels.load("mobile_ur5")
    names = layout.state(K).q_names
    return K, names, Kinematics("mobile_ur5", names)


def task_by_hand(fk, q: np.ndarray) -> np.ndarray:
    at = fk(q, [BASE, TOOL])
    return np.r_[at[BASE][:2], at[TOOL]]


def S_by_hand(q: np.ndarray) -> np.ndarray:
    """q' = S eta: the base from the wheel rates, every joint its own rate."""
    S = np.zeros((11, 8))
    c, s = math.cos(q[2]), math.sin(q[2])
    S[0, :2] = R / 2 * c
    S[1, :2] = R / 2 * s
    S[2, :2] = [-R / B, R / B]
    S[3:, :] = np.eye(8)
    return S


def J_by_hand(fk, q: np.ndarray) -> np.ndarray:
    return pin_fk.J_by_hand(lambda x: task_by_hand(fk, x), S_by_hand, q)


def posture_gradient(fk, q: np.ndarray, target: dict[int, float]) -> float:
    return pin_fk.posture_gradient(lambda x: task_by_hand(fk, x), S_by_hand, q, target)


@pytest.fixture(scope="module")
def tip_line(tmp_path_factory):
    out = tmp_path_factory.mktemp("redundant") / "tip_line"
    summary = sim.run_scenario(SCEN / "urdf" / "mobile_ur5_tip_line.toml", out_dir=out,
                               backend="numpy")
    return load_scenario(SCEN / "urdf" / "mobile_ur5_tip_line.toml"), summary, _columns(out)


def test_the_kernels_task_is_the_urdf_forward_kinematics_and_J(robot):
    K, names, fk = robot
    p = np.array(K.DEFAULTS)
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = rng.uniform(-math.pi, math.pi, 11)
        eta = rng.standard_normal(8)
        x = K.task_output(q, eta, p)
        assert np.abs(x[:5] - task_by_hand(fk, q)).max() < 1e-10
        J = K.task_decoupling(q, eta, p)
        assert J.shape == (5, 8)
        assert np.abs(J - J_by_hand(fk, q)).max() < 1e-8
    assert not hasattr(K, "task_det_decoupling")  # a wide J has no determinant


def test_the_tool_follows_its_line_to_1e_6_in_steady_state(tip_line, robot):
    doc, summary, cols = tip_line
    _, names, fk = robot
    assert summary["completed"] and not summary["events"] and summary["metrics"]["redundant"]
    q = np.column_stack([cols[n] for n in names])
    tool = np.array([fk(qi, [TOOL])[TOOL] for qi in q])
    recorded = np.column_stack([cols[f"{a}_{TOOL}"] for a in "xyz"])
    assert np.abs(tool - recorded).max() < 1e-8  # csv: 10 digits
    start = np.array([cols[f"{a}_{TOOL}_d"][0] for a in "xyz"])
    end = np.array([doc["task"]["end"][f"{a}_{TOOL}"] for a in "xyz"])
    d = (end - start) / np.linalg.norm(end - start)
    rel = tool - start
    dist = np.linalg.norm(rel - np.outer(rel @ d, d), axis=1)
    err = np.linalg.norm(tool - np.column_stack([cols[f"{a}_{TOOL}_d"] for a in "xyz"]), axis=1)
    assert err[0] > 5e-3  # the plant starts 1 deg off
    steady = cols["t"] >= 3.0  # e'' + 20 e' + 100 e = 0 from 1 cm: e^-30 ~ 1e-13 of it
    assert err[steady].max() < 1e-6 and dist[steady].max() < 1e-6
    base = np.array([fk(qi, [BASE])[BASE][:2] for qi in q])
    assert np.abs(base[-1] - [doc["task"]["end"][f"{a}_{BASE}"] for a in "xy"]).max() < 1e-6


def test_the_null_space_posture_error_decays(tip_line, robot):
    doc, summary, cols = tip_line
    _, names, fk = robot
    target = {names.index(k.removesuffix("_deg")): math.radians(v) if k.endswith("_deg") else v
              for k, v in doc["redundancy"]["posture"].items()}
    q = np.column_stack([cols[n] for n in names])
    t = cols["t"]
    g = {tk: posture_gradient(fk, q[np.argmin(abs(t - tk))], target)
         for tk in (0.0, 4.0, 4.5, 5.0, 5.5, 6.0)}
    assert g[0.0] > 1e-3  # the start posture is not the posture task's optimum
    late = [g[tk] for tk in (4.0, 4.5, 5.0, 5.5, 6.0)]
    assert all(b < a for a, b in zip(late, late[1:], strict=False))  # decays at rest
    assert late[-1] < 1e-2 * late[0] and late[-1] < 1e-4


def test_a_line_out_of_reach_stops_with_the_singular_value_event(tmp_path, robot):
    _, names, fk = robot
    summary = sim.run_scenario(SCEN / "urdf" / "mobile_ur5_out_of_reach.toml",
                               out_dir=tmp_path / "far", backend="numpy")
    assert not summary["completed"]
    (ev,) = summary["events"]
    assert ev["type"] == "singular_J" and list(ev["state"]) == list(names)
    for n in names:
        assert f"{n} = " in ev["message"]
    q = np.array([ev["state"][n] for n in names])
    sig = np.linalg.svd(J_by_hand(fk, q), compute_uv=False)[-1]
    assert sig == pytest.approx(ev["sigma_min_bound"], rel=1e-3)  # stopped at its bound
    assert abs(math.sin(q[names.index("elbow")])) < 0.05  # the arm stretched
    assert ev["time"] < 4.0  # before the line's end


@pytest.mark.parametrize("scenario, redundant", [("urdf/mobile_ur5_crack_sealing", True),
                                                 ("spatial/crack_sealing", False)])
def test_crack_sealing_runs_square_or_redundant(tmp_path, scenario, redundant):
    out = tmp_path / "run"
    summary = sim.run_scenario(SCEN / f"{scenario}.toml", out_dir=out, backend="numpy")
    doc = load_scenario(SCEN / f"{scenario}.toml")
    assert summary["completed"] and summary["metrics"]["redundant"] is redundant
    cols = _columns(out)
    tip = np.column_stack([cols[n] for n in doc["task"]["tip"]])
    base = np.column_stack([cols[n] for n in doc["task"]["base"]])
    assert np.abs(tip[-1] - doc["task"]["end_tip"]).max() < 1e-6
    assert np.abs(base[-1] - doc["task"]["end_base"]).max() < 1e-6
    # the tool's ground point on the crack (the wavy curve from its start to end_tip)
    crack = WavyCrack(tuple(cols[f"{n}_d"][0] for n in doc["task"]["tip"]),
                      tuple(doc["task"]["end_tip"]), doc["crack"]["amplitude"],
                      doc["crack"]["waves"]).sample(4000)
    late = cols["t"] >= 2.0
    gap = np.min(np.linalg.norm(tip[late][:, None, :] - crack[None], axis=2), axis=1)
    assert gap.max() < 1e-3
    for fig in ("paths.png", "torques.png", "errors.png", "posture.png",
                "sigma_J.png" if redundant else "det_J.png"):
        assert (out / fig).stat().st_size > 5_000, fig


def _doc(name: str) -> dict:
    return copy.deepcopy(load_scenario(SCEN / f"{name}.toml"))


def test_a_redundant_task_without_a_redundancy_table_is_one_clear_error(tmp_path):
    doc = _doc("urdf/mobile_ur5_tip_line")
    del doc["redundancy"]
    with pytest.raises(ScenarioError, match=r"is redundant \(5 outputs for 8 speeds\).*"
                                            r"\[redundancy\]"):
        task_line_control.build(doc, "numpy")


def test_a_square_task_with_a_redundancy_table_is_refused(tmp_path):
    doc = _doc("spatial/tip_line")
    doc["redundancy"] = {"posture": {"th1": 0.0}, "kp": 1.0, "kv": 1.0}
    with pytest.raises(ScenarioError, match="is square .* no redundancy to resolve"):
        task_line_control.build(doc, "numpy")


def test_a_posture_key_that_is_no_coordinate_names_the_key(tmp_path):
    doc = _doc("urdf/mobile_ur5_tip_line")
    doc["redundancy"]["posture"]["knee_deg"] = 3.0
    with pytest.raises(ScenarioError, match=r"redundancy\.posture\.knee_deg: not a coordinate"):
        task_line_control.build(doc, "numpy")


@pytest.mark.parametrize("edit, match", [
    (lambda d: d["task"].update(base=["x_arm_mount", "x_hand"]),
     r"task\.base: 'x_hand' is not an output of the task family \(its outputs: x_arm_mount"),
    (lambda d: d["task"].update(tip=["x_tool0", "x_arm_mount"]),
     r"task\.tip: 'x_arm_mount' is named twice"),
    (lambda d: d["task"].update(hold={}), r"task\.hold\.z_tool0: missing required key"),
    (lambda d: d["task"].update(end_base=[0.15, 0.0]), r"task\.end_base = \[0\.15, 0\.0\]: a "
                                                       r"path y = f\(x\) needs a final x"),
])
def test_crack_sealing_bad_input_is_one_clear_error(edit, match):
    from runtime.experiments import crack_sealing_task

    doc = _doc("urdf/mobile_ur5_crack_sealing")
    edit(doc)
    with pytest.raises(ScenarioError, match=match):
        crack_sealing_task.build(doc, "numpy")


def test_the_cli_exits_1_at_the_singular_posture_and_2_on_bad_input(tmp_path):
    assert sim.main([str(SCEN / "urdf" / "mobile_ur5_out_of_reach.toml"), "--out",
                     str(tmp_path / "far"), "--quiet"]) == 1
    bad = tmp_path / "bad.toml"
    bad.write_text((SCEN / "urdf" / "mobile_ur5_tip_line.toml").read_text()
                   .replace("[redundancy]", "[redundancy]\nposture_gain = 3.0"))
    assert sim.main([str(bad), "--out", str(tmp_path / "bad"), "--quiet"]) == 2
    assert not (tmp_path / "bad").exists()
