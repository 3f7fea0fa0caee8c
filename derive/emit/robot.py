"""The report's reading of an imported 3-D robot, in the form an engineer writes it down.

One place reads what the model exposes (``Model.joints``, ``Model.bodies``, the
configurations; derive/urdf fills them) and the derivation (M', V', G'), so that a change of
the engine's representation is adapted here only:

* the joint table (parent, child, type, axis, origin xyz/rpy, coordinate) and the inertia
  table (mass, centre of mass, tensor about it) instead of per-body R(q) and J_omega;
* joint coordinates printed q_1 .. q_k (their joint names in the coordinate table), the base
  heading psi, inputs tau_i;
* sums of the angles of consecutive parallel joints printed c_23, s_234: an entry is
  rewritten in the cumulative angles q_2, q_2 + q_3, ... (exactly, by the trigonometric
  ring of derive/mechanics/trigpoly.py) where that counts fewer operations;
* terms below 1e-9 of their entry's largest coefficient dropped (a file's round-off);
* two named configurations for the values of M', G' and V' (derive/emit/evidence.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

import sympy as sp

from derive.mechanics.trigpoly import NotTrigPolynomial, TrigPolys, angles_of
from derive.spec import JointRow, Model
from derive.urdf.model import rpy

#: Significant digits of every number of an imported robot's report (the file's data).
DIGITS = 6
#: A term whose coefficient is below this fraction of its entry's largest is dropped.
TINY = 1e-9


def imported(model: Model) -> bool:
    """A robot read from a file (joint table known), or one whose dynamics are its tree's:
    reported in the engineer's form either way."""
    return bool(model.joints) or model.tree_dynamics


def joint_table(model: Model) -> tuple[JointRow, ...]:
    """The joints as the report's table shows them: an imported robot's (its file's), else
    those of the model's tree (a floor base first)."""
    if model.joints or model.tree is None:
        return model.joints
    tree = model.tree
    com = {b.name: tuple(b.com) for b in tree.bodies}
    rows = [JointRow("(base)", "floor", "world", tree.root, ", ".join(tree.base_coordinates),
                     (0, 0, 1), (0, 0, tree.height), (0, 0, 0), com.get(tree.root, (0, 0, 0)))
            ] if tree.base == "floor" else []
    for j in tree.joints:
        R, xyz = j.origin
        angles = rpy(R) if all(e.is_number for e in R) else tuple(j.rpy)
        rows.append(JointRow(j.name, j.kind, j.parent, j.child, j.coordinate or "", j.axis,
                             tuple(xyz), angles, com.get(j.child, (0, 0, 0))))
    return tuple(rows)


def _joints(model: Model):
    return [j for j in joint_table(model) if j.kind != "floor"]


def renamed(model: Model) -> Model:
    """The model with joint coordinates printed q_i, the base heading psi, inputs tau_i /
    f_i, and revolute coordinates labelled i for c_i, s_i (c_{i,j} past nine joints)."""
    if not model.joints:  # a model file's tree: its own names
        return model
    tex, labels = dict(model.tex_names), dict(model.angle_labels)
    joints = _joints(model)
    wide = len(joints) > 9
    for i, jt in enumerate(joints, start=1):
        tex[jt.coordinate] = f"q_{{{i}}}"
        for pre, sym in (("tau_", r"\tau"), ("f_", "f")):
            tex[pre + jt.coordinate] = f"{sym}_{{{i}}}"
        if jt.kind in ("revolute", "continuous"):
            labels[jt.coordinate] = f"{i}," if wide else f"{i}"
    if any(j.kind == "floor" for j in model.joints):
        tex["yaw"] = r"\psi"
        labels = {"yaw": r"\psi", **labels}  # first: c_{\psi 3}, the heading before a joint
    return replace(model, tex_names=tex, angle_labels=labels)


def identity_block(S: sp.Matrix) -> int:
    """The size k of a trailing identity block, S = diag(S_b, I_k) (an arm's joint rates
    on a wheeled base); 0 if there is none."""
    best = 0
    for k in range(1, min(S.shape)):
        if (S[-k:, -k:] == sp.eye(k) and not any(S[:-k, -k:]) and not any(S[-k:, :-k])):
            best = k
    return best


def parallel_chains(model: Model) -> list[list[tuple[sp.Symbol, int]]]:
    """Runs of revolute joints, each the child of the one before, whose axes are parallel
    (the base's heading about z counts as the root's joint): [(coordinate, +1 or -1 for an
    antiparallel axis), ...]; the angle of body k of a run about the common axis is the
    signed sum of the first k coordinates."""
    rows = []
    for jt in joint_table(model):
        if jt.kind == "floor":  # the heading turns the base about the vertical
            jt = replace(jt, kind="revolute", axis=(0, 0, 1), rpy=(0, 0, 0),
                         coordinate=model.tree.base_coordinates[2] if model.tree else "yaw")
        rows.append(jt)
    by_child = {j.child: j for j in rows}
    open_: dict[str, list] = {}  # last coordinate of a run -> the run
    for jt in rows:
        if jt.kind not in ("revolute", "continuous"):
            continue
        prev = by_child.get(jt.parent)
        sign = _parallel(prev, jt) if prev is not None and prev.coordinate in open_ else 0
        q = sp.Symbol(jt.coordinate, real=True)
        if sign:
            run = open_[prev.coordinate]
            open_[jt.coordinate] = [*run, (q, sign * run[-1][1])]
        else:
            open_[jt.coordinate] = [(q, 1)]
    runs = sorted(open_.values(), key=len, reverse=True)
    out = []
    for run in runs:  # the longest runs, none inside another
        if len(run) > 1 and not any(set(run) <= set(o) for o in out):
            out.append(run)
    return sorted(out, key=lambda r: [v.name for v, _ in r])


def _parallel(prev, jt) -> int:
    """+1 / -1 if jt's axis, seen in prev's child frame, is (anti)parallel to prev's axis."""
    if not all(sp.sympify(v).is_number for v in (*jt.rpy, *jt.axis, *prev.axis)):
        same = all(sp.sympify(v) == 0 for v in jt.rpy)  # a model file's symbolic axes
        return 1 if same and tuple(jt.axis) == tuple(prev.axis) else 0
    r, p, y = (float(a) for a in jt.rpy)
    R = (sp.Matrix(_rot("z", y)) * sp.Matrix(_rot("y", p)) * sp.Matrix(_rot("x", r)))
    a = R * sp.Matrix([float(v) for v in jt.axis])
    b = sp.Matrix([float(v) for v in prev.axis])
    dot = float((a.T * b)[0])
    return 1 if dot > 1 - 1e-9 else -1 if dot < -1 + 1e-9 else 0


def _rot(axis: str, t: float):
    c, s = math.cos(t), math.sin(t)
    return {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]


class AngleSums:
    """Rewrites an expression in the cumulative angles of the model's parallel chains, one
    chain at a time, each kept only where it shortens the expression (the base heading's
    run psi, psi + q_3 shortens a point's position, not the heading-free M')."""

    def __init__(self, model: Model):
        self.chains = parallel_chains(model)
        self.maps = []  # per chain: (q -> in cumulative angles, cumulative angle -> sum)
        for k, chain in enumerate(self.chains):
            cum = [sp.Symbol(f"_A{k}_{i}", real=True) for i in range(len(chain))]
            to_sums, back, total = {}, {}, sp.S.Zero
            for i, (qi, sign) in enumerate(chain):
                total += sign * qi
                back[cum[i]] = total
                to_sums[qi] = sign * (cum[i] - (cum[i - 1] if i else 0))  # q_i = +-(A_i - A_i-1)
            self.maps.append((to_sums, back))
        self._rings: dict = {}

    def __call__(self, e):
        """e, or e in the angle sums where that counts fewer nodes (exact either way)."""
        if not isinstance(e, sp.Basic):
            return e
        one = e
        for to_sums, back in self.maps:  # chain by chain, each where it helps
            if one.has(*to_sums):
                one = self._one(one, to_sums, back)
        if len(self.maps) < 2:
            return one
        every = self._one(e, *(dict(kv for m in self.maps for kv in m[i].items())
                               for i in (0, 1)))  # all chains at once (psi + q_3 with the arm's)
        return min((one, every), key=size)

    def _one(self, e, to_sums, back):
        f = e.xreplace({t: t.func(t.args[0].xreplace(to_sums))
                        for t in e.atoms(sp.sin, sp.cos) if t.args[0].has(*to_sums)})
        angles = angles_of(f)
        symbols = sorted(f.free_symbols - set(angles), key=sp.default_sort_key)
        key = (tuple(angles), tuple(symbols))
        try:
            if key not in self._rings:
                self._rings[key] = TrigPolys(angles, symbols)
            P = self._rings[key]
            g = P.expr(P(f))
        except NotTrigPolynomial:
            return e
        g = g.xreplace({t: t.func(t.args[0].xreplace(back)) for t in g.atoms(sp.sin, sp.cos)})
        return g if size(g) < size(e) else e


def terms_bound(e) -> int:
    """The number of terms of e's expansion before like terms cancel: a sum adds its terms',
    a product multiplies them, a power of a sum to the k multiplies k times (an upper bound of
    the expanded sum's length, computed without expanding)."""
    if e.is_Add:
        return sum(terms_bound(a) for a in e.args)
    if e.is_Mul:
        return math.prod(terms_bound(a) for a in e.args)
    if e.is_Pow and e.exp.is_Integer and e.exp > 0:
        return terms_bound(e.base) ** int(e.exp)
    return 1


class Inliner:
    """e with every named value put in, recursively (``named``: symbol -> its definition,
    the tree recursion's), each distinct sub-expression rebuilt once and without recursion:
    what repeated ``xreplace`` gives, which walks an entry's shared values as a tree."""

    def __init__(self, named: dict):
        self.named = named
        self.done: dict = {}

    def __call__(self, root):
        done, named, stack = self.done, self.named, [root]
        while stack:
            x = stack[-1]
            if x in done:
                stack.pop()
                continue
            value = named.get(x)
            if value is not None:
                if value in done:
                    done[x] = done[value]
                    stack.pop()
                else:
                    stack.append(value)
                continue
            pending = [a for a in x.args if a not in done]
            if pending:
                stack.extend(pending)
                continue
            args = tuple(done[a] for a in x.args)
            done[x] = x.func(*args) if args != x.args else x
            stack.pop()
        return done[root]


_SIZES: dict = {}


def size(e) -> int:
    """Nodes of an expression tree: a cheap stand-in for count_ops when comparing forms.
    Counted once per distinct sub-expression, without recursion (an entry with the tree's
    named values put in repeats them: its tree is far larger than its graph, and deep)."""
    if len(_SIZES) > 1 << 18:
        _SIZES.clear()
    stack = [e]
    while stack:
        x = stack[-1]
        if x in _SIZES:
            stack.pop()
            continue
        pending = [a for a in x.args if a not in _SIZES]
        if pending:
            stack.extend(pending)
            continue
        _SIZES[x] = 1 + sum(_SIZES[a] for a in x.args)
        stack.pop()
    return _SIZES[e]


def grouped(e):
    """An expanded sum collected by its sines and cosines, the most frequent first:
    (-0.015117 c_2 - 0.0139521 c_23) s_234 + ..."""
    terms = sp.Add.make_args(e)
    if len(terms) < 3:
        return e
    powers = [t.as_powers_dict() for t in terms]
    count: dict = {}
    for pw in powers:
        for a in pw:
            if isinstance(a, sp.sin | sp.cos):
                count[a] = count.get(a, 0) + 1
    if not count or max(count.values()) < 2:
        return e
    a = min(count, key=lambda a: (-count[a], sp.default_sort_key(a)))
    inner = [t / a for t, pw in zip(terms, powers, strict=True) if a in pw]
    rest = [t for t, pw in zip(terms, powers, strict=True) if a not in pw]
    return sp.Add(sp.Mul(grouped(sp.Add(*inner)), a, evaluate=False), grouped(sp.Add(*rest)),
                  evaluate=False)


def drop_tiny(e) -> tuple[sp.Expr, int]:
    """e without the terms (of its expanded sum) whose numeric coefficient is below TINY of
    the largest one, and how many were dropped."""
    if not isinstance(e, sp.Basic) or not e.is_Add:
        if isinstance(e, sp.Basic) and e.is_Mul:
            c, rest = e.as_independent(*e.free_symbols, as_Add=False)
            inner = [f for f in sp.Mul.make_args(rest) if f.is_Add]
            if len(inner) == 1:
                kept, n = drop_tiny(inner[0])
                return (e / inner[0] * kept, n) if n else (e, 0)
        return e, 0
    terms = sp.Add.make_args(e)
    sizes = [abs(float(t.as_coeff_Mul()[0])) for t in terms]
    big = max(sizes)
    kept = [t for t, s in zip(terms, sizes, strict=True) if s >= TINY * big]
    return (sp.Add(*kept), len(terms) - len(kept)) if len(kept) < len(terms) else (e, 0)


def number(x: float) -> str:
    """A value to DIGITS significant digits, a power of ten as LaTeX: 5.6 \\cdot 10^{-5}."""
    if x == 0:
        return "0"
    mant, _, exp = f"{x:.{DIGITS}g}".partition("e")
    return mant if not exp else rf"{mant} \cdot 10^{{{int(exp)}}}"


def configurations(model: Model) -> list[tuple[str, tuple[float, ...]]]:
    """Two named configurations: the model's (sorted), completed by ``zero`` (q = 0) unless
    one of them is q = 0 already."""
    out = sorted(model.configurations.items())[:2]
    if len(out) < 2 and "zero" not in model.configurations and not any(
            not any(v) for _, v in out):
        out.append(("zero", tuple(0.0 for _ in model.coordinates)))
    return out


def joint_rows(model: Model, tex) -> list[str]:
    """Rows of the joint table: coordinate, joint, type, parent -> child, axis, xyz, rpy."""
    names = renamed(model).tex_names
    rows = []
    for jt in joint_table(model):
        q = (r"$x, y, \psi$" if jt.kind == "floor"
             else f"${names[jt.coordinate]}$" if jt.coordinate in names
             else f"${tex(sp.Symbol(jt.coordinate, real=True))}$")
        rows.append(" & ".join([
            q, _code(jt.name), jt.kind, _code(jt.parent), _code(jt.child),
            _vector(jt.axis, tex), _vector(jt.xyz, tex), _vector(jt.rpy, tex)]))
    return rows


def inertia_rows(model: Model, tex) -> list[tuple[str, str]]:
    """Rows of the two body tables: (body, mass, centre of mass in the body frame) and
    (body, Ixx .. Iyz about the centre of mass)."""
    from derive.urdf.read import identifier

    if model.tree_dynamics:  # the tree's bodies are the dynamics' (model.bodies: the wheels')
        bodies = [(b.name, b.mass, b.com, b.inertia) for b in model.tree.bodies]
    else:
        com = {identifier(j.child): j.com for j in model.joints}
        bodies = [(b.name, b.mass, com.get(b.name, (0, 0, 0)), b.inertia) for b in model.bodies]
    rows = []
    for name, mass, centre, inertia in bodies:
        inertia = [sp.sympify(v) for v in (inertia or (0,) * 6)]
        big = max((abs(float(v)) for v in inertia if v.is_number), default=0.0)
        inertia = [sp.S.Zero if v.is_number and abs(float(v)) < TINY * big else v
                   for v in inertia]  # a product of inertia of 1e-15 is the file's round-off
        rows.append((" & ".join([_code(name), _num(mass, tex), *(_num(c, tex) for c in centre)]),
                     " & ".join([_code(name), *(_num(v, tex) for v in inertia)])))
    return rows


def _code(name: str) -> str:
    return r"\texttt{" + name.replace("_", r"\_") + "}"


def _num(v, tex) -> str:
    v = sp.sympify(v)
    return f"${number(float(v))}$" if v.is_number else f"${tex(v)}$"


def _vector(v, tex) -> str:
    return "$(" + ",\\ ".join(_angle(x, tex) for x in v) + ")$"


def _angle(x, tex) -> str:
    """A number, a multiple of pi/2 as such (a file's rpy 1.5708 reads pi/2)."""
    x = sp.sympify(x)
    if x.is_number and x != 0:
        k = round(float(x) / (math.pi / 2))
        if k and abs(float(x) - k * math.pi / 2) < 1e-9:
            sign, k = ("-" if k < 0 else ""), abs(k)
            return sign + {1: r"\pi/2", 2: r"\pi"}.get(k, rf"{k}\pi/2")
    return _num(x, tex).strip("$")
