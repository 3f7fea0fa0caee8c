"""The redundant task's loop: computed torque through the weighted pseudo-inverse
(runtime/controllers/task_redundant.py), with the smallest singular value of J watched at
every control instant and, between instants, as a terminal solve_ivp event.

sigma_min(J) below ``bound`` stops the run with the ``singular_J`` event naming the
posture by coordinate name, as the det Phi monitor does for a square J (runtime/
task_tracking/control.py, ``Loop``): there is no det J of a wide J to factor, but its rank
is lost exactly where sigma_min vanishes (the arm stretched toward a point out of reach,
the base point on the axle).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.controllers.task_redundant import sigma_min, singular_event
from runtime.integrate import StopRun
from runtime.package import layout
from runtime.task_tracking.control import ComputedTorque


@dataclass
class SigmaLoop:
    """``ctl`` (a ComputedTorque with a RedundantTask resolver) in runtime.integrate's
    protocol, stopping where sigma_min(J) < ``bound``."""

    ctl: ComputedTorque
    bound: float

    def __post_init__(self) -> None:
        self.state = layout.state(self.ctl.kernels)

    def sigma(self, x: np.ndarray) -> float:
        return sigma_min(self.ctl.jacobian(*self.state.split(x)))

    def torque(self, t: float, x: np.ndarray, mem: Any = None) -> np.ndarray:
        return self.ctl.torque(t, *self.state.split(x))

    def _event(self, t: float, x: np.ndarray, reason: str) -> dict[str, Any]:
        q, _ = self.state.split(x)
        return singular_event(t=t, q=q, names=self.state.q_names, sigma=self.sigma(x),
                              bound=self.bound, family=self.ctl.family, reason=reason)

    def margin(self, t: float, x: np.ndarray) -> float:
        """sigma_min(J) / bound - 1: crosses zero on the way into a singular posture."""
        return self.sigma(x) / self.bound - 1.0

    def on_event(self, t: float, x: np.ndarray, mem: Any = None) -> dict[str, Any]:
        return self._event(t, x, "reached inside a control period")

    def step(self, t: float, x: np.ndarray, mem: Any) -> tuple[np.ndarray, Any, np.ndarray]:
        s = self.sigma(x)
        if not s >= self.bound:  # nan too
            raise StopRun(self._event(t, x, "at a control instant"))
        return self.torque(t, x), mem, np.array([s])
