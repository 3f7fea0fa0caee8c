"""Generated NumPy kernels against a direct SymPy (mpmath) evaluation of their own
derivation (a test of printing, CSE and the kernel steps: it holds for any derivation; the
physics of the derivation is checked in tests/physics and tests/symbolic), and free motion
by finite differences of the integrated states."""

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from derive.emit.kernels import kernel_specs
from generated import wmr

mpmath.mp.dps = 30
finite = st.floats(-3, 3, allow_nan=False)


class Reference:
    """A KernelSpec evaluated with mpmath at 30 digits: blocks through ``lambdify(modules=
    "mpmath")`` of the symbolic results, steps by mpmath linear algebra (not the template)."""

    def __init__(self, spec, mdl):
        self.spec = spec
        self.symbols = [s for a in spec.args for s in a.symbols]
        self.blocks = {name: sp.lambdify(self.symbols, blk.applyfunc(mdl.expand_abbreviations),
                                         modules="mpmath", cse=True)
                       for name, blk in spec.blocks.items()}

    def __call__(self, values: dict):
        x = [mpmath.mpf(values[s]) for s in self.symbols]
        env = {a.name: mpmath.matrix([[values[s]] for s in a.symbols]) for a in self.spec.args}
        env.update({name: mpmath.matrix(f(*x).tolist()) for name, f in self.blocks.items()})
        self.cond = 1.0  # condition number of the systems the kernel solves (1: none)

        def solve(a):
            self.cond = max(self.cond, float(mpmath.norm(a[0], 2) * mpmath.norm(
                mpmath.inverse(a[0]), 2)) if a[0].rows > 0 else 1.0)
            return mpmath.inverse(a[0]) * a[1]

        ops = {
            "solve": solve,
            "transpose": lambda a: a[0].T, "matvec": lambda a: a[0] * a[1],
            "add": lambda a: a[0] + a[1], "sub": lambda a: a[0] - a[1],
            "concat": lambda a: mpmath.matrix(list(a[0]) + list(a[1])),
        }
        for stp in self.spec.steps:
            env[stp.out] = ops[stp.op]([env[name] for name in stp.args])
        return np.array(env[self.spec.result].tolist(), dtype=float)


@pytest.fixture(scope="module")
def specs(wmr_derivation):
    return [(spec, Reference(spec, wmr_derivation.model)) for spec in kernel_specs(wmr_derivation)]


def draw_value(arg: str, name: str, data):
    if arg == "p":
        return wmr.DEFAULTS[wmr.PARAMS.index(name)] * data.draw(st.floats(0.5, 2.0))
    if name == "R":
        return data.draw(st.floats(0.5, 3.0))
    if name == "a2":
        return data.draw(st.sampled_from([-1.0, 1.0]))
    if name == "a1":
        return data.draw(st.floats(0.1, 1.0))
    if name in ("A", "B"):  # a line needs (A, B) != 0
        return data.draw(st.sampled_from([-1.0, 1.0])) * data.draw(st.floats(0.2, 3))
    return data.draw(finite)


def draw_values(specs, data):
    """One value for every symbol that any kernel takes."""
    vals = {}
    for spec, _ in specs:
        for a in spec.args:
            for s in a.symbols:
                if s not in vals:
                    vals[s] = draw_value(a.name, s.name, data)
    return vals


@settings(max_examples=10)
@given(data=st.data())
def test_every_kernel_prints_its_derivation(specs, data):
    vals = draw_values(specs, data)
    compared = 0
    for spec, reference in specs:
        args = [np.array([vals[s] for s in a.symbols]) for a in spec.args]
        try:
            want = reference(vals)
        except ZeroDivisionError:  # a singular Phi or M' at this draw: nothing to compare
            continue
        got = np.asarray(getattr(wmr, spec.name)(*args))
        want = want.reshape(got.shape)
        scale = max(1.0, float(np.max(np.abs(want))))
        # a kernel that solves a system loses cond(matrix) digits to round-off in float64
        tol = 1e-12 * reference.cond
        np.testing.assert_allclose(got, want, rtol=tol, atol=tol * scale, err_msg=spec.name)
        compared += 1
    assert compared >= len(specs) - 8  # only kernels with a solve may be singular at a draw


def random_states(n, seed=1):
    rng = np.random.default_rng(seed)
    return rng.uniform(-3, 3, (n, 4)), rng.uniform(-5, 5, (n, 2))


def test_kernels_broadcast_over_batches():
    q, eta = random_states(12)
    batched = wmr.forward_dynamics(q.reshape(3, 4, 4), eta.reshape(3, 4, 2), np.zeros(2),
                                   wmr.DEFAULTS)
    single = np.array([wmr.forward_dynamics(qi, ei, np.zeros(2), wmr.DEFAULTS)
                       for qi, ei in zip(q, eta, strict=True)])
    np.testing.assert_allclose(batched.reshape(12, 6), single, rtol=1e-15)


def test_free_motion_conserves_energy_and_constraints():
    """tau = 0: ideal rolling constraints do no work, so T is constant; A q' stays 0."""
    p = wmr.DEFAULTS
    x0 = np.array([0.1, -0.2, 0.3, -0.5, 2.0, -1.0])

    def rhs(_t, x):
        return wmr.forward_dynamics(x[:4], x[4:], np.zeros(2), p)

    sol = solve_ivp(rhs, (0, 5), x0, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=True)
    assert sol.success
    xs = sol.sol(np.linspace(0, 5, 400)).T
    T = wmr.kinetic_energy(xs[:, :4], xs[:, 4:], p)
    assert np.max(np.abs(T / T[0] - 1)) < 8e-13  # measured 4.0e-13 (DOP853 at 1e-12)
    # q' of the integrated trajectory itself (central differences of the dense output, step
    # 1e-4 s), not S eta: eq. (2)-(3) by hand; measured 8.6e-12 and 1.5e-11
    ts, hd = np.linspace(0.01, 4.99, 400), 1e-4
    qd = (sol.sol(ts + hd)[:4] - sol.sol(ts - hd)[:4]).T / (2 * hd)
    q = sol.sol(ts)[:4].T
    pn = dict(zip(wmr.PARAMS, p, strict=True))
    c = pn["r"] / (2 * pn["b"])
    phi = c * (q[:, 2] - q[:, 3])
    slip = qd[:, 0] * np.sin(phi) - qd[:, 1] * np.cos(phi)
    roll = qd[:, 0] * np.cos(phi) + qd[:, 1] * np.sin(phi) - c * pn["b"] * (qd[:, 2] + qd[:, 3])
    assert np.abs(slip).max() < 1.7e-11 and np.abs(roll).max() < 3e-11  # 2x measured
    # the robot really moved and turned (the check is not vacuous)
    assert np.ptp(xs[:, 0]) > 0.1 and np.ptp(xs[:, 2] - xs[:, 3]) > 0.1


def test_lookahead_singular_for_all_states_at_zero_lookahead():
    q, eta = random_states(100)
    p = wmr.DEFAULTS.copy()
    p[wmr.PARAMS.index("L")] = 0.0
    c = np.array([0.3, -0.2, 1.5])
    assert np.all(wmr.circle_det_decoupling(q, eta, c, p) == 0)
    assert np.all(np.abs(wmr.circle_det_decoupling(q, eta, c, wmr.DEFAULTS)) > 0)
