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
        values = [sp.sympify(e).xreplace(defaults) for e in g]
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


def numeric_rank(model: Model, X: sp.Matrix, point: dict) -> int:
    """Rank of X at one point (abbreviations expanded), relative tolerance 1e-10."""
    import numpy as np

    vals = model.expand_abbreviations(sp.Matrix(X)).xreplace(point).evalf(30)
    arr = np.array(vals.tolist(), dtype=float)
    if arr.size == 0:
        return 0
    scale = max(np.abs(arr).max(), 1e-300)
    return int(np.linalg.matrix_rank(arr / scale, tol=1e-10))


def rank_everywhere(model: Model, X: sp.Matrix, probes: int = 3) -> int:
    """The largest rank of X over a few random points: its generic rank."""
    return max(numeric_rank(model, X, pt) for pt in probe_points(model, probes))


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
