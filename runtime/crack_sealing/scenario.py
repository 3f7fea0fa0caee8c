"""Scenario tables shared by the crack-sealing experiments (plan and control).

    [plant]          model = "ddmm" | "clmm", params = {name = value, ...} (SI units)
    [initial]        x_F, y_F [m], phi_deg, th1_deg, th2_deg: the posture at t = 0
    [task]           duration [s] (the time law), end_F, end_E = [x, y] [m]
    [platform_path]  kind = "polynomial" (cubic time law for x_F, y_F = c0 + c1 x + quadratic x^2)
                     or "free" (smooth Bezier path leaving along the platform axis)
    [crack]          kind = "wavy" (chord plus waves half-sines of amplitude [m]) or
                     "points" (spline through points, first = E at t = 0, last = end_E)
    [check]          reach_margin [m], singular_tol, steering_limit_deg (CLMM), clik_gain [1/s]
"""

from __future__ import annotations

from collections.abc import Callable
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
from runtime.crack_sealing.curves import (
    Curve,
    QuadraticPath,
    SplineCrack,
    TimeLaw,
    WavyCrack,
    free_path,
)
from runtime.crack_sealing.planner import E, F, Task, TaskOutput, check_reach, reach_limits
from runtime.integrate import INTEGRATOR_SCHEMA
from runtime.package import kernels as kernel_packages
from runtime.package import layout

MODELS = ("ddmm", "clmm")

POINT = Field(list, length=2, item=Field(float))

PLANT = {
    "model": Field(str, choices=MODELS, doc="generated model"),
    "params": Field(dict, required=False, default={}, doc="model parameter overrides"),
}
INITIAL = {
    "x_F": Field(float, doc="mount point F, x [m]"),
    "y_F": Field(float, doc="mount point F, y [m]"),
    "phi_deg": Field(float, doc="platform heading [deg]"),
    "th1_deg": Field(float, doc="joint 1 [deg]"),
    "th2_deg": Field(float, doc="joint 2 [deg]"),
}
TASK = {
    "duration": Field(float, bound="positive", doc="time of the planned motion [s]"),
    "end_F": Field(list, length=2, item=Field(float), doc="final F [m]"),
    "end_E": Field(list, length=2, item=Field(float), doc="final E [m]"),
}
PLATFORM_PATH = {
    "kind": Field(str, choices=("polynomial", "free")),
    "quadratic": Field(float, required=False, default=0.0,
                       doc="c2 of y_F = c0 + c1 x_F + c2 x_F^2 [1/m] (polynomial)"),
    "start": Field(str, required=False, default="auto", choices=("auto", "forward", "backward"),
                   doc="free: leave F0 along the platform axis forwards or backwards"),
    "end_heading_deg": Field(float, required=False, default=None,
                             doc="direction of arrival at end_F [deg] (free; default chord)"),
}
CRACK = {
    "kind": Field(str, choices=("wavy", "points")),
    "amplitude": Field(float, required=False, default=0.1, doc="wave amplitude [m] (wavy)"),
    "waves": Field(float, required=False, default=2.0, bound="nonnegative",
                   doc="number of half-sines along the chord (wavy)"),
    "points": Field(list, required=False, default=None, item=POINT,
                    doc="crack points [[x, y], ...] [m] (points)"),
}
CHECK = {
    "reach_margin": Field(float, required=False, default=0.005, bound="nonnegative",
                          doc="keep |E - F| this far inside the arm's annulus [m]"),
    "singular_tol": Field(float, required=False, default=1e-3, bound="positive",
                          doc="stop when cond(J) = sigma_min / sigma_max falls below"),
    "steering_limit_deg": Field(float, required=False, default=90.0, bound="positive",
                                doc="CLMM: largest |steering angle| [deg]"),
    "clik_gain": Field(float, required=False, default=0.0, bound="nonnegative",
                       doc="task-error feedback in the inverse kinematics [1/s]"),
}


@dataclass
class Setup:
    """What both experiments build from a scenario."""

    model: str
    kernels: Any
    p: np.ndarray
    params: dict[str, float]
    q0: np.ndarray
    task: Task
    check: dict[str, Any]


def parse_plant(table: Any, backend: str, where: str = "plant") -> tuple[str, Any, np.ndarray]:
    plant = check_table(table, PLANT, where)
    k = kernel_packages.load(plant["model"], backend)
    p = check_params(plant["params"], k, f"{where}.params",
                     kernel_packages.manifest(plant["model"]))
    return plant["model"], k, p


def posture(K: Any, values: dict[str, float], where: str) -> np.ndarray:
    """q with ``values[name]`` at each coordinate ``name`` of the model's state layout."""
    names = layout.state(K).q_names
    missing = [n for n in names if n not in values]
    if missing:
        raise ScenarioError(f"{where}: plant.model = {K.MODEL!r} has the coordinates "
                            f"{', '.join(missing)}, which this table does not set (it sets "
                            f"{', '.join(values)})")
    return np.array([values[n] for n in names], float)


def initial_posture(K: Any, table: Any, where: str = "initial") -> np.ndarray:
    """q0 from the table: positions [m] by name, angles ``<name>_deg`` [deg]."""
    ini = check_table(table, INITIAL, where)
    return posture(K, {k.removesuffix("_deg"): np.radians(v) if k.endswith("_deg") else v
                       for k, v in ini.items()}, where)


def build_setup(scenario: dict[str, Any], backend: str) -> Setup:
    """Validate the shared tables and build the kernels, parameters, posture and task."""
    model, k, p = parse_plant(scenario.get("plant"), backend)
    params = dict(zip(k.PARAMS, (float(v) for v in p), strict=True))
    q0 = initial_posture(k, scenario.get("initial"))
    check_body(k, p, "plant.params", (scenario.get("plant") or {}).get("params"), q0,
               kernel_packages.manifest(model))
    task_t = check_table(scenario.get("task"), TASK, "task")
    check = check_table(scenario.get("check", {}), CHECK, "check")
    st = layout.state(k)
    x0 = TaskOutput(k)(q0, np.zeros(len(st.eta_names)), p)[0]
    F0, E0 = tuple(float(v) for v in x0[F]), tuple(float(v) for v in x0[E])
    endF, endE = tuple(task_t["end_F"]), tuple(task_t["end_E"])
    law = TimeLaw(task_t["duration"])
    crack = _crack(scenario.get("crack"), E0, endE)
    limits = reach_limits(k, p)

    def within_reach(path: Curve) -> bool:
        return check_reach(Task(path, crack, law), limits, law.duration,
                           check["reach_margin"], samples=301) is None

    obs = layout.Observables(k)
    obs.require("heading", "wheel_base")
    at_q0 = obs(q0, np.zeros(len(st.eta_names)), p)
    platform = _platform_path(scenario.get("platform_path"), F0, endF,
                              float(at_q0["heading"]), float(at_q0["wheel_base"]), check,
                              within_reach)
    return Setup(model, k, p, params, q0, Task(platform, crack, law), check)


def _platform_path(table: Any, F0: tuple[float, float], endF: tuple[float, float],
                   heading: float, wheel_base: float, check: dict[str, Any],
                   accept: Callable[[Curve], bool]) -> Curve:
    t = check_table(table, PLATFORM_PATH, "platform_path")
    if t["kind"] == "polynomial":
        if abs(endF[0] - F0[0]) < 1e-9:
            raise ScenarioError(f"task.end_F = {list(endF)}: a path y_F = f(x_F) needs a final "
                                f"x_F different from the initial {F0[0]}")
        return QuadraticPath(F0, endF, t["quadratic"])
    # Steady turning of the car-like platform: curvature of F's path = sin(gamma) / l, l the
    # model's wheel_base (axle centre G to F).
    kappa = np.sin(np.radians(min(check["steering_limit_deg"], 90.0))) / wheel_base
    end_heading = None if t["end_heading_deg"] is None else np.radians(t["end_heading_deg"])
    try:
        return free_path(F0, endF, heading, kappa, end_heading, accept, t["start"])
    except ValueError as exc:
        raise ScenarioError(f"platform_path.kind = \"free\": {exc}") from None


def _crack(table: Any, E0: tuple[float, float], endE: tuple[float, float]) -> Curve:
    t = check_table(table, CRACK, "crack")
    if t["kind"] == "wavy":
        return WavyCrack(E0, endE, t["amplitude"], t["waves"])
    pts = t["points"]
    if pts is None or len(pts) < 2:
        raise ScenarioError("crack.points: missing (kind = \"points\" needs at least two points)")
    if np.hypot(pts[0][0] - E0[0], pts[0][1] - E0[1]) > 1e-3:
        raise ScenarioError(f"crack.points[0] = {pts[0]}: must be the end effector at t = 0, "
                            f"({E0[0]:.4f}, {E0[1]:.4f}) m, within 1 mm")
    if np.hypot(pts[-1][0] - endE[0], pts[-1][1] - endE[1]) > 1e-9:
        raise ScenarioError(f"crack.points[{len(pts) - 1}] = {pts[-1]}: must be task.end_E "
                            f"= {list(endE)}")
    pts = [list(E0)] + [list(pt) for pt in pts[1:]]  # start exactly at E(q0)
    try:
        return SplineCrack(np.array(pts, float))
    except ValueError as exc:
        raise ScenarioError(f"crack.points: {exc}") from None


# ----------------------------------------------------------------------------------------
# The experiments' scenario tables: kind = "crack_sealing_plan" and "crack_sealing_control"
# ----------------------------------------------------------------------------------------

PLOT = {
    "snapshots": Field(int, required=False, default=8, bound="positive",
                       doc="postures drawn in snapshots.png"),
    "frames": Field(int, required=False, default=60, bound="positive",
                    doc="frames of animation.gif"),
}
def _schema(kind: str, plant: dict, **between: Field) -> dict[str, Field]:
    """The top-level table of a crack-sealing experiment: ``kind``, its plant table, the
    tables ``between`` (in order), then the tables both experiments share."""
    return {
        "kind": Field(str, choices=(kind,)),
        "title": Field(str, required=False, default=""),
        "description": Field(str, required=False, default=""),
        "plant": Field(dict, schema=plant),
        **between,
        "initial": Field(dict, schema=INITIAL),
        "task": Field(dict, schema=TASK),
        "platform_path": Field(dict, schema=PLATFORM_PATH),
        "crack": Field(dict, schema=CRACK),
        "check": Field(dict, required=False, default={}, schema=CHECK),
        "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
    }


PLAN_SCHEMA = {**_schema("crack_sealing_plan", PLANT),
               "plot": Field(dict, required=False, default={}, schema=PLOT)}

OFFSET = {
    "dx_F": Field(float, required=False, default=0.0, doc="[m]"),
    "dy_F": Field(float, required=False, default=0.0, doc="[m]"),
    "dphi_deg": Field(float, required=False, default=0.0, doc="[deg]"),
    "dth1_deg": Field(float, required=False, default=0.0, doc="[deg]"),
    "dth2_deg": Field(float, required=False, default=0.0, doc="[deg]"),
}
PLANT_CONTROL = dict(PLANT, initial_offset=Field(dict, required=False, default={},
                                                 schema=OFFSET,
                                                 doc="plant posture minus the planned one"))
CONTROL_SCHEMA = _schema("crack_sealing_control", PLANT_CONTROL,
                         controller=Field(dict, schema=TASK_CONTROLLER))
