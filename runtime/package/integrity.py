"""Generated code that is what it says (issue 13, item 3): content hashes and staleness.

Every emitted file of ``generated/<model>/`` except ``manifest.json`` starts with a header whose
last line is ``content: sha256:<hex>``, the hash of the text after the header
(derive/emit/render.py, ``header``); ``__init__.py`` records the manifest's hash as
``MANIFEST_SHA256``. :func:`problems` checks them (a few hundred kB of sha256: ~1 ms), so a
hand-edited ``kernels.py``, ``kernels.c`` or ``manifest.json`` is caught when the runtime loads
the package (:mod:`runtime.package.kernels`), before the C build (:mod:`runtime.package.cbuild`)
and by ``make derive``, which re-derives such a package (:func:`up_to_date`). :func:`stale` says
whether the model file or the engine changed since the package was derived (the inputs hash of
its header recomputed from ``derive/``, with the tool versions the header names; only where the
package sits in a source tree next to ``derive/``).

Standard library only: the runtime never imports SymPy or ``derive``.
"""

from __future__ import annotations

import ast
import hashlib
import json
import re
import shlex
from pathlib import Path

__all__ = ["FILES", "derivation_hash", "file_problem", "inputs_hash", "model_file",
           "model_sources", "problems", "rederive_command", "source_digest", "stale",
           "up_to_date"]

#: Files of a generated package checked by :func:`problems` (those present).
FILES = ("__init__.py", "kernels.py", "kernels.c", "kernels.h", "equations.tex",
         "manifest.json")
_CONTENT = re.compile(rb"^[#/%]+ content:  sha256:([0-9a-f]{64})\n", re.M)
_INPUTS = re.compile(rb"^[#/%]+ inputs:   sha256:([0-9a-f]{64})\n", re.M)
_TOOLS = re.compile(rb"^[#/%]+ tools:    (.*)\n", re.M)
_MANIFEST_HASH = re.compile(rb'^MANIFEST_SHA256 = "([0-9a-f]{64})"', re.M)
_HEADER_LINES = 6
#: The source tree this runtime belongs to (it holds derive/ in a checkout).
_TREE = Path(__file__).resolve().parents[2]


def _rel(path: Path) -> str:
    parts = Path(path).parts
    return "/".join(parts[-3:]) if len(parts) >= 3 else str(path)


def file_problem(path: Path, manifest_sha256: str | None = None) -> str | None:
    """Why a generated file is not what its header says (None if it is).

    Parameters
    ----------
    path : Path
        A file with a generated header, or ``manifest.json``.
    manifest_sha256 : str, optional
        The manifest's recorded hash (from ``__init__.py``); without it a manifest is only
        checked to be JSON.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        return f"{_rel(path)}: cannot read ({exc.strerror})"
    if path.name == "manifest.json":
        if manifest_sha256 is not None and hashlib.sha256(raw).hexdigest() != manifest_sha256:
            return f"{_rel(path)}: edited or corrupt (its sha256 is not the one in __init__.py)"
        try:
            json.loads(raw)
        except ValueError as exc:
            return f"{_rel(path)}: corrupt JSON ({exc})"
        return None
    head = raw.split(b"\n", _HEADER_LINES)
    m = _CONTENT.search(b"\n".join(head[:_HEADER_LINES]) + b"\n")
    if m is None or len(head) <= _HEADER_LINES:
        return f"{_rel(path)}: no generated header (content hash) at the top"
    if hashlib.sha256(head[_HEADER_LINES]).hexdigest() != m.group(1).decode():
        return f"{_rel(path)}: edited by hand (content does not match the hash in its header)"
    return None


def problems(model_dir: Path, files: tuple[str, ...] = FILES) -> list[str]:
    """One line per file of ``model_dir`` that fails :func:`file_problem` (missing kernels.py
    or manifest.json count; other absent files are skipped)."""
    model_dir = Path(model_dir)
    out: list[str] = []
    man_hash = None
    init = model_dir / "__init__.py"
    if init.is_file():
        m = _MANIFEST_HASH.search(init.read_bytes())
        man_hash = m.group(1).decode() if m else None
    for name in files:
        path = model_dir / name
        if not path.is_file():
            if name in ("kernels.py", "manifest.json"):
                out.append(f"{_rel(path)}: missing")
            continue
        why = file_problem(path, man_hash)
        if why:
            out.append(why)
    return out


def source_digest(root: Path, paths, extra: str = "") -> str:
    """sha256 of ``extra`` and the files' paths (relative to ``root`` where inside it, else
    the file name alone, so that a packaged URDF hashes alike on every machine, whether the
    environment it is installed in lies inside the tree or not) and bytes, in sorted order."""
    root = Path(root).resolve()
    h = hashlib.sha256(extra.encode())
    for path in sorted({Path(p).resolve() for p in paths}):
        inside = path.is_relative_to(root) and "site-packages" not in path.parts
        rel = path.relative_to(root) if inside else Path(path.name)
        h.update(rel.as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def _urdf_files(models: Path, name: str) -> list[Path]:
    """A URDF file a model names by a string ending in .urdf: derive/models/urdf/<name>, or
    robots/<name> of the example-robot-data package (derive/urdf, packaged)."""
    local = models / "urdf" / Path(name).name
    if local.is_file():
        return [local]
    try:
        import importlib.metadata

        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return []
    return [Path(dist.locate_file(f)) for f in dist.files or ()
            if str(f).endswith(f"/robots/{name}")]


def model_sources(root: Path, model: str, folder: Path | None = None) -> list[Path]:
    """The model file (``<root>/derive/models/<model>.py`` or ``<folder>/<model>.py``), the
    files of derive/models/parts/ it imports, transitively, read from its import statements,
    and for a model imported from a URDF (it imports derive.urdf) the importer's code and
    the URDF files it names."""
    models = Path(root) / "derive" / "models"
    todo, seen = [(models if folder is None else Path(folder)) / f"{model}.py"], []
    extra: list[Path] = []
    while todo:
        path = todo.pop()
        if path in seen or not path.is_file():
            continue
        seen.append(path)
        try:
            tree = ast.parse(path.read_bytes(), filename=str(path))
        except SyntaxError:  # the model's import reports it, naming the file and line
            continue
        for node in ast.walk(tree):
            mods = ([a.name for a in node.names] if isinstance(node, ast.Import)
                    else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            todo += [models / "parts" / (mod.rsplit(".", 1)[1] + ".py") for mod in mods
                     if mod.startswith("derive.models.parts.")]
            if any(mod == "derive.urdf" or mod.startswith("derive.urdf.") for mod in mods):
                extra += sorted((Path(root) / "derive" / "urdf").glob("*.py"))
            if isinstance(node, ast.Constant) and isinstance(node.value, str) \
                    and node.value.endswith(".urdf"):
                extra += _urdf_files(models, node.value)
    return seen + [p for p in dict.fromkeys(extra) if p not in seen]


def derivation_hash(root: Path, model: str, tools: str, folder: Path | None = None) -> str:
    """What a derivation depends on: the model file, the parts it imports, the spec and the
    mechanics code, and the tool versions. Other model files do not enter."""
    derive_dir = Path(root) / "derive"
    engine = [derive_dir / f for f in ("spec.py", "errors.py", "derivation.py")]
    engine += (derive_dir / "mechanics").glob("*.py")
    return source_digest(root, [*model_sources(root, model, folder), *engine], tools)


def inputs_hash(root: Path, model: str, tools: str, folder: Path | None = None) -> str:
    """What ``generated/<model>/`` depends on (the ``inputs`` line of every header): the
    derivation hash, the emitters and the templates. The one definition: derive uses it too."""
    emit = Path(root) / "derive" / "emit"
    return source_digest(root, [*emit.glob("*.py"), *(emit / "templates").glob("*.jinja")],
                         tools + derivation_hash(root, model, tools, folder))


def model_file(model_dir: Path) -> Path | None:
    """The model file of an external package (``manifest.json``'s ``model_file``, recorded by
    ``python -m derive --models DIR``); None for the repository's own models."""
    try:
        recorded = json.loads((Path(model_dir) / "manifest.json").read_text()).get("model_file")
    except (OSError, ValueError, AttributeError):
        return None
    return Path(recorded) if isinstance(recorded, str) else None


def in_generated(out: Path) -> bool:
    """Whether ``out`` is a folder named generated/ (a tree's, or one that joins the
    ``generated`` package): its packages are regenerated by ``make derive`` and run on C."""
    return Path(out).name == "generated"


def derive_command(name: str, models: Path | None, out: Path) -> str:
    """The command that derives package ``name`` of the model folder ``models`` (None: the
    repository's derive/models/) into ``out``: ``make derive`` for a repository model in a
    tree's generated/ (this one's, or a copy), else ``python -m derive`` with ``--models``,
    ``--model`` and ``--out`` as needed. Headers (derive) and messages (runtime) both say it."""
    here = in_generated(out)
    if models is None and here:
        return "make derive"
    words = ["python", "-m", "derive"]
    if models is not None:
        words += ["--models", str(Path(models).resolve())]
    words += ["--model", name]
    if not here:
        words += ["--out", str(Path(out).resolve())]
    return shlex.join(words)


def rederive_command(model_dir: Path) -> str:
    """The command that derives this package again where it lies (what its headers say),
    in backquotes: :func:`derive_command` of its recorded model file's folder."""
    model_dir = Path(model_dir)
    external = model_file(model_dir)
    models = None if external is None else external.parent
    return f"`{derive_command(model_dir.name, models, model_dir.parent)}`"


def stale(model_dir: Path) -> bool:
    """True if ``model_dir`` (``<root>/generated/<model>``) was derived from other inputs
    than ``<root>/derive`` holds now (False where there is no such source tree). A package
    written elsewhere (``python -m derive --out DIR``) is checked against the source tree of
    this runtime; an external model's inputs are its recorded model file's
    (:func:`model_file`)."""
    model_dir = Path(model_dir)
    root = model_dir.parent.parent
    model = model_dir.name
    external = model_file(model_dir)
    folder = None if external is None else external.parent
    if not (root / "derive" / "models").is_dir():
        root = _TREE  # a package written elsewhere (--out DIR): the engine beside this runtime
    if not (root / "derive" / "models").is_dir():
        return False
    if not ((root / "derive" / "models" / f"{model}.py") if folder is None
            else external).is_file():
        return False
    try:
        with (model_dir / "kernels.py").open("rb") as fh:
            head = b"".join(fh.readline() for _ in range(_HEADER_LINES))
    except OSError:
        return False
    recorded, tools = _INPUTS.search(head), _TOOLS.search(head)
    if recorded is None or tools is None:
        return False
    return inputs_hash(root, model, tools.group(1).decode(), folder) != \
        recorded.group(1).decode()


def up_to_date(model_dir: Path, digest: str) -> bool:
    """What ``python -m derive`` may skip: the manifest's ``inputs_hash`` is ``digest`` and
    every file passes :func:`problems` (a hand-edited package is derived again)."""
    try:
        recorded = json.loads((Path(model_dir) / "manifest.json").read_text())["inputs_hash"]
    except (OSError, ValueError, KeyError, TypeError):
        return False
    return recorded == digest and not problems(model_dir)
