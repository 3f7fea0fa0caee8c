# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:64993eb00fe2e9fa88f003f79a5bf869c44f32f31c20b739dc32dedf12880e31
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, rolling_disc, spatial_mm, tractor_trailer, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
