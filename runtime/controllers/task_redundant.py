"""The redundant task controller: fewer task outputs than speeds (issue 29, item 4).

With J (k x m, k < m) of full row rank, every eta' with J eta' = x''* - J' eta meets the
task; the weighted pseudo-inverse picks the one of least weighted norm eta'^T W eta' and
the null space carries a posture task (Siciliano and Slotine's two-priority scheme at the
acceleration level, Khatib's dynamically consistent choice when W = M'):

    J# = W^-1 J^T (J W^-1 J^T)^-1,   N = I - J# J   (J N = 0),
    eta'* = J# (x''* - J' eta) + N u0,
    u0 = W^-1 S_P^T Kp_n (q_P^d - q_P) - Kv_n eta,

where q_P are the posture's coordinates (by name in the scenario), S_P their rows of
S(q) (q_P' = S_P eta, the generated ``null_space``), q_P^d the desired posture. The task
error obeys e'' + Kv e' + Kp e = 0 whatever u0 (J N = 0); the posture moves only in the
null space, and at rest it stops where the posture gradient left in the null space,

    g_N = N W^-1 S_P^T (q_P^d - q_P),

vanishes (:meth:`RedundantTask.posture_error`, the "null-space posture error").
Near a singular J, J W^-1 J^T loses rank and J# grows: the runtime watches the smallest
singular value of J at every control instant (:func:`sigma_min`) and stops below its bound,
naming the posture (:func:`singular_event`). The square twin is task_square.py.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


def sigma_min(J: np.ndarray) -> float:
    """Smallest singular value of J (k x m, k <= m): 0 where J loses rank."""
    return float(np.linalg.svd(J, compute_uv=False)[-1])


def singular_event(*, t: float, q: np.ndarray, names: tuple[str, ...], sigma: float,
                   bound: float, family: str, reason: str) -> dict[str, Any]:
    """The ``singular_J`` event: time, the posture by coordinate name, sigma_min(J)."""
    state = {n: float(v) for n, v in zip(names, q, strict=True)}
    where = ", ".join(f"{n} = {v:.4g}" for n, v in state.items())
    return {"type": "singular_J", "time": float(t), "state": state, "family": family,
            "sigma_min_J": float(sigma), "sigma_min_bound": float(bound), "reason": reason,
            "message": f"task Jacobian J ({family}) near singular at t = {t:.4f} s: its "
                       f"smallest singular value fell to {sigma:.3g}, the bound check.sigma_min "
                       f"= {bound:.3g} ({reason}); posture {where}"}


@dataclass
class RedundantTask:
    """The law of the module docstring on ``family`` with the controller's parameters ``p``.

    weights : (m,) diagonal of W (> 0), indexed like the speeds
    posture : {coordinate index: desired value} (q_P^d)
    kp, kv  : the posture task's gains Kp_n [1/s^2], Kv_n [1/s]
    """

    kernels: Any
    p: np.ndarray
    family: str = "task"
    weights: np.ndarray | None = None
    posture: dict[int, float] = field(default_factory=dict)
    kp: float = 0.0
    kv: float = 0.0

    def __post_init__(self) -> None:
        k, f = self.kernels, self.family
        self._J, self._drift = getattr(k, f"{f}_decoupling"), getattr(k, f"{f}_drift")
        m = len(k.SPEEDS)
        self.w_inv = 1.0 / (np.ones(m) if self.weights is None else np.asarray(self.weights))
        self.rows = np.array(sorted(self.posture), dtype=int)
        self.q_d = np.array([self.posture[i] for i in self.rows], float)

    def jacobian(self, q: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """J (k, m)."""
        return self._J(q, eta, self.p)

    def pinv(self, J: np.ndarray) -> np.ndarray:
        """J# = W^-1 J^T (J W^-1 J^T)^-1 (m, k)."""
        JW = J * self.w_inv
        return np.linalg.solve(JW @ J.T, JW).T

    def _gradient(self, q: np.ndarray) -> np.ndarray:
        """W^-1 S_P^T (q_P^d - q_P) (m,): the posture task's direction in the speeds."""
        if not len(self.rows):
            return np.zeros(len(self.w_inv))
        S = self.kernels.null_space(q, self.p)
        return self.w_inv * (S[self.rows].T @ (self.q_d - q[self.rows]))

    def accel(self, q: np.ndarray, eta: np.ndarray, xdd: np.ndarray) -> np.ndarray:
        """eta'* (m,) for the task acceleration ``xdd`` (k,)."""
        J = self.jacobian(q, eta)
        Jp = self.pinv(J)
        N = np.eye(len(eta)) - Jp @ J
        u0 = self.kp * self._gradient(q) - self.kv * eta
        return Jp @ (xdd - self._drift(q, eta, self.p)) + N @ u0

    def posture_error(self, q: np.ndarray, eta: np.ndarray) -> float:
        """|g_N| = |N W^-1 S_P^T (q_P^d - q_P)|: what the null space can still reduce."""
        J = self.jacobian(q, eta)
        N = np.eye(len(eta)) - self.pinv(J) @ J
        return float(np.linalg.norm(N @ self._gradient(q)))
