# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:88cb9a761aed596348b133aaf2876bedb46d327799e206f643bc426eac912a6e
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, tractor_trailer, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
