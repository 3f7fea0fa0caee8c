"""A batched run of N members equals N single runs (same fixed-step RK4, same step)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from runtime.batch import simulate_batch
from runtime.config import load_scenario
from runtime.controllers.path_following import PathFollowing
from runtime.experiments.path_following import build, simulate_setup, summarise
from runtime.path_following.run import Reduction
from runtime.sweep.spec import apply_values

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"


_COMPOSITE = {"type": "composite", "start": [0.0, 0.0], "heading_deg": 0.0,
              "segments": [{"kind": "line", "length": 0.3},
                           {"kind": "arc", "radius": 0.5, "angle_deg": 90.0},
                           {"kind": "line", "length": 3.0}]}


def _members() -> list:
    """Members that differ in start, controller options, plant parameters and path (circles
    both ways, a line, a composite path); one goes singular (fig4) so the others must go on
    without it; others generate temporary paths (cases 1 and 3) and hand back."""
    out = []
    for name in ("fig4", "fig5", "fig8", "fig9", "fig11"):
        sc = load_scenario(SCEN / f"{name}.toml")
        sc["integrator"]["duration"] = 1.5
        out.append(sc)
    base = load_scenario(SCEN / "fig9.toml")
    base["integrator"]["duration"] = 1.5
    out.append(apply_values(base, {"x0": 0.3, "y0": -1.6, "heading": 120.0,
                                   "controller": "baseline", "mass_scale": 2.0}))
    out.append(apply_values(base, {"x0": -0.5, "heading": 200.0, "controller": "generator"}))
    line = load_scenario(SCEN / "fig5.toml")
    line["integrator"]["duration"] = 1.5
    line["path"] = {"type": "line", "point": [0.0, 0.0], "heading_deg": 30.0}
    for ctl, y in (("generator+modified", -1.2), ("generator", 0.9), ("modified", -0.2)):
        out.append(apply_values(line, {"y0": y, "heading": 100.0, "controller": ctl}))
    comp = apply_values(line, {"x0": -0.5, "y0": 0.1, "heading": 0.0, "speed": 0.5,
                               "controller": "generator+modified"})
    comp["path"] = _COMPOSITE
    out.append(comp)
    return out


@pytest.fixture(scope="module", params=["numpy", "c"])
def batch_and_single(request, cbuilt):
    if request.param == "c":
        cbuilt("wmr")  # built if stale; skips only without a C compiler
    setups = [build(sc, request.param) for sc in _members()]
    batch = simulate_batch(setups, record=True)
    single = []
    for s in setups:
        seen = Reduction(s)
        r = simulate_setup(s, keep_memory=True, observe=seen)
        single.append((r, summarise(s, r, seen)))
    return setups, batch, single


def test_batched_trajectories_equal_single_runs_to_1e_9(batch_and_single):
    setups, batch, single = batch_and_single
    assert len(batch.members) == len(setups)
    for i, (m, (r, _)) in enumerate(zip(batch.members, single, strict=True)):
        assert m.steps == len(r.t), f"member {i}: {m.steps} steps vs {len(r.t)}"
        assert m.completed == r.completed, f"member {i}"
        np.testing.assert_allclose(m.t, r.t, atol=1e-12, rtol=0)
        np.testing.assert_allclose(m.x, r.x, atol=1e-9, rtol=0, err_msg=f"member {i} x")
        np.testing.assert_allclose(m.u, r.u, atol=1e-9, rtol=1e-12, err_msg=f"member {i} u")
        np.testing.assert_allclose(m.x_final, r.x_final, atol=1e-9, rtol=0)
        assert abs(m.t_final - r.t_final) < 1e-12


def test_stopped_member_does_not_stop_the_others(batch_and_single):
    _, batch, single = batch_and_single
    assert batch.members[0].outcome == "singular_phi"          # fig4 stops at ~0.03 s
    assert batch.members[0].event_type == single[0][0].events[0]["type"]
    assert any(m.completed for m in batch.members[1:])
    assert all(m.steps == batch.control_steps for m in batch.members[1:] if m.completed)


#: Outcome of each member of _members() over 1.5 s, written out: fig4 singular (paper Fig. 4,
#: the normal crossed at 0.029 s); fig5, fig9, fig11 still converging at 1.5 s (their full
#: runs settle at 3.2, 6.0 and 14.8 s); fig8 settled on the circle against its direction by
#: 0.27 s (paper Fig. 8); the mass-error baseline start heading 120 deg crosses the normal;
#: the generator start at 200 deg settles; the line and composite members are still
#: converging.
OUTCOMES_1_5_S = ["singular_phi", "not_converged", "wrong_direction", "not_converged",
                  "not_converged", "singular_phi", "converged", "not_converged",
                  "not_converged", "not_converged", "not_converged"]


def test_metrics_match_the_single_run_summary(batch_and_single):
    _, batch, single = batch_and_single
    assert [m.outcome for m in batch.members] == OUTCOMES_1_5_S
    for i, (m, (r, s)) in enumerate(zip(batch.members, single, strict=True)):
        met = s["metrics"]
        assert m.convergence_time == met["convergence_time"], f"member {i}"
        assert m.peak_torque == pytest.approx(met["peak_torque"], rel=1e-9, abs=1e-9)
        if r.completed:
            assert m.direction == met["direction"], f"member {i}"
        assert m.final_distance_error == pytest.approx(met["final_distance_error"], abs=1e-9,
                                                       rel=0)
        assert (m.outcome == "converged") == bool(met["converged"] and
                                                  met["direction"] != "against")


def test_members_exercise_paths_generator_and_hand_back(batch_and_single):
    """The batch covers what the vectorised controller decides: temporary paths on circles
    and lines, hand-back, segment advance on a composite path."""
    setups, batch, single = batch_and_single
    tmp = [m.temporary_paths for m in batch.members]
    assert tmp == [int(r.mem[-1].n_temporary[0]) if r.mem else 0 for r, _ in single]
    kinds = [s.path.primitive(0).family for s in setups]
    assert any(t > 0 and k == "line" for t, k in zip(tmp, kinds, strict=True))
    assert any(t > 0 and k == "circle" for t, k in zip(tmp, kinds, strict=True))
    assert any(r.mem and r.mem[-1].n_hand_back[0] > 0 for r, _ in single)
    assert len(setups[-1].path) == 3
    assert max(m.segment[0] for m in single[-1][0].mem) >= 1


def test_member_with_model_error_uses_its_own_plant_parameters(batch_and_single):
    setups, _, _ = batch_and_single
    s = setups[5]
    assert not np.allclose(s.p_plant, s.p_ctrl)          # plant heavier than the model
    assert not np.allclose(s.p_plant, setups[3].p_plant)


def test_batch_of_line_and_composite_members_alone_equals_single_runs(batch_and_single):
    """No circle among the desired paths: the line-only projection path of the batch."""
    setups, _, single = batch_and_single
    idx = [i for i, s in enumerate(setups) if s.path.primitive(0).family == "line"]
    assert len(idx) == 4 and len(setups[idx[-1]].path) == 3
    batch = simulate_batch([setups[i] for i in idx], record=True)
    for m, i in zip(batch.members, idx, strict=True):
        r = single[i][0]
        assert m.steps == len(r.t) and m.completed == r.completed, f"member {i}"
        np.testing.assert_allclose(m.x, r.x, atol=1e-9, rtol=0, err_msg=f"member {i} x")


def test_temporary_path_of_the_stopping_instant_is_not_counted():
    """Starts whose run stops (diverging torque) at the very instant a temporary path is
    generated: like the single run, the batch counts only the instants that completed."""
    base = load_scenario(SCEN / "sweep_basin.toml")
    base["integrator"]["duration"] = 0.2
    starts = [(-1.0, -1.0, 90.0), (-1.0, 1.0, 0.0), (1.0, -1.0, 180.0), (1.0, 1.0, 270.0)]
    setups = [build(apply_values(base, {"x0": x, "y0": y, "heading": h,
                                        "controller": "generator+modified"}), "numpy")
              for x, y, h in starts]
    batch = simulate_batch(setups)
    for s, m in zip(setups, batch.members, strict=True):
        r = simulate_setup(s, keep_memory=True)
        assert not r.completed and m.outcome == "diverged"
        ctrl = PathFollowing(s.K, [s.member])
        generated_then = ctrl.decide(r.t_final, r.x_final[None, :], r.mem[-1])[0].n_temporary[0]
        assert generated_then == r.mem[-1].n_temporary[0] + 1   # the case this test is about
        assert m.temporary_paths == r.mem[-1].n_temporary[0]
