"""M, V, G and their reduced forms by recursion over a kinematic tree, every intermediate a
named definition (Featherstone, Rigid Body Dynamics Algorithms, 2008: RNEA ch. 5.3, CRBA
ch. 6.2; in 3-vector form as Luh, Walker and Paul 1980 and Walker and Orin 1982).

Tree velocities nu: for a floor base its twist in the base frame (u_x, u_y, w_z), then one
rate per moving joint (kinematics.py). With q' = S eta they are nu = J eta, J = [R(yaw)^T
S_xy; S_yaw; d theta_j/dq S] (a mimic joint's row m times its leader's), and at eta' = 0
nu' = (d(J eta)/dq) S eta. For the unreduced M, V, G take S = 1 (J = T, eta = q').

RNEA, each frame's angular velocity w, angular acceleration alpha and origin acceleration a
in its own coordinates; the root at a = (u', 0) + w x (u, 0) - R^T g (gravity entered as an
upward acceleration), a joint (R, d, axis e, rate nu_j, nu_j'):

    w_c = R^T w + e nu_j,   alpha_c = R^T alpha + (R^T w) x e nu_j + e nu_j'    (revolute)
    a_c = R^T (a + U d)   [+ 2 w_c x e nu_j + e nu_j'  (prismatic)],
        U = [alpha]x + [w]x [w]x  (alpha x d + w x (w x d) = U d; U named once per frame, read
        by every child's d and by the frame's own body);
    body (mass m, centre c, inertia I about c):  f = m a + U (m c),
        n = I alpha + w x I w + c x f    (about the frame's origin);
    backward: F_p += R F,  N_p += R N + d x R F;  tau_j = e . N (revolute), e . F (prismatic);
    a floor root: tau_base = (F_x, F_y, N_z).

CRBA: the composite of a subtree in its root's frame about its origin (mass, first moment
h, inertia I_o), a child added by m += m', h += m' d + R h', I_o += R I_o' R^T + m' (|d|^2
1 - d d^T) + 2 (d . R h') 1 - (R h') d^T - d (R h')^T. A unit rate of joint l moves its
subtree with momentum f = e x h, moment n = I_o e (revolute) or f = m e, n = h x e
(prismatic); carried up (f <- R f, n <- R n + d x f) it gives M_kl = e_k . n (revolute k) or
e_k . f (prismatic k), and the floor base's (f_x, f_y, n_z); the base block is
[[m, 0, -h_y], [0, m, h_x], [-h_y, h_x, I_zz]] of the whole tree.

Then M' = J^T M_nu J, V' = J^T RNEA(nu = J eta, nu' = J' eta, g = 0) = S^T (M S' eta + V),
G' = J^T RNEA(0, 0, g) = S^T G, U = -sum m g . p (world frames R_w, p_w along the tree).
tests/engine/test_tree.py and tests/urdf/test_chains.py check them against Pinocchio.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.mechanics.planar import canon
from derive.mechanics.tree.kinematics import axis_rotation, displacements, transform
from derive.mechanics.tree.named import Definitions
from derive.spec import Model, rot_z

ZERO = sp.zeros(3, 1)


def _moment(d: sp.Matrix, h: sp.Matrix, mass: sp.Expr) -> sp.Matrix:
    """The parallel-axis terms of a subtree (mass, first moment h) moved by d (docstring)."""
    one = sp.eye(3)
    return mass * (d.dot(d) * one - d * d.T) + 2 * d.dot(h) * one - h * d.T - d * h.T


@dataclass(frozen=True)
class Link:
    """A joint of the tree with its transform: child frame in the parent's (R, d)."""

    name: str
    kind: str
    parent: str
    child: str
    R: sp.Matrix
    d: sp.Matrix
    e: sp.Matrix
    dof: int | None  # its index in nu (None: a fixed joint)
    origin: sp.Matrix  # R = origin turn: the origin's constant rotation, the joint's own
    turn: sp.Matrix

    def congruence(self, X: sp.Matrix) -> sp.Matrix:
        """R X R^T of a symmetric X, as origin (turn X turn^T) origin^T (:func:`_turned`)."""
        Y = _turned(self.turn, X)
        return Y if self.origin == sp.eye(3) else self.origin * Y * self.origin.T


class Recursion:
    """The tree of ``model`` ready for the recursions; intermediates named in ``named``."""

    def __init__(self, model: Model, named: Definitions) -> None:
        self.model, self.named = model, named
        tree = model.tree
        self.tree = tree
        self.floor = tree.base == "floor"
        self.theta = displacements(model)
        dof = 3 if self.floor else 0
        self.links: list[Link] = []
        for j in tree.joints:
            R, d = transform(j, self.theta.get(j.name))
            turn = (axis_rotation(j.unit_axis, self.theta[j.name])
                    if j.kind in ("revolute", "continuous") else sp.eye(3))
            self.links.append(Link(j.name, j.kind, j.parent, j.child, R, d, j.unit_axis,
                                   None if j.kind == "fixed" else dof, j.origin[0], turn))
            dof += j.kind != "fixed"
        self.size = dof
        self.link_of = {ln.child: ln for ln in self.links}
        self.bodies = {b.name: b for b in tree.bodies}
        self.yaw = (sp.Symbol(tree.base_coordinates[2], real=True) if self.floor else None)
        self.gravity = (sp.Matrix([sp.sympify(e) for e in model.gravity])
                        if model.gravity is not None else None)

    # -- velocities ---------------------------------------------------------------------
    def velocity_map(self, S: sp.Matrix, speeds: sp.Matrix, rate: sp.Matrix | None = None
                     ) -> tuple[sp.Matrix, sp.Matrix]:
        """(J (size, m), nu' at eta' = 0 (size,)) for q' = S ``speeds`` (module docstring).
        ``rate``: S' eta when S's entries are named values (constants to d/dq; constraints.
        named_null_space), so nu' = (d(J eta)/dq) q' + T (S' eta), T the map of S = 1."""
        model = self.model

        def mapped(S: sp.Matrix) -> sp.Matrix:
            rows = []
            if self.floor:
                Rt = rot_z(self.yaw)[:2, :2].T
                rows += [(Rt * S[0:2, :]).applyfunc(canon), S[2:3, :]]
            for ln in self.links:
                if ln.dof is not None:
                    rows.append(model.jacobian(sp.Matrix([self.theta[ln.name]])) * S)
            return sp.Matrix.vstack(*rows) if rows else sp.zeros(0, S.cols)

        J = mapped(S)
        nu = J * speeds
        nud = (model.jacobian(nu) * (S * speeds)).applyfunc(canon)
        if rate is not None:
            nud += mapped(rate)
        return J, nud

    # -- recursive Newton-Euler ---------------------------------------------------------
    def rnea(self, nu: sp.Matrix | None, nud: sp.Matrix | None, gravity: bool) -> sp.Matrix:
        """tau (size,) of the tree moving at nu, nu' (None: at rest), with gravity or not."""
        named = self.named
        nu = sp.zeros(self.size, 1) if nu is None else named(nu)
        nud = sp.zeros(self.size, 1) if nud is None else named(nud)
        w, alpha, acc = ZERO, ZERO, ZERO
        if self.floor:
            w, alpha = sp.Matrix([0, 0, nu[2]]), sp.Matrix([0, 0, nud[2]])
            acc = sp.Matrix([nud[0], nud[1], 0]) + w.cross(sp.Matrix([nu[0], nu[1], 0]))
        if gravity and self.gravity is not None:
            g = self.gravity
            if self.floor:
                g = (rot_z(self.yaw).T * g).applyfunc(canon)
            acc = acc - g
        state = {self.tree.root: (w, alpha, named(acc))}
        spin: dict[str, sp.Matrix] = {}

        def U(name: str) -> sp.Matrix:  # [alpha]x + [w]x [w]x of a frame, named once
            if name not in spin:
                w, alpha, _ = state[name]
                spin[name] = named(_skew(alpha) + _skew(w) * _skew(w))
            return spin[name]

        for ln in self.links:
            w, alpha, acc = state[ln.parent]
            Rt = ln.R.T
            if (w != ZERO or alpha != ZERO) and ln.d != ZERO:
                acc = named(acc + U(ln.parent) * ln.d)
            w, alpha, acc = Rt * w, Rt * alpha, Rt * acc
            if ln.dof is not None and ln.kind == "prismatic":
                acc = acc + 2 * w.cross(ln.e * nu[ln.dof]) + ln.e * nud[ln.dof]
            elif ln.dof is not None:
                turn = ln.e * nu[ln.dof]
                alpha = alpha + w.cross(turn) + ln.e * nud[ln.dof]
                w = w + turn
            state[ln.child] = (named(w), named(alpha), named(acc))
        wrench: dict[str, tuple[sp.Matrix, sp.Matrix]] = {}
        for name, (w, alpha, acc) in state.items():
            b = self.bodies.get(name)
            if b is None or (name == self.tree.root and not self.floor):
                continue
            m, c, inertia = sp.sympify(b.mass), sp.Matrix(b.com), b.inertia_tensor
            f = m * acc
            if c != ZERO and (w != ZERO or alpha != ZERO):
                f = f + U(name) * (m * c)
            f = named(f)
            n = inertia * alpha + w.cross(inertia * w) + c.cross(f)
            wrench[name] = (f, named(n))
        tau = [sp.S.Zero] * self.size
        for ln in reversed(self.links):
            F, N = wrench.pop(ln.child, (ZERO, ZERO))
            if ln.dof is not None:
                tau[ln.dof] = ln.e.dot(F if ln.kind == "prismatic" else N)
            if ln.parent == self.tree.root and not self.floor:
                continue
            Fp = named(ln.R * F)
            Np = ln.R * N + ln.d.cross(Fp)
            F0, N0 = wrench.get(ln.parent, (ZERO, ZERO))
            wrench[ln.parent] = (named(F0 + Fp), named(N0 + Np))
        if self.floor:
            F, N = wrench.get(self.tree.root, (ZERO, ZERO))
            tau[0:3] = [F[0], F[1], N[2]]
        return sp.Matrix(tau)

    # -- composite-rigid-body algorithm -------------------------------------------------
    def crba(self) -> sp.Matrix:
        """M_nu (size, size), its entries named (module docstring)."""
        named = self.named
        comp: dict[str, tuple] = {}
        for name in (self.tree.root, *(ln.child for ln in self.links)):
            b = self.bodies.get(name)
            if b is None:
                comp[name] = (sp.S.Zero, ZERO, sp.zeros(3, 3))
                continue
            m, c = sp.sympify(b.mass), sp.Matrix(b.com)
            comp[name] = (m, m * c, b.inertia_tensor + _moment(c, ZERO, m))
        for ln in reversed(self.links):  # children before parents
            m, h, inertia = comp[ln.child]
            h, inertia = named(h), named.symmetric(inertia)
            comp[ln.child] = (m, h, inertia)
            hr = ln.R * h
            m0, h0, i0 = comp[ln.parent]
            comp[ln.parent] = (m0 + m, h0 + m * ln.d + hr,
                               i0 + ln.congruence(inertia) + _moment(ln.d, hr, m))
        M = sp.zeros(self.size, self.size)
        if self.floor:
            m, h, inertia = comp[self.tree.root]
            h = named(h)
            M[:3, :3] = sp.Matrix([[m, 0, -h[1]], [0, m, h[0]], [-h[1], h[0], inertia[2, 2]]])
        for ln in self.links:
            if ln.dof is None:
                continue
            m, h, inertia = comp[ln.child]
            if ln.kind == "prismatic":
                f, n = m * ln.e, h.cross(ln.e)
            else:
                f, n = ln.e.cross(h), inertia * ln.e
            M[ln.dof, ln.dof] = ln.e.dot(f if ln.kind == "prismatic" else n)
            up = ln
            while up.parent != self.tree.root or self.floor:
                if not self._moves_above(up):
                    break
                f = named(up.R * f)
                n = named(up.R * n + up.d.cross(f))
                if up.parent == self.tree.root:
                    M[0, ln.dof], M[1, ln.dof], M[2, ln.dof] = f[0], f[1], n[2]
                    break
                up = self.link_of[up.parent]
                if up.dof is not None:
                    M[up.dof, ln.dof] = up.e.dot(f if up.kind == "prismatic" else n)
        for i in range(self.size):
            for j in range(i + 1, self.size):
                M[j, i] = M[i, j]
        return named.symmetric(M)

    def _moves_above(self, ln: Link) -> bool:
        """Whether a moving joint (or the floor base) lies above ``ln``."""
        while ln.parent != self.tree.root:
            ln = self.link_of[ln.parent]
            if ln.dof is not None:
                return True
        return self.floor

    # -- articulated-body algorithm -----------------------------------------------------
    def aba(self, qd: sp.Matrix, Q: sp.Matrix) -> sp.Matrix:
        """q'' (size,) of a fixed-base tree without mimic joints (nu = q') under the
        generalized forces Q, by the articulated-body algorithm (module docstring of
        :func:`articulated`); O(n) definitions."""
        named, zero6 = self.named, sp.zeros(6, 1)

        def motion(ln: Link) -> sp.Matrix:  # S: (e, 0) revolute, (0, e) prismatic
            return (sp.Matrix([*ln.e, 0, 0, 0]) if ln.kind != "prismatic"
                    else sp.Matrix([0, 0, 0, *ln.e]))

        def to_child(ln: Link, m: sp.Matrix) -> sp.Matrix:  # X m: parent motion -> child
            w, v = m[:3, 0], m[3:, 0]
            return sp.Matrix([*(ln.R.T * w), *(ln.R.T * (v + w.cross(ln.d)))])

        def to_parent(ln: Link, f: sp.Matrix) -> sp.Matrix:  # X^T f: child force -> parent
            fp = named(ln.R * f[3:, 0])
            return sp.Matrix([*(ln.R * f[:3, 0] + ln.d.cross(fp)), *fp])

        def inertia_to_parent(ln: Link, Ia: sp.Matrix) -> sp.Matrix:  # X^T Ia X
            # rotated blockwise (A' = R A R^T, B' = R B R^T, C' = R C R^T), then shifted by
            # D = [d]x: [[A' + P + P^T - D C' D, B' + D C'], [., C']], P = D B'^T
            A, B, C = (named.symmetric(ln.congruence(Ia[:3, :3])),
                       named(ln.R * Ia[:3, 3:] * ln.R.T),
                       named.symmetric(ln.congruence(Ia[3:, 3:])))
            D = _skew(ln.d)
            DC, P = named(D * C), named(D * B.T)
            top = named(B + DC)
            corner = A + P + P.T - DC * D
            return sp.Matrix(sp.BlockMatrix([[corner, top], [top.T, C]]))

        def cross(m: sp.Matrix, k: sp.Matrix) -> sp.Matrix:  # motion x motion
            w, v, w2, v2 = m[:3, 0], m[3:, 0], k[:3, 0], k[3:, 0]
            return sp.Matrix([*w.cross(w2), *(w.cross(v2) + v.cross(w2))])

        inertia: dict[str, sp.Matrix] = {}
        for name in (self.tree.root, *(ln.child for ln in self.links)):
            b = self.bodies.get(name)
            if b is None:
                inertia[name] = sp.zeros(6, 6)
                continue
            m, h = sp.sympify(b.mass), sp.sympify(b.mass) * sp.Matrix(b.com)
            I_o = b.inertia_tensor + _moment(sp.Matrix(b.com), ZERO, m)
            K = _skew(h)
            inertia[name] = sp.Matrix(sp.BlockMatrix([[I_o, K], [-K, m * sp.eye(3)]]))
        v = {self.tree.root: zero6}
        c, IA, pA, Ss = {}, {}, {}, {}
        for name in inertia:
            IA[name], pA[name] = inertia[name], zero6
        for ln in self.links:
            Ss[ln.child] = motion(ln)
            vJ = Ss[ln.child] * qd[ln.dof] if ln.dof is not None else zero6
            vi = named(to_child(ln, v[ln.parent]) + vJ)
            v[ln.child] = vi
            c[ln.child] = named(cross(vi, vJ))
            pA[ln.child] = named(self._bias_force(ln.child, inertia[ln.child], vi))
        U, D, u = {}, {}, {}
        for ln in reversed(self.links):
            i = ln.child
            IA[i], pA[i] = named.symmetric(IA[i]), named(pA[i])
            if ln.dof is not None:
                U[i] = named(IA[i] * Ss[i])
                D[i] = named(sp.Matrix([Ss[i].dot(U[i])]))[0]
                u[i] = named(sp.Matrix([Q[ln.dof] - Ss[i].dot(pA[i])]))[0]
                W = named(U[i] / D[i])  # U / D: one division, then products
                Ia = IA[i] - U[i] * W.T
                pa = pA[i] + Ia * c[i] + W * u[i]
            else:
                Ia, pa = IA[i], pA[i] + IA[i] * c[i]
            if ln.parent == self.tree.root:
                continue
            Ia, pa = named.symmetric(Ia), named(pa)
            IA[ln.parent] = IA[ln.parent] + inertia_to_parent(ln, Ia)
            pA[ln.parent] = pA[ln.parent] + to_parent(ln, pa)
        g = self.gravity if self.gravity is not None else ZERO
        a = {self.tree.root: sp.Matrix([0, 0, 0, *(-g)])}
        qdd = [sp.S.Zero] * self.size
        for ln in self.links:
            i = ln.child
            ai = named(to_child(ln, a[ln.parent]) + c[i])
            if ln.dof is not None:
                qdd[ln.dof] = named(sp.Matrix([(u[i] - U[i].dot(ai)) / D[i]]))[0]
                ai = ai + Ss[i] * qdd[ln.dof]
            a[i] = ai
        return sp.Matrix(qdd)

    def _bias_force(self, name: str, inertia: sp.Matrix, v: sp.Matrix) -> sp.Matrix:
        """v x* I v of body ``name`` (spatial inertia ``inertia`` at its frame's origin) at
        the spatial velocity v = (w, u), in 3-vectors: (w x I_o w + h x t, m t + w x (w x h)),
        t = w x u, h = m c (Jacobi's identity folds w x (h x u) - u x (h x w) into h x t)."""
        b = self.bodies.get(name)
        if b is None:
            return sp.zeros(6, 1)
        m, h = sp.sympify(b.mass), sp.sympify(b.mass) * sp.Matrix(b.com)
        w, u = v[:3, 0], v[3:, 0]
        t = self.named(w.cross(u))
        return sp.Matrix([*(w.cross(inertia[:3, :3] * w) + h.cross(t)),
                          *(m * t + w.cross(w.cross(h)))])

    # -- potential energy ---------------------------------------------------------------
    def potential_energy(self) -> sp.Expr:
        """U = -sum m g . (p_w + R_w c) over the bodies (world frames along the tree)."""
        if self.gravity is None:
            return sp.S.Zero
        named, tree = self.named, self.tree
        if self.floor:
            x, y = (sp.Symbol(n, real=True) for n in tree.base_coordinates[:2])
            world = {tree.root: (rot_z(self.yaw), sp.Matrix([x, y, tree.height]))}
        else:
            world = {tree.root: (sp.eye(3), ZERO)}
        for ln in self.links:
            Rw, pw = world[ln.parent]
            world[ln.child] = (named(Rw * ln.R), named(pw + Rw * ln.d))
        U = sp.S.Zero
        for name, (Rw, pw) in world.items():
            b = self.bodies.get(name)
            if b is None or sp.sympify(b.mass) == 0:
                continue
            U -= sp.sympify(b.mass) * self.gravity.dot(pw + Rw * sp.Matrix(b.com))
        return U


def _turned(turn: sp.Matrix, X: sp.Matrix) -> sp.Matrix:
    """turn X turn^T of a symmetric X. For an elementary rotation about axis k (cosine c and
    sine s in the plane (i, j), i, j, k cyclic), in 14 operations for the plane's block and
    4 for the axis' column instead of 27:
        p = c X_ii - s X_ij,  r = c X_ij - s X_jj,  Y_ii = c p - s r,  Y_ij = s p + c r,
        Y_jj = X_ii + X_jj - Y_ii  (the trace is invariant),
        Y_ik = c X_ik - s X_jk,  Y_jk = s X_ik + c X_jk,  Y_kk = X_kk."""
    if turn == sp.eye(3):
        return X
    for k in range(3):
        i, j = (k + 1) % 3, (k + 2) % 3
        c, s = turn[i, i], turn[j, i]
        if (turn[k, k] == 1 and turn[j, j] == c and turn[i, j] == -s
                and all(turn[k, x] == 0 and turn[x, k] == 0 for x in (i, j))):
            p, r = c * X[i, i] - s * X[i, j], c * X[i, j] - s * X[j, j]
            Y = sp.zeros(3, 3)
            Y[i, i], Y[i, j] = c * p - s * r, s * p + c * r
            Y[j, j] = X[i, i] + X[j, j] - Y[i, i]
            Y[i, k], Y[j, k] = c * X[i, k] - s * X[j, k], s * X[i, k] + c * X[j, k]
            Y[k, k] = X[k, k]
            for a, b in ((i, j), (i, k), (j, k)):
                Y[b, a] = Y[a, b]
            return Y
    return turn * X * turn.T


def _skew(w) -> sp.Matrix:
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def sandwich(J: sp.Matrix, M: sp.Matrix) -> sp.Matrix:
    """J^T M J, summing only the nonzero entries of J."""
    if J == sp.eye(J.rows) and J.rows == J.cols:
        return M
    cols = [[(k, J[k, a]) for k in range(J.rows) if J[k, a] != 0] for a in range(J.cols)]
    m = J.cols
    out = sp.zeros(m, m)
    for a in range(m):
        for b in range(a, m):
            out[a, b] = out[b, a] = sp.Add(*(ja * M[k, k2] * jb for k, ja in cols[a]
                                            for k2, jb in cols[b]))
    return out


def project(J: sp.Matrix, tau: sp.Matrix) -> sp.Matrix:
    """J^T tau."""
    if J == sp.eye(J.rows) and J.rows == J.cols:
        return tau
    return sp.Matrix([sp.Add(*(J[k, a] * tau[k] for k in range(J.rows) if J[k, a] != 0))
                      for a in range(J.cols)])


@dataclass(frozen=True)
class TreeDynamics:
    """The dynamics of a tree model in named definitions ((symbol, value), in order)."""

    definitions: tuple[tuple[sp.Symbol, sp.Expr], ...]
    M: sp.Matrix  # (n, n) over q'
    V: sp.Matrix  # (n,) in q, q'
    G: sp.Matrix | None  # (n,)
    M_red: sp.Matrix  # (m, m)
    V_red: sp.Matrix  # (m,) S^T (M S' eta + V)
    G_red: sp.Matrix | None  # (m,)
    U: sp.Expr


def tree_dynamics(model: Model, S: sp.Matrix, prefix: str = "_tr",
                  rate: sp.Matrix | None = None) -> TreeDynamics:
    """M, V, G, M', V', G', U of ``model``'s tree (module docstring), definitions named
    ``<prefix><i>``; ``rate`` S' eta of a named S (Recursion.velocity_map)."""
    named = Definitions(prefix)
    rec = Recursion(model, named)
    n = len(model.q)
    eta, qd = model.eta, model.qd
    M_nu = rec.crba()
    T, Td = rec.velocity_map(sp.eye(n), qd)
    M = named.symmetric(sandwich(T, M_nu))
    V = named(project(T, rec.rnea(T * qd, Td, gravity=False)))
    J, Jd = rec.velocity_map(S, eta, rate)
    M_red = M if J == T else named.symmetric(sandwich(J, M_nu))
    V_red = named(project(J, rec.rnea(J * eta, Jd, gravity=False)))
    G = G_red = None
    if model.gravity is not None:
        tau_g = rec.rnea(None, None, gravity=True)
        G, G_red = named(project(T, tau_g)), named(project(J, tau_g))
    U = rec.potential_energy()
    return TreeDynamics(tuple(named.items), M, V, G, M_red, V_red, G_red, U)


def bias_and_gravity(model: Model, S: sp.Matrix, prefix: str = "_ne",
                     rate: sp.Matrix | None = None) -> tuple[list, sp.Matrix]:
    """(definitions, V' + G'): one RNEA pass with gravity (the forward-dynamics kernel's);
    ``rate`` as in :func:`tree_dynamics`."""
    named = Definitions(prefix)
    rec = Recursion(model, named)
    J, Jd = rec.velocity_map(S, model.eta, rate)
    return named.items, project(J, rec.rnea(J * model.eta, Jd, gravity=True))


def articulated(model: Model, S: sp.Matrix, Q: sp.Matrix, prefix: str = "_ab"
                ) -> tuple[list, sp.Matrix] | None:
    """(definitions, eta') of the forward dynamics M' eta' = Q - V' - G' by the
    articulated-body algorithm (Featherstone 2008, ch. 7.3), for a fixed-base tree without
    mimic joints (eta = q'; else None), in spatial vectors at each frame's origin:

        v_i = X_i v_p + s_i q_i',  c_i = v_i x s_i q_i',  p_i = v_i x* I_i v_i
            (:meth:`Recursion._bias_force`);
        inward: U = I^A s, D = s . U, u = Q_i - s . p^A,
            I^A_p += X^T (I^A - U U^T / D) X,  p^A_p += X^T (p^A + I^a c + U u / D);
        outward from a_0 = (0, -g): a' = X a_p + c,  q_i'' = (u - U . a') / D,
            a = a' + s q_i''.

    X = [[R^T, 0], [-R^T [d]x, R^T]] (parent motion to child), I = [[I_o, [h]x],
    [-[h]x, m 1]], s = (e, 0) revolute or (0, e) prismatic. O(n) definitions, against the
    CRBA's O(n d) and the solve's O(n^3)."""
    named = Definitions(prefix)
    rec = Recursion(model, named)
    if rec.floor or S != sp.eye(len(model.q)) or any(
            j.mimic is not None for j in model.tree.joints):
        return None
    return named.items, rec.aba(model.eta, Q)


def reduced_mass(model: Model, S: sp.Matrix, prefix: str = "_cr") -> tuple[list, sp.Matrix]:
    """(definitions, M' = J^T M_nu J) by the CRBA (the forward-dynamics kernel's)."""
    named = Definitions(prefix)
    rec = Recursion(model, named)
    J, _ = rec.velocity_map(S, model.eta)
    return named.items, sandwich(J, rec.crba())


def check_regular(model: Model, dyn: TreeDynamics) -> None:
    """M' invertible at the default parameters, evaluated through the definitions at three
    random coordinate points (as checks.check_mass_at_defaults does for expressions)."""
    import numpy as np

    from derive.errors import ModelError
    from derive.mechanics.checks import TINY, probe_points
    from derive.mechanics.tree.named import numeric

    args = [*model.q, *(prm.symbol for prm in model.params)]
    f = numeric(dyn.definitions, list(dyn.M_red), args)
    defaults = [float(prm.default) for prm in model.params]
    m = dyn.M_red.rows
    for pt in probe_points(model, 3):
        arr = np.array(f(*(float(pt[s]) for s in model.q), *defaults), float).reshape(m, m)
        scale = np.abs(arr).max() if arr.size else 0.0
        if np.isfinite(arr).all() and scale >= TINY and np.linalg.matrix_rank(
                arr / scale, tol=1e-12) == arr.shape[0]:
            return
    defaults = {prm.symbol: prm.default for prm in model.params}
    light = [b.name for b in model.tree.bodies if float(sp.sympify(b.mass).xreplace(
        defaults)) <= 0]
    raise ModelError(model.name, "tree bodies", "the reduced mass matrix M' is singular at "
                     "the default values" + (f" (massless: {', '.join(light)})" if light
                                             else "") + ": forward dynamics would divide by "
                     "zero; give every moving body a positive mass and inertia")
