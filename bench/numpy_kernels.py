"""Issue 20, item 5: the NumPy backend's forward dynamics against ``sympy.lambdify(cse=True)``
of the same blocks (bench/peers.py), every model: one state >= 5x faster, a batch never
slower (ns per state over the same N states). ``make bench`` measures both in its kernel
section (``kernel_times``); ``python -m bench --numpy-kernels`` measures only these, from
the stored derivations (derive/derivation.py:stored), in a minute.
"""

from __future__ import annotations

import importlib
import time
from typing import Any

import numpy as np

SINGLE_TARGET = 5.0  # lambdify(cse=True) / nhgen NumPy, one state
BATCH_TARGET = 1.0   # the same ratio per state over a batch


def fastest(fn: Any, *args: Any, rounds: int = 200, round_s: float = 5e-4) -> float:
    """Seconds per call: the best of ``rounds`` short rounds (about ``round_s`` each), so that
    on a shared machine some rounds run undisturbed (both sides are timed the same way)."""
    number = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn(*args)
        if time.perf_counter() - t0 >= round_s:
            break
        number *= 2
    best = float("inf")
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(number):
            fn(*args)
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def measure(models: list[str], n_batch: int, per_call: Any = None,
            best_of: Any = None) -> dict[str, Any]:
    """{model: {"lambdify_cse": row, "nhgen_numpy": row}} with ``single_us`` and
    ``batch_ns_per_state``, the rows of bench/__main__.py:kernel_times (one state timed by
    :func:`fastest` unless ``per_call`` is given)."""
    per_call = per_call or fastest
    best_of = best_of or (lambda fn, repeat: min(fastest(fn, rounds=1) for _ in range(repeat)))
    from bench import peers
    from derive.derivation import stored

    out: dict[str, Any] = {}
    for m in models:
        N = importlib.import_module(f"generated.{m}.kernels")
        pr = peers.problem(stored(m))
        rng = np.random.default_rng(12345)
        sizes = (len(pr.q), len(pr.eta), len(pr.tau))
        one = [rng.uniform(-1, 1, k) for k in sizes]
        many = [rng.uniform(-1, 1, (n_batch, k)) for k in sizes]
        p = np.array(N.DEFAULTS, dtype=float)
        rows = {}
        for key, impl in (("lambdify_cse", peers.lambdify(pr, cse=True)),
                          ("nhgen_numpy", peers.Impl("nhgen NumPy", N.forward_dynamics,
                                                     N.forward_dynamics))):
            rows[key] = {"available": True, "label": impl.name,
                         "single_us": per_call(impl.single, *one, p) * 1e6,
                         "batch_ns_per_state": best_of(lambda i=impl, a=(*many, p): i.batch(*a), 3)
                         / n_batch * 1e9}
        ref = rows["lambdify_cse"]
        got = N.forward_dynamics(*one, p)
        want = peers.lambdify(pr, cse=True).single(*one, p)
        rows["nhgen_numpy"]["max_rel_err"] = float(np.max(np.abs(got - want))
                                                   / np.max(np.abs(want)))
        out[m] = rows
        print(f"  {m}: one state {ref['single_us']:.2f} / {rows['nhgen_numpy']['single_us']:.2f}"
              f" us, batch {ref['batch_ns_per_state']:.0f} / "
              f"{rows['nhgen_numpy']['batch_ns_per_state']:.0f} ns per state "
              "(lambdify(cse=True) / nhgen NumPy)", flush=True)
    return out


def targets(kernels: dict[str, Any]) -> list[dict[str, Any]]:
    """Each model's two rows: the ratio beside its target, and the two timings."""
    out = []
    for m, rows in kernels.items():
        lam, ours = rows.get("lambdify_cse", {}), rows.get("nhgen_numpy", {})
        if not (lam.get("available") and ours.get("available")):
            continue
        a, b = lam["single_us"], ours["single_us"]
        out.append({"target": f"NumPy one state >= {SINGLE_TARGET:g}x lambdify(cse=True) ({m} "
                              "forward dynamics)",
                    "measured": f"{a / b:.1f}x ({b:.2f} us vs {a:.2f} us)",
                    "met": a / b >= SINGLE_TARGET})
        a, b = lam.get("batch_ns_per_state"), ours.get("batch_ns_per_state")
        if a and b:
            out.append({"target": f"NumPy batched never slower than lambdify(cse=True) ({m})",
                        "measured": f"{a / b:.2f}x ({b:.0f} vs {a:.0f} ns/state)",
                        "met": a / b >= BATCH_TARGET})
    return out
