"""TIAGo (PAL Robotics) as example-robot-data ships it: tiago_no_hand.urdf, unedited, on its
differential-drive base (wheel_left_joint, wheel_right_joint), every other joint free (the
torso lift, the head's two joints, the arm's seven): 15 coordinates, 12 speeds.

The file's two antenna tensors are indefinite (principal moments -3.5e-8, 3.5e-8, 9.1e-8
kg m^2): the smallest is within 1e-6 of the file's largest principal moment (0.551 kg m^2,
the base), so the import warns, one line per link, and uses the nearest positive
semi-definite tensor (runtime/physical.py); the three wrist links are point masses (0.1 kg,
zero tensor). Pinocchio reads the same unedited file with its own parser, as its planar
root joint at the height the wheels put the base frame; projected through nhgen's S
(pin_reference.py, S_pin = T S):

    M' = S_pin^T M_pin S_pin,  V' = S_pin^T (M_pin S_pin' eta + b_pin),  G' = S_pin^T g_pin,

at 20 random states, to 1e-9 relative. The derived quantities are evaluated from the
derivation's named definitions (derive/mechanics/tree/named.py, numeric), not from emitted
kernels: the import and derivation take ~3 s of CPU, an emission ~40 s more.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from pin_reference import close  # noqa: E402
from urdf_text import (  # noqa: E402
    ANTENNAS,
    assert_antenna_warnings,
    file_scale,
    file_tensor,
    with_warnings,
)

from derive.urdf import packaged, urdf_robot  # noqa: E402
from runtime import physical  # noqa: E402

TIAGO = "tiago_description/robots/tiago_no_hand.urdf"
WHEELS = ("wheel_left_joint", "wheel_right_joint")
POINT_MASSES = ("arm_tool_link", "wrist_ft_link", "wrist_ft_tool_link")


@functools.cache
def imported():
    """(file text, UrdfRobot, the import's stderr lines) of the unedited file."""
    path = packaged(TIAGO)
    robot, err = with_warnings(urdf_robot, path, name="tiago", wheels=WHEELS)
    return path.read_text(), robot, err


@functools.cache
def derivation():
    from derive.derivation import derive

    return derive(imported()[1].model())


def test_the_warnings_name_the_two_antenna_links_file_and_line():
    """Exactly two lines, one per antenna link: file:line of its <link>, the problem, the
    correction made; nothing else is reported."""
    text, _, err = imported()
    assert_antenna_warnings(err, text, "tiago", "tiago_no_hand.urdf", "0.551")


def test_the_corrected_tensors_differ_from_the_files_by_at_most_the_tolerance():
    """The file's antenna tensors are indefinite; the imported ones are positive
    semi-definite, changed (Frobenius norm) by at most TOLERANCE x the file's scale, and
    that change is the negative principal moment set to zero (the nearest PSD tensor)."""
    text, robot, _ = imported()
    scale = file_scale(text)
    assert scale == pytest.approx(0.551, abs=1e-3)
    for link in ANTENNAS:
        used = np.array(robot.tree.urdf.links[link].inertia, float)
        given = file_tensor(text, link)
        moments = np.linalg.eigvalsh(given)
        assert moments[0] < -3e-8  # the file's: indefinite
        assert np.linalg.eigvalsh(used).min() >= -1e-20  # ours: positive semi-definite
        change = np.linalg.norm(used - given)
        assert 0 < change <= physical.TOLERANCE * scale
        assert change == pytest.approx(-moments[0], rel=1e-6)
    for link in POINT_MASSES:
        ln = robot.tree.urdf.links[link]
        assert (ln.mass, ln.inertia) == (sp.Rational(1, 10), sp.zeros(3, 3))


def test_reduced_dynamics_agree_with_pinocchio_on_the_unedited_file():
    """M', V', G' from the derivation against Pinocchio on the same unedited text (its
    antenna tensors as they are: the correction's effect is below 1e-9)."""
    from derive.mechanics.tree.named import numeric

    text, robot, _ = imported()
    dv = derivation()
    mdl = dv.model
    assert [v.name for v in robot.coordinates] == [
        "x", "y", "yaw", "wheel_right", "wheel_left", "torso_lift", "head_1", "head_2",
        *(f"arm_{k}" for k in range(1, 8))]
    n, m = dv.S.shape
    assert (n, m) == (15, 12) and mdl.tree_dynamics
    height = float(robot.world[robot.tree.root].p[2])
    pm = pin_reference.model(text, True, height)
    mp = pin_reference.Mapping(pm, [v.name for v in robot.coordinates],
                               {j: q.name for j, q in robot.joint_coordinates.items()}, True)
    args = [*mdl.q, *mdl.qd, *mdl.eta, *mdl.p]
    derived = numeric(dv.definitions, [*dv.M_red, *dv.V_red, *dv.G_red], args)
    S_of = sp.lambdify([list(mdl.q)], dv.S)
    qd_sym = sp.symbols(f"_qd0:{n}", real=True)
    S_dot = sp.lambdify([list(mdl.q), qd_sym], sum(
        (dv.S.diff(qi) * qdi for qi, qdi in zip(mdl.q, qd_sym, strict=True)), sp.zeros(n, m)))
    p = [prm.default for prm in mdl.params]
    rng = np.random.default_rng(2903)
    for _ in range(20):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        q[5] = rng.uniform(0.0, 0.35)  # the torso lift's range [m]
        S = np.asarray(S_of(q), float)
        qd = S @ eta
        M_red, V_red, G_red = pin_reference.reduced(pm, mp, q, eta, S,
                                                    np.asarray(S_dot(q, qd), float))
        out = np.array(derived(*q, *qd, *eta, *p), float)
        close(out[:m * m].reshape(m, m), M_red, "M'")
        close(out[m * m:m * m + m], V_red, "V'")
        close(out[m * m + m:], G_red, "G'")


def test_tiago_bodies_are_pinocchios():
    """TIAGo's rigid bodies as imported from the unedited file
    (fixed links welded, casters included, point masses kept, antennas corrected) are
    Pinocchio's bodies of the same file: mass, centre of mass and inertia about it in the
    joint frame, and every joint's placement in its parent body. The inertia of the base
    (which carries the antennas) within the correction, TOLERANCE x the file's scale."""
    text, robot, _ = imported()
    pm = pin.buildModelFromXML(text, pin.JointModelPlanar())
    pin_reference.assert_same_bodies(robot.tree, pm, physical.TOLERANCE * file_scale(text))
