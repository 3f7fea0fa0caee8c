"""The body of a NumPy-backend kernel (kernels.py): every block entry and every linear-algebra
step unrolled into named values, printed once per kind of value.

kernels.py runs one body two ways: on plain floats for one state (``_<kernel>_single``,
printed with the ``math`` module, several times faster than NumPy scalars) and on one
contiguous array per entry for a batch (``_<kernel>_rows``, printed with NumPy ufuncs, a few
thousand states per pass so the temporaries stay in the cache). Both are the same statements
in the same order: only the functions called differ (and the literals: 2.0 on floats, where
2 is as exact, printers.MathKernelPrinter). Before either is printed, the statements the
result does not read are dropped, the closed-form solve's terms of zero entries left out and
each product's or sum's parameter-only operands gathered (:func:`_gathered`) and a sum's
leading -x + y written y - x (:func:`_negation_second`); the one-state body then computes
the parameter-only parts once per parameter vector (:func:`_hoist`).

The steps (derive/emit/kernels.py, ``Step``) are unrolled here, entry by entry, with the
zero entries of the blocks dropped:

* ``matvec``: out_ij = sum_l A_il B_lj, left to right;
* ``add``, ``sub``, ``transpose``, ``concat``: entry by entry;
* ``solve`` X = A^-1 B: of a matrix known symmetric positive definite (a ``Step`` with ``spd``,
  the reduced mass matrix S^T M S) of render.PY_LDLT_FROM rows or more -- where render.py
  prints it as LDL^T, without a determinant -- by the unrolled LDL^T factorisation
  A = L D L^T (Golub & Van Loan, Matrix Computations, sec. 4.1; no pivoting is needed for a
  positive definite matrix): d_j = a_jj - sum_{k<j} l_jk w_jk, w_ij = a_ij - sum_{k<j} l_ik w_jk,
  l_ij = w_ij / d_j (w_ij = l_ij d_j), then L y = b, z = D^-1 y, L^T x = z -- about n^3/3 + 2 n^2
  operations, against the adjugate's n! growth; otherwise (up to 3 x 3, where the adjugate is
  as cheap and the C kernels' arithmetic is kept, and any other matrix) the adjugate over the
  determinant printed by render.py (``solve_temps``, ``det``,
  ``solve_entries``).
"""

from __future__ import annotations

import ast
import functools
import re
from collections import Counter

__all__ = ["python_body"]

ZERO = "0"


def _sum(terms: list[tuple[str, str]], first: str = ZERO, sign: str = "+") -> str:
    """``first sign a1*b1 sign a2*b2 ...`` without the zero factors (``0`` if nothing is left)."""
    parts = [f"{a}*{b}" for a, b in terms if ZERO not in (a, b)]
    if first == ZERO:
        if not parts:
            return ZERO
        head, parts = (parts[0] if sign == "+" else f"-{parts[0]}"), parts[1:]
    else:
        head = first
    return "".join([head, *(f" {sign} {p}" for p in parts)])


class _Body:
    def __init__(self, kc):
        self.lines: list[tuple[str, str]] = [*kc.abbreviations, *kc.temporaries]
        self.values: dict[str, list[list[str]]] = {}
        for a, name in zip(kc.spec.args, kc.argnames, strict=True):
            self.values[name] = [[f"{name}[{i}]"] for i in range(len(a.symbols))]

    def bind(self, name: str, code: str) -> str:
        """``name = code`` unless the code is a name already or zero; returns the operand."""
        if code == ZERO or code.isidentifier():
            return code
        self.lines.append((name, code))
        return name

    def matrix(self, out: str, rows: list[list[str]]) -> None:
        self.values[out] = [[self.bind(f"{out}_{i}_{j}", c) for j, c in enumerate(row)]
                            for i, row in enumerate(rows)]


NAME = re.compile(r"(?<![\w.])[A-Za-z_]\w*")
#: An entry symbol _a{i}_{j}, _b{i}_{j} of a closed-form solve or one of its temporaries _s{i}.
SOLVE_NAME = re.compile(r"\b(?:_[ab]\d+_\d+|_s\d+)\b")


def python_body(kc, hoist: bool = False) -> dict:
    """Statements and result of a printed kernel (render.py ``KernelCode``): ``lines`` a list
    of (name, code), ``result`` the returned entries in row-major order, and with ``hoist``
    ``constants``: the statements that read the parameters ``p`` alone, taken out of
    ``lines`` (kernels.py computes them once per parameter vector; the same operations, so
    the same values); ``unpack`` and ``constants_unpack`` the argument unpacking of the names
    each reads."""
    b = _Body(kc)
    for blk in kc.blocks:
        rows = [["0"] * blk["cols"] for _ in range(blk["rows"])]
        for i, j, code in blk["all_entries"]:
            rows[i][j] = code
        b.matrix(blk["name"], rows)
    for st in kc.steps:
        op, out, args = st["op"], st["out"], st["args"]
        A = b.values[args[0]]
        if op == "transpose":
            b.values[out] = [list(col) for col in zip(*A, strict=True)]
        elif op == "concat":
            b.values[out] = A + b.values[args[1]]
        elif op in ("add", "sub"):
            B = b.values[args[1]]
            rows = []
            for ra, rb in zip(A, B, strict=True):
                row = []
                for x, y in zip(ra, rb, strict=True):
                    if y == ZERO:
                        row.append(x)
                    elif x == ZERO:
                        row.append(y if op == "add" else f"-{y}")
                    else:
                        row.append(f"{x} {'+' if op == 'add' else '-'} {y}")
                rows.append(row)
            b.matrix(out, rows)
        elif op == "matvec":
            B = b.values[args[1]]
            b.matrix(out, [[_sum(list(zip(ra, col, strict=True))) for col in zip(*B, strict=True)]
                           for ra in A])
        elif op == "solve":
            B = b.values[args[1]]
            if st["det"] is None:  # render.py chose LDL^T (render.PY_LDLT_FROM)
                b.values[out] = _ldlt(b, out, A, B)
            else:
                _adjugate(b, st, out, A, B)
        else:  # pragma: no cover - kernels.py's OPS
            raise ValueError(op)
    res = b.values[kc.result]
    result = [c for row in res for c in row]
    lines = _read(b.lines, result)
    varying = _varying(kc, lines)
    lines = [(n, _negation_second(_reassociated(c, varying) if n in varying else c))
             for n, c in lines]
    out = {"lines": lines, "result": result, "constants": []}
    if hoist:
        out["lines"], out["constants"] = _hoist(kc, lines)
    out["unpack"] = _unpacked(kc.unpack, out["lines"], result)
    out["constants_unpack"] = _unpacked(kc.unpack, out["constants"], [])
    return out


def _unpacked(unpack: list[tuple[list[str], str]], lines: list[tuple[str, str]],
              result: list[str]) -> list[tuple[list[str], str]]:
    """The argument unpacking (render.py KernelCode) of the names ``lines`` and ``result``
    read, the others ``_``; an argument none of whose names is read is not unpacked."""
    reads = {n for code in [*(c for _, c in lines), *result] for n in NAME.findall(code)}
    out = []
    for names, arg in unpack:
        kept = [n if n in reads else "_" for n in names]
        if set(kept) != {"_"}:
            out.append((kept, arg))
    return out


def _read(lines: list[tuple[str, str]], result: list[str]) -> list[tuple[str, str]]:
    """The statements the result reads, directly or not (an LDL^T solve reads the lower
    triangle of its matrix only: the upper one is not computed), in order."""
    live = {n for code in result for n in NAME.findall(code)}
    kept = []
    for name, code in reversed(lines):
        if name in live:
            kept.append((name, code))
            live |= set(NAME.findall(code))
    return kept[::-1]


def _varying(kc, lines: list[tuple[str, str]]) -> set[str]:
    """The names of a body that read the state (every argument but ``p``), directly or not."""
    varying = {name for name, arg in zip(kc.argnames, kc.spec.args, strict=True)
               if arg.name != "p"}
    varying |= {n for names, arg in kc.unpack if arg != "_p" for n in names}
    bound = Counter(name for name, _ in lines)
    varying |= {n for n, k in bound.items() if k > 1}  # rebound (the solves' _det, _inv)
    for name, code in lines:
        if name in varying or varying & set(NAME.findall(code)):
            varying.add(name)
    return varying


def _hoist(kc, lines: list[tuple[str, str]]) -> tuple[list, list]:
    """(lines that read the state, lines that read the parameters alone), each in order; the
    state lines' own parameter-only parts (the leading factors of a product, the leading
    terms of a sum, as Python groups them: (a*b)*x; :func:`_gathered` put them there) become
    constants ``_k<i>`` too."""
    varying = _varying(kc, lines)
    state, constants = [], []
    folded: dict[str, str] = {}
    for name, code in lines:
        if name in varying:
            state.append((name, _fold(code, varying, folded, constants)))
        else:
            constants.append((name, code))
    return state, constants


def _map_children(node: ast.AST, fn) -> ast.AST:
    """``node`` with each child expression replaced by ``fn`` of it (in place)."""
    for field, value in ast.iter_fields(node):
        if isinstance(value, ast.expr):
            setattr(node, field, fn(value))
        elif isinstance(value, list):
            setattr(node, field, [fn(v) if isinstance(v, ast.expr) else v for v in value])
    return node


class _Pass:
    """One rewrite of a syntax tree: whether it moved anything, and (:meth:`reads`) which
    subtrees read a name of ``varying``, each found once (by node identity)."""

    def __init__(self, varying: set[str] = frozenset()) -> None:
        self.varying, self.changed, self._reads = varying, False, {}

    def reads(self, node: ast.AST) -> bool:
        got = self._reads.get(id(node))
        if got is None:
            got = (node.id in self.varying if isinstance(node, ast.Name)
                   else any(self.reads(c) for c in ast.iter_child_nodes(node)))
            self._reads[id(node)] = got, node  # the node kept: its id is not reused
            return got
        return got[0]


def _gathered(node: ast.AST, varying: set[str], run: _Pass | None = None) -> ast.AST:
    """``node`` with, in each product or sum of two or more parameter-only operands among
    others, these first (x*a*b -> (a*b)*x, a + x - b -> (a - b) + x, x - a - b ->
    x - (a + b); reassociated, equal up to rounding), so that they are one constant
    (``run`` records whether anything moved)."""
    run = _Pass(varying) if run is None else run
    node = _map_children(node, lambda child: _gathered(child, varying, run))
    if not (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult | ast.Add | ast.Sub)):
        return node
    product = isinstance(node.op, ast.Mult)
    ops = ast.Mult if product else (ast.Add, ast.Sub)
    terms, head = [], node  # the left spine: ((t0 op1 t1) op2 t2) ...
    while isinstance(head, ast.BinOp) and isinstance(head.op, ops):
        terms.append((head.op, head.right))
        head = head.left
    terms.append((ast.Mult() if product else ast.Add(), head))
    terms.reverse()
    fixed = [t for t in terms if not run.reads(t[1])]
    if len(fixed) < 2 or len(fixed) == len(terms) or terms[:len(fixed)] == fixed:
        return node
    run.changed = True
    rest = [t for t in terms if run.reads(t[1])]
    flip = not product and isinstance(fixed[0][0], ast.Sub)  # -a ... - b -> ... - (a + b)
    if flip:
        fixed = [(ast.Sub() if isinstance(o, ast.Add) else ast.Add(), t) for o, t in fixed]
    k = fixed[0][1]
    for o, t in fixed[1:]:
        k = ast.BinOp(k, o, t)
    if not flip:
        for o, t in rest:
            k = ast.BinOp(k, o, t)
        return k
    o0, out = rest[0]
    if isinstance(o0, ast.Sub):
        out = ast.UnaryOp(ast.USub(), out)
    for o, t in rest[1:]:
        out = ast.BinOp(out, o, t)
    return ast.BinOp(out, ast.Sub(), k)


def _without_negation(node: ast.AST) -> ast.AST | None:
    """x for a term -x or (-x)*y*... (the negation leftmost in the product: -(x*y...)),
    else None."""
    if _is_negated(node):
        return node.operand
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult):
        inner = _without_negation(node.left)
        return None if inner is None else ast.BinOp(inner, ast.Mult(), node.right)
    return None


def _swapped(node: ast.AST, run: _Pass) -> ast.AST:
    node = _map_children(node, lambda child: _swapped(child, run))
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        x = _without_negation(node.left)
        if x is not None and _without_negation(node.right) is None:
            run.changed = True
            return ast.BinOp(node.right, ast.Sub(), x)
    return node


@functools.lru_cache(maxsize=1 << 16)
def _negation_second(code: str) -> str:
    """``code`` with each sum's leading pair -x + y written y - x (and -x*z + y as
    y - x*z): one negation fewer and the same value in floating point (y - x is -x + y
    exactly; (-x)*z is -(x*z)); the later terms are added as before."""
    return _rewritten(code, _swapped, _Pass()) if "-" in code else code


def _rewritten(code: str, transform, run: _Pass) -> str:
    """``code`` through ``transform(tree, run)`` of its expression tree (unchanged text
    where nothing moves: ``run.changed`` unset)."""
    after = transform(ast.parse(code, mode="eval").body, run)
    return ast.unparse(after) if run.changed else code


def _reassociated(code: str, varying: set[str]) -> str:
    """``code`` through :func:`_gathered` (unchanged text where nothing moves); memoized on
    the code and which of its names vary (the kernels of a tree's recursions share their
    named values' lines)."""
    return _reassociated_memo(code, frozenset(n for n in NAME.findall(code) if n in varying))


@functools.lru_cache(maxsize=1 << 16)
def _reassociated_memo(code: str, varying: frozenset[str]) -> str:
    return _rewritten(code, lambda tree, run: _gathered(tree, varying, run), _Pass(varying))


def _fold(code: str, varying: set[str], folded: dict[str, str],
          constants: list[tuple[str, str]]) -> str:
    """``code`` with its largest parameter-only subexpressions named (``folded``: code ->
    name, new ones appended to ``constants``); the same operations on the same operands.
    A line found to have none (:data:`_UNFOLDED`, by its code and which of its names vary)
    is not parsed again."""
    key = (code, frozenset(n for n in NAME.findall(code) if n in varying))
    if key in _UNFOLDED:
        return code
    tree = ast.parse(code, mode="eval").body
    names: dict[int, set[str]] = {}

    def collect(node: ast.AST) -> set[str]:  # every subtree's names, bottom up, once
        got = {node.id} if isinstance(node, ast.Name) else set()
        for child in ast.iter_child_nodes(node):
            got |= collect(child)
        names[id(node)] = got
        return got

    collect(tree)
    changed = False

    def visit(node: ast.AST) -> ast.AST:
        nonlocal changed
        used = names[id(node)]
        if isinstance(node, ast.BinOp | ast.UnaryOp | ast.Call) and used and not used & varying:
            text = ast.unparse(node)
            if text not in folded:
                folded[text] = f"_k{len(folded)}"
                constants.append((folded[text], text))
            changed = True
            return ast.Name(folded[text], ast.Load())
        return _map_children(node, visit)

    tree = visit(tree)
    if not changed:
        if len(_UNFOLDED) > 1 << 16:
            _UNFOLDED.clear()
        _UNFOLDED.add(key)
    return ast.unparse(tree) if changed else code


#: (code, its varying names) of the lines :func:`_fold` left as they were
_UNFOLDED: set[tuple[str, frozenset]] = set()


def _adjugate(b: _Body, st: dict, out: str, A: list[list[str]], B: list[list[str]]) -> None:
    """X = A^-1 B as render.py printed it, its entry symbols _a{i}_{j}, _b{i}_{j} replaced by
    the operands."""
    n, cols = st["n"], st["cols"]
    operand = {f"_a{i}_{j}": A[i][j] for i in range(n) for j in range(n)}
    operand |= {f"_b{i}_{j}": B[i][j] for i in range(n) for j in range(cols)}

    def sub(code: str) -> str:  # the operands in, the zero entries' terms out
        return _without_zeros(SOLVE_NAME.sub(lambda m: operand.get(m.group(0), m.group(0)),
                                             code))

    for name, code in st["solve_temps"]:
        code = sub(code)
        if code == ZERO or code.isidentifier():  # a temporary of zeros: its value read in
            operand[name] = code
        else:
            b.lines.append((name, code))
    b.lines += [("_det", sub(st["det"])), ("_inv", "1.0/_det")]
    rows = [[ZERO] * cols for _ in range(n)]
    for i, j, code in st["solve_entries"]:
        rows[i][j] = sub(code)
    b.matrix(out, rows)


def _is_zero(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant) and node.value == 0


def _drop_zeros(node: ast.AST) -> ast.AST:
    """``node`` without the products by the literal 0 and the sums with it: 0*x -> 0,
    x + 0 -> x, 0 - x -> -x, -0 -> 0, and the negations this leaves moved into the sums:
    x*-(y) -> -(x*y), x + -(y) -> x - y (bottom up; each the same value in floating point)."""
    node = _map_children(node, _drop_zeros)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd) \
            and _is_zero(node.operand):
        return node.operand
    if _is_negated(node) and _is_negated(node.operand):
        return node.operand.operand
    if not isinstance(node, ast.BinOp):
        return node
    left, right = _is_zero(node.left), _is_zero(node.right)
    if isinstance(node.op, ast.Mult) and (left or right):
        return ast.Constant(0)
    if isinstance(node.op, ast.Add | ast.Sub) and right:
        return node.left
    if isinstance(node.op, ast.Add) and left:
        return node.right
    if isinstance(node.op, ast.Sub) and left:
        return _negated(node.right)
    if isinstance(node.op, ast.Mult) and _is_negated(node.right):  # x*-(y) -> -(x*y)
        return _negated(ast.BinOp(node.left, node.op, node.right.operand))
    if isinstance(node.op, ast.Add | ast.Sub) and _is_negated(node.right):  # x + -y -> x - y
        op = ast.Sub() if isinstance(node.op, ast.Add) else ast.Add()
        return ast.BinOp(node.left, op, node.right.operand)
    return node


def _is_negated(node: ast.AST) -> bool:
    return isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub)


def _negated(node: ast.AST) -> ast.AST:
    """-node, a double negation cancelled."""
    return node.operand if _is_negated(node) else ast.UnaryOp(ast.USub(), node)


def _without_zeros(code: str) -> str:
    """``code`` (a closed-form solve's, the zero entries of its matrices substituted) without
    its terms that are products by zero: an entry that is zero for every state costs
    nothing. (0*x is 0 for a finite x; the C kernels, which multiply, give nan for an
    infinite x where these give 0: both are past a failed solve.)"""
    if not re.search(r"(?<![\w.])0(?![\w.])", code):
        return code
    return ast.unparse(_drop_zeros(ast.parse(code, mode="eval").body))


def _ldlt(b: _Body, out: str, A: list[list[str]], B: list[list[str]]) -> list[list[str]]:
    """X = A^-1 B by A = L D L^T (module docstring); A's lower triangle is read."""
    n, cols = len(A), len(B[0])
    L = [[ZERO] * n for _ in range(n)]
    W = [[ZERO] * n for _ in range(n)]
    inv = []
    for j in range(n):
        d = b.bind(f"_d{j}", _sum([(L[j][k], W[j][k]) for k in range(j)], A[j][j], "-"))
        inv.append(b.bind(f"_id{j}", f"1.0/{d}"))
        for i in range(j + 1, n):
            W[i][j] = b.bind(f"_w{i}_{j}",
                             _sum([(L[i][k], W[j][k]) for k in range(j)], A[i][j], "-"))
            L[i][j] = ZERO if W[i][j] == ZERO else b.bind(f"_l{i}_{j}", f"{W[i][j]}*{inv[j]}")
    X = [[ZERO] * cols for _ in range(n)]
    for c in range(cols):
        y = []
        for i in range(n):
            y.append(b.bind(f"_y{i}_{c}", _sum([(L[i][k], y[k]) for k in range(i)], B[i][c], "-")))
        z = [ZERO if y[i] == ZERO else b.bind(f"_z{i}_{c}", f"{y[i]}*{inv[i]}") for i in range(n)]
        for i in reversed(range(n)):
            X[i][c] = b.bind(f"{out}_{i}_{c}",
                             _sum([(L[k][i], X[k][c]) for k in range(i + 1, n)], z[i], "-"))
    return X
