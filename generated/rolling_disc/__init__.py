# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/rolling_disc.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:72b6974b114ad02da6467d40a7e6e393ae2f97f5cab8235d9d2b348c85396904
# content:  sha256:e84850997d6f492884436d219635434f0108609bd58261b88151ee86dd66468b
r"""Generated kernels of the `rolling_disc` model (Thin disc rolling without slipping on a plane); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "42f8f678fd38bb884d1431ffc12edf912552e2484ff6e2a5842cef1538cc3e5d"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
