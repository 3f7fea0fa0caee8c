"""A task for any robot in one declaration (issue 29, item 3): the output family ``task``.

A :class:`TaskDeclaration` names links, not formulas: the link whose origin is the tool
point T, optionally an axis a of that link whose direction is held (its world x and y
components: a = (0, 0, +-1) keeps the axis vertical), and for a floor base the link whose
origin's ground projection is the base point B. The outputs, all functions of q alone,

    x = [x_B, y_B, x_T, y_T, z_T, a_x, a_y]     (those declared, in this order)

have relative degree 2 under q' = S(q) eta, so (derive/mechanics/outputs.py, paper 001
eq. 7 and 13)

    x' = J eta,   x'' = J eta' + J' eta,   J = (dh/dq) S,

with the drift J' eta = d/dt(dh/dq S) eta the second Lie derivative along f = [S eta; 0].
Where J is square (as many outputs as speeds) the engine also factors det J into its
singular set, as for any declared family; where it has fewer rows than speeds the task is
redundant: no determinant, the runtime resolves the redundancy (a weighted pseudo-inverse
with a posture task in its null space, runtime/controllers/task_redundant.py) and watches
the smallest singular value of J instead. The analysis itself is
:func:`derive.mechanics.outputs.analyse_family`; this module only turns the declaration and
the robot's forward kinematics into the family.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from derive.errors import ModelError
from derive.spec import Output, OutputFamily

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class TaskDeclaration:
    """What the task is, by link names of the robot.

    tool   link whose frame origin is the tool point T (3 outputs)
    base   for a floor base: link whose origin, projected on the ground, is the base point B
           (2 outputs); None leaves the base free (more redundancy)
    axis   optional "x", "y" or "z": that axis of the tool link, its world x and y
           components as 2 more outputs (the tool's pointing direction)
    name   the family's name (the runtime's tip_line and crack sealing default to "task")
    """

    tool: str
    base: str | None = None
    axis: str | None = None
    name: str = "task"


def _ident(link: str) -> str:
    out = re.sub(r"\W", "_", link)
    return out if out[:1].isalpha() else f"n_{out}"


def task_family(model: str, decl: TaskDeclaration,
                point: Callable[[str], tuple[sp.Expr, sp.Expr, sp.Expr]],
                rotation: Callable[[str], sp.Matrix], floor: bool) -> OutputFamily:
    """The output family of ``decl``.

    Parameters
    ----------
    model : str
        Model name (for error messages).
    decl : TaskDeclaration
    point : callable
        ``point(link)``: the world position (x, y, z)(q) of the link's frame origin (raises a
        ModelError naming the links for an unknown one).
    rotation : callable
        ``rotation(link)``: R(q), link axes to world axes.
    floor : bool
        Whether the base moves on the floor (a base point is only meaningful then).
    """
    if not isinstance(decl, TaskDeclaration):
        raise ModelError(model, "task", f"{decl!r} is not a TaskDeclaration; declare "
                         "task=TaskDeclaration(tool='<link>', base='<link>')")
    outputs: list[Output] = []
    parts = []
    if decl.base is not None:
        if not floor:
            raise ModelError(model, "task.base", f"{decl.base!r}: a base point needs "
                             "base='floor' (a fixed base does not move); drop task.base")
        bx, by, _ = point(decl.base)
        b = _ident(decl.base)
        outputs += [Output(f"x_{b}", bx, f"base point (origin of link {decl.base}), $x$"),
                    Output(f"y_{b}", by, f"base point (origin of link {decl.base}), $y$")]
        parts.append(f"the base point (link {decl.base})")
    t = _ident(decl.tool)
    tx, ty, tz = point(decl.tool)
    outputs += [Output(f"x_{t}", tx, f"tool point (origin of link {decl.tool}), $x$"),
                Output(f"y_{t}", ty, f"tool point (origin of link {decl.tool}), $y$"),
                Output(f"z_{t}", tz, f"tool point (origin of link {decl.tool}), height")]
    parts.append(f"the tool point (link {decl.tool})")
    if decl.axis is not None:
        if decl.axis not in AXES:
            raise ModelError(model, "task.axis", f"{decl.axis!r} is not one of x, y, z "
                             "(the tool link's axis whose direction is held)")
        col = rotation(decl.tool)[:, AXES.index(decl.axis)]
        outputs += [Output(f"{t}_{decl.axis}_x", col[0], f"{decl.axis} axis of link "
                           f"{decl.tool}, world $x$ component"),
                    Output(f"{t}_{decl.axis}_y", col[1], f"{decl.axis} axis of link "
                           f"{decl.tool}, world $y$ component")]
        parts.append(f"the direction of its {decl.axis} axis")
    names = [o.name for o in outputs]
    if len(set(names)) != len(names):
        raise ModelError(model, "task", f"base and tool are the same link {decl.tool!r}; "
                         "name two different links")
    return OutputFamily(decl.name, "task: " + ", ".join(parts) + " (declared by link names, "
                        "derive/mechanics/task.py)", tuple(outputs))
