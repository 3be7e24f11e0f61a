"""Studies (roll.pipeline.config): a study of another ship is read alone, plans only
what it asks for, writes only under its own folder results/<study>/, evaluates no
thesis claim; the thesis stays the default; `snakemake -d OTHER_DIR` works."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

pytestmark = pytest.mark.workflow

from conftest import copy_repo, job_stats, output, snakemake  # noqa: E402

STUDY = ("--config", "study=example_ship")
#: rule -> jobs of config/studies/example_ship.yaml: 5 figures, 2 settled runs, 1 basin sweep,
#: 2 S_f sweeps, the thresholds table (and its HTML table for the report) and the
#: kernel cache
EXPECTED = {"numba_kernels": 1, "simulate_settled": 2, "unperturbed_orbits": 1,
            "unperturbed_potential": 1, "basin_sweep": 1, "basin_sweep_sf": 2,
            "response_figure": 1, "basin_figure": 2, "basin_thresholds": 1, "html_table": 1,
            "all": 1}
SMALL = {"basins": {"n": 15, "periods": 20,
                    "sf": {"n": 11, "periods": 20, "a_step": 0.04, "chunks": 1}}}


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    return copy_repo(tmp_path_factory.mktemp("studies"))


def test_study_plans_only_what_it_asks_for(repo):
    res = snakemake(repo, "-n", *STUDY)
    assert res.returncode == 0, output(res)
    assert job_stats(output(res)) == EXPECTED
    for thesis_only in ("claims", "regime_claims", "regime_table", "eqdamp", "experiment",
                        "panel_search", "convergence"):
        assert f"rule {thesis_only}" not in output(res)


def test_study_from_a_configfile_that_names_it(repo, tmp_path):
    """A --configfile that sets `study:` is a study by itself (not merged over the
    thesis config): the same 14 jobs."""
    own = yaml.safe_load((repo / "config" / "studies" / "example_ship.yaml").read_text())
    own["study"] = "my_ship"
    f = tmp_path / "my_ship.yaml"
    f.write_text(yaml.safe_dump(own))
    res = snakemake(repo, "-n", "--configfile", str(f))
    assert res.returncode == 0, output(res)
    assert job_stats(output(res)) == EXPECTED


@pytest.mark.parametrize("value, words", [
    ("study=nope", ["study: no study 'nope'", "grace2012", "example_ship"]),
    ("study=Bad-Name", ["study: 'Bad-Name' is not a study name"]),
    ("study=figures", ["study: 'figures' is the name of a folder of the thesis's results/"]),
])
def test_bad_study_one_line(repo, value, words):
    res = snakemake(repo, "-n", "--config", value)
    assert res.returncode != 0
    text = output(res)
    assert "Invalid config: study: " in text, text
    assert "Traceback" not in text
    for w in words:
        assert w in text, (w, text)


def test_study_run_writes_only_under_its_folder(repo, tmp_path):
    """The whole example study on small grids: every output under
    results/example_ship/, nothing in the thesis's results/ or .snakemake/."""
    small = tmp_path / "small.yaml"
    small.write_text(yaml.safe_dump(SMALL))
    before = {p for p in repo.rglob("*") if p.is_file()}
    res = snakemake(repo, "-j2", *STUDY, "--configfile", str(small), timeout=900)
    assert res.returncode == 0, output(res)
    new = {p.relative_to(repo).as_posix() for p in repo.rglob("*") if p.is_file()} \
        - {p.relative_to(repo).as_posix() for p in before}
    outside = sorted(p for p in new if not p.startswith("results/example_ship/")
                     and not p.startswith(".numba_cache/") and not p.startswith(".snakemake/log/")
                     and "__pycache__" not in p)
    assert outside == [], outside
    figures = sorted(p for p in new if p.startswith("results/example_ship/results/figures/"))
    assert [Path(p).stem for p in figures] == sorted(
        yaml.safe_load((repo / "config/studies/example_ship.yaml").read_text())["figures"])
    from roll.pipeline.config import THESIS_RESULT_FOLDERS

    made = {p.name for p in (repo / "results").iterdir()}  # (a dry run makes its study's)
    assert "example_ship" in made and not made & THESIS_RESULT_FOLDERS, made
    assert (repo / "results/example_ship/.snakemake/metadata").is_dir()
    assert not any(p.startswith("results/example_ship/results/report/") for p in new)
    # the default caption of a figure without a caption file, in the PNG
    from PIL import Image

    meta = Image.open(repo / "results/example_ship/results/figures/ship_basins.png").info
    assert "basins of the study example_ship" in meta["Description"], meta
    # a second run has nothing to do
    res = snakemake(repo, "-n", *STUDY, "--configfile", str(small))
    assert "Nothing to be done" in output(res), output(res)


def test_thesis_dry_run_from_another_directory(repo, tmp_path):
    """`snakemake -s REPO/Snakefile -d OTHER_DIR`: the thesis smoke config plans its
    jobs there (configfile, library files and registry are found by absolute path)."""
    other = tmp_path / "elsewhere"
    other.mkdir()
    res = snakemake(repo, "-n", "-s", str(repo / "Snakefile"), "-d", str(other),
                    "--configfile", str(repo / "config" / "smoke.yaml"))
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    assert stats["claims"] == 1 and stats["all"] == 1 and sum(stats.values()) > 150


def test_thesis_writes_only_into_its_result_folders(repo):
    """Every output of the thesis study (smoke config, dry run of everything) lies in
    one of THESIS_RESULT_FOLDERS, the names a study may not take."""
    import re

    from roll.pipeline.config import THESIS_RESULT_FOLDERS

    res = snakemake(repo, "-n", "--forceall", "--configfile", "config/smoke.yaml")
    assert res.returncode == 0, output(res)
    folders = set(re.findall(r"\bresults/([A-Za-z0-9_]+)/", output(res)))
    assert folders and folders <= THESIS_RESULT_FOLDERS, folders - THESIS_RESULT_FOLDERS
