"""Scenario tables of paper 001's crack-sealing task on any robot with a task family
(kind = "crack_sealing_task"; issue 29, item 4).

    [plant]          model, params = {name = value}, initial_offset = {coordinate = value}
                     (the plant's posture minus the planned one at t = 0, at rest)
    [initial]        the posture at t = 0 by the model's coordinate names (``<name>_deg``)
    [task]           family (default "task"); duration [s] of the cubic time law;
                     base = [x, y] and tip = [x, y]: the family's outputs that are the base
                     point (on the platform path) and the tool's ground position (on the
                     crack); end_base, end_tip = [x, y] [m]; hold = {output = value}: every
                     other output of the family (the tool's height, an axis), moved on the
                     same time law from its value at t = 0 to this one
    [platform_path]  kind = "polynomial", quadratic [1/m] (paper 001 section 6.1)
    [crack]          kind = "wavy" (amplitude [m], waves) or "points" (as crack_sealing_plan)
    [controller]     kp, kv, params, error_bound (computed torque, runtime/task_tracking/)
    [redundancy]     for a redundant family: posture, weights, kp, kv (task_tracking/scenario.py)
    [check]          sigma_min (redundant J), cond_max and factor_min (square J)
    [plot]           snapshots (postures in posture.png), frames (posture.gif)
    [integrator]     as every experiment

The desired task is paper 001's: the base point B_d(t) on the platform path and the tool's
ground point T_d(t) on the crack, both on one time law sigma(t), x_d = [.., B_d, .., T_d,
.., h_d] in the family's output order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.config import TASK_CONTROLLER, Field, ScenarioError, check_params, check_table
from runtime.crack_sealing.curves import Curve, QuadraticPath, TimeLaw
from runtime.crack_sealing.planner import TaskOutput
from runtime.crack_sealing.scenario import CRACK, PLOT, _crack
from runtime.integrate import INTEGRATOR_SCHEMA, IntegratorConfig, parse_integrator
from runtime.package import kernels as kernel_packages
from runtime.package import layout
from runtime.singularity import SingularityMonitor
from runtime.task_tracking.scenario import CHECK, PLANT, REDUNDANCY, posture, task_resolver

POINT = Field(list, length=2, item=Field(str))
TASK = {
    "family": Field(str, required=False, default="task", doc="output family tracked"),
    "duration": Field(float, bound="positive", doc="time of the planned motion [s]"),
    "base": Field(list, length=2, item=Field(str), doc="the base point's outputs [x, y]"),
    "tip": Field(list, length=2, item=Field(str), doc="the tool's ground outputs [x, y]"),
    "end_base": Field(list, length=2, item=Field(float), doc="final base point [m]"),
    "end_tip": Field(list, length=2, item=Field(float), doc="final tool point [m]"),
    "hold": Field(dict, required=False, default={},
                  doc="final values of the family's other outputs"),
}
PLATFORM_PATH = {
    "kind": Field(str, choices=("polynomial",)),
    "quadratic": Field(float, required=False, default=0.0,
                       doc="c2 of y = c0 + c1 x + c2 x^2 of the base point [1/m]"),
}
SCHEMA = {
    "kind": Field(str, choices=("crack_sealing_task",)),
    "title": Field(str, required=False, default=""),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema=PLANT),
    "initial": Field(dict),
    "task": Field(dict, schema=TASK),
    "platform_path": Field(dict, schema=PLATFORM_PATH),
    "crack": Field(dict, schema=CRACK),
    "controller": Field(dict, schema=TASK_CONTROLLER),
    "redundancy": Field(dict, required=False, default=None, schema=REDUNDANCY),
    "check": Field(dict, required=False, default={}, schema=CHECK),
    "plot": Field(dict, required=False, default={}, schema=PLOT),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
}


@dataclass(frozen=True)
class CrackTask:
    """x_d(t) of the family: the base outputs on ``platform``, the tool's on ``crack``, the
    others from ``x0`` to ``x1`` on the time law (straight), indices in the family's order."""

    platform: Curve
    crack: Curve
    law: TimeLaw
    base: tuple[int, int]
    tip: tuple[int, int]
    x0: np.ndarray
    x1: np.ndarray

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x_d, x_d', x_d'' at time t."""
        s, sd, sdd = self.law(t)
        d = self.x1 - self.x0
        out = [self.x0 + s * d, sd * d, sdd * d]
        for idx, curve in ((self.base, self.platform), (self.tip, self.crack)):
            for o, v in zip(out, curve.at(self.law, t), strict=True):
                o[list(idx)] = v
        return out[0], out[1], out[2]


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
    task: CrackTask
    controller: dict[str, Any]
    resolver: Any
    monitor: SingularityMonitor
    sigma_min: float
    plot: dict[str, Any]
    integrator: IntegratorConfig


def build(scenario: dict[str, Any], backend: str) -> Setup:
    """Validate the scenario against its model's manifest and set the run up."""
    sc = check_table(scenario, SCHEMA)
    plant, task_t, ctl = sc["plant"], sc["task"], sc["controller"]
    k = kernel_packages.load(plant["model"], backend)
    man = kernel_packages.manifest(plant["model"])
    p = check_params(plant["params"], k, "plant.params", man)
    p_ctl = p.copy() if ctl["params"] is None else check_params(ctl["params"], k,
                                                                 "controller.params", man)
    fam = layout.family(k, task_t["family"])
    resolver = task_resolver(k, fam, p_ctl, sc["redundancy"], "task.family")
    named: dict[str, int] = {}
    for key in ("base", "tip"):
        for n in task_t[key]:
            if n not in fam.outputs:
                raise ScenarioError(f"task.{key}: {n!r} is not an output of the {fam.name} "
                                    f"family (its outputs: {', '.join(fam.outputs)})")
            if n in named:
                raise ScenarioError(f"task.{key}: {n!r} is named twice")
            named[n] = fam.outputs.index(n)
    others = [n for n in fam.outputs if n not in named]
    hold = check_table(task_t["hold"], {n: Field(float, doc=f"final {n}") for n in others},
                       "task.hold")
    output = TaskOutput(k, fam.name, expected=None)
    q_plan = posture(k, sc["initial"], "initial")
    dq = posture(k, plant["initial_offset"], "plant.initial_offset", default=0.0)
    x0 = output(q_plan, np.zeros(len(layout.state(k).eta_names)), p)[0]
    x1 = x0.copy()
    for n, v in hold.items():
        x1[fam.outputs.index(n)] = v
    base = tuple(fam.outputs.index(n) for n in task_t["base"])
    tip = tuple(fam.outputs.index(n) for n in task_t["tip"])
    B0, T0 = tuple(float(x0[i]) for i in base), tuple(float(x0[i]) for i in tip)
    endB, endT = tuple(task_t["end_base"]), tuple(task_t["end_tip"])
    if abs(endB[0] - B0[0]) < 1e-9:
        raise ScenarioError(f"task.end_base = {list(endB)}: a path y = f(x) needs a final x "
                            f"different from the initial {B0[0]:.4f}")
    platform = QuadraticPath(B0, endB, sc["platform_path"]["quadratic"])
    crack = _crack(scenario["crack"], T0, endT)  # validated there (as crack_sealing_plan)
    law = TimeLaw(task_t["duration"])
    check = sc["check"]
    return Setup(plant["model"], k, p, p_ctl, dict(zip(k.PARAMS, p.tolist(), strict=True)),
                 fam.name, output, q_plan + dq,
                 CrackTask(platform, crack, law, base, tip, x0, x1), ctl, resolver,
                 SingularityMonitor(cond_max=check["cond_max"], factor_min=check["factor_min"]),
                 check["sigma_min"], sc["plot"], parse_integrator(scenario["integrator"]))
