"""Task-space tracking along a straight line by computed torque (kind = "task_line_control"):
scenario tables (scenario.py), the control law and its singularity watch (control.py), the
run and its outputs (run.py), figures (figures.py). Everything about the robot comes from its
manifest: the task family's outputs, its decoupling matrix and drift, the singular set."""
