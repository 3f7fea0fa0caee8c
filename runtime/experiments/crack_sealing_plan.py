"""Crack-sealing plan (paper 001 section 3, 6.1; Figs. 3-5): kind = "crack_sealing_plan".

The end effector follows the crack and the mount point F the platform path, both on the
scenario's time law; the inverse differential kinematics (runtime.crack_sealing.planner)
gives the wheel rates (DDMM) or the drive rate and steering angle (CLMM) and the joint rates,
and phi by integration. Writes trajectory.csv, summary.json, paths.png (Fig. 3),
snapshots.png (Fig. 4 or 5), rates.png and with --animate animation.gif.

The entry point only: the run is :func:`runtime.crack_sealing.run.run_plan`, the scenario
tables :mod:`runtime.crack_sealing.scenario`, the figures :mod:`runtime.crack_sealing.figures`.
"""

from runtime.crack_sealing.run import platform_extras, probe
from runtime.crack_sealing.run import run_plan as run
from runtime.crack_sealing.scenario import PLAN_SCHEMA as SCHEMA

__all__ = ["SCHEMA", "platform_extras", "probe", "run"]
