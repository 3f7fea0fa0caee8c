"""``python -m derive --model X`` leaves X runnable: replacing generated/X/ keeps the built C
extension when kernels.c and kernels.h are unchanged, and asks for a rebuild otherwise."""

from __future__ import annotations

from derive.__main__ import write_model


def _old(out):
    target = out / "m"
    target.mkdir(parents=True)
    (target / "kernels.c").write_text("int a;")
    (target / "kernels.h").write_text("extern int a;")
    (target / "_ckernels.cpython-311-x86_64-linux-gnu.so").write_bytes(b"\x7fELF built")
    return target


def test_unchanged_c_sources_keep_the_extension(tmp_path):
    target = _old(tmp_path)
    files = {"kernels.c": "int a;", "kernels.h": "extern int a;", "kernels.py": "x = 1\n"}
    assert write_model("m", tmp_path, files) is False
    assert (target / "_ckernels.cpython-311-x86_64-linux-gnu.so").read_bytes() == b"\x7fELF built"
    assert (target / "kernels.py").read_text() == "x = 1\n"


def test_changed_c_sources_ask_for_a_rebuild(tmp_path):
    target = _old(tmp_path)
    files = {"kernels.c": "int b;", "kernels.h": "extern int b;"}
    assert write_model("m", tmp_path, files) is True
    assert not list(target.glob("_ckernels*"))  # the stale one is gone, derive rebuilds it
    assert (target / "kernels.c").read_text() == "int b;"
