"""What the report says was checked, and the numbers it computes with the generated kernels.

The report is emitted with the model's freshly generated NumPy kernels (render.py renders
kernels.py first and hands it here): the values of M', G' and V' at named configurations
and the energy of a free run are the kernels' own, computed at emission with fixed seeds
(deterministic: the same text on every run). Nothing here is typed in: a residual printed
is a residual computed.

* ``proven``: what the engine proved, and how: the derivation's ``proofs`` record
  (CONTRACTS.md section 1, ``getattr(dv, "proofs", ())``) where it exists, else what
  derive/derivation.py proves today on every derivation (A S = 0 exactly, rank S, M'
  invertible at the defaults);
* ``free_run``: energy T + U along an RK4 run of ``forward_dynamics`` with no input
  (ideal constraints do no work: it is conserved), its largest relative change, and the
  constraint residual A q' along the run;
* ``comparisons``: the independent comparisons (KanesMethod, Pinocchio) as the report states
  them, from the residuals derive/emit/comparisons.py computes once per kernels and stores.
"""

from __future__ import annotations

import importlib.util
import math
import sys
import types

import numpy as np
import sympy as sp

#: The free run: seconds, steps (RK4), seed of the start speeds.
RUN_TIME, RUN_STEPS, RUN_SEED = 0.25, 250, 31


def kernels_from_text(text: str, name: str) -> types.ModuleType:
    """The generated kernels.py ``text`` as a module (NumPy only), not registered."""
    spec = importlib.util.spec_from_loader(f"_nhgen_report_kernels_{name}", loader=None)
    mod = importlib.util.module_from_spec(spec)
    exec(compile(text, f"generated/{name}/kernels.py", "exec"), mod.__dict__)  # noqa: S102
    return mod


def kernels_from_file(path) -> types.ModuleType:
    """An emitted kernels.py from disk (tests, /tmp previews)."""
    spec = importlib.util.spec_from_file_location(f"_nhgen_k_{abs(hash(str(path)))}", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, mod)
    spec.loader.exec_module(mod)
    return mod


def defaults(model) -> np.ndarray:
    return np.array([prm.default for prm in model.params], dtype=float)


#: A printed value below this fraction of the largest it is printed with is round-off.
TINY = 1e-9


def round_off(a) -> np.ndarray:
    """a with the values below TINY of its largest set to 0."""
    a = np.asarray(a, dtype=float)
    big = np.abs(a).max() if a.size else 0.0
    return np.where(np.abs(a) < TINY * big, 0.0, a)


def values(k, model, configurations) -> list[dict]:
    """M', G' and V' at eta = 1 at each (name, q) by the kernels, parameters at their
    defaults; each matrix's round-off reads 0 (round_off)."""
    p = defaults(model)
    ones = np.ones(len(model.speeds))
    out = []
    for name, q in configurations:
        q = np.asarray(q, dtype=float)
        out.append({"name": name, "q": tuple(q), "M": round_off(k.reduced_mass_matrix(q, p)),
                    "G": round_off(k.reduced_gravity(q, p)) if hasattr(k, "reduced_gravity")
                    else None, "V": round_off(k.reduced_bias(q, ones, p))})
    return out


def free_run(k, model, q0) -> dict:
    """An RK4 run of forward_dynamics with tau = 0 from q0 and seeded speeds in [-1, 1]:
    {"drift": max |E - E0| / max(|E0|, T0), "residual": max |A q'| (None without A),
    "time", "steps"}; E = T + U from the kinetic_energy (and potential_energy) kernels."""
    p = defaults(model)
    n, m = len(model.coordinates), len(model.speeds)
    rng = np.random.default_rng(RUN_SEED)
    x = np.concatenate([np.asarray(q0, dtype=float), rng.uniform(-1, 1, m)])
    tau = np.zeros(len(model.inputs))
    gravity = hasattr(k, "potential_energy")

    def energy(x):
        return float(k.kinetic_energy(x[:n], x[n:], p)) + (
            float(k.potential_energy(x[:n], p)) if gravity else 0.0)

    def f(x):
        return np.asarray(k.forward_dynamics(x[:n], x[n:], tau, p), dtype=float)

    E0, T0 = energy(x), float(k.kinetic_energy(x[:n], x[n:], p))
    dt = RUN_TIME / RUN_STEPS
    worst, row = 0.0, None if not hasattr(k, "constraint_residual") else 0.0
    for _ in range(RUN_STEPS):
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        worst = max(worst, abs(energy(x) - E0))
        if row is not None:
            qd = np.asarray(k.null_space(x[:n], p)) @ x[n:]
            row = max(row, float(np.abs(k.constraint_residual(x[:n], qd, p)).max()))
    return {"drift": worst / max(abs(E0), T0, 1e-300), "residual": row,
            "time": RUN_TIME, "steps": RUN_STEPS}


def bound(x: float) -> str:
    """A residual as LaTeX, rounded up to a power of ten so that it reads the same on
    every machine: 3.2e-13 -> 10^{-12}; 0 -> 0."""
    if x == 0 or not math.isfinite(x):
        return "0" if x == 0 else r"\infty"
    return rf"10^{{{math.ceil(math.log10(x))}}}"


#: The record's plain-text notes (derive/mechanics/checks.py, constraints.py) as LaTeX.
NOTE_MATH = (("det(S^T S)", r"$\det(S^{T}S)$"), ("LDL^T", r"$LDL^{T}$"),
             ("[-2, 2]", r"$[-2, 2]$"))


def tex_note(note: str) -> str:
    """A proof record's plain-text note set in LaTeX: its formulas as math, every other
    character TeX treats specially escaped."""
    out, rest = [], note
    while rest:
        hit = min(((rest.find(plain), plain, tex) for plain, tex in NOTE_MATH
                   if rest.find(plain) >= 0), default=None)
        if hit is None:
            out.append(_escaped(rest))
            break
        at, plain, tex = hit
        out += [_escaped(rest[:at]), tex]
        rest = rest[at + len(plain):]
    return "".join(out)


def _escaped(text: str) -> str:
    for ch, tex in (("\\", r"\textbackslash{}"), ("&", r"\&"), ("%", r"\%"), ("#", r"\#"),
                    ("_", r"\_"), ("^", r"\textasciicircum{}"), ("$", r"\$")):
        text = text.replace(ch, tex)
    return text


def proven(dv) -> list[dict]:
    """What the engine proved: the derivation's proofs record where it exists (CONTRACTS.md
    section 1), else what every derivation proves today (derive/derivation.py)."""
    record = getattr(dv, "proofs", ())
    if record:
        return [{"tex": r["tex"], "method": r["method"], "points": r.get("points", 0),
                 "note": tex_note(r.get("note", ""))} for r in record]
    out = []
    if dv.A.rows:
        out.append({"tex": "A S = 0", "method": "symbolic", "points": 0,
                    "note": "every entry simplified to zero"})
    if dv.S != sp.eye(dv.S.rows):
        out.append({"tex": r"\operatorname{rank} S = " + str(dv.S.cols),
                    "method": "evaluation", "points": 3,
                    "note": r"and $\det(S^{T}S) \not\equiv 0$ exactly"})
    out.append({"tex": r"\operatorname{rank} M' = " + str(dv.M_red.rows),
                "method": "evaluation", "points": 3,
                "note": "at the parameter defaults, to $10^{-12}$"})
    return out


def comparisons(model, found: dict) -> list[dict]:
    """The independent comparisons as the report states them, from ``found``
    (comparisons.computed): what was compared with what, and the tolerance it met, or why
    it was not run."""
    from derive.emit import comparisons as cmp

    out = []
    kane = found["kanes"]
    what = ("KanesMethod (sympy.physics.mechanics, dependent speeds) on the same bodies and "
            "constraints: $M'$, $V' + G'$ and $\\dot\\eta$ with no input"
            if model.gravity is not None else "KanesMethod (sympy.physics.mechanics, "
            "dependent speeds) on the same bodies and constraints: $M'$, $V'$ and "
            "$\\dot\\eta$ with no input")
    if kane.get("skipped") == "slow":
        out.append({"what": what, "result": "not run at emission (minutes for a six-joint "
                    "arm): \\texttt{tests/engine/test\\_kanes\\_crosscheck.py} compares "
                    "them, a slow test (\\texttt{make test-all})"})
    elif kane.get("skipped") == "outside":
        out.append({"what": what, "result": "not run at emission for a model outside the "
                    "repository (seconds to hours with the robot's size)"})
    elif kane.get("skipped") == "failed":
        out.append({"what": what, "result": "not compared: the reference could not be "
                    f"assembled for this robot ({kane['error']})"})
    else:
        out.append({"what": what, "result": _met(kane, cmp.KANE_TOL, cmp.KANE_STATES,
                                                 cmp.KANE_SEED, "parameters drawn within "
                                                 "20\\,\\% of their defaults")})
    pin = found["pinocchio"]
    if pin.get("skipped") == "no tree":
        return out
    floor = model.tree.base == "floor"
    what = ("Pinocchio on the same kinematic tree (joint placements, axes, inertias): "
            + ("$M'$, $V'$ and $G'$ of its planar root joint projected by nhgen's $S$"
               if floor else "CRBA for $M$, RNEA for $V$ and $G$, ABA for $\\ddot q$"))
    if pin.get("skipped") == "not installed":
        out.append({"what": what, "result": "not compared: Pinocchio is not installed where "
                    "this report was emitted"})
    elif pin.get("skipped") == "mimic":
        out.append({"what": what, "result": "not compared: the tree has mimic joints"})
    elif pin.get("skipped") == "failed":
        out.append({"what": what, "result": "not compared: the reference could not be "
                    f"assembled for this robot ({pin['error']})"})
    else:
        out.append({"what": what, "result": _met(pin, cmp.PIN_TOL, cmp.PIN_STATES,
                                                 cmp.PIN_SEED, "parameters at their "
                                                 "defaults")})
    return out


def _met(res: dict, tol: float, states: int, seed: int, params: str) -> str:
    """'agree to 10^-12 relative at 4 random states (seed 11, ...)', or the residual's
    order of magnitude where the tolerance is not met."""
    worst = max(res.values())
    where = f"at {states} random states (seed {seed}, {params})"
    if worst <= tol:
        return f"agree to $10^{{{round(math.log10(tol))}}}$ relative {where}"
    return f"DIFFER: largest relative residual below ${bound(worst)}$ {where}"
