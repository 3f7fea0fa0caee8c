"""Temporary path generator of paper 000, section 3.

When the look-ahead point P_L is far from the desired path, a temporary circle is generated
that passes through P_L and is tangent to the desired path at a point T, travelled so that at
T its direction is the desired direction. The robot follows the temporary circle until its
look-ahead point reaches T, then the desired path is handed back (the two are tangent there,
so y1 and dy1/dt are continuous at the switch).

Readings chosen where the paper (OCR) is garbled; see also scenarios/paper000/*.toml:

* Case 1, P_L outside a circle (centre P_f, radius R) with error y1 > trigger * R
  (paper: R/2): R_t = y1 + zeta (zeta the "temporary path margin", Table 1: 0.01 m).
  The temporary circle is externally tangent to the desired one, so it is travelled in the
  opposite sense; its centre C satisfies |C - P_f| = R + R_t, |C - P_L| = R_t, which has
  two solutions mirrored about the line P_f P_L (the paper's two candidates, its Fig. 2).
* Case 2, P_L inside the circle with |y1| > trigger * R: R_t = (R + rho) / 2, rho = |P_L -
  P_f| (R/2 at the centre): the circle with diameter from P_L to the far point
  T = P_f - R e_r, internally tangent and travelled in the desired sense. At the centre
  the free direction is chosen so the temporary circle's direction at P_L is the heading.
* Case 3, P_L off a straight line with |y1| > line_trigger: R_t = line_gain * |y1| +
  line_offset (paper: "R_t = zeta y1 + R_0"), floored at (|y1| + zeta) / 2 so that a
  circle tangent to the line through P_L exists; centre on P_L's side, two candidates
  (ahead of and behind P_L along the line).
* Choice between the two candidates "with respect to the desired path direction": the
  traversal sense is fixed by the desired direction at T (opposite for external tangency,
  equal for internal tangency and for lines); of the two, take the one whose arc from P_L
  to T in that sense is shorter (the robot merges ahead, in the direction of travel).
  (The alternative, the candidate whose direction at P_L is closest to the heading, was
  tried: from 24 reversed starts outside a CW circle at 0.1 m/s it recovered 6, against 20
  for the shorter arc.)

Functions here are pure and take plain floats (:func:`arc_to` also arrays), so a batched
caller maps them per member.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.paths import TWO_PI, Circle, Line, Primitive

__all__ = ["GeneratorOptions", "TemporaryPath", "arc_to", "generate", "remaining_arc", "trigger",
           "trigger_threshold"]


@dataclass(frozen=True)
class GeneratorOptions:
    """Parameters of the temporary path generator (scenario ``[controller.generator]``).

    Attributes
    ----------
    margin : float
        zeta, Table 1's "temporary path margin" [m].
    trigger : float
        Circles: generate when |y1| > trigger * R (paper: 1/2).
    line_trigger : float
        Lines: generate when |y1| > line_trigger [m].
    line_gain : float
        Case 3 radius slope (dimensionless).
    line_offset : float
        Case 3 radius offset R_0 [m].
    hand_back_angle : float
        Hand back when the remaining arc to T is below this angle [rad].
    """

    margin: float = 0.01
    trigger: float = 0.5
    line_trigger: float = 0.5
    line_gain: float = 1.0
    line_offset: float = 0.01
    hand_back_angle: float = 0.01


@dataclass(frozen=True)
class TemporaryPath:
    """A generated temporary circle and where it meets the desired path.

    Attributes
    ----------
    circle : Circle
        The temporary circle (with its traversal sense).
    tangent_point : (float, float)
        T, where it touches the desired primitive [m].
    case : int
        1, 2 or 3 (paper's cases).
    sigma0 : float
        Arc angle from P_L to T at generation [rad].
    """

    circle: Circle
    tangent_point: tuple[float, float]
    case: int
    sigma0: float


def remaining_arc(circle: Circle, px: float, py: float, tx: float, ty: float) -> float:
    """Angle still to travel on ``circle`` (in its sense) from P=(px, py) to T, in [0, 2 pi)."""
    return float(arc_to(circle.xf, circle.yf, circle.sense, circle.angle_of(tx, ty), px, py))


def arc_to(xf: Any, yf: Any, sense: Any, angle_t: Any, px: Any, py: Any) -> np.ndarray:
    """:func:`remaining_arc` over arrays of circles (centre, sense) and tangent-point polar
    angles ``angle_t``: sense (angle_t - angle of P) mod 2 pi."""
    return np.mod(sense * (angle_t - np.arctan2(py - yf, px - xf)), TWO_PI)


def trigger_threshold(prim: Primitive, opts: GeneratorOptions) -> float:
    """|y1| above which primitive ``prim`` calls for a temporary path [m]."""
    return opts.trigger * prim.R if isinstance(prim, Circle) else opts.line_trigger


def trigger(prim: Primitive, y1: float, opts: GeneratorOptions) -> bool:
    """Whether the error ``y1`` to primitive ``prim`` calls for a temporary path."""
    return abs(y1) > trigger_threshold(prim, opts)


def _best(cands: list[tuple[Circle, tuple[float, float]]], px: float, py: float,
          case: int) -> TemporaryPath | None:
    """The candidate with the shorter arc from P to its tangent point (in its sense)."""
    best: TemporaryPath | None = None
    for circ, T in cands:
        sig = remaining_arc(circ, px, py, *T)
        if best is None or sig < best.sigma0:
            best = TemporaryPath(circ, T, case, sig)
    return best


def generate(prim: Primitive, px: float, py: float, heading: float,
             opts: GeneratorOptions) -> TemporaryPath | None:
    """Temporary circle through the look-ahead point P=(px, py), tangent to ``prim``.

    Parameters
    ----------
    prim : Circle or Line
        The desired primitive (with its direction of travel).
    px, py : float
        Look-ahead point [m].
    heading : float
        Robot heading [rad] (used only when P is at the circle's centre).
    opts : GeneratorOptions

    Returns
    -------
    TemporaryPath or None
        None if no temporary path is needed (the error is below the trigger).
    """
    y1 = prim.project(px, py).distance
    if not trigger(prim, y1, opts):
        return None
    if isinstance(prim, Circle):
        ex, ey = px - prim.xf, py - prim.yf
        rho = math.hypot(ex, ey)
        R = prim.R
        if y1 > 0:  # case 1: outside, externally tangent, opposite sense
            Rt = y1 + opts.margin
            r0, r1 = R + Rt, Rt
            erx, ery = ex / rho, ey / rho
            a = (r0 * r0 - r1 * r1 + rho * rho) / (2.0 * rho)
            h = math.sqrt(max(r0 * r0 - a * a, 0.0))
            cands = []
            for sgn in (1.0, -1.0):
                cx = prim.xf + a * erx - sgn * h * ery
                cy = prim.yf + a * ery + sgn * h * erx
                dc = math.hypot(cx - prim.xf, cy - prim.yf)
                T = (prim.xf + R * (cx - prim.xf) / dc, prim.yf + R * (cy - prim.yf) / dc)
                cands.append((Circle(cx, cy, Rt, ccw=not prim.ccw), T))
            return _best(cands, px, py, 1)
        # case 2: inside, internally tangent at the far point, same sense
        Rt = 0.5 * (R + rho)
        if rho > 1e-9:
            erx, ery = ex / rho, ey / rho
        else:  # at the centre: direction at P_L equals the heading
            ux, uy = math.cos(heading), math.sin(heading)
            erx, ery = (uy, -ux) if prim.ccw else (-uy, ux)
        cx = prim.xf + 0.5 * (rho - R) * erx
        cy = prim.yf + 0.5 * (rho - R) * ery
        T = (prim.xf - R * erx, prim.yf - R * ery)
        circ = Circle(cx, cy, Rt, ccw=prim.ccw)
        return TemporaryPath(circ, T, 2, remaining_arc(circ, px, py, *T))
    assert isinstance(prim, Line)
    e = abs(y1)
    Rt = max(opts.line_gain * e + opts.line_offset, 0.5 * (e + opts.margin))
    side = 1.0 if y1 > 0 else -1.0
    nx, ny = -prim.dy, prim.dx  # unit left normal
    foot = prim.project(px, py).point
    dx = math.sqrt(max(Rt * Rt - (Rt - e) ** 2, 0.0))
    cands = []
    for sgn in (1.0, -1.0):
        tx, ty = foot[0] + sgn * dx * prim.dx, foot[1] + sgn * dx * prim.dy
        cx, cy = tx + side * Rt * nx, ty + side * Rt * ny
        cands.append((Circle(cx, cy, Rt, ccw=side > 0), (tx, ty)))
    return _best(cands, px, py, 3)


def is_tangent(prim: Line | Circle, tmp: TemporaryPath, tol: float = 1e-9) -> bool:
    """Check that ``tmp`` touches ``prim`` at T with the same direction (for tests)."""
    T = tmp.tangent_point
    pd = prim.project(*T)
    pt = tmp.circle.project(*T)
    return (abs(pd.distance) < tol and abs(pt.distance) < tol
            and abs(pd.tangent[0] - pt.tangent[0]) < 1e-7
            and abs(pd.tangent[1] - pt.tangent[1]) < 1e-7)
