"""Articulated robots by their kinematic tree (derive/mechanics/tree/, issue 28).

1. Serial chains of 10, 20 and 40 joints (revolute about alternating axes and prismatic,
   :func:`chain_urdf`): import, derivation and emission in-process and cold, per joint, and
   the forward-dynamics kernel's operations per joint.
2. The robots of example-robot-data as shipped (:data:`ROBOTS`): the same times each
   (target <= 60 s), the forward-dynamics operations.
3. tiago_no_hand on its differential-drive base: the forward-dynamics operations (target
   <= 2,500) and its C call beside Pinocchio's ABA of the free system (planar root + every
   joint) on the same text.

    python -m bench.tree [--chains 10 20 40] [--robots ur3 tiago_no_hand] [--no-c]
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import pickle
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SCRATCH = ROOT / ".cache" / "bench" / "generated"
CHAINS = (10, 20, 40)
KINDS = (("revolute", "0 0 1"), ("revolute", "0 1 0"), ("prismatic", "1 0 0"),
         ("revolute", "1 0 0"))
TIAGO_WHEELS = ("wheel_left_joint", "wheel_right_joint")
#: robot -> (file under example-robot-data's robots/, import options)
ROBOTS = {
    "ur3": ("ur_description/urdf/ur3_robot.urdf", {}),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", {}),
    "panda": ("panda_description/urdf/panda.urdf",
              {"locked": {"panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}}),
    "kinova": ("kinova_description/robots/kinova.urdf", {}),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", {}),
    "z1": ("z1_description/urdf/z1.urdf", {}),
    "tiago_no_hand": ("tiago_description/robots/tiago_no_hand.urdf",
                      {"base": "floor", "wheels": TIAGO_WHEELS,
                       "locked": {"head_1_joint": 0.0, "head_2_joint": 0.0}}),
    # torso and two 7-joint arms (17 speeds); the head, the hands' 72 joints, the casters
    # and the wheels' suspensions locked (tests/fixtures/tiago_dual/tiago_dual.py)
    "tiago_dual": ("tiago_description/robots/tiago_dual.urdf",
                   {"base": "floor", "wheels": TIAGO_WHEELS,
                    "locked": {"head_*": 0.0, "hand_*": 0.0, "caster_*": 0.0,
                               "suspension_*": 0.0}}),
}


def chain_urdf(n: int, seed: int = 0) -> str:
    """A serial chain of ``n`` joints as URDF text: joints about z, y, x in turn with a
    prismatic joint along x every fourth, origins offset by random translations, links with
    random masses, centres of mass and full inertia tensors (principal moments meeting the
    triangle inequality, turned by a random rotation)."""
    rng = np.random.default_rng(seed)

    def f(v) -> str:
        return " ".join(f"{x:.4f}" for x in v)

    out = [f'<robot name="chain{n}">', '<link name="link0"/>']
    for k in range(1, n + 1):
        kind, axis = KINDS[(k - 1) % len(KINDS)]
        a, b = rng.uniform(0.01, 0.1, 2)
        c = rng.uniform(abs(a - b) + 0.005, a + b - 0.005)
        out.append(f'<link name="link{k}"><inertial><origin xyz="{f(rng.uniform(-.1, .1, 3))}" '
                   f'rpy="{f(rng.uniform(-1, 1, 3))}"/><mass value="{rng.uniform(.5, 3):.4f}"/>'
                   f'<inertia ixx="{a:.5f}" iyy="{b:.5f}" izz="{c:.5f}" ixy="0" ixz="0" '
                   'iyz="0"/></inertial></link>')
        out.append(f'<joint name="j{k}" type="{kind}"><parent link="link{k - 1}"/>'
                   f'<child link="link{k}"/><origin xyz="{f(rng.uniform(-.2, .2, 3))}" '
                   f'rpy="0 0 0"/><axis xyz="{axis}"/><limit lower="-1" upper="1" '
                   'effort="10" velocity="1"/></joint>')
    out.append("</robot>")
    return "\n".join(out)


def robot_source(key: str) -> tuple[Path, str, dict]:
    """(path, URDF text as shipped, import options) of a robot of :data:`ROBOTS`."""
    from derive.urdf import packaged

    relative, options = ROBOTS[key]
    path = packaged(relative)
    return path, path.read_text(), {"base": "fixed", **options}


def import_robot(key: str):
    """The UrdfRobot of a robot of :data:`ROBOTS` (or ``chain<n>``)."""
    from derive.urdf import urdf_robot

    if key.startswith("chain"):
        n = int(key[5:])
        return urdf_robot(f"{key}.urdf", name=key, base="fixed", text=chain_urdf(n))
    path, text, options = robot_source(key)
    return urdf_robot(path, name=key, text=text, **options)


def timed(key: str, keep: bool = False) -> dict[str, Any]:
    """Import, derivation and emission of ``key`` in-process and cold (CPU seconds, which
    the other processes on a shared machine do not inflate, and wall seconds)."""
    from derive.derivation import derive
    from derive.emit.kernels import solve_ops
    from derive.emit.render import render_model
    from derive.mechanics import planar

    planar.clear_memos()
    t0, c0 = time.perf_counter(), time.process_time()
    robot = import_robot(key)
    model = robot.model()
    c1 = time.process_time()
    dv = derive(model)
    c2 = time.process_time()
    dv = pickle.loads(pickle.dumps(dv))  # the stored form generated/ is emitted from
    files = render_model(dv, "bench")
    t3, c3 = time.perf_counter(), time.process_time()
    man = json.loads(files["manifest.json"])
    n_joints = len(robot.tree.joints)
    fd = man["kernels"]["forward_dynamics"]
    # the CRBA route's count leaves out its unrolled LDL^T solve of M' (a kernel step); the
    # ABA solves as it goes: per joint they compare with the solve added
    aba = "articulated-body" in fd["meaning"]
    solve = 0 if aba else solve_ops(len(model.speeds))
    out = {"joints": n_joints, "n": len(model.coordinates), "m": len(model.speeds),
           "route": "tree" if model.tree_dynamics else "expressions",
           "definitions": len(dv.definitions),
           "import_cpu_s": c1 - c0, "derive_cpu_s": c2 - c1, "emit_cpu_s": c3 - c2,
           "total_cpu_s": c3 - c0, "total_wall_s": t3 - t0,
           "fd_route": "ABA" if aba else "CRBA + RNEA + LDL^T",
           "fd_ops": fd["ops"], "fd_solve_ops": solve,
           "fd_ops_per_joint": (fd["ops"] + solve) / n_joints,
           "cpu_s_per_joint": (c3 - c0) / n_joints}
    if keep:
        out["files"] = files
    return out


def per_call(fn: Any, *args: Any, repeat: int = 7) -> float:
    """Best seconds per call over ``repeat`` rounds."""
    import timeit

    number = 1
    while timeit.timeit(lambda: fn(*args), number=number) < 0.02 and number < 1 << 20:
        number *= 2
    return min(timeit.repeat(lambda: fn(*args), number=number, repeat=repeat)) / number


def c_call(key: str, files: dict[str, str], per_call=per_call) -> dict[str, Any]:
    """The C forward dynamics of ``key`` (built from ``files`` into .cache/bench/) per call,
    beside Pinocchio's ABA of the free system on the same text."""
    import generated
    from runtime.package import cbackend, cbuild

    folder = SCRATCH / key
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text)
    if not (SCRATCH / "__init__.py").exists():
        (SCRATCH / "__init__.py").write_text("")
    if str(SCRATCH) not in generated.__path__:
        generated.__path__.append(str(SCRATCH))
    t0 = time.perf_counter()
    built, why = cbuild.build(folder)
    out: dict[str, Any] = {"c_build_s": time.perf_counter() - t0}
    if built is None:
        return {**out, "c_available": False, "c_reason": why}
    cbackend.available.cache_clear()
    C = cbackend.load(key)
    rng = np.random.default_rng(28)
    n, m = len(C.COORDINATES), len(C.SPEEDS)
    q, eta, tau = rng.uniform(-1, 1, n), rng.uniform(-1, 1, m), rng.uniform(-1, 1, m)
    buf = np.concatenate([q, eta, tau, np.array(C.DEFAULTS, float)])
    res = np.empty(n + m)
    b_in, b_out = C.ffi.from_buffer("double[]", buf), C.ffi.from_buffer("double[]", res)
    packed = getattr(C.lib, f"{key}_forward_dynamics_packed")
    out.update(c_available=True, c_raw_us=per_call(packed, b_in, b_out) * 1e6)
    try:
        import pinocchio as pin
    except ImportError as exc:
        return {**out, "pinocchio": {"available": False, "reason": str(exc)}}
    _, text, options = robot_source(key)
    floor = options["base"] == "floor"
    pm = (pin.buildModelFromXML(text, pin.JointModelPlanar()) if floor
          else pin.buildModelFromXML(text))
    locked = [j for j in pm.names if any(fnmatch.fnmatchcase(j, k)  # names and patterns
                                         for k in options.get("locked", {}))]
    if locked:
        pm = pin.buildReducedModel(pm, [pm.getJointId(j) for j in locked], pin.neutral(pm))
    data = pm.createData()
    qp = pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq))
    v, t = rng.uniform(-1, 1, pm.nv), rng.uniform(-1, 1, pm.nv)
    aba = per_call(pin.aba, pm, data, qp, v, t) * 1e6
    out["pinocchio"] = {"available": True, "version": pin.__version__, "nv": pm.nv,
                        "aba_us": aba}
    out["ratio_c_to_aba"] = out["c_raw_us"] / aba
    return out


def measure(per_call=per_call, chains=CHAINS, robots=tuple(ROBOTS), with_c: bool = True,
            log=print) -> dict[str, Any]:
    res: dict[str, Any] = {"chains": {}, "robots": {}}
    for n in chains:
        log(f"chain of {n} joints: import, derivation, emission ...", flush=True)
        res["chains"][n] = timed(f"chain{n}")
        log(f"  {res['chains'][n]['total_cpu_s']:.1f} s CPU, fd "
            f"{res['chains'][n]['fd_ops']} operations", flush=True)
    for key in robots:
        log(f"{key}: import, derivation, emission ...", flush=True)
        r = timed(key, keep=with_c and key == "tiago_no_hand")
        files = r.pop("files", None)
        if files is not None:
            r.update(c_call(key, files, per_call))
        res["robots"][key] = r
        log(f"  {r['total_cpu_s']:.1f} s CPU ({r['route']}), fd {r['fd_ops']} operations",
            flush=True)
    return res


def targets(r: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    chains = r.get("chains", {})
    if 40 in chains:
        c = chains[40]
        out.append({"target": "40-joint chain: import + derivation + emission <= 120 s",
                    "measured": f"{c['total_cpu_s']:.1f} s CPU", "met": c["total_cpu_s"] <= 120})
    if len(chains) >= 2:
        lo, hi = chains[min(chains)], chains[max(chains)]
        for what, key in (("CPU seconds", "cpu_s_per_joint"), ("fd operations (solve in)",
                                                              "fd_ops_per_joint")):
            ratio = hi[key] / lo[key]
            out.append({"target": f"chains: {what} per joint roughly constant from "
                                  f"{min(chains)} to {max(chains)} joints (ratio <= 1.5)",
                        "measured": f"{lo[key]:.1f} -> {hi[key]:.1f} (ratio {ratio:.2f})",
                        "met": ratio <= 1.5})
    for key, x in r.get("robots", {}).items():
        out.append({"target": f"{key}: import + derivation + emission <= 60 s",
                    "measured": f"{x['total_cpu_s']:.1f} s CPU", "met": x["total_cpu_s"] <= 60})
    tiago = r.get("robots", {}).get("tiago_no_hand")
    if tiago:
        out.append({"target": "tiago_no_hand forward dynamics <= 2,500 operations",
                    "measured": str(tiago["fd_ops"]), "met": tiago["fd_ops"] <= 2500})
        if tiago.get("c_available") and tiago.get("pinocchio", {}).get("available"):
            ratio = tiago["ratio_c_to_aba"]
            out.append({"target": "tiago_no_hand C forward dynamics no slower than "
                                  "Pinocchio's ABA",
                        "measured": f"{tiago['c_raw_us']:.2f} us vs ABA "
                                    f"{tiago['pinocchio']['aba_us']:.2f} us (ratio "
                                    f"{ratio:.2f})", "met": ratio <= 1})
    return out


def markdown(r: dict[str, Any]) -> list[str]:
    lines = ["## Articulated robots by their kinematic tree", "",
             "In-process and cold; CPU seconds (wall seconds swing with the other processes "
             "on the machine).", "",
             "| robot | joints | n, m | dynamics | import | derive | emit | total (wall) | "
             "fd ops (+ solve) | fd route | fd ops / joint, solve included | s / joint |",
             "|" + "---|" * 12]
    rows = [(f"chain{n}", c) for n, c in r.get("chains", {}).items()]
    rows += list(r.get("robots", {}).items())
    for key, x in rows:
        lines.append(f"| {key} | {x['joints']} | {x['n']}, {x['m']} | {x['route']} | "
                     f"{x['import_cpu_s']:.1f} | {x['derive_cpu_s']:.1f} | "
                     f"{x['emit_cpu_s']:.1f} | {x['total_cpu_s']:.1f} ({x['total_wall_s']:.1f})"
                     f" | {x['fd_ops']} (+ {x.get('fd_solve_ops', 0)}) | {x.get('fd_route', '-')}"
                     f" | {x['fd_ops_per_joint']:.0f} | "
                     f"{x['cpu_s_per_joint']:.2f} |")
    tiago = r.get("robots", {}).get("tiago_no_hand", {})
    if tiago.get("c_available"):
        pinr = tiago.get("pinocchio", {})
        lines += ["", f"tiago_no_hand C forward dynamics {tiago['c_raw_us']:.2f} us per call "
                  f"(raw cffi; C build {tiago['c_build_s']:.1f} s)"
                  + (f"; Pinocchio {pinr['version']} ABA {pinr['aba_us']:.2f} us (free system,"
                     f" nv = {pinr['nv']}): ratio {tiago['ratio_c_to_aba']:.2f}"
                     if pinr.get("available") else "")]
    for t in targets(r):
        lines.append(f"- {'met' if t['met'] else 'NOT met'}: {t['target']}: {t['measured']}")
    lines.append("")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.tree", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--chains", nargs="*", type=int, default=list(CHAINS))
    ap.add_argument("--robots", nargs="*", default=list(ROBOTS))
    ap.add_argument("--no-c", action="store_true", help="skip TIAGo's C build and call")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "bench" / "tree.json")
    args = ap.parse_args(argv)
    res = measure(chains=args.chains, robots=args.robots, with_c=not args.no_c)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2, sort_keys=True, default=str))
    print("\n".join(markdown(res)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
