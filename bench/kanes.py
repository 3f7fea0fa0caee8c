"""The same robot built with sympy.physics.mechanics' KanesMethod: an independent check of the
engine's dynamics and the anchor of the derivation benchmark.

From a model spec alone (bodies, constraints, S only to pick speeds): generalized speeds
u = q' (n of them), m independent ones u_I = P q' (P picks m rows of S with P S invertible),
the k others dependent through the velocity constraints A(q) u = 0. Each body is a particle at
its centre of mass p_b(q) and, per rotation (I, angle), a massless rigid body turning about
the vertical by that angle (kinetic energy 1/2 I angle'^2, as the spec defines it). No loads.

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


@dataclass
class KaneSystem:
    """KanesMethod's M_K and f_K as functions of (q, u, p), and the speed selection P."""

    model: object
    rows: list[int]  # indices of q' that are the independent speeds u_I
    mass: object  # f(q, u, p) -> M_K (m, m)
    forcing: object  # f(q, u, p) -> f_K (m,)
    seconds: float  # time KanesMethod took for kanes_equations, mass_matrix and forcing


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
    for b, body in enumerate(model.bodies):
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
    kd = [q.diff(t) - u for q, u in zip(qs, us, strict=True)]
    u_ind = [us[i] for i in rows]
    u_dep = [us[i] for i in range(n) if i not in rows]
    kane = me.KanesMethod(N, q_ind=qs, u_ind=u_ind, kd_eqs=kd, u_dependent=u_dep,
                          velocity_constraints=constraints)
    kane.kanes_equations(bodies, [])
    MM, F = kane.mass_matrix, kane.forcing
    seconds = time.perf_counter() - t0
    args = [*qs, *us, *model.p]
    return KaneSystem(model, rows, sp.lambdify(args, MM, "numpy"),
                      sp.lambdify(args, F, "numpy"), seconds)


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
