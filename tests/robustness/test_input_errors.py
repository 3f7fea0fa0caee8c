"""Every input error is one line, exit 2, at the front (issue 13, item 6)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import BASIN, QUICK, run_cli, snapshot

from runtime import sim
from runtime.config import ScenarioError, load_scenario

UNREADABLE = {
    "utf16": (QUICK.encode("utf-16"), "UTF-16 text"),
    "binary": (bytes(range(256)) * 4, "binary data"),
    "latin1": ('title = "café"\n'.encode("latin-1"), "not UTF-8 text"),
}


@pytest.mark.parametrize("case", list(UNREADABLE))
@pytest.mark.parametrize("module", ["runtime.sim", "runtime.sweep"])
def test_undecodable_scenario_files_are_one_line_exit_2(tmp_path, case, module):
    data, why = UNREADABLE[case]
    scen = tmp_path / "bad.toml"
    scen.write_bytes(data)
    before = snapshot(tmp_path)
    proc = run_cli(module, [str(scen), "--out", str(tmp_path / "o")], tmp_path, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [proc.stderr.strip()]
    assert "bad.toml: " in proc.stderr and why in proc.stderr
    assert snapshot(tmp_path) == before


def test_a_utf8_byte_order_mark_is_accepted(tmp_path):
    scen = tmp_path / "bom.toml"
    scen.write_bytes(b"\xef\xbb\xbf" + QUICK.encode())
    assert load_scenario(scen)["kind"] == "path_following"


def test_a_folder_as_scenario_says_so(tmp_path):
    proc = run_cli("runtime.sim", [str(tmp_path)], tmp_path, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (f"error: {tmp_path}: is a folder, not a scenario file "
                                   "(give a .toml file; `python -m runtime.sim --list` "
                                   "lists them)")


def test_list_skips_stray_files_with_a_notice(tmp_path, monkeypatch, capsys):
    root = tmp_path / "scenarios"
    (root / "p").mkdir(parents=True)
    (root / "p" / "good.toml").write_text(QUICK)
    (root / "p" / "utf16.toml").write_bytes(QUICK.encode("utf-16"))
    (root / "p" / "notes.toml").write_text("just = 'a table'\n")
    (root / "p" / "README.md").write_text("not a scenario")
    monkeypatch.setattr(sim, "SCENARIOS", root)
    assert sim.main(["--list"]) == 0
    out, err = capsys.readouterr()
    assert out.splitlines() == ["p/good  robustness test"]
    notes = err.splitlines()
    assert len(notes) == 2 and all(n.startswith("note: skipped ") for n in notes)
    assert any("utf16.toml" in n and "UTF-16" in n for n in notes)
    assert any("notes.toml" in n and "no 'kind'" in n for n in notes)


def test_the_real_list_still_lists_every_scenario(capsys):
    assert sim.main(["--list"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    names = {ln.split()[0] for ln in out.splitlines()}
    assert {"paper000/fig5", "paper001/fig6", "paper000/sweep_basin"} <= names


def test_sweep_vary_errors_name_the_axis_and_value():
    sc = load_scenario(BASIN)
    from runtime.sweep.spec import SweepSpec

    with pytest.raises(ScenarioError, match=r"^--vary controller.k1=-1: controller.k1 = -1.0: "
                                            "must be positive$"):
        SweepSpec(sc, [("x0", [0.0]), ("controller.k1", [1.0, -1.0])])
    with pytest.raises(ScenarioError, match=r"^--chunk 0: must be at least 1"):
        SweepSpec(sc, [("x0", [0.0])], chunk=0)


@pytest.mark.parametrize("model, missing", [
    ("tractor_trailer", "declares no observables; path following needs heading, axle, "
                        "lookahead, forward_speed"),
    ("ddmm", "declares no observable 'lookahead'"),
])
def test_path_following_on_a_model_without_its_observables_names_what_is_missing(model,
                                                                                  missing):
    """The runtime reads a robot only through its declared observables: a model that does
    not declare what path following needs is a one-line error naming it, not a KeyError."""
    from runtime.experiments import path_following as pf

    sc = load_scenario(Path(__file__).resolve().parents[2] / "scenarios" / "paper000" /
                       "fig5.toml")
    sc["plant"]["model"] = model
    with pytest.raises(ScenarioError, match=re.escape(f"plant.model = {model!r}: {missing}")):
        pf.build(sc)
