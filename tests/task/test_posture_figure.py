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

import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")
yourdfpy = pytest.importorskip("yourdfpy")

from runtime import kernels, layout, posture, sim  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def _urdf(model: str) -> str:
    """The URDF text the model was imported from (its model file's, assembled for mobile_ur5)."""
    if model == "mobile_ur5":
        from derive.models.mobile_ur5 import URDF

        return URDF
    from derive.urdf import packaged

    return packaged("ur_description/urdf/ur5_robot.urdf").read_text()


CASES = {"ur5": (False, 0.0, ()), "mobile_ur5": (True, 0.1, ("caster_swivel_joint",
                                                              "caster_wheel_joint"))}


@pytest.mark.parametrize("model", sorted(CASES))
def test_every_link_segment_ends_at_the_forward_kinematics(model):
    floor, height, dropped = CASES[model]
    text = _urdf(model)
    K = kernels.load(model)
    p = np.array(K.DEFAULTS)
    names = layout.state(K).q_names
    pm = pin.buildModelFromXML(text, pin.JointModelPlanar()) if floor else \
        pin.buildModelFromXML(text)
    if floor:  # the base frame at the height its wheels (radius 0.1 m, on the axle) set
        pm.jointPlacements[1] = pin.SE3(np.eye(3), np.array([0.0, 0.0, height]))
    data = pm.createData()
    robot = yourdfpy.URDF.load(io.BytesIO(text.encode()), load_meshes=False,
                               build_scene_graph=False)
    joints = {j.name: j for j in robot.robot.joints if j.name not in dropped
              and not any(j.parent == robot.joint_map[d].child for d in dropped)}
    blocks = layout.blocks(K, "posture_links")
    assert sorted(blocks) == sorted(n.replace("-", "_") for n in joints)  # one per joint
    rng = np.random.default_rng(29)
    for _ in range(8):
        q = rng.uniform(-math.pi, math.pi, len(names))
        qp = pin.neutral(pm)
        if floor:
            qp[:4] = [q[0], q[1], math.cos(q[2]), math.sin(q[2])]
        for jid in range(2 if floor else 1, pm.njoints):
            jn = pm.joints[jid]
            name = pm.names[jid].removesuffix("_joint")
            if name not in names:
                continue
            v = q[names.index(name)]
            if jn.nq == 2:
                qp[jn.idx_q:jn.idx_q + 2] = [math.cos(v), math.sin(v)]
            else:
                qp[jn.idx_q] = v
        pin.framesForwardKinematics(pm, data, qp)

        def at(link: str) -> np.ndarray:
            return data.oMf[pm.getFrameId(link)].translation

        flat = K.posture_links(q, p)
        for jname, j in joints.items():
            seg = blocks[jname.replace("-", "_")].take(flat)
            assert np.abs(seg[0] - at(j.parent)).max() < 1e-10, (jname, "start")
            assert np.abs(seg[1] - at(j.child)).max() < 1e-10, (jname, "end")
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
