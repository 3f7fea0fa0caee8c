# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:b2bb1cc0bf6a7a78a34373c3ba08ce41967c17e0ea97245317c7662d6d944a89
# content:  sha256:6c4afcb8c4363eda63244a1ed6758770ec2420d1187b01b21d970cfeef51c921
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0790c891efd0592a79e4166e3220ce81dff53edd0ee75bfb7ab0ba6004deda8c"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
