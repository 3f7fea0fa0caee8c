"""Scenario tables of task-space tracking along a straight line (kind = "task_line_control").

    [plant]        model, params = {name = value} (SI units), initial_offset = {coordinate =
                   value}: the plant's posture minus the planned one at t = 0 (at rest)
    [initial]      the planned posture at t = 0 by the model's coordinate names: a length in
                   [m] as ``<name>``, an angle in degrees as ``<name>_deg`` (or [rad] as ``<name>``)
    [task]         family (default "task"): the output family tracked; duration [s] of the
                   cubic rest-to-rest time law; end = {output = value}: where the task ends
                   (it starts at x(q0), so every output moves on one straight line in task
                   space); tip = [output, ...]: the two or three outputs that are the tip
                   point, whose path is drawn and measured against its line
    [controller]   kp [1/s^2], kv [1/s], params (the controller's model), error_bound [m]
    [redundancy]   for a redundant task (fewer outputs than speeds; runtime/controllers/
                   task_redundant.py): posture = {coordinate = value} (``<name>_deg`` in
                   degrees), the null-space posture task's target; weights = {speed = w}
                   (W's diagonal, default 1); kp [1/s^2], kv [1/s] of the posture task
    [check]        cond_max, factor_min: the singularity monitor's bounds (runtime/singularity.py)
                   for a square J; sigma_min: the smallest singular value of J below which a
                   redundant task stops
    [integrator]   as every experiment (runtime/integrate.py)

A straight line in task space is a straight line in space for the tip and a straight path of
the platform point for the base: x_d(t) = x0 + sigma(t) (x_end - x0), sigma the time law.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.config import (
    TASK_CONTROLLER,
    Field,
    ScenarioError,
    check_body,
    check_params,
    check_table,
)
from runtime.controllers.task_redundant import RedundantTask
from runtime.crack_sealing.curves import TimeLaw
from runtime.crack_sealing.planner import TaskOutput
from runtime.integrate import INTEGRATOR_SCHEMA, IntegratorConfig, parse_integrator
from runtime.package import kernels as kernel_packages
from runtime.package import layout
from runtime.singularity import SingularityMonitor

PLANT = {
    "model": Field(str, doc="generated model"),
    "params": Field(dict, required=False, default={}, doc="model parameter overrides"),
    "initial_offset": Field(dict, required=False, default={},
                            doc="plant posture minus the planned one, by coordinate"),
}
TASK = {
    "family": Field(str, required=False, default="task", doc="output family tracked"),
    "duration": Field(float, bound="positive", doc="time of the straight-line motion [s]"),
    "end": Field(dict, doc="the task's end, {output = value}"),
    "tip": Field(list, item=Field(str), doc="the outputs that are the tip point"),
}
CHECK = {
    "cond_max": Field(float, required=False, default=1e4, bound="positive",
                      doc="stop when cond J exceeds this"),
    "factor_min": Field(float, required=False, default=1e-3, bound="positive",
                        doc="stop when a normalised state factor of det J falls below this"),
    "sigma_min": Field(float, required=False, default=1e-3, bound="positive",
                       doc="a redundant task stops when sigma_min(J) falls below this"),
}
REDUNDANCY = {
    "posture": Field(dict, doc="the null-space posture target, {coordinate = value}"),
    "weights": Field(dict, required=False, default={}, doc="W's diagonal, {speed = w}"),
    "kp": Field(float, bound="positive", doc="posture task Kp_n [1/s^2]"),
    "kv": Field(float, bound="positive", doc="posture task Kv_n [1/s]"),
}
SCHEMA = {
    "kind": Field(str, choices=("task_line_control",)),
    "title": Field(str, required=False, default=""),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema=PLANT),
    "initial": Field(dict),
    "task": Field(dict, schema=TASK),
    "controller": Field(dict, schema=TASK_CONTROLLER),
    "redundancy": Field(dict, required=False, default=None, schema=REDUNDANCY),
    "check": Field(dict, required=False, default={}, schema=CHECK),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
}


@dataclass(frozen=True)
class TaskLine:
    """x_d(t) = x0 + sigma(t) (x1 - x0) on a rest-to-rest time law."""

    x0: np.ndarray
    x1: np.ndarray
    law: TimeLaw

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x_d, x_d', x_d'' at time t."""
        s, sd, sdd = self.law(t)
        d = self.x1 - self.x0
        return self.x0 + s * d, sd * d, sdd * d


@dataclass
class Setup:
    """Everything a run needs, validated."""

    model: str
    kernels: Any
    p: np.ndarray
    p_ctl: np.ndarray
    params: dict[str, float]
    family: str
    output: TaskOutput
    q0: np.ndarray  # the plant's initial posture
    task: TaskLine
    tip: list[int]  # indices of the tip outputs in the family's outputs
    controller: dict[str, Any]
    monitor: SingularityMonitor
    integrator: IntegratorConfig
    resolver: Any = None  # a RedundantTask for a redundant family, None for a square J
    sigma_min: float = 1e-3


def posture(K: Any, table: Any, where: str, default: float | None = None) -> np.ndarray:
    """q from a table keyed by the model's coordinate names (``<name>_deg`` for an angle in
    degrees); a coordinate not set is ``default`` or an error naming it."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{where}: must be a table of the model's coordinates")
    coords = {c["name"]: c.get("unit", "") for c in K.MANIFEST["coordinates"]}
    allowed = [*coords, *(f"{n}_deg" for n, u in coords.items() if u == "rad")]
    values: dict[str, float] = {}
    for key, value in table.items():
        if key not in allowed:
            raise ScenarioError(f"{where}.{key}: not a coordinate of plant.model = "
                                f"{K.MODEL!r} (allowed: {', '.join(allowed)})")
        v = check_table({key: value}, {key: Field(float)}, where)[key]
        name = key.removesuffix("_deg") if key not in coords else key
        if name in values:
            raise ScenarioError(f"{where}.{key}: {name} is set twice")
        values[name] = np.radians(v) if key != name else v
    missing = [n for n in coords if n not in values]
    if missing and default is None:
        raise ScenarioError(f"{where}: plant.model = {K.MODEL!r} has the coordinates "
                            f"{', '.join(missing)}, which this table does not set")
    return np.array([values.get(n, default) for n in coords], float)


def build(scenario: dict[str, Any], backend: str) -> Setup:
    """Validate the scenario against its model's manifest and set the run up."""
    sc = check_table(scenario, SCHEMA)
    plant, task_t, ctl = sc["plant"], sc["task"], sc["controller"]
    if plant["model"] not in kernel_packages.known_models():
        raise ScenarioError(f"plant.model = {plant['model']!r}: no generated model of that "
                            f"name (known: {', '.join(kernel_packages.known_models())})")
    k = kernel_packages.load(plant["model"], backend)
    man = kernel_packages.manifest(plant["model"])
    p = check_params(plant["params"], k, "plant.params", man)
    p_ctl = p.copy() if ctl["params"] is None else check_params(ctl["params"], k,
                                                                 "controller.params", man)
    fam = layout.family(k, task_t["family"])
    resolver = task_resolver(k, fam, p_ctl, sc["redundancy"])
    end = check_table(task_t["end"], {n: Field(float, doc=f"final {n}") for n in fam.outputs},
                      "task.end")
    unknown = [n for n in task_t["tip"] if n not in fam.outputs]
    if unknown:
        raise ScenarioError(f"task.tip: {', '.join(map(repr, unknown))} not among the "
                            f"{fam.name} family's outputs {list(fam.outputs)}")
    if len(task_t["tip"]) not in (2, 3) or len(set(task_t["tip"])) != len(task_t["tip"]):
        raise ScenarioError(f"task.tip = {task_t['tip']}: name two or three different outputs "
                            "(the tip's x, y and, in space, z)")
    output = TaskOutput(k, fam.name, expected=None)
    q_plan = posture(k, sc["initial"], "initial")
    dq = posture(k, plant["initial_offset"], "plant.initial_offset", default=0.0)
    check_body(k, p, "plant.params", plant["params"], q_plan + dq, man)
    if ctl["params"] is not None:
        check_body(k, p_ctl, "controller.params", ctl["params"], q_plan, man)
    x0 = output(q_plan, np.zeros(len(layout.state(k).eta_names)), p)[0]
    x1 = np.array([end[n] for n in fam.outputs])
    check = sc["check"]
    return Setup(plant["model"], k, p, p_ctl, dict(zip(k.PARAMS, p.tolist(), strict=True)),
                 fam.name, output, q_plan + dq, TaskLine(x0, x1, TimeLaw(task_t["duration"])),
                 [fam.outputs.index(n) for n in task_t["tip"]], ctl,
                 SingularityMonitor(cond_max=check["cond_max"], factor_min=check["factor_min"]),
                 parse_integrator(scenario["integrator"]), resolver, check["sigma_min"])


def task_resolver(K: Any, fam: layout.Family, p_ctl: np.ndarray,
                  table: dict[str, Any] | None, where: str = "task.family") -> Any:
    """None for a square family (the det-J law), a RedundantTask from the ``[redundancy]``
    table for one with fewer outputs than speeds; a ScenarioError naming what is missing."""
    needed = ("decoupling", "drift", "output")
    for kernel in needed:
        if not hasattr(K, f"{fam.name}_{kernel}"):
            raise ScenarioError(f"{where} = {fam.name!r}: the model has no "
                                f"{fam.name}_{kernel} kernel (a family with speeds= is a "
                                "velocity map; track one that maps all the speeds)")
    eta = layout.state(K).eta_names
    k, m = len(fam.outputs), len(eta)
    if k > m:
        raise ScenarioError(f"{where} = {fam.name!r}: {k} outputs for {m} speeds; a task "
                            "needs at most as many outputs as speeds")
    if k == m:
        if not hasattr(K, f"{fam.name}_det_decoupling"):
            raise ScenarioError(f"{where} = {fam.name!r}: the model has no "
                                f"{fam.name}_det_decoupling kernel (re-derive it)")
        if table is not None:
            raise ScenarioError(f"redundancy: the {fam.name} family is square ({k} outputs for "
                                f"{m} speeds): there is no redundancy to resolve; drop the "
                                "table")
        return None
    if table is None:
        raise ScenarioError(f"{where} = {fam.name!r} is redundant ({k} outputs for {m} "
                            "speeds): give a [redundancy] table with posture = {coordinate "
                            "= value}, kp and kv (runtime/controllers/task_redundant.py)")
    q_names = layout.state(K).q_names
    target = posture(K, table["posture"], "redundancy.posture", default=np.nan)
    rows = {i: float(v) for i, v in enumerate(target) if not np.isnan(v)}
    if not rows:
        raise ScenarioError("redundancy.posture: set at least one coordinate (allowed: "
                            f"{', '.join(q_names)})")
    weights = check_table(table["weights"], {n: Field(float, required=False, default=1.0,
                                                      bound="positive") for n in eta},
                          "redundancy.weights")
    return RedundantTask(K, p_ctl, fam.name, np.array([weights[n] for n in eta]), rows,
                         table["kp"], table["kv"])
