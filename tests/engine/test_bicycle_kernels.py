"""The Whipple bicycle's generated package (tests/fixtures/constrained_models/bicycle_tree.py
derived and emitted as `python -m derive --out DIR` writes it, loaded by the runtime): the
kernels solve the partition A_d q'_d = -A_i q'_i in their straight-line code, so their
S eta satisfies both wheels' rolling rows and the contact height's rate, and their forward
dynamics are the derivation's (evaluated through its named values); the manifest records
how A S = 0 was established."""

import json

import numpy as np
import pytest

from derive.emit.render import inputs_hash, render_model
from derive.linearize import derived
from runtime.package import kernels as packages

from .test_bicycle_linear import FIXTURES, MODEL


@pytest.fixture(scope="module")
def package(bicycle, tmp_path_factory):
    out = tmp_path_factory.mktemp("packages")
    files = render_model(bicycle, inputs_hash("bicycle_tree", FIXTURES),
                         origin=FIXTURES / "bicycle_tree.py",
                         command="python -m derive --models tests/fixtures/constrained_models")
    (out / "bicycle_tree").mkdir()
    for name, text in files.items():
        (out / "bicycle_tree" / name).write_text(text)
    return packages.load("bicycle_tree", folder=out), json.loads(files["manifest.json"])


def states(count, seed):
    """Random states on the constraint manifold (the pitch solved from the contact)."""
    rng = np.random.default_rng(seed)
    p = np.array([prm.default for prm in MODEL.params])
    for _ in range(count):
        yield rng.uniform(-0.5, 0.5, 8), rng.uniform(-2, 2, 3), rng.uniform(-3, 3, 3), p


def test_the_kernels_null_space_keeps_both_wheels_rolling(bicycle, package):
    k, _ = package
    reduced = derived(bicycle)
    for q, eta, _, p in states(4, 1):
        q = reduced.on_manifold(q, p).real
        qd = k.null_space(q, p) @ eta
        assert np.abs(k.constraint_matrix(q, p) @ qd).max() < 1e-12
        assert np.abs(k.holonomic_residual(q, p)).max() < 1e-12


def test_the_kernels_forward_dynamics_is_the_derivations(bicycle, package):
    k, _ = package
    reduced = derived(bicycle)
    for q, eta, tau, p in states(4, 2):
        q = reduced.on_manifold(q, p).real
        qd, etad = reduced.rates(q.astype(complex), eta.astype(complex), tau, p)
        out = k.forward_dynamics(q, eta, tau, p)
        np.testing.assert_allclose(out[:8], qd.real, rtol=0, atol=1e-12)
        np.testing.assert_allclose(out[8:], etad.real, rtol=0,
                                   atol=1e-11 * max(1.0, np.abs(etad).max()))


def test_the_manifest_says_how_a_s_0_was_established(package):
    _, manifest = package
    proofs = {p["identity"]: p for p in manifest["proofs"]}
    assert proofs["A S = 0"]["method"] == "evaluation"
    assert proofs["A S = 0"]["points"] >= 8
    assert proofs["rank S = m"]["method"] == "symbolic"
    assert manifest["holonomic"]["dependent"] == ["theta_b"]
