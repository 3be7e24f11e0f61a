"""Mapping of initial-condition and parameter space: which initial conditions go
where, and how that changes with the forcing.

One concept a module:

* :mod:`~roll.mapping.sampling` - the initial conditions: the n x n basin grid and
  the seeded space-filling sample of the grazing orbit;
* :mod:`~roll.mapping.attractors` - labels of periodic attractors from
  stroboscopic samples (a featuriser);
* :mod:`~roll.mapping.basins` - safe basins, attractor basins and the stability
  fraction S_f (thesis Fig. 3.4, 3.23), its convergence study;
* :mod:`~roll.mapping.charts` - integrity charts S_f(nu, a) and erosion thresholds;
* :mod:`~roll.mapping.bifurcation` - bifurcation sweeps: the regime of every sampled
  trajectory against a or nu;
* :mod:`~roll.mapping.search` - the reproducible search for an initial condition
  showing a named regime;
* :mod:`~roll.mapping.integrity` - dynamical integrity measures of a safe basin
  (GIM, IIM, LIM, IF, minimal fatal shock), integrity profiles, the Dover cliff;
* :mod:`~roll.mapping.fractal` - fractal basin boundaries: the uncertainty exponent
  and the basin entropy;
* :mod:`~roll.mapping.attractor_basins` - every grid point labelled by the attractor
  it reaches (periodic, chaotic by its Lyapunov exponent, capsize at infinity);
* :mod:`~roll.mapping.continuation` - attractors followed over a or nu (seed, find,
  match), with births, deaths and merges (sequential in the parameter);
* :mod:`~roll.mapping.profiles` - one continuation with every integrity measure
  per value, as one dataset (integrity profiles);
* :mod:`~roll.mapping.integrity_study` - run-length and grid-resolution convergence
  of the attractor labels and integrity measures;
* :mod:`~roll.mapping.integrity_summary` - the summary table of the integrity stage.

The contract of a mapper (for developers)
-----------------------------------------
In the spirit of Attractors.jl's ``AttractorMapper``: a mapper takes

1. a :class:`roll.params.RollParams` (model and physics; the mapped parameter,
   ``a`` or ``nu``, is replaced per value with :meth:`RollParams.replace`, which
   range-checks it),
2. initial conditions from :mod:`~roll.mapping.sampling` only (so every mapper sees
   the same, reproducible domain: H <= H_g, z0 = q0 - q_i),
3. :class:`roll.params.Numerics` and, where it classifies, a
   :class:`roll.analysis.classify.ClassifySettings`, and ``threads``,

integrates through :func:`roll.integrate.batch.run_batch` or
:func:`roll.analysis.classify.classify_batch` (never its own stepper), and returns
an :class:`xarray.Dataset` whose every variable and coordinate carries ``units``
and ``long_name`` (:func:`roll.io.var_attrs`; categorical variables
:func:`roll.io.flag_attrs`) and whose attributes hold every input needed to
recompute it.  Each value of the mapped parameter is computed independently, so a
sweep split into pieces along it and concatenated is identical to the whole
sweep, for any thread count.  Arguments are checked with
:func:`roll.params.check_range` / :func:`~roll.params.check_periods`; an error names
the argument.
"""
