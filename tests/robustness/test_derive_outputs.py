"""``python -m derive`` as a user drives it (issue 22, items 1-5): its ``--out`` under the rules
of ``runtime.sim --out``, model files that are refused up front (names, defaults, inputs), a
derivation cache that checks what it loads, and models kept outside the repository.

Every CLI case asserts the exit status, the one error line, and that every file that was there
before is byte-identical afterwards. The model is a three-coordinate cart (conftest.CART): a
few seconds to derive; no C compiler is offered (NO_CC), so nothing is compiled.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess

import pytest
from conftest import ROOT, cart, derive_cli, error_line, run_cli, snapshot

from runtime.output import claim
from runtime.package import integrity


@pytest.fixture(scope="module")
def earlier(tmp_path_factory):
    """An earlier complete output of ``python -m derive`` (the cart) and its models folder."""
    base = tmp_path_factory.mktemp("derived")
    models = base / "models"
    cart(models)
    out = base / "out"
    proc = derive_cli(["--models", str(models), "--out", str(out)], base)
    assert proc.returncode == 0, proc.stderr
    # the runtime runs a package outside generated/ on NumPy: no C build it would never load
    assert f"derive: no C build for {out}" in proc.stderr
    assert not list((out / "cart").glob("_ckernels*"))
    return models, out


def without_command(files: dict[str, bytes]) -> dict[str, bytes]:
    """The files with the first header line (the command that regenerates them) left out."""
    return {k: re.sub(rb"^(..?) GENERATED FILE - DO NOT EDIT. Regenerate with .*\n", b"", v)
            for k, v in files.items()}


def listing(folder):
    return sorted(p.name for p in folder.iterdir())


def test_a_users_folder_with_an_init_and_notes_is_refused(tmp_path, earlier):
    models, _ = earlier
    user = tmp_path / "U"
    (user / "uni").mkdir(parents=True)
    (user / "__init__.py").write_text("# my package\n")
    (user / "uni" / "notes.txt").write_text("lecture notes")
    before = snapshot(tmp_path)
    proc = derive_cli(["--models", str(models), "--out", str(user)], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert "is not an nhgen output" in line and "__init__.py, uni/" in line
    assert snapshot(tmp_path) == before and listing(tmp_path) == ["U"]


def test_out_dot_is_the_current_folder_and_refused(tmp_path, earlier):
    models, _ = earlier
    (tmp_path / "mine.txt").write_text("x")
    before = snapshot(tmp_path)
    proc = derive_cli(["--models", str(models), "--out", "."], tmp_path)
    assert proc.returncode == 2 and "current folder" in error_line(proc)
    assert snapshot(tmp_path) == before and listing(tmp_path) == ["mine.txt"]


def test_out_an_existing_file_is_refused(tmp_path, earlier):
    models, _ = earlier
    (tmp_path / "result").write_text("a file")
    before = snapshot(tmp_path)
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "result")], tmp_path)
    assert proc.returncode == 2 and "is a file" in error_line(proc)
    assert snapshot(tmp_path) == before


def test_a_dangling_symlink_is_refused_up_front_and_nothing_is_left(tmp_path, earlier):
    models, _ = earlier
    (tmp_path / "gone").symlink_to(tmp_path / "nowhere")
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "gone")], tmp_path)
    assert proc.returncode == 2 and "dangling symlink" in error_line(proc)
    assert listing(tmp_path) == ["gone"] and (tmp_path / "gone").is_symlink()


def test_a_symlink_to_an_earlier_result_is_followed_not_replaced(tmp_path, earlier):
    models, out = earlier
    real = tmp_path / "real"
    shutil.copytree(out, real)
    (real / "cart" / "kernels.py").unlink()  # so the run has to write the package again
    link = tmp_path / "L"
    link.symlink_to(real)
    proc = derive_cli(["--models", str(models), "--out", str(link)], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert link.is_symlink() and link.resolve() == real.resolve()
    # the package written again, byte for byte but the command in its headers (its --out)
    assert without_command(snapshot(real)) == without_command(snapshot(out))
    assert f"--out {real.resolve()}`." in (real / "cart" / "kernels.py").read_text()
    assert listing(tmp_path) == ["L", "real"] and not [p for p in real.iterdir()
                                                      if p.name.startswith(".")]


def test_a_second_writer_is_refused_while_the_first_holds_the_output(tmp_path, earlier):
    models, out = earlier
    dest = tmp_path / "out"
    shutil.copytree(out, dest)
    (dest / "cart" / "kernels.py").unlink()
    before = snapshot(tmp_path)
    with claim(dest):  # what a running python -m derive or runtime.sim holds
        proc = derive_cli(["--models", str(models), "--out", str(dest)], tmp_path)
    assert proc.returncode == 2
    assert f"another nhgen run (pid {os.getpid()}) is writing it" in error_line(proc)
    assert snapshot(tmp_path) == before and listing(tmp_path) == ["out"]


def _mount_tmpfs(where, size: str) -> None:
    where.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here ({r.stderr.strip()})")


def _unmount(where) -> None:
    subprocess.run(["umount", str(where)], capture_output=True)


def test_a_full_disk_is_one_line_and_the_earlier_package_stays(tmp_path, earlier):
    models, out = earlier
    disk = tmp_path / "disk"
    _mount_tmpfs(disk, "120k")  # the cart's package (~80 kB) fits once, not twice
    try:
        dest = disk / "out"
        dest.mkdir()
        for p in out.iterdir():
            if p.is_dir():
                shutil.copytree(p, dest / p.name, ignore=shutil.ignore_patterns("_ckernels*"))
            else:
                shutil.copy2(p, dest / p.name)
        (models.parent / "models_m3").mkdir(exist_ok=True)
        cart(models.parent / "models_m3", m="3.0")  # other inputs: the package is replaced
        before = snapshot(disk)
        proc = derive_cli(["--models", str(models.parent / "models_m3"), "--out", str(dest),
                           "--replace"], tmp_path)  # (another cart.py: asked to replace)
        assert proc.returncode == 1, proc.stderr
        assert "No space left on device" in error_line(proc)
        assert snapshot(disk) == before and listing(dest) == ["__init__.py", "cart"]
    finally:
        _unmount(disk)


def test_a_read_only_output_is_refused_before_deriving(tmp_path, earlier):
    models, out = earlier
    disk = tmp_path / "ro"
    _mount_tmpfs(disk, "4m")
    try:
        shutil.copytree(out, disk / "out", ignore=shutil.ignore_patterns("_ckernels*"))
        (disk / "out" / "cart" / "kernels.py").unlink()
        subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
        before = snapshot(disk)
        proc = derive_cli(["--models", str(models), "--out", str(disk / "out")], tmp_path)
        assert proc.returncode == 2
        line = error_line(proc)
        assert "cannot write" in line and "Read-only file system" in line
        assert "derived and emitted" not in proc.stdout  # refused before the derivation
        assert snapshot(disk) == before
    finally:
        _unmount(disk)


# ---- model files refused up front (items 3, 4, 9)

@pytest.mark.parametrize("kw, quantity, words", [
    ({"m": "0.0"}, "parameter m", "singular at the default values (m = 0)"),
    ({"J": "float('inf')"}, "parameter J", "default inf is not a finite number"),
    ({"J": "float('nan')"}, "parameter J", "default nan is not a finite number"),
    ({"inputs": "()"}, "inputs", "none declared"),
])
def test_nonphysical_model_files_are_one_line_naming_the_field(tmp_path, kw, quantity, words):
    models = tmp_path / "models"
    cart(models, **kw)
    before = snapshot(tmp_path)
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "out")], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert line.startswith(f"error: model 'cart': {quantity}: ") and words in line, line
    assert snapshot(tmp_path) == before and not (tmp_path / "out").exists()


def test_a_model_name_that_is_not_an_identifier_is_refused_with_the_fix(tmp_path):
    models = tmp_path / "models"
    cart(models, name="my-robot")
    before = snapshot(tmp_path)
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "out")], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert "must be a Python identifier" in line
    assert "rename the file to my_robot.py and set name='my_robot'" in line
    assert snapshot(tmp_path) == before and not (tmp_path / "out").exists()


def test_a_broken_package_never_blocks_building_the_others(tmp_path, earlier):
    """generated/ with a package whose kernels.h cffi cannot parse and one named my-robot:
    runtime.package.cbuild builds the good one and names each bad one in one line (no cffi
    traceback)."""
    import hashlib
    import shutil as sh

    from runtime.package import cbuild

    if cbuild.compiler() is None:
        pytest.skip("no C compiler")
    _, out = earlier
    root = tmp_path / "generated"
    for name in ("cart", "broken", "my-robot"):
        sh.copytree(out / "cart", root / name, ignore=sh.ignore_patterns("_ckernels*"))
    h = root / "broken" / "kernels.h"
    head, body = h.read_text().split("\n", 6)[:6], h.read_text().split("\n", 6)[6]
    body = body.replace("double", "dooble")  # cffi cannot parse it: an unknown type
    # its content hash kept honest, so that what fails is cffi's parse, not the tamper check
    head[5] = head[5][:head[5].index("sha256:") + 7] + hashlib.sha256(body.encode()).hexdigest()
    h.write_text("\n".join([*head, body]))
    proc = run_cli("runtime.package.cbuild", ["--root", str(root)], tmp_path, timeout=600)
    assert "Traceback" not in proc.stderr
    assert "cart: C kernels built" in proc.stdout, proc.stdout + proc.stderr
    assert (root / "cart" / cbuild.artefact(root / "cart").name).is_file()
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
    assert [e.split(":")[1].strip() for e in errors] == ["broken", "my-robot"], proc.stderr
    assert "kernels.h declarations unusable" in errors[0]
    assert "not a valid model name" in errors[1]
    assert proc.returncode == 1


# ---- the derivation cache checks what it loads (item 2)

def test_a_cache_entry_copied_under_another_name_is_derived_again(tmp_path, monkeypatch,
                                                                  capsys):
    from derive import derivation

    cache = tmp_path / "cache"
    cache.mkdir()
    src = sorted(derivation.CACHE.glob("wmr-*.pickle"))
    if not src:
        derivation.stored("wmr")
        src = sorted(derivation.CACHE.glob("wmr-*.pickle"))
    digest = derivation.derivation_hash("tractor_trailer")
    shutil.copy(src[0], cache / f"tractor_trailer-{digest}.pickle")
    calls = []
    real = derivation.derive

    def counting(model, timings=None, progress=None):
        calls.append(model.name)
        return real(model, timings, progress)

    monkeypatch.setattr(derivation, "derive", counting)
    dv = derivation.stored("tractor_trailer", cache=cache)
    assert calls == ["tractor_trailer"] and dv.model.name == "tractor_trailer"
    err = capsys.readouterr().err
    assert "holds model 'wmr', not 'tractor_trailer'; deriving tractor_trailer again" in err
    calls.clear()
    assert derivation.stored("tractor_trailer", cache=cache).model.name == "tractor_trailer"
    assert calls == []  # the entry it stored is its own: loaded, not derived


# ---- models outside the repository (item 5)

def test_an_external_package_records_its_model_file_and_goes_stale_when_edited(
        tmp_path, capsys):
    from runtime.package import kernels

    models = tmp_path / "robots"
    cart(models)
    out = tmp_path / "out"
    proc = derive_cli(["--models", str(models), "--out", str(out)], tmp_path)
    assert proc.returncode == 0, proc.stderr
    man = json.loads((out / "cart" / "manifest.json").read_text())
    assert man["model_file"] == str((models / "cart.py").resolve())
    command = (f"`python -m derive --models {models.resolve()} --model cart --out "
               f"{out.resolve()}`")
    assert integrity.rederive_command(out / "cart") == command
    assert not integrity.stale(out / "cart")
    cart(models, m="2.5")  # the user edits the mass
    assert integrity.stale(out / "cart")
    kernels._verified.cache_clear()
    kernels._verified((out / "cart").resolve())
    err = capsys.readouterr().err
    assert f"({models.resolve() / 'cart.py'} or the engine changed): run {command}" in err
    proc = derive_cli(["--models", str(models), "--out", str(out)], tmp_path)
    assert proc.returncode == 0 and "cart: derived and emitted" in proc.stdout
    assert not integrity.stale(out / "cart")
    assert json.loads((out / "cart" / "manifest.json").read_text())["params"][0]["default"] \
        == 2.5


def test_a_missing_kernel_names_the_model_file_and_the_command(earlier):
    import types

    from runtime.config import ScenarioError
    from runtime.package import layout

    models, out = earlier
    man = json.loads((out / "cart" / "manifest.json").read_text())
    man["families"] = {"circle": {}}
    K = types.SimpleNamespace(KERNELS={}, MANIFEST=man)
    with pytest.raises(ScenarioError) as exc:
        layout.blocks(K, "circle_law")
    msg = str(exc.value)
    assert "model 'cart': the generated package has no 'circle_law' kernel (declare it" in msg
    assert f"in {models.resolve() / 'cart.py'} and re-derive: python -m derive --models " \
           f"{models.resolve()} --model cart" in msg
    assert "make derive" not in msg


def test_make_derive_takes_an_external_models_folder():
    r = subprocess.run(["make", "-n", "derive", "MODELS=/some/robots"], cwd=ROOT,
                       capture_output=True, text=True)
    lines = [ln for ln in r.stdout.splitlines() if "-m derive" in ln or "cbuild" in ln]
    assert lines[-2].endswith("-m derive --models /some/robots"), r.stdout
    assert lines[-1].endswith("-m runtime.package.cbuild")


def test_the_c_notice_names_the_build_command_when_a_compiler_exists(monkeypatch, capsys):
    from runtime.package import cbackend, cbuild

    monkeypatch.setattr(cbuild, "compiler", lambda: "/usr/bin/cc")
    monkeypatch.setattr(cbackend, "_NOTICED", set())
    cbackend.notice("my_robot", "the C extension is not built")
    err = capsys.readouterr().err
    assert "`python -m runtime.package.cbuild --model my_robot` builds them" in err
    assert "compiler" not in err
    monkeypatch.setattr(cbuild, "compiler", lambda: None)
    cbackend.notice("other", "the C extension is not built")
    assert "install a C compiler, then `python -m runtime.package.cbuild --model other`" in \
        capsys.readouterr().err


def test_stored_finds_an_external_model_by_folder(tmp_path, earlier):
    from derive.derivation import stored

    models, _ = earlier
    dv = stored("cart", folder=str(models), cache=tmp_path)
    assert dv.model.name == "cart" and dv.M_red.shape == (2, 2)
    m, J = (p.symbol for p in dv.model.params)
    assert dv.M_red == __import__("sympy").diag(m, J)  # M' of a unicycle: diag(m, J)


def test_a_cache_entry_under_another_models_name_is_not_emitted_through_the_cli(tmp_path):
    """The trial: wmr's stored derivation copied as tractor_trailer's made ``python -m derive
    --model tractor_trailer`` write wmr's kernels under that name, exit 0."""
    from derive import derivation

    src = sorted(derivation.CACHE.glob("wmr-*.pickle"))
    if not src:
        derivation.stored("wmr")
        src = sorted(derivation.CACHE.glob("wmr-*.pickle"))
    cache = tmp_path / "cache"
    cache.mkdir()
    digest = derivation.derivation_hash("tractor_trailer")
    shutil.copy(src[0], cache / f"tractor_trailer-{digest}.pickle")
    proc = run_cli("derive", ["--model", "tractor_trailer", "--out", str(tmp_path / "out")],
                   tmp_path, NHGEN_DERIVE_CACHE=str(cache), CC="nhgen-test-no-such-cc")
    assert proc.returncode == 0, proc.stderr
    assert "holds model 'wmr', not 'tractor_trailer'; deriving tractor_trailer again" in \
        proc.stderr
    man = json.loads((tmp_path / "out" / "tractor_trailer" / "manifest.json").read_text())
    assert man["model"] == "tractor_trailer"
    assert man["coordinates"] == json.loads(
        (ROOT / "generated" / "tractor_trailer" / "manifest.json").read_text())["coordinates"]
