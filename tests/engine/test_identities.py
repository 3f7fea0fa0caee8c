"""Identities decided by evaluation when expanding them would exceed a budget
(derive/mechanics/checks.py, constraints.check_null_space), and the record of how each was
proven (derivation.proofs, manifest "proofs"; CONTRACTS.md section 1).

Exact evaluation: each symbol gets a rational value and a rational point of the unit circle
for its cosine and sine, so an expression polynomial in sines and cosines of integer
combinations of the symbols evaluates to an exact rational; a trigonometric identity is
exactly zero there, and a non-identity is not (with probability 1 over the points).
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.derivation import derive, stored
from derive.emit.kernels import kernel_specs
from derive.emit.render import manifest
from derive.errors import ModelError
from derive.mechanics import checks, constraints
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"


@pytest.fixture(scope="module")
def disc():
    return load("rolling_disc")


def test_exact_points_put_every_angle_on_the_unit_circle(disc):
    for pt in checks.exact_points(disc, 4):
        for _, (c, s) in pt.values():
            assert c.is_Rational and s.is_Rational and c**2 + s**2 == 1


def test_sines_of_integer_combinations_are_exact_and_consistent(disc):
    psi, theta = disc.q[2], disc.q[3]
    X = sp.Matrix([sp.sin(2 * psi - theta), sp.cos(psi + 3 * theta)])
    pt = checks.exact_points(disc, 1)[0]
    Y, exact = checks.evaluate(disc, X, pt)
    assert exact
    angle = {s: np.arctan2(float(sc[1]), float(sc[0])) for s, (_, sc) in pt.items()}
    np.testing.assert_allclose([float(e) for e in Y],
                               [np.sin(2 * angle[psi] - angle[theta]),
                                np.cos(angle[psi] + 3 * angle[theta])], atol=1e-14)


def test_identities_vanish_exactly_and_non_identities_do_not(disc):
    x, psi, theta = disc.q[0], disc.q[2], disc.q[3]
    r = sp.Symbol("r", real=True)
    true = sp.Matrix([sp.sin(psi) ** 2 + sp.cos(psi) ** 2 - 1,
                      sp.sin(2 * psi) - 2 * sp.sin(psi) * sp.cos(psi),
                      x * r * (sp.cos(psi + theta) - sp.cos(psi) * sp.cos(theta)
                               + sp.sin(psi) * sp.sin(theta))])
    ok, how = checks.vanishes_by_evaluation(disc, true)
    assert ok and how.startswith("exact rational evaluation at 8 random points")
    for false in (sp.sin(psi) ** 2 - sp.cos(psi) ** 2, sp.sin(2 * psi) - sp.sin(psi),
                  x * (sp.cos(psi) ** 2 - 1) + x * sp.sin(psi) ** 2 + 10**-30 * r):
        assert not checks.vanishes_by_evaluation(disc, sp.Matrix([false]))[0]


def test_square_roots_fall_back_to_high_precision(disc):
    psi = disc.q[2]
    root = sp.sqrt(2 + sp.sin(psi))
    ok, how = checks.vanishes_by_evaluation(disc, sp.Matrix([(root - 1) * (root + 1) - 1
                                                             - sp.sin(psi)]))
    assert ok and how.startswith(f"{checks.DIGITS}-digit evaluation")
    assert not checks.vanishes_by_evaluation(
        disc, sp.Matrix([root - 1 - sp.sin(psi) / 2]))[0]


@pytest.mark.parametrize("name, folder", [("rolling_disc", None), ("tractor_trailer", None),
                                          ("lifted_disc", FIXTURES / "constrained_models"),
                                          ("pendulum", FIXTURES / "spatial_models")])
def test_over_the_budget_A_S_and_rank_are_proven_by_evaluation(name, folder):
    model = load(name, folder)
    rows = constraints.all_constraints(model)
    S = constraints.null_space(model, rows.A, rows.dependent)
    symbolic, evaluated = [], []
    gram = constraints.check_null_space(model, rows.A, S, symbolic)
    kept = constraints.check_null_space(model, rows.A, S, evaluated, budget=0)
    assert [p["method"] for p in symbolic] == ["symbolic", "symbolic"]
    assert [(p["identity"], p["method"], p["points"]) for p in evaluated] == [
        ("A S = 0", "evaluation", checks.EVALUATION_POINTS), ("rank S = m", "evaluation", 1)]
    assert "budget 0" in evaluated[0]["note"]
    # the unexpanded determinant is the expanded one
    pt = {s: v for s, (v, _) in checks.exact_points(model, 1)[0].items()}
    assert isinstance(kept, sp.Determinant)
    assert float(kept.doit().xreplace(pt) - gram.xreplace(pt)) == pytest.approx(0, abs=1e-12)


def test_a_wrong_S_is_refused_by_evaluation_too(disc):
    rows = constraints.all_constraints(disc)
    S = constraints.null_space(disc, rows.A)
    psi = disc.q[2]
    bad = S.copy()
    bad[0, 2] = bad[0, 2] + sp.Rational(1, 10**12) * sp.sin(psi) ** 2  # tiny, not zero
    for budget in (None, 0):
        with pytest.raises(ModelError, match="not in the null space of A"):
            constraints.check_null_space(disc, rows.A, bad, budget=budget)
    thin = sp.Matrix.hstack(S[:, :2], S[:, 0] * sp.cos(psi))  # rank 2, three columns
    with pytest.raises(ModelError, match="rank deficient"):
        constraints.check_null_space(disc, rows.A, thin, budget=0)


def test_the_partition_gives_the_dependent_rates(disc):
    """A = [A_d A_i]: the dependent rates are x_c' and y_c' (the rolling rows fix them),
    the speeds are the angles' rates, and S's independent rows are the identity."""
    rows = constraints.all_constraints(disc)
    assert constraints.dependent_speeds(disc, rows.A) == [0, 1]
    S = constraints.null_space(disc, rows.A)
    assert S[2:, :] == sp.eye(3)
    lifted = load("lifted_disc", FIXTURES / "constrained_models")
    rows = constraints.all_constraints(lifted)
    assert constraints.dependent_speeds(lifted, rows.A, rows.dependent) == [2, 0, 1]


def test_M_prime_symmetric_and_positive_definite_are_recorded():
    dv = stored("tractor_trailer")
    pr = checks.prove_reduced_mass(dv.model, dv.M_red, budget=0)
    assert [(p["identity"], p["method"]) for p in pr] == [
        ("M' symmetric", "symbolic"), ("M' positive definite", "evaluation")]
    skew = dv.M_red.copy()
    skew[0, 1] = skew[0, 1] + sp.Rational(1, 10**9) * sp.cos(dv.model.q[2]) ** 2
    for budget in (checks.EXPANSION_BUDGET, 0):
        with pytest.raises(ModelError, match="not symmetric"):
            checks.prove_reduced_mass(dv.model, skew, budget=budget)
    with pytest.raises(ModelError, match="not positive definite at"):
        checks.prove_reduced_mass(dv.model, -dv.M_red)


def test_the_derivation_and_its_manifest_say_how_each_identity_was_proven():
    dv = derive(load("pendulum", FIXTURES / "spatial_models"))
    names = [p["identity"] for p in dv.proofs]
    assert names == ["A S = 0", "rank S = m", "M' symmetric", "M' positive definite"]
    assert all(set(p) == {"identity", "tex", "method", "points", "note"} for p in dv.proofs)
    man = manifest(dv, kernel_specs(dv), "digest")
    assert man["proofs"] == list(dv.proofs)


def test_a_bad_M_prime_never_reaches_the_kernels():
    """A negative mass default (declared bound "any") makes M' indefinite: refused by the
    definiteness check, naming the configuration."""
    model = load("pendulum", FIXTURES / "spatial_models")
    prm = model.params[1]  # m_b
    bad = replace(model, params=(model.params[0], replace(prm, default=-0.5, bound="any"),
                                 *model.params[2:]))
    with pytest.raises(ModelError, match="M': not positive definite at s = "):
        derive(bad)
