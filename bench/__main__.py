"""``python -m bench`` (``make bench``): nhgen beside the tools a user would otherwise pick,
measured in one run on this machine; writes ``out/bench/bench.md`` and ``bench.json``.

1. Forward dynamics per call, for every model with a generated package: plain
   ``sympy.lambdify``, ``lambdify(cse=True)``, PyDy's generated ODE function (cython where it
   builds), SymEngine ``Lambdify`` (LLVM where available), SymForce's generated Python, nhgen
   NumPy, nhgen C (the raw cffi call on one packed buffer, and the NumPy-signature wrapper);
   batched per state over N states (default 100,000) where the tool takes arrays, nhgen C on
   one and on every core.
2. Derivation: ``python -m derive`` for all models cold (``--force``) and cached (nothing
   changed), per model; the C build cold and cached (what ``make derive`` adds). In-process
   per stage (checks, dynamics, outputs, emission) beside sympy.physics.mechanics'
   KanesMethod on the same model (derive/emit/kanes.py), and the operation count of every kernel
   beside KanesMethod + sympy.cse of its mass matrix and forcing; each model's derivation
   and emission in a fresh interpreter (wall and CPU seconds) against issue 18's limits;
   the canonical trig form's growth with the number of angles (bench/trig_form.py).
3. The URDF robot (bench/urdf.py): the UR5 on the differential-drive base imported, derived
   and emitted cold, and its C forward dynamics beside Pinocchio's ABA on the same URDF;
   serial chains of 10/20/40 joints and example-robot-data's robots by their kinematic tree
   (bench/tree.py: derive + emit seconds and forward-dynamics operations per joint, TIAGo's
   C call against Pinocchio's ABA).
4. Scenarios: wall time of every scenario under ``scenarios/`` per backend (numpy, c; the
   paper-000 path-following ones also on plain-lambdify kernels), through ``runtime.sim``.

5. The Whipple bicycle (bench/bicycle.py): derive + emit + linearize of bicycle_tree (S as
   the named solve of its partition), in a fresh interpreter, and the lean-steer growth
   rates at five speeds.
6. Derivation against emission (bench/emission.py): per model, in a fresh interpreter, the
   derivation's and the emission's stages in CPU seconds, loading the stored derivation and
   the C build; targets: emission and C build <= 2x derivation, stored() <= 2 s
   (``--emission`` alone, ``--chains 4 8`` adding URDF serial chains).

A peer that is not installed or does not build is listed as "unavailable (reason)".

    python -m bench [--models wmr ddmm] [--n 100000] [--quick] [--out out/bench]
7. The report's emission (bench/report.py): per model, in a fresh interpreter from the
   stored derivation, the paper-agreement check and the report's data in CPU seconds;
   target <= 1 s (``--report`` alone).

    python -m bench --emission [--models wmr ur5] [--chains 4 8]
    python -m bench --report [--models wmr ur5]
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path
from typing import Any

import numpy as np

from bench import closed_loop, numpy_kernels

ROOT = Path(__file__).resolve().parent.parent
SEED = 12345
#: Issue 18's derivation-speed targets (derivation + emission, report included), seconds.
SPEED_LIMITS = {"rolling_disc": 3.0, "spatial_mm": 10.0}


# ----------------------------------------------------------------------------------- timing
def per_call(fn: Any, *args: Any, budget: float = 0.3, repeat: int = 7) -> float:
    """Best seconds per call over ``repeat`` rounds (each about budget / repeat long)."""
    number, elapsed = 1, 0.0
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn(*args)
        elapsed = time.perf_counter() - t0
        if elapsed > budget / repeat / 4 or number > 1 << 22:
            break
        number *= 2
    number = max(1, int(number * (budget / repeat) / max(elapsed, 1e-9)))
    return min(timeit.repeat(lambda: fn(*args), number=number, repeat=repeat)) / number


def best_of(fn: Any, repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def environment() -> dict[str, Any]:
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else None
    return {"python": sys.version.split()[0], "numpy": np.__version__, "cpu": cpu,
            "cores": os.cpu_count(), "platform": platform.platform(),
            "load_average_at_start": load}


# ------------------------------------------------------------------------------ derivation
def derivation_times(models: list[str], tmp: Path) -> dict[str, Any]:
    """Cold and cached ``python -m derive`` (subprocesses) and the C build on that output."""
    env = dict(os.environ, PYTHONHASHSEED="0")
    out = tmp / "generated"
    args = [sys.executable, "-m", "derive", "--out", str(out)]
    for m in models:
        args += ["--model", m]
    res: dict[str, Any] = {"models": {}}
    t0 = time.perf_counter()
    r = subprocess.run([*args, "--force"], cwd=ROOT, env=env, capture_output=True, text=True)
    res["cold_total_s"] = time.perf_counter() - t0
    if r.returncode != 0:
        res["error"] = r.stderr[-500:]
        return res
    for line in r.stdout.splitlines():
        m = re.match(r"(\w+): derived and emitted \d+ files in ([\d.]+) s", line)
        if m:
            res["models"].setdefault(m.group(1), {})["cold_s"] = float(m.group(2))
    shutil.copy(ROOT / "generated" / "__init__.py", out / "__init__.py")
    res["cached_total_s"] = best_of(
        lambda: subprocess.run(args, cwd=ROOT, env=env, capture_output=True), repeat=3)
    for m in models:
        res["models"].setdefault(m, {})["cached_s"] = best_of(
            lambda m=m: subprocess.run([sys.executable, "-m", "derive", "--out", str(out),
                                        "--model", m], cwd=ROOT, env=env,
                                       capture_output=True), repeat=3)
    from runtime.package import cbuild

    for m in models:
        t0 = time.perf_counter()
        path, what = cbuild.build(out / m, force=True)
        res["models"][m]["c_build_cold_s"] = time.perf_counter() - t0
        res["models"][m]["c_build"] = what
    res["c_build_cold_total_s"] = sum(res["models"][m]["c_build_cold_s"] for m in models)
    res["c_build_cached_total_s"] = best_of(lambda: subprocess.run(
        [sys.executable, "-m", "runtime.package.cbuild", "--root", str(out)], cwd=ROOT, env=env,
        capture_output=True), repeat=3)
    res["make_derive_cold_s"] = res["cold_total_s"] + res["c_build_cold_total_s"]
    res["make_derive_cached_s"] = res["cached_total_s"] + res["c_build_cached_total_s"]
    return res


def engine_times(model: str) -> dict[str, Any]:
    """In-process derivation stages and emission of one model (fresh: the planar-form memo
    cleared), KanesMethod's kanes_equations + mass matrix + forcing on the same bodies and
    constraints (the anchor), and the operation count of every kernel."""
    from derive.derivation import derive
    from derive.emit import kanes
    from derive.emit.render import render_model
    from derive.mechanics import planar
    from derive.models import load

    planar.clear_memos()
    stages: dict[str, float] = {}
    t0 = time.perf_counter()
    dv = derive(load(model), stages)
    stages["derive"] = time.perf_counter() - t0
    import pickle

    dv = pickle.loads(pickle.dumps(dv))  # the stored form generated/ is emitted from
    from derive.emit import forms, latex, paper

    forms.forget()
    t0 = time.perf_counter()
    latex.report(dv, paper.check(dv))  # the report's share of the emission (issue 21)
    stages["report"] = time.perf_counter() - t0
    forms.forget()
    t0 = time.perf_counter()
    files = render_model(dv, "bench")
    stages["emit"] = time.perf_counter() - t0
    stages["total"] = stages["derive"] + stages["emit"]
    builds = [kanes.build(dv.model, dv.S) for _ in range(2)]
    stages["kanes_s"] = min(b.seconds for b in builds)
    man = json.loads(files["manifest.json"])
    stages["ops"] = {name: k["ops"] for name, k in man["kernels"].items()}
    stages["kanes_ops"] = kanes.anchor_ops(builds[0])
    return stages


def derive_cpu(model: str) -> dict[str, float]:
    """Derivation and emission of one model in a fresh interpreter (``python -m derive
    --force`` on it alone, into a scratch folder): wall and CPU seconds, so that a loaded
    machine's wall time can be told from the work itself."""
    code = ("import pickle, resource, sys, time\n"
            "from derive.derivation import derive\n"
            "from derive.emit.render import render_model\n"
            "from derive.models import load\n"
            "t0 = time.perf_counter(); c0 = time.process_time()\n"
            f"dv = pickle.loads(pickle.dumps(derive(load({model!r}))))\n"
            "render_model(dv, 'bench')\n"
            "print(time.perf_counter() - t0, time.process_time() - c0)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.split()
    return {"wall_s": float(out[0]), "cpu_s": float(out[1])}


# --------------------------------------------------------------------------------- kernels
def kernel_times(model: str, dv: Any, n_batch: int) -> dict[str, Any]:
    """Every implementation of the forward dynamics of one model: per call, per state."""
    from bench import peers
    from runtime.package import cbackend

    N = importlib.import_module(f"generated.{model}.kernels")
    pr = peers.problem(dv)
    rng = np.random.default_rng(SEED)
    nq, neta, ntau = len(pr.q), len(pr.eta), len(pr.tau)
    q = rng.uniform(-1, 1, nq)
    eta = rng.uniform(-1, 1, neta)
    tau = rng.uniform(-1, 1, ntau)
    p = np.array(N.DEFAULTS, dtype=float)
    Q = rng.uniform(-1, 1, (n_batch, nq))
    E = rng.uniform(-1, 1, (n_batch, neta))
    T = rng.uniform(-1, 1, (n_batch, ntau))
    ref = N.forward_dynamics(q, eta, tau, p)
    ref_b = N.forward_dynamics(Q[:1000], E[:1000], T[:1000], p)
    rows: dict[str, Any] = {}

    def record(name: str, build: Any) -> None:
        row: dict[str, Any] = {}
        t0 = time.perf_counter()
        try:
            impl = build()
        except peers.Unavailable as exc:
            rows[name] = {"available": False, "reason": str(exc)}
            print(f"  {model} {name}: unavailable ({exc})", flush=True)
            return
        except Exception as exc:  # noqa: BLE001 - a broken peer must not stop the bench
            rows[name] = {"available": False, "reason": f"{type(exc).__name__}: {exc}"[:300]}
            print(f"  {model} {name}: unavailable ({rows[name]['reason']})", flush=True)
            return
        row["available"] = True
        row["setup_s"] = time.perf_counter() - t0
        row["label"] = impl.name
        row["note"] = impl.note
        row.update(impl.extra)
        got = np.asarray(impl.single(q, eta, tau, p))
        row["max_rel_err"] = float(np.max(np.abs(got - ref)) / np.max(np.abs(ref)))
        row["single_us"] = per_call(impl.single, q, eta, tau, p) * 1e6
        if impl.batch is not None:
            gb = impl.batch(Q[:1000], E[:1000], T[:1000], p)
            row["max_rel_err_batch"] = float(np.max(np.abs(gb - ref_b)) / np.max(np.abs(ref_b)))
            row["batch_ns_per_state"] = best_of(lambda: impl.batch(Q, E, T, p), 3) / n_batch * 1e9
        rows[name] = row
        print(f"  {model} {name}: {row['single_us']:.3f} us/call"
              + (f", {row['batch_ns_per_state']:.1f} ns/state" if "batch_ns_per_state" in row
                 else ""), flush=True)

    record("lambdify", lambda: peers.lambdify(pr, cse=False))
    record("lambdify_cse", lambda: peers.lambdify(pr, cse=True))
    record("pydy", lambda: peers.pydy(pr, "cython"))
    record("symengine", lambda: peers.symengine(pr))
    record("symforce", lambda: peers.symforce(pr))
    record("nhgen_numpy", lambda: peers.Impl(
        "nhgen NumPy (kernels.py)", N.forward_dynamics, N.forward_dynamics))

    ok, reason = cbackend.available(model)
    if not ok:
        for k in ("nhgen_c_raw", "nhgen_c", "nhgen_c_batch_1core", "nhgen_c_batch_all"):
            rows[k] = {"available": False, "reason": reason}
        return rows
    C = cbackend.load(model)
    buf = np.concatenate([q, eta, tau, p])
    out = np.empty(nq + neta)
    pin, pout = C.ffi.from_buffer("double[]", buf), C.ffi.from_buffer("double[]", out)
    packed = getattr(C.lib, f"{model}_forward_dynamics_packed")
    packed(pin, pout)
    rows["nhgen_c_raw"] = {"available": True, "label": "nhgen C, cffi call on one packed buffer",
                           "max_rel_err": float(np.max(np.abs(out - ref)) / np.max(np.abs(ref))),
                           "single_us": per_call(packed, pin, pout) * 1e6}
    rows["nhgen_c"] = {"available": True, "label": "nhgen C, NumPy-signature wrapper",
                       "max_rel_err": float(np.max(np.abs(C.forward_dynamics(q, eta, tau, p)
                                                          - ref)) / np.max(np.abs(ref))),
                       "single_us": per_call(C.forward_dynamics, q, eta, tau, p) * 1e6}
    o = np.empty((n_batch, nq + neta))
    for key, th in (("nhgen_c_batch_1core", 1), ("nhgen_c_batch_all", os.cpu_count() or 1)):
        C.forward_dynamics_batch(Q, E, T, p, out=o, threads=th)
        err = float(np.max(np.abs(o[:1000] - ref_b)) / np.max(np.abs(ref_b)))
        rows[key] = {"available": True, "threads": th,
                     "label": f"nhgen C batched, {th} thread{'s' if th > 1 else ''}",
                     "max_rel_err_batch": err,
                     "batch_ns_per_state": best_of(
                         lambda th=th: C.forward_dynamics_batch(Q, E, T, p, out=o, threads=th),
                         7) / n_batch * 1e9}
    print(f"  {model} nhgen C: raw {rows['nhgen_c_raw']['single_us']:.3f} us, wrapper "
          f"{rows['nhgen_c']['single_us']:.3f} us, batch "
          f"{rows['nhgen_c_batch_1core']['batch_ns_per_state']:.1f} / "
          f"{rows['nhgen_c_batch_all']['batch_ns_per_state']:.1f} ns/state", flush=True)
    rows["_meta"] = {"ops": getattr(C.lib, f"{model}_forward_dynamics_meta")().ops,
                     "n_batch": n_batch, "n": nq, "m": neta}
    return rows


# ------------------------------------------------------------------------------- scenarios
def scenario_times(dvs: dict[str, Any], tmp: Path, lambdify_all: bool) -> dict[str, Any]:
    """Wall time of every scenario per backend, through runtime.sim.run_scenario."""
    from bench import lambdify_kernels
    from runtime import sim
    from runtime.config import load_scenario
    from runtime.package import kernels as kernel_loader

    original = kernel_loader.load
    lam: dict[str, Any] = {}

    def load(model: str, backend: str = "numpy") -> Any:
        if backend == "lambdify":
            if model not in lam:
                lam[model] = lambdify_kernels.module(dvs[model])
            return lam[model]
        return original(model, backend)

    res: dict[str, Any] = {}
    kernel_loader.load = load  # the experiments look it up through the module
    try:
        for path in sorted((ROOT / "scenarios").rglob("*.toml")):
            name = sim.scenario_name(path)
            doc = load_scenario(path)
            model = doc.get("plant", {}).get("model", "wmr") if isinstance(
                doc.get("plant"), dict) else doc.get("model", "?")
            backends = ["numpy", "c"]
            if doc.get("kind") == "path_following" and model in dvs and (
                    lambdify_all or name.endswith("fig5")):
                backends.append("lambdify")
            row: dict[str, Any] = {"kind": doc.get("kind"), "model": model}
            for b in backends:
                best: tuple[float, Any] | None = None
                try:
                    for _ in range(1 if b == "lambdify" else 2):  # best of 2 (shared machine)
                        t0 = time.perf_counter()
                        summ = sim.run_scenario(path, out_dir=tmp / "scen" / name / b,
                                                backend=b)
                        wall = time.perf_counter() - t0
                        if best is None or wall < best[0]:
                            best = (wall, summ)
                except Exception as exc:  # noqa: BLE001
                    row[b] = {"error": f"{type(exc).__name__}: {exc}"[:300]}
                    print(f"  {name} [{b}]: error {row[b]['error']}", flush=True)
                    continue
                assert best is not None
                wall, summ = best
                metrics = summ.get("metrics", {}) if isinstance(summ, dict) else {}
                row[b] = {"run_scenario_s": wall, "loop_s": metrics.get("wall_time"),
                          "completed": summ.get("completed") if isinstance(summ, dict) else None,
                          "steps": metrics.get("steps")}
                loop = row[b]["loop_s"]
                print(f"  {name} [{b}]: {wall:.3f} s"
                      + (f" (simulation loop {loop:.3f} s)" if loop is not None else ""),
                      flush=True)
            res[name] = row
    finally:
        kernel_loader.load = original
    return res


def compiled_loop() -> dict[str, Any]:
    """The runtime's batch path-following simulation of one member (fig5.toml, 20 s at
    1 kHz) on the C kernels: the closed loop as the sweep runs it."""
    from runtime import batch
    from runtime.config import load_scenario
    from runtime.experiments import path_following
    from runtime.package import cbackend

    if not cbackend.available("wmr")[0]:
        return {"available": False, "reason": cbackend.available("wmr")[1]}
    setup = path_following.build(load_scenario(ROOT / "scenarios" / "paper000" / "fig5.toml"),
                                 "c")
    steps = int(round(setup.integrator.duration * setup.integrator.control_rate))
    t = best_of(lambda: batch.simulate_batch([setup]), 3)
    return {"available": True, "steps": steps, "wall_s": t}


# ---------------------------------------------------------------------------------- report
LABELS = [("lambdify", "SymPy lambdify (NumPy, no CSE)"),
          ("lambdify_cse", "SymPy lambdify(cse=True)"),
          ("pydy", "PyDy generated ODE function"),
          ("symengine", "SymEngine Lambdify"),
          ("symforce", "SymForce generated code"),
          ("nhgen_numpy", "nhgen NumPy (kernels.py)"),
          ("nhgen_c_raw", "nhgen C single call (cffi, one packed buffer)"),
          ("nhgen_c", "nhgen C single call (NumPy-array wrapper)"),
          ("nhgen_c_batch_1core", "nhgen C batched, 1 core"),
          ("nhgen_c_batch_all", "nhgen C batched, all cores")]


def _cell(row: dict[str, Any] | None, key: str, fmt: str) -> str:
    if row is None:
        return "-"
    if not row.get("available", True):
        return f"unavailable ({row.get('reason', '?')})"
    v = row.get(key)
    if v is None:
        return "-"
    err = row.get("max_rel_err_batch" if "batch" in key else "max_rel_err")
    wrong = f" (WRONG: rel. err. {err:.1e})" if err is not None and err > 1e-9 else ""
    return fmt.format(v) + wrong


CORE_OPS = ("mass_matrix", "bias", "reduced_mass_matrix", "reduced_bias", "kinetic_energy",
            "forward_dynamics")


def markdown(res: dict[str, Any]) -> str:
    models = list(res["kernels"])
    env = res["environment"]
    lines = ["# nhgen benchmark", "",
             f"{env['cpu']}, {env['cores']} cores, Python {env['python']}, NumPy "
             f"{env['numpy']}; load average at start {env['load_average_at_start']} (other "
             "processes share the machine: figures are the best of several rounds).", "",
             f"## Forward dynamics [q', eta'] per call (single state, µs) and batched "
             f"(N = {res['n_batch']:,}, ns per state)", ""]
    head = "| implementation | " + " | ".join(
        f"{m} µs/call | {m} ns/state (batch)" for m in models) + " |"
    lines += [head, "|" + "---|" * (1 + 2 * len(models))]
    for key, label in LABELS:
        cells = []
        for m in models:
            row = res["kernels"][m].get(key)
            cells.append(_cell(row, "single_us", "{:.3f}") if "batch" not in key else "-")
            cells.append(_cell(row, "batch_ns_per_state", "{:.1f}"))
        notes = {m: res["kernels"][m][key].get("note", "") for m in models
                 if res["kernels"][m].get(key, {}).get("note")}
        if len(set(notes.values())) == 1:
            text = next(iter(notes.values()))
        else:
            text = "; ".join(f"{m}: {n}" for m, n in notes.items())
        lines.append(f"| {label}{' — ' + text if text else ''} | "
                     + " | ".join(cells) + " |")
    lines += ["", "Every implementation is checked against nhgen NumPy at the timed state "
              "(max relative error in bench.json).", ""]
    d = res.get("derive")
    if d:
        lines += ["## Derivation (`python -m derive`, subprocess) and C build", "",
                  "| model | derive cold [s] | derive cached [s] | C build cold [s] |",
                  "|---|---|---|---|"]
        for m, r in d.get("models", {}).items():
            lines.append(f"| {m} | {r.get('cold_s', '-')} | {r.get('cached_s', 0):.2f} | "
                         f"{r.get('c_build_cold_s', 0):.1f} |")
        lines += [f"| all (one run) | {d.get('cold_total_s', 0):.1f} | "
                  f"{d.get('cached_total_s', 0):.2f} | {d.get('c_build_cold_total_s', 0):.1f} |",
                  "", f"`make derive` equivalent: cold {d.get('make_derive_cold_s', 0):.1f} s "
                  f"(derive + C build), cached {d.get('make_derive_cached_s', 0):.2f} s.", ""]
    s = res.get("scenarios")
    if s:
        lines += ["## Scenarios (wall time of `runtime.sim.run_scenario`, figures included; "
                  "simulation loop in brackets)", "",
                  "| scenario | numpy [s] | c [s] | plain lambdify [s] |", "|---|---|---|---|"]
        for name, row in s.items():
            cells = []
            for b in ("numpy", "c", "lambdify"):
                r = row.get(b)
                if r is None:
                    cells.append("-")
                elif "error" in r:
                    cells.append(f"error ({r['error'][:80]})")
                else:
                    loop = f" ({r['loop_s']:.3f})" if r.get("loop_s") is not None else ""
                    cells.append(f"{r['run_scenario_s']:.3f}{loop}")
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
        lines.append("")
    e = res.get("engine")
    if e:
        lines += ["## Derivation in-process, per stage [s], beside KanesMethod", "",
                  "KanesMethod: sympy.physics.mechanics on the same bodies and velocity "
                  "constraints (dependent speeds), kanes_equations + mass matrix + forcing, "
                  "unsimplified (derive/emit/kanes.py). nhgen's dynamics: M, V, E, M', V', T in "
                  "canonical planar form; checks: declarations, A, S.", "",
                  "| model | checks | dynamics | KanesMethod | outputs | emission | of which "
                  "report | total |",
                  "|---|---|---|---|---|---|---|---|"]
        for m, r in e.items():
            lines.append(f"| {m} | {r['checks']:.2f} | {r['dynamics']:.2f} | "
                         f"{r['kanes_s']:.2f} | {r['outputs']:.2f} | {r['emit']:.2f} | "
                         f"{r['report']:.2f} | {r['total']:.2f} |")
        lines += ["", "Operations per kernel (sympy count_ops after CSE and factoring):", "",
                  "| model | " + " | ".join(CORE_OPS) + " | all kernels |",
                  "|---|" + "---|" * (len(CORE_OPS) + 1)]
        for m, r in e.items():
            lines.append(f"| {m} | " + " | ".join(str(r["ops"].get(k, "-")) for k in CORE_OPS)
                         + f" | {sum(r['ops'].values())} |")
        lines += ["", "Operations beside the anchor, KanesMethod + sympy.cse of its mass matrix "
                  "M_K and forcing f_K (same measure: count_ops of the CSE temporaries and "
                  "entries; nhgen's V' + G' is two kernels, summed):", "",
                  "| model | M' | Kane M_K | V' (+ G') | Kane f_K | forward_dynamics | "
                  "Kane M_K + f_K |", "|---|---|---|---|---|---|---|"]
        for m, r in e.items():
            k, o = r["kanes_ops"], r["ops"]
            lines.append(f"| {m} | {o['reduced_mass_matrix']} | {k['mass']} | "
                         f"{o['reduced_bias'] + o.get('reduced_gravity', 0)} | {k['forcing']} "
                         f"| {o['forward_dynamics']} | {k['both']} |")
        lines.append("")
    if res.get("trig_form"):
        from bench import trig_form

        lines += trig_form.markdown(res["trig_form"])
    dc = res.get("derive_cpu")
    if dc:
        lines += ["Derivation + emission of one model in a fresh interpreter (wall and CPU "
                  "seconds; on a shared machine the CPU time is the work):", "",
                  "| model | wall [s] | CPU [s] |", "|---|---|---|"]
        lines += [f"| {m} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} |" for m, r in dc.items()]
        lines.append("")
    cl = res.get("compiled_loop")
    if cl and cl.get("available"):
        lines += [f"Closed loop of one member (`runtime.batch.simulate_batch`, fig5.toml on the "
                  f"C kernels) over {cl['steps']} control periods (20 s at 1 kHz): "
                  f"{cl['wall_s'] * 1e3:.2f} ms.", ""]
    t = res.get("targets")
    if t:
        lines += ["## Targets", "", "| target | measured | met |", "|---|---|---|"]
        for row in t:
            lines.append(f"| {row['target']} | {row['measured']} | "
                         f"{'yes' if row['met'] else 'no' if row['met'] is not None else '-'} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def targets(res: dict[str, Any]) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    k = res["kernels"]

    def get(m: str, key: str, field: str) -> float | None:
        r = k.get(m, {}).get(key, {})
        return r.get(field) if r.get("available") else None

    m = "ddmm" if "ddmm" in k else next(iter(k))
    v = get(m, "nhgen_c_raw", "single_us")
    out.append({"target": f"C single call <= 0.5 us ({m} forward dynamics, packed buffer)",
                "measured": f"{v:.3f} us" if v else "-", "met": v is not None and v <= 0.5})
    v = get(m, "nhgen_c_batch_1core", "batch_ns_per_state")
    out.append({"target": f"C batched <= 150 ns/state, one core ({m})",
                "measured": f"{v:.1f} ns" if v else "-", "met": v is not None and v <= 150})
    v = get(m, "nhgen_c_batch_all", "batch_ns_per_state")
    out.append({"target": f"C batched <= 80 ns/state, all cores ({m})",
                "measured": f"{v:.1f} ns" if v else "-", "met": v is not None and v <= 80})
    out += numpy_kernels.targets(k)
    s = res.get("scenarios", {}).get("paper000/fig5")
    if s:
        c, lam = s.get("c", {}).get("loop_s"), s.get("lambdify", {}).get("loop_s")
        out.append({"target": "paper000/fig5 (20 s, 1 kHz) <= 0.1 s wall with C (loop)",
                    "measured": f"{c:.3f} s" if c else "-", "met": c is not None and c <= 0.1})
        if c and lam:
            out.append({"target": "... and >= 50x faster than plain-lambdify kernels",
                        "measured": f"{lam / c:.0f}x", "met": lam / c >= 50})
    sw = res.get("sweep")
    if sw:
        out.append({"target": "10,000-run sweep (20 s horizon at 1 kHz) < 60 s wall",
                    "measured": f"{sw['wall_time']:.1f} s for {sw['runs']} runs "
                                f"({sw['runs_per_second']:.0f} runs/s, {sw['backend']} kernels, "
                                f"{sw['workers']} worker processes)",
                    "met": sw["runs"] >= 10000 and sw["wall_time"] < 60})
    for m, r in res.get("engine", {}).items():
        k, o = r["kanes_ops"], r["ops"]
        ours = (o["reduced_mass_matrix"], o["reduced_bias"] + o.get("reduced_gravity", 0),
                o["forward_dynamics"])
        out.append({"target": f"{m}: kernel ops <= KanesMethod + cse (M', V'+G', forward "
                              "dynamics)",
                    "measured": f"{ours[0]}/{k['mass']}, {ours[1]}/{k['forcing']}, "
                                f"{ours[2]}/{k['both']}",
                    "met": ours[0] <= k["mass"] and ours[1] <= k["forcing"]
                    and ours[2] <= k["both"]})
    for m, r in res.get("derive_cpu", {}).items():
        limit = SPEED_LIMITS.get(m)
        if limit is not None:
            out.append({"target": f"{m}: derived and emitted (report included) <= {limit} s",
                        "measured": f"{r['wall_s']:.2f} s wall, {r['cpu_s']:.2f} s CPU",
                        "met": r["cpu_s"] <= limit})
    from bench import report

    out += report.targets(res.get("report", {}))
    for m, r in res.get("engine", {}).items():
        out.append({"target": f"{m}: derivation + emission <= 5 s (in-process)",
                    "measured": f"{r['total']:.2f} s", "met": r["total"] <= 5})
        out.append({"target": f"{m}: dynamics no slower than KanesMethod",
                    "measured": f"{r['dynamics']:.2f} s vs {r['kanes_s']:.2f} s",
                    "met": r["dynamics"] <= r["kanes_s"]})
    d = res.get("derive")
    if d and "make_derive_cold_s" in d:
        out.append({"target": "make derive, all models, cold <= 30 s",
                    "measured": f"{d['make_derive_cold_s']:.1f} s",
                    "met": d["make_derive_cold_s"] <= 30})
        out.append({"target": "make derive, all models, cached <= 1 s",
                    "measured": f"{d['make_derive_cached_s']:.2f} s",
                    "met": d["make_derive_cached_s"] <= 1})
    return out


def _emission_only(models: list[str] | None, chains: list[int], out: Path) -> int:
    from bench import emission
    from derive.models import NAMES

    res = emission.measure_all(list(NAMES) if models is None else models, chains)
    out.mkdir(parents=True, exist_ok=True)
    (out / "emission.json").write_text(json.dumps(res, indent=2, sort_keys=True))
    rows = emission.targets(res)
    md = "\n".join(emission.markdown(res) + ["| target | measured | met |", "|---|---|---|"]
                   + [f"| {t['target']} | {t['measured']} | {'yes' if t['met'] else 'no'} |"
                      for t in rows]) + "\n"
    (out / "emission.md").write_text(md)
    print(md)
    return 0


def _report_only(models: list[str] | None, out: Path) -> int:
    """``python -m bench --report``: issue 31's report-emission rows, nothing else."""
    from bench import report
    from derive.models import NAMES

    res = report.measure_all(list(NAMES) if models is None else models)
    out.mkdir(parents=True, exist_ok=True)
    rows = report.targets(res)
    (out / "report.json").write_text(json.dumps({"report": res, "targets": rows}, indent=2,
                                                sort_keys=True))
    lines = ["| target | measured | met |", "|---|---|---|"]
    lines += [f"| {r['target']} | {r['measured']} | {'yes' if r['met'] else 'no'} |"
              for r in rows]
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


def _closed_loop_only(out: Path) -> int:
    """``python -m bench --closed-loop``: issue 20's Speed rows with the sweep, nothing else."""
    from bench.sweep import sweep_throughput

    cl = closed_loop.measure()
    print("sweep throughput (10,000 runs, 20 s at 1 kHz, fig9 grid) ...", flush=True)
    with tempfile.TemporaryDirectory(prefix="nhgen-bench-") as tmpdir:
        sw = sweep_throughput(out_dir=Path(tmpdir) / "sweep")
    rows = closed_loop.targets(cl, sw)
    out.mkdir(parents=True, exist_ok=True)
    (out / "closed_loop.json").write_text(json.dumps({"closed_loop": cl, "sweep": sw,
                                                      "targets": rows}, indent=2, default=str))
    lines = [f"load ratio (1-min load average / cores) {cl['load_ratio']:.2f}", "",
             "| target | measured | met |", "|---|---|---|"]
    lines += [f"| {r['target']} | {r['measured']} | "
              f"{'yes' if r['met'] else 'no' if r['met'] is not None else '-'} |" for r in rows]
    (out / "closed_loop.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


def _numpy_kernels_only(models: list[str] | None, n_batch: int, out: Path) -> int:
    """``python -m bench --numpy-kernels``: issue 20 item 5's rows, nothing else."""
    from runtime.estimate import load_ratio
    from runtime.package.kernels import known_models

    models = models or list(known_models())  # mobile_ur5's lambdify(cse=True): about 10 s
    print(f"NumPy kernels vs lambdify(cse=True), {n_batch} states per batch ...", flush=True)
    k = numpy_kernels.measure(models, n_batch, best_of=best_of)
    rows = numpy_kernels.targets(k)
    out.mkdir(parents=True, exist_ok=True)
    (out / "numpy_kernels.json").write_text(json.dumps({"kernels": k, "targets": rows},
                                                       indent=2, default=str))
    lines = [f"load ratio (1-min load average / cores) {load_ratio():.2f}", "",
             "| target | measured | met |", "|---|---|---|"]
    lines += [f"| {r['target']} | {r['measured']} | {'yes' if r['met'] else 'no'} |"
              for r in rows]
    (out / "numpy_kernels.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", nargs="*", help="models (default: every generated package)")
    ap.add_argument("--n", type=int, default=100_000, help="batch size (default 100000)")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "bench")
    ap.add_argument("--quick", action="store_true",
                    help="skip the cold derivation subprocess, the scenario runs and "
                         "KanesMethod on the URDF robot")
    ap.add_argument("--closed-loop", action="store_true",
                    help="only the closed-loop rows (issue 20's Speed table) and the estimates")
    ap.add_argument("--numpy-kernels", action="store_true",
                    help="only the NumPy kernels against lambdify(cse=True) (issue 20 item 5)")
    ap.add_argument("--emission", action="store_true",
                    help="only derivation against emission per model (bench/emission.py)")
    ap.add_argument("--report", action="store_true",
                    help="only the report's emission per model (bench/report.py)")
    ap.add_argument("--chains", nargs="*", type=int, default=[],
                    help="with --emission: also URDF serial chains of these joint counts")
    ap.add_argument("--lambdify-all", action="store_true",
                    help="run every path-following scenario on lambdify kernels (not only fig5)")
    args = ap.parse_args(argv)
    os.environ.setdefault("MPLBACKEND", "Agg")
    if args.closed_loop:
        return _closed_loop_only(args.out)
    if args.numpy_kernels:
        return _numpy_kernels_only(args.models, args.n, args.out)
    if args.emission:
        return _emission_only(args.models, args.chains, args.out)
    if args.report:
        return _report_only(args.models, args.out)
    from bench import urdf
    from derive.derivation import derive
    from derive.models import NAMES, load

    # the URDF mobile manipulator has its own section (4.), derived once there
    models = args.models or [m for m in NAMES if (ROOT / "generated" / m / "kernels.py").is_file()
                             and m != urdf.MODEL]
    res: dict[str, Any] = {"environment": environment(), "n_batch": args.n, "models": models}
    from runtime.package import cbuild

    cbuild.build_all(names=models)  # what `make derive` does; skipped when up to date
    print(f"bench: models {', '.join(models)}; {res['environment']['cpu']}", flush=True)
    with tempfile.TemporaryDirectory(prefix="nhgen-bench-") as tmpdir:
        tmp = Path(tmpdir)
        if not args.quick:
            print("derivation (subprocess, cold then cached) ...", flush=True)
            res["derive"] = derivation_times(models, tmp)
            print(f"  cold {res['derive'].get('cold_total_s', 0):.1f} s, cached "
                  f"{res['derive'].get('cached_total_s', 0):.2f} s", flush=True)
        from bench import trig_form

        print("canonical trig form against the number of angles ...", flush=True)
        res["trig_form"] = trig_form.measure()
        res["derive_cpu"] = {}
        for m in models:
            res["derive_cpu"][m] = derive_cpu(m)
            print(f"{m}: derive + emit (fresh interpreter) {res['derive_cpu'][m]['wall_s']:.2f}"
                  f" s wall, {res['derive_cpu'][m]['cpu_s']:.2f} s CPU", flush=True)
        from bench import emission

        print("derivation against emission (fresh interpreter per model) ...", flush=True)
        res["emission"] = emission.measure_all(models)
        from bench import report

        print("report emission (fresh interpreter per model, stored derivation) ...",
              flush=True)
        res["report"] = report.measure_all([*models, urdf.MODEL])
        res["engine"] = {}
        for m in models:
            res["engine"][m] = engine_times(m)
            print(f"{m}: derivation {res['engine'][m]['derive']:.2f} s, emission "
                  f"{res['engine'][m]['emit']:.2f} s (report "
                  f"{res['engine'][m]['report']:.2f} s), KanesMethod "
                  f"{res['engine'][m]['kanes_s']:.2f} s", flush=True)
        dvs = {}
        res["kernels"] = {}
        for m in models:
            t0 = time.perf_counter()
            dvs[m] = derive(load(m))
            print(f"{m}: derived in-process in {time.perf_counter() - t0:.1f} s", flush=True)
            res["kernels"][m] = kernel_times(m, dvs[m], args.n)
        res["compiled_loop"] = compiled_loop()
        print(f"URDF robot {urdf.MODEL}: import, derivation, emission, C vs Pinocchio ...",
              flush=True)
        res["urdf"] = urdf.urdf_times(per_call, with_kanes=not args.quick)
        from bench import tree

        print("articulated robots by their kinematic tree (bench/tree.py) ...", flush=True)
        res["tree"] = (tree.measure(per_call) if not args.quick else
                       tree.measure(per_call, chains=(10,), robots=("tiago_no_hand",),
                                    with_c=False))
        from bench import bicycle

        print("the Whipple bicycle: derive, emit, linearize ...",
              flush=True)
        res["bicycle"] = bicycle.measure()
        if not args.quick:
            print("scenarios ...", flush=True)
            res["scenarios"] = scenario_times(dvs, tmp, args.lambdify_all)
            print("sweep throughput (10,000 runs, 20 s at 1 kHz, fig9 grid) ...", flush=True)
            from bench.sweep import sweep_throughput

            res["sweep"] = sweep_throughput(out_dir=tmp / "sweep")
            res["closed_loop"] = closed_loop.measure()
    from bench import emission

    res["targets"] = (targets(res) + urdf.targets(res["urdf"]) + tree.targets(res["tree"])
                      + emission.targets(res.get("emission", {}))
                      + bicycle.targets(res.get("bicycle", {})))
    if "closed_loop" in res:
        res["targets"] += closed_loop.targets(res["closed_loop"], res.get("sweep"))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(res, indent=2, sort_keys=True, default=str))
    md = (markdown(res) + "\n".join(urdf.markdown(res["urdf"])) + "\n"
          + "\n".join(tree.markdown(res["tree"])) + "\n"
          + "\n".join(emission.markdown(res.get("emission", {}))) + "\n"
          + "\n".join(bicycle.markdown(res.get("bicycle", {}))))
    (args.out / "bench.md").write_text(md)
    print(md)
    print(f"wrote {args.out / 'bench.md'} and {args.out / 'bench.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
