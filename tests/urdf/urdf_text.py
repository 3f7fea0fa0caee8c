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


#: TIAGo's two links whose inertia tensors are indefinite by round-off (both TIAGo files)
ANTENNAS = ("base_antenna_left_link", "base_antenna_right_link")


def assert_antenna_warnings(err: list[str], text: str, model: str, file: str,
                            scale: str) -> None:
    """Exactly one warning line per antenna link: file:line of its <link>, the problem, the
    tolerance's scale (``scale`` kg m^2) and the correction; nothing else."""
    assert len(err) == 2, err
    for line, link in zip(err, ANTENNAS, strict=True):
        at = line_of(text, f'<link name="{link}"')
        assert line.startswith(f"warning: model '{model}': {file}:{at}: link "
                               f"'{link}': inertia tensor indefinite by round-off"), line
        assert f"within 1e-06 x the file's largest principal moment {scale} kg m^2" in line
        assert "used the nearest positive semi-definite tensor" in line


def with_warnings(make, *args, **kwargs):
    """(``make(*args, **kwargs)``, the lines it printed to stderr)."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        out = make(*args, **kwargs)
    return out, err.getvalue().strip().splitlines()
