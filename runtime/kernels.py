"""Access to the generated kernel packages ``generated/<model>/``.

The runtime never derives anything: it imports the checked-in kernels (DESIGN.md, "Generated
model package contract"). ``load("wmr")`` returns the module whose functions are the kernels
listed in ``docs/kernels.md``; ``manifest("wmr")`` returns ``manifest.json`` as a dict.

Both first verify the package once per process (:func:`verify`, runtime/integrity.py): a file
edited by hand (its content does not match the hash in its header, or the manifest's hash
in ``__init__.py``) is a one-line :class:`~runtime.config.ScenarioError` saying to run
``make derive``; a package derived from other inputs than the model file and engine in
``derive/`` now (a model file edited since) gets one warning on stderr saying the same.
"""

from __future__ import annotations

import functools
import importlib
import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

from runtime import integrity
from runtime.config import ScenarioError

__all__ = ["BACKENDS", "known_models", "load", "manifest", "verify"]

#: Backends the runtime knows about: "numpy" (kernels.py), "c" (the kernels.c extension,
#: runtime/cbackend.py) and "auto" (c where built, else numpy with one notice).
BACKENDS = ("auto", "numpy", "c")

_GENERATED = Path(__file__).resolve().parent.parent / "generated"


def _generated_dirs() -> list[Path]:
    """Folders of the ``generated`` package (its ``__path__``; the repo's folder first)."""
    dirs = [_GENERATED]
    try:
        pkg = importlib.import_module("generated")
        dirs += [Path(d) for d in getattr(pkg, "__path__", [])]
    except ImportError:
        pass
    out: list[Path] = []
    for d in dirs:
        if d.is_dir() and d.resolve() not in [o.resolve() for o in out]:
            out.append(d)
    return out


def _model_dir(model: str) -> Path | None:
    for d in _generated_dirs():
        if (d / model / "kernels.py").is_file():
            return d / model
    return None


def known_models() -> list[str]:
    """Names of the generated model packages present (folders with a ``kernels.py``)."""
    names = {p.name for d in _generated_dirs() for p in d.iterdir() if (p / "kernels.py").is_file()}
    return sorted(names)


#: Models whose package passed :func:`_check_model` in this process (a sweep builds
#: thousands of setups: one folder scan and one verification per model, not per setup).
_CHECKED: set[str] = set()


def _check_model(model: str) -> None:
    if model in _CHECKED:
        return
    if model not in known_models():
        known = ", ".join(known_models()) or "none (run `make derive`)"
        raise ScenarioError(f"model = {model!r}: unknown model (known: {known})")
    verify(model)
    _CHECKED.add(model)


@functools.cache
def _verified(model_dir: Path) -> None:
    bad = integrity.problems(model_dir)
    if bad:
        more = f" (and {len(bad) - 1} more)" if len(bad) > 1 else ""
        raise ScenarioError(f"{bad[0]}{more}: run {integrity.rederive_command(model_dir)} to "
                            f"regenerate generated/{model_dir.name}")
    if integrity.stale(model_dir):
        src = integrity.model_file(model_dir) or f"derive/models/{model_dir.name}.py"
        print(f"nhgen: warning: generated/{model_dir.name} was derived from other inputs than "
              f"those there now ({src} or the engine changed): run "
              f"{integrity.rederive_command(model_dir)}; using the kernels as generated",
              file=sys.stderr)


def verify(model: str) -> None:
    """Check the generated package of ``model`` (once per process while it passes).

    Raises
    ------
    ScenarioError
        If a file is edited by hand or corrupt (one line naming it and saying to run
        ``make derive``); a stale package only warns on stderr.
    """
    d = _package_dir(model) or _model_dir(model)
    if d is not None:
        _verified(d.resolve())


def _package_dir(model: str) -> Path | None:
    """Folder the import system takes ``generated.<model>`` from (it is not executed)."""
    try:
        spec = importlib.util.find_spec(f"generated.{model}")
    except (ImportError, ValueError):
        return None
    locations = list(spec.submodule_search_locations or []) if spec is not None else []
    return Path(locations[0]) if locations else None


@functools.cache
def load(model: str, backend: str = "numpy") -> ModuleType:
    """Import the generated kernels of ``model``.

    Parameters
    ----------
    model : str
        Model name, e.g. ``"wmr"`` (a folder ``generated/<model>/``).
    backend : {"numpy", "c", "auto"}
        Kernel implementation: ``"c"`` and ``"auto"`` give the compiled kernels where they
        are built (runtime/cbackend.py), else the NumPy ones after one notice on stderr.

    Returns
    -------
    module
        The kernel module: ``PARAMS``, ``DEFAULTS``, ``FAMILIES``, ``KERNELS`` and one
        function per kernel.

    Raises
    ------
    ScenarioError
        For an unknown model (the message lists the known ones) or an unavailable backend.
    """
    if backend not in BACKENDS:
        raise ScenarioError(f"backend = {backend!r}: unknown backend (known: auto, numpy, c)")
    _check_model(model)
    if backend in ("c", "auto"):
        from runtime import cbackend

        ok, reason = cbackend.available(model)
        if ok:
            return cbackend.load(model)
        cbackend.notice(model, reason)  # once per process, then the NumPy kernels
    pkg = importlib.import_module(f"generated.{model}")
    if hasattr(pkg, "forward_dynamics"):
        return pkg
    return importlib.import_module(f"generated.{model}.kernels")


@functools.cache
def _manifest(model: str) -> dict[str, Any]:
    d = _model_dir(model)
    path = d / "manifest.json" if d is not None else _GENERATED / model / "manifest.json"
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text())
    except ValueError as exc:
        raise ScenarioError(f"{path}: corrupt manifest ({exc}): run `make derive`") from None


def manifest(model: str) -> dict[str, Any]:
    """The model's ``manifest.json`` as a dict (``{}`` if the package ships none).

    Parsed once per process and shared: read it, do not modify it.

    Parameters
    ----------
    model : str
        Model name.
    """
    _check_model(model)
    return _manifest(model)
