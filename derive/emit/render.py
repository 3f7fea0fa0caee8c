"""Rendering: KernelSpecs and the derivation -> files, through one Jinja2 environment.

Deterministic by construction: argument order from the spec, CSE temporaries ``_tmp0..``
from a named generator, no timestamps or paths; each file gets a header with the model file,
template, tool versions, the inputs hash and the hash of its own content.
"""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp

from derive.derivation import CACHE, ROOT, Derivation, tool_versions
from derive.emit import latex, law, paper
from derive.emit.factoring import factored
from derive.emit.kernels import (
    OPS,
    KernelSpec,
    cse_factored,
    cse_pooled,
    cse_with_definitions,
    dims,
    kernel_specs,
)
from derive.emit.printers import (
    c_code,
    c_code_stored,
    math_code,
    math_code_stored,
    numpy_code,
    numpy_code_stored,
)
from derive.emit.pybody import python_body
from derive.mechanics.planar import trig_form
from derive.progress import Progress
from derive.spec import Point
from runtime.package import integrity

TEMPLATES = Path(__file__).resolve().parent / "templates"
COMMENT = {".py": "#", ".c": "//", ".h": "//", ".tex": "%", ".json": None}


TEX_SPECIAL = {"\\": r"\textbackslash{}", "_": r"\_", "^": r"\^{}", "&": r"\&", "%": r"\%",
               "#": r"\#", "{": r"\{", "}": r"\}", "$": r"\$", "~": r"\~{}"}


def tex_text(value) -> str:
    """Plain text made safe for LaTeX (units, meanings, conditions)."""
    return "".join(TEX_SPECIAL.get(ch, ch) for ch in str(value))


@functools.cache
def environment() -> jinja2.Environment:
    """The one Jinja2 environment of a process; its templates compiled once and kept
    compiled beside the stored derivations (``<store>/jinja``, keyed on each template's
    source), so that a worker of ``python -m derive`` need not compile them again (a fifth
    of a small model's emission)."""
    cache = None
    try:
        folder = CACHE / "jinja"
        folder.mkdir(parents=True, exist_ok=True)
        cache = jinja2.FileSystemBytecodeCache(str(folder))
    except OSError:  # no store (a file in its place, read-only): compiled in memory only
        pass
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES),
                             undefined=jinja2.StrictUndefined, trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True,
                             bytecode_cache=cache)
    env.filters["tex"] = tex_text
    env.filters["sha256"] = lambda text: hashlib.sha256(str(text).encode()).hexdigest()
    return env


def inputs_hash(model_name: str, folder: Path | None = None) -> str:
    """sha256 of everything generated/<model>/ depends on: the derivation hash, the emitters
    and the templates (a template change re-emits from the stored derivation)."""
    return integrity.inputs_hash(ROOT, model_name, tool_versions(), folder)


def header(prefix: str, model_file: str, template: str, digest: str, body: str,
           command: str = "make derive") -> str:
    """The six header lines of a generated file: the command that regenerates it, its model
    file (``derive/models/<name>.py`` or the outside file's path), template, tool versions,
    inputs hash and the hash of its own content (runtime/package/integrity.py reads the last)."""
    content = hashlib.sha256(body.encode()).hexdigest()
    lines = [f"GENERATED FILE - DO NOT EDIT. Regenerate with `{command}`.",
             f"model:    {model_file}",
             f"template: {template}",
             f"tools:    {tool_versions()}",
             f"inputs:   sha256:{digest}",
             f"content:  sha256:{content}"]
    return "".join(f"{prefix} {line}\n" for line in lines)


def model_file(name: str, origin: Path | None = None) -> str:
    """The model file as the headers and the report name it: ``derive/models/<name>.py``
    (the repository's), else the outside file's absolute path."""
    return f"derive/models/{name}.py" if origin is None else str(origin)


@dataclass
class KernelCode:
    """Flat, printed data for one kernel in one language; templates only lay it out."""

    spec: KernelSpec
    argnames: list[str]  # the arguments inside the kernel body: _q, _eta, ... (see local())
    result: str  # the returned block or step result, as a local name
    unpack: list[tuple[list[str], str]]  # (symbol names or '_', argument local)
    abbreviations: list[tuple[str, str]]
    temporaries: list[tuple[str, str]]
    blocks: list[dict]
    steps: list[dict]
    ops: int


def cse_kernel(spec: KernelSpec, dv: Derivation):
    """Abbreviations used, unpacking, CSE replacements and reduced block entries (per kernel,
    shared by every language's printer), their sums factored (derive/emit/factoring.py) where
    ``spec.factor``."""
    mdl = dv.model
    exprs = [e for blk in spec.blocks.values() for e in blk]
    if spec.pooled:  # the derivation's definitions, CSE'd once for all its kernels
        replacements, reduced = cse_pooled(exprs, dv.definitions)
        if spec.factor:
            replacements, reduced = factored(replacements, reduced)
    else:
        replacements, reduced = (
            cse_factored(exprs, spec.definitions) if spec.factor else
            cse_with_definitions(exprs, spec.definitions, graph=spec.graph))
    # what the code reads (a definition left out for want of readers reads nothing)
    reads = [v for _, v in replacements] + list(reduced)
    used = set().union(*(sp.sympify(e).free_symbols for e in reads)) if reads else set()
    abbrevs = []
    for sym, value in reversed(mdl.abbreviations):  # pull in abbreviations used transitively
        if sym in used:
            abbrevs.insert(0, (sym, value))
            used |= value.free_symbols
    # Unpack every argument that is used, as a whole (one moveaxis per argument).
    unpack = [([s.name if s in used else "_" for s in a.symbols], a.name) for a in spec.args
              if used & set(a.symbols)]
    ops = sp.count_ops([v for _, v in replacements] + list(reduced))
    return abbrevs, unpack, replacements, reduced, ops


def local(name: str) -> str:
    """The local name of a kernel argument, block or step result inside a kernel body.

    Every name the generated code makes up starts with '_'; declared model names may not
    (derive/mechanics/checks.py), so a speed named ``v`` or a parameter named ``q`` cannot
    shadow the kernel's own ``v`` and ``q``.
    """
    return "_" + name


def kernel_code(spec: KernelSpec, cse, printer, ldlt_from: int | None = None) -> KernelCode:
    """The kernel, CSE'd once by :func:`cse_kernel`, printed with ``printer``; a ``spd``
    solve of ``ldlt_from`` rows or more (default :data:`LDLT_FROM`, the C kernels') is
    unrolled LDL^T (:func:`_solve_code`)."""
    abbrevs, unpack, replacements, reduced, ops = cse
    unpack = [(names, local(arg)) for names, arg in unpack]
    it = iter(reduced)
    blocks = []
    for name, blk in spec.blocks.items():
        entries = [(i, j, printer(next(it))) for i in range(blk.rows) for j in range(blk.cols)]
        blocks.append({"name": local(name), "rows": blk.rows, "cols": blk.cols,
                       "vector": blk.cols == 1, "all_entries": entries,
                       "entries": [(i, j, code) for i, j, code in entries if code != "0"]})
    shape = dims(spec)
    steps = []
    for st in spec.steps:
        assert st.op in OPS, st.op
        step = {"op": st.op, "out": local(st.out), "args": [local(a) for a in st.args],
                "dims": [shape[a] for a in st.args], "out_dims": shape[st.out],
                "vector": shape[st.args[-1]][1] == 1, "spd": st.spd}
        if st.op == "solve":
            step.update(_solve_code(shape[st.args[0]][0], shape[st.args[1]][1], printer,
                                    st.spd, ldlt_from))
        steps.append(step)
    return KernelCode(spec, [local(a.name) for a in spec.args], local(spec.result), unpack,
                      [(s.name, printer(v)) for s, v in abbrevs],
                      [(s.name, printer(v)) for s, v in replacements], blocks, steps, ops)


#: From this size on a symmetric positive definite solve (a Step with ``spd``, the forward
#: dynamics' M') is an unrolled LDL^T factorization in the C kernels; below it the closed form
#: is as cheap, and the planar models of the papers keep the code they always had.
LDLT_FROM = 5
#: The same size for the NumPy kernels (derive/emit/pybody.py unrolls them): measured, from
#: 4 x 4 LDL^T is cheaper there than the adjugate.
PY_LDLT_FROM = 4


def _solve_code(n: int, cols: int, printer, spd: bool = False,
                ldlt_from: int | None = None) -> dict:
    """X = A^-1 B as straight-line code over the entry symbols ``_a{i}_{j}``, ``_b{i}_{j}``
    that the templates bind: :func:`_ldlt_code` for a large symmetric positive definite A,
    else :func:`_adjugate_code`. ``solve_temps`` are assignments in order, ``solve_entries``
    the entries of X; ``det`` (closed form only) is bound as ``_det``, with ``_inv = 1/_det``."""
    if spd and n >= (LDLT_FROM if ldlt_from is None else ldlt_from):
        return _ldlt_code(n, cols, printer)
    return _adjugate_code(n, cols, printer)


@functools.cache
def _adjugate_code(n: int, cols: int, printer) -> dict:
    """X = A^-1 B in closed form (adjugate over determinant), CSE'd over entry symbols.

    No pivoting is needed and the only failure is det A = 0, which the runtime monitors before
    solving. Its size grows like n! (an 8 x 8 adjugate takes minutes to CSE): small A only.
    Printed once per size and printer (ddmm's 19 solves of 3 sizes were a tenth of its
    emission); the templates only read it.
    """
    repl, det_expr, entries = _adjugate(n, cols)
    # the template binds _det = det, _inv = 1/_det after the temporaries; X = (adj B) _inv
    return {"n": n, "cols": cols, "method": "adjugate over determinant",
            "det": printer(det_expr),
            "solve_temps": [(s.name, printer(v)) for s, v in repl],
            "solve_entries": [(i, j, printer(entries[i * cols + j] * sp.Symbol("_inv")))
                              for i in range(n) for j in range(cols)]}


@functools.cache
def _adjugate(n: int, cols: int) -> tuple[list, sp.Expr, list]:
    """(CSE temporaries, det A, entries of adj(A) B) over the entry symbols, for
    :func:`_adjugate_code`: the same for every kernel and printer of a given size, so made
    once (a 5 x 5 one was most of spatial_mm's emission, made 18 times)."""
    A = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"_a{i}_{j}"))
    B = sp.Matrix(n, cols, lambda i, j: sp.Symbol(f"_b{i}_{j}"))
    adj = A.adjugate()
    det_expr = sum(A[0, j] * adj[j, 0] for j in range(n))  # shares the cofactors of adj
    repl, (det_expr, *entries) = sp.cse([det_expr, *(adj * B)],
                                        symbols=sp.numbered_symbols("_s"), order="canonical")
    return repl, det_expr, entries


def _ldlt_code(n: int, cols: int, printer) -> dict:
    """X = A^-1 B for a symmetric positive definite A, by A = L D L^T unrolled (Golub and Van
    Loan, Matrix Computations, 4th ed., Sec. 4.1.2), reading A's lower triangle only:

        w_ij = a_ij - sum_{k<j} w_ik l_jk   (i > j; w_ij = l_ij d_j)
        d_j  = a_jj - sum_{k<j} w_jk l_jk,   e_j = 1/d_j,   l_ij = w_ij e_j
        L y = b (forward),   z_i = e_i y_i,   L^T x = z (backward).

    n^3/6 multiply-adds for the factorization, n^2 for the two triangular solves per column
    of B, and n divisions; no square root and no pivoting (A is positive definite: every
    d_j > 0). det A = d_0 d_1 ... d_(n-1); where it vanishes a d_j is zero and 1/d_j fails
    as 1/det does in the closed form (inf in NumPy and C, ZeroDivisionError on floats).
    """
    def sym(base, i, j=None):
        return sp.Symbol(f"_{base}{i}" if j is None else f"_{base}{i}_{j}")

    temps: list[tuple[sp.Symbol, sp.Expr]] = []
    for j in range(n):
        temps.append((sym("d", j), sym("a", j, j) - sp.Add(*(sym("w", j, k) * sym("l", j, k)
                                                             for k in range(j)))))
        temps.append((sym("e", j), 1 / sym("d", j)))
        for i in range(j + 1, n):
            temps.append((sym("w", i, j), sym("a", i, j) - sp.Add(
                *(sym("w", i, k) * sym("l", j, k) for k in range(j)))))
            temps.append((sym("l", i, j), sym("w", i, j) * sym("e", j)))
    for c in range(cols):
        for i in range(n):  # L y = b
            temps.append((sym("y", i, c), sym("b", i, c) - sp.Add(
                *(sym("l", i, k) * sym("y", k, c) for k in range(i)))))
        for i in reversed(range(n)):  # L^T x = D^-1 y
            temps.append((sym("x", i, c), sym("e", i) * sym("y", i, c) - sp.Add(
                *(sym("l", k, i) * sym("x", k, c) for k in range(i + 1, n)))))
    return {"n": n, "cols": cols, "method": "unrolled LDL^T factorization", "det": None,
            "solve_temps": [(s.name, printer(v)) for s, v in temps],
            "solve_entries": [(i, c, printer(sym("x", i, c))) for i in range(n)
                              for c in range(cols)]}


def manifest(dv: Derivation, specs: list[KernelSpec], digest: str,
             ops: list[int] | None = None, agreement: list[dict] | None = None) -> dict:
    """The model's manifest.json; ``ops`` are the kernels' operation counts after CSE and
    factoring (sympy's count_ops of the temporaries and entries, the linear-algebra steps
    excluded), ``agreement`` the rows of the paper-agreement check (derive/emit/paper.py)."""
    mdl = dv.model
    return {
        "model": mdl.name,
        "title": mdl.title,
        "source": mdl.source,
        "conventions": mdl.conventions,
        "params": [{"name": p.name, "default": p.default, "unit": p.unit, "meaning": p.meaning,
                    "bound": p.bound} for p in mdl.params],
        "coordinates": [{"name": v.name, "unit": v.unit, "meaning": v.meaning}
                        for v in mdl.coordinates],
        "speeds": [{"name": v.name, "unit": v.unit, "meaning": v.meaning} for v in mdl.speeds],
        "inputs": [{"name": v.name, "unit": v.unit, "meaning": v.meaning} for v in mdl.inputs],
        "configurations": {k: list(v) for k, v in sorted(mdl.configurations.items())},
        "families": {fa.family.name: {
            "meaning": fa.family.meaning,
            "outputs": [o.name for o in fa.family.outputs],
            "constants": [{"name": v.name, "unit": v.unit, "meaning": v.meaning}
                          for v in fa.family.constants],
            "relative_degrees": list(fa.relative_degrees),
            "speeds": list(fa.family.speeds) or [v.name for v in mdl.speeds],
            "output_entries": [n for n, _ in fa.lower_derivatives],
            "det_decoupling": None if fa.det is None else sp.sstr(fa.det),
            "singular_set": [{"factor": sp.sstr(f.factor), "kind": f.kind,
                              "condition": f.condition} for f in fa.factors],
            "zero_dynamics_dimension": (None if fa.zero_dynamics is None
                                        else fa.zero_dynamics["dimension"]),
        } for fa in dv.families},
        "kernels": {s.name: {
            "name": s.name, "args": [a.name for a in s.args], "shape": list(s.shape),
            "meaning": s.meaning, **({"entries": list(s.entries)} if s.entries else {}),
            **({"blocks": {b: {"offset": off, "shape": list(shape)}
                           for b, (off, shape) in s.layout.items()}} if s.layout else {}),
            **({"ops": ops[i]} if ops is not None else {})} for i, s in enumerate(specs)},
        "state": {"q": {"offset": 0, "shape": [len(mdl.coordinates)],
                        "names": [v.name for v in mdl.coordinates]},
                  "eta": {"offset": len(mdl.coordinates), "shape": [len(mdl.speeds)],
                          "names": [v.name for v in mdl.speeds]}},
        "mass_params": mass_params(mdl),
        "observables": [{"name": ob.name, "kind": "point" if isinstance(ob, Point) else "scalar",
                         "unit": "m" if isinstance(ob, Point) else ob.unit,
                         "meaning": ob.meaning} for ob in mdl.observables],
        "inputs_hash": digest,
        "sympy": sp.__version__,
        "paper_agreement": paper.manifest_rows(agreement or []),
        "proofs": list(getattr(dv, "proofs", ())),
        **({"holonomic": {"dependent": list(mdl.dependent),
                          "constraints": [sp.sstr(f) for f in dv.holonomic],
                          "reference": list(dv.constraints.q_reference)}}
           if dv.holonomic.rows else {}),
    }


def mass_params(mdl) -> list[str]:
    """Parameters in a body's mass or in an inertia of its rotations or tensor, in PARAMS
    order."""
    used = set()
    for b in mdl.bodies:
        for e in (b.mass, *(inertia for inertia, _ in b.rotations), *(b.inertia or ())):
            used |= sp.sympify(e).free_symbols
    return [prm.name for prm in mdl.params if prm.symbol in used]


def render_model(dv: Derivation, digest: str, origin: Path | None = None,
                 progress: Progress | None = None, command: str = "make derive"
                 ) -> dict[str, str]:
    """All files of ``generated/<model>/`` as {file name: text} (in the derivation's
    trigonometric form, derive/mechanics/trigform.py); ``origin``, the model file of a model
    outside derive/models/, is recorded in the manifest (``model_file``); ``command``, what
    regenerates the package, is in every header (runtime/package/integrity.py's rederive_command
    gives the same from where the package lies). The templates see both as ``model_file``
    and ``regenerate_command``. ``progress`` (derive/progress.py) prints the stages:
    kernels (CSE and factoring), report, files."""
    prog = progress if progress is not None else Progress(dv.model.name, out=lambda _: None)
    with trig_form(getattr(dv, "trig_form", "fourier")):
        return _render_model(dv, digest, origin, prog, command)


def _render_model(dv: Derivation, digest: str, origin: Path | None, prog: Progress,
                  command: str) -> dict[str, str]:
    prog.begin("kernels", " (forms, CSE, factoring)")
    env = environment()
    specs = kernel_specs(dv)
    name = dv.model.name
    cses = [cse_kernel(s, dv) for s in specs]
    prog.begin("report", " (paper agreement, kernel code, equations.tex)")
    agreement = paper.check(dv)
    man = manifest(dv, specs, digest, [int(c[-1]) for c in cses], agreement)
    if origin is not None:  # where the runtime's stale check and error messages find it
        man["model_file"] = str(origin)
    # a tree's recursions in SymPy's stored order (printers.STORED: thousands of named values)
    printers = ((numpy_code_stored, math_code_stored, c_code_stored) if dv.model.tree_dynamics
                else (numpy_code, math_code, c_code))
    py, single, c = ([kernel_code(s, cse, printer, ldlt_from)
                      for s, cse in zip(specs, cses, strict=True)]
                     for printer, ldlt_from in zip(printers, (PY_LDLT_FROM, PY_LDLT_FROM,
                                                              LDLT_FROM), strict=True))
    context = {"model": dv.model, "manifest": man, "kernels": py, "c_kernels": c,
               "single_kernels": single, "bodies": [python_body(k) for k in py],
               "single_bodies": [python_body(k, hoist=True) for k in single],
               "manifest_json": json.dumps(man, indent=2, sort_keys=True),
               "stepper": law.stepper_context(man),
               "model_file": model_file(name, origin), "regenerate_command": command}
    # the report's numbers (values at configurations, a free run's energy) are the kernels'
    kernels_py = env.get_template("kernels.py.jinja").render(**context)
    context["report"] = latex.report(dv, agreement, kernels_py)
    prog.begin("files", " (NumPy, C, LaTeX, manifest)")
    files = {}
    for template, out in (("kernels.py.jinja", "kernels.py"), ("__init__.py.jinja", "__init__.py"),
                          ("kernels.c.jinja", "kernels.c"), ("kernels.h.jinja", "kernels.h"),
                          ("equations.tex.jinja", "equations.tex"),
                          ("manifest.json.jinja", "manifest.json")):
        body = (kernels_py if template == "kernels.py.jinja"
                else env.get_template(template).render(**context))
        prefix = COMMENT[Path(out).suffix]
        files[out] = body if prefix is None else header(
            prefix, model_file(name, origin), template, digest, body, command) + body
    prog.done()
    return files
