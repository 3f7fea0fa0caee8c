"""Agreement with the papers: each ``PaperStatement`` of a model checked against the derivation.

For a statement the derived quantity (``QUANTITIES``, optionally sliced ``S[0:3,0:2]``) is
mapped to the paper's conventions (``subs``) and written in the report names; then
    equal:         derived - printed == 0
    proportional:  derived - scale printed == 0 (else the ratio, or the difference)
    factor:        printed is, up to a nonzero constant, a factor of the derived quantity
    shape:         the derived matrix has the printed shape
    reading:       as equal, against the project's reading of a garbled or unprinted equation
                   (status "matches our reading", never "agrees")
    differs:       with printed None: the project deliberately does otherwise (the note says
                   how and why)
Zero is decided exactly (sp.simplify) for small expressions and, for the large ones (V'
against S^T (M S' eta + V)), at 6 random points to 1e-9 relative; the status says which.
Status (STATUSES): "agrees (exact)", "agrees (at random points)", "agrees (shape only)",
"differs" (with the ratio or difference, simplified), "not derived" (the note says why).
"""

from __future__ import annotations

import random
import re

import sympy as sp

from derive.derivation import Derivation
from derive.emit.forms import Names, count_ops, numeric_zero, pythagoras, task_blocks, tex_name
from derive.mechanics.reduced import null_space_rate
from derive.spec import PaperStatement

STATUSES = ("agrees (exact)", "agrees (at random points)", "agrees (shape only)",
            "matches our reading", "differs", "not derived")
_AGREES = {"exact": STATUSES[0], "numeric": STATUSES[1], "shape": STATUSES[2]}
EXACT_LIMIT = 400  # count_ops above which zero is decided numerically
#: count_ops of a difference before expansion above which it is not expanded (its expansion
#: would exceed EXACT_LIMIT: on every model, a difference of over 1,600 operations expands to
#: over 400): zero is decided at random points directly
EXPAND_LIMIT = 4 * EXACT_LIMIT
_SLICE = re.compile(r"^(.*)\[(\d+):(\d+),(\d+):(\d+)\]$")


def _family(dv: Derivation, name: str):
    for fa in dv.families:
        if fa.family.name == name:
            return fa
    raise KeyError(f"{dv.model.name}: paper statement names unknown family {name!r}")


def task_jacobian(dv: Derivation, fa) -> sp.Matrix:
    """J = diag(R(phi), ...)^T Phi, the heading-free task Jacobian (paper 001 eq. 7, 13)."""
    blocks = task_blocks(dv.model, fa.decoupling)
    if blocks is None:
        raise KeyError(f"{dv.model.name}: family {fa.family.name} has no R(phi) J form")
    return blocks[1]


_CACHE: dict = {}


def quantity(dv: Derivation, key: str):
    """The derived quantity a statement names (each formed once per derivation)."""
    ck = (id(dv), key)
    if ck not in _CACHE:
        _CACHE.clear() if len(_CACHE) > 64 else None
        _CACHE[ck] = (dv, _quantity(dv, key))
    return _CACHE[ck][1]


def _quantity(dv: Derivation, key: str):
    m = _SLICE.match(key)
    if m:
        X = quantity(dv, m.group(1))
        r0, r1, c0, c1 = (int(g) for g in m.groups()[1:])
        return X[r0:r1, c0:c1]
    mdl = dv.model
    if key.startswith("family:"):
        _, fam, what = key.split(":", 2)
        fa = _family(dv, fam)
        if what == "outputs":
            return sp.Matrix([o.expr for o in fa.family.outputs])
        if what == "jacobian":
            return mdl.jacobian(sp.Matrix([o.expr for o in fa.family.outputs]))
        if what == "J":
            return task_jacobian(dv, fa)
        if what == "det":
            return fa.det
        if what == "decoupling":
            return fa.decoupling
        if what.startswith("special:"):
            return fa.special_cases[int(what.split(":")[1])][1]
        if what == "relative_degrees":
            return sp.Matrix(fa.relative_degrees)
        if what in ("zero_dimension", "zero_qdot") and fa.zero_dynamics is not None:
            zd = fa.zero_dynamics
            return sp.Integer(zd["dimension"]) if what == "zero_dimension" else zd["qdot"]
        raise KeyError(f"{mdl.name}: unknown family quantity {what!r}")
    if key.startswith("critical_spin:"):
        return critical_spin(dv, *key.split(":")[1:])
    if key.startswith("damping_ratio:"):
        # zeta = k_v / (2 sqrt(k_p)) of e'' + k_v e' + k_p e = 0, gains from the key
        kv, kp = (sp.nsimplify(x) for x in key.split(":")[1].split(","))
        return kv / (2 * sp.sqrt(kp))
    qd = sp.Matrix(mdl.qd)
    u = sp.Matrix(sp.symbols(f"u1:{len(mdl.speeds) + 1}", real=True))
    simple = {"coordinates": lambda: mdl.q, "speeds": lambda: mdl.eta,
              "constraints": lambda: dv.A * qd, "A": lambda: dv.A, "S": lambda: dv.S,
              "E": lambda: dv.E, "M": lambda: dv.M, "V": lambda: dv.V,
              "gram_det": lambda: dv.gram_det, "M_red": lambda: dv.M_red,
              "V_red": lambda: dv.V_red, "E_red": lambda: dv.E_red,
              "qdot": lambda: dv.S * mdl.eta,
              # V' + G': zero at a steady motion (eta' = 0 with no input)
              "bias_gravity": lambda: dv.V_red + (dv.G_red if dv.G_red is not None
                                                  else sp.zeros(*dv.V_red.shape)),
              "energy_q": lambda: sp.expand((qd.T * dv.M * qd)[0] / 2),
              # S^T (M S' eta + V) on the constraint manifold: the second formulation (eq. 22)
              "V_red_christoffel": lambda: quantity(dv, "christoffel"),
              "christoffel": lambda: dv.S.T * (
                  dv.M * null_space_rate(mdl, dv.S) * mdl.eta
                  + dv.V.subs(dict(zip(mdl.qd, dv.S * mdl.eta, strict=True)))),
              # the linearizing feedback (S^T E)^-1 (M' u + V') (report section 4) and the
              # paper's form S^T M S u + S^T M S' eta + S^T V, which assumes S^T E = I
              "feedback": lambda: dv.E_red.inv() * (dv.M_red * u + dv.V_red),
              "feedback_paper": lambda: dv.S.T * dv.M * dv.S * u + quantity(dv, "christoffel")}
    if key in simple:
        return simple[key]()
    raise KeyError(f"{mdl.name}: unknown paper quantity {key!r}")


def critical_spin(dv: Derivation, coordinate: str, speed: str) -> sp.Expr:
    """The speed s at which steady motion at q = 0, ``speed`` = s (every other speed zero)
    stops being stable in ``coordinate``: the positive root of the lowest nonvanishing
    coefficient of det(lambda I - A), A the exact linearization of the state
    (coordinate, eta) there (at a steady motion eta' = 0, so d eta'/dx = -M'^-1 d(V' + G')/dx;
    the rolling disc's lean, Routh's critical speed)."""
    mdl = dv.model
    s, lam = sp.Symbol("s", positive=True), sp.Symbol("lambda")
    q = next(v.symbol for v in mdl.coordinates if v.name == coordinate)
    eta = list(mdl.eta)
    at = {c: 0 for c in mdl.q}
    at.update({e: (s if e.name == speed else 0) for e in eta})
    F = quantity(dv, "bias_gravity")
    J = -dv.M_red.xreplace(at).inv() * F.jacobian([q, *eta]).xreplace(at)
    rate = (dv.S * mdl.eta).jacobian([q, *eta]).xreplace(at)[list(mdl.q).index(q), :]
    A = sp.Matrix.vstack(rate, J).applyfunc(sp.simplify)
    coeffs = [c for c in sp.Poly(A.charpoly(lam).as_expr(), lam).all_coeffs() if c != 0]
    defaults = {prm.symbol: prm.default for prm in mdl.params}
    roots = [r for r in sp.solve(coeffs[-1], s) if r.xreplace(defaults) > 0]
    if len(roots) != 1:
        raise ValueError(f"{mdl.name}: no single critical {speed} for {coordinate}: {roots}")
    return roots[0]


def _as_list(X):
    return list(X) if isinstance(X, sp.MatrixBase) else [sp.sympify(X)]


def _is_zero(exprs, rng, expanded: bool = True) -> tuple[bool, str]:
    """Do the differences vanish, and how was it decided: at random points first; exactly
    (expand_trig, expand, cos^2 + sin^2 = 1) when the expanded differences are within
    EXACT_LIMIT (``expanded`` False: too long to expand, numeric)."""
    if not numeric_zero(exprs, rng):
        return False, "numeric"
    if not expanded or sum(count_ops(e) for e in exprs) > EXACT_LIMIT:
        return True, "numeric"
    exact = all(pythagoras(sp.expand(sp.expand_trig(e))) == 0 for e in exprs)
    return True, "exact" if exact else "numeric"


def _names(dv: Derivation):
    mdl = dv.model
    extra = [nm for fam in mdl.outputs for nm in fam.report_names]
    seen, allnames = set(), []
    for nm in (*mdl.report_names, *extra):
        if nm.name not in seen:
            seen.add(nm.name)
            allnames.append(nm)
    return Names(mdl, tuple(allnames))


def check_one(dv: Derivation, st: PaperStatement, names, rng) -> dict:
    row = {"paper": st.paper, "eq": st.eq, "quantity": st.quantity, "note": st.note,
           "display": st.display, "scale": st.scale, "subs": st.subs,
           "relation": st.relation, "printed": st.printed, "derived": None,
           "difference": None, "ratio": None, "method": ""}
    if st.printed is None:  # nothing to compare; "differs": the note says how and why
        return {**row, "status": "differs" if st.relation == "differs" else "not derived"}
    derived = quantity(dv, st.quantity)
    subs = {sp.Symbol(k, real=True): v for k, v in st.subs}
    if subs:
        derived = (derived.subs(subs) if isinstance(derived, sp.MatrixBase)
                   else sp.sympify(derived).subs(subs))
    row["derived"] = derived
    printed = quantity(dv, st.printed) if isinstance(st.printed, str) else st.printed
    if st.relation == "shape":
        ok = tuple(derived.shape) == tuple(st.printed)
        return {**row, "status": _AGREES["shape"] if ok else "differs", "method": "shape"}
    d_list = [names.expand(e) for e in _as_list(derived)]
    p_list = [names.expand(e) for e in _as_list(printed)]
    if len(d_list) != len(p_list):
        return {**row, "status": "differs", "method": "shape"}
    if st.relation == "factor":
        return {**row, **_factor(d_list[0], p_list[0], names, st.scale,
                                 _det_factors(dv, st.quantity, subs))}
    scale = names.expand(st.scale)
    diffs = [d - scale * p for d, p in zip(d_list, p_list, strict=True)]
    expanded = sum(count_ops(e) for e in diffs) <= EXPAND_LIMIT
    if expanded:
        diffs = [sp.expand(e) for e in diffs]
    zero, method = _is_zero(diffs, rng, expanded)
    row["method"] = method
    if zero:  # a reading (a garbled equation, a count) agrees with the reading, not the paper
        return {**row, "status": "matches our reading" if st.relation == "reading"
                else _AGREES[method]}
    # Differs: the ratio when it is one expression of the parameters, else the difference.
    diffs = diffs if expanded else [sp.expand(e) for e in diffs]
    state = set(dv.model.q) | set(dv.model.eta) | {s for s, _ in dv.model.abbreviations}
    def tidy(e):
        num, den = sp.fraction(sp.cancel(sp.expand_trig(e)))
        return sp.factor(pythagoras(sp.expand(num)) / pythagoras(sp.expand(den)))
    ratios = [tidy(d / (scale * p)) if p != 0 else None
              for d, p in zip(d_list, p_list, strict=True)]
    nonzero = [r for r, dd in zip(ratios, diffs, strict=True) if dd != 0]
    if nonzero and all(r is not None and not (r.free_symbols & state) for r in nonzero) \
            and len(set(nonzero)) == 1:
        row["ratio"] = nonzero[0]
    else:
        d_names = [sp.factor(names.rewrite(tidy(dd))) for dd in diffs]
        row["difference"] = (sp.Matrix(d_names) if isinstance(derived, sp.MatrixBase)
                             else d_names[0])
    return {**row, "status": "differs"}


def _det_factors(dv: Derivation, key: str, subs: dict):
    """The engine's factors of det Phi (derive/mechanics/outputs.py) when ``key`` names a
    family's det, with ``subs`` applied: factoring those is cheaper than factoring det Phi's
    numerator again. None for any other quantity."""
    if not (key.startswith("family:") and key.endswith(":det")):
        return None
    fa = _family(dv, key.split(":")[1])
    return [f.factor.subs(subs) if subs else f.factor for f in fa.factors]


def _factor(derived, printed, names, scale, engine_factors=None) -> dict:
    """Is ``printed`` (up to a constant) a factor of the derived numerator? Compared in the
    report names, where the factors are short; a miss reports the difference to scale x
    printed of the largest factor. ``engine_factors``: the derived quantity's factors, when
    known (a family's det Phi), whose numerators are factored instead."""
    target = pythagoras(sp.expand(names.rewrite(printed)))
    if engine_factors is None:
        engine_factors = [derived]
    factors = []
    for g in engine_factors:
        num = pythagoras(sp.expand(sp.numer(sp.together(names.rewrite(names.expand(g))))))
        factors += [f for f, _ in sp.factor_list(num)[1] if f.free_symbols]
    for f in factors:
        ratio = sp.cancel(f / target)
        if not ratio.free_symbols:
            return {"status": _AGREES["exact"], "method": "exact", "ratio": None}
    if not factors:
        return {"status": "differs", "method": "exact"}
    best = max(factors, key=count_ops)
    diffs = [sp.factor(sp.expand(sg * best - scale * target)) for sg in (1, -1)]
    return {"status": "differs", "method": "exact",
            "difference": min(diffs, key=count_ops)}


def check(dv: Derivation) -> list[dict]:
    """Every statement of the model, in the model's order, checked."""
    rng = random.Random(11)
    names = _names(dv)
    return [check_one(dv, st, names, rng) for st in dv.model.paper]


def counts(rows: list[dict]) -> dict:
    return {s: sum(r["status"] == s for r in rows) for s in STATUSES}


def manifest_rows(rows: list[dict]) -> list[dict]:
    """The agreement table as plain data for manifest.json."""
    out = []
    for r in rows:
        out.append({"paper": r["paper"], "eq": r["eq"], "quantity": r["quantity"],
                    "status": r["status"], "method": r["method"],
                    "ratio": None if r["ratio"] is None else sp.sstr(r["ratio"]),
                    "difference": (None if r["difference"] is None
                                   else sp.sstr(r["difference"])),
                    "note": r["note"]})
    return out


def tex_row(r: dict, rp) -> dict:
    """The agreement row printed: paper form, and for a difference the ratio or difference."""
    def show(X):
        if X is None:
            return None
        if isinstance(X, str):
            return _PRINTED_KEYS[X]
        if isinstance(X, tuple):
            return r"\text{shape } " + r"\times".join(str(k) for k in X)
        if isinstance(X, sp.MatrixBase) and not any(X):
            return "0"
        if isinstance(X, sp.MatrixBase):
            mat = rp.matrix(X)
            if mat is not None:
                return mat
            # too wide for a matrix: one nonzero entry per line, with its index
            lines = [rf"({i + 1}, {j + 1})\colon\ {rp.tex(rp.names.rewrite(X[i, j]))}"
                     for i in range(X.rows) for j in range(X.cols) if X[i, j] != 0]
            # one entry a line, apart enough that stacked fractions do not touch
            return r"$\par\vspace{3pt}\noindent$\displaystyle ".join(lines)
        return rp.tex(rp.names.rewrite(X))
    printed = r["display"] or show(r["printed"])
    extra = None
    if r["status"] == "differs":
        if r["ratio"] is not None:
            extra = rf"\text{{derived}} = \bigl({rp.tex(r['ratio'])}\bigr)\times\text{{printed}}"
        elif r["difference"] is not None:
            k = "" if r.get("scale", 1) == 1 else rf"{rp.tex(r['scale'])}\times"
            extra = rf"\text{{derived}} - {k}\text{{printed}} = {show(r['difference'])}"
    from derive.emit.texmath import markup

    subs = ", ".join(f"{tex_name(k, rp.model)} = {rp.tex(rp.names.rewrite(v))}"
                     for k, v in r["subs"])
    status = r["status"].replace(" (", r"\newline (")
    return {"paper": r["paper"], "eq": r["eq"], "status": status, "printed": printed,
            "extra": extra, "note": markup(r["note"]), "method": r["method"], "subs": subs}


#: LaTeX of the derived quantities a statement may name as its printed form.
_PRINTED_KEYS = {"V_red_christoffel": r"S^{T}(M \dot S \eta + V)",
                 "feedback_paper": r"\tau = S^{T} M S\, u + S^{T} M \dot S \eta + S^{T} V"}
