"""The Whipple bicycle (tests/fixtures/constrained_models/bicycle.py; issue 28's first
acceptance item): what the engine does with it today, timed in this interpreter (CPU s).

* the constraint stage (derive/mechanics/constraints.py): both wheels' rolling rows and the
  front contact's height, the dependent speeds partitioned as KanesMethod does;
* the numerical assembly (derive/linearize.py ``_Assembly``: A_d solved at each state,
  Kane's equations evaluated numerically) and the linearization about upright
  straight-ahead rolling at five forward speeds by complex steps, with the largest real part
  of the lean-steer eigenvalues at each speed (weave below about 4.29 m/s, self-stable up to
  the capsize speed, about 6.02 m/s; tests/engine/test_bicycle_linear.py checks them against
  the published benchmark to 1e-9).

The target's derive + emit is not measured: the engine's symbolic null space and reduced
dynamics of this model do not finish, so there are no kernels to emit (the row says so).

    python -c "from bench import bicycle; print(bicycle.measure())"
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "constrained_models"
SPEEDS = (0.0, 2.0, 4.0, 5.0, 7.5)  # m/s, the linearization test's
R_R = 0.3  # rear wheel radius (the fixture's default) [m]
LIMIT = 60.0  # issue 28: derive + emit + linearize <= 60 s


def measure() -> dict[str, Any]:
    from derive.linearize import _Assembly, linearize_numeric
    from derive.mechanics import constraints
    from derive.mechanics.planar import trig_form
    from derive.mechanics.trigform import choose
    from derive.models import load

    t0 = time.process_time()
    model = load("bicycle", FIXTURES)
    with trig_form(choose(model)):
        rows = constraints.all_constraints(model)
        t1 = time.process_time()
        assembly = _Assembly(model, rows)
    t2 = time.process_time()
    growth = {}
    for v in SPEEDS:
        lin = linearize_numeric(model, np.zeros(len(model.q)), [0.0, 0.0, v / R_R],
                                keep=("phi", "delta"), assembly=assembly)
        growth[v] = float(np.linalg.eigvals(lin.A[:4, :4]).real.max())
    t3 = time.process_time()
    return {"load_constraints_s": t1 - t0, "assembly_s": t2 - t1, "linearize_s": t3 - t2,
            "total_s": t3 - t0, "growth": growth}


def markdown(res: dict[str, Any]) -> list[str]:
    if not res:
        return []
    out = ["## The Whipple bicycle (issue 28)", "",
           f"Model and constraint stage {res['load_constraints_s']:.1f} s, numerical assembly "
           f"{res['assembly_s']:.1f} s, linearization at {len(res['growth'])} speeds "
           f"{res['linearize_s']:.1f} s (CPU). Largest real part of the lean-steer "
           "eigenvalues (negative: self-stable):", "", "| v [m/s] | max Re(lambda) [1/s] |",
           "|---|---|"]
    out += [f"| {v:g} | {g:.4f} |" for v, g in res["growth"].items()]
    return [*out, ""]


def targets(res: dict[str, Any]) -> list[dict[str, Any]]:
    if not res:
        return []
    return [{"target": f"bicycle: derive + emit + linearize <= {LIMIT:.0f} s (issue 28)",
             "measured": "derive + emit: no kernels (the symbolic S and reduced dynamics do "
                         f"not finish); constraints + numerical linearization "
                         f"{res['total_s']:.1f} s CPU",
             "met": False}]
