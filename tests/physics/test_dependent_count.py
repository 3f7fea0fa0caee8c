"""One dependent coordinate per configuration constraint (derive/mechanics/holonomic.py):
too few and too many are both refused in one line naming ``dependent``, the count and the
constraints; a model with none declared and none needed derives. The constraints are the
pendulum's declared x - l sin(theta) = 0 (tests/fixtures/spatial_models/pendulum.py) and the
lifted disc's wheel contact height z - r h / |a| = 0
(tests/fixtures/constrained_models/lifted_disc.py)."""

from dataclasses import replace
from pathlib import Path

import pytest

from derive.derivation import derive
from derive.errors import ModelError
from derive.models import load

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
MODELS = {"pendulum": FIXTURES / "spatial_models",
          "lifted_disc": FIXTURES / "constrained_models"}
WHAT = {"pendulum": "configuration constraint 0",
        "lifted_disc": "wheel 'disc' contact height"}


@pytest.mark.parametrize("name", list(MODELS))
def test_too_few_dependent_coordinates_are_refused(name):
    model = replace(load(name, MODELS[name]), dependent=())
    with pytest.raises(ModelError) as err:
        derive(model)
    msg = str(err.value)
    assert "dependent: 0 dependent coordinate(s) for 1 configuration constraint(s)" in msg
    assert WHAT[name] in msg and "declare one per constraint" in msg


@pytest.mark.parametrize("name, extra", [("pendulum", "s"), ("lifted_disc", "x_c")])
def test_too_many_dependent_coordinates_are_refused(name, extra):
    model = load(name, MODELS[name])
    model = replace(model, dependent=(*model.dependent, extra))
    with pytest.raises(ModelError, match=r"2 dependent coordinate\(s\) for 1 configuration"):
        derive(model)


@pytest.mark.parametrize("name", list(MODELS))
def test_one_per_constraint_derives(name):
    dv = derive(load(name, MODELS[name]))
    assert len(dv.constraints.dependent) == dv.constraints.f.rows == 1
