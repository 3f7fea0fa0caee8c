"""Path-following scenarios (paper 000, Figs. 4-11): their tables and the objects built.

Scenario tables (every number in SI units unless the key says ``_deg``):

``[plant]``
    ``model`` (default "wmr"), ``params`` (overrides of the model defaults).
``[controller]``
    ``params`` (the controller's model; defaults to the plant's parameters when absent,
    otherwise the model defaults overridden by these), gains ``k1``, ``k2``, ``k3``,
    ``speed`` (desired y2d [m/s]), ``temporary_path``, ``modified_output`` (bools),
    ``a1_min``; sub-tables ``[controller.generator]`` (``margin``, ``trigger``,
    ``line_trigger``, ``line_gain``, ``line_offset``, ``hand_back_angle``) and
    ``[controller.singularity]`` (``cond_max``).
``[initial]``
    ``x``, ``y`` (wheel-axis centre [m]), ``heading_deg``, ``speed`` [m/s], ``yaw_rate``
    [rad/s]; the state is the model's ``state_from_pose`` of this pose and speed (for wmr
    theta_r = phi0/(2c), theta_l = -phi0/(2c)); then ``coordinates`` and ``speeds``, tables
    ``{name = value}`` of the model's declared coordinates and speeds (its manifest's state
    names), set any entry, e.g. a trailer bent at the start:
    ``coordinates = { beta = 0.3 }`` (:func:`set_by_name`).
``[path]``
    see :func:`runtime.paths.parse_path`.
``[integrator]``
    see :data:`runtime.integrate.INTEGRATOR_SCHEMA`.
``[output]``
    ``log_every`` (control periods per CSV row), ``robot_every`` [s], ``figures``,
    ``settle_distance`` [m], ``settle_speed`` [m/s] (the convergence tolerances).
``[expect]``
    what the scenario is meant to show, checked by ``tests/scenarios``: ``completed``,
    ``singular``, ``direction`` ("along" / "against"), ``distance_error_max``,
    ``speed_error_max`` (final errors), ``converged``.
"""


from __future__ import annotations

from typing import Any

import numpy as np

from runtime.config import (
    Field,
    ScenarioError,
    check_body,
    check_params,
    check_table,
    check_value,
)
from runtime.controllers.path_following import Gains, Member, Options, require
from runtime.integrate import INTEGRATOR_SCHEMA, IntegratorConfig
from runtime.package import kernels as kernel_loader
from runtime.package import layout
from runtime.paths import Path, parse_path
from runtime.singularity import SingularityMonitor
from runtime.temporary_path import GeneratorOptions

__all__ = ["SCHEMA", "Setup", "build", "set_by_name"]

_GEN = GeneratorOptions()

SCHEMA: dict[str, Field] = {
    "kind": Field(str, choices=("path_following",)),
    "title": Field(str, doc="one-line title shown by --list"),
    "description": Field(str, required=False, default=""),
    "plant": Field(dict, schema={
        "model": Field(str, required=False, default="wmr"),
        "params": Field(dict, required=False, default=None),
    }),
    "controller": Field(dict, schema={
        "params": Field(dict, required=False, default=None,
                        doc="controller's model parameters"),
        "k1": Field(float, required=False, default=40.0, bound="positive"),
        "k2": Field(float, required=False, default=400.0, bound="positive"),
        "k3": Field(float, required=False, default=4.0, bound="positive"),
        "speed": Field(float, doc="desired speed y2d [m/s]"),
        "temporary_path": Field(bool, doc="use the temporary path generator"),
        "modified_output": Field(bool, doc="use the modified speed output"),
        "a1_min": Field(float, required=False, default=0.1, bound="positive",
                        check=lambda v: None if v < 1 else "must be below 1"),
        "generator": Field(dict, required=False, default={}, schema={
            "margin": Field(float, required=False, default=_GEN.margin, bound="positive"),
            "trigger": Field(float, required=False, default=_GEN.trigger, bound="positive"),
            "line_trigger": Field(float, required=False, default=_GEN.line_trigger,
                                  bound="positive"),
            "line_gain": Field(float, required=False, default=_GEN.line_gain,
                               bound="nonnegative"),
            "line_offset": Field(float, required=False, default=_GEN.line_offset,
                                 bound="nonnegative"),
            "hand_back_angle": Field(float, required=False, default=_GEN.hand_back_angle,
                                     bound="positive"),
        }),
        "singularity": Field(dict, required=False, default={}, schema={
            # defaults: the monitor's own (one place, runtime.singularity)
            "cond_max": Field(float, required=False, default=SingularityMonitor.cond_max,
                              bound="positive"),
            "factor_min": Field(float, required=False, default=SingularityMonitor.factor_min,
                                bound="nonnegative"),
            "torque_max": Field(float, required=False, default=SingularityMonitor.torque_max,
                                bound="positive"),
        }),
    }),
    "initial": Field(dict, schema={
        "x": Field(float, doc="wheel-axis centre x [m]"),
        "y": Field(float, doc="wheel-axis centre y [m]"),
        "heading_deg": Field(float, doc="heading [deg]"),
        "speed": Field(float, required=False, default=0.0, doc="forward speed [m/s]"),
        "yaw_rate": Field(float, required=False, default=0.0, doc="[rad/s]"),
        "coordinates": Field(dict, required=False, default=None,
                             doc="coordinates set by name after the pose map"),
        "speeds": Field(dict, required=False, default=None,
                        doc="speeds set by name after the pose map"),
    }),
    "path": Field(dict),
    "integrator": Field(dict, schema=INTEGRATOR_SCHEMA),
    "output": Field(dict, required=False, default={}, schema={
        "log_every": Field(int, required=False, default=10, bound="positive"),
        "robot_every": Field(float, required=False, default=2.0, bound="positive"),
        "figures": Field(bool, required=False, default=True),
        "settle_distance": Field(float, required=False, default=1e-3, bound="positive"),
        "settle_speed": Field(float, required=False, default=1e-3, bound="positive"),
    }),
    "expect": Field(dict, required=False, default={}, schema={
        "completed": Field(bool, required=False),
        "singular": Field(bool, required=False),
        "converged": Field(bool, required=False),
        "direction": Field(str, required=False, choices=("along", "against")),
        "distance_error_max": Field(float, required=False, bound="positive"),
        "speed_error_max": Field(float, required=False, bound="positive"),
    }),
}


class Setup:
    """A validated scenario turned into objects (no file written yet).

    Attributes
    ----------
    K : module
        Kernels (plant and controller share the model).
    state : runtime.package.layout.StateLayout
    p_plant, p_ctrl : ndarray
        Plant and controller parameter vectors.
    member : Member
        The controller (its parameters, path, gains and options).
    path : Path
    x0 : ndarray
        Initial state [q; eta].
    integrator : IntegratorConfig
    table : dict
        The normalised scenario.
    """

    def __init__(self, table: dict[str, Any], K: Any, p_plant: np.ndarray, member: Member,
                 x0: np.ndarray, integrator: IntegratorConfig):
        self.table = table
        self.K = K
        self.state = layout.state(K)
        self.p_plant = p_plant
        self.p_ctrl = member.p
        self.member = member
        self.path: Path = member.path
        self.x0 = x0
        self.integrator = integrator

    def plant(self, t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Plant right-hand side [q', eta'] = forward_dynamics(q, eta, tau, p_plant)."""
        return self.K.forward_dynamics(*self.state.split(x), tau, self.p_plant)

    def advance(self, x: np.ndarray, tau: np.ndarray, h: float, substeps: int) -> np.ndarray:
        """``substeps`` RK4 steps of ``h`` with ``tau`` held, in one compiled call (C only)."""
        out = self.K.rk4_forward_dynamics(*self.state.split(x), tau, self.p_plant, h, substeps)
        return out[-1] if len(out) == substeps else np.full_like(x, np.nan)


def set_by_name(x: np.ndarray, part: slice, names: tuple[str, ...], values: dict | None,
                where: str, kind: str) -> None:
    """Set entries of ``x[part]`` (named ``names``) from ``{name: value}``; an unknown name or
    a bad value is a one-line ScenarioError naming the key and the model's names."""
    for key, value in (values or {}).items():
        if key not in names:
            raise ScenarioError(f"{where}.{key}: not a {kind} of this model (its {kind}s: "
                                f"{', '.join(names)})")
        x[part][names.index(key)] = check_value(f"{where}.{key}", value, Field(float))


def build(scenario: dict[str, Any], backend: str = "numpy") -> Setup:
    """Validate a path-following scenario and build its objects.

    Raises
    ------
    ScenarioError
        Naming the key and value at fault.
    """
    t = check_table(scenario, SCHEMA, "")
    model = t["plant"]["model"]
    K = kernel_loader.load(model, backend)
    man = kernel_loader.manifest(model)
    require(K)
    p_plant = check_params(t["plant"]["params"], K, "plant.params", man)
    ctl = t["controller"]
    if ctl["params"] is None:
        p_ctrl = p_plant.copy()
    else:
        p_ctrl = check_params(ctl["params"], K, "controller.params", man)
    opts = Options(
        speed=ctl["speed"],
        temporary_path=ctl["temporary_path"],
        modified_output=ctl["modified_output"],
        a1_min=ctl["a1_min"],
        generator=GeneratorOptions(**ctl["generator"]),
        monitor=SingularityMonitor(**ctl["singularity"]),
    )
    member = Member(p_ctrl, parse_path(t["path"], "path"), Gains(ctl["k1"], ctl["k2"], ctl["k3"]),
                    opts)
    ini = t["initial"]
    pose = np.array([ini["x"], ini["y"], np.radians(ini["heading_deg"]), ini["speed"],
                     ini["yaw_rate"]])
    x0 = np.asarray(K.state_from_pose(pose, p_plant), dtype=float).copy()
    st = layout.state(K)
    set_by_name(x0, st.q, st.q_names, ini["coordinates"], "initial.coordinates", "coordinate")
    set_by_name(x0, st.eta, st.eta_names, ini["speeds"], "initial.speeds", "speed")
    check_body(K, p_plant, "plant.params", t["plant"]["params"], x0[st.q], man)
    if ctl["params"] is not None:
        check_body(K, p_ctrl, "controller.params", ctl["params"], x0[st.q], man)
    integ = IntegratorConfig(**t["integrator"])
    if integ.n_steps < 1:
        raise ScenarioError(f"integrator.duration = {integ.duration!r}: shorter than one "
                            "control period")
    return Setup(t, K, p_plant, member, x0, integ)
