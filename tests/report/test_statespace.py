"""The printed equations of motion are the kernels' (issue 31, item 1): the state-space form
and the feedback law the report prints (derive/emit/statespace.py, the one description the
template prints) are evaluated, symbol by symbol, with the generated kernels that compute each
symbol (M' reduced_mass_matrix, V' reduced_bias, G' reduced_gravity, S null_space, E
input_matrix) and compared with ``forward_dynamics`` and ``linearizing_torque`` at random states.
"""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from derive.derivation import stored
from derive.emit import statespace

GENERATED = Path(__file__).resolve().parents[2] / "generated"
MODELS = sorted(p.parent.name for p in GENERATED.glob("*/equations.tex"))


def kernels(model: str):
    spec = importlib.util.spec_from_file_location(f"_k_{model}", GENERATED / model / "kernels.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("model", MODELS)
def test_printed_state_space_and_feedback_are_the_kernels(model):
    dv = stored(model)
    form = statespace.dynamics(dv)
    assert ("G'" in form.bias_sum) == (dv.G is not None)  # gravity printed where it acts
    k = kernels(model)
    man = json.loads((GENERATED / model / "manifest.json").read_text())
    p = np.array([prm["default"] for prm in man["params"]], dtype=float)
    n, m, r = len(man["coordinates"]), len(man["speeds"]), len(man["inputs"])
    rng = np.random.default_rng(31)
    for _ in range(3):
        q, eta = rng.uniform(-1, 1, n), rng.uniform(-1, 1, m)
        tau, u = rng.uniform(-1, 1, r), rng.uniform(-1, 1, m)
        printed = statespace.evaluate(form, k, q, eta, tau, u, p)
        np.testing.assert_allclose(printed["xdot"], k.forward_dynamics(q, eta, tau, p),
                                   rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(printed["tau"], k.linearizing_torque(q, eta, u, p),
                                   rtol=1e-9, atol=1e-9)
        # the printed law does what it says: eta' = u
        np.testing.assert_allclose(k.forward_dynamics(q, eta, printed["tau"], p)[n:], u,
                                   rtol=1e-8, atol=1e-8)
    text = (GENERATED / model / "equations.tex").read_text()
    for printed in (form.reduced, form.full, form.state_space, form.feedback):
        assert printed in text, f"{model}: equations.tex does not print {printed}"


@pytest.mark.parametrize("model", [m for m in MODELS if any(
    k.endswith("_linearizing_torque") and k != "linearizing_torque"
    for k in json.loads((GENERATED / m / "manifest.json").read_text())["kernels"])])
def test_output_linearizing_torques_compensate_gravity(model):
    """<family>_linearizing_torque = M' Phi^-1 (v - drift) + V' (+ G'): with it the outputs'
    highest derivatives are v, so eta' = Phi^-1 (v - drift) through forward_dynamics."""
    k = kernels(model)
    man = json.loads((GENERATED / model / "manifest.json").read_text())
    p = np.array([prm["default"] for prm in man["params"]], dtype=float)
    n, m = len(man["coordinates"]), len(man["speeds"])
    rng = np.random.default_rng(7)
    for fam, info in man["families"].items():
        if f"{fam}_linearizing_torque" not in man["kernels"]:
            continue
        c = [rng.uniform(0.2, 0.5, len(info["constants"]))] if info["constants"] else []
        q, eta = rng.uniform(-1, 1, n), rng.uniform(-1, 1, m)
        v = rng.uniform(-1, 1, len(info["outputs"]))
        tau = getattr(k, f"{fam}_linearizing_torque")(q, eta, v, *c, p)
        Phi = getattr(k, f"{fam}_decoupling")(q, eta, *c, p)
        drift = getattr(k, f"{fam}_drift")(q, eta, *c, p)
        etad = k.forward_dynamics(q, eta, tau, p)[n:]
        np.testing.assert_allclose(Phi @ etad + drift, v, rtol=1e-8, atol=1e-8)
