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

import fnmatch
from dataclasses import dataclass

import sympy as sp

from derive.errors import Problems
from derive.spec import rot_x, rot_y, rot_z
from derive.urdf.read import MOVING, Joint, Urdf, identifier
from runtime import physical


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
    #: A mimic joint: (leader joint, multiplier, offset), its value q = multiplier * q_leader
    #: + offset and its rate multiplier * the leader's rate; it has no coordinate of its own.
    mimic: tuple[str, float, float] | None = None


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


def build(urdf: Urdf, model: str, locked: dict[str, float], massless: tuple[str, ...],
          problems: Problems | None = None) -> Tree:
    """The tree of rigid bodies of ``urdf``: ``locked`` joints (name -> value, rad or m) and
    fixed ones welded, ``massless`` joints dropped with their subtrees; a mimic joint moves
    its body by its leader's coordinate (multiplier * q_leader + offset), welded at that
    value when its leader is locked.

    Adds to ``problems`` (raised here without it) a closed loop, a file with no root or
    several, a mimic joint whose leader is not a free moving joint, and a moving joint whose
    whole subtree carries no mass.
    """
    own = problems is None
    problems = Problems(model) if own else problems
    children: dict[str, list[Joint]] = {name: [] for name in urdf.links}
    parent_of: dict[str, Joint] = {}
    for jt in urdf.joints.values():
        if jt.child in parent_of:
            first = parent_of[jt.child].name
            problems.add(urdf.where("joint", jt.name),
                         f"link '{jt.child}' is already the child of joint '{first}': a closed "
                         "loop, which URDF cannot describe; remove one of the two joints (and "
                         "declare the loop as a configuration constraint)")
            problems.check()
        parent_of[jt.child] = jt
        children[jt.parent].append(jt)
    roots = [name for name in urdf.links if name not in parent_of]
    if not roots:
        problems.add(urdf.path.name, "every link is some joint's child: the joints form a "
                     "closed loop; remove one joint so that one link is the root")
    elif len(roots) > 1:
        problems.add(urdf.where("link", roots[1]),
                     f"a second root (links '{roots[0]}' and '{roots[1]}' have no parent "
                     "joint); join them with a joint or remove one")
    if len(roots) != 1:
        problems.check()
    reached = set()

    def mark(link: str) -> None:
        reached.add(link)
        for jt in children[link]:
            mark(jt.child)

    mark(roots[0])
    loop = next((name for name in urdf.links if name not in reached), None)
    if loop is not None:
        problems.add(urdf.where("link", loop), "lies on a closed loop of joints unreachable "
                     "from the root; remove one joint of the loop")
        problems.check()
    dropped = {link for jt in urdf.joints.values() if jt.name in massless
               for link in _subtree(children, jt.child)}
    locked = dict(locked)
    for name in locked:
        jt = urdf.joints.get(name)
        if jt is not None and jt.kind not in MOVING:  # a lock that would silently do nothing
            problems.add(f"{urdf.path.name}: locked", f"'{name}' is a {jt.kind} joint: it has "
                         "no coordinate to lock; remove it from locked")
    mimics = _mimics(urdf, locked, massless, dropped, problems)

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
                                        jt.line, mimics.get(jt.name)))
                has_mass = visit(jt.child, jt.child, IDENTITY)
                if not has_mass:
                    problems.add(urdf.where("joint", jt.name),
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
    if own:
        problems.check()
    return Tree(urdf, roots[0], rigid, tuple(joints), frames)


def _subtree(children: dict[str, list[Joint]], link: str) -> list[str]:
    out = [link]
    for jt in children[link]:
        out += _subtree(children, jt.child)
    return out


def _mimics(urdf: Urdf, locked: dict, massless, dropped: set[str],
            problems: Problems) -> dict[str, tuple[str, float, float]]:
    """{follower: (leader, multiplier, offset)} of the moving mimic joints that move; a
    follower of a locked leader is locked at multiplier * value + offset (added to
    ``locked``). A leader must be a moving joint of the file, kept, and no mimic itself."""
    out = {}
    for jt in urdf.joints.values():
        if (jt.mimic is None or jt.kind not in MOVING or jt.name in locked
                or jt.child in dropped):
            continue
        leader, multiplier, offset = jt.mimic
        where = urdf.where("joint", jt.name)
        lead = urdf.joints.get(leader)
        why = ("is not a joint of the file" if lead is None
               else "is fixed" if lead.kind not in MOVING
               else "is dropped as massless" if lead.child in dropped
               else f"mimics '{lead.mimic[0]}' itself" if lead.mimic is not None
               and lead.kind in MOVING and lead.name not in locked else None)
        if why is not None:
            problems.add(where, f"mimics joint '{leader}', which {why}; a mimic joint "
                         "follows a moving joint with a coordinate of its own: fix <mimic "
                         f"joint=...> or lock it (locked={{'{jt.name}': value}})")
        elif leader in locked:
            locked[jt.name] = multiplier * float(sp.sympify(locked[leader])) + offset
        else:
            out[jt.name] = (leader, multiplier, offset)
    return out


def check_names(urdf: Urdf, model: str, option: str, names,
                problems: Problems | None = None) -> None:
    """Every name in ``names`` is a joint of the file (else a problem listing them)."""
    own = problems is None
    problems = Problems(model) if own else problems
    for name in names:
        if name not in urdf.joints:
            known = ", ".join(urdf.joints) or "none"
            problems.add(f"{urdf.path.name}: {option}",
                         f"'{name}' is not a joint of the file (its joints: {known}); "
                         "fix the name")
    if own:
        problems.check()


def expand_locked(urdf: Urdf, locked: dict[str, float], problems: Problems) -> dict[str, float]:
    """``locked`` with every fnmatch pattern (a key with ``*``, ``?`` or ``[``, e.g.
    ``"hand_*"``) replaced by the moving joints of the file it matches, each at the pattern's
    value; a joint named on its own keeps its own value. A pattern that matches no moving
    joint, or a joint that two patterns lock at different values, is a problem."""
    moving = [jt.name for jt in urdf.joints.values() if jt.kind in MOVING]
    names = {k: v for k, v in locked.items() if not is_pattern(k)}
    out: dict[str, float] = {}
    by: dict[str, str] = {}
    for pattern, value in locked.items():
        if not is_pattern(pattern):
            continue
        hits = [j for j in moving if fnmatch.fnmatchcase(j, pattern)]
        if not hits:
            problems.add(f"{urdf.path.name}: locked", f"the pattern '{pattern}' matches no "
                         f"moving joint of the file (its moving joints: "
                         f"{', '.join(moving) or 'none'}); fix the pattern or remove it")
        for joint in hits:
            if joint in names:
                continue
            if joint in out and _number(out[joint]) != _number(value):
                problems.add(f"{urdf.path.name}: locked", f"joint '{joint}' matches the "
                             f"patterns '{by[joint]}' (value {out[joint]!r}) and '{pattern}' "
                             f"(value {value!r}); name the joint with its value, "
                             f"locked={{'{joint}': {value!r}}}, or narrow a pattern")
            out.setdefault(joint, value)
            by.setdefault(joint, pattern)
    return {**out, **names}


def is_pattern(name: str) -> bool:
    """Whether an option's key is an fnmatch pattern rather than a joint's name."""
    return any(c in name for c in "*?[")


def options(model: str, problems: Problems, file: str, **given) -> tuple:
    """The import options (derive/urdf/__init__.py) in their forms: ``wheels`` a tuple of
    joint names or a {joint: radius (m) or parameter name} dict; ``massless``, ``actuated``
    (or None) and ``symbolic`` tuples of names; ``locked`` {joint: a number, rad or m};
    ``names`` {joint: coordinate name}. A single name where a tuple belongs is read as the
    one-name tuple and said (wheels='j' would otherwise be the joints 'j', ...)."""
    out = {}
    for option in ("wheels", "massless", "actuated", "symbolic"):
        value = given[option]
        if value is None and option == "actuated":
            out[option] = None
        elif isinstance(value, str):
            problems.add(f"{file}: {option}", f"{option}={value!r} is one name, not a tuple of "
                         f"names; write {option}=({value!r},)")
            out[option] = (value,)
        elif isinstance(value, dict) and option == "wheels":
            out[option] = dict(value)
            for joint, radius in value.items():
                if not isinstance(radius, str | None) and physical.number_problems(
                        _number(radius), "radius", "m"):
                    problems.add(f"{file}: wheels", f"radius {radius!r} of '{joint}' is not a "
                                 f"number; give metres, wheels={{'{joint}': 0.1}}, or a "
                                 "parameter name")
        elif isinstance(value, list | tuple | set | frozenset) and all(
                isinstance(v, str) for v in value):
            out[option] = tuple(value)
        else:
            problems.add(f"{file}: {option}", f"{value!r} is not a tuple of joint names "
                         f"(e.g. {option}=('joint_a', 'joint_b'))")
            out[option] = () if option != "actuated" else None
    for option, kind in (("locked", "a number (rad, or m for a prismatic joint)"),
                         ("names", "a coordinate name")):
        value = given[option] or {}
        if not isinstance(value, dict):
            problems.add(f"{file}: {option}", f"{value!r} is not a dict {{joint: {kind}}}")
            value = {}
        out[option] = {}
        for joint, v in value.items():
            ok = isinstance(v, str) if option == "names" else not physical.number_problems(
                _number(v), "value", "")
            if ok:
                out[option][joint] = v
            else:
                example = "'q1'" if option == "names" else "0.0"
                problems.add(f"{file}: {option}", f"the value {v!r} of joint '{joint}' is not "
                             f"{kind}; give it, e.g. {option}={{'{joint}': {example}}}")
    return (out["wheels"], out["massless"], out["locked"], out["actuated"], out["symbolic"],
            out["names"])


def _number(value):
    """A float of a number (Python or SymPy, e.g. -sp.pi/2), else the value itself."""
    if isinstance(value, bool | str):
        return value
    try:
        return float(sp.sympify(value))
    except (TypeError, ValueError, sp.SympifyError):
        return value


def coordinate_names(tree: Tree, names: dict[str, str], taken: list[str],
                     problems: Problems) -> dict[str, str]:
    """{joint: coordinate name} of the moving joints that have a coordinate (not mimic ones):
    ``names`` or the joint's name as a symbol without "_joint". Each is a valid symbol name
    and unique, else a problem naming the joint (both joints for a clash) and the names= fix;
    ``taken`` are the base's coordinates (x, y, yaw on the floor)."""
    from derive.mechanics.checks import name_problem

    owner = {t: f"the base's coordinate '{t}'" for t in taken}
    owner["g"] = "the gravity parameter 'g'"
    out = {}
    urdf = tree.urdf
    for jt in tree.joints:
        if jt.mimic is not None:
            continue
        qname = names.get(jt.name) or identifier(jt.name).removesuffix("_joint")
        where = urdf.where("joint", jt.name)
        fix = f"names={{'{jt.name}': '{identifier(qname) + '_q'}'}}"
        problem = name_problem(qname)
        if problem:
            problems.add(where, f"its coordinate name '{qname}': {problem.split(':')[0]}; "
                         f"give it another with {fix}")
        elif qname in owner:
            problems.add(where, f"its coordinate name '{qname}' is also {owner[qname]}; give "
                         f"one of them another with {fix}")
        out[jt.name] = qname
        owner.setdefault(qname, f"the coordinate of joint '{jt.name}' (line {jt.line})")
    return out
