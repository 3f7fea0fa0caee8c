"""Without a C compiler, installing and running still work, on the NumPy kernels, with one
clear notice (the compiler is hidden with CC=/nonexistent in a subprocess)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from ck_helpers import GENERATED, ROOT, c_models

NOTICE = "nhgen: C kernels for 'wmr' unavailable"


def _env(**extra: str) -> dict[str, str]:
    env = dict(os.environ, CC="/nonexistent/cc", PYTHONHASHSEED="0", MPLBACKEND="Agg")
    env.update(extra)
    return env


@pytest.fixture
def unbuilt_tree(tmp_path: Path) -> Path:
    """A copy of generated/wmr (sources only, no extension) as its own `generated` package."""
    if "wmr" not in c_models():
        pytest.skip("no generated/wmr/kernels.c")
    gen = tmp_path / "generated"
    gen.mkdir()
    shutil.copy(GENERATED / "__init__.py", gen / "__init__.py")
    shutil.copytree(GENERATED / "wmr", gen / "wmr",
                    ignore=shutil.ignore_patterns("_ckernels*", "__pycache__"))
    return tmp_path


def test_build_without_compiler_reports_and_succeeds(unbuilt_tree):
    """`python -m runtime.package.cbuild` (what `make derive` runs) exits 0 and says why."""
    r = subprocess.run([sys.executable, "-c",
                        "from pathlib import Path; from runtime.package import cbuild; "
                        f"print(cbuild.build_all(Path({str(unbuilt_tree / 'generated')!r})))"],
                       cwd=ROOT, env=_env(PYTHONPATH=str(ROOT)), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "wmr: C kernels C build failed" in r.stdout and "NumPy kernels will be used" in r.stdout
    assert "{'wmr': None}" in r.stdout
    assert not list((unbuilt_tree / "generated" / "wmr").glob("_ckernels*"))


def test_install_build_step_without_compiler(tmp_path):
    """The setup.py build step (run by pip install) succeeds without a compiler."""
    r = subprocess.run([sys.executable, "setup.py", "-q", "build", "--build-base",
                        str(tmp_path / "b")], cwd=ROOT, env=_env(), capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "C build failed" in r.stdout and "NumPy kernels will be used" in r.stdout
    assert not list((tmp_path / "b").rglob("_ckernels*"))


def test_sim_falls_back_to_numpy_with_one_notice(unbuilt_tree):
    """runtime.sim on a tree with no built extension: NumPy kernels, one notice, output."""
    out = unbuilt_tree / "out"
    code = ("import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(1, sys.argv[2]); "
            "from runtime import sim; from runtime.package import kernels; "
            "K = kernels.load('wmr', 'c'); K2 = kernels.load('wmr', 'auto'); "
            "assert not hasattr(K, 'BACKEND') and not hasattr(K2, 'BACKEND'); "
            "sys.exit(sim.main([sys.argv[3], '--out', sys.argv[4], '--quiet']))")
    r = subprocess.run([sys.executable, "-c", code, str(unbuilt_tree), str(ROOT),
                        str(ROOT / "scenarios" / "paper000" / "fig4.toml"), str(out)],
                       cwd=unbuilt_tree, env=_env(), capture_output=True, text=True,
                       timeout=300)
    assert r.returncode in (0, 1), r.stderr  # fig4 stops early by design (singular Phi)
    assert r.stderr.count(NOTICE) == 1, r.stderr
    assert "not built" in r.stderr
    assert (out / "summary.json").is_file()


def test_stale_extension_is_not_used(unbuilt_tree, cbuilt):
    """An extension built from other sources is reported stale and not loaded."""
    cbuilt("wmr")  # make sure the repository's extension exists
    from runtime.package import cbuild

    wmr = unbuilt_tree / "generated" / "wmr"
    shutil.copy(cbuild.artefact(GENERATED / "wmr"), cbuild.artefact(wmr))
    (wmr / "kernels.c").write_text((wmr / "kernels.c").read_text() + "\n/* edited */\n")
    code = ("import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(1, sys.argv[2]); "
            "from runtime.package import cbackend; print(cbackend.available('wmr'))")
    r = subprocess.run([sys.executable, "-c", code, str(unbuilt_tree), str(ROOT)],
                       cwd=unbuilt_tree, env=_env(), capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "(False, 'the C extension is stale" in r.stdout
