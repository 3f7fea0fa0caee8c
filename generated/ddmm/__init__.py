# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/ddmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:15fc5ff6fa3fc7a8f67f5426e8eadda7dcd52007f550325f6bcde4f271120dcd
# content:  sha256:86f29a781a27c10726764340dfe6261ba5b49099e08c66e6fd72340845b4b4b2
r"""Generated kernels of the `ddmm` model (Differential-drive mobile manipulator (DDMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "77e2bde2e50780214555021abfbab6f41ea761275ec0f928fe4797790aa1554c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
