"""Analysis of trajectories: period detection, Lyapunov exponents, the 0-1 test, regime classification, spectra."""
