"""Time integration of a plant under sampled-data (or continuous) feedback.

Two integrators, chosen in the scenario's ``[integrator]`` table:

* ``method = "rk4"``: classical fixed-step Runge-Kutta; the control is computed at the
  control rate and held over the control period (zero-order hold), which is split into
  ``substeps`` RK4 steps. Fast and deterministic: the reference for batched runs.
* ``method = "RK45" | "DOP853" | "Radau" | "BDF" | "LSODA" | "RK23"``: SciPy ``solve_ivp``
  over each control period, with tolerances ``rtol``/``atol``, optional ``max_step`` and
  terminal events (e.g. the decoupling matrix becoming singular inside a period).

``feedback = "continuous"`` re-evaluates the control law at every right-hand-side call (the
controller's discrete memory is still updated only at the control instants); it is what the
"input-output linearization really linearizes" test uses.

The loop (:func:`simulate`) is generic: a plant ``f(t, x, u) -> xdot`` and a controller with
``step(t, x, mem) -> (u, mem, diag)`` (a pure function of state and controller memory) and,
for continuous feedback, ``torque(t, x, mem) -> u``. A controller or event stops the run
cleanly by raising :class:`StopRun` with an event dict.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from runtime.config import Field, check_table

__all__ = [
    "INTEGRATOR_SCHEMA",
    "IntegratorConfig",
    "OBSERVE_BLOCK",
    "Observed",
    "Result",
    "Samples",
    "StopRun",
    "Progress",
    "parse_integrator",
    "rk4_step",
    "simulate",
]

SOLVE_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")

#: Schema of the ``[integrator]`` table (shared by all experiments).
INTEGRATOR_SCHEMA = {
    "method": Field(str, required=False, default="rk4", choices=("rk4",) + SOLVE_IVP_METHODS,
                    doc="integrator"),
    "duration": Field(float, bound="positive", doc="simulated time [s]"),
    "control_rate": Field(float, required=False, default=1000.0, bound="positive",
                          doc="control rate [Hz]"),
    "substeps": Field(int, required=False, default=1, bound="positive",
                      doc="RK4 steps per control period"),
    "rtol": Field(float, required=False, default=1e-8, bound="positive"),
    "atol": Field(float, required=False, default=1e-10, bound="positive"),
    "max_step": Field(float, required=False, default=math.inf, bound="positive",
                      doc="solve_ivp maximum step [s]"),
    "feedback": Field(str, required=False, default="sampled", choices=("sampled", "continuous"),
                      doc="control held over a period, or re-evaluated continuously"),
    "record_every": Field(int, required=False, default=1, bound="positive",
                          doc="keep every k-th control instant in memory (and the last); "
                              "runtime.sim raises it to bound the memory of long runs"),
}


@dataclass(frozen=True)
class IntegratorConfig:
    """Integrator settings (see :data:`INTEGRATOR_SCHEMA`)."""

    duration: float
    method: str = "rk4"
    control_rate: float = 1000.0
    substeps: int = 1
    rtol: float = 1e-8
    atol: float = 1e-10
    max_step: float = math.inf
    feedback: str = "sampled"
    record_every: int = 1

    @property
    def control_dt(self) -> float:
        """Control period [s]."""
        return 1.0 / self.control_rate

    @property
    def n_steps(self) -> int:
        """Number of control periods in the horizon."""
        return int(round(self.duration * self.control_rate))

    def summary(self, recorded: int) -> dict[str, Any]:
        """What a run's ``summary.json`` says of its integration and record: the method,
        rates, every how many control instants a sample was kept (``record_every``) and how
        many were (``recorded_samples``); the metrics saw every instant."""
        return {"method": self.method, "control_rate": self.control_rate,
                "substeps": self.substeps, "feedback": self.feedback,
                "record_every": self.record_every, "recorded_samples": int(recorded)}


def parse_integrator(table: dict[str, Any], where: str = "integrator") -> IntegratorConfig:
    """Validate an ``[integrator]`` table and return an :class:`IntegratorConfig`."""
    return IntegratorConfig(**check_table(table, INTEGRATOR_SCHEMA, where))


class StopRun(Exception):
    """Raised by a controller or event check to end a run cleanly.

    Parameters
    ----------
    event : dict
        What happened (``type``, ``time``, ``state``, ...); goes into ``summary.json``.
    """

    def __init__(self, event: dict[str, Any]):
        super().__init__(event.get("message", event.get("type", "stop")))
        self.event = event


class Controller(Protocol):
    """What :func:`simulate` needs from a controller."""

    def step(self, t: float, x: np.ndarray, mem: Any) -> tuple[np.ndarray, Any, np.ndarray]:
        """Control at a sample instant: (input u, new memory, diagnostics vector)."""
        ...


Plant = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


def rk4_step(f: Callable[[float, np.ndarray], np.ndarray], t: float, x: np.ndarray,
             h: float) -> np.ndarray:
    """One classical RK4 step of ``x' = f(t, x)``.

    Parameters
    ----------
    f : callable
        Right-hand side ``f(t, x)``; ``x`` may carry leading batch axes.
    t : float
    x : numpy.ndarray, shape (..., n)
    h : float
        Step [s].
    """
    k1 = f(t, x)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2)
    k4 = f(t + h, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


class Progress:
    """A percentage with rate and ETA on stderr for long runs (silent unless ``enabled``).

    On a terminal one line is rewritten in place every 5 %; into a log, a line every 25 %.
    ``total`` (control steps; :func:`simulate` sets it) adds the rate in steps per second.
    """

    def __init__(self, label: str, enabled: bool = True, every: float = 0.05,
                 total: int | None = None):
        self.label = label
        self.enabled = enabled and sys.stderr is not None
        self.tty = self.enabled and sys.stderr.isatty()
        self.every = every if self.tty else max(every, 0.25)
        self.total = total
        self._next = 0.0
        self._t0 = time.perf_counter()

    def line(self, fraction: float) -> str:
        """``label:  45.0%  (2.1 s wall, 9,500 steps/s, ETA 2.6 s)``."""
        elapsed = time.perf_counter() - self._t0
        parts = [f"{elapsed:.1f} s wall"]
        if self.total and elapsed > 0 and fraction >= 0.01:
            parts.append(f"{fraction * self.total / elapsed:,.0f} steps/s")
        if 0.01 <= fraction < 1:
            parts.append(f"ETA {elapsed * (1 - fraction) / fraction:.1f} s")
        return f"{self.label}: {100 * fraction:5.1f}%  ({', '.join(parts)})"

    def __call__(self, fraction: float) -> None:
        """Report progress ``fraction`` in [0, 1]."""
        if not self.enabled or fraction < self._next:
            return
        self._next = fraction + self.every
        line = self.line(fraction)
        sys.stderr.write(f"\r{line}" if self.tty else f"{line}\n")
        if fraction >= 1.0 and self.tty:
            sys.stderr.write("\n")
        sys.stderr.flush()

    def close(self) -> None:
        """End the line."""
        if self.tty and self._next <= 1.0:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self._next = 2.0


@dataclass(frozen=True)
class Samples:
    """Control instants as arrays: times (N,), states (N, n), inputs (N, m), diagnostics
    (N, k); what an ``observe`` callback of :func:`simulate` receives, every instant once
    and in order, whatever is recorded."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    diag: np.ndarray


#: Control instants an ``observe`` callback receives at a time (the last block shorter).
OBSERVE_BLOCK = 4096


class Observed:
    """Every control instant of a run handed to ``observe`` in blocks of
    :data:`OBSERVE_BLOCK` (:meth:`add` one instant, :meth:`add_block` several,
    :meth:`flush` at the end); ``observe`` None: nothing is kept."""

    def __init__(self, observe: Callable[[Samples], None] | None):
        self.observe = observe
        self.rows: list[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = []

    def add(self, t: float, x: np.ndarray, u: np.ndarray, diag: np.ndarray) -> None:
        """One instant."""
        if self.observe is None:
            return
        self.rows.append((t, np.array(x, float), np.array(u, float),
                          np.atleast_1d(np.array(diag, float))))
        if len(self.rows) >= OBSERVE_BLOCK:
            self.flush()

    def add_block(self, block: Samples) -> None:
        """Several instants (after those added one at a time so far)."""
        if self.observe is None or not len(block.t):
            return
        self.flush()
        self.observe(block)

    def flush(self) -> None:
        """Hand over the instants added one at a time."""
        if self.observe is None or not self.rows:
            return
        t, x, u, d = zip(*self.rows, strict=True)
        self.rows = []
        self.observe(Samples(np.array(t), np.array(x), np.array(u), np.array(d)))


@dataclass
class Result:
    """What :func:`simulate` returns.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Control instants at which a sample was recorded.
    x : ndarray, shape (N, n)
        State at those instants.
    u : ndarray, shape (N, m)
        Input applied from each instant on.
    diag : ndarray, shape (N, k)
        Controller diagnostics at each instant.
    mem : list
        Controller memory after each instant's decision (``keep_memory=True`` only).
    x_final, t_final
        State and time where the run ended.
    completed : bool
        False if a :class:`StopRun`, an integration failure or Ctrl-C ended it early.
    events : list of dict
    wall_time : float
        Wall-clock seconds spent in the loop.
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    diag: np.ndarray
    x_final: np.ndarray
    t_final: float
    completed: bool
    events: list[dict[str, Any]] = field(default_factory=list)
    mem: list[Any] = field(default_factory=list)
    wall_time: float = 0.0


def _held(plant: Plant, u: np.ndarray) -> Callable[[float, np.ndarray], np.ndarray]:
    """Right-hand side with the input held (zero-order hold)."""

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        return plant(t, x, u)

    return rhs


def _continuous(plant: Plant, controller: Any, mem: Any) -> Callable[[float, np.ndarray],
                                                                     np.ndarray]:
    """Right-hand side with the control law re-evaluated (memory held)."""

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        return plant(t, x, controller.torque(t, x, mem))

    return rhs


#: Right-hand-side evaluations one control period may take in solve_ivp before the run is
#: stopped as stiff (a normal period takes tens; DOP853 spends 12 a step).
MAX_RHS_PER_PERIOD = 20_000


def stiffness_guard(rhs: Callable[[float, np.ndarray], np.ndarray], t0: float,
                    method: str) -> Callable[[float, np.ndarray], np.ndarray]:
    """``rhs`` counting its calls: past :data:`MAX_RHS_PER_PERIOD` in one control period the
    step size has collapsed (a stiff blow-up: a gain or stiffness too large for an explicit
    method), and the run stops with a one-line ``stiff`` event instead of hanging."""
    calls = 0

    def guarded(t: float, x: np.ndarray) -> np.ndarray:
        nonlocal calls
        calls += 1
        if calls > MAX_RHS_PER_PERIOD:
            raise StopRun({"type": "stiff", "time": t0, "state": x, "message":
                           f"the integrator ({method}) needed over {MAX_RHS_PER_PERIOD:,} "
                           f"right-hand-side evaluations in the control period at t = "
                           f"{t0:.6g} s: the system is stiff or blowing up (lower the "
                           "largest gain or stiffness, or use integrator.method = \"Radau\")"})
        return rhs(t, x)

    return guarded


def _advance_ivp(rhs: Callable[[float, np.ndarray], np.ndarray], t0: float, x0: np.ndarray,
                 h: float, cfg: IntegratorConfig,
                 events: Sequence[Callable[[float, np.ndarray], float]]) -> tuple[Any, np.ndarray]:
    from scipy.integrate import solve_ivp

    for ev in events:
        ev.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(stiffness_guard(rhs, t0, cfg.method), (t0, t0 + h), x0, method=cfg.method,
                    rtol=cfg.rtol, atol=cfg.atol, max_step=cfg.max_step,
                    events=list(events) or None)
    return sol, sol.y[:, -1]


def simulate(
    plant: Plant,
    controller: Controller,
    x0: np.ndarray,
    mem0: Any,
    cfg: IntegratorConfig,
    *,
    t0: float = 0.0,
    check: Callable[[float, np.ndarray], None] | None = None,
    ivp_events: Callable[[Any], Sequence[Callable[[float, np.ndarray], float]]] | None = None,
    on_ivp_event: Callable[[float, np.ndarray, Any], dict[str, Any]] | None = None,
    progress: Callable[[float], None] | None = None,
    keep_memory: bool = False,
    advance: Callable[[np.ndarray, np.ndarray, float, int], np.ndarray] | None = None,
    observe: Callable[[Samples], None] | None = None,
    project: Callable[[np.ndarray], np.ndarray] | None = None,
) -> Result:
    """Integrate ``plant`` under ``controller`` over ``cfg.duration``.

    Parameters
    ----------
    plant : callable
        ``plant(t, x, u) -> xdot``.
    controller : object
        ``controller.step(t, x, mem) -> (u, mem, diag)`` at each control instant; for
        ``cfg.feedback == "continuous"`` also ``controller.torque(t, x, mem) -> u``.
        Either may raise :class:`StopRun`.
    x0 : ndarray, shape (n,)
    mem0 : object
        Initial controller memory.
    cfg : IntegratorConfig
    t0 : float
        Start time [s].
    check : callable, optional
        ``check(t, x)`` after every control period; raises :class:`StopRun` to stop.
    ivp_events : callable, optional
        ``ivp_events(mem) -> [g(t, x), ...]`` terminal event functions for ``solve_ivp``.
    on_ivp_event : callable, optional
        ``on_ivp_event(t, x, mem) -> event dict`` when one of them fires.
    progress : callable, optional
        Called with the completed fraction.
    keep_memory : bool
        Keep the controller memory of every (recorded) instant in ``Result.mem``.
    advance : callable, optional
        ``advance(x, u, h, substeps) -> x_next``: the ``substeps`` RK4 steps of ``h`` with
        ``u`` held done in one call (the compiled stepper of the C backend); used for
        ``method = "rk4"`` with sampled feedback instead of calling ``plant`` 4x a step.
    observe : callable, optional
        ``observe(samples)`` with every control instant applied, in order, in blocks
        (:class:`Samples`; :class:`Observed`), whatever ``cfg.record_every`` keeps: what a
        run's metrics are computed from, so that thinning the record thins only the
        trajectory.

    Returns
    -------
    Result
        Samples at the control instants (every ``cfg.record_every``-th one and the last;
        the last state is ``x_final``); ``completed`` is False when the run was stopped.
    """
    h = cfg.control_dt
    n = cfg.n_steps
    x = np.array(x0, dtype=float)
    mem = mem0
    ts: list[float] = []
    xs: list[np.ndarray] = []
    us: list[np.ndarray] = []
    ds: list[np.ndarray] = []
    mems: list[Any] = []
    events: list[dict[str, Any]] = []
    completed = True
    t = t0
    wall0 = time.perf_counter()
    hsub = h / cfg.substeps
    every = max(1, cfg.record_every)
    last: tuple[Any, ...] | None = None  # the latest instant not recorded (decimation)
    if isinstance(progress, Progress) and progress.total is None:
        progress.total = n
    seen = Observed(observe)

    def record(t, x, u, diag, mem) -> None:
        ts.append(t)
        xs.append(x)
        us.append(u)
        ds.append(diag)
        if keep_memory:
            mems.append(mem)

    try:
        for k in range(n):
            t = t0 + k * h
            u, mem, diag = controller.step(t, x, mem)
            seen.add(t, x, u, diag)
            if k % every == 0:
                record(t, x, u, diag, mem)
                last = None
            else:
                last = (t, x, u, diag, mem)
            rhs = (_continuous(plant, controller, mem) if cfg.feedback == "continuous"
                   else _held(plant, u))
            if cfg.method == "rk4" and advance is not None and cfg.feedback == "sampled":
                xn = advance(x, u, hsub, cfg.substeps)
            elif cfg.method == "rk4":
                xn = x
                for j in range(cfg.substeps):
                    xn = rk4_step(rhs, t + j * hsub, xn, hsub)
            else:
                evs = list(ivp_events(mem)) if ivp_events is not None else []
                sol, xn = _advance_ivp(rhs, t, x, h, cfg, evs)
                if sol.status == -1:
                    raise StopRun({"type": "integration_failure", "time": t,
                                   "state": x, "message": sol.message})
                if sol.status == 1:
                    te = next(float(e[0]) for e in sol.t_events if len(e))
                    xe = next(np.asarray(e[0]) for e in sol.y_events if len(e))
                    ev = (on_ivp_event(te, xe, mem) if on_ivp_event is not None
                          else {"type": "event", "time": te, "state": xe})
                    x, t = xe, te
                    raise StopRun(ev)
            if not np.all(np.isfinite(xn)):
                raise StopRun({"type": "integration_failure", "time": t + h, "state": x,
                               "message": "state became non-finite"})
            x = xn if project is None else project(xn)
            t = t0 + (k + 1) * h
            if check is not None:
                check(t, x)
            if progress is not None:
                progress((k + 1) / n)
    except StopRun as stop:
        completed = False
        events.append(stop.event)
    except KeyboardInterrupt:
        completed = False
        events.append({"type": "interrupted", "time": t, "state": x,
                       "message": "interrupted by the user (Ctrl-C)"})
    if last is not None:  # the final instant is always recorded
        record(*last)
    seen.flush()
    wall = time.perf_counter() - wall0
    m = len(us[0]) if us else 0
    return Result(
        t=np.array(ts),
        x=np.array(xs).reshape(len(xs), len(x0)),
        u=np.array(us).reshape(len(us), m),
        diag=np.array(ds).reshape(len(ds), -1) if ds else np.zeros((0, 0)),
        x_final=x,
        t_final=t,
        completed=completed,
        events=events,
        mem=mems,
        wall_time=wall,
    )
