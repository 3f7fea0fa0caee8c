"""The robot's posture in space (issue 29, item 5): posture.png and, with --animate,
posture.gif, for every run of a robot whose package has the posture kernels.

What is drawn comes from the generated package, never from a robot formula here: the
kernel ``posture_links`` (q, p) gives every link as the segment between two joint origins
(for an imported robot one per joint of its tree, derive/urdf/posture.py) and
``posture_base`` the closed outlines of the base and its wheels, each a block of
world points (points, 3) named in the manifest (runtime/package/layout.py). Figures overlay the
task's paths (the tool's path and its desired path, the base point's path on the ground).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runtime.package import layout  # noqa: E402
from runtime.plots import write_gif  # noqa: E402

KERNELS = ("posture_links", "posture_base")


def available(K: Any) -> bool:
    """Whether the package draws its robot (it has the ``posture_links`` kernel)."""
    return "posture_links" in getattr(K, "KERNELS", {})


@dataclass(frozen=True)
class Path3:
    """A path to draw with the robot: points (N, 3) [m], matplotlib style and label."""

    points: np.ndarray
    style: str
    label: str


class Posture:
    """The package's posture lines at a posture q: ``lines(q)`` -> [(name, kind, (k, 3))]."""

    def __init__(self, K: Any, p: np.ndarray):
        self.K, self.p = K, np.asarray(p, float)
        self.kernels = [(kind, getattr(K, name), layout.blocks(K, name))
                        for kind, name in zip(("link", "base"), KERNELS, strict=True)
                        if name in getattr(K, "KERNELS", {})]

    def lines(self, q: np.ndarray) -> list[tuple[str, str, np.ndarray]]:
        out = []
        for kind, fn, blocks in self.kernels:
            flat = np.asarray(fn(np.asarray(q, float), self.p))
            out += [(name, kind, b.take(flat)) for name, b in blocks.items()]
        return out


def _draw(ax: Any, lines: list[tuple[str, str, np.ndarray]], alpha: float = 1.0,
          color: Any = "k") -> None:
    for _, kind, pts in lines:
        if kind == "link":
            ax.plot(*pts.T, "-o", color=color, lw=2.0, ms=2.5, alpha=alpha)
        else:
            ax.plot(*pts.T, "-", color="0.45", lw=1.0, alpha=alpha)


def _limits(ax: Any, pts: np.ndarray, pad: float = 0.1) -> None:
    """Equal scale on the three axes, the box shaped like the points' extent (from z = 0)."""
    lo, hi = pts.min(0) - pad, pts.max(0) + pad
    lo[2] = min(0.0, float(lo[2]) + pad)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def fig_posture(K: Any, p: np.ndarray, t: np.ndarray, q: np.ndarray, paths: Sequence[Path3],
                title: str, count: int = 5) -> Any:
    """The robot at ``count`` instants evenly spread over the run (darker later), with the
    task's paths."""
    pose = Posture(K, p)
    idx = np.unique(np.linspace(0, len(t) - 1, count).round().astype(int))
    fig = plt.figure(figsize=(7, 6.5), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    every = []
    for j, i in enumerate(idx):
        lines = pose.lines(q[i])
        shade = plt.cm.viridis(0.15 + 0.7 * j / max(len(idx) - 1, 1))
        _draw(ax, lines, alpha=0.35 + 0.65 * (j + 1) / len(idx), color=shade)
        every += [pts for _, _, pts in lines]
    for path in paths:
        ax.plot(*path.points.T, path.style, lw=1.2, label=path.label)
        every.append(path.points)
    _limits(ax, np.vstack(every))
    ax.set_title(f"{title}\nposture at t = " + ", ".join(f"{t[i]:.2f}" for i in idx) + " s",
                 fontsize=9)
    if paths:
        ax.legend(fontsize=8, loc="upper left")
    return fig


def animate(dest: Any, K: Any, p: np.ndarray, t: np.ndarray, q: np.ndarray,
            paths: Sequence[Path3], title: str, frames: int = 60) -> None:
    """Write a GIF of the robot's motion to ``dest``."""
    pose = Posture(K, p)
    idx = np.unique(np.linspace(0, len(t) - 1, frames).round().astype(int))
    every = np.vstack([pts for i in (idx[0], idx[-1]) for _, _, pts in pose.lines(q[i])]
                      + [path.points for path in paths])
    fig = plt.figure(figsize=(5.5, 5.5))
    ax = fig.add_subplot(projection="3d")

    def frame(j: int) -> None:
        i = idx[j]
        ax.clear()
        for path in paths:
            ax.plot(*path.points.T, path.style, lw=1.0)
        _draw(ax, pose.lines(q[i]))
        _limits(ax, every)
        ax.set_title(f"{title}  t = {t[i]:.2f} s", fontsize=9)

    write_gif(dest, fig, frame, len(idx), fps=12)
