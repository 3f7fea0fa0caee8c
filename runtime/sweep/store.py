"""A sweep's files on disk: chunk tables that carry what they claim, verified on resume.

Each chunk is a Parquet file ``chunks/chunk-<index>-<spec hash>.parquet`` written atomically
(temp file + ``os.replace``) whose schema metadata ``nhgen`` holds the spec hash, the chunk
index, its first run id, the row count and a sha256 of the rows (:func:`checksum`). On resume
and again at merge every chunk is read and checked against the spec (:func:`verify_chunk`:
the same hash and index, exactly the run ids of that chunk, the row count, the checksum);
one that fails -- truncated, replaced by a copy of another, edited -- is deleted and
recomputed, never merged. The merged table is checked for exactly one row per run id
(:func:`merge`).
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from runtime.output import MARKER, OutputError, is_ours, probe_writable, write_marker

__all__ = ["check_root", "checksum", "chunk_meta", "chunk_path", "clean_temporaries", "merge",
           "prepare_root", "read_verified", "stale_chunks", "verify_chunk", "write_atomic",
           "write_chunk"]

_META = b"nhgen"


def chunk_path(chunks_dir: Path, index: int, digest: str) -> Path:
    """File of chunk ``index`` of the sweep ``digest``."""
    return chunks_dir / f"chunk-{index:06d}-{digest}.parquet"


def check_root(root: Path) -> None:
    """Refuse a sweep folder that exists and is not ours, or that cannot be written
    (nothing is created)."""
    root = Path(root)
    if root.exists() and not root.is_dir():
        raise OutputError(f"sweep folder {root}: is a file, not a folder")
    if root.is_dir() and any(root.iterdir()) and not (root / MARKER).is_file() \
            and not (root / "chunks").is_dir() and not is_ours(root):
        raise OutputError(f"sweep folder {root}: exists and is not an nhgen sweep; give "
                          "another --name or --out")
    probe_writable(root, f"sweep folder {root}")


def prepare_root(root: Path) -> None:
    """Create (or reuse) a sweep's folder with its ``chunks/`` and marker."""
    root = Path(root)
    check_root(root)
    (root / "chunks").mkdir(parents=True, exist_ok=True)
    if not (root / MARKER).is_file():
        write_marker(root, "sweep")


def clean_temporaries(chunks_dir: Path) -> None:
    """Remove the temp files of a sweep killed mid-write (chunks, table, summary, figures)."""
    chunks_dir = Path(chunks_dir)
    stale = [*chunks_dir.glob(".chunk-*.tmp"), *chunks_dir.parent.glob(".results.parquet.*.tmp"),
             *chunks_dir.parent.glob(".summary.json.tmp"), *chunks_dir.parent.glob(".*.tmp.png")]
    for path in stale:
        path.unlink(missing_ok=True)


def checksum(table: Any) -> str:
    """sha256 of a table's rows (column names and values, metadata excluded)."""
    blob = json.dumps(table.to_pydict(), sort_keys=True, default=repr).encode()
    return hashlib.sha256(blob).hexdigest()


def write_atomic(table: Any, path: Path) -> None:
    """Write a Parquet file through a temp file and an atomic rename."""
    import pyarrow.parquet as pq

    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def write_chunk(table: Any, chunks_dir: Path, index: int, digest: str,
                identity: dict[str, Any] | None = None) -> Path:
    """Write chunk ``index`` with the metadata :func:`verify_chunk` checks and the sweep's
    ``identity`` (its models' inputs hashes and code hash: :func:`stale_chunks` names what
    changed)."""
    runs = table["run"].to_pylist()
    meta = {"digest": digest, "chunk": index, "first_run": runs[0] if runs else None,
            "rows": table.num_rows, "checksum": checksum(table), **(identity or {})}
    table = table.replace_schema_metadata({_META: json.dumps(meta).encode()})
    path = chunk_path(chunks_dir, index, digest)
    write_atomic(table, path)
    return path


def read_verified(path: Path, digest: str, index: int, runs: list[int]) -> tuple[Any, str]:
    """``(table, "")`` if ``path`` is chunk ``index`` of sweep ``digest`` holding exactly
    ``runs``, else ``(None, why)``."""
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is simply recomputed
        return None, f"unreadable ({type(exc).__name__})"
    raw = (table.schema.metadata or {}).get(_META)
    try:
        meta = json.loads(raw) if raw else None
    except ValueError:
        meta = None
    if not isinstance(meta, dict):
        return None, "no chunk metadata"
    expect = {"digest": digest, "chunk": index, "first_run": runs[0] if runs else None,
              "rows": len(runs)}
    for key, want in expect.items():
        if meta.get(key) != want:
            return None, f"{key} is {meta.get(key)!r}, expected {want!r}"
    if table.num_rows != len(runs) or "run" not in table.column_names \
            or table["run"].to_pylist() != runs:
        return None, "its run ids are not those of this chunk"
    if meta.get("checksum") != checksum(table):
        return None, "checksum mismatch (the rows were changed)"
    return table, ""


def verify_chunk(path: Path, digest: str, index: int, runs: list[int]) -> str:
    """Why chunk file ``path`` cannot be used ("" if it is sound; "missing" if absent)."""
    if not Path(path).is_file():
        return "missing"
    return read_verified(path, digest, index, runs)[1]


def merge(tables: list[Any], n_runs: int) -> Any:
    """Concatenate chunk tables ordered by ``run``; exactly one row per run id 0..n-1.

    Raises
    ------
    RuntimeError
        If a run id is missing or duplicated (never written).
    """
    import pyarrow as pa

    table = pa.concat_tables([t.replace_schema_metadata(None) for t in tables]).sort_by("run")
    runs = table["run"].to_pylist()
    if runs != list(range(n_runs)):
        seen = set(runs)
        missing = [r for r in range(n_runs) if r not in seen][:5]
        dup = len(runs) - len(seen)
        raise RuntimeError(f"merged table is not one row per run (missing {missing}, "
                           f"{dup} duplicated); not written")
    return table


def chunk_meta(path: Path) -> dict[str, Any]:
    """The ``nhgen`` metadata of a chunk file (``{}`` if unreadable or absent)."""
    import pyarrow.parquet as pq

    try:
        raw = (pq.read_schema(path).metadata or {}).get(_META)
        meta = json.loads(raw) if raw else {}
    except Exception:  # noqa: BLE001 - an unreadable file has no identity
        return {}
    return meta if isinstance(meta, dict) else {}


def stale_chunks(chunks_dir: Path, digest: str, identity: dict[str, Any]) -> tuple[list[Path],
                                                                                   str]:
    """The chunk files of another sweep than ``digest`` in ``chunks_dir`` and what differs:
    ``"generated/<model> changed (inputs hash a -> b)"``, ``"the runtime code changed"`` or
    ``"the scenario or the axes changed"`` (from the first such chunk's metadata)."""
    files = sorted(p for p in Path(chunks_dir).glob("chunk-*.parquet")
                   if not p.name.endswith(f"-{digest}.parquet"))
    if not files:
        return [], ""
    meta = chunk_meta(files[0])
    was, now = meta.get("models") or {}, identity.get("models") or {}
    changed = [f"generated/{m} changed (inputs hash {str(was.get(m))[:8]} -> {h[:8]})"
               for m, h in now.items() if m in was and was[m] != h]
    if changed:
        why = "; ".join(changed)
    elif was and set(was) != set(now):
        why = f"the model changed ({', '.join(was)} -> {', '.join(now)})"
    elif meta.get("code") and meta.get("code") != identity.get("code"):
        why = "the runtime code that computes the rows changed"
    else:
        why = "the scenario, the axes, the chunking or the backend changed"
    return files, why
