"""A sweep's specification: the axes, what each sets in the scenario, the member scenarios.

The runs are the Cartesian product of the controller axis and the ``--vary`` axes (in that
order, the last axis varying fastest); run ``run`` is the base scenario with that run's
values set (:func:`apply_values`).

Axis names (``--vary``): ``x0``, ``y0`` (initial wheel-axis centre [m]), ``heading`` (initial
heading [deg]), ``speed`` (desired speed y2d [m/s]; the initial speed follows it unless
``initial_speed`` is varied too), ``initial_speed`` [m/s], ``mass_scale`` (the plant's
masses and inertias times this factor, the controller keeps the nominal model: the model
error of Fig. 11), ``plant.<param>`` (one plant parameter, controller nominal), or any dotted
scenario key (``controller.k1``, ``controller.a1_min``, ...). ``NAME=v1,v2,...`` gives
explicit values. Controller options (one axis): ``baseline`` (no generator, standard
output), ``generator`` (temporary path generator only), ``generator+modified`` (generator
and modified output), ``modified`` (modified output only); default: the scenario's own.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from runtime.config import ScenarioError
from runtime.sweep.tables import SCHEMA_VERSION

__all__ = ["CONTROLLERS", "SweepSpec", "apply_values", "check_overrides", "checked_values",
           "code_hash", "model_hashes", "parse_vary"]

#: Controller option presets of the controller axis: (temporary_path, modified_output).
CONTROLLERS = {
    "baseline": (False, False),
    "generator": (True, False),
    "generator+modified": (True, True),
    "modified": (False, True),
}

_ALIASES = {
    "x0": ("initial", "x"),
    "y0": ("initial", "y"),
    "heading": ("initial", "heading_deg"),
    "heading_deg": ("initial", "heading_deg"),
    "initial_speed": ("initial", "speed"),
}


#: An axis longer than this is validated at its ends, extremes and this many evenly spaced
#: values (each value costs a scenario build, ~1.6 ms: a 10^6-value axis would take minutes).
SAMPLED = 64


def checked_values(vals: list[Any]) -> list[Any]:
    """The values of an axis that are validated before the sweep: all of a short axis; of a
    long one its first, last, smallest and largest values and :data:`SAMPLED` between (a
    value between two valid ones of a numeric axis is valid: every bound is an interval)."""
    if len(vals) <= SAMPLED:
        return list(vals)
    idx = {0, len(vals) - 1, *np.linspace(0, len(vals) - 1, SAMPLED).astype(int).tolist()}
    if all(isinstance(v, float) for v in vals):
        idx |= {int(np.argmin(vals)), int(np.argmax(vals))}
    return [vals[i] for i in sorted(idx)]


def check_overrides(duration: float | None, control_rate: float | None) -> None:
    """``--duration`` and ``--control-rate``: positive, finite, at most the scenario cap; a
    one-line ScenarioError naming the flag."""
    from runtime.config import MAX_MAGNITUDE

    for flag, v in (("--duration", duration), ("--control-rate", control_rate)):
        if v is not None and not (math.isfinite(v) and 0 < v <= MAX_MAGNITUDE):
            raise ScenarioError(f"{flag} {v:g}: must be a positive finite number of at most "
                                f"{MAX_MAGNITUDE:g}")


def parse_vary(text: str) -> tuple[str, list[float]]:
    """``NAME=START:STOP:COUNT`` (linspace) or ``NAME=v1,v2,...`` -> (name, values)."""
    if "=" not in text:
        raise ScenarioError(f"--vary {text!r}: expected NAME=START:STOP:COUNT")
    name, rhs = text.split("=", 1)
    name = name.strip()
    try:
        if ":" in rhs:
            parts = rhs.split(":")
            if len(parts) != 3:
                raise ValueError
            a, b, n = float(parts[0]), float(parts[1]), int(parts[2])
            if n < 1:
                raise ValueError
            vals = [float(v) for v in np.linspace(a, b, n)]
        else:
            vals = [float(v) for v in rhs.split(",") if v.strip()]
            if not vals:
                raise ValueError
    except ValueError:
        raise ScenarioError(f"--vary {text!r}: expected NAME=START:STOP:COUNT with COUNT >= 1 "
                            "or NAME=v1,v2,...") from None
    if ":" in rhs and len(vals) == 1 and float(rhs.split(":")[1]) != vals[0]:
        raise ScenarioError(f"--vary {text!r}: COUNT 1 gives START alone (STOP would be "
                            f"dropped); give COUNT >= 2, or {name}={rhs.split(':')[0]}")
    return name, vals


class SweepSpec:
    """A sweep: base scenario, controller axis, varied axes, chunking.

    Parameters
    ----------
    scenario : dict
        Parsed scenario TOML (kind path_following).
    vary : list of (name, values)
    controllers : list of str or None
        Names from :data:`CONTROLLERS` (None: the scenario's own options only).
    chunk : int
        Runs per chunk.
    duration, control_rate : float, optional
        Override ``[integrator]``.
    backend : str
    """

    def __init__(self, scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
                 controllers: list[str] | None = None, chunk: int = 1000,
                 duration: float | None = None, control_rate: float | None = None,
                 backend: str = "auto"):
        if scenario.get("kind") != "path_following":
            raise ScenarioError(f"kind = {scenario.get('kind')!r}: sweeps need path_following")
        for c in controllers or []:
            if c not in CONTROLLERS:
                raise ScenarioError(f"--controller {c!r}: unknown (known: "
                                    + ", ".join(CONTROLLERS) + ")")
        names = [n for n, _ in vary]
        if len(set(names)) != len(names):
            raise ScenarioError("--vary: an axis is given twice")
        if chunk < 1:
            raise ScenarioError(f"--chunk {chunk}: must be at least 1")
        check_overrides(duration, control_rate)
        sc = copy.deepcopy(scenario)
        sc.pop("expect", None)
        integ = sc.setdefault("integrator", {})
        if duration is not None:
            integ["duration"] = float(duration)
        if control_rate is not None:
            integ["control_rate"] = float(control_rate)
        integ["method"] = "rk4"
        integ["feedback"] = "sampled"
        sc.setdefault("output", {})["figures"] = False
        self._set(sc, [(n, list(map(float, v))) for n, v in vary],
                  list(controllers) if controllers else None, int(chunk), backend)
        # Validate the base scenario, then every axis value (bad keys and non-physical values
        # fail before any cluster starts, blamed on the scenario or on the axis that is at
        # fault): each value once, the other axes at their first value.
        from runtime.experiments.path_following import build

        build(self.scenario, backend)
        first = {n: v[0] for n, v in self.axes()}
        for n, vals in self.axes():
            for v in checked_values(vals):
                try:
                    build(apply_values(self.scenario, {**first, n: v}), backend)
                except ScenarioError as e:
                    raise ScenarioError(f"--vary {n}={v:g}: {e}" if n != "controller"
                                        else f"--controller {v}: {e}") from None

    @classmethod
    def of_task(cls, scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
                controllers: list[str] | None, chunk: int, backend: str) -> SweepSpec:
        """The spec a Dask task receives as plain arguments (checked by the client, not
        again)."""
        spec = cls.__new__(cls)
        spec._set(scenario, vary, controllers, chunk, backend)
        return spec

    def _set(self, scenario: dict[str, Any], vary: list[tuple[str, list[float]]],
             controllers: list[str] | None, chunk: int, backend: str) -> None:
        self.scenario, self.vary, self.controllers, self.chunk = scenario, vary, controllers, chunk
        self.backend = backend
        sizes = [len(v) for _, v in vary]
        self.n_runs = (len(controllers) if controllers else 1) * int(
            np.prod(sizes) if sizes else 1)

    @property
    def n_chunks(self) -> int:
        """Number of chunks."""
        return math.ceil(self.n_runs / self.chunk)

    def digest(self) -> str:
        """Hash of everything that determines the table (12 hex digits): the scenario, the
        axes, the chunking and backend, each model's inputs hash (:func:`model_hashes`:
        a model derived again from an edited model file is another sweep) and the runtime
        code that computes the rows (:func:`code_hash`)."""
        doc = {"v": SCHEMA_VERSION, "scenario": self.scenario, "vary": self.vary,
               "controllers": self.controllers, "chunk": self.chunk, "backend": self.backend,
               "models": model_hashes(self.scenario), "code": code_hash()}
        blob = json.dumps(doc, sort_keys=True, default=str).encode()
        return hashlib.sha256(blob).hexdigest()[:12]

    def axes(self) -> list[tuple[str, list[Any]]]:
        """All axes, controller first."""
        ax: list[tuple[str, list[Any]]] = []
        if self.controllers:
            ax.append(("controller", self.controllers))
        return ax + [(n, v) for n, v in self.vary]  # type: ignore[misc]

    def values(self, run: int) -> dict[str, Any]:
        """The axis values of run ``run``."""
        ax = self.axes()
        out: dict[str, Any] = {}
        rem = run
        for name, vals in reversed(ax):
            out[name] = vals[rem % len(vals)]
            rem //= len(vals)
        return {n: out[n] for n, _ in ax}

    def member_scenario(self, run: int) -> dict[str, Any]:
        """The scenario of run ``run``."""
        return apply_values(self.scenario, self.values(run))

    def chunk_runs(self, index: int) -> list[int]:
        """Run indices of chunk ``index``."""
        return list(range(index * self.chunk, min(self.n_runs, (index + 1) * self.chunk)))


def model_hashes(scenario: dict[str, Any]) -> dict[str, str]:
    """``{model: inputs hash}`` of the models a sweep's runs use (the plant's; the
    controller uses the same model): ``generated/<model>/manifest.json``'s ``inputs_hash``,
    what the package was derived from (model file, engine, emitters, tool versions), or the
    sha256 of the manifest itself where it records none."""
    from runtime.package import kernels

    model = (scenario.get("plant") or {}).get("model", "wmr")
    man = kernels.manifest(model)
    recorded = man.get("inputs_hash")
    if not isinstance(recorded, str):
        recorded = hashlib.sha256(json.dumps(man, sort_keys=True).encode()).hexdigest()
    return {model: recorded}


#: Runtime files that do not compute a sweep's rows (they draw, estimate, talk to the
#: cluster or run other experiments): an edit to them keeps a sweep's chunks valid.
NOT_RESULT_CODE = ("estimate.py", "plots.py", "sim.py", "output.py", "cbuild.py",
                   "crack_sealing", "task_tracking", "experiments/crack_sealing_control.py",
                   "experiments/crack_sealing_plan.py", "experiments/task_line_control.py",
                   "path_following/figures.py", "sweep/__main__.py", "sweep/cli.py",
                   "sweep/cluster.py", "sweep/figures.py", "sweep/quiet_worker.py")


@functools.cache
def code_hash() -> str:
    """sha256 of the runtime's source files that compute a sweep's rows (every
    ``runtime/**/*.py`` but :data:`NOT_RESULT_CODE`): a changed integrator, controller or
    metric is another sweep, never resumed on rows the old code computed."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        if any(rel == x or rel.startswith(x + "/") for x in NOT_RESULT_CODE):
            continue
        h.update(rel.encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


def _copy_tree(value: Any) -> Any:
    """A copy of a scenario tree: new tables and arrays, the (immutable) TOML scalars shared,
    anything else deep-copied (a chunk copies its scenario once per run: deepcopy's memo
    bookkeeping was a third of that)."""
    if isinstance(value, dict):
        return {k: _copy_tree(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copy_tree(v) for v in value]
    if value is None or isinstance(value, str | int | float):
        return value
    return copy.deepcopy(value)


def apply_values(scenario: dict[str, Any], values: dict[str, Any]) -> dict[str, Any]:
    """A copy of ``scenario`` with a run's axis values set."""
    sc = _copy_tree(scenario)
    ctl = sc.setdefault("controller", {})
    for name, v in values.items():
        if name == "controller":
            ctl["temporary_path"], ctl["modified_output"] = CONTROLLERS[v]
        elif name in _ALIASES:
            a, b = _ALIASES[name]
            sc.setdefault(a, {})[b] = float(v)
        elif name == "speed":
            ctl["speed"] = float(v)
            if "initial_speed" not in values:
                sc.setdefault("initial", {})["speed"] = float(v)
        elif name == "mass_scale":
            _nominal_controller(sc)
            pp = sc["plant"].setdefault("params", {})
            defaults = _defaults(sc)
            for pn in _mass_params(sc):  # the model's masses and inertias (its bodies)
                pp[pn] = float(pp.get(pn, defaults[pn])) * float(v)
        elif name.startswith("plant.") and name.count(".") == 1:
            _nominal_controller(sc)
            sc["plant"].setdefault("params", {})[name.split(".", 1)[1]] = float(v)
        elif "." in name:
            keys = name.split(".")
            d = sc
            for k in keys[:-1]:
                d = d.setdefault(k, {})
            d[keys[-1]] = float(v)
        else:
            raise ScenarioError(f"--vary {name}: unknown axis (x0, y0, heading, speed, "
                                "initial_speed, mass_scale, plant.<param>, or a dotted key)")
    return sc


def _defaults(sc: dict[str, Any]) -> dict[str, float]:
    from runtime.package import kernels

    K = kernels.load(sc.get("plant", {}).get("model", "wmr"), "numpy")
    return dict(zip(K.PARAMS, map(float, K.DEFAULTS), strict=True))


def _mass_params(sc: dict[str, Any]) -> list[str]:
    from runtime.package import kernels

    return list(kernels.manifest(sc.get("plant", {}).get("model", "wmr"))["mass_params"])


def _nominal_controller(sc: dict[str, Any]) -> None:
    """Freeze the controller's model at the plant's current parameters before a change."""
    ctl = sc.setdefault("controller", {})
    if ctl.get("params") is None:
        ctl["params"] = dict(sc.setdefault("plant", {}).get("params") or {})
    sc["plant"].setdefault("params", {})
