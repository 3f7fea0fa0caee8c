"""How the kernels of a tree model are emitted (derive/emit/kernels.py, render.py) keeps their
values: on a 6-joint chain from URDF (bench/tree.py chain_urdf: revolute about alternating
axes and prismatic),

* the derivation's definitions CSE'd once for every kernel (``cse_pooled``) give each
  kernel's entries the values of the kernel CSE'd on its own (``cse_with_definitions``), at
  random states to 1e-12;
* the kinetic energy written in Horner form equals 1/2 eta^T M' eta;
* the printers in SymPy's stored order (printers.STORED) print code of the same value as the
  sorting printers.

Every evaluation is straight-line code over the named values (tree/named.py ``numeric``),
nothing expanded.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import sympy as sp

from bench.tree import chain_urdf

N = 6


@functools.cache
def chain():
    from derive.derivation import derive
    from derive.emit.kernels import kernel_specs
    from derive.urdf import urdf_robot

    robot = urdf_robot(f"chain{N}.urdf", name=f"chain{N}", base="fixed", text=chain_urdf(N))
    dv = derive(robot.model())
    return dv, kernel_specs(dv)


def arguments(spec):
    return [s for a in spec.args for s in a.symbols]


def values(replacements, reduced, args, point):
    from derive.mechanics.tree.named import numeric

    return np.array(numeric(list(replacements), list(reduced), args)(*point), float)


def points(spec, k=5, seed=28):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1, 1, len(arguments(spec))) for _ in range(k)]


def test_the_pooled_cse_keeps_every_kernels_values():
    from derive.emit.kernels import cse_pooled, cse_with_definitions

    dv, specs = chain()
    pooled = [s for s in specs if s.pooled]
    assert {"mass_matrix", "bias", "kinetic_energy", "linearizing_torque"} <= {
        s.name for s in pooled}
    for spec in pooled:
        exprs = [e for blk in spec.blocks.values() for e in blk]
        args = arguments(spec)
        alone = cse_with_definitions(exprs, spec.definitions)
        shared = cse_pooled(exprs, dv.definitions)
        for pt in points(spec):
            a, b = values(*alone, args, pt), values(*shared, args, pt)
            assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * max(1.0, abs(a).max())), spec.name


def test_the_kinetic_energy_in_horner_form_is_half_eta_m_eta():
    from derive.mechanics.tree.named import numeric

    dv, _ = chain()
    mdl = dv.model
    args = [*mdl.q, *mdl.eta, *mdl.p]
    f = numeric(dv.definitions, [dv.kinetic_energy, *dv.M_red], args)
    rng = np.random.default_rng(7)
    m = len(mdl.eta)
    for _ in range(5):
        q, eta = rng.uniform(-1, 1, N), rng.uniform(-2, 2, m)
        out = f(*q, *eta, *(float(p.default) for p in mdl.params))
        M = np.array(out[1:], float).reshape(m, m)
        assert out[0] == pytest.approx(0.5 * eta @ M @ eta, rel=1e-12)
    # Horner form: m products of a speed and a bracket, not m (m + 1) / 2 terms
    assert len(sp.Add.make_args(dv.kinetic_energy)) == m


def test_the_stored_order_prints_the_same_values():
    from derive.emit.printers import math_code, math_code_stored
    from derive.emit.render import cse_kernel

    dv, specs = chain()
    spec = next(s for s in specs if s.name == "linearizing_torque")
    _, _, replacements, reduced, _ = cse_kernel(spec, dv)
    syms = arguments(spec)
    names = {s: f"x{i}" for i, s in enumerate(syms)}

    def run(printer, pt):
        env = {"math": math, **{names[s]: float(v) for s, v in zip(syms, pt, strict=True)}}
        rename = {s: sp.Symbol(n) for s, n in names.items()}
        for s, v in replacements:
            env[s.name] = eval(printer(v.xreplace(rename)), env)  # noqa: S307 - our own code
        return np.array([eval(printer(sp.sympify(e).xreplace(rename)), env)  # noqa: S307
                         for e in reduced], float)

    differ = sum(math_code(v) != math_code_stored(v) for _, v in replacements)
    assert differ > 0  # the orders do differ somewhere: the comparison below can fail
    for pt in points(spec, k=2):
        a, b = run(math_code, pt), run(math_code_stored, pt)
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * max(1.0, abs(a).max()))


def test_shared_subexpressions_named_keep_the_posture_points():
    """tree/named.py shared_named on the posture figure's points (nested products of the
    joints' rotations): named values that read each other, the same numbers as the points."""
    from derive.mechanics.tree.named import numeric, shared_named

    dv, _ = chain()
    mdl = dv.model
    exprs = [c for ln in mdl.drawing if ln.kind == "link" for pt in ln.points for c in pt]
    definitions, named = shared_named(exprs, "_pt")
    assert definitions and any(v.free_symbols & {s for s, _ in definitions}
                               for _, v in definitions)
    args = [*mdl.q, *mdl.p]
    f, g = numeric(definitions, named, args), numeric((), exprs, args)
    rng = np.random.default_rng(5)
    for _ in range(5):
        x = rng.uniform(-1, 1, len(args))
        assert np.allclose(f(*x), g(*x), rtol=1e-13, atol=1e-13)
