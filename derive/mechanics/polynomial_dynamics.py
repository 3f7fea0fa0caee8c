"""M, V, M' and V' of spatial bodies in polynomial arithmetic (derive/mechanics/trigpoly.py).

The same equations as derive/mechanics/lagrangian.py and reduced.py, for models in the
product trigonometric form (long rotation chains: a six-joint arm, on wheels or not):

    M = sum_b m_b J_pb^T J_pb + J_wb^T I_b J_wb           (J_p = dp/dq, J_w body frame)
    V_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) q'_j q'_k  (Christoffel symbols of M)
    M' = S^T M S,   V' = S^T (M S' eta + V(q, S eta)),   S' eta = sum_k d(S eta)/dq_k (S eta)_k

(paper 000 eq. 5, 9). Every entry is a polynomial in the sines and cosines of single angles
reduced modulo sin^2 + cos^2 = 1, so sums, products and derivatives are exact dictionary
arithmetic; only the results become expressions, in the product form canon gives
(planar.canon under trig_form("product")), V and V' grouped by speed products as
planar.quadratic_form groups them. tests/engine/test_polynomial_dynamics.py checks them
against the body-by-body route of reduced.py; tests/urdf/ against Pinocchio.
"""

from __future__ import annotations

import sympy as sp
from sympy import QQ

from derive.mechanics.trigpoly import NotTrigPolynomial, TrigPolys, angles_of
from derive.spec import Model

HALF = QQ(1, 2)


def applies(model: Model) -> bool:
    """Every body spatial and no abbreviations (the ring has no chain rule through them)."""
    return not model.abbreviations and all(b.spatial for b in model.bodies)


def dynamics(model: Model, S: sp.Matrix, angular: dict) -> tuple | None:
    """(M, V, M', V') of the module docstring, or None when an entry is not a trigonometric
    polynomial with rational coefficients (a parameter in a denominator, a square root):
    the caller then takes the expression route. ``angular`` maps a body's name to its
    body-frame angular velocity Jacobian J_w (3, n)."""
    q, qd, eta = list(model.q), list(model.qd), list(model.eta)
    n, m = S.shape
    bodies = [b for b in model.bodies if b.spatial]
    exprs = [*S, *(sp.sympify(b.mass) for b in bodies)]
    for b in bodies:
        exprs += list(b.point)
        if b.name in angular and b.inertia_tensor is not None:
            exprs += [*angular[b.name], *b.inertia_tensor]
    angles = angles_of(*exprs)
    symbols = set().union(*(sp.sympify(e).free_symbols for e in exprs))
    P = TrigPolys(angles, sorted(symbols | set(q) | set(qd) | set(eta),
                                 key=sp.default_sort_key))
    try:
        M = _mass_matrix(P, model, bodies, angular)
        Ss = [[P(S[i, a]) for a in range(m)] for i in range(n)]
    except NotTrigPolynomial:
        return None
    R = P.ring
    # dM[k][i][j] = dM_ij/dq_k, j >= i stored in [i][j]
    dM = [[[P.diff(M[i][j], qk) if j >= i else None for j in range(n)] for i in range(n)]
          for qk in q]

    def dMs(k, i, j):
        return dM[k][i][j] if j >= i else dM[k][j][i]

    def bias(u):
        """V(q, u) = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) u_j u_k for each i."""
        uu = {(j, k): P.mul(u[j], u[k]) for j in range(n) for k in range(j, n)
              if u[j] and u[k]}
        out = []
        for i in range(n):
            acc = R.zero
            for (j, k), w in uu.items():
                if j != k:
                    c = dMs(k, i, j) + dMs(j, i, k) - dMs(i, j, k)
                else:
                    c = dMs(j, i, j) - dMs(i, j, j) * HALF
                if c:
                    acc += c * w
            out.append(P.reduce(acc))
        return out

    rates = [P.sym[v] for v in qd]
    V = bias(rates)
    M_expr = sp.Matrix(n, n, lambda i, j: P.expr(M[min(i, j)][max(i, j)]))
    V_expr = sp.Matrix([P.quadratic_expr(v, qd) for v in V])
    if S == sp.eye(n):
        return M_expr, V_expr, M_expr, V_expr
    u = [P.reduce(sum((Ss[i][a] * P.sym[eta[a]] for a in range(m)), R.zero))
         for i in range(n)]
    Sd_eta = [P.along(ui, q, u) for ui in u]  # S' eta
    W = bias(u)
    full = [P.reduce(W[i] + sum((_sym(M, i, j) * Sd_eta[j] for j in range(n) if Sd_eta[j]),
                                R.zero)) for i in range(n)]
    MS = [[P.reduce(sum((_sym(M, i, j) * Ss[j][b] for j in range(n) if Ss[j][b]), R.zero))
           for b in range(m)] for i in range(n)]
    M_red = sp.Matrix(m, m, lambda a, b: P.expr(P.reduce(sum(
        (Ss[i][a] * MS[i][b] for i in range(n) if Ss[i][a]), R.zero))))
    V_red = sp.Matrix([P.quadratic_expr(P.reduce(sum(
        (Ss[i][a] * full[i] for i in range(n) if Ss[i][a]), R.zero)), eta) for a in range(m)])
    return M_expr, V_expr, M_red, V_red


def _sym(M, i, j):
    return M[i][j] if j >= i else M[j][i]


def _mass_matrix(P: TrigPolys, model: Model, bodies, angular) -> list[list]:
    """M (upper triangle, M[i][j] for j >= i) as polynomials."""
    q = list(model.q)
    n = len(q)
    R = P.ring
    M = [[R.zero] * n for _ in range(n)]
    for b in bodies:
        mass = P(b.mass)
        if mass:
            p = [P(e) for e in b.point]
            Jp = [[P.diff(pr, qk) for qk in q] for pr in p]
            for i in range(n):
                for j in range(i, n):
                    s = sum((Jp[r][i] * Jp[r][j] for r in range(3)
                             if Jp[r][i] and Jp[r][j]), R.zero)
                    if s:
                        M[i][j] += mass * s
        Jw_expr, inertia = angular.get(b.name), b.inertia_tensor
        if Jw_expr is None or inertia is None:
            continue
        Jw = [[P(Jw_expr[r, k]) for k in range(n)] for r in range(3)]
        Ib = [[P(inertia[r, c]) for c in range(3)] for r in range(3)]
        IJw = [[P.reduce(sum((Ib[r][c] * Jw[c][k] for c in range(3) if Ib[r][c] and Jw[c][k]),
                             R.zero)) for k in range(n)] for r in range(3)]
        for i in range(n):
            for j in range(i, n):
                s = sum((Jw[r][i] * IJw[r][j] for r in range(3) if Jw[r][i] and IJw[r][j]),
                        R.zero)
                if s:
                    M[i][j] += s
    return [[P.reduce(M[i][j]) if j >= i else None for j in range(n)] for i in range(n)]
