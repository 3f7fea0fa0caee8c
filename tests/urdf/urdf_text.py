"""A URDF file's numbers as its text writes them (the tests' own parse by regular
expressions, not the importer's), and an import's warning lines."""

from __future__ import annotations

import contextlib
import io
import re

import numpy as np

from runtime import physical


def file_tensor(text: str, link: str) -> np.ndarray:
    """The <inertia> of ``link`` as the file writes it."""
    block = re.search(rf'<link name="{link}">.*?<inertia ([^>]*)/>', text, re.S).group(1)
    v = {k: float(x) for k, x in re.findall(r'(\w+)="([^"]*)"', block)}
    return np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]],
                     [v["ixz"], v["iyz"], v["izz"]]])


def file_scale(text: str) -> float:
    """The file's largest principal moment (the tolerance's scale), from its own numbers."""
    links = re.findall(r'<link name="([^"]+)">\s*<inertial>', text)
    return max(physical.principal_moments(file_tensor(text, ln))[-1] for ln in links)


def line_of(text: str, needle: str) -> int:
    """The 1-based line of the first ``needle`` in ``text``."""
    return text[:text.index(needle)].count("\n") + 1


def moving_joints(text: str) -> list[str]:
    """The names of the file's revolute, continuous and prismatic joints, in file order."""
    return re.findall(r'<joint name="([^"]+)" type="(?:revolute|continuous|prismatic)"', text)


def with_warnings(make, *args, **kwargs):
    """(``make(*args, **kwargs)``, the lines it printed to stderr)."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        out = make(*args, **kwargs)
    return out, err.getvalue().strip().splitlines()
