# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/clmm.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:c02835cb1497afa9e44b9437923d55bad223f279c7404f0679aa82de9b49ac08
# content:  sha256:31597765f191dc8f36facb25eaaad6e6f794bb336318153ec2276a4452bab7e3
"""Generated kernels of the `clmm` model (Car-like (tricycle) mobile manipulator (CLMM), paper 001); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "6b70eac3d138cd8fa6d0ad63905e4e7f586b2087401138db049753827ae277c8"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
