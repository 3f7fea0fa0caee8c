"""wmr's hand-written constraints against its wheels declared as rolling contacts (issue 18,
item 3): the rows the engine derives for two wheels (spatial bodies spinning about the axle,
centres r above the ground) span the same space as A(q) of paper 000 eq. (4); the second
wheel's rows repeat the first's and are dropped. With the wheels as spatial bodies (inertia
diag(I_m, I_w, I_m) in the wheel frame) the reduced dynamics are exactly wmr's."""

import dataclasses

import numpy as np
import pytest
import sympy as sp

from derive.derivation import derive
from derive.models import wmr
from derive.spec import Body, Wheel

W = wmr
phi, r, b = W.phi, W.r, W.b


def wheel(side, sign, angle):
    centre = (W.x0 + sign * b * sp.sin(phi), W.y0 - sign * b * sp.cos(phi), r)
    body = Body(f"{side} wheel", W.m_w, centre, orientation=(("z", phi), ("y", angle)),
                inertia=(W.I_m, W.I_w, W.I_m, 0, 0, 0))
    return body, Wheel(side, f"{side} wheel", centre, (-sp.sin(phi), sp.cos(phi), 0), r)


@pytest.fixture(scope="module")
def wheeled():
    (rb, rw), (lb, lw) = wheel("right", 1, W.th_r), wheel("left", -1, W.th_l)
    model = dataclasses.replace(W.MODEL, bodies=(W.MODEL.bodies[0], rb, lb), wheels=(rw, lw),
                                constraints=(), outputs=(), paper=(),
                                observables=(), pose=None)
    return derive(model)


def test_declared_wheels_span_the_rows_of_paper_000(wheeled, wmr_derivation):
    A_hand, A_wheel = wmr_derivation.A, wheeled.A
    # the heading phi = c (theta_r - theta_l) already ties the wheels together: the right
    # wheel's two rows are paper 000's, the left wheel's repeat them
    assert wheeled.constraints.labels == ("wheel 'right' longitudinal", "wheel 'right' lateral")
    assert wheeled.constraints.dropped == ("wheel 'left' longitudinal", "wheel 'left' lateral")
    rng = np.random.default_rng(4)
    mdl = wmr_derivation.model
    for _ in range(5):
        pt = dict(zip(mdl.q, rng.uniform(-2, 2, 4), strict=True))
        pt.update({prm.symbol: prm.default * rng.uniform(0.8, 1.2) for prm in mdl.params})

        def num(X, pt=pt):
            return np.array(mdl.expand_abbreviations(X).xreplace(pt).evalf().tolist(), float)

        hand, rows = num(A_hand), num(A_wheel)
        assert np.linalg.matrix_rank(hand) == 2
        # rows derived from the wheels lie in the row space of A and span it
        assert np.linalg.matrix_rank(np.vstack([hand, rows]), tol=1e-10) == 2
        assert np.linalg.matrix_rank(rows, tol=1e-10) == 2
        # the derived rows kill wmr's S (paper eq. 6)
        assert np.abs(rows @ num(wmr_derivation.S)).max() < 1e-12


def test_wheels_as_spatial_bodies_give_wmrs_reduced_dynamics(wheeled, wmr_derivation):
    diff = (wheeled.M_red - wmr_derivation.M_red).applyfunc(sp.simplify)
    assert diff == sp.zeros(2, 2)
    diff = (wheeled.V_red - wmr_derivation.V_red).applyfunc(sp.simplify)
    assert diff == sp.zeros(2, 1)
