"""The same robot built with sympy.physics.mechanics' KanesMethod: an independent check of the
engine's dynamics and the anchor of the derivation benchmark.

From a model spec alone (bodies, constraints, S only to pick speeds): generalized speeds
u = q' (n of them), m independent ones u_I = P q' (P picks m rows of S with P S invertible),
the k others dependent through the velocity constraints A(q) u = 0. Each planar body is a
particle at its centre of mass p_b(q) and, per rotation (I, angle), a massless rigid body
turning about the vertical by that angle (kinetic energy 1/2 I angle'^2, as the spec defines
it). A spatial body is a rigid body with its frame oriented by R(q) (a chain of elementary
rotations as successive axis rotations, a matrix explicitly) and its inertia dyadic; gravity
is a force m g at each centre of mass. A wheel's rows are built here from mechanics' own
points: the rim's lowest point P = C + r d (d the unit downward direction in the wheel plane),
fixed in the wheel's frame, has v_P = v_C + w x (P - C) with no component along the wheel or
across it; a configuration constraint f(q) = 0 enters by its time derivative.

KanesMethod's dynamic equations read M_d u' = f_d (m rows, M_d of shape (m, n): Kane's
mass_matrix without the differentiated constraints). With u' = q'' = S eta' + S' eta and the
rows projected on eta through T = P S, the engine's reduced equations are
    M' = T^T M_d S,   V' = T^T (M_d S' eta - f_d).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

_T = me.dynamicsymbols._t


@dataclass
class KaneSystem:
    """KanesMethod's M_K and f_K as functions of (q, u, p), and the speed selection P."""

    model: object
    rows: list[int]  # indices of q' that are the independent speeds u_I
    mass: object  # f(q, u, p) -> M_K (m, m)
    forcing: object  # f(q, u, p) -> f_K (m,)
    seconds: float  # time KanesMethod took for kanes_equations, mass_matrix and forcing
    mass_expr: sp.Matrix | None = None  # M_K in plain symbols (q, u, p)
    forcing_expr: sp.Matrix | None = None  # f_K in plain symbols


def anchor_ops(sys_: KaneSystem) -> dict[str, int]:
    """Operations of KanesMethod's M_K, f_K and both after sympy.cse (count_ops of the
    temporaries and the reduced entries: the measure nhgen's manifest gives per kernel)."""

    def ops(exprs):
        repl, red = sp.cse(list(exprs), symbols=sp.numbered_symbols("_k"), order="canonical")
        return int(sp.count_ops([v for _, v in repl] + list(red)))

    M, F = sys_.mass_expr, sys_.forcing_expr
    return {"mass": ops(M), "forcing": ops(F), "both": ops([*M, *F])}


def independent_rows(model, S: sp.Matrix) -> list[int]:
    """m rows of S forming a matrix invertible at a random point (greedy by numeric rank)."""
    rng = np.random.default_rng(3)
    point = {s: rng.uniform(-1.5, 1.5) for s in model.q}
    point.update({prm.symbol: prm.default if prm.default else 0.3 for prm in model.params})
    Sn = np.array(model.expand_abbreviations(S).subs(point).evalf().tolist(), dtype=float)
    rows: list[int] = []
    for i in range(Sn.shape[0]):
        if np.linalg.matrix_rank(Sn[rows + [i]]) == len(rows) + 1:
            rows.append(i)
        if len(rows) == Sn.shape[1]:
            break
    return rows


def build(model, S: sp.Matrix) -> KaneSystem:
    """KanesMethod on the model's bodies and constraints (module docstring)."""
    n = len(model.q)
    t = me.dynamicsymbols._t
    qs = me.dynamicsymbols(f"kq0:{n}")
    us = me.dynamicsymbols(f"ku0:{n}")
    to_q = dict(zip(model.q, qs, strict=True))
    to_u = dict(zip(model.qd, us, strict=True))

    def in_q(e):
        return sp.sympify(model.expand_abbreviations(sp.sympify(e))).xreplace(to_q)

    rows = independent_rows(model, S)
    t0 = time.perf_counter()
    N = me.ReferenceFrame("N")
    origin = me.Point("O")
    origin.set_vel(N, 0)
    bodies = []
    to_speed = {q.diff(t): u for q, u in zip(qs, us, strict=True)}
    frames = {}
    for b, body in enumerate(model.bodies):
        if body.spatial:
            bodies.append(_spatial_body(b, body, N, origin, in_q, to_speed, frames))
            continue
        P = origin.locatenew(f"P{b}", in_q(body.position[0]) * N.x + in_q(body.position[1]) * N.y)
        P.set_vel(N, P.pos_from(origin).dt(N).xreplace(to_speed))
        bodies.append(me.Particle(f"m{b}", P, in_q(body.mass)))
        for k, (inertia, angle) in enumerate(body.rotations):
            B = N.orientnew(f"B{b}_{k}", "Axis", (in_q(angle), N.z))
            w = B.ang_vel_in(N).to_matrix(N)[2].xreplace(to_speed)
            B.set_ang_vel(N, w * N.z)
            bodies.append(me.RigidBody(f"I{b}_{k}", origin, B, 0,
                                       (me.inertia(B, 0, 0, in_q(inertia)), origin)))
    A = model.expand_abbreviations(sp.Matrix([sp.sympify(c) for c in model.constraints]))
    constraints = [sp.sympify(c).xreplace(to_u).xreplace(to_q) for c in A]
    for w in model.wheels:
        constraints += _wheel_rows(model, w, N, origin, in_q, to_speed, frames)
    for f in model.holonomic:
        constraints.append(in_q(f).diff(t).xreplace(to_speed))
    constraints = _independent(constraints, qs, us, model, n - len(rows))
    loads = []
    if model.gravity is not None:
        g = sum((in_q(e) * ax for e, ax in zip(model.gravity, (N.x, N.y, N.z), strict=True)),
                me.Vector(0))
        loads = [(bd.masscenter, bd.mass * g) for bd in bodies if bd.mass != 0]
    kd = [q.diff(t) - u for q, u in zip(qs, us, strict=True)]
    u_ind = [us[i] for i in rows]
    u_dep = [us[i] for i in range(n) if i not in rows]
    kane = me.KanesMethod(N, q_ind=qs, u_ind=u_ind, kd_eqs=kd, u_dependent=u_dep,
                          velocity_constraints=constraints)
    kane.kanes_equations(bodies, loads)
    MM, F = kane.mass_matrix, kane.forcing
    seconds = time.perf_counter() - t0
    args = [*qs, *us, *model.p]
    plain = {f: sp.Symbol(f"_{f.func.__name__}", real=True) for f in (*qs, *us)}
    return KaneSystem(model, rows, sp.lambdify(args, MM, "numpy"),
                      sp.lambdify(args, F, "numpy"), seconds, MM.xreplace(plain),
                      F.xreplace(plain))


def _frame(name: str, body, N, in_q, to_speed):
    """The body's frame, N.dcm(B) = R(q): a chain by successive axis rotations (clean angular
    velocities), a matrix explicitly; angular velocity in the speeds u."""
    chain = body.orientation
    if isinstance(chain, tuple) and all(ax in "xyz" for ax, _ in chain):
        F = N
        for k, (ax, angle) in enumerate(chain):
            G = me.ReferenceFrame(f"{name}_{k}")
            G.orient_axis(F, getattr(F, ax), in_q(angle))
            G.set_ang_vel(F, G.ang_vel_in(F).xreplace(to_speed))
            F = G
        return F
    B = me.ReferenceFrame(name)
    B.orient_explicit(N, body.rotation.applyfunc(in_q))
    B.set_ang_vel(N, B.ang_vel_in(N).xreplace(to_speed))
    return B


def _spatial_body(b: int, body, N, origin, in_q, to_speed, frames):
    """A particle (no orientation or inertia) or a rigid body at the centre of mass."""
    pos = sum((in_q(e) * ax for e, ax in zip(body.point, (N.x, N.y, N.z), strict=True)),
              me.Vector(0))
    P = origin.locatenew(f"P{b}", pos)
    P.set_vel(N, P.pos_from(origin).dt(N).xreplace(to_speed))
    if body.orientation is None:
        return me.Particle(f"m{b}", P, in_q(body.mass))
    B = frames[body.name] = _frame(f"B{b}", body, N, in_q, to_speed)
    inertia = (body.inertia_tensor if body.inertia is not None else sp.zeros(3)).applyfunc(in_q)
    dyadic = me.inertia(B, inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1],
                        inertia[1, 2], inertia[0, 2])
    return me.RigidBody(f"R{b}", P, B, in_q(body.mass), (dyadic, P))


def _wheel_rows(model, w, N, origin, in_q, to_speed, frames) -> list:
    """v_P . (longitudinal, lateral) = 0 for the rim's lowest point P (module docstring)."""
    B = frames[w.body]
    C = origin.locatenew(f"C_{w.name}",
                         sum((in_q(e) * ax for e, ax in zip(w.centre, (N.x, N.y, N.z),
                                                            strict=True)), me.Vector(0)))
    C.set_vel(N, C.pos_from(origin).dt(N).xreplace(to_speed))
    a = sum((in_q(e) * ax for e, ax in zip(w.axis, (N.x, N.y, N.z), strict=True)), me.Vector(0))
    # d = (a_z a - |a|^2 e_z) / (|a| h), h = |a x e_z|; the square roots in real symbols
    # (sqrt(cos^2) = |cos|) on the branch they have at q = 0 (the engine's convention: a
    # wheel keeps the side of the upright it starts on; past a quarter turn of lean it
    # would be under the floor)
    a_z = a & N.z
    down = a_z * a - (a & a) * N.z

    def root(square):
        real = {f: sp.Dummy(real=True) for f in square.atoms(sp.Function) if f.args == (_T,)}
        at_zero = {v: 0 for v in real.values()} | {p.symbol: p.default for p in model.params}
        out = sp.sqrt(sp.factor(sp.trigsimp(sp.expand(square.xreplace(real))))).replace(
            sp.Abs, lambda x: x if x.xreplace(at_zero) >= 0 else -x)
        return out.xreplace({v: k for k, v in real.items()})

    d = down / (root(a & a) * root((a ^ N.z) & (a ^ N.z)))
    P = C.locatenew(f"P_{w.name}", in_q(w.radius) * d)
    vP = P.v2pt_theory(C, N, B)
    along, across = a ^ N.z, N.z ^ (a ^ N.z)
    return [sp.trigsimp((vP & along).xreplace(to_speed)),
            sp.trigsimp((vP & across).xreplace(to_speed))]


def _independent(rows: list, qs: list, us: list, model, count: int) -> list:
    """The first ``count`` rows that are independent at a random state (wheels on one axle
    repeat a row)."""
    rng = np.random.default_rng(5)
    vals = {s: sp.Float(rng.uniform(-1.2, 1.2)) for s in [*qs, *us]}
    vals.update({prm.symbol: sp.Float(prm.default) for prm in model.params})
    keep, mat = [], np.zeros((0, len(us)))
    for row in rows:
        grad = np.array([[float(sp.diff(row, u).xreplace(vals)) for u in us]])
        trial = np.vstack([mat, grad])
        if np.linalg.matrix_rank(trial, tol=1e-9) > mat.shape[0]:
            keep.append(row)
            mat = trial
        if len(keep) == count:
            break
    return keep


def reduced(sys_: KaneSystem, S: sp.Matrix, q: np.ndarray, eta: np.ndarray,
            p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(M', V') at one state from KanesMethod's equations (module docstring)."""
    model = sys_.model
    eta_sym = list(model.eta)
    Sfull = model.expand_abbreviations(S)
    point = dict(zip(model.q, q, strict=True))
    point.update(zip(model.p, p, strict=True))
    point.update(zip(eta_sym, eta, strict=True))
    Sn = np.array(Sfull.subs(point).evalf().tolist(), dtype=float)
    qs = list(model.q)
    Sdot_eta = (Sfull * sp.Matrix(eta_sym)).jacobian(qs) * (Sfull * sp.Matrix(eta_sym))
    sde = np.array(Sdot_eta.subs(point).evalf().tolist(), dtype=float).ravel()
    u = Sn @ eta
    args = [*q, *u, *p]
    MK = np.atleast_2d(np.array(sys_.mass(*args), dtype=float))
    fK = np.array(sys_.forcing(*args), dtype=float).ravel()
    m = len(sys_.rows)
    T = Sn[sys_.rows]
    order = sys_.rows + [i for i in range(len(q)) if i not in sys_.rows]  # Kane: [u_I, u_D]
    Md, fd = MK[:m], fK[:m]  # the dynamic rows (the others: differentiated constraints)
    return T.T @ Md @ Sn[order], T.T @ (Md @ sde[order] - fd)
