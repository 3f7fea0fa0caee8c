"""Singularity monitor for the decoupling matrix Phi of the wmr output families.

det Phi factors (paper 000 eq. 22, 27, 28; the modified families derived from eq. 29 with
a1, a2 held constant, checked against the generated ``<fam>_det_decoupling`` kernels in
``tests/numeric``). With c = r / (2b), heading phi, look-ahead point P_L and

    alpha = (P_L - P_f) . u,     beta = (y0 - yf) cos phi - (x0 - xf) sin phi   (circle)
    alpha = A cos phi + B sin phi, beta = B cos phi - A sin phi                  (line)

(u the unit heading, d_k = |P_L - P_f|, n = sqrt(A^2 + B^2)) the determinants are

    circle           det = L r^2 / (2 b d_k) * beta
    line             det = L r^2 / (2 b n)   * beta
    *_modified       det = r^2 / (2 b d_k or n) * (L a1 beta - b a2 (1 - a1) alpha)

so Phi is singular when L = 0 (eq. 23-24: the wheel-axis centre as output point), when the
heading is normal to the path (beta = 0, eq. 27-28), or, for the modified output, when
L a1 beta = b a2 (1 - a1) alpha. The modified determinant is continuous in the heading and
has opposite signs when aligned with and opposite to the path direction, so it has a zero
on every circle of headings; with a2 chosen to turn the robot towards the path direction
the zero lies in a thin wedge next to the exactly-opposite heading whose width grows with
the lower bound on a1 (about L a1_min / b). See docs/path-following.md.

:class:`SingularityMonitor` decides when a sample counts as singular: ``|det Phi|``
non-finite or zero, the normalised state-dependent factor below ``factor_min``, ``cond Phi``
above ``cond_max``, or det Phi changing sign between two consecutive samples on the same
path (the zero was crossed inside a control period). A linearizing torque above
``torque_max`` stops the run as ``diverged`` (same diagnostics), so nothing overflows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["MODIFIED_TERM", "SingularityMonitor", "cond2", "det_factors", "normalised_factor",
           "solve2"]

MODIFIED_TERM = "heading term L a1 beta - b a2 (1 - a1) alpha"


def cond2(Phi: np.ndarray) -> float:
    """2-norm condition number of a 2x2 matrix from its Frobenius norm and determinant."""
    a, b, c, d = float(Phi[0, 0]), float(Phi[0, 1]), float(Phi[1, 0]), float(Phi[1, 1])
    det = a * d - b * c
    f2 = a * a + b * b + c * c + d * d
    if det == 0.0 or not math.isfinite(det):
        return math.inf
    disc = math.sqrt(max(f2 * f2 - 4.0 * det * det, 0.0))
    return (f2 + disc) / (2.0 * abs(det))


def solve2(Phi: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, float]:
    """Solve the 2x2 system ``Phi u = rhs`` by Cramer's rule; returns ``(u, det)``.

    The caller checks ``det`` first (this never raises; a zero det gives inf/nan-free zeros).
    """
    a, b, c, d = float(Phi[0, 0]), float(Phi[0, 1]), float(Phi[1, 0]), float(Phi[1, 1])
    det = a * d - b * c
    if det == 0.0 or not math.isfinite(det):
        return np.zeros(2), det
    r0, r1 = float(rhs[0]), float(rhs[1])
    return np.array([(d * r0 - b * r1) / det, (a * r1 - c * r0) / det]), det


def det_factors(family: str, q: np.ndarray, c: np.ndarray, p: dict[str, float]) -> dict[str, float]:
    """Factors of det Phi for a wmr output family; their product is det Phi.

    Parameters
    ----------
    family : {"circle", "line", "circle_modified", "line_modified"}
    q : ndarray, shape (4,)
        [x0, y0, theta_r, theta_l].
    c : ndarray
        Family constants ([xf, yf, R] or [A, B, C], then a1, a2 for modified families).
    p : dict
        Controller parameters by name (needs L, r, b).

    Returns
    -------
    dict
        Standard families: ``L``, ``r^2/(2b)``, ``1/d_k`` (circle) or ``1/n`` (line), and
        ``beta (heading normal to path)``; modified families: ``r^2/(2b)``, ``1/d_k`` or
        ``1/n`` and :data:`MODIFIED_TERM`. The last entry is the state-dependent factor.
    """
    L, r, b = p["L"], p["r"], p["b"]
    x0, y0 = float(q[0]), float(q[1])
    phi = r / (2.0 * b) * (float(q[2]) - float(q[3]))
    cp, sp = math.cos(phi), math.sin(phi)
    out: dict[str, float] = {"L": L, "r^2/(2b)": r * r / (2.0 * b)}
    if family.startswith("circle"):
        xf, yf = float(c[0]), float(c[1])
        xl, yl = x0 + L * cp - xf, y0 + L * sp - yf
        dk = math.hypot(xl, yl)
        alpha = xl * cp + yl * sp
        beta = (y0 - yf) * cp - (x0 - xf) * sp
        out["1/d_k"] = 1.0 / dk if dk > 0 else math.inf
    else:
        A, B = float(c[0]), float(c[1])
        alpha = A * cp + B * sp
        beta = B * cp - A * sp
        out["1/n"] = 1.0 / math.hypot(A, B)
    if family.endswith("modified"):
        a1, a2 = float(c[3]), float(c[4])
        del out["L"]  # L sits inside the heading term; with L = 0 Phi can still be regular
        out[MODIFIED_TERM] = L * a1 * beta - b * a2 * (1.0 - a1) * alpha
    else:
        out["beta (heading normal to path)"] = beta
    return out


def normalised_factor(family: str, factors: dict[str, float], p: dict[str, float],
                      q: np.ndarray, c: np.ndarray) -> float:
    """Normalised size of the state-dependent factor of det Phi (about 1 when regular)."""
    return _normalised(family, factors, p, q, c)[list(factors)[-1]]


def _normalised(family: str, factors: dict[str, float], p: dict[str, float],
                q: np.ndarray, c: np.ndarray) -> dict[str, float]:
    """Dimensionless size of the factors that can vanish (0 = vanished)."""
    L, b = p["L"], p["b"]
    scale = 1.0
    if family.startswith("circle"):
        x0, y0 = float(q[0]), float(q[1])
        scale = math.hypot(x0 - float(c[0]), y0 - float(c[1])) or 1.0
    else:
        scale = math.hypot(float(c[0]), float(c[1]))
    last = list(factors)[-1]
    res = {}
    if "L" in factors:
        res["L"] = abs(L) / b
    if family.endswith("modified"):
        res[last] = abs(factors[last]) / (scale * (abs(L) + b))
    else:
        res[last] = abs(factors[last]) / scale
    return res


@dataclass(frozen=True)
class SingularityMonitor:
    """When a sample of Phi counts as singular, and the event reported then.

    Attributes
    ----------
    cond_max : float
        Largest acceptable 2-norm condition number of Phi.
    factor_min : float
        Smallest acceptable normalised size of the state-dependent factor of det Phi
        (beta / |P_0 - P_f| for the standard outputs, the modified heading term over
        d (L + b)); both are about 1 in regular configurations.
    torque_max : float
        A torque above this [N m] stops the run as ``diverged`` (the linearizing torque
        grows without bound next to a singular Phi; this keeps it finite).
    """

    cond_max: float = 1e4
    factor_min: float = 1e-3
    torque_max: float = 1e5

    def check(self, det: float, det_prev: float, cond: float,
              factor: float = math.inf) -> str | None:
        """Reason the sample is singular, or None.

        Parameters
        ----------
        det : float
            det Phi now.
        det_prev : float
            det Phi at the previous sample on the same path (nan if none).
        cond : float
            cond Phi now.
        factor : float
            Normalised size of the state-dependent factor (see :func:`normalised_factor`).
        """
        if not math.isfinite(det) or det == 0.0:
            return "det Phi is zero or not finite"
        if factor < self.factor_min:
            return f"normalised factor {factor:.3g} below factor_min = {self.factor_min:.3g}"
        if cond > self.cond_max:
            return f"cond Phi = {cond:.3g} exceeds cond_max = {self.cond_max:.3g}"
        if math.isfinite(det_prev) and det_prev != 0.0 and (det > 0) != (det_prev > 0):
            return "det Phi changed sign within a control period"
        return None

    def event(self, t: float, x: np.ndarray, family: str, c: np.ndarray,
              p: dict[str, float], det: float, cond: float, reason: str,
              factor_values: dict[str, float] | None = None) -> dict[str, Any]:
        """The ``singular_phi`` event dict: time, state, det, cond and the vanished factor."""
        q = x[:4]
        factors = factor_values if factor_values is not None else det_factors(family, q, c, p)
        norm = _normalised(family, factors, p, q, c)
        if "changed sign" in reason:
            # L, r, b and 1/d_k cannot change sign: the heading factor crossed zero.
            vanished = list(factors)[-1]
        else:
            vanished = min(norm, key=lambda k: norm[k])
        phi = p["r"] / (2.0 * p["b"]) * (float(q[2]) - float(q[3]))
        return {
            "type": "singular_phi",
            "time": t,
            "state": {"x0": float(x[0]), "y0": float(x[1]), "theta_r": float(x[2]),
                      "theta_l": float(x[3]), "theta_r_dot": float(x[4]),
                      "theta_l_dot": float(x[5]), "phi_deg": math.degrees(phi)},
            "family": family,
            "det_phi": det,
            "cond_phi": cond,
            "factor": vanished,
            "factors": factors,
            "reason": reason,
            "message": (f"singular decoupling matrix at t = {t:.4f} s ({reason}); vanishing "
                        f"factor: {vanished}; state x0 = {x[0]:.4f} m, y0 = {x[1]:.4f} m, "
                        f"phi = {math.degrees(phi):.2f} deg"),
        }
