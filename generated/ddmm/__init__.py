# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:89a66cee6abe5aba11a2bce32610b0b3480e9caa1cdb5ec7deea5f000df21619
# content:  sha256:0bf479393e81dd2b89614938a489060f6e555e02aa27e1b4a73c09d7eac1ec9a
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "4eb4ae9dfe8a259e71e1880bdf7bf5d2a4816fb7d4001dff353272bbd904b401"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
