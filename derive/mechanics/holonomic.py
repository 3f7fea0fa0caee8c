"""Configuration (holonomic) constraints f(q) = 0 and their dependent coordinates.

The constraints are the model's ``holonomic`` expressions and the contact heights of wheels
that can lean (derive/mechanics/wheels.py). Differentiated along a motion they give velocity
rows F(q) q' = 0 with F = df/dq, which join A(q), so the null space S covers both. Each
constraint determines one declared dependent coordinate: the block F_d = df/dq_d is
invertible near the reference configuration, where Newton's method on q_d (the other
coordinates held) finds f(q) = 0; the runtime projects the same way along a simulation
(runtime/holonomic.py).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from derive.errors import ModelError
from derive.mechanics import checks
from derive.mechanics.planar import canon
from derive.mechanics.wheels import contact_height
from derive.spec import Model


def configuration_constraints(model: Model) -> tuple[sp.Matrix, list[str]]:
    """f(q) (k,) and a label per entry: declared constraints first, then the contact
    heights that do not vanish identically."""
    exprs, labels = [], []
    for i, f in enumerate(model.holonomic):
        exprs.append(canon(sp.sympify(f)))
        labels.append(f"configuration constraint {i}")
    for w in model.wheels:
        h = contact_height(model, w)
        if not _vanishes(model, h):
            exprs.append(h)
            labels.append(f"wheel {w.name!r} contact height")
    return sp.Matrix(exprs), labels


def _vanishes(model: Model, e: sp.Expr) -> bool:
    if e == 0:
        return True
    vals = [abs(float(model.expand_abbreviations(e).xreplace(pt)))
            for pt in checks.probe_points(model)]
    return max(vals) < 1e-12


def dependent_indices(model: Model, f: sp.Matrix, labels: list[str]) -> list[int]:
    """Indices of the dependent coordinates, checked: one per constraint, each determined."""
    names = [v.name for v in model.coordinates]
    bad = [d for d in model.dependent if d not in names]
    if bad:
        raise ModelError(model.name, "dependent", f"{bad} are not coordinates ({names})")
    if len(set(model.dependent)) != len(model.dependent):
        raise ModelError(model.name, "dependent", f"names repeat: {list(model.dependent)}")
    if len(model.dependent) != f.rows:
        what = ", ".join(labels) if labels else "none"
        raise ModelError(model.name, "dependent", f"{len(model.dependent)} dependent "
                         f"coordinate(s) for {f.rows} configuration constraint(s) ({what}); "
                         "declare one per constraint")
    return [names.index(d) for d in model.dependent]


def check_solvable(model: Model, f: sp.Matrix, F: sp.Matrix, dep: list[int],
                   labels: list[str]) -> np.ndarray:
    """q at the reference configuration with the dependent coordinates solved by Newton's
    method; a ModelError names the coordinate f does not determine, or the constraint that
    has no solution there."""
    if not dep:
        return np.zeros(len(model.q))
    ref = checks.reference_point(model)
    q_syms = list(model.q)
    fun = sp.lambdify([q_syms], model.expand_abbreviations(f).xreplace(
        {k: v for k, v in ref.items() if k not in q_syms}), "numpy")
    jac = sp.lambdify([q_syms], model.expand_abbreviations(F).xreplace(
        {k: v for k, v in ref.items() if k not in q_syms}), "numpy")
    q = np.array([float(ref[s]) for s in q_syms])
    probes = checks.probe_points(model)
    for col, d in enumerate(dep):
        if checks.rank_at(model, F[:, d], probes) == 0:
            raise ModelError(model.name, f"dependent coordinate {model.dependent[col]!r}",
                             "the configuration constraints do not determine it (df/d"
                             f"{model.coordinates[d].name} = 0); name a coordinate they fix")
    if checks.rank_at(model, F[:, dep], probes) < len(dep):
        raise ModelError(model.name, "dependent", f"the configuration constraints do not "
                         f"determine {list(model.dependent)} (df/dq_dependent is singular); "
                         "name coordinates they fix")
    for _ in range(50):
        res = np.asarray(fun(q), dtype=float).ravel()
        if np.abs(res).max() < 1e-12:
            return q
        Fd = np.asarray(jac(q), dtype=float)[:, dep]
        try:
            q[dep] -= np.linalg.solve(Fd, res)
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(q)):
            break
    worst = int(np.argmax(np.abs(np.asarray(fun(q), dtype=float).ravel())))
    raise ModelError(model.name, labels[worst], "no solution near the reference configuration "
                     f"(Newton on {list(model.dependent)} from the defaults does not converge)")
