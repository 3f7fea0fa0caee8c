"""Matplotlib (Agg) helpers shared by the experiments.

* :func:`draw_robot` draws a planar wheeled platform (body, wheels, heading) at a pose;
* :func:`robot_poses_at` picks the samples at which to draw it along a run;
* :func:`time_series` makes a figure of stacked time-series panels;
* :func:`write_gif` renders an animation with matplotlib's ``PillowWriter``.

Everything here is headless (``matplotlib.use("Agg")``) so runs work without a display.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

__all__ = ["Series", "Panel", "draw_robot", "new_figure", "robot_poses_at", "save_atomic",
           "time_series", "write_gif"]


def new_figure(width: float = 7.0, height: float = 5.0) -> tuple[Any, Any]:
    """A figure with one axes (``fig, ax``)."""
    fig, ax = plt.subplots(figsize=(width, height), layout="constrained")
    return fig, ax


def _rot(phi: float) -> np.ndarray:
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s], [s, c]])


def draw_robot(ax: Any, x: float, y: float, phi: float, *, half_track: float = 0.3,
               wheel_radius: float = 0.08, length: float | None = None,
               lookahead: float | None = None, color: str = "C0", alpha: float = 0.8,
               zorder: int = 3) -> list[Any]:
    """Draw a differential-drive platform at pose (x, y, phi).

    Parameters
    ----------
    ax : matplotlib Axes
    x, y : float
        Wheel-axis centre [m].
    phi : float
        Heading [rad].
    half_track : float
        Half the distance between the wheels [m].
    wheel_radius : float
        Wheel radius [m] (wheels drawn as 2r x r/2 rectangles).
    length : float, optional
        Body length [m] (default ``1.2 * half_track``), drawn from behind the axle.
    lookahead : float, optional
        If given, a dot at the look-ahead point ``L`` ahead of the axle.
    color : str
    alpha : float
    zorder : int

    Returns
    -------
    list of artists
    """
    R = _rot(phi)
    c = np.array([x, y])
    length = 1.2 * half_track if length is None else length
    body = np.array([[-0.35 * length, -half_track], [0.65 * length, -half_track],
                     [0.65 * length, half_track], [-0.35 * length, half_track]])
    arts = [ax.add_patch(Polygon(body @ R.T + c, closed=True, fill=False, ec=color,
                                 lw=1.0, alpha=alpha, zorder=zorder))]
    w = np.array([[-wheel_radius, -wheel_radius / 4], [wheel_radius, -wheel_radius / 4],
                  [wheel_radius, wheel_radius / 4], [-wheel_radius, wheel_radius / 4]])
    for side in (-1.0, 1.0):
        off = np.array([0.0, side * half_track])
        arts.append(ax.add_patch(Polygon((w + off) @ R.T + c, closed=True, fc=color,
                                         ec=color, alpha=alpha, zorder=zorder)))
    tip = c + R @ np.array([0.65 * length, 0.0])
    arts.append(ax.plot([x, tip[0]], [y, tip[1]], color=color, lw=1.0, alpha=alpha,
                        zorder=zorder)[0])
    if lookahead is not None:
        pl = c + R @ np.array([lookahead, 0.0])
        arts.append(ax.plot(pl[0], pl[1], "o", ms=2.5, color=color, alpha=alpha,
                            zorder=zorder)[0])
    return arts


def robot_poses_at(t: np.ndarray, every: float) -> np.ndarray:
    """Indices of samples spaced ``every`` seconds apart (first and last always included)."""
    if len(t) == 0:
        return np.zeros(0, dtype=int)
    marks = np.arange(t[0], t[-1] + 1e-12, every)
    idx = np.unique(np.clip(np.searchsorted(t, marks), 0, len(t) - 1))
    return np.unique(np.concatenate([idx, [len(t) - 1]]))


@dataclass
class Series:
    """One line of a panel: ``y(t)`` with a label and optional matplotlib style keywords."""

    t: np.ndarray
    y: np.ndarray
    label: str = ""
    style: dict[str, Any] = field(default_factory=dict)


@dataclass
class Panel:
    """One axes of :func:`time_series`: title, y label, series, optional log scale."""

    ylabel: str
    series: Sequence[Series]
    title: str = ""
    logy: bool = False
    symlog: float | None = None
    hlines: Sequence[float] = ()


def time_series(panels: Sequence[Panel], *, title: str = "", xlabel: str = "time [s]",
                width: float = 7.0, height_per_panel: float = 2.0,
                markers: Sequence[tuple[float, str]] = ()) -> Any:
    """A figure of stacked panels sharing the time axis.

    Parameters
    ----------
    panels : sequence of Panel
    title : str
        Figure title.
    xlabel : str
    width, height_per_panel : float
        Figure size [in].
    markers : sequence of (time, label)
        Vertical dotted lines drawn on every panel (e.g. mode switches, events).

    Returns
    -------
    matplotlib Figure
    """
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False, layout="constrained",
                             figsize=(width, max(2.2, height_per_panel * len(panels) + 0.6)))
    for ax, panel in zip(axes[:, 0], panels, strict=True):
        for s in panel.series:
            ax.plot(s.t, s.y, label=s.label, lw=1.0, **s.style)
        for h in panel.hlines:
            ax.axhline(h, color="0.6", lw=0.6, ls="--")
        for tm, _lab in markers:
            ax.axvline(tm, color="0.5", lw=0.6, ls=":")
        positive = any(np.any(np.isfinite(y) & (y > 0))
                       for y in (np.asarray(s.y, float) for s in panel.series))
        if panel.logy and positive:  # no positive value (a run stopped at its start): linear
            ax.set_yscale("log")
        elif panel.symlog is not None:
            ax.set_yscale("symlog", linthresh=panel.symlog)
        ax.set_ylabel(panel.ylabel)
        if panel.title:
            ax.set_title(panel.title, fontsize=9)
        if any(s.label for s in panel.series):
            ax.legend(fontsize=8, loc="best")
        ax.grid(True, lw=0.3)
    axes[-1, 0].set_xlabel(xlabel)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def save_atomic(fig: Any, path: str | Path, dpi: int = 110) -> Path:
    """Save ``fig`` as ``path`` (temp file + rename: never a half-written image) and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    fig.savefig(tmp, dpi=dpi)
    tmp.replace(path)
    plt.close(fig)
    return path


def write_gif(path: str | Path, fig: Any, draw_frame: Callable[[int], None], n_frames: int,
              fps: int = 20) -> Path:
    """Render an animation to a GIF with matplotlib's ``PillowWriter``.

    Parameters
    ----------
    path : str or Path
        Destination ``.gif``.
    fig : matplotlib Figure
        The figure that ``draw_frame`` updates.
    draw_frame : callable
        ``draw_frame(i)`` updates the figure for frame ``i``.
    n_frames : int
    fps : int
    """
    from matplotlib.animation import PillowWriter

    writer = PillowWriter(fps=fps)
    with writer.saving(fig, str(path), dpi=80):
        for i in range(n_frames):
            draw_frame(i)
            writer.grab_frame()
    plt.close(fig)
    return Path(path)
