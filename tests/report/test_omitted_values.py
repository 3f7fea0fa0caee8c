"""An entry too long to print (spatial_mm's V'_1..V'_4) is given by its values at two named
configurations, every speed 1, which are the kernel's (issue 31: values instead of "depends
on" lists that repeat the same symbols on every line)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from derive.derivation import stored
from derive.emit import evidence, robot

GENERATED = Path(__file__).resolve().parents[2] / "generated"


def number(cell: str) -> float:
    cell = cell.strip().strip("$")
    mant, _, exp = cell.partition(r" \cdot 10^{")
    return float(mant) * (10 ** int(exp.rstrip("}")) if exp else 1)


def test_long_entries_are_printed_as_the_kernels_values_at_named_configurations():
    tex = (GENERATED / "spatial_mm" / "equations.tex").read_text()
    assert "depends on" not in tex
    block = tex.split("The kernel \\texttt{reduced\\_bias}")[1].split(r"\end{longtable}")[0]
    rows = re.findall(r"^\$V'_\{(\d+)\}\$((?: & \$[^$]+\$)+)\\\\$", block, re.M)
    assert len(rows) == 4
    dv = stored("spatial_mm")
    k = evidence.kernels_from_file(GENERATED / "spatial_mm" / "kernels.py")
    p = evidence.defaults(dv.model)
    configs = robot.configurations(dv.model)
    for name, _ in configs:
        assert rf"\texttt{{{name.replace('_', chr(92) + '_')}}}" in block
    for i, cells in rows:
        printed = [number(c) for c in cells.split(" & ")[1:]]
        for (_, q), value in zip(configs, printed, strict=True):
            V = k.reduced_bias(np.asarray(q), np.ones(len(dv.model.eta)), p)
            assert value == float(f"{V[int(i) - 1]:.4g}")
