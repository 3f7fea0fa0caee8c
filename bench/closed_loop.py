"""Closed-loop speed for ``make bench`` (issue 20's Speed table) and the estimate check.

Rows, each beside its target (ratios are measured within this one run, so they hold on a
loaded machine better than the seconds do):

* Fig. 5 (20 s at 1 kHz) simulation only, C: ``runtime.path_following.run.simulate_setup``
  (no columns, summary or figures), and the plant-only limit: the compiled RK4 of the plant
  over the same 20,000 periods with one torque held per period (``rk4_forward_dynamics``);
* Fig. 5 simulation only, NumPy, and the C / NumPy ratio;
* 2,500 members x 1 s of the fig9 grid in one batch on C (``runtime.batch.simulate_batch``),
  and its plant-only limit: the lane-blocked compiled RK4 of the same members and periods;
* the 10,000-run sweep is :func:`bench.sweep.sweep_throughput` (its own row);
* the up-front estimate of every paper scenario (``runtime.estimate.calibrate``, two timed
  probes) against the measured simulation (``execute``: the run, its columns and summary, no
  figures), both backends: within 2x.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "scenarios" / "paper000"


def _best(fn: Any, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def fig5_loops(repeat: int = 7) -> dict[str, Any]:
    """Fig. 5's simulation on each backend and the plant-only C RK4 of the same length."""
    from runtime.config import load_scenario
    from runtime.package import cbackend
    from runtime.path_following.run import simulate_setup
    from runtime.path_following.scenario import build

    sc = load_scenario(SCEN / "fig5.toml")
    out: dict[str, Any] = {}
    for b in ("c", "numpy"):
        if b == "c" and not cbackend.available("wmr")[0]:
            out[b] = None
            continue
        setup = build(sc, b)
        simulate_setup(setup)  # warm
        out[b] = _best(lambda s=setup: simulate_setup(s), repeat if b == "c" else 1)
    if out.get("c") is not None:
        setup = build(sc, "c")
        K = setup.K
        n = setup.integrator.n_steps
        q, eta = setup.state.split(setup.x0)
        tau = np.tile([0.05, -0.05], (n, 1))
        out["plant_rk4"] = _best(lambda: K.rk4_forward_dynamics(
            q, eta, tau, setup.p_plant, setup.integrator.control_dt, n), 5)
        out["steps"] = n
    return out


def fig9_grid(members: int = 2500, duration: float = 1.0, repeat: int = 2) -> float | None:
    """2,500 members of the fig9 scenario over a grid of starts, 1 s, one batch on C."""
    from runtime.batch import simulate_batch
    from runtime.config import load_scenario
    from runtime.package import cbackend
    from runtime.path_following.scenario import build
    from runtime.sweep.spec import apply_values

    if not cbackend.available("wmr")[0]:
        return None
    sc = load_scenario(SCEN / "fig9.toml")
    sc["integrator"]["duration"] = duration
    side = int(round(np.sqrt(members)))
    setups = [build(apply_values(sc, {"x0": x, "y0": y}), "c")
              for x in np.linspace(-2, 2, side) for y in np.linspace(-2, 2, side)]
    return _best(lambda: simulate_batch(setups), repeat)


def grid_plant_rk4(members: int = 2500, duration: float = 1.0, repeat: int = 2) -> float | None:
    """The plant-only limit of :func:`fig9_grid`: the lane-blocked compiled RK4 of the same
    members over the same periods, one torque held per member (no law, no decisions)."""
    from runtime.config import load_scenario
    from runtime.package import cbackend
    from runtime.path_following.scenario import build

    if not cbackend.available("wmr")[0]:
        return None
    sc = load_scenario(SCEN / "fig9.toml")
    sc["integrator"]["duration"] = duration
    setup = build(sc, "c")
    K, n = setup.K, setup.integrator.n_steps
    x0 = np.tile(setup.x0, (members, 1))
    tau = np.tile([0.05, -0.05], (members, 1))
    p = np.asarray(setup.p_plant, dtype=float)
    return _best(lambda: K.rk4_forward_dynamics_batch(x0, tau, p, setup.integrator.control_dt,
                                                      n), repeat)


def estimates() -> list[dict[str, Any]]:
    """Calibrated estimate against the measured simulation, every paper scenario."""
    from runtime import estimate as cost
    from runtime import sim
    from runtime.config import load_scenario
    from runtime.package import cbackend

    rows = []
    for path in sorted((ROOT / "scenarios").glob("paper*/fig*.toml")):
        doc = load_scenario(path)
        module = sim._experiment(doc["kind"])
        probe = getattr(module, "probe", None)
        for b in ("c", "numpy"):
            model = doc.get("plant", {}).get("model", "wmr")
            if b == "c" and not cbackend.available(model)[0]:
                continue
            est = cost.estimate_run(doc)
            if est is None:
                continue
            if probe is not None:
                est = cost.calibrate(est, doc, lambda s, b=b, f=probe: f(s, b))
                t0 = time.perf_counter()
                probe(doc, b)
                wall = time.perf_counter() - t0
            else:  # experiments without a probe: the whole run, figures included
                import tempfile

                with tempfile.TemporaryDirectory() as tmp:
                    t0 = time.perf_counter()
                    sim.run_scenario(path, out_dir=Path(tmp) / "o", backend=b)
                    wall = time.perf_counter() - t0
            ratio = est.seconds / wall if wall > 0 else float("inf")
            rows.append({"scenario": sim.scenario_name(path), "backend": b,
                         "estimate_s": est.seconds, "spread": est.spread, "basis": est.basis,
                         "measured_s": wall, "ratio": ratio,
                         "within_2x": 0.5 <= ratio <= 2.0})
            print(f"  estimate {sim.scenario_name(path)} [{b}]: {est.line()} ({est.basis}); "
                  f"measured {wall:.3f} s (x{ratio:.2f})", flush=True)
    return rows


def measure() -> dict[str, Any]:
    print("closed loop (fig5 C / NumPy, plant-only RK4, fig9 grid) ...", flush=True)
    from runtime.estimate import load_ratio

    res: dict[str, Any] = {"load_ratio": load_ratio(), **fig5_loops()}
    print(f"  fig5 C {res.get('c')}, NumPy {res.get('numpy')}, plant RK4 "
          f"{res.get('plant_rk4')} s", flush=True)
    res["fig9_grid_s"] = fig9_grid()
    res["grid_plant_rk4"] = grid_plant_rk4()
    print(f"  fig9 grid 2,500 x 1 s: {res['fig9_grid_s']} s (plant-only lane-blocked RK4 "
          f"{res['grid_plant_rk4']} s)", flush=True)
    res["estimates"] = estimates()
    return res


def targets(cl: dict[str, Any], sweep: dict[str, Any] | None) -> list[dict[str, Any]]:
    """The issue-20 Speed rows, each with its target."""
    out = []
    c, npy, rk4 = cl.get("c"), cl.get("numpy"), cl.get("plant_rk4")
    if rk4:
        out.append({"target": "plant-only C RK4 over fig5's 20,000 periods (the limit)",
                    "measured": f"{rk4 * 1e3:.1f} ms", "met": None})
    if c:
        out.append({"target": "Fig. 5, C, simulation only <= 0.1 s",
                    "measured": f"{c:.3f} s", "met": c <= 0.1})
        if rk4:
            out.append({"target": "... and <= 3x the plant-only C RK4 loop",
                        "measured": f"{c / rk4:.1f}x", "met": c <= 3 * rk4})
    if npy:
        out.append({"target": "Fig. 5, NumPy, simulation only <= 1.0 s",
                    "measured": f"{npy:.2f} s", "met": npy <= 1.0})
    if c and npy:
        out.append({"target": "C vs NumPy on one run >= 10x", "measured": f"{npy / c:.0f}x",
                    "met": npy / c >= 10})
    if sweep:
        out.append({"target": "10,000-run sweep (20 s at 1 kHz, 2 workers, C) <= 15 s",
                    "measured": f"{sweep['wall_time']:.1f} s", "met": sweep["wall_time"] <= 15})
    g, gp = cl.get("fig9_grid_s"), cl.get("grid_plant_rk4")
    if gp:
        out.append({"target": "plant-only lane-blocked C RK4, 2,500 members x 1,000 periods "
                              "(the grid's and, x 80, the sweep's limit on one core)",
                    "measured": f"{gp:.3f} s", "met": None})
    if g:
        out.append({"target": "2,500 members x 1 s (fig9 grid, C) <= 0.3 s",
                    "measured": f"{g:.2f} s", "met": g <= 0.3})
    est = cl.get("estimates") or []
    if est:
        bad = [f"{r['scenario']} [{r['backend']}] x{r['ratio']:.2f}" for r in est
               if not r["within_2x"]]
        out.append({"target": "estimate within 2x of the measured simulation, every paper "
                              "scenario, both backends",
                    "measured": f"{len(est) - len(bad)}/{len(est)} within"
                                + (f" (outside: {', '.join(bad)})" if bad else ""),
                    "met": not bad})
    return out
