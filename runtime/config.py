"""Scenario files: loading and validation.

A scenario is a TOML file (DESIGN.md, "Runtime and scenarios"). This module turns a file into
a plain ``dict`` and offers small schema helpers that every experiment uses to check its
tables. Every error is a :class:`ScenarioError` whose message names the full dotted key and
the offending value, e.g. ``plant.params.m_c = -1.0: must be positive``, so the command line
can print it as one line and exit with code 2 before any output is written.

Typical use inside an experiment::

    table = check_table(scenario, {
        "kind": Field(str),
        "title": Field(str),
        "duration": Field(float, bound="positive"),
        "gain": Field(float, required=False, default=1.0),
    }, where="")
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import tomllib

__all__ = [
    "ScenarioError",
    "Field",
    "Table",
    "load_scenario",
    "check_table",
    "check_value",
    "check_params",
    "check_bound",
    "check_body",
    "dotted",
]


class ScenarioError(ValueError):
    """A scenario file that cannot be run: unknown file, bad TOML, unknown key, bad value.

    The message is one line and names the dotted key (and value) at fault.
    """


def dotted(where: str, key: str | int) -> str:
    """Join a table path and a key: ``dotted("plant.params", "m_c") == "plant.params.m_c"``."""
    if isinstance(key, int):
        return f"{where}[{key}]"
    return f"{where}.{key}" if where else str(key)


def load_scenario(path: str | Path) -> dict[str, Any]:
    """Read a scenario TOML file.

    Parameters
    ----------
    path : str or Path
        The scenario file.

    Returns
    -------
    dict
        The parsed TOML document (no validation beyond TOML syntax).

    Raises
    ------
    ScenarioError
        If the file does not exist, is a folder, cannot be read, is not UTF-8 text (binary,
        UTF-16) or is not valid TOML; the message (one line) names the file.
    """
    p = Path(path)
    if str(path) == "-":
        raise ScenarioError("-: reading a scenario from standard input is not supported; give "
                            "a .toml file (`python -m runtime.sim --list` lists them)")
    if p.exists() and not p.is_dir() and not p.is_file():
        raise ScenarioError(f"{p}: not a regular file (a pipe, socket or device); give a "
                            ".toml scenario file")
    if p.is_dir():
        raise ScenarioError(f"{p}: is a folder, not a scenario file (give a .toml file; "
                            "`python -m runtime.sim --list` lists them)")
    if not p.is_file():
        raise ScenarioError(f"{p}: no such scenario file")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise ScenarioError(f"{p}: cannot read: {exc.strerror}") from None
    if raw[:2] in (b"\xff\xfe", b"\xfe\xff") or b"\x00" in raw:
        what = "UTF-16 text" if raw[:2] in (b"\xff\xfe", b"\xfe\xff") else "binary data"
        raise ScenarioError(f"{p}: not a TOML scenario ({what}; save it as UTF-8 text)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{p}: not UTF-8 text (byte {exc.start}: "
                            f"{raw[exc.start:exc.start + 1]!r}); save it as UTF-8") from None
    try:
        return tomllib.loads(text.removeprefix("\ufeff"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{p}: invalid TOML: {' '.join(str(exc).split())}") from None


# ----------------------------------------------------------------------------------------
# Schema helpers
# ----------------------------------------------------------------------------------------

_BOUNDS = ("positive", "nonnegative", "any")
#: No scenario number is larger in magnitude (SI units): beyond it the models overflow.
MAX_MAGNITUDE = 1e12


@dataclass(frozen=True)
class Field:
    """One key of a table.

    Parameters
    ----------
    type : type or tuple of types
        ``float`` accepts ints too (converted to float); ``int`` rejects floats and bools;
        ``bool`` accepts only ``true``/``false``; ``str``; ``list`` (any TOML array);
        ``dict`` (a sub-table, returned as is unless ``schema`` is given).
    required : bool
        A missing required key is an error; a missing optional key gets ``default``.
    default : object
        Value used when an optional key is absent.
    bound : {"positive", "nonnegative", "any"} or None
        Sign bound for numbers (and for every element of a numeric list).
    choices : sequence, optional
        Allowed values (for strings).
    length : int, optional
        Required length of a list.
    schema : Mapping[str, Field], optional
        For ``dict`` fields, the sub-table schema (checked recursively).
    item : Field, optional
        For ``list`` fields, the schema of each element.
    check : callable, optional
        Extra check ``check(value) -> str | None``; a returned string is the complaint.
    doc : str
        One-line meaning (for error messages and documentation).
    """

    type: type | tuple[type, ...]
    required: bool = True
    default: Any = None
    bound: str | None = None
    choices: Sequence[Any] | None = None
    length: int | None = None
    schema: Mapping[str, Field] | None = None
    item: Field | None = None
    check: Callable[[Any], str | None] | None = None
    doc: str = ""

    def __post_init__(self) -> None:
        if self.bound is not None and self.bound not in _BOUNDS:
            raise ValueError(f"bound must be one of {_BOUNDS}, not {self.bound!r}")


Table = Mapping[str, Field]

#: The [controller] table of the task-space computed-torque experiments (crack sealing,
#: task lines): x''* = x_d'' + Kv (x_d' - x') + Kp (x_d - x) (paper 001, eq. 26) on the
#: controller's model, and the error bound of the reported settling time.
TASK_CONTROLLER: Table = {
    "kp": Field(float, bound="positive", doc="Kp [1/s^2] (eq. 26)"),
    "kv": Field(float, bound="positive", doc="Kv [1/s] (eq. 26)"),
    "params": Field(dict, required=False, default=None,
                    doc="the controller's model parameters (default: the plant's)"),
    "error_bound": Field(float, required=False, default=1e-4, bound="positive",
                         doc="error bound for the reported settling time [m]"),
}


def _fmt(value: Any) -> str:
    """Render a value as the TOML-ish literal a user wrote."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, dict):
        return "{...}"
    return repr(value)


def check_bound(key: str, value: float, bound: str | None) -> None:
    """Raise ScenarioError unless ``value`` is finite, at most :data:`MAX_MAGNITUDE` in
    magnitude, and satisfies ``bound``.

    Parameters
    ----------
    key : str
        Full dotted key for the message.
    value : float
        The number to check.
    bound : {"positive", "nonnegative", "any"} or None
    """
    if not math.isfinite(value):
        raise ScenarioError(f"{key} = {_fmt(value)}: must be a finite number")
    if abs(value) > MAX_MAGNITUDE:
        raise ScenarioError(f"{key} = {_fmt(value)}: must be at most {MAX_MAGNITUDE:g} in "
                            "magnitude (SI units)")
    if bound == "positive" and not value > 0:
        raise ScenarioError(f"{key} = {_fmt(value)}: must be positive")
    if bound == "nonnegative" and not value >= 0:
        raise ScenarioError(f"{key} = {_fmt(value)}: must be nonnegative")


def _type_name(t: type | tuple[type, ...]) -> str:
    names = {float: "a number", int: "an integer", bool: "true or false", str: "a string",
             list: "an array", dict: "a table"}
    ts = t if isinstance(t, tuple) else (t,)
    return " or ".join(names.get(x, x.__name__) for x in ts)


def check_value(key: str, value: Any, spec: Field) -> Any:
    """Check and normalise one value against a :class:`Field`.

    Parameters
    ----------
    key : str
        Full dotted key (used in messages).
    value : object
        The value read from TOML.
    spec : Field

    Returns
    -------
    object
        The value, with ints converted to float for ``float`` fields and sub-tables and
        list elements checked recursively.
    """
    types = spec.type if isinstance(spec.type, tuple) else (spec.type,)
    out: Any = None
    ok = False
    for t in types:
        if t is float and isinstance(value, int | float) and not isinstance(value, bool):
            out, ok = float(value), True
        elif t is int and isinstance(value, int) and not isinstance(value, bool):
            out, ok = value, True
        elif t is bool and isinstance(value, bool):
            out, ok = value, True
        elif t is str and isinstance(value, str):
            out, ok = value, True
        elif t is list and isinstance(value, list):
            out, ok = value, True
        elif t is dict and isinstance(value, dict):
            out, ok = value, True
        if ok:
            break
    if not ok:
        raise ScenarioError(f"{key} = {_fmt(value)}: must be {_type_name(spec.type)}")
    if isinstance(out, float | int) and not isinstance(out, bool):
        check_bound(key, float(out), spec.bound)
    if spec.choices is not None and out not in spec.choices:
        allowed = ", ".join(_fmt(c) for c in spec.choices)
        raise ScenarioError(f"{key} = {_fmt(out)}: must be one of {allowed}")
    if isinstance(out, list):
        if spec.length is not None and len(out) != spec.length:
            raise ScenarioError(
                f"{key} = {_fmt(out)}: must have {spec.length} elements, not {len(out)}")
        if spec.item is not None:
            out = [check_value(dotted(key, i), v, spec.item) for i, v in enumerate(out)]
        elif spec.bound is not None:
            out = [check_value(dotted(key, i), v, Field(float, bound=spec.bound))
                   for i, v in enumerate(out)]
    if isinstance(out, dict) and spec.schema is not None:
        out = check_table(out, spec.schema, key)
    if spec.check is not None:
        complaint = spec.check(out)
        if complaint:
            raise ScenarioError(f"{key} = {_fmt(value)}: {complaint}")
    return out


def check_table(table: Mapping[str, Any], schema: Table, where: str = "") -> dict[str, Any]:
    """Validate a table against a schema.

    Parameters
    ----------
    table : Mapping
        The TOML table.
    schema : Mapping[str, Field]
        Allowed keys.
    where : str
        Dotted path of the table (``""`` for the top level), used in messages.

    Returns
    -------
    dict
        A new dict with every schema key present (defaults filled in) and values normalised.

    Raises
    ------
    ScenarioError
        For an unknown key (``path.key: unknown key (allowed: ...)``), a missing required
        key (``path.key: missing``) or a bad value (``path.key = value: reason``).
    """
    if not isinstance(table, Mapping):
        raise ScenarioError(f"{where or 'scenario'} = {_fmt(table)}: must be a table")
    for key in table:
        if key not in schema:
            allowed = ", ".join(schema) or "none"
            raise ScenarioError(f"{dotted(where, key)}: unknown key (allowed: {allowed})")
    out: dict[str, Any] = {}
    for key, spec in schema.items():
        full = dotted(where, key)
        if key not in table:
            if spec.required:
                what = f" ({spec.doc})" if spec.doc else ""
                raise ScenarioError(f"{full}: missing required key{what}")
            if spec.schema is not None and isinstance(spec.default, Mapping):
                out[key] = check_table(spec.default, spec.schema, full)  # fill sub-defaults
            else:
                out[key] = spec.default
            continue
        out[key] = check_value(full, table[key], spec)
    return out


def check_params(
    values: Mapping[str, Any] | None,
    kernels: ModuleType,
    where: str,
    manifest: Mapping[str, Any] | None = None,
) -> np.ndarray:
    """Validate model parameters and return the full parameter vector ``p``.

    Parameters
    ----------
    values : Mapping or None
        Overrides ``{name: value}`` from the scenario; missing names keep their defaults.
    kernels : module
        The generated kernel module (provides ``PARAMS`` and ``DEFAULTS``).
    where : str
        Dotted path of the table, e.g. ``"plant.params"``.
    manifest : Mapping, optional
        ``generated/<model>/manifest.json`` contents; each ``params`` entry's ``bound``
        (positive, nonnegative, any) is enforced. Without it every value must be finite.

    Returns
    -------
    numpy.ndarray, shape (len(PARAMS),)
        Parameters ordered as ``kernels.PARAMS``.
    """
    names = tuple(kernels.PARAMS)
    p = np.array(kernels.DEFAULTS, dtype=float).copy()
    bounds: dict[str, str] = {}
    if manifest is not None:
        for entry in manifest.get("params", []):
            if isinstance(entry, Mapping) and "name" in entry:
                bounds[entry["name"]] = str(entry.get("bound", "any"))
    values = dict(values or {})
    model = getattr(kernels, "MODEL", "?")
    for key, value in values.items():
        if key not in names:
            raise ScenarioError(
                f"{dotted(where, key)}: unknown parameter of model '{model}' "
                f"(known: {', '.join(names)})")
        p[names.index(key)] = check_value(
            dotted(where, key), value, Field(float, bound=bounds.get(key, "any")))
    return p


#: M' counts as positive definite when its smallest eigenvalue exceeds this fraction of its
#: largest (the models' defaults keep it far above: their smallest ratio at a named
#: configuration is 4.2e-4, clmm "stretched"; round-off of a singular M' is ~1e-16).
PD_RATIO = 1e-12


#: (model, backend, parameter bytes) whose M' passed at the named configurations.
_NAMED_OK: set[tuple[str, str, bytes]] = set()


def _reduced_mass_problem(K: ModuleType, p: np.ndarray, q: np.ndarray) -> str | None:
    """Why M'(q) = S^T M S is not positive definite (None if it is): not finite, or its
    smallest eigenvalue at most :data:`PD_RATIO` times its largest."""
    with np.errstate(all="ignore"):
        Mr = np.asarray(K.reduced_mass_matrix(np.ascontiguousarray(q, dtype=float),
                                              np.ascontiguousarray(p, dtype=float)), float)
    if not np.all(np.isfinite(Mr)):
        return "is not finite"
    ev = np.linalg.eigvalsh(0.5 * (Mr + Mr.T))
    if ev[0] > PD_RATIO * max(abs(ev[-1]), 1e-300):
        return None
    return f"has eigenvalue {ev[0]:.3g}" if ev[0] < 0 else \
        f"is singular (smallest eigenvalue {ev[0]:.3g} of largest {ev[-1]:.3g})"


def check_body(
    K: ModuleType,
    p: np.ndarray,
    where: str,
    values: Mapping[str, Any] | None,
    start: np.ndarray | None = None,
    manifest: Mapping[str, Any] | None = None,
) -> None:
    """Refuse parameters that make the body impossible: the reduced mass matrix
    M'(q) = S^T M(q) S of the generated kernels (``reduced_mass_matrix``) must be positive
    definite (kinetic energy eta^T M' eta / 2 > 0 for every motion) at the scenario's start
    posture ``start`` and at the model's named configurations (``manifest["configurations"]``).

    Checked numerically; the model file's defaults are checked by derive, so a failure names
    the scenario's overrides ``values`` at fault: those that, set back to their default alone,
    make M' positive definite again (all of them if none does).

    Raises
    ------
    ScenarioError
        One line: the parameter(s) and values, where M' fails, and the fix.
    """
    if not hasattr(K, "reduced_mass_matrix"):
        return
    places: list[tuple[str, np.ndarray]] = []
    if start is not None:
        places.append(("at the scenario's start", np.asarray(start, float)))
    named = (getattr(K, "MODEL", ""), getattr(K, "BACKEND", ""), np.asarray(p, float).tobytes())
    if named not in _NAMED_OK:  # a sweep builds thousands of setups with a few parameter sets
        for name, q in ((manifest or {}).get("configurations") or {}).items():
            q = np.asarray(q, float)
            if q.shape == (len(K.COORDINATES),):
                places.append((f"at the model's configuration {name!r}", q))
    for label, q in places:
        why = _reduced_mass_problem(K, p, q)
        if why is None:
            continue
        names = tuple(K.PARAMS)
        given = [k for k in (values or {}) if k in names]
        defaults = np.asarray(K.DEFAULTS, float)
        culprits = []
        for key in given:
            trial = np.array(p, float)
            trial[names.index(key)] = defaults[names.index(key)]
            if _reduced_mass_problem(K, trial, q) is None:
                culprits.append(key)
        blamed = culprits or given
        what = (", ".join(f"{dotted(where, k)} = {float(p[names.index(k)]):g}" for k in blamed)
                if blamed else f"{where} (the model's defaults)")
        raise ScenarioError(
            f"{what}: not a physical body: the reduced mass matrix M' {why} {label} (it must "
            "be positive definite: positive masses, inertia tensors positive definite with "
            "each principal moment at most the sum of the other two); change "
            + ("this value" if len(blamed) == 1 else "these values"))
    _NAMED_OK.add(named)
