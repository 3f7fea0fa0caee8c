"""Experiment ``kind = "task_line_control"``: an output family's task (a mobile manipulator's
base point and tip) along a straight line in task space by computed torque, with the
singularity monitor stopping the run at a singular posture. Tables: runtime/task_tracking/
scenario.py; control law: runtime/task_tracking/control.py; run: runtime/task_tracking/run.py.
"""

from runtime.task_tracking.run import run
from runtime.task_tracking.scenario import SCHEMA, build

__all__ = ["SCHEMA", "build", "run"]
