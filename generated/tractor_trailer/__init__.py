# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:56dfe43af44aef790c92fe1cfa4fd2067e6be4763fbe2747c4dfe7d4ddd6a096
# content:  sha256:e51c85bbf180c7a8c3b7e676cbf3f65630a59138693dd105ea12505a7557ff49
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b5c106b4eed81583cb6e832404f395c56fbc6848fbd07cfc46544cd44343cd49"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
