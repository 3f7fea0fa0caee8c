"""The generated C is warning-free C99 (-Wall -Wextra -Werror -pedantic), also as C++ headers."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from ck_helpers import GENERATED, c_models, compiler

FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-fsyntax-only"]


@pytest.mark.parametrize("model", c_models())
@pytest.mark.parametrize("variant", [["-O2"], ["-O0", "-DNHGEN_NO_CLONES", "-DNHGEN_LIBM_TRIG",
                                              "-DNHGEN_LANES=4"]],
                         ids=["O2", "O0-no-clones-libm-lanes4"])
def test_compiles_without_warnings(model, variant, tmp_path):
    cc = compiler()
    if cc is None:
        pytest.skip("no C compiler")
    flags = [f for f in FLAGS if f != "-fsyntax-only"] + variant
    # -fsyntax-only skips the optimizer's warnings; compile for real (object to tmp)
    r = subprocess.run([cc, *flags, "-c", str(GENERATED / model / "kernels.c"), "-o",
                        str(tmp_path / "k.o")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-4000:]


@pytest.mark.parametrize("model", c_models())
def test_header_is_valid_cxx(model):
    cxx = shutil.which("g++") or shutil.which("clang++")
    if cxx is None:
        pytest.skip("no C++ compiler")
    r = subprocess.run([cxx, "-fsyntax-only", "-Wall", "-Wextra", "-Werror", "-x", "c++",
                        str(GENERATED / model / "kernels.h")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-4000:]
