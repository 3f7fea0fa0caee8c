"""Model-based task-space control of the DDMM (paper 001 section 5, eq. 24-27).

The reduced dynamics M' v' + V' = tau (eq. 23) in the task x = [x_F, y_F, x_E, y_E] read
Mbar x'' + Vbar = J^-T tau (eq. 24), Mbar = J^-T M' J^-1, Vbar = J^-T V' - Mbar J' v. The
control (eq. 25-26)
    tau = J^T (Mbar x''* + Vbar),   x''* = x_d'' + Kv (x_d' - x') + Kp (x_d - x)
gives, with an exact model, the uncoupled error dynamics e'' + Kv e' + Kp e = 0 (eq. 27),
e = x_d - x. The controller evaluates the generated operational-space kernels with its own
parameter vector (which may differ from the plant's); the plant integrates the generated
``forward_dynamics`` of the reduced dynamics, not the error equation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.linalg import expm

from runtime.crack_sealing.planner import Task, TaskOutput


@dataclass
class ModelBasedController:
    """tau = J^T (Mbar x''* + Vbar) on the ``task`` family of a generated model."""

    kernels: Any
    p: np.ndarray  # the controller's model parameters
    task: Task
    kp: float  # [1/s^2]
    kv: float  # [1/s]

    def __post_init__(self) -> None:
        self.output = TaskOutput(self.kernels)

    def task_state(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """x and x' from the measured q and v (the controller's kinematic parameters)."""
        return self.output(q, v, self.p)

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """tau (4,) = [tau_l, tau_r, tau_1, tau_2] [N m], eq. (25)-(26)."""
        k = self.kernels
        x, x_dot = self.task_state(q, v)
        xd, xd_dot, xd_ddot = self.task.at(t)
        accel = xd_ddot + self.kv * (xd_dot - x_dot) + self.kp * (xd - x)  # eq. (26)
        J = k.task_decoupling(q, v, self.p)
        Mbar = k.task_operational_mass(q, self.p)
        Vbar = k.task_operational_bias(q, v, self.p)
        return J.T @ (Mbar @ accel + Vbar)  # eq. (25)


def linear_error_response(e0: np.ndarray, e0_dot: np.ndarray, kp: float, kv: float,
                          t: np.ndarray) -> np.ndarray:
    """e(t) of e'' + kv e' + kp e = 0 (eq. 27) from e(0), e'(0); shape (len(t), len(e0))."""
    A = np.array([[0.0, 1.0], [-kp, -kv]])
    out = np.empty((len(t), len(e0)))
    for i, ti in enumerate(t):
        Phi = expm(A * ti)
        out[i] = Phi[0, 0] * e0 + Phi[0, 1] * e0_dot
    return out
