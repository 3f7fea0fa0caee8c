"""Singularity monitor for the decoupling matrix Phi of a generated output family.

What can make Phi singular is derived, not typed in here: the derivation factors det Phi and
emits, per family, the kernel ``<fam>_det_factors`` (one value per factor) and the manifest's
``families[fam]["singular_set"]`` (each factor's SymPy string, ``kind`` and ``condition``,
in the kernel's order; factors without multiplicity or constant coefficient, so their
product is not det Phi). :class:`DetFactors` binds the two for one family. Kinds:

* ``state``: vanishes on a set of configurations (for wmr: the heading normal to the path,
  paper 000 eq. 27-28, or the modified output's heading term from eq. 29);
* ``parameter``: vanishes for some parameter values only (wmr: L = 0, eq. 23-24);
* ``never``: cannot vanish for admissible (positive) parameters;
* ``pole``: a denominator factor (det Phi blows up where it vanishes).

Normalisation (dimensionless, 0 = vanished, about 1 when regular), the same rule for every
family and model:

* a ``state`` or ``pole`` factor f is measured against its rate along a direction ``dq`` in
  the coordinates that the caller passes (for the path follower: a unit turn of the heading
  at fixed position), ``|f| / sqrt(f^2 + (df/ds)^2)`` with ``df/ds = (df/dq) dq`` from the
  derived Jacobian kernel ``<fam>_det_factors_D_q``. For a factor sinusoidal in that angle,
  ``f = F sin(s - s0)``, it is ``|sin(s - s0)|``: the angular distance to the zero set to
  first order, independent of the factor's units and of the path's size (for the standard
  wmr families it equals the former beta / |P_0 - P_f| and beta / |(A, B)|). Without
  ``dq`` the rate is the gradient norm over all coordinates (mixed units). A factor constant
  along ``dq`` (df/ds = 0) is 1 unless it is exactly 0;
* a ``parameter`` factor is ``|f(p)| / |f(p_default)|`` with the model's default
  parameters (1 at the defaults; 0 when it vanishes);
* ``never`` factors are not monitored.

:class:`SingularityMonitor` decides when a sample counts as singular: ``|det Phi|``
non-finite or zero, the smallest normalised ``state`` factor below ``factor_min``,
``cond Phi`` above ``cond_max``, or det Phi changing sign between two consecutive samples
on the same path (the zero was crossed inside a control period). A linearizing torque
above ``torque_max`` stops the run as ``diverged`` (same diagnostics), so nothing
overflows. The event names the vanished factor by its manifest string, kind and condition.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from runtime.package import layout

__all__ = ["REASONS", "DetFactors", "Factor", "SingularityMonitor", "rate_normalised",
           "solve_rows"]

#: Kinds of factor the manifest's singular_set uses.
KINDS = ("state", "parameter", "never", "pole")

#: Codes of :meth:`SingularityMonitor.codes`, in the order they are tested (the first
#: that holds is reported); TORQUE is the controller's (a ``diverged`` stop).
DET_ZERO, FACTOR, COND, SIGN_CHANGE, TORQUE = 1, 2, 3, 4, 5
REASONS = {DET_ZERO: "det_zero", FACTOR: "factor", COND: "cond", SIGN_CHANGE: "sign_change",
           TORQUE: "torque"}


def solve_rows(Phi: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve ``Phi u = rhs`` for a batch of 2x2 systems by Cramer's rule.

    Parameters
    ----------
    Phi : ndarray, shape (N, 4)
        Row-major entries.
    rhs : ndarray, shape (N, 2)

    Returns
    -------
    u : ndarray, shape (N, 2)
        Zero where det Phi is zero or not finite.
    det : ndarray, shape (N,)
    cond : ndarray, shape (N,)
        2-norm condition number from the Frobenius norm and the determinant (inf where det
        is zero or not finite).
    """
    a, b, c, d = Phi[:, 0], Phi[:, 1], Phi[:, 2], Phi[:, 3]
    with np.errstate(invalid="ignore", over="ignore"):  # a diverged state's inf entries
        det = a * d - b * c
    r0, r1 = rhs[:, 0], rhs[:, 1]
    ok = np.isfinite(det) & (det != 0.0)
    u = np.zeros((len(det), 2))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        u[:, 0] = (d * r0 - b * r1) / det
        u[:, 1] = (a * r1 - c * r0) / det
        f2 = a * a + b * b + c * c + d * d
        cond = (f2 + np.sqrt(np.maximum(f2 * f2 - 4.0 * det * det, 0.0))) / (2.0 * np.abs(det))
    if not ok.all():
        u[~ok] = 0.0
        cond = np.where(ok, cond, math.inf)
    return u, det, cond


def rate_normalised(f: np.ndarray, rate2: np.ndarray) -> np.ndarray:
    """``|f| / sqrt(f^2 + rate2)`` (0 where that is 0/0 or f is not finite): a state or pole
    factor's size against its squared rate ``rate2`` (module docstring, "Normalisation")."""
    size = np.sqrt(f * f + rate2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(size > 0.0, np.abs(f) / size, 0.0)
    return np.where(np.isfinite(f), ratio, 0.0)


@dataclass(frozen=True)
class Factor:
    """One factor of det Phi as the manifest's ``singular_set`` lists it."""

    expr: str       #: SymPy string of the factor
    kind: str       #: state, parameter, never or pole
    condition: str  #: when it vanishes (or why it cannot)


class DetFactors:
    """The factors of det Phi of one output family: generated kernel + manifest entries.

    Parameters
    ----------
    kernels : module
        Generated kernel module (``runtime.package.kernels.load``), with ``MANIFEST``, ``KERNELS``,
        ``DEFAULTS`` and the ``<family>_det_factors`` kernel.
    family : str
        Output family name (a key of ``MANIFEST["families"]``).
    p : ndarray
        Model parameters the factors are evaluated with.

    Raises
    ------
    ValueError
        If the package has no factor kernel or singular_set for ``family``, or they
        disagree in length.
    """

    def __init__(self, kernels: ModuleType, family: str, p: np.ndarray):
        name = f"{family}_det_factors"
        entries = layout.family(kernels, family).factors
        if not entries or not hasattr(kernels, name):
            raise ValueError(f"family {family!r}: the generated package has no {name} kernel "
                             "or singular_set (run `make derive`)")
        self.family = family
        self.factors = tuple(Factor(str(e["factor"]), str(e["kind"]), str(e.get("condition", "")))
                             for e in entries)
        unknown = {f.kind for f in self.factors} - set(KINDS)
        if unknown:
            raise ValueError(f"family {family!r}: unknown factor kinds {sorted(unknown)}")
        if layout.width(kernels, name) != len(self.factors):
            raise ValueError(f"{name} returns {layout.width(kernels, name)} values, "
                             f"singular_set has {len(self.factors)} entries")
        self._fn = getattr(kernels, name)
        if not hasattr(kernels, name + "_D_q"):
            raise ValueError(f"family {family!r}: the generated package has no {name}_D_q "
                             "kernel (run `make derive`)")
        self._grad = getattr(kernels, name + "_D_q")
        self._args = layout.args(kernels, name)
        self.p = np.asarray(p, dtype=float)
        self._p_default = np.asarray(kernels.DEFAULTS, dtype=float)
        self._kind = np.array([f.kind for f in self.factors])
        self._default_scale: np.ndarray | None = None

    def values(self, q: np.ndarray, eta: np.ndarray, c: np.ndarray | None = None,
               p: np.ndarray | None = None) -> np.ndarray:
        """Factor values at (q, eta) for constants ``c``, in the manifest's order."""
        env = {"q": np.asarray(q, dtype=float), "eta": np.asarray(eta, dtype=float),
               "c": c, "p": self.p if p is None else p}
        return np.asarray(self._fn(*(env[a] for a in self._args)), dtype=float)

    def gradient(self, q: np.ndarray, eta: np.ndarray, c: np.ndarray | None = None) -> np.ndarray:
        """d(factors)/dq at (q, eta) from the generated ``<fam>_det_factors_D_q`` kernel."""
        env = {"q": np.asarray(q, dtype=float), "eta": np.asarray(eta, dtype=float),
               "c": c, "p": self.p}
        return np.asarray(self._grad(*(env[a] for a in self._args)), dtype=float)

    def normalised(self, q: np.ndarray, eta: np.ndarray, c: np.ndarray | None = None,
                   dq: np.ndarray | None = None, values: np.ndarray | None = None,
                   grad: np.ndarray | None = None) -> np.ndarray:
        """Dimensionless size of each factor (0 = vanished; inf for ``never`` factors).

        Parameters
        ----------
        q, eta, c
            State and family constants.
        dq : ndarray, optional
            Direction in ``q`` along which state and pole factors are measured (per unit of
            the angle s it turns); default: the gradient over all coordinates.
        values : ndarray, optional
            :meth:`values` at (q, eta, c), if already computed.
        grad : ndarray, optional
            :meth:`gradient` at (q, eta, c), if already computed.
        """
        q = np.asarray(q, dtype=float)
        f = self.values(q, eta, c) if values is None else np.asarray(values, dtype=float)
        out = np.full(f.shape, math.inf)
        geo = (self._kind == "state") | (self._kind == "pole")
        if geo.any():
            if grad is None:
                grad = self.gradient(q, eta, c)  # (k_f, n), derived by the engine
            rate2 = (np.square(grad @ np.asarray(dq, dtype=float)) if dq is not None
                     else np.sum(np.square(grad), axis=1))
            out[geo] = rate_normalised(f, rate2)[geo]
        par = self._kind == "parameter"
        if par.any():
            if self._default_scale is None:  # parameter factors do not depend on the state
                self._default_scale = np.abs(self.values(q, eta, c, self._p_default))
            ref = self._default_scale
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.where(ref > 0.0, np.abs(f) / ref, np.where(f == 0.0, 0.0, 1.0))
            out[par] = rel[par]
        return out

    def state_min(self, norm: np.ndarray) -> float:
        """Smallest normalised ``state`` factor (inf if the family has none)."""
        sel = norm[self._kind == "state"]
        return float(sel.min()) if sel.size else math.inf

    def vanished(self, norm: np.ndarray, sign_change: bool = False) -> int:
        """Index of the factor that vanished: the smallest normalised one.

        For a sign change of det Phi only ``state`` and ``pole`` factors are candidates
        (``never`` and ``parameter`` factors are constant along a run).
        """
        cand = [i for i, f in enumerate(self.factors)
                if f.kind in (("state", "pole") if sign_change else ("state", "pole", "parameter"))]
        if not cand:
            cand = list(range(len(self.factors)))
        return min(cand, key=lambda i: float(norm[i]))



@dataclass(frozen=True)
class SingularityMonitor:
    """When a sample of Phi counts as singular, and the event reported then.

    Attributes
    ----------
    cond_max : float
        Largest acceptable 2-norm condition number of Phi.
    factor_min : float
        Smallest acceptable normalised size of a ``state`` factor of det Phi (see the
        module docstring: about 1 in regular configurations, the angular distance to the
        factor's zero set to first order).
    torque_max : float
        A torque above this [N m] stops the run as ``diverged`` (the linearizing torque
        grows without bound next to a singular Phi; this keeps it finite).
    """

    cond_max: float = 1e4
    factor_min: float = 1e-3
    torque_max: float = 1e5

    @staticmethod
    def codes(det: np.ndarray, det_prev: np.ndarray, cond: np.ndarray, factor: np.ndarray,
              cond_max: Any, factor_min: Any) -> np.ndarray:
        """Why each sample is singular, as a code of :data:`REASONS` (0: regular).

        The one definition of the monitor's test, over arrays of samples: ``det`` det Phi
        now, ``det_prev`` at the previous sample on the same path (nan if none), ``cond``
        cond Phi, ``factor`` the smallest normalised ``state`` factor; ``cond_max`` and
        ``factor_min`` the bounds (scalars or per sample). The first reason that holds, in
        the order of :data:`REASONS`.
        """
        crossed = (det_prev == det_prev) & (det_prev != 0.0) & ((det > 0.0) != (det_prev > 0.0))
        code = np.where(crossed, SIGN_CHANGE, 0)
        code = np.where(cond > cond_max, COND, code)
        code = np.where(factor < factor_min, FACTOR, code)
        return np.where(np.isfinite(det) & (det != 0.0), code, DET_ZERO)

    def reason(self, code: int, cond: float, factor: float, torque: float) -> str:
        """The text of reason ``code`` for one sample."""
        if code == DET_ZERO:
            return "det Phi is zero or not finite"
        if code == FACTOR:
            return f"normalised factor {factor:.3g} below factor_min = {self.factor_min:.3g}"
        if code == COND:
            return f"cond Phi = {cond:.3g} exceeds cond_max = {self.cond_max:.3g}"
        if code == SIGN_CHANGE:
            return "det Phi changed sign within a control period"
        return (f"linearizing torque {torque:.3g} N m exceeds torque_max = "
                f"{self.torque_max:.3g} N m")

    def event(self, *, t: float, q: np.ndarray, eta: np.ndarray, factors: DetFactors,
              c: np.ndarray | None, det: float, cond: float, reason: str,
              state: dict[str, float], dq: np.ndarray | None = None,
              point: tuple[float, float] | None = None) -> dict[str, Any]:
        """The ``singular_phi`` event dict: time, state, det, cond and the vanished factor.

        Keyword arguments only (a positional call once passed a family name where the
        factors belong).

        Parameters
        ----------
        t : float
        q, eta : ndarray
            Coordinates and speeds.
        factors : DetFactors
            Factors of the family in use.
        c : ndarray or None
            Family constants.
        det, cond : float
        reason : str
            From :meth:`reason` (or the caller's, e.g. a zero crossing).
        state : dict
            Named state values to report (coordinates, speeds and any derived ones).
        dq : ndarray, optional
            Direction for :meth:`DetFactors.normalised`.
        point : (float, float), optional
            Where the robot is in the plane (for figures).
        """
        vals = factors.values(q, eta, c)
        nrm = factors.normalised(q, eta, c, dq, vals)
        i = factors.vanished(nrm, sign_change="changed sign" in reason)
        f = factors.factors[i]
        where = ", ".join(f"{k} = {v:.4g}" for k, v in state.items())
        ev = {
            "type": "singular_phi",
            "time": t,
            "state": dict(state),
            "family": factors.family,
            "det_phi": det,
            "cond_phi": cond,
            "factor": f.expr,
            "factor_kind": f.kind,
            "factor_condition": f.condition,
            "factors": {g.expr: float(v) for g, v in zip(factors.factors, vals, strict=True)},
            "normalised_factors": {g.expr: float(v)
                                   for g, v in zip(factors.factors, nrm, strict=True)
                                   if g.kind != "never"},
            "reason": reason,
            "message": (f"singular decoupling matrix at t = {t:.4f} s ({reason}); vanishing "
                        f"{f.kind} factor: {f.condition or f.expr}; state {where}"),
        }
        if point is not None:
            ev["point"] = [float(point[0]), float(point[1])]
        return ev
