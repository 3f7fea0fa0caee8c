"""Computed-torque control of an output family along a desired task, with the singularity
monitor of paper 000 watching its decoupling matrix (a square J; the redundant task's
smallest-singular-value watch is runtime/task_tracking/sigma_loop.py).

With the family's outputs x = h(q) (relative degree 2), x'' = drift + J eta' where J = Phi
(the generated ``<family>_decoupling``) and drift = J' eta (``<family>_drift``). The law

    x''* = x_d'' + Kv (x_d' - x') + Kp (x_d - x),   eta'* = J^-1 (x''* - drift),
    tau  = M' eta'* + V' + G'   (the generated ``linearizing_torque``)

gives, with an exact model, e'' + Kv e' + Kp e = 0 for e = x_d - x: the same closed loop as
paper 001's operational-space law tau = J^T (Mbar x''* + Vbar) (eq. 25-27), written in the
speeds so that J is solved, never inverted symbolically. At every control instant the monitor
(runtime/singularity.py) tests det J, cond J and the normalised factors of det J from the
manifest's singular set; a singular posture stops the run with the vanished factor named.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from runtime.controllers.task_square import SquareTask
from runtime.crack_sealing.planner import TaskOutput
from runtime.integrate import StopRun
from runtime.package import layout
from runtime.singularity import DetFactors, SingularityMonitor


@dataclass
class ComputedTorque:
    """The law of the module docstring on ``family``, with the controller's parameters ``p``;
    ``resolver`` turns x''* into eta'* (default the square J^-1, runtime/controllers/
    task_square.py; runtime/controllers/task_redundant.py for fewer outputs than speeds)."""

    kernels: Any
    p: np.ndarray
    task: Any  # at(t) -> (x_d, x_d', x_d'')
    kp: float  # [1/s^2]
    kv: float  # [1/s]
    family: str = "task"
    resolver: Any = None

    def __post_init__(self) -> None:
        self.output = TaskOutput(self.kernels, self.family, expected=None)
        if self.resolver is None:
            self.resolver = SquareTask(self.kernels, self.p, self.family)

    def jacobian(self, q: np.ndarray, eta: np.ndarray) -> np.ndarray:
        return self.resolver.jacobian(q, eta)

    def det(self, q: np.ndarray, eta: np.ndarray) -> float:
        return self.resolver.det(q, eta)

    def torque(self, t: float, q: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """tau [N m] (indexed like the inputs)."""
        x, x_dot = self.output(q, eta, self.p)
        xd, xd_dot, xd_ddot = self.task.at(t)
        accel = xd_ddot + self.kv * (xd_dot - x_dot) + self.kp * (xd - x)
        return self.kernels.linearizing_torque(q, eta, self.resolver.accel(q, eta, accel),
                                               self.p)


@dataclass
class Loop:
    """The controller in runtime.integrate's protocol (continuous feedback on x = [q, eta]),
    stopping the run where the monitor finds J singular."""

    ctl: ComputedTorque
    monitor: SingularityMonitor
    det_prev: float = float("nan")
    factors: DetFactors = field(init=False)

    def __post_init__(self) -> None:
        self.state = layout.state(self.ctl.kernels)
        self.factors = DetFactors(self.ctl.kernels, self.ctl.family, self.ctl.p)

    def torque(self, t: float, x: np.ndarray, mem: Any = None) -> np.ndarray:
        return self.ctl.torque(t, *self.state.split(x))

    def _measure(self, q: np.ndarray, eta: np.ndarray) -> tuple[float, float, float]:
        """det J, cond J and the smallest normalised state factor of det J."""
        J = self.ctl.jacobian(q, eta)
        s = np.linalg.svd(J, compute_uv=False)
        cond = float(s[0] / s[-1]) if s[-1] > 0 else float("inf")
        smallest = self.factors.state_min(self.factors.normalised(q, eta))
        return self.ctl.det(q, eta), cond, smallest

    def _event(self, t: float, x: np.ndarray, reason: str) -> dict[str, Any]:
        q, eta = self.state.split(x)
        det, cond, _ = self._measure(q, eta)
        return self.monitor.event(  # the posture by the model's coordinates
            t=float(t), q=q, eta=eta, factors=self.factors, c=None, det=det, cond=cond,
            reason=reason, state=dict(zip(self.state.q_names, map(float, q), strict=True)))

    def margin(self, t: float, x: np.ndarray) -> float:
        """Crosses zero on the way into a singular posture: the smaller of the relative
        distances of cond J to cond_max and of the smallest state factor to factor_min (a
        terminal solve_ivp event, so that the run stops there inside a control period)."""
        _, cond, smallest = self._measure(*self.state.split(x))
        return min(self.monitor.cond_max / cond - 1.0, smallest / self.monitor.factor_min - 1.0)

    def on_event(self, t: float, x: np.ndarray, mem: Any = None) -> dict[str, Any]:
        return self._event(t, x, "cond J or a factor of det J reached its bound inside a "
                                 "control period")

    def step(self, t: float, x: np.ndarray, mem: Any) -> tuple[np.ndarray, Any, np.ndarray]:
        q, eta = self.state.split(x)
        det, cond, smallest = self._measure(q, eta)
        code = int(self.monitor.codes(np.array([det]), np.array([self.det_prev]),
                                      np.array([cond]), np.array([smallest]),
                                      self.monitor.cond_max, self.monitor.factor_min)[0])
        if code:
            raise StopRun(self._event(t, x, self.monitor.reason(code, cond, smallest, 0.0)))
        self.det_prev = det
        return self.torque(t, x), mem, np.array([det, cond])
