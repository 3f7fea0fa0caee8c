"""The forward-dynamics kernel's reduced mass matrix M' = S^T M S by the composite-rigid-body
algorithm, for models whose bodies hang on chains of elementary rotations (the frames of
derive/mechanics/newton_euler.py).

The derivation's M' (lagrangian.py, reduced.py) is one expanded expression per entry; where
a platform carries an arm, the platform rows see every body's inertia through every joint
(mobile_ur5: about 1300 operations per wheel entry, 1750 after CSE). The same matrix follows
from the subtrees' composite inertias (Featherstone, Rigid Body Dynamics Algorithms, ch. 6;
Walker and Orin 1982), which is what the kernel evaluates instead; tests/engine/
test_composite_inertia.py checks the two agree.

Frames and factors as in newton_euler.py: frame c follows its parent by the offset d (parent
coordinates) and the elementary rotation rot_e(a), a a function of q with rate
a' = a_c eta (a_c = da/dq S, a row); the root frame is world-aligned at t(q), t' = J_t eta
(J_t = dt/dq S).

Composite of the subtree of frame c, in its coordinates about its origin: mass m_c, first
moment h_c, rotational inertia I_c. A body (mass m, inertia I about its centre at d_K) adds
(m, m d_K, I + m (|d_K|^2 1 - d_K d_K^T)); a child (offset d, rotation R) adds

    m_c += m',   h_c += m' d + R h',
    I_c += R I' R^T + m' (|d|^2 1 - d d^T) + 2 (d . R h') 1 - (R h') d^T - d (R h')^T.

A unit rate of factor l turns its subtree about frame l's origin: momentum f = e x h_l,
moment n = I_l e. Carried to the parent (f <- R f, n <- R n + d x R f, as the Newton-Euler
wrenches), it pairs with each ancestor factor k: M_kl = e_k . n (frame k), M_ll = e . I_l e,
and at the root with the translation: t-column f. So, with m_0 the total mass,

    M' = sum_{k <= l} M_kl (a_k^T a_l + a_l^T a_k) / (1 + [k = l])
         + m_0 J_t^T J_t + sum_l (J_t^T f_l a_l + a_l^T f_l^T J_t).
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.newton_euler import (
    axis_vector,
    body_chains,
    offsets,
    seen_from_first_frame,
)
from derive.mechanics.planar import canon
from derive.mechanics.tree.named import Definitions
from derive.spec import ROTATIONS


def _symmetric(named: Definitions, X: sp.Matrix) -> sp.Matrix:
    """X (symmetric 3x3) with its six distinct compound entries named."""
    upper = named(sp.Matrix([X[i, j] for i in range(3) for j in range(i, 3)]))
    ij = [(i, j) for i in range(3) for j in range(i, 3)]
    at = {p: v for p, v in zip(ij, upper, strict=True)}
    return sp.Matrix(3, 3, lambda i, j: at[(min(i, j), max(i, j))])


def _moment(d: sp.Matrix, h: sp.Matrix, mass: sp.Expr) -> sp.Matrix:
    """The inertia about a point at -d of a subtree with first moment h and mass ``mass``,
    less its inertia about its own origin (the parallel-axis terms of the module docstring)."""
    one = sp.eye(3)
    return (mass * (d.dot(d) * one - d * d.T) + 2 * d.dot(h) * one - h * d.T - d * h.T)


def steps(model, S: sp.Matrix) -> tuple[list, sp.Matrix] | None:
    """(definitions, M' (m, m)): the algorithm of the module docstring as straight-line code
    (symbols ``_cr<i>``), None where newton_euler.offsets is."""
    found = offsets(model)
    if found is None:
        return None
    t, edges, com = found
    chains = body_chains(model)
    m = len(model.eta)
    named = Definitions("_cr")
    zero = sp.zeros(3, 1)
    comp: dict[tuple, tuple] = {}

    def add(chain: tuple, mass, h: sp.Matrix, inertia: sp.Matrix) -> None:
        m0, h0, i0 = comp.get(chain, (sp.S.Zero, zero, sp.zeros(3, 3)))
        comp[chain] = (m0 + mass, h0 + h, i0 + inertia)

    nodes = {()}
    for b in model.bodies:
        chain = chains[b.name]
        nodes |= {chain[:j] for j in range(len(chain) + 1)}
        mass, d = sp.sympify(b.mass), com[b.name]
        inertia = (b.inertia_tensor if b.inertia_tensor is not None and b.orientation
                   else sp.zeros(3, 3))
        add(chain, mass, mass * d, inertia + _moment(d, zero, mass))
    deepest_first = sorted(nodes, key=lambda c: (-len(c), sp.default_sort_key(c)))
    for chain in deepest_first:  # children before parents
        mass, h, inertia = comp.get(chain, (sp.S.Zero, zero, sp.zeros(3, 3)))
        comp[chain] = (mass, named(h), _symmetric(named, inertia))
        if not chain:
            continue
        axis, angle = chain[-1]
        R, d = ROTATIONS[axis](angle), edges[chain]
        mass, h, inertia = comp[chain]
        hr = R * h
        add(chain[:-1], mass, mass * d + hr, R * inertia * R.T + _moment(d, hr, mass))

    def rate(x) -> sp.Matrix:  # da/dq S, a row
        return model.jacobian(sp.Matrix([x])) * S

    rates = {c: rate(c[-1][1]) for c in nodes if c}
    none = sp.zeros(1, m)
    Jt = model.jacobian(t) * S
    moving = Jt != sp.zeros(*Jt.shape)
    # the translation seen from each first frame, R^T t' (a mobile base's yaw cancels)
    seen = {c: seen_from_first_frame(c, Jt) for c in nodes if len(c) == 1}
    Mr = (comp[()][0] * (Jt.T * Jt)).applyfunc(canon) if moving else sp.zeros(m, m)
    for joint in deepest_first:
        if not joint or rates[joint] == none:
            continue
        _, h, inertia = comp[joint]
        e = axis_vector(joint[-1][0])
        f, n = e.cross(h), inertia * e
        a_l = rates[joint]
        Mr += e.dot(n) * (a_l.T * a_l)
        c = joint
        while len(c) > 1 or (c and moving):
            if len(c) == 1:  # the first frame: pairs with the translation, nothing above
                tl = seen[c].T * f * a_l
                Mr += tl + tl.T
                break
            axis, angle = c[-1]
            R, d = ROTATIONS[axis](angle), edges[c]
            c = c[:-1]
            if not moving and all(rates[c[:j]] == none for j in range(1, len(c) + 1)):
                break  # nothing above moves
            f = named(R * f)
            n = named(R * n + d.cross(f))
            if rates[c] != none:
                M_kl = axis_vector(c[-1][0]).dot(n)
                Mr += M_kl * (rates[c].T * a_l + a_l.T * rates[c])
    return named.items, Mr
