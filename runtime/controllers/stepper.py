"""Path following at kernel speed: the compiled stepper between the decisions Python takes.

The C backend of a model with the generated path-following law (derive/emit/law.py) has
``path_following_run`` (kernels.c, "Path-following stepper"): it advances rows through
control instants with the continuous part of the law, the plant's RK4 and the recording in
C, and stops a row at the first instant at which :class:`PathFollowing` has, or might have,
a decision to take -- a segment end, the temporary path's hand-back, the generator's trigger,
a2's turning side, a monitor code other than "ok", the torque bound, a non-finite state --
without applying it. :func:`simulate` then takes that instant in Python, exactly as
:func:`runtime.integrate.simulate` does (``SingleRun.step``, the same stop events), and hands
the row back to C. The C tests stop early by a relative margin (``PF_MARGIN``) so a decision
is never missed for a rounding difference; an instant stopped early for nothing costs one
Python instant. The records (every ``record_every``-th instant and the last) go into one
caller-owned buffer, in instant order, whether C or Python took the instant.

Used for ``method = "rk4"``, ``feedback = "sampled"`` on the C backend when the stepper is
built (:func:`available`); the NumPy backend runs the Python loop.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from runtime import layout
from runtime.controllers.path_following import _FIELDS, DIAG, Memory, PathFollowing, SingleRun
from runtime.integrate import IntegratorConfig, Progress, Result, StopRun
from runtime.paths import TWO_PI, Circle, Line, Path

__all__ = ["available", "settings", "simulate"]


def available(K: Any, cfg: IntegratorConfig) -> bool:
    """Whether runs of ``cfg`` on kernels ``K`` go through the compiled stepper."""
    return (hasattr(K, "path_following_run") and cfg.method == "rk4"
            and cfg.feedback == "sampled")


def _check(K: Any) -> None:
    lay = K.PATH_FOLLOWING_LAYOUT
    if lay["memory"] != _FIELDS or lay["diag"] != DIAG:
        raise RuntimeError("the compiled path-following stepper does not match the runtime's "
                           "memory fields or diagnostics (run `make derive`)")


def segment_end(path: Path, segment: int) -> tuple[float, ...]:
    """The stepper's end test of segment ``segment``: (kind, end1..end7) (derive/emit/law.py,
    SETTINGS; runtime/paths.py:Segment.progress). Kind 0 when it never ends: the last
    segment, or an arc of a whole turn or more."""
    if segment >= len(path) - 1:
        return (0.0,) * 8
    seg = path.segments[segment]
    prim = seg.primitive
    if isinstance(prim, Line):
        return (1.0, prim.x, prim.y, prim.dx, prim.dy, prim.abscissa(*seg.start), 0.0,
                seg.length)
    assert isinstance(prim, Circle)
    sweep = seg.length / prim.R
    if not math.isfinite(sweep) or sweep >= TWO_PI:
        return (0.0,) * 8
    return (2.0, prim.xf, prim.yf, prim.sense, prim.angle_of(*seg.start),
            0.5 * (TWO_PI - sweep), prim.R, seg.length)


def settings(ctrl: PathFollowing, mem: Memory) -> np.ndarray:
    """The stepper's per-row settings (rows, len(SETTINGS)) for the rows of ``ctrl`` in the
    order of the compiled layout."""
    names = ctrl.K.PATH_FOLLOWING_LAYOUT["settings"]
    r = ctrl.rows
    n = len(ctrl)
    cols = {"k1": r.k1, "k2": r.k2, "k3": r.k3, "y2d": r.speed, "a1_min": r.a1_min,
            "gen": r.gen.astype(float), "mod": r.mod.astype(float), "hand_back": r.hand_back,
            "cond_max": r.cond_max, "factor_min": r.factor_min, "torque_max": r.torque_max}
    ends = np.zeros((n, 8))
    for i in np.flatnonzero(r.multi):
        ends[i] = segment_end(ctrl.members[r.member[i]].path, int(mem.segment[i]))
    for j, name in enumerate(("end_kind", *(f"end{i}" for i in range(1, 8)))):
        cols[name] = ends[:, j]
    out = np.empty((n, len(names)))
    for j, name in enumerate(names):
        out[:, j] = cols[name]
    return out


def simulate(setup: Any, ctrl: PathFollowing, progress: Any = None,
             keep_memory: bool = True) -> Result:
    """The closed loop of a one-member setup (:class:`runtime.path_following.scenario.Setup`)
    through the compiled stepper, with the result :func:`runtime.integrate.simulate` gives."""
    K = setup.K
    _check(K)
    cfg = setup.integrator
    h, n = cfg.control_dt, cfg.n_steps
    hsub = h / cfg.substeps
    every = max(1, cfg.record_every)
    single = SingleRun(ctrl)
    st = layout.state(K)
    nx, nu = len(st.names), len(K.INPUTS)
    width = nx + nu + len(DIAG)
    cap = n // every + 2
    rec = np.empty((1, cap, width))
    nrec = np.zeros(1, dtype=np.int_)
    last_buf = np.empty((1, width))
    why = np.zeros(1, dtype=np.intc)
    kk = np.zeros(1, dtype=np.int_)
    pc = np.ascontiguousarray(ctrl.rows.p, dtype=float)
    pp = np.ascontiguousarray(np.asarray(setup.p_plant, dtype=float)[None, :])
    x = np.array(setup.x0, dtype=float)[None, :].copy()
    mem = single.initial_memory()
    ks: list[int] = []            # instant of every record
    mems: list[Memory] = []
    last: tuple[int, np.ndarray, Memory] | None = None  # latest applied instant not recorded
    events: list[dict[str, Any]] = []
    completed = True
    k = 0
    t = 0.0
    wall0 = time.perf_counter()
    if isinstance(progress, Progress) and progress.total is None:
        progress.total = n
    sets = settings(ctrl, mem)
    try:
        while k < n:
            a = mem.a.copy()  # C writes the memory it applies: a new Memory
            kk[0] = k
            n0 = int(nrec[0])
            K.path_following_run(x, a, pc, pp, sets, kk, n, h, cfg.substeps, every, rec, nrec,
                                 last_buf, why)
            k1 = int(kk[0])
            if k1 > k:  # instants k .. k1 - 1 applied in C
                mem = Memory(a, mem.temps)
                first = -(-k // every) * every
                ks.extend(range(first, k1, every))
                mems.extend([mem] * (int(nrec[0]) - n0))
                last = None if (k1 - 1) % every == 0 else (k1 - 1, last_buf[0].copy(), mem)
                k = k1
            t = k * h
            if progress is not None:
                progress(k / n)
            if k >= n:
                break
            # instant k in Python: a decision, a stop, or a test too close to call
            xk = x[0].copy()
            u, mem, diag = single.step(t, xk, mem)
            row = np.concatenate([xk, u, diag])
            if k % every == 0:
                rec[0, nrec[0]] = row
                nrec[0] += 1
                ks.append(k)
                mems.append(mem)
                last = None
            else:
                last = (k, row, mem)
            xn = setup.advance(xk, u, hsub, cfg.substeps)
            if not np.all(np.isfinite(xn)):
                raise StopRun({"type": "integration_failure", "time": t + h, "state": xk,
                               "message": "state became non-finite"})
            x[0] = xn
            k += 1
            t = k * h
            sets = settings(ctrl, mem)
    except StopRun as stop:
        completed = False
        events.append(stop.event)
    except KeyboardInterrupt:
        completed = False
        events.append({"type": "interrupted", "time": t, "state": x[0].copy(),
                       "message": "interrupted by the user (Ctrl-C)"})
    m = int(nrec[0])
    data = rec[0, :m]
    if last is not None:  # the final instant is always recorded
        data = np.vstack([data, last[1][None, :]])
        ks.append(last[0])
        mems.append(last[2])
    return Result(
        t=np.array(ks, dtype=float) * h,
        x=data[:, :nx].copy(),
        u=data[:, nx:nx + nu].copy(),
        diag=data[:, nx + nu:].copy() if len(data) else np.zeros((0, 0)),
        x_final=x[0].copy(),
        t_final=t,
        completed=completed,
        events=events,
        mem=mems if keep_memory else [],
        wall_time=time.perf_counter() - wall0,
    )
