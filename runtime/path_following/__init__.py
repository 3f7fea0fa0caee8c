"""Dynamic path following (paper 000): scenarios, runs and figures.

The controller is :mod:`runtime.controllers.path_following`.
"""
