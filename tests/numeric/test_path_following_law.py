"""The generated path-following law ``<family>_law`` (derive/emit/law.py) against the same law
written here in NumPy from the family's separate kernels (issue 20, acceptance 2).

The reference takes the outputs, Phi, drift, det Phi factors and their q-gradient, the heading
turn and the reduced dynamics from their own kernels and composes the law by hand: v1 = -k1 y1'
- k2 y1, v2 = -k3 (y2 - y2d), u = numpy.linalg.solve(Phi, v - drift), cond = numpy's 2-norm
condition number, tau = M' u + V', each state factor |f| / sqrt(f^2 + (df/dq . dq)^2). Random
states, every family with and without the modified output, both backends, single-state and
batched calls, at the states where cond Phi < 1e3: equal to 1e-12 of each entry's magnitude
(at least 1). And what the law is for: drift + Phi u = v.
"""

from __future__ import annotations

import numpy as np
import pytest

from runtime.package import kernels, layout

FAMILIES = ("circle", "line", "circle_modified", "line_modified")
N = 200


def _inputs(K, fam: str, rng: np.random.Generator):
    """Random states, constants, gains and parameters (N rows), Phi well conditioned."""
    nq, neta = len(K.COORDINATES), len(K.SPEEDS)
    q = rng.uniform(-2.0, 2.0, (N, nq))
    eta = rng.uniform(-3.0, 3.0, (N, neta))
    p = np.asarray(K.DEFAULTS) * rng.uniform(0.8, 1.2, (N, len(K.DEFAULTS)))
    if fam.startswith("circle"):
        c = np.c_[rng.uniform(-1, 1, (N, 2)), rng.uniform(0.5, 3.0, N)]
    else:
        ang = rng.uniform(-np.pi, np.pi, N)
        c = np.c_[np.cos(ang), np.sin(ang), rng.uniform(-2, 2, N)]
    if fam.endswith("modified"):
        c = np.c_[c, rng.uniform(0.1, 1.0, N), rng.choice([-1.0, 1.0], N)]
    g = np.c_[rng.uniform(1, 100, N), rng.uniform(1, 1000, N), rng.uniform(0.5, 10, N),
              rng.uniform(-2, 2, N)]
    return q, eta, c, g, p


def _reference(K, fam: str, q, eta, c, g, p) -> dict[str, np.ndarray]:
    """The law composed here from the family's separate kernels (module docstring)."""
    out = np.asarray(K.__dict__[f"{fam}_output"](q, eta, c, p))
    names = K.KERNELS[f"{fam}_output"]["entries"]
    y1, y2, y1d = (out[:, names.index(n)] for n in ("y1", "y2", "y1_dot"))
    Phi = np.asarray(K.__dict__[f"{fam}_decoupling"](q, eta, c, p))
    drift = np.asarray(K.__dict__[f"{fam}_drift"](q, eta, c, p))
    k1, k2, k3, y2d = g.T
    v = np.c_[-k1 * y1d - k2 * y1, -k3 * (y2 - y2d)]
    u = np.linalg.solve(Phi, (v - drift)[:, :, None])[:, :, 0]
    Mr = np.asarray(K.reduced_mass_matrix(q, p))
    Vr = np.asarray(K.reduced_bias(q, eta, p))
    tau = np.einsum("nij,nj->ni", Mr, u) + Vr
    kinds = [f["kind"] for f in layout.family(K, fam).factors]
    f = np.asarray(K.__dict__[f"{fam}_det_factors"](q, eta, c, p))
    df = np.asarray(K.__dict__[f"{fam}_det_factors_D_q"](q, eta, c, p))
    dq = np.asarray(K.heading_turn(q, p))
    rate = np.einsum("nfj,nj->nf", df, dq)
    state = [i for i, k in enumerate(kinds) if k == "state"]
    factors = np.abs(f[:, state]) / np.sqrt(f[:, state] ** 2 + rate[:, state] ** 2)
    return {"output": out, "designed": v, "accelerations": u, "det": np.linalg.det(Phi)[:, None],
            "cond": np.linalg.cond(Phi, 2)[:, None], "factors": factors, "tau": tau,
            "Phi": Phi, "drift": drift}


def _backends(cbuilt) -> list:
    cbuilt("wmr")
    return [kernels.load("wmr", "numpy"), kernels.load("wmr", "c")]


@pytest.mark.parametrize("fam", FAMILIES)
def test_generated_law_equals_the_law_composed_from_its_parts(cbuilt, fam):
    rng = np.random.default_rng(20)
    for K in _backends(cbuilt):
        q, eta, c, g, p = _inputs(K, fam, rng)
        ref = _reference(K, fam, q, eta, c, g, p)
        keep = ref["cond"][:, 0] < 1e3  # away from the singular set
        assert keep.sum() > N // 2
        blocks = layout.blocks(K, f"{fam}_law")
        law = getattr(K, f"{fam}_law")
        batched = np.asarray(law(q, eta, c, g, p))
        single = np.array([law(q[i], eta[i], c[i], g[i], p[i]) for i in range(N)])
        for got in (batched, single):
            for name, blk in blocks.items():
                a, b = blk.take(got)[keep], ref[name][keep]
                tol = 1e-12 * np.maximum(1.0, np.abs(b))
                assert np.all(np.abs(a - b) <= tol), (K.BACKEND if hasattr(K, "BACKEND") else
                                                      "numpy", name, np.max(np.abs(a - b)))


@pytest.mark.parametrize("fam", FAMILIES)
def test_law_linearizes_drift_plus_phi_u_is_v(cbuilt, fam):
    """[y1'', y2'] = drift + Phi u with the law's u equals the designed v (eq. 20-21)."""
    rng = np.random.default_rng(21)
    for K in _backends(cbuilt):
        q, eta, c, g, p = _inputs(K, fam, rng)
        ref = _reference(K, fam, q, eta, c, g, p)
        blocks = layout.blocks(K, f"{fam}_law")
        T = np.asarray(getattr(K, f"{fam}_law")(q, eta, c, g, p))
        u, v = blocks["accelerations"].take(T), blocks["designed"].take(T)
        keep = ref["cond"][:, 0] < 1e4
        acc = ref["drift"] + np.einsum("nij,nj->ni", ref["Phi"], u)
        assert np.allclose(acc[keep], v[keep], rtol=1e-10, atol=1e-9)
