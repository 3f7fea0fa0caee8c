"""Figures of a path-following run (paper 000, Figs. 4-11): the path with the robot and
the temporary paths, the errors, the torques, det Phi; and the animation."""

from __future__ import annotations

import numpy as np

from runtime.integrate import Result
from runtime.output import RunOutput
from runtime.path_following.simulated import Run
from runtime.paths import Circle

__all__ = ["animation", "drawn_points", "figures"]


def _temp_circles(res: Result) -> list[tuple[float, Circle, tuple[float, float]]]:
    """(time generated, circle, tangent point) of every temporary path of a run."""
    seen: list[tuple[float, Circle, tuple[float, float]]] = []
    last = None
    for tt, m in zip(res.t, res.mem, strict=False):
        tmp = m.temps[0]
        if tmp is not None and tmp is not last:
            seen.append((float(tt), tmp.circle, tmp.tangent_point))
        last = tmp
    return seen


def _robot(cols: dict[str, np.ndarray], i: int) -> dict[str, float]:
    """draw_robot's geometry at sample ``i`` from the model's observables (those it
    declares; draw_robot's defaults otherwise)."""
    keys = {"half_track": "half_track", "wheel_radius": "wheel_radius",
            "lookahead": "lookahead_distance"}
    return {k: float(cols[c][i]) for k, c in keys.items() if c in cols}


#: Points the path figure draws anyway (the platform and its look-ahead point).
_PLATFORM = ("axle", "lookahead", "wheel_left", "wheel_right")


def drawn_points(K) -> list[str]:
    """The model's declared points beyond the platform's (a trailer's, an arm's joints), in
    declaration order: each is traced, and marked where the robot is drawn."""
    return [ob["name"] for ob in getattr(K, "MANIFEST", {}).get("observables", [])
            if ob.get("kind") == "point" and ob["name"] not in _PLATFORM]


def figures(r: Run, out: RunOutput) -> None:
    """path.png, errors.png, torques.png and det_phi.png of a run."""
    from runtime import plots

    setup, res, cols = r.setup, r.result, r.cols
    t = cols["t"]
    title = setup.table["title"]
    events = [(float(e["time"]), e.get("type", "")) for e in res.events if "time" in e]
    # Path with the robot drawn at intervals and the temporary paths.
    fig, ax = plots.new_figure(6.5, 6.0)
    pts = setup.path.sample(extend=max(5.0, float(np.ptp(cols["axle_x"])) if len(t) else 5.0))
    ax.plot(pts[:, 0], pts[:, 1], color="0.3", lw=1.5, label="desired path")
    n = len(pts)
    if n > 2:
        k = max(1, n // 12)
        ax.annotate("", xy=pts[k], xytext=pts[0],
                    arrowprops={"arrowstyle": "->", "color": "0.3", "lw": 1.5})
    for i, (_tt, circ, T) in enumerate(_temp_circles(res)):
        a = np.linspace(0, 2 * np.pi, 200)
        ax.plot(circ.xf + circ.R * np.cos(a), circ.yf + circ.R * np.sin(a), ls="--",
                color="C2", lw=0.9, label="temporary path" if i == 0 else None)
        ax.plot(*T, "x", color="C2")
    if len(t):
        ax.plot(cols["axle_x"], cols["axle_y"], color="C0", lw=1.0, label="wheel-axis centre")
        ax.plot(cols["lookahead_x"], cols["lookahead_y"], color="C1", lw=0.8, ls=":",
                label="look-ahead point")
        poses = plots.robot_poses_at(t, setup.table["output"]["robot_every"])
        for i in poses:
            plots.draw_robot(ax, cols["axle_x"][i], cols["axle_y"][i], cols["heading"][i],
                             **_robot(cols, i), color="C0", alpha=0.7)
        for k, name in enumerate(drawn_points(setup.K)):  # a trailer, an arm: every point
            c = f"C{3 + k % 7}"
            ax.plot(cols[f"{name}_x"], cols[f"{name}_y"], color=c, lw=0.6, label=name)
            ax.plot(cols[f"{name}_x"][poses], cols[f"{name}_y"][poses], "o", color=c, ms=3)
    for e in res.events:
        if "point" in e:
            ax.plot(*e["point"], "r*", ms=12, label=e.get("type"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="best")
    status = "completed" if res.completed else "STOPPED: " + ", ".join(
        e.get("type", "") for e in res.events)
    ax.set_title(f"{title}\n({status})", fontsize=9)
    out.save_figure(fig, "path.png")
    if not len(t):
        return
    S = plots.Series
    fig = plots.time_series([
        plots.Panel("y1 [m]", [S(t, cols["y1"], "desired path"),
                               S(t, cols["y1_active"], "active path", {"ls": "--"})],
                    title="distance error (look-ahead point)", hlines=(0.0,)),
        plots.Panel("v - y2d [m/s]", [S(t, cols["speed_error"], "speed error")],
                    title="velocity error", hlines=(0.0,)),
        plots.Panel("heading . tangent", [S(t, cols["heading_projection"])],
                    title="direction: heading projected on the desired path tangent",
                    hlines=(0.0,)),
    ], title=title, markers=events)
    out.save_figure(fig, "errors.png")
    fig = plots.time_series([
        plots.Panel("torque [N m]", [S(t, cols[name], name) for name in setup.K.INPUTS],
                    title="wheel torques", symlog=1.0),
    ], title=title, markers=events, height_per_panel=2.8)
    out.save_figure(fig, "torques.png")
    fig = plots.time_series([
        plots.Panel("|det Phi|", [S(t, np.abs(cols["det_phi"]) + 1e-300)], logy=True,
                    title="decoupling matrix determinant"),
        plots.Panel("cond Phi", [S(t, cols["cond_phi"])], logy=True),
        plots.Panel("mode / a1", [S(t, cols["mode"], "temporary path (1)"),
                                  S(t, cols["a1"], "a1", {"ls": "--"})]),
    ], title=title, markers=events)
    out.save_figure(fig, "det_phi.png")


def animation(r: Run, out: RunOutput) -> None:
    """animation.gif: the robot along the path, the temporary paths as they appear."""
    from runtime import plots

    setup, res, cols = r.setup, r.result, r.cols
    t = cols["t"]
    if not len(t):
        return
    idx = plots.robot_poses_at(t, max(0.05, (t[-1] - t[0]) / 200))
    fig, ax = plots.new_figure(5.5, 5.0)
    pts = setup.path.sample(extend=5.0)
    pad = 0.5
    xs = np.r_[cols["axle_x"], pts[:, 0]]
    ys = np.r_[cols["axle_y"], pts[:, 1]]
    temps = _temp_circles(res)

    def draw(k: int) -> None:
        i = idx[k]
        ax.clear()
        ax.plot(pts[:, 0], pts[:, 1], color="0.3", lw=1.2)
        for tt, circ, _T in temps:
            if tt <= t[i]:
                a = np.linspace(0, 2 * np.pi, 100)
                ax.plot(circ.xf + circ.R * np.cos(a), circ.yf + circ.R * np.sin(a), "--",
                        color="C2", lw=0.8)
        ax.plot(cols["axle_x"][: i + 1], cols["axle_y"][: i + 1], color="C0", lw=1.0)
        plots.draw_robot(ax, cols["axle_x"][i], cols["axle_y"][i], cols["heading"][i],
                         **_robot(cols, i))
        ax.set_xlim(xs.min() - pad, xs.max() + pad)
        ax.set_ylim(ys.min() - pad, ys.max() + pad)
        ax.set_aspect("equal")
        ax.set_title(f"{setup.table['title'][:60]}\nt = {t[i]:.2f} s", fontsize=8)

    plots.write_gif(out.file("animation.gif"), fig, draw, len(idx))
