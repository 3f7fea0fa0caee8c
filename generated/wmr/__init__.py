# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/wmr.py
# template: __init__.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:7347cadf738e75cdbdf76609042254415da931683e951dd86b710b726f851489
# content:  sha256:db667ac3bc08ca3f60b06ea85df8b40220cc3f8982ec4726ad194e93c017fcfe
r"""Generated kernels of the `wmr` model (Differential-drive platform (Sarkar-Yun-Kumar), paper 000); see manifest.json."""

import json as _json
from pathlib import Path as _Path

from .kernels import *  # noqa: F403
from .kernels import COORDINATES, DEFAULTS, FAMILIES, INPUTS, KERNELS, MODEL, PARAMS, SPEEDS  # noqa: F401

#: sha256 of manifest.json, checked with each file's header hash by runtime/integrity.py.
MANIFEST_SHA256 = "b8ea657075478fa5effb60242aaaeb305d59ede7ff0dec168fbc87ceacb6cb43"
MANIFEST = _json.loads((_Path(__file__).parent / "manifest.json").read_text())
