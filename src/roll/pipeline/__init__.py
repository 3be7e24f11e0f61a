"""The config-to-library layer: from the validated workflow config to library calls.

One module per stage of the workflow (workflow/rules/<stage>.smk):

=================  ===========================================================
common             format_number, the physics / numerics blocks, captions
unperturbed        Figs. 3.2-3.3 (kinds potential, orbits)
responses          simulations, regime searches, response figures
basins             basin sweeps, S_f sweeps, integrity charts, thresholds
bifurcation        bifurcation diagrams and the regime-claims table
eqdamp             the equivalent-damping study (thesis Sec. 4.5)
experiment         the chapter-5 experiment
integrity          attractors, continuation, dynamical integrity (issue 18)
random_seas        Monte Carlo capsize in random seas and under ice (issue 20)
report             the claims, the figure list and the report's placement
=================  ===========================================================

Each stage module offers what its .smk file needs, so that the rules hold no logic:
``check(config)`` (the cross-field checks a JSON schema cannot express; raises
:class:`~roll.params.ParameterError` whose message starts with the config path),
``targets(config)`` (the stage's final files, for its target rule in collect.smk),
the run arguments of its jobs (plain values, compared by Snakemake's params
trigger) and the caption notes (the parameters of a run, from the config).

Nothing here imports Snakemake, numba, the integrator or the plotting code: every
rule lists the library files its script imports (transitively) as inputs, and a
script that only needs to name a case or build arguments must not rerun because a
kernel or a plot module was edited.  (A few functions import a library module
inside the function, where they compute what a figure draws; that import is then a
dependency of the scripts that call them.)
"""
