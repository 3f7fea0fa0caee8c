"""python -m derive: derive every model and write generated/<model>/ (skips unchanged models).

    python -m derive                 derive all models whose inputs changed
    python -m derive --model wmr     only one model (repeatable)
    python -m derive --force         ignore the inputs hash
    python -m derive --check         regenerate into a scratch folder, fail on any difference
"""

from __future__ import annotations

import argparse
import filecmp
import fnmatch
import os
import shutil
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from derive.derivation import derive
from derive.emit.render import ROOT, environment, header, inputs_hash, render_model
from derive.errors import ModelError
from derive.models import NAMES, load
from runtime.integrity import up_to_date


def write_model(name: str, out: Path, force: bool) -> str:
    """Write out/<name>/ atomically; return what was done ('skipped' or the timing)."""
    digest = inputs_hash(name)
    target = out / name
    if not force and up_to_date(target, digest):  # same inputs, no file edited by hand
        return "unchanged, skipped"
    t0 = time.perf_counter()
    files = render_model(derive(load(name)), digest)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}-", dir=out))
    for fname, text in sorted(files.items()):
        (tmp / fname).write_text(text)
    if target.exists():
        shutil.rmtree(target)
    tmp.rename(target)
    return f"derived and emitted {len(files)} files in {time.perf_counter() - t0:.1f} s"


def write_package_init(out: Path) -> None:
    body = environment().get_template("package_init.py.jinja").render(models=NAMES)
    text = header("#", "(all)", "package_init.py.jinja", "-", body) + body
    path = out / "__init__.py"
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def available(names) -> list[str]:
    return [n for n in names if (ROOT / "derive" / "models" / f"{n}.py").exists()]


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


def derive_all(names: list[str], out: Path, force: bool) -> int:
    """Derive models in parallel processes (one per core); print each as it finishes."""
    with ProcessPoolExecutor(max_workers=min(len(names), os.cpu_count() or 1)) as pool:
        futures = {pool.submit(write_model, name, out, force): name for name in names}
        for fut in as_completed(futures):
            try:
                print(f"{futures[fut]}: {fut.result()}", flush=True)
            except ModelError as exc:
                print(f"error: {exc}", file=sys.stderr)
                return 2
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", action="append", choices=NAMES, help="model to derive")
    ap.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder")
    ap.add_argument("--force", action="store_true", help="derive even if inputs are unchanged")
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a scratch folder and compare with --out")
    args = ap.parse_args(argv)
    names = available(args.model or NAMES)
    if args.check:
        with tempfile.TemporaryDirectory() as scratch:
            fresh = Path(scratch)
            if derive_all(names, fresh, force=True):
                return 2
            write_package_init(fresh)
            diffs = compare(args.out, fresh)
        if diffs:
            print("generated/ differs from a fresh derivation:\n  " + "\n  ".join(diffs)
                  + "\nRun `make derive` and commit the result.", file=sys.stderr)
            return 1
        print("generated/ is up to date")
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    status = derive_all(names, args.out, args.force)
    if status:
        return status
    write_package_init(args.out)
    print(f"done in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
