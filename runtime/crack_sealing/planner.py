"""Crack-sealing planning by inverse differential kinematics (paper 001 section 3, 6.1).

The task x = [x_F, y_F, x_E, y_E] follows x_d(t): the mount point F along the platform path
and the end effector E along the crack, both on one time law. With the task Jacobian J(q) of
eq. (7) (DDMM) or J_c of eq. (13) (CLMM), the generated ``task_decoupling`` kernel, the speeds
are v = J^-1 x_d' and the posture follows from q' = S(q) v; the heading phi is integrated like
every other coordinate. The speeds v are wheel and joint rates for the DDMM, and the
platform-frame velocity of F (eq. 11) and joint rates for the CLMM; the model's observables
``front_wheel_rate`` and ``steering_angle`` give the drive rate omega and steering angle gamma,
folded and held by :func:`drive_and_steering`.

Before integrating, the desired task is checked against the arm's reach
|l1 - l2| <= |E_d - F_d| <= l1 + l2 (section 3: outside it "a singularity will occur");
leaving it is a reported event with the time and the crack point, and the plan stops there.
While integrating, a terminal event watches the conditioning of J.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.optimize import brentq

from runtime import holonomic
from runtime.config import ScenarioError
from runtime.crack_sealing.curves import Curve, TimeLaw
from runtime.integrate import IntegratorConfig, StopRun, simulate
from runtime.package import layout

#: The task x = [x_F, y_F, x_E, y_E] of :class:`Task`: F = x[F], E = x[E].
TASK = ("x_F", "y_F", "x_E", "y_E")
F, E = slice(0, 2), slice(2, 4)


@dataclass(frozen=True)
class Task:
    """Desired task x_d(t) = [F_d(t), E_d(t)] on a common time law."""

    platform: Curve
    crack: Curve
    law: TimeLaw

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x_d, x_d', x_d'' at time t, each shape (4,)."""
        pf, vf, af = self.platform.at(self.law, t)
        pe, ve, ae = self.crack.at(self.law, t)
        return np.concatenate([pf, pe]), np.concatenate([vf, ve]), np.concatenate([af, ae])


class TaskOutput:
    """x and x' of an output family from its generated ``<family>_output`` kernel.

    Its entries are read by name (runtime/package/layout.py), in the family's output order (the
    rows of its decoupling matrix J). ``expected`` (default :data:`TASK`, the crack-sealing
    task) are the outputs the caller needs, in this order; None takes the family's own.
    """

    def __init__(self, K: Any, family: str = "task",
                 expected: tuple[str, ...] | None = TASK):
        outputs = layout.family(K, family).outputs
        if expected is not None and outputs != expected:
            raise ScenarioError(f"plant.model = {K.MODEL!r}: {family} family outputs "
                                f"{list(outputs)}, the crack-sealing task needs "
                                f"{list(expected)}")
        self.K, self.names = K, outputs
        self._fn = getattr(K, f"{family}_output")
        kernel = f"{family}_output"
        self.x = [layout.entry(K, kernel, n) for n in outputs]
        self.x_dot = [layout.entry(K, kernel, f"{n}_dot") for n in outputs]

    def __call__(self, q: np.ndarray, eta: np.ndarray, p: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
        y = np.asarray(self._fn(q, eta, p))
        return y[..., self.x], y[..., self.x_dot]


def speed_groups(K: Any) -> tuple[list[int], list[int]]:
    """Indices in eta of the platform's speeds (the ``platform`` family's: the DDMM's wheel
    rates, the CLMM's u1, u2) and of the others, the arm's joint rates."""
    platform = layout.family_speeds(K, "platform")
    return platform, [i for i in range(len(layout.state(K).eta_names)) if i not in platform]


def reach_limits(K: Any, p: np.ndarray) -> tuple[float, float]:
    """The arm's annulus |l1 - l2| .. l1 + l2 [m] around F.

    l1 = |elbow - shoulder| and l2 = |tip - elbow|, the model's points (any posture).
    """
    st = layout.state(K)
    v = layout.Observables(K)(np.zeros(len(st.q_names)), np.zeros(len(st.eta_names)), p)
    (sx, sy), (ex, ey), (tx, ty) = (v.point(n) for n in ("shoulder", "elbow", "tip"))
    l1, l2 = np.hypot(ex - sx, ey - sy), np.hypot(tx - ex, ty - ey)
    return float(abs(l1 - l2)), float(l1 + l2)


def check_reach(task: Task, limits: tuple[float, float], t_end: float, margin: float = 0.0,
                samples: int = 2001) -> dict[str, Any] | None:
    """The first time the crack leaves the arm's reach, as a workspace event, or None.

    The distance |E_d - F_d| must stay inside [lo + margin, hi - margin]. The crossing time is
    found by sampling and then root finding, so the event names the exact time and place.
    """
    lo, hi = limits[0] + margin, limits[1] - margin

    def slack(t: float) -> float:  # >= 0 inside the reach
        x = task.at(t)[0]
        d = np.hypot(*(x[E] - x[F]))
        return min(d - lo, hi - d)

    ts = np.linspace(0.0, t_end, samples)
    values = np.array([slack(t) for t in ts])
    bad = np.nonzero(values < 0)[0]
    if bad.size == 0:
        return None
    i = bad[0]
    t_hit = 0.0 if i == 0 else brentq(slack, ts[i - 1], ts[i], xtol=1e-12)
    x = task.at(t_hit)[0]
    d = float(np.hypot(*(x[E] - x[F])))
    side = "beyond the arm's reach" if d > 0.5 * (lo + hi) else "inside the arm's inner limit"
    crack_point = x[E].tolist()
    return {"type": "workspace", "time": float(t_hit), "crack_point": crack_point,
            "platform_point": x[F].tolist(), "distance": d, "reach": [lo, hi],
            "message": f"crack point ({crack_point[0]:.4f}, {crack_point[1]:.4f}) m at "
                       f"t = {t_hit:.4f} s is "
                       f"{d:.4f} m from F, {side} [{lo:.4f}, {hi:.4f}] m: re-plan F's path"}


def conditioning(J: np.ndarray) -> float:
    """sigma_min / sigma_max of J: 0 on the singular set."""
    s = np.linalg.svd(J, compute_uv=False)
    return float(s[-1] / s[0])


@dataclass
class Plan:
    """A planned motion sampled at times ``t``: q (N, n), speeds v (N, m), task x and x_d."""

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    x: np.ndarray
    x_d: np.ndarray
    det_J: np.ndarray
    cond_J: np.ndarray
    events: list[dict[str, Any]]

    @property
    def completed(self) -> bool:
        return not self.events


@dataclass
class InverseKinematics:
    """v = J(q)^-1 (x_d' + K (x_d - x)), the "controller" of the kinematic plant q' = S(q) v.

    K = ``clik_gain`` [1/s]; 0 is the paper's open-loop inverse differential kinematics.
    Stops the run (:class:`StopRun`) when cond(J) < ``singular_tol``.
    """

    kernels: Any
    p: np.ndarray
    task: Task
    singular_tol: float = 1e-3
    clik_gain: float = 0.0

    def __post_init__(self) -> None:
        self.output = TaskOutput(self.kernels)
        self.state = layout.state(self.kernels)
        self.zero = np.zeros(len(self.state.eta_names))

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return self.kernels.task_decoupling(q, self.zero, self.p)

    def torque(self, t: float, q: np.ndarray, mem: Any = None) -> np.ndarray:
        xd, xd_dot, _ = self.task.at(t)
        x = self.output(q, self.zero, self.p)[0]
        return np.linalg.solve(self.jacobian(q), xd_dot + self.clik_gain * (xd - x))

    def step(self, t: float, q: np.ndarray, mem: Any) -> tuple[np.ndarray, Any, np.ndarray]:
        self.check(t, q)
        J = self.jacobian(q)
        return self.torque(t, q), mem, np.array([np.linalg.det(J), conditioning(J)])

    def margin(self, t: float, q: np.ndarray) -> float:
        """cond(J) - singular_tol: crosses zero on the way into a singularity."""
        return conditioning(self.jacobian(q)) - self.singular_tol

    def singular_event(self, t: float, q: np.ndarray, mem: Any = None) -> dict[str, Any]:
        """The event, with the posture by the model's coordinate names (for DDMM and CLMM J
        is singular where sin(th2) = 0, the arm stretched or folded; paper 001 eq. 7)."""
        where = ", posture " + ", ".join(f"{n} = {v:.4g}"
                                         for n, v in zip(self.state.q_names, q, strict=True))
        return {"type": "singular", "time": float(t), "state": np.asarray(q).tolist(),
                "det_J": float(self.kernels.task_det_decoupling(q, self.zero, self.p)),
                "message": f"task Jacobian singular (cond < {self.singular_tol:g}) at "
                           f"t = {t:.4f} s{where}"}

    def check(self, t: float, q: np.ndarray) -> None:
        if self.margin(t, q) < 0:
            raise StopRun(self.singular_event(t, q))


def plan(kernels: Any, p: np.ndarray, q0: np.ndarray, task: Task, cfg: IntegratorConfig,
         limits: tuple[float, float], reach_margin: float = 0.005, singular_tol: float = 1e-3,
         clik_gain: float = 0.0) -> Plan:
    """Integrate q' = S(q) v, v from :class:`InverseKinematics`, from q0 over cfg.duration.

    The desired task is first checked against the reach (a workspace event stops the plan
    at the exact time the crack leaves it); while integrating, a terminal event stops it
    where cond(J) falls below ``singular_tol``.
    """
    ik = InverseKinematics(kernels, p, task, singular_tol, clik_gain)
    reach = check_reach(task, limits, cfg.duration, reach_margin)
    events: list[dict[str, Any]] = [] if reach is None else [reach]
    horizon = cfg.duration if reach is None else reach["time"]
    if horizon > 0.0:
        # A whole number of control periods up to the horizon (the workspace event time).
        n = max(1, int(np.ceil(horizon * cfg.control_rate - 1e-9)))
        run_cfg = replace(cfg, duration=horizon, control_rate=n / horizon,
                          feedback="continuous")
        def singular(t: float, q: np.ndarray) -> float:
            return ik.margin(t, q)

        project = holonomic.state_projector(kernels, p)  # the state is q alone
        q_start = np.asarray(q0, float) if project is None else project(q0)
        res = simulate(lambda t, q, v: kernels.null_space(q, p) @ v, ik, q_start,
                       None, run_cfg, check=ik.check, ivp_events=lambda mem: [singular],
                       on_ivp_event=ik.singular_event, project=project)
        ts = np.append(res.t, res.t_final)
        qs = np.vstack([res.x, res.x_final])
        if not res.completed:  # singular (or failed) before the horizon; keep the cause too
            events = list(res.events) + events
    else:
        ts, qs = np.array([0.0]), np.asarray(q0, float)[None, :]
    v = np.array([ik.torque(t, q) for t, q in zip(ts, qs, strict=True)])
    x = np.array([ik.output(q, ik.zero, p)[0] for q in qs])
    x_d = np.array([task.at(t)[0] for t in ts])
    det_J = np.array([kernels.task_det_decoupling(q, ik.zero, p) for q in qs])
    cond = np.array([conditioning(ik.jacobian(q)) for q in qs])
    return Plan(ts, qs, v, x, x_d, det_J, cond, events)


def drive_and_steering(rate: np.ndarray, steering: np.ndarray, radius: np.ndarray,
                       reverse: bool = True, eps: float = 1e-9
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Front-wheel rate omega [rad/s] and steering angle gamma [rad] along a motion.

    ``rate`` >= 0 and ``steering`` in (-pi, pi] are the model's observables
    ``front_wheel_rate`` and ``steering_angle``, ``radius`` its ``wheel_radius`` (each (N,)).
    With ``reverse`` the wheel may roll backwards and gamma is folded into (-pi/2, pi/2]
    with omega negated; otherwise omega >= 0. Where the wheel stands (ground speed
    |omega| r < eps) gamma is undefined (eq. 10's zero column) and is held at its nearest
    defined value.
    """
    speed = np.abs(rate) * radius
    gamma = np.asarray(steering, float)
    omega = np.asarray(rate, float)
    if reverse:
        back = np.abs(gamma) > np.pi / 2
        gamma = np.where(back, gamma - np.sign(gamma) * np.pi, gamma)
        omega = np.where(back, -omega, omega)
    idx = np.nonzero(speed > eps)[0]
    if idx.size:
        i = np.arange(len(gamma))
        pos = np.clip(np.searchsorted(idx, i), 1, max(1, idx.size - 1))
        lo, hi = idx[pos - 1], idx[np.minimum(pos, idx.size - 1)]
        gamma = gamma[np.where(np.abs(i - lo) <= np.abs(hi - i), lo, hi)]
    return omega, gamma
