# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:a5f29c81e188074750e615dec69ef79ac366c24a9c9ef539d1659371e90aee1b
# content:  sha256:77b01552fa98b32dd5432145a7685fe06ff5d24afbe2d6a9efb299dda541bc94
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "de2a496f5c9537d5ebdead5ee23a077d32387e7d453da1a06d01accc465f6500"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
