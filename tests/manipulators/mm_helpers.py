"""Shared helpers for the mobile-manipulator tests (paper 001, issue 4).

The forward kinematics and the paper's null-space bases are typed in here from the paper,
independently of the engine, so the generated kernels are checked against them.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np

from runtime.config import load_scenario
from runtime.package import kernels as kernel_packages

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios" / "paper001"
MODELS = ("ddmm", "clmm")


def kernels(model: str):
    """The generated kernels; a missing package is a failure (run `make derive`)."""
    assert model in kernel_packages.known_models(), f"generated/{model} missing: make derive"
    return kernel_packages.load(model)


def params(k) -> dict[str, float]:
    return dict(zip(k.PARAMS, (float(v) for v in k.DEFAULTS), strict=True))


def forward_kinematics(q: np.ndarray, par: dict[str, float]) -> np.ndarray:
    """x = [x_F, y_F, x_E, y_E] (paper 001 eq. 5-7 integrated)."""
    x_F, y_F, phi, th1, th2 = q
    x_E = x_F + par["l1"] * np.cos(phi + th1) + par["l2"] * np.cos(phi + th1 + th2)
    y_E = y_F + par["l1"] * np.sin(phi + th1) + par["l2"] * np.sin(phi + th1 + th2)
    return np.array([x_F, y_F, x_E, y_E])


def paper_null_space(model: str, q: np.ndarray, par: dict[str, float]) -> np.ndarray:
    """S(q) of paper 001 eq. (21) (DDMM) or of eq. (9c), (11) (CLMM), shape (5, 4)."""
    c, s = np.cos(q[2]), np.sin(q[2])
    r, ell = par["r"], par["l"]
    S = np.zeros((5, 4))
    if model == "ddmm":
        b = par["b"]
        S[:3, :2] = [[r / 2 * c + ell * r / b * s, r / 2 * c - ell * r / b * s],
                     [r / 2 * s - ell * r / b * c, r / 2 * s + ell * r / b * c],
                     [-r / b, r / b]]
    else:
        S[:3, :2] = [[c, -s], [s, c], [0.0, 1.0 / ell]]
    S[3, 2] = S[4, 3] = 1.0
    return S


def random_states(rng: np.random.Generator, count: int) -> np.ndarray:
    """Postures q with th2 kept away from 0 and pi (regular J)."""
    q = np.column_stack([rng.uniform(-3, 3, count), rng.uniform(-3, 3, count),
                         rng.uniform(-np.pi, np.pi, count), rng.uniform(-np.pi, np.pi, count),
                         rng.choice([-1, 1], count) * rng.uniform(0.2, np.pi - 0.2, count)])
    return q


def scenario(name: str, **changes: dict) -> dict:
    """A paper001 scenario as a dict, with tables updated by ``changes``."""
    sc = copy.deepcopy(load_scenario(SCENARIOS / f"{name}.toml"))
    for table, values in changes.items():
        if isinstance(values, dict) and isinstance(sc.get(table), dict):
            sc[table].update(values)
        else:
            sc[table] = values
    return sc
