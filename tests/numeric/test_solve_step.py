"""The emitted linear solve of a kernel step (derive/emit/render.py): X = A^-1 B as straight-line
code, the closed form (adjugate over determinant) for a small A and the unrolled LDL^T
factorization for a large symmetric positive definite one (the forward dynamics' M'). The
printed Python statements are run on random matrices and compared with LAPACK's solve.
"""

from __future__ import annotations

import numpy as np
import pytest

from derive.emit.printers import math_code
from derive.emit.render import LDLT_FROM, _solve_code


def run(code: dict, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """X from the printed statements, with _a{i}_{j}, _b{i}_{j} bound as the templates bind
    them (and _det, _inv for the closed form)."""
    n, cols = code["n"], code["cols"]
    env = {f"_a{i}_{j}": float(A[i, j]) for i in range(n) for j in range(n)}
    env.update({f"_b{i}_{j}": float(B[i, j]) for i in range(n) for j in range(cols)})
    for name, expr in code["solve_temps"]:
        env[name] = eval(expr, {}, env)  # noqa: S307 - our own printed arithmetic
    if code["det"] is not None:
        env["_det"] = eval(code["det"], {}, env)  # noqa: S307
        env["_inv"] = 1 / env["_det"]
    X = np.empty((n, cols))
    for i, j, expr in code["solve_entries"]:
        X[i, j] = eval(expr, {}, env)  # noqa: S307
    return X


def spd(n: int, rng) -> np.ndarray:
    """A random symmetric positive definite matrix with a condition number of about 1e3."""
    Q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return Q @ np.diag(np.logspace(0, 3, n)) @ Q.T


@pytest.mark.parametrize("n", [2, 3, LDLT_FROM, 8])
@pytest.mark.parametrize("cols", [1, 3])
def test_spd_solve_matches_lapack(n, cols):
    rng = np.random.default_rng(n * 10 + cols)
    code = _solve_code(n, cols, math_code, spd=True)
    assert code["method"] == ("unrolled LDL^T factorization" if n >= LDLT_FROM
                              else "adjugate over determinant")
    for _ in range(5):
        A, B = spd(n, rng), rng.normal(size=(n, cols))
        np.testing.assert_allclose(run(code, A, B), np.linalg.solve(A, B), rtol=1e-9,
                                   atol=1e-12)


def test_ldlt_reads_the_lower_triangle_only():
    """A NaN above the diagonal changes nothing: M' is symmetric, half of it is enough."""
    rng = np.random.default_rng(3)
    code = _solve_code(8, 1, math_code, spd=True)
    A, B = spd(8, rng), rng.normal(size=(8, 1))
    upper = A.copy()
    upper[np.triu_indices(8, 1)] = np.nan
    np.testing.assert_array_equal(run(code, upper, B), run(code, A, B))


def test_ldlt_is_cubic_not_factorial():
    """About n^3/6 products in the factorization, n^2 in the two triangular solves and n
    divisions: the 8 x 8 solve is under two hundred products, where the adjugate's cofactors
    grow like n!."""
    code = _solve_code(8, 1, math_code, spd=True)
    products = sum(expr.count("*") for _, expr in code["solve_temps"])
    divisions = sum(expr.count("/") for _, expr in code["solve_temps"])
    assert products <= 8**3 // 6 + 2 * 8**2 + 8 and divisions == 8


def test_a_singular_matrix_gives_no_finite_answer():
    """As with the closed form (det A = 0), a singular A is not silently solved."""
    code = _solve_code(LDLT_FROM, 1, math_code, spd=True)
    A = np.ones((LDLT_FROM, LDLT_FROM))
    with pytest.raises(ZeroDivisionError):
        run(code, A, np.ones((LDLT_FROM, 1)))


def test_a_general_matrix_keeps_the_closed_form():
    """Phi and J^T are not symmetric: their solve stays the adjugate, whatever the size."""
    rng = np.random.default_rng(5)
    code = _solve_code(LDLT_FROM, 1, math_code, spd=False)
    assert code["method"] == "adjugate over determinant"
    A, B = rng.normal(size=(LDLT_FROM, LDLT_FROM)), rng.normal(size=(LDLT_FROM, 1))
    np.testing.assert_allclose(run(code, A, B), np.linalg.solve(A, B), rtol=1e-9)
