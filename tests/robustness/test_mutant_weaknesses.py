"""The four weaknesses the mutation audit of issue 22 found, each a test that fails on its mutant.

* ``record_every`` must round the budget ratio up: the only ``--max-memory`` test had a ratio
  of exactly 10, where floor and ceiling agree;
* the pose-map length check must refuse a pose map that is too short, for q and for eta;
* every model's declared observables must agree with independent formulas and with finite
  differences of its declared points (only wmr's were cross-checked: ddmm's forward_speed
  off by 1 % survived);
* the content hash must be compared in full: a changed *last* hex digit is an edit;
* (issue 30) the stepper's past-the-end test of a line must subtract the segment's start
  abscissa: every scenario's lines start at their own point (abscissa 0), so the test moves
  the line's point ahead of the segment's start.
"""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pytest
from conftest import ROOT, error_line, run_cli

from runtime import estimate
from runtime.package import integrity, kernels

# ---- record_every: the ceiling of the budget ratio

@pytest.mark.parametrize("ratio, k", [(0.5, 1), (1.0, 1), (2.5, 3), (10.0, 10), (10.01, 11)])
def test_record_every_is_the_ceiling_of_the_budget_ratio(ratio, k):
    est = estimate.Estimate(steps=1e6, memory=ratio * 1e6, seconds=1.0)
    assert estimate.record_every(est, budget=1e6) == k
    assert est.memory / k <= 1e6  # the recorded trajectory fits


def test_a_budget_ratio_that_is_not_whole_records_every_third_instant(tmp_path, quick):
    # quick: 50 control steps x 2048 B = 102,400 B; a 0.04096 MB budget is a ratio of 2.5
    proc = run_cli("runtime.sim", [str(quick), "--out", str(tmp_path / "o"),
                                   "--max-memory", "0.04096"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "recording every 3rd control instant" in proc.stderr
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["integrator"]["record_every"] == 3


# ---- the pose map's length, both ways

@pytest.mark.parametrize("part, cut, words", [
    ("q", 3, "pose.q: 3 expressions for 4 coordinates"),
    ("eta", 1, "pose.eta: 1 expressions for 2 speeds"),
])
def test_a_too_short_pose_map_is_refused(part, cut, words):
    from derive.errors import ModelError
    from derive.mechanics.checks import check_model
    from derive.models.wmr import MODEL, POSE

    short = dataclasses.replace(POSE, **{part: getattr(POSE, part)[:cut]})
    with pytest.raises(ModelError, match=words):
        check_model(dataclasses.replace(MODEL, pose=short))


# ---- every model's observables against independent formulas and its points

MODELS = [m for m in kernels.known_models()
          if m in ("wmr", "ddmm", "clmm") and "observables" in kernels.load(m).KERNELS]


def _observe(K, q, eta, p):
    out = np.asarray(K.observables(q, eta, p), dtype=float)
    ob = {}
    for b, lay in K.KERNELS["observables"]["blocks"].items():
        n = int(np.prod(lay["shape"])) if lay["shape"] else 1
        v = out[lay["offset"]:lay["offset"] + n]
        ob[b] = v if lay["shape"] else float(v[0])
    return ob


def _rates(K, q, eta, p):
    """q' = S(q) eta (the first n entries of forward dynamics; torques do not enter)."""
    return np.asarray(K.forward_dynamics(q, eta, np.zeros(len(K.INPUTS)), p))[:len(q)]


@pytest.mark.parametrize("model", MODELS)
def test_declared_observables_agree_with_finite_differences_of_the_points(model):
    K = kernels.load(model)
    rng = np.random.default_rng(22)
    p = np.array(K.DEFAULTS, dtype=float)
    h = 1e-6
    for _ in range(5):
        q = rng.uniform(-1.5, 1.5, size=len(K.COORDINATES))
        eta = rng.uniform(-2.0, 2.0, size=len(K.SPEEDS))
        qd = _rates(K, q, eta, p)
        ob = _observe(K, q, eta, p)
        plus, minus = _observe(K, q + h * qd, eta, p), _observe(K, q - h * qd, eta, p)
        rate = {k: (np.asarray(plus[k]) - np.asarray(minus[k])) / (2 * h) for k in ob}
        u = np.array([np.cos(ob["heading"]), np.sin(ob["heading"])])
        n = np.array([-u[1], u[0]])
        # the axle centre moves along the heading at the declared forward speed
        np.testing.assert_allclose(rate["axle"], ob["forward_speed"] * u, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(rate["heading"], ob["yaw_rate"], rtol=1e-6, atol=1e-7)
        for side, sign in (("wheel_left", 1.0), ("wheel_right", -1.0)):
            if side in ob:  # the wheels half a track either side of the axle centre
                np.testing.assert_allclose(ob[side], ob["axle"] + sign * ob["half_track"] * n,
                                           rtol=1e-12, atol=1e-12)
                # no side slip; the rigid platform turning at yaw_rate about the axle centre
                np.testing.assert_allclose(
                    rate[side], (ob["forward_speed"] - sign * ob["half_track"] * ob["yaw_rate"])
                    * u, rtol=1e-6, atol=1e-7)
        if "lookahead" in ob:
            np.testing.assert_allclose(ob["lookahead"],
                                       ob["axle"] + ob["lookahead_distance"] * u, rtol=1e-12)
        if "front_wheel" in ob:  # car-like: F a wheel base ahead, moving along its steering
            np.testing.assert_allclose(ob["front_wheel"], ob["axle"] + ob["wheel_base"] * u,
                                       rtol=1e-12, atol=1e-12)
            steer = ob["heading"] + ob["steering_angle"]
            vf = rate["front_wheel"]
            assert abs(vf @ np.array([-np.sin(steer), np.cos(steer)])) < 1e-6
            assert abs(vf @ np.array([np.cos(steer), np.sin(steer)])
                       - ob["wheel_radius"] * ob["front_wheel_rate"]) < 1e-6


# ---- the content hash, compared in full

def test_a_changed_last_digit_of_a_content_hash_is_an_edit(tmp_path):
    pkg = tmp_path / "generated" / "wmr"
    shutil.copytree(ROOT / "generated" / "wmr", pkg, ignore=shutil.ignore_patterns(
        "_ckernels*", "__pycache__"))
    assert integrity.problems(pkg) == []
    src = pkg / "kernels.c"
    lines = src.read_text().split("\n")
    i = next(k for k, ln in enumerate(lines) if "content:  sha256:" in ln)
    lines[i] = lines[i][:-1] + ("0" if lines[i][-1] != "0" else "1")  # the 64th hex digit
    src.write_text("\n".join(lines))
    assert integrity.problems(pkg) == [
        "generated/wmr/kernels.c: edited by hand (content does not match the hash in its "
        "header)"]
    proc = run_cli("runtime.package.cbuild", ["--root", str(tmp_path / "generated")], tmp_path)
    assert proc.returncode == 1
    assert "C build refused: generated/wmr/kernels.c: edited by hand" in error_line(proc)


# ---- the C stepper's end of a line: its start abscissa subtracted (issue 30, Deliver 8)

def _line_ahead_of_its_start(setup, ahead: float):
    """``setup`` with the first segment's line given by a point ``ahead`` m past the
    segment's start (the same line, the same segment): its start abscissa is -ahead, where
    every scenario's lines have 0 (Line.through their start), so a sign slip in the
    stepper's past-the-end test cannot hide."""
    from runtime.paths import Line, Path

    seg = setup.path.segments[0]
    line = seg.primitive
    moved = Line(seg.start[0] + ahead * line.dx, seg.start[1] + ahead * line.dy, line.dx,
                 line.dy)
    assert moved.abscissa(*seg.start) == pytest.approx(-ahead)
    path = Path((dataclasses.replace(seg, primitive=moved), *setup.path.segments[1:]))
    setup.member = dataclasses.replace(setup.member, path=path)
    setup.path = path
    return setup


@pytest.mark.parametrize("backend", ["c", "numpy"])
def test_a_line_segment_ends_at_its_end_on_the_stepper(backend, cbuilt):
    """fig5's controller on line (0.6 m) - arc - line: the single run through the stepper
    leaves the first line at the instant the Python controller does, stepped instant by
    instant (tests/stepper_reference.py); with the start abscissa added instead of
    subtracted (kernels.c pf_past_end) the stepper runs 0.6 m past the line's end."""
    from stepper_reference import decision_setups, python_instants

    from runtime.path_following.run import simulate_setup

    if backend == "c":
        cbuilt("wmr")
    setup = _line_ahead_of_its_start(decision_setups(backend)[0], 0.3)
    assert setup.K.BACKEND == "c" if backend == "c" else not hasattr(setup.K, "BACKEND")
    k_ref, kind, _x, _mem = python_instants(setup, setup.integrator.n_steps)
    assert kind == "segment" and k_ref > 100
    res = simulate_setup(setup, keep_memory=True)
    segment = np.array([m.segment[0] for m in res.mem])
    assert len(segment) == setup.integrator.n_steps  # every instant recorded
    left = np.flatnonzero(segment != segment[0])  # the instants on a later segment
    assert len(left) and left[0] == k_ref, "the run stayed on its first line past its end"
