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


def _calls_per_round(fn: Any, args: tuple, round_s: float) -> int:
    number = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn(*args)
        if time.perf_counter() - t0 >= round_s:
            return number
        number *= 2


def interleaved(fns: list[Any], *args: Any, rounds: int = 200,
                round_s: float = 5e-4) -> list[float]:
    """Seconds per call of each of ``fns`` on the same arguments: the best of ``rounds`` short
    rounds (about ``round_s`` each) taken in turn, a round of each function after the other,
    so that on a shared machine (two hyperthreads: a busy sibling slows a round by half)
    both sides see the same machine and some rounds of each run undisturbed."""
    numbers = [_calls_per_round(fn, args, round_s) for fn in fns]
    best = [float("inf")] * len(fns)
    for _ in range(rounds):
        for i, (fn, number) in enumerate(zip(fns, numbers, strict=True)):
            t0 = time.perf_counter()
            for _ in range(number):
                fn(*args)
            best[i] = min(best[i], (time.perf_counter() - t0) / number)
    return best


def fastest(fn: Any, *args: Any, rounds: int = 200, round_s: float = 5e-4) -> float:
    """Seconds per call of ``fn``: :func:`interleaved` of it alone."""
    return interleaved([fn], *args, rounds=rounds, round_s=round_s)[0]


def measure(models: list[str], n_batch: int, per_call: Any = None,
            best_of: Any = None) -> dict[str, Any]:
    """{model: {"lambdify_cse": row, "nhgen_numpy": row}} with ``single_us`` and
    ``batch_ns_per_state``, the rows of bench/__main__.py:kernel_times (one state of both
    timed by :func:`interleaved` unless ``per_call`` is given)."""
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
        impls = {"lambdify_cse": peers.lambdify(pr, cse=True),
                 "nhgen_numpy": peers.Impl("nhgen NumPy", N.forward_dynamics, N.forward_dynamics)}
        single = (interleaved([i.single for i in impls.values()], *one, p) if per_call is None
                  else [per_call(i.single, *one, p) for i in impls.values()])
        for (key, impl), t in zip(impls.items(), single, strict=True):
            rows[key] = {"available": True, "label": impl.name, "single_us": t * 1e6,
                         "batch_ns_per_state": best_of(lambda i=impl, a=(*many, p): i.batch(*a), 3)
                         / n_batch * 1e9}
        ref = rows["lambdify_cse"]
        got = N.forward_dynamics(*one, p)
        want = impls["lambdify_cse"].single(*one, p)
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
