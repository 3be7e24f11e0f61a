# Smoke configuration: the same figures as config/config.yaml on tiny grids, for CI
# and golden files (`snakemake -j2 --configfile config/smoke.yaml`).
# Snakemake merges this file over config/config.yaml key by key (lists are
# replaced), so only what differs is written here; every figure of config.yaml
# must be listed so that none runs at full size (tests/test_workflow.py checks it).

numerics:
  steps_per_period: 64

basins:
  # chunks: 1: each S_f sweep and integrity chart is one job (rules sf_sweep /
  # map_sweep), with nothing to gather - fewer job start-ups.  Chunking never changes
  # the data: the goldens made with 2 chunks, then with 1 chunk and a gather job, and
  # then with one job equalled each other in every variable and coordinate at zero
  # tolerance; only their provenance (what they were made from) differed.
  n: 21
  periods: 20
  window: 8
  sf: {n: 11, periods: 20, a_min: 0.0, a_max: 0.3, a_step: 0.03, chunks: 1}
  map: {n: 7, periods: 20, nu_min: 0.6, nu_max: 1.4, nu_step: 0.4, a_min: 0.0, a_max: 0.3, a_step: 0.06, chunks: 1}
  convergence: {base_n: 11, base_periods: 20, periods: [10, 20], n: [7, 11], steps_per_period: [32, 64],
                cases: [{model: elastic, nu: 0.88, a: 0.12, e: 1.0}]}

figures:
  fig3_02: {n: 201}
  fig3_03: {n: 201}
  fig3_05: &nu088 {periods: 40, transient: 20, window: [30, 40]}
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
  fig4_02: &resp4 {periods: 40, transient: 20, window: [30, 40]}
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
  fig4_09: {periods: 20}
  fig4_32: {periods: 10}
  fig4_33: {periods: 10}
  fig4_34: {periods: 10}
  fig3_04: {n: 11}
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
  calibration: {n_scan: 12, periods: 30, transient: 15}
  simulation: {periods: 40, transient: 20, steps_per_period: 64}
  sensitivity: {scales: [0.5, 0.9]}
  free_decay: {dt_s: 0.01}

# Sec. 4.5 (eqdamp): short records and a coarse (nu, e) grid.
eqdamp:
  n_per_period: 8
  periods: 60
  transient: 30
  window_periods: 10
  zeta_check: {e: [0.9, 0.99], eps: [-0.5, 0.0]}
  surfaces: {nu_step: 0.4, n_e: 3, periods: 20, transient: 10}
  sensitivity: {record_periods: [10, 20, 60], n_per_period: [1, 8], z0: [0.01, 0.05], dz0: [0.01]}

# Bifurcation diagrams: three values per sweep, two initial conditions, short settling.
bifurcation:
  n_ic: 2
  n_samples: 8
  classifier: {settle_max: 600, lyap_periods: 200, zero_one_c: 8}
  table: {n_ic: 1}
  diagrams:
    fig3_10: &bif_smoke {start: 0.02, stop: 0.1, step: 0.04}
    fig3_16: *bif_smoke
    fig3_22: *bif_smoke
    fig3_25: {start: 0.8, stop: 1.2, step: 0.2}
    fig4_12: *bif_smoke
    fig4_14: *bif_smoke
    fig4_16: *bif_smoke
    fig4_23: *bif_smoke
    fig4_26: *bif_smoke
    fig4_29: *bif_smoke

# Initial-condition searches of the response panels that name a regime.
panel_search:
  n_ic: 4
  classifier: {settle_max: 600, lyap_periods: 200, zero_one_c: 8}
