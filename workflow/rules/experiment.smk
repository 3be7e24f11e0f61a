"""Stage experiment: chapter 5, the model-scale experiment (identification and predictions).

config `experiment` -> roll.pipeline.experiment -> roll.experiment.study ->
results/experiment/*.nc and results/tables/experiment_*.csv -> Figs. 5.13-5.29.

* experiment_identification   eqs. 5.1-5.9, 5.19-5.22: thesis value beside computed (CSV)
* experiment_calibration      wave amplitude for the reported free span at N_m = 2.4 rad/s
* experiment_response         free response and every barrier angle, one motor speed
                              and one restitution law (constant e or eq. 5.23)
* experiment_calibration_reading, experiment_response_reading
                              the same for a reading of experiment.readings (e.g.
                              omega_n = 4.83 rad/s, errata 24/32), results/experiment/readings/<name>/
* experiment_predictions      maximum positive roll and % reduction beside the thesis (CSV)
* experiment_sensitivity      the same at reduced wave amplitudes (NetCDF, then CSV)
* experiment_free_decay       Fig. 5.28's free vibration from 10 deg
* experiment_figure           any figure of experiment.figures

The input and params functions live in roll.pipeline.experiment, so that this file
holds rules only.  Without an `experiment` section in the config nothing is added.
"""
from roll.pipeline import experiment as EXP  # noqa: E402

EXPERIMENT = config.get("experiment")
if EXPERIMENT:
    check_config(EXP.check_block, EXPERIMENT)


EXPERIMENT_TARGETS = EXP.targets(config)


rule experiment_identification:
    """Identification table of chapter 5 (thesis value beside computed value)."""
    input:
        lib=lib_deps("workflow/scripts/experiment_identification.py"),
    output:
        "results/tables/experiment_identification.csv",  # in the report: rule html_table
    log:
        "results/logs/experiment/identification.log",
    benchmark:
        "results/benchmarks/experiment/identification.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_identification.py"


rule experiment_calibration:
    """Principal wave amplitude giving the reported free response span at 2.4 rad/s."""
    input:
        lib=lib_deps("workflow/scripts/experiment_calibration.py"),
    output:
        "results/experiment/calibration.nc",
    params:
        model=config_part("experiment", "model"),
        excitation=config_part("experiment", "excitation"),
        calibration=config_part("experiment", "calibration"),
        simulation=config_part("experiment", "simulation"),
    log:
        "results/logs/experiment/calibration.log",
    benchmark:
        "results/benchmarks/experiment/calibration.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_calibration.py"


rule experiment_response:
    """Free response and every barrier angle at one motor speed and restitution law."""
    input:
        calibration="results/experiment/calibration.nc",
        lib=lib_deps("workflow/scripts/experiment_response.py"),
    output:
        "results/experiment/response_N{motor}_{law}.nc",
    params:
        model=config_part("experiment", "model"),
        excitation=config_part("experiment", "excitation"),
        simulation=config_part("experiment", "simulation"),
        barriers=config_part("experiment", "barriers_deg", []),
        expect=lambda w, input: EXP.expectations(config, [input.calibration]),
    log:
        "results/logs/experiment/response_N{motor}_{law}.log",
    benchmark:
        "results/benchmarks/experiment/response_N{motor}_{law}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        motor=one_of(f"{float(m):g}" for m in config_part("experiment", "motor_speeds", [])),
        law=one_of(EXP.LAW_NAMES),
    script:
        "../scripts/experiment_response.py"


rule experiment_calibration_reading:
    """The calibration of a reading of the model (experiment.readings)."""
    input:
        lib=lib_deps("workflow/scripts/experiment_calibration.py"),
    output:
        "results/experiment/readings/{reading}/calibration.nc",
    params:
        model=lambda wildcards: EXP.reading_model(EXPERIMENT, wildcards.reading),
        excitation=config_part("experiment", "excitation"),
        calibration=config_part("experiment", "calibration"),
        simulation=config_part("experiment", "simulation"),
    log:
        "results/logs/experiment/readings/{reading}/calibration.log",
    benchmark:
        "results/benchmarks/experiment/readings/{reading}/calibration.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        reading=one_of(EXP.reading_names(EXPERIMENT)[1:]),
    script:
        "../scripts/experiment_calibration.py"


rule experiment_response_reading:
    """A reading's free response and every barrier angle at one motor speed and law."""
    input:
        calibration="results/experiment/readings/{reading}/calibration.nc",
        lib=lib_deps("workflow/scripts/experiment_response.py"),
    output:
        "results/experiment/readings/{reading}/response_N{motor}_{law}.nc",
    params:
        model=lambda wildcards: EXP.reading_model(EXPERIMENT, wildcards.reading),
        excitation=config_part("experiment", "excitation"),
        simulation=config_part("experiment", "simulation"),
        barriers=config_part("experiment", "barriers_deg", []),
        expect=lambda w, input: EXP.expectations(config, [input.calibration]),
    log:
        "results/logs/experiment/readings/{reading}/response_N{motor}_{law}.log",
    benchmark:
        "results/benchmarks/experiment/readings/{reading}/response_N{motor}_{law}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        reading=one_of(EXP.reading_names(EXPERIMENT)[1:]),
        motor=one_of(f"{float(m):g}" for m in config_part("experiment", "motor_speeds", [])),
        law=one_of(EXP.LAW_NAMES),
    script:
        "../scripts/experiment_response.py"


rule experiment_predictions:
    """Maximum positive roll and % reduction per barrier angle beside the thesis."""
    input:
        responses=lambda wildcards: EXP.all_response_files(EXPERIMENT),
        lib=lib_deps("workflow/scripts/experiment_predictions.py"),
    output:
        "results/tables/experiment_predictions.csv",  # in the report: rule html_table
    params:
        expect=lambda w, input: EXP.expectations(config, input.responses),
    log:
        "results/logs/experiment/predictions.log",
    benchmark:
        "results/benchmarks/experiment/predictions.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_predictions.py"


rule experiment_sensitivity:
    """Maximum positive roll per barrier angle at reduced wave amplitudes."""
    input:
        calibration="results/experiment/calibration.nc",
        lib=lib_deps("workflow/scripts/experiment_sensitivity.py"),
    output:
        "results/experiment/sensitivity.nc",
    params:
        model=config_part("experiment", "model"),
        excitation=config_part("experiment", "excitation"),
        simulation=config_part("experiment", "simulation"),
        sensitivity=config_part("experiment", "sensitivity"),
        barriers=config_part("experiment", "barriers_deg", []),
        expect=lambda w, input: EXP.expectations(config, [input.calibration]),
    log:
        "results/logs/experiment/sensitivity.log",
    benchmark:
        "results/benchmarks/experiment/sensitivity.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_sensitivity.py"


rule experiment_sensitivity_table:
    """The sensitivity dataset as a CSV table."""
    input:
        sensitivity="results/experiment/sensitivity.nc",
        lib=lib_deps("workflow/scripts/experiment_sensitivity_table.py"),
    output:
        "results/tables/experiment_sensitivity.csv",  # in the report: rule html_table
    params:
        expect=lambda w, input: EXP.expectations(config, [input.sensitivity]),
    log:
        "results/logs/experiment/sensitivity_table.log",
    benchmark:
        "results/benchmarks/experiment/sensitivity_table.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_sensitivity_table.py"


rule experiment_free_decay:
    """Free vibration from 10 deg: linear eq. 5.18 and full eq. 5.12 (Fig. 5.28)."""
    input:
        lib=lib_deps("workflow/scripts/experiment_free_decay.py"),
    output:
        "results/experiment/free_decay.nc",
    params:
        model=config_part("experiment", "model"),
        free_decay=config_part("experiment", "free_decay"),
    log:
        "results/logs/experiment/free_decay.log",
    benchmark:
        "results/benchmarks/experiment/free_decay.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    script:
        "../scripts/experiment_free_decay.py"


rule experiment_figure:
    """One figure of experiment.figures."""
    input:
        unpack(lambda wildcards: {**EXP.figure_inputs(EXPERIMENT, wildcards.fig),
                                  "lib": lib_deps("workflow/scripts/experiment_figure.py")}),
    output:
        report("results/figures/{fig}.png", caption="../report/figure.rst",
               category=figure_category, subcategory=figure_subcategory, labels=figure_labels),
    params:
        figure=lambda wildcards: EXPERIMENT["figures"][wildcards.fig],
        settings=lambda wildcards: {**{k: EXPERIMENT[k] for k in ("model", "morlet")},
                                    "reading_labels": EXP.reading_labels(EXPERIMENT)},
        caption=lambda wildcards: caption_text(wildcards.fig, EXP.run_note(EXPERIMENT)),
        expect=lambda w, input: EXP.expectations(
            config, [*input.responses, *input.sensitivity, *input.free_decay]),
    log:
        "results/logs/figures/{fig}.log",
    benchmark:
        "results/benchmarks/figures/{fig}.tsv"
    threads: 1
    conda:
        "../envs/roll.yaml"
    wildcard_constraints:
        fig=one_of(config_part("experiment", "figures")),
    script:
        "../scripts/experiment_figure.py"
