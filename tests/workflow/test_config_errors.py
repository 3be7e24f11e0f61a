"""Bad configs stop the workflow before any job with one line naming the key.

Table-driven: each bad config is passed as ``snakemake -n --configfile BAD`` in one
scratch copy of the repository; each must exit non-zero with exactly one line
"Invalid config: <key path>: <what> (allowed ...)", no Python traceback, and nothing
under results/.  The first tests check the library's strict reading
(roll.pipeline.common.check_config_files / validate_config) without Snakemake.
"""
from __future__ import annotations

import pytest

from conftest import ROOT, copy_repo, output, snakemake
from roll.params import ParameterError
from roll.pipeline.common import check_config_files, validate_config

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
MINIMAL = {"figures": {"fig3_02": {"kind": "potential", "thesis": "3.2"}}}


# --------------------------------------------------------------------------- #
# The library's checks, without Snakemake
# --------------------------------------------------------------------------- #
def test_yaml_syntax_error_names_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("physics:\n  zeta: 0.1\n  gamma: [0.1, 0.2\nnumerics: {}\n")
    with pytest.raises(ParameterError) as err:
        check_config_files([bad])
    msg = str(err.value)
    assert msg.startswith(f"{bad}, line 4, column 9: YAML syntax error: "), msg
    assert "\n" not in msg and "(allowed: " in msg


def test_duplicate_keys_are_found_at_any_depth_but_merge_keys_pass(tmp_path):
    ok = tmp_path / "ok.yaml"
    ok.write_text("base: &b {nu: 0.88, e: 1.0}\nfig:\n  <<: *b\n  nu: 0.94\n"
                  "list: [{a: 1}, {a: 2}]\nkeys: {1: x, '1': y}\n")
    check_config_files([ok, ok])  # an override of a merged key is no duplicate
    bad = tmp_path / "bad.yaml"
    bad.write_text("figures:\n  fig3_05:\n    panels:\n      - {a: 0.1, z0: 0.0, a: 0.2}\n")
    with pytest.raises(ParameterError, match=r"^figures\.fig3_05\.panels\[0\]\.a: key given "
                                             r"twice in one mapping, .*bad\.yaml lines 4 and 4"):
        check_config_files([bad])


def test_the_schema_refuses_integer_valued_floats_and_fills_defaults_as_before():
    from copy import deepcopy

    from snakemake.utils import validate

    good = deepcopy(MINIMAL)
    validate_config(good, SCHEMA)
    assert good["basins"]["n"] == 101 and good["numerics"]["steps_per_period"] == 128
    plain = deepcopy(MINIMAL)
    validate(plain, str(SCHEMA))  # snakemake's validator: the same defaults
    assert good == plain
    for bad, key in [({"basins": {"n": 21.0}}, "basins.n"),
                     ({"basins": {"convergence": {"n": [51, 101.0]}}}, "basins.convergence.n[1]"),
                     ({"numerics": {"max_events_per_step": True}}, "numerics.max_events_per_step")]:
        with pytest.raises(ParameterError) as err:
            validate_config({**deepcopy(MINIMAL), **bad}, SCHEMA)
        assert str(err.value).startswith(f"{key}: ") and "is not of type 'integer'" in str(err.value)


# --------------------------------------------------------------------------- #
# The workflow: snakemake -n --configfile BAD
# --------------------------------------------------------------------------- #
# (file name, text, key path the one line names, fragments it must hold)
BAD = [
    ("float_n.yaml", "basins: {n: 21.0}", "basins.n",
     ["is not of type 'integer'", "allowed: an integer in [3, 4001]; write 21, not 21.0"]),
    ("float_steps.yaml", "numerics: {steps_per_period: 128.0}", "numerics.steps_per_period",
     ["write 128, not 128.0"]),
    ("float_n_ic.yaml", "bifurcation: {n_ic: 32.5}", "bifurcation.n_ic",
     ["allowed: an integer in [1, 100000]"]),
    ("bool_int.yaml", "numerics: {max_events_per_step: true}", "numerics.max_events_per_step",
     ["is not of type 'integer'"]),
    ("float_item.yaml", "basins: {convergence: {n: [51, 101.0]}}", "basins.convergence.n[1]",
     ["write 101, not 101.0"]),
    ("sf_a.yaml", "basins: {sf: {a_min: 0.5}}", "basins.sf.a_min",
     ["a_min = 0.5 is above a_max = 0.3", "allowed: a_min <= a_max"]),
    ("map_nu.yaml", "basins: {map: {nu_min: 1.5, nu_max: 1.0}}", "basins.map.nu_min",
     ["allowed: nu_min <= nu_max"]),
    ("surface_nu.yaml", "eqdamp: {surfaces: {nu_max: 0.5}}", "eqdamp.surfaces.nu_min",
     ["nu_min = 0.6 is above nu_max = 0.5"]),
    ("bif_start.yaml", "bifurcation: {diagrams: {fig3_10: {start: 0.3, stop: 0.1}}}",
     "bifurcation.diagrams.fig3_10.start", ["allowed: start <= stop"]),
    ("e_range.yaml", "eqdamp: {surfaces: {e_ranges: {wide: [1.0, 0.9]}}}",
     "eqdamp.surfaces.e_ranges.wide", ["item 0 = 1.0 is above item 1 = 0.9",
                                        "allowed: values in increasing order"]),
    ("span.yaml", "experiment: {calibration: {span_deg: [58.0, -54.0]}}",
     "experiment.calibration.span_deg", ["increasing order"]),
    ("dup.yaml", "physics:\n  zeta: 0.1\n  gamma: 0.005\n  zeta: 0.2", "physics.zeta",
     ["key given twice in one mapping", "dup.yaml lines 2 and 4", "allowed: each key once"]),
    ("dup_deep.yaml", "figures:\n  fig3_05:\n    nu: 0.88\n    nu: 0.94", "figures.fig3_05.nu",
     ["lines 3 and 4"]),
    ("dup.json", '{"physics": {"zeta": 0.1, "zeta": 0.2}}', "zeta",
     ["key given twice in one object of", "dup.json"]),
    ("not_mapping.yaml", "physics: 3", "physics", ["allowed: a mapping"]),
    ("text_float.yaml", "physics: {zeta: 1e-3}", "physics.zeta",
     ["YAML reads 1e-3 as text: write 1.0e-3"]),
    ("qi.yaml", "physics: {qi: 0.3}", "physics.qi",
     ["maximum of 0", "allowed: a number in (-1, 0)"]),
    ("unknown.yaml", "physics: {damping: 0.1}", "physics",
     ["'damping' was unexpected", "allowed: keys zeta, gamma, c3, c5, qi"]),
    ("enum.yaml", "physics: {eqdamp_reading: tau}", "physics.eqdamp_reading",
     ["allowed: one of pi, 2pi"]),
    ("cross.yaml", "physics: {q_capsize: 0.3}", "physics", ["q_capsize"]),
]


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    return copy_repo(tmp_path_factory.mktemp("repo"))


@pytest.mark.workflow
@pytest.mark.parametrize("name,text,key,parts", BAD, ids=[b[0] for b in BAD])
def test_bad_config_stops_with_one_line_naming_the_key(repo, tmp_path, name, text, key, parts):
    bad = tmp_path / name
    bad.write_text(text + "\n")
    res = snakemake(repo, "-n", "--configfile", str(bad))
    out = output(res)
    assert res.returncode != 0, out
    lines = [line for line in out.splitlines() if "Invalid config:" in line]
    assert len(lines) == 1, out
    line = lines[0]
    assert line.startswith(f"Invalid config: {key}: "), line
    assert "(allowed" in line or key == "physics" and "q_capsize" in line, line
    for part in parts:
        assert part in line, line
    assert "Traceback" not in out and "Building DAG" not in out, out
    assert not (repo / "results").exists(), out


@pytest.mark.workflow
def test_yaml_syntax_error_in_a_configfile_stops_before_the_workflow(repo, tmp_path):
    """Snakemake reads --configfile files itself, before the Snakefile runs, and says
    only that the file is not valid YAML (no name, no line): the workflow cannot
    reach that error.  It still stops cleanly: one line, no traceback, no output."""
    bad = tmp_path / "syntax.yaml"
    bad.write_text("physics: {zeta: [0.1\n")
    res = snakemake(repo, "-n", "--configfile", str(bad))
    out = output(res)
    assert res.returncode != 0, out
    assert sum("not valid JSON or YAML" in line for line in out.splitlines()) == 1, out
    assert "Traceback" not in out and not (repo / "results").exists(), out
