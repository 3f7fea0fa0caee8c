"""Curves of the crack-sealing task (paper 001 section 3 and 6.1).

Every curve is a map sigma -> P(sigma) in the plane for sigma in [0, 1], with its first and
second derivatives; a :class:`TimeLaw` sigma(t) turns it into a trajectory. Section 6.1's
platform path is a third-order polynomial time law for x_F and a second-order polynomial
y_F = f(x_F): :class:`QuadraticPath` with the cubic rest-to-rest :class:`TimeLaw` is exactly
that (x_F(t) is cubic in t, y_F a quadratic in x_F). The crack (the end-effector path) is a
:class:`WavyCrack` or a :class:`SplineCrack` through given points; the car-like platform may
instead follow a :class:`FreePath`, a cubic Bezier curve that starts along the platform axis
and whose curvature stays within the steering limit (section 3: "choose it so that it is smooth
and that its curvature does not violate any steering angle constraints").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline


@dataclass(frozen=True)
class TimeLaw:
    """Cubic rest-to-rest time law sigma(t) = 3 tau^2 - 2 tau^3, tau = t / T (held after T)."""

    duration: float  # T [s]

    def __call__(self, t: float) -> tuple[float, float, float]:
        """sigma, sigma' [1/s], sigma'' [1/s^2] at time t [s]."""
        T = self.duration
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        if t >= T:
            return 1.0, 0.0, 0.0
        tau = t / T
        return 3 * tau**2 - 2 * tau**3, 6 * tau * (1 - tau) / T, (6 - 12 * tau) / T**2


class Curve:
    """A planar curve P(sigma), sigma in [0, 1]."""

    def derivatives(self, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """P, dP/dsigma, d2P/dsigma2, each shape (2,)."""
        raise NotImplementedError

    def point(self, sigma: float) -> np.ndarray:
        return self.derivatives(sigma)[0]

    def sample(self, n: int = 400) -> np.ndarray:
        """Points along the curve, shape (n, 2)."""
        return np.array([self.point(s) for s in np.linspace(0.0, 1.0, n)])

    def curvature(self, sigma: float) -> float:
        """Signed curvature [1/m] (positive turning left)."""
        _, d1, d2 = self.derivatives(sigma)
        return float((d1[0] * d2[1] - d1[1] * d2[0]) / np.hypot(*d1) ** 3)

    def at(self, law: TimeLaw, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position [m], velocity [m/s], acceleration [m/s^2] at time t along the time law."""
        s, sd, sdd = law(t)
        p, d1, d2 = self.derivatives(s)
        return p, d1 * sd, d2 * sd**2 + d1 * sdd


@dataclass(frozen=True)
class QuadraticPath(Curve):
    """y = c0 + c1 x + c2 x^2 from start to end, with x linear in sigma (section 6.1).

    ``c2`` [1/m] is the quadratic coefficient; c0 and c1 follow from the two end points.
    """

    start: tuple[float, float]
    end: tuple[float, float]
    c2: float

    def __post_init__(self) -> None:
        if abs(self.end[0] - self.start[0]) < 1e-9:
            raise ValueError("a path y = f(x) needs different start and end x")

    @property
    def coefficients(self) -> tuple[float, float, float]:
        (x0, y0), (xf, yf), c2 = self.start, self.end, self.c2
        c1 = (yf - y0) / (xf - x0) - c2 * (xf + x0)
        return y0 - c1 * x0 - c2 * x0**2, c1, c2

    def derivatives(self, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        c0, c1, c2 = self.coefficients
        dx = self.end[0] - self.start[0]
        x = self.start[0] + dx * sigma
        slope = c1 + 2 * c2 * x
        return (np.array([x, c0 + c1 * x + c2 * x**2]), np.array([dx, slope * dx]),
                np.array([0.0, 2 * c2 * dx**2]))


@dataclass(frozen=True)
class WavyCrack(Curve):
    """The chord from start to end plus ``waves`` half-sines of ``amplitude`` [m] to its left."""

    start: tuple[float, float]
    end: tuple[float, float]
    amplitude: float
    waves: float

    def derivatives(self, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        a, b = np.asarray(self.start, float), np.asarray(self.end, float)
        chord = b - a
        normal = np.array([-chord[1], chord[0]]) / np.hypot(*chord)
        w = np.pi * self.waves
        A = self.amplitude
        return (a + chord * sigma + A * np.sin(w * sigma) * normal,
                chord + A * w * np.cos(w * sigma) * normal,
                -A * w**2 * np.sin(w * sigma) * normal)


class SplineCrack(Curve):
    """A cubic spline through given points, parametrized by normalized chord length."""

    def __init__(self, points: np.ndarray):
        pts = np.asarray(points, float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise ValueError("crack points must be a list of at least two [x, y] pairs")
        seg = np.hypot(*np.diff(pts, axis=0).T)
        if np.any(seg < 1e-9):
            raise ValueError("crack points must be distinct")
        s = np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()
        self.points = pts
        self._spline = CubicSpline(s, pts, axis=0, bc_type="natural")

    def derivatives(self, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        sp_ = self._spline
        return sp_(sigma), sp_(sigma, 1), sp_(sigma, 2)


@dataclass(frozen=True)
class FreePath(Curve):
    """Cubic Bezier curve P0 -> P3 leaving P0 along ``start_direction`` and reaching P3 along
    ``end_direction`` (unit vectors), tangent lengths ``k`` times the chord."""

    start: tuple[float, float]
    end: tuple[float, float]
    start_direction: tuple[float, float]
    end_direction: tuple[float, float]
    k: float

    def derivatives(self, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        p0, p3 = np.asarray(self.start, float), np.asarray(self.end, float)
        L = self.k * np.hypot(*(p3 - p0))
        p1 = p0 + L * np.asarray(self.start_direction, float)
        p2 = p3 - L * np.asarray(self.end_direction, float)
        s, u = sigma, 1 - sigma
        pos = u**3 * p0 + 3 * u**2 * s * p1 + 3 * u * s**2 * p2 + s**3 * p3
        d1 = 3 * u**2 * (p1 - p0) + 6 * u * s * (p2 - p1) + 3 * s**2 * (p3 - p2)
        d2 = 6 * u * (p2 - 2 * p1 + p0) + 6 * s * (p3 - 2 * p2 + p1)
        return pos, d1, d2

    def max_curvature(self, n: int = 401) -> float:
        return max(abs(self.curvature(s)) for s in np.linspace(0.0, 1.0, n))


def free_path(origin: tuple[float, float], end: tuple[float, float], heading: float,
              max_curvature: float, end_heading: float | None = None,
              accept: Callable[[FreePath], bool] | None = None,
              direction: str = "auto") -> FreePath:
    """The smoothest :class:`FreePath` (least peak curvature) for a car-like platform.

    It leaves ``start`` along the platform axis at ``heading`` [rad], ``direction`` "forward",
    "backward" or "auto" (whichever points more towards ``end``), so the steering angle
    starts at zero; it arrives
    along ``end_heading`` (default: the chord direction). Candidates (tangent lengths) that
    ``accept`` rejects (e.g. ones that take the crack out of the arm's reach) are skipped.
    Raises ValueError when no candidate is accepted or the best one's peak curvature exceeds
    ``max_curvature`` [1/m].
    """
    chord = np.asarray(end, float) - np.asarray(origin, float)
    axis = np.array([np.cos(heading), np.sin(heading)])
    forward = {"forward": True, "backward": False, "auto": bool(axis @ chord >= 0)}[direction]
    d0 = axis if forward else -axis
    d1 = (chord / np.hypot(*chord) if end_heading is None
          else np.array([np.cos(end_heading), np.sin(end_heading)]))
    candidates = [FreePath(tuple(origin), tuple(end), tuple(d0), tuple(d1), float(k))
                  for k in np.linspace(0.02, 1.2, 60)]
    if accept is not None:
        candidates = [c for c in candidates if accept(c)]
    if not candidates:
        raise ValueError("no smooth free path keeps the task feasible (arm's reach)")
    best = min(candidates, key=lambda c: c.max_curvature())
    if best.max_curvature() > max_curvature:
        raise ValueError(f"no smooth free path within the steering limit: peak curvature "
                         f"{best.max_curvature():.3f} 1/m > {max_curvature:.3f} 1/m")
    return best
