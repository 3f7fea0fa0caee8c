"""Serial chains of 5, 10, 20 and 40 joints (bench/tree.py, chain_urdf: revolute about
alternating axes and prismatic), imported from URDF text and derived by the recursions over the tree
(derive/mechanics/tree/), against Pinocchio on the same text at random states, to 1e-9
relative:

    M = CRBA,  V = RNEA(q, q', 0) - g,  G = g (RNEA at rest)         (the derivation's)
    M', V' + G' of the forward-dynamics kernel (one RNEA pass with gravity),
    and its q'' = M'^-1 (tau - V' - G') = ABA; or, where the kernel takes the
    articulated-body algorithm (fewer operations: the long chains), its q'' = ABA.

Everything is evaluated through the named definitions (derive/mechanics/tree/named.py,
numeric): straight-line code, nothing expanded. 20 and 40 joints are marked slow.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

import pin_reference  # noqa: E402

from bench.tree import chain_urdf  # noqa: E402

TOL = 1e-9


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.linalg.norm(a - b) <= TOL * max(np.linalg.norm(b), 1e-300), (
        f"{what}: |nhgen - pinocchio| = {np.linalg.norm(a - b):.3g}, |pinocchio| = "
        f"{np.linalg.norm(b):.3g}")


@functools.cache
def chain(n: int):
    """(robot, derivation, forward-dynamics KernelSpec) of the n-joint chain."""
    from derive.derivation import derive
    from derive.emit.kernels import kernel_specs
    from derive.urdf import urdf_robot

    robot = urdf_robot(f"chain{n}.urdf", name=f"chain{n}", base="fixed", text=chain_urdf(n))
    dv = derive(robot.model())
    fd = next(s for s in kernel_specs(dv) if s.name == "forward_dynamics")
    return robot, dv, fd


def check_chain(n: int, states: int) -> None:
    from derive.mechanics.tree.named import numeric

    robot, dv, fd = chain(n)
    mdl = dv.model
    assert mdl.tree_dynamics and len(mdl.bodies) == 0  # nothing expanded per body
    pm = pin_reference.model(chain_urdf(n), floor=False)
    mp = pin_reference.Mapping(pm, [v.name for v in robot.coordinates],
                               {j: q.name for j, q in robot.joint_coordinates.items()}, False)
    data = pm.createData()
    args = [*mdl.q, *mdl.qd, *mdl.eta, *mdl.p]
    derived = numeric(dv.definitions, [*dv.M, *dv.V, *dv.G], args)
    tau_sym = list(fd.args[2].symbols)
    aba = "etad" in fd.blocks  # the kernel's eta' by the articulated-body algorithm
    kernel = numeric(fd.definitions, [*fd.blocks["etad"]] if aba else
                     [*fd.blocks["Mr"], *fd.blocks["Vr"]], [*args, *tau_sym])
    p = [prm.default for prm in mdl.params]
    rng = np.random.default_rng(2800 + n)
    for _ in range(states):
        q, qd = rng.uniform(-1, 1, n), rng.uniform(-2, 2, n)
        qp = mp.q(q)
        M = pin.crba(pm, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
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


@pytest.mark.parametrize("n", [5, 10])
def test_chain_agrees_with_pinocchio(n):
    check_chain(n, states=20)


@pytest.mark.slow
@pytest.mark.parametrize("n", [20, 40])
def test_long_chain_agrees_with_pinocchio(n):
    check_chain(n, states=20)


def test_a_wrong_inertia_is_caught():
    """The comparison can fail: one link's mass changed in Pinocchio's copy of the text."""
    robot, dv, _ = chain(5)
    from derive.mechanics.tree.named import numeric

    text = chain_urdf(5)
    first = text.index('<mass value="') + len('<mass value="')
    end = text.index('"', first)
    pm = pin_reference.model(text[:first] + "9.0" + text[end:], floor=False)
    mp = pin_reference.Mapping(pm, [v.name for v in robot.coordinates],
                               {j: q.name for j, q in robot.joint_coordinates.items()}, False)
    mdl = dv.model
    f = numeric(dv.definitions, list(dv.M), [*mdl.q, *mdl.p])
    q = np.full(5, 0.3)
    M = pin.crba(pm, pm.createData(), mp.q(q))
    M = np.triu(M) + np.triu(M, 1).T
    with pytest.raises(AssertionError, match="M"):
        close(np.array(f(*q, *(prm.default for prm in mdl.params)), float).reshape(5, 5), M,
              "M")


@pytest.mark.parametrize("n", [5, 10])
def test_the_articulated_body_algorithm_agrees_with_pinocchio(n):
    """tree/dynamics.py's ABA (what the kernel takes where it is the shorter code) on its
    own: eta' under random torques equals Pinocchio's ABA."""
    import sympy as sp

    from derive.mechanics.tree.dynamics import articulated
    from derive.mechanics.tree.named import numeric

    robot, dv, _ = chain(n)
    mdl = dv.model
    tau = sp.Matrix(sp.symbols(f"_tau0:{n}", real=True))
    definitions, qdd = articulated(mdl, dv.S, tau)
    f = numeric(definitions, list(qdd), [*mdl.q, *mdl.eta, *tau, *mdl.p])
    pm = pin_reference.model(chain_urdf(n), floor=False)
    mp = pin_reference.Mapping(pm, [v.name for v in robot.coordinates],
                               {j: q.name for j, q in robot.joint_coordinates.items()}, False)
    data = pm.createData()
    rng = np.random.default_rng(2805 + n)
    for _ in range(20):
        q, qd, t = rng.uniform(-1, 1, n), rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
        got = f(*q, *qd, *t, *(prm.default for prm in mdl.params))
        close(got, pin.aba(pm, data, mp.q(q), qd, t), "ABA")
