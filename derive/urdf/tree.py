"""The URDF's links and joints as a tree of rigid bodies joined by moving joints.

A fixed joint, or a moving joint the user locks at a value, welds its child link to its
parent: the body keeps the parent's name and frame and takes the child's mass, centre of
mass and inertia by the parallel-axis theorem (about the combined centre of mass c):

    m = sum m_i,   c = sum m_i c_i / m,   I = sum R_i I_i R_i^T + m_i (|d_i|^2 1 - d_i d_i^T),

with c_i and R_i the child's centre of mass and axes in the body frame and d_i = c_i - c.
A joint declared massless drops its child and everything below it (a passive caster whose
mass the model neglects). Every remaining joint moves a body relative to its parent body by
one coordinate.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.errors import ModelError
from derive.spec import rot_x, rot_y, rot_z
from derive.urdf.read import MOVING, Joint, Urdf, error


@dataclass(frozen=True)
class Frame:
    """A rigid placement: rotation R (to the reference frame) and origin p in it."""

    R: sp.Matrix
    p: sp.Matrix

    def then(self, other: Frame) -> Frame:
        """This placement followed by ``other`` (given in this frame)."""
        return Frame(self.R * other.R, self.p + self.R * other.p)


IDENTITY = Frame(sp.eye(3), sp.zeros(3, 1))


@dataclass(frozen=True)
class RigidBody:
    """Links welded together: mass, centre of mass and inertia about it, in the body frame
    (the frame of its first link, whose name it carries)."""

    name: str
    links: tuple[str, ...]
    mass: sp.Expr
    com: sp.Matrix
    inertia: sp.Matrix


@dataclass(frozen=True)
class BodyJoint:
    """A moving joint between two bodies: the joint frame in the parent body's frame."""

    name: str
    kind: str
    parent: str  # body
    child: str  # body (the joint's child link)
    origin: Frame
    axis: sp.Matrix
    line: int


@dataclass(frozen=True)
class Tree:
    """The bodies (root first, every parent before its children) and the joints moving them;
    ``frames`` places every kept link in its body's frame."""

    urdf: Urdf
    root: str
    bodies: dict[str, RigidBody]
    joints: tuple[BodyJoint, ...]
    frames: dict[str, tuple[str, Frame]]

    def joint_of(self, body: str) -> BodyJoint | None:
        """The joint that moves ``body`` (None for the root)."""
        return next((j for j in self.joints if j.child == body), None)


def axis_rotation(axis: sp.Matrix, angle: sp.Expr) -> sp.Matrix:
    """Rotation by ``angle`` about the unit ``axis``: an elementary rotation for +-x, +-y,
    +-z, else Rodrigues' formula R = 1 + sin(a) K + (1 - cos(a)) K^2, K = [axis]x."""
    for k, rot in enumerate((rot_x, rot_y, rot_z)):
        unit = sp.zeros(3, 1)
        unit[k] = 1
        if axis == unit:
            return rot(angle)
        if axis == -unit:
            return rot(-angle)
    x, y, z = axis
    K = sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * K * K


def joint_motion(joint: Joint | BodyJoint, value: sp.Expr) -> Frame:
    """The child's frame in the joint frame at joint value ``value``."""
    if joint.kind == "prismatic":
        return Frame(sp.eye(3), joint.axis * value)
    if joint.kind in ("revolute", "continuous"):
        return Frame(axis_rotation(joint.axis, value), sp.zeros(3, 1))
    return IDENTITY


def combine(parts: list[tuple[sp.Expr, sp.Matrix, sp.Matrix, Frame]]) -> tuple:
    """Mass, centre of mass and inertia of links (mass, com, inertia, placement) welded
    together, in the common frame (parallel-axis theorem, module docstring)."""
    parts = [p for p in parts if p[0] is not None]
    if not parts:
        return sp.Integer(0), sp.zeros(3, 1), sp.zeros(3, 3)
    if len(parts) == 1 and parts[0][3] == IDENTITY:
        return parts[0][:3]
    placed = [(m, F.p + F.R * c, F.R * J * F.R.T) for m, c, J, F in parts]
    mass = sp.Add(*(m for m, _, _ in placed))
    com = sum((m * c for m, c, _ in placed), sp.zeros(3, 1)) / mass
    com = com.applyfunc(sp.cancel)
    inertia = sp.zeros(3, 3)
    for m, c, J in placed:
        d = c - com
        inertia += J + m * (d.dot(d) * sp.eye(3) - d * d.T)
    return mass, com, inertia.applyfunc(sp.cancel)


def build(urdf: Urdf, model: str, locked: dict[str, float], massless: tuple[str, ...]) -> Tree:
    """The tree of rigid bodies of ``urdf``: ``locked`` joints (name -> value, rad or m) and
    fixed ones welded, ``massless`` joints dropped with their subtrees.

    Raises ModelError for a closed loop, a file with no root or several, a mimic joint, and
    a moving joint whose whole subtree carries no mass.
    """
    children: dict[str, list[Joint]] = {name: [] for name in urdf.links}
    parent_of: dict[str, Joint] = {}
    for jt in urdf.joints.values():
        if jt.child in parent_of:
            first = parent_of[jt.child].name
            raise error(model, urdf.where("joint", jt.name),
                        f"link '{jt.child}' is already the child of joint '{first}': a closed "
                        "loop, which URDF cannot describe; remove one of the two joints (and "
                        "declare the loop as a configuration constraint)")
        parent_of[jt.child] = jt
        children[jt.parent].append(jt)
    roots = [name for name in urdf.links if name not in parent_of]
    if not roots:
        raise error(model, urdf.path.name, "every link is some joint's child: the joints form "
                    "a closed loop; remove one joint so that one link is the root")
    if len(roots) > 1:
        raise error(model, urdf.where("link", roots[1]),
                    f"a second root (links '{roots[0]}' and '{roots[1]}' have no parent "
                    "joint); join them with a joint or remove one")
    reached = set()

    def mark(link: str) -> None:
        reached.add(link)
        for jt in children[link]:
            mark(jt.child)

    mark(roots[0])
    loop = next((name for name in urdf.links if name not in reached), None)
    if loop is not None:
        raise error(model, urdf.where("link", loop), "lies on a closed loop of joints "
                    "unreachable from the root; remove one joint of the loop")
    for jt in urdf.joints.values():
        if jt.mimic is not None and jt.name not in locked and jt.name not in massless:
            raise error(model, urdf.where("joint", jt.name),
                        f"mimics joint '{jt.mimic}': mimic joints are not supported; lock it "
                        f"(locked={{'{jt.name}': value}}) or remove its <mimic> tag")

    bodies: dict[str, list] = {}
    joints: list[BodyJoint] = []
    frames: dict[str, tuple[str, Frame]] = {}

    def visit(link: str, body: str, frame: Frame) -> bool:
        """Place ``link`` in ``body`` and walk its children; whether the subtree has mass."""
        ln = urdf.links[link]
        frames[link] = (body, frame)
        bodies[body].append((ln.mass, ln.com, ln.inertia, frame))
        heavy = ln.mass is not None
        for jt in children[link]:
            if jt.name in massless:
                continue
            origin = frame.then(Frame(jt.rotation, jt.offset))
            if jt.kind in MOVING and jt.name not in locked:
                bodies[jt.child] = []
                joints.append(BodyJoint(jt.name, jt.kind, body, jt.child, origin, jt.axis,
                                        jt.line))
                has_mass = visit(jt.child, jt.child, IDENTITY)
                if not has_mass:
                    raise error(model, urdf.where("joint", jt.name),
                                f"moves link '{jt.child}' and nothing below it has mass; "
                                "give the link an <inertial> block, lock the joint or "
                                f"declare it massless (massless=('{jt.name}',))")
                heavy = True
            else:
                value = sp.nsimplify(locked.get(jt.name, 0))
                heavy |= visit(jt.child, body, origin.then(joint_motion(jt, value)))
        return heavy

    bodies[roots[0]] = []
    visit(roots[0], roots[0], IDENTITY)
    rigid = {}
    for name, parts in bodies.items():
        mass, com, inertia = combine(parts)
        links = tuple(link for link, (b, _) in frames.items() if b == name)
        rigid[name] = RigidBody(name, links, mass, com, inertia)
    return Tree(urdf, roots[0], rigid, tuple(joints), frames)


def check_names(urdf: Urdf, model: str, option: str, names) -> None:
    """Every name in ``names`` is a joint of the file (else ModelError listing them)."""
    for name in names:
        if name not in urdf.joints:
            known = ", ".join(urdf.joints) or "none"
            raise ModelError(model, f"{urdf.path.name}: {option}",
                             f"'{name}' is not a joint of the file (its joints: {known}); "
                             "fix the name")
