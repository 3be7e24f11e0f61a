"""Thesis section 4.5: equivalent viscous damping of the impact loss.

=========  ===================================================================
theory     eqs. 4.14-4.29: zeta_eq, its small-epsilon limit, a numerical
           energy balance of one impacting arc
errors     eqs. 4.32-4.34: the energy, the error as printed and the relative
           RMS error, the sample grid, the impact counts after the transient
series     what a run integrates (rk, Model 2, eqdamp under both readings), its
           parameters, checks and the (nu, e) grid of a surface (no integrator)
study      compare_run, error_surface, sensitivity (Figs. 4.36-4.54)
tables     the three quoted errors beside the thesis's values
=========  ===================================================================

The model itself is :mod:`roll.models.eqdamp`; the config layer of the workflow
stage is :mod:`roll.pipeline.eqdamp`, the figures :mod:`roll.plots.eqdamp`.
"""
