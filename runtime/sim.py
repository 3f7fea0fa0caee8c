"""Run one scenario: ``python -m runtime.sim SCENARIO [--out DIR] [--backend numpy|c] [--animate]``.

A scenario is a TOML file under ``scenarios/`` whose top-level ``kind`` names the experiment
(``path_following``, ``crack_sealing_plan``, ``crack_sealing_control``); the experiment module
``runtime/experiments/<module>.py`` validates the rest, simulates and writes
``out/<scenario>/`` (``trajectory.csv``, ``summary.json``, PNG figures; a GIF with
``--animate``). ``python -m runtime.sim --list`` prints one line per scenario.

Exit codes: 0 completed, 1 the run stopped early (e.g. singular decoupling matrix; its
output is still written with ``"completed": false``), 2 bad input (one error line naming the
key and value; nothing is written).
"""

from __future__ import annotations

import argparse
import importlib
import inspect
import sys
from pathlib import Path
from typing import Any

from runtime.config import ScenarioError, load_scenario

__all__ = ["EXPERIMENTS", "SCENARIOS", "list_scenarios", "main", "run_scenario",
           "scenario_name"]

#: Scenario ``kind`` -> experiment module (under ``runtime.experiments``).
EXPERIMENTS: dict[str, str] = {
    "path_following": "runtime.experiments.path_following",
    "crack_sealing_plan": "runtime.experiments.crack_sealing_plan",
    "crack_sealing_control": "runtime.experiments.crack_sealing_control",
}

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"


def scenario_name(path: str | Path) -> str:
    """Output name of a scenario: its path under ``scenarios/`` without suffix, else its stem.

    ``scenarios/paper000/fig5.toml`` -> ``paper000/fig5``.
    """
    p = Path(path).resolve()
    try:
        return p.relative_to(SCENARIOS).with_suffix("").as_posix()
    except ValueError:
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
                 animate: bool = False, progress: bool = False) -> dict[str, Any]:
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
        Print a percentage line to stderr while simulating.

    Returns
    -------
    dict
        The summary (as written to ``summary.json``), with ``"completed"``.

    Raises
    ------
    ScenarioError
        For a bad scenario; nothing is written then.
    """
    scenario = load_scenario(path)
    if "kind" not in scenario:
        raise ScenarioError("kind: missing required key (the experiment to run, one of "
                            + ", ".join(EXPERIMENTS) + ")")
    module = _experiment(scenario["kind"])
    name = scenario_name(path)
    out = Path(out_dir) if out_dir is not None else Path("out") / name
    # The contract is run(scenario, out_dir, backend, animate); `progress` and `name` are
    # passed only to experiments that accept them.
    params = inspect.signature(module.run).parameters
    extra: dict[str, Any] = {}
    var_kw = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    for key, value in (("progress", progress), ("name", name)):
        if var_kw or key in params:
            extra[key] = value
    summary: dict[str, Any] = module.run(scenario, out, backend, animate, **extra)
    return summary


def list_scenarios(root: Path = SCENARIOS) -> list[tuple[str, str]]:
    """``(name, title)`` of every scenario file under ``root`` (sorted by name)."""
    rows = []
    for p in sorted(root.rglob("*.toml")):
        try:
            doc = load_scenario(p)
            title = str(doc.get("title") or doc.get("description") or "(no title)")
        except ScenarioError as exc:
            title = f"(unreadable: {exc})"
        rows.append((scenario_name(p), title.splitlines()[0] if title else ""))
    return rows


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m runtime.sim",
        description=(
            "Run one nhgen scenario (a TOML file under scenarios/) on the generated kernels "
            "and write trajectory.csv, summary.json and PNG figures into out/<scenario>/. "
            "The scenario's top-level 'kind' selects the experiment ("
            + ", ".join(EXPERIMENTS) + ")."),
        epilog=("Exit status: 0 the run completed; 1 it stopped early (singular decoupling "
                "matrix, integration failure, Ctrl-C), output written with completed=false; "
                "2 bad input (one error line naming the key and value, nothing written)."),
    )
    ap.add_argument("scenario", nargs="?", help="scenario file, e.g. scenarios/paper000/fig5.toml")
    ap.add_argument("--out", metavar="DIR", help="output folder (default out/<scenario>)")
    ap.add_argument("--backend", default="auto", choices=("auto", "numpy", "c"),
                    help="kernel backend (default auto: c where built, else numpy)")
    ap.add_argument("--animate", action="store_true", help="also write animation.gif")
    ap.add_argument("--list", action="store_true", help="list the scenarios and exit")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    return ap


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit status."""
    ap = _parser()
    args = ap.parse_args(argv)
    if args.list:
        rows = list_scenarios()
        width = max((len(n) for n, _ in rows), default=0)
        for name, title in rows:
            print(f"{name:<{width}}  {title}")
        return 0
    if not args.scenario:
        ap.print_usage(sys.stderr)
        print("error: give a SCENARIO file or --list", file=sys.stderr)
        return 2
    try:
        summary = run_scenario(args.scenario, args.out, args.backend, args.animate,
                               progress=not args.quiet)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = summary.get("out_dir", "")
    for ev in summary.get("events", []):
        print(f"event: {ev.get('message', ev.get('type'))}", file=sys.stderr)
    status = "completed" if summary.get("completed") else "stopped early"
    print(f"{scenario_name(args.scenario)}: {status}; output in {out}")
    return 0 if summary.get("completed") else 1


if __name__ == "__main__":
    sys.exit(main())
