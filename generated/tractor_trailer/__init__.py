# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:ed16bfba3693d09c42c469b71299f66c2976db4e26e1aed63807a1eded622f28
# content:  sha256:acc86b9afd3a7ddf877a305c2a6b585376b67e061da45c1df033f8828bd52c3c
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "0b7f9d730b3d326444962e3b44a32ac88048ee796dc4b6be57fe13378b87e8f5"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
