"""Experiment ``kind = "path_following"``: paper 000's dynamic path following (Figs. 4-11).

The scenario tables are described in :mod:`runtime.path_following.scenario`; a run is
simulated and written by :mod:`runtime.path_following.run`, its figures drawn by
:mod:`runtime.path_following.figures`; the controller is
:mod:`runtime.controllers.path_following`.
"""

from runtime.path_following.run import (
    Run,
    columns,
    execute,
    probe,
    run,
    simulate_setup,
    summarise,
)
from runtime.path_following.scenario import SCHEMA, Setup, build

__all__ = ["SCHEMA", "Run", "Setup", "build", "columns", "execute", "probe", "run",
           "simulate_setup", "summarise"]
