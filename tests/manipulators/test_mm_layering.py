"""The crack-sealing runtime imports neither SymPy nor the derivation engine."""

import json
import subprocess
import sys

import pytest
from mm_helpers import ROOT


@pytest.mark.parametrize("module", ["runtime.experiments.crack_sealing_plan",
                                    "runtime.experiments.crack_sealing_control"])
def test_crack_sealing_runtime_does_not_import_sympy_or_derive(module):
    code = (f"import importlib, json, sys\nimportlib.import_module({module!r})\n"
            "print(json.dumps(sorted(sys.modules)))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    mods = set(json.loads(out.stdout.strip().splitlines()[-1]))
    assert module in mods
    assert not any(m == "sympy" or m.startswith(("sympy.", "derive")) for m in mods)
