"""Figures of a task-line run: the tip's path against its line (in space when the tip has a
height), the angles of the posture, |det J| and the tracking errors. Drawing only."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runtime.plots import Panel, Series, time_series  # noqa: E402


def fig_tip_path(tip: np.ndarray, line: np.ndarray, base: np.ndarray | None,
                 base_line: np.ndarray | None, title: str) -> Any:
    """The tip's path ``tip`` (N, 2 or 3) against its desired segment ``line`` (2, 2 or 3),
    with the platform point's path ``base`` (N, 2) and its segment on the ground."""
    spatial = tip.shape[1] == 3
    fig = plt.figure(figsize=(7, 6), layout="constrained")
    ax = fig.add_subplot(projection="3d") if spatial else fig.add_subplot()

    def draw(pts: np.ndarray, *args: Any, z0: bool = False, **kw: Any) -> None:
        cols = [pts[:, 0], pts[:, 1]]
        if spatial:
            cols.append(np.zeros(len(pts)) if z0 else pts[:, 2])
        ax.plot(*cols, *args, **kw)

    draw(line, "k--", lw=1.2, label="desired tip line")
    draw(tip, "-", color="tab:red", lw=1.5, label="tip")
    draw(tip[:1], "o", color="tab:red", ms=4)
    if base is not None and base_line is not None:
        draw(base_line, ":", color="0.4", lw=1.0, z0=True, label="desired base path")
        draw(base, "-", color="tab:blue", lw=1.0, z0=True, label="base point (ground)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if spatial:
        ax.set_zlabel("z (m)")
        pts = [tip, line] + ([np.c_[base, np.zeros(len(base))]] if base is not None else [])
        lo, hi = np.vstack(pts).min(0), np.vstack(pts).max(0)
        span = max(float((hi - lo).max()), 1e-3)
        mid = (lo + hi) / 2
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
        ax.set_ylim(mid[1] - span / 2, mid[1] + span / 2)
        ax.set_zlim(0.0, span)
    else:
        ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="best")
    return fig


def fig_angles(t: np.ndarray, angles: np.ndarray, names: Sequence[str], title: str,
               stop: float | None) -> Any:
    """The posture's angles (N, k) [rad], drawn in degrees."""
    series = [Series(t, np.degrees(angles[:, i]), n) for i, n in enumerate(names)]
    return time_series([Panel("angle (deg)", series)], title=title, height_per_panel=3.0,
                       markers=[] if stop is None else [(stop, "stop")])


def fig_det(t: np.ndarray, det: np.ndarray, title: str, stop: float | None) -> Any:
    """|det J| along the run (log scale)."""
    return time_series([Panel("|det J|", [Series(t, np.abs(det), "|det J|")], logy=True)],
                       title=title, height_per_panel=3.0,
                       markers=[] if stop is None else [(stop, "stop")])


def fig_errors(t: np.ndarray, tip_error: np.ndarray, line_distance: np.ndarray,
               task_error: np.ndarray, bound: float, title: str) -> Any:
    """Tip error |E - E_d|, the tip's distance from its line and the whole task error."""
    floor = 1e-16
    return time_series([Panel("error (m)", [
        Series(t, np.maximum(tip_error, floor), "tip |E - E_d|"),
        Series(t, np.maximum(line_distance, floor), "tip distance from its line"),
        Series(t, np.maximum(task_error, floor), "task |x - x_d|", {"ls": ":"}),
    ], logy=True, hlines=(bound,))], title=title, height_per_panel=3.0)


def fig_sigma(t: np.ndarray, sigma: np.ndarray, bound: float, posture_error: np.ndarray,
              title: str, stop: float | None) -> Any:
    """A redundant task: sigma_min(J) against its bound, and the null-space posture error."""
    floor = 1e-16
    return time_series([
        Panel("sigma_min(J)", [Series(t, np.maximum(sigma, floor), "sigma_min(J)")],
              logy=True, hlines=(bound,)),
        Panel("null-space posture error", [Series(t, np.maximum(posture_error, floor),
                                                  "|N W^-1 S_P^T (q_P^d - q_P)|")], logy=True),
    ], title=title, height_per_panel=3.0, markers=[] if stop is None else [(stop, "stop")])
