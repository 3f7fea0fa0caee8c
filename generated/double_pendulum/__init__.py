# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e1991d72805aa7e25ae47b93783083ff1eb580232b732722eb902fae0744f396
# content:  sha256:0619db6ada1036a4a6832a7ad8accd57901fc361c2f7632942c1a8cb19567b68
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5af2c055979bd2616461cc0416016cbef4f94516c039a63b214c57d4dfa2625d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
