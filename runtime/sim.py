"""Run one scenario: ``python -m runtime.sim SCENARIO [--out DIR] [--backend numpy|c] [--animate]``.

A scenario is a TOML file under ``scenarios/`` whose top-level ``kind`` names the experiment
(``path_following``, ``crack_sealing_plan``, ``crack_sealing_control``); the experiment module
``runtime/experiments/<module>.py`` validates the rest, simulates and writes
``out/<scenario>/`` (``trajectory.csv``, ``summary.json``, PNG figures; a GIF with
``--animate``). ``python -m runtime.sim --list`` prints one line per scenario. A top-level
``packages = "DIR"`` takes the scenario's models from a folder ``python -m derive --out DIR``
wrote (relative to the scenario file; :func:`runtime.package.kernels.scenario_packages`).

Before it starts, a run is estimated (control steps, memory, wall time:
:mod:`runtime.estimate`); one estimated over an hour is refused unless ``--force`` is given,
and the recorded trajectory is decimated (``integrator.record_every``) to stay within
``--max-memory``. The output folder is checked first (:func:`runtime.output.check_destination`):
a folder that is not an earlier nhgen output is never overwritten, and a run that stops
early (Ctrl-C, singular decoupling matrix) never replaces an earlier complete result: it
is written beside it (``<out>.partial/``).

Exit codes: 0 completed, 1 the run stopped early (e.g. singular decoupling matrix; its
output is still written with ``"completed": false``), 2 bad input (one error line naming the
key and value; nothing is written), 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import signal
import sys


def _interrupted_at_start(*_) -> None:
    print("\ninterrupted while starting: nothing written", file=sys.stderr)
    sys.exit(130)


if __name__ == "__main__":  # Ctrl-C while NumPy and the kernels load: exit 130, no traceback
    signal.signal(signal.SIGINT, _interrupted_at_start)

import argparse
import contextlib
import importlib
import inspect
from pathlib import Path
from typing import Any

import numpy as np

from runtime import estimate as cost
from runtime.config import ScenarioError, load_scenario
from runtime.output import check_run_destination, claim
from runtime.package import kernels as kernel_packages

__all__ = ["EXPERIMENTS", "SCENARIOS", "list_scenarios", "main", "run_scenario",
           "scenario_name"]

#: Scenario ``kind`` -> experiment module (under ``runtime.experiments``).
EXPERIMENTS: dict[str, str] = {
    "path_following": "runtime.experiments.path_following",
    "crack_sealing_plan": "runtime.experiments.crack_sealing_plan",
    "crack_sealing_control": "runtime.experiments.crack_sealing_control",
    "task_line_control": "runtime.experiments.task_line_control",
    "crack_sealing_task": "runtime.experiments.crack_sealing_task",
}

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"


def scenario_name(path: str | Path) -> str:
    """Output name of a scenario: its path under ``scenarios/`` without suffix, else its stem.

    ``scenarios/paper000/fig5.toml`` -> ``paper000/fig5``.
    """
    p = Path(path).resolve()
    for root in (SCENARIOS, Path.cwd() / "scenarios"):
        with contextlib.suppress(ValueError):
            return p.relative_to(root.resolve()).with_suffix("").as_posix()
    return p.stem


def _experiment(kind: Any) -> Any:
    if not isinstance(kind, str) or kind not in EXPERIMENTS:
        known = ", ".join(EXPERIMENTS)
        raise ScenarioError(f"kind = {kind!r}: unknown scenario kind (known: {known})")
    try:
        return importlib.import_module(EXPERIMENTS[kind])
    except ModuleNotFoundError as exc:
        if exc.name == EXPERIMENTS[kind]:
            raise ScenarioError(f"kind = {kind!r}: experiment module {exc.name} "
                                "is not available yet") from None
        raise


def run_scenario(path: str | Path, out_dir: str | Path | None = None, backend: str = "numpy",
                 animate: bool = False, progress: bool = False, force: bool = False,
                 max_memory: float = cost.MEMORY_BUDGET) -> dict[str, Any]:
    """Load, validate and run one scenario file; return its summary.

    Parameters
    ----------
    path : str or Path
        Scenario TOML file.
    out_dir : str or Path, optional
        Output folder; default ``out/<scenario_name(path)>`` in the current directory.
    backend : {"numpy", "c"}
        Kernel backend.
    animate : bool
        Also write a GIF of the run.
    progress : bool
        Print the estimate and a progress line (rate, ETA) to stderr while simulating.
    force : bool
        Run even if the estimate is over :data:`runtime.estimate.MAX_SECONDS`.
    max_memory : float
        Memory budget of the recorded trajectory [bytes]; a longer run records every k-th
        control instant (``integrator.record_every``, said on stderr).

    Returns
    -------
    dict
        The summary (as written to ``summary.json``), with ``"completed"``.

    Raises
    ------
    ScenarioError
        For a bad scenario, an output folder that cannot be used, or a run estimated too
        long (without ``force``); nothing is written then.
    """
    scenario = load_scenario(path)
    kernel_packages.scenario_packages(scenario, path)  # `packages = "DIR"`: --out DIR's models
    if "kind" not in scenario:
        raise ScenarioError("kind: missing required key (the experiment to run, one of "
                            + ", ".join(EXPERIMENTS) + ")")
    module = _experiment(scenario["kind"])
    name = scenario_name(path)
    out = Path(out_dir) if out_dir is not None else Path("out") / name
    what = "--out" if out_dir is not None else "output folder"
    check_run_destination(out_dir if out_dir is not None else out, what)
    est = cost.estimate_run(scenario)
    if est is not None:
        # refused on the reference machine's (conservative) costs; the time shown is measured
        # here by timed probes (runtime.estimate.calibrate) where they are cheap
        refusal = est.refusal("--force")
        if refusal and not force:
            raise ScenarioError(f"{name}: {refusal}")
        probe = getattr(module, "probe", None)
        shown = (cost.calibrate(est, scenario, lambda sc: probe(sc, backend))
                 if progress and getattr(probe, "cheap", False) else est)
        if progress or refusal:
            print(f"{name}: {shown.line()}", file=sys.stderr)
        k = cost.record_every(est, max_memory)
        if k > 1:
            integ = scenario["integrator"]
            integ["record_every"] = k * int(integ.get("record_every", 1))
            print(f"{name}: recording every {cost.ordinal(integ['record_every'])} control "
                  f"instant to stay within {cost.size_text(max_memory)} (--max-memory; the "
                  "metrics still see every instant)", file=sys.stderr)
    # The contract is run(scenario, out_dir, backend, animate); `progress` and `name` are
    # passed only to experiments that accept them.
    params = inspect.signature(module.run).parameters
    extra: dict[str, Any] = {}
    var_kw = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    for key, value in (("progress", progress), ("name", name)):
        if var_kw or key in params:
            extra[key] = value
    with claim(out, what):  # a second run to the same folder is refused while this one runs
        summary: dict[str, Any] = module.run(scenario, out, backend, animate, **extra)
    return summary


def list_scenarios(root: Path = SCENARIOS,
                   skipped: list[str] | None = None) -> list[tuple[str, str]]:
    """``(name, title)`` of every scenario file under ``root`` (sorted by name).

    A ``.toml`` file that is not a readable scenario (not UTF-8, invalid TOML, no ``kind``)
    is left out; its one-line reason is appended to ``skipped`` if given.
    """
    rows = []
    for p in sorted(root.rglob("*.toml")):
        try:
            doc = load_scenario(p)
            if not isinstance(doc.get("kind"), str):
                raise ScenarioError(f"{p}: no 'kind' (not a scenario)")
        except ScenarioError as exc:
            if skipped is not None:
                skipped.append(str(exc))
            continue
        title = str(doc.get("title") or doc.get("description") or "(no title)")
        rows.append((scenario_name(p), title.splitlines()[0] if title else ""))
    return rows


def scenarios_root() -> Path | None:
    """The folder ``--list`` lists and scenario names are looked up in: the source tree's
    ``scenarios/``, else ``./scenarios`` (an installed nhgen), else None."""
    for root in (SCENARIOS, Path.cwd() / "scenarios"):
        if root.is_dir():
            return root
    return None


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m runtime.sim",
        description=(
            "Run one nhgen scenario (a TOML file under scenarios/) on the generated kernels "
            "and write trajectory.csv, summary.json and PNG figures into out/<scenario>/. "
            "The scenario's top-level 'kind' selects the experiment ("
            + ", ".join(EXPERIMENTS) + ")."),
        epilog=("Exit status: 0 the run completed; 1 it stopped early (singular decoupling "
                "matrix, integration failure), output written with completed=false; "
                "2 bad input (one error line naming the key and value, nothing written); "
                "130 interrupted (Ctrl-C): an earlier complete result is kept and the "
                "partial one written beside it, in OUT.partial/."),
    )
    ap.add_argument("scenario", nargs="?", help="scenario file, e.g. scenarios/paper000/fig5.toml, "
                    "or a name --list prints (paper000/fig5)")
    ap.add_argument("--out", metavar="DIR",
                    help="output folder (default out/<scenario>); must be new, empty or an "
                         "earlier nhgen output")
    ap.add_argument("--backend", default="auto", choices=("auto", "numpy", "c"),
                    help="kernel backend (default auto: c where built, else numpy)")
    ap.add_argument("--animate", action="store_true", help="also write animation.gif")
    ap.add_argument("--list", action="store_true", help="list the scenarios and exit")
    ap.add_argument("--quiet", action="store_true", help="no estimate or progress line")
    ap.add_argument("--force", action="store_true",
                    help="run even if the estimate is over an hour")
    ap.add_argument("--max-memory", type=float, default=cost.MEMORY_BUDGET / 1e6, metavar="MB",
                    help="memory budget of the recorded trajectory (default %(default).0f MB); "
                         "longer runs record every k-th control instant")
    return ap


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit status."""
    signal.signal(signal.SIGINT, signal.default_int_handler)  # the run handles Ctrl-C itself
    ap = _parser()
    args = ap.parse_args(argv)
    root = scenarios_root()
    if args.list:
        if root is None:
            print(f"error: --list: no scenarios/ folder (looked in {SCENARIOS} and "
                  f"{Path.cwd() / 'scenarios'}; an installed nhgen does not ship them): run "
                  "it in an nhgen checkout, or give a scenario file", file=sys.stderr)
            return 2
        skipped: list[str] = []
        rows = list_scenarios(root, skipped)
        for why in skipped:
            print(f"note: skipped {why}", file=sys.stderr)
        width = max((len(n) for n, _ in rows), default=0)
        for name, title in rows:
            print(f"{name:<{width}}  {title}")
        return 0
    if not args.scenario:
        ap.print_usage(sys.stderr)
        print("error: give a SCENARIO file or --list", file=sys.stderr)
        return 2
    if not args.max_memory > 0:
        print(f"error: --max-memory {args.max_memory:g}: must be positive", file=sys.stderr)
        return 2
    if root is not None and not Path(args.scenario).exists():  # a name --list printed
        named = root / f"{args.scenario}.toml"
        if named.is_file():
            args.scenario = str(named)
    try:
        summary = run_scenario(args.scenario, args.out, args.backend, args.animate,
                               progress=not args.quiet, force=args.force,
                               max_memory=args.max_memory * 1e6)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except (ArithmeticError, np.linalg.LinAlgError) as exc:
        detail = " ".join(str(exc).split())[:160]
        print(f"error: {scenario_name(args.scenario)}: the simulation failed numerically "
              f"({type(exc).__name__}: {detail}); nothing written: check the scenario's "
              "values", file=sys.stderr)
        return 2
    except OSError as exc:  # outside the output folder's own handling: still one line
        print(f"error: {scenario_name(args.scenario)}: {exc.strerror or exc} "
              f"({getattr(exc, 'filename', None) or 'output'}); an earlier result, if any, "
              "is unchanged", file=sys.stderr)
        return 1
    except KeyboardInterrupt as exc:
        written = getattr(exc, "out_dir", None)
        if written is not None:  # while its figures were drawn: the rest kept
            print(f"\n{scenario_name(args.scenario)}: interrupted while writing; partial "
                  f"output in {written} (figures may be missing; an earlier complete result, "
                  "if any, is kept)", file=sys.stderr)
            return 130
        print("\ninterrupted before the run finished: nothing written (an earlier result, "
              "if any, is unchanged)", file=sys.stderr)
        return 130
    out = summary.get("out_dir", "")
    events = summary.get("events", [])
    for ev in events:
        print(f"event: {ev.get('message', ev.get('type'))}", file=sys.stderr)
    kept = " (the earlier complete result is kept)" if str(out).endswith(".partial") else ""
    if any(ev.get("type") == "interrupted" for ev in events):
        print(f"{scenario_name(args.scenario)}: interrupted; partial output in {out}{kept}")
        return 130
    status = "completed" if summary.get("completed") else "stopped early"
    print(f"{scenario_name(args.scenario)}: {status}; output in {out}{kept}")
    return 0 if summary.get("completed") else 1


if __name__ == "__main__":
    sys.exit(main())
