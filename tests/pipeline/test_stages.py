"""Tests of the stage layer as a whole: every figure kind a pipeline module names has
its function in the plots registry, and no pipeline module imports numba, the
integrator or the plots at import time (the rules' code inputs stay narrow)."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

from roll import pipeline
from roll.pipeline import basins as BF
from roll.pipeline import responses as R
from roll.pipeline import unperturbed as UP

PIPELINE = Path(pipeline.__file__).parent


@pytest.mark.parametrize("stage,plots", [(R, "response"), (BF, "basins"), (UP, "unperturbed")])
def test_every_kind_has_its_plot_function(stage, plots):
    import importlib

    registry = importlib.import_module(f"roll.plots.{plots}").FIGURES
    assert tuple(registry) == stage.KINDS
    assert all(callable(f) and f.__doc__ for f in registry.values())


@pytest.mark.parametrize("path", sorted(PIPELINE.glob("*.py")), ids=lambda p: p.name)
def test_pipeline_imports_no_numba_at_module_level(path):
    tree = ast.parse(path.read_text())
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    names = {n.module for n in top if isinstance(n, ast.ImportFrom)}
    names |= {a.name for n in top if isinstance(n, ast.Import) for a in n.names}
    bad = {n for n in names if n and (n.split(".")[0] in ("numba", "matplotlib", "snakemake")
                                       or n.startswith(("roll.integrate", "roll.plots",
                                                        "roll.mapping", "roll.models")))}
    assert not bad, bad


CONFIG = {
    "physics": {"zeta": 0.01, "gamma": 0.005, "c3": -1.1, "c5": 0.1, "qi": -0.4,
                "q_capsize": 1.0, "eqdamp_reading": "pi", "model1_jump": "delta_limit",
                "v_stick": 1e-7},
    "numerics": {"steps_per_period": 128, "max_events_per_step": 256},
    "basins": {"n": 11, "periods": 20, "window": 2, "max_attractors": 3, "threads": 1,
               "sf": {"a_min": 0.0, "a_max": 0.1, "a_step": 0.05, "n": 9, "periods": 10,
                      "chunks": 1},
               "map": {"nu_min": 0.8, "nu_max": 1.0, "nu_step": 0.1, "a_min": 0.0,
                       "a_max": 0.1, "a_step": 0.05, "n": 9, "periods": 10, "chunks": 1},
               "convergence": {"cases": [], "base_n": 9, "base_periods": 10, "n": [9],
                               "periods": [10], "steps_per_period": [64]}},
    "figures": {
        "fig3_09": {"kind": "basins", "thesis": "3.9", "model": "elastic", "nu": 0.88, "e": 1.0,
                    "a": None, "panels": [{"a": 0.1}, {"a": 0.05}, {"a": 0.1, "e": 0.9}]},
        "fig3_23": {"kind": "stability_fraction", "thesis": "3.23", "nu": 0.88,
                    "curves": [{"model": "elastic", "e": 1.0}], "panels": [{}]},
    },
}


def test_basin_plan_targets_and_run_arguments():
    p = BF.plan(CONFIG)
    assert p.basin_sweeps == {"elastic_nu0.88_e1": {"model": "elastic", "nu": 0.88, "e": 1.0,
                                                   "a": [0.05, 0.1]},
                              "elastic_nu0.88_e0.9": {"model": "elastic", "nu": 0.88, "e": 0.9,
                                                     "a": [0.1]}}
    assert list(p.sf_sweeps) == ["elastic_nu0.88_e1"] and not p.maps and not p.convergence
    assert p.sf_a.tolist() == [0.0, 0.05, 0.1]
    assert BF.targets(CONFIG) == ["results/figures/fig3_09.png", "results/figures/fig3_23.png",
                                  "results/tables/basin_thresholds.csv"]
    run = BF.basin_run(CONFIG, p, "elastic_nu0.88_e1")
    assert run["a"] == [0.05, 0.1] and run["n"] == 11 and run["max_attractors"] == 3
    assert run["params"]["qi"] == -0.4 and run["params"]["nu"] == 0.88
    assert run["numerics"] == {"steps_per_period": 128, "max_events_per_step": 256}
    sf = BF.sf_run(CONFIG, p, "elastic_nu0.88_e1", [0.0])
    assert (sf["window"], sf["max_attractors"], sf["n"]) == (2, 1, 9)
    assert BF.figure_inputs(CONFIG["figures"]["fig3_09"]) == [
        "results/basins/elastic_nu0.88_e0.9.nc", "results/basins/elastic_nu0.88_e1.nc"]
