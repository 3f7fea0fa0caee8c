"""derive.linearize against finite differences of the generated kernels (written here
without the linearization's symbolic derivatives):

    x' = F(x),  x = [q_i; eta]  ->  A = dF/dx,

central differences of ``forward_dynamics`` (for a model with dependent coordinates the
perturbed q_i is first put back on f(q) = 0 by Newton's method on q_d, with the kernels'
``holonomic_residual`` / ``holonomic_jacobian``). Points: the rolling disc turning steadily
(eta' = 0 while x, y, psi, phi advance), the disc at states where eta' != 0 (there the
dM'/dq eta' term of d eta'/dq matters), and the disc of
tests/fixtures/constrained_models/lifted_disc.py, whose centre height z is a dependent
coordinate of its wheel's contact-height constraint.
"""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from derive.derivation import derive, stored
from derive.linearize import linearize
from derive.models import load
from runtime.package.kernels import load as load_kernels

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "constrained_models"


@pytest.fixture(scope="module")
def lifted(tmp_path_factory):
    """(derivation, kernels module with MANIFEST) of the lifted disc."""
    out = tmp_path_factory.mktemp("gen")
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(FIXTURES),
                           "--model", "lifted_disc", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    spec = importlib.util.spec_from_file_location("lifted_k", out / "lifted_disc" / "kernels.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.MANIFEST = json.loads((out / "lifted_disc" / "manifest.json").read_text())
    return derive(load("lifted_disc", FIXTURES)), mod


def on_manifold(K, q, dep, p):
    """q with its dependent coordinates solved from f(q) = 0 (Newton, the others held)."""
    q = np.array(q, dtype=float)
    for _ in range(30):
        f = np.asarray(K.holonomic_residual(q, p), dtype=float)
        if np.abs(f).max() < 1e-15:
            break
        q[dep] -= np.linalg.solve(np.asarray(K.holonomic_jacobian(q, p))[:, dep], f)
    return q


def fd_jacobian(K, q0, eta0, p, dep=(), h=1e-6):
    """dF/dx by central differences, x = [q_i; eta], F = [q_i'; eta']."""
    n = len(q0)
    ind = [i for i in range(n) if i not in dep]

    def F(xi):
        q = np.array(q0, dtype=float)
        q[ind] = xi[:len(ind)]
        if dep:
            q = on_manifold(K, q, list(dep), p)
        out = K.forward_dynamics(q, xi[len(ind):], np.zeros(len(K.INPUTS)), p)
        return np.concatenate([out[:n][ind], out[n:]])

    x0 = np.concatenate([np.asarray(q0, float)[ind], eta0])
    cols = []
    for k in range(len(x0)):
        dx = np.zeros_like(x0)
        dx[k] = h
        cols.append((F(x0 + dx) - F(x0 - dx)) / (2 * h))
    return np.array(cols).T


DISC = load_kernels("rolling_disc")
P = DISC.DEFAULTS  # m, r, g


def steady_turn(theta, omega):
    """eta of the disc turning steadily at lean theta and heading rate omega: the spin rate
    solving theta'' = 0 (secant iteration on the kernels), theta' = 0."""
    q = np.array([0.3, -0.1, 0.6, theta, 0.2])

    def lean_acc(s):
        return DISC.forward_dynamics(q, np.array([omega, 0.0, s]), np.zeros(3), P)[6]

    a, b = 1.0, 10.0
    for _ in range(60):
        fa, fb = lean_acc(a), lean_acc(b)
        if abs(fb) < 1e-14:
            break
        a, b = b, b - fb * (b - a) / (fb - fa)
    return q, np.array([omega, 0.0, b])


@pytest.mark.parametrize("theta, omega", [(0.3, 2.0), (-0.4, 3.5)])
def test_about_a_steady_turn_the_disc_linearizes_as_its_kernels_do(theta, omega):
    q0, eta0 = steady_turn(theta, omega)
    lin = linearize(stored("rolling_disc"), q0, eta0)
    assert np.abs(lin.etad).max() < 1e-10  # a steady motion, not an equilibrium
    fd = fd_jacobian(DISC, q0, eta0, P)
    np.testing.assert_allclose(lin.A, fd, rtol=0, atol=1e-6 * np.abs(fd).max())
    # the lean's own rows: what a steady-turn stability analysis reads
    kept = linearize(stored("rolling_disc"), q0, eta0, keep=("theta",))
    rows = [3, 5, 6, 7]
    np.testing.assert_allclose(kept.A, fd[np.ix_(rows, rows)], rtol=0,
                               atol=1e-6 * np.abs(fd).max())


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_where_the_disc_accelerates_the_dM_dq_term_counts(seed):
    """At a state with eta' != 0 the lean row of A has -M'^-1 (dM'/dtheta) eta': a sign
    error there shows against the kernels' finite differences."""
    rng = np.random.default_rng(seed)
    q0 = rng.uniform(-1, 1, 5)
    eta0 = rng.uniform(-3, 3, 3)
    lin = linearize(stored("rolling_disc"), q0, eta0)
    assert np.abs(lin.etad).max() > 0.1  # not a steady motion
    fd = fd_jacobian(DISC, q0, eta0, P)
    np.testing.assert_allclose(lin.A, fd, rtol=0, atol=1e-6 * np.abs(fd).max())


def test_with_a_dependent_coordinate_the_state_is_the_independent_one(lifted):
    dv, K = lifted
    assert dv.constraints.dependent == (2,)
    p = K.DEFAULTS
    rng = np.random.default_rng(4)
    for _ in range(3):
        q0 = on_manifold(K, rng.uniform(-1, 1, 6), [2], p)
        eta0 = rng.uniform(-3, 3, 3)
        lin = linearize(dv, q0, eta0)
        assert lin.states == ("x_c", "y_c", "psi", "theta", "phi",
                              "psi_dot", "theta_dot", "phi_dot")
        fd = fd_jacobian(K, q0, eta0, p, dep=(2,))
        np.testing.assert_allclose(lin.A, fd, rtol=0, atol=1e-6 * np.abs(fd).max())
        # on the manifold it is the rolling disc: the same matrices
        ref = linearize(stored("rolling_disc"), np.delete(q0, 2), eta0)
        np.testing.assert_allclose(lin.A, ref.A, rtol=0, atol=1e-10 * np.abs(ref.A).max())
        np.testing.assert_allclose(lin.B, ref.B, rtol=0, atol=1e-10 * np.abs(ref.B).max())


def test_upright_rolling_of_the_lifted_disc_has_the_textbook_critical_speed(lifted):
    """Straight upright rolling at spin s (z = r solved from the constraint): the lean is
    stable exactly above s^2 = g / (3 r), as for the rolling disc."""
    dv, K = lifted
    m, r, g = K.DEFAULTS
    q0 = np.array([0.0, 0.0, r, 0.0, 0.0, 0.0])
    for factor, stable in ((0.95, False), (1.05, True)):
        s = factor * np.sqrt(g / (3 * r))
        lin = linearize(dv, q0, [0.0, 0.0, s], keep=("theta",))
        assert lin.states == ("theta", "psi_dot", "theta_dot", "phi_dot")
        growth = np.linalg.eigvals(lin.A).real.max()
        assert (growth < 1e-9) if stable else (growth > 1e-2)


@pytest.mark.parametrize("name, folder", [("rolling_disc", None),
                                          ("lifted_disc", FIXTURES),
                                          ("pendulum", FIXTURES.parent / "spatial_models")])
def test_the_numeric_route_linearizes_as_the_symbolic_route(name, folder):
    """linearize_numeric (the reduced dynamics evaluated numerically, the dependent
    coordinates re-solved at each perturbed point, complex steps: the route of a
    derivation with named values) against linearize's exact symbolic derivatives."""
    from derive.linearize import derived, linearize_numeric

    model = load(name, folder)
    dv = derive(model)
    asm = derived(dv)
    p = np.array([prm.default for prm in model.params])
    rng = np.random.default_rng(7)
    for _ in range(2):
        q0 = asm.on_manifold(rng.uniform(-1, 1, len(model.q)), p).real
        eta0 = rng.uniform(-2, 2, len(model.speeds))
        num = linearize_numeric(model, q0, eta0, None, None, None, assembly=asm)
        sym = linearize(dv, q0, eta0)
        assert num.states == sym.states
        scale = np.abs(sym.A).max()
        np.testing.assert_allclose(num.A, sym.A, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(num.B, sym.B, rtol=0, atol=1e-12 * np.abs(sym.B).max())
        np.testing.assert_allclose(num.etad, sym.etad, rtol=0, atol=1e-12 * scale)
