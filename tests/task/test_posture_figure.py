"""The posture figure draws every link of an imported robot where its forward kinematics
puts it (issue 29, item 5).

The generated kernel ``posture_links`` gives one segment per joint of the URDF (parent link
origin -> child link origin); here each drawn segment's end points are compared with
Pinocchio's frame placements (``framesForwardKinematics`` on the same URDF text, its own
parser), at random postures: every kept link of the file but the root is the end of
exactly one segment, to 1e-10 m (rounding of 3 m lengths). The base's wheels are circles
of the file's radius about the wheel origins, and posture.png is written by a tip_line run.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")
yourdfpy = pytest.importorskip("yourdfpy")

from pin_fk import CASES, Kinematics, parsed  # noqa: E402

from runtime import posture, sim  # noqa: E402
from runtime.package import kernels, layout  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("model", sorted(CASES))
def test_every_link_segment_ends_at_the_forward_kinematics(model):
    assert_links_at_forward_kinematics(kernels.load(model), model, dropped=CASES[model][2])


def assert_links_at_forward_kinematics(K, model: str, dropped=(), postures: int = 8):
    """One segment per kept joint of the URDF, each from its parent link's origin to its
    child link's as Pinocchio places them, at random postures; every kept link but the root
    is the end of one (also tests/task/test_tiago_task.py)."""
    p = np.array(K.DEFAULTS)
    names = layout.state(K).q_names
    fk = Kinematics(model, names)
    robot = parsed(model)
    joints = {j.name: j for j in robot.robot.joints if j.name not in dropped
              and not any(j.parent == robot.joint_map[d].child for d in dropped)}
    blocks = layout.blocks(K, "posture_links")
    assert sorted(blocks) == sorted(n.replace("-", "_") for n in joints)  # one per joint
    rng = np.random.default_rng(29)
    for _ in range(postures):
        q = rng.uniform(-math.pi, math.pi, len(names))
        at = fk(q)
        flat = K.posture_links(q, p)
        for jname, j in joints.items():
            seg = blocks[jname.replace("-", "_")].take(flat)
            assert np.abs(seg[0] - at[j.parent]).max() < 1e-10, (jname, "start")
            assert np.abs(seg[1] - at[j.child]).max() < 1e-10, (jname, "end")
        ends = {j.child for j in joints.values()}
        kept = {ln.name for ln in robot.robot.links} - {robot.joint_map[d].child
                                                         for d in dropped}
        root = {ln.name for ln in robot.robot.links} - {j.child for j in robot.robot.joints}
        assert len(root) == 1 and ends == kept - root  # every link but the root is drawn


def test_the_wheels_are_circles_of_their_radius_about_the_wheel_origins():
    K = kernels.load("mobile_ur5")
    p = np.array(K.DEFAULTS)
    q = np.array([0.4, -0.3, 0.7, 1.0, 2.0, 0.1, -1.0, 1.5, -2.0, -1.5, 0.3])
    base, links = layout.blocks(K, "posture_base"), layout.blocks(K, "posture_links")
    flat, segs = K.posture_base(q, p), K.posture_links(q, p)
    for side in ("left", "right"):
        circle = base[f"wheel_{side}_wheel_joint"].take(flat)
        centre = links[f"{side}_wheel_joint"].take(segs)[1]
        assert np.allclose(np.linalg.norm(circle - centre, axis=1), 0.1, atol=1e-12)
        axis = np.array([-math.sin(q[2]), math.cos(q[2]), 0.0])  # the axle, +y of the chassis
        assert np.abs((circle - centre) @ axis).max() < 1e-12  # in the wheel's plane
    outline = base["base_outline"].take(flat)
    assert np.allclose(outline[0], outline[-1])  # closed


def test_a_tip_line_run_writes_the_posture_figure(tmp_path):
    out = tmp_path / "run"
    scen = tmp_path / "short.toml"
    text = (ROOT / "scenarios" / "urdf" / "mobile_ur5_tip_line.toml").read_text()
    scen.write_text(text.replace("duration = 6.0", "duration = 0.3"))
    summary = sim.run_scenario(scen, out_dir=out, backend="numpy", animate=True)
    assert summary["completed"]
    assert (out / "posture.png").stat().st_size > 10_000
    assert (out / "posture.gif").stat().st_size > 10_000
    assert posture.available(kernels.load("mobile_ur5"))
    assert json.loads((out / "summary.json").read_text())["metrics"]["redundant"]
