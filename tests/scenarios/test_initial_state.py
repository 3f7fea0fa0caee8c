"""The initial state built from a scenario's [initial] pose, checked by hand.

q = [x0, y0, theta_r, theta_l], eta = [theta_r', theta_l'] (paper 000 eq. 1, 7): the heading
is phi = r/(2b) (theta_r - theta_l), the forward speed r/2 (theta_r' + theta_l') and the yaw
rate r/(2b) (theta_r' - theta_l') (eq. 2-3, 6).
"""

import math
from pathlib import Path

import pytest

from runtime.config import load_scenario
from runtime.experiments import path_following as pf

SCEN = Path(__file__).resolve().parents[2] / "scenarios" / "paper000"


@pytest.mark.parametrize("name", ["fig4", "fig8", "fig10", "fig11"])
@pytest.mark.parametrize("yaw_rate", [0.0, 0.7])
def test_initial_state_has_the_scenarios_pose_speed_and_yaw_rate(name, yaw_rate):
    sc = load_scenario(SCEN / f"{name}.toml")
    sc["initial"]["yaw_rate"] = yaw_rate
    s = pf.build(sc)
    pn = dict(zip(s.K.PARAMS, s.p_plant, strict=True))
    r, b = pn["r"], pn["b"]
    x0 = s.x0
    ini = s.table["initial"]
    assert (x0[0], x0[1]) == (ini["x"], ini["y"])
    assert r / (2 * b) * (x0[2] - x0[3]) == pytest.approx(math.radians(ini["heading_deg"]),
                                                          rel=1e-14, abs=1e-15)
    assert r / 2 * (x0[4] + x0[5]) == pytest.approx(ini["speed"], rel=1e-14, abs=0)
    assert r / (2 * b) * (x0[4] - x0[5]) == pytest.approx(yaw_rate, rel=1e-14, abs=1e-15)
