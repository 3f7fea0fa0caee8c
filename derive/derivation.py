"""The whole derivation of one model: spec in, every symbolic result out; and its store.

:func:`derive` does no file I/O; :func:`stored` keeps one pickled Derivation per model in
``.cache/derive/`` keyed on :func:`derivation_hash` (model file, parts, spec and mechanics).
"""

from __future__ import annotations

import os
import pickle
import sys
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
from derive.progress import Progress
from derive.spec import Model
from runtime.package import integrity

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
    #: Named intermediates (symbol, value), in order, that M, V, G, M', V', G', T and U read
    #: when the dynamics come from the kinematic tree (derive/mechanics/tree/); () otherwise
    definitions: tuple = ()
    #: How each identity was proven (checks.proof records: A S = 0, rank S = m, M'
    #: symmetric and positive definite), symbolically or by evaluation at random points
    proofs: tuple[dict, ...] = ()
    #: S' eta (n,) when S's dependent rows are named values of ``definitions`` (a linear
    #: solve, constraints.named_null_space); None: S is printed and differentiated as it is
    null_space_rate: sp.Matrix | None = None

    @property
    def holonomic(self) -> sp.Matrix:
        """f(q), the configuration constraints (0 rows when there are none)."""
        return self.constraints.f if self.constraints is not None else sp.zeros(0, 1)


def derive(model: Model, timings: dict | None = None,
           progress: Progress | None = None) -> Derivation:
    """Derive everything the kernels and the report need, checking the model on the way.

    ``timings``, if given, receives the seconds of each stage: "checks" (declarations, A, S),
    "dynamics" (M, V, E, M', V', T) and "outputs" (every family); ``progress``
    (derive/progress.py) prints each stage as it starts and ends.

    M, V, M', V' come from polynomial arithmetic where the model is in the product form
    (derive/mechanics/polynomial_dynamics.py; a six-joint arm on wheels in seconds), else
    from expressions: lagrangian.py (M, Christoffel V) and reduced.py (M', V' body by
    body), or M' = M, V' = V when q' = eta (S = I). Both routes are checked against each
    other (tests/engine/test_polynomial_dynamics.py).
    """
    prog = progress if progress is not None else Progress(model.name, out=lambda _: None)
    lap = prog.begin
    lap("checks", " (declarations, A, S)")
    checks.check_model(model)
    form = trigform.choose(model)
    with trig_form(form):
        rows = constraints.all_constraints(model)
        A = rows.A
        proofs: list[dict] = []
        named = (constraints.named_null_space(model, A, rows.dependent)
                 if model.tree_dynamics else None)
        if named is not None:  # A_d too large to invert in print: S as a named solve
            S = named.S
            gram_det = constraints.check_named_null_space(model, named, proofs)
        else:
            S = constraints.null_space(model, A, rows.dependent)
            gram_det = constraints.check_null_space(model, A, S, proofs)
        lap("dynamics", " (M, V, M', V', G')")
        angular = spatial.angular_jacobians(model)
        if model.tree_dynamics:  # recursions over the tree, intermediates named
            result = _tree_derivation(model, A, S, gram_det, rows, form, angular, lap, proofs,
                                      named)
            prog.done()
            if timings is not None:
                timings.update({k: prog.record[k] for k in ("checks", "dynamics", "outputs")})
            return result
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
        lap("outputs", " (output families: Phi, det Phi, singular sets)")
        families = tuple(outputs.analyse_family(model, fam, S) for fam in model.outputs)
        prog.done()
    if timings is not None:
        timings.update({k: prog.record[k] for k in ("checks", "dynamics", "outputs")})
    return Derivation(model, M, V, E, A, S, gram_det, M_red, V_red, E_red, T, families,
                      U, G, G_red, rows, form, angular, proofs=tuple(proofs))


def _tree_derivation(model: Model, A, S, gram_det, rows, form, angular, lap,
                     proofs: list[dict], named: constraints.NamedNullSpace | None
                     ) -> Derivation:
    """The Derivation of a model whose dynamics come from its kinematic tree: M, V, G and the
    reduced forms by the recursions of derive/mechanics/tree/dynamics.py, in named
    definitions (no expanded entry; the kernels CSE the definitions with their blocks);
    ``named``: S as a named solve, its definitions first."""
    import dataclasses

    from derive.mechanics.tree import dynamics as tree

    dyn = tree.tree_dynamics(model, S, rate=None if named is None else named.rate)
    if named is not None:
        dyn = dataclasses.replace(dyn, definitions=(*named.definitions, *dyn.definitions))
    tree.check_regular(model, dyn)
    E = lagrangian.input_matrix(model)
    E_red = (S.T * E).applyfunc(canon)
    eta = list(model.eta)
    # T = 1/2 eta^T M' eta in Horner form, sum_j eta_j (M'_jj eta_j / 2 + sum_{k>j} M'_jk
    # eta_k): m (m + 1) / 2 products and no factoring pass (expanded, a 40-joint chain's
    # 820 terms took the emission's longest factoring)
    T = sp.Add(*(eta[j] * sp.Add(dyn.M_red[j, j] * eta[j] / 2,
                                 *(dyn.M_red[j, k] * eta[k] for k in range(j + 1, len(eta))))
                 for j in range(len(eta))))
    lap("outputs", " (output families: Phi, det Phi, singular sets; task: J, drift)")
    families = tuple(outputs.analyse_family(model, fam, S) for fam in model.outputs)
    return Derivation(model, dyn.M, dyn.V, E, A, S, gram_det, dyn.M_red, dyn.V_red, E_red, T,
                      families, dyn.U, dyn.G, dyn.G_red, rows, form, angular,
                      definitions=dyn.definitions, proofs=tuple(proofs),
                      null_space_rate=None if named is None else named.rate)


def tool_versions() -> str:
    """The tools whose versions enter every hash and generated header."""
    return f"sympy {sp.__version__}, jinja2 {jinja2.__version__}, derive {__version__}"


def model_sources(model_name: str, folder: Path | None = None) -> list[Path]:
    """The model file and the parts of derive/models/parts/ it imports (transitively)."""
    return integrity.model_sources(ROOT, model_name, folder)


def derivation_hash(model_name: str, folder: Path | None = None) -> str:
    """What a derivation depends on (runtime/package/integrity.py holds the one definition, so that
    the runtime can tell a stale package without SymPy)."""
    return integrity.derivation_hash(ROOT, model_name, tool_versions(), folder)


class CacheError(ValueError):
    """The derivation store cannot be used (a file where its folder should be)."""


def check_cache(store: Path | None = None) -> Path:
    """The derivation store's folder (``store`` or :data:`CACHE`), or a one-line
    :class:`CacheError` when it, or a folder above it, is something other than a folder."""
    store = CACHE if store is None else Path(store)
    for p in (store, *store.parents):
        if p.exists() or p.is_symlink():
            if not p.is_dir():
                what = "a dangling symlink" if p.is_symlink() and not p.exists() else "a file"
                raise CacheError(f"derivation store {store}: {p} is {what}, not a folder; "
                                 "remove or rename it, or set NHGEN_DERIVE_CACHE to a folder")
            break
    return store


def stored(name: str, cache: Path | None = None, refresh: bool = False,
           folder: Path | None = None, progress: Progress | None = None) -> Derivation:
    """The derivation of model ``name``: loaded from the cache when its inputs are unchanged
    (under a second for a 13-coordinate robot, sympy's import apart: :func:`dumps`), else
    (or with ``refresh``) derived and stored. Each entry records its model name and
    derivation hash; one that does not match what is asked for (a file copied under another
    name) is derived again, with a note on stderr. A store that is a file is a
    :class:`CacheError` (:func:`check_cache`).

    ``folder`` is the models folder of a model kept outside the repository (what
    ``python -m derive --models DIR`` was given): ``stored("my_robot", folder="~/robots")``;
    ``progress`` (derive/progress.py) prints each stage.

        from derive.derivation import stored
        dv = stored("wmr"); dv.M_red, dv.families[0].decoupling, dv.families[0].det
    """
    from derive.models import load, source

    folder = None if folder is None else Path(folder).expanduser()
    store = check_cache(cache)
    prog = progress if progress is not None else Progress(name, out=lambda _: None)
    digest = derivation_hash(name, folder)
    path = store / f"{name}-{digest}.pickle"
    if path.is_file() and not refresh:
        prog.begin("loading the stored derivation")
        dv, why = _load_entry(path, name, digest)
        prog.done()
        if dv is not None:
            return dv
        print(f"derive: note: {path.name} in {store} {why}; deriving {name} again",
              file=sys.stderr)
    prog.begin("importing", f" {_shown(source(name, folder))}")
    model = load(name, folder)
    prog.size = len(model.coordinates)
    dv = derive(model, progress=prog)
    prog.begin("storing the derivation")
    # Unpickling re-evaluates (e.g. (r**2 + 2)/2 -> r**2/2 + 1): emit from the stored form
    # in both cases so a fresh and a cached derivation give the same bytes; that form is
    # stored as it is (dumps), so that loading it need not evaluate anything again.
    dv = pickle.loads(pickle.dumps(dv, protocol=pickle.HIGHEST_PROTOCOL))
    data = dumps({"model": name, "derivation_hash": digest, "derivation": dv})
    try:
        store.mkdir(parents=True, exist_ok=True)
        for old in store.glob(f"{name}-*.pickle"):
            old.unlink(missing_ok=True)
    except OSError:
        pass
    part = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        part.write_bytes(data)
        os.replace(part, path)
    except OSError:  # a full or read-only cache only costs the next run a derivation
        pass
    finally:  # nothing half-written is left (Ctrl-C, --timeout)
        part.unlink(missing_ok=True)
    prog.done()
    return dv


def _shown(path: Path) -> str:
    """A model file as the user knows it: relative to the repository when inside it."""
    path = Path(path).resolve()
    return path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else str(path)


def _rebuilt(cls, args):
    """A sum or product from its stored arguments as they are (already in canonical order):
    no flattening, sorting or collecting again."""
    return cls._from_args(args)


def _unevaluated(cls, args):
    """A power or function value from its stored arguments, not evaluated again."""
    return cls(*args, evaluate=False)


class _Pickler(pickle.Pickler):
    def reducer_override(self, obj):
        cls = type(obj)
        if cls is sp.Add or cls is sp.Mul:
            return _rebuilt, (cls, obj.args)
        if cls is sp.Pow or (isinstance(obj, sp.Function) and cls.__module__.startswith(
                "sympy.functions")):
            return _unevaluated, (cls, obj.args)
        return NotImplemented


def dumps(obj) -> bytes:
    """``pickle.dumps`` of an object holding SymPy expressions that loads them as they are:
    sums, products, powers and function values are rebuilt from their arguments without
    SymPy's evaluation (plain pickle calls ``Add(*args)``, which flattens, sorts and
    collects once more: 25 s for TIAGo's derivation, under a second so). What loads is the
    same tree as what was dumped (``==`` and the printed code alike)."""
    import io

    buf = io.BytesIO()
    _Pickler(buf, protocol=pickle.HIGHEST_PROTOCOL).dump(obj)
    return buf.getvalue()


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
