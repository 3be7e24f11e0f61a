"""Mapping of initial-condition and parameter space: attractors, safe basins and S_f, integrity charts, bifurcation sweeps, regime searches."""
