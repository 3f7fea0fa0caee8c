"""Model specification: what a robot model file declares, and nothing else.

A model is planar: every body has a centre of mass moving in the horizontal plane and a list
of rotations (inertia about an axis, angle of that axis) whose rates add to the kinetic energy

    T = 1/2 sum_b ( m_b |p_b'|^2 + sum_k I_bk (dangle_bk/dt)^2 ).

Velocity constraints are expressions in the coordinates q and their rates q' that vanish;
they must be linear in q' (A(q) q' = 0). Inputs are declared by the rates they do work on:
input j delivers power tau_j * w_j(q, q'), which gives the input matrix E(q) = (dw/dq')^T.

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
#: Kernel suffixes of an output family that a Bundle may fuse, in the order they are emitted.
BUNDLE_PARTS = ("output", "decoupling", "drift", "det_factors", "det_factors_D_q")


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


@dataclass(frozen=True)
class Body:
    """A rigid body: mass, planar centre-of-mass position p(q), rotations (inertia, angle(q))."""

    name: str
    mass: sp.Expr
    position: tuple[sp.Expr, sp.Expr]
    rotations: tuple[tuple[sp.Expr, sp.Expr], ...] = ()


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
    quantity does). ``subs`` maps the model to the paper's conventions before comparing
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
class Pose:
    """The state [q; eta] of a planar pose and speed: expressions in POSE and the parameters
    (kernel state_from_pose). The model then declares an observable named ``heading``."""

    q: tuple[sp.Expr, ...]
    eta: tuple[sp.Expr, ...]


@dataclass(frozen=True)
class Bundle:
    """A fused kernel ``<family>_<name>``: the kernels ``<family>_<part>`` (parts from
    BUNDLE_PARTS) in one flat vector and one CSE, for every family that has all the parts."""

    name: str
    parts: tuple[str, ...]
    meaning: str


@dataclass(frozen=True)
class Model:
    """A wheeled robot: coordinates, speeds, parameters, bodies, constraints, inputs, outputs.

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
    #: Named reference configurations q (e.g. the paper's initial posture).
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
    #: The state of a planar pose and speed (kernels state_from_pose, heading_turn).
    pose: Pose | None = None
    #: Fused per-family kernels.
    bundles: tuple[Bundle, ...] = ()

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
