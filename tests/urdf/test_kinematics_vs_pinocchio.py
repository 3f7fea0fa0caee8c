"""The imported tree against Pinocchio's, before any dynamics: at 20 random configurations
every body's frame (R, p) equals Pinocchio's joint placement oMi, and its mass, centre of
mass and inertia (fixed links welded by the parallel-axis theorem) equal Pinocchio's body
inertia of that joint, to 1e-12.

Pinocchio parses the same URDF text with urdfdom and merges fixed links itself: nothing of
nhgen's reader is shared.
"""

import numpy as np
import pytest
import sympy as sp

pin = pytest.importorskip("pinocchio")

from urdf_robots import ROBOTS, imported, reference  # noqa: E402


def frames(robot):
    """Lambdified world frames (R, p) and centres of mass of the bodies, by moving joint."""
    q = [v.symbol for v in robot.coordinates]
    out = {}
    for jt in robot.tree.joints:
        W = robot.world[jt.child]
        com = W.p + W.R * robot.tree.bodies[jt.child].com
        out[jt.name] = sp.lambdify(q, (W.R, W.p, com), "numpy")
    return out


@pytest.mark.parametrize("key", sorted(ROBOTS))
def test_body_frames_and_inertias_match_pinocchio(key):
    robot = imported(key)
    pm, mp = reference(key)
    data = pm.createData()
    fk = frames(robot)
    rng = np.random.default_rng(19)
    assert len(fk) == len(mp.index), "one Pinocchio joint per nhgen joint coordinate"
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, len(robot.coordinates))
        pin.forwardKinematics(pm, data, mp.q(q))
        for name, f in fk.items():
            R, p, com = (np.asarray(a, float).reshape(s) for a, s in
                         zip(f(*q), ((3, 3), (3,), (3,)), strict=True))
            jid = pm.getJointId(name)
            oMi = data.oMi[jid]
            np.testing.assert_allclose(R, oMi.rotation, atol=1e-12, err_msg=name)
            np.testing.assert_allclose(p, oMi.translation, atol=1e-12, err_msg=name)
            np.testing.assert_allclose(com, oMi.act(pm.inertias[jid].lever), atol=1e-12)
    for jt in robot.tree.joints:
        body = robot.tree.bodies[jt.child]
        ref = pm.inertias[pm.getJointId(jt.name)]
        assert float(body.mass) == pytest.approx(ref.mass, rel=1e-12)
        np.testing.assert_allclose(np.array(body.com, float).ravel(), ref.lever, atol=1e-12)
        np.testing.assert_allclose(np.array(body.inertia, float), ref.inertia, atol=1e-12)


@pytest.mark.parametrize("key", ["mobile_ur5", "mobile_ur5_locked", "ur5_floor"])
def test_base_body_matches_pinocchio_root(key):
    """The base (root link with every link welded to it: the arm's pedestal, and the locked
    caster) is Pinocchio's root-joint body."""
    robot = imported(key)
    pm, _ = reference(key)
    body = robot.tree.bodies[robot.tree.root]
    ref = pm.inertias[1]
    assert float(body.mass) == pytest.approx(ref.mass, rel=1e-12)
    np.testing.assert_allclose(np.array(body.com, float).ravel(), ref.lever, atol=1e-12)
    np.testing.assert_allclose(np.array(body.inertia, float), ref.inertia, atol=1e-12)
