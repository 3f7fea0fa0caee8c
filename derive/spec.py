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
