# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:3aa52aee37c1b4057e9443c654f587361368d0f4f1acb28bb2c60df8c1f68577
# content:  sha256:f44778545f186dc10cae1a71793c35616b27e87938a57b06b9c483a0371547e1
"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "559ca03fe9f4d8951c4be6e9cc2bf6c51101a8cd4ab15a5d785a71b556b69474"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
