"""C kernel backend: ``generated/<model>/kernels.c`` through its cffi extension.

``load("wmr")`` returns a module with the same constants (``PARAMS``, ``DEFAULTS``,
``FAMILIES``, ``KERNELS``, ...) and the same kernel functions, with the same NumPy-array
signatures and broadcasting, as ``generated/wmr/kernels.py`` (docs/kernels.md), so the
runtime does not care which backend it runs on. On top of that it has

* ``<kernel>_batch(*args, out=None, threads=None)``: the batched entry point over N states
  (arguments of shape (N, size) or (size,) to broadcast one vector); N >= ``PARALLEL_MIN``
  is split over ``threads`` worker threads (default: every core; cffi releases the GIL);
* ``rk4_forward_dynamics(q, eta, tau, p, dt, nsteps)`` and ``rk4_forward_dynamics_batch``:
  the compiled fixed-step RK4 over a whole horizon with the torque held per step;
* ``ffi``, ``lib``: the raw cffi objects (``lib.<model>_<kernel>_packed(in, out)`` is the
  single call on one packed buffer).

Nothing is compiled here: :mod:`runtime.package.cbuild` builds the extension on ``make derive`` or
``pip install``. :func:`available` says whether a build that matches the current sources
exists, and why not otherwise.
"""

from __future__ import annotations

import concurrent.futures
import functools
import importlib
import os
import sys
import types
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from runtime.package import cbuild, integrity

__all__ = ["PARALLEL_MIN", "STEPPER_PARALLEL_MIN", "available", "load", "notice", "set_threads"]

#: Batches at least this large are split over the worker threads.
PARALLEL_MIN = 16384
#: The path-following stepper splits at least this many rows over the worker threads (each
#: row is thousands of control instants: worth a thread from a few lane blocks on).
STEPPER_PARALLEL_MIN = 32
#: Rows per lane block of the stepper (NHGEN_LANES of kernels.c): the threads' shares.
_LANES = 8
#: Parts per thread a stepper call's rows are split into (whole lane blocks each).
STEPPER_PARTS = 8
_THREADS = max(1, int(os.environ.get("NHGEN_THREADS", os.cpu_count() or 1)))
_POOL: concurrent.futures.ThreadPoolExecutor | None = None
_NOTICED: set[str] = set()


def set_threads(n: int) -> None:
    """Number of threads the batched entry points use for large batches (1: no threads)."""
    global _THREADS, _POOL
    _THREADS = max(1, int(n))
    if _POOL is not None:
        _POOL.shutdown(wait=True)
        _POOL = None


def _pool() -> concurrent.futures.ThreadPoolExecutor:
    global _POOL
    if _POOL is None:
        _POOL = concurrent.futures.ThreadPoolExecutor(max_workers=_THREADS,
                                                      thread_name_prefix="nhgen-c")
    return _POOL


def _model_dir(model: str) -> Path | None:
    try:
        pkg = importlib.import_module(f"generated.{model}")
    except ImportError:
        return None
    for d in getattr(pkg, "__path__", []):
        if (Path(d) / "kernels.c").is_file():
            return Path(d)
    return None


@functools.cache
def available(model: str) -> tuple[bool, str]:
    """``(True, "")`` if the model's C extension is built from its current sources.

    Otherwise ``(False, reason)``: no ``kernels.c``, nothing built (no C compiler when the
    package was installed), a stale build, an extension that does not load, or one built
    from sources edited by hand (runtime/package/integrity.py).
    """
    d = _model_dir(model)
    if d is None:
        return False, f"generated/{model}/kernels.c not found"
    if not cbuild.artefact(d).is_file():
        why = ("no C compiler found" if cbuild.compiler() is None
               else f"build it with `python -m runtime.package.cbuild --model {model}`")
        return False, f"the C extension is not built ({why})"
    try:
        ext = importlib.import_module(f"generated.{model}.{cbuild.MODULE}")
    except ImportError as exc:
        return False, f"the C extension does not load ({exc})"
    if ext.ffi.string(ext.lib.nhgen_source_hash()).decode() != cbuild.source_hash(d):
        return False, "the C extension is stale (kernels.c changed since it was built)"
    edited = integrity.problems(d, ("kernels.c", "kernels.h"))
    if edited:
        return False, f"it was built from hand-edited sources ({edited[0]})"
    return True, ""


def notice(model: str, reason: str, how: str | None = None) -> None:
    """Say once per process and model that the NumPy kernels are used instead of C, and
    ``how`` to have them (by default: build them with runtime/package/cbuild.py)."""
    if model in _NOTICED:
        return
    _NOTICED.add(model)
    how = how or ("install a C compiler, then " if cbuild.compiler() is None else "") + \
        f"`python -m runtime.package.cbuild --model {model}` builds them"
    print(f"nhgen: C kernels for '{model}' unavailable: {reason}; using the NumPy kernels "
          f"({how})", file=sys.stderr)


def _as_vectors(args: Sequence[Any], sizes: tuple[int, ...], names: tuple[str, ...],
                kernel: str) -> list[np.ndarray]:
    arrs = []
    for a, n, name in zip(args, sizes, names, strict=True):
        a = np.ascontiguousarray(a, dtype=np.float64)
        if a.ndim == 0 or a.shape[-1] != n:
            raise ValueError(f"{kernel}: argument {name} must have last axis {n}, "
                             f"got shape {a.shape}")
        arrs.append(a)
    return arrs


def _run_batch(batch: Any, ffi: Any, n: int, flat: list[np.ndarray], strides: list[int],
               out2: np.ndarray, threads: int | None) -> None:
    """Call a batched entry point on rows [0, n), split over threads when large."""
    fb = ffi.from_buffer
    nthreads = _THREADS if threads is None else max(1, int(threads))
    if nthreads == 1 or n < PARALLEL_MIN:
        args: list[Any] = [n]
        for a, s in zip(flat, strides, strict=True):
            args += [fb("double[]", a), s]
        batch(*args, fb("double[]", out2))
        return
    bounds = np.linspace(0, n, nthreads + 1).astype(int)

    def part(i0: int, i1: int) -> None:
        args: list[Any] = [i1 - i0]
        for a, s in zip(flat, strides, strict=True):
            args += [fb("double[]", a[i0:i1] if s else a), s]
        batch(*args, fb("double[]", out2[i0:i1]))

    chunks = [(int(i0), int(i1)) for i0, i1 in zip(bounds[:-1], bounds[1:], strict=True)
              if i1 > i0]
    if nthreads == _THREADS:
        for f in [_pool().submit(part, *c) for c in chunks]:
            f.result()
    else:
        with concurrent.futures.ThreadPoolExecutor(nthreads) as pool:
            for f in [pool.submit(part, *c) for c in chunks]:
                f.result()


def _kernel(model: str, name: str, meta: dict[str, Any], sizes: tuple[int, ...],
            ffi: Any, lib: Any) -> tuple[Any, Any]:
    """The NumPy-signature function of one kernel and its explicit batched entry."""
    single = getattr(lib, f"{model}_{name}")
    batch = getattr(lib, f"{model}_{name}_batch")
    names = tuple(meta["args"])
    shape = tuple(meta["shape"])
    size = int(np.prod(shape)) if shape else 1
    fb = ffi.from_buffer
    scalar = shape == ()

    one = [(k,) for k in sizes]
    asc, f64, empty = np.ascontiguousarray, np.float64, np.empty
    rshape = shape if len(shape) == 2 else None

    nargs = len(sizes)

    def kernel(*args: Any) -> np.ndarray:
        if len(args) != nargs:
            raise TypeError(f"{name}() takes {nargs} arguments ({', '.join(names)}), "
                            f"{len(args)} given")
        arrs = [asc(a, f64) for a in args]
        if [a.shape for a in arrs] == one:  # one state: the single call
            out = empty(size)
            single(*[fb("double[]", a) for a in arrs], fb("double[]", out))
            if scalar:
                return out[..., 0]
            return out if rshape is None else out.reshape(rshape)
        arrs = _as_vectors(arrs, sizes, names, name)
        bshape = np.broadcast_shapes(*[a.shape[:-1] for a in arrs])
        n = int(np.prod(bshape))
        flat: list[np.ndarray] = []
        strides: list[int] = []
        for a, k in zip(arrs, sizes, strict=True):
            if a.shape[:-1] == bshape:
                flat.append(a.reshape(n, k))
                strides.append(k)
            elif a.size == k:
                flat.append(a.reshape(k))
                strides.append(0)
            else:
                flat.append(np.ascontiguousarray(np.broadcast_to(a, bshape + (k,))).reshape(n, k))
                strides.append(k)
        out = np.empty(bshape + (shape if not scalar else ()))
        if n:
            _run_batch(batch, ffi, n, flat, strides, out.reshape(n, size), None)
        return out

    def kernel_batch(*args: Any, out: np.ndarray | None = None,
                     threads: int | None = None) -> np.ndarray:
        if len(args) != nargs:
            raise TypeError(f"{name}_batch() takes {nargs} arguments ({', '.join(names)}), "
                            f"{len(args)} given")
        arrs = _as_vectors(args, sizes, names, name)
        n = max((a.shape[0] for a in arrs if a.ndim == 2), default=1)
        strides = []
        for a, k in zip(arrs, sizes, strict=True):
            if a.ndim == 1:
                strides.append(0)
            elif a.ndim == 2 and a.shape[0] == n:
                strides.append(k)
            else:
                raise ValueError(f"{name}_batch: arguments must be (N, size) or (size,), "
                                 f"got {a.shape}")
        if out is None:
            out = np.empty((n,) + shape)
        elif out.shape != (n,) + shape or out.dtype != np.float64 or not out.flags.c_contiguous:
            raise ValueError(f"{name}_batch: out must be a C-contiguous float64 array of "
                             f"shape {(n,) + shape}")
        if n:
            _run_batch(batch, ffi, n, arrs, strides, out.reshape(n, size), threads)
        return out

    kernel.__name__ = name
    kernel.__qualname__ = name
    kernel.__doc__ = f"{meta['meaning']} (C backend; same signature as kernels.py)."
    kernel_batch.__name__ = f"{name}_batch"
    kernel_batch.__doc__ = (f"{meta['meaning']}: batched C entry point over N states; "
                            "arguments (N, size) or (size,) (broadcast), out (N, ...).")
    return kernel, kernel_batch


@functools.cache
def load(model: str) -> types.ModuleType:
    """The C kernels of ``model`` as a module (see the module docstring).

    Raises
    ------
    ImportError
        If :func:`available` says no (the message gives the reason).
    """
    ok, reason = available(model)
    if not ok:
        raise ImportError(f"C kernels for '{model}': {reason}")
    ext = importlib.import_module(f"generated.{model}.{cbuild.MODULE}")
    ffi, lib = ext.ffi, ext.lib
    py = importlib.import_module(f"generated.{model}.kernels")
    pkg = importlib.import_module(f"generated.{model}")
    mod = types.ModuleType(f"generated.{model}.ckernels", f"C kernels of the {model} model.")
    for const in ("MODEL", "PARAMS", "DEFAULTS", "COORDINATES", "SPEEDS", "INPUTS", "FAMILIES",
                  "KERNELS"):
        setattr(mod, const, getattr(py, const))
    setattr(mod, "MANIFEST", getattr(pkg, "MANIFEST", {}))  # noqa: B010 - a module built here
    setattr(mod, "BACKEND", "c")  # noqa: B010
    setattr(mod, "ffi", ffi)  # noqa: B010
    setattr(mod, "lib", lib)  # noqa: B010
    kernel_sizes: dict[str, tuple[int, ...]] = {}
    for i in range(len(py.KERNELS)):
        m = getattr(lib, f"{model}_kernel_meta")(i)
        kernel_sizes[ffi.string(m.name).decode()] = tuple(m.args[j].size
                                                           for j in range(m.n_args))
    for name, meta in py.KERNELS.items():
        fn, fb = _kernel(model, name, meta, kernel_sizes[name], ffi, lib)
        setattr(mod, name, fn)
        setattr(mod, f"{name}_batch", fb)
    fd = dict(zip(py.KERNELS["forward_dynamics"]["args"], kernel_sizes["forward_dynamics"],
                  strict=True))
    _steppers(mod, model, ffi, lib, fd)
    if hasattr(lib, f"{model}_path_following_run"):
        _path_following(mod, model, ffi, lib)
    return mod


def _path_following(mod: types.ModuleType, model: str, ffi: Any, lib: Any) -> None:
    """Attach ``path_following_run`` and ``PATH_FOLLOWING_LAYOUT``: the compiled
    path-following stepper (kernels.c, "Path-following stepper"; the runtime's driver is
    runtime/controllers/stepper.py)."""
    run = getattr(lib, f"{model}_path_following_run")
    layout = getattr(lib, f"{model}_path_following_layout")
    names = ("memory", "settings", "stops", "diag", "track")
    setattr(mod, "PATH_FOLLOWING_LAYOUT", {  # noqa: B010 - a module built here
        n: tuple(ffi.string(layout(i)).decode().split(",")) for i, n in enumerate(names)})
    fb = ffi.from_buffer
    null = ffi.NULL

    def path_following_run(x: np.ndarray, mem: np.ndarray, pc: np.ndarray, pp: np.ndarray,
                           settings: np.ndarray, k: np.ndarray, kend: int, h: float,
                           substeps: int, every: int, rec: np.ndarray | None,
                           nrec: np.ndarray, last: np.ndarray | None, why: np.ndarray,
                           track: np.ndarray | None = None, tail_from: int = 0,
                           threads: int | None = None) -> int:
        """Advance the rows of ``x`` (n, nx) in place from their instants ``k`` (n,) towards
        ``kend``; ``mem`` (fields, n), ``nrec``, ``last`` (the latest instant taken; None: not
        kept) and ``why`` are updated, records appended to ``rec`` (n, cap, nrec_width;
        None: none kept), the metrics of the
        instants applied accumulated in ``track`` (n, len(layout["track"]); None: none).
        Every array C-contiguous of its dtype (float64; k and nrec int64 ``long``; why
        int32). Rows are split over ``threads`` (default: every core) when there are at
        least :data:`STEPPER_PARALLEL_MIN` of them. Returns the rows stopped early."""
        n = x.shape[0]
        cap = 0 if rec is None else int(rec.shape[1])
        nthreads = _THREADS if threads is None else max(1, int(threads))
        pm = fb("double[]", mem)

        def part(i0: int, i1: int) -> int:
            def rows(a: np.ndarray | None, ctype: str = "double[]") -> Any:
                return null if a is None else fb(ctype, a[i0:i1])

            return int(run(i1 - i0, rows(x), pm + i0, n, rows(pc), rows(pp), rows(settings),
                           rows(k, "long[]"), int(kend), float(h), int(substeps), int(every),
                           rows(rec), cap, rows(nrec, "long[]"), rows(last),
                           rows(why, "int[]"), rows(track), int(tail_from)))

        if nthreads == 1 or n < STEPPER_PARALLEL_MIN:
            return part(0, n)
        # whole lane blocks per part, STEPPER_PARTS parts per thread taken in turn by the
        # threads as they free up: rows of unequal cost (stops, temporary paths) keep every
        # thread busy to the end (a part's last rows, in a lane block of their own, cost
        # about one row's instants)
        blocks = max(1, n // _LANES)
        bounds = np.linspace(0, blocks, min(blocks, nthreads * STEPPER_PARTS) + 1).astype(int)
        bounds *= _LANES
        bounds[-1] = n
        parts = [(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True) if b > a]
        if nthreads == _THREADS:
            return sum(f.result() for f in [_pool().submit(part, *ab) for ab in parts])
        with concurrent.futures.ThreadPoolExecutor(nthreads) as pool:
            return sum(f.result() for f in [pool.submit(part, *ab) for ab in parts])

    setattr(mod, "path_following_run", path_following_run)  # noqa: B010


def _steppers(mod: types.ModuleType, model: str, ffi: Any, lib: Any,
              sizes: dict[str, int]) -> None:
    """Attach the compiled RK4 steppers."""
    nq, neta, ntau = sizes["q"], sizes["eta"], sizes["tau"]
    nx = nq + neta
    fb = ffi.from_buffer
    rk4 = getattr(lib, f"{model}_rk4_forward_dynamics")
    rk4b = getattr(lib, f"{model}_rk4_forward_dynamics_batch")

    def rk4_forward_dynamics(q: Any, eta: Any, tau: Any, p: Any, dt: float,
                             nsteps: int) -> np.ndarray:
        """States after each of ``nsteps`` RK4 steps of ``dt``, shape (k, n + m).

        ``tau`` is (m,) (held over the whole horizon) or (nsteps, m) (held per step). ``k``
        is ``nsteps`` unless the state became non-finite (then the finite rows only).
        """
        q, eta, p = (np.ascontiguousarray(a, dtype=np.float64) for a in (q, eta, p))
        tau = np.ascontiguousarray(tau, dtype=np.float64)
        if q.shape != (nq,) or eta.shape != (neta,):
            raise ValueError(f"rk4_forward_dynamics: q ({nq},) and eta ({neta},) expected")
        if tau.shape == (ntau,):
            tstride = 0
        elif tau.shape == (nsteps, ntau):
            tstride = ntau
        else:
            raise ValueError(f"rk4_forward_dynamics: tau must be ({ntau},) or "
                             f"({nsteps}, {ntau}), got {tau.shape}")
        out = np.empty((nsteps, nx))
        k = rk4(fb("double[]", q), fb("double[]", eta), fb("double[]", tau), tstride,
                fb("double[]", p), float(dt), int(nsteps), fb("double[]", out))
        return out[:k]

    def rk4_forward_dynamics_batch(x0: Any, tau: Any, p: Any, dt: float, nsteps: int,
                                   trajectory: bool = False, threads: int | None = None,
                                   out: np.ndarray | None = None) -> np.ndarray:
        """RK4 of N states at once: x0 (N, n + m); tau (m,), (N, m) or (N, nsteps, m).

        Returns the final states (N, n + m) -- into ``out`` if given, a C-contiguous float64
        array of that shape --, or with ``trajectory`` every state after each step
        (N, nsteps, n + m).
        """
        x0 = np.ascontiguousarray(x0, dtype=np.float64)
        tau = np.ascontiguousarray(tau, dtype=np.float64)
        p = np.ascontiguousarray(p, dtype=np.float64)
        if x0.ndim != 2 or x0.shape[1] != nx:
            raise ValueError(f"rk4_forward_dynamics_batch: x0 must be (N, {nx})")
        n = x0.shape[0]
        if tau.shape == (ntau,):
            ts, tk = 0, 0
        elif tau.shape == (n, ntau):
            ts, tk = ntau, 0
        elif tau.shape == (n, nsteps, ntau):
            ts, tk = nsteps * ntau, ntau
        else:
            raise ValueError("rk4_forward_dynamics_batch: tau must be (m,), (N, m) or "
                             "(N, nsteps, m)")
        ps = 0 if p.ndim == 1 else p.shape[-1]
        if out is None:
            xf = np.empty((n, nx))
        elif out.shape != (n, nx) or out.dtype != np.float64 or not out.flags.c_contiguous:
            raise ValueError(f"rk4_forward_dynamics_batch: out must be a C-contiguous float64 "
                             f"array of shape {(n, nx)}")
        else:
            xf = out
        traj = np.empty((n, nsteps, nx)) if trajectory else None
        nthreads = _THREADS if threads is None else max(1, int(threads))

        def part(i0: int, i1: int) -> None:
            rk4b(i1 - i0, fb("double[]", x0[i0:i1]), nx,
                 fb("double[]", tau[i0:i1] if ts else tau), ts, tk,
                 fb("double[]", p[i0:i1] if ps else p), ps, float(dt), int(nsteps),
                 fb("double[]", xf[i0:i1]),
                 fb("double[]", traj[i0:i1]) if traj is not None else ffi.NULL)

        if n and (nthreads == 1 or n * nsteps < PARALLEL_MIN or n < 2 * 8):
            part(0, n)
        elif n:
            bounds = np.linspace(0, n, nthreads + 1).astype(int)
            futs = [_pool().submit(part, int(a), int(b))
                    for a, b in zip(bounds[:-1], bounds[1:], strict=True) if b > a]
            for f in futs:
                f.result()
        return traj if traj is not None else xf

    setattr(mod, "rk4_forward_dynamics", rk4_forward_dynamics)  # noqa: B010
    setattr(mod, "rk4_forward_dynamics_batch", rk4_forward_dynamics_batch)  # noqa: B010
