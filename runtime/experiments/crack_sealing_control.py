"""Model-based control of the DDMM (paper 001 section 5, 6.2; Figs. 6-7):
kind = "crack_sealing_control".

The desired task is the planned crack-sealing motion (same tables as crack_sealing_plan);
the plant starts off it by ``plant.initial_offset`` and at rest, integrates the reduced
dynamics through the generated ``forward_dynamics`` kernel, and is driven by
tau = J^T (Mbar x''* + Vbar) (eq. 25-26) computed with the controller's own parameters.
The summary reports the final and peak errors, the time after which both errors stay below
``controller.error_bound``, the peak wheel and joint torques, and how far the error departs
from the solution of e'' + Kv e' + Kp e = 0 (eq. 27). Writes trajectory.csv, summary.json,
wheel_torques.png (Fig. 6), joint_torques.png (Fig. 7), errors.png, paths.png and, with
--animate, animation.gif.

The entry point only: the run is :func:`runtime.crack_sealing.run.run_control`, the scenario
tables :mod:`runtime.crack_sealing.scenario`, the figures :mod:`runtime.crack_sealing.figures`.
"""

from runtime.crack_sealing.run import probe
from runtime.crack_sealing.run import run_control as run
from runtime.crack_sealing.scenario import CONTROL_SCHEMA as SCHEMA

__all__ = ["SCHEMA", "probe", "run"]
