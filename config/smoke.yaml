# Smoke configuration: the same figures as config/config.yaml on tiny grids, with
# fewer response panels, for CI and golden files
# (`snakemake -j2 all --configfile config/smoke.yaml`, about 3 minutes on 2 cores).
# Snakemake merges this file over config/config.yaml key by key (lists are
# replaced), so only what differs is written here; every figure of config.yaml
# must be listed so that none runs at full size (tests/workflow/test_workflow.py checks it).

numerics:
  steps_per_period: 64

basins:
  # chunks: 1: each S_f sweep and integrity chart is one job (rules basin_sweep_sf /
  # map_sweep), with nothing to gather - fewer job start-ups.  Chunking never changes
  # the data: the goldens made with 2 chunks, then with 1 chunk and a gather job, and
  # then with one job equalled each other in every variable and coordinate at zero
  # tolerance; only their provenance (what they were made from) differed.
  n: 21
  periods: 20
  window: 8
  sf: {n: 11, periods: 20, periods_long: 80, a_step_long: 0.06, a_min: 0.0, a_max: 0.3, a_step: 0.03, chunks: 1}
  map: {n: 7, periods: 20, nu_min: 0.6, nu_max: 1.4, nu_step: 0.4, a_min: 0.0, a_max: 0.3, a_step: 0.06, chunks: 1}
  convergence: {base_n: 11, base_periods: 20, periods: [10, 20], n: [7, 11], steps_per_period: [32, 64],
                cases: [{model: elastic, nu: 0.88, a: 0.12, e: 1.0}]}

figures:
  fig3_02: {n: 201}
  fig3_03: {n: 201}
  # Response figures: every one is drawn, from fewer panels than config.yaml (lists
  # replace, so the panels kept are repeated here): each panel is a simulation job,
  # or a search and a simulation.  Kept: Fig. 3.5(d) (its search is a golden), one
  # figure of each group with two panels (a two-column grid, two-model rows), and
  # the overlays of Figs. 4.32-4.34 whole (the Model 2 run of Fig. 4.34 is a golden).
  fig3_05: &nu088
    periods: 40
    window: [30, 40]
    panels:
      - {a: 0.02,  search: {regime: period_one}}
      - {a: 0.094, search: {regime: multi_periodic, period: 4, impacts_per_cycle: 2}}
  fig3_06: *nu088
  fig3_07: *nu088
  fig3_08: *nu088
  fig3_11: &nu094 {<<: *nu088, panels: [{a: 0.04, search: {regime: period_two}}]}
  fig3_12: *nu094
  fig3_13: *nu094
  fig3_14: *nu094
  fig3_17: &nu12
    <<: *nu088
    panels: [{a: 0.088, search: {regime: period_one_impact, period: 1, impacts_per_cycle: 1}}]
  fig3_18: *nu12
  fig3_19: *nu12
  fig3_20: *nu12
  fig4_02: &resp4 {periods: 40, window: [30, 40]}
  fig4_03: {<<: *resp4, panels: [{a: 0.06, z0: 0.11, dz0: -0.19, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}]}
  fig4_04: {<<: *resp4, panels: [{a: 0.084, z0: 0.15, dz0: 0.31, label: "Elastic impact, e = 1"}]}
  fig4_05: {<<: *resp4, panels: [{a: 0.084, z0: 0.01, dz0: 0.03, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}]}
  fig4_06: {<<: *resp4, panels: [{a: 0.104, z0: 0.01, dz0: 0.01, label: "Elastic impact, e = 1"}]}
  fig4_07: {<<: *resp4, panels: [{a: 0.104, z0: 0.15, dz0: -0.11, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}]}
  fig4_08: {<<: *resp4, panels: [{a: 0.104, z0: 0.15, dz0: 0.09, label: "Elastic impact, e = 1"}]}
  fig4_17: *resp4
  fig4_18: {<<: *resp4, panels: [{a: 0.12, z0: 0.01, dz0: 0.01, model: model2, label: "Model 2"}]}
  fig4_19: {<<: *resp4, panels: [{a: 0.12, z0: 0.01, dz0: 0.03, label: "Model 1"}]}
  fig4_20: {<<: *resp4, panels: [{a: 0.12, z0: 0.19, dz0: 0.13, model: model2, label: "Model 2"}]}
  fig4_09:
    periods: 20
    panels:
      - {a: 0.104, z0: 0.65, dz0: -0.33, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.65, dz0: -0.33, model: model1, e: 0.8, label: "Model 1, e = 0.8"}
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

# Response rows: classified with the smoke regime table's settings.
responses:
  classifier: {settle_max: 600, lyap_periods: 200, zero_one_c: 8}

# Initial-condition searches of the response panels that name a regime.
panel_search:
  n_ic: 4
  classifier: {settle_max: 600, lyap_periods: 200, zero_one_c: 8}

integrity:
  n: 15
  periods: 20
  settle: 20
  window: 16
  profiles: {models: [{model: elastic, e: 1.0}, {model: model1, e: 0.8}, {model: model2, e: 0.8}], nu: [0.88, 0.94, 1.2], a_min: 0.0, a_max: 0.3, a_step: 0.06}
  nu_sweeps: [{model: elastic, e: 1.0, a: 0.08, nu_min: 0.6, nu_max: 1.4, nu_step: 0.4}]
  run_length: {model: elastic, e: 1.0, nu: 0.88, a: [0.13], periods: [20, 40]}
  resolution: {model: elastic, e: 1.0, nu: 0.88, a: [0.13], n: [11, 15]}
  figures:  # dicts merge over config.yaml's: every figure is listed, the basins at smoke amplitudes
    attractor_basins_elastic_nu0.88: {a: [0.12, 0.24]}
    attractor_basins_model2_nu0.88: {a: [0.12, 0.18]}

# 22 points x 2000 realisations x 5 peak periods, the forcing sample 16 x 64 and the
# first passage 40 x 60 x 3 cases: 2.3e5 trajectory x periods.
random_seas:
  n: 2000
  periods: 5
  ice: {rate: 1.0, mean: 0.2}
  sweeps:
    sigma: {nu_p: [0.88, 0.94, 1.2], sigma_f: [0.06, 0.1]}
    ice_rate: {rate: [0.5, 2.0]}
    ice_mean: {mean: [0.1, 0.3]}
    models: {models: [elastic, model1, model2, rk, eqdamp], e: [0.8, 1.0]}
    eqdamp: {models: [eqdamp, model2, rk], e: [0.6]}
  forcing: {records: 16, periods: 64}
  first_passage: {n: 200, max_periods: 400}   # 7 s; cannot resolve 10 % (default: n = 4000)
  figures:
    random_seas_convergence: {point: 0.1, n: [100, 1000, 2000]}
