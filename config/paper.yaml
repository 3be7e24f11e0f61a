# Paper configuration: the figures of config/config.yaml at full resolution
# (`snakemake -j2 --configfile config/paper.yaml`).
# Snakemake merges this file over config/config.yaml key by key (lists are
# replaced), so only what differs is written here; every figure of config.yaml
# must be listed (tests/workflow/test_workflow.py checks it).

numerics:
  steps_per_period: 256

basins:
  n: 201
  periods: 100
  sf: {n: 101, periods: 100, a_step: 0.004, a_step_long: null, chunks: 8}
  map: {n: 31, periods: 100, nu_step: 0.02, a_step: 0.004, chunks: 8}
  convergence: {periods: [20, 50, 100, 200, 400, 800], n: [51, 101, 201, 401]}

figures:
  fig3_02: {n: 2001}
  fig3_03: {n: 2001}
  fig3_05: &nu088 {periods: 1000, window: [960, 1000]}
  fig3_06: *nu088
  fig3_07: *nu088
  fig3_08: *nu088
  fig3_11: *nu088
  fig3_12: *nu088
  fig3_13: *nu088
  fig3_14: *nu088
  fig3_17: *nu088
  fig3_18: *nu088
  fig3_19: *nu088
  fig3_20: *nu088
  fig4_02: &resp4 {periods: 1000, window: [960, 1000]}
  fig4_03: *resp4
  fig4_04: *resp4
  fig4_05: *resp4
  fig4_06: *resp4
  fig4_07: *resp4
  fig4_08: *resp4
  fig4_17: *resp4
  fig4_18: *resp4
  fig4_19: *resp4
  fig4_20: *resp4
  fig4_09: {}
  fig4_32: {}
  fig4_33: {}
  fig4_34: {}
  fig3_04: {n: 101}
  fig3_09: {}
  fig3_15: {}
  fig3_21: {}
  fig3_23: {}
  fig3_24: {}
  fig4_10: {}
  fig4_11: {}
  fig4_13: {}
  fig4_15: {}
  fig4_21: {}
  fig4_22: {}
  fig4_24: {}
  fig4_25: {}
  fig4_27: {}
  fig4_28: {}
  fig4_30: {}
  fig4_31: {}

experiment:
  calibration: {n_scan: 40, periods: 200, transient: 100}
  simulation: {periods: 400, transient: 200, steps_per_period: 256}
  sensitivity: {scales: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]}
  free_decay: {dt_s: 0.002}

# Sec. 4.5 (eqdamp): longer records, the finer (nu, e) grid (nu step 0.02).
eqdamp:
  periods: 1000
  transient: 500
  surfaces: {nu_step: 0.02, n_e: 21, periods: 600, transient: 300}
  sensitivity: {record_periods: [10, 20, 50, 100, 200, 500, 1000, 2000]}

# Bifurcation diagrams at the issue's resolution: a-step 0.002 (nu-step 0.01 for
# Fig. 3.25), 32 initial conditions per value, settling up to 3000 periods, a
# 1000-period final run for the exponent and the 0-1 test.
bifurcation:
  n_ic: 32
  n_samples: 64
  classifier: {settle_max: 3000, lyap_periods: 1000, zero_one_c: 64}
  table: {n_ic: 32}
  diagrams:
    fig3_10: {step: 0.002}
    fig3_16: {step: 0.002}
    fig3_22: {step: 0.002}
    fig3_25: {step: 0.01}
    fig4_12: {step: 0.002}
    fig4_14: {step: 0.002}
    fig4_16: {step: 0.002}
    fig4_23: {step: 0.002}
    fig4_26: {step: 0.002}
    fig4_29: {step: 0.002}

# Response rows: classified with the paper regime table's settings.
responses:
  classifier: {settle_max: 3000, lyap_periods: 1000, zero_one_c: 64}

# Initial-condition searches of the response panels that name a regime.
panel_search:
  n_ic: 128
  classifier: {settle_max: 3000, lyap_periods: 1000, zero_one_c: 64}

integrity:
  n: 201
  settle: 400
  profiles:
    models: [{model: elastic, e: 1.0}, {model: model1, e: 0.8}, {model: model2, e: 0.8}, {model: rk, e: 0.8}, {model: eqdamp, e: 0.8}]
    nu: [0.88, 0.94, 1.2]
    a_min: 0.0
    a_max: 0.3
    a_step: 0.002
  nu_sweeps:
    - {model: elastic, e: 1.0, a: 0.08, nu_min: 0.6, nu_max: 1.4, nu_step: 0.01}
  resolution: {model: elastic, e: 1.0, nu: 0.88, a: [0.06, 0.1, 0.13, 0.16], n: [51, 101, 201, 401]}

# 1e5 realisations per point, 200 peak periods, the full sweeps; smallest resolved
# probability of every sweep 3.8e-5.  Set chunks to fan the sweeps out over SLURM.
random_seas:
  n: 100000
  periods: 200
  sweeps:
    sigma: {nu_p: [0.88, 0.94, 1.2], sigma_f: [0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.05, 0.06]}
    ice_rate: {rate: [0.05, 0.1, 0.25, 0.5, 1.0, 2.0], on_sea: true}
    ice_mean: {mean: [0.025, 0.05, 0.1, 0.15, 0.2, 0.3], on_sea: true}
    models: {models: [elastic, model1, model2, rk, eqdamp], e: [0.8, 1.0]}
    eqdamp: {models: [eqdamp, model2, rk], e: [0.6, 0.7, 0.75, 0.85, 0.9, 0.95]}
  forcing: {records: 256, periods: 1000, segment_periods: 32}
  first_passage: {n: 10000, max_periods: 600}   # interval half-width ~1.4 %; about 3 min on one core
  figures:
    random_seas_convergence: {point: 0.03, n: [1000, 10000, 100000]}
