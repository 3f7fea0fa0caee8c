"""python -m derive: derive every model and write generated/<model>/ (skips unchanged models).

A model is derived again only when its own inputs changed (its file, the parts it imports, the
mechanics code); a template or printer change re-emits from the stored derivation
(.cache/derive/). All models are derived before any is written: a ModelError writes nothing.

    python -m derive                 derive all models whose inputs changed
    python -m derive --model wmr     only one model (repeatable)
    python -m derive --force         ignore the inputs hash and the stored derivations
    python -m derive --check         regenerate into a scratch folder, fail on any difference
    python -m derive --models DIR    model files from DIR instead of derive/models/
    python -m derive --out DIR       write the packages into DIR (default generated/)

``--out`` follows the rules of ``runtime.sim --out`` (runtime/output.py): a new folder, an
empty one or an earlier output of ``python -m derive`` (a generated ``__init__.py`` and model
packages with a ``manifest.json``); a symlink is followed, a dangling one, a file, the current
folder or a folder of other files is refused in one line (exit 2) before anything is derived;
an unwritable folder too. Two runs writing one folder: the second is refused. A write that
fails on the way (disk full) is one line, exit 1, with the earlier packages intact.

A model kept outside the repository (``--models DIR``) lands in ``--out`` like any other
(default the repository's ``generated/``); its manifest records its model file
(``model_file``), so the runtime's stale check, ``make derive MODELS=DIR`` and the error
messages know where it lives. Its C kernels are built right after it is written.
"""

from __future__ import annotations

import argparse
import filecmp
import fnmatch
import json
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

from derive.build import build_all
from derive.emit.render import ROOT, environment, header
from derive.errors import ModelError
from derive.models import NAMES, discover
from runtime.output import OutputError, check_destination, claim, probe_writable, write_error


def _clean_temporaries(out: Path) -> None:
    """Temporary package folders of a killed ``python -m derive`` (``.<model>.tmp-<pid>-*``)
    are removed; a package set aside (``...-old``) with none in its place is put back."""
    from runtime.output import _alive

    for p in out.glob(".*.tmp-*"):
        m = re.match(r"^\.([A-Za-z_]\w*)\.tmp-(\d+)-(old)?", p.name)
        if m and p.is_dir() and not _alive(int(m.group(2))):
            if m.group(3) and not (out / m.group(1)).exists():  # killed between two renames
                os.replace(p, out / m.group(1))
            else:
                shutil.rmtree(p, ignore_errors=True)


def write_model(name: str, out: Path, files: dict[str, str]) -> bool:
    """Replace out/<name>/ atomically by ``files``, keeping a built C extension when kernels.c
    and kernels.h are unchanged; returns whether one was built but is now stale (to rebuild,
    so that the model stays runnable). A failed write removes its temporary folder and leaves
    the earlier package as it was."""
    target = out / name
    old = target.with_name(f".{name}.tmp-{os.getpid()}-old")
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.tmp-{os.getpid()}-", dir=out))
    try:
        umask = os.umask(0)
        os.umask(umask)
        tmp.chmod(0o777 & ~umask)  # mkdtemp's 0700 would otherwise stay on the renamed package
        for fname, text in sorted(files.items()):
            (tmp / fname).write_text(text)
        built = sorted(target.glob("_ckernels*")) if target.exists() else []
        same_c = all((target / f).is_file() and (target / f).read_text() == files.get(f)
                     for f in ("kernels.c", "kernels.h"))
        if built and same_c:
            for path in built:
                shutil.copy2(path, tmp / path.name)
        if target.exists():
            os.replace(target, old)
        os.replace(tmp, target)
    except BaseException:
        if old.exists() and not target.exists():  # failed between the two renames
            os.replace(old, target)
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    shutil.rmtree(old, ignore_errors=True)
    return bool(built) and not same_c


def write_package_init(out: Path) -> None:
    """``out/__init__.py``: the repository's models in generated/ (a fixed list, so an external
    package beside them does not change it), every package elsewhere."""
    if out.resolve() == (ROOT / "generated").resolve():
        models = [n for n in NAMES if (out / n / "manifest.json").is_file()] or list(NAMES)
    else:
        models = sorted(p.parent.name for p in out.glob("*/manifest.json"))
    body = environment().get_template("package_init.py.jinja").render(models=models)
    text = header("#", "(all)", "package_init.py.jinja", "-", body) + body
    path = out / "__init__.py"
    if not path.exists() or path.read_text() != text:
        part = out / f".__init__.py.{os.getpid()}.tmp"
        try:
            part.write_text(text)
            os.replace(part, path)
        finally:
            part.unlink(missing_ok=True)


def is_generated_root(folder: Path) -> bool:
    """True if ``folder`` holds only what ``python -m derive`` writes: a generated
    ``__init__.py``, model packages (a ``manifest.json`` with an ``inputs_hash``), caches and
    its own temporary folders."""
    for p in Path(folder).iterdir():
        if p.name == "__pycache__" or re.match(r"^\.[A-Za-z_]\w*(\.tmp-\d+-|-\w{8}$)",
                                                 p.name):
            continue  # our temporary folders (and those of versions before issue 22)
        if p.name == "__init__.py" and p.is_file():
            if not p.read_bytes().startswith(b"# GENERATED FILE - DO NOT EDIT."):
                return False
            continue
        try:
            if p.is_symlink() or not p.is_dir() or "inputs_hash" not in json.loads(
                    (p / "manifest.json").read_text()):
                return False
        except (OSError, ValueError, TypeError):
            return False
    return True


def check_out(out: Path) -> Path:
    """The ``--out`` folder resolved, or a one-line OutputError (see the module docstring)."""
    dest = check_destination(out, "--out") if not Path(out).is_dir() or not \
        is_generated_root(out) else Path(out).expanduser().resolve()
    if dest.is_dir() and not is_generated_root(dest):
        raise OutputError(f"--out {out}: folder exists and is not an output of python -m derive "
                          "(it holds other files); give a new folder or an earlier output")
    probe_writable(dest if dest.is_dir() else dest.parent, f"--out {out}")
    return dest


#: Build artefacts next to the generated sources (the C extensions of runtime/cbuild.py):
#: git-ignored and never compared.
ARTEFACTS = ("_ckernels*", ".*.tmp")


def _emitted(root: Path) -> set[Path]:
    return {p.relative_to(root) for p in root.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts
            and not any(fnmatch.fnmatch(p.name, pat) for pat in ARTEFACTS)}


def compare(a: Path, b: Path) -> list[str]:
    """Relative paths that differ between two trees (missing on either side or other bytes)."""
    diffs = []
    files_a = _emitted(a)
    files_b = _emitted(b)
    for rel in sorted(files_a ^ files_b):
        diffs.append(f"{rel}: only in {'generated' if rel in files_a else 'fresh derivation'}")
    for rel in sorted(files_a & files_b):
        if not filecmp.cmp(a / rel, b / rel, shallow=False):
            diffs.append(f"{rel}: content differs")
    return diffs


def derive_all(names: list[str], out: Path, force: bool, folder: Path | None = None) -> int:
    """Derive models (:func:`derive.build.build_all`), then write them all: a model error
    leaves out/ untouched (exit 2, its one-line message)."""
    results: dict[str, tuple[str, dict | None, str]] = {}
    errors: list[str] = []
    for name, result, exc in build_all(names, out, force, folder):
        if isinstance(exc, ModelError):
            errors += [f"error: {line}" for line in exc.lines]  # one per problem
        elif exc is not None:  # an engine bug: one line, not a traceback
            errors.append(f"error: model '{name}': derivation failed: "
                          f"{type(exc).__name__}: {exc}")
        else:
            results[name] = result
            if result[1] is None:
                print(f"{name}: {result[2]}", flush=True)
    if errors:
        print("\n".join(errors), file=sys.stderr)  # one line per failing model; none written
        return 2
    out.mkdir(parents=True, exist_ok=True)
    _clean_temporaries(out)
    rebuild, fresh = [], []
    for name in names:
        _, files, what = results[name]
        if files is not None:
            print(f"{name}: {what}", flush=True)
            if write_model(name, out, files):
                rebuild.append(name)
            elif folder is not None:  # an external model: its C build follows its derivation
                fresh.append(name)
    if rebuild or fresh:  # the runtime's builder (no SymPy), one process per core
        from runtime import cbuild

        cbuild.build_all(out, names=rebuild + fresh, force=True)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", action="append", help="model to derive (repeatable; default all)")
    ap.add_argument("--models", type=Path, default=None, metavar="DIR",
                    help="folder of model files (default derive/models/)")
    ap.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder")
    ap.add_argument("--force", action="store_true",
                    help="derive even if inputs are unchanged (no stored derivation)")
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a scratch folder and compare with --out")
    args = ap.parse_args(argv)
    if args.models is not None and not args.models.is_dir():
        print(f"error: --models {args.models}: no such folder", file=sys.stderr)
        return 2
    known = discover(args.models)
    if not known:
        print(f"error: --models {args.models}: no model files (<name>.py defining MODEL) in it",
              file=sys.stderr)
        return 2
    unknown = sorted(set(args.model or ()) - set(known))
    if unknown:
        print(f"error: unknown model(s) {', '.join(unknown)}; known: {', '.join(known)} (a "
              "model is a file <name>.py in the models folder defining MODEL)", file=sys.stderr)
        return 2
    names = sorted(set(args.model or known))
    if args.check:
        with tempfile.TemporaryDirectory() as scratch:
            fresh = Path(scratch)
            if derive_all(names, fresh, force=True, folder=args.models):
                return 2
            write_package_init(fresh)
            diffs = compare(args.out, fresh)
        if diffs:
            print("generated/ differs from a fresh derivation:\n  " + "\n  ".join(diffs)
                  + "\nRun `make derive` and commit the result.", file=sys.stderr)
            return 1
        print("generated/ is up to date")
        return 0
    t0 = time.perf_counter()
    try:
        out = check_out(args.out)
        with claim(out, "--out"):
            status = derive_all(names, out, args.force, args.models)
            if status:
                return status
            write_package_init(out)
    except OutputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # disk full, read-only on the way: the earlier packages are intact
        print(f"error: {write_error(exc, args.out)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\ninterrupted: nothing more written (packages already replaced are complete)",
              file=sys.stderr)
        return 130
    print(f"done in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
