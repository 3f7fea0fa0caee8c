"""Robustness sweeps of a path-following scenario on Dask: spec, runner, tables, figures, CLI."""
