"""The spatial mobile manipulator (derive/models/spatial_mm.py) against sympy.physics.mechanics'
KanesMethod, built here from the geometry alone (frames, points, rigid bodies, loads), with no
use of the engine: the generated reduced_mass_matrix (M'), reduced_bias (V'), reduced_gravity
(G') and forward_dynamics agree with Kane's equations at random states to 1e-10 (relative).

Kane's formulation: frames N (world, z up), B = N rotated by phi about z (platform), T = B by
th1 about B.z (turret), L1 = T by -th2 about T.y (upper arm; L1.x points along the link at
elevation th2), L2 = L1 by -th3 about L1.y (forearm). Generalized speeds: the independent
u = [w_l, w_r, w1, w2, w3] (the model's eta) and the dependent v, the lateral velocity of the
axle centre G; the kinematic equations give F' = (r/2)(w_l + w_r) B.x + (v + l phi') B.y,
phi' = (r/b)(w_r - w_l), th_k' = w_k; the velocity constraint is v = 0. Loads: each body's
weight -m g N.z at its centre of mass; the wheel torques tau_l, tau_r on massless wheel frames
spinning about B.y at w_l, w_r (reactions on B); the joint torques between consecutive
links about their joint axes (so that tau_k does the power tau_k th_k'). Kane's first five
rows read M_d [u'; v'] = f_d with f_d = tau - V' - G' at v = 0; with u = eta they are M' and
the right-hand side of M' eta' + V' + G' = tau directly.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.physics import mechanics as me

from runtime.package.kernels import load

MODEL = "spatial_mm"
TENSOR = ("xx", "yy", "zz", "xy", "xz", "yz")


class KaneReference:
    """M_d (5 x 6) and f_d (5,) of Kane's equations as NumPy functions of (q, u, v, tau, p)."""

    def __init__(self, param_names: list[str]):
        P = {n: sp.Symbol(n, real=True) for n in param_names}
        self.param_symbols = [P[n] for n in param_names]
        xF, yF, phi, th1, th2, th3 = self.q = me.dynamicsymbols("xF yF phi th1 th2 th3")
        wl, wr, w1, w2, w3 = self.u = me.dynamicsymbols("wl wr w1 w2 w3")
        v = self.v = me.dynamicsymbols("v")
        self.tau = sp.symbols("tau_l tau_r tau_1 tau_2 tau_3", real=True)
        t = me.dynamicsymbols._t
        r, b, l, g = P["r"], P["b"], P["l"], P["g"]  # noqa: E741

        N = me.ReferenceFrame("N")
        B = N.orientnew("B", "Axis", (phi, N.z))
        T = B.orientnew("T", "Axis", (th1, B.z))
        L1 = T.orientnew("L1", "Axis", (-th2, T.y))
        L2 = L1.orientnew("L2", "Axis", (-th3, L1.y))
        origin = me.Point("O")
        origin.set_vel(N, 0)
        F = origin.locatenew("F", xF * N.x + yF * N.y)
        phid = r / b * (wr - wl)
        vF = r / 2 * (wl + wr) * B.x + (v + l * phid) * B.y
        kd = [xF.diff(t) - vF.dot(N.x), yF.diff(t) - vF.dot(N.y), phi.diff(t) - phid,
              th1.diff(t) - w1, th2.diff(t) - w2, th3.diff(t) - w3]

        def tensor(frame, key):
            i = {e: P.get(f"I{key}_{e}", 0) for e in TENSOR}
            return me.inertia(frame, i["xx"], i["yy"], i["zz"], i["xy"], i["yz"], i["xz"])

        shoulder = F.locatenew("S", P["h"] * N.z)
        elbow = shoulder.locatenew("K", P["l1"] * L1.x)
        centres = {
            "0": (F.locatenew("C0", -l * B.x + P["h0"] * N.z), B, P["m0"]),
            "t": (F.locatenew("Ct", P["ht"] * N.z), T, P["mt"]),
            "1": (shoulder.locatenew("C1", P["lc1"] * L1.x), L1, P["m1"]),
            "2": (elbow.locatenew("C2", P["lc2"] * L2.x), L2, P["m2"]),
        }
        bodies, loads = [], []
        for key, (C, frame, mass) in centres.items():
            C.set_vel(N, C.pos_from(origin).dt(N))
            bodies.append(me.RigidBody(f"body{key}", C, frame, mass, (tensor(frame, key), C)))
            loads.append((C, -mass * g * N.z))
        tl, tr, t1, t2, t3 = self.tau
        for name, w, tq in (("Wl", wl, tl), ("Wr", wr, tr)):
            W = me.ReferenceFrame(name)
            W.set_ang_vel(N, phid * B.z + w * B.y)
            loads += [(W, tq * B.y), (B, -tq * B.y)]
        loads += [(T, t1 * B.z), (B, -t1 * B.z), (L1, -t2 * T.y), (T, t2 * T.y),
                  (L2, -t3 * L1.y), (L1, t3 * L1.y)]
        kane = me.KanesMethod(N, q_ind=self.q, u_ind=self.u, kd_eqs=kd, u_dependent=[v],
                              velocity_constraints=[v])
        kane.kanes_equations(bodies, loads)
        args = [*self.q, *self.u, v, *self.tau, *self.param_symbols]
        self.mass = sp.lambdify(args, kane.mass_matrix[:5, :], "numpy")
        self.forcing = sp.lambdify(args, kane.forcing[:5, :], "numpy")
        kin = kane.kindiffdict()
        self.qdot = sp.lambdify(args, [kin[qi.diff(t)] for qi in self.q], "numpy")

    def equations(self, q, eta, tau, p) -> tuple[np.ndarray, np.ndarray]:
        """(M_d[:, :5], f_d) at v = 0: M' and tau - V' - G'."""
        args = [*q, *eta, 0.0, *tau, *p]
        return (np.array(self.mass(*args), float)[:, :5],
                np.array(self.forcing(*args), float).ravel())

    def kinematics(self, q, eta, p) -> np.ndarray:
        """q' at v = 0 (Kane's kinematic differential equations)."""
        return np.array(self.qdot(*q, *eta, 0.0, *np.zeros(5), *p), float)


@pytest.fixture(scope="module")
def case():
    K = load(MODEL)
    return K, KaneReference(list(K.PARAMS))


def states(K, count: int, seed: int = 18):
    rng = np.random.default_rng(seed)
    print(f"random seed {seed}")
    for _ in range(count):
        yield (rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2.0, 2.0, 5),
               rng.uniform(-20.0, 20.0, 5), K.DEFAULTS * rng.uniform(0.8, 1.2, len(K.DEFAULTS)))


def close(a, b, rel=1e-10):
    """|a - b| <= rel max|b| entrywise (relative to the reference's own scale)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.abs(a - b).max() <= rel * max(np.abs(b).max(), 1e-300)


def test_reduced_mass_matrix_is_kanes(case):
    K, ref = case
    for q, eta, tau, p in states(K, 6):
        M_kane, _ = ref.equations(q, eta, tau, p)
        assert close(K.reduced_mass_matrix(q, p), M_kane)


def test_reduced_gravity_is_kanes(case):
    """G' = -f_d at rest with no input (gravity the only load)."""
    K, ref = case
    for q, _, _, p in states(K, 6):
        _, f = ref.equations(q, np.zeros(5), np.zeros(5), p)
        assert close(K.reduced_gravity(q, p), -f)
        assert np.abs(f).max() > 1.0  # the arm's weight loads the joints


def test_reduced_bias_is_kanes(case):
    """V' = -f_d with no input and no gravity (g = 0); it is quadratic in eta."""
    K, ref = case
    g = list(K.PARAMS).index("g")
    for q, eta, _, p in states(K, 6):
        p0 = p.copy()
        p0[g] = 0.0
        _, f = ref.equations(q, eta, np.zeros(5), p0)
        assert close(K.reduced_bias(q, eta, p), -f)
        assert close(K.reduced_bias(q, 2 * eta, p), -4 * f)


def test_forward_dynamics_is_kanes(case):
    """[q', eta'] with gravity and torques: eta' = M_d^-1 f_d, q' from Kane's kinematics."""
    K, ref = case
    for q, eta, tau, p in states(K, 6):
        M_kane, f = ref.equations(q, eta, tau, p)
        xd = K.forward_dynamics(q, eta, tau, p)
        assert close(xd[6:], np.linalg.solve(M_kane, f))
        assert close(xd[:6], ref.kinematics(q, eta, p))
