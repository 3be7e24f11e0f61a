"""A wrong dataset in a smoke results tree stops the figure rule with one line
(issue 16): the Model 1 S_f file copied under every name Fig. 4.24 reads, then only
the figure job run (its inputs in place, no producer allowed to run)."""
from __future__ import annotations

import shutil

import pytest

pytestmark = pytest.mark.workflow

from conftest import ROOT, SMOKE, copy_repo, output, snakemake  # noqa: E402


def test_figure_rule_refuses_a_dataset_of_another_model(tmp_path):
    repo = copy_repo(tmp_path)
    names = ["elastic_nu0.88_e1", "eqdamp_nu0.88_e0.8", "model1_nu0.88_e0.8", "model2_nu0.88_e0.8",
             "rk_nu0.88_e0.8"]
    names += [f"{n}_N80" for n in names]  # the long-run twins (basins.sf.periods_long)
    (repo / "results/sf").mkdir(parents=True)
    for n in names:  # a Model 1 sweep under every name, the elastic one read first
        shutil.copyfile(ROOT / "tests/golden/sf_model1_nu0.88_e0.8.nc", repo / f"results/sf/{n}.nc")
    target = "results/figures/fig4_24.png"
    res = snakemake(repo, target, *SMOKE, "-j1", "--allowed-rules", "basin_figure",
                    "--rerun-triggers", "mtime", timeout=300)
    assert res.returncode != 0, output(res)
    assert not (repo / target).exists()
    assert not list((repo / "results/figures").glob(".*tmp"))
    log = (repo / "results/logs/figures/fig4_24.log").read_text().splitlines()
    assert log == ["results/sf/elastic_nu0.88_e1.nc: model is 'model1', the rule expects "
                   "'elastic' (a dataset of another case); delete it and rerun "
                   "(rule basin_sweep_sf makes it)"], log
