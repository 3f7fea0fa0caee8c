# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:4fd34a6a60963b644ed870356d0c7fa1eeeedfe0fdf9f2606ac9dfff7abbbee7
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
