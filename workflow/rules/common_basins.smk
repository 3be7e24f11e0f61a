"""Shared set-up of the basin stage (workflow/rules/basins.smk): the sweeps, S_f
sweeps and integrity charts the basin-type figures of the config need, and the
functions the stage's rules use.  Functions only; no rules."""

import roll.pipeline.basins as BF

BASINS = config["basins"]
BASIN_SWEEPS = BF.basin_sweeps(FIGURES)
SF_SWEEPS = BF.sf_sweeps(FIGURES)
MAPS = BF.maps(FIGURES)
SF_A = BF.grid(BASINS["sf"]["a_min"], BASINS["sf"]["a_max"], BASINS["sf"]["a_step"])
MAP_NU = BF.grid(BASINS["map"]["nu_min"], BASINS["map"]["nu_max"], BASINS["map"]["nu_step"])
MAP_A = BF.grid(BASINS["map"]["a_min"], BASINS["map"]["a_max"], BASINS["map"]["a_step"])
CONVERGENCE = {f"case{i}": c for i, c in enumerate(BASINS["convergence"]["cases"])}


def basin_extra_targets():
    """Targets beyond the config's figures: the thresholds table and the
    convergence figure (not a thesis figure)."""
    out = []
    if SF_SWEEPS or MAPS:
        out.append("results/tables/basin_thresholds.csv")
    if CONVERGENCE:
        out.append("results/figures/extra_basin_convergence.png")
    return out


def _sweep_params(spec, **kw):
    return dict(params=BF.params(spec, config["physics"]).as_dict(),
                numerics=BF.numerics(config["numerics"]).__dict__, **kw)


#: Per-cell and attractor variables of a basin sweep that an S_f curve does not keep.
SF_DROP = ["basin", "capsize_time", "n_impacts", "status", "attractor", "period",
           "attractor_period", "attractor_impacts_per_period", "attractor_q", "attractor_dq",
           "attractor_fraction", "inside"]


def _sf_run(w, a):
    """The run parameters of S_f sweep ``{sweep}`` at the amplitudes ``a``."""
    return _sweep_params(SF_SWEEPS[w.sweep], a=a, n=BASINS["sf"]["n"],
                         periods=BASINS["sf"]["periods"], window=2, max_attractors=1)


def _map_run(w, nu):
    """The run parameters of integrity chart ``{map}`` at the frequencies ``nu``."""
    return _sweep_params(MAPS[w.map], nu=nu, a=MAP_A.tolist(), n=BASINS["map"]["n"],
                         periods=BASINS["map"]["periods"])


def _basin_figure_inputs(w):
    e = FIGURES[w.fig]
    kind = e["kind"]
    if kind == "basins":
        names = {BF.sweep_name(p["model"], p["nu"], p["e"]) for p in BF.basin_panels(e)}
        return [f"results/basins/{n}.nc" for n in sorted(names)]
    if kind == "stability_fraction":
        names = {BF.sweep_name(c["model"], c["nu"], c["e"]) for cs in BF.sf_panels(e) for c in cs}
        return [f"results/sf/{n}.nc" for n in sorted(names)]
    if kind == "stability_boundary":
        return [f"results/maps/{BF.map_name(m['model'], m['e'])}.nc" for m in e["models"]]
    return []
