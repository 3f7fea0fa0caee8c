"""Fuzz: model files and URDF files mutated at random (issue 30, Deliver 7).

Each case is a seed: one mutation -- a name, a number or an option -- of one of three small
robots, drawn by ``random.Random(seed)`` (deterministic; the seed is the test id):

* ``payload``: a model file, a unicycle cart (m, J) carrying a spatial payload (mp, inertia
  diag(Ixx, Iyy, Izz) plus off-diagonal numbers) d ahead of its axle at height h, gravity
  (0, 0, -g). Its reduced mass matrix is known in closed form: q' = S_ref eta with
  S_ref = [[cos phi, 0], [sin phi, 0], [0, 1]] and
      M'_ref = diag(m + mp, J + Izz + mp d^2)     (the payload turns about z only),
  and G' = 0 (the payload's height is constant).
* ``pendulum``: the double pendulum's URDF (example-robot-data), a fixed base; the reference
  is Pinocchio's CRBA and gravity on the same (mutated) text.
* ``cart``: the differential-drive base of derive/models/urdf/ on its two wheels (the caster
  left out or locked); the reference is Pinocchio's CRBA projected through nhgen's S
  (tests/urdf/pin_reference.py), each wheel's contact point at rest and on the floor.

A mutant either derives correctly or is refused by a ModelError: one line for the model
file's one problem, one line per problem for a URDF (its reader reports all at once: a joint
named twice in ``actuated`` is two); no other exception escapes. Derived, its M' is symmetric
positive definite and equals the reference at random states, A S = 0, every number of its
body is physical (masses >= 0, inertia tensors positive semi-definite within the triangle
inequality, gravity finite) and its names are unique. A few seeds go through
``python -m derive`` as well: exit 2 with the API's error lines and nothing written, or exit
0 with kernels equal to the derivation. The default cases take about a minute of CPU (150
mutants, 3 through the CLI); ``@pytest.mark.slow`` runs 1,350 more and 8 more through the CLI
(~8 min). The last tests are the bugs it found.
"""

from __future__ import annotations

import math
import random
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT, derive_cli, error_line, snapshot

from derive.errors import ModelError

sys.path.insert(0, str(ROOT / "tests" / "urdf"))

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from urdf_robots import without  # noqa: E402

PENDULUM = "double_pendulum_description/urdf/double_pendulum.urdf"
BASE = ROOT / "derive" / "models" / "urdf" / "diff_drive_base.urdf"
WHEELS = ("left_wheel_joint", "right_wheel_joint")
CASTER = ("caster_swivel_joint", "caster_wheel_joint")
TOL = 1e-8

# ---------------------------------------------------------------------------------------------
# Mutations: values a user might write

#: Names next to the ones of a file: reserved words, a leading digit, accents, spaces, the
#: empty name, characters a symbol cannot hold, names of the engine's own symbols.
ODD_NAMES = ["lambda", "1x", "épaule", "a b", "", "_", "x-1", "x_1", "theta", "g", "q0", "tau",
             "eta", "sin", "pi", "E", "I", "None"]


def odd_number(rng: random.Random, old: float) -> str:
    """A number near, or far from, ``old`` (as the text a file would hold)."""
    return rng.choice([repr(old * 2), repr(old / 1e3), repr(-old), repr(-abs(old) - 1.0), "0",
                       "-0.0", "1e13", "1e-320", "nan", "inf", "-inf", repr(old * 1.5 + 0.01),
                       repr(rng.uniform(-2, 2))])


# ---------------------------------------------------------------------------------------------
# The model file: knobs filled into a template

PAYLOAD = '''\
"""Fuzz model: a unicycle cart carrying a payload d ahead of its axle at height h."""

import sympy as sp

from derive.spec import Body, Model, Param, Var, rate

x, y, phi = sp.symbols({q_symbols!r}, real=True)
m, J, mp, Ixx, Iyy, Izz, d, h, g = sp.symbols({p_symbols!r}, real=True)

MODEL = Model(
    name={name!r},
    title="Cart with a payload (fuzz test model)",
    source="tests/robustness/test_fuzz_model_files.py",
    coordinates=(Var({var_x!r}, "m", "position x"), Var({var_y!r}, "m", "position y"),
                 Var({var_phi!r}, "rad", "heading")),
    speeds=(Var({speed_v!r}, "m/s", "forward speed"), Var({speed_w!r}, "rad/s", "yaw rate")),
    inputs={inputs},
    params=({params}),
    bodies=(Body({body_cart!r}, m, (x, y), ((J, phi),)),
            Body({body_payload!r}, mp, (x + d * sp.cos(phi), y + d * sp.sin(phi), h),
                 orientation=(("z", phi),), inertia=(Ixx, Iyy, Izz, {Ixy}, {Ixz}, {Iyz}))),
    constraints={constraints},
    actuated_rates=(rate(x) * sp.cos(phi) + rate(y) * sp.sin(phi), rate(phi)),
    null_space={null_space},
    gravity={gravity},
)
'''

#: role -> (default, bound, unit) of the payload model's parameters, in their order
PARAMS = {"m": (2.0, "nonnegative", "kg"), "J": (0.5, "nonnegative", "kg m^2"),
          "mp": (1.0, "nonnegative", "kg"), "Ixx": (0.02, "nonnegative", "kg m^2"),
          "Iyy": (0.03, "nonnegative", "kg m^2"), "Izz": (0.04, "nonnegative", "kg m^2"),
          "d": (0.3, "any", "m"), "h": (0.2, "any", "m"), "g": (9.81, "positive", "m/s^2")}
COORDS = ("x", "y", "phi")
OPTIONS = {
    "inputs": ['(Var("F", "N", "forward force"), Var("T", "N m", "yaw torque"))',
               '(Var("F", "N", "forward force"),)', '(Var("F", "N", "force"), Var("F", "N m", '
               '"torque"))', '(Var("F", "N", "f"), Var("T", "N m", "t"), Var("U", "N", "u"))'],
    "constraints": ["(-rate(x) * sp.sin(phi) + rate(y) * sp.cos(phi),)", "()",
                    "(-rate(x) * sp.sin(phi) + rate(y) * sp.cos(phi),) * 2",
                    "(rate(x) * sp.cos(phi) + rate(y) * sp.sin(phi),)"],
    "null_space": ["sp.Matrix([[sp.cos(phi), 0], [sp.sin(phi), 0], [0, 1]])", "None",
                   "sp.Matrix([[sp.cos(phi), 0], [sp.sin(phi), 0], [0, 0]])",
                   "sp.Matrix([[2 * sp.cos(phi), 0], [2 * sp.sin(phi), 0], [0, 1]])"],
    "gravity": ["(0, 0, -g)", "(0, 0, g)", "None", "(0, 0, -sp.oo)", "-g", "(0, -g)",
                "(0, 0, sp.nan)", "(0, 0, -9.81)"],
}


@dataclass
class Payload:
    """The knobs of the payload model file (the unmutated file by default)."""

    name: str = "payload"
    symbols: dict[str, str] = field(default_factory=lambda: {r: r for r in (*COORDS, *PARAMS)})
    names: dict[str, str] = field(default_factory=lambda: {r: r for r in (*COORDS, *PARAMS)})
    defaults: dict[str, str] = field(default_factory=lambda: {r: repr(v[0])
                                                              for r, v in PARAMS.items()})
    bounds: dict[str, str] = field(default_factory=lambda: {r: v[1] for r, v in PARAMS.items()})
    speeds: tuple[str, str] = ("v", "w")
    bodies: tuple[str, str] = ("cart", "payload")
    products: dict[str, str] = field(default_factory=lambda: {"Ixy": "0", "Ixz": "0",
                                                              "Iyz": "0"})
    options: dict[str, str] = field(default_factory=lambda: {k: v[0]
                                                             for k, v in OPTIONS.items()})

    def text(self) -> str:
        params = ",\n            ".join(
            f"Param({self.names[r]!r}, {self.defaults[r]}, {unit!r}, {r!r}, "
            f"bound={self.bounds[r]!r})" for r, (_, _, unit) in PARAMS.items())
        return PAYLOAD.format(
            q_symbols=" ".join(self.symbols[r] for r in COORDS),
            p_symbols=" ".join(self.symbols[r] for r in PARAMS), name=self.name,
            var_x=self.names["x"], var_y=self.names["y"], var_phi=self.names["phi"],
            speed_v=self.speeds[0], speed_w=self.speeds[1], params=params,
            body_cart=self.bodies[0], body_payload=self.bodies[1], **self.products,
            **self.options)

    def value(self, role: str) -> float:
        """The default the file gives ``role``, as Python reads it."""
        return float(eval(self.defaults[role], {"float": float}))  # noqa: S307 - our text


def mutate_payload(rng: random.Random) -> tuple[Payload, str]:
    """One mutation of the payload file: (knobs, what was changed)."""
    k = Payload()
    kind = rng.choice(["rename", "misname", "collide", "number", "product", "bound", "option",
                       "speed", "body", "model"])
    roles = [*COORDS, *PARAMS]
    if kind in ("rename", "misname", "collide"):
        role = rng.choice(roles)
        new = rng.choice([r for r in roles if r != role]) if kind == "collide" else \
            rng.choice([*ODD_NAMES, role + "2", role.upper(), "m_" + role])
        if kind != "misname":
            k.symbols[role] = new  # the symbol and its declaration renamed together
        k.names[role] = new
        return k, f"{kind} {role} -> {new!r}"
    if kind == "number":
        role = rng.choice(list(PARAMS))
        k.defaults[role] = rng.choice([odd_number(rng, PARAMS[role][0]), "True", "'2.0'",
                                       "None", "[1.0]"])
        return k, f"default of {role} = {k.defaults[role]}"
    if kind == "product":
        role = rng.choice(list(k.products))
        k.products[role] = rng.choice(["0.01", "0.1", "-0.1", "float('nan')", "float('inf')",
                                       "1e13"])
        return k, f"{role} = {k.products[role]}"
    if kind == "bound":
        role = rng.choice(list(PARAMS))
        k.bounds[role] = rng.choice(["positive", "nonnegative", "any", "negative", "bogus", ""])
        return k, f"bound of {role} = {k.bounds[role]!r}"
    if kind == "option":
        key = rng.choice(list(OPTIONS))
        k.options[key] = rng.choice(OPTIONS[key][1:])
        return k, f"{key} = {k.options[key]}"
    if kind == "speed":
        i = rng.randrange(2)
        new = rng.choice([*ODD_NAMES, "x", "m", k.speeds[1 - i]])
        k.speeds = (new, k.speeds[1]) if i == 0 else (k.speeds[0], new)
        return k, f"speed {i} -> {new!r}"
    if kind == "body":
        i = rng.randrange(2)
        new = rng.choice(["", "a b", "x-1", "épaule", k.bodies[1 - i]])
        k.bodies = (new, k.bodies[1]) if i == 0 else (k.bodies[0], new)
        return k, f"body {i} -> {new!r}"
    k.name = rng.choice(["Payload", "pay-load", "1payload", "lambda", "cart"])
    return k, f"model name -> {k.name!r}"


# ---------------------------------------------------------------------------------------------
# Checks of a derived mutant


def numeric(dv, X: sp.Matrix, q: np.ndarray, eta: np.ndarray | None = None) -> np.ndarray:
    """``X`` (a matrix of the derivation) at state q (speeds eta) and the parameter defaults,
    through the derivation's named intermediates; a symbol left over is a failure."""
    subs = {v.symbol: sp.Float(float(x)) for v, x in zip(dv.model.coordinates, q, strict=True)}
    if eta is not None:
        subs.update({v.symbol: sp.Float(float(e))
                     for v, e in zip(dv.model.speeds, eta, strict=True)})
    subs.update({p.symbol: sp.Float(p.default) for p in dv.model.params})
    for sym, value in dv.definitions:
        subs[sym] = sp.sympify(value).xreplace(subs).evalf()
    out = sp.Matrix(X).xreplace(subs).evalf()
    left = sorted(str(s) for s in out.free_symbols)
    assert not left, f"symbols {left} are neither coordinates, speeds nor parameters"
    return np.array(out.tolist(), dtype=float)


def physical_tensor(inertia: np.ndarray) -> bool:
    """Symmetric positive semi-definite and its principal moments obey the triangle
    inequality (I1 <= I2 + I3), to round-off."""
    lam = np.linalg.eigvalsh(inertia)
    scale = max(abs(lam).max(), 1e-300)
    return bool(np.all(np.isfinite(inertia)) and lam.min() >= -1e-9 * scale
                and lam.max() <= lam.sum() - lam.max() + 1e-9 * scale)


def unique_names(model) -> None:
    """Every name a file declares is unique within its kind, the symbols across kinds."""
    for kind in ("coordinates", "speeds", "inputs", "params", "bodies"):
        names = [v.name for v in getattr(model, kind)]
        assert len(set(names)) == len(names), f"{kind} {names}: a name declared twice"
    symbols = [v.name for kind in ("coordinates", "speeds", "params")
               for v in getattr(model, kind)]
    assert len(set(symbols)) == len(symbols), f"symbols {symbols}: one name, two quantities"


def properties(dv, q) -> tuple[np.ndarray, np.ndarray]:
    """(S, M') at state q, checked: A S = 0, M' symmetric positive definite."""
    S = numeric(dv, dv.S, q)
    M_red = numeric(dv, dv.M_red, q)
    A = numeric(dv, dv.A, q) if dv.A.shape[0] else np.zeros((0, len(q)))
    assert np.abs(A @ S).max(initial=0) <= TOL * max(1.0, np.abs(A).max(initial=0)), "A S != 0"
    assert np.allclose(M_red, M_red.T, atol=TOL * np.abs(M_red).max()), "M' not symmetric"
    assert np.linalg.eigvalsh(M_red).min() > 0, f"M' not positive definite: {M_red}"
    return S, M_red


def reduced_against(dv, S_ref: np.ndarray, M_ref: np.ndarray, q) -> None:
    """The properties, and nhgen's S spans the reference's null space (S = S_ref B) with
    M' = B^T M'_ref B (M'_ref in the speeds of S_ref)."""
    S, M_red = properties(dv, q)
    B = np.linalg.lstsq(S_ref, S, rcond=None)[0]
    assert np.allclose(S_ref @ B, S, atol=TOL), "S spans another subspace than the reference"
    assert np.allclose(M_red, B.T @ M_ref @ B, rtol=1e-9, atol=TOL * np.abs(M_ref).max()), \
        f"M' = {M_red.tolist()}, the reference {(B.T @ M_ref @ B).tolist()}"


def check_payload(dv, k: Payload) -> None:
    """A derived payload mutant against the closed form (module docstring)."""
    unique_names(dv.model)
    v = {r: k.value(r) for r in PARAMS}
    products = {r: float(eval(x)) for r, x in k.products.items()}  # noqa: S307 - our text
    assert min(v["m"], v["mp"], v["J"]) >= 0, f"a negative mass or inertia accepted: {v}"
    tensor = np.array([[v["Ixx"], products["Ixy"], products["Ixz"]],
                       [products["Ixy"], v["Iyy"], products["Iyz"]],
                       [products["Ixz"], products["Iyz"], v["Izz"]]])
    assert physical_tensor(tensor), f"an impossible inertia tensor accepted: {tensor.tolist()}"
    if dv.model.gravity is not None:
        assert all(math.isfinite(float(sp.sympify(c).subs(
            {p.symbol: p.default for p in dv.model.params}))) for c in dv.model.gravity), \
            f"gravity {dv.model.gravity} accepted"
    rng = np.random.default_rng(3000)
    for _ in range(3):
        q = rng.uniform(-np.pi, np.pi, 3)
        c, s = math.cos(q[2]), math.sin(q[2])
        S_ref = np.array([[c, 0], [s, 0], [0, 1.0]])
        M_ref = np.diag([v["m"] + v["mp"], v["J"] + v["Izz"] + v["mp"] * v["d"] ** 2])
        reduced_against(dv, S_ref, M_ref, q)
        if dv.G_red is not None:
            assert np.allclose(numeric(dv, dv.G_red, q), 0, atol=1e-9), "G' != 0 on the flat"


# ---------------------------------------------------------------------------------------------
# URDF files: text mutations and options

NUMBER = re.compile(r'(?P<attr>\b(?:value|ixx|iyy|izz|ixy|ixz|iyz|xyz|rpy|radius)=")'
                    r'(?P<val>[^"]*)"')
NAME = re.compile(r'<(?P<tag>link|joint)\s+name="(?P<name>[^"]+)"')


@dataclass
class Urdf:
    """A URDF text and the options of its import."""

    robot: str  # "pendulum" or "cart"
    text: str
    options: dict


def urdf_base(robot: str, rng: random.Random) -> Urdf:
    from derive.urdf import packaged

    if robot == "pendulum":
        return Urdf(robot, packaged(PENDULUM).read_text(), {"base": "fixed"})
    caster = rng.choice([{"massless": ("caster_swivel_joint",)},
                         {"locked": {j: 0.0 for j in CASTER}}])
    return Urdf(robot, BASE.read_text(), {"base": "floor", "wheels": WHEELS, **caster})


def rename(u: Urdf, old: str, new: str, options_too: bool) -> None:
    """Every occurrence of link or joint ``old`` in the text (and the options) renamed."""
    u.text = re.sub(rf'(name|link|joint)="{re.escape(old)}"', rf'\1="{new}"', u.text)
    if not options_too:
        return
    for key, val in list(u.options.items()):
        if isinstance(val, dict):
            u.options[key] = {new if j == old else j: x for j, x in val.items()}
        elif isinstance(val, tuple):
            u.options[key] = tuple(new if j == old else j for j in val)


def mutate_urdf(rng: random.Random, robot: str) -> tuple[Urdf, str]:
    """One mutation of a URDF robot's text or import options: (robot, what was changed)."""
    u = urdf_base(robot, rng)
    kind = rng.choice(["number", "number", "number", "rename", "collide", "option"])
    if kind == "number":
        hits = list(NUMBER.finditer(u.text))
        hit = rng.choice(hits)
        parts = hit["val"].split()
        i = rng.randrange(len(parts))
        try:
            old = float(parts[i])
        except ValueError:
            old = 1.0
        parts[i] = rng.choice([odd_number(rng, old), "heavy", ""])
        new = " ".join(parts)
        u.text = u.text[:hit.start("val")] + new + u.text[hit.end("val"):]
        line = u.text[:hit.start()].count("\n") + 1
        return u, f"line {line}: {hit['attr']}{hit['val']}\" -> {new!r}"
    names = [m["name"] for m in NAME.finditer(u.text)]
    if kind == "rename":
        old = rng.choice(names)
        new = rng.choice([*ODD_NAMES, old + "_2", old.upper(), "x_joint", "lambda_joint"])
        both = rng.random() < 0.8
        rename(u, old, new, both)
        return u, f"rename {old} -> {new!r}{'' if both else ' (text only)'}"
    if kind == "collide":  # two names one after sanitizing, or one name twice
        a, b = rng.sample(names, 2)
        if rng.random() < 0.5:
            rename(u, a, "part-1", True)
            rename(u, b, "part_1", True)
            return u, f"rename {a} -> 'part-1', {b} -> 'part_1'"
        rename(u, b, a, True)
        return u, f"rename {b} -> {a!r}"
    joints = re.findall(r'<joint\s+name="([^"]+)"', u.text)
    key = rng.choice(["wheels", "massless", "locked", "actuated", "names", "symbolic", "base",
                      "dynamics"])
    value = {
        "wheels": lambda: rng.choice([WHEELS[:1], WHEELS[0], {WHEELS[0]: 0.1, WHEELS[1]: 0.0},
                                      {w: -0.1 for w in WHEELS}, {w: 0.12 for w in WHEELS},
                                      {w: math.nan for w in WHEELS}, (*WHEELS, joints[-1]),
                                      ("left_wheel",)]),
        "massless": lambda: rng.choice([(joints[-1],), ("nope",), tuple(joints[:1])]),
        "locked": lambda: rng.choice([{joints[-1]: 0.3}, {joints[-1]: "straight"},
                                      {joints[-1]: math.nan}, {joints[0]: 1e9}]),
        "actuated": lambda: rng.choice([tuple(joints[:1]), (), ("nope",), tuple(joints)]),
        "names": lambda: rng.choice([{joints[0]: "lambda"}, {joints[0]: "x"},
                                     {joints[0]: "q_a", joints[-1]: "q_a"},
                                     {joints[-1]: "elbow"}, {joints[0]: "g"}]),
        "symbolic": lambda: rng.choice([("m_*",), ("*",), ("x_*", "I*"), ("nope_*",)]),
        "base": lambda: rng.choice(["floor", "fixed", "wall"]),
        "dynamics": lambda: rng.choice(["tree", "expressions", "fast"]),
    }[key]()
    u.options[key] = value
    return u, f"{key}={value!r}"


def derive_urdf(u: Urdf):
    """(UrdfRobot, Derivation) of a URDF robot, through derive.urdf and derive.derivation."""
    from derive.derivation import derive
    from derive.urdf import urdf_robot

    robot = urdf_robot(f"{u.robot}.urdf", name=u.robot, text=u.text, **u.options)
    return robot, derive(robot.model())


def pinocchio_model(u: Urdf, robot, dv):
    """Pinocchio's model of the mutated text with the same import options (a massless joint
    cut off, a moving one locked) and nhgen's coordinate map."""
    text = u.text
    for joint in u.options.get("massless", ()):
        text = without(text, joint)
    floor = u.options["base"] == "floor"
    defaults = {p.symbol: p.default for p in dv.model.params}
    height = float(sp.sympify(robot.world[robot.tree.root].p[2]).subs(defaults)) if floor \
        else 0.0
    pm = pin_reference.model(text, floor, height)
    locked = {j: v for j, v in u.options.get("locked", {}).items()
              if pm.existJointName(j)}  # one cut off by massless= is not in Pinocchio's
    if locked:
        q0 = pin.neutral(pm)
        for j, value in locked.items():
            jm = pm.joints[pm.getJointId(j)]
            q0[jm.idx_q:jm.idx_q + jm.nq] = ([np.cos(value), np.sin(value)] if jm.nq == 2
                                             else [value])
        pm = pin.buildReducedModel(pm, [pm.getJointId(j) for j in locked], q0)
    names = [v.name for v in robot.coordinates]
    joints = {j: s.name for j, s in robot.joint_coordinates.items()}
    return pm, pin_reference.Mapping(pm, names, joints, floor)


def wheel_radius(u: Urdf, joint: str) -> float:
    """A wheel's radius as the options or the file give it (its child's cylinder)."""
    wheels = u.options["wheels"]
    if isinstance(wheels, dict) and wheels.get(joint) is not None:
        return float(wheels[joint])
    child = re.search(rf'<joint name="{re.escape(joint)}".*?<child link="([^"]+)"', u.text,
                      re.S)[1]
    link = re.search(rf'<link name="{re.escape(child)}">.*?</link>', u.text, re.S)[0]
    return float(re.search(r'radius="([^"]*)"', link)[1])


def check_urdf(u: Urdf, robot, dv) -> None:
    """A derived URDF mutant against Pinocchio on the same text (module docstring)."""
    unique_names(dv.model)
    for body in dv.model.bodies:
        mass = float(sp.sympify(body.mass).subs({p.symbol: p.default for p in dv.model.params}))
        assert math.isfinite(mass) and 0 <= mass <= 1e12, f"body {body.name}: mass {mass}"
    n, m = dv.S.shape
    rng = np.random.default_rng(3001)
    try:
        pm, mp = pinocchio_model(u, robot, dv)
    except (ValueError, RuntimeError) as exc:  # a text Pinocchio cannot read (a link and a
        print(f"  Pinocchio: {exc}; the properties only")  # joint of one name)
        for _ in range(3):
            properties(dv, rng.uniform(-np.pi, np.pi, n))
        return
    data = pm.createData()
    for _ in range(3):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        qp = mp.q(q)
        M_pin = pin.crba(pm, data, qp)
        M_pin = np.triu(M_pin) + np.triu(M_pin, 1).T
        T = mp.T(q)
        S = numeric(dv, dv.S, q)
        reduced_against(dv, S, (T @ S).T @ M_pin @ (T @ S), q)  # S_pin = T S
        if u.robot == "pendulum":
            g = pin.computeGeneralizedGravity(pm, data, qp)
            assert np.allclose(numeric(dv, dv.G, q).ravel(), g, atol=1e-9), "G != Pinocchio's"
            continue
        v = T @ S @ eta  # the wheels roll: each contact point at rest, on the floor
        pin.forwardKinematics(pm, data, qp, v)
        for w in u.options["wheels"]:
            jid = pm.getJointId(w)
            r = wheel_radius(u, w)
            centre = data.oMi[jid].translation
            vel = pin.getVelocity(pm, data, jid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            contact = vel.linear + np.cross(vel.angular, [0.0, 0.0, -r])
            assert abs(centre[2] - r) < 1e-9, f"wheel {w} centre at z = {centre[2]}, r = {r}"
            assert np.abs(contact).max() < 1e-9, f"wheel {w} slips: contact velocity {contact}"


# ---------------------------------------------------------------------------------------------
# The cases

ROBOTS = ("payload", "pendulum", "cart")


def mutant(seed: int):
    """The seed's robot and mutation: ("payload", Payload, what) or (robot, Urdf, what)."""
    rng = random.Random(seed)
    robot = ROBOTS[seed % 3]
    knobs, what = mutate_payload(rng) if robot == "payload" else mutate_urdf(rng, robot)
    return robot, knobs, what


def outcome(robot: str, knobs, folder: Path) -> tuple[str | None, object]:
    """(the refusal's one line or None, the checked derivation) of a mutant, by the API."""
    from derive.derivation import derive
    from derive.models import load

    try:
        if robot == "payload":
            folder.mkdir(parents=True, exist_ok=True)
            path = folder / f"{knobs.name}.py"
            path.write_text(knobs.text())
            dv = derive(load(knobs.name, folder))
            check_payload(dv, knobs)
        else:
            urdf_robot, dv = derive_urdf(knobs)
            check_urdf(knobs, urdf_robot, dv)
    except ModelError as exc:  # one line for the one problem of a model file; a URDF's
        lines = exc.lines  # problems all at once, one line each (a bad name used twice: two)
        assert len(lines) == 1 or robot != "payload", "\n".join(lines)
        assert all(ln.startswith(f"model '{exc.model}': ") and "\n" not in ln
                   for ln in lines), lines
        return "\n".join(lines), None
    return None, dv


def run_seed(seed: int, tmp_path: Path) -> None:
    robot, knobs, what = mutant(seed)
    print(f"seed {seed}: {robot}: {what}")
    line, _ = outcome(robot, knobs, tmp_path)
    print(f"  -> {line or 'derived, checked against the reference'}")


@pytest.mark.parametrize("seed", range(150))
def test_mutant_derives_correctly_or_is_refused_in_one_line(seed, tmp_path):
    run_seed(seed, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(150, 1500))
def test_many_mutants_derive_correctly_or_are_refused(seed, tmp_path):
    run_seed(seed, tmp_path)


def test_the_unmutated_robots_derive_and_agree_with_their_references(tmp_path):
    """The references themselves: every base robot derives and passes its checks."""
    line, dv = outcome("payload", Payload(), tmp_path)
    assert line is None and dv is not None
    for robot in ("pendulum", "cart"):
        for seed in range(2):  # the cart with its caster left out and locked
            line, dv = outcome(robot, urdf_base(robot, random.Random(seed)), tmp_path)
            assert line is None and dv is not None


CLI_MODEL = '''\
"""A URDF robot of the fuzz test (tests/robustness/test_fuzz_model_files.py)."""

from derive.urdf import from_urdf

MODEL = from_urdf({file!r}, name={name!r}, **{options!r})
'''


def cli_folder(robot: str, knobs, folder: Path) -> str:
    """The mutant as a models folder for ``python -m derive --models``; its model name."""
    folder.mkdir()
    if robot == "payload":
        (folder / f"{knobs.name}.py").write_text(knobs.text())
        return knobs.name
    (folder / "robot.urdf").write_text(knobs.text)
    (folder / f"{robot}.py").write_text(CLI_MODEL.format(file="robot.urdf", name=robot,
                                                         options=knobs.options))
    return robot


#: Seeds through the CLI: a derived URDF mutant (the caster's mass doubled), two bodies of
#: one name (refused), a speed named pi (derived and emitted); more in the slow variant.
CLI_SEEDS = [8, 30, 75]
CLI_SLOW_SEEDS = [1, 3, 4, 12, 24, 44, 45, 146]


@pytest.mark.parametrize("seed", CLI_SEEDS)
def test_the_cli_says_what_the_api_says(seed, tmp_path):
    """``python -m derive --models DIR`` on a mutant: exit 2 with the API's one line and
    nothing written, or exit 0 with the kernels' M' equal to the derivation's."""
    cli_agrees(seed, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("seed", CLI_SLOW_SEEDS)
def test_more_mutants_through_the_cli(seed, tmp_path):
    cli_agrees(seed, tmp_path)


def cli_agrees(seed: int, tmp_path: Path) -> None:
    robot, knobs, what = mutant(seed)
    print(f"seed {seed}: {robot}: {what}")
    line, dv = outcome(robot, knobs, tmp_path / "api")
    name = cli_folder(robot, knobs, tmp_path / "models")
    out = tmp_path / "out"
    proc = derive_cli(["--models", str(tmp_path / "models"), "--out", str(out)], tmp_path)
    if line is not None:
        assert proc.returncode == 2, proc.stderr
        got = error_line(proc).removeprefix("error: ")
        assert got == line.replace(f"{robot}.urdf", "robot.urdf") or \
            got.replace(str(tmp_path / "models") + "/", "") == \
            line.replace(str(tmp_path / "api") + "/", ""), (got, line)
        assert not out.exists() or snapshot(out) == {}
        return
    assert proc.returncode == 0, proc.stderr
    from runtime.package import kernels

    k = kernels.load(name, folder=out)
    p = np.array([prm.default for prm in dv.model.params], float)
    q = np.random.default_rng(3002).uniform(-np.pi, np.pi, len(dv.model.coordinates))
    assert np.allclose(k.reduced_mass_matrix(q, p), numeric(dv, dv.M_red, q), rtol=1e-12)


# ---------------------------------------------------------------------------------------------
# What the fuzz found (each failed before its fix)


def test_a_lone_parameter_as_a_gravity_component_derives(tmp_path):
    """gravity=(0, 0, g): the check put the default in as a Python float and asked it for
    ``is_number`` (AttributeError, "derivation failed" at the CLI)."""
    k = Payload()
    k.options["gravity"] = "(0, 0, g)"
    line, dv = outcome("payload", k, tmp_path)
    assert line is None and dv.G_red is not None


def test_a_bad_number_in_a_wheel_link_is_one_line(tmp_path):
    """izz="heavy" in a wheel's link: one line; the link read as a placeholder had lost its
    cylinder, and a second line said the wheel had no radius."""
    u = urdf_base("cart", random.Random(0))
    u.text = u.text.replace('izz="0.005"', 'izz="heavy"', 1)
    line, _ = outcome("cart", u, tmp_path)
    assert line is not None and "\n" not in line and "<inertia izz=\"heavy\">" in line


def test_a_null_space_narrower_than_the_free_rates_is_refused(tmp_path):
    """constraints=() with the cart's two-column S: three rates are free, S gives two (A S = 0
    held trivially and the model derived, the constraint missing from A and the report)."""
    k = Payload()
    k.options["constraints"] = "()"
    line, _ = outcome("payload", k, tmp_path)
    assert line == ("model 'payload': null space S: 2 columns, but 3 coordinates less 0 "
                    "independent constraint row(s) leave 3 free rates; give S with 3 columns "
                    "(and as many speeds) or declare the missing constraints")


def test_every_number_of_a_wheeled_base_kept_symbolic_is_one_line(tmp_path):
    """symbolic=("*",) on the wheeled base: each wheel its own radius and height symbol, so
    the second cannot be shown to touch the floor with the first; the line said so by
    printing its centre's height as a float (TypeError: cannot convert expression)."""
    u = urdf_base("cart", random.Random(0))
    u.options["symbolic"] = ("*",)
    line, _ = outcome("cart", u, tmp_path)
    assert line is not None and "\n" not in line
    assert "its centre is z_right_wheel_joint m above the base frame" in line
