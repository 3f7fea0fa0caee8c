"""Figures of paper 001 section 6: paths (Fig. 3), snapshots (Fig. 4-5), torques (Fig. 6-7).

Drawing only, from the model's point and scalar observables (runtime/package/layout.py): the arm
shoulder F - elbow - tip E; the platform as the 0.5 m x 0.3 m plate that J0 = 1.417 kg m^2
implies (derive/models/ddmm.py; a drawing constant) centred at ``platform_com`` and turned by
``heading``; wheels 2 ``wheel_radius`` long at ``wheel_left`` / ``wheel_right`` where the
model declares them, else at the plate's sides beside the ``axle`` (drawing), and a wheel
steered by gamma at ``front_wheel`` where declared.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runtime.crack_sealing.planner import E, F  # noqa: E402
from runtime.package import layout  # noqa: E402
from runtime.plots import Panel, Series, time_series, write_gif  # noqa: E402

PLATE = (0.5, 0.3)  # drawn plate length and width [m]
WHEEL_WIDTH = 0.04  # drawn wheel width [m]


def _rect(centre: np.ndarray, angle: float, length: float, width: float) -> np.ndarray:
    """Corners (5, 2) of a rectangle (closed polygon)."""
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s], [s, c]])
    pts = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1], [1, 1]]) * [length / 2, width / 2]
    return centre + pts @ R.T


def robot_lines(K: Any, p: np.ndarray, q: np.ndarray, gamma: float = 0.0) -> dict[str, Any]:
    """Polylines of the posture q: plate, wheels, arm; and the points G, F, E."""
    obs = layout.Observables(K)
    obs.require("heading", "axle", "platform_com", "shoulder", "elbow", "tip", "wheel_radius")
    v = obs(q, np.zeros(len(layout.state(K).eta_names)), p)

    def pt(name: str) -> np.ndarray:
        return np.array([float(c) for c in v.point(name)])

    phi, length = float(v["heading"]), 2 * float(v["wheel_radius"])
    G, F, E = pt("axle"), pt("shoulder"), pt("tip")
    plate = _rect(pt("platform_com"), phi, *PLATE)
    if "wheel_left" in obs.names and "wheel_right" in obs.names:
        centres = [pt("wheel_left"), pt("wheel_right")]
    else:
        n = np.array([-np.sin(phi), np.cos(phi)])
        centres = [G + s * PLATE[1] / 2 * n for s in (1, -1)]
    wheels = [_rect(c, phi, length, WHEEL_WIDTH) for c in centres]
    if "front_wheel" in obs.names:
        wheels.append(_rect(pt("front_wheel"), phi + gamma, length, WHEEL_WIDTH))
    return {"plate": plate, "wheels": wheels, "arm": np.array([F, pt("elbow"), E]), "G": G,
            "F": F, "E": E}


def draw_robot(ax: Any, K: Any, p: np.ndarray, q: np.ndarray, gamma: float = 0.0,
               alpha: float = 1.0) -> list[Any]:
    """Draw one posture on ``ax``; returns the artists."""
    g = robot_lines(K, p, q, gamma)
    arts = [ax.plot(*g["plate"].T, color="0.35", lw=1.0, alpha=alpha)[0]]
    arts += [ax.fill(*w.T, color="0.1", alpha=alpha)[0] for w in g["wheels"]]
    arts.append(ax.plot(*g["arm"].T, "-o", color="tab:red", lw=2.0, ms=3, alpha=alpha)[0])
    return arts


def _axes_equal(ax: Any, title: str) -> None:
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    ax.grid(True, lw=0.3)


def fig_paths(x: np.ndarray, crack: np.ndarray, platform: np.ndarray, G: np.ndarray,
              title: str) -> Any:
    """Fig. 3: the desired end-effector path (crack) and platform path, with the motion.

    ``x`` (N, 4) is the task [x_F, y_F, x_E, y_E] along the motion, ``G`` (N, 2) the axle.
    """
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(*crack.T, "k--", lw=1.2, label="end-effector desired path (crack)")
    ax.plot(*platform.T, "b-", lw=1.2, label="front point F desired path")
    ax.plot(*x[:, E].T, ":", color="tab:red", lw=1.5, label="E (motion)")
    ax.plot(*G.T, "-", color="tab:green", lw=0.8, label="axle centre G")
    ax.plot(*x[0, F], "bo", ms=4)
    ax.plot(*x[-1, F], "bs", ms=4)
    _axes_equal(ax, title)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig


def fig_snapshots(K: Any, p: np.ndarray, plan: Any, crack: np.ndarray, count: int, title: str,
                  gamma: np.ndarray | None = None) -> Any:
    """Fig. 4-5: postures at ``count`` evenly spaced times over the plan."""
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    ax.plot(*crack.T, "k--", lw=1.0)
    idx = np.unique(np.linspace(0, len(plan.t) - 1, count).round().astype(int))
    for j, i in enumerate(idx):
        draw_robot(ax, K, p, plan.q[i], 0.0 if gamma is None else gamma[i],
                   alpha=0.35 + 0.65 * j / max(1, len(idx) - 1))
        ax.annotate(f"{plan.t[i]:.1f} s", plan.x[i, E], fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    _axes_equal(ax, title)
    fig.tight_layout()
    return fig


def fig_series(t: np.ndarray, series: np.ndarray, labels: Sequence[str], ylabel: str,
               title: str) -> Any:
    """A set of time series on one panel (rates, torques)."""
    lines = [Series(t, series[:, k], lab) for k, lab in enumerate(labels)]
    return time_series([Panel(ylabel, lines)], title=title, height_per_panel=3.0)


def fig_errors(t: np.ndarray, err_F: np.ndarray, err_E: np.ndarray, bound: float,
               title: str) -> Any:
    """Platform and end-effector position error norms, log scale, with the bound."""
    lines = [Series(t, np.maximum(err_F, 1e-16), "|F_d - F|"),
             Series(t, np.maximum(err_E, 1e-16), "|E_d - E|")]
    return time_series([Panel("error [m]", lines, logy=True, hlines=(bound,))], title=title,
                       height_per_panel=3.0)


def animate(path: Any, K: Any, p: np.ndarray, t: np.ndarray, q: np.ndarray, crack: np.ndarray,
            platform: np.ndarray, gamma: np.ndarray | None = None, frames: int = 60) -> None:
    """Write a GIF of the motion to ``path``."""
    fig, ax = plt.subplots(figsize=(5, 5))
    pts = np.vstack([crack, platform])
    pad = 0.5
    idx = np.unique(np.linspace(0, len(t) - 1, frames).round().astype(int))

    def frame(j: int) -> None:
        i = idx[j]
        ax.clear()
        ax.plot(*crack.T, "k--", lw=1.0)
        ax.plot(*platform.T, "b-", lw=0.8)
        draw_robot(ax, K, p, q[i], 0.0 if gamma is None else gamma[i])
        ax.set_xlim(pts[:, 0].min() - pad, pts[:, 0].max() + pad)
        ax.set_ylim(pts[:, 1].min() - pad, pts[:, 1].max() + pad)
        ax.set_aspect("equal")
        ax.set_title(f"{K.MODEL.upper()}  t = {t[i]:.2f} s")

    write_gif(path, fig, frame, len(idx), fps=12)
