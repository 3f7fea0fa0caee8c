"""Imported robots in the engineer's form (issue 31, item 2; derive/emit/robot.py): a joint
table and an inertia table instead of per-body R and J_omega, q_i with the joint names,
entries in the sums of parallel joint angles (c_23, s_234) and M', G', V' at eta = 1 as numbers
at two named configurations, which are the kernels' values there.
"""

from __future__ import annotations

import json
import random
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.derivation import stored
from derive.emit import evidence, robot

GENERATED = Path(__file__).resolve().parents[2] / "generated"
ROBOTS = ("ur5", "mobile_ur5", "double_pendulum")


def tex(model: str) -> str:
    return (GENERATED / model / "equations.tex").read_text()


def matrices(block: str, name: str) -> list[np.ndarray]:
    """Every printed '<name> = \\begin{bmatrix} ... \\end{bmatrix}' as numbers."""
    out = []
    for m in re.finditer(re.escape(name) + r" = \\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", block,
                         re.S):
        rows = [r.split("&") for r in m.group(1).split(r"\\")]
        out.append(np.array([[float(c.strip().replace(r" \cdot 10^{", "e").rstrip("}"))
                              for c in r] for r in rows]))
    return out


@pytest.mark.parametrize("model", ROBOTS)
def test_no_rotation_matrix_or_angular_jacobian_per_body(model):
    text = tex(model)
    assert r"J_{\omega}" not in text and "R = " not in text
    assert "shoulder_lift" not in re.sub(r"\\texttt\{[^}]*\}", "", text.replace(r"\_", "_"))


@pytest.mark.parametrize("model", ROBOTS)
def test_the_joint_table_names_every_coordinate(model):
    man = json.loads((GENERATED / model / "manifest.json").read_text())
    text = tex(model)
    rows = re.findall(r"^\$q_\{(\d+)\}\$ & \\texttt\{([^}]*)\}", text, re.M)
    named = [c for c in man["coordinates"] if c["meaning"].startswith("joint")]
    assert [int(i) for i, _ in rows] == list(range(1, len(named) + 1))
    for (_, joint), c in zip(rows, named, strict=True):  # the coordinate table's joint
        assert joint in c["meaning"].replace("$", "")


@pytest.mark.parametrize("model", ROBOTS)
def test_values_at_two_configurations_are_the_kernels(model):
    """M', G', V'(eta = 1) printed at the named configurations equal the generated kernels
    there to the six digits printed."""
    dv = stored(model)
    k = evidence.kernels_from_file(GENERATED / model / "kernels.py")
    text = tex(model)
    configs = robot.configurations(dv.model)
    assert len(configs) == 2
    Ms, Gs, Vs = matrices(text, "M'"), matrices(text, "G'"), matrices(text, r"V'|_{\eta = 1}")
    assert len(Ms) == len(Gs) == len(Vs) == 2
    p = evidence.defaults(dv.model)
    for (name, q), M, G, V in zip(configs, Ms, Gs, Vs, strict=True):
        assert f"Configuration \\texttt{{{name.replace('_', chr(92) + '_')}}}" in text
        q = np.asarray(q)
        for printed, exact in ((M, k.reduced_mass_matrix(q, p)), (G[:, 0], k.reduced_gravity(q, p)),
                               (V[:, 0], k.reduced_bias(q, np.ones(len(dv.model.speeds)), p))):
            scale = np.abs(exact).max()
            np.testing.assert_allclose(printed, exact, rtol=1e-5, atol=1e-9 * scale)


@pytest.mark.parametrize("model", ["ur5", "mobile_ur5"])
def test_angle_sums_are_exact_and_used(model):
    """The rewriting in the cumulative angles of parallel joints changes no value, and the
    arm's gravity forces read in c_23, s_234 (UR5: shoulder lift, elbow, wrist 1)."""
    dv = stored(model)
    mdl = robot.renamed(dv.model)
    sums = robot.AngleSums(mdl)
    assert 3 in [len(c) for c in sums.chains]
    rng = random.Random(5)
    for e in [*dv.G_red, dv.M_red[-3, -3], dv.M_red[-5, -5]]:
        f = sums(e)
        pt = {s: rng.uniform(-2, 2) for s in e.free_symbols | f.free_symbols}
        assert abs(float((e - f).xreplace(pt))) < 1e-12 * (1 + abs(float(e.xreplace(pt))))
    assert re.search(r"G'_\{\d\} &= .*s_\{\d{3}\}", tex(model))


def test_tiny_terms_are_dropped_below_their_entry():
    x = sp.Symbol("x", real=True)
    e = sp.Rational(1, 3) * sp.cos(x) + sp.Rational(1, 10**12) * sp.sin(x) + 2
    kept, n = robot.drop_tiny(e)
    assert n == 1 and kept == sp.Rational(1, 3) * sp.cos(x) + 2
    assert robot.drop_tiny(sp.cos(x) + sp.Rational(1, 10**8) * sp.sin(x))[1] == 0


def test_a_wide_numeric_matrix_is_printed_in_column_blocks_that_make_it_up():
    """A TIAGo-class M' (10 speeds) in two blocks of five columns, each its own display;
    the blocks side by side are the matrix. Eight columns (mobile_ur5) stay one display."""
    from derive.emit import texmath

    cells = [[f"{i}.{j}" for j in range(10)] for i in range(10)]
    parts = texmath.column_blocks("M'", cells)
    assert [p.split(" = ")[0] for p in parts] == [r"M'_{\bullet,\,1\ldots 5}",
                                                  r"M'_{\bullet,\,6\ldots 10}"]
    rows = [[r.split(" & ") for r in p.split(r"\begin{bmatrix} ")[1].split(r" \end")[0]
             .split(r" \\ ")] for p in parts]
    assert [a + b for a, b in zip(*rows, strict=True)] == cells
    eight = [r[:8] for r in cells[:8]]
    assert texmath.column_blocks("M'", eight) == ["M' = " + texmath.bmatrix(eight)]


def test_a_tree_models_body_table_lists_its_trees_bodies_with_their_masses():
    """TIAGo's dynamics come from its tree (derive/mechanics/tree/): the body table is the
    tree's eleven bodies with the file's masses, not the wheels of model.bodies with none."""
    from derive.models import load

    model = load("tiago", Path(__file__).resolve().parents[1] / "fixtures" / "tiago")
    assert model.tree_dynamics
    rows = robot.inertia_rows(robot.renamed(model), str)
    cells = [r[0].split(" & ") for r in rows]
    assert [c[0] for c in cells] == [robot._code(b.name) for b in model.tree.bodies]
    masses = [float(c[1].strip("$")) for c in cells]
    assert masses == pytest.approx([float(b.mass) for b in model.tree.bodies], rel=1e-5)
    assert min(masses) > 0
