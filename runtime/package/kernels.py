"""Access to the generated kernel packages ``generated/<model>/``.

The runtime never derives anything: it imports the checked-in kernels (DESIGN.md, "Generated
model package contract"). ``load("wmr")`` returns the module whose functions are the kernels
listed in ``docs/kernels.md``; ``manifest("wmr")`` returns ``manifest.json`` as a dict.

Both first verify the package once per process (:func:`verify`, runtime/package/integrity.py): a
file edited by hand (its content does not match the hash in its header, or the manifest's hash
in ``__init__.py``) is a one-line :class:`~runtime.config.ScenarioError` saying to run ``make
derive``; a package derived from other inputs than the model file and engine in ``derive/`` now
(a model file edited since) gets one warning on stderr saying the same.

Packages from anywhere (issue 29, item 2): ``python -m derive --out DIR`` writes
``DIR/<model>/``; ``load("wmr", folder=DIR)`` imports it (under a private module name, so
it never shadows ``generated.wmr``), checked like a repository package, its staleness
against the model file it records or else this checkout's ``derive/``. A scenario names the
folder with the top-level key ``packages = "DIR"`` (relative to the scenario file;
runtime/sim.py calls :func:`use_folder`): its packages are then found first by name.
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

from runtime.config import ScenarioError
from runtime.package import integrity

__all__ = ["BACKENDS", "folder_models", "known_models", "load", "manifest", "use_folder",
           "verify"]

#: Backends the runtime knows about: "numpy" (kernels.py), "c" (the kernels.c extension,
#: runtime/package/cbackend.py) and "auto" (c where built, else numpy with one notice).
BACKENDS = ("auto", "numpy", "c")

_GENERATED = Path(__file__).resolve().parents[2] / "generated"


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


#: Package folders named by scenarios (:func:`use_folder`), searched before generated/.
_FOLDERS: list[Path] = []


def folder_models(folder: Path) -> list[str]:
    """Names of the model packages in ``folder`` (sub-folders with a ``kernels.py``)."""
    folder = Path(folder)
    return sorted(p.name for p in folder.iterdir() if (p / "kernels.py").is_file()) \
        if folder.is_dir() else []


def use_folder(folder: Path | str, key: str = "packages") -> Path:
    """Search ``folder`` (what ``python -m derive --out`` wrote) for packages first.

    Raises
    ------
    ScenarioError
        If it is not a folder of model packages (``key`` names the setting in the message).
    """
    path = Path(folder).expanduser().resolve()
    if not path.is_dir():
        raise ScenarioError(f"{key} = {str(folder)!r}: no such folder (give the folder "
                            "`python -m derive --out DIR` wrote)")
    if not folder_models(path):
        raise ScenarioError(f"{key} = {str(folder)!r}: holds no model package (no "
                            "<model>/kernels.py); derive one there with `python -m derive "
                            f"--model NAME --out {folder}`")
    if path not in _FOLDERS:
        _FOLDERS.insert(0, path)
        _CHECKED.clear()
    return path


def scenario_packages(scenario: dict[str, Any], path: Path | str) -> Path | None:
    """The scenario's top-level ``packages`` key (removed from ``scenario``): a folder
    ``python -m derive --out`` wrote, relative to the scenario file's folder, searched first
    for its models (:func:`use_folder`); None without the key."""
    if "packages" not in scenario:
        return None
    value = scenario.pop("packages")
    if not isinstance(value, str) or not value:
        raise ScenarioError(f"packages = {value!r}: must be a folder path (a string), the "
                            "folder `python -m derive --out DIR` wrote")
    folder = Path(value).expanduser()
    if not folder.is_absolute():
        folder = Path(path).resolve().parent / folder
    return use_folder(folder, key="packages")


def _model_dir(model: str, folder: Path | None = None) -> Path | None:
    for d in ([folder] if folder is not None else [*_FOLDERS, *_generated_dirs()]):
        if (d / model / "kernels.py").is_file():
            return d / model
    return None


def _external(d: Path) -> bool:
    """Whether the package folder ``d`` is outside the ``generated`` package."""
    return d.parent.resolve() not in [g.resolve() for g in _generated_dirs()]


def known_models() -> list[str]:
    """Names of the generated model packages present (folders with a ``kernels.py``),
    those of the folders given to :func:`use_folder` included."""
    names = {n for d in [*_FOLDERS, *_generated_dirs()] for n in folder_models(d)}
    return sorted(names)


#: Models whose package passed :func:`_check_model` in this process, with its folder (a
#: sweep builds thousands of setups: one folder scan and one verification per model).
_CHECKED: dict[str, Path] = {}


def _check_model(model: str, folder: Path | None = None) -> Path:
    """The package folder of ``model`` (in ``folder`` if given), verified."""
    if folder is not None:
        d = _model_dir(model, folder)
        if d is None:
            known = ", ".join(folder_models(folder)) or "none"
            raise ScenarioError(f"model = {model!r}: no package {model}/ in {folder} (it "
                                f"has: {known}); derive it with `python -m derive --model "
                                f"{model} --out {folder}`")
        _verified(d.resolve())
        return d
    if model not in _CHECKED:
        if model not in known_models():
            known = ", ".join(known_models()) or "none (run `make derive`)"
            raise ScenarioError(f"model = {model!r}: unknown model (known: {known})")
        verify(model)
        d = _model_dir(model)
        assert d is not None
        _CHECKED[model] = d
    return _CHECKED[model]


def _shown(model_dir: Path) -> str:
    """How messages name a package: generated/<model>, or its folder when elsewhere."""
    return str(model_dir) if _external(model_dir) else f"generated/{model_dir.name}"


@functools.cache
def _verified(model_dir: Path) -> None:
    bad = integrity.problems(model_dir)
    if bad:
        more = f" (and {len(bad) - 1} more)" if len(bad) > 1 else ""
        raise ScenarioError(f"{bad[0]}{more}: run {integrity.rederive_command(model_dir)} to "
                            f"regenerate {_shown(model_dir)}")
    if integrity.stale(model_dir):
        src = integrity.model_file(model_dir) or f"derive/models/{model_dir.name}.py"
        print(f"nhgen: warning: {_shown(model_dir)} was derived from other inputs than "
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
    d = _model_dir(model)
    if d is None or not _external(d):
        d = _package_dir(model) or d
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


def _import_external(d: Path) -> ModuleType:
    """The package folder ``d`` imported under a private name (``nhgen_package_<hash>_<model>``)
    so that it never shadows or is shadowed by ``generated.<model>``."""
    name = f"nhgen_package_{hashlib.sha256(str(d).encode()).hexdigest()[:12]}_{d.name}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, d / "__init__.py",
                                                  submodule_search_locations=[str(d)])
    if spec is None or spec.loader is None:
        raise ScenarioError(f"{d}: not an importable package (no __init__.py): derive it "
                            f"again with `python -m derive --model {d.name} --out {d.parent}`")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    try:
        spec.loader.exec_module(mod)
    except BaseException:
        del sys.modules[name]
        raise
    return mod


def load(model: str, backend: str = "numpy", folder: Path | str | None = None) -> ModuleType:
    """Import the generated kernels of ``model``.

    Parameters
    ----------
    model : str
        Model name, e.g. ``"wmr"`` (a folder ``generated/<model>/``).
    backend : {"numpy", "c", "auto"}
        Kernel implementation: ``"c"`` and ``"auto"`` give the compiled kernels where they
        are built (runtime/package/cbackend.py), else the NumPy ones after one notice on stderr.
        A package outside ``generated/`` runs on the NumPy kernels (with the notice).
    folder : path, optional
        A folder ``python -m derive --out`` wrote: the package ``<folder>/<model>/``.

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
    where = None if folder is None else Path(folder).expanduser().resolve()
    return _load(model, backend, _check_model(model, where).resolve())


@functools.cache
def _load(model: str, backend: str, d: Path) -> ModuleType:
    external = _external(d)
    if backend in ("c", "auto"):
        from runtime.package import cbackend

        ok, reason = ((False, f"{d} is outside generated/ (its C kernels are not loaded)")
                      if external else cbackend.available(model))
        if ok:
            return cbackend.load(model)
        cbackend.notice(model, reason, how="derived into generated/ (`make derive MODELS=` "
                        "the folder of its model file), it runs on C" if external else None)
    pkg = _import_external(d) if external else importlib.import_module(f"generated.{model}")
    if hasattr(pkg, "forward_dynamics"):
        return pkg
    return (sys.modules.get(f"{pkg.__name__}.kernels")
            or importlib.import_module(f"{pkg.__name__}.kernels"))


@functools.cache
def _manifest(model: str, d: Path | None) -> dict[str, Any]:
    path = d / "manifest.json" if d is not None else _GENERATED / model / "manifest.json"
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text())
    except ValueError as exc:
        raise ScenarioError(f"{path}: corrupt manifest ({exc}): run `make derive`") from None


def manifest(model: str, folder: Path | str | None = None) -> dict[str, Any]:
    """The model's ``manifest.json`` as a dict (``{}`` if the package ships none).

    Parsed once per process and shared: read it, do not modify it.

    Parameters
    ----------
    model : str
        Model name.
    folder : path, optional
        As for :func:`load`.
    """
    where = None if folder is None else Path(folder).expanduser().resolve()
    return _manifest(model, _check_model(model, where).resolve())
