"""Paper 001's crack-sealing task on any robot with a task family, square or redundant:
kind = "crack_sealing_task" (issue 29, item 4). The tool's ground point follows the crack
while the base point drives the platform path, by computed torque through the generated
kernels. Tables: runtime/crack_sealing/task_scenario.py; run: runtime/crack_sealing/task_run.py.
"""

from runtime.crack_sealing.task_run import run
from runtime.crack_sealing.task_scenario import SCHEMA, build

__all__ = ["SCHEMA", "build", "run"]
