"""Named intermediates: a recursion's vectors and matrices kept as straight-line code."""

from __future__ import annotations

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


def resolve(definitions, X: sp.Matrix) -> sp.Matrix:
    """X with the symbols of ``definitions`` ((symbol, value), in order) substituted (an
    expansion: for tests and small models only)."""
    value: dict[sp.Symbol, sp.Expr] = {}
    for sym, e in definitions:
        value[sym] = e.xreplace(value)
    return X.xreplace(value)


def needed(definitions, exprs) -> tuple[tuple[sp.Symbol, sp.Expr], ...]:
    """The definitions the expressions read, directly or through other definitions, in order."""
    value = dict(definitions)
    todo = [s for e in exprs for s in sp.sympify(e).free_symbols if s in value]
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


def numeric(definitions, outputs: list, args: list):
    """A float function f(*values of ``args``) -> [value of each output], the definitions
    evaluated as straight-line Python (math module): a numerical check without expansion."""
    from sympy.printing.pycode import PythonCodePrinter

    printer = PythonCodePrinter({"fully_qualified_modules": False})
    names = [f"_a{k}" for k in range(len(args))]
    rename = dict(zip(args, (sp.Symbol(n) for n in names), strict=True))
    lines = [f"def _f({', '.join(names)}):"]
    kept = needed(definitions, outputs)
    for s, v in kept:
        lines.append(f"    {s.name} = {printer.doprint(sp.sympify(v).xreplace(rename))}")
    body = ", ".join(printer.doprint(sp.sympify(e).xreplace(rename)) for e in outputs)
    lines.append(f"    return [{body}]")
    scope: dict = {}
    exec("from math import *\n" + "\n".join(lines), scope)  # noqa: S102 - our own printed code
    return scope["_f"]
