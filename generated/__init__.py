# GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
# model:    derive/models/(all).py
# template: package_init.py.jinja
# tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
# inputs:   sha256:-
# content:  sha256:24d4776724f7322e9663ac5bdc0c8375efdac3aec947c2c0543d1b48488399fb
"""Generated model packages (do not edit; `make derive` writes them): clmm, ddmm, double_pendulum, rolling_disc, tractor_trailer, ur5, wmr.

Import one as ``from generated import wmr``; each needs NumPy only.
"""
