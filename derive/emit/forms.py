"""The symbolic forms the report (latex.py) and the paper-agreement checks (paper.py) share.

* the LaTeX of a declared name (``tex_name``, ``dotted``);
* the report names in force and how to rewrite an expression with them (``Names``);
* cos^2 + sin^2 = 1 applied per angle (``pythagoras``);
* the numeric zero test at random points (``numeric_zero``);
* SymPy's count_ops, counted once per distinct sub-expression (``count_ops``);
* the task Jacobian as R(phi) J with a heading-free J (``task_blocks``, paper 001 eq. 4, 7, 13).

Rewriting is memoized in one memo for both users; ``forget`` empties it.
"""

from __future__ import annotations

import functools
import random
from dataclasses import dataclass

import sympy as sp
from sympy.core.function import _coeff_isneg
from sympy.core.operations import LatticeOp

from derive.emit import texmath
from derive.spec import Model, ReportName

#: Memo of the report's rewriting (the same sub-expressions recur across entries and
#: families); ``forget`` empties it (benchmarks measure the cold cost).
_MEMO: dict = {}


def forget() -> None:
    _MEMO.clear()


def _memoized(fn):
    """fn of one expression with its results kept in the memo: the report expands and
    factors the same sub-expressions across entries, families and the counting pass."""
    @functools.wraps(fn)
    def once(e):
        key = (fn.__name__, e)
        if key not in _MEMO:
            _MEMO[key] = fn(e)
        return _MEMO[key]
    return once


expand = _memoized(sp.expand)
factor_terms = _memoized(sp.factor_terms)


def count_ops(e) -> int:
    """``sp.count_ops(e)`` of an expression, the same number: SymPy's walk (a negative term of
    a sum a subtraction, a negative product a negation, a fraction a division, each product
    of k factors k - 1 multiplications, each function or power one), with each distinct
    sub-expression's count kept in the memo and summed as integers (SymPy sums a symbol per
    operation). Anything but an expression goes to SymPy."""
    e = sp.sympify(e)
    if not isinstance(e, sp.Expr) or e.is_Relational:
        return sp.count_ops(e)
    key = ("count_ops", e)
    if key in _MEMO:
        return _MEMO[key]
    steps: dict = {}
    stack = [e]
    while stack:
        x = stack[-1]
        if ("count_ops", x) in _MEMO:
            stack.pop()
            continue
        if x not in steps:
            steps[x] = _ops_step(x)
            pending = [k for k in steps[x][1] if ("count_ops", k) not in _MEMO]
            if pending:
                stack.extend(pending)
                continue
        own, kids = steps[x]
        _MEMO[("count_ops", x)] = own + sum(_MEMO[("count_ops", k)] for k in kids)
        stack.pop()
    return _MEMO[key]


def _ops_step(a) -> tuple[int, list]:
    """One node of sympy.core.function.count_ops's walk: (its operations, what is walked next)."""
    if a.is_Rational:
        return (int(a.p < 0) + int(a.q != 1), []) if a is not sp.S.One else (0, [])
    own = 0
    if a.is_Mul or a.is_MatMul:
        if _coeff_isneg(a):
            own += 1
            a = a.as_two_terms()[1] if a.args[0] is sp.S.NegativeOne else -a
        n, d = sp.fraction(a)
        if n.is_Integer:
            return own + 1 + int(bool(n < 0)), [d]
        if d is not sp.S.One:
            return own + 1, ([] if d.is_Integer else [d]) + [n]
    elif a.is_Add or a.is_MatAdd:
        args = a.args
        negative = [_coeff_isneg(t) for t in args]
        kids = [-t if neg else t for t, neg in zip(args, negative, strict=True)]
        return len(args) - 1 + int(all(negative)), kids  # -x + y: one subtraction
    if a.is_Pow and a.exp is sp.S.NegativeOne:
        return own + 1, [a.base]
    if a == sp.S.Exp1:
        return own + 1, []
    if a.is_Pow and a.base == sp.S.Exp1:
        return own + 1, [a.exp]
    if a.is_Mul or isinstance(a, LatticeOp):
        own += len(a.args) - 1
    elif a.args and (a.is_Pow or a.is_Function
                     or isinstance(a, (sp.Derivative, sp.Integral, sp.Sum))):
        own += 1
    return own, ([] if a.is_Symbol else list(a.args))


def tex_name(name: str, model: Model) -> str:
    """LaTeX of a declared symbol name: the model's tex_names, then SymPy's default;
    ``_dot`` suffixes become dots."""
    if name in model.tex_names:
        return model.tex_names[name]
    if name.endswith("_dot"):
        return dotted(tex_name(name[: -len("_dot")], model))
    return texmath.symbol_tex(name)


def dotted(tex: str, mark: str = "dot") -> str:
    """\\dot over the kernel of a name only: \\dot{\\theta}_{l}, not \\dot{\\theta_{l}}
    (the first subscript outside braces: \\mathrm{wrist\\_1} is a kernel whole)."""
    depth = 0
    for i, ch in enumerate(tex):
        depth += {"{": 1, "}": -1}.get(ch, 0)
        if ch == "_" and depth == 0 and i > 0 and tex[i - 1] != "\\":
            return rf"\{mark}{{{tex[:i]}}}{tex[i:]}"
    return rf"\{mark}{{{tex}}}"


@dataclass
class Names:
    """The report names in force (model-level, then a family's) and how to rewrite with them."""

    model: Model
    names: tuple[ReportName, ...]

    def blocks(self):
        """Consecutive eliminating names solved jointly, literal names one by one."""
        out, cur = [], []
        for nm in self.names:
            if nm.eliminates:
                cur.append(nm)
                continue
            if cur:
                out.append(tuple(cur))
                cur = []
            out.append(nm)
        if cur:
            out.append(tuple(cur))
        return out

    def _solution(self, block):
        """The eliminated symbols in the names of a block (linear as a rule; solved once per
        block for every Names)."""
        key = ("solution", block)
        if key not in _MEMO:
            elim = [sp.Symbol(nm.eliminates, real=True) for nm in block]
            eqs = [nm.definition - nm.symbol for nm in block]
            try:
                _MEMO[key] = linear_solution(eqs, elim)
            except ValueError:  # not linear in the eliminated symbols
                _MEMO[key] = sp.solve(eqs, elim, dict=True)[0]
        return _MEMO[key]

    def rewrite(self, e, literal: bool = True):
        """e in the report names: eliminations substituted, literal definitions replaced
        (unless ``literal`` is False). A literal name is also found in the form its
        definition takes after later eliminations (d_k = sqrt(alpha^2 + beta^2))."""
        e = sp.sympify(e)
        key = ("rewrite", self.names, e, literal)
        if key not in _MEMO:
            _MEMO[key] = self._rewrite(e, literal)
        return _MEMO[key]

    def _rewrite(self, e, literal: bool):
        blocks = self.blocks()
        for k, blk in enumerate(blocks):
            if isinstance(blk, tuple):
                e = self._eliminate(e, blk)
                for earlier in blocks[:k] if literal else ():
                    if not isinstance(earlier, tuple):
                        later = self._eliminate(earlier.definition, blk)
                        if later != earlier.definition:
                            e = _literal(e, later, earlier.symbol)
            elif literal:
                e = _literal(e, blk.definition, blk.symbol)
        return e

    def _eliminate(self, e, blk):
        """e with the block's eliminated symbols substituted (a function of e and the block
        only: memoized for every Names, which rewrite each earlier name's definition again
        for every expression)."""
        key = ("eliminate", e, blk)
        if key not in _MEMO:
            _MEMO[key] = self._substituted(e, blk)
        return _MEMO[key]

    def _substituted(self, e, blk):
        sol = self._solution(blk)
        if not e.has(*sol):
            return e
        added = any(v.is_Add for k, v in sol.items() if e.has(k))
        e = e.xreplace(sol)
        if added:
            e = expand(e)
        roots = {x: sp.Pow(_tidy_radicand(x.base), x.exp) for x in e.atoms(sp.Pow)
                 if not x.exp.is_Integer}
        return e.xreplace(roots) if roots else e

    @functools.cached_property
    def outer(self) -> list[sp.Symbol]:
        """Parameters in no name's definition: coefficients are collected in them first."""
        inside = set().union(*(nm.definition.free_symbols for nm in self.names))
        return [p for p in self.model.p if p not in inside]

    def expand(self, e):
        """e in the model's own symbols (every report name substituted back)."""
        for nm in reversed(self.names):
            e = sp.sympify(e).xreplace({nm.symbol: nm.definition})
        return e


#: expand's hints of SymPy's expression domain (sympy.polys.domains.expressiondomain)
_EX_EXPAND = dict(deep=False, mul=True, power_exp=False, power_base=False, basic=False,
                  multinomial=False, log=False)


def linear_solution(eqs, syms) -> dict:
    """{symbol: value} of the unique solution of linear equations: ``sp.linsolve``'s values,
    each the cancelled fraction multiplied out (what its domain of expressions leaves,
    alpha cos(phi)/(sin^2(phi) + cos^2(phi)) - ...), but solved over polynomials with each
    function and root of the coefficients a symbol, not by cancelling expressions after
    every operation (wmr's blocks 0.33 -> 0.12 s). ValueError (as linsolve) when a
    coefficient depends on the symbols."""
    gens = set()
    for e in eqs:
        gens |= e.atoms(sp.Function) | {p for p in e.atoms(sp.Pow) if not p.exp.is_Integer}
    if any(g.has(*syms) for g in gens):
        (sol,) = sp.linsolve(eqs, syms)  # raises NonlinearError (a ValueError)
        return dict(zip(syms, sol, strict=True))
    to = {g: sp.Dummy() for g in sorted(gens, key=sp.default_sort_key)}
    back = {d: g for g, d in to.items()}
    (sol,) = sp.linsolve([e.xreplace(to) for e in eqs], syms)
    return {s: sp.cancel(v.xreplace(back)).expand(**_EX_EXPAND)
            for s, v in zip(syms, sol, strict=True)}


def _literal(e, d, z):
    """e with the definition d replaced by the name z: a root also where its radicand
    occurs (d_k^2), a sum wherever k times it occurs, anything else by subs."""
    if d.is_Pow and not d.exp.is_Integer:
        e = e.subs(d, z).subs(d.base, z ** (1 / d.exp))
        return e.subs(sp.Abs(z), z) if e.has(sp.Abs(z)) else e  # a root is nonnegative
    if d.is_Add:
        return e.replace(lambda x: x.is_Add and len(x.args) >= len(d.args),
                         lambda x: replace_sum(x, d, z))
    return e.subs(d, z)


def replace_sum(F, D, z):
    """F with k D replaced by k z when every term of the sum D occurs in F with one factor k."""
    have = F.as_coefficients_dict()
    D = expand(D)
    ks = set()
    for t, cd in D.as_coefficients_dict().items():
        if t not in have:
            return F
        ks.add(have[t] / cd)
    if len(ks) != 1:
        return F
    k = ks.pop()
    return sp.Add(*(cf * t for t, cf in have.items() if t not in D.as_coefficients_dict()),
                  k * z)


def _tidy_radicand(base):
    key = ("radicand", base)
    if key not in _MEMO:
        _MEMO[key] = sp.factor(pythagoras(sp.expand(base)))
    return _MEMO[key]


def pythagoras(e):
    """e with cos^2 + sin^2 = 1 used for every angle: the shorter of the remainders of e
    modulo cos^2 + sin^2 - 1 with sin or with cos leading."""
    key = ("pythagoras", e)
    if key not in _MEMO:
        _MEMO[key] = _pythagoras(e)
    return _MEMO[key]


def _remainder(p, lead, other):
    """The remainder of the expanded polynomial p in (lead, other) modulo lead^2 + other^2 - 1
    with lead first (what sp.reduced gives, without building a Poly over the other symbols):
    lead^k = lead^(k mod 2) (1 - other^2)^(k // 2), term by term."""
    out: dict = {}
    for t in sp.Add.make_args(p):
        powers = t.as_powers_dict()
        i, j = powers.get(lead, 0), powers.get(other, 0)
        if not (sp.Integer(i).is_nonnegative and sp.Integer(j).is_nonnegative
                and float(i).is_integer() and float(j).is_integer()):
            raise sp.PolynomialError(t)
        i, j = int(i), int(j)
        coeff = t / (lead**i * other**j)
        if coeff.has(lead, other):
            raise sp.PolynomialError(t)
        n = i // 2
        for k in range(n + 1):
            key = (i % 2, j + 2 * k)
            out[key] = out.get(key, 0) + coeff * sp.binomial(n, k) * (-1) ** k
    return sp.Add(*(c * lead**a * other**b for (a, b), c in out.items()))


def _pythagoras(e):
    for arg in sorted({a.args[0] for a in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key):
        s_, c_ = sp.sin(arg), sp.cos(arg)
        if not (e.has(s_**2) or e.has(c_**2) or e.has(s_**3) or e.has(c_**3)):
            continue
        S, C = sp.Dummy("s"), sp.Dummy("c")
        p = e.xreplace({s_: S, c_: C})
        num, den = (p, sp.Integer(1)) if p.is_polynomial(S, C) else sp.fraction(sp.together(p))
        best = e
        num, den = expand(num), expand(den)
        for gens in ((S, C), (C, S)):
            try:
                rn, rd = (_remainder(x, *gens) for x in (num, den))
            except sp.PolynomialError:
                continue
            back = {S: s_, C: c_}
            cand = expand(rn.xreplace(back)) / expand(rd.xreplace(back))
            if count_ops(cand) < count_ops(best):
                best = cand
        e = expand(best)
    return e


def numeric_zero(exprs, rng: random.Random) -> bool:
    """Every expression vanishes (to 1e-9) at 6 random points with coordinates in [0.3, 1.7]."""
    syms = sorted(set().union(*(e.free_symbols for e in exprs)), key=sp.default_sort_key)
    if not syms:
        return all(abs(complex(e)) < 1e-12 for e in exprs)
    f = sp.lambdify(syms, exprs, "math")
    for _ in range(6):
        vals = [rng.uniform(0.3, 1.7) for _ in syms]
        try:
            out = f(*vals)
        except (ZeroDivisionError, ValueError):
            continue
        if any(abs(v) > 1e-9 for v in out):
            return False
    return True


def task_blocks(model: Model, Phi: sp.Matrix):
    """R(phi) and the heading-free J with Phi = R J, R = diag(R(phi), ...) (paper 001 eq. 4,
    7, 13), when every 2-row block of Phi rotates with the platform; else None.

    If Phi = R(phi) J with J free of phi then J = Phi at phi = 0 (R(0) = I); that J is
    accepted when R J = Phi holds at random states.
    """
    psi = model.frame_angle
    if psi is None or Phi.rows % 2 or model.abbreviations:
        return None
    c, s = sp.cos(psi), sp.sin(psi)
    R2 = sp.Matrix([[c, -s], [s, c]])
    R = sp.diag(*([R2] * (Phi.rows // 2)))
    J = Phi.subs(psi, 0)

    if not numeric_zero(list(R * J - Phi), random.Random(7)):
        return None
    return R2, J
