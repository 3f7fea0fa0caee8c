# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:73d4f1e35286b6aeed3ec1da10b9e90438f06a3243be9548f7ed4d93e299dbac
# content:  sha256:c1cdbbfb68587da559ea328cd8ad383395cf44b721231917c70fb8f4857c1e71
"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "1862643173396a444552b2e0a1f7464e7a4a9941b4d52ff9697873cf2611ea45"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
