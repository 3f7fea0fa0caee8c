"""A sweep's figures: basin maps (outcome over x0, y0) and outcome fractions per axis value.

``basin.png`` (:func:`basin_maps`): one row per heading, one panel per controller, any other
varied axis held at one value (:func:`map_slice`). ``outcomes.png``
(:func:`outcome_fractions`): the fraction of runs per outcome against each varied axis the
maps do not show (model error, speed, gains, ...).
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from runtime.batch import OUTCOMES

if TYPE_CHECKING:
    from runtime.sweep.spec import SweepSpec

__all__ = ["basin_maps", "map_slice", "outcome_fractions"]

#: Axes drawn by :func:`basin_maps` rather than :func:`outcome_fractions`.
_MAP_AXES = ("x0", "y0", "heading")

_COLORS = {"converged": "#2ca02c", "singular_phi": "#d62728", "wrong_direction": "#ff7f0e",
           "not_converged": "#7f7f7f", "diverged": "#000000"}


def map_slice(table: Any, spec: SweepSpec) -> tuple[Any, dict[str, float]]:
    """The rows a basin map draws: every varied axis other than x0, y0 and heading held at
    one value (1 for ``mass_scale`` if swept, else its first value); returns the rows and
    the held values."""
    held = {n: (1.0 if n == "mass_scale" and 1.0 in v else v[0])
            for n, v in spec.vary if n not in _MAP_AXES and len(v) > 1}
    if not held:
        return table, held
    import pyarrow.compute as pc

    mask = None
    for n, v in held.items():
        m = pc.equal(table[n], v)
        mask = m if mask is None else pc.and_(mask, m)
    return table.filter(mask), held


def basin_maps(table: Any, spec: SweepSpec, path: Path, name: str) -> bool:
    """Outcome over (x0, y0): one row per heading, one panel per controller; any other
    varied axis is held at one value (:func:`map_slice`, named in the title;
    :func:`outcome_fractions` shows them all). False if the sweep varies neither x0 nor
    y0."""
    if "x0" not in table.column_names and "y0" not in table.column_names:
        return False
    table, held = map_slice(table, spec)
    d = table.to_pydict()
    from matplotlib.patches import Patch, Rectangle

    from runtime import plots  # also selects the Agg backend
    from runtime.paths import parse_path

    xs = d.get("x0") or [float(spec.scenario["initial"]["x"])] * table.num_rows
    ys = d.get("y0") or [float(spec.scenario["initial"]["y"])] * table.num_rows
    hs = d.get("heading") or [float(spec.scenario["initial"]["heading_deg"])] * table.num_rows
    ctrls = spec.controllers or ["scenario"]
    heads = sorted(set(hs))
    if len(heads) > 8:
        heads = [heads[i] for i in np.linspace(0, len(heads) - 1, 8).astype(int)]
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(3.2 * len(ctrls), 3.0 * len(heads) + 0.6), layout="constrained")
    axs = fig.subplots(len(heads), len(ctrls), squeeze=False)
    dx = np.diff(sorted(set(xs))).min() if len(set(xs)) > 1 else 0.1
    dy = np.diff(sorted(set(ys))).min() if len(set(ys)) > 1 else 0.1
    try:
        pts = parse_path(copy.deepcopy(spec.scenario["path"]), "path").sample(extend=3.0)
    except Exception:  # noqa: BLE001 - the path only decorates the map
        pts = None
    for r, hd in enumerate(heads):
        for c, cn in enumerate(ctrls):
            ax = axs[r][c]
            sel = [i for i in range(table.num_rows) if d["controller"][i] == cn and hs[i] == hd]
            for i in sel:
                ax.add_patch(Rectangle(
                    (xs[i] - dx / 2, ys[i] - dy / 2), dx, dy, color=_COLORS[d["outcome"][i]],
                    lw=0))
            if pts is not None:
                ax.plot(pts[:, 0], pts[:, 1], color="k", lw=0.8)
            conv = sum(1 for i in sel if d["outcome"][i] == "converged")
            ax.set_title(f"{cn}, heading {hd:g} deg\nconverged {conv}/{len(sel)}", fontsize=8)
            if sel:
                ax.set_xlim(min(xs) - dx, max(xs) + dx)
                ax.set_ylim(min(ys) - dy, max(ys) + dy)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
    fig.legend(handles=[Patch(color=v, label=k) for k, v in _COLORS.items()],
               loc="outside lower center", ncol=len(_COLORS), fontsize=8)
    at = ", ".join(f"{n} = {v:g}" for n, v in held.items())
    fig.suptitle(f"basin of attraction: {name}" + (f" (at {at})" if at else ""), fontsize=10)
    plots.save_atomic(fig, path)
    return True


def outcome_fractions(table: Any, spec: SweepSpec, path: Path, name: str) -> bool:
    """Fraction of runs per outcome against each varied axis that the basin maps do not
    show (model error, speed, gains, ...; heading too when neither x0 nor y0 is varied):
    one row per axis, one panel per controller, the other axes pooled. False if there is
    no such axis."""
    mapped = any(n in ("x0", "y0") for n, _ in spec.vary)  # basin_maps draws those
    axes = [(n, v) for n, v in spec.vary if len(v) > 1 and not (mapped and n in _MAP_AXES)]
    if not axes:
        return False
    import matplotlib.pyplot as plt

    from runtime import plots  # also selects the Agg backend

    d = table.to_pydict()
    ctrls = spec.controllers or ["scenario"]
    fig = plt.figure(figsize=(3.6 * len(ctrls), 2.8 * len(axes) + 0.6), layout="constrained")
    axs = fig.subplots(len(axes), len(ctrls), squeeze=False)
    outcome = np.array(d["outcome"])
    ctrl = np.array(d["controller"])
    x = np.arange(max(len(v) for _, v in axes))
    for r, (an, vals) in enumerate(axes):
        col = np.array(d[an], dtype=float)
        for c, cn in enumerate(ctrls):
            ax = axs[r][c]
            bottom = np.zeros(len(vals))
            for k, v in enumerate(vals):
                sel = outcome[(ctrl == cn) & (col == v)]
                for o in OUTCOMES:
                    frac = float(np.mean(sel == o)) if sel.size else 0.0
                    ax.bar(x[k], frac, bottom=bottom[k], color=_COLORS[o], width=0.9)
                    bottom[k] += frac
            conv = np.mean(outcome[ctrl == cn] == "converged") if np.any(ctrl == cn) else 0.0
            ax.set_title(f"{cn}: converged {100 * conv:.1f} % (all runs)", fontsize=8)
            ax.set_xticks(x[:len(vals)], [f"{v:g}" for v in vals], fontsize=7, rotation=45)
            ax.set_xlabel(an, fontsize=8)
            ax.set_ylim(0, 1)
            ax.set_ylabel("fraction of runs", fontsize=8)
            ax.tick_params(labelsize=7)
    fig.legend(handles=[plt.Rectangle((0, 0), 1, 1, color=_COLORS[o]) for o in OUTCOMES],
               labels=list(OUTCOMES), loc="outside lower center", ncol=len(OUTCOMES),
               fontsize=8)
    fig.suptitle(f"outcomes per axis value: {name}", fontsize=10)
    plots.save_atomic(fig, path)
    return True

