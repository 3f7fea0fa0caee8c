"""LaTeX text of every derived quantity, for ``equations.tex`` (the template lays it out)."""

from __future__ import annotations

import sympy as sp

from derive.derivation import Derivation

MAX_SHOWN_OPS = 600  # longer expressions are named (with their size) instead of printed


def _name(name: str) -> str:
    if name.endswith("_dot"):
        return rf"\dot{{{_name(name[: -len('_dot')])}}}"
    return sp.latex(sp.Symbol(name))


def _printer(dv: Derivation):
    mdl = dv.model
    syms = set(mdl.q) | set(mdl.qd) | set(mdl.eta) | set(mdl.p)
    syms |= {s for s, _ in mdl.abbreviations}
    for fa in dv.families:
        syms |= set(fa.constants)
    names = {s: _name(s.name) for s in syms}

    def tex(e) -> str:
        e = sp.sympify(e)
        if sp.count_ops(e) > MAX_SHOWN_OPS:
            return rf"\text{{({sp.count_ops(e)} operations; see the kernel)}}"
        out = sp.latex(e, symbol_names=names)
        # Plain parentheses let TeX break long inline formulas at + and -.
        return out.replace(r"\left(", "(").replace(r"\right)", ")")

    return tex


def _entries(tex, name: str, X: sp.Matrix) -> list[str]:
    """'name_{ij} = ...' for every nonzero entry (column vectors get one index)."""
    out = []
    for i in range(X.rows):
        for j in range(X.cols):
            if X[i, j] != 0:
                idx = f"{i + 1}" if X.cols == 1 else f"{i + 1}{j + 1}"
                out.append(f"{name}_{{{idx}}} = {tex(X[i, j])}")
    return out or [f"{name} = 0"]


def report(dv: Derivation) -> dict:
    """Flat data for equations.tex: strings of LaTeX, grouped by section."""
    mdl, tex = dv.model, _printer(dv)
    fams = []
    for fa in dv.families:
        fams.append({
            "name": fa.family.name, "meaning": fa.family.meaning, "paper": fa.family.paper,
            "constants": [(_name(v.name), v.unit, v.meaning) for v in fa.family.constants],
            "outputs": [(_name(o.name), tex(o.expr), o.paper, o.meaning, r)
                        for o, r in zip(fa.family.outputs, fa.relative_degrees, strict=True)],
            "lower": [(_name(n), tex(e)) for n, e in fa.lower_derivatives],
            "phi": _entries(tex, r"\Phi", fa.decoupling),
            "drift": _entries(tex, r"\phi", fa.drift),
            "det": tex(fa.det),
            "factors": [(tex(f.factor), f.kind, f.condition) for f in fa.factors],
            "special": [(label, tex(d)) for label, d in fa.special_cases],
            "zero": None if fa.zero_dynamics is None else {
                "dim": fa.zero_dynamics["dimension"], "form": fa.zero_dynamics["form"],
                "eta": (tex(fa.zero_dynamics["eta"].T) if fa.zero_dynamics["eta"] is not None
                        else None)},
        })
    return {
        "coordinates": [(_name(v.name), v.unit, v.meaning) for v in mdl.coordinates],
        "speeds": [(_name(v.name), v.unit, v.meaning) for v in mdl.speeds],
        "inputs": [(_name(v.name), v.unit, v.meaning) for v in mdl.inputs],
        "params": [(_name(p.name), p.default, p.unit, p.meaning) for p in mdl.params],
        "abbreviations": [(_name(s.name), tex(v)) for s, v in mdl.abbreviations],
        "A": tex(dv.A), "S": tex(dv.S), "gram_det": tex(dv.gram_det),
        "M": _entries(tex, "M", dv.M), "V": _entries(tex, "V", dv.V), "E": tex(dv.E),
        "M_red": _entries(tex, "M'", dv.M_red), "V_red": _entries(tex, "V'", dv.V_red),
        "E_red": tex(dv.E_red), "energy": tex(dv.kinetic_energy),
        "families": fams,
    }
