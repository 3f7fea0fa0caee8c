"""A sweep's result rows: one per run, as columns, an Arrow table, and the per-controller summary.

Columns (:data:`COLUMNS`, then one per ``--vary`` axis): the run id and its chunk, the
controller option, the outcome and metrics of :func:`runtime.batch.simulate_batch`'s members,
and the kernel backend the chunk ran on. The chunk files and the merged ``results.parquet``
are written by :mod:`runtime.sweep.store`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from runtime.batch import OUTCOMES

__all__ = ["COLUMNS", "SCHEMA_VERSION", "chunk_columns", "summarise_table", "to_table"]

SCHEMA_VERSION = 3  # 2: batch controller vectorised, backend column; 3: chunk metadata

COLUMNS = ("run", "chunk", "controller", "outcome", "completed", "convergence_time",
           "peak_torque", "final_distance_error", "final_speed_error", "direction",
           "event_type", "event_time", "t_final", "temporary_paths", "backend")


def chunk_columns(index: int, runs: list[int], values: list[dict[str, Any]],
                  members: list[Any], axis_names: list[str], backend: str) -> dict[str, list[Any]]:
    """The rows of chunk ``index`` as columns (lists): run ids, their axis values and the
    batch members' results, in run order."""
    cols: dict[str, list[Any]] = {c: [] for c in COLUMNS}
    for n in axis_names:
        cols[n] = []
    for r, v, m in zip(runs, values, members, strict=True):
        cols["run"].append(r)
        cols["chunk"].append(index)
        cols["controller"].append(v.get("controller", "scenario"))
        for c in COLUMNS[3:-1]:
            cols[c].append(getattr(m, c))
        cols["backend"].append(backend)
        for n in axis_names:
            cols[n].append(float(v[n]))
    return cols


def to_table(cols: dict[str, list[Any]]) -> Any:
    """A ``pyarrow.Table`` of :func:`chunk_columns` (float64 unless typed here)."""
    import pyarrow as pa

    types = {"run": pa.int64(), "chunk": pa.int64(), "controller": pa.string(),
             "outcome": pa.string(), "completed": pa.bool_(), "direction": pa.string(),
             "event_type": pa.string(), "temporary_paths": pa.int64(), "backend": pa.string()}
    arrays = {k: pa.array(v, type=types.get(k, pa.float64())) for k, v in cols.items()}
    return pa.table(arrays)


def summarise_table(table: Any, spec: Any) -> dict[str, Any]:
    """Fraction converged and outcome counts per controller of ``table``, the runs of the
    :class:`runtime.sweep.spec.SweepSpec` ``spec`` (which imports this module: not typed here)."""
    d = table.to_pydict()
    per: dict[str, Any] = {}
    names = spec.controllers or ["scenario"]
    for c in names:
        sel = [i for i, v in enumerate(d["controller"]) if v == c]
        n = len(sel)
        counts = {o: sum(1 for i in sel if d["outcome"][i] == o) for o in OUTCOMES}
        ct = [d["convergence_time"][i] for i in sel if d["outcome"][i] == "converged"]
        per[c] = {"runs": n, "fraction_converged": counts["converged"] / n if n else None,
                  "outcomes": counts,
                  "median_convergence_time": float(np.median(ct)) if ct else None}
    return {"runs": table.num_rows, "chunks": spec.n_chunks,
            "axes": {n: v for n, v in spec.axes()}, "controllers": per,
            "duration": spec.scenario["integrator"]["duration"],
            "backend": sorted(set(d["backend"])),  # the kernels the chunks actually ran on
            "backend_requested": spec.backend}
