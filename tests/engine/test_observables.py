"""Model-declared observables, points and pose map (issue 12).

diffdrive (tests/fixtures/models) is wmr with every symbol renamed and the coordinates,
speeds and parameters reordered: at the same physical state, mapped by names through the
manifests, every emitted kernel agrees with wmr's to 1e-12.
"""

from __future__ import annotations

import numpy as np
import pytest

import generated.wmr.kernels as W
from runtime.package import kernels

#: wmr name -> diffdrive name (coordinates, speeds, inputs, parameters).
NAMES = {"x0": "px", "y0": "py", "theta_r": "ar", "theta_l": "al",
         "theta_r_dot": "v", "theta_l_dot": "u", "tau_r": "tau_right", "tau_l": "tau_left",
         "m_c": "M_body", "m_w": "m_wheel", "I_c": "J_body", "I_w": "J_spin", "I_m": "J_diam",
         "d": "offset", "b": "half_w", "r": "rad", "L": "ell"}
RNG = np.random.default_rng(12)


def to_dd(values, wmr_names, dd_names):
    """wmr's vector (entries named wmr_names) in diffdrive's order (dd_names)."""
    by = dict(zip((NAMES[n] for n in wmr_names), values, strict=True))
    return np.array([by[n] for n in dd_names])


@pytest.fixture(scope="module")
def pair(diffdrive_kernels):
    D = diffdrive_kernels
    p = W.DEFAULTS * RNG.uniform(0.8, 1.2, size=len(W.DEFAULTS))
    q = RNG.uniform(-2.0, 2.0, size=4)
    eta = RNG.uniform(-2.0, 2.0, size=2)
    wmr = (q, eta, p)
    dd = (to_dd(q, W.COORDINATES, D.COORDINATES), to_dd(eta, W.SPEEDS, D.SPEEDS),
          to_dd(p, W.PARAMS, D.PARAMS))
    return D, wmr, dd


def test_fixture_is_found_by_the_runtime(diffdrive_kernels):
    assert kernels.load("diffdrive") is diffdrive_kernels
    man = kernels.manifest("diffdrive")
    assert man["model"] == "diffdrive" and "diffdrive" in kernels.known_models()
    assert man["state"]["q"] == {"offset": 0, "shape": [4], "names": ["al", "py", "px", "ar"]}
    assert man["state"]["eta"] == {"offset": 4, "shape": [2], "names": ["u", "v"]}


def test_mass_params():
    assert kernels.manifest("wmr")["mass_params"] == ["m_c", "m_w", "I_c", "I_w", "I_m"]


def test_forward_dynamics_agree(pair):
    D, (q, eta, p), (qd, etad, pd) = pair
    tau = RNG.normal(size=2)
    taud = to_dd(tau, W.INPUTS, D.INPUTS)
    got = D.forward_dynamics(qd, etad, taud, pd)
    want = W.forward_dynamics(q, eta, tau, p)
    np.testing.assert_allclose(got, to_dd(want, W.COORDINATES + W.SPEEDS,
                                          D.COORDINATES + D.SPEEDS), rtol=1e-12, atol=1e-12)


def _blocks(K, name, vec):
    """{block: array of its shape} from the manifest layout of kernel ``name``."""
    out = {}
    for b, lay in K.KERNELS[name]["blocks"].items():
        n = int(np.prod(lay["shape"]))
        out[b] = np.asarray(vec[lay["offset"]:lay["offset"] + n]).reshape(lay["shape"])
    return out


def test_observables_agree(pair):
    D, (q, eta, p), (qd, etad, pd) = pair
    got = _blocks(D, "observables", D.observables(qd, etad, pd))
    want = _blocks(W, "observables", W.observables(q, eta, p))
    assert list(got) == list(want)
    for name in want:
        np.testing.assert_allclose(got[name], want[name], rtol=1e-12, atol=1e-12, err_msg=name)
    assert sorted(o["name"] for o in kernels.manifest("diffdrive")["observables"]) == sorted(want)
    assert W.KERNELS["observables"]["entries"][6:8] == ["axle_x", "axle_y"]


def test_heading_turn_agrees(pair):
    D, (q, _, p), (qd, _, pd) = pair
    got = D.heading_turn(qd, pd)
    want = W.heading_turn(q, p)
    np.testing.assert_allclose(got, to_dd(want, W.COORDINATES, D.COORDINATES), rtol=1e-12)
    c = p[W.PARAMS.index("r")] / (2 * p[W.PARAMS.index("b")])
    np.testing.assert_allclose(want, [0.0, 0.0, 0.5 / c, -0.5 / c], rtol=1e-12)


@pytest.mark.parametrize("model", ["wmr", "diffdrive"])
def test_pose_round_trip(pair, model):
    D, (_, _, p), (_, _, pd) = pair
    K, pp = (W, p) if model == "wmr" else (D, pd)
    pose = np.array([0.7, -1.3, 2.1, 0.9, -0.4])
    x = K.state_from_pose(pose, pp)
    nq = len(K.COORDINATES)
    ob = _blocks(K, "observables", K.observables(x[:nq], x[nq:], pp))
    np.testing.assert_allclose(ob["axle"], pose[:2], rtol=1e-12)
    np.testing.assert_allclose([ob["heading"], ob["forward_speed"], ob["yaw_rate"]],
                               pose[2:], rtol=1e-12)


def test_state_from_pose_agrees(pair):
    D, (_, _, p), (_, _, pd) = pair
    pose = RNG.normal(size=5)
    np.testing.assert_allclose(D.state_from_pose(pose, pd),
                               to_dd(W.state_from_pose(pose, p), W.COORDINATES + W.SPEEDS,
                                     D.COORDINATES + D.SPEEDS), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("family", ["circle", "line", "circle_modified", "line_modified"])
def test_terms_agree(pair, family):
    """Outputs, Phi (columns in the speeds' order), drift; det Phi factors and their
    q-Jacobian up to each factor's sign (the engine factors the renamed det on its own)."""
    D, (q, eta, p), (qd, etad, pd) = pair
    consts = RNG.normal(size=len(W.FAMILIES[family]["constants"]))
    if family.endswith("modified"):
        consts[-2:] = (0.6, -1.0)
    parts = ("output", "decoupling", "drift", "det_factors", "det_factors_D_q")
    got = {k: np.asarray(getattr(D, f"{family}_{k}")(qd, etad, consts, pd)) for k in parts}
    want = {k: np.asarray(getattr(W, f"{family}_{k}")(q, eta, consts, p)) for k in parts}
    assert want["output"].shape == (3,)
    tol = {"rtol": 1e-12, "atol": 1e-12}
    np.testing.assert_allclose(got["output"], want["output"], **tol)
    cols = [list(W.SPEEDS).index(next(k for k, n in NAMES.items() if n == s)) for s in D.SPEEDS]
    np.testing.assert_allclose(got["decoupling"], want["decoupling"][:, cols], **tol)
    np.testing.assert_allclose(got["drift"], want["drift"], **tol)
    sign = np.sign(got["det_factors"] / want["det_factors"])
    np.testing.assert_allclose(got["det_factors"], sign * want["det_factors"], **tol)
    qcols = [list(W.COORDINATES).index(next(k for k, n in NAMES.items() if n == s))
             for s in D.COORDINATES]
    np.testing.assert_allclose(got["det_factors_D_q"],
                               sign[:, None] * want["det_factors_D_q"][:, qcols], **tol)


def _checked(**changes):
    import dataclasses

    from derive.mechanics.checks import check_model
    from derive.models.wmr import MODEL

    check_model(dataclasses.replace(MODEL, **changes))


def test_declaration_errors_name_the_field():
    import sympy as sp

    from derive.errors import ModelError
    from derive.models.wmr import MODEL, POSE
    from derive.spec import Observable, Point, Pose

    a = sp.Symbol("a", real=True)
    cases = [
        ({"observables": (Observable("heading", a, "rad", "x"),)},
         r"observable heading: uses undeclared symbol\(s\) a"),
        ({"observables": MODEL.observables + (Point("tip", MODEL.q[0], MODEL.eta[0], "x"),)},
         r"point tip.y: uses undeclared symbol\(s\) theta_r_dot"),
        ({"observables": MODEL.observables + (Observable("axle_x", MODEL.q[0], "m", "x"),)},
         "entry names repeat"),
        ({"pose": Pose(POSE.q[:3], POSE.eta)}, r"pose.q: 3 expressions for 4 coordinates"),
        ({"pose": Pose((a, *POSE.q[1:]), POSE.eta)}, r"pose.q\[0\]: uses undeclared"),
        ({"observables": MODEL.observables[1:]}, "named 'heading'"),
    ]
    for changes, message in cases:
        with pytest.raises(ModelError, match=message):
            _checked(**changes)
