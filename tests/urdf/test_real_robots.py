"""Robots as their makers ship them (example-robot-data), imported, derived and checked
against Pinocchio on the same URDF text at 20 random states each, to 1e-9 relative:

    fixed base (ur3, ur10, panda with its fingers locked, kinova, xarm7, z1):
        M = CRBA,  V = RNEA(q, q', 0) - g,  G = g,  and the forward-dynamics kernel's
        M', V' + G' and q'' = M'^-1 (tau - V' - G') = ABA (or its own ABA, where it takes
        the articulated-body algorithm);
    tiago_no_hand (head locked: torso and one 7-joint arm, 10 speeds) and tiago_dual (head,
        hands, casters and suspensions locked: torso and two 7-joint arms, 17 speeds) on
        their differential-drive bases (wheels declared), through Pinocchio's planar root
        projected by S (pin_reference.py): M' = S_pin^T M_pin S_pin,
        V' = S_pin^T (M_pin S_pin' eta + b_pin), G' = S_pin^T g_pin, and M = T^T M_pin T;
        and the forward-dynamics kernel's M', V' + G'.

The files (unedited) and options are bench/tree.py's (ROBOTS). The UR arms and the kinova
have six right-angle joints, whose dynamics the importer derives as expressions; the others
(seven joints, tilted axes, a prismatic torso) by the recursions over the tree
(derive/urdf/model.py, ``dynamics="auto"``). Results are evaluated through
the named definitions (derive/mechanics/tree/named.py, numeric).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402
from pin_reference import close  # noqa: E402

from bench.tree import robot_source  # noqa: E402


@functools.cache
def robot(key: str):
    """(URDF text, UrdfRobot, Derivation, forward-dynamics KernelSpec) of ``key``."""
    from derive.derivation import derive
    from derive.emit.kernels import kernel_specs
    from derive.urdf import urdf_robot

    path, text, options = robot_source(key)
    imported = urdf_robot(path, name=key, text=text, **options)
    dv = derive(imported.model())
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    return text, imported, dv, fd


def reference(key: str):
    """(Pinocchio model, Mapping): the same text, the joints nhgen locked (its ``locked``
    option, patterns expanded) locked in Pinocchio too, at 0 (Pinocchio's neutral)."""
    text, imported, _, _ = robot(key)
    floor = imported.base == "floor"
    height = float(imported.world[imported.tree.root].p[2]) if floor else 0.0
    pm = pin_reference.model(text, floor, height)
    assert not any(imported.locked.values())  # each at Pinocchio's neutral value
    if imported.locked:
        pm = pin.buildReducedModel(pm, [pm.getJointId(j) for j in imported.locked],
                                   pin.neutral(pm))
    names = [v.name for v in imported.coordinates]
    joints = {j: q.name for j, q in imported.joint_coordinates.items()}
    return pm, pin_reference.Mapping(pm, names, joints, floor)


def symmetric(M):
    return np.triu(M) + np.triu(M, 1).T


@pytest.mark.parametrize("key", ["ur3", "ur10", "panda",
                                 pytest.param("kinova", marks=pytest.mark.slow),  # ~17 s
                                 "xarm7", "z1"])
def test_fixed_base_robot_agrees_with_pinocchio(key):
    from derive.mechanics.tree.named import numeric

    _, imported, dv, fd = robot(key)
    mdl = dv.model
    pm, mp = reference(key)
    data = pm.createData()
    n = len(mdl.q)
    args = [*mdl.q, *mdl.qd, *mdl.eta, *mdl.p]
    derived = numeric(dv.definitions, [*dv.M, *dv.V, *dv.G], args)
    tau_sym = list(fd.args[2].symbols)
    aba = "etad" in fd.blocks  # the kernel's eta' by the articulated-body algorithm
    kernel = numeric(fd.definitions, [*fd.blocks["etad"]] if aba else
                     [*fd.blocks["Mr"], *fd.blocks["Vr"]], [*args, *tau_sym])
    p = [prm.default for prm in mdl.params]
    rng = np.random.default_rng(2801)
    for _ in range(20):
        q, qd = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, n)
        qp = mp.q(q)
        M = symmetric(pin.crba(pm, data, qp))
        g = pin.computeGeneralizedGravity(pm, data, qp)
        b = pin.nonLinearEffects(pm, data, qp, qd)
        out = np.array(derived(*q, *qd, *qd, *p), float)
        close(out[:n * n].reshape(n, n), M, "M")
        close(out[n * n:n * n + n], b - g, "V")
        close(out[n * n + n:], g, "G")
        tau = rng.uniform(-5, 5, n)
        out = np.array(kernel(*q, *qd, *qd, *p, *tau), float)
        if aba:
            close(out, pin.aba(pm, data, qp, qd, tau), "the kernel's ABA")
            continue
        Mr, Vr = out[:n * n].reshape(n, n), out[n * n:]
        close(Mr, M, "the kernel's M'")
        close(Vr, b, "the kernel's V' + G'")
        close(np.linalg.solve(Mr, tau - Vr), pin.aba(pm, data, qp, qd, tau), "ABA")


@pytest.mark.parametrize("key, n, m", [
    ("tiago_no_hand", 13, 10),
    pytest.param("tiago_dual", 20, 17, marks=pytest.mark.slow)])  # ~8 s: 4 import + derive
def test_tiago_on_its_wheels_agrees_with_pinocchio_projected_through_S(key, n, m):
    from derive.mechanics.tree.named import numeric

    _, imported, dv, fd = robot(key)
    mdl = dv.model
    assert mdl.tree_dynamics and dv.S.shape == (n, m)
    pm, mp = reference(key)
    assert pm.nv == n  # Pinocchio's free system: planar root (3) + every joint nhgen moves
    args = [*mdl.q, *mdl.qd, *mdl.eta, *mdl.p]
    derived = numeric(dv.definitions, [*dv.M_red, *dv.V_red, *dv.G_red, *dv.M], args)
    kernel = numeric(fd.definitions, [*fd.blocks["Mr"], *fd.blocks["Vr"]], args)
    q_sym = list(mdl.q)
    S_of = sp.lambdify([q_sym], dv.S)
    qd_sym = sp.symbols(f"_qd0:{n}", real=True)
    S_dot = sp.lambdify([q_sym, qd_sym], sum(
        (dv.S.diff(qi) * qdi for qi, qdi in zip(q_sym, qd_sym, strict=True)), sp.zeros(n, m)))
    p = [prm.default for prm in mdl.params]
    rng = np.random.default_rng(2802)
    for _ in range(20):
        q, eta = rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, m)
        S = np.asarray(S_of(q), float)
        qd = S @ eta
        M_red, V_red, G_red = pin_reference.reduced(pm, mp, q, eta, S,
                                                    np.asarray(S_dot(q, qd), float))
        out = np.array(derived(*q, *qd, *eta, *p), float)
        close(out[:m * m].reshape(m, m), M_red, "M'")
        close(out[m * m:m * m + m], V_red, "V'")
        close(out[m * m + m:m * m + 2 * m], G_red, "G'")
        T = mp.T(q)
        close(out[m * m + 2 * m:].reshape(n, n),
              T.T @ symmetric(pin.crba(pm, pm.createData(), mp.q(q))) @ T, "M = T^T M_pin T")
        out = np.array(kernel(*q, *qd, *eta, *p), float)
        close(out[:m * m].reshape(m, m), M_red, "the kernel's M'")
        close(out[m * m:], V_red + G_red, "the kernel's V' + G'")
