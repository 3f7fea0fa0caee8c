"""Scenario arguments and values the hostile re-trial found (issue 22, items 6, 7, 9): a FIFO
or ``-`` as the scenario, the names ``--list`` prints, ``--list`` in an installed layout
without scenarios/, coordinates and speeds beyond the pose map, and a stiff blow-up that
used to hang without a word. Each through the CLI: exit status, the one line, and the files
that were there before byte-identical."""

from __future__ import annotations

import csv
import json
import os
import shutil
import time

from conftest import QUICK, ROOT, error_line, run_cli, snapshot


def sim(args, cwd, **env):
    return run_cli("runtime.sim", [*args, "--quiet"], cwd, **env)


def test_a_fifo_as_scenario_is_not_a_regular_file(tmp_path):
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    proc = sim([str(fifo), "--out", str(tmp_path / "o")], tmp_path, timeout=60)
    assert proc.returncode == 2
    assert "not a regular file (a pipe, socket or device)" in error_line(proc)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pipe.toml"]


def test_dash_as_scenario_says_stdin_is_not_supported(tmp_path):
    proc = sim(["-", "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    assert error_line(proc).startswith("error: -: reading a scenario from standard input")
    assert not any(tmp_path.iterdir())


def test_a_name_printed_by_list_is_accepted_as_the_scenario(tmp_path):
    listed = run_cli("runtime.sim", ["--list"], tmp_path)
    assert listed.returncode == 0
    names = [ln.split()[0] for ln in listed.stdout.splitlines()]
    assert "paper000/fig4" in names
    out = tmp_path / "fig4"
    proc = sim(["paper000/fig4", "--out", str(out)], tmp_path)
    # fig4 stops early by design (singular decoupling matrix at 0.03 s): exit 1, written
    assert proc.returncode == 1, proc.stderr
    assert "paper000/fig4: stopped early" in proc.stdout
    assert json.loads((out / "summary.json").read_text())["completed"] is False


def _installed(tmp_path):
    """runtime/ and generated/ copied as a non-editable install puts them (no scenarios/)."""
    site = tmp_path / "site"
    for pkg in ("runtime", "generated"):
        shutil.copytree(ROOT / pkg, site / pkg,
                        ignore=shutil.ignore_patterns("__pycache__", "_ckernels*"))
    return site


def test_list_in_an_installed_layout_without_scenarios_is_one_line_exit_2(tmp_path):
    site = _installed(tmp_path)
    work = tmp_path / "work"
    work.mkdir()
    proc = run_cli("runtime.sim", ["--list"], work, PYTHONPATH=str(site))
    assert proc.returncode == 2 and proc.stdout == ""
    assert "no scenarios/ folder" in error_line(proc)


def test_an_installed_layout_lists_and_runs_the_scenarios_of_the_current_folder(tmp_path):
    site = _installed(tmp_path)
    work = tmp_path / "work"
    (work / "scenarios" / "mine").mkdir(parents=True)
    (work / "scenarios" / "mine" / "quick.toml").write_text(QUICK)
    listed = run_cli("runtime.sim", ["--list"], work, PYTHONPATH=str(site))
    assert listed.returncode == 0 and listed.stdout.split()[0] == "mine/quick"
    proc = run_cli("runtime.sim", ["mine/quick", "--quiet", "--backend", "numpy"], work,
                   PYTHONPATH=str(site))
    assert proc.returncode == 0, proc.stderr
    assert (work / "out" / "mine" / "quick" / "summary.json").is_file()


def test_any_declared_coordinate_and_speed_can_be_set_by_name(tmp_path):
    scen = tmp_path / "bent.toml"
    scen.write_text(QUICK.replace("[path]", "coordinates = { theta_r = 0.7, theta_l = -0.2 }\n"
                                  "speeds = { theta_r_dot = 3.0 }\n[path]"))
    proc = sim([str(scen), "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 0, proc.stderr
    with open(tmp_path / "o" / "trajectory.csv") as fh:
        first = next(csv.DictReader(fh))
    assert float(first["theta_r"]) == 0.7 and float(first["theta_l"]) == -0.2
    assert float(first["theta_r_dot"]) == 3.0 and float(first["theta_l_dot"]) == 0.0
    assert float(first["x0"]) == 0.0 and float(first["y0"]) == -1.1  # the pose map's


def test_an_unknown_coordinate_name_lists_the_models_names(tmp_path):
    scen = tmp_path / "bad.toml"
    scen.write_text(QUICK.replace("[path]", "coordinates = { beta = 0.3 }\n[path]"))
    before = snapshot(tmp_path)
    proc = sim([str(scen), "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    assert error_line(proc) == ("error: initial.coordinates.beta: not a coordinate of this "
                                "model (its coordinates: x0, y0, theta_r, theta_l)")
    assert snapshot(tmp_path) == before


def test_a_stiff_blow_up_stops_with_a_one_line_event(tmp_path):
    """paper001/fig6 with kp = 1e11 (under the 1e12 cap): DOP853's step collapses. It used to
    run with no progress line for minutes; now the run stops at the first control period."""
    scen = tmp_path / "fig6_stiff.toml"
    text = (ROOT / "scenarios" / "paper001" / "fig6.toml").read_text()
    scen.write_text("\n".join("kp = 1e11" if ln.startswith("kp =") else ln
                              for ln in text.splitlines()) + "\n")
    t0 = time.perf_counter()
    proc = sim([str(scen), "--out", str(tmp_path / "o"), "--backend", "numpy"], tmp_path,
               timeout=600)
    took = time.perf_counter() - t0
    assert proc.returncode == 1, proc.stderr
    events = [ln for ln in proc.stderr.splitlines() if ln.startswith("event: ")]
    assert len(events) == 1 and "stiff or blowing up" in events[0]
    assert "Radau" in events[0] and "Traceback" not in proc.stderr
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["completed"] is False and summary["events"][-1]["type"] == "stiff"
    assert took < 300, took  # ~7 s of CPU; the unguarded run did not end in 60 s


def test_the_figures_trace_every_declared_point_beyond_the_platform():
    """A trailer's or an arm's points are drawn, not only the platform's (issue 22, item 6)."""
    from runtime.package import kernels
    from runtime.path_following.figures import drawn_points

    assert drawn_points(kernels.load("wmr")) == []  # axle, look-ahead, wheels: the platform
    assert drawn_points(kernels.load("ddmm")) == ["platform_com", "shoulder", "elbow", "tip"]
    assert drawn_points(kernels.load("clmm")) == ["platform_com", "shoulder", "elbow", "tip",
                                                  "front_wheel"]


def test_a_run_draws_the_declared_points_in_its_path_figure(tmp_path, monkeypatch):
    """path.png of a run on a model with one more declared point carries its trace."""
    import matplotlib.axes

    from runtime import sim
    from runtime.path_following import figures

    monkeypatch.setattr(figures, "drawn_points", lambda K: ["wheel_left"])
    labels = []
    real = matplotlib.axes.Axes.plot

    def plot(self, *args, **kw):
        labels.append(kw.get("label"))
        return real(self, *args, **kw)

    monkeypatch.setattr(matplotlib.axes.Axes, "plot", plot)
    scen = tmp_path / "fig.toml"
    scen.write_text(QUICK.replace("figures = false", "figures = true"))
    assert sim.main([str(scen), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    assert "wheel_left" in labels and (tmp_path / "o" / "path.png").is_file()
