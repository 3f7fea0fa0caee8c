"""The continuous part of the path-following law (paper 000) as one kernel per family.

The one description of the law both backends are generated from: :func:`law_spec` builds the
kernel ``<family>_law(q, eta, c, g, p)`` as SymPy expressions of the family's derived blocks,
and the same printers and templates as every other kernel emit it (NumPy single-state and
batched in kernels.py, C single, packed and batched in kernels.c; the C path-following
stepper, templates/path_following.c.jinja, calls its single-state body at every instant).

Per control instant, with the active primitive's constants c (and a1, a2 for the modified
output) and the gains g = (k1, k2, k3, y2d) known (Sarkar, Yun & Kumar; paper 000):

* outputs y1, y2 and y1' (the family's ``output`` kernel, eq. 14/25 and 17/29);
* the designed error dynamics (eq. 20-21; docs/path-following.md for the reading of eq. 20)

      v1 = -k1 y1' - k2 y1,        v2 = -k3 (y2 - y2d)      (y2d constant);

* u = Phi^-1 (v - drift) by Cramer's rule, with det Phi = Phi11 Phi22 - Phi12 Phi21, so that
  [y1'', y2'] = drift + Phi u = v;
* the linearizing torque tau = M' u + V' (eq. 12; M' = S^T M S, V' its velocity terms);
* the monitor's test values (runtime/singularity.py): det Phi, the 2-norm condition number
  cond Phi = (|Phi|_F^2 + sqrt(|Phi|_F^4 - 4 det^2)) / (2 |det Phi|), the radicand written as
  the product of two sums of squares ((Phi11 + Phi22)^2 + (Phi12 - Phi21)^2)
  ((Phi11 - Phi22)^2 + (Phi12 + Phi21)^2), which is never negative in floating point, and each
  ``state`` factor f of det Phi normalised along a unit heading turn dq (``heading_turn``):
  |f| / sqrt(f^2 + (df/dq . dq)^2).

The result is one flat vector with the blocks ``output``, ``designed`` (v1, v2),
``accelerations`` (u = eta'), ``det``, ``cond``, ``factors`` (the normalised state factors, in
the singular_set's order) and ``tau`` (block names are no model's names: a model may call a
speed ``v`` or ``u``). The
runtime reads it through ``KERNELS["<family>_law"]["blocks"]`` (runtime/package/layout.py).

A family gets a law kernel when it is a path-following family: two outputs of relative
degrees (2, 1) over all speeds, with det Phi factors, on a model with a pose map.
"""

from __future__ import annotations

import sympy as sp

from derive.mechanics.outputs import FamilyAnalysis

__all__ = ["GAINS", "gain_symbols", "is_path_following", "law_parts"]

#: The gains argument g, in order: k1, k2 (y1 dynamics), k3 (y2 dynamics), y2d.
GAINS = ("k1", "k2", "k3", "y2d")


def is_path_following(dv, fa: FamilyAnalysis) -> bool:
    """Whether family ``fa`` gets a ``<family>_law`` kernel (module docstring)."""
    return (tuple(fa.relative_degrees) == (2, 1) and not fa.family.speeds
            and bool(fa.factors) and dv.model.pose is not None
            and any(f.kind == "state" for f in fa.factors))


def gain_symbols(mdl) -> tuple[sp.Symbol, ...]:
    """k1, k2, k3, y2d; renamed gain_<name> if a model symbol has that name."""
    taken = {s.name for s in sp.Matrix([*mdl.qd]).free_symbols}
    taken |= {v.name for group in (mdl.coordinates, mdl.speeds, mdl.inputs, mdl.params)
              for v in group}
    taken |= {c.name for fam in mdl.outputs for c in fam.constants}
    return tuple(sp.Symbol(n if n not in taken else f"gain_{n}", real=True) for n in GAINS)


def law_parts(dv, fa: FamilyAnalysis, gains: tuple[sp.Symbol, ...], turn: sp.Matrix,
              ) -> list[tuple[str, list[sp.Expr], list[str]]]:
    """The blocks of ``<family>_law``: (block name, expressions, entry names), in order.

    ``gains`` are :func:`gain_symbols`, ``turn`` the heading-turn direction dq (the
    ``heading_turn`` kernel's expression).
    """
    mdl = dv.model
    k1, k2, k3, y2d = gains
    lower = dict(fa.lower_derivatives)
    names = [n for n, _ in fa.lower_derivatives]
    out1, out2 = (o.name for o in fa.family.outputs)
    y1, y2, y1_dot = lower[out1], lower[out2], lower[f"{out1}_dot"]
    v = sp.Matrix([-k1 * y1_dot - k2 * y1, -k3 * (y2 - y2d)])
    P = fa.decoupling
    a, b, c, d = P[0, 0], P[0, 1], P[1, 0], P[1, 1]
    det = a * d - b * c
    r = v - fa.drift
    u = sp.Matrix([(d * r[0] - b * r[1]) / det, (a * r[1] - c * r[0]) / det])
    f2 = a**2 + b**2 + c**2 + d**2
    radicand = ((a + d)**2 + (b - c)**2) * ((a - d)**2 + (b + c)**2)
    cond = (f2 + sp.sqrt(radicand)) / (2 * sp.Abs(det))
    state = [f.factor for f in fa.factors if f.kind == "state"]
    grads = mdl.jacobian(sp.Matrix(state))
    normalised = []
    for i, f in enumerate(state):
        rate = (grads[i, :] * turn)[0]
        normalised.append(sp.Abs(f) / sp.sqrt(f**2 + rate**2))
    tau = dv.M_red * u + dv.V_red
    numbered = [f"{{}}{i + 1}" for i in range(max(len(normalised), len(tau), 2))]
    return [("output", [lower[n] for n in names], names),
            ("designed", list(v), ["v1", "v2"]),
            ("accelerations", list(u), ["u1", "u2"]),
            ("det", [det], ["det"]),
            ("cond", [cond], ["cond"]),
            ("factors", normalised, [n.format("factor") for n in numbered[:len(normalised)]]),
            ("tau", list(tau), [n.format("tau") for n in numbered[:len(tau)]])]


#: The controller memory fields the stepper reads and writes, in the order of the runtime's
#: ``runtime.controllers.path_following._FIELDS`` (checked when the stepper is loaded).
MEMORY = ("segment", "dk", "da", "db", "dc", "dd", "dthr", "temp", "tx", "ty", "tR", "ts",
          "t_angle", "case", "sigma", "a1", "a2", "det_prev", "n_temporary", "n_hand_back")
#: Per-row settings of the stepper, in order: the gains, the modified output's bound, the
#: switches (0/1), the generator's hand-back angle, the monitor's bounds, and the active
#: segment's end (kind 0: none; 1: line, point, direction, start abscissa; 2: arc, centre,
#: sense, start angle, gap, radius; end7 the length; runtime/paths.py:Segment.progress).
SETTINGS = ("k1", "k2", "k3", "y2d", "a1_min", "gen", "mod", "hand_back", "cond_max",
            "factor_min", "torque_max", "end_kind", "end1", "end2", "end3", "end4", "end5",
            "end6", "end7")
#: Why a row stopped (the stepper's ``why``): the run's end, a decision Python takes, or a
#: full record buffer.
STOPS = ("end", "segment", "hand_back", "trigger", "turn_side", "monitor", "torque",
         "non_finite", "full", "far")
#: The per-row metrics a batch's stepper accumulates (``track``; runtime/metrics.py:Tracker's
#: row fields, after the inputs: settle distance and speed, y2d, the distance bound). A row
#: whose look-ahead distance exceeds the bound stops as ``far`` after that instant's metrics.
TRACK = ("sd", "ss", "y2d", "dmax", "last_bad", "last_ok", "peak", "last_y1", "last_ev",
         "proj_sum", "proj_cnt", "samples")
#: Path-following families the stepper selects among: (line?, modified?) -> family.
FAMILIES = {(0, 0): "circle", (0, 1): "circle_modified", (1, 0): "line",
            (1, 1): "line_modified"}
#: The diagnostics the stepper records per instant after the state and the torque (the
#: runtime's ``DIAG``).
DIAG = ("y1", "y1_active", "y1_dot_active", "y2_active", "det_phi", "cond_phi", "mode",
        "segment", "case", "a1", "a2", "v1", "v2")
OBSERVED = ("heading", "forward_speed", "axle", "lookahead")


def stepper_context(manifest: dict) -> dict | None:
    """What templates/path_following.c.jinja needs, from the manifest (None: the model has
    no complete path-following law, so no stepper)."""
    kernels = manifest["kernels"]
    if not all(f"{fam}_law" in kernels for fam in FAMILIES.values()):
        return None
    blocks = kernels.get("observables", {}).get("blocks", {})
    if not all(n in blocks for n in OBSERVED) or "heading_turn" not in kernels:
        return None
    fams = {}
    for key, fam in FAMILIES.items():
        k = kernels[f"{fam}_law"]
        b, entries = k["blocks"], k["entries"]
        fams[key] = {
            "name": fam, "nc": len(manifest["families"][fam]["constants"]),
            "width": k["shape"][0],
            "y1": entries.index("y1"), "y2": entries.index("y2"),
            "y1_dot": entries.index("y1_dot"),
            "v": b["designed"]["offset"],
            **{blk: b[blk]["offset"] for blk in ("det", "cond", "factors", "tau")},
            "n_factors": b["factors"]["shape"][0],
        }
    return {"families": fams, "observables": {n: blocks[n]["offset"] for n in OBSERVED},
            "n_observables": kernels["observables"]["shape"][0],
            "width": max(f["width"] for f in fams.values()),
            "memory": MEMORY, "settings": SETTINGS, "stops": STOPS, "diag": DIAG,
            "track": TRACK,
            "n_record": len(manifest["coordinates"]) + len(manifest["speeds"])
            + len(manifest["inputs"]) + len(DIAG)}
