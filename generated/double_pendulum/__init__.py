# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/double_pendulum.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:d33f4a7dcd9fdcc93a44a982d7b56216e41d1a20ce3a78fa056c0cc41b07bc17
# content:  sha256:f4475a8975a098f8fed65b6ecca75fd3c58c8ca15977763e4ab83b53ffe00ec7
r"""Generated kernels of the `double_pendulum` model (Double pendulum (example-robot-data URDF)); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "84c60d6f2918b2abce9db8984604725e7c16bdfdf187d4df8800716ab440cd28"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
