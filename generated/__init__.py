# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:414a8a1f7a8026443d1a75c17f86b4002ab12c5e841bd6dcf16f9496d70eea12
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, double_pendulum, rolling_disc, spatial_mm, tractor_trailer, ur5, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
