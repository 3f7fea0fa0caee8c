"""A URDF file read into links and joints with exact values, every bad file a one-line error.

yourdfpy parses the file (no meshes are loaded); lxml, which yourdfpy parses with, gives the
line of a syntax error and of every <link> and <joint>, so that each error names
``file:line: link 'name'`` and says how to fix it. Every number of the file becomes an exact
rational (its decimal text, recovered from the float by ``repr``), or the symbol of a
parameter the user keeps symbolic (see :class:`Values`).

Conventions (URDF's): a joint's <origin> places the joint frame in the parent link's frame,
R = rot_z(yaw) rot_y(pitch) rot_x(roll); the child link's frame is the joint frame moved by
the joint (a rotation about <axis> by q, or a translation q along it). A link's <inertial>
places its centre of mass at <origin> xyz in the link frame and gives the inertia tensor
about it in the axes rotated by <origin> rpy.
"""

from __future__ import annotations

import fnmatch
import io
import re
import sys
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import sympy as sp

from derive.errors import ModelError, Problems
from derive.spec import Param
from runtime import physical

#: Rotation entries within this of -1, 0 or 1 are read as exactly that: URDF exporters write
#: pi/2 as 1.5707963267..., whose cosine 5e-12 would otherwise keep every term it touches.
SNAP = 1e-9
JOINT_KINDS = ("revolute", "continuous", "prismatic", "fixed")
#: Joint kinds that move their child (one coordinate each).
MOVING = ("revolute", "continuous", "prismatic")


def identifier(name: str) -> str:
    """A URDF name as a symbol name: accents dropped (épaule -> epaule), then every
    character other than an ASCII letter, digit or _ -> _; n_ before a leading digit."""
    ascii_name = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode()
    out = re.sub(r"[^A-Za-z0-9_]", "_", ascii_name)
    return out if out[:1].isalpha() else f"n_{out}"


@dataclass
class Values:
    """The file's numbers as exact values or as parameters kept symbolic.

    ``symbolic`` holds parameter names or fnmatch patterns (``"m_*"``: every mass); a matching
    value becomes the parameter's symbol, with the file's number as its default, every other
    value an exact rational. Parameter names: ``m_<link>`` (kg), ``cx_<link>``, ``cy_<link>``,
    ``cz_<link>`` (m, centre of mass in the link frame), ``Ixx_<link>`` ... ``Iyz_<link>``
    (kg m^2, about the centre of mass), ``x_<joint>``, ``y_<joint>``, ``z_<joint>`` (m, the
    joint's origin in its parent's frame), ``r_<joint>`` (m, a wheel's radius).
    """

    symbolic: tuple[str, ...] = ()
    params: dict[str, Param] = field(default_factory=dict)
    used: set[str] = field(default_factory=set)
    tex: dict[str, str] = field(default_factory=dict)  # parameter name -> its report symbol
    #: Where the values being read come from (``file:line: link 'a'``), and the parameter
    #: names two of them gave: (name, first place, second place).
    owner: str = ""
    owners: dict[str, str] = field(default_factory=dict)
    clashes: list[tuple[str, str, str]] = field(default_factory=list)

    def __call__(self, name: str, number: float, unit: str, meaning: str,
                 bound: str = "any", tex: str | None = None) -> sp.Expr:
        """The value ``name``: its symbol if kept symbolic (``tex`` is then its LaTeX, e.g.
        m_{\\texttt{wrist\\_3\\_link}}), else the file's number as an exact rational."""
        exact = exact_number(number)
        if not any(fnmatch.fnmatchcase(name, pat) for pat in self.symbolic):
            return exact
        for pat in self.symbolic:
            if fnmatch.fnmatchcase(name, pat):
                self.used.add(pat)
        if bound == "positive" and number <= 0:
            bound = "any"
        first = self.owners.setdefault(name, self.owner)
        if first != self.owner:
            self.clashes.append((name, first, self.owner))
        self.params[name] = Param(name, float(number), unit, meaning, bound)
        if tex is not None:
            self.tex[name] = tex
        return sp.Symbol(name, real=True)


def code(name: str) -> str:
    """A URDF name (link, joint, robot) in the report's markup: typewriter, not a formula."""
    return "$" + code_math(name) + "$"


def code_math(name: str) -> str:
    """A URDF name inside math: \\texttt{wrist\\_3\\_link}."""
    return "\\texttt{" + name.replace("_", "\\_") + "}"


def subscripted(symbol: str, name: str, index: str = "") -> str:
    """A URDF value's report symbol: the physical symbol with the link or joint name as a
    typewriter subscript, after an axis index if any: m_{\\texttt{base}}, I_{xx,\\texttt{base}}."""
    return f"{symbol}_{{{index + ',' if index else ''}{code_math(name)}}}"


def exact_number(number: float) -> sp.Rational:
    """The float's shortest decimal text as an exact rational (0.089159 -> 89159/1000000)."""
    return sp.Rational(repr(float(number)))


def snap(value: float) -> float:
    for target in (-1.0, 0.0, 1.0):
        if abs(value - target) <= SNAP:
            return target
    return float(value)


@dataclass(frozen=True)
class Link:
    """One <link>: its inertial values in the link frame (mass None: a massless frame)."""

    name: str
    line: int
    mass: sp.Expr | None
    com: sp.Matrix  # (3, 1) centre of mass in the link frame
    inertia: sp.Matrix  # (3, 3) about the centre of mass, link axes
    has_geometry: bool
    #: Radius of the link's first <collision> (else <visual>) cylinder or sphere, if any.
    radius: float | None = None


@dataclass(frozen=True)
class Joint:
    """One <joint>: the joint frame in the parent link's frame, the unit axis in it."""

    name: str
    line: int
    kind: str
    parent: str
    child: str
    rotation: sp.Matrix  # (3, 3) exact, joint frame -> parent link frame
    offset: sp.Matrix  # (3, 1) joint origin in the parent link frame
    axis: sp.Matrix  # (3, 1) unit axis in the joint frame
    #: (leader joint, multiplier, offset): q = multiplier * q_leader + offset.
    mimic: tuple[str, float, float] | None = None


@dataclass(frozen=True)
class Urdf:
    """A parsed file: its robot name, links and joints in file order, and where they are."""

    path: Path
    robot: str
    links: dict[str, Link]
    joints: dict[str, Joint]

    def where(self, kind: str, name: str) -> str:
        """``file:line: link 'name'`` for an error message."""
        item = (self.links if kind == "link" else self.joints).get(name)
        line = f":{item.line}" if item is not None else ""
        return f"{self.path.name}{line}: {kind} '{name}'"


def error(model: str, where: str, problem: str) -> ModelError:
    """The ModelError of a bad file: ``model 'm': file.urdf:12: joint 'j': problem; fix``."""
    return ModelError(model, where, problem)


#: Numeric attributes of a URDF file, by element: (attribute, entries, unit, what it is).
NUMBERS = {
    "mass": (("value", 1, "kg", "mass"),),
    "inertia": tuple((a, 1, "kg m^2", "inertia entry") for a in
                     ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")),
    "origin": (("xyz", 3, "m", "position"), ("rpy", 3, "rad", "roll pitch yaw")),
    "axis": (("xyz", 3, "", "axis"),),
    "cylinder": (("radius", 1, "m", "radius"), ("length", 1, "m", "length")),
    "sphere": (("radius", 1, "m", "radius"),),
    "box": (("size", 3, "m", "size"),),
    "mimic": (("multiplier", 1, "", "multiplier"), ("offset", 1, "", "offset")),
    "limit": tuple((a, 1, "", "limit") for a in ("lower", "upper", "effort", "velocity")),
}
#: Elements whose numbers only need to be numbers: nhgen does not use joint limits, and
#: makers write "unlimited" as 1e16 or inf.
UNUSED = ("limit",)


def _numbers(element, file: str, problems: Problems) -> bool:
    """Every numeric attribute below ``element`` (a <link> or <joint>) is one or three real
    finite numbers of physical size (runtime/physical.py, number_problems); a bad one is
    added to ``problems`` and replaced by a placeholder (1 or 1 0 0) so that the rest of the
    file is read and checked in the same run. Whether all were good."""
    owner = f"{element.tag} '{element.get('name')}'"
    good = True
    for sub in element.iter():
        for attr, count, unit, what in NUMBERS.get(sub.tag, ()):
            text = sub.get(attr)
            if text is None:
                continue
            where = f"{file}:{sub.sourceline}: {owner}"
            fix = (f"give {'one number' if count == 1 else f'{count} numbers'}"
                   f"{' in ' + unit if unit else ''}, e.g. "
                   f"{attr}=\"{' '.join(['0'] * count) if count > 1 else '1.5'}\"")
            problem = None
            try:
                numbers = [float(v) for v in text.split()]
            except ValueError:
                problem = f"<{sub.tag} {attr}=\"{text}\">: not a number; {fix}"
            else:
                if len(numbers) != count:
                    problem = (f"<{sub.tag} {attr}=\"{text}\">: {len(numbers)} numbers, not "
                               f"{count}; {fix}")
                for v in () if problem or sub.tag in UNUSED else numbers:
                    bad = physical.number_problems(v, what, unit)
                    if bad:
                        problem = (f"<{sub.tag} {attr}=\"{text}\">: {bad[0]}; give its real "
                                   "value in SI units")
                        break
            if problem:
                problems.add(where, problem)
                sub.set(attr, " ".join(["1"] + ["0"] * (count - 1)))
                good = False
    return good


def _xacro(data: bytes, path: Path, root=None) -> bool:
    """A xacro source (a .xacro file, xacro elements, ``${...}`` attributes), not its
    expanded URDF (which may keep the xmlns:xacro declaration and xacro in comments);
    before the file parses (``root`` None), its name and text tell."""
    if path.suffix == ".xacro":
        return True
    if root is None:
        return b"<xacro:" in data
    return any(isinstance(el.tag, str) and ("xacro" in el.tag or any(
        "${" in v for v in el.attrib.values())) for el in root.iter())


def resolve(path: Path | str) -> Path:
    """A relative file name is relative to the folder of the file that names it: the model
    file calling from_urdf/urdf_robot/mount (the first caller outside derive/urdf), not the
    current folder; the current folder only for a caller without a file (an interpreter)."""
    path = Path(path)
    if path.is_absolute():
        return path
    here = Path(__file__).resolve().parent
    frame = sys._getframe(1)
    while frame is not None:
        name = frame.f_globals.get("__file__")
        if name and Path(name).resolve().parent != here:
            return Path(name).resolve().parent / path
        frame = frame.f_back
    return path


def _xacro_hint(path: Path) -> str:
    stem = path.stem.removesuffix(".urdf")
    target = f"{stem}.urdf" if path.suffix == ".xacro" else f"{stem}_expanded.urdf"
    return (f"; it is a xacro file: expand it first, `xacro {path.name} > {target}` (ROS), "
            "and import the result")


def read(path: Path | str, model: str, values: Values, text: str | None = None,
         massless: tuple[str, ...] = (), problems: Problems | None = None) -> Urdf:
    """Parse the URDF file ``path`` (or ``text``, shown as ``path``) with yourdfpy.

    Raises ModelError (the file, the line, the link or joint, the fix; one line per problem
    of the file, all of them) for a file that does not parse (a xacro file: run xacro
    first), a number that is not one, a joint of an unknown kind or with a missing link, a
    floating or planar joint, and an <inertial> without a usable <mass> or <inertia> or with
    values no body has (runtime/physical.py). The links below the ``massless`` joints are
    not checked (they are left out). ``problems`` collects the problems of the caller's
    later checks too; without it they are raised here.
    """
    import yourdfpy
    from lxml import etree

    own = problems is None
    problems = Problems(model) if own else problems
    path = Path(path) if text is not None else resolve(path)
    if text is None:
        if not path.is_file():
            raise error(model, str(path), "no such URDF file (a relative name is relative to "
                        "the model file's folder); fix the name")
        data = path.read_bytes()
    else:
        data = text.encode()
    hint = _xacro_hint(path) if _xacro(data, path) else ""
    try:
        root = etree.fromstring(data, parser=etree.XMLParser(remove_blank_text=True))
    except etree.XMLSyntaxError as exc:
        raise error(model, f"{path.name}:{exc.lineno}",
                    f"not well-formed XML ({exc.msg}); fix the file at that line{hint}") from None
    if root.tag != "robot":
        raise error(model, f"{path.name}:{root.sourceline}",
                    f"the root element is <{root.tag}>, not <robot>; this is not a URDF file"
                    f"{hint}")
    if _xacro(data, path, root):
        hint = hint or _xacro_hint(path)
        raise error(model, path.name, "xacro macros (<xacro:...>, ${...}) are not URDF"
                    + hint)
    lines = {}
    faulty: set[str] = set()  # links and joints with a bad number (already reported)
    for element in root:
        if element.tag in ("link", "joint"):
            name = element.get("name")
            if not name:
                raise error(model, f"{path.name}:{element.sourceline}",
                            f"a <{element.tag}> without a name attribute; name it")
            if (element.tag, name) in lines:
                raise error(model, f"{path.name}:{element.sourceline}: {element.tag} '{name}'",
                            f"declared twice (first at line {lines[element.tag, name]}); "
                            "give each a unique name")
            lines[element.tag, name] = element.sourceline
            if element.tag == "joint":
                for part in ("parent", "child"):
                    tag = element.find(part)
                    if tag is None or not tag.get("link"):
                        raise error(model, f"{path.name}:{element.sourceline}: joint '{name}'",
                                    f"no <{part} link=\"...\"/>; name the joint's {part} link")
            if not _numbers(element, path.name, problems):
                faulty.add(name)
    if faulty:  # the placeholders for yourdfpy, which cannot read what is not a number
        data = etree.tostring(root)
    try:
        parsed = yourdfpy.URDF.load(io.BytesIO(data), build_scene_graph=False,
                                    load_meshes=False, build_collision_scene_graph=False)
    except Exception as exc:  # noqa: BLE001 - yourdfpy's own message, in one line
        raise error(model, path.name, f"yourdfpy cannot read it: {type(exc).__name__}: "
                    f"{exc}") from None
    urdf = Urdf(path, parsed.robot.name, {}, {})
    dropped = _below(parsed.robot, massless)
    kept = [ln for ln in parsed.robot.links if ln.name not in dropped]
    moments = [physical.principal_moments(ln.inertial.inertia)[-1] for ln in kept
               if ln.inertial is not None and ln.inertial.inertia is not None
               and np.isfinite(np.asarray(ln.inertial.inertia, float)).all()]
    scale = max(moments, default=0.0)
    for ln in parsed.robot.links:
        line = lines["link", ln.name]
        urdf.links[ln.name] = (
            Link(ln.name, line, None, sp.zeros(3, 1), sp.zeros(3, 3), False)
            if ln.name in dropped else _link(urdf, ln, line, values, problems, scale)
            if ln.name not in faulty else
            Link(ln.name, line, sp.Integer(1), sp.zeros(3, 1), sp.eye(3), True, _radius(ln)))
    for jt in parsed.robot.joints:
        urdf.joints[jt.name] = _joint(urdf, jt, lines["joint", jt.name], values, problems)
    if any(name not in urdf.links for jt in urdf.joints.values()
           for name in (jt.parent, jt.child)):
        problems.check()  # no tree to check further
    _unique(urdf, [ln for ln in urdf.links.values() if ln.name not in dropped], "link",
            problems)
    for name, first, second in values.clashes:
        problems.add(second, f"its parameter {name} (symbolic=) is also that of {first} (the "
                     "names are one symbol after sanitizing); rename one of them in the file")
    if own:
        problems.check()
    return urdf


def _below(robot, joints: tuple[str, ...]) -> set[str]:
    """The links below the named joints (their children and everything under them)."""
    children: dict[str, list[str]] = {}
    for jt in robot.joints:
        children.setdefault(jt.parent, []).append(jt.child)
    todo = [jt.child for jt in robot.joints if jt.name in joints]
    out: set[str] = set()
    while todo:
        link = todo.pop()
        if link not in out:
            out.add(link)
            todo += children.get(link, [])
    return out


def _unique(urdf: Urdf, items, kind: str, problems: Problems) -> None:
    """Two links whose names are one identifier (``l-1``, ``l_1``) would share a body name and
    parameters in the kernels: both named, refused."""
    seen: dict[str, Link | Joint] = {}
    for item in items:
        key = identifier(item.name)
        first = seen.setdefault(key, item)
        if first is not item:
            problems.add(urdf.where(kind, item.name),
                         f"its name and that of {kind} '{first.name}' (line {first.line}) are "
                         f"both '{key}' as a symbol name (every character other than a "
                         "letter, digit or _ becomes _): they would share one body and its "
                         "parameters; rename one of them in the file")


def _rotation(T: np.ndarray) -> sp.Matrix:
    return sp.Matrix(3, 3, [exact_number(snap(v)) for v in np.asarray(T)[:3, :3].ravel()])


def _radius(ln) -> float | None:
    """The radius of a link's first <collision> (else <visual>) cylinder or sphere, if any
    (a link with a bad number elsewhere keeps it: its wheel is not reported radius-less)."""
    for item in (*ln.collisions, *ln.visuals):
        shape = item.geometry.cylinder or item.geometry.sphere if item.geometry else None
        if shape is not None:
            return float(shape.radius)
    return None


def _link(urdf: Urdf, ln, line: int, values: Values, problems: Problems,
          scale: float) -> Link:
    """One link's inertial values; a problem is added to ``problems`` (and the link read as
    a unit body, so that the later checks go on); ``scale`` is the file's largest principal
    moment, which the inertia rules' tolerance is relative to."""
    where = values.owner = f"{urdf.path.name}:{line}: link '{ln.name}'"
    key = identifier(ln.name)
    geometry = bool(ln.visuals or ln.collisions)
    radius = _radius(ln)
    zero3 = sp.zeros(3, 1)
    placeholder = Link(ln.name, line, sp.Integer(1), zero3, sp.eye(3), geometry, radius)
    inertial = ln.inertial
    if inertial is None:
        if geometry:
            problems.add(where, "has visual/collision geometry but no <inertial> block; add "
                         "<inertial> with <mass>, <origin> and <inertia>, or drop the link "
                         "with massless=(its joint,)")
            return placeholder
        return Link(ln.name, line, None, zero3, sp.zeros(3, 3), False, radius)
    if inertial.mass is None:
        problems.add(where, "<inertial> has no <mass>; add <mass value=\"...\"/> (kg)")
        return placeholder
    mass = float(inertial.mass)
    if inertial.inertia is None:
        problems.add(where, "<inertial> has no <inertia>; add <inertia ixx=... iyy=... "
                     "izz=... ixy=... ixz=... iyz=.../> (kg m^2, about the centre of mass)")
        return placeholder
    tensor_file = np.asarray(inertial.inertia, dtype=float)
    bad = physical.mass_problems(mass)
    if not bad and mass == 0 and np.any(tensor_file != 0):
        bad = ["mass 0 kg with a non-zero inertia tensor"]
    if bad:
        problems.add(where, f"{bad[0]}; give the link's mass in kg (a massless frame has "
                     "mass 0 and inertia 0)")
        return placeholder
    if mass == 0:  # a massless frame (e.g. a tool flange): nothing to carry
        return Link(ln.name, line, None, zero3, sp.zeros(3, 3), geometry, radius)
    bad = physical.inertia_problems(mass, tensor_file, scale=scale)
    if bad:
        problems.add(where, f"{bad[0]}; fix ixx..iyz of <inertia> (kg m^2, about the centre "
                     "of mass, in the axes of <inertial><origin rpy>)")
        return placeholder
    if physical.principal_moments(tensor_file)[0] < 0:  # within the tolerance: round-off
        fixed, change = physical.nearest_psd(tensor_file)
        problems.warn(where, "inertia tensor indefinite by round-off (principal moments "
                      f"{', '.join(f'{e:.4g}' for e in physical.principal_moments(tensor_file))}"
                      f" kg m^2, the smallest within {physical.TOLERANCE:g} x the file's "
                      f"largest principal moment {scale:.4g} kg m^2); used the nearest "
                      "positive semi-definite tensor (negative moment set to 0, Frobenius "
                      f"change {change:.3g} kg m^2)")
        tensor_file = fixed
    origin = np.eye(4) if inertial.origin is None else np.asarray(inertial.origin)
    m = values(f"m_{key}", mass, "kg", f"mass of link {code(ln.name)}", bound="positive",
               tex=subscripted("m", ln.name))
    com = sp.Matrix([values(f"c{ax}_{key}", origin[i, 3], "m",
                            f"centre of mass of link {code(ln.name)}, ${ax}$ in its frame",
                            tex=subscripted("c", ln.name, ax))
                     for i, ax in enumerate("xyz")])
    names = ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")
    index = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
    entries = {nm: values(f"{nm}_{key}", tensor_file[ij], "kg m^2",
                          f"inertia $I_{{{nm[1:]}}}$ of link {code(ln.name)} about its "
                          "centre of mass",
                          bound="positive" if nm in ("Ixx", "Iyy", "Izz") else "any",
                          tex=subscripted("I", ln.name, nm[1:]))
               for nm, ij in zip(names, index, strict=True)}
    tensor = sp.Matrix([[entries["Ixx"], entries["Ixy"], entries["Ixz"]],
                        [entries["Ixy"], entries["Iyy"], entries["Iyz"]],
                        [entries["Ixz"], entries["Iyz"], entries["Izz"]]])
    R = _rotation(origin)
    if R != sp.eye(3):  # the tensor's axes turned into the link frame: R I R^T
        tensor = R * tensor * R.T
    return Link(ln.name, line, m, com, tensor, geometry, radius)


def _joint(urdf: Urdf, jt, line: int, values: Values, problems: Problems) -> Joint:
    where = values.owner = f"{urdf.path.name}:{line}: joint '{jt.name}'"
    if jt.type in ("floating", "planar"):
        problems.add(where, f"a {jt.type} joint inside the tree; nhgen gives the base its own "
                     "motion (from_urdf(base='floor' or 'fixed')): remove the joint and let "
                     "its child be the root, or make it fixed")
    elif jt.type not in JOINT_KINDS:
        problems.add(where, f"type {jt.type!r} is not one of {', '.join(JOINT_KINDS)}; fix "
                     "the joint's type attribute")
    for part in ("parent", "child"):
        name = getattr(jt, part)
        if name not in urdf.links:
            problems.add(where, f"{part} link '{name}' is not a <link> of the file; declare "
                         "it or fix the name")
    key = identifier(jt.name)
    origin = np.eye(4) if jt.origin is None else np.asarray(jt.origin)
    offset = sp.Matrix([values(f"{ax}_{key}", origin[i, 3], "m",
                               f"origin of joint {code(jt.name)}, ${ax}$ in the frame of "
                               f"link {code(jt.parent)}", tex=subscripted(ax, jt.name))
                        for i, ax in enumerate("xyz")])
    axis = sp.Matrix([exact_number(snap(v)) for v in np.asarray(jt.axis, dtype=float)])
    norm2 = sp.nsimplify(axis.dot(axis))
    if jt.type in MOVING and norm2 == 0:
        problems.add(where, "axis is the zero vector; give <axis xyz=\"...\"/>")
        axis, norm2 = sp.Matrix([1, 0, 0]), 1
    if norm2 not in (0, 1):
        axis = axis / sp.sqrt(norm2)
    mimic = None
    if jt.mimic is not None:
        mimic = (jt.mimic.joint, float(jt.mimic.multiplier if jt.mimic.multiplier is not None
                                       else 1.0),
                 float(jt.mimic.offset if jt.mimic.offset is not None else 0.0))
    return Joint(jt.name, line, jt.type, jt.parent, jt.child, _rotation(origin), offset,
                 axis, mimic)
