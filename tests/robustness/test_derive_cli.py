"""``python -m derive`` and ``python -m runtime.package.cbuild`` as a user drives them (issues
28, 29, 30): stages printed as they run, a timeout and Ctrl-C that stop cleanly, an outside model
that never replaces another's package unless asked, ``--check`` of one model, model files
that exit or wait at import, a derivation store that is a file, a read-only package folder,
and the headers naming the model file and the command that regenerates them.

Every refusal is one ``error:`` line (no traceback), exit 2, and nothing written (the folders
are byte-identical before and after).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest
from conftest import NO_CC, ROOT, cart, derive_cli, error_line, run_cli, snapshot
from test_derive_outputs import _mount_tmpfs, _unmount

STAGES = ("importing", "checks", "dynamics", "outputs", "storing the derivation", "kernels",
          "report", "files")


def stage_lines(stderr: str, model: str) -> list[tuple[str, str]]:
    """(stage, "start" or its seconds) of ``model``'s progress lines, in order: a start line
    is ``derive: <model>: <stage>[ <what it does>] ...[ (expected about N s: why)]``, an end
    line ``derive: <model>: <stage> <seconds> s``."""
    out = []
    for line in stderr.splitlines():
        if not line.startswith(f"derive: {model}: "):
            continue
        rest = line[len(f"derive: {model}: "):]
        stage = next((s for s in STAGES if rest.startswith(s)), None)
        end = re.fullmatch(rf"{re.escape(stage or '')} (\d+\.\d) s", rest)
        if stage and end:
            out.append((stage, end.group(1)))
        elif stage and re.search(r" \.\.\.(?: \(expected about \d+ s: .+\))?$", rest):
            out.append((stage, "start"))
    return out


@pytest.fixture(scope="module")
def derived(tmp_path_factory):
    """The cart derived into an output folder: (models folder, output folder, the run)."""
    base = tmp_path_factory.mktemp("cli")
    models = base / "models"
    cart(models)
    out = base / "out"
    proc = derive_cli(["--models", str(models), "--out", str(out)], base)
    assert proc.returncode == 0, proc.stderr
    return models, out, proc


# ---- progress (issue 28 item 6)

def test_each_stage_is_printed_as_it_starts_and_with_its_time_as_it_ends(tmp_path):
    """wmr (about 15 s here) derived afresh: every stage of the derivation and the
    emission has a start line and an end line with its seconds, in the pipeline's order, and
    the stages account for the model's total time."""
    proc = run_cli("derive", ["--model", "wmr", "--force", "--out",
                              str(tmp_path / "o")], tmp_path, timeout=600,
                   NHGEN_DERIVE_CACHE=str(tmp_path / "cache"), **NO_CC)
    assert proc.returncode == 0, proc.stderr
    lines = stage_lines(proc.stderr, "wmr")
    assert [s for s, what in lines if what == "start"] == list(STAGES), proc.stderr
    for k, stage in enumerate(STAGES):  # each stage ends before the next one starts
        assert lines[2 * k] == (stage, "start") and lines[2 * k + 1][0] == stage, proc.stderr
    seconds = [float(what) for _, what in lines[1::2]]
    total = float(re.search(r"wmr: derived and emitted 6 files in ([\d.]+) s",
                            proc.stdout).group(1))
    assert 0.8 * total <= sum(seconds) <= total + 0.1 * len(seconds), proc.stderr
    assert "derive: wmr: importing derive/models/wmr.py ..." \
        in proc.stderr
    # recorded for the next run's estimates
    record = json.loads((tmp_path / "cache" / "timings.json").read_text())["wmr"]
    assert set(record["stages"]) == set(STAGES) and record["size"] == 4


def test_a_stage_expected_to_be_long_is_announced_with_its_estimate(tmp_path, derived):
    """The estimate is the stage's time in the model's last run (kept beside the stored
    derivations); a model never run gets one scaled from the nearest recorded model."""
    models, _, _ = derived
    cache = tmp_path / "cache"
    cache.mkdir()
    (cache / "timings.json").write_text(json.dumps(
        {"cart": {"size": 3, "stages": {"dynamics": 42.0, "checks": 0.5}},
         "other": {"size": 6, "stages": {"kernels": 12.0}}}))
    proc = run_cli("derive", ["--models", str(models), "--out", str(tmp_path / "o")], tmp_path,
                   NHGEN_DERIVE_CACHE=str(cache), **NO_CC)
    assert proc.returncode == 0, proc.stderr
    err = proc.stderr
    assert "derive: cart: dynamics (M, V, M', V', G') ... (expected about 42 s: its last run)" \
        in err
    assert "derive: cart: checks (declarations, A, S) ...\n" in err  # short: no estimate
    # 12 s for 6 coordinates, scaled by (3/6)^3: 1.5 s, under the threshold: not announced
    assert "expected" not in next(ln for ln in err.splitlines() if ": kernels (" in ln)
    record = json.loads((cache / "timings.json").read_text())
    assert record["cart"]["stages"]["dynamics"] < 42 and "other" in record


def _wait_for(proc: subprocess.Popen, text: str, limit: float = 120) -> str:
    """Read ``proc``'s stderr until a line containing ``text`` (returns what was read)."""
    seen = []
    t0 = time.monotonic()
    while time.monotonic() - t0 < limit:
        line = proc.stderr.readline()
        if not line:
            break
        seen.append(line)
        if text in line:
            return "".join(seen)
    raise AssertionError(f"no {text!r} in {''.join(seen)}")


def _group_gone(pgid: int) -> bool:
    for _ in range(50):
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.1)
    return False


def test_ctrl_c_stops_every_worker_at_once_and_writes_nothing(tmp_path, derived):
    """Two models derive in two worker processes; Ctrl-C (SIGINT to the whole process
    group, as a terminal sends it) while they work: exit 130, one line, no traceback from
    any worker, no process left, the output folder as it was."""
    models, out, _ = derived
    two = tmp_path / "two"
    cart(two)
    cart(two, name="cart2", m="3.0")
    dest = tmp_path / "dest"
    shutil.copytree(out, dest)
    before = snapshot(dest)
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--models", str(two), "--out",
                             str(dest), "--force", "--replace"], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True,
                            env={**os.environ, "PYTHONPATH": str(ROOT), **NO_CC,
                                 "NHGEN_DERIVE_CACHE": str(tmp_path / "cache")})
    head = _wait_for(proc, ": dynamics (")
    os.killpg(proc.pid, signal.SIGINT)
    rest, err = proc.communicate(timeout=60)
    err = head + err
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert "interrupted: stopped, nothing more written" in err
    assert _group_gone(proc.pid), "a worker outlived the interrupted run"
    assert snapshot(dest) == before
    assert not list((tmp_path / "cache").glob(".*.tmp"))  # no half-written stored derivation


@pytest.mark.parametrize("two", [False, True], ids=["in-process", "workers"])
def test_timeout_stops_the_derivation_and_writes_nothing(tmp_path, derived, two):
    models, out, _ = derived
    slow = tmp_path / "slow"
    cart(slow, name="cart")
    text = (slow / "cart.py").read_text()
    (slow / "cart.py").write_text(text.replace("MODEL = Model(", "import time\n"
                                               "time.sleep(60)\nMODEL = Model("))
    if two:
        cart(slow, name="cart2")
    dest = tmp_path / "dest"
    shutil.copytree(out, dest)
    before = snapshot(dest)
    limit = 15 if two else 3  # (worker processes start first: an interpreter and SymPy each)
    t0 = time.monotonic()
    proc = derive_cli(["--models", str(slow), "--out", str(dest), "--timeout", str(limit),
                       "--replace"], tmp_path)
    assert time.monotonic() - t0 < 50  # not the model's minute of sleep
    assert proc.returncode == 124, proc.stderr
    line = error_line(proc)
    assert f"--timeout {limit} s reached before the derivation was done; stopped, nothing written" \
        in line
    # the user sees where it stopped: importing the model file that sleeps
    assert f"derive: cart: importing {slow.resolve() / 'cart.py'} ..." in proc.stderr
    assert snapshot(dest) == before


@pytest.mark.parametrize("bad", ["-1", "0", "nan", "soon"])
def test_a_timeout_that_is_not_a_positive_number_is_refused(tmp_path, derived, bad):
    models, _, _ = derived
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "o"),
                       "--timeout", bad], tmp_path)
    assert proc.returncode == 2 and "is not a number of seconds > 0" in proc.stderr
    assert not (tmp_path / "o").exists()


# ---- names (issue 30 item 5)

def test_an_outside_model_named_like_a_repository_model_never_replaces_its_package(tmp_path):
    """The trial: wmr.py in --models DIR replaced generated/wmr with another robot, exit 0."""
    models = tmp_path / "mine"
    cart(models, name="wmr")
    before = snapshot(ROOT / "generated" / "wmr")
    proc = derive_cli(["--models", str(models)], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert f"--models {models}: wmr.py would replace {ROOT / 'generated' / 'wmr'}/, derived " \
           "from the repository's model derive/models/wmr.py" in line
    assert "--out DIR, or pass --replace" in line
    assert "derive: wmr" not in proc.stderr  # refused before anything was derived
    assert snapshot(ROOT / "generated" / "wmr") == before


def test_a_package_from_another_model_file_is_replaced_only_with_replace(tmp_path, derived):
    models, out, _ = derived
    dest = tmp_path / "dest"
    shutil.copytree(out, dest)
    other = tmp_path / "other"
    cart(other, m="7.0")
    before = snapshot(dest)
    proc = derive_cli(["--models", str(other), "--out", str(dest)], tmp_path)
    assert proc.returncode == 2
    assert f"cart.py would replace {dest / 'cart'}/, derived from {models.resolve() / 'cart.py'}" \
        in error_line(proc)
    assert snapshot(dest) == before
    proc = derive_cli(["--models", str(other), "--out", str(dest), "--replace"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    man = json.loads((dest / "cart" / "manifest.json").read_text())
    assert man["model_file"] == str((other / "cart.py").resolve())
    assert man["params"][0]["default"] == 7.0
    # the same model file again is no collision
    assert derive_cli(["--models", str(other), "--out", str(dest)], tmp_path).returncode == 0


# ---- --check of one model, exiting and waiting model files (issue 30 item 8, hangs)

def test_check_of_one_model_passes_on_an_up_to_date_tree_and_names_an_edit(tmp_path, derived):
    models, _, _ = derived
    dest = tmp_path / "dest"  # (a copy would name another --out in its headers)
    assert derive_cli(["--models", str(models), "--out", str(dest)], tmp_path).returncode == 0
    proc = derive_cli(["--models", str(models), "--out", str(dest), "--check", "--model",
                       "cart"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert f"{dest} is up to date (cart)" in proc.stdout
    kp = dest / "cart" / "kernels.py"
    kp.write_text(kp.read_text().replace("import numpy", "import numpy  # mine", 1))
    before = snapshot(dest)
    proc = derive_cli(["--models", str(models), "--out", str(dest), "--check", "--model",
                       "cart"], tmp_path)
    assert proc.returncode == 1
    assert "  cart/kernels.py: content differs" in proc.stderr
    assert "only in" not in proc.stderr
    assert snapshot(dest) == before  # --check writes nothing


def test_check_of_a_repository_model_against_generated(tmp_path):
    proc = derive_cli(["--check", "--model", "tractor_trailer"], tmp_path)
    assert proc.returncode in (0, 1), proc.stderr
    assert "only in generated" not in proc.stderr  # not the 50 lines of the other models
    if proc.returncode == 1:  # this branch's emitter is ahead of the committed generated/
        assert all(ln.startswith(("  tractor_trailer/", "derive: ", "Run `make derive`",
                                  f"{ROOT / 'generated'} differs"))
                   for ln in proc.stderr.splitlines() if ln.strip()), proc.stderr


def test_a_model_file_that_exits_at_import_is_an_error_not_success(tmp_path, derived):
    models, _, _ = derived
    folder = tmp_path / "m"
    cart(folder)
    (folder / "quitter.py").write_text("import sys\n\nsys.exit(0)\n")
    proc = derive_cli(["--models", str(folder), "--out", str(tmp_path / "o")], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert f"model 'quitter': {folder / 'quitter.py'}: calls sys.exit(0) while it is " \
           "imported" in line and "remove the exit" in line
    assert not (tmp_path / "o").exists()


def test_a_model_file_that_asks_for_input_fails_at_once(tmp_path):
    folder = tmp_path / "m"
    cart(folder)
    text = (folder / "cart.py").read_text()
    (folder / "cart.py").write_text(text.replace("MODEL = Model(", "input('mass? ')\n"
                                                 "MODEL = Model("))
    proc = derive_cli(["--models", str(folder), "--out", str(tmp_path / "o")], tmp_path,
                      timeout=60)
    assert proc.returncode == 2
    assert "model 'cart': cart.py: fails to import: EOFError" in error_line(proc)
    assert f"derive: cart: importing {(folder / 'cart.py').resolve()} ..." in proc.stderr
    assert not (tmp_path / "o").exists()


# ---- the derivation store and the C build (issue 30: tracebacks)

def test_a_derivation_store_that_is_a_file_is_one_line(tmp_path, derived):
    models, _, _ = derived
    store = tmp_path / "store"
    store.write_text("not a folder")
    proc = run_cli("derive", ["--models", str(models), "--out", str(tmp_path / "o")],
                   tmp_path, NHGEN_DERIVE_CACHE=str(store / "derive"), **NO_CC)
    assert proc.returncode == 2
    line = error_line(proc)
    assert f"derivation store {store / 'derive'}: {store} is a file, not a folder" in line
    assert "set NHGEN_DERIVE_CACHE to a folder" in line
    assert not (tmp_path / "o").exists() and store.read_text() == "not a folder"


def test_stored_with_a_store_that_is_a_file_raises_one_line(tmp_path, derived):
    from derive.derivation import CacheError, stored

    models, _, _ = derived
    (tmp_path / "derive").write_text("x")
    with pytest.raises(CacheError, match=r"is a file, not a folder; remove or rename it"):
        stored("cart", cache=tmp_path / "derive", folder=models)


def test_cbuild_of_an_unknown_model_is_refused(tmp_path):
    proc = run_cli("runtime.package.cbuild", ["--model", "nope"], tmp_path, **NO_CC)
    assert proc.returncode == 2
    line = error_line(proc)
    assert "--model nope: no generated package with a kernels.c in" in line
    assert "wmr" in line and "python -m derive --model nope" in line


def test_cbuild_force_into_a_read_only_package_folder_is_one_line(tmp_path, derived):
    _, out, _ = derived
    disk = tmp_path / "ro"
    _mount_tmpfs(disk, "4m")
    try:
        shutil.copytree(out, disk / "gen", ignore=shutil.ignore_patterns("_ckernels*"))
        subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
        before = snapshot(disk)
        proc = run_cli("runtime.package.cbuild", ["--root", str(disk / "gen"), "--force"], tmp_path)
        assert proc.returncode == 2
        line = error_line(proc)
        assert f"cannot write in {disk / 'gen' / 'cart'} (Read-only file system)" in line
        assert "make it writable" in line
        assert snapshot(disk) == before
    finally:
        _unmount(disk)


# ---- where a package comes from (issue 29 item 2)

def test_every_header_names_the_outside_model_file_and_its_command(derived):
    models, out, _ = derived
    command = (f"python -m derive --models {models.resolve()} --model cart --out "
               f"{out.resolve()}")
    for name in ("kernels.py", "kernels.c", "kernels.h", "equations.tex", "__init__.py"):
        head = (out / "cart" / name).read_text().splitlines()[:2]
        assert head[0].endswith(f"GENERATED FILE - DO NOT EDIT. Regenerate with `{command}`."), \
            name
        assert head[1].endswith(f"model:    {models.resolve() / 'cart.py'}"), name
    assert "derive/models/cart.py" not in (out / "cart" / "kernels.py").read_text()
    from runtime.package import integrity

    assert integrity.rederive_command(out / "cart") == f"`{command}`"


def test_the_repository_models_headers_say_make_derive(tmp_path):
    from derive.emit.render import header

    head = header("#", "derive/models/wmr.py", "kernels.py.jinja", "0" * 64, "x\n")
    assert head.splitlines()[:2] == ["# GENERATED FILE - DO NOT EDIT. Regenerate with "
                                     "`make derive`.", "# model:    derive/models/wmr.py"]
    from derive.__main__ import regenerate_command

    assert regenerate_command("wmr", None, ROOT / "generated") == "make derive"
    assert regenerate_command("wmr", None, tmp_path) == \
        f"python -m derive --model wmr --out {tmp_path.resolve()}"
