"""Named intermediates: a recursion's vectors and matrices kept as straight-line code."""

from __future__ import annotations

import re

import sympy as sp


class Definitions:
    """Straight-line code: calling it on a matrix gives the matrix with every compound entry
    replaced by a fresh symbol ``<prefix><i>``, its value appended to ``items`` ((symbol,
    value), each reading only the arguments and earlier symbols)."""

    def __init__(self, prefix: str) -> None:
        self.prefix = prefix
        self.items: list[tuple[sp.Symbol, sp.Expr]] = []

    def __call__(self, v: sp.Matrix) -> sp.Matrix:
        out = []
        for x in v:
            x = sp.sympify(x)
            if x.is_Atom or (x.is_Mul and len(x.args) == 2 and x.args[0] == -1
                             and x.args[1].is_Atom):
                out.append(x)
            else:
                self.items.append((sp.Symbol(f"{self.prefix}{len(self.items)}"), x))
                out.append(self.items[-1][0])
        return sp.Matrix(v.rows, v.cols, out)

    def symmetric(self, X: sp.Matrix) -> sp.Matrix:
        """X (symmetric, square) with its distinct compound entries named (upper triangle)."""
        k = X.rows
        ij = [(i, j) for i in range(k) for j in range(i, k)]
        upper = self(sp.Matrix([X[i, j] for i, j in ij]))
        at = dict(zip(ij, upper, strict=True))
        return sp.Matrix(k, k, lambda i, j: at[(min(i, j), max(i, j))])


def shared(named: Definitions, exprs: list) -> list:
    """The expressions with their common subexpressions (SymPy's CSE) named in ``named``,
    each once, in order."""
    reps, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_cse", cls=sp.Dummy))
    sub: dict = {}
    for s, v in reps:
        sub[s] = named(sp.Matrix([v.xreplace(sub)]))[0]
    return [e.xreplace(sub) for e in reduced]


def rates(named: Definitions, exprs: list, q, qd) -> list:
    """d/dt of expressions in q (and in the symbols of ``named``) along q' = ``qd``, by
    forward differentiation over the named values: each named value's rate from its own
    partial derivatives, named in turn (sum_k dv/dq_k q'_k + sum_s dv/ds s'), so that no
    expression larger than one definition is differentiated."""
    rate = {s: v for s, v in zip(q, qd, strict=True)}

    def of(e: sp.Expr) -> sp.Expr:
        return sp.Add(*(e.diff(s) * rate[s] for s in e.free_symbols if s in rate))

    for s, v in needed(named.items, exprs):
        rate[s] = named(sp.Matrix([of(v)]))[0]
    return [of(sp.sympify(e)) for e in exprs]


def resolve(definitions, X: sp.Matrix) -> sp.Matrix:
    """X with the symbols of ``definitions`` ((symbol, value), in order) substituted (an
    expansion: for tests and small models only)."""
    value: dict[sp.Symbol, sp.Expr] = {}
    for sym, e in definitions:
        value[sym] = e.xreplace(value)
    return X.xreplace(value)


def symbols_of(exprs) -> set[sp.Symbol]:
    """The symbols in the expressions, each distinct subexpression visited once: linear in
    the expression graph (SymPy's ``free_symbols`` walks the tree, and a chain's nested
    products of rotations, the posture figure's points, share their subtrees many times
    over: 27 s of a 30-joint chain's emission)."""
    seen: set = set()
    out: set[sp.Symbol] = set()
    todo = [sp.sympify(e) for e in exprs]
    while todo:
        e = todo.pop()
        if e in seen:
            continue
        seen.add(e)
        if e.is_Symbol:
            out.add(e)
        elif not e.is_Atom:
            todo.extend(e.args)
    return out


def shared_named(exprs, prefix: str) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list]:
    """(definitions, expressions): every compound subexpression that two or more others read
    in the expression graph named ``<prefix><i>`` (readers first counted over the graph, then
    each value built from its operands' names, innermost first); the expressions read them.
    Straight-line code for expressions of shared subtrees, such as a chain's nested products
    of rotations (its posture figure's points): SymPy's CSE of them sorts their trees, which
    grows without bound (a 40-joint chain's took 39 s, a 20-joint chain's 0.3 s)."""
    readers: dict = {}
    todo = [sp.sympify(e) for e in exprs]
    roots = list(todo)
    while todo:
        e = todo.pop()
        if e.is_Atom:
            continue
        readers[e] = readers.get(e, 0) + 1
        if readers[e] == 1:
            todo.extend(e.args)
    items: list[tuple[sp.Symbol, sp.Expr]] = []
    done: dict = {}

    def build(root: sp.Expr) -> sp.Expr:
        stack = [(root, False)]
        while stack:
            e, ready = stack.pop()
            if e.is_Atom or e in done:
                continue
            if not ready:
                stack.append((e, True))
                stack.extend((a, False) for a in e.args if not a.is_Atom and a not in done)
                continue
            args = [a if a.is_Atom else done[a] for a in e.args]
            value = e.func(*args) if args != list(e.args) else e
            if readers[e] > 1:
                items.append((sp.Symbol(f"{prefix}{len(items)}"), value))
                value = items[-1][0]
            done[e] = value
        return root if root.is_Atom else done[root]

    return items, [build(e) for e in roots]


def needed(definitions, exprs) -> tuple[tuple[sp.Symbol, sp.Expr], ...]:
    """The definitions the expressions read, directly or through other definitions, in order."""
    value = dict(definitions)
    todo = [s for s in symbols_of(exprs) if s in value]
    seen: set[sp.Symbol] = set()
    while todo:
        s = todo.pop()
        if s in seen:
            continue
        seen.add(s)
        todo += [t for t in value[s].free_symbols if t in value and t not in seen]
    return tuple((s, v) for s, v in definitions if s in seen)


def evaluate(definitions, X: sp.Matrix, point: dict) -> sp.Matrix:
    """X at a point (symbols -> numbers), the definitions evaluated one by one (no expansion)."""
    value = dict(point)
    for sym, e in definitions:
        value[sym] = e.xreplace(value)
    return X.xreplace(value)


#: SymPy functions the straight-line code of :func:`numeric` calls by their math-module name
_MATH = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp",
         "log", "sqrt", "Abs"}


def _code(e: sp.Expr, names: dict, exact: bool = False) -> str:
    """Python source of ``e`` (floats, or ``exact``: mpmath numbers, rationals as quotients
    of integers; every subexpression in ``names`` printed as its name): the terms in SymPy's
    stored order, no sorting (what makes SymPy's printers slow: two thirds of a 20-joint
    chain's check of M')."""
    if e in names:
        return names[e]
    if e.is_Number or e.is_NumberSymbol:
        if not exact:
            return repr(float(e))
        if e.is_Rational:
            return f"(mpf({e.p})/{e.q})"
        return f"mpf('{sp.Float(e, 80)}')"
    if e.is_Symbol:
        raise ValueError(f"numeric: {e} is neither an argument nor a definition")
    args = [_code(a, names, exact) for a in e.args]
    if e.is_Add:
        return "(" + " + ".join(args) + ")"
    if e.is_Mul:
        return "(" + "*".join(args) + ")"
    if e.is_Pow:
        return f"({args[0]}**{args[1]})"
    name = type(e).__name__
    if name in _MATH:
        return f"{'fabs' if name == 'Abs' else name}({', '.join(args)})"
    # anything else as SymPy's Python printer writes it, its operands put in
    from sympy.printing.pycode import PythonCodePrinter

    slots = [sp.Symbol(f"_slot{k}_") for k in range(len(args))]
    code = PythonCodePrinter({"fully_qualified_modules": False}).doprint(e.func(*slots))
    return "(" + re.sub(r"_slot(\d+)_", lambda m: f"({args[int(m.group(1))]})", code) + ")"


def numeric(definitions, outputs: list, args: list, digits: int | None = None,
            complex_: bool = False):
    """A float function f(*values of ``args``) -> [value of each output], the definitions
    evaluated as straight-line Python (math module): a numerical check without expansion.
    ``digits``: in mpmath at that precision instead (arguments numbers or SymPy rationals);
    ``complex_``: in complex numbers (cmath; for complex-step derivatives)."""
    exact = digits is not None
    names = {a: f"_a{k}" for k, a in enumerate(args)}  # a repeated argument: its last
    lines = [f"def _f({', '.join(f'_a{k}' for k in range(len(args)))}):"]
    for k, (s, v) in enumerate(needed(definitions, outputs)):
        code = _code(sp.sympify(v), names, exact)
        names[s] = f"_d{k}"
        lines.append(f"    _d{k} = {code}")
    body = ", ".join(_code(sp.sympify(e), names, exact) for e in outputs)
    lines.append(f"    return [{body}]")
    scope: dict = {}
    module = "mpmath" if exact else "cmath" if complex_ else "math"
    exec(f"from {module} import *\n" + "\n".join(lines), scope)  # noqa: S102 - our code
    if not exact:
        return scope["_f"]
    import mpmath

    def f(*values):  # a SymPy Rational exactly (p / q at this precision)
        with mpmath.workdps(digits):
            return scope["_f"](*(mpmath.mpf(int(v.p)) / int(v.q) if isinstance(v, sp.Rational)
                                 else mpmath.mpf(v) for v in values))
    return f
