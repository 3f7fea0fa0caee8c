"""Imports go one way: generated/ (and runtime/) never pull in SymPy."""

import subprocess
import sys

import pytest


@pytest.mark.parametrize("module", ["generated.wmr", "runtime.sim",
                                    "runtime.experiments.path_following"])
def test_import_does_not_load_sympy(module):
    """A fresh interpreter importing ``module`` has neither sympy nor derive loaded."""
    code = (f"import sys, {module}; sys.exit(any(m.split('.')[0] in ('sympy', 'derive') "
            "for m in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_generated_is_derived_from_this_tree():
    """The inputs hash in each manifest matches the current model and engine sources."""
    import json
    from pathlib import Path

    from derive.emit.render import inputs_hash

    root = Path(__file__).resolve().parents[1] / "generated"
    for man in sorted(root.glob("*/manifest.json")):
        name = man.parent.name
        assert json.loads(man.read_text())["inputs_hash"] == inputs_hash(name), (
            f"generated/{name} is stale: run `make derive`")
