"""A URDF robot as an nhgen Model: bodies and coordinates from the file, the base, the wheels.

Coordinates q: the base's (x, y, yaw) on the floor (none when the base is fixed), then one per
moving joint of the tree (revolute, continuous: rad; prismatic: m), parents first. Each body's
frame in the world is the chain of its joints,

    R_child = R_parent R_origin Rot(axis, q_j),   p_child = p_parent + R_parent p_origin

(a prismatic joint adds R_parent R_origin axis q_j), and its Body the centre of mass
p + R c, the orientation R and the inertia about c in the body frame. Where every factor is
an elementary rotation (origins at right angles, axes along x, y or z: the UR5, the double
pendulum, the wheels) the orientation is given as that chain, (("z", yaw), ("z", q1),
("y", pi/2), ("y", q2), ...), which the engine differentiates factor by factor.

Wheels (joints named in ``wheels``) roll without slipping on the floor z = 0: the engine
derives their rows of A from the declared Wheel. The speeds are the rates of the joint
coordinates (wheels included); the base's rates follow from the wheel rates by the same
rolling condition written in the base frame, for a wheel at c = (c_x, c_y) with horizontal
unit spin axis a and radius r (contact point at rest, omega = yaw' e_z + theta' a):

    u - yaw' c_y - r a_y theta' = 0,    v + yaw' c_x + r a_x theta' = 0,

with (u, v) = R(yaw)^T (x', y'). Solved for (u, v, yaw') this gives S(q) (q' = S eta); the
engine proves A S = 0, so the two formulations check each other.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from derive.emit.texmath import symbol_tex
from derive.errors import ModelError, Problems
from derive.mechanics.task import TaskDeclaration, task_family
from derive.spec import (
    Body,
    JointRow,
    KinematicTree,
    Model,
    Param,
    TreeBody,
    TreeJoint,
    Var,
    Wheel,
    chain_matrix,
    rate,
    rot_z,
)
from derive.urdf.posture import drawing
from derive.urdf.read import Values, code, error, exact_number, identifier, read, subscripted
from derive.urdf.tree import (
    Frame,
    Tree,
    build,
    check_names,
    coordinate_names,
    expand_locked,
    joint_motion,
    options,
)
from runtime import physical

BASES = ("floor", "fixed")
DYNAMICS = ("auto", "tree", "expressions")
#: The largest arm (moving joints besides the wheels) whose dynamics ``dynamics="auto"``
#: derives as expressions (when every axis is +-x, +-y or +-z, every origin at right angles
#: and no joint prismatic or mimic: the UR5, the double pendulum, the mobile UR5); larger or
#: other trees take the recursions over the tree (derive/mechanics/tree/).
EXPRESSION_JOINTS = 6
BASE_COORDINATES = (("x", "m", "base $x$ on the floor"), ("y", "m", "base $y$ on the floor"),
                    ("yaw", "rad", "base heading about the vertical"))


def _tex(name: str) -> str:
    return r"\mathrm{" + name.replace("_", r"\_") + "}"


@dataclass(frozen=True)
class UrdfRobot:
    """A URDF file read for nhgen: the tree, the coordinates and the world frame of every
    body; :meth:`model` makes the Model, :meth:`point` a point of a link in the world."""

    name: str
    tree: Tree
    base: str
    coordinates: tuple[Var, ...]
    joint_coordinates: dict[str, sp.Symbol]  # joint name -> coordinate
    world: WorldFrames  # body -> its frame in the world
    chains: dict[str, tuple | None]  # body -> its orientation as elementary rotations, if one
    wheels: tuple[Wheel, ...]
    wheel_joints: tuple[str, ...]
    null_space: sp.Matrix | None
    params: tuple[Param, ...]
    inputs: tuple[Var, ...]
    actuated_rates: tuple[sp.Expr, ...]
    tex_names: dict[str, str]  # symbol name -> report LaTeX (parameters, coordinates, inputs)
    dynamics: str = "auto"  # "tree", "expressions" or "auto" (EXPRESSION_JOINTS)
    #: joint -> the value it is held at (the ``locked`` option, patterns expanded)
    locked: dict[str, float] = field(default_factory=dict)

    def point(self, link: str, xyz=(0, 0, 0)) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """World position (x, y, z)(q) of the point ``xyz`` (m) fixed in ``link``'s frame."""
        if link not in self.tree.frames:
            raise ModelError(self.name, "point", f"'{link}' is not a link of the model "
                             f"(links: {', '.join(self.tree.frames)})")
        body, frame = self.tree.frames[link]
        W = self.world[body].then(frame)
        p = W.p + W.R * sp.Matrix([sp.nsimplify(v) for v in xyz])
        return tuple(p)

    def rotation(self, link: str) -> sp.Matrix:
        """R(q) of ``link``'s frame (link axes to world axes)."""
        body, frame = self.tree.frames[link]
        return self.world[body].R * frame.R

    def joint_rows(self) -> tuple[JointRow, ...]:
        """The joints as the report's joint table shows them (spec.JointRow)."""
        tree, out = self.tree, []
        if self.base == "floor":
            root = self.world[tree.root]
            out.append(JointRow("(base)", "floor", "world", tree.root,
                                ", ".join(v.name for v in self.coordinates[:3]),
                                (0, 0, 1), tuple(root.p.subs({v.symbol: 0 for v in
                                                              self.coordinates[:3]})),
                                (0, 0, 0), tuple(tree.bodies[tree.root].com)))
        for jt in tree.joints:
            out.append(JointRow(jt.name, jt.kind, jt.parent, jt.child,
                                _coordinate_name(self.joint_coordinates[jt.name]), tuple(jt.axis),
                                tuple(jt.origin.p), rpy(jt.origin.R),
                                tuple(tree.bodies[jt.child].com)))
        return tuple(out)

    def uses_expressions(self) -> bool:
        """Whether the Model's dynamics are expressions of its bodies (``dynamics``)."""
        if self.dynamics != "auto":
            return self.dynamics == "expressions"
        arm = [j for j in self.tree.joints if j.name not in self.wheel_joints]
        return (len(arm) <= EXPRESSION_JOINTS
                and all(self.chains[j.child] is not None for j in self.tree.joints)
                and not any(j.kind == "prismatic" or getattr(j, "mimic", None)
                            for j in self.tree.joints))

    def kinematic_tree(self) -> KinematicTree:
        """The tree of the file as the engine's input (derive/spec.py, KinematicTree): one
        joint per moving joint (origins in the parent body's frame, fixed joints welded),
        one body per rigid body (inertia about its centre, in its frame)."""
        joints = []
        for jt in self.tree.joints:
            mimic = jt.mimic
            q = self.joint_coordinates.get(jt.name)
            joints.append(TreeJoint(jt.name, jt.kind, jt.parent, jt.child,
                                    xyz=tuple(jt.origin.p), axis=tuple(jt.axis),
                                    rotation=jt.origin.R,
                                    coordinate=None if mimic else q.name,
                                    mimic=mimic))
        bodies = []
        for name, rb in self.tree.bodies.items():
            if rb.mass == 0:
                continue
            J = rb.inertia
            bodies.append(TreeBody(name, rb.mass, tuple(rb.com),
                                   (J[0, 0], J[1, 1], J[2, 2], J[0, 1], J[0, 2], J[1, 2])))
        root = self.world[self.tree.root].p[2] if self.base == "floor" else sp.S.Zero
        return KinematicTree(self.base, self.tree.root, tuple(bodies), tuple(joints),
                             height=root)

    def model(self, task: TaskDeclaration | None = None, **fields) -> Model:
        """The Model; ``task`` adds the task family its links declare (derive/mechanics/
        task.py); ``fields`` sets or overrides any other Model field (title, outputs,
        observables, configurations, summary, ...)."""
        if task is not None:
            fields["outputs"] = (*fields.get("outputs", ()), task_family(
                self.name, task, self.point, self.rotation, self.base == "floor"))
        kinematic = self.kinematic_tree()
        expressions = self.uses_expressions()
        bodies = []
        wheel_bodies = {w.body for w in self.wheels}
        for name, rb in self.tree.bodies.items():
            if rb.mass == 0 or (self.base == "fixed" and name == self.tree.root):
                continue  # a massless link, or the fixed base: no energy
            if not expressions and identifier(name) not in wheel_bodies:
                continue  # the tree gives the dynamics; a wheel's body its rolling rows
            W = self.world[name]
            com = W.p + W.R * rb.com
            J = rb.inertia
            chain = self.chains[name]
            orientation = W.R if chain is None else chain
            bodies.append(Body(identifier(name), rb.mass, tuple(com), orientation=orientation,
                               inertia=(J[0, 0], J[1, 1], J[2, 2], J[0, 1], J[0, 2], J[1, 2]))
                          if expressions else
                          Body(identifier(name), 0, tuple(com), orientation=orientation))
        moving = sum(1 for b in kinematic.bodies  # the fixed base has no energy
                     if not (self.base == "fixed" and b.name == self.tree.root))
        urdf = self.tree.urdf
        speeds = tuple(Var(rate(v.symbol).name, f"{v.unit}/s", f"rate of {v.meaning}")
                       for v in self.coordinates[3 if self.wheels else 0:])
        tex = {v.name: _tex(v.name) for v in self.coordinates if "_" in v.name}
        tex.update({p.name: _tex(p.name) for p in self.params if "_" in p.name})
        tex.update(self.tex_names)
        base = {"floor": "moves on the floor (position $x$, $y$ and heading)",
                "fixed": "is fixed"}[self.base]
        wheels = (f"; wheels {', '.join(map(code, self.wheel_joints))} roll without slipping"
                  if self.wheel_joints else "")
        defaults = dict(
            name=self.name,
            title=f"{urdf.robot} from {urdf.path.name}",
            source=f"URDF {urdf.path.name} (robot '{urdf.robot}'), imported by derive/urdf",
            coordinates=self.coordinates,
            speeds=speeds,
            inputs=self.inputs,
            params=self.params,
            bodies=tuple(bodies),
            constraints=(),
            actuated_rates=self.actuated_rates,
            null_space=self.null_space,
            frame_angle=self.coordinates[2].symbol if self.base == "floor" else None,
            wheels=self.wheels,
            drawing=drawing(self),
            gravity=(0, 0, -sp.Symbol("g", real=True)),
            tree=kinematic,
            configurations={"zero": tuple(0.0 for _ in self.coordinates)},
            joints=self.joint_rows(),
            tex_names=tex,
            summary=f"Imported from the URDF file {code(urdf.path.name)} "
                    f"(robot {code(urdf.robot)}): "
                    f"{moving} rigid bodies, {len(self.tree.joints)} moving "
                    "joints; the "
                    f"base {base}{wheels}. The numbers of the file not kept as parameters "
                    "are exact rationals in the kernels (shown to 6 digits in the report).",
        )
        defaults.update(fields)
        return Model(**defaults)


def urdf_robot(path: Path | str, *, name: str, base: str = "floor", wheels=(),
               massless: tuple[str, ...] = (), locked: dict[str, float] | None = None,
               actuated: tuple[str, ...] | None = None, symbolic: tuple[str, ...] = (),
               names: dict[str, str] | None = None, text: str | None = None,
               dynamics: str = "auto") -> UrdfRobot:
    """Read a URDF file for nhgen (see :func:`derive.urdf.from_urdf` for the options)."""
    problems = Problems(name)
    wheels, massless, locked, actuated, symbolic, names = options(
        name, problems, Path(path).name, wheels=wheels, massless=massless, locked=locked,
        actuated=actuated, symbolic=symbolic, names=names)
    if base not in BASES:
        raise ModelError(name, "base", f"{base!r} is not one of {', '.join(BASES)}")
    if dynamics not in DYNAMICS:
        raise ModelError(name, "dynamics", f"{dynamics!r} is not one of {', '.join(DYNAMICS)}")
    radii = dict(wheels) if isinstance(wheels, dict) else {w: None for w in wheels}
    values = Values(tuple(symbolic))
    urdf = read(path, name, values, text, tuple(massless), problems)
    locked = expand_locked(urdf, locked, problems)
    for option, given in (("wheels", radii), ("massless", massless), ("locked", locked),
                          ("names", names), ("actuated", actuated or ())):
        check_names(urdf, name, option, given, problems)
    known = set(urdf.joints)
    radii = {j: r for j, r in radii.items() if j in known}
    locked = {j: v for j, v in locked.items() if j in known}
    names = {j: v for j, v in names.items() if j in known}
    tree = build(urdf, name, locked, tuple(j for j in massless if j in known), problems)
    moving = {j.name for j in tree.joints}
    mimic = {j.name for j in tree.joints if j.mimic is not None}
    for option, given in (("wheels", radii), ("actuated", actuated or ()), ("names", names)):
        for joint in given:
            if joint in known and (joint not in moving or joint in mimic and option != "names"):
                why = ("a mimic joint (it has no coordinate of its own: its leader's drives "
                       "it)" if joint in mimic else "locked" if joint in locked
                       else "a fixed joint" if urdf.joints[joint].kind == "fixed"
                       else "dropped as massless")
                problems.add(urdf.where("joint", joint), f"listed in {option} but {why}; only a "
                             "moving joint (revolute, continuous, prismatic) can be")
    radii = {j: r for j, r in radii.items() if j in moving and j not in mimic}
    coordinates: list[Var] = []
    if base == "floor":
        coordinates += [Var(n, u, m) for n, u, m in BASE_COORDINATES]
    qnames = coordinate_names(tree, names, [v.name for v in coordinates], problems)
    joint_q: dict[str, sp.Symbol] = {}
    for jt in tree.joints:
        if jt.mimic is not None:
            continue  # q = multiplier q_leader + offset: no coordinate of its own (below)
        unit = "m" if jt.kind == "prismatic" else "rad"
        coordinates.append(Var(qnames[jt.name], unit, f"joint {code(jt.name)} ({jt.kind})"))
        joint_q[jt.name] = sp.Symbol(qnames[jt.name], real=True)
    followers = [jt for jt in tree.joints if jt.mimic is not None]
    while followers:  # a leader may itself mimic another joint
        ready = [jt for jt in followers if jt.mimic[0] in joint_q]
        if not ready:
            raise error(name, urdf.where("joint", followers[0].name),
                        f"mimics '{followers[0].mimic[0]}', which is not a moving joint of "
                        "the model (or the mimic tags form a cycle); fix the <mimic> tag")
        for jt in ready:
            leader, multiplier, offset = jt.mimic
            joint_q[jt.name] = (exact_number(multiplier) * joint_q[leader]
                                + exact_number(offset))
            followers.remove(jt)

    # Wheels: spin joints on the base, axis horizontal; they set the base's height.
    wheel_specs = []
    height = None
    for joint, given in radii.items():
        jt = next(j for j in tree.joints if j.name == joint)
        where = urdf.where("joint", joint)
        if base != "floor":
            problems.add(where, "a wheel needs base='floor' (a fixed base has no wheels); drop "
                         "wheels or set base='floor'")
            continue
        if jt.kind not in ("revolute", "continuous"):
            problems.add(where, f"a wheel joint must be continuous or revolute, not "
                         f"{jt.kind}; fix its type or do not list it in wheels")
            continue
        if jt.parent != tree.root:
            problems.add(where, f"a wheel must turn on the base '{tree.root}', not on "
                         f"'{jt.parent}'; mount it on the base (a fixed joint is fine)")
            continue
        axis = jt.origin.R * jt.axis
        if axis[2] != 0:
            problems.add(where, f"spin axis {tuple(float(a) for a in axis)} is not horizontal "
                         "in the base frame; a wheel rolling on the floor spins about a "
                         "horizontal axis: fix <axis> or the joint's rpy")
            continue
        child = urdf.links[urdf.joints[joint].child]
        if isinstance(given, str):  # a parameter name: the radius kept symbolic
            if child.radius is None:
                problems.add(where, f"no default for radius '{given}': link '{child.name}' "
                             "has no cylinder or sphere geometry; give the radius in metres, "
                             f"wheels={{'{joint}': 0.1}}")
                continue
            radius_value = child.radius
        else:
            radius_value = given if given is not None else child.radius
            if radius_value is None:
                problems.add(where, f"no wheel radius: link '{child.name}' has no cylinder "
                             f"or sphere geometry; give it, wheels={{'{joint}': r}}")
                continue
        radius_value = float(sp.sympify(radius_value))  # a number (tree.options checked)
        bad = physical.radius_problems(radius_value, "wheel radius")
        if bad:
            source = (f"given in wheels={{'{joint}': ...}}" if given is not None
                      and not isinstance(given, str)
                      else f"the radius of the geometry of link '{child.name}'")
            problems.add(where, f"{bad[0]} ({source}); a wheel's radius is the distance from "
                         "its axle to the floor: give it in metres, "
                         f"wheels={{'{joint}': 0.1}}")
            continue
        if isinstance(given, str):
            values.symbolic += (given,)
            radius = values(given, float(radius_value), "m", "wheel radius", bound="positive")
        else:
            radius = values(f"r_{identifier(joint)}", float(radius_value), "m",
                            f"radius of wheel {code(joint)}", bound="positive",
                            tex=subscripted("r", joint))
        z0 = sp.nsimplify(radius - jt.origin.p[2])
        if height is None:
            height = z0
        elif sp.simplify(height - z0) != 0:
            z = sp.sympify(jt.origin.p[2])  # a symbol where symbolic= keeps the file's z
            problems.add(where, f"its centre is {f'{float(z):g}' if z.is_number else z} m "
                         f"above the base frame and its radius {radius}: it would not touch "
                         "the floor with "
                         "the other wheels; fix its origin z or radius (symbolic radii: one "
                         "parameter for all, wheels={'left': 'r', 'right': 'r'})")
            continue
        wheel_specs.append((jt, axis, radius))
    problems.check()

    # World frames of the bodies.
    x_yaw = coordinates[2].symbol if base == "floor" else None
    if base == "floor":
        x, y, yaw = (v.symbol for v in coordinates[:3])
        root = Frame(rot_z(yaw), sp.Matrix([x, y, height if height is not None else 0]))
    else:
        root = Frame(sp.eye(3), sp.zeros(3, 1))
    world = WorldFrames(tree, joint_q, root)
    # Orientations also as chains of elementary rotations where every factor is one (right-
    # angle origins, axes along x, y or z): the engine builds a chain's angular velocity
    # factor by factor instead of from R^T R'.
    chains: dict[str, tuple | None] = {tree.root: (("z", x_yaw),) if base == "floor" else ()}
    for jt in tree.joints:
        parent = chains[jt.parent]
        origin, turn = right_angles(jt.origin.R), axis_factor(jt, joint_q[jt.name])
        chains[jt.child] = (None if parent is None or origin is None or turn is None
                            else (*parent, *origin, *turn))
    wheels_out = []
    for jt, axis, radius in wheel_specs:
        W = world[tree.root]
        wheels_out.append(Wheel(identifier(jt.name), identifier(jt.child),
                                tuple(W.p + W.R * jt.origin.p), tuple(W.R * axis), radius))
    S = _null_space(name, urdf, coordinates, joint_q, wheel_specs) if wheel_specs else None

    # Inputs: every moving joint unless ``actuated`` names them; a floor base without wheels
    # is pushed by forces along x, y and a torque about the vertical.
    inputs, rates, tex = [], [], dict(values.tex)
    if base == "floor" and not wheel_specs:
        for v, what in zip(coordinates[:3], ("force along x", "force along y",
                                             "torque about the vertical"), strict=True):
            inputs.append(Var(f"f_{v.name}" if v.unit == "m" else f"tau_{v.name}",
                              "N" if v.unit == "m" else "N m", f"base {what}"))
            rates.append(rate(v.symbol))
    for jt in tree.joints:
        if jt.mimic is None and (actuated is None or jt.name in actuated):
            qj = joint_q[jt.name]
            prismatic = jt.kind == "prismatic"
            inputs.append(Var(f"{'f' if prismatic else 'tau'}_{qj.name}",
                              "N" if prismatic else "N m",
                              f"{'force' if prismatic else 'torque'} at joint {code(jt.name)}"))
            # the torque of coordinate wrist_1 is tau_{wrist_1}, its subscript set as the
            # coordinate is (upright \mathrm{wrist\_1}), not as SymPy's tau_{wrist 1}
            sub = _tex(qj.name) if "_" in qj.name else symbol_tex(qj.name)
            tex[inputs[-1].name] = ("f" if prismatic else r"\tau") + "_{" + sub + "}"
            rates.append(rate(qj))
    for pat in symbolic:
        if pat not in values.used:
            problems.add("symbolic", f"{pat!r} matches no value of {urdf.path.name}; names are "
                         "m_<link>, cx_<link>, Ixx_<link>, x_<joint>, r_<wheel joint>, ... "
                         "(derive/urdf/read.py, Values)")
    problems.check()
    params = (*values.params.values(), Param("g", 9.81, "m/s^2", "gravity along $-z$"))
    return UrdfRobot(name, tree, base, tuple(coordinates), joint_q, world, chains,
                     tuple(wheels_out),
                     tuple(j.name for j, _, _ in wheel_specs), S, params, tuple(inputs),
                     tuple(rates), tex, dynamics, locked)


class WorldFrames:
    """{body: its frame in the world}, each computed when first asked for (a deep chain's
    world rotation is a long expression that only points, wheels and the expression route
    read; the tree route never does)."""

    def __init__(self, tree: Tree, joint_q: dict, root: Frame) -> None:
        self.tree, self.joint_q = tree, joint_q
        self.frames = {tree.root: root}

    def __getitem__(self, body: str) -> Frame:
        if body not in self.frames:
            jt = self.tree.joint_of(body)
            self.frames[body] = self[jt.parent].then(jt.origin).then(
                joint_motion(jt, self.joint_q[jt.name]))
        return self.frames[body]


def _coordinate_name(q: sp.Expr) -> str:
    """A joint's coordinate as the joint table names it (a mimic follower: its expression)."""
    return q.name if isinstance(q, sp.Symbol) else str(q)


def rpy(R: sp.Matrix) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) [rad] (floats)."""
    import math

    r = [[float(R[i, j]) for j in range(3)] for i in range(3)]
    pitch = math.asin(max(-1.0, min(1.0, -r[2][0])))
    if abs(r[2][0]) > 1 - 1e-12:  # gimbal lock: roll folded into yaw
        return (0.0, pitch, math.atan2(-r[0][1], r[1][1]))
    return tuple(a + 0.0 if a else 0.0 for a in (math.atan2(r[2][1], r[2][2]), pitch,
                                                 math.atan2(r[1][0], r[0][0])))


def right_angles(R: sp.Matrix) -> tuple | None:
    """R as elementary rotations by multiples of pi/2, (("z", a), ("y", b), ("x", c)) with
    R = rot_z(a) rot_y(b) rot_x(c) (URDF's rpy order), zero factors left out; None when R
    is not a signed permutation."""
    if any(v not in (-1, 0, 1) for v in R):
        return None
    pitch = sp.atan2(-R[2, 0], sp.sqrt(R[0, 0] ** 2 + R[1, 0] ** 2))
    if R[0, 0] == 0 and R[1, 0] == 0:  # pitch = +-pi/2: the yaw alone takes the rest
        yaw, roll = sp.atan2(-R[0, 1], R[1, 1]), sp.Integer(0)
    else:
        yaw, roll = sp.atan2(R[1, 0], R[0, 0]), sp.atan2(R[2, 1], R[2, 2])
    chain = tuple((a, v) for a, v in (("z", yaw), ("y", pitch), ("x", roll)) if v != 0)
    assert chain_matrix(chain) == R, (R, chain)
    return chain


def axis_factor(jt, q: sp.Symbol) -> tuple | None:
    """The joint's own rotation as one elementary factor ((), for a prismatic joint), or
    None for an axis that is not +-x, +-y or +-z."""
    if jt.kind == "prismatic":
        return ()
    for k, axis in enumerate("xyz"):
        unit = sp.zeros(3, 1)
        unit[k] = 1
        if jt.axis == unit:
            return ((axis, q),)
        if jt.axis == -unit:
            return ((axis, -q),)
    return None


def _null_space(name, urdf, coordinates, joint_q, wheel_specs) -> sp.Matrix:
    """S (n, n - 3): the base rates from the wheel rates (module docstring), joints free."""
    u, v, w = sp.symbols("_u _v _w", real=True)
    theta = [sp.Symbol(f"_t{k}", real=True) for k in range(len(wheel_specs))]
    rows = []
    for (jt, a, r), th in zip(wheel_specs, theta, strict=True):
        c = jt.origin.p
        rows += [u - w * c[1] - r * a[1] * th, v + w * c[0] + r * a[0] * th]
    B = sp.Matrix(rows).jacobian([u, v, w])
    C = -sp.Matrix(rows).jacobian(theta)
    wheels = ", ".join(j.name for j, _, _ in wheel_specs)
    if B.rank(simplify=True) < 3:
        raise ModelError(name, f"{urdf.path.name}: wheels {wheels}",
                         "do not determine the base's motion (one wheel, or wheels whose "
                         "rolling leaves the base a free direction); add the robot's other "
                         "driven wheels to wheels")
    K = (B.T * B).LUsolve(B.T * C).applyfunc(sp.cancel)  # exact: B has full column rank
    if (B * K - C).applyfunc(sp.cancel) != sp.zeros(*C.shape):
        raise ModelError(name, f"{urdf.path.name}: wheels {wheels}",
                         "roll in conflicting directions (the base cannot move without some "
                         "wheel slipping, e.g. four fixed wheels); declare only the driven "
                         "axle's wheels and make the others massless or locked casters")
    n = len(coordinates)
    yaw = coordinates[2].symbol
    index = {v.symbol: k for k, v in enumerate(coordinates)}
    S = sp.zeros(n, n - 3)
    S[3:, :] = sp.eye(n - 3)
    for k, (jt, _, _) in enumerate(wheel_specs):
        col = index[joint_q[jt.name]] - 3
        S[0, col] = sp.cos(yaw) * K[0, k] - sp.sin(yaw) * K[1, k]
        S[1, col] = sp.sin(yaw) * K[0, k] + sp.cos(yaw) * K[1, k]
        S[2, col] = K[2, k]
    return S
