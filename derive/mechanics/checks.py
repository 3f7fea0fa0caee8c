"""Checks of a model's declarations before anything is derived (names, symbols, defaults).

Every failure is a ModelError naming the model, the quantity and the fix. The kernels use the
declared names as local variables, so a name must be an identifier that cannot clash with
the generated code: no leading underscore (the kernels' own names all start with one), no
Python or C keyword, and none of the module or C library names a kernel calls.
"""

from __future__ import annotations

import keyword
import math
import re

import sympy as sp
from sympy.core.function import AppliedUndef

from derive.errors import ModelError
from derive.spec import POSE, Model, Point, rate
from runtime import physical

#: The largest parameter default (the runtime refuses larger scenario values: SI units), the
#: largest number of a URDF file too (runtime/physical.py, one rule).
MAX_DEFAULT = physical.MAX_VALUE
#: Inertial defaults below this are zero (M'^-1 would overflow a double).
TINY = 1e-300
IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto "
    "if inline int long register restrict return short signed sizeof static struct switch "
    "typedef union unsigned void volatile while _Bool _Complex _Imaginary".split())
#: Module and library names a kernel body calls (NumPy, math, C99 <math.h>, the prelude).
CALLED = frozenset(
    "np math sqrt sin cos tan asin acos atan atan2 sinh cosh tanh exp log log10 pow fabs "
    "floor ceil hypot fmin fmax copysign fmod cbrt expm1 log1p erf tgamma lgamma M_PI "
    "NAN INFINITY size_t ptrdiff_t".split())


def check_model(model: Model) -> None:
    """Names, symbol declarations, parameter defaults: everything checkable before deriving."""
    _check_names(model)
    if model.gravity is not None:
        _check_gravity(model, {prm.symbol: float(prm.default) for prm in model.params
                               if isinstance(prm.default, int | float)})
    _check_inputs(model)
    _check_defaults(model)
    _check_free_symbols(model)
    _check_declarations(model)
    _check_spatial(model)
    if model.tree is not None:
        from derive.mechanics.tree.kinematics import check_tree

        check_tree(model)


def reference_point(model: Model) -> dict:
    """{symbol: value} of the reference configuration: the parameters at their defaults and q
    from ``configurations["reference"]`` if declared, else q = 0 (floats)."""
    q0 = model.configurations.get("reference", (0.0,) * len(model.q))
    pt = {s: float(v) for s, v in zip(model.q, q0, strict=True)}
    pt.update({prm.symbol: float(prm.default) for prm in model.params})
    return pt


def _check_spatial(model: Model) -> None:
    """Inertia tensors at the defaults those of a mass distribution (runtime/physical.py:
    positive semi-definite and the triangle inequality of the principal moments, within 1e-6
    of the model's largest principal moment), orientations rotation matrices (R^T R = I,
    det R = 1 at random states), gravity three finite numbers at the defaults."""
    import numpy as np

    defaults = {prm.symbol: float(prm.default) for prm in model.params}
    tensors = []
    for b in model.bodies:
        if b.inertia_tensor is not None:
            val = np.array(b.inertia_tensor.xreplace(defaults).evalf().tolist(), dtype=float)
            tensors.append((b, val))
    scale = max((physical.principal_moments(v)[-1] for _, v in tensors
                 if np.isfinite(v).all()), default=0.0)
    for b, val in tensors:
        bad = physical.inertia_problems(None, val, scale=scale)
        if bad:
            raise ModelError(model.name, f"body {b.name!r} inertia",
                             f"{bad[0]} at the defaults; the six entries are (Ixx, Iyy, Izz, "
                             "Ixy, Ixz, Iyz) about the centre of mass")
    for b in model.bodies:
        R = b.rotation
        if R is not None and not isinstance(b.orientation, tuple):
            for pt in probe_points(model, 2):
                val = np.array(model.expand_abbreviations(R).xreplace(pt).evalf().tolist(),
                               dtype=float)
                err = np.abs(val.T @ val - np.eye(3)).max()
                if err > 1e-9 or np.linalg.det(val) < 0:
                    raise ModelError(model.name, f"body {b.name!r} orientation",
                                     f"not a rotation matrix (|R^T R - I| = {err:.3g}, det R = "
                                     f"{np.linalg.det(val):.3g} at a random state)")
    for w in model.wheels:
        radius = sp.sympify(w.radius).xreplace(
            {k: sp.Float(v, 30) for k, v in defaults.items()})
        bad = (physical.radius_problems(float(radius), "radius") if radius.is_number
               else ["not a number at the defaults"])
        if bad:
            raise ModelError(model.name, f"wheel {w.name!r} radius",
                             f"{bad[0]} at the defaults (its centre would be on or below the "
                             "floor); give the rim's radius, positive")
    if model.gravity is not None and not any(b.spatial for b in model.bodies) \
            and model.tree is None:
        raise ModelError(model.name, "gravity", "no spatial body: planar bodies move in the "
                         "horizontal plane, where gravity does no work")


def _check_gravity(model: Model, defaults: dict) -> None:
    """Gravity: the world vector (gx, gy, gz) of expressions in the parameters, finite at
    the defaults (runtime/physical.py, gravity_problems)."""
    g = model.gravity
    if not isinstance(g, tuple | list):
        raise ModelError(model.name, "gravity", f"{g!r} is not a vector; give the world vector "
                         "(gx, gy, gz), e.g. gravity=(0, 0, -g)")
    try:
        # sympified again: xreplace of a lone symbol returns its default as a Python float
        values = [sp.sympify(sp.sympify(e).xreplace(defaults)) for e in g]
    except (sp.SympifyError, TypeError) as exc:
        raise ModelError(model.name, "gravity", f"{g!r} is not a vector of expressions "
                         f"({exc}); give (gx, gy, gz), e.g. (0, 0, -g)") from None
    values = [float(v) if v.is_number and v.is_extended_real else v for v in values]
    bad = physical.gravity_problems(values)
    if bad:
        raise ModelError(model.name, "gravity", f"{bad[0]} at the defaults; give the world "
                         "vector (gx, gy, gz) in m/s^2, finite, e.g. (0, 0, -g)")


def _check_declarations(model: Model) -> None:
    """Observables, points and the pose map: names and lengths."""
    entries: list[str] = []
    for ob in model.observables:
        _check_identifier(model, f"observable {ob.name!r}", ob.name)
        entries += [f"{ob.name}_x", f"{ob.name}_y"] if isinstance(ob, Point) else [ob.name]
    if len(set(entries)) != len(entries):
        raise ModelError(model.name, "observables", f"entry names repeat: {entries}")
    if model.pose is not None:
        for part, n in (("q", len(model.coordinates)), ("eta", len(model.speeds))):
            got = len(getattr(model.pose, part))
            if got != n:
                raise ModelError(model.name, f"pose.{part}", f"{got} expressions for {n} "
                                 f"{'coordinates' if part == 'q' else 'speeds'}")
        if not any(ob.name == "heading" and not isinstance(ob, Point)
                   for ob in model.observables):
            raise ModelError(model.name, "pose", "a model with a pose map declares a scalar "
                             "observable named 'heading' (heading_turn is expressed in it)")


def _check_names(model: Model) -> None:
    groups = [("coordinate", model.coordinates), ("speed", model.speeds),
              ("input", model.inputs), ("parameter", model.params)]
    groups += [(f"constant of output family {fam.name}", fam.constants) for fam in model.outputs]
    seen: dict[str, str] = {}
    for kind, vars_ in groups:
        for v in vars_:
            _check_identifier(model, f"{kind} {v.name!r}", v.name)
            other = seen.get(v.name)
            # a family constant may be shared by several families; nothing else may repeat
            if other is not None and not (other.startswith("constant")
                                          and kind.startswith("constant")):
                raise ModelError(model.name, f"{kind} {v.name!r}",
                                 f"the name is also a {other}; every coordinate, speed, "
                                 "input and parameter needs its own name")
            seen.setdefault(v.name, kind)
    bodies: dict[str, int] = {}
    for k, b in enumerate(model.bodies):
        first = bodies.setdefault(b.name, k)
        if first != k:
            raise ModelError(model.name, f"body {b.name!r}",
                             f"the name of bodies {first} and {k} (in bodies=(...)); the "
                             "kernels and the report name each body: give each its own name")
    speeds = {v.name for v in model.speeds}
    for v in model.coordinates:
        name = rate(v.symbol).name  # the rate symbol of a coordinate
        # a speed may be a coordinate's rate (wmr: eta = wheel rates); nothing else may
        if name in seen and name not in speeds:
            raise ModelError(model.name, f"{seen[name]} {name!r}",
                             f"the name is the rate of coordinate {v.name!r}; rename it")
    for sym, _ in model.abbreviations:
        _check_identifier(model, f"abbreviation {sym.name!r}", sym.name)
        if sym.name in seen:
            raise ModelError(model.name, f"abbreviation {sym.name!r}",
                             f"the name is also a {seen[sym.name]}; rename one of them")
    for fam in model.outputs:
        _check_identifier(model, f"output family {fam.name!r}", fam.name)
        outs = [o.name for o in fam.outputs]
        if len(set(outs)) != len(outs):
            raise ModelError(model.name, f"output family {fam.name}",
                             f"output names repeat: {outs}")
    fams = [fam.name for fam in model.outputs]
    if len(set(fams)) != len(fams):
        raise ModelError(model.name, "outputs", f"family names repeat: {fams}")


def _check_identifier(model: Model, what: str, name: str) -> None:
    problem = name_problem(name)
    if problem:
        raise ModelError(model.name, what, problem)


def name_problem(name: str) -> str | None:
    """Why ``name`` cannot name a symbol of the kernels, or None."""
    if not IDENTIFIER.match(name):
        return ("not a valid name: use letters, digits and '_', starting with a letter "
                "(names starting with '_' are the kernels' own)")
    if keyword.iskeyword(name) or name in C_KEYWORDS or name in CALLED:
        return ("the name is a Python/C keyword or a function the generated kernels call; "
                "rename it (e.g. append '_')")
    return None


def _check_inputs(model: Model) -> None:
    if not model.inputs:
        raise ModelError(model.name, "inputs", "none declared: a model needs at least one "
                         "input (a torque or force, e.g. inputs=(Var('tau_r', 'N m', "
                         "'right wheel torque'),)), one per actuated rate")


def _check_defaults(model: Model) -> None:
    for prm in model.params:
        if not isinstance(prm.default, int | float) or not math.isfinite(prm.default):
            raise ModelError(model.name, f"parameter {prm.name}",
                             f"default {prm.default!r} is not a finite number; give its "
                             "nominal value in SI units")
        if 0 < abs(prm.default) < TINY:
            raise ModelError(model.name, f"parameter {prm.name}",
                             f"default {prm.default:g} is below {TINY:g} in magnitude (a "
                             "denormal: its inverse overflows); give 0 or its nominal value")
        if abs(prm.default) > MAX_DEFAULT:  # what a scenario may set (runtime/config.py)
            raise ModelError(model.name, f"parameter {prm.name}",
                             f"default {prm.default:g} is larger than {MAX_DEFAULT:g} in "
                             "magnitude; give its nominal value in SI units")
        ok = {"positive": prm.default > 0, "nonnegative": prm.default >= 0}.get(prm.bound, True)
        if not ok:
            raise ModelError(model.name, f"parameter {prm.name}",
                             f"default {prm.default} is not {prm.bound} (its declared bound); "
                             "fix the default or declare bound='any'")


def check_mass_at_defaults(model: Model, M_red: sp.Matrix) -> None:
    """M' = S^T M S must be invertible at the default parameters (the runtime solves
    M' eta' = ... with it): at a few coordinate points (numerical rank relative to its
    largest entry, 1e-12; an M' below :data:`TINY` throughout counts as zero) and at every
    named configuration of the model (where scenarios start). Singular at all the points or
    at a named configuration is a ModelError naming the mass and inertia parameters whose
    defaults are zero or negligible (below 1e-12 of the largest, or below TINY)."""
    import numpy as np

    defaults = {prm.symbol: sp.Float(prm.default, 30) for prm in model.params}
    M = model.expand_abbreviations(sp.Matrix(M_red))
    free_eta = set(model.eta) | set(model.qd)

    def invertible(pt: dict) -> bool:
        arr = np.array(M.xreplace({**pt, **defaults}).evalf(30).tolist(), dtype=float)
        scale = np.abs(arr).max() if arr.size else 0.0
        return bool(np.isfinite(arr).all() and scale >= TINY and np.linalg.matrix_rank(
            arr / scale, tol=1e-12) == arr.shape[0])

    where = None
    if not any(invertible({s: v for s, v in pt.items() if s not in defaults
                           and s not in free_eta}) for pt in probe_points(model, 3)):
        where = "at the default values"
    else:
        for name, q0 in model.configurations.items():
            if len(q0) == len(model.q) and not invertible(
                    {s: sp.Float(v, 30) for s, v in zip(model.q, q0, strict=True)}):
                where = f"at the model's configuration {name!r} with the default values"
                break
    if where is None:
        return
    inertial = [prm for prm in model.params
                if any(prm.symbol in sp.sympify(e).free_symbols for b in model.bodies
                       for e in (b.mass, *(i for i, _ in b.rotations), *(b.inertia or ())))]
    big = max((abs(prm.default) for prm in inertial), default=0.0)
    zero = [prm for prm in inertial if abs(prm.default) <= max(1e-12 * big, TINY)]
    which = (f"parameter {', '.join(prm.name for prm in zero)}" if zero else "parameters")
    said = ", ".join(f"{prm.name} = {prm.default:g}" for prm in zero)
    raise ModelError(model.name, which, "the reduced mass matrix M' is singular " + where
                     + (f" ({said})" if zero else "") + ": forward dynamics would divide by "
                     "zero; give every body a positive mass and every rotation a positive "
                     "inertia")


def _check_free_symbols(model: Model) -> None:
    """Every symbol in every expression is declared (with real=True) where it may appear."""
    q, p = set(model.q), set(model.p)
    ab = {sym for sym, _ in model.abbreviations}
    eta, qd = set(model.eta), set(model.qd)
    geometry = q | p | ab
    declared = {s.name: s for s in (*q, *p, *ab, *eta, *qd)}
    for fam in model.outputs:
        declared.update({c.name: c.symbol for c in fam.constants})
    items = [(f"abbreviation {sym.name}", value, q | p | {s for s, _ in
                                                          model.abbreviations[:i]})
             for i, (sym, value) in enumerate(model.abbreviations)]
    for b in model.bodies:
        items.append((f"body {b.name!r} mass", b.mass, p))
        items += [(f"body {b.name!r} position", c, geometry) for c in b.position]
        for k, (inertia, angle) in enumerate(b.rotations):
            items.append((f"body {b.name!r} rotation {k} inertia", inertia, p))
            items.append((f"body {b.name!r} rotation {k} angle", angle, geometry))
    for b in model.bodies:
        if b.orientation is not None:
            R = b.rotation
            items += [(f"body {b.name!r} orientation", e, geometry) for e in R]
        if b.inertia is not None:
            items += [(f"body {b.name!r} inertia", e, p) for e in b.inertia]
    for w in model.wheels:
        items += [(f"wheel {w.name!r} {part}", e, geometry)
                  for part in ("centre", "axis") for e in getattr(w, part)]
        items.append((f"wheel {w.name!r} radius", w.radius, p))
    if model.gravity is not None:
        items += [("gravity", e, p) for e in model.gravity]
    items += [(f"configuration constraint {i}", f, geometry)
              for i, f in enumerate(model.holonomic)]
    items += [(f"constraint {i}", c, geometry | qd) for i, c in enumerate(model.constraints)]
    items += [(f"actuated rate {i}", w, geometry | qd)
              for i, w in enumerate(model.actuated_rates)]
    if model.null_space is not None:
        items += [("null space S", e, geometry) for e in sp.Matrix(model.null_space)]
    if model.frame_angle is not None:
        items.append(("frame_angle", model.frame_angle, geometry))
    for fam in model.outputs:
        consts = {c.symbol for c in fam.constants}
        items += [(f"output {fam.name}.{o.name}", o.expr, geometry | eta | consts)
                  for o in fam.outputs]
    for ob in model.observables:
        if isinstance(ob, Point):
            items += [(f"point {ob.name}.{ax}", e, geometry)
                      for ax, e in (("x", ob.x), ("y", ob.y))]
        else:
            items.append((f"observable {ob.name}", ob.expr, geometry | eta))
    if model.pose is not None:
        declared.update({s.name: s for s in POSE})
        items += [(f"pose.{part}[{i}]", e, set(POSE) | p)
                  for part in ("q", "eta") for i, e in enumerate(getattr(model.pose, part))]
    for what, expr, allowed in items:
        expr = sp.sympify(expr)
        undef = expr.atoms(AppliedUndef)
        if undef:
            raise ModelError(model.name, what, f"uses undefined function(s) "
                             f"{', '.join(sorted(map(str, undef)))}; write it in declared "
                             "symbols")
        stray = sorted(expr.free_symbols - allowed, key=sp.default_sort_key)
        for s in stray:
            known = declared.get(s.name)
            if known is not None and known != s:
                raise ModelError(model.name, what, f"symbol {s.name} is not the declared one "
                                 f"(assumptions {_assumptions(s)}); declare it "
                                 f"sp.Symbol({s.name!r}, real=True)")
        if stray:
            names = ", ".join(s.name for s in stray)
            where = ("declare it in params (or coordinates / output constants)"
                     if not any(s in declared.values() for s in stray)
                     else "it is declared but may not appear here")
            raise ModelError(model.name, what, f"uses undeclared symbol(s) {names}; {where}")


def _assumptions(s: sp.Symbol) -> str:
    facts = {k: v for k, v in s.assumptions0.items() if v is not None}
    return ", ".join(f"{k}={v}" for k, v in sorted(facts.items())) or "none"


def probe_points(model: Model, count: int = 3, seed: int = 0) -> list[dict]:
    """Random admissible points {symbol: value}: coordinates and speeds in [-2, 2], output
    constants normal, parameters within +-20 % of their defaults (exact rationals)."""
    import random

    rng = random.Random(seed)
    consts = {c.symbol for fam in model.outputs for c in fam.constants}
    pts = []
    for _ in range(count):
        pt = {s: sp.Rational(rng.randint(-2000, 2000), 1000)
              for s in (*model.q, *model.eta, *model.qd, *consts)}
        for prm in model.params:
            base = prm.default if prm.default != 0 else 1.0
            pt[prm.symbol] = sp.Rational(round(base * rng.uniform(0.8, 1.2) * 10**6), 10**6)
        pts.append(pt)
    return pts


def rank_at(model: Model, X: sp.Matrix, points: list[dict]) -> int:
    """The largest rank of X (abbreviations expanded) over the points, relative tolerance
    1e-10."""
    return max(_rank(v) for v in values_at(model, X, points))


def rank_everywhere(model: Model, X: sp.Matrix, probes: int = 3) -> int:
    """The largest rank of X over a few random points: its generic rank."""
    return rank_at(model, X, probe_points(model, probes))


def values_at(model: Model, X: sp.Matrix, points: list[dict]) -> list:
    """X at each point as a float array: its entries' common subexpressions evaluated once
    (tree/named.py ``numeric``; a steered wheel's rows share their square roots)."""
    import numpy as np

    from derive.mechanics.tree.named import numeric

    X = model.expand_abbreviations(sp.Matrix(X))
    reps, reduced = sp.cse(list(X), symbols=sp.numbered_symbols("_x", cls=sp.Dummy))
    args = sorted(set().union(*(pt.keys() for pt in points)), key=str)
    at = numeric(reps, reduced, args)
    return [np.array(at(*(float(pt[s]) for s in args)), dtype=float).reshape(X.shape)
            for pt in points]


def _rank(arr) -> int:
    import numpy as np

    if arr.size == 0:
        return 0
    scale = max(np.abs(arr).max(), 1e-300)
    return int(np.linalg.matrix_rank(arr / scale, tol=1e-10))


def as_sin_cos(e: sp.Expr) -> sp.Expr:
    """tan, cot, sec, csc written with sin and cos (so their poles are denominators)."""
    return sp.sympify(e).replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x)).replace(
        sp.cot, lambda x: sp.cos(x) / sp.sin(x)).replace(
        sp.sec, lambda x: 1 / sp.cos(x)).replace(sp.csc, lambda x: 1 / sp.sin(x))


def state_poles(model: Model, e: sp.Expr) -> list[sp.Expr]:
    """Factors of the denominator of e that depend on q and may vanish (poles in the state)."""
    q = set(model.q) | {sym for sym, _ in model.abbreviations}
    positive = {prm.symbol: sp.Symbol(prm.name, positive=True)
                for prm in model.params if prm.bound == "positive"}
    _, den = sp.fraction(sp.together(as_sin_cos(e)))
    _, factors = sp.factor_list(den)
    return [f for f, _ in factors
            if f.free_symbols & q and not f.xreplace(positive).is_positive]


# --- identities decided by evaluation when expanding them would exceed a budget ---------

#: Terms an identity's expansion may reach (sum over an entry's products of the factors'
#: term counts) before it is decided by exact evaluation instead of canonical expansion.
EXPANSION_BUDGET = 4000
#: Random points at which an identity too large to expand is evaluated.
EVALUATION_POINTS = 8
#: Random points at which M' is checked positive definite (a sample, not a proof).
DEFINITENESS_POINTS = 3
#: Digits of the evaluation when the point is not rational (a square root of a non-square).
DIGITS = 60


def terms(e: sp.Expr) -> int:
    """Number of summands of an entry (1 for a product or an atom)."""
    return len(sp.Add.make_args(e))


def product_terms(X: sp.Matrix, Y: sp.Matrix) -> int:
    """The largest number of terms an entry of X Y has before any cancellation:
    max_ij sum_k terms(X_ik) terms(Y_kj) (what expanding it costs)."""
    tx = [[terms(e) for e in X.row(i)] for i in range(X.rows)]
    ty = [[terms(e) for e in Y.col(j)] for j in range(Y.cols)]
    return max((sum(a * b for a, b in zip(row, col, strict=True)) for row in tx for col in ty),
               default=0)


def determinant_terms(model: Model, X: sp.Matrix) -> int:
    """An estimate of the terms det X expands to: the product over the rows of the terms
    of their entries that depend on q (constant entries cost nothing)."""
    q = set(model.q) | {sym for sym, _ in model.abbreviations}
    return math.prod(max(1, sum(terms(e) for e in X.row(i) if e.free_symbols & q))
                     for i in range(X.rows))


def proof(identity: str, tex: str, method: str, points: int = 0, note: str = "") -> dict:
    """One entry of derivation.proofs (CONTRACTS.md section 1)."""
    return {"identity": identity, "tex": tex, "method": method, "points": points,
            "note": note}


def exact_points(model: Model, count: int = EVALUATION_POINTS, seed: int = 1,
                 at_defaults: bool = False) -> list[dict]:
    """Random points at which sin and cos of every symbol are rational: each symbol s gets a
    rational value (where it appears outside sin and cos) and a rational point of the unit
    circle (cos s, sin s) = ((1 - u^2), 2 u) / (1 + u^2), u rational. A polynomial identity in
    s, cos s and sin s that holds for every real s holds at every such pair (s and e^{is} are
    algebraically independent), so these points decide identities exactly.

    Returns [{symbol: (value, (cos, sin))}], coordinates, speeds and output constants in
    [-2, 2], parameters within +-20 % of their defaults (``at_defaults``: the defaults
    themselves, exactly)."""
    import random

    rng = random.Random(seed)
    consts = {c.symbol for fam in model.outputs for c in fam.constants}
    pts = []
    for _ in range(count):
        pt = {}
        for s in (*model.q, *model.eta, *model.qd, *consts, *model.p):
            prm = next((p for p in model.params if p.symbol == s), None)
            if prm is None:
                value = sp.Rational(rng.randint(-2000, 2000), 1000)
            elif at_defaults:
                value = sp.Rational(prm.default)
            else:
                base = prm.default if prm.default != 0 else 1.0
                value = sp.Rational(round(base * rng.uniform(0.8, 1.2) * 10**6), 10**6)
            u = sp.Rational(rng.randint(-1000, 1000), 997)
            pt[s] = (value, ((1 - u**2) / (1 + u**2), 2 * u / (1 + u**2)))
        pts.append(pt)
    return pts


def _trig_value(arg: sp.Expr, point: dict) -> tuple[sp.Expr, sp.Expr] | None:
    """(cos arg, sin arg) exactly when arg is an integer combination of the point's symbols
    (by products of the rational circle points), else None."""
    c, s = sp.S.One, sp.S.Zero
    for term in sp.Add.make_args(sp.expand(arg)):
        k, sym = term.as_coeff_Mul()
        if not (k.is_Integer and sym.is_Symbol and sym in point):
            return None
        ck, sk = point[sym][1]
        if k < 0:
            sk, k = -sk, -k
        for _ in range(int(k)):
            c, s = c * ck - s * sk, c * sk + s * ck
    return c, s


def evaluate(model: Model, X: sp.Matrix, point: dict, real: bool = False
             ) -> tuple[sp.Matrix, bool]:
    """X at one point of :func:`exact_points` (abbreviations expanded): (values, exact).
    Exact when every sin and cos has an integer-combination argument (their values the
    point's circle points) and no square root of a non-square remains; otherwise X is
    evaluated to DIGITS digits at the symbols' values (sin and cos of those values: one
    consistent real point). ``real``: the exact route only where it is a real configuration
    too (no symbol inside a sin or cos also appears outside one), for inequalities."""
    X = model.expand_abbreviations(sp.Matrix(X)).applyfunc(as_sin_cos)
    values = {s: v for s, (v, _) in point.items()}
    trig = {}
    atoms = X.atoms(sp.sin, sp.cos)
    if real:
        inside = set().union(*(f.free_symbols for f in atoms)) if atoms else set()
        outside = X.xreplace({f: sp.Dummy() for f in atoms}).free_symbols
        if inside & outside:
            atoms = {sp.sin(sp.Dummy())}  # not exact: a consistent real point instead
    for f in atoms:
        val = _trig_value(f.args[0], point)
        if val is None:
            break
        trig[f] = val[0] if isinstance(f, sp.cos) else val[1]
    else:
        Y = X.xreplace(trig).xreplace(values)
        if all(e.is_Rational for e in Y):
            return Y, True
    return X.evalf(DIGITS, subs=values), False


def vanishes_by_evaluation(model: Model, X: sp.Matrix, scale: sp.Matrix | None = None,
                           count: int = EVALUATION_POINTS) -> tuple[bool, str]:
    """Whether every entry of X vanishes at ``count`` random points (:func:`exact_points`):
    exactly zero at a rational point, or below 10^-(DIGITS-15) of the largest entry of
    ``scale`` (the factors X was formed from) at a float one. (ok, note on how)."""
    kinds = set()
    for pt in exact_points(model, count):
        Y, exact = evaluate(model, X, pt)
        kinds.add("exact rational" if exact else f"{DIGITS}-digit")
        if exact:
            if any(e != 0 for e in Y):
                return False, ""
            continue
        big = 1.0
        if scale is not None:
            S_, _ = evaluate(model, scale, pt)
            big = max([abs(complex(e)) for e in S_] + [1.0])
        if max(abs(complex(e)) for e in Y) > big * 10.0 ** (15 - DIGITS):
            return False, ""
    return True, f"{' and '.join(sorted(kinds))} evaluation at {count} random points"


def full_rank_by_evaluation(model: Model, X: sp.Matrix, seed: int = 1) -> tuple[bool, str]:
    """Whether X (n, m) has rank m at a random point of :func:`exact_points`: exact rank of
    a rational matrix (a proof that det(X^T X) is not identically zero), or the
    DIGITS-digit singular values when the point is not rational."""
    import mpmath

    for pt in exact_points(model, 3, seed):
        Y, exact = evaluate(model, X, pt)
        if exact:
            if Y.rank() == X.cols:
                return True, "exact rank at a rational point"
            continue
        with mpmath.workdps(DIGITS):
            sv = mpmath.svd_r(mpmath.matrix(Y.tolist()), compute_uv=False)
            if min(sv) > max(sv) * mpmath.mpf(10) ** (20 - DIGITS):
                return True, f"{DIGITS}-digit singular values at a random point"
    return False, ""


def _ldl_positive(Y: sp.Matrix) -> bool:
    """Whether a symmetric rational matrix is positive definite: every pivot of its
    LDL^T factorization (Gaussian elimination in exact fractions) is positive."""
    from fractions import Fraction

    a = [[Fraction(int(e.p), int(e.q)) for e in Y.row(i)] for i in range(Y.rows)]
    for k in range(len(a)):
        if a[k][k] <= 0:
            return False
        for i in range(k + 1, len(a)):
            f = a[i][k] / a[k][k]
            for j in range(k, len(a)):
                a[i][j] -= f * a[k][j]
    return True


def prove_reduced_mass(model: Model, M_red: sp.Matrix, budget: int = EXPANSION_BUDGET
                       ) -> list[dict]:
    """Proof records for M' = S^T M S: symmetric (entry pairs identical, or their difference
    expanded within ``budget`` terms, else evaluated at random rational points) and positive
    definite at random states (the exact pivots of LDL^T of a rational M' all positive,
    else DIGITS-digit eigenvalues; the parameters at their defaults: a scenario's own
    values are the runtime's to check). A failure is a ModelError."""
    import mpmath

    m = M_red.rows
    pairs = [(i, j) for i in range(m) for j in range(i + 1, m) if M_red[i, j] != M_red[j, i]]
    records = []
    if not pairs:
        records.append(proof("M' symmetric", r"M'^{T} = M'", "symbolic", 0,
                             "mirror entries identical"))
    else:
        diff = sp.Matrix([M_red[i, j] - M_red[j, i] for i, j in pairs])
        if sum(terms(e) for e in diff) <= budget:
            from derive.mechanics.planar import canon

            if any(canon(e) != 0 for e in diff):
                raise ModelError(model.name, "reduced mass matrix M'", "not symmetric")
            records.append(proof("M' symmetric", r"M'^{T} = M'", "symbolic", 0,
                                 "differences of mirror entries expanded to zero"))
        else:
            ok, how = vanishes_by_evaluation(model, diff, M_red)
            if not ok:
                raise ModelError(model.name, "reduced mass matrix M'", "not symmetric at a "
                                 "random point")
            records.append(proof("M' symmetric", r"M'^{T} = M'", "evaluation",
                                 EVALUATION_POINTS, how))
    kinds = set()
    for pt in exact_points(model, DEFINITENESS_POINTS, at_defaults=True):
        Y, exact = evaluate(model, M_red, pt, real=True)
        if exact:
            kinds.add("exact LDL^T pivots")
            ok = _ldl_positive(Y)
        else:
            kinds.add(f"{DIGITS}-digit eigenvalues")
            with mpmath.workdps(DIGITS):
                ok = min(mpmath.eigsy(mpmath.matrix(((Y + Y.T) / 2).tolist()))[0]) > 0
        if not ok:
            angle = {s: v for s, (v, (c, sn)) in pt.items()}
            if exact:  # the circle points are the configuration's angles
                angle.update({s: sp.atan2(pt[s][1][1], pt[s][1][0])
                              for f in M_red.atoms(sp.sin, sp.cos) for s in f.free_symbols})
            where = ", ".join(f"{s} = {float(angle[s]):.4g}" for s in model.q)
            raise ModelError(model.name, "reduced mass matrix M'", "not positive definite "
                             f"at {where}: check the masses and inertias")
    records.append(proof("M' positive definite", r"M' \succ 0", "evaluation",
                         DEFINITENESS_POINTS, f"{' and '.join(sorted(kinds))} at random states "
                         "(coordinates in [-2, 2], parameters at their defaults)"))
    return records
