# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:e650d962afa4acbbc1efd0104d02fc25eb4e0bed046328cb82192dea07687615
# content:  sha256:a864afa8b1ff477a30dc9cd8c211087a5f699691ff04252ffc54301c9fb349c7
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "9851a687f762f713ed351ac4a32af512032fce042ce6607541372984c49f019a"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
