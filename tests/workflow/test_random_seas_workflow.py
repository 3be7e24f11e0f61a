"""The random_seas stage in Snakemake: its job counts in the dry runs of the default,
paper and smoke configs (one job per sweep, or k chunks and a gather), and a tiny
sweep run in 2 chunks gathered equal to the same sweep in one job, bit for bit."""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

pytestmark = pytest.mark.workflow

from conftest import ROOT, copy_repo, job_stats, output, snakemake  # noqa: E402

from roll.pipeline import random_seas as RSP  # noqa: E402
from roll.pipeline.config import check_workflow_config  # noqa: E402

FIGURES = 8  # config.yaml's random_seas.figures, the first-passage one included


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    return copy_repo(tmp_path_factory.mktemp("random_seas"))


@pytest.mark.parametrize("configfile, first_passage", [
    (None, True), ("config/paper.yaml", True), ("config/smoke.yaml", True)])
def test_dry_run_job_counts(repo, configfile, first_passage):
    args = ["-n", "random_seas"] + (["--configfile", configfile] if configfile else [])
    res = snakemake(repo, *args)
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    block = check_workflow_config([str(ROOT / configfile)] if configfile else [], ROOT)["random_seas"]
    assert stats["random_seas_sweep"] == len(RSP.sweeps(block))
    assert "random_seas_sweep_chunk" not in stats and "random_seas_gather" not in stats
    assert stats["random_seas_forcing"] == stats["random_seas_convergence"] == 1
    assert stats["random_seas_figure"] == FIGURES - 1
    assert stats.get("first_passage", 0) == stats.get("first_passage_figure", 0) == int(first_passage)


def test_dry_run_in_chunks(repo):
    (repo / "chunks.yaml").write_text("random_seas: {chunks: 4}\n")
    res = snakemake(repo, "-n", "random_seas", "--configfile", "chunks.yaml")
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    sweeps = len(RSP.sweeps(check_workflow_config([], ROOT)["random_seas"]))
    assert "random_seas_sweep" not in stats
    assert stats["random_seas_gather"] == sweeps and stats["random_seas_sweep_chunk"] == 4 * sweeps


TINY = {"n": 24, "periods": 3, "ice": {"rate": 2.0, "mean": 0.3},
        "sweeps": {"ice_mean": {"mean": [0.1, 0.3]}},
        "figures": {"random_seas_convergence": {"n": [10, 24]}}}


def test_two_chunks_gathered_equal_one_job(repo):
    """The same copy for both runs (one numba cache: the kernel compiles once)."""
    target = "results/random_seas/ice_mean.nc"
    found = {}
    for chunks in (1, 2):
        (repo / "tiny.yaml").write_text(yaml.safe_dump({"random_seas": {**TINY, "chunks": chunks}}))
        res = snakemake(repo, "-j1", target, "--configfile", "tiny.yaml", timeout=900)
        assert res.returncode == 0, output(res)
        shutil.move(repo / target, repo / f"ice_mean_{chunks}.nc")
        found[chunks] = repo / f"ice_mean_{chunks}.nc"
    assert len(list((repo / "results" / "random_seas" / "chunks").glob("ice_mean_c*.nc"))) == 2
    import xarray as xr

    with xr.open_dataset(found[1]) as one, xr.open_dataset(found[2]) as two:
        assert sorted(one.variables) == sorted(two.variables)
        for v in one.variables:
            np.testing.assert_array_equal(one[v].values, two[v].values, err_msg=v)
        assert one.attrs["input_hash"] == two.attrs["input_hash"]
        k = int(one.capsized_count.sum())
        assert 0 < k < 2 * 24, k  # capsizes and survivors, so the comparison means something
