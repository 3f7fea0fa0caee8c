"""Robustness sweeps of a path-following scenario on Dask (issue 6).

    python -m runtime.sweep SCENARIO --vary NAME=START:STOP:COUNT ... \
        [--controller baseline,generator,generator+modified] [--chunk N] [--out DIR] \
        [--scheduler tls://HOST:PORT [--tls-ca-file PEM --tls-cert PEM --tls-key PEM]
         | --workers N [--threads]] [--backend auto|c|numpy] \
        [--duration S] [--control-rate HZ] [--name NAME] [--no-figures] [--quiet] [--force]
        [--worker-timeout S] [--stall-timeout S]

The runs are the Cartesian product of the controller axis and the ``--vary`` axes (in that
order, the last axis varying fastest); each is the scenario with the run's values set
(axes and controller options: runtime/sweep/spec.py), simulated by
:func:`runtime.batch.simulate_batch` in chunks on a Dask cluster (runtime/sweep/runner.py)
and classified (``converged``, ``singular_phi``, ``wrong_direction``, ``not_converged``,
``diverged``).

Before the cluster starts the sweep is estimated (runs, steps, time); one over an hour needs
``--force``. At the end: ``results.parquet`` (all runs, ordered by ``run``, checked one row
per run id, with the kernel backend each chunk ran on), ``summary.json`` (fraction converged
per controller), ``basin.png`` (outcome over x0, y0, one row per heading and one panel per
controller) and, when other axes are varied (model error, speed, gains), ``outcomes.png``
(fraction of runs per outcome against each such axis). Exit status 2 on a bad input (one
line), 1 when the cluster lost its workers or stalled (finished chunks kept); Ctrl-C stops
the sweep keeping every finished chunk (exit status 130); rerun the same command to resume.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path

from runtime import estimate as cost
from runtime.config import ScenarioError, load_scenario
from runtime.output import safe_name
from runtime.sweep.cluster import ClusterError, check_address, plain_tcp_warning, tls_security
from runtime.sweep.runner import probe_runs, run_sweep
from runtime.sweep.spec import CONTROLLERS, SweepSpec, check_overrides, parse_vary

__all__ = ["MAX_WORKERS_PER_CORE", "main"]

#: Local workers (processes or threads) a core at most: beyond, each worker's start-up and
#: memory cost more than it computes (200 workers on 2 cores: a minute of Dask warnings
#: and leaked semaphores before the first chunk).
MAX_WORKERS_PER_CORE = 4


def _refuse(est: cost.Estimate | None, name: str, force: bool) -> None:
    """A sweep estimated over an hour, refused without ``--force`` (one line naming the
    flags that shorten it)."""
    refusal = est.refusal("--force") if est is not None else None
    if refusal and not force:
        flagged = refusal.replace("integrator.duration", "--duration").replace(
            "integrator.control_rate", "--control-rate")
        raise ScenarioError(f"sweep {name}: {flagged}")


def main(argv: list[str] | None = None) -> int:
    """Command line entry point (see the module docstring)."""
    ap = argparse.ArgumentParser(prog="python -m runtime.sweep", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--vary", action="append", default=[], metavar="NAME=START:STOP:COUNT")
    ap.add_argument("--controller", default=None,
                    help="comma-separated: " + ", ".join(CONTROLLERS))
    ap.add_argument("--chunk", type=int, default=1000,
                    help="runs per chunk, each one batched simulation (default 1000)")
    ap.add_argument("--out", default="out", help="output root (default out/)")
    ap.add_argument("--name", default=None, help="sweep name (default: the scenario's stem)")
    ap.add_argument("--scheduler", default=None,
                    help="address of a Dask scheduler: tls://HOST:PORT (certificates: --tls-* "
                         "or Dask's distributed.comm.tls config; docs/sweeps.md) or "
                         "tcp://HOST:PORT (unencrypted: whoever reaches the scheduler runs code "
                         "on its workers; only on a trusted network or 127.0.0.1)")
    ap.add_argument("--tls-ca-file", default=None, metavar="PEM",
                    help="CA certificate the scheduler's certificate must be signed by")
    ap.add_argument("--tls-cert", default=None, metavar="PEM",
                    help="this client's certificate (with its key, or give --tls-key)")
    ap.add_argument("--tls-key", default=None, metavar="PEM", help="this client's private key")
    ap.add_argument("--workers", type=int, default=2, help="local cluster workers (default 2)")
    ap.add_argument("--threads", action="store_true",
                    help="local cluster workers as threads of this process (default: worker "
                         "processes; threads share the GIL and run ~2.5x slower)")
    ap.add_argument("--duration", type=float, default=None, help="override the horizon [s]")
    ap.add_argument("--control-rate", type=float, default=None, help="override [Hz]")
    ap.add_argument("--backend", default="auto", choices=("numpy", "c", "auto"),
                    help="kernels: auto (C where built, default), c or numpy")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no estimate or progress line")
    ap.add_argument("--force", action="store_true",
                    help="run even if the estimate is over an hour")
    ap.add_argument("--connect-timeout", type=float, default=10.0, metavar="S",
                    help="seconds to reach --scheduler (default 10)")
    ap.add_argument("--worker-timeout", type=float, default=30.0, metavar="S",
                    help="end the sweep when the cluster has had no worker this long "
                         "(default 30)")
    ap.add_argument("--stall-timeout", type=float, default=None, metavar="S",
                    help="end the sweep when no chunk finished or ran this long (default: 60 s + "
                         "10x the estimated chunk time, raised to 10x the measured mean chunk "
                         "time as chunks finish)")
    a = ap.parse_args(argv)
    try:
        sc = load_scenario(a.scenario)
        vary = [parse_vary(v) for v in a.vary]
        ctrls = [c.strip() for c in a.controller.split(",")] if a.controller else None
        check_overrides(a.duration, a.control_rate)
        if not a.out.strip():
            raise ScenarioError(f"--out {json.dumps(a.out)}: empty path; give a folder such "
                                "as out (the sweep goes to OUT/sweep/NAME/)")
        if a.chunk < 1:
            raise ScenarioError(f"--chunk {a.chunk}: must be at least 1 (runs per chunk)")
        if a.workers < 1:
            raise ScenarioError(f"--workers {a.workers}: must be at least 1")
        most = MAX_WORKERS_PER_CORE * (os.cpu_count() or 1)
        if not a.scheduler and a.workers > most:
            raise ScenarioError(f"--workers {a.workers}: more local workers than this "
                                f"machine's {os.cpu_count() or 1} core(s) can run "
                                f"({MAX_WORKERS_PER_CORE} a core at most: give --workers "
                                f"{most} or fewer, or --scheduler for a cluster)")
        for flag, v in (("--connect-timeout", a.connect_timeout),
                        ("--worker-timeout", a.worker_timeout),
                        ("--stall-timeout", a.stall_timeout)):
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ScenarioError(f"{flag} {v:g}: must be a positive number of seconds")
        name = safe_name(a.name) if a.name is not None else Path(a.scenario).stem
        security = None
        if a.scheduler:
            check_address(a.scheduler)
            security = tls_security(a.scheduler, a.tls_ca_file, a.tls_cert, a.tls_key)
            warning = plain_tcp_warning(a.scheduler)
            if warning:
                print(f"warning: {warning}", file=sys.stderr)
        # Estimated first on the reference machine's costs, before the axes are validated (a
        # long axis is validated on a sample, but the estimate is what tells a user a sweep
        # is too big: it comes first), then measured on a sample of the sweep's own runs.
        n_runs = (len(ctrls) if ctrls else 1) * math.prod(len(v) for _, v in vary)
        integ = dict(sc.get("integrator") or {}) if isinstance(sc.get("integrator"), dict) \
            else {}
        integ.update({k: v for k, v in (("duration", a.duration),
                                        ("control_rate", a.control_rate)) if v is not None})
        workers = 2 if a.scheduler else a.workers
        where = {"processes": not a.threads, "local": not a.scheduler}
        est = cost.estimate_sweep({**sc, "integrator": integ}, n_runs, workers, a.chunk,
                                  a.backend, **where)
        _refuse(est, name, a.force)
        spec = SweepSpec(sc, vary, ctrls, a.chunk, a.duration, a.control_rate, a.backend)
        if est is not None:  # measured here: a sample of the sweep's own runs, timed
            est = cost.calibrate_sweep(est, lambda steps: probe_runs(spec, steps), spec.n_runs,
                                       workers, spec.chunk, **where)
            _refuse(est, name, a.force)
            if not a.quiet:
                print(f"sweep {name}: {est.line()}", file=sys.stderr, flush=True)
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    try:
        summary = run_sweep(spec, Path(a.out), name, a.scheduler, progress=not a.quiet,
                            security=security,
                            workers=a.workers, processes=not a.threads,
                            figures=not a.no_figures, connect_timeout=a.connect_timeout,
                            worker_timeout=a.worker_timeout, stall_timeout=a.stall_timeout)
    except ClusterError as e:
        done = len(list((Path(a.out) / "sweep" / name / "chunks").glob(
            f"chunk-*-{spec.digest()}.parquet")))
        print(f"\nerror: sweep {name}: {e}; {done}/{spec.n_chunks} chunks are on disk and "
              "kept; fix the cluster and rerun the same command to resume", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        done = len(list((Path(a.out) / "sweep" / name / "chunks").glob(
            f"chunk-*-{spec.digest()}.parquet")))
        print(f"\ninterrupted: {done}/{spec.n_chunks} chunks are on disk and kept; rerun the "
              "same command to compute the rest", file=sys.stderr)
        return 130
    except ScenarioError as e:
        print(f"{'' if a.quiet else chr(10)}error: {e}", file=sys.stderr)  # after the progress
        return 2
    except OSError as e:  # disk full, read-only: the chunks written so far are kept
        print(f"{'' if a.quiet else chr(10)}error: sweep {name}: cannot write in {a.out} "
              f"({e.strerror or e}); the chunks on disk are kept: free space and rerun the "
              "same command to resume", file=sys.stderr)
        return 1
    print(f"sweep {name}: {summary['runs']} runs in {summary['chunks']} chunks -> "
          f"{summary['table']}")
    for c, s in summary["controllers"].items():
        fr = s["fraction_converged"]
        oc = ", ".join(f"{k} {v}" for k, v in s["outcomes"].items() if v)
        print(f"  {c:20s} converged {s['outcomes']['converged']}/{s['runs']} "
              f"({100 * fr:.1f} %)  [{oc}]" if fr is not None else f"  {c}: no runs")
    return 0

