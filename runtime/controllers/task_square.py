"""The square task controller: speed accelerations from a task acceleration where J is square.

With the task x = h(q) of an output family (relative degree 2), x'' = J eta' + J' eta, J the
generated ``<family>_decoupling`` and J' eta its ``<family>_drift``. Where J is square (as
many outputs as speeds) the commanded task acceleration x''* is met exactly by

    eta'* = J^-1 (x''* - J' eta),

J solved, never inverted (paper 001 eq. 25-27 written in the speeds). Its redundant twin
(fewer outputs than speeds) is runtime/controllers/task_redundant.py; both serve the task
controllers of runtime/task_tracking/ and runtime/crack_sealing/task_run.py.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass
class SquareTask:
    """eta'* = J^-1 (x''* - J' eta) on ``family`` with the controller's parameters ``p``."""

    kernels: Any
    p: np.ndarray
    family: str = "task"

    def __post_init__(self) -> None:
        k, f = self.kernels, self.family
        self._J, self._drift = getattr(k, f"{f}_decoupling"), getattr(k, f"{f}_drift")
        self._det = getattr(k, f"{f}_det_decoupling")

    def jacobian(self, q: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """J (k, m)."""
        return self._J(q, eta, self.p)

    def det(self, q: np.ndarray, eta: np.ndarray) -> float:
        """det J (the generated ``<family>_det_decoupling``)."""
        return float(self._det(q, eta, self.p))

    def accel(self, q: np.ndarray, eta: np.ndarray, xdd: np.ndarray) -> np.ndarray:
        """eta'* (m,) for the task acceleration ``xdd`` (k,)."""
        return np.linalg.solve(self.jacobian(q, eta), xdd - self._drift(q, eta, self.p))
