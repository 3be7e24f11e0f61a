"""Thesis-style figures for :mod:`roll` (shared style in :mod:`roll.plots.style`).

One module per stage of the workflow (:mod:`~roll.plots.unperturbed`,
:mod:`~roll.plots.response`, :mod:`~roll.plots.basins`, :mod:`~roll.plots.bifurcation`,
:mod:`~roll.plots.eqdamp`, :mod:`~roll.plots.experiment`, :mod:`~roll.plots.integrity`
with :mod:`~roll.plots.attractor_legend`, the one colour and name of each attractor).  Each module that draws
several figure kinds of the config has a registry ``FIGURES``: kind -> the function
object that draws it, called with the keyword arguments that the stage's
:mod:`roll.pipeline` module builds (plus ``out`` and ``caption``).  The registries
live per module, not in one table, so that a figure script imports only the plot
code it uses (the workflow reruns a rule when a module it imports changes).

Plot functions only draw: they take arrays or datasets, never read config or
compute results, and write through :func:`roll.plots.style.save` (atomic, with the
thesis figure number and caption in the PNG metadata).
"""
