"""The checks section's independent comparisons (issue 31, item 3; derive/emit/comparisons.py):
computed with the generated kernels against KanesMethod and Pinocchio, stored once per
kernels, printed as the tolerance met (the same text on every machine); a kernel that is
wrong by a part in a million is reported as differing.
"""

from __future__ import annotations

import sys
import types
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.derivation import stored
from derive.emit import comparisons, evidence

GENERATED = Path(__file__).resolve().parents[2] / "generated"


def kernels(name: str) -> tuple[types.ModuleType, str]:
    text = (GENERATED / name / "kernels.py").read_text().split("\n", 6)[6]
    return evidence.kernels_from_text(text, name), text


def checks_paragraph(name: str) -> str:
    tex = (GENERATED / name / "equations.tex").read_text()
    return tex.split(r"\textbf{Independent comparisons}")[1].split("\n\n")[0]


def off_by(k: types.ModuleType, kernel: str, factor: float) -> types.SimpleNamespace:
    """The kernels with one of them scaled by ``factor`` (a wrong kernel)."""
    wrong = types.SimpleNamespace(**{n: getattr(k, n) for n in dir(k) if not n.startswith("__")})
    good = getattr(k, kernel)
    setattr(wrong, kernel, lambda *a: np.asarray(good(*a)) * factor)
    return wrong


def test_pinocchio_of_the_tree_is_pinocchio_of_the_urdf_file():
    """The tree handed to Pinocchio's model API gives the mass matrix and gravity Pinocchio
    computes from the URDF text with its own parser (tests/urdf/urdf_robots.py), to the
    file's round-off (an rpy of 1.570796325 read as a right angle: 2e-11 relative)."""
    pin = pytest.importorskip("pinocchio")
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "urdf"))
    from urdf_robots import reference

    dv = stored("ur5")
    values = {prm.symbol: sp.Float(prm.default) for prm in dv.model.params}
    ours, index = comparisons.pinocchio_model(dv.model, values)
    theirs, mapping = reference("ur5")
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(-np.pi, np.pi, len(dv.model.q))
        qa, _ = comparisons._map(ours, index, False, q)
        qb = mapping.q(q)
        Ma, Mb = pin.crba(ours, ours.createData(), qa), pin.crba(theirs, theirs.createData(), qb)
        tol = comparisons.PIN_TOL * np.abs(Mb).max()
        assert np.allclose(np.triu(Ma), np.triu(Mb), rtol=0, atol=tol)
        ga = pin.computeGeneralizedGravity(ours, ours.createData(), qa)
        gb = pin.computeGeneralizedGravity(theirs, theirs.createData(), qb)
        assert np.allclose(ga, gb, rtol=0, atol=comparisons.PIN_TOL * np.abs(gb).max())


@pytest.mark.parametrize("name", ["double_pendulum", "mobile_ur5"])
def test_pinocchio_agrees_with_the_kernels_and_catches_a_wrong_one(name):
    pytest.importorskip("pinocchio")
    dv = stored(name)
    k, _ = kernels(name)
    res = comparisons.pinocchio(dv, k)
    assert max(res.values()) <= comparisons.PIN_TOL, res
    bad = comparisons.pinocchio(dv, off_by(k, "reduced_gravity", 1 + 1e-6))
    assert 1e-7 < bad["G"] < 1e-5 and bad["M"] <= comparisons.PIN_TOL


def test_kanes_method_agrees_with_the_kernels_and_catches_a_wrong_one():
    dv = stored("wmr")
    k, _ = kernels("wmr")
    res = comparisons.kanes(dv, k)
    assert max(res.values()) <= comparisons.KANE_TOL, res
    bad = comparisons.kanes(dv, off_by(k, "reduced_mass_matrix", 1 + 3e-6))
    assert 2e-6 < bad["M"] < 4e-6
    text = evidence.comparisons(dv.model, {"kanes": bad, "pinocchio": {"skipped": "no tree"}})
    assert text[0]["result"].startswith("DIFFER: largest relative residual below $10^{-5}$")


def test_results_are_stored_once_per_kernels(tmp_path, monkeypatch):
    dv = stored("tractor_trailer")
    k, text = kernels("tractor_trailer")
    first = comparisons.computed(dv, k, text, store=tmp_path)
    assert len(list((tmp_path / "checks").glob("tractor_trailer-*.json"))) == 1

    def refuse(*_):
        raise AssertionError("computed again")

    monkeypatch.setattr(comparisons, "kanes", refuse)
    assert comparisons.computed(dv, k, text, store=tmp_path) == first
    again = comparisons.computed(dv, k, text + "\n", store=tmp_path)  # other kernels: anew
    assert again["kanes"] == {"skipped": "failed", "error": "AssertionError"}


@pytest.mark.parametrize("name, says", [
    ("wmr", ["KanesMethod", r"agree to $10^{-12}$ relative at 4 random states (seed 11"]),
    ("spatial_mm", ["KanesMethod", r"$V' + G'$", r"agree to $10^{-12}$ relative"]),
    ("double_pendulum", ["KanesMethod", r"agree to $10^{-12}$ relative",
                         "CRBA for $M$", r"agree to $10^{-9}$ relative at 20 random states"]),
    ("ur5", ["not run at emission", "CRBA for $M$", r"agree to $10^{-9}$ relative"]),
    ("mobile_ur5", ["planar root joint", r"agree to $10^{-9}$ relative"]),
])
def test_report_states_each_comparison_and_the_tolerance_it_met(name, says):
    text = checks_paragraph(name)
    for s in says:
        assert s in text, (s, text)
    assert "DIFFER" not in text and "not installed" not in text


def test_a_reference_that_cannot_be_assembled_is_reported_not_raised():
    """A reference that fails on a robot (a singular assembly) is a line of the report; the
    emission of kernels the engine has checked goes on."""
    def singular(dv, k):
        raise np.linalg.LinAlgError("Singular matrix")

    found = comparisons._guarded(singular, None, None)
    assert found == {"skipped": "failed", "error": "LinAlgError"}
    dv = stored("double_pendulum")
    rows = evidence.comparisons(dv.model, {"kanes": found, "pinocchio": found})
    assert [r["result"] for r in rows] == [
        "not compared: the reference could not be assembled for this robot (LinAlgError)"] * 2


def test_a_model_outside_the_repository_is_not_given_to_kanes_method_at_emission():
    model = types.SimpleNamespace(name="my_robot_elsewhere")
    assert comparisons._run_kanes(types.SimpleNamespace(model=model), None) == \
        {"skipped": "outside"}
