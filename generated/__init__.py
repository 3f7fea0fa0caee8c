# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:207082d76aab49d621401acbbba7960a2510960e16d3746724f3dcfe702e9331
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, double_pendulum, rolling_disc, tractor_trailer, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
