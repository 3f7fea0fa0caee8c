"""Robot model files, one per robot: ``derive/models/<name>.py`` defines ``MODEL`` (a
:class:`derive.spec.Model`) with ``name="<name>"``. The registry is the folder: a new file here
is a new model (no list to edit). Shared parts live in ``derive/models/parts/``."""

import importlib
from pathlib import Path

from derive.errors import ModelError

FOLDER = Path(__file__).resolve().parent


def discover() -> tuple[str, ...]:
    """Model names: the ``*.py`` files of this folder not starting with ``_``, sorted."""
    return tuple(sorted(p.stem for p in FOLDER.glob("*.py") if not p.name.startswith("_")))


NAMES = discover()


def load(name: str):
    """The ``MODEL`` of ``derive/models/<name>.py``.

    An unknown name lists the known ones (KeyError); a file that fails to import, defines no
    ``MODEL`` or one whose ``name`` is not the file's name is a ModelError.
    """
    if name not in discover():
        raise KeyError(f"unknown model '{name}'; known models: {', '.join(discover())} "
                       f"(a model is a file derive/models/<name>.py defining MODEL)")
    try:
        module = importlib.import_module(f"derive.models.{name}")
    except ModelError:
        raise
    except Exception as exc:  # noqa: BLE001 - a model file's own bug, reported in one line
        raise ModelError(name, f"derive/models/{name}.py",
                         f"fails to import: {type(exc).__name__}: {exc}") from None
    model = getattr(module, "MODEL", None)
    from derive.spec import Model

    if not isinstance(model, Model):
        raise ModelError(name, f"derive/models/{name}.py",
                         "defines no MODEL = Model(...)")
    if model.name != name:
        raise ModelError(name, "name", f"name={model.name!r} but the file is {name}.py; "
                         f"set name={name!r} or rename the file")
    return model
