"""Physical rules for numbers that describe a robot, one function per rule (NumPy only).

Every place numbers enter calls these: a model file's defaults (derive/mechanics/checks.py),
a URDF file's values (derive/urdf/read.py) and a scenario's parameters (the runtime). Each
returns a list of problems, one phrase each ("mass -2 kg is negative"), empty when the
values are physical; the caller adds where they came from and the fix.

Rules:
    mass       finite, >= 0 (0: a massless frame), at most :data:`MAX_VALUE` (SI units);
    inertia    the tensor I about the centre of mass, symmetric and finite, its principal
               moments l1 <= l2 <= l3 those of a mass distribution:
                   l1 >= -tol * scale                 (positive semi-definite),
                   l1 + l2 - l3 >= -tol * scale       (triangle inequality),
               with ``tol`` relative (:data:`TOLERANCE` = 1e-6) and ``scale`` the largest
               principal moment of the robot (by default the tensor's own); a massless frame
               has I = 0, a point mass m > 0 with I = 0 is fine. Within the tolerance a
               URDF's tensor is replaced by the nearest positive semi-definite one
               (:func:`nearest_psd`, Higham 1988: negative eigenvalues set to 0);
    radius     finite and > 0 (a wheel, a disc: its centre above the floor);
    gravity    three finite entries.
"""

from __future__ import annotations

import math

import numpy as np

#: The largest magnitude of a physical value in SI units (a model default, a URDF number, a
#: scenario parameter): a 1e15 kg link is a typo, and its products overflow the kernels.
MAX_VALUE = 1e12
#: Relative tolerance of the inertia rules: a tensor's smallest principal moment and the
#: triangle inequality may miss by this times the robot's largest principal moment.
TOLERANCE = 1e-6


def number_problems(value, what: str, unit: str) -> list[str]:
    """A real, finite number of magnitude at most :data:`MAX_VALUE`."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.number):
        return [f"{what} {value!r} is not a number"]
    if not math.isfinite(value):
        return [f"{what} {value:g} {unit} is not finite"]
    if abs(value) > MAX_VALUE:
        return [f"{what} {value:g} {unit} is larger than {MAX_VALUE:g} {unit} in magnitude"]
    return []


def mass_problems(mass) -> list[str]:
    """Mass in kg: finite, not negative, at most :data:`MAX_VALUE`."""
    problems = number_problems(mass, "mass", "kg")
    if not problems and mass < 0:
        problems.append(f"mass {mass:g} kg is negative")
    return problems


def principal_moments(tensor) -> np.ndarray:
    """The eigenvalues l1 <= l2 <= l3 of the symmetric 3x3 tensor."""
    return np.linalg.eigvalsh(np.asarray(tensor, dtype=float))


def inertia_problems(mass: float | None, tensor, tol: float = TOLERANCE,
                     scale: float | None = None) -> list[str]:
    """The rules of the module docstring for the inertia ``tensor`` (3x3, kg m^2, about the
    centre of mass) of a body of ``mass`` kg (None: a body whose mass is counted elsewhere,
    e.g. a rotor of a model file); ``scale`` (kg m^2) is what ``tol`` is relative to
    (default: the tensor's largest principal moment)."""
    J = np.asarray(tensor, dtype=float)
    if J.shape != (3, 3):
        return [f"inertia tensor of shape {J.shape}, not 3x3"]
    if not np.isfinite(J).all():
        return ["inertia tensor has entries that are not finite"]
    if np.abs(J).max() > MAX_VALUE:
        return [f"inertia tensor entry {np.abs(J).max():g} kg m^2 is larger than "
                f"{MAX_VALUE:g} in magnitude"]
    if np.abs(J - J.T).max() > 0:
        return ["inertia tensor is not symmetric"]
    if mass == 0:
        return [] if not J.any() else ["mass 0 kg with a non-zero inertia tensor"]
    l1, l2, l3 = principal_moments(J)
    scale = max(l3, 0.0) if scale is None else scale
    bound = tol * scale
    shown = f"principal moments {l1:.4g}, {l2:.4g}, {l3:.4g} kg m^2"
    if l1 < -bound:
        return [f"inertia tensor is not positive semi-definite ({shown}; the tolerance is "
                f"{bound:.3g} = {tol:g} x {scale:.4g} kg m^2)"]
    if l1 + l2 - l3 < -bound:
        return [f"{shown} break the triangle inequality l1 + l2 >= l3 (by "
                f"{l3 - l1 - l2:.3g} kg m^2, more than the tolerance {bound:.3g}): no mass "
                "distribution has them"]
    return []


def nearest_psd(tensor) -> tuple[np.ndarray, float]:
    """The nearest positive semi-definite tensor in the Frobenius norm (Higham 1988: the
    eigen-decomposition with negative eigenvalues set to 0) and its distance to ``tensor``."""
    J = np.asarray(tensor, dtype=float)
    lam, V = np.linalg.eigh(J)
    fixed = (V * np.clip(lam, 0.0, None)) @ V.T
    fixed = (fixed + fixed.T) / 2
    return fixed, float(np.linalg.norm(fixed - J))


def radius_problems(radius, what: str = "radius") -> list[str]:
    """A radius in m: finite and positive."""
    problems = number_problems(radius, what, "m")
    if not problems and radius <= 0:
        problems.append(f"{what} {radius:g} m is not positive")
    return problems


def gravity_problems(vector) -> list[str]:
    """Gravity in m/s^2: a vector of three finite numbers."""
    try:
        entries = list(vector)
    except TypeError:
        return [f"{vector!r} is not a vector (gx, gy, gz)"]
    if len(entries) != 3:
        return [f"{len(entries)} entries, not three (gx, gy, gz)"]
    problems = []
    for axis, value in zip("xyz", entries, strict=True):
        problems += number_problems(value, f"g{axis}", "m/s^2")
    return problems
