"""The Whipple bicycle as a kinematic tree (tests/fixtures/constrained_models/bicycle_tree.py;
issue 28's first acceptance item): derive + emit + linearize, CPU seconds, in a fresh
interpreter (cold: no stored derivation, empty memos).

* derivation, derive.derivation.derive: stages checks (declarations, A, S: the named solve
  S_d = -A_d^-1 A_i of derive/mechanics/constraints.py ``named_null_space``, A S = 0 by
  evaluation), dynamics (CRBA and RNEA over the tree, intermediates named), outputs;
* the stored form (a pickle round trip, what ``python -m derive`` keeps in .cache/derive/);
* emission, derive.emit.render.render_model: stages kernels (forms, CSE, factoring), report,
  files; nothing written (the files are returned as a dict); the forward_dynamics kernel's
  operation count from the rendered manifest.json;
* linearization, derive.linearize.linearize on that derivation about upright straight-ahead
  rolling (q0 = 0, eta0 = (0, 0, v / r_R)) at five forward speeds, with the largest real
  part of the lean-steer eigenvalues at each (an unstable weave below about 4.29 m/s,
  self-stable from there up to the capsize speed, about 6.02 m/s).

Every figure is CPU seconds (a loaded machine inflates wall time), the stages' by
derive.progress.Progress's stage boundaries; their wall seconds are kept in the result
(``*_stages_wall_s``). Target (issue 28): derive + emit + linearize <= 60 s (goal 15 s).

``make bench`` (``python -m bench``, its section 5) calls :func:`measure`, :func:`markdown`
and :func:`targets`; alone:

    python -m bench.bicycle            (the table; ``--json`` prints the measurement)
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "constrained_models"
MODEL = "bicycle_tree"
SPEEDS = (0.0, 2.0, 4.0, 5.0, 7.5)  # m/s, the linearization test's
R_R = 0.3  # rear wheel radius (the fixture's default) [m]
LIMIT = 60.0  # issue 28: derive + emit + linearize <= 60 s
GOAL = 15.0


def _cpu_progress(name: str) -> Any:
    """A derive.progress.Progress that also keeps each stage's CPU seconds (``cpu``)."""
    from derive.progress import Progress

    class CPUProgress(Progress):
        def __init__(self) -> None:
            super().__init__(name, out=lambda _: None)
            self.cpu: dict[str, float] = {}
            self._started: tuple[str, float] | None = None

        def begin(self, stage: str, note: str = "") -> None:
            super().begin(stage, note)  # ends the stage before (done)
            self._started = (stage, time.process_time())

        def done(self) -> None:
            super().done()
            started, self._started = self._started, None
            if started is not None:
                self.cpu[started[0]] = (self.cpu.get(started[0], 0.0) + time.process_time()
                                        - started[1])

    return CPUProgress()


def measure_here() -> dict[str, Any]:
    """The measurement in this interpreter (cold only in a fresh one: :func:`measure`)."""
    import pickle

    from derive.derivation import derive
    from derive.emit.render import inputs_hash, render_model
    from derive.linearize import linearize
    from derive.models import load, source

    c0 = time.process_time()
    model = load(MODEL, FIXTURES)
    c1 = time.process_time()
    dprog = _cpu_progress(MODEL)
    dv = derive(model, progress=dprog)
    c2 = time.process_time()
    dv = pickle.loads(pickle.dumps(dv))
    c3 = time.process_time()
    eprog = _cpu_progress(MODEL)
    files = render_model(dv, inputs_hash(MODEL, FIXTURES),
                         origin=source(MODEL, FIXTURES).resolve(), progress=eprog)
    c4 = time.process_time()
    growth = {}
    for v in SPEEDS:
        lin = linearize(dv, np.zeros(len(model.q)), [0.0, 0.0, v / R_R], keep=("phi", "delta"))
        growth[v] = float(np.linalg.eigvals(lin.A[:4, :4]).real.max())
    c5 = time.process_time()
    man = json.loads(files["manifest.json"])
    return {"load_s": c1 - c0, "derive_s": c2 - c1, "store_s": c3 - c2, "emit_s": c4 - c3,
            "linearize_s": c5 - c4, "total_s": c5 - c0,
            "derive_stages_s": dprog.cpu, "emit_stages_s": eprog.cpu,
            "derive_stages_wall_s": dprog.record, "emit_stages_wall_s": eprog.record,
            "states": list(lin.states), "growth": growth,
            "definitions": len(dv.definitions),
            "fd_ops": man["kernels"]["forward_dynamics"]["ops"],
            "kernels_py_bytes": len(files["kernels.py"])}


def measure() -> dict[str, Any]:
    """:func:`measure_here` in a fresh interpreter; {"error": last line} if it fails."""
    env = dict(os.environ, PYTHONHASHSEED="0", PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "bench.bicycle", "--json"], cwd=ROOT, env=env,
                       capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["?"])[-1][:300]}
    res = json.loads(r.stdout.strip().splitlines()[-1])
    res["growth"] = {float(v): g for v, g in res["growth"].items()}
    return res


def _stages(record: dict[str, float]) -> str:
    return ", ".join(f"{k} {v:.1f} s" for k, v in record.items())


def markdown(res: dict[str, Any]) -> list[str]:
    if not res:
        return []
    if "error" in res:
        return ["## The Whipple bicycle as a kinematic tree (issue 28)", "",
                f"Failed: {res['error']}", ""]
    out = ["## The Whipple bicycle as a kinematic tree (issue 28)", "",
           f"{MODEL}, fresh interpreter, CPU seconds: import {res['load_s']:.1f} s, derivation "
           f"{res['derive_s']:.1f} s ({_stages(res['derive_stages_s'])}), stored form "
           f"{res['store_s']:.1f} s, emission {res['emit_s']:.1f} s "
           f"({_stages(res['emit_stages_s'])}), linearization at {len(res['growth'])} "
           f"speeds {res['linearize_s']:.1f} s; total {res['total_s']:.1f} s. "
           f"{res['definitions']} named definitions; forward_dynamics {res['fd_ops']} "
           f"operations. Largest real part of the lean-steer eigenvalues (negative: "
           "self-stable):", "", "| v [m/s] | max Re(lambda) [1/s] |", "|---|---|"]
    out += [f"| {v:g} | {g:.4f} |" for v, g in res["growth"].items()]
    return [*out, ""]


def targets(res: dict[str, Any]) -> list[dict[str, Any]]:
    if not res:
        return []
    row = f"bicycle: derive + emit + linearize <= {LIMIT:.0f} s (goal {GOAL:.0f} s; issue 28)"
    if "error" in res:
        return [{"target": row, "measured": f"failed: {res['error']}", "met": False}]
    return [{"target": row,
             "measured": f"{res['total_s']:.1f} s CPU (derive {res['derive_s']:.1f}, emit "
                         f"{res['emit_s']:.1f}, linearize {res['linearize_s']:.1f}; goal "
                         f"{'met' if res['total_s'] <= GOAL else 'not met'})",
             "met": res["total_s"] <= LIMIT}]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if "--json" in argv:
        print(json.dumps(measure_here()))
        return 0
    res = measure()
    lines = [*markdown(res), "| target | measured | met |", "|---|---|---|"]
    lines += [f"| {t['target']} | {t['measured']} | {'yes' if t['met'] else 'no'} |"
              for t in targets(res)]
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
