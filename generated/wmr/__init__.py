# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:f8730b20f84a451b03f3becd67cdc9ff810ddc3b53f9aa712120327b3d31e0bb
# content:  sha256:58d367fc5ea0ed6ae5b71351f30aaa357acc3739ae4dc28e67687e532c41a34e
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b52998f1b7e8e687ca7fe7461e270ced4a04a20d2e705fb6f92d9f094cec6905"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
