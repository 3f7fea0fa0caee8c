# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    (all)
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:6087f376ca71bef2e650d46f3b3a082b66024663e4f768ab82445071cb49d2cf
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, double_pendulum, mobile_ur5, rolling_disc, spatial_mm, tractor_trailer, ur5, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
