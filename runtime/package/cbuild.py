"""Build the generated C kernels into Python extensions with cffi (API mode).

``python -m runtime.package.cbuild [--model NAME] [--force] [--quiet]`` compiles
``generated/<model>/kernels.c`` into ``generated/<model>/_ckernels.<EXT_SUFFIX>`` (a build
artefact: git-ignored, skipped by ``python -m derive --check``). It runs on ``make derive``
and on ``pip install`` (``setup.py``), never at import time: :mod:`runtime.package.cbackend` only
loads what was built and falls back to the NumPy kernels when there is nothing (or only a
stale build) to load.

A build is up to date when the extension's embedded ``nhgen_source_hash()`` equals the
sha256 of the current ``kernels.c`` and ``kernels.h``; only then is it skipped. Sources
edited by hand (content not matching their header's hash, runtime/package/integrity.py) are not
compiled. ``main`` (what ``make derive`` runs) exits 1 with the compiler's first error when
a compiler exists and a build fails; with no compiler it exits 0 after the NumPy-fallback
notice.

Flags are portable (no ``-march=native``): ``-O3 -std=c99 -fno-math-errno
-fno-trapping-math -ffp-contract=off``; the batched entry points carry their own
AVX-512/AVX2/baseline clones (GNU ``target_clones``) where the platform has ifunc.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import importlib.machinery
import os
import re
import shlex
import shutil
import sys
import sysconfig
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from runtime.package import integrity

__all__ = ["CFLAGS", "artefact", "build", "build_all", "built_hash", "cdef", "source_hash"]

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
MODULE = "_ckernels"
#: Compiler flags of the shipped build (GCC/Clang syntax; MSVC gets /O2).
CFLAGS = ["-O3", "-std=c99", "-fno-math-errno", "-fno-trapping-math", "-ffp-contract=off", "-g0"]
_MARK = re.compile(rb"nhgen-source-sha256:([0-9a-f]{64})")
_CDEF = re.compile(r"/\* nhgen-cdef-begin.*?\*/(.*?)/\* nhgen-cdef-end \*/", re.S)


def artefact(model_dir: Path) -> Path:
    """Path of the built extension of a model folder (whether or not it exists)."""
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or importlib.machinery.EXTENSION_SUFFIXES[0]
    return Path(model_dir) / f"{MODULE}{suffix}"


def source_hash(model_dir: Path) -> str:
    """sha256 of ``kernels.c`` followed by ``kernels.h`` (what a build must match)."""
    h = hashlib.sha256()
    for name in ("kernels.c", "kernels.h"):
        h.update((Path(model_dir) / name).read_bytes())
    return h.hexdigest()


def cdef(header: str) -> str:
    """The cffi declarations: the text between the cdef markers of ``kernels.h``."""
    m = _CDEF.search(header)
    if m is None:
        raise ValueError("kernels.h has no nhgen-cdef-begin/end block")
    body = m.group(1)
    # Drop preprocessor lines (the include guard of the shared metadata types).
    body = "\n".join(line for line in body.splitlines() if not line.lstrip().startswith("#"))
    return body + "\nconst char *nhgen_source_hash(void);\n"


def built_hash(model_dir: Path) -> str | None:
    """Source hash embedded in the built extension (None if there is none).

    Read from the file's bytes rather than by loading it: a process that loaded one build
    keeps it mapped, and loading is what the runtime does, not the builder.
    """
    path = artefact(model_dir)
    if not path.is_file():
        return None
    m = _MARK.search(path.read_bytes())
    return m.group(1).decode() if m else None


def _compile_args() -> list[str]:
    return ["/O2"] if os.name == "nt" else list(CFLAGS)


def _libraries() -> list[str]:
    """libm linked explicitly (not MSVC: part of its C runtime). Unlinked, the extension's
    libm calls resolve at load time to the oldest symbol versions, on glibc >= 2.35 the
    SVID-compatible wrapper of hypot around the same function (same results, one more call
    per hypot: ~2 % of a path-following sweep)."""
    return [] if os.name == "nt" else ["m"]


#: Start of the reason :func:`build` gives when the extension cannot be written.
CANNOT_WRITE = "C build not written: cannot write"
#: Start of the reason :func:`build` gives when there is no C compiler at all.
NO_COMPILER = "C build failed (no C compiler"


def compiler() -> str | None:
    """The C compiler the build would run (``$CC`` or Python's), None if not found."""
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
    words = shlex.split(cc)
    return shutil.which(words[0]) if words else None


@contextlib.contextmanager
def _captured_output(path: Path) -> Iterator[None]:
    """Send this process's stdout and stderr (file descriptors: the compiler's too) to
    ``path`` for the duration."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    with open(path, "wb") as fh:
        os.dup2(fh.fileno(), 1)
        os.dup2(fh.fileno(), 2)
        try:
            yield
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)


def first_error(log: str) -> str | None:
    """The compiler's first ``error:`` line of a build log (None if there is none)."""
    for line in log.splitlines():
        if "error:" in line or "Error:" in line:
            return " ".join(line.split())[:300]
    return None


def build(model_dir: Path, force: bool = False, target: Path | None = None,
          verbose: bool = False) -> tuple[Path | None, str]:
    """Compile one model's kernels; returns ``(path or None, what happened)``.

    Parameters
    ----------
    model_dir : Path
        ``generated/<model>/`` (with ``kernels.c`` and ``kernels.h``).
    force : bool
        Rebuild even when the existing extension matches the sources.
    target : Path, optional
        Where to put the extension (default: ``artefact(model_dir)``).
    verbose : bool
        Show the compiler's output.

    Returns
    -------
    (Path or None, str)
        The extension and "built" / "up to date", or None and the reason it failed (no
        compiler, cffi missing, compile error); a failure never raises.
    """
    model_dir = Path(model_dir)
    name = model_dir.name
    dest = Path(target) if target is not None else artefact(model_dir)
    if not (model_dir / "kernels.c").is_file():
        return None, (f"{model_dir}/kernels.c not found (run "
                      f"{integrity.rederive_command(model_dir)})")
    edited = integrity.problems(model_dir, ("kernels.c", "kernels.h"))
    if edited:
        return None, (f"C build refused: {edited[0]}; run "
                      f"{integrity.rederive_command(model_dir)} to regenerate it")
    digest = source_hash(model_dir)
    if not force and target is None and built_hash(model_dir) == digest:
        return dest, "up to date"
    try:
        import cffi
    except ImportError:
        return None, "cffi is not installed"
    if os.name != "nt" and compiler() is None:
        cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
        return None, f"{NO_COMPILER}: {cc.split()[0] if cc.split() else cc!r} not found)"
    if not name.isidentifier():
        return None, (f"C build skipped: {name!r} is not a valid model name (a Python "
                      "identifier); rename its model file and derive it again")
    ffi = cffi.FFI()
    try:
        ffi.cdef(cdef((model_dir / "kernels.h").read_text()))
    except Exception as exc:  # noqa: BLE001 - one broken package never blocks the others
        return None, (f"C build failed: kernels.h declarations unusable ({type(exc).__name__}: "
                      f"{' '.join(str(exc).split())[:200]}); re-derive {name}")
    ffi.set_source(
        f"generated.{name}.{MODULE}",
        f'#include "kernels.h"\n'
        f'static const char nhgen_mark[] = "nhgen-source-sha256:{digest}";\n'
        f"const char *nhgen_source_hash(void) {{ return nhgen_mark + 20; }}\n",
        sources=[str(model_dir / "kernels.c")],
        include_dirs=[str(model_dir)],
        extra_compile_args=_compile_args(),
        libraries=_libraries(),
    )
    with tempfile.TemporaryDirectory(prefix=f"nhgen-cbuild-{name}-") as tmp:
        log = Path(tmp) / "build.log"
        try:
            if verbose:
                built = ffi.compile(tmpdir=tmp, verbose=True)
            else:
                with _captured_output(log):
                    built = ffi.compile(tmpdir=tmp, verbose=False)
        except Exception as exc:  # noqa: BLE001 - report, do not fail the install
            first = first_error(log.read_text(errors="replace")) if log.is_file() else None
            detail = first or " ".join(str(exc).split())[:300]
            return None, f"C build failed ({type(exc).__name__}: {detail})"
        part = dest.with_name(f".{dest.name}.{os.getpid()}.tmp")
        try:
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(built, part)
            os.replace(part, dest)  # atomic: a running process keeps the old inode
        except OSError as exc:
            part.unlink(missing_ok=True)
            return None, f"{CANNOT_WRITE} {dest} ({exc.strerror}); make {dest.parent} writable"
    return dest, "built"


def model_dirs(root: Path = GENERATED, names: list[str] | None = None) -> list[Path]:
    """Folders of ``root`` holding a ``kernels.c`` (all, or those in ``names``)."""
    dirs = sorted(p.parent for p in Path(root).glob("*/kernels.c"))
    return [d for d in dirs if names is None or d.name in names]


def _build_one(args: tuple[Path, bool, Path | None]) -> tuple[Path | None, str]:
    return build(*args)


def build_all(root: Path = GENERATED, names: list[str] | None = None, force: bool = False,
              target_root: Path | None = None, log: Callable[[str], object] = print,
              reasons: dict[str, str] | None = None) -> dict[str, Path | None]:
    """Build every model under ``root`` (one process per core); failures are logged (and
    their reasons stored in ``reasons`` if given).

    The processes are ``spawn``-ed, not forked: a fork copies a process whose other threads
    (a Dask worker's, BLAS's) may hold a lock the child then waits on for ever. Spawning costs
    an interpreter start and this module's import per process (measured: 0.7-0.9 s against
    minutes of compiling all models)."""
    dirs = model_dirs(root, names)
    jobs = [(d, force, None if target_root is None else artefact(Path(target_root) / d.name))
            for d in dirs]
    workers = min(len(jobs), os.cpu_count() or 1)
    stale = force or target_root is not None or any(built_hash(d) != source_hash(d) for d in dirs)
    if workers > 1 and stale:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(max_workers=workers,
                                 mp_context=multiprocessing.get_context("spawn")) as pool:
            results = list(pool.map(_build_one, jobs))
    else:
        results = [_build_one(j) for j in jobs]
    built: dict[str, Path | None] = {}
    for d, (path, what) in zip(dirs, results, strict=True):
        built[d.name] = path
        if reasons is not None:
            reasons[d.name] = what
        log(f"{d.name}: C kernels {what}" + ("" if path else "; the NumPy kernels will be used"))
    return built


def main(argv: list[str] | None = None) -> int:
    """``python -m runtime.package.cbuild``: exit status 1 if a build failed with a compiler present
    (or ``--strict`` and any build failed), 0 when there is no compiler at all; 2 (one line,
    nothing compiled) for a ``--model`` with no package or a folder it cannot write in."""
    ap = argparse.ArgumentParser(prog="python -m runtime.package.cbuild", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", action="append", help="model to build (repeatable)")
    ap.add_argument("--force", action="store_true", help="rebuild even if up to date")
    ap.add_argument("--strict", action="store_true", help="exit 1 if a build fails")
    ap.add_argument("--root", type=Path, default=GENERATED,
                    help="folder of the model packages (default generated/)")
    args = ap.parse_args(argv)
    if not model_dirs(args.root) and not args.model:
        print(f"runtime.package.cbuild: no generated package with a kernels.c in {args.root}: "
              "nothing to build (run make derive)", file=sys.stderr)
        return 0
    refused = _refusals(args.root, args.model, args.force)
    if refused:
        print(f"error: {refused}", file=sys.stderr)
        return 2
    reasons: dict[str, str] = {}
    built = build_all(args.root, names=args.model, force=args.force, reasons=reasons)
    failed = [m for m, path in built.items() if path is None]
    hard = [m for m in failed if not reasons[m].startswith((NO_COMPILER, "cffi is not"))]
    for m in hard:
        print(f"error: {m}: {reasons[m]}", file=sys.stderr)
    if any(reasons[m].startswith(CANNOT_WRITE) for m in hard):
        return 2
    return 1 if hard or (args.strict and failed) else 0


def _refusals(root: Path, names: list[str] | None, force: bool) -> str | None:
    """Why ``python -m runtime.package.cbuild`` refuses before compiling anything (None: it may
    build): a ``--model`` without a package under ``root``, or a package folder that a
    build would have to write in and cannot."""
    dirs = model_dirs(root)
    known = [d.name for d in dirs]
    unknown = sorted(set(names or ()) - set(known))
    if unknown:
        return (f"--model {', '.join(unknown)}: no generated package with a kernels.c in "
                f"{root} (known: {', '.join(known) or 'none'}); derive it first "
                f"(python -m derive --model {unknown[0]})")
    from runtime.output import OutputError, probe_writable

    for d in (d for d in dirs if names is None or d.name in names):
        if force or built_hash(d) != source_hash(d):
            try:
                probe_writable(d, f"{d}")
            except OutputError as exc:
                return (f"{exc}: the C extension is built into the package folder; make it "
                        "writable (or copy the packages elsewhere and build there with "
                        "--root DIR)")
    return None


if __name__ == "__main__":
    sys.exit(main())
