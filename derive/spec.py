"""Model specification: what a robot model file declares, and nothing else.

A body is planar (a centre of mass moving in the horizontal plane and a list of rotations:
inertia about a vertical axis, angle of that axis) or spatial (a 3-D centre of mass p(q), an
orientation R(q) from the body frame to the world frame, z up, and an inertia tensor I about
the centre of mass in the body frame). Their rates add to the kinetic energy

    T = 1/2 sum_b ( m_b |p_b'|^2 + sum_k I_bk (dangle_bk/dt)^2 )      (planar body)
    T = 1/2 sum_b ( m_b |p_b'|^2 + w_b^T I_b w_b ),  skew(w_b) = R_b^T R_b'   (spatial body)

and a declared gravity vector g to the potential U = -sum_b m_b g . p_b.

Velocity constraints are expressions in the coordinates q and their rates q' that vanish;
they must be linear in q' (A(q) q' = 0). Wheels rolling on the ground z = 0 add their own
rows, and configuration (holonomic) constraints f(q) = 0 add df/dq q' = 0; each of those
determines one declared dependent coordinate. Inputs are declared by the rates they do work
on: input j delivers power tau_j * w_j(q, q'), which gives the input matrix E(q) = (dw/dq')^T.

Output families are groups of outputs y(q, eta; c) with constants c (a path's centre and
radius, say) that the runtime passes as the kernel argument ``c``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

BOUNDS = ("positive", "nonnegative", "any")

#: The planar pose and speed a Pose maps to the state: position, heading, forward speed,
#: yaw rate (the argument ``pose`` of the kernel state_from_pose, in this order).
pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate = sp.symbols(
    "pose_x pose_y pose_heading pose_speed pose_yaw_rate", real=True)
POSE = (pose_x, pose_y, pose_heading, pose_speed, pose_yaw_rate)


@dataclass(frozen=True)
class Param:
    """A model parameter: symbol name, default value, unit, one-line meaning, sign bound."""

    name: str
    default: float
    unit: str
    meaning: str
    bound: str = "positive"

    def __post_init__(self) -> None:
        if self.bound not in BOUNDS:
            raise ValueError(f"parameter {self.name}: bound {self.bound!r} is not one of {BOUNDS}")
        if isinstance(self.default, bool) or not isinstance(self.default, int | float):
            raise ValueError(f"parameter {self.name}: default {self.default!r} is not a number; "
                             f"give its nominal value in SI units, e.g. Param({self.name!r}, "
                             f"1.0, {self.unit!r}, ...)")

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, real=True)


@dataclass(frozen=True)
class Var:
    """A named variable (coordinate, speed, input or output constant) with unit and meaning."""

    name: str
    unit: str
    meaning: str

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, real=True)


def rot_x(angle) -> sp.Matrix:
    """Elementary rotation by ``angle`` about the x axis (right-handed), 3x3."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle) -> sp.Matrix:
    """Elementary rotation by ``angle`` about the y axis (right-handed), 3x3."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(angle) -> sp.Matrix:
    """Elementary rotation by ``angle`` about the z axis (right-handed, z up), 3x3."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ROTATIONS = {"x": rot_x, "y": rot_y, "z": rot_z}
#: Inertia tensor entries in URDF's order.
INERTIA_ENTRIES = ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


def chain_matrix(chain) -> sp.Matrix:
    """R of a chain of elementary rotations: (("z", a), ("y", b)) -> rot_z(a) rot_y(b).

    A lower-case axis turns about the body's current axis (the factor multiplies on the
    right); an upper-case one ("X", "Y", "Z") about the fixed world axis (on the left).
    """
    R = sp.eye(3)
    for axis, angle in chain:
        if axis in ROTATIONS:
            R = R * ROTATIONS[axis](angle)
        else:
            R = ROTATIONS[axis.lower()](angle) * R
    return R


@dataclass(frozen=True)
class Body:
    """A rigid body: mass, centre-of-mass position p(q) and its rotations.

    Planar: ``position`` (x, y) and ``rotations`` ((inertia, angle(q)), ...) about vertical
    axes. Spatial: ``position`` (x, y, z) in the world frame (z up), ``orientation`` R(q) from
    the body frame to the world frame (a 3x3 matrix or a chain (("z", a), ("y", b), ...)
    meaning rot_z(a) rot_y(b) ...; see :func:`chain_matrix`), ``inertia`` about the centre of
    mass in the body frame, (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) as URDF orders them (checked
    symmetric positive definite at the parameter defaults). A spatial body without
    ``orientation`` is a point mass; one without ``inertia`` has none about its centre.
    """

    name: str
    mass: sp.Expr
    position: tuple
    rotations: tuple[tuple[sp.Expr, sp.Expr], ...] = ()
    orientation: sp.Matrix | tuple | None = None
    inertia: tuple | None = None

    def __post_init__(self) -> None:
        where = f"body {self.name!r}"
        if len(self.position) not in (2, 3):
            raise ValueError(f"{where} position: {len(self.position)} entries; give (x, y) "
                             "for a planar body or (x, y, z) for a spatial one")
        if self.spatial and self.rotations:
            raise ValueError(f"{where}: planar rotations and a spatial position/orientation/"
                             "inertia together; give the orientation and inertia instead")
        if self.inertia is not None and len(self.inertia) != 6:
            raise ValueError(f"{where} inertia: {len(self.inertia)} entries; give six, "
                             f"{INERTIA_ENTRIES}")
        if self.orientation is not None and not isinstance(self.orientation, sp.MatrixBase):
            for item in self.orientation:
                if (not isinstance(item, tuple) or len(item) != 2
                        or str(item[0]).lower() not in ROTATIONS):
                    raise ValueError(f"{where} orientation: {item!r} is not an elementary "
                                     "rotation (axis, angle) with axis one of x, y, z, X, Y, Z")
        if isinstance(self.orientation, sp.MatrixBase) and self.orientation.shape != (3, 3):
            raise ValueError(f"{where} orientation: a {self.orientation.shape} matrix; "
                             "a rotation matrix is 3x3")

    @property
    def spatial(self) -> bool:
        """A body with a 3-D position, an orientation or an inertia tensor."""
        return len(self.position) == 3 or self.orientation is not None or \
            self.inertia is not None

    @property
    def point(self) -> sp.Matrix:
        """The centre of mass as a 3-vector (a planar body's z is 0)."""
        return sp.Matrix([*self.position, *([0] * (3 - len(self.position)))])

    @property
    def rotation(self) -> sp.Matrix | None:
        """R(q), body frame to world frame (None: no orientation)."""
        if self.orientation is None:
            return None
        if isinstance(self.orientation, sp.MatrixBase):
            return sp.Matrix(self.orientation)
        return chain_matrix(self.orientation)

    @property
    def inertia_tensor(self) -> sp.Matrix | None:
        """The symmetric 3x3 inertia tensor about the centre of mass, body frame."""
        if self.inertia is None:
            return None
        ixx, iyy, izz, ixy, ixz, iyz = (sp.sympify(e) for e in self.inertia)
        return sp.Matrix([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


JOINT_KINDS = ("revolute", "continuous", "prismatic", "fixed")
TREE_BASES = ("fixed", "floor")


@dataclass(frozen=True)
class TreeJoint:
    """A joint of a kinematic tree: ``child`` (a body) moves relative to ``parent``.

    The joint frame sits in the parent's frame at ``xyz`` (m), turned by ``rotation`` (a 3x3
    matrix) or else by ``rpy`` (roll, pitch, yaw about fixed x, y, z: R = rot_z(yaw)
    rot_y(pitch) rot_x(roll), URDF's convention); the child's frame is the joint frame
    turned by q about ``axis`` (revolute, continuous) or moved by q along it (prismatic),
    q the coordinate named ``coordinate``. A fixed joint has no coordinate. ``mimic`` =
    (leader joint, multiplier, offset): q = multiplier q_leader + offset, no coordinate of
    its own. One line per joint:

        TreeJoint("elbow", "revolute", "upper_arm", "forearm", xyz=(0, 0, 0.4),
                  axis=(0, 1, 0), coordinate="q2")
    """

    name: str
    kind: str
    parent: str
    child: str
    xyz: tuple = (0, 0, 0)
    rpy: tuple = (0, 0, 0)
    axis: tuple = (0, 0, 1)
    coordinate: str | None = None
    mimic: tuple[str, float, float] | None = None
    rotation: sp.Matrix | None = None

    def __post_init__(self) -> None:
        where = f"joint {self.name!r}"
        if self.kind not in JOINT_KINDS:
            raise ValueError(f"{where}: kind {self.kind!r} is not one of {JOINT_KINDS}")
        for part in ("xyz", "rpy", "axis"):
            if len(getattr(self, part)) != 3:
                raise ValueError(f"{where} {part}: {len(getattr(self, part))} entries; give 3")
        moving = self.kind != "fixed"
        if moving and (self.coordinate is None) == (self.mimic is None):
            raise ValueError(f"{where}: a {self.kind} joint names its coordinate "
                             "(coordinate='q1') or the joint it mimics (mimic=(leader, "
                             "multiplier, offset)), one of the two")
        if not moving and (self.coordinate is not None or self.mimic is not None):
            raise ValueError(f"{where}: a fixed joint has no coordinate and mimics nothing")

    @property
    def origin(self) -> tuple[sp.Matrix, sp.Matrix]:
        """(R, p): the joint frame in the parent's frame."""
        if self.rotation is not None:
            R = sp.Matrix(self.rotation)
        else:
            roll, pitch, yaw = (sp.sympify(a) for a in self.rpy)
            R = rot_z(yaw) * rot_y(pitch) * rot_x(roll)
        return R, sp.Matrix([sp.sympify(e) for e in self.xyz])

    @property
    def unit_axis(self) -> sp.Matrix:
        return sp.Matrix([sp.sympify(e) for e in self.axis])


@dataclass(frozen=True)
class TreeBody:
    """A rigid body of a kinematic tree: mass (kg), centre of mass (m) and the inertia tensor
    about it (kg m^2; Ixx, Iyy, Izz, Ixy, Ixz, Iyz), both in the body's frame (the frame of
    the joint that moves it)."""

    name: str
    mass: sp.Expr
    com: tuple = (0, 0, 0)
    inertia: tuple = (0, 0, 0, 0, 0, 0)

    def __post_init__(self) -> None:
        if len(self.com) != 3 or len(self.inertia) != 6:
            raise ValueError(f"body {self.name!r}: com takes 3 entries, inertia 6 "
                             f"{INERTIA_ENTRIES}")

    @property
    def inertia_tensor(self) -> sp.Matrix:
        ixx, iyy, izz, ixy, ixz, iyz = (sp.sympify(e) for e in self.inertia)
        return sp.Matrix([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


@dataclass(frozen=True)
class KinematicTree:
    """Bodies joined by joints, the dynamics' input for articulated robots
    (derive/mechanics/tree/). ``root`` is fixed in the world (base "fixed") or moves on the
    floor (base "floor": its frame at (x, y, ``height``) turned by yaw about the vertical,
    x, y, yaw the model's first three coordinates, named in ``base_coordinates``).
    ``joints`` list every parent before its children."""

    base: str
    root: str
    bodies: tuple[TreeBody, ...]
    joints: tuple[TreeJoint, ...]
    height: sp.Expr = sp.S.Zero
    base_coordinates: tuple[str, str, str] = ("x", "y", "yaw")

    def __post_init__(self) -> None:
        if self.base not in TREE_BASES:
            raise ValueError(f"tree base {self.base!r} is not one of {TREE_BASES}")
        known = {self.root}
        names = {b.name for b in self.bodies}
        for j in self.joints:
            if j.parent not in known:
                raise ValueError(f"joint {j.name!r}: parent {j.parent!r} is not the root or "
                                 "the child of an earlier joint; list parents first")
            if j.child in known:
                raise ValueError(f"joint {j.name!r}: body {j.child!r} already has a parent")
            known.add(j.child)
        missing = sorted(names - known)
        if missing:
            raise ValueError(f"body {missing[0]!r} is not joined to the tree; add its joint")

    def body(self, name: str) -> TreeBody | None:
        return next((b for b in self.bodies if b.name == name), None)


@dataclass(frozen=True)
class Wheel:
    """A wheel rolling without slipping on the ground plane z = 0.

    ``body`` names the Body that is the wheel (a spatial body with an orientation: its angular
    velocity gives the contact point's velocity), ``centre`` (x, y, z)(q) the wheel centre in
    the world frame, ``axis`` the spin-axis direction (x, y, z)(q) in the world frame (any
    length, never vertical), ``radius`` the rim's radius. The contact point is the rim's
    lowest point, P = centre + radius * d with d the unit downward direction in the wheel
    plane; it has zero velocity along the wheel (longitudinal row) and across it (lateral
    row), and its height P_z = 0 is a configuration constraint unless it holds identically.
    """

    name: str
    body: str
    centre: tuple
    axis: tuple
    radius: sp.Expr

    def __post_init__(self) -> None:
        for part in ("centre", "axis"):
            if len(getattr(self, part)) != 3:
                raise ValueError(f"wheel {self.name!r} {part}: {len(getattr(self, part))} "
                                 "entries; give (x, y, z) in the world frame")


@dataclass(frozen=True)
class ReportName:
    """A named sub-expression for the report only (kernels never see it), e.g. c = r/(2b).

    ``definition`` may use earlier names. With ``eliminates`` (a coordinate or parameter
    name) the report solves the definition for that symbol and substitutes, which is exact
    and finds the name wherever it hides (r = 2 b c); otherwise the definition is replaced
    where it occurs literally (a sum, a factor or a power of it).
    """

    name: str
    tex: str
    definition: sp.Expr
    meaning: str
    eliminates: str = ""

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, real=True)


@dataclass(frozen=True)
class PaperStatement:
    """What a paper prints for one numbered equation, and how to compare it with the derivation.

    ``quantity`` names a derived quantity (see derive/emit/paper.py, QUANTITIES); ``printed``
    is the paper's expression in the model's symbols (None: the model does not derive it, and
    ``note`` says why). ``relation``: "equal" (exact), "proportional" (the paper states the
    quantity up to a factor; derived = scale x printed is checked, and a state-dependent
    ratio is a difference), "factor" (printed vanishes exactly where a factor of the derived
    quantity does), "reading" (equal to the project's reading of a garbled or unprinted
    equation, derive/emit/paper.py), "differs" (printed None: the project does otherwise).
    ``subs`` maps the model to the paper's conventions before comparing
    (applied to the derived side, e.g. d0 = 0 or a1 as a function of the state).
    """

    paper: str
    eq: str
    quantity: str
    printed: sp.Expr | sp.Matrix | None
    note: str = ""
    relation: str = "equal"
    subs: tuple[tuple[str, sp.Expr], ...] = ()
    scale: sp.Expr = sp.Integer(1)
    #: LaTeX of the printed form as the paper writes it, when ``printed`` (the same in the
    #: model's symbols) is too long for the table.
    display: str = ""


@dataclass(frozen=True)
class Output:
    """One output y(q, eta; c, p) with its name, meaning and the paper's equation number."""

    name: str
    expr: sp.Expr
    meaning: str
    paper: str = ""


@dataclass(frozen=True)
class OutputFamily:
    """Outputs analysed together: their decoupling matrix Phi and its determinant.

    ``operational_space`` also emits the operational-space inertia and bias (Mbar, Vbar) of
    paper 001 eq. (24); it needs a square Phi whose outputs depend on q only.
    """

    name: str
    meaning: str
    outputs: tuple[Output, ...]
    constants: tuple[Var, ...] = ()
    paper: str = ""
    operational_space: bool = False
    #: A subset of the model's speeds (names): Phi is then the square block dh/dq S[:, speeds],
    #: a velocity map such as paper 001 eq. (4); no torque kernels are emitted for it.
    speeds: tuple[str, ...] = ()
    #: Substitutions under which the family is also analysed (e.g. L = 0, paper 000 eq. 23).
    special_cases: tuple[tuple[str, dict[str, float]], ...] = ()
    #: Named sub-expressions the report writes this family's results in (after the model's).
    report_names: tuple[ReportName, ...] = ()
    #: Simplifications the derivation makes for this family (a constant held over a control
    #: period, a branch chosen), one sentence each; the report states them beside the drift
    #: and det Phi. Report prose: ``$...$`` is LaTeX math.
    simplifications: tuple[str, ...] = ()
    #: The physical meaning of singular sets: (a factor of det Phi, up to a constant; one
    #: sentence), printed beside that factor in the report.
    singular_meanings: tuple[tuple[sp.Expr, str], ...] = ()


@dataclass(frozen=True)
class Observable:
    """A named scalar of the state the runtime reads (heading, forward speed, a length):
    an expression in q, eta and p (abbreviations allowed), emitted in the kernel observables."""

    name: str
    expr: sp.Expr
    unit: str
    meaning: str


@dataclass(frozen=True)
class Point:
    """A named planar point (x(q, p), y(q, p)), e.g. the axle centre or an arm tip; emitted in
    the kernel observables as entries ``<name>_x``, ``<name>_y``."""

    name: str
    x: sp.Expr
    y: sp.Expr
    meaning: str


@dataclass(frozen=True)
class Polyline:
    """A line of world points (x, y, z)(q, p) drawn in the posture figure (issue 29, item
    5): ``kind`` "link" (a link as the segment between two joint origins) or "base" (a
    closed outline: the base's footprint, a wheel). Emitted as the kernels
    ``posture_links`` and ``posture_base``, one block of shape (points, 3) per line."""

    name: str
    points: tuple[tuple[sp.Expr, sp.Expr, sp.Expr], ...]
    kind: str = "link"


@dataclass(frozen=True)
class Pose:
    """The state [q; eta] of a planar pose and speed: expressions in POSE and the parameters
    (kernel state_from_pose). The model then declares an observable named ``heading``."""

    q: tuple[sp.Expr, ...]
    eta: tuple[sp.Expr, ...]


@dataclass(frozen=True)
class JointRow:
    """One joint of an imported robot as its file gives it, for the report's joint and inertia
    tables (derive/urdf/model.py fills them): the joint frame in the parent body's frame
    (``xyz`` [m], roll-pitch-yaw ``rpy`` [rad], fixed joints welded in), the axis in the
    joint frame, the coordinate it moves, and the child body's centre of mass in the child's
    frame [m]. A floating or floor base is a row of kind "floor" from parent "world"."""

    name: str
    kind: str
    parent: str
    child: str
    coordinate: str
    axis: tuple
    xyz: tuple
    rpy: tuple
    com: tuple


@dataclass(frozen=True)
class Model:
    """A wheeled robot: coordinates, speeds, parameters, bodies, constraints, inputs, outputs.

``constraints`` may be () when wheels (or nothing) constrain the robot: with no velocity
constraint, wheel and configuration constraint at all (a fixed-base arm) S = I and the
speeds are the coordinate rates.

    ``null_space`` is the paper's choice of S(q) (n x m, q' = S(q) eta); when it is None the
    engine computes a basis. ``frame_angle`` is the heading of the platform frame in which body
    velocities are expressed before squaring, which keeps the heading out of S^T M S.
    """

    name: str
    title: str
    source: str
    coordinates: tuple[Var, ...]
    speeds: tuple[Var, ...]
    inputs: tuple[Var, ...]
    params: tuple[Param, ...]
    bodies: tuple[Body, ...]
    constraints: tuple[sp.Expr, ...]
    actuated_rates: tuple[sp.Expr, ...]
    null_space: sp.Matrix | None = None
    frame_angle: sp.Expr | None = None
    #: Named functions of q, e.g. the heading phi = c (theta_r - theta_l); expressions may use the
    #: symbol, the engine differentiates through it and kernels compute it first.
    abbreviations: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()
    outputs: tuple[OutputFamily, ...] = ()
    conventions: str = ""
    #: Named reference configurations q (e.g. the paper's initial posture). One named
    #: "reference" (default q = 0) is where a wheel's square roots take their sign and the
    #: configuration constraints are first solved for the dependent coordinates.
    configurations: dict[str, tuple[float, ...]] = field(default_factory=dict)
    #: LaTeX names of symbols whose SymPy default reads wrongly (th1 -> \theta_1).
    tex_names: dict[str, str] = field(default_factory=dict)
    #: Angles printed as c_{..}, s_{..} in the report: symbol name -> index label.
    angle_labels: dict[str, str] = field(default_factory=dict)
    #: Named sub-expressions of the report (the paper's abbreviations), in dependency order.
    report_names: tuple[ReportName, ...] = ()
    #: What the papers print, checked against the derivation (the report's agreement table).
    paper: tuple[PaperStatement, ...] = ()
    #: The model in words, for the report's summary page.
    summary: str = ""
    #: What the runtime reads of the state (Observable and Point), kernel observables.
    observables: tuple[Observable | Point, ...] = ()
    #: The robot as lines for the posture figure (kernels posture_links, posture_base).
    drawing: tuple[Polyline, ...] = ()
    #: The state of a planar pose and speed (kernels state_from_pose, heading_turn).
    pose: Pose | None = None
    #: Wheels rolling without slipping on the ground plane (rows of A derived by the engine).
    wheels: tuple[Wheel, ...] = ()
    #: World gravity vector, e.g. (0, 0, -g) with g a parameter: U = -sum m g . p.
    gravity: tuple | None = None
    #: Configuration constraints f(q) = 0 (each also gives the velocity row df/dq q' = 0).
    holonomic: tuple[sp.Expr, ...] = ()
    #: Coordinate names the configuration constraints (with the wheels' contact heights)
    #: determine, one per constraint.
    dependent: tuple[str, ...] = ()
    #: An imported robot's joints (derive/urdf), shown as the report's joint table.
    joints: tuple[JointRow, ...] = ()
    #: The kinematic tree of an articulated robot (joints, bodies, base). With it and no body
    #: of nonzero mass in ``bodies``, M, V, G and the reduced forms come from recursions over
    #: the tree with named intermediates (derive/mechanics/tree/); ``bodies`` then only carry
    #: what wheels need. With massive bodies too, the bodies give the dynamics (expressions)
    #: and the tree the forward-dynamics kernel's recursive candidates.
    tree: KinematicTree | None = None

    @property
    def tree_dynamics(self) -> bool:
        """Whether the dynamics come from the tree (the ``tree`` field's comment)."""
        return self.tree is not None and all(sp.sympify(b.mass) == 0 for b in self.bodies)

    @property
    def q(self) -> sp.Matrix:
        return sp.Matrix([v.symbol for v in self.coordinates])

    @property
    def qd(self) -> sp.Matrix:
        return sp.Matrix([rate(v.symbol) for v in self.coordinates])

    @property
    def eta(self) -> sp.Matrix:
        return sp.Matrix([v.symbol for v in self.speeds])

    @property
    def p(self) -> sp.Matrix:
        return sp.Matrix([prm.symbol for prm in self.params])

    def jacobian(self, X: sp.Matrix) -> sp.Matrix:
        """dX/dq through the abbreviations: dX/dq_i + sum_a dX/da da/dq_i."""
        X = sp.Matrix(X)
        J = X.jacobian(self.q)
        for sym, expr in self.abbreviations:
            if X.has(sym):
                J += X.diff(sym).reshape(len(X), 1) * sp.Matrix([expr]).jacobian(self.q)
        return J

    def expand_abbreviations(self, expr):
        """The expression in q alone (abbreviations substituted, last declared first)."""
        for sym, value in reversed(self.abbreviations):
            expr = expr.subs(sym, value)
        return expr


def rate(symbol: sp.Symbol) -> sp.Symbol:
    """The symbol of the time derivative of a coordinate: ``x0`` -> ``x0_dot``."""
    return sp.Symbol(f"{symbol.name}_dot", real=True)


def symbols(vars_: tuple[Var, ...] | tuple[Param, ...]) -> tuple[sp.Symbol, ...]:
    """The SymPy symbols of declared variables or parameters, in declaration order."""
    return tuple(v.symbol for v in vars_)
