"""A sweep's estimate against its wall time (issue 30, Deliver 6: within 2x, start-up included).

``python -m bench.sweep_estimate [--runs 1200 10000] [--million]``: each sweep of the basin
scenario (scenarios/paper000/sweep_basin.toml, 1,200 control steps a run) goes through
``python -m runtime.sweep`` as a user runs it, on a local cluster of 2 worker processes; the
estimate line it prints before the cluster starts (its start-up and a timed sample of its own
runs; a range on a loaded machine) is set beside the command's wall time, with the load
average. ``--million`` also asks for the 10^6-run sweep of the issue (Why 9), which must be
refused over an hour: its estimate line and exit status, nothing run. A measurement, not a
test: the machine's load decides the numbers.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BASIN = ROOT / "scenarios" / "paper000" / "sweep_basin.toml"
UNITS = {"s": 1.0, "min": 60.0, "h": 3600.0}


def _seconds(text: str) -> float:
    value, unit = text.split()
    return float(value) * UNITS[unit]


def estimated(line: str) -> tuple[float, float]:
    """(low, high) seconds of an estimate line (one value twice when the machine is idle)."""
    span = re.search(r"(\S+ (?:s|min|h)) to (\S+ (?:s|min|h)) estimated", line)
    if span:
        return _seconds(span[1]), _seconds(span[2])
    one = _seconds(re.search(r"~(\S+ (?:s|min|h)) estimated", line)[1])
    return one, one


def sweep(runs: int, out: Path, stop_after_estimate: bool = False) -> dict:
    """One basin sweep of about ``runs`` runs (a square grid of starts) through the CLI;
    ``stop_after_estimate``: stopped (its process group) once the estimate line is out."""
    side = max(1, round(math.sqrt(runs)))
    args = [sys.executable, "-m", "runtime.sweep", str(BASIN), "--vary", f"x0=-3:3:{side}",
            "--vary", f"y0=-3:3:{max(1, runs // side)}", "--no-figures", "--out", str(out)]
    load = os.getloadavg()[0]
    t0 = time.perf_counter()
    proc = subprocess.Popen(args, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True,
                            cwd=ROOT, start_new_session=True)
    line = ""
    for raw in proc.stderr:
        text = raw.replace("\r", "\n").strip()
        if text.startswith(("sweep ", "error: sweep ")) and "estimated" in text:
            line = text
            if stop_after_estimate and not text.startswith("error"):
                os.killpg(proc.pid, signal.SIGTERM)  # not refused: not run either
            break
    proc.communicate()
    wall = time.perf_counter() - t0
    low, high = estimated(line) if line else (math.nan, math.nan)
    return {"runs": side * max(1, runs // side), "exit": proc.returncode, "wall_s": wall,
            "estimate_low_s": low, "estimate_high_s": high, "load": load, "line": line}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, nargs="+", default=[1200, 10000])
    ap.add_argument("--million", action="store_true",
                    help="also the 10^6-run sweep, refused (nothing run)")
    a = ap.parse_args(argv)
    cores = os.cpu_count() or 1
    print(f"{cores} cores; wall time against the estimate printed before the cluster starts")
    with tempfile.TemporaryDirectory() as tmp:
        for i, n in enumerate(a.runs):
            r = sweep(n, Path(tmp) / f"s{i}")
            mid = math.sqrt(r["estimate_low_s"] * r["estimate_high_s"])
            inside = r["estimate_low_s"] / 2 <= r["wall_s"] <= 2 * r["estimate_high_s"]
            print(f"{r['runs']:>9,} runs: wall {r['wall_s']:7.1f} s, estimated "
                  f"{r['estimate_low_s']:.1f} to {r['estimate_high_s']:.1f} s (mid {mid:.1f} s, "
                  f"wall/mid {r['wall_s'] / mid:.2f}), load {r['load']:.1f}, exit {r['exit']}, "
                  f"{'within' if inside else 'OUTSIDE'} 2x")
        if a.million:
            r = sweep(1_000_000, Path(tmp) / "million", stop_after_estimate=True)
            print(f"1,000,000 runs: exit {r['exit']} in {r['wall_s']:.1f} s, load "
                  f"{r['load']:.1f}: {r['line']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
