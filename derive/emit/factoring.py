"""A kernel's CSE'd code with its sums of products factored by their shared factors, and the
factored sums CSE'd again (shared between entries).

CSE names repeated subexpressions but leaves a sum like ``-a*x - a*y - a*z - b*u - b*v``
(a velocity product times each of several terms) as it is: five multiplications. Factored,
``-a*(x + y + z) - b*(u + v)`` takes two, and ``x + y + z`` is often a sum that several
entries share (the same quadratic speed terms times each entry's inertia coefficient), which
a second CSE then names once.

The factoring is greedy (the multivariate Horner scheme of Ceberio and Kreinovich, "Greedy
algorithms for optimizing multivariate Horner schemes", ACM SIGSAM Bulletin 38, 2004): in a
sum, the factor shared by the most terms is taken out of them, ties broken by SymPy's sort
key, and the same is done inside the bracket and to the remaining terms. It changes the order
of the floating-point operations, not the value (rounding apart); every backend prints the
same factored expressions. Deterministic: no hashing order is read.
"""

from __future__ import annotations

import heapq
import re

import sympy as sp

__all__ = ["factored", "factored_sums", "shared_ops", "topological"]

ROUNDS = 4  # of factoring and CSE, while the operations decrease
#: The budget: a kernel of more operations than this after its CSE gets one round. The first
#: round takes most of what factoring gains (a 5-joint chain's forward dynamics 3938 -> 1341
#: operations; four rounds, 1222) and every round is a CSE of the whole kernel, twice. No
#: kernel of the repository's models reaches it (ur5's largest has 1,609; every model's
#: kernels print the same bytes with and without it).
ROUND_BUDGET = 10_000
_KEYS = ("sort keys",)  # where _factor's memo keeps the sort keys of the factors
#: :func:`_factor`'s memo, shared by every kernel of a process (the forward dynamics, the
#: linearizing torque and M' factor the same sums); emptied past :data:`MEMO_SIZE` entries
_MEMO: dict = {}
MEMO_SIZE = 200_000


def _memo() -> dict:
    if len(_MEMO) > MEMO_SIZE:
        _MEMO.clear()
    return _MEMO


def _factors(term: sp.Expr) -> dict[sp.Expr, int]:
    """{base: exponent} of the symbolic factors of ``term`` with a positive integer power."""
    out: dict[sp.Expr, int] = {}
    for f in sp.Mul.make_args(term):
        if f.is_Number:
            continue
        base, exp = f.as_base_exp()
        if exp.is_Integer and exp > 0:
            out[base] = out.get(base, 0) + int(exp)
    return out


def _factor_sum(terms: list[sp.Expr], table: list[dict] | None = None,
                keys: dict | None = None) -> sp.Expr:
    """The sum of ``terms`` (themselves factored), its most shared factor taken out, again
    and again (module docstring). ``table``: the terms' :func:`_factors`, carried down the
    recursion (a term's factors less the one taken out are its quotient's: no new product
    is read again); ``keys``: the factors' sort keys met so far (SymPy's own cache of them
    holds a thousand)."""
    table = [_factors(t) for t in terms] if table is None else table
    keys = {} if keys is None else keys
    counts: dict[sp.Expr, int] = {}
    for fs in table:
        for base in fs:
            counts[base] = counts.get(base, 0) + 1
    best = max(counts.values(), default=0)
    if best < 2:
        return sp.Add(*terms)
    tied = [b for b, n in counts.items() if n == best]
    for b in tied:
        if b not in keys:
            keys[b] = sp.default_sort_key(b)
    base = min(tied, key=keys.__getitem__)
    inner, inner_table, rest, rest_table = [], [], [], []
    for t, fs in zip(terms, table, strict=True):
        if base in fs:
            q = _quotient(t, base, fs[base])
            if q is None:  # SymPy's own quotient (it may distribute a number over a sum)
                q = t / base
                inner_table.append(_factors(q))
            else:
                inner_table.append({b: e - (b == base) for b, e in fs.items()
                                    if b != base or e > 1})
            inner.append(q)
        else:
            rest.append(t)
            rest_table.append(fs)
    sign = 1
    if all(t.could_extract_minus_sign() for t in inner):  # -b*(x + y), printed as a subtraction
        negated = [_negated(t) for t in inner]
        inner_table = [fs if n is not None else _factors(-t)
                       for t, n, fs in zip(inner, negated, inner_table, strict=True)]
        inner = [n if n is not None else -t for t, n in zip(inner, negated, strict=True)]
        sign = -1
    bracket = _factor_sum(inner, inner_table, keys)
    if bracket.is_Add:  # b*(2*x + 2*y) -> 2*b*(x + y)
        content, bracket = bracket.primitive()
        head = sp.Mul(sign * content, base, bracket)
    else:
        head = sign * base * bracket
    return sp.Add(head, _factor_sum(rest, rest_table, keys)) if rest else head


def _quotient(term: sp.Expr, base: sp.Expr, exp: int) -> sp.Expr | None:
    """``term / base`` for ``base`` a factor of the product ``term`` with exponent 1: the
    product less that factor, as SymPy builds it (its other factors are in canonical order
    already), without SymPy building it from scratch; None where that is not certain."""
    if exp == 1 and term.is_Mul:
        args = [a for a in term.args if a != base]
        if len(args) == len(term.args) - 1 and _plain(args):
            return args[0] if len(args) == 1 else sp.Mul._from_args(args)
    return None


def _negated(term: sp.Expr) -> sp.Expr | None:
    """``-term`` of a product with a negative coefficient, as :func:`_quotient` builds it
    (None where that is not certain)."""
    if term.is_Mul and term.args[0].is_Number:
        c = -term.args[0]
        args = list(term.args[1:]) if c == 1 else [c, *term.args[1:]]
        if _plain(args):
            return args[0] if len(args) == 1 else sp.Mul._from_args(args)
    return None


def _plain(args: list) -> bool:
    """Factors that SymPy's product keeps as they are: not a number times a single sum (which
    it would distribute), not empty."""
    if not args:
        return False
    rest = [a for a in args if not a.is_Number]
    return not (len(rest) == 1 and rest[0].is_Add and len(args) == 2)


def _factor(expr: sp.Expr, memo: dict) -> sp.Expr:
    """``expr`` with every sum in it factored, innermost first (``memo``: expressions done,
    and under the key ``_KEYS`` the sort keys of :func:`_factor_sum`)."""
    if expr.is_Atom:
        return expr
    if expr in memo:
        return memo[expr]
    args = [_factor(a, memo) for a in expr.args]
    out = _factor_sum(list(sp.Add.make_args(sp.Add(*args))), None,
                      memo.setdefault(_KEYS, {})) if expr.is_Add else (
        expr.func(*args) if args != list(expr.args) else expr)
    memo[expr] = out
    return out


def factored_sums(exprs: list) -> list[sp.Expr]:
    """The expressions with every sum in them factored (:func:`_factor`, one memo), no CSE:
    what :func:`shared_ops` weighs the forward dynamics' mass matrices by."""
    memo = _memo()
    return [_factor(sp.sympify(e), memo) for e in exprs]


def shared_ops(exprs: list) -> int:
    """Operations of the expressions as straight-line code that computes every distinct
    subexpression once (:func:`_ops`'s count over the expression graph): about what a CSE
    of them takes, counted in one pass without running one (sp.cse of a kernel costs
    seconds; its own pairing of sums' and products' arguments is what it finds beyond)."""
    seen: set = set()
    todo = [sp.sympify(e) for e in exprs]
    n = 0
    while todo:
        e = todo.pop()
        if e.is_Atom or e in seen:
            continue
        seen.add(e)
        n += len(e.args) - 1 if e.is_Add or e.is_Mul else 1
        todo.extend(e.args)
    return n


def _monomial(v: sp.Expr) -> bool:
    """A product of names, numbers, powers and function values (no sum in it)."""
    return v.is_Mul and not any(f.has(sp.Add) for f in v.args)


def _monomials_inlined(replacements, reduced):
    """The temporaries that are products (CSE's 2*a, 2*a*b) written out where they are read:
    the factoring sees their factors; the second CSE names the products it needs again."""
    inline: dict = {}
    kept = []
    for s, v in replacements:
        v = sp.sympify(v).xreplace(inline)
        if _monomial(v):
            inline[s] = v
        else:
            kept.append((s, v))
    return kept, [sp.sympify(e).xreplace(inline) for e in reduced]


def topological(items: list[tuple[sp.Symbol, sp.Expr]], rank: list, entries: list[sp.Expr]
             ) -> list[tuple[sp.Symbol, sp.Expr]]:
    """The assignments ``items`` that the entries read (directly or not), each after every
    assignment it reads, otherwise by ``rank`` (Kahn's topological order; deterministic)."""
    index = {s: i for i, (s, _) in enumerate(items)}
    reads = [v.free_symbols & index.keys() for _, v in items]
    todo = list(set().union(*(e.free_symbols for e in entries)) & index.keys())
    live = set(todo)
    while todo:
        for s in reads[index[todo.pop()]] - live:
            live.add(s)
            todo.append(s)
    keep = [i for i, (s, _) in enumerate(items) if s in live]
    waiting = {i: len(reads[i]) for i in keep}
    readers: dict[int, list[int]] = {}
    for i in keep:
        for s in reads[i]:
            readers.setdefault(index[s], []).append(i)
    ready = [(rank[i], i) for i in keep if waiting[i] == 0]
    heapq.heapify(ready)
    out = []
    while ready:
        _, i = heapq.heappop(ready)
        out.append(items[i])
        for j in readers.get(i, ()):
            waiting[j] -= 1
            if waiting[j] == 0:
                heapq.heappush(ready, (rank[j], j))
    assert len(out) == len(keep), "assignments that read each other in a circle"
    return out


def factored(replacements: list[tuple[sp.Symbol, sp.Expr]], reduced: list[sp.Expr]
             ) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """(replacements, reduced) of a CSE with every sum factored (module docstring) and CSE'd
    again, where that takes fewer operations (SymPy's count_ops), else as given (up to
    :data:`ROUNDS` rounds, one beyond :data:`ROUND_BUDGET` operations); the new
    temporaries continue the ``_tmp<i>`` numbering, each placed before the first assignment
    that reads it. A temporary that became a copy of another is dropped."""
    best, ops = (replacements, list(reduced)), _ops(replacements, reduced)
    memo = _memo()  # _factor is a function of its expression alone: shared by every round
    for _ in range(ROUNDS if ops <= ROUND_BUDGET else 1):  # a factored sum read as a whole
        # can share a factor again
        got, fewest = min(((t, _ops(*t)) for t in (_factored(*best, inline, memo)
                                                   for inline in (False, True))),
                          key=lambda t: t[1])  # the first of the fewest
        if fewest >= ops:
            break
        best, ops = got, fewest
    return best


def _factored(replacements: list[tuple[sp.Symbol, sp.Expr]], reduced: list[sp.Expr],
              inline: bool, memo: dict
              ) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    if inline:
        replacements, reduced = _monomials_inlined(replacements, reduced)
    values = [_factor(sp.sympify(v), memo) for _, v in replacements]
    entries = [_factor(sp.sympify(e), memo) for e in reduced]
    taken = [int(m.group(1)) for s, _ in replacements
             if (m := re.fullmatch(r"_tmp(\d+)", s.name))]
    start = max(taken, default=-1) + 1
    new, out = sp.cse(values + entries, symbols=sp.numbered_symbols("_tmp", start=start),
                      order="canonical")
    values, entries = out[:len(values)], out[len(values):]
    items = [(s, sp.sympify(v)) for (s, _), v in zip(replacements, values, strict=True)]
    # rank: an old assignment keeps its place, a new one goes just before its first reader
    # (a new one reads only earlier new ones: sp.cse's order)
    n = len(items)
    new = [(s, sp.sympify(v)) for s, v in new]
    readers: dict[sp.Symbol, list[int]] = {}
    for i, (_, v) in enumerate(items + new):
        for t in v.free_symbols:
            readers.setdefault(t, []).append(i)
    rank: list = [(i, 0) for i in range(n)] + [None] * len(new)
    for k in reversed(range(len(new))):
        first = min((rank[i] for i in readers.get(new[k][0], ())), default=(n, 0))
        rank[n + k] = (first[0], k - len(new))
    items += new
    # copies (x = y) read through
    alias = _copies(items)
    while alias:
        items = [(s, v.xreplace(alias)) for s, v in items]
        entries = [e.xreplace(alias) for e in entries]
        keep = [(s, v) for s, v in items if s not in alias]
        rank = [r for (s, _), r in zip(items, rank, strict=True) if s not in alias]
        items = keep
        alias = _copies(items)
    return topological(items, rank, entries), entries


def _copies(items: list[tuple[sp.Symbol, sp.Expr]]) -> dict[sp.Symbol, sp.Expr]:
    """The assignments that copy a name or a number, or negate a name (x = -y: a second CSE
    names the negation a sum subtracts)."""
    alias = {s: v for s, v in items if v.is_Symbol or v.is_Number or (-v).is_Symbol}
    while any(v.free_symbols & alias.keys() for v in alias.values()):  # a copy of a copy
        alias = {s: v.xreplace(alias) for s, v in alias.items()}
    return alias


def _ops(replacements: list, reduced: list) -> int:
    """Arithmetic operations and function calls of the assignments and entries: SymPy's
    count_ops without its rewriting (a - b a subtraction, x**-1 a division), memoized per
    subexpression."""
    memo: dict = {}

    def count(e: sp.Basic) -> int:
        if e.is_Atom:
            return 0
        if e not in memo:
            n = len(e.args) - 1 if e.is_Add or e.is_Mul else 1  # -x*y: a negation, a product
            memo[e] = n + sum(count(a) for a in e.args)
        return memo[e]

    return sum(count(sp.sympify(v)) for _, v in replacements) + sum(count(sp.sympify(e))
                                                                 for e in reduced)
