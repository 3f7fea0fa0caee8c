"""Robot model files, one per robot: ``derive/models/<name>.py`` defines ``MODEL`` (a
:class:`derive.spec.Model`) with ``name="<name>"``. The registry is the folder: a new file here
is a new model (no list to edit). Shared parts live in ``derive/models/parts/``."""

import contextlib
import importlib
import importlib.util
import io
import keyword
import re
import sys
from collections.abc import Iterator
from pathlib import Path

from derive.errors import ModelError

FOLDER = Path(__file__).resolve().parent


def discover(folder: Path | None = None) -> tuple[str, ...]:
    """Model names: the ``*.py`` files of the folder (default this one) not starting with
    ``_``, sorted."""
    folder = FOLDER if folder is None else Path(folder)
    return tuple(sorted(p.stem for p in folder.glob("*.py") if not p.name.startswith("_")))


NAMES = discover()


def source(name: str, folder: Path | None = None) -> Path:
    """The model file of ``name``."""
    return (FOLDER if folder is None else Path(folder)) / f"{name}.py"


@contextlib.contextmanager
def _no_input() -> Iterator[None]:
    """Standard input closed while a model file is imported: a file that asks for input
    (``input()``) fails at once instead of waiting for an answer no one is asked for."""
    saved = sys.stdin
    sys.stdin = io.StringIO()
    try:
        yield
    finally:
        sys.stdin = saved


def load(name: str, folder: Path | None = None):
    """The ``MODEL`` of ``derive/models/<name>.py`` (or ``<folder>/<name>.py``).

    An unknown name lists the known ones (KeyError); a file that fails to import, defines no
    ``MODEL`` or one whose ``name`` is not the file's name is a ModelError.
    """
    if name not in discover(folder):
        raise KeyError(f"unknown model '{name}'; known models: {', '.join(discover(folder))} "
                       f"(a model is a file derive/models/<name>.py defining MODEL)")
    path = source(name, folder)
    if not name.isidentifier() or keyword.iskeyword(name):
        fix = re.sub(r"\W", "_", name)
        fix = fix if fix.isidentifier() and not keyword.iskeyword(fix) else f"model_{fix}"
        raise ModelError(name, path.name, "a model name must be a Python identifier (letters, "
                         "digits and '_', not starting with a digit): it names the generated "
                         f"package generated/{name}/; rename the file to {fix}.py and set "
                         f"name={fix!r}")
    try:
        with _no_input():
            if folder is None or Path(folder).resolve() == FOLDER:
                module = importlib.import_module(f"derive.models.{name}")
            else:  # a model file outside the package: imported by path
                spec = importlib.util.spec_from_file_location(f"nhgen_model_{name}", path)
                module = importlib.util.module_from_spec(spec)
                spec.loader.exec_module(module)
    except ModelError:
        raise
    except SystemExit as exc:  # sys.exit(0) at import must not end the derivation with 0
        raise ModelError(name, str(path), f"calls sys.exit({exc.code!r}) while it is imported; "
                         "a model file defines MODEL and returns: remove the exit "
                         "(guard script code with if __name__ == '__main__':)") from None
    except Exception as exc:  # noqa: BLE001 - a model file's own bug, reported in one line
        raise ModelError(name, str(path.name),
                         f"fails to import: {type(exc).__name__}: {exc}") from None
    model = getattr(module, "MODEL", None)
    from derive.spec import Model

    if not isinstance(model, Model):
        raise ModelError(name, str(path.name),
                         "defines no MODEL = Model(...)")
    if model.name != name:
        raise ModelError(name, "name", f"name={model.name!r} but the file is {name}.py; "
                         f"set name={name!r} or rename the file")
    return model
