"""The runtime never imports SymPy or the derivation engine (DESIGN.md, "Rules")."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _modules_after_import(module: str) -> set[str]:
    code = (
        "import importlib, json, sys\n"
        f"importlib.import_module({module!r})\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    return set(json.loads(out.stdout.strip().splitlines()[-1]))


def test_runtime_sim_does_not_import_sympy_or_derive():
    mods = _modules_after_import("runtime.sim")
    assert "runtime.sim" in mods
    assert not any(m == "sympy" or m.startswith("sympy.") for m in mods)
    assert not any(m == "derive" or m.startswith("derive.") for m in mods)


def test_path_following_runtime_does_not_import_sympy_or_derive():
    mods = _modules_after_import("runtime.experiments.path_following")
    assert not any(m == "sympy" or m.startswith("sympy.") for m in mods)
    assert not any(m == "derive" or m.startswith("derive.") for m in mods)
