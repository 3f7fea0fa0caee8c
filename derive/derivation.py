"""The whole derivation of one model: spec in, every symbolic result out; and its store.

:func:`derive` does no file I/O; :func:`stored` keeps one pickled Derivation per model in
``.cache/derive/`` keyed on :func:`derivation_hash` (model file, parts, spec and mechanics).
"""

from __future__ import annotations

import ast
import hashlib
import os
import pickle
import time
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from derive import __version__
from derive.mechanics import checks, constraints, lagrangian, outputs, reduced
from derive.mechanics.planar import canon
from derive.spec import Model

ROOT = Path(__file__).resolve().parents[1]
#: Stored derivations, one pickle per model and derivation hash (git-ignored).
CACHE = ROOT / ".cache" / "derive"


@dataclass(frozen=True)
class Derivation:
    """Symbolic results for one model; shapes for n coordinates, m speeds, k constraints."""

    model: Model
    M: sp.Matrix  # (n, n) mass matrix, eq. (5)
    V: sp.Matrix  # (n,) Christoffel velocity terms
    E: sp.Matrix  # (n, m) input matrix
    A: sp.Matrix  # (k, n) constraint matrix, eq. (4)
    S: sp.Matrix  # (n, m) null-space basis, eq. (6)
    gram_det: sp.Expr  # det(S^T S), nonzero
    M_red: sp.Matrix  # (m, m) S^T M S, eq. (9)
    V_red: sp.Matrix  # (m,) S^T M S' eta + S^T V, eq. (9)
    E_red: sp.Matrix  # (m, m) S^T E
    kinetic_energy: sp.Expr  # 1/2 eta^T M' eta
    families: tuple[outputs.FamilyAnalysis, ...]


def derive(model: Model, timings: dict | None = None) -> Derivation:
    """Derive everything the kernels and the report need, checking the model on the way.

    ``timings``, if given, receives the seconds of each stage: "checks" (declarations, A, S),
    "dynamics" (M, V, E, M', V', T) and "outputs" (every family).
    """
    clock = [time.perf_counter()]

    def lap(stage: str) -> None:
        now = time.perf_counter()
        if timings is not None:
            timings[stage] = now - clock[0]
        clock[0] = now

    checks.check_model(model)
    A = constraints.constraint_matrix(model)
    S = constraints.null_space(model, A)
    gram_det = constraints.check_null_space(model, A, S)
    lap("checks")
    M = lagrangian.mass_matrix(model)
    V = lagrangian.christoffel_bias(model, M)
    E = lagrangian.input_matrix(model)
    M_red, V_red = reduced.reduced_mass_and_bias(model, S)
    E_red = (S.T * E).applyfunc(canon)
    eta = list(model.eta)  # T = 1/2 eta^T M' eta by speed products, M' already canonical
    T = sp.factor_terms(sp.Add(*(M_red[j, k] * (sp.S.Half if j == k else 1) * eta[j] * eta[k]
                                 for j in range(len(eta)) for k in range(j, len(eta)))))
    lap("dynamics")
    families = tuple(outputs.analyse_family(model, fam, S) for fam in model.outputs)
    lap("outputs")
    return Derivation(model, M, V, E, A, S, gram_det, M_red, V_red, E_red, T, families)


def digest(paths, extra: str = "") -> str:
    """sha256 of ``extra`` and the files' repository paths and bytes, in sorted order."""
    h = hashlib.sha256(extra.encode())
    for path in sorted(set(paths)):
        path = Path(path).resolve()
        rel = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        h.update(rel.as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def model_sources(model_name: str, folder: Path | None = None) -> list[Path]:
    """The model file and the files of derive/models/parts/ it imports (transitively, read
    from the import statements without running them)."""
    models = ROOT / "derive" / "models"
    first = (models if folder is None else Path(folder)) / f"{model_name}.py"
    todo, seen = [first], []
    while todo:
        path = todo.pop()
        if path in seen or not path.is_file():
            continue
        seen.append(path)
        for node in ast.walk(ast.parse(path.read_bytes())):
            mods = ([a.name for a in node.names] if isinstance(node, ast.Import)
                    else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for mod in mods:
                if mod.startswith("derive.models.parts."):
                    todo.append(models / "parts" / (mod.rsplit(".", 1)[1] + ".py"))
    return seen


def derivation_hash(model_name: str, folder: Path | None = None) -> str:
    """sha256 of what a derivation depends on: the model file, the parts it imports, the spec
    and the mechanics code, and the tool versions. Other model files do not enter."""
    engine = [ROOT / "derive" / f for f in ("spec.py", "errors.py", "derivation.py")]
    engine += (ROOT / "derive" / "mechanics").glob("*.py")
    return digest([*model_sources(model_name, folder), *engine],
                  f"sympy {sp.__version__}, derive {__version__}")


def stored(name: str, cache: Path | None = None, refresh: bool = False,
           folder: Path | None = None) -> Derivation:
    """The derivation of model ``name``: loaded from the cache when its inputs are unchanged
    (about a second for sympy's import and the unpickling), else (or with ``refresh``)
    derived and stored.

        from derive.derivation import stored
        dv = stored("wmr"); dv.M_red, dv.families[0].decoupling, dv.families[0].det
    """
    from derive.models import load

    store = CACHE if cache is None else Path(cache)
    path = store / f"{name}-{derivation_hash(name, folder)}.pickle"
    if path.is_file() and not refresh:
        try:
            return pickle.loads(path.read_bytes())
        except Exception:  # noqa: BLE001 - a stale or truncated cache entry: derive again
            pass
    dv = derive(load(name, folder))
    store.mkdir(parents=True, exist_ok=True)
    for old in store.glob(f"{name}-*.pickle"):
        old.unlink(missing_ok=True)
    data = pickle.dumps(dv, protocol=pickle.HIGHEST_PROTOCOL)
    part = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    part.write_bytes(data)
    os.replace(part, path)
    # Unpickling re-evaluates (e.g. (r**2 + 2)/2 -> r**2/2 + 1): emit from the stored form
    # in both cases so a fresh and a cached derivation give the same bytes.
    return pickle.loads(data)
