"""The report's independent comparisons, computed with the generated kernels and stored.

Two references the engine shares no dynamics code with, each at seeded random states:

* **KanesMethod** (sympy.physics.mechanics, dependent speeds; derive/emit/kanes.py builds it from
  the model's bodies and constraints): M', V' + G' and the forward dynamics eta' with no
  input, against ``reduced_mass_matrix``, ``reduced_bias`` (+ ``reduced_gravity``) and
  ``forward_dynamics``, as tests/engine/test_kanes_crosscheck.py does, parameters drawn
  within 20 % of their defaults;
* **Pinocchio** on the model's kinematic tree (the joints' placements and axes, the bodies'
  inertias, built with Pinocchio's own model API): CRBA for M, RNEA for G and V, ABA for
  q'' on a fixed base; on the floor, Pinocchio's planar root joint projected by nhgen's S
  (S_pin = T S, M' = S_pin^T M_pin S_pin, V' = S_pin^T (M_pin S_pin' eta + b_pin),
  G' = S_pin^T g_pin; tests/urdf/pin_reference.py).

A residual is the largest |nhgen - reference| over the states relative to the largest
|reference|. The report prints the tolerance it met (:data:`KANE_TOL`, :data:`PIN_TOL`, the
suite's), not the digits, so that the same text comes out on every machine (CI regenerates
and diffs); only a comparison that fails prints its residual's order of magnitude.

KanesMethod takes seconds to minutes, longer than the report's budget (1 s): the results
are kept in the derivation store (``<store>/checks/``) under the hash of the kernels' text,
this module and derive/emit/kanes.py, and computed again only when one of them changes.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
from pathlib import Path

import numpy as np
import sympy as sp

from derive.derivation import CACHE, ROOT

#: Relative tolerances the printed comparisons meet (those of the suite's tests).
KANE_TOL, PIN_TOL = 1e-12, 1e-9
#: Seeded random states of each comparison (the suite's seeds and counts).
KANE_STATES, KANE_SEED = 4, 11
PIN_STATES, PIN_SEED = 20, 1900
#: Models whose KanesMethod takes minutes (a six-joint arm): Pinocchio only at emission.
KANE_SLOW = ("ur5", "mobile_ur5")
KANES = Path(__file__).with_name("kanes.py")


def _relative(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def kanes(dv, k) -> dict:
    """KanesMethod against the kernels: {"M", "V", "eta_dot"} residuals (module docstring)."""
    from derive.emit import kanes as kn  # sympy.physics.mechanics: loaded when it runs

    sys_ = kn.build(dv.model, dv.S)
    rng = np.random.default_rng(KANE_SEED)
    n, m = len(dv.model.q), len(dv.model.eta)
    base = np.array([prm.default for prm in dv.model.params], dtype=float)
    res = {"M": 0.0, "V": 0.0, "eta_dot": 0.0}
    for _ in range(KANE_STATES):
        q, eta = rng.uniform(-2, 2, n), rng.uniform(-2, 2, m)
        p = base * rng.uniform(0.8, 1.2, len(base))
        MK, VK = kn.reduced(sys_, dv.S, q, eta, p)
        V = np.asarray(k.reduced_bias(q, eta, p), dtype=float)
        if hasattr(k, "reduced_gravity"):  # KanesMethod's forcing holds the weights too
            V = V + np.asarray(k.reduced_gravity(q, p), dtype=float)
        etad = np.asarray(k.forward_dynamics(q, eta, np.zeros(len(dv.model.inputs)), p))[n:]
        res["M"] = max(res["M"], _relative(k.reduced_mass_matrix(q, p), MK))
        res["V"] = max(res["V"], _relative(V, VK))
        res["eta_dot"] = max(res["eta_dot"], _relative(etad, np.linalg.solve(MK, -VK)))
    return res


def _number(e, values: dict) -> float:
    return float(sp.sympify(e).xreplace(values))


def pinocchio_model(model, values: dict):
    """Pinocchio's model of ``model.tree`` (numbers from ``values``, symbol -> float):
    one joint per moving joint (revolute about its axis, prismatic along it), a planar root
    joint at the tree's height for a floor base; gravity the model's. Returns (pin model,
    {coordinate index: pin joint id})."""
    import pinocchio as pin

    tree = model.tree
    pm = pin.Model()
    names = [v.name for v in model.coordinates]
    joint_of = {tree.root: 0}
    if tree.base == "floor":
        place = pin.SE3(np.eye(3), np.array([0.0, 0.0, _number(tree.height, values)]))
        joint_of[tree.root] = pm.addJoint(0, pin.JointModelPlanar(), place, "floor")
    index = {}
    for jt in tree.joints:
        R, p = jt.origin
        place = pin.SE3(np.array(R.xreplace(values).tolist(), dtype=float),
                        np.array([_number(e, values) for e in p]))
        parent = joint_of[jt.parent]
        if jt.kind == "fixed":  # welded by the importer already; kept for completeness
            raise ValueError(f"joint {jt.name!r}: fixed joints are welded in the tree")
        axis = np.array([_number(e, values) for e in jt.axis])
        kind = (pin.JointModelPrismaticUnaligned if jt.kind == "prismatic"
                else pin.JointModelRevoluteUnaligned)
        jid = pm.addJoint(parent, kind(axis), place, jt.name)
        joint_of[jt.child] = jid
        index[names.index(jt.coordinate)] = jid
    for b in tree.bodies:
        if tree.base == "fixed" and b.name == tree.root:
            continue
        inertia = np.array(b.inertia_tensor.xreplace(values).tolist(), dtype=float)
        pm.appendBodyToJoint(joint_of[b.name], pin.Inertia(
            _number(b.mass, values), np.array([_number(e, values) for e in b.com]), inertia),
            pin.SE3.Identity())
    g = np.array([_number(e, values) for e in model.gravity])
    pm.gravity = pin.Motion(np.concatenate([g, np.zeros(3)]))
    return pm, index


def _map(pm, index, floor: bool, q):
    """Pinocchio's q and T (v_pin = T q') at nhgen's q."""
    qp, T = np.zeros(pm.nq), np.zeros((pm.nv, len(q)))
    if floor:
        c, s = np.cos(q[2]), np.sin(q[2])
        qp[:4] = [q[0], q[1], c, s]
        T[0:2, 0:2] = [[c, s], [-s, c]]
        T[2, 2] = 1.0
    for k, jid in index.items():
        qp[pm.joints[jid].idx_q] = q[k]
        T[pm.joints[jid].idx_v, k] = 1.0
    return qp, T


def pinocchio(dv, k) -> dict:
    """Pinocchio against the kernels (module docstring): residuals of M', V', G' (and the
    forward dynamics on a fixed base)."""
    import pinocchio as pin

    mdl = dv.model
    p = np.array([prm.default for prm in mdl.params], dtype=float)
    values = {prm.symbol: sp.Float(prm.default) for prm in mdl.params}
    pm, index = pinocchio_model(mdl, values)
    data = pm.createData()
    floor = mdl.tree.base == "floor"
    n, m = dv.S.shape
    qs = list(mdl.q)
    if dv.null_space_rate is not None:  # a named S: its S' eta through the definitions
        from derive.mechanics.tree.named import numeric

        rate = numeric(dv.definitions, list(dv.null_space_rate), [*qs, *mdl.eta, *mdl.p])

        def S_dot_eta(q, eta, qd):
            return np.array(rate(*q, *eta, *p), dtype=float)
    else:
        S_sym = mdl.expand_abbreviations(dv.S).xreplace(values)
        dS = sp.lambdify([qs], [S_sym.diff(x) for x in qs], "numpy")

        def S_dot_eta(q, eta, qd):
            return sum(np.asarray(d, dtype=float) * v
                       for d, v in zip(dS(q), qd, strict=True)) @ eta
    rng = np.random.default_rng(PIN_SEED)
    res = {"M": 0.0, "V": 0.0, "G": 0.0} | ({} if floor else {"q_ddot": 0.0})
    for _ in range(PIN_STATES):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        qp, T = _map(pm, index, floor, q)
        S = np.asarray(k.null_space(q, p), dtype=float)
        qd = S @ eta
        Td = np.zeros_like(T)
        if floor:
            c, s = np.cos(q[2]), np.sin(q[2])
            Td[0:2, 0:2] = qd[2] * np.array([[-s, c], [-c, -s]])
        Sp, Sp_dot_eta = T @ S, Td @ qd + T @ S_dot_eta(q, eta, qd)
        M = pin.crba(pm, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(pm, data, qp)
        b = pin.nonLinearEffects(pm, data, qp, Sp @ eta) - g
        res["M"] = max(res["M"], _relative(k.reduced_mass_matrix(q, p), Sp.T @ M @ Sp))
        res["V"] = max(res["V"], _relative(k.reduced_bias(q, eta, p),
                                           Sp.T @ (M @ Sp_dot_eta + b)))
        res["G"] = max(res["G"], _relative(k.reduced_gravity(q, p), Sp.T @ g))
        if not floor:
            tau = rng.uniform(-5, 5, n)
            res["q_ddot"] = max(res["q_ddot"], _relative(
                np.asarray(k.forward_dynamics(q, eta, tau, p))[n:],
                pin.aba(pm, data, qp, eta, tau)))
    return res


def _digest(kernels_text: str, name: str) -> str:
    h = hashlib.sha256()
    for part in (name, kernels_text, Path(__file__).read_text(), KANES.read_text()):
        h.update(part.encode())
        h.update(b"\0")
    return h.hexdigest()


def computed(dv, k, kernels_text: str, store: Path | None = None) -> dict:
    """{"kanes": residuals or {"skipped": why}, "pinocchio": likewise} for the model,
    loaded from the store when its kernels, this module and derive/emit/kanes.py are unchanged,
    else computed (seconds to minutes) and stored."""
    mdl = dv.model
    folder = (CACHE if store is None else Path(store)) / "checks"
    path = folder / f"{mdl.name}-{_digest(kernels_text, mdl.name)}.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        pass
    out = {"kanes": _guarded(_run_kanes, dv, k), "pinocchio": _guarded(_run_pinocchio, dv, k)}
    try:
        folder.mkdir(parents=True, exist_ok=True)
        for old in folder.glob(f"{mdl.name}-*.json"):
            old.unlink(missing_ok=True)
        part = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        part.write_text(json.dumps(out, sort_keys=True))
        os.replace(part, path)
    except OSError:  # a read-only store: computed again next time
        pass
    return out


def _guarded(run, dv, k) -> dict:
    """``run(dv, k)``, or why it gave no residuals: a reference that cannot be built for this
    robot (a singular assembly, an unsupported body) says so in the report; it never stops the
    emission of kernels the engine has checked."""
    try:
        return run(dv, k)
    except Exception as exc:  # noqa: BLE001 - any failure of the reference, named below
        return {"skipped": "failed", "error": type(exc).__name__}


def _run_kanes(dv, k) -> dict:
    if dv.model.name in KANE_SLOW:
        return {"skipped": "slow"}
    if not (ROOT / "derive" / "models" / f"{dv.model.name}.py").is_file():
        return {"skipped": "outside"}  # seconds to hours for a user's robot: not at emission
    return kanes(dv, k)


def _run_pinocchio(dv, k) -> dict:
    if dv.model.tree is None:
        return {"skipped": "no tree"}
    if any(j.mimic for j in dv.model.tree.joints):
        return {"skipped": "mimic"}
    if importlib.util.find_spec("pinocchio") is None:
        return {"skipped": "not installed"}
    return pinocchio(dv, k)
