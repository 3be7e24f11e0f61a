"""Tests of the Snakemake workflow: lint, dry runs, config validation, an end-to-end
smoke run, and the code-version inputs (editing a library module reruns exactly the
rules whose scripts import it, transitively).

Every run happens in a temporary copy of the repository (Snakefile, workflow/,
config/, src/), so the checkout's results/ and .snakemake/ are never touched.
"""
from __future__ import annotations

import os
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
import yaml

pytestmark = pytest.mark.workflow

from conftest import ROOT, SMOKE, copy_repo, job_stats, output, snakemake  # noqa: E402


def config_figures(name: str) -> dict:
    return yaml.safe_load((ROOT / "config" / name).read_text())["figures"]


def merged_config(configfile: str | None) -> dict:
    """config.yaml with ``configfile`` merged over it, by Snakemake's own merge."""
    from snakemake.utils import update_config

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    if configfile:
        update_config(cfg, yaml.safe_load((ROOT / configfile).read_text()))
    return cfg


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    """A pristine copy for read-only checks (lint, dry runs, bad configs)."""
    return copy_repo(tmp_path_factory.mktemp("repo"))


# --------------------------------------------------------------------------- #
# (a) lint, (b) dry runs
# --------------------------------------------------------------------------- #
def test_lint_is_clean(repo):
    res = snakemake(repo, "--lint")
    assert res.returncode == 0, output(res)
    assert "Lints for" not in output(res), output(res)
    assert "Congratulations" in output(res)


@pytest.mark.parametrize("configfile", [None, "config/smoke.yaml", "config/paper.yaml"])
def test_dry_run(repo, configfile):
    args = ["-n"] + (["--configfile", configfile] if configfile else [])
    res = snakemake(repo, *args)
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    config = merged_config(configfile)
    figures = config["figures"].values()
    kinds = ("time_history", "fft", "phase", "poincare", "combined", "overlay")
    response = [f for f in figures if f["kind"] in kinds]
    assert stats["response_figure"] == len(response)
    assert stats["unperturbed_potential"] == sum(f["kind"] == "potential" for f in figures)
    assert stats["unperturbed_orbits"] == sum(f["kind"] == "orbits" for f in figures)
    # One simulation per distinct panel (and series): Figs. 3.5-3.8 share their runs.
    runs, settled, searched, searches, n_panels = set(), set(), set(), set(), 0
    for f in response:
        for p in f["panels"]:
            for s in f.get("series") or [{}]:
                n_panels += 1
                model = s.get("model") or p.get("model") or f.get("model")
                e = p.get("e") if p.get("e") is not None else f.get("e")
                key = (model, f["nu"], e, p["a"])
                if p.get("search"):
                    target = tuple(sorted(p["search"].items()))
                    searches.add(key + (target,))
                    searched.add(key + (target, f.get("periods")))
                elif f["kind"] == "overlay":  # recorded from the initial condition
                    runs.add(key + (p["z0"], p["dz0"], f.get("periods")))
                else:  # classified, recorded from the classifier's settling time
                    settled.add(key + (p["z0"], p["dz0"], f.get("periods")))
    assert stats["simulate"] == len(runs)
    assert stats["simulate_settled"] == len(settled)
    assert stats["panel_search"] == len(searches) == stats["simulate_searched"] == len(searched)
    assert len(runs) + len(settled) + len(searched) < n_panels
    # A sweep in one chunk is one job; in k chunks, k jobs and a gather (config basins.*.chunks);
    # an S_f sweep's job also makes its long-run twin (two gathers for k chunk jobs).
    # The lane kernel is compiled by one job before the sweeps (rule numba_kernels).
    basins = config["basins"]
    for kind, one, chunk, gather in (("sf", "basin_sweep_sf", "basin_sweep_sf_chunk", "gather_sf"),
                                     ("map", "map_sweep", "map_sweep_chunk", "gather_map")):
        k, n = basins[kind]["chunks"], stats.get(one, 0) + stats.get(gather, 0)
        assert n > 0, (kind, stats)
        if k == 1:
            assert chunk not in stats and gather not in stats, stats
        else:
            twins = 2 if kind == "sf" and basins["sf"].get("periods_long") else 1
            assert one not in stats and stats[chunk] * twins == k * stats[gather], stats
    assert stats["numba_kernels"] == 1


def test_smoke_and_paper_cover_every_figure():
    """smoke/paper are merged over config.yaml, so each must shrink/grow every figure."""
    figures = set(config_figures("config.yaml"))
    assert set(config_figures("smoke.yaml")) == figures
    assert set(config_figures("paper.yaml")) == figures


def test_slurm_profile_asks_for_as_many_cpus_as_threads():
    """The SLURM plugin submits --cpus-per-task = the job's threads unless a
    cpus_per_task resource is set, which then wins; so the profile must set none
    (or the same number as set-threads), or a multi-threaded job would get fewer
    CPUs than the numba threads it starts."""
    prof = yaml.safe_load((ROOT / "profiles/slurm/config.yaml").read_text())
    assert "cpus_per_task" not in prof.get("default-resources", {})
    threads = prof.get("set-threads", {})
    for rule, res in prof.get("set-resources", {}).items():
        if "cpus_per_task" in res:
            assert res["cpus_per_task"] == threads.get(rule), rule


def test_numba_kernels_imports_only_what_its_users_import(repo):
    """numba_kernels (numba_forced_kernels) is a plain input of the rules that run the
    lane kernel (the forced kernels) (an
    ancient() one would let Snakemake miss their edited modules), so each rerun of it
    reruns them: its library inputs must be among every one of theirs, or an edit of
    a module they do not use would rerun them for nothing."""
    res = snakemake(repo, "-n", "--forceall", *SMOKE)
    assert res.returncode == 0, output(res)
    inputs = {}
    for block in output(res).split("\nrule ")[1:]:
        rule = block.split(":", 1)[0]
        line = next((l for l in block.splitlines() if l.startswith("    input: ")), "")
        files = line[len("    input: "):].split(", ")
        # library inputs are absolute paths (any working directory): compare them
        # relative to the copy
        inputs.setdefault(rule, {Path(f).relative_to(repo).as_posix() if Path(f).is_absolute()
                                 and Path(f).is_relative_to(repo) else f for f in files})
    for name, needed in (("numba_kernels", {"basin_sweep", "basin_sweep_sf", "map_sweep",
                                            "convergence", "bifurcation_sweep", "panel_search",
                                            "simulate_settled", "regime_claims"}),
                         ("numba_forced_kernels", {"random_seas_sweep", "first_passage"})):
        users = {rule for rule, files in inputs.items() if f"results/cache/{name}.json" in files}
        assert needed <= users, (name, users)
        lib = {f for f in inputs[name] if f.startswith("src/roll/")}
        assert "src/roll/integrate/lanes.py" in lib
        for rule in users:
            assert lib <= inputs[rule], (name, rule, sorted(lib - inputs[rule]))


def test_workflow_profile_is_valid_and_read_by_itself(repo):
    """profiles/default sits beside the Snakefile, so a plain `snakemake` reads it."""
    res = snakemake(repo, "-n")
    assert res.returncode == 0, output(res)
    assert "Using workflow specific profile profiles/default" in output(res)
    prof = yaml.safe_load((ROOT / "profiles/default/config.yaml").read_text())
    assert prof["scheduler"] == "greedy" and prof["cores"] == 2
    # the job-rate limiter's timers (see the profile's note) fire every 10 s, not every 1 s
    assert prof["max-jobs-per-timespan"] == "1000/10s"


# --------------------------------------------------------------------------- #
# (c) a bad config fails before any job, naming the key
# --------------------------------------------------------------------------- #
BAD_CONFIGS = [
    ("figures: {fig3_05: {e: 1.5}}", "figures.fig3_05.e", "maximum of 1"),
    ("physics: {qi: 0.3}", "physics.qi", "maximum of 0"),
    ("physics: {qi: -1.0}", "physics.qi", "minimum of -1"),
    ("physics: {q_capsize: 0.3}", "qi", "q_capsize"),
    ("physics: {zeta: fast}", "physics.zeta", "not of type 'number'"),
    ("physics: {damping: 0.1}", "physics", "'damping' was unexpected"),
    ("numerics: {steps_per_period: 4}", "numerics.steps_per_period", "minimum of 8"),
    ("figures: {fig3_05: {nu: 0}}", "figures.fig3_05.nu", "minimum of 0"),
    ("figures: {fig3_05: {periods: 0}}", "figures.fig3_05.periods", "minimum of 1"),
    ("figures: {fig3_05: {transient: 400}}", "figures.fig3_05.transient", "periods"),
    ("figures: {fig3_05: {panels: [{a: -0.1}]}}", "figures.fig3_05.panels[0].a", "minimum of 0"),
    ("figures: {fig3_05: {panels: [{a: 0.1, z0: 1.5}]}}", "figures.fig3_05.panels[0]", "z0"),
    ("figures: {fig3_02: {n: 2}}", "figures.fig3_02.n", "minimum of 3"),
    ("basins: {threads: 0}", "basins.threads", "minimum of 1"),
    ("figures: {fig3_02: {kind: histogram}}", "figures.fig3_02.kind", "histogram"),
    ("figures: {fig9_99: {kind: potential, thesis: '9.99'}}", "figures.fig9_99", "caption"),
]


@pytest.mark.parametrize("text,key,why", BAD_CONFIGS, ids=[b[1] for b in BAD_CONFIGS])
def test_bad_config_fails_before_any_job(tmp_path, text, key, why):
    work = copy_repo(tmp_path)
    (work / "bad.yaml").write_text(text + "\n")
    res = snakemake(work, "-j1", "--configfile", "bad.yaml")  # a real run, not -n
    out = output(res)
    assert res.returncode != 0, out
    assert "Invalid config:" in out and key in out and why in out, out
    assert "Building DAG" not in out and not (work / "results").exists(), out


# --------------------------------------------------------------------------- #
# (d) the smoke workflow end to end, (e) code-version inputs
# --------------------------------------------------------------------------- #
def test_smoke_run_produces_every_figure(smoke_run):
    from PIL import Image

    figures = config_figures("config.yaml")
    for fig, entry in figures.items():
        png = smoke_run / "results" / "figures" / f"{fig}.png"
        assert png.is_file(), fig
        with Image.open(png) as im:
            assert im.text["Title"] == f"Fig. {entry['thesis']}"
            assert f"Thesis Figure {entry['thesis']}." in im.text["Description"]
        assert (smoke_run / "results" / "logs" / "figures" / f"{fig}.log").is_file()
        assert (smoke_run / "results" / "benchmarks" / "figures" / f"{fig}.tsv").is_file()
    sims = sorted((smoke_run / "results" / "sims").glob("*.nc"))
    # the smoke settings reached the runs: 64 steps per period, the smoke record lengths
    assert sims and all("_N64_" in s.name for s in sims)
    smoke = yaml.safe_load((smoke_run / "config" / "smoke.yaml").read_text())["figures"]
    # records from the initial condition (P) or after the classifier's settling time (R)
    lengths = {f"_{x}{f['periods']}_" for f in smoke.values() if "periods" in f for x in "PR"}
    assert all(any(p in s.name for p in lengths) for s in sims)
    searched = [s for s in sims if "_S" in s.name]
    panels = {(f["nu"], p["a"], tuple(sorted(p["search"].items())))
              for f in merged_config("config/smoke.yaml")["figures"].values()
              for p in f.get("panels") or [] if isinstance(p, dict) and p.get("search")}
    assert len(searched) == len(panels) == 4  # Figs. 3.5(a), 3.5(d), 3.11, 3.17 in the smoke config
    assert all("-n4-s0_R40_" in s.name for s in searched)


def test_smoke_response_rows_show_what_was_classified(smoke_run):
    """Every settled row of the smoke run (issue 15): its record starts at the
    classifier's settling time, has the configured periods + 1 settled strobes, and
    the PNG's caption names the regime classified for it."""
    import xarray as xr
    from PIL import Image

    from roll.pipeline import responses as R
    from roll.pipeline.config import check_workflow_config

    # the merged config as the workflow sees it: validated, schema defaults filled in
    config = check_workflow_config([str(ROOT / "config" / "smoke.yaml")], ROOT)
    plan = R.plan(config)
    settled = {**plan.settled_cases, **plan.search_cases}
    assert settled
    for fig, names in plan.by_figure.items():
        entry = config["figures"][fig]
        with Image.open(smoke_run / "results" / "figures" / f"{fig}.png") as im:
            caption = im.text["Description"]
        for name in names:
            if name not in settled:
                continue
            with xr.open_dataset(smoke_run / "results" / "sims" / f"{name}.nc") as ds:
                a = ds.attrs
                start = int(a["record_start_period"])
                if a["regime"] != "rollover":
                    assert start == int(a["settle_periods"]) > 0, name
                    assert int(ds["period"].values[0]) == start, name
                    assert int(ds["q_strobe"].count()) >= entry["periods"] + 1, name
                assert f"{a['regime']}" in caption, (fig, name)


def test_smoke_figures_pass_the_figure_check(smoke_run):
    """The smoke run has ROLL_FIGURE_CHECK=1 (tests/conftest.py), so a failing figure
    fails the run; here: the check ran on every figure and found nothing."""
    logs = sorted((smoke_run / "results" / "logs" / "figures").glob("*.log"))
    assert len(logs) >= len(config_figures("config.yaml"))
    for log in logs:
        text = log.read_text()
        assert f"figure check passed: results/figures/{log.stem}.png" in text, (log.name, text)
        assert "figure check warning" not in text, (log.name, text)


def test_smoke_run_is_up_to_date(smoke_run):
    res = snakemake(smoke_run, "-n", *SMOKE)
    assert res.returncode == 0, output(res)
    assert "Nothing to be done" in output(res), output(res)


@contextmanager
def edited(path: Path):
    """Edit ``path`` (append a comment, make it newer than every output), then
    restore its content and times.  Snakemake 9 skips an input whose mtime changed
    but whose checksum did not, so a real edit is needed to plan a rerun."""
    st, text = path.stat(), path.read_bytes()
    path.write_bytes(text + b"\n# edited by tests/workflow/test_workflow.py\n")
    later = time.time() + 100.0
    os.utime(path, (later, later))
    try:
        yield
    finally:
        path.write_bytes(text)
        os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def plan(repo: Path) -> dict[str, int]:
    """Jobs a dry run with the mtime trigger only plans, without rule all."""
    res = snakemake(repo, "-n", "--rerun-triggers", "mtime", *SMOKE)
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    stats.pop("all", None)
    return stats


@pytest.fixture(scope="module")
def all_jobs(smoke_run) -> dict[str, int]:
    """Every job of the smoke workflow by rule (a forced dry run), without all."""
    res = snakemake(smoke_run, "-n", "--forceall", *SMOKE)
    assert res.returncode == 0, output(res)
    stats = job_stats(output(res))
    stats.pop("all", None)
    return stats


# The smoke config runs each S_f sweep and integrity chart in one job (basin_sweep_sf,
# map_sweep); configs with more chunks run basin_sweep_sf_chunk / map_sweep_chunk and a gather.
COMPUTE_RULES = {"simulate", "basin_sweep", "basin_sweep_sf", "map_sweep", "convergence"}


@pytest.mark.parametrize("module,must,must_not", [
    # plot code: the figures drawn by it, never a computation
    ("plots/response.py", {"response_figure"}, COMPUTE_RULES),
    ("plots/basins.py", {"basin_figure", "basin_figure_convergence"}, COMPUTE_RULES | {"response_figure"}),
    ("plots/unperturbed.py", {"unperturbed_potential", "unperturbed_orbits"},
     COMPUTE_RULES | {"response_figure", "basin_figure"}),
    # the integrator and a model: every simulation-type job and, downstream, its figures
    ("integrate/kernel.py", {"simulate", "response_figure", "basin_sweep", "basin_sweep_sf", "map_sweep",
                      "convergence", "basin_figure"}, {"unperturbed_potential", "unperturbed_orbits"}),
    ("models/elastic.py", {"simulate", "response_figure", "basin_sweep"},
     {"unperturbed_potential", "unperturbed_orbits"}),
    # basin mapping logic: the basin stage only
    ("mapping/basins.py", {"basin_sweep", "basin_sweep_sf", "map_sweep", "convergence"},
     {"simulate", "response_figure", "unperturbed_potential"}),
    # the parameter set: everything
    ("params.py", None, set()),
])
def test_editing_a_module_reruns_exactly_its_users(smoke_run, all_jobs, module, must, must_not):
    """A rerun of a rule reruns all its jobs, and jobs downstream of changed outputs
    rerun too; here the plan is checked per rule: the module's users must rerun
    (all their jobs), the listed unrelated rules must not."""
    with edited(smoke_run / "src" / "roll" / module):
        planned = plan(smoke_run)
    if must is None:
        expect = dict(all_jobs)
        if expect.pop("figure_list", None):  # the table of thesis figures: config and registry only
            expect["html_table"] -= 1  # ... and its HTML page
        assert planned == expect
        return
    for rule in must:
        assert planned.get(rule) == all_jobs[rule], (module, rule, planned)
    assert not (set(planned) & must_not), (module, planned)


def test_touching_without_edit_reruns_nothing(smoke_run):
    path = smoke_run / "src" / "roll" / "integrate" / "kernel.py"
    st = path.stat()
    os.utime(path, (time.time() + 100.0,) * 2)
    try:
        assert plan(smoke_run) == {}
    finally:
        os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
