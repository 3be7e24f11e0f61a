# Default configuration of the roll workflow: every figure, at a resolution that
# fits the runtime budget (`snakemake -j2 all` from the repository root).
# Validated against workflow/schemas/config.schema.yaml (every key, its type, range
# and default is described there). config/smoke.yaml and config/paper.yaml are
# merged over this file by `--configfile` and only change run lengths and grids.
#
# Figures are data: each entry of `figures` is one thesis figure, keyed by its id
# (fig3_05 = thesis Fig. 3.5), with a caption in workflow/report/<id>.rst. To add a
# figure, add an entry and its caption file; no rule has to be written.

# Roll equation (thesis eq. 3.3) and barrier, shared by every figure (thesis Sec. 3.3).
physics:
  zeta: 0.01
  gamma: 0.005
  c3: -1.1
  c5: 0.1
  qi: -0.4
  q_capsize: 1.0
  eqdamp_reading: pi
  model1_jump: delta_limit
  v_stick: 1.0e-7

numerics:
  steps_per_period: 128
  max_events_per_step: 256

# Basin-type studies (thesis Secs. 3.3-3.4, 4.2-4.3): resolution of the basin panels,
# the S_f(a) sweeps, the integrity charts behind Fig. 4.31 and the convergence study.
# The thesis states none of n, N or its step; see results/figures/extra_basin_convergence.png.
basins:
  n: 101            # grid points per axis of the basin panels
  periods: 100      # safe = not capsized after this many forcing periods
  window: 64        # trailing stroboscopic samples for the attractor labels
  max_attractors: 16
  threads: 1        # numba threads per job; jobs run side by side (-j2: two at once)
  sf:               # S_f(a) curves, Figs. 3.23, 4.24, 4.27, 4.30
    n: 51
    periods: 100
    periods_long: 400  # each S_f curve also after 400 periods (dashed): the run-length check
    a_step_long: 0.012 # ... on every third amplitude (the default run stays inside 15 minutes; paper.yaml: all)
    a_min: 0.0
    a_max: 0.3
    a_step: 0.004
    chunks: 1          # one job per sweep on a laptop (each chunk is a job with ~4 s of start-up); the paper config fans out
  map:              # integrity charts S_f(nu, a), Fig. 4.31 (coarse by default)
    n: 21
    periods: 100
    nu_min: 0.6
    nu_max: 1.4
    nu_step: 0.04
    a_min: 0.0
    a_max: 0.3
    a_step: 0.008
    chunks: 1
  convergence:
    cases:
      - {model: elastic, nu: 0.88, a: 0.12, e: 1.0}
      - {model: model2, nu: 0.88, a: 0.16, e: 0.8}
    base_n: 51
    base_periods: 100
    periods: [20, 50, 100, 200, 400]
    n: [51, 101, 201]
    steps_per_period: [64, 128, 256]

figures:
  # --- Sec. 3.3, unperturbed dynamics --------------------------------------
  fig3_02:
    kind: potential
    thesis: "3.2"
    z_range: [-1.4, 1.4]      # q from the barrier (z = 0) to q_capsize (|z| = 1.4)
    n: 801
  fig3_03:
    kind: orbits
    thesis: "3.3"
    z_range: [-1.4, 1.4]
    n: 801
    orbits:
      - {H: 0.11, label: impact orbit}
      - {H: grazing, label: grazing impact}     # H_g = Pi(0) = 0.0730283, dashed
      - {H: 0.03, label: periodic oscillation}

  # --- Sec. 3.4.1, elastic response records: Figs. 3.5-3.8, 3.11-3.14, 3.17-3.20 ---
  # The thesis gives no initial conditions for these records, only the regime of
  # each panel: `search` names it and the panel_search block below finds the first
  # grazing-orbit sample point showing it (roll.mapping.search); the figure and its
  # caption say where none does.  Each group of four figures shares its runs.
  fig3_05: &nu088
    kind: time_history
    thesis: "3.5"
    model: elastic
    nu: 0.88
    e: 1.0
    periods: 400              # recorded after the classifier's settling time (responses)
    window: [370, 400]        # section shown, in forcing periods of that record
    ncols: 2
    panels:
      - {a: 0.02,  search: {regime: period_one}}
      - {a: 0.046, search: {regime: modulated}}
      - {a: 0.084, search: {regime: chaotic}}
      - {a: 0.094, search: {regime: multi_periodic, period: 4, impacts_per_cycle: 2}}
      - {a: 0.106, search: {regime: multi_periodic, period: 3, impacts_per_cycle: 1}}
      - {a: 0.11,  search: {regime: multi_periodic, period: 7}}
  fig3_06: {<<: *nu088, kind: fft, thesis: "3.6"}
  fig3_07: {<<: *nu088, kind: phase, thesis: "3.7"}
  fig3_08: {<<: *nu088, kind: poincare, thesis: "3.8"}
  fig3_11: &nu094
    <<: *nu088
    thesis: "3.11"
    nu: 0.94
    panels:
      - {a: 0.008, search: {regime: period_one}}
      - {a: 0.04,  search: {regime: period_two}}
      - {a: 0.06,  search: {regime: period_one_impact, period: 1, impacts_per_cycle: 1}}
      - {a: 0.07,  search: {regime: modulated}}
      - {a: 0.096, search: {regime: multi_periodic}}
      - {a: 0.12,  search: {regime: multi_periodic, period: 3}}
  fig3_12: {<<: *nu094, kind: fft, thesis: "3.12"}          # (anchors: one level of
  fig3_13: {<<: *nu094, kind: phase, thesis: "3.13"}        # merge only - PyYAML drops
  fig3_14: {<<: *nu094, kind: poincare, thesis: "3.14"}     # overrides of nested merges)
  fig3_17: &nu12
    <<: *nu088
    thesis: "3.17"
    nu: 1.2
    panels:
      - {a: 0.036, search: {regime: period_one}}
      - {a: 0.088, search: {regime: period_one_impact, period: 1, impacts_per_cycle: 1}}
  fig3_18: {<<: *nu12, kind: fft, thesis: "3.18"}
  fig3_19: {<<: *nu12, kind: phase, thesis: "3.19"}
  fig3_20: {<<: *nu12, kind: poincare, thesis: "3.20"}

  # --- Sec. 4.2.2, elastic vs Model 1 (e = 0.8), nu = 0.88, the thesis's initial
  # conditions: each figure a row of time history, FFT, phase portrait, Poincare map
  # per model (Figs. 4.2-4.8), and Fig. 4.9 with both initial velocities printed.
  fig4_02: &el_m1
    kind: combined
    thesis: "4.2"
    model: elastic
    nu: 0.88
    e: 1.0
    periods: 400
    window: [370, 400]
    panels:
      - {a: 0.06, z0: 0.01, dz0: 0.01, label: "Elastic impact, e = 1"}
      - {a: 0.06, z0: 0.01, dz0: 0.01, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_03:
    <<: *el_m1
    thesis: "4.3"
    panels:
      - {a: 0.06, z0: 0.11, dz0: -0.19, label: "Elastic impact, e = 1"}
      - {a: 0.06, z0: 0.11, dz0: -0.19, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_04:
    <<: *el_m1
    thesis: "4.4"
    panels:
      - {a: 0.084, z0: 0.15, dz0: 0.31, label: "Elastic impact, e = 1"}
      - {a: 0.084, z0: 0.15, dz0: 0.31, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_05:
    <<: *el_m1
    thesis: "4.5"
    panels:
      - {a: 0.084, z0: 0.01, dz0: 0.03, label: "Elastic impact, e = 1"}
      - {a: 0.084, z0: 0.01, dz0: 0.03, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_06:
    <<: *el_m1
    thesis: "4.6"
    panels:
      - {a: 0.104, z0: 0.01, dz0: 0.01, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.01, dz0: 0.01, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_07:
    <<: *el_m1
    thesis: "4.7"
    panels:
      - {a: 0.104, z0: 0.15, dz0: -0.11, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.15, dz0: -0.11, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_08:
    <<: *el_m1
    thesis: "4.8"
    panels:
      - {a: 0.104, z0: 0.15, dz0: 0.09, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.15, dz0: 0.09, model: model1, e: 0.8, label: "Inelastic impact (Model 1), e = 0.8"}
  fig4_09:
    kind: time_history
    thesis: "4.9"
    model: elastic
    nu: 0.88
    e: 1.0
    periods: 60
    transient: 0
    ncols: 2
    panels:                   # caption: z0' = -0.23, text: -0.33 - both drawn (errata)
      - {a: 0.104, z0: 0.65, dz0: -0.23, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.65, dz0: -0.23, model: model1, e: 0.8, label: "Model 1, e = 0.8"}
      - {a: 0.104, z0: 0.65, dz0: -0.33, label: "Elastic impact, e = 1"}
      - {a: 0.104, z0: 0.65, dz0: -0.33, model: model1, e: 0.8, label: "Model 1, e = 0.8"}

  # --- Sec. 4.3.2, Model 1 vs Model 2, e = 0.8, nu = 0.88: Figs. 4.17-4.20 --------
  fig4_17:
    <<: *el_m1
    thesis: "4.17"
    model: model1
    e: 0.8
    panels:
      - {a: 0.084, z0: 0.01, dz0: 0.01, label: "Model 1"}
      - {a: 0.084, z0: 0.01, dz0: 0.01, model: model2, label: "Model 2"}
  fig4_18:
    <<: *el_m1
    thesis: "4.18"
    model: model1
    e: 0.8
    panels:
      - {a: 0.12, z0: 0.01, dz0: 0.01, label: "Model 1"}
      - {a: 0.12, z0: 0.01, dz0: 0.01, model: model2, label: "Model 2"}
  fig4_19:
    <<: *el_m1
    thesis: "4.19"
    model: model1
    e: 0.8
    panels:
      - {a: 0.12, z0: 0.01, dz0: 0.03, label: "Model 1"}
      - {a: 0.12, z0: 0.01, dz0: 0.03, model: model2, label: "Model 2"}
  fig4_20:
    <<: *el_m1
    thesis: "4.20"
    model: model1
    e: 0.8
    panels:
      - {a: 0.12, z0: 0.19, dz0: 0.13, label: "Model 1"}
      - {a: 0.12, z0: 0.19, dz0: 0.13, model: model2, label: "Model 2"}

  # --- Sec. 4.4.2, Model 2, Model 1 and the direct R.K. solution overlaid, nu = 0.88,
  # a = 0.12, (z0, z0') = (0.2, 0): Figs. 4.32-4.34 (e = 1, 0.9, 0.8) -------------
  fig4_32: &overlay
    kind: overlay
    thesis: "4.32"
    model: model2
    nu: 0.88
    e: 1.0
    periods: 30
    transient: 0
    series: [{model: model2, label: Model 2}, {model: model1, label: Model 1}, {model: rk, label: R.K.}]
    panels: [{a: 0.12, z0: 0.2, dz0: 0.0}]
  fig4_33: {<<: *overlay, thesis: "4.33", e: 0.9}
  fig4_34: {<<: *overlay, thesis: "4.34", e: 0.8}

  # --- Sec. 3.3 / 3.4: grid, basins and S_f of the elastic model -----------
  fig3_04: {kind: grid, thesis: "3.4", n: 51}
  fig3_09:
    kind: basins
    thesis: "3.9"
    model: elastic
    nu: 0.88
    e: 1.0
    panels: [{a: 0.04}, {a: 0.096}, {a: 0.10}, {a: 0.112}, {a: 0.116}, {a: 0.12}]
  fig3_15:
    kind: basins
    thesis: "3.15"
    model: elastic
    nu: 0.94
    e: 1.0
    panels: [{a: 0.04}, {a: 0.072}, {a: 0.08}, {a: 0.088}, {a: 0.096}, {a: 0.104}]
  fig3_21:
    kind: basins
    thesis: "3.21"
    model: elastic
    nu: 1.2
    e: 1.0
    panels: [{a: 0.04}, {a: 0.056}, {a: 0.064}, {a: 0.08}, {a: 0.104}, {a: 0.12}]
  fig3_23:
    kind: stability_fraction
    thesis: "3.23"
    model: elastic
    e: 1.0
    panels:
      - curves: [{nu: 0.88, label: "nu = 0.88"}, {nu: 0.94, label: "nu = 0.94"}, {nu: 1.2, label: "nu = 1.2"}]
  fig3_24:
    kind: basins
    thesis: "3.24"
    model: elastic
    a: 0.08
    e: 1.0
    ncols: 2  # 2 x 4 panels, as the thesis lays them out: readable at page width
    panels: [{nu: 0.6}, {nu: 0.92}, {nu: 0.96}, {nu: 1.0}, {nu: 1.12}, {nu: 1.2}, {nu: 1.28}, {nu: 1.4}]

  # --- Secs. 4.2-4.3: basins and S_f of Model 1 and Model 2 (e = 0.8) -------
  fig4_10:
    kind: basins
    thesis: "4.10"
    nu: 0.88
    a: 0.104
    panels: [{model: elastic, e: 1.0}, {model: model1, e: 0.8}]
  fig4_11:
    kind: basins
    thesis: "4.11"
    model: model1
    nu: 0.88
    e: 0.8
    panels: [{a: 0.08}, {a: 0.104}, {a: 0.12}, {a: 0.14}, {a: 0.16}, {a: 0.18}]
  fig4_13:
    kind: basins
    thesis: "4.13"
    model: model1
    nu: 0.94
    e: 0.8
    panels: [{a: 0.04}, {a: 0.072}, {a: 0.08}, {a: 0.088}, {a: 0.096}, {a: 0.104}]
  fig4_15:
    kind: basins
    thesis: "4.15"
    model: model1
    nu: 1.2
    e: 0.8
    panels: [{a: 0.04}, {a: 0.064}, {a: 0.096}, {a: 0.104}, {a: 0.12}, {a: 0.136}]
  fig4_21:
    kind: basins
    thesis: "4.21"
    nu: 0.88
    a: 0.12
    e: 0.8
    panels: [{model: model1}, {model: model2}]
  fig4_22:
    kind: basins
    thesis: "4.22"
    model: model2
    nu: 0.88
    e: 0.8
    panels: [{a: 0.08}, {a: 0.128}, {a: 0.14}, {a: 0.16}, {a: 0.18}, {a: 0.22}]
  fig4_25:
    kind: basins
    thesis: "4.25"
    model: model2
    nu: 0.94
    e: 0.8
    panels: [{a: 0.088}, {a: 0.096}, {a: 0.104}, {a: 0.12}, {a: 0.128}, {a: 0.136}]
  fig4_28:
    kind: basins
    thesis: "4.28"
    model: model2
    nu: 1.2
    e: 0.8
    panels: [{a: 0.04}, {a: 0.096}, {a: 0.104}, {a: 0.12}, {a: 0.136}, {a: 0.144}]
  fig4_24: &sf_models
    kind: stability_fraction
    thesis: "4.24"
    nu: 0.88
    curves:
      - {model: elastic, e: 1.0, label: "elastic, e = 1"}
      - {model: model1, e: 0.8, label: "Model 1, e = 0.8"}
      - {model: model2, e: 0.8, label: "Model 2, e = 0.8"}
      - {model: rk, e: 0.8, label: "direct RK, e = 0.8"}
      - {model: eqdamp, e: 0.8, label: "equivalent damping, e = 0.8"}
    panels: [{}]
  fig4_27: {<<: *sf_models, thesis: "4.27", nu: 0.94}
  fig4_30: {<<: *sf_models, thesis: "4.30", nu: 1.2}
  fig4_31:
    kind: stability_boundary
    thesis: "4.31"
    models:
      - {model: elastic, e: 1.0, label: "elastic, e = 1"}
      - {model: model1, e: 0.8, label: "Model 1, e = 0.8"}
      - {model: model2, e: 0.8, label: "Model 2, e = 0.8"}

# --- Chapter 5: the model-scale experiment (workflow/rules/experiment.smk) ------------
# The measured records are not available: the wave amplitude is calibrated so that the
# free response at N_m = 2.4 rad/s spans the reported -54 to 58 deg, and every figure
# shows the predictions of eqs. 5.12-5.17 (captions say so). Model defaults are the
# thesis's identified values (Sec. 5.5.1).
experiment:
  model:
    omega_n: 4.2
    zeta: 0.14
    a: 0.05
    n_eff: 0.84
    c3: -10.421
    c5: 0.87
    e: 0.73
    c1: -0.209
    c2: -0.0296
    phi_capsize_deg: 82.0
    v_stick: 1.0e-6
    formulation: model2
  # Readings of the thesis's numbers predicted beside `model` (each its own calibration,
  # results/experiment/readings/<name>/; predictions table and Fig. 5.26): Sec. 5.2.2's
  # stopwatch omega_n = 4.83 rad/s with the printed C3, C5 (errata 24, 32).
  readings:
    stopwatch_wn: {label: "Sec. 5.2.2 stopwatch", model: {omega_n: 4.83}}
  excitation:
    alpha0: 1.0
    g: 9.81
    ramp_periods: 10
    components: [{factor: 1.0, ratio: 1.0, phase: 0.0}]
  calibration: {motor_speed: 2.4, span_deg: [-54.0, 58.0], eta_max: 2.0, n_scan: 24, periods: 80, transient: 40}
  simulation: {periods: 120, transient: 60, steps_per_period: 128, phi0_deg: 0.0, max_events: 256}
  motor_speeds: [2.2, 2.4, 2.8]
  barriers_deg: [-40.0, -30.0, -20.0, -10.0]
  sensitivity: {motor_speed: 2.4, scales: [0.3, 0.5, 0.7, 0.9]}
  free_decay: {phi0_deg: 10.0, duration_s: 8.0, dt_s: 0.005}
  morlet: {dt_s: 0.02, scales: [1, 128]}
  figures:
    fig5_13: {kind: time_history, thesis: "5.13", motor_speed: 2.4, show_s: 20}
    fig5_14: {kind: fft, thesis: "5.14", motor_speed: 2.4}
    fig5_15: {kind: phase, thesis: "5.15", motor_speed: 2.4}
    fig5_17: {kind: time_history, thesis: "5.17", motor_speed: 2.8, show_s: 20}
    fig5_18: {kind: fft, thesis: "5.18", motor_speed: 2.8}
    fig5_19: {kind: phase, thesis: "5.19", motor_speed: 2.8}
    fig5_20: {kind: morlet, thesis: "5.20", motor_speed: 2.8, show_s: 40}
    fig5_22: {kind: time_history, thesis: "5.22", motor_speed: 2.2, show_s: 20}
    fig5_23: {kind: fft, thesis: "5.23", motor_speed: 2.2, barriers: [-40.0, -30.0, -20.0]}
    fig5_24: {kind: phase, thesis: "5.24", motor_speed: 2.2, barriers: [-40.0, -30.0, -20.0]}
    fig5_25: {kind: sticking, thesis: "5.25", motor_speed: 2.2, law: constant, barrier_deg: -10.0, pad_s: 1.5}
    fig5_26: {kind: reduction, thesis: "5.26", motor_speeds: [2.4, 2.8], laws: [constant, velocity], readings: [identified, stopwatch_wn]}
    fig5_27: {kind: friction, thesis: "5.27"}
    fig5_28: {kind: free_decay, thesis: "5.28"}
    fig5_29: {kind: restitution, thesis: "5.29", motor_speeds: [2.4, 2.2]}

# --- Sec. 4.5, equivalent viscous damping: Figs. 4.36-4.54 and the quoted errors ---
# (roll.eqdamp.study, workflow/rules/eqdamp.smk). Every run starts from the
# thesis's (z0, z0') = (0.01, 0.01); q_i, nu, a, e are set here, the other
# coefficients come from `physics`. Both readings of the equivalent damping are
# always computed: (1-e^2) nu / pi and eq. 4.31's (1-e^2) nu / (2 pi).
eqdamp:
  z0: 0.01
  dz0: 0.01
  n_per_period: 32          # error samples per forcing period (divides steps_per_period)
  periods: 600              # record of each comparison run
  transient: 300            # steady state = after this many periods
  window_periods: 40        # length of the start / end windows drawn
  zeta_check:
    e: [0.5, 0.7, 0.9, 0.99, 0.998]
    eps: [-0.9, -0.75, -0.5, -0.3, -0.1, 0.0, 0.1, 0.3, 0.5]
  runs:
    qi02_e0900: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.9}
    qi02_e0800: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.8}
    qi02_e0700: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.7}
    qi02_e0600: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.6}
    qi02_e0500: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.5}
    qi02_e0998: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.998}
    qi02_e0995: {qi: -0.2, nu: 1.2, a: 0.08, e: 0.995}
    qi03_e0900: {qi: -0.3, nu: 0.8, a: 0.08, e: 0.9}
  surfaces:
    qi: [-0.1, -0.2, -0.3, -0.4]
    a: [0.08, 0.08, 0.08, 0.06]   # 0.06 at q_i = -0.4: captions of Figs. 4.50, 4.54
    nu_min: 0.6
    nu_max: 1.4
    nu_step: 0.05
    e_ranges: {wide: [0.9, 1.0], narrow: [0.99, 1.0]}
    n_e: 11
    periods: 400
    transient: 200
  sensitivity:
    quoted:
      e0998: {run: qi02_e0998, window: whole, thesis_percent: 0.54}
      e0995: {run: qi02_e0995, window: steady, thesis_percent: 75.3}
      qi03_e0900: {run: qi03_e0900, window: steady, thesis_percent: 50.4}
    record_periods: [10, 20, 50, 100, 200, 600, 1000]
    n_per_period: [1, 4, 16, 32, 128]
    z0: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
    dz0: [-0.05, -0.01, 0.0, 0.01, 0.02, 0.05]
  figures:
    # Fig. 4.35: the undamped motion of eq. 4.19 against the barrier (closed form, no run)
    fig4_35: {kind: impact_arc, thesis: "4.35", eps: -0.4, e: 1.0, arcs: 3}
    fig4_36: {kind: overlay, thesis: "4.36", run: qi02_e0900, window_periods: 15}
    fig4_37: {kind: overlay, thesis: "4.37", run: qi02_e0800, window_periods: 15}
    fig4_38: {kind: overlay, thesis: "4.38", run: qi02_e0700, window_periods: 15}
    fig4_39: {kind: overlay, thesis: "4.39", run: qi02_e0600, window_periods: 15}
    fig4_40: {kind: overlay, thesis: "4.40", run: qi02_e0500, window_periods: 15}
    fig4_41: {kind: history, thesis: "4.41", run: qi02_e0998}
    fig4_42: {kind: energy, thesis: "4.42", run: qi02_e0998}
    fig4_43: {kind: history, thesis: "4.43", run: qi02_e0995}
    fig4_44: {kind: energy, thesis: "4.44", run: qi02_e0995}
    fig4_45: {kind: history, thesis: "4.45", run: qi03_e0900}
    fig4_46: {kind: energy, thesis: "4.46", run: qi03_e0900}
    fig4_47: {kind: surface, thesis: "4.47", qi: -0.1}
    fig4_48: {kind: surface, thesis: "4.48", qi: -0.2}
    fig4_49: {kind: surface, thesis: "4.49", qi: -0.3}
    fig4_50: {kind: surface, thesis: "4.50", qi: -0.4}
    fig4_51: {kind: contour, thesis: "4.51", qi: -0.1}
    fig4_52: {kind: contour, thesis: "4.52", qi: -0.2}
    fig4_53: {kind: contour, thesis: "4.53", qi: -0.3}
    fig4_54: {kind: contour, thesis: "4.54", qi: -0.4}

# --- Bifurcation diagrams with regime classification (thesis Figs. 3.10, 3.16, 3.22,
# 3.25, 4.12, 4.14, 4.16, 4.23, 4.26, 4.29) and results/tables/regimes.csv (every
# regime thesis sections 3.4.1, 4.2.2, 4.3.2 name in words, checked). Default: steps
# of 0.004 in a (the thesis's threshold resolution; 0.025 in nu), 32 initial
# conditions, settling up to 2000 periods; config/paper.yaml has a-step 0.002 (nu-step
# 0.01) and settling up to 3000 periods. Keys and defaults:
# workflow/schemas/config.schema.yaml (bifurcation).
bifurcation:
  n_ic: 32                  # initial conditions per value (seeded Halton sample of the grazing orbit)
  seed: 0
  n_samples: 32             # stroboscopic samples kept per trajectory
  threads: 1                # numba threads per sweep job (jobs run side by side)
  classifier: {settle_max: 2000, lyap_periods: 400, zero_one_c: 32}
  table: {n_ic: 4, seed: 0}
  diagrams:                 # a ranges end where the thesis says every initial condition capsizes
    fig3_10: {thesis: "3.10", model: elastic, nu: 0.88, sweep: a, start: 0.0, stop: 0.14, step: 0.004}
    fig3_16: {thesis: "3.16", model: elastic, nu: 0.94, sweep: a, start: 0.0, stop: 0.2, step: 0.004}
    fig3_22: {thesis: "3.22", model: elastic, nu: 1.2, sweep: a, start: 0.0, stop: 0.17, step: 0.004}
    fig3_25: {thesis: "3.25", model: elastic, a: 0.08, sweep: nu, start: 0.6, stop: 1.4, step: 0.025}
    fig4_12: {thesis: "4.12", model: model1, e: 0.8, nu: 0.88, sweep: a, start: 0.0, stop: 0.2, step: 0.004}
    fig4_14: {thesis: "4.14", model: model1, e: 0.8, nu: 0.94, sweep: a, start: 0.0, stop: 0.22, step: 0.004}
    fig4_16: {thesis: "4.16", model: model1, e: 0.8, nu: 1.2, sweep: a, start: 0.0, stop: 0.18, step: 0.004}
    fig4_23: {thesis: "4.23", model: model2, e: 0.8, nu: 0.88, sweep: a, start: 0.0, stop: 0.25, step: 0.004}
    fig4_26: {thesis: "4.26", model: model2, e: 0.8, nu: 0.94, sweep: a, start: 0.0, stop: 0.29, step: 0.004}
    fig4_29: {thesis: "4.29", model: model2, e: 0.8, nu: 1.2, sweep: a, start: 0.0, stop: 0.22, step: 0.004}

# --- Response rows (figures of kinds time_history, fft, phase, poincare, combined) ---
# Each row's initial condition is classified (roll.analysis.classify) and its record of
# `periods` forcing periods starts at the classifier's settling time
# (roll.mapping.records); the row title names the regime and the periods discarded.
# The settings are the regime table's (bifurcation.classifier), so that a row shows
# what results/tables/regimes.csv classifies at that initial condition.
responses:
  classifier: {settle_max: 2000, lyap_periods: 400, zero_one_c: 32}

# --- Initial conditions of the response panels that name a regime (Sec. 3.4.1) ---
# (roll.mapping.search, rules panel_search / simulate_searched): the first of n_ic
# seeded grazing-orbit sample points whose classified regime is the panel's target.
panel_search:
  n_ic: 48
  seed: 0
  threads: 1
  classifier: {settle_max: 2000, lyap_periods: 400, zero_one_c: 32}

# --- Beyond the thesis: attractors, dynamical integrity, continuation (issue 18) ---------
# workflow/rules/integrity.smk.  Every grid point labelled by the attractor it reaches,
# the attractors continued over a (and over nu at a = 0.08, the case of Fig. 3.24), and
# the integrity measures GIM, IIM, LIM, IF, the Dover cliff, the uncertainty exponent and
# the basin entropy against a; run-length and resolution studies.  Paper size (201 x 201,
# a-step 0.002) in config/paper.yaml.
integrity:
  threads: 1
  n: 51
  periods: 100          # the thesis horizon: S_f at N = 100, as in the basin figures
  settle: 100           # attractors read after 200 periods
  window: 64
  radii: [0.02, 0.05]
  match_distance: 0.1
  check_doubling: true
  profiles:
    models: [{model: elastic, e: 1.0}, {model: model1, e: 0.8}, {model: model2, e: 0.8}]
    nu: [0.88, 0.94, 1.2]
    a_min: 0.0
    a_max: 0.3
    a_step: 0.01
  nu_sweeps:
    - {model: elastic, e: 1.0, a: 0.08, nu_min: 0.6, nu_max: 1.4, nu_step: 0.02}
  run_length: {model: elastic, e: 1.0, nu: 0.88, a: [0.12, 0.13, 0.14, 0.26, 0.28], periods: [100, 1000, 3000]}
  resolution: {model: elastic, e: 1.0, nu: 0.88, a: [0.06, 0.13], n: [51, 101, 201]}
  figures:
    integrity_profile_nu0.88: {kind: profile, nu: 0.88, thesis: "I.1"}
    integrity_profile_nu0.94: {kind: profile, nu: 0.94, thesis: "I.2"}
    integrity_profile_nu1.2: {kind: profile, nu: 1.2, thesis: "I.3"}
    attractor_shares_nu0.88: {kind: shares, nu: 0.88, thesis: "I.4"}
    attractor_shares_nu0.94: {kind: shares, nu: 0.94, thesis: "I.5"}
    attractor_shares_nu1.2: {kind: shares, nu: 1.2, thesis: "I.6"}
    attractor_continuation_nu0.88: {kind: continuation, nu: 0.88, thesis: "I.7"}
    attractor_continuation_a0.08: {kind: continuation, case: elastic_a0.08_e1_nu, thesis: "I.8"}
    attractor_basins_elastic_nu0.88: {kind: basins, case: elastic_nu0.88_e1, a: [0.04, 0.096, 0.1, 0.112, 0.116, 0.12, 0.132, 0.14, 0.28], thesis: "I.9"}
    attractor_basins_model2_nu0.88: {kind: basins, case: model2_nu0.88_e0.8, a: [0.08, 0.128, 0.14, 0.16, 0.18, 0.22], thesis: "I.10"}
    attractor_basins_elastic_nu0.94: {kind: basins, case: elastic_nu0.94_e1, a: [0.04, 0.072, 0.08, 0.088, 0.096, 0.104], thesis: "I.13"}
    attractor_basins_elastic_nu1.2: {kind: basins, case: elastic_nu1.2_e1, a: [0.04, 0.056, 0.064, 0.08, 0.104, 0.12], thesis: "I.14"}
    attractor_basins_model1_nu0.88: {kind: basins, case: model1_nu0.88_e0.8, a: [0.08, 0.104, 0.12, 0.14, 0.16, 0.18], thesis: "I.15"}
    attractor_basins_model1_nu0.94: {kind: basins, case: model1_nu0.94_e0.8, a: [0.04, 0.072, 0.08, 0.088, 0.096, 0.104], thesis: "I.16"}
    attractor_basins_model1_nu1.2: {kind: basins, case: model1_nu1.2_e0.8, a: [0.04, 0.064, 0.096, 0.104, 0.12, 0.136], thesis: "I.17"}
    attractor_basins_model2_nu0.94: {kind: basins, case: model2_nu0.94_e0.8, a: [0.088, 0.096, 0.104, 0.12, 0.128, 0.136], thesis: "I.18"}
    attractor_basins_model2_nu1.2: {kind: basins, case: model2_nu1.2_e0.8, a: [0.04, 0.096, 0.104, 0.12, 0.136, 0.144], thesis: "I.19"}
    integrity_run_length: {kind: run_length, thesis: "I.11"}
    integrity_resolution: {kind: resolution, thesis: "I.12"}

# Beyond the thesis (issue 20, the thesis's For Future Research): Monte Carlo capsize
# probability in an irregular beam sea and under Poisson ice impulses, every impact
# model, with 95 % intervals (workflow/rules/random_seas.smk, docs/random_seas_stage.md).
# Sized by trajectory x periods (an upper bound: no trajectory stopping early), not by
# today's kernel speed: 30 sweep points x 1e4 realisations x 50 peak periods = 1.5e7,
# the forcing sample 64 x 200 = 1.3e4, the first passage 4000 x 600 x 3 cases = 7.2e6
# (at 64 steps per period, half the sweeps' cost per period): 2.22e7 in all. Measured in the
# whole default run: the stage's jobs took about 120 CPU-s and the forced kernels' compile 65 s
# (README, "Measured run times": the default run no longer fits its 15 minutes).
# Smallest resolved probability of every sweep: 3.8e-4 (Wilson upper end at 0 of 1e4).
# Paper size (1e5 per point, 200 periods, the full sweeps) in config/paper.yaml.
random_seas:
  threads: 1
  chunks: 1               # > 1: each sweep in that many trajectory chunks (SLURM), then gathered
  seed: 20122012
  n: 10000
  periods: 50
  start: rest
  n_components: 256
  spectrum: {name: jonswap, nu_p: 0.94, gamma: 3.3, sigma_f: 0.04}   # at 0.05 every model capsized at e = 1 (P = 0.986)
  model: {model: model2, e: 0.8}
  ice: {rate: 0.5, mean: 0.1, distribution: exponential, sign: both}
  sweeps:
    sigma: {nu_p: [0.88, 0.94, 1.2], sigma_f: [0.03, 0.045, 0.06]}   # 9 points
    ice_rate: {rate: [0.25, 0.5, 1.0]}                              # 3 (calm sea)
    ice_mean: {mean: [0.05, 0.1, 0.2]}                              # 3 (calm sea)
    models: {models: [elastic, model1, model2, rk, eqdamp], e: [0.8, 1.0]}  # 4 + 5 (elastic at e = 1)
    eqdamp: {models: [eqdamp, model2, rk], e: [0.6, 0.9]}           # 6 (+ the models' e = 0.8, 1)
  forcing: {records: 64, periods: 200, segment_periods: 32}
  first_passage:           # docs/first_passage.md: a band that covers the free orbit's frequency up to 0.999 H_c
    spectrum: {name: pierson_moskowitz, nu_p: 0.6, gamma: 1.0, sigma_f: 0.02}
    zeta: 0.002
    qi: -0.6
    restitution: [1.0, 0.95]
    n: 4000                # interval half-width ~2 % (n = 1000: ~4.5 %, and single runs strayed to +13 %); 10000 in paper.yaml
    max_periods: 600       # censored fraction 0 at n = 4000 (mean passage ~50-100 T_p)
    steps_per_period: 64
    n_components: 512
    seed: 20122012
  figures:
    random_seas_forcing: {kind: forcing, thesis: "R.1"}
    random_seas_sigma: {kind: probability, thesis: "R.2"}
    random_seas_survival: {kind: survival, sweep: sigma_nu0.94, thesis: "R.3"}
    random_seas_models: {kind: models, thesis: "R.4"}
    random_seas_eqdamp: {kind: eqdamp, thesis: "R.5"}
    random_seas_ice: {kind: ice, thesis: "R.6"}
    random_seas_convergence: {kind: convergence, sweep: sigma_nu0.94, point: 0.045, n: [100, 1000, 10000], thesis: "R.7"}
    random_seas_first_passage: {kind: first_passage, thesis: "R.8"}
