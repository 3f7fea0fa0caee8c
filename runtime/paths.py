"""Desired paths: circles (CW or CCW), directed lines, and paths of line and arc segments.

Paper 000 (after Sarkar, Yun & Kumar) assumes every path breaks into straight lines and
circular arcs (Dubins). A path is therefore a list of segments; each segment lies on a
*primitive* (a full circle or an infinite directed line) whose constants are what the
generated output kernels take:

* circle family ``c = [xf, yf, R]``, output ``y1 = |P_L - P_f| - R`` (eq. 14): positive
  outside the circle;
* line family ``c = [A, B, C]`` with ``(A, B)`` the unit *left* normal of the direction of
  travel, output ``y1 = A x_L + B y_L + C`` (eq. 25): positive left of the line.

The direction of travel (which the paper's modified output and temporary path generator
need) is carried by the primitive: ``ccw`` for circles, the unit direction for lines.
A composite path tracks its active segment in the controller's memory: the segment index
advances when the projection of the look-ahead point passes the segment's end; the last
segment extends indefinitely (its primitive).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from runtime.config import Field, ScenarioError, check_table, dotted

__all__ = [
    "Circle",
    "Line",
    "Segment",
    "Path",
    "Projection",
    "PATH_SCHEMAS",
    "kernel_constants",
    "parse_path",
    "project",
    "wrap_angle",
]

TWO_PI = 2.0 * math.pi


def wrap_angle(a: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (a + math.pi) % TWO_PI - math.pi


@dataclass(frozen=True)
class Projection:
    """Closest point of a primitive to a point P.

    Attributes
    ----------
    distance : float
        Signed distance as the kernels' ``y1`` defines it (circle: outside positive; line:
        left of the direction positive) [m].
    point : (float, float)
        The closest point [m].
    tangent : (float, float)
        Unit direction of travel at the closest point (the paper's xi).
    """

    distance: float
    point: tuple[float, float]
    tangent: tuple[float, float]


@dataclass(frozen=True)
class Circle:
    """A circle of centre ``(xf, yf)`` and radius ``R`` travelled CCW (``ccw=True``) or CW."""

    xf: float
    yf: float
    R: float
    ccw: bool = True

    family = "circle"

    @property
    def constants(self) -> np.ndarray:
        """Kernel constants ``[xf, yf, R]`` (:func:`kernel_constants`)."""
        return kernel_constants(*self.row)

    @property
    def sense(self) -> float:
        """+1 for CCW, -1 for CW."""
        return 1.0 if self.ccw else -1.0

    @property
    def row(self) -> tuple[float, float, float, float, float]:
        """(kind, a, b, c, d) = (0, xf, yf, R, sense): the primitive as :func:`project` takes it."""
        return (0.0, self.xf, self.yf, self.R, self.sense)

    def project(self, px: float, py: float) -> Projection:
        """Closest point to (px, py); at the centre itself the +x radius is used."""
        dist, tx, ty = (float(v) for v in project(*self.row, px, py))
        s = self.sense  # outward radius e_r = s (ty, -tx)
        return Projection(dist, (px - dist * s * ty, py + dist * s * tx), (tx, ty))

    def angle_of(self, px: float, py: float) -> float:
        """Polar angle of (px, py) about the centre [rad]."""
        return math.atan2(py - self.yf, px - self.xf)

    def point_at(self, angle: float) -> tuple[float, float]:
        """Point of the circle at polar angle ``angle``."""
        return (self.xf + self.R * math.cos(angle), self.yf + self.R * math.sin(angle))


@dataclass(frozen=True)
class Line:
    """The directed line through ``(x, y)`` with unit direction ``(dx, dy)``."""

    x: float
    y: float
    dx: float
    dy: float

    family = "line"

    @staticmethod
    def through(x: float, y: float, heading: float) -> Line:
        """Line through (x, y) travelled along ``heading`` [rad]."""
        return Line(x, y, math.cos(heading), math.sin(heading))

    @property
    def constants(self) -> np.ndarray:
        """Kernel constants ``[A, B, C]`` (:func:`kernel_constants`)."""
        return kernel_constants(*self.row)

    @property
    def row(self) -> tuple[float, float, float, float, float]:
        """(kind, a, b, c, d) = (1, x, y, dx, dy): the primitive as :func:`project` takes it."""
        return (1.0, self.x, self.y, self.dx, self.dy)

    def project(self, px: float, py: float) -> Projection:
        """Closest point to (px, py)."""
        dist, tx, ty = (float(v) for v in project(*self.row, px, py))
        return Projection(dist, (px + dist * ty, py - dist * tx), (tx, ty))  # P - dist (-ty, tx)

    def abscissa(self, px: float, py: float) -> float:
        """Signed arc length of the projection of (px, py) from the line's point [m]."""
        return (px - self.x) * self.dx + (py - self.y) * self.dy


Primitive = Circle | Line


def kernel_constants(kind: Any, a: Any, b: Any, c: Any, d: Any) -> np.ndarray:
    """The output kernels' constants of primitives given as rows (:attr:`Circle.row`,
    :attr:`Line.row`), shape (..., 3): a circle's ``[xf, yf, R]``; a line's ``[A, B, C]``
    with (A, B) = (-dy, dx) its unit left normal and A x + B y + C = 0 on it (eq. 25)."""
    line = np.asarray(kind) == 1.0
    return np.stack([np.where(line, -d, a), np.where(line, c, b),
                     np.where(line, d * a - c * b, c)], axis=-1)


def project(kind: Any, a: Any, b: Any, c: Any, d: Any, px: Any, py: Any,
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Signed distance of P = (px, py) to a primitive and the unit direction of travel xi at
    its closest point, over arrays of primitives (:attr:`Circle.row`, :attr:`Line.row`).

    Circle (kind 0; a, b the centre, c the radius, d the sense +-1): distance |P - P_f| - R
    (outside positive, the kernels' y1 of eq. 14), xi = d (-e_r,y, e_r,x), at the centre the
    +x radius. Line (kind 1; a, b a point, c, d the unit direction): distance positive left
    of the direction (eq. 25), xi = (c, d). The one definition of a path projection.
    """
    line = np.asarray(kind) == 1.0
    lines = bool(line.any())
    circles = not lines or not bool(line.all())
    if circles:
        ex, ey = px - a, py - b
        rho = np.hypot(ex, ey)
        pos = rho > 0.0
        safe = np.where(pos, rho, 1.0)
        erx = np.where(pos, ex / safe, 1.0)
        ery = ey / safe  # 0 where rho = 0
        dist, tx, ty = rho - c, -d * ery, d * erx
        if not lines:
            return dist, tx, ty
    ldist = -(px - a) * d + (py - b) * c
    if not circles:
        return ldist, np.array(c, dtype=float), np.array(d, dtype=float)  # callers may write
    return np.where(line, ldist, dist), np.where(line, c, tx), np.where(line, d, ty)


@dataclass(frozen=True)
class Segment:
    """A piece of a path on a primitive, from ``start`` along the direction of travel.

    Attributes
    ----------
    primitive : Circle or Line
    length : float
        Arc length [m]; ``inf`` for a segment that never ends (a full circle, a whole line).
    start : (float, float)
        First point [m].
    """

    primitive: Primitive
    length: float
    start: tuple[float, float]

    def progress(self, px: float, py: float) -> float:
        """Arc length travelled along the segment by the projection of (px, py) [m].

        For an arc the angular gap outside the arc is split evenly between "before the
        start" (negative) and "after the end" (beyond ``length``).
        """
        prim = self.primitive
        if isinstance(prim, Line):
            return prim.abscissa(px, py) - prim.abscissa(*self.start)
        sweep = self.length / prim.R
        if not math.isfinite(sweep) or sweep >= TWO_PI:
            return 0.0
        a0 = prim.angle_of(*self.start)
        da = prim.sense * (prim.angle_of(px, py) - a0)
        gap = 0.5 * (TWO_PI - sweep)
        return ((da + gap) % TWO_PI - gap) * prim.R

    def end(self) -> tuple[float, float]:
        """Last point of the segment (``start`` for an endless one)."""
        prim = self.primitive
        if not math.isfinite(self.length):
            return self.start
        if isinstance(prim, Line):
            return (self.start[0] + self.length * prim.dx, self.start[1] + self.length * prim.dy)
        a = prim.angle_of(*self.start) + prim.sense * self.length / prim.R
        return prim.point_at(a)

    def end_heading(self) -> float:
        """Direction of travel at the segment's end [rad]."""
        prim = self.primitive
        if isinstance(prim, Line):
            return math.atan2(prim.dy, prim.dx)
        ex, ey = self.end()
        t = prim.project(ex, ey).tangent
        return math.atan2(t[1], t[0])


@dataclass(frozen=True)
class Path:
    """A desired path: segments joined end to end, the last one extending indefinitely.

    Attributes
    ----------
    segments : tuple of Segment
    """

    segments: tuple[Segment, ...]

    def __len__(self) -> int:
        return len(self.segments)

    def primitive(self, i: int) -> Primitive:
        """Primitive of segment ``i``."""
        return self.segments[i].primitive

    def advance(self, i: int, px: float, py: float) -> int:
        """Active segment after the look-ahead point reached (px, py) while on segment ``i``.

        Moves on (possibly over several short segments) while the projection has passed
        the active segment's end; never beyond the last segment.
        """
        while i < len(self.segments) - 1 and \
                self.segments[i].progress(px, py) >= self.segments[i].length:
            i += 1
        return i

    def project(self, i: int, px: float, py: float) -> Projection:
        """Projection on the primitive of segment ``i``."""
        return self.segments[i].primitive.project(px, py)

    def sample(self, n_per_segment: int = 200, extend: float = 0.0) -> np.ndarray:
        """Points along the path for plotting, shape (N, 2); endless segments drawn once.

        Parameters
        ----------
        n_per_segment : int
        extend : float
            Length to draw of an endless line segment [m].
        """
        pts = []
        for seg in self.segments:
            prim = seg.primitive
            if isinstance(prim, Circle):
                length = seg.length if math.isfinite(seg.length) else TWO_PI * prim.R
                a0 = prim.angle_of(*seg.start)
                a = a0 + prim.sense * np.linspace(0.0, length / prim.R, n_per_segment)
                pts.append(np.c_[prim.xf + prim.R * np.cos(a), prim.yf + prim.R * np.sin(a)])
            else:
                length = seg.length if math.isfinite(seg.length) else max(extend, 1.0)
                s = np.linspace(0.0, length, n_per_segment)
                pts.append(np.c_[seg.start[0] + s * prim.dx, seg.start[1] + s * prim.dy])
        return np.vstack(pts)


# ----------------------------------------------------------------------------------------
# Scenario [path] table
# ----------------------------------------------------------------------------------------

_XY = Field(list, length=2, item=Field(float))

PATH_SCHEMAS: dict[str, dict[str, Field]] = {
    "circle": {
        "type": Field(str),
        "center": Field(list, length=2, item=Field(float), doc="circle centre [m]"),
        "radius": Field(float, bound="positive", doc="radius [m]"),
        "direction": Field(str, choices=("ccw", "cw"), doc="direction of travel"),
    },
    "line": {
        "type": Field(str),
        "point": Field(list, length=2, item=Field(float), doc="a point of the line [m]"),
        "heading_deg": Field(float, doc="direction of travel [deg]"),
    },
    "composite": {
        "type": Field(str),
        "start": Field(list, length=2, item=Field(float), doc="first point [m]"),
        "heading_deg": Field(float, doc="initial direction of travel [deg]"),
        "segments": Field(list, doc="[[path.segments]] tables, kind = line or arc"),
    },
}

_SEGMENT_SCHEMAS: dict[str, dict[str, Field]] = {
    "line": {"kind": Field(str), "length": Field(float, bound="positive", doc="[m]")},
    "arc": {
        "kind": Field(str),
        "radius": Field(float, bound="positive", doc="[m]"),
        "angle_deg": Field(float, doc="turn, positive to the left (CCW) [deg]",
                           check=lambda a: None if a != 0 else "must not be zero"),
    },
}


def parse_path(table: Any, where: str = "path") -> Path:
    """Build a :class:`Path` from a scenario's ``[path]`` table.

    Parameters
    ----------
    table : dict
        ``type = "circle"`` (``center``, ``radius``, ``direction`` = "ccw" | "cw"),
        ``type = "line"`` (``point``, ``heading_deg``), or ``type = "composite"``
        (``start``, ``heading_deg`` and ``[[path.segments]]`` with ``kind = "line"``,
        ``length`` or ``kind = "arc"``, ``radius``, ``angle_deg``; positive angles turn
        left). Consecutive segments join with a continuous tangent.
    where : str
        Dotted name of the table for messages.
    """
    if not isinstance(table, dict):
        raise ScenarioError(f"{where}: must be a table")
    kind = table.get("type")
    if kind not in PATH_SCHEMAS:
        if "type" not in table:
            raise ScenarioError(f"{dotted(where, 'type')}: missing required key "
                                "(circle, line or composite)")
        raise ScenarioError(f"{dotted(where, 'type')} = {kind!r}: must be one of "
                            "\"circle\", \"line\", \"composite\"")
    t = check_table(table, PATH_SCHEMAS[kind], where)
    if kind == "circle":
        c = Circle(t["center"][0], t["center"][1], t["radius"], t["direction"] == "ccw")
        start = c.point_at(0.0)
        return Path((Segment(c, math.inf, start),))
    if kind == "line":
        x, y = t["point"]
        return Path((Segment(Line.through(x, y, math.radians(t["heading_deg"])), math.inf,
                             (x, y)),))
    segs_in = t["segments"]
    if not segs_in:
        raise ScenarioError(f"{dotted(where, 'segments')} = []: needs at least one segment")
    x, y = t["start"]
    heading = math.radians(t["heading_deg"])
    segs: list[Segment] = []
    for i, raw in enumerate(segs_in):
        w = dotted(dotted(where, "segments"), i)
        if not isinstance(raw, dict):
            raise ScenarioError(f"{w}: must be a table")
        sk = raw.get("kind")
        if sk not in _SEGMENT_SCHEMAS:
            raise ScenarioError(f"{w}.kind = {sk!r}: must be \"line\" or \"arc\"")
        s = check_table(raw, _SEGMENT_SCHEMAS[sk], w)
        last = i == len(segs_in) - 1
        if sk == "line":
            prim: Primitive = Line.through(x, y, heading)
            seg = Segment(prim, s["length"], (x, y))
        else:
            turn = math.radians(s["angle_deg"])
            left = turn > 0
            nx, ny = -math.sin(heading), math.cos(heading)  # left normal
            side = 1.0 if left else -1.0
            prim = Circle(x + side * s["radius"] * nx, y + side * s["radius"] * ny,
                          s["radius"], ccw=left)
            seg = Segment(prim, abs(turn) * s["radius"], (x, y))
        segs.append(seg)
        x, y = seg.end()
        heading = seg.end_heading()
        del last
    return Path(tuple(segs))
