"""Keeping the configuration constraints f(q) = 0 along a simulation (projection).

A model with configuration constraints (manifest ``holonomic``: the dependent coordinates)
has kernels ``holonomic_residual(q, p)`` = f(q) and ``holonomic_jacobian(q, p)`` = df/dq.
The integrated rates q' = S(q) eta satisfy df/dq q' = 0 exactly, so f drifts only by the
integrator's error; after every step :meth:`Projection.restore` removes it by Newton's method
on the dependent coordinates q_d with the others held,

    q_d <- q_d - (df/dq_d)^-1 f(q),

(a few iterations; the speeds eta are independent and need no correction). The largest
residual |f| seen before and after projecting is kept for summary.json
(:meth:`Projection.summary`).
"""

from __future__ import annotations

from collections.abc import Callable
from types import ModuleType

import numpy as np

METHOD = ("projection: after each integration step, Newton's method on the dependent "
          "coordinates with the others held (runtime/holonomic.py)")


class Projection:
    """Projection of q onto f(q) = 0 for one model (kernels module and its manifest)."""

    def __init__(self, kernels: ModuleType, manifest: dict, tol: float = 1e-13,
                 iterations: int = 8):
        entry = manifest.get("holonomic") or {}
        names = [c["name"] for c in manifest["coordinates"]]
        self.dependent = [names.index(d) for d in entry.get("dependent", [])]
        self.kernels = kernels
        self.tol, self.iterations = tol, iterations
        self.before = 0.0  # largest |f| found after a step, before projecting
        self.after = 0.0  # largest |f| left after projecting

    @property
    def active(self) -> bool:
        return bool(self.dependent)

    def residual(self, q: np.ndarray, p: np.ndarray) -> float:
        """max |f(q)| (0 for a model without configuration constraints)."""
        if not self.active:
            return 0.0
        return float(np.abs(self.kernels.holonomic_residual(q, p)).max())

    def restore(self, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        """q with its dependent coordinates solved from f(q) = 0 (a copy)."""
        q = np.array(q, dtype=float)
        if not self.active:
            return q
        dep = self.dependent
        f = self.kernels.holonomic_residual(q, p)
        self.before = max(self.before, float(np.abs(f).max()))
        for _ in range(self.iterations):
            if np.abs(f).max() <= self.tol:
                break
            F = self.kernels.holonomic_jacobian(q, p)[..., dep]
            q[..., dep] -= np.linalg.solve(F, f[..., None])[..., 0]
            f = self.kernels.holonomic_residual(q, p)
        self.after = max(self.after, float(np.abs(f).max()))
        return q

    def summary(self) -> dict:
        """The summary.json entry: method and the largest residuals before/after projecting."""
        return {"method": METHOD, "dependent": len(self.dependent),
                "max_residual_before_projection": self.before,
                "max_residual": self.after}


def state_projector(kernels: ModuleType, p: np.ndarray, manifest: dict | None = None
                    ) -> Callable[[np.ndarray], np.ndarray] | None:
    """x = [q; eta] -> the same with q projected onto f(q) = 0 (:class:`Projection`), or
    None when the model has no configuration constraints. ``manifest`` defaults to the
    generated package's (runtime.package.kernels.manifest of ``kernels.MODEL``); the returned
    function carries its :class:`Projection` as ``.projection`` (for the summary)."""
    if manifest is None:
        from runtime.package.kernels import manifest as read

        manifest = read(kernels.MODEL)
    proj = Projection(kernels, manifest)
    if not proj.active:
        return None
    n = len(manifest["coordinates"])
    p = np.asarray(p, dtype=float)

    def onto_constraints(x: np.ndarray) -> np.ndarray:
        x = np.array(x, dtype=float)
        x[..., :n] = proj.restore(x[..., :n], p)
        return x

    onto_constraints.projection = proj  # type: ignore[attr-defined]
    return onto_constraints
