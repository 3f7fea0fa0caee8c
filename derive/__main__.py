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
    python -m derive --timeout S     stop after S seconds (exit 124, nothing written)
    python -m derive --replace       let a --models DIR model replace a package of another file

Each stage of each model is printed on stderr as it starts and with its time as it ends
(``derive: ur5: dynamics ...`` / ``derive: ur5: dynamics 12.3 s``), a stage expected to be
long with its estimate (derive/progress.py). Ctrl-C (exit 130) or ``--timeout`` stops every
worker at once; as nothing is written before every model is derived, nothing is half-written.

``--out`` follows the rules of ``runtime.sim --out`` (runtime/output.py): a new folder, an
empty one or an earlier output of ``python -m derive`` (a generated ``__init__.py`` and model
packages with a ``manifest.json``); a symlink is followed, a dangling one, a file, the current
folder or a folder of other files is refused in one line (exit 2) before anything is derived;
an unwritable folder too. Two runs writing one folder: the second is refused. A write that
fails on the way (disk full) is one line, exit 1, with the earlier packages intact.

A model kept outside the repository (``--models DIR``) lands in ``--out`` like any other
(default the repository's ``generated/``); its manifest records its model file
(``model_file``), so the runtime's stale check, ``make derive MODELS=DIR`` and the error
messages know where it lives, and every file's header names that file and the command that
regenerates the package. Its C kernels are built right after it is written. It never
replaces a package derived from another model file (a repository model's of the same name
above all) unless ``--replace`` is given: one line, exit 2, before anything is derived.
"""

from __future__ import annotations

import argparse
import contextlib
import filecmp
import fnmatch
import json
import math
import os
import re
import shutil
import signal
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

try:  # SymPy loads here for about a second: a Ctrl-C then is one line too, not a traceback
    from derive.build import Timeout, build_all
    from derive.derivation import CACHE, CacheError, check_cache
    from derive.emit.render import ROOT, environment, header
    from derive.errors import ModelError
    from derive.models import FOLDER, NAMES, discover, source
    from derive.progress import remember, say
    from runtime.output import (
        OutputError,
        check_destination,
        claim,
        probe_writable,
        write_error,
    )
    from runtime.package import integrity
    from runtime.package.integrity import model_file
except KeyboardInterrupt:
    sys.stderr.write("derive: interrupted while starting: nothing derived, nothing written\n")
    raise SystemExit(130) from None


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


#: Build artefacts next to the generated sources (the C extensions of runtime/package/cbuild.py):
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


def regenerate_command(name: str, folder: Path | None, out: Path) -> str:
    """The command that regenerates package ``name`` as it is being written now (named in
    every header and the report): runtime.package.integrity.derive_command, ``--models`` only for a
    folder other than derive/models/."""
    outside = folder is not None and Path(folder).resolve() != FOLDER
    return integrity.derive_command(name, folder if outside else None, out)


def collisions(names: list[str], folder: Path | None, out: Path) -> list[str]:
    """One line per model of ``--models DIR`` that would replace a package of ``out`` derived
    from another model file (a repository model's above all: generated/wmr from another
    wmr.py), which only ``--replace`` allows (issue 30)."""
    if folder is None or Path(folder).resolve() == FOLDER:
        return []
    lines = []
    repo = Path(out).resolve() == (ROOT / "generated").resolve()
    for name in names:
        mine = source(name, folder).resolve()
        target = Path(out) / name
        if repo and name in NAMES:
            theirs = f"the repository's model derive/models/{name}.py"
        elif (target / "manifest.json").is_file():
            recorded = model_file(target)
            if recorded is None:
                theirs = f"the repository's model derive/models/{name}.py"
            elif recorded.resolve() == mine:
                continue
            else:
                theirs = str(recorded)
        else:
            continue
        lines.append(f"error: --models {folder}: {name}.py would replace {target}/, derived "
                     f"from {theirs}; rename the file and its name=, write it elsewhere with "
                     "--out DIR, or pass --replace to replace it")
    return lines


def derive_all(names: list[str], out: Path, force: bool, folder: Path | None = None,
               command_out: Path | None = None, timeout: float | None = None,
               build_c: bool = True) -> int:
    """Derive models (:func:`derive.build.build_all`), then write them all: a model error
    leaves out/ untouched (exit 2, its one-line message). ``command_out`` is the folder the
    headers' regeneration command names (default ``out``; ``--check`` derives into a scratch
    folder for ``--out``); past ``timeout`` seconds a :class:`derive.build.Timeout`."""
    results: dict[str, tuple] = {}
    errors: list[str] = []
    target = out if command_out is None else command_out
    command = {name: regenerate_command(name, folder, target) for name in names}
    deadline = None if timeout is None else time.monotonic() + timeout
    with _alarm(timeout if len(names) == 1 else None):
        for name, result, exc in build_all(names, out, force, folder, command, deadline):
            if isinstance(exc, ModelError):
                errors += [f"error: {line}" for line in exc.lines]  # one per problem
            elif exc is not None:  # an engine bug: one line, not a traceback
                errors.append(f"error: model '{name}': derivation failed: "
                              f"{type(exc).__name__}: {exc}")
            else:
                results[name] = result
                if result[1] is None:
                    print(f"{name}: {result[2]}", flush=True)
    for name, (_, files, _, timing) in sorted(results.items()):
        if files is not None:
            remember(CACHE, name, timing.get("size"), timing.get("stages", {}))
    if errors:
        say("\n".join(errors))  # one line per failing model; none written
        return 2
    out.mkdir(parents=True, exist_ok=True)
    _clean_temporaries(out)
    rebuild, fresh = [], []
    for name in names:
        _, files, what, _ = results[name]
        if files is not None:
            print(f"{name}: {what}", flush=True)
            if write_model(name, out, files):
                rebuild.append(name)
            elif folder is not None:  # an external model: its C build follows its derivation
                fresh.append(name)
    if build_c and (rebuild or fresh) and not integrity.in_generated(out.resolve()):
        # runtime/package/kernels.py runs a package outside the generated package on NumPy: a
        # C build there (minutes for a 13-coordinate robot) would never be loaded
        say(f"derive: no C build for {out}: a package outside a generated/ folder runs on the "
            "NumPy kernels")
    elif build_c and (rebuild or fresh):  # the runtime's builder (no SymPy), one per core
        from runtime.package import cbuild

        say(f"derive: C build of {', '.join(rebuild + fresh)} ...")
        t0 = time.perf_counter()
        cbuild.build_all(out, names=rebuild + fresh, force=True)
        say(f"derive: C build {time.perf_counter() - t0:.1f} s")
    return 0


@contextlib.contextmanager
def _alarm(seconds: float | None) -> Iterator[None]:
    """Raise :class:`derive.build.Timeout` in this (main) thread after ``seconds`` (None:
    never): the in-process derivation of one model stops wherever SymPy is."""
    if seconds is None or not hasattr(signal, "setitimer"):
        yield
        return

    def ring(signum, frame):
        raise Timeout

    before = signal.signal(signal.SIGALRM, ring)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, before)


def _positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds > 0 "
                                         "(e.g. --timeout 600)")
    return value


def check_compare(out: Path, fresh: Path, names: list[str], every: bool) -> list[str]:
    """The differences between ``out`` and a fresh derivation of ``names``: their packages,
    and when every model was derived (``every``) the package ``__init__.py`` and packages of
    models that no longer exist."""
    diffs = []
    for name in names:
        if not (out / name).is_dir():
            diffs.append(f"{name}/: only in fresh derivation")
            continue
        diffs += [f"{name}/{d}" for d in compare(out / name, fresh / name)]
    if every:
        init = "__init__.py"
        if not (out / init).is_file() or not filecmp.cmp(out / init, fresh / init,
                                                          shallow=False):
            diffs.append(f"{init}: content differs")
        diffs += [f"{p.parent.name}/: only in generated"
                  for p in sorted(out.glob("*/manifest.json")) if p.parent.name not in names]
    return diffs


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
    ap.add_argument("--replace", action="store_true",
                    help="let a model of --models DIR replace a package of --out derived from "
                         "another model file (a repository model's of the same name)")
    ap.add_argument("--timeout", type=_positive_seconds, default=None, metavar="S",
                    help="stop after S seconds of deriving and emitting (exit 124, nothing "
                         "written)")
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
    try:
        check_cache()
    except CacheError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.replace and not args.check:
        clash = collisions(names, args.models, args.out)
        if clash:
            print("\n".join(clash), file=sys.stderr)
            return 2
    t0 = time.perf_counter()
    try:
        if args.check:
            return _check(args, names, every=not args.model)
        out = check_out(args.out)
        with claim(out, "--out"):
            status = derive_all(names, out, args.force, args.models, timeout=args.timeout)
            if status:
                return status
            write_package_init(out)
    except OutputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # disk full, read-only on the way: the earlier packages are intact
        print(f"error: {write_error(exc, args.out)}", file=sys.stderr)
        return 1
    except Timeout:
        print(f"\nerror: --timeout {args.timeout:g} s reached before the derivation was done; "
              "stopped, nothing written (give more time, or derive fewer models with "
              "--model)", file=sys.stderr)
        return 124
    except KeyboardInterrupt:
        print("\ninterrupted: stopped, nothing more written (packages already replaced are "
              "complete)", file=sys.stderr)
        return 130
    print(f"done in {time.perf_counter() - t0:.1f} s")
    return 0


def _check(args, names: list[str], every: bool) -> int:
    """``--check``: the named models (all by default) derived afresh into a scratch folder and
    compared with ``--out``, package by package."""
    with tempfile.TemporaryDirectory() as scratch:
        fresh = Path(scratch)
        if derive_all(names, fresh, force=True, folder=args.models, command_out=args.out,
                      timeout=args.timeout, build_c=False):
            return 2
        if every:
            write_package_init(fresh)
        diffs = check_compare(args.out, fresh, names, every)
    if diffs:
        print(f"{args.out} differs from a fresh derivation:\n  " + "\n  ".join(diffs)
              + "\nRun `make derive` and commit the result.", file=sys.stderr)
        return 1
    print(f"{args.out} is up to date ({', '.join(names)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
