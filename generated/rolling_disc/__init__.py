# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d36602323c92ab347adfbfe0cda66f4a73003307fa2de8a90b3209595a1488e1
# content:  sha256:adf8409028541fc15014ee64ddb4840033fe838f2364184dbe16af81586c3878
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "5d80c41079b6d3e1e3391d568bac0ccae64b189da6ef298e0e02a60d84462971"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
