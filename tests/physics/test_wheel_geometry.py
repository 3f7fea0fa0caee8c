"""A wheel's contact geometry and rolling rows (derive/mechanics/wheels.py) against the
definition, computed here without the engine: the contact point is the rim's lowest point
P = c + r d, d = (a_z a - |a|^2 e_z) / |a_z a - |a|^2 e_z| (the unit downward direction in
the wheel plane), and rolling without slipping is v_P = c' + Omega x (P - c) = 0 with
skew(Omega) = R' R^T. Spin axes of any length are allowed, so the tests use axes that are
not unit vectors (the disc of tests/fixtures/constrained_models/lifted_disc.py, |a| = 3,
and a rolling disc whose axis is scaled by a function of the state)."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.mechanics import wheels
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "constrained_models"


def _disc_scaled(factor):
    """The registry's rolling disc with its wheel's axis multiplied by ``factor``."""
    disc = load("rolling_disc")
    w = disc.wheels[0]
    return replace(disc, wheels=(replace(w, axis=tuple(factor * e for e in w.axis)),))


MODELS = {
    "unit axis": lambda: load("rolling_disc"),
    "axis x 3": lambda: load("lifted_disc", FIXTURES),
    "axis x (2 + sin^2 theta)": lambda: _disc_scaled(
        2 + sp.sin(sp.Symbol("theta", real=True)) ** 2),
}


def _numeric(model, expr):
    return sp.lambdify([list(model.q), list(model.p)], expr, "numpy")


def _lowest_point_offset(a, r):
    """r d from the definition (module docstring), numerically."""
    down = a[2] * a - (a @ a) * np.array([0.0, 0.0, 1.0])
    return r * down / np.linalg.norm(down)


def _states(model, count=8, seed=3):
    rng = np.random.default_rng(seed)
    p = np.array([prm.default for prm in model.params])
    for _ in range(count):
        q = rng.uniform(-1.2, 1.2, len(model.q))
        yield q, p


@pytest.mark.parametrize("which", list(MODELS))
def test_contact_height_is_the_lowest_rim_point_height(which):
    model = MODELS[which]()
    w = model.wheels[0]
    height = _numeric(model, wheels.contact_height(model, w))
    centre = _numeric(model, sp.Matrix(w.centre))
    axis = _numeric(model, sp.Matrix(w.axis))
    r = _numeric(model, w.radius)
    for q, p in _states(model):
        a = np.asarray(axis(q, p), dtype=float).ravel()
        c = np.asarray(centre(q, p), dtype=float).ravel()
        expected = c[2] + _lowest_point_offset(a, float(r(q, p)))[2]
        assert float(height(q, p)) == pytest.approx(expected, abs=1e-12)


def test_a_disc_whose_centre_is_written_from_its_contact_point_touches_the_ground():
    """c_z = r cos theta with |a| != 1: the contact height vanishes identically, so the
    model has no configuration constraint (and derives without a dependent coordinate)."""
    from derive.derivation import derive

    for factor in (3, 2 + sp.sin(sp.Symbol("theta", real=True)) ** 2):
        model = _disc_scaled(factor)
        h = wheels.contact_height(model, model.wheels[0])
        assert all(abs(float(h.xreplace({**dict(zip(model.q, q, strict=True)),
                                          **dict(zip(model.p, p, strict=True))}))) < 1e-12
                   for q, p in _states(model, 4))
    dv, ref = derive(_disc_scaled(3)), derive(load("rolling_disc"))
    assert dv.constraints.f.rows == 0
    for q, p in _states(ref.model, 4):
        args = (q, p)
        np.testing.assert_allclose(_numeric(dv.model, dv.M_red)(*args),
                                   _numeric(ref.model, ref.M_red)(*args), atol=1e-12)


def _contact_jacobian(model, w):
    """(q, p) -> (J_P (3, n), a): the contact point's material velocity v_P = J_P q' (the
    definition; skew(Omega) = R' R^T from R's derivatives) and the spin axis."""
    body = next(b for b in model.bodies if b.name == w.body)
    R = body.rotation
    Jc = _numeric(model, sp.Matrix(w.centre).jacobian(model.q))
    dR = [_numeric(model, R.diff(s)) for s in model.q]
    Rn, axis, r = _numeric(model, R), _numeric(model, sp.Matrix(w.axis)), _numeric(model, w.radius)

    def at(q, p):
        Rt = np.asarray(Rn(q, p), dtype=float).T
        a = np.asarray(axis(q, p), dtype=float).ravel()
        rd = _lowest_point_offset(a, float(r(q, p)))
        cols = []
        for d in dR:
            W = np.asarray(d(q, p), dtype=float) @ Rt
            cols.append(-np.cross(rd, [W[2, 1], W[0, 2], W[1, 0]]))  # Omega x rd
        return np.asarray(Jc(q, p), dtype=float) + np.array(cols).T, a

    return at


def _parallel(u, v):
    """The sine of the angle between two row vectors (0: parallel)."""
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    return np.linalg.svd(np.vstack([u, v]), compute_uv=False)[1]


@pytest.mark.parametrize("which", list(MODELS))
def test_each_rolling_row_is_the_contact_velocity_along_its_direction(which):
    """Row 1 is parallel to (a_y, -a_x, 0) . J_P (along the wheel), row 2 to
    (a_x, a_y, 0) . J_P (across it), at random states and at headings along the axes
    (where a_x or a_y is 0), and the two rows have rank 2 everywhere."""
    model = MODELS[which]()
    w = model.wheels[0]
    rows = _numeric(model, wheels.wheel_rows(model, w))
    contact = _contact_jacobian(model, w)
    psi = [v.name for v in model.coordinates].index("psi")
    special = []
    for q, p in _states(model, 4, seed=11):
        for heading in (0.0, np.pi / 2, np.pi, -np.pi / 2):
            q = q.copy()
            q[psi] = heading
            special.append((q, p))
    for q, p in [*_states(model), *special]:
        Arows = np.asarray(rows(q, p), dtype=float)
        JP, a = contact(q, p)
        along, across = np.array([a[1], -a[0], 0.0]), np.array([a[0], a[1], 0.0])
        assert np.linalg.matrix_rank(Arows, tol=1e-10 * np.abs(Arows).max()) == 2
        for row, e in ((Arows[0], along), (Arows[1], across)):
            assert _parallel(row, e @ JP) <= 1e-10


@pytest.mark.parametrize("which", list(MODELS))
def test_speeds_the_rolling_rows_allow_leave_the_contact_point_at_rest(which):
    """Every q' in the null space of the wheel's two rows gives v_P with no horizontal
    component (v_P from c, R and the definition of P; its vertical component is the
    contact height's rate, which the configuration constraint takes care of)."""
    model = MODELS[which]()
    w = model.wheels[0]
    body = next(b for b in model.bodies if b.name == w.body)
    rows = _numeric(model, wheels.wheel_rows(model, w))
    c = sp.Matrix(w.centre)
    R = body.rotation
    Jc = _numeric(model, c.jacobian(model.q))
    dR = [_numeric(model, R.diff(s)) for s in model.q]
    Rn, axis = _numeric(model, R), _numeric(model, sp.Matrix(w.axis))
    r = _numeric(model, w.radius)
    rng = np.random.default_rng(5)
    for q, p in _states(model):
        Arows = np.asarray(rows(q, p), dtype=float)
        assert np.linalg.matrix_rank(Arows) == 2
        basis = np.linalg.svd(Arows)[2][2:].T  # ker of the two rows
        qd = basis @ rng.uniform(-1, 1, basis.shape[1])
        Rdot = sum(np.asarray(d(q, p), dtype=float) * v for d, v in zip(dR, qd, strict=True))
        W = Rdot @ np.asarray(Rn(q, p), dtype=float).T
        omega = np.array([W[2, 1], W[0, 2], W[1, 0]])
        a = np.asarray(axis(q, p), dtype=float).ravel()
        vP = np.asarray(Jc(q, p), dtype=float) @ qd + np.cross(
            omega, _lowest_point_offset(a, float(r(q, p))))
        assert np.abs(vP[:2]).max() <= 1e-12 * max(1.0, np.abs(qd).max())
