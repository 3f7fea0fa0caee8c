"""Run metrics of path following, one definition for single runs, batches and sweeps.

* **Settled** at an instant: |y1| < ``settle_distance`` and |v - y2d| < ``settle_speed``
  (y1 the look-ahead distance to the desired path, v the forward speed).
* **Convergence time**: the first instant from which the run stays settled to its end
  (None when it is not settled at the end or did not complete).
* **Direction**: the heading projected on the desired path's tangent at the wheel-axis
  centre, averaged over the last 20 % of the control instants: "along" if positive,
  "against" otherwise.
* **Peak torque**: the largest |tau_j| applied.

:class:`Tracker` accumulates them instant by instant over many members (the batch keeps no
trajectory) and over a single run's every instant, whatever its record keeps
(runtime/path_following/run.py, ``Reduction``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["TAIL", "Metrics", "Tracker", "direction", "settled", "tail_start"]

#: Fraction of the run after which the heading projection is averaged.
TAIL = 0.8


def settled(y1: np.ndarray, speed_error: np.ndarray, settle_distance: np.ndarray,
            settle_speed: np.ndarray) -> np.ndarray:
    """Whether each sample is within the convergence tolerances."""
    return (np.abs(y1) < settle_distance) & (np.abs(speed_error) < settle_speed)


def tail_start(n: int) -> int:
    """First of ``n`` instants over which the direction is measured."""
    return int(TAIL * n)


def direction(mean_projection: float | None) -> str | None:
    """"along" or "against" from the mean heading projection (None without samples)."""
    if mean_projection is None:
        return None
    return "along" if mean_projection > 0 else "against"


@dataclass
class Metrics:
    """The metrics of one run (None where undefined)."""

    convergence_time: float | None
    peak_torque: float | None
    final_distance_error: float | None
    final_speed_error: float | None
    mean_projection: float | None

    @property
    def direction(self) -> str | None:
        return direction(self.mean_projection)


class Tracker:
    """Metrics of N members accumulated one control instant at a time, over the rows of a
    batch (one per running member): :meth:`add` an instant to every row, :meth:`retire`
    the rows whose member stops (before adding the instant it stopped at), :meth:`keep`
    the others.

    Parameters
    ----------
    settle_distance, settle_speed : ndarray, shape (N,)
    n_steps : int
        Control instants of a complete run (the direction's tail starts at
        :func:`tail_start`).
    h : float
        Control period [s] (instant k is at k h).
    """

    def __init__(self, settle_distance: np.ndarray, settle_speed: np.ndarray, n_steps: int,
                 h: float):
        N = len(settle_distance)
        self.tail_from = tail_start(n_steps)
        self.h = h
        self.row = {
            "sd": np.asarray(settle_distance, dtype=float),
            "ss": np.asarray(settle_speed, dtype=float),
            "last_bad": np.full(N, -1),   # last instant at which the run was not settled
            "last_ok": np.zeros(N, bool),
            "peak": np.zeros(N),
            "last_y1": np.full(N, np.nan),
            "last_ev": np.full(N, np.nan),
            "proj_sum": np.zeros(N),
            "proj_cnt": np.zeros(N, int),
            "samples": np.zeros(N, int),
        }
        self.member = {k: v.copy() for k, v in self.row.items()}  # by member, once retired

    def wants_projection(self, k: int) -> bool:
        """Whether instant ``k`` is in the direction's tail."""
        return k >= self.tail_from

    def add(self, k: int, y1: np.ndarray, speed_error: np.ndarray, tau: np.ndarray,
            projection: np.ndarray | None = None) -> None:
        """Instant ``k`` of every row: y1, speed error, torques (rows, inputs) and, in the
        tail, the heading projection."""
        r = self.row
        ok = settled(y1, speed_error, r["sd"], r["ss"])
        r["last_ok"] = ok
        r["last_bad"] = np.where(ok, r["last_bad"], k)
        r["peak"] = np.maximum(r["peak"], np.max(np.abs(tau), axis=1))
        r["last_y1"], r["last_ev"] = y1, speed_error
        r["samples"] = r["samples"] + 1
        if projection is not None:
            r["proj_sum"] = r["proj_sum"] + projection
            r["proj_cnt"] = r["proj_cnt"] + 1

    def add_many(self, rows: np.ndarray, k: np.ndarray, y1: np.ndarray,
                 speed_error: np.ndarray, peak: np.ndarray, projection: np.ndarray) -> None:
        """Several instants of several rows at once, as :meth:`add` one instant at a time:
        entry j is instant ``k[j]`` of row ``rows[j]`` (grouped by row, instants increasing
        within a row) with its y1, speed error, largest |tau_j| and heading projection (used
        where the instant is in the tail)."""
        if not len(rows):
            return
        r = self.row
        ok = settled(y1, speed_error, r["sd"][rows], r["ss"][rows])
        last = np.r_[np.flatnonzero(rows[1:] != rows[:-1]), len(rows) - 1]
        r["last_ok"][rows[last]] = ok[last]
        r["last_y1"][rows[last]], r["last_ev"][rows[last]] = y1[last], speed_error[last]
        np.maximum.at(r["last_bad"], rows[~ok], k[~ok])
        np.maximum.at(r["peak"], rows, peak)
        np.add.at(r["samples"], rows, 1)
        tail = k >= self.tail_from
        np.add.at(r["proj_sum"], rows[tail], projection[tail])
        np.add.at(r["proj_cnt"], rows[tail], 1)

    def retire(self, sel: np.ndarray, members: np.ndarray) -> None:
        """The rows ``sel`` end: their metrics become those of ``members``."""
        for k, v in self.row.items():
            self.member[k][members] = v[sel]

    def keep(self, sel: np.ndarray) -> None:
        """Keep the rows ``sel``."""
        self.row = {k: v[sel] for k, v in self.row.items()}

    def result(self, i: int, completed: bool) -> Metrics:
        """The metrics of member ``i`` (retired)."""
        m = self.member
        n = int(m["samples"][i])
        ok = bool(completed and n > 0 and m["last_ok"][i])
        cnt = int(m["proj_cnt"][i])
        return Metrics(
            convergence_time=float((m["last_bad"][i] + 1) * self.h) if ok else None,
            peak_torque=float(m["peak"][i]) if n else None,
            final_distance_error=float(abs(m["last_y1"][i])) if n else None,
            final_speed_error=float(abs(m["last_ev"][i])) if n else None,
            mean_projection=float(m["proj_sum"][i] / cnt) if cnt else None,
        )
