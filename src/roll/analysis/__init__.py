"""Analysis of trajectories, one algorithm a module.

* :mod:`~roll.analysis.periods` - period detection (fixed-window recurrence for basin
  labels; residuals with a contraction test for the classifier);
* :mod:`~roll.analysis.lyapunov` - largest Lyapunov exponent (Benettin et al. 1980)
  in each model's continuous state, and the classifier's final run;
* :mod:`~roll.analysis.zero_one` - the 0-1 test for chaos (Gottwald & Melbourne 2009);
* :mod:`~roll.analysis.classify` - settings, adaptive settling and the regime decision;
* :mod:`~roll.analysis.regimes` - the regime vocabulary (no numerics);
* :mod:`~roll.analysis.spectra` - amplitude spectra and scalograms;
* :mod:`~roll.analysis.intervals` - Wilson intervals of measured fractions (no numerics).
"""
