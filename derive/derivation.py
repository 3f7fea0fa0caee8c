"""The whole derivation of one model: spec in, every symbolic result out; and its store.

:func:`derive` does no file I/O; :func:`stored` keeps one pickled Derivation per model in
``.cache/derive/`` keyed on :func:`derivation_hash` (model file, parts, spec and mechanics).
"""

from __future__ import annotations

import os
import pickle
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp

from derive import __version__
from derive.mechanics import (
    checks,
    constraints,
    lagrangian,
    outputs,
    polynomial_dynamics,
    reduced,
    spatial,
    trigform,
)
from derive.mechanics.planar import canon, trig_form
from derive.spec import Model
from runtime import integrity

ROOT = Path(__file__).resolve().parents[1]
#: Stored derivations, one pickle per model and derivation hash (git-ignored); the
#: environment variable NHGEN_DERIVE_CACHE names another folder.
CACHE = Path(os.environ.get("NHGEN_DERIVE_CACHE") or ROOT / ".cache" / "derive")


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
    potential_energy: sp.Expr = sp.S.Zero  # U(q) = -sum m g . p
    G: sp.Matrix | None = None  # (n,) generalized gravity forces dU/dq (None: no gravity)
    G_red: sp.Matrix | None = None  # (m,) S^T G
    constraints: constraints.Constraints | None = None  # where A's rows come from; f(q)
    trig_form: str = "fourier"  # the trigonometric form of every result (trigform.choose)
    #: {body name: J_w (3, n)}, the body-frame angular velocity Jacobians (the report's)
    angular_jacobians: dict | None = None
    #: How each identity was proven (checks.proof records: A S = 0, rank S = m, M'
    #: symmetric and positive definite), symbolically or by evaluation at random points
    proofs: tuple[dict, ...] = ()

    @property
    def holonomic(self) -> sp.Matrix:
        """f(q), the configuration constraints (0 rows when there are none)."""
        return self.constraints.f if self.constraints is not None else sp.zeros(0, 1)


def derive(model: Model, timings: dict | None = None) -> Derivation:
    """Derive everything the kernels and the report need, checking the model on the way.

    ``timings``, if given, receives the seconds of each stage: "checks" (declarations, A, S),
    "dynamics" (M, V, E, M', V', T) and "outputs" (every family).

    M, V, M', V' come from polynomial arithmetic where the model is in the product form
    (derive/mechanics/polynomial_dynamics.py; a six-joint arm on wheels in seconds), else
    from expressions: lagrangian.py (M, Christoffel V) and reduced.py (M', V' body by
    body), or M' = M, V' = V when q' = eta (S = I). Both routes are checked against each
    other (tests/engine/test_polynomial_dynamics.py).
    """
    clock = [time.perf_counter()]

    def lap(stage: str) -> None:
        now = time.perf_counter()
        if timings is not None:
            timings[stage] = now - clock[0]
        clock[0] = now

    checks.check_model(model)
    form = trigform.choose(model)
    with trig_form(form):
        rows = constraints.all_constraints(model)
        A = rows.A
        S = constraints.null_space(model, A, rows.dependent)
        proofs: list[dict] = []
        gram_det = constraints.check_null_space(model, A, S, proofs)
        lap("checks")
        angular = spatial.angular_jacobians(model)
        ring = (polynomial_dynamics.dynamics(model, S, angular)
                if form == "product" and polynomial_dynamics.applies(model) else None)
        if ring is not None:  # long rotation chains: exact polynomial arithmetic
            M, V, M_red, V_red = ring
            lagrangian.check_regular(model, M)
        else:
            M = lagrangian.mass_matrix(model, angular)
            V = lagrangian.christoffel_bias(model, M)
            if S == sp.eye(len(model.q)):  # q' = eta: M' is M, V' is V in the speeds
                M_red, V_red = M, V.xreplace(dict(zip(model.qd, model.eta, strict=True)))
            else:
                M_red, V_red = reduced.reduced_mass_and_bias(model, S, angular)
        E = lagrangian.input_matrix(model)
        checks.check_mass_at_defaults(model, M_red)
        proofs += checks.prove_reduced_mass(model, M_red)
        E_red = (S.T * E).applyfunc(canon)
        eta = list(model.eta)  # T = 1/2 eta^T M' eta by speed products, M' already canonical
        T = sp.factor_terms(sp.Add(*(M_red[j, k] * (sp.S.Half if j == k else 1) * eta[j]
                                     * eta[k] for j in range(len(eta))
                                     for k in range(j, len(eta)))))
        U, G, G_red = sp.S.Zero, None, None
        if model.gravity is not None:
            U = spatial.potential_energy(model)
            G = spatial.gravity_forces(model, U)
            G_red = (S.T * G).applyfunc(canon)
        if form == "fourier" and any(b.spatial for b in model.bodies):
            # each entry in its more compact exact form (derive/mechanics/trigform.py)
            M, M_red, E_red = (X.applyfunc(trigform.compact) for X in (M, M_red, E_red))
            V = trigform.compact_quadratic(V, list(model.qd))
            V_red = trigform.compact_quadratic(V_red, eta)
            T = sp.factor_terms(trigform.compact_quadratic(sp.Matrix([T]), eta)[0])
            if G is not None:
                G, G_red = G.applyfunc(trigform.compact), G_red.applyfunc(trigform.compact)
        lap("dynamics")
        families = tuple(outputs.analyse_family(model, fam, S) for fam in model.outputs)
        lap("outputs")
    return Derivation(model, M, V, E, A, S, gram_det, M_red, V_red, E_red, T, families,
                      U, G, G_red, rows, form, angular, tuple(proofs))


def tool_versions() -> str:
    """The tools whose versions enter every hash and generated header."""
    return f"sympy {sp.__version__}, jinja2 {jinja2.__version__}, derive {__version__}"


def model_sources(model_name: str, folder: Path | None = None) -> list[Path]:
    """The model file and the parts of derive/models/parts/ it imports (transitively)."""
    return integrity.model_sources(ROOT, model_name, folder)


def derivation_hash(model_name: str, folder: Path | None = None) -> str:
    """What a derivation depends on (runtime/integrity.py holds the one definition, so that
    the runtime can tell a stale package without SymPy)."""
    return integrity.derivation_hash(ROOT, model_name, tool_versions(), folder)


def stored(name: str, cache: Path | None = None, refresh: bool = False,
           folder: Path | None = None) -> Derivation:
    """The derivation of model ``name``: loaded from the cache when its inputs are unchanged
    (about a second for sympy's import and the unpickling), else (or with ``refresh``)
    derived and stored. Each entry records its model name and derivation hash; one that does
    not match what is asked for (a file copied under another name) is derived again, with a
    note on stderr.

    ``folder`` is the models folder of a model kept outside the repository (what
    ``python -m derive --models DIR`` was given): ``stored("my_robot", folder="~/robots")``.

        from derive.derivation import stored
        dv = stored("wmr"); dv.M_red, dv.families[0].decoupling, dv.families[0].det
    """
    from derive.models import load

    folder = None if folder is None else Path(folder).expanduser()
    store = CACHE if cache is None else Path(cache)
    digest = derivation_hash(name, folder)
    path = store / f"{name}-{digest}.pickle"
    if path.is_file() and not refresh:
        dv, why = _load_entry(path, name, digest)
        if dv is not None:
            return dv
        print(f"derive: note: {path.name} in {store} {why}; deriving {name} again",
              file=sys.stderr)
    dv = derive(load(name, folder))
    store.mkdir(parents=True, exist_ok=True)
    for old in store.glob(f"{name}-*.pickle"):
        old.unlink(missing_ok=True)
    data = pickle.dumps({"model": name, "derivation_hash": digest, "derivation": dv},
                        protocol=pickle.HIGHEST_PROTOCOL)
    part = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        part.write_bytes(data)
        os.replace(part, path)
    except OSError:  # a full or read-only cache only costs the next run a derivation
        part.unlink(missing_ok=True)
    # Unpickling re-evaluates (e.g. (r**2 + 2)/2 -> r**2/2 + 1): emit from the stored form
    # in both cases so a fresh and a cached derivation give the same bytes.
    return pickle.loads(data)["derivation"]


def _load_entry(path: Path, name: str, digest: str) -> tuple[Derivation | None, str]:
    """A cache entry's derivation if it says it is model ``name`` at ``digest`` (and is
    one), else ``(None, why)``: an entry copied under another name or hash is never used."""
    try:
        entry = pickle.loads(path.read_bytes())
    except Exception:  # noqa: BLE001 - a truncated or foreign file: derive again
        return None, "is unreadable"
    if not isinstance(entry, dict) or not isinstance(entry.get("derivation"), Derivation):
        return None, "is not a stored derivation of this version"
    if entry.get("model") != name or entry["derivation"].model.name != name:
        return None, f"holds model {entry.get('model')!r}, not {name!r}"
    if entry.get("derivation_hash") != digest:
        return None, "was stored for other inputs (its hash differs)"
    return entry["derivation"], ""
