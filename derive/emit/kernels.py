"""Kernel descriptions: which quantities become kernels, with what arguments (language-neutral).

A kernel is a set of symbolic *blocks* (matrices of expressions in the arguments), CSE'd
together, followed by a few *steps* of small dense linear algebra on named blocks or arguments
(solve, transpose, matvec, add, sub, concat) that keep the small linear solves inside the
generated code. Templates turn a KernelSpec into Python or C; no decisions are made there.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import sympy as sp

from derive.derivation import Derivation
from derive.emit import law
from derive.emit.factoring import factored, factored_sums, shared_ops, topological
from derive.errors import ModelError
from derive.mechanics import composite_inertia, newton_euler
from derive.mechanics.outputs import FamilyAnalysis
from derive.mechanics.planar import canon
from derive.mechanics.tree import dynamics as tree_dynamics
from derive.mechanics.tree.named import needed, resolve, shared_named
from derive.spec import POSE, Point, pose_heading, pose_speed, pose_yaw_rate, symbols

OPS = ("solve", "transpose", "matvec", "add", "sub", "concat")
#: A tree kernel with an entry of more terms than this is factored all the same (the
#: printers' syntax trees of an unfactored sum of hundreds of terms nest too deep); the
#: derivation writes a tree's kinetic energy in Horner form already, m terms of m speeds
#: (derivation.py), which a 40-joint chain's stays under
LONG_SUM = 64
#: A tree model's kernel that reads none of the tree's definitions and whose expressions have
#: more distinct subexpressions than this (the posture figure's points of a long chain,
#: nested products of rotations) takes its shared subexpressions as definitions
#: (tree/named.py ``shared_named``) instead of SymPy's CSE and the factoring of them
LONG_GRAPH = 2000


@dataclass(frozen=True)
class Arg:
    """A kernel argument: its name and the symbols of its last axis, in order."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    meaning: str


@dataclass(frozen=True)
class Step:
    """out = op(*args) on named blocks or arguments; op is one of OPS. ``spd``: the matrix
    of a solve is symmetric positive definite (a mass matrix), so a large one is solved by
    an unrolled LDL^T factorization instead of the closed form (render.py for C,
    pybody.py for Python, each from its own measured size)."""

    op: str
    out: str
    args: tuple[str, ...]
    spd: bool = False


@dataclass
class KernelSpec:
    """One kernel: arguments, symbolic blocks, linear-algebra steps, the returned name."""

    name: str
    meaning: str
    args: tuple[Arg, ...]
    blocks: dict[str, sp.Matrix]
    steps: tuple[Step, ...] = ()
    result: str = "out"
    entries: tuple[str, ...] = ()  # names of the result's entries, for vectors that have them
    scalar: bool = False  # a 1x1 result returned with the batch shape alone
    #: the named blocks of a fused vector result: name -> (offset, shape), in order
    layout: dict[str, tuple[int, tuple[int, ...]]] = field(default_factory=dict)
    #: straight-line values the blocks' entries may read, (symbol, value) in order, each
    #: value in the arguments and earlier symbols (the Newton-Euler recursion's frames)
    definitions: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()
    #: whether render.py factors the sums of its CSE (derive/emit/factoring.py): not for a
    #: kernel of a tree's named recursion whose entries are short sums (at most
    #: :data:`LONG_SUM` terms), which it shortens by 1-3% (a 10-joint chain's forward
    #: dynamics 3352 -> 3305, TIAGo's 2407 -> 2350) at five to seven times the CSE's time
    factor: bool = True
    #: whether ``definitions`` are those of the derivation's (``Derivation.definitions``, the
    #: tree's recursions) that the blocks read: render.py then CSEs the derivation's
    #: definitions once for every such kernel (:func:`cse_pooled`), not once per kernel
    pooled: bool = False
    #: whether render.py CSEs the kernel by :func:`graph_cse` (the pooled kernels and those
    #: of named shared subexpressions; not the forward dynamics, whose count is a target)
    graph: bool = False
    shape: tuple[int, ...] = field(init=False)

    def __post_init__(self) -> None:
        r, c = dims(self)[self.result]
        self.shape = () if self.scalar else ((r,) if c == 1 else (r, c))


def dims(spec: KernelSpec) -> dict[str, tuple[int, int]]:
    """(rows, cols) of every argument, block and step result of a kernel."""
    shapes: dict[str, tuple[int, int]] = {a.name: (len(a.symbols), 1) for a in spec.args}
    shapes.update({k: v.shape for k, v in spec.blocks.items()})
    for st in spec.steps:
        a = shapes[st.args[0]]
        if st.op == "solve":
            shapes[st.out] = shapes[st.args[1]]
        elif st.op == "transpose":
            shapes[st.out] = (a[1], a[0])
        elif st.op == "matvec":
            shapes[st.out] = (a[0], shapes[st.args[1]][1])
        elif st.op == "concat":
            shapes[st.out] = (a[0] + shapes[st.args[1]][0], 1)
        else:
            shapes[st.out] = a
    return shapes


def _fresh(base: str, k: int, mdl) -> tuple[sp.Symbol, ...]:
    """Entry symbols base1..basek of a command argument, renamed base_cmd1.. if any of them
    is already a model symbol (clmm's speeds are u1, u2: the same SymPy symbols as u1, u2)."""
    taken = {s.name for s in (*symbols(mdl.coordinates), *symbols(mdl.speeds),
                              *symbols(mdl.inputs), *symbols(mdl.params), *mdl.qd)}
    taken |= {s.name for s, _ in mdl.abbreviations}
    taken |= {c.name for fam in mdl.outputs for c in fam.constants}
    names = [f"{base}{i + 1}" for i in range(k)]
    if taken & set(names):
        names = [f"{base}_cmd{i + 1}" for i in range(k)]
    return tuple(sp.Symbol(n, real=True) for n in names)


def kernel_specs(dv: Derivation) -> list[KernelSpec]:
    """Every kernel of a model, in a stable order (core kernels, then per output family)."""
    mdl = dv.model
    q = Arg("q", symbols(mdl.coordinates), "generalized coordinates")
    qd = Arg("qd", tuple(mdl.qd), "generalized velocities")
    eta = Arg("eta", symbols(mdl.speeds), "independent speeds, q' = S(q) eta")
    tau = Arg("tau", symbols(mdl.inputs), "input torques / forces")
    u = Arg("u", _fresh("u", len(mdl.speeds), mdl), "commanded speed accelerations eta'")
    p = Arg("p", symbols(mdl.params), "model parameters")
    qdot = dv.S * mdl.eta
    constrained = dv.A.rows > 0
    specs = [
        KernelSpec("mass_matrix", "mass matrix M(q)", (q, p), {"out": dv.M}),
        KernelSpec("bias", "velocity terms V(q, q') (Christoffel form)", (q, qd, p),
                   {"out": dv.V}),
        KernelSpec("input_matrix", "input matrix E(q)", (q, p), {"out": dv.E}),
        *([KernelSpec("constraint_matrix", "constraint matrix A(q)", (q, p), {"out": dv.A}),
           KernelSpec("constraint_residual", "constraint residual A(q) q'", (q, qd, p),
                      {"out": dv.A * mdl.qd})] if constrained else []),
        KernelSpec("null_space", "null-space basis S(q), q' = S eta", (q, p), {"out": dv.S}),
        KernelSpec("reduced_mass_matrix", "reduced mass matrix S^T M S", (q, p),
                   {"out": dv.M_red}),
        KernelSpec("reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", (q, eta, p),
                   {"out": dv.V_red}),
        KernelSpec("kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", (q, eta, p),
                   {"out": sp.Matrix([dv.kinetic_energy])}, scalar=True),
        _forward_dynamics(dv, q, eta, tau, p, qdot),
        KernelSpec("linearizing_torque", "tau = S^T M S u + V' (paper 000 eq. 12)",
                   (q, eta, u, p), {"Mr": dv.M_red, "Vr": dv.V_red},
                   (Step("matvec", "Mu", ("Mr", "u")), Step("add", "out", ("Mu", "Vr")))),
    ]
    if dv.G is not None:
        specs[-1] = KernelSpec("linearizing_torque", "tau = S^T M S u + V' + G'",
                               (q, eta, u, p), {"Mr": dv.M_red, "Vr": dv.V_red + dv.G_red},
                               (Step("matvec", "Mu", ("Mr", "u")),
                                Step("add", "out", ("Mu", "Vr"))))
        specs += [
            KernelSpec("potential_energy", "potential energy U(q) = -sum m g . p", (q, p),
                       {"out": sp.Matrix([dv.potential_energy])}, scalar=True),
            KernelSpec("gravity", "generalized gravity forces G(q) = dU/dq", (q, p),
                       {"out": dv.G}),
            KernelSpec("reduced_gravity", "reduced gravity forces G' = S^T G", (q, p),
                       {"out": dv.G_red}),
        ]
    if dv.holonomic.rows:
        specs += [
            KernelSpec("holonomic_residual", "configuration constraints f(q) (zero on the "
                       "constraint manifold)", (q, p), {"out": dv.holonomic}),
            KernelSpec("holonomic_jacobian", "df/dq of the configuration constraints", (q, p),
                       {"out": dv.constraints.F}),
        ]
    specs += _observable_specs(dv, q, eta, p)
    for fam in dv.families:
        specs.extend(_family_specs(dv, fam, q, eta, p))
    if dv.definitions:  # the tree's named intermediates, those each kernel reads
        for spec in specs:
            if not spec.definitions:
                spec.definitions = needed(dv.definitions, [e for blk in spec.blocks.values()
                                                           for e in blk])
                spec.pooled = bool(spec.definitions)
            if not spec.definitions and shared_ops([e for blk in spec.blocks.values()
                                                    for e in blk]) > LONG_GRAPH:
                _named_blocks(spec)
            spec.factor = not spec.definitions or max(
                (len(sp.Add.make_args(e)) for blk in spec.blocks.values() for e in blk),
                default=0) > LONG_SUM
    return specs


def _named_blocks(spec: KernelSpec) -> None:
    """``spec``'s blocks with their shared subexpressions named as its definitions
    (tree/named.py ``shared_named``; the posture figure's points of a long chain)."""
    names = list(spec.blocks)
    flat = [e for blk in spec.blocks.values() for e in blk]
    spec.definitions, flat = (tuple(x) for x in shared_named(flat, f"_{spec.name}_"))
    spec.graph = True
    it = iter(flat)
    spec.blocks = {n: sp.Matrix(spec.blocks[n].rows, spec.blocks[n].cols,
                                [next(it) for _ in range(len(spec.blocks[n]))]) for n in names}


def _forward_dynamics(dv: Derivation, q: Arg, eta: Arg, tau: Arg, p: Arg,
                      qdot: sp.Matrix) -> KernelSpec:
    """[q', eta'] = [S eta, M'^-1 (S^T E tau - V' - G')]; S^T E = I and no gravity (the
    planar models) keep the plain tau - V'.

    Where the model's bodies hang on chains of elementary rotations, V' + G' may be
    evaluated body by body by the recursive Newton-Euler algorithm
    (derive/mechanics/newton_euler.py; O(n) against the Christoffel form's O(n^3) terms) and
    M' from the subtrees' composite inertias (derive/mechanics/composite_inertia.py), their
    frames kept as definitions. Each is taken where the kernel's code then counts fewer
    operations, counted without a CSE (factoring.shared_ops: every distinct subexpression
    once; render.py CSEs the winner alone): V' + G' first (with the derived M'), then M'
    with its sums factored (derive/emit/factoring.py, with that V' + G'). The forward
    dynamics as printed: ur5 1550 -> 579 (the recursion; its derived M' factors well),
    mobile_ur5 3520 -> 844 and spatial_mm 556 -> 391 (both); the double pendulum and the
    rolling disc keep the derived forms (fewer operations)."""
    derived = dv.V_red if dv.G_red is None else dv.V_red + dv.G_red
    # E' = I only when square (eye(2, 1) is the 2x1 [1, 0]: one input of two speeds)
    inputs = [] if dv.E_red == sp.eye(dv.E_red.shape[0]) else [dv.E_red]

    def ops(Mr: tuple, Vr: tuple, factor: bool = False) -> int:
        # the kernel's blocks and definitions as render.py CSEs them
        exprs = [*(v for _, v in (*Mr[0], *Vr[0])), *(e for blk in (qdot, Mr[1], Vr[1],
                                                                    *inputs) for e in blk)]
        return shared_ops(factored_sums(exprs) if factor else exprs)

    mdl = dv.model
    if mdl.tree_dynamics:  # the tree's CRBA and one RNEA pass with gravity, or the ABA
        ne = tree_dynamics.bias_and_gravity(mdl, dv.S, rate=dv.null_space_rate)
        # the derivation's definitions that M', S eta and the RNEA pass read (a named S's)
        Mc = (needed(dv.definitions, [*dv.M_red, *qdot, *(v for _, v in ne[0]), *ne[1]]),
              dv.M_red)
        Vc = (tuple(ne[0]), ne[1])
        aba = tree_dynamics.articulated(mdl, dv.S, dv.E_red * sp.Matrix(tau.symbols))
        if aba is not None and shared_ops([*(v for _, v in aba[0]), *aba[1]]) < (
                ops(Mc, Vc) + solve_ops(len(mdl.eta))):
            return KernelSpec("forward_dynamics", "[q', eta'] = [S eta, eta'] by the "
                              "articulated-body algorithm (M' eta' = S^T E tau - V' - G')",
                              (q, eta, tau, p), {"qdot": qdot, "etad": aba[1]},
                              (Step("concat", "out", ("qdot", "etad")),),
                              definitions=tuple(aba[0]))
    else:
        mass: list[tuple] = [((), dv.M_red)]  # (definitions, matrix): the first of the fewest
        bias: list[tuple] = [((), derived)]
        if mdl.tree is not None:  # the recursions over the tree, their definitions kept
            recursive = tree_dynamics.bias_and_gravity(mdl, dv.S)
            composite = tree_dynamics.reduced_mass(mdl, dv.S)
        else:  # chains recovered from the bodies' expressions (hand-written models)
            recursive = newton_euler.steps(mdl, dv.S)
            composite = composite_inertia.steps(mdl, dv.S)
        if recursive is not None:
            bias += [((), resolve(*recursive)), (tuple(recursive[0]), recursive[1])]
        if composite is not None:
            mass.append((tuple(composite[0]), composite[1]))
        Vc = min(bias, key=lambda Vc: ops(mass[0], Vc))
        # M' after factoring: the derived M''s expanded sums factor well (the UR5's 733
        # against the composite inertias' 816, as weighed here)
        Mc = min(mass, key=lambda Mc: ops(Mc, Vc, factor=True)) if len(mass) > 1 else mass[0]
    definitions, Mr, Vr = (*Mc[0], *Vc[0]), Mc[1], Vc[1]
    blocks = {"qdot": qdot, "Mr": Mr, "Vr": Vr}
    steps = [Step("sub", "rhs", ("tau", "Vr"))]
    if inputs:
        blocks["Er"] = dv.E_red
        steps = [Step("matvec", "Et", ("Er", "tau")), Step("sub", "rhs", ("Et", "Vr"))]
    meaning = ("[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]" if len(blocks) == 3
               and dv.G_red is None else
               "[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]")
    return KernelSpec("forward_dynamics", meaning, (q, eta, tau, p), blocks,
                      (*steps, Step("solve", "etad", ("Mr", "rhs"), spd=True),
                       Step("concat", "out", ("qdot", "etad"))), definitions=definitions)


def solve_ops(m: int) -> int:
    """About the operations of an unrolled LDL^T solve of m equations (m^3/3 + 2 m^2: the
    factorization and the two substitutions), which a kernel's count of its blocks leaves
    out: what the articulated-body algorithm, which solves as it goes, is weighed against."""
    return m ** 3 // 3 + 2 * m * m


def graph_cse(exprs: list, symbols) -> tuple[list, list]:
    """SymPy's CSE without its search for shared parts of sums' and products' operands
    (``opt_cse``: a*b in a*b*c and a*b*d): the repeated subexpressions of the graph named,
    in canonical order. For the named values of a tree's recursions (short sums of products,
    thousands of them), where that search takes three quarters of the time and saves 2% of
    the operations (a 20-joint chain's definitions: 3.5 s, 16,797 operations; this 0.9 s,
    17,196)."""
    from sympy.simplify.cse_main import tree_cse

    return tree_cse(list(exprs), symbols, opt_subs={}, order="canonical")


def cse_with_definitions(exprs: list, definitions=(), graph: bool = False
                         ) -> tuple[list, list]:
    """(replacements, reduced) of ``sp.cse(exprs)`` (temporaries ``_tmp<i>``), the values of
    ``definitions`` (KernelSpec) CSE'd with them: the definitions join the replacements,
    each after every temporary and definition it reads and otherwise in the order of the
    replacements, then of the definitions (Kahn's topological order, smallest index first;
    deterministic); those the entries do not read, directly or not, are left out. Memoized:
    kernels of the same blocks (M and M' where S = 1) are CSE'd once. ``graph``: by
    :func:`graph_cse` (a tree model's recursions)."""
    replacements, reduced = _cse(tuple(exprs), tuple(definitions), graph)
    return list(replacements), list(reduced)


def _any_cse(exprs: list, symbols, graph: bool) -> tuple[list, list]:
    return graph_cse(exprs, symbols) if graph else sp.cse(exprs, symbols=symbols,
                                                          order="canonical")


@functools.lru_cache(maxsize=16)
def _cse(exprs: tuple, definitions: tuple, graph: bool = False) -> tuple[list, list]:
    symbols = sp.numbered_symbols("_tmp")
    if not definitions:
        return _any_cse(list(exprs), symbols, graph)
    k = len(definitions)
    replacements, reduced = _any_cse([v for _, v in definitions] + list(exprs), symbols, graph)
    items = list(replacements) + [(s, v) for (s, _), v in zip(definitions, reduced[:k],
                                                               strict=True)]
    # what the entries never read (the root frame's moment: no joint turns it) is dropped
    kept = topological([(s, sp.sympify(v)) for s, v in items], list(range(len(items))),
                       [sp.sympify(e) for e in reduced[k:]])
    # a definition CSE'd down to another name (or its negative) is that name: no copy
    out, entries, _ = _dealiased(kept, reduced[k:])
    return out, entries


def _dealiased(items: list, entries: list) -> tuple[list, list, dict]:
    """(items, entries, aliases): the assignments that copy a name or its negative dropped,
    their readers reading that name (``items`` in an order where each follows what it
    reads)."""
    alias: dict[sp.Symbol, sp.Expr] = {}
    out = []
    for s, v in items:
        if alias:
            v = v.xreplace(alias)
        if v.is_Symbol or (v.is_Mul and len(v.args) == 2 and v.args[0] is sp.S.NegativeOne
                           and v.args[1].is_Symbol):  # x or -x
            alias[s] = v
        else:
            out.append((s, v))
    return out, [sp.sympify(e).xreplace(alias) for e in entries], alias


@functools.lru_cache(maxsize=4)
def _pool(definitions: tuple) -> tuple[tuple, dict, int]:
    """A derivation's definitions CSE'd once (:func:`cse_pooled`): (assignments in order,
    aliases, the number of temporaries)."""
    replacements, reduced = graph_cse([v for _, v in definitions], sp.numbered_symbols("_tmp"))
    items = list(replacements) + [(s, sp.sympify(v)) for (s, _), v in
                                  zip(definitions, reduced, strict=True)]
    items = topological(items, list(range(len(items))), [s for s, _ in items])
    items, _, alias = _dealiased(items, [])
    return tuple(items), alias, len(replacements)


def cse_pooled(exprs: list, pool) -> tuple[list, list]:
    """(replacements, reduced) of ``exprs`` that read the definitions ``pool`` (a
    derivation's): the pool CSE'd once for every kernel of the derivation (memoized; by
    :func:`graph_cse`, as the entries), then
    the entries CSE'd on their own (temporaries continuing the pool's numbering) and the
    assignments they read kept, in order (:func:`cse_with_definitions` CSEs each kernel's
    definitions anew: the same values, the pool's common subexpressions found once; a
    20-joint chain's definitions are read by nine kernels)."""
    items, alias, start = _pool(tuple(pool))
    exprs = [sp.sympify(e).xreplace(alias) for e in exprs]
    new, reduced = graph_cse(exprs, sp.numbered_symbols("_tmp", start=start))
    everything = list(items) + [(s, sp.sympify(v)) for s, v in new]
    kept = topological(everything, list(range(len(everything))),
                       [sp.sympify(e) for e in reduced])
    kept, reduced, _ = _dealiased(kept, reduced)
    return kept, reduced


def cse_factored(exprs: list, definitions=()) -> tuple[list, list]:
    """:func:`cse_with_definitions` with the sums factored (derive/emit/factoring.py): what
    render.py prints (KernelSpec.factor). Memoized like it."""
    replacements, reduced = _cse_factored(tuple(exprs), tuple(definitions))
    return list(replacements), list(reduced)


@functools.lru_cache(maxsize=16)
def _cse_factored(exprs: tuple, definitions: tuple) -> tuple[tuple, tuple]:
    replacements, reduced = factored(*cse_with_definitions(list(exprs), definitions))
    return tuple(replacements), tuple(reduced)


def _observable_specs(dv: Derivation, q: Arg, eta: Arg, p: Arg) -> list[KernelSpec]:
    """observables (scalars and points, one flat vector), and for a model with a pose map
    state_from_pose and heading_turn."""
    mdl = dv.model
    specs = []
    if mdl.observables:
        exprs, entries, layout = [], [], {}
        for ob in mdl.observables:
            if isinstance(ob, Point):
                layout[ob.name] = (len(exprs), (2,))
                exprs += [ob.x, ob.y]
                entries += [f"{ob.name}_x", f"{ob.name}_y"]
            else:
                layout[ob.name] = (len(exprs), ())
                exprs.append(ob.expr)
                entries.append(ob.name)
        specs.append(KernelSpec("observables", "the model's observables and points (manifest "
                                "observables), one flat vector", (q, eta, p),
                                {"out": sp.Matrix(exprs)}, entries=tuple(entries),
                                layout=layout))
    odd = [ln.name for ln in mdl.drawing if ln.kind not in ("link", "base")]
    if odd:
        raise ModelError(mdl.name, f"drawing {odd[0]!r}", "kind must be 'link' or 'base'")
    for kind in ("link", "base"):  # the posture figure's lines (spec.Polyline)
        lines = [ln for ln in mdl.drawing if ln.kind == kind]
        if lines:
            exprs, layout = [], {}
            for ln in lines:
                layout[ln.name] = (len(exprs), (len(ln.points), 3))
                exprs += [c for pt in ln.points for c in pt]
            what = ("links as segments between joint origins" if kind == "link"
                    else "closed outlines of the base and its wheels")
            specs.append(KernelSpec(f"posture_{kind}{'s' if kind == 'link' else ''}",
                                    f"posture figure: {what}, world points (x, y, z) per "
                                    "line (manifest blocks)", (q, p),
                                    {"out": sp.Matrix(exprs)}, layout=layout))
    if mdl.pose is None:
        return specs
    pose = Arg("pose", POSE, "planar pose and speed: x, y, heading, forward speed, yaw rate")
    specs.append(KernelSpec("state_from_pose", "[q; eta] of a planar pose and speed",
                            (pose, p), {"out": sp.Matrix([*mdl.pose.q, *mdl.pose.eta])}))
    specs.append(KernelSpec("heading_turn", "dq of a unit turn of the heading at fixed "
                            "position and zero speed, d q(pose) / d pose_heading", (q, p),
                            {"out": heading_turn(dv)}))
    return specs


def heading_turn(dv: Derivation) -> sp.Matrix:
    """d q(pose) / d pose_heading at zero speed, in the model's heading observable (a model
    with a pose map)."""
    mdl = dv.model
    heading = next(ob.expr for ob in mdl.observables
                   if ob.name == "heading" and not isinstance(ob, Point))
    turn = sp.Matrix(mdl.pose.q).diff(pose_heading).subs({pose_speed: 0, pose_yaw_rate: 0})
    turn = turn.subs(pose_heading, heading)
    left = sorted({s.name for s in turn.free_symbols} & {s.name for s in POSE})
    if left:
        raise ModelError(mdl.name, "pose.q", f"d q / d pose_heading depends on {left}: "
                         "heading_turn needs it in the heading alone")
    return turn.applyfunc(canon)


def _family_specs(dv: Derivation, fa: FamilyAnalysis, q: Arg, eta: Arg, p: Arg):
    name = fa.family.name
    k = len(fa.family.outputs)
    c = (Arg("c", fa.constants, f"constants of the {name} outputs"),) if fa.constants else ()
    v = Arg("v", _fresh("v", k, dv.model), "commanded highest output derivatives y^(r)")
    lower = sp.Matrix([e for _, e in fa.lower_derivatives])
    names = tuple(n for n, _ in fa.lower_derivatives)
    yield KernelSpec(f"{name}_output", f"{fa.family.meaning}: outputs and derivatives below r",
                     (q, eta, *c, p), {"out": lower}, entries=names)
    yield KernelSpec(f"{name}_decoupling", f"decoupling matrix Phi ({name})", (q, eta, *c, p),
                     {"out": fa.decoupling})
    yield KernelSpec(f"{name}_drift", f"drift of y^(r) = drift + Phi u ({name})",
                     (q, eta, *c, p), {"out": fa.drift})
    if fa.det is None:  # a redundant task (J wide): no det, no J^-1 (the runtime resolves it)
        return
    yield KernelSpec(f"{name}_det_decoupling", f"det Phi ({name})", (q, eta, *c, p),
                     {"out": sp.Matrix([fa.det])}, scalar=True)
    factors = sp.Matrix([f.factor for f in fa.factors])
    d_factors = dv.model.jacobian(factors) if fa.factors else None
    if fa.factors:
        yield KernelSpec(f"{name}_det_factors",
                         f"factors of det Phi ({name}), ordered as the manifest's singular_set",
                         (q, eta, *c, p), {"out": factors})
        yield KernelSpec(f"{name}_det_factors_D_q",
                         f"Jacobian of the det Phi factors ({name}) with respect to q",
                         (q, eta, *c, p), {"out": d_factors})
    if law.is_path_following(dv, fa):
        yield _law(dv, fa, q, eta, c, p)
    if fa.family.speeds:  # a velocity map over some speeds: no torque kernels
        return
    gravity = ("", dv.V_red) if dv.G_red is None else (" + G'", dv.V_red + dv.G_red)
    yield KernelSpec(f"{name}_linearizing_torque",
                     f"tau giving y^(r) = v: M' Phi^-1 (v - drift) + V'{gravity[0]} ({name})",
                     (q, eta, v, *c, p),
                     {"Phi": fa.decoupling, "drift": fa.drift, "Mr": dv.M_red, "Vr": gravity[1]},
                     (Step("sub", "e", ("v", "drift")), Step("solve", "uu", ("Phi", "e")),
                      Step("matvec", "Mu", ("Mr", "uu")), Step("add", "out", ("Mu", "Vr"))))
    if fa.family.operational_space:
        jt = fa.decoupling.T
        mbar = (Step("solve", "Z", ("JT", "Mr")), Step("transpose", "ZT", ("Z",)),
                Step("solve", "Mbar", ("JT", "ZT")))
        yield KernelSpec(f"{name}_operational_mass", f"Mbar = J^-T M' J^-1 ({name}, eq. 24)",
                         (q, *c, p), {"JT": jt, "Mr": dv.M_red}, mbar, result="Mbar")
        yield KernelSpec(f"{name}_operational_bias",
                         f"Vbar = J^-T V' - Mbar J' eta ({name}, eq. 24)", (q, eta, *c, p),
                         {"JT": jt, "Mr": dv.M_red, "Vr": dv.V_red, "Jdv": fa.drift},
                         (*mbar, Step("solve", "a", ("JT", "Vr")),
                          Step("matvec", "b", ("Mbar", "Jdv")), Step("sub", "out", ("a", "b"))))


def _law(dv: Derivation, fa: FamilyAnalysis, q: Arg, eta: Arg, c: tuple[Arg, ...],
         p: Arg) -> KernelSpec:
    """``<family>_law``: the continuous part of the path-following law (derive/emit/law.py)."""
    g = Arg("g", law.gain_symbols(dv.model), "gains k1, k2, k3 and the desired speed y2d")
    parts = law.law_parts(dv, fa, g.symbols, heading_turn(dv))
    exprs, entries, layout = [], [], {}
    for part, xs, names in parts:
        layout[part] = (len(exprs), (len(xs),))
        exprs += xs
        entries += names
    return KernelSpec(f"{fa.family.name}_law", f"path-following law ({fa.family.name}): "
                      "outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised "
                      "state factors, linearizing torque", (q, eta, *c, g, p),
                      {"out": sp.Matrix(exprs)}, entries=tuple(entries), layout=layout)
