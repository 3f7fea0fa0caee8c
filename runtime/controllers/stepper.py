"""Path following at kernel speed: the generated stepper between the decisions Python takes.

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

The NumPy backend's kernels.py has the same stepper in Python (``path_following_run``,
rendered from the same law description by templates/path_following.py.jinja): a single run
goes through it the same way, about 30 us an instant against the controller's 0.5 ms.

Used for ``method = "rk4"``, ``feedback = "sampled"`` when the stepper is generated
(:func:`available`): single runs on both backends, batches on C.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from runtime.controllers.path_following import _FIELDS, DIAG, Memory, PathFollowing, SingleRun
from runtime.integrate import IntegratorConfig, Observed, Progress, Result, Samples, StopRun
from runtime.package import layout
from runtime.paths import TWO_PI, Circle, Line, Path

__all__ = ["CALL_INSTANTS", "available", "settings", "simulate", "simulate_rows"]

#: Control instants of a single run per call into C at most (about a millisecond: Ctrl-C
#: and the progress line are seen between calls; each call's instants, all recorded into a
#: buffer of this many rows, are one block of the run's metrics).
CALL_INSTANTS = 4096


def available(K: Any, cfg: IntegratorConfig, single: bool = False) -> bool:
    """Whether runs of ``cfg`` on kernels ``K`` go through the generated stepper: a single run
    (``single``) on either backend, a batch only on C (the Python stepper takes one row at a
    time, where the array law over all rows is faster)."""
    return (hasattr(K, "path_following_run") and cfg.method == "rk4"
            and cfg.feedback == "sampled" and (single or getattr(K, "BACKEND", "") == "c"))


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
             keep_memory: bool = True, observe: Any = None) -> Result:
    """The closed loop of a one-member setup (:class:`runtime.path_following.scenario.Setup`)
    through the compiled stepper, with the result :func:`runtime.integrate.simulate` gives
    (``observe``: every instant, whatever is recorded, as there). Each call into the stepper
    records every instant it applies into a buffer of :data:`CALL_INSTANTS` rows; the block
    goes to ``observe`` and every ``record_every``-th instant of it is kept."""
    K = setup.K
    _check(K)
    cfg = setup.integrator
    h, n = cfg.control_dt, cfg.n_steps
    hsub = h / cfg.substeps
    every = max(1, cfg.record_every)
    single = SingleRun(ctrl)
    end = K.PATH_FOLLOWING_LAYOUT["stops"].index("end")
    st = layout.state(K)
    nx, nu = len(st.names), len(K.INPUTS)
    width = nx + nu + len(DIAG)
    rec = np.empty((1, min(n, CALL_INSTANTS) + 1, width))
    nrec = np.zeros(1, dtype=np.int_)
    last_buf = np.empty((1, width))
    why = np.zeros(1, dtype=np.intc)
    kk = np.zeros(1, dtype=np.int_)
    pc = np.ascontiguousarray(ctrl.rows.p, dtype=float)
    pp = np.ascontiguousarray(np.asarray(setup.p_plant, dtype=float)[None, :])
    x = np.array(setup.x0, dtype=float)[None, :].copy()
    mem = single.initial_memory()
    seen = Observed(observe)
    ks: list[np.ndarray] = []     # instants of the kept records, in runs
    kept: list[np.ndarray] = []   # their rows [x, u, diag]
    mems: list[Memory] = []
    last: tuple[int, np.ndarray, Memory] | None = None  # latest applied instant not kept
    events: list[dict[str, Any]] = []
    completed = True
    k = 0
    t = 0.0
    wall0 = time.perf_counter()
    if isinstance(progress, Progress) and progress.total is None:
        progress.total = n

    def keep(kv: np.ndarray, rows: np.ndarray, m: Memory) -> None:
        nonlocal last
        seen.add_block(Samples(kv * h, rows[:, :nx], rows[:, nx:nx + nu], rows[:, nx + nu:]))
        on = kv % every == 0
        if on.any():
            ks.append(kv[on])
            kept.append(rows[on].copy())
            mems.extend([m] * int(on.sum()))
        last = None if on[-1] else (int(kv[-1]), rows[-1].copy(), m)

    sets = settings(ctrl, mem)
    try:
        while k < n:
            a = mem.a.copy()  # C writes the memory it applies: a new Memory
            kk[0] = k
            nrec[0] = 0
            K.path_following_run(x, a, pc, pp, sets, kk, min(n, k + CALL_INSTANTS), h,
                                 cfg.substeps, 1, rec, nrec, last_buf, why)
            k1 = int(kk[0])
            if k1 > k:  # instants k .. k1 - 1 applied in C
                mem = Memory(a, mem.temps)
                keep(np.arange(k, k1), rec[0, :k1 - k], mem)
                k = k1
            t = k * h
            if progress is not None:
                progress(k / n)
            if k >= n:
                break
            if why[0] == end:  # the call's last instant, not the run's: Ctrl-C, progress
                continue
            # instant k in Python: a decision, a stop, or a test too close to call
            xk = x[0].copy()
            u, mem, diag = single.step(t, xk, mem)
            keep(np.array([k]), np.concatenate([xk, u, diag])[None, :], mem)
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
    if last is not None:  # the final instant is always recorded
        ks.append(np.array([last[0]]))
        kept.append(last[1][None, :])
        mems.append(last[2])
    data = np.vstack(kept) if kept else np.zeros((0, width))
    return Result(
        t=(np.concatenate(ks) if ks else np.zeros(0, int)).astype(float) * h,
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


def _track(K: Any, tracker: Any, y2d: np.ndarray, distance_max: float) -> np.ndarray:
    """The stepper's per-row metrics (rows, len(layout["track"])) from ``tracker``'s rows."""
    r = tracker.row
    cols = {"sd": r["sd"], "ss": r["ss"], "y2d": y2d, "dmax": np.full(len(y2d), distance_max),
            **{f: r[f] for f in ("last_bad", "last_ok", "peak", "last_y1", "last_ev",
                                 "proj_sum", "proj_cnt", "samples")}}
    return np.ascontiguousarray(np.stack([np.asarray(cols[f], dtype=float)
                                          for f in K.PATH_FOLLOWING_LAYOUT["track"]], axis=1))


def _untrack(K: Any, tracker: Any, tr: np.ndarray) -> None:
    """Write the stepper's metrics back into ``tracker``'s rows (their own dtypes)."""
    r = tracker.row
    for j, f in enumerate(K.PATH_FOLLOWING_LAYOUT["track"]):
        if f in r and f not in ("sd", "ss"):
            r[f] = tr[:, j].astype(r[f].dtype)


def simulate_rows(ctrl: PathFollowing, mem: Memory, X: np.ndarray, P: np.ndarray,
                  y2d: np.ndarray, tracker: Any, cfg: IntegratorConfig, distance_max: float,
                  record: bool, same_p: bool, threads: int | None = None) -> dict[str, Any]:
    """The batch of :func:`runtime.batch.simulate_batch` through the compiled stepper: every
    row advanced in C between its decisions (lane blocks of rows, split over ``threads``),
    each decision instant taken in Python for the rows that meet it at that instant
    (:meth:`PathFollowing.step` on those rows, the batch's monitor, distance and finiteness
    stops). The metrics of the instants C applies are accumulated in C (the stepper's
    ``track``, runtime/metrics.py:Tracker's rules, and its distance bound: a row beyond
    ``distance_max`` stops as ``far``), those of the instants Python takes in ``tracker``.

    Returns per member: ``completed``, ``steps``, ``t_final``, ``x_final``, ``n_tmp``,
    ``events`` and, with ``record``, ``recs`` (instants, states, torques).
    """
    from runtime.paths import project

    K = ctrl.K
    _check(K)
    stops_of = K.PATH_FOLLOWING_LAYOUT["stops"]
    FULL, FAR = stops_of.index("full"), stops_of.index("far")
    st = layout.state(K)
    obs = layout.Observables(K)
    h, n = cfg.control_dt, cfg.n_steps
    hsub = h / cfg.substeps
    N = len(X)
    nx, nu = X.shape[1], len(K.INPUTS)
    width = nx + nu + len(DIAG)
    out: dict[str, Any] = {
        "completed": np.ones(N, bool), "steps": np.zeros(N, int), "t_final": np.zeros(N),
        "x_final": X.copy(), "n_tmp": np.zeros(N, int), "events": [None] * N,
        "recs": [([], [], []) for _ in range(N)] if record else None}
    rows = np.arange(N)
    krow = np.zeros(N, dtype=np.int_)
    X = np.ascontiguousarray(X, dtype=float)
    P = np.ascontiguousarray(P, dtype=float)
    W = int(max(16, min(4096, 4_000_000 // max(1, N * width))))

    def stop(sel: np.ndarray, n_steps: Any, t: Any, x: np.ndarray,
             evs: list[dict[str, Any]] | None, ntmp: np.ndarray) -> None:
        i = rows[sel]
        out["steps"][i], out["t_final"][i], out["x_final"][i] = n_steps, t, x
        out["n_tmp"][i] = ntmp
        tracker.retire(sel, i)
        if evs is not None:
            out["completed"][i] = False
            for j, ev in zip(i, evs, strict=True):
                out["events"][j] = ev

    def diverged(t: float, y1: float) -> dict[str, Any]:
        return {"type": "diverged", "time": t,
                "message": f"diverged: |y1| = {abs(y1):.3g} m > {distance_max} m"}

    def plant_obs(x: np.ndarray, p: np.ndarray) -> layout.Values:
        q, eta = (np.ascontiguousarray(v) for v in st.split(x))
        return obs(q, eta, p)

    def projection(m: Memory, sel: np.ndarray, ob: layout.Values) -> np.ndarray:
        _, tgx, tgy = project(m.dk[sel], m.da[sel], m.db[sel], m.dc[sel], m.dd[sel],
                              *ob.point("axle"))
        phi = ob["heading"]
        return tgx * np.cos(phi) + tgy * np.sin(phi)

    while len(rows):
        nr = len(rows)
        a = np.ascontiguousarray(mem.a).copy()
        k0 = krow.copy()
        rec = np.empty((nr, W, width)) if record else None
        nrec = np.zeros(nr, dtype=np.int_)
        why = np.zeros(nr, dtype=np.intc)
        pc = np.ascontiguousarray(ctrl.rows.p, dtype=float)
        tr = _track(K, tracker, y2d, distance_max)
        K.path_following_run(X, a, pc, P, settings(ctrl, mem), krow, n, h, cfg.substeps, 1,
                             rec, nrec, None, why, track=tr, tail_from=tracker.tail_from,
                             threads=threads)
        _untrack(K, tracker, tr)
        mem = Memory(a, mem.temps)
        if record:  # the instants applied in C
            for j in np.flatnonzero(nrec):
                r_ = out["recs"][rows[j]]
                r_[0].extend((np.arange(k0[j], k0[j] + nrec[j]) * h).tolist())
                r_[1].extend(rec[j, :nrec[j], :nx].copy())
                r_[2].extend(rec[j, :nrec[j], nx:nx + nu].copy())
        done = np.zeros(nr, bool)   # rows that end in this pass
        far = np.flatnonzero(why == FAR)  # counted and recorded at krow, not applied
        if len(far):
            t_far = krow[far] * h
            y1_far = tr[far, K.PATH_FOLLOWING_LAYOUT["track"].index("last_y1")]
            stop(far, krow[far] + 1, t_far, X[far],
                 [diverged(float(t), float(y)) for t, y in zip(t_far, y1_far, strict=True)],
                 mem.n_temporary[far])
            done[far] = True
        end = ~done & (krow >= n)
        if end.any():
            sel = np.flatnonzero(end)
            stop(sel, n, n * h, X[sel], None, mem.n_temporary[sel])
            done |= end
        # -- the instants Python takes: every pending row at its own instant, in one call
        # (the controller's decisions and torques do not depend on t, its events take each
        # row's)
        sel = np.flatnonzero(~done & (why != FULL))
        if len(sel):
            ks = krow[sel]
            ts = ks * h
            sub = ctrl.subset(sel)
            before = mem.keep(sel)
            U, new, sample, stops = sub.step(ts, X[sel], before)
            ok = np.ones(len(sel), bool)
            if stops:
                loc = np.fromiter(stops, int, len(stops))
                ok[loc] = False
                stop(sel[loc], ks[loc], ts[loc], X[sel[loc]], [stops[i] for i in loc],
                     new.n_temporary[loc])
                done[sel[loc]] = True
            ob = sample.obs if same_p else plant_obs(X[sel], P[sel])
            proj = np.zeros(len(sel))  # used where the instant is in the tail (add_many)
            if (ks >= tracker.tail_from).any():
                proj = projection(new, np.arange(len(sel)), ob)
            y1 = sample.y1
            tracker.add_many(sel[ok], ks[ok], y1[ok], (ob["forward_speed"] - y2d[sel])[ok],
                             np.max(np.abs(U), axis=1)[ok], proj[ok])
            if record:
                for jj in np.flatnonzero(ok):
                    r_ = out["recs"][rows[sel[jj]]]
                    r_[0].append(ks[jj] * h)
                    r_[1].append(X[sel[jj]].copy())
                    r_[2].append(U[jj].copy())
            far_k = ok & ~(np.abs(y1) <= distance_max)
            if far_k.any():
                loc = np.flatnonzero(far_k)
                stop(sel[loc], ks[loc] + 1, ts[loc], X[sel[loc]],
                     [diverged(float(ts[i]), y1[i]) for i in loc], new.n_temporary[loc])
                done[sel[loc]] = True
                ok &= ~far_k
            mem.a[:, sel] = new.a
            mem.active = None
            for jj, i in enumerate(sel):
                mem.temps[i] = new.temps[jj]
            go = sel[ok]
            if len(go):
                xn = K.rk4_forward_dynamics_batch(X[go], U[ok], P[go], hsub, cfg.substeps)
                fin = np.isfinite(xn).all(axis=1)
                if not fin.all():
                    bad = go[~fin]
                    tb = krow[bad] * h + h
                    stop(bad, krow[bad] + 1, tb, X[bad],
                         [{"type": "integration_failure", "time": float(t),
                           "message": "state became non-finite"} for t in tb],
                         mem.n_temporary[bad])
                    done[bad] = True
                X[go[fin]] = xn[fin]
                krow[go[fin]] += 1
                end_now = go[fin][krow[go[fin]] >= n]
                if len(end_now):
                    stop(end_now, n, n * h, X[end_now], None, mem.n_temporary[end_now])
                    done[end_now] = True
        if done.any():
            keep = np.flatnonzero(~done)
            ctrl.keep(keep)
            tracker.keep(keep)
            mem = mem.keep(keep)
            rows, X, P, y2d, krow = rows[keep], X[keep], P[keep], y2d[keep], krow[keep]
            X = np.ascontiguousarray(X)
    return out
