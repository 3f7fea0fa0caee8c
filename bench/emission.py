"""Derivation against emission, per model (issue 28 item 5): each model in a fresh interpreter
(cold: no stored derivation, an empty canonical-form memo), the derivation's stages, the
emission's (kernels: forms, CSE and factoring; report; files), loading the stored derivation
again (``stored()``), and the C build of the emitted package; CPU seconds beside wall
seconds, so that a loaded machine's wall time can be told from the work. Targets: emission
<= 2x derivation, the C build <= 2x derivation, ``stored()`` <= 2 s.

    python -m bench --emission [--models wmr ur5] [--chains 4 8]

``--chains N ...`` adds URDF serial chains of N joints (bench/chains.py), the scaling case.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent

_CODE = """
import json, pickle, sys, tempfile, time
from pathlib import Path
from derive.derivation import derive, dumps
from derive.emit.render import render_model
from derive.models import load
from derive.progress import Progress
name, folder = sys.argv[1], (Path(sys.argv[2]) if sys.argv[2] != "-" else None)
res = {}
def clocks():
    return time.perf_counter(), time.process_time()
w, c = clocks()
model = load(name, folder)
dprog = Progress(name, out=lambda _: None)
dv = derive(model, progress=dprog)
dv = pickle.loads(pickle.dumps(dv))
w1, c1 = clocks()
res["derive_s"], res["derive_cpu_s"] = w1 - w, c1 - c
res["derive_stages_s"] = dprog.record
eprog = Progress(name, out=lambda _: None)
files = render_model(dv, "bench", progress=eprog)
w2, c2 = clocks()
res["emit_s"], res["emit_cpu_s"] = w2 - w1, c2 - c1
res["emit_stages_s"] = eprog.record
res["ops"] = {k: v["ops"] for k, v in json.loads(files["manifest.json"])["kernels"].items()}
res["kernels_py_bytes"] = len(files["kernels.py"])
res["n"] = len(model.coordinates)
with tempfile.TemporaryDirectory() as tmp:
    entry = Path(tmp) / "entry.pickle"
    entry.write_bytes(dumps({"derivation": dv}))
    w3, c3 = clocks()
    pickle.loads(entry.read_bytes())
    w4, c4 = clocks()
    res["stored_load_s"], res["stored_load_cpu_s"] = w4 - w3, c4 - c3
    pkg = Path(tmp) / name
    pkg.mkdir()
    for fname, text in files.items():
        (pkg / fname).write_text(text)
    from runtime.package import cbuild
    w5 = time.perf_counter()
    path, what = cbuild.build(pkg, force=True)
    res["c_build_s"], res["c_build"] = time.perf_counter() - w5, what
print(json.dumps(res))
"""


def measure(model: str, folder: Path | None = None) -> dict[str, Any]:
    """One model's derivation, emission, store load and C build in a fresh interpreter."""
    env = dict(os.environ, PYTHONHASHSEED="0", PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-c", _CODE, model, str(folder) if folder else "-"],
                       cwd=ROOT, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["?"])[-1][:300]}
    out = json.loads(r.stdout.strip().splitlines()[-1])
    out["emit_over_derive"] = out["emit_cpu_s"] / max(out["derive_cpu_s"], 1e-9)
    return out


def measure_all(models: list[str], chains: list[int] = (), log=print) -> dict[str, Any]:
    from bench.chains import write_chain

    res: dict[str, Any] = {}
    with tempfile.TemporaryDirectory(prefix="nhgen-bench-chains-") as tmp:
        todo = [(m, None) for m in models]
        for n in chains:
            todo.append((write_chain(n, Path(tmp)).stem, Path(tmp)))
        for m, folder in todo:
            res[m] = measure(m, folder)
            r = res[m]
            if "error" in r:
                log(f"{m}: {r['error']}")
                continue
            log(f"{m}: derive {r['derive_cpu_s']:.1f} s CPU, emit {r['emit_cpu_s']:.1f} s CPU "
                f"({r['emit_over_derive']:.1f}x; kernels {r['emit_stages_s']['kernels']:.1f}, "
                f"report {r['emit_stages_s']['report']:.1f}, files "
                f"{r['emit_stages_s']['files']:.1f} s wall), C build {r['c_build_s']:.1f} s, "
                f"stored() {r['stored_load_s']:.2f} s ({r['stored_load_cpu_s']:.2f} s CPU)")
    return res


def markdown(res: dict[str, Any]) -> list[str]:
    lines = ["## Derivation against emission (fresh interpreter per model, cold)", "",
             "| model | n | derive s (CPU) | emit s (CPU) | emit / derive | kernels / report / "
             "files s | C build s | stored() s | forward dynamics ops |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m, r in res.items():
        if "error" in r:
            lines.append(f"| {m} | error: {r['error']} |||||||")
            continue
        st = r["emit_stages_s"]
        lines.append(f"| {m} | {r['n']} | {r['derive_cpu_s']:.1f} | {r['emit_cpu_s']:.1f} | "
                     f"{r['emit_over_derive']:.1f}x | {st['kernels']:.1f} / {st['report']:.1f} "
                     f"/ {st['files']:.1f} | {r['c_build_s']:.1f} | {r['stored_load_s']:.2f} | "
                     f"{r['ops'].get('forward_dynamics', '-')} |")
    return lines + [""]


def targets(res: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    for m, r in res.items():
        if "error" in r:
            continue
        out.append({"target": f"{m}: emission (kernels + report) <= 2x derivation (CPU)",
                    "measured": f"{r['emit_cpu_s']:.1f} s vs {r['derive_cpu_s']:.1f} s",
                    "met": r["emit_cpu_s"] <= 2 * r["derive_cpu_s"]})
        out.append({"target": f"{m}: C build <= 2x derivation",
                    "measured": f"{r['c_build_s']:.1f} s vs {r['derive_s']:.1f} s",
                    "met": r["c_build_s"] <= 2 * r["derive_s"]})
        out.append({"target": f"{m}: stored() loads in <= 2 s (SymPy imported)",
                    "measured": f"{r['stored_load_s']:.2f} s wall, "
                                f"{r.get('stored_load_cpu_s', 0):.2f} s CPU",
                    "met": r["stored_load_s"] <= 2})
    return out
