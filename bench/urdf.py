"""The URDF robot of the bench: the UR5 on the differential-drive base (models/mobile_ur5.py).

1. Import + derivation + emission, in-process and cold (no stored derivation), per stage:
   reading the URDF files into a Model, the engine's stages (checks, dynamics), and rendering
   the kernels and the report (target: <= 60 s); KanesMethod's time on the same model.
2. Forward dynamics per call: nhgen's C kernel (the constrained, reduced dynamics: q' = S eta,
   M' eta' = S^T E tau - V' - G', 8 speeds) beside Pinocchio on the same URDF text:
   ABA of the free system (planar root joint + the two wheel joints + six arm joints, nv = 11,
   no rolling constraint), and what a Pinocchio user needs for the same constrained answer
   (CRBA + nonlinear effects, projected through S and solved; S and S' from nhgen's
   kernels are not counted). Target: nhgen's C within 2x of ABA.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

MODEL = "mobile_ur5"


def urdf_times(per_call, with_kanes: bool = True) -> dict[str, Any]:
    import pickle

    from derive.derivation import derive
    from derive.emit import kanes
    from derive.emit.render import render_model
    from derive.mechanics import planar
    from derive.models import NAMES, load

    if MODEL not in NAMES:
        return {"available": False, "reason": f"no derive/models/{MODEL}.py"}
    res: dict[str, Any] = {"available": True}
    planar.clear_memos()  # cold: the canonical-form memo starts empty
    t0 = time.perf_counter()
    model = load(MODEL)  # the URDF files read, assembled and imported
    res["import_s"] = time.perf_counter() - t0
    stages: dict[str, float] = {}
    t1 = time.perf_counter()
    dv = derive(model, timings=stages)
    res["derive_s"] = time.perf_counter() - t1
    res["stages_s"] = stages
    dv = pickle.loads(pickle.dumps(dv))  # the stored form generated/ is emitted from
    t2 = time.perf_counter()
    files = render_model(dv, "bench")
    res["emit_s"] = time.perf_counter() - t2
    res["total_s"] = time.perf_counter() - t0
    res["files"] = sorted(files)
    res["n"], res["m"] = len(model.coordinates), len(model.speeds)
    res["kanes_s"] = None
    if not with_kanes:
        res["kanes_error"] = "skipped (--quick)"
    else:
        try:  # the anchor: sympy.physics.mechanics' KanesMethod on the same bodies and wheels
            res["kanes_s"] = kanes.build(dv.model, dv.S).seconds
        except Exception as exc:  # noqa: BLE001 - reported, the bench goes on
            res["kanes_error"] = f"{type(exc).__name__}: {exc}"[:200]
    res.update(forward_dynamics_times(per_call))
    return res


def forward_dynamics_times(per_call) -> dict[str, Any]:
    from runtime.package import cbackend

    out: dict[str, Any] = {}
    ok, reason = cbackend.available(MODEL)
    if not ok:
        return {"c_available": False, "c_reason": reason}
    C = cbackend.load(MODEL)
    rng = np.random.default_rng(19)
    n, m = len(C.COORDINATES), len(C.SPEEDS)
    q, eta, tau = rng.uniform(-1, 1, n), rng.uniform(-1, 1, m), rng.uniform(-1, 1, m)
    p = np.array(C.DEFAULTS, float)
    buf = np.concatenate([q, eta, tau, p])
    res = np.empty(n + m)
    b_in, b_out = C.ffi.from_buffer("double[]", buf), C.ffi.from_buffer("double[]", res)
    packed = getattr(C.lib, f"{MODEL}_forward_dynamics_packed")
    out["c_available"] = True
    out["nhgen_c_raw_us"] = per_call(packed, b_in, b_out) * 1e6
    out["nhgen_c_wrapper_us"] = per_call(C.forward_dynamics, q, eta, tau, p) * 1e6
    out["ops"] = getattr(C.lib, f"{MODEL}_forward_dynamics_meta")().ops
    try:
        import pinocchio
    except ImportError as exc:
        out["pinocchio"] = {"available": False, "reason": str(exc)}
        return out
    from derive.models.mobile_ur5 import ROBOT, URDF

    height = float(ROBOT.world[ROBOT.tree.root].p[2])
    text = _without_caster(URDF)
    pm = pinocchio.buildModelFromXML(text, pinocchio.JointModelPlanar())
    pm.jointPlacements[1] = pinocchio.SE3(np.eye(3), np.array([0.0, 0.0, height]))
    data = pm.createData()
    qp = pinocchio.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq))
    v, t = rng.uniform(-1, 1, pm.nv), rng.uniform(-1, 1, pm.nv)
    S = np.asarray(C.null_space(q, p), float)
    T = np.zeros((pm.nv, n))
    T[:3, :3] = np.eye(3)
    T[3:, 3:] = np.eye(n - 3)
    Sp = T @ S

    def constrained():  # the reduced forward dynamics from Pinocchio's terms
        M = pinocchio.crba(pm, data, qp)
        b = pinocchio.nonLinearEffects(pm, data, qp, Sp @ eta)
        return np.linalg.solve(Sp.T @ M @ Sp, tau - Sp.T @ b)

    out["pinocchio"] = {
        "available": True, "version": pinocchio.__version__, "nq": pm.nq, "nv": pm.nv,
        "aba_us": per_call(pinocchio.aba, pm, data, qp, v, t) * 1e6,
        "crba_nle_projected_us": per_call(constrained) * 1e6,
    }
    out["ratio_c_raw_to_aba"] = out["nhgen_c_raw_us"] / out["pinocchio"]["aba_us"]
    return out


def _without_caster(text: str) -> str:
    """The assembled URDF without the caster (declared massless in the model)."""
    import io

    import yourdfpy

    from derive.urdf.assemble import write

    load = dict(build_scene_graph=False, load_meshes=False)
    robot = yourdfpy.URDF.load(io.BytesIO(text.encode()), **load).robot
    drop = {"caster_fork", "caster_wheel"}
    robot.links = [ln for ln in robot.links if ln.name not in drop]
    robot.joints = [j for j in robot.joints if j.child not in drop]
    return write(yourdfpy.URDF(robot=robot, filename_handler=yourdfpy.filename_handler_null,
                               **load))


def targets(r: dict[str, Any]) -> list[dict[str, Any]]:
    if not r.get("available"):
        return []
    out = [{"target": "six-joint arm on a wheeled base (mobile_ur5): import + derivation + "
                      "emission <= 60 s (in-process, cold)",
            "measured": f"{r['total_s']:.1f} s (import {r['import_s']:.1f}, derive "
                        f"{r['derive_s']:.1f}, emit {r['emit_s']:.1f})",
            "met": r["total_s"] <= 60}]
    pinr = r.get("pinocchio", {})
    if r.get("c_available") and pinr.get("available"):
        ratio = r["ratio_c_raw_to_aba"]
        out.append({"target": "mobile_ur5 C forward dynamics within 2x of Pinocchio ABA",
                    "measured": f"{r['nhgen_c_raw_us']:.2f} us vs ABA {pinr['aba_us']:.2f} us "
                                f"(ratio {ratio:.2f}; Pinocchio CRBA+NLE projected and "
                                f"solved {pinr['crba_nle_projected_us']:.2f} us)",
                    "met": ratio <= 2})
    return out


def markdown(r: dict[str, Any]) -> list[str]:
    if not r.get("available"):
        return [f"URDF robot: unavailable ({r.get('reason')})", ""]
    lines = ["## URDF robot: UR5 on a differential-drive base (mobile_ur5)", "",
             f"n = {r['n']} coordinates, m = {r['m']} speeds. Import {r['import_s']:.2f} s, "
             f"derivation {r['derive_s']:.1f} s ("
             + ", ".join(f"{k} {v:.1f} s" for k, v in r["stages_s"].items())
             + f"), emission {r['emit_s']:.1f} s: total {r['total_s']:.1f} s. KanesMethod "
             + (f"on the same model: {r['kanes_s']:.1f} s." if r.get("kanes_s") is not None
                else f"not measured: {r.get('kanes_error')}."), ""]
    if r.get("c_available"):
        lines.append(f"Forward dynamics per call: nhgen C {r['nhgen_c_raw_us']:.2f} us (raw "
                     f"cffi call; {r['nhgen_c_wrapper_us']:.2f} us through the NumPy "
                     f"wrapper; {r['ops']} operations)")
        pinr = r.get("pinocchio", {})
        if pinr.get("available"):
            lines.append(f"Pinocchio {pinr['version']}: ABA {pinr['aba_us']:.2f} us (free "
                         f"system, nv = {pinr['nv']}), CRBA + NLE projected through S and "
                         f"solved {pinr['crba_nle_projected_us']:.2f} us; nhgen C / ABA = "
                         f"{r['ratio_c_raw_to_aba']:.2f}")
    lines.append("")
    return lines
