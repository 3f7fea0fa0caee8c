# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/tractor_trailer.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:baba121954abd857e689d249913ae68a9e7a4f13bc355ea07a2f4cc8488165d9
# content:  sha256:8f5dd370f8d27f3b63905c277b8e64dbc09ac276c186480c1fc8f5d5bea98562
r"""Generated kernels of the `tractor_trailer` model (Differential-drive tractor with one on-axle-hitched passive trailer); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "2a04f40700343bb5096a3472cbfbf4cc98702964ece509a91c207c87d9cd941f"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
