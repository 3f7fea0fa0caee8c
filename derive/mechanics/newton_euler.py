"""The velocity and gravity terms V' + G' of the forward-dynamics kernel by the recursive
Newton-Euler algorithm, for models whose bodies hang on chains of elementary rotations.

The report's V (Christoffel form, lagrangian.py) and V' are one expanded expression per entry:
sums over pairs of speeds of trigonometric coefficients, O(n^3) terms, the bulk of a long
arm's kernel (the UR5's V + G is about 1200 operations after CSE). The same forces follow
body by body in O(n) (Featherstone, Rigid Body Dynamics Algorithms, ch. 5; Luh, Walker and
Paul 1980), which is what the kernel evaluates instead; the derivation and the report keep
their V, V' (tests/engine/test_newton_euler.py checks the two agree).

Frames. A body's orientation is a chain of elementary rotations about body axes, R = rot_1
rot_2 ... rot_K (derive/spec.py), a factor by a sum of angles split into one factor per term
(rot_e(a + b) = rot_e(a) rot_e(b): spatial_mm's forearm turns by th2 + th3 and so meets its
upper arm's th2), R_j the product of the first j. Its centre of mass is written, exactly, as

    p = t(q) + sum_{j=0..K} R_j d_j,

t the translation common to every body (the base's x, y; zero for a fixed base) and d_j
constant offsets: frame j's pivot for factor j+1 is o_{j+1} = o_j + R_j d_j, o_0 = t, and
the centre of mass sits at o_K + R_K d_K. The d_j are found by matching coefficients of
the product form (trigform.product_form) of p - t - sum R_j d_j, bodies with shorter chains
first so that bodies on the same chain prefix share its offsets; where no such d_j exist
(a chain that skips a joint its point moves with) :func:`bias` returns None and the kernel
keeps V' + G' (derive/emit/kernels.py also keeps it where it is the shorter code).

Recursion along q' = S eta with eta' = 0 (the velocity-product part; D x = dx/dq S eta), in
frame coordinates, gravity entered as an upward acceleration of the root (a_0 = D t' - g):

    forward, factor rot = rot_e(a) after offset d:   w' = rot^T w + e a',
        alpha' = rot^T alpha + (rot^T w) x e a' + e D a',
        acc'   = rot^T (acc + alpha x d + w x (w x d));
    each body (mass m, tensor I about its centre, offset d_K):
        f = m (acc + alpha x d_K + w x (w x d_K)),   n = I alpha + w x I w + d_K x f;
    backward, deepest frame first:  Q += (da/dq S)^T (e . N),
        F_parent += rot F,   N_parent += rot N + d x (rot F);   at the root Q += (dt/dq S)^T F.

Q = S^T (M S' eta + V + G) = V' + G' (the kernel's forward dynamics, derive/emit/kernels.py).
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.planar import canon
from derive.mechanics.tree.named import Definitions, resolve
from derive.mechanics.trigform import product_form
from derive.spec import ROTATIONS


def axis_vector(axis: str) -> sp.Matrix:
    return sp.eye(3)[:, "xyz".index(axis)]


def body_chains(model) -> dict[str, tuple] | None:
    """{body: its chain} when every body is spatial with a chain of body-axis rotations (or
    no orientation: the root frame), else None."""
    out = {}
    for b in model.bodies:
        if not b.spatial or isinstance(b.orientation, sp.MatrixBase):
            return None
        chain = tuple(b.orientation or ())
        if any(axis not in ROTATIONS for axis, _ in chain):
            return None  # a world-axis factor: not a chain of body frames
        # rot_e(a + b) = rot_e(a) rot_e(b): a factor by a sum of angles is one factor per term,
        # so that a chain merged by the model (the forearm's th2 + th3) meets its parents'
        out[b.name] = tuple((axis, term) for axis, angle in chain
                            for term in sp.Add.make_args(sp.sympify(angle)))
    return out


def _translation(model, p: sp.Matrix) -> sp.Matrix:
    """The terms of p that move with the coordinates but hold no sine or cosine."""
    q = set(model.q)
    return sp.Matrix([sp.Add(*[t for t in sp.Add.make_args(sp.expand(e))
                               if not t.has(sp.sin, sp.cos) and t.free_symbols & q])
                      for e in p])


def seen_from_first_frame(chain: tuple, X: sp.Matrix) -> sp.Matrix:
    """R^T X for a first frame (a chain of one factor, R its rotation) and X a world-frame
    quantity of the root (its translation's Jacobian, its acceleration), simplified: a
    mobile base's yaw cancels."""
    axis, angle = chain[0]
    return (ROTATIONS[axis](angle).T * X).applyfunc(canon)


def offsets(model) -> tuple[sp.Matrix, dict, dict] | None:
    """(t, {chain prefix of j + 1 factors: d_j}, {body: d_K}) of the module docstring, or None
    where the points are not of that form."""
    chains = body_chains(model)
    if chains is None or model.abbreviations:
        return None
    t = None
    edges: dict[tuple, sp.Matrix] = {}
    com: dict[str, sp.Matrix] = {}
    for b in sorted(model.bodies, key=lambda b: (len(chains[b.name]), b.name)):
        chain = chains[b.name]
        p = sp.Matrix([sp.sympify(e) for e in b.point])
        tb = _translation(model, p)
        if t is None:
            t = tb
        if tb != t:
            return None
        R, ds, unknown = [sp.eye(3)], [], []
        for j in range(len(chain) + 1):
            if j < len(chain) and chain[:j + 1] in edges:
                ds.append(edges[chain[:j + 1]])
            else:
                d = sp.Matrix(sp.symbols(f"_d{j}_0:3"))
                unknown += list(d)
                ds.append(d)
            if j < len(chain):
                axis, angle = chain[j]
                R.append(R[-1] * ROTATIONS[axis](angle))
        rest = p - t - sum((R[j] * ds[j] for j in range(len(ds))), sp.zeros(3, 1))
        eqs = []
        for e in rest:
            e = product_form(e)
            gens = sorted(e.atoms(sp.sin, sp.cos), key=sp.default_sort_key) + list(model.q)
            eqs += sp.Poly(e, *gens).coeffs() if e != 0 else []
        sol = sp.linsolve(eqs, unknown)
        if sol == sp.EmptySet:
            return None
        (vals,) = sol
        free = {s: 0 for s in unknown}  # a free offset (along a factor's axis): zero
        value = {s: sp.sympify(v).xreplace(free) for s, v in zip(unknown, vals, strict=True)}
        ds = [d.xreplace(value) for d in ds]
        for j in range(len(chain)):
            edges.setdefault(chain[:j + 1], ds[j])
        com[b.name] = ds[-1]
    return (t if t is not None else sp.zeros(3, 1)), edges, com


def bias(model, S: sp.Matrix) -> sp.Matrix | None:
    """V' + G' (m,) of the module docstring as expressions in q, eta and the parameters, or
    None where :func:`offsets` is: :func:`steps` with its definitions substituted."""
    found = steps(model, S)
    return None if found is None else resolve(*found)


def steps(model, S: sp.Matrix) -> tuple[list, sp.Matrix] | None:
    """(definitions, V' + G'): the recursion of the module docstring as straight-line code,
    every compound entry of a frame's vectors and wrenches a symbol ``_ne<i>`` defined once
    (from the arguments and earlier definitions), V' + G' (m,) in those symbols; None where
    :func:`offsets` is. The kernel CSEs the definitions with its blocks
    (derive/emit/kernels.py, ``cse_with_definitions``): the UR5's forward dynamics 999
    operations with the values substituted, 842 with the definitions kept."""
    found = offsets(model)
    if found is None:
        return None
    t, edges, com = found
    chains = body_chains(model)
    eta = sp.Matrix(model.eta)
    qdot = S * eta

    def rate(x: sp.Expr) -> sp.Expr:  # D x
        return (model.jacobian(sp.Matrix([x])) * qdot)[0]

    named = Definitions("_ne")

    g = (sp.Matrix([sp.sympify(e) for e in model.gravity]) if model.gravity is not None
         else sp.zeros(3, 1))
    zero = sp.zeros(3, 1)
    Jt = model.jacobian(t) * S
    nodes = {(): (zero, zero, (Jt * eta).applyfunc(rate) - g)}

    def node(chain: tuple):
        if chain not in nodes:
            w, alpha, acc = node(chain[:-1])
            d = edges[chain]
            axis, angle = chain[-1]
            e, T = axis_vector(axis), ROTATIONS[axis](angle).T
            if len(chain) == 1:  # the root's acceleration seen from a first frame
                acc = seen_from_first_frame(chain, acc)
            else:
                acc = T * named(acc + alpha.cross(d) + w.cross(w.cross(d)))
            da = rate(angle)
            wr = T * w
            nodes[chain] = tuple(named(v) for v in (wr + e * da, T * alpha + wr.cross(e * da)
                                                    + e * rate(da), acc))
        return nodes[chain]

    wrench: dict[tuple, tuple[sp.Matrix, sp.Matrix]] = {}

    def add(chain: tuple, F: sp.Matrix, N: sp.Matrix) -> None:
        F0, N0 = wrench.get(chain, (zero, zero))
        wrench[chain] = (named(F0 + F), named(N0 + N))

    for b in model.bodies:
        chain = chains[b.name]
        w, alpha, acc = node(chain)
        d = com[b.name]
        f = named(sp.sympify(b.mass) * (acc + alpha.cross(d) + w.cross(w.cross(d))))
        n = d.cross(f)
        if b.inertia_tensor is not None and b.orientation:
            inertia = b.inertia_tensor
            n = inertia * alpha + w.cross(inertia * w) + n
        add(chain, f, n)
    Q = sp.zeros(len(model.eta), 1)
    for chain in sorted(nodes, key=lambda c: -len(c)):  # deepest first, children before parents
        if not chain:
            continue
        F, N = wrench.pop(chain, (zero, zero))
        axis, angle = chain[-1]
        Q += (model.jacobian(sp.Matrix([angle])) * S).T * N["xyz".index(axis)]
        Rm = ROTATIONS[axis](angle)
        if len(chain) == 1:  # the translation seen from this frame, R^T J_t, takes its force
            Q += seen_from_first_frame(chain, Jt).T * F
            continue
        Fp = Rm * F
        add(chain[:-1], Fp, Rm * N + edges[chain].cross(Fp))
    F, _ = wrench.get((), (zero, zero))
    return named.items, Q + Jt.T * F
