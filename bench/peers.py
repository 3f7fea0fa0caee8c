"""The forward dynamics [q', eta'] = [S eta, M'^-1 (tau - V')] of one model, built with each
tool a user might otherwise pick, from the same symbolic S, M' = S^T M S and V' (the blocks of
nhgen's ``forward_dynamics`` KernelSpec, abbreviations expanded).

Every builder returns an :class:`Impl` (single-state call ``f(q, eta, tau, p)`` and, where the
tool supports arrays, a batched call over N states) or raises :class:`Unavailable` with the
reason; nothing here is needed by the runtime. Tools that cannot solve symbolically get the
small m x m solve done by ``numpy.linalg.solve`` around their generated code, as PyDy's own
ODE function does.
"""

from __future__ import annotations

import importlib
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp


class Unavailable(Exception):
    """A peer that could not be imported, generated or built (the message says why)."""


@dataclass
class Impl:
    """One implementation of the forward dynamics."""

    name: str
    single: Callable[..., np.ndarray]
    batch: Callable[..., np.ndarray] | None = None
    note: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Problem:
    """Symbolic forward dynamics of one model (from the derivation)."""

    model: str
    q: list[sp.Symbol]
    eta: list[sp.Symbol]
    tau: list[sp.Symbol]
    p: list[sp.Symbol]
    qdot: sp.Matrix
    Mr: sp.Matrix
    Vr: sp.Matrix

    @property
    def args(self) -> list[sp.Symbol]:
        return [*self.q, *self.eta, *self.tau, *self.p]

    @property
    def exprs(self) -> list[sp.Expr]:
        """Flat list: qdot (n), Mr (m*m, row-major), Vr (m)."""
        return [*self.qdot, *self.Mr, *self.Vr]


def problem(dv: Any) -> Problem:
    """The forward dynamics of a derivation as a :class:`Problem`."""
    from derive.emit.kernels import kernel_specs

    spec = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    args = {a.name: list(a.symbols) for a in spec.args}
    mdl = dv.model

    def expand(m: sp.Matrix) -> sp.Matrix:
        return m.applyfunc(mdl.expand_abbreviations)

    # the derivation's M' and V' (+ G'), the report's equations, whatever form the kernel
    # evaluates them in (derive/mechanics/newton_euler.py)
    Vr = dv.V_red if dv.G_red is None else dv.V_red + dv.G_red
    return Problem(mdl.name, args["q"], args["eta"], args["tau"], args["p"],
                   expand(spec.blocks["qdot"]), expand(dv.M_red), expand(Vr))


def _assemble(pr: Problem) -> tuple[Callable[[list[Any], Any], np.ndarray],
                                    Callable[[list[Any], Any, tuple[int, ...]], np.ndarray]]:
    """Turn the flat entry values into [qdot, M^-1 (tau - V)], single and batched."""
    n, m = len(pr.q), len(pr.eta)

    def single(vals: Any, tau: np.ndarray) -> np.ndarray:
        v = np.asarray(vals, dtype=float).ravel()
        M = v[n:n + m * m].reshape(m, m)
        return np.concatenate([v[:n], np.linalg.solve(M, tau - v[n + m * m:])])

    def batch(vals: list[Any], tau: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        cols = np.stack([np.broadcast_to(np.asarray(x, dtype=float), shape) for x in vals], -1)
        M = cols[:, n:n + m * m].reshape(-1, m, m)
        rhs = tau - cols[:, n + m * m:]
        return np.concatenate([cols[:, :n], np.linalg.solve(M, rhs[..., None])[..., 0]], -1)

    return single, batch


def lambdify(pr: Problem, cse: bool) -> Impl:
    """SymPy ``lambdify`` (NumPy module), without or with common subexpressions."""
    f = sp.lambdify(pr.args, pr.exprs, modules="numpy", cse=cse)
    single_asm, batch_asm = _assemble(pr)

    def single(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        return single_asm(f(*q, *eta, *tau, *p), tau)

    def batch(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        vals = f(*q.T, *eta.T, *tau.T, *p)
        return batch_asm(vals, tau, (q.shape[0],))

    return Impl("sympy lambdify" + (" (cse=True)" if cse else ""), single, batch)


def symengine(pr: Problem) -> Impl:
    """SymEngine ``Lambdify`` with CSE, LLVM backend where SymEngine was built with it."""
    try:
        import symengine as se
    except ImportError as exc:
        raise Unavailable(f"symengine not installed ({exc})") from None
    args = [se.sympify(a) for a in pr.args]
    exprs = [se.sympify(e) for e in pr.exprs]
    note = "LLVM backend"
    try:
        f = se.Lambdify(args, exprs, backend="llvm", cse=True, opt_level=3)
    except (ValueError, RuntimeError, TypeError):
        f = se.Lambdify(args, exprs, backend="lambda", cse=True)
        note = "lambda backend (this SymEngine build has no LLVM)"
    # SymEngine's own CSE is checked against the plain lambda at a random point: some
    # versions (0.11) return wrong values with cse=True for some expressions.
    x = np.random.default_rng(0).uniform(0.5, 1.5, len(args))
    plain = se.Lambdify(args, exprs, backend="lambda", cse=False)(x)
    if not np.allclose(f(x), plain, rtol=1e-9, atol=1e-12):
        backend = "llvm" if note.startswith("LLVM") else "lambda"
        f = se.Lambdify(args, exprs, backend=backend, cse=False)
        note += "; cse=False (cse=True gives wrong values in this SymEngine)"
    n, m = len(pr.q), len(pr.eta)

    def single(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        v = f(np.concatenate([q, eta, tau, p]))
        M = v[n:n + m * m].reshape(m, m)
        return np.concatenate([v[:n], np.linalg.solve(M, tau - v[n + m * m:])])

    def batch(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        x = np.concatenate([q, eta, tau, np.broadcast_to(p, (q.shape[0], len(p)))], axis=1)
        v = f(x)
        M = v[:, n:n + m * m].reshape(-1, m, m)
        rhs = tau - v[:, n + m * m:]
        return np.concatenate([v[:, :n], np.linalg.solve(M, rhs[..., None])[..., 0]], -1)

    return Impl(f"symengine Lambdify ({note.split(' (')[0]})", single, batch, note,
                {"version": se.__version__})


def pydy(pr: Problem, generator: str = "cython") -> Impl:
    """PyDy's generated ODE function (form M(q) u' = F, q' = G), cython where it builds."""
    try:
        import pydy as pydy_mod
        from pydy.codegen.ode_function_generators import generate_ode_function
        from sympy.physics.mechanics import dynamicsymbols
    except ImportError as exc:
        raise Unavailable(f"pydy not installed ({exc})") from None
    qt = [dynamicsymbols(s.name) for s in pr.q]
    ut = [dynamicsymbols(s.name) for s in pr.eta]
    rt = [dynamicsymbols(s.name) for s in pr.tau]
    sub = dict(zip(pr.q + pr.eta + pr.tau, qt + ut + rt, strict=True))
    F = (sp.Matrix(pr.tau) - pr.Vr).xreplace(sub)
    M = pr.Mr.xreplace(sub)
    G = pr.qdot.xreplace(sub)
    note = generator
    tmp = tempfile.mkdtemp(prefix="nhgen-bench-pydy-")
    kwargs = dict(constants=pr.p, mass_matrix=M, coordinate_derivatives=G, specifieds=rt,
                  constants_arg_type="array", specifieds_arg_type="array")
    try:
        if generator == "cython":
            kwargs["tmp_dir"] = tmp
        f = generate_ode_function(F, qt, ut, generator=generator, **kwargs)
    except Exception as exc:  # noqa: BLE001 - cython may not build: fall back to lambdify
        if generator != "cython":
            raise Unavailable(f"pydy failed ({type(exc).__name__}: {exc})") from None
        kwargs.pop("tmp_dir", None)
        f = generate_ode_function(F, qt, ut, generator="lambdify", **kwargs)
        note = f"lambdify (cython failed: {type(exc).__name__}: {' '.join(str(exc).split())[:120]})"
    nq = len(pr.q)

    def single(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        return np.asarray(f(np.concatenate([q, eta]), 0.0, tau, p))

    _ = nq
    return Impl(f"PyDy ODE function ({note.split(' (')[0]})", single, None, note,
                {"version": pydy_mod.__version__})


def symforce(pr: Problem) -> Impl:
    """SymForce's generated Python function (sympy symbolic API) + a NumPy solve."""
    try:
        import symforce as sfm

        try:
            sfm.set_symbolic_api("sympy")
        except Exception:  # noqa: BLE001 - already set in this process
            pass
        import symforce.symbolic as sf
        from symforce import codegen
        from symforce.values import Values
    except Exception as exc:  # noqa: BLE001
        raise Unavailable(f"symforce not importable ({type(exc).__name__}: {exc})") from None
    try:
        inputs = Values(q=sf.Matrix(pr.q), eta=sf.Matrix(pr.eta), tau=sf.Matrix(pr.tau),
                        p=sf.Matrix(pr.p))
        outputs = Values(qdot=sf.Matrix(pr.qdot), Mr=sf.Matrix(pr.Mr), Vr=sf.Matrix(pr.Vr))
        cg = codegen.Codegen(inputs=inputs, outputs=outputs, config=codegen.PythonConfig(),
                             name=f"{pr.model}_fd_blocks")
        out_dir = Path(tempfile.mkdtemp(prefix="nhgen-bench-symforce-"))
        data = cg.generate_function(output_dir=out_dir, skip_directory_nesting=True)
        gen_file = Path(data.generated_files[0])
        sys.path.insert(0, str(gen_file.parent))
        try:
            mod = importlib.import_module(gen_file.stem)
        finally:
            sys.path.pop(0)
        fn = getattr(mod, f"{pr.model}_fd_blocks")
    except Exception as exc:  # noqa: BLE001
        raise Unavailable(f"symforce codegen failed ({type(exc).__name__}: "
                          f"{' '.join(str(exc).split())[:200]})") from None
    m = len(pr.eta)

    def single(q: np.ndarray, eta: np.ndarray, tau: np.ndarray, p: np.ndarray) -> np.ndarray:
        qd, M, V = fn(q, eta, tau, p)
        rhs = tau - np.asarray(V, dtype=float).reshape(m)
        etad = np.linalg.solve(np.asarray(M, dtype=float).reshape(m, m), rhs)
        return np.concatenate([np.asarray(qd, dtype=float).reshape(-1), etad])

    return Impl("SymForce generated Python", single, None, "PythonConfig, sympy API",
                {"version": getattr(sfm, "__version__", "?")})
