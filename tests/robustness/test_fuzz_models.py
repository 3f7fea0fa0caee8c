"""Fuzz: model files with random parameter defaults, 0, inf and nan included (issue 22).

Each example writes the cart model file (conftest.CART: mass ``m`` bound nonnegative, yaw
inertia ``J`` bound any) with drawn defaults and takes it through what ``python -m derive``
does before the expensive part: load the file, check the model, check M' at the defaults
(M' = diag(m, J) is derived once, symbolically; it does not depend on the defaults). The
invariant, stated independently of the checks: the file is accepted exactly when both
defaults are finite, 0 or between 1e-300 and 1e12 in magnitude, ``m >= 0``, and M' is
invertible at them (neither negligible against the other), and a refusal is one ModelError
line naming the parameter at fault. A few drawn files go through
the CLI itself: exit 2, one line, nothing written. Derandomized, 200 examples (~5 s).
"""

from __future__ import annotations

import math

import pytest
from conftest import cart, derive_cli, error_line
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from derive.errors import ModelError

DEFAULTS = st.one_of(
    st.sampled_from([0.0, -0.0, math.inf, -math.inf, math.nan, 1e-300, 1e300, -1.0, 2.0, 0.5,
                     5e-324]),
    st.floats(allow_nan=True, allow_infinity=True))


@pytest.fixture(scope="module")
def cart_mass_matrix(tmp_path_factory):
    from derive.mechanics import constraints, reduced
    from derive.models import load

    folder = tmp_path_factory.mktemp("cart")
    cart(folder)
    model = load("cart", folder)
    S = constraints.null_space(model, constraints.constraint_matrix(model))
    return reduced.reduced_mass_and_bias(model, S)[0]


def _literal(v: float) -> str:
    return f"float({str(v)!r})" if not math.isfinite(v) else repr(v)


def accepted(m: float, J: float) -> bool:
    """Independent statement: finite and at most 1e12 in magnitude (what a scenario may
    give), m within its bound, M' = diag(m, J) invertible."""
    if not all(math.isfinite(v) and abs(v) <= 1e12 and (v == 0 or abs(v) >= 1e-300)
               for v in (m, J)) or m < 0:
        return False
    big = max(abs(m), abs(J))  # M'^-1 finite: not below 1e-300, no entry 1e-12 of the other
    return big >= 1e-300 and min(abs(m), abs(J)) > 1e-12 * big


@settings(max_examples=200, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(m=DEFAULTS, J=DEFAULTS)
def test_random_defaults_are_accepted_exactly_when_physical(tmp_path_factory,
                                                           cart_mass_matrix, m, J):
    from derive.mechanics import checks
    from derive.models import load

    folder = tmp_path_factory.mktemp("fuzz")
    cart(folder, m=_literal(m), J=_literal(J))
    try:
        model = load("cart", folder)
        checks.check_model(model)
        checks.check_mass_at_defaults(model, cart_mass_matrix)
    except ModelError as exc:
        msg = str(exc)
        assert not accepted(m, J), msg
        assert "\n" not in msg and msg.startswith("model 'cart': parameter")
        bad = [n for n, v in (("m", m), ("J", J)) if not math.isfinite(v) or abs(v) > 1e12
               or 0 < abs(v) < 1e-300 or (n == "m" and v < 0)]
        if bad:
            assert msg.startswith(f"model 'cart': parameter {bad[0]}"), msg
        return
    assert accepted(m, J), (m, J)


@pytest.mark.parametrize("m, J", [(0.0, 0.5), (2.0, math.nan), (math.inf, 0.5),
                                  (-1.0, 0.5), (2.0, 0.0), (5e-324, 0.5)])
def test_unphysical_defaults_through_the_cli(tmp_path, m, J):
    models = tmp_path / "models"
    cart(models, m=_literal(m), J=_literal(J))
    proc = derive_cli(["--models", str(models), "--out", str(tmp_path / "out")], tmp_path)
    assert proc.returncode == 2
    line = error_line(proc)
    assert line.startswith("error: model 'cart': parameter ")
    assert not (tmp_path / "out").exists()
