"""The config-to-library layer: per stage, config checks, targets and run arguments.  No numba imports."""
