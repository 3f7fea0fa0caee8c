"""Every kernel of a model from plain ``sympy.lambdify`` (no CSE), with the kernels.py calling
convention (last axis = vector, leading axes broadcast, ``p`` last): what the runtime would run
on without nhgen's emission. Used by the bench to drive the paper scenarios ("lambdify"
backend); solves use ``numpy.linalg.solve``.
"""

from __future__ import annotations

import importlib
import types
from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp


def _kernel(spec: Any, mdl: Any, cse: bool) -> Callable[..., np.ndarray]:
    syms = [s for a in spec.args for s in a.symbols]
    blocks = []
    from derive.mechanics.newton_euler import resolve

    for name, blk in spec.blocks.items():
        entries = [mdl.expand_abbreviations(e) for e in resolve(spec.definitions, blk)]
        blocks.append((name, blk.rows, blk.cols,
                       sp.lambdify(syms, entries, modules="numpy", cse=cse)))
    names = [a.name for a in spec.args]
    sizes = [len(a.symbols) for a in spec.args]
    shape = tuple(spec.shape)

    def kernel(*args: Any) -> np.ndarray:
        arrs = [np.asarray(a, dtype=float) for a in args]
        for a, k, n in zip(arrs, sizes, names, strict=True):
            if a.shape[-1:] != (k,):
                raise ValueError(f"{spec.name}: {n} must have last axis {k}")
        batch = np.broadcast_shapes(*[a.shape[:-1] for a in arrs])
        vals = [a[..., i] for a in arrs for i in range(a.shape[-1])]
        env: dict[str, np.ndarray] = {n: a[..., None] for n, a in zip(names, arrs, strict=True)}
        for name, r, c, f in blocks:
            ent = [np.broadcast_to(np.asarray(e, dtype=float), batch) for e in f(*vals)]
            env[name] = np.stack(ent, axis=-1).reshape(batch + (r, c))
        for st in spec.steps:
            a = [env[x] for x in st.args]
            if st.op == "solve":
                env[st.out] = np.linalg.solve(a[0], np.broadcast_to(a[1], a[0].shape[:-1]
                                                                    + a[1].shape[-1:]))
            elif st.op == "transpose":
                env[st.out] = np.swapaxes(a[0], -1, -2)
            elif st.op == "matvec":
                env[st.out] = a[0] @ a[1]
            elif st.op == "add":
                env[st.out] = a[0] + a[1]
            elif st.op == "sub":
                env[st.out] = a[0] - a[1]
            elif st.op == "concat":
                env[st.out] = np.concatenate([np.broadcast_to(x, batch + x.shape[-2:])
                                              for x in a], axis=-2)
        res = env[spec.result]
        if not shape:
            return res[..., 0, 0].copy()
        return np.ascontiguousarray(res.reshape(res.shape[:-2] + shape))

    kernel.__name__ = spec.name
    return kernel


def module(dv: Any, cse: bool = False) -> types.ModuleType:
    """A kernel module like ``generated.<model>.kernels`` built with ``lambdify``."""
    from derive.emit.kernels import kernel_specs

    name = dv.model.name
    py = importlib.import_module(f"generated.{name}.kernels")
    mod = types.ModuleType(f"bench.lambdify.{name}")
    for const in ("MODEL", "PARAMS", "DEFAULTS", "COORDINATES", "SPEEDS", "INPUTS",
                  "FAMILIES", "KERNELS"):
        setattr(mod, const, getattr(py, const))
    mod.MANIFEST = getattr(importlib.import_module(f"generated.{name}"), "MANIFEST", {})
    mod.BACKEND = "lambdify" + ("-cse" if cse else "")
    for spec in kernel_specs(dv):
        setattr(mod, spec.name, _kernel(spec, dv.model, cse))
    return mod
