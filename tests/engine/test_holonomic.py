"""Configuration constraints f(q) = 0 (issue 18, item 4) on the pendulum of
tests/fixtures/spatial_models/pendulum.py (bob offset x tied to the swing angle by
x = l sin theta): velocity rows from df/dq, S covering them, the runtime's projection keeping
f = 0 along an RK4 run with T + U conserved, and the linearization's small-swing frequency
against the textbook sqrt(g (m_c + m_b) / (l m_c))."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.derivation import derive
from derive.linearize import linearize
from derive.models import load
from runtime.holonomic import Projection

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "spatial_models"


@pytest.fixture(scope="module")
def dv():
    return derive(load("pendulum", FIXTURES))


@pytest.fixture(scope="module")
def K(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen")
    proc = subprocess.run([sys.executable, "-m", "derive", "--models", str(FIXTURES),
                           "--model", "pendulum", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    spec = importlib.util.spec_from_file_location("pend_k", out / "pendulum" / "kernels.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    import json

    mod.MANIFEST = json.loads((out / "pendulum" / "manifest.json").read_text())
    return mod


def test_the_constraint_is_a_row_of_A_and_S_spans_the_rest(dv):
    s, theta, x = dv.model.q
    length = sp.Symbol("l", real=True)
    assert dv.A == sp.Matrix([[0, -length * sp.cos(theta), 1]])
    assert (dv.A * dv.S).applyfunc(sp.simplify) == sp.zeros(1, 2)
    # the speeds are the independent coordinates' rates: s' and theta'
    assert dv.S[:2, :] == sp.eye(2)
    assert dv.constraints.dependent == (2,)


def test_projection_keeps_f_zero_and_energy_along_rk4(K):
    p = K.DEFAULTS
    proj = Projection(K, K.MANIFEST)
    assert proj.active
    q = proj.restore(np.array([0.0, 0.9, 0.0]), p)  # x solved from theta
    assert abs(q[2] - p[2] * np.sin(0.9)) < 1e-13
    x = np.concatenate([q, [0.3, 0.0]])

    def energy(x):
        return K.kinetic_energy(x[:3], x[3:], p) + K.potential_energy(x[:3], p)

    def f(x):
        return K.forward_dynamics(x[:3], x[3:], np.zeros(2), p)

    E0, drift, worst = energy(x), 0.0, 0.0
    dt = 2e-3
    for _ in range(2500):
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[:3] = proj.restore(x[:3], p)
        worst = max(worst, proj.residual(x[:3], p))
        drift = max(drift, abs(energy(x) - E0))
    assert worst <= 1e-9 and proj.summary()["max_residual"] <= 1e-9
    assert proj.summary()["max_residual_before_projection"] > 0  # there was drift to remove
    assert drift <= 1e-9 * abs(E0)


def test_small_swings_have_the_textbook_frequency(dv):
    mc, mb, length, g = (prm.default for prm in dv.model.params)
    lin = linearize(dv, [0.0, 0.0, 0.0], [0.0, 0.0])
    assert lin.states == ("s", "theta", "s_dot", "theta_dot")
    assert np.abs(lin.etad).max() == 0  # hanging still is an equilibrium
    eig = np.linalg.eigvals(lin.A)
    omega = np.sqrt(g * (mc + mb) / (length * mc))
    assert np.max(np.abs(eig.imag)) == pytest.approx(omega, rel=1e-12)
    assert np.abs(eig.real).max() < 1e-12
    # the force on the cart accelerates cart and swing: B's speed rows are M'^-1 S^T E
    assert lin.B.shape == (4, 2) and np.abs(lin.B[:2]).max() == 0


def test_linearize_refuses_to_drop_a_coordinate_the_dynamics_need(dv):
    with pytest.raises(ValueError, match=r"depend on \['theta'\]"):
        linearize(dv, [0.0, 0.3, 0.8 * np.sin(0.3)], [0.0, 0.0], keep=("s",))
