"""Entries too long to read are listed, not printed (derive/emit/latex.py, ``Report.omitted``):
the UR5's report prints every entry of M it can in a dozen lines or less, and lists the rest
with the coordinates they depend on and their values at the configuration ``home``, which are
the mass-matrix kernel's values there. Every entry on and above the diagonal is accounted for:
printed, listed or stated to be zero.
"""

from __future__ import annotations

import importlib
import json
import re
from pathlib import Path

import numpy as np
import pytest

GENERATED = Path(__file__).resolve().parents[2] / "generated"
MODEL = "ur5"


def section(tex: str, start: str, end: str) -> str:
    return tex[tex.index(start):tex.index(end)]


@pytest.fixture(scope="module")
def mass_section() -> str:
    tex = (GENERATED / MODEL / "equations.tex").read_text()
    return section(tex, "Mass matrix:", "Velocity terms $V")


def listed(block: str) -> dict[tuple[int, int], str]:
    """(i, j) -> value of the rows of the not-printed table ('$M_{11}$ & deps & $1.045$')."""
    out = {}
    for m in re.finditer(r"^\$M_\{(\d)(\d)\}\$ & [^&]* & \$([^$]*)\$\\\\$", block, re.M):
        out[(int(m.group(1)) - 1, int(m.group(2)) - 1)] = m.group(3)
    return out


def printed(block: str) -> set[tuple[int, int]]:
    return {(int(a) - 1, int(b) - 1) for a, b in re.findall(r"^M_\{(\d)(\d)\} &=", block, re.M)}


def test_the_long_entries_are_listed_with_the_kernels_values(mass_section):
    rows = listed(mass_section)
    assert rows, "the UR5's M_11 is too long to print and must be listed"
    assert "computes it exactly" in mass_section or "computes them exactly" in mass_section
    man = json.loads((GENERATED / MODEL / "manifest.json").read_text())
    kernels = importlib.import_module(f"generated.{MODEL}.kernels")
    p = np.array([prm["default"] for prm in man["params"]], float)
    M = kernels.mass_matrix(np.array(man["configurations"]["home"]), p)
    for (i, j), text in rows.items():
        value = float(text.replace(r" \cdot 10^{", "e").rstrip("}"))
        assert value == pytest.approx(M[i, j], rel=1e-3, abs=1e-12 * np.abs(M).max()), (i, j)


def test_every_entry_is_printed_listed_or_zero(mass_section):
    n = len(json.loads((GENERATED / MODEL / "manifest.json").read_text())["coordinates"])
    shown, rows = printed(mass_section), set(listed(mass_section))
    assert not shown & rows
    zeros = int(re.search(r"Zero entries omitted: (\d+) of (\d+)", mass_section).group(1))
    assert len(shown) + len(rows) + zeros == n * (n + 1) // 2


def test_no_printed_entry_is_longer_than_a_dozen_lines(mass_section):
    lines = mass_section.split(r"\begin{align*}")[1].split(r"\end{align*}")[0].splitlines()
    lengths = []
    for line in lines:
        if re.match(r"^M_\{\d\d\} &=", line):
            lengths.append(1)
        elif line.startswith(r"&\quad") and lengths:
            lengths[-1] += 1
    assert lengths and max(lengths) <= 12
