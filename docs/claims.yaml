# Claims registry: every checkable number or statement of thesis chapters 3-5 about
# computed or identified quantities (issue: replication report).  Evaluated by
# roll.replication.claims (rule claims) into results/report/claims.csv and claims.md.
# Fields: id, section, figure, words (the thesis's statement), thesis_value,
# compute (function of roll.replication.claims.COMPUTE and its inputs), tolerance and its
# reason, evidence (what explains a difference), errata (docs/errata.md entry).
# Nothing here is tuned to make a claim pass.
claims:
- id: grazing_energy
  section: '3.3'
  figure: '3.2'
  words: at z = 0 the potential has a maximum of Pi(z=0) = 0.0730283
  thesis_value: 0.0730283
  compute:
    function: grazing_energy
    qi: -0.4
    c3: -1.1
    c5: 0.1
  tolerance: 5.0e-08
  tolerance_reason: seven significant digits printed
- id: vanishing_stability_angle
  section: '3.2'
  figure: '3.2'
  words: q = phi / phi_c with phi_c the capsizing angle (C3 = -1.1, C5 = 0.1)
  thesis_value: 1.0
  compute:
    function: vanishing_stability_angle
    c3: -1.1
    c5: 0.1
  tolerance: 1.0e-12
  tolerance_reason: 'exact: 1 + C3 + C5 = 0'
  errata: '7'
- id: onset_elastic_nu0.88
  section: 3.4.1.1/4.3.2
  figure: '4.24'
  words: 'elastic impact (e = 1), nu = 0.88: S_f < 1 (rollover exists) for a >= 0.084'
  thesis_value: 0.084
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu0.88_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_elastic_nu0.88
  section: 3.4.1.1/4.3.2
  figure: '4.24'
  words: 'elastic impact (e = 1), nu = 0.88: S_f = 0 (every initial condition capsizes) for a >= 0.132'
  thesis_value: 0.132
  compute:
    function: full_erosion
    dataset: results/sf/elastic_nu0.88_e1.nc
    integrity: results/integrity/elastic_nu0.88_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_elastic_nu0.94
  section: 3.4.1.2/4.3.2
  figure: '4.27'
  words: 'elastic impact (e = 1), nu = 0.94: S_f < 1 (rollover exists) for a >= 0.064'
  thesis_value: 0.064
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu0.94_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_elastic_nu0.94
  section: 3.4.1.2/4.3.2
  figure: '4.27'
  words: 'elastic impact (e = 1), nu = 0.94: S_f = 0 (every initial condition capsizes) for a >= 0.192'
  thesis_value: 0.192
  compute:
    function: full_erosion
    dataset: results/sf/elastic_nu0.94_e1.nc
    integrity: results/integrity/elastic_nu0.94_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_elastic_nu1.2
  section: 3.4.1.3/4.3.2
  figure: '4.30'
  words: 'elastic impact (e = 1), nu = 1.2: S_f < 1 (rollover exists) for a >= 0.044'
  thesis_value: 0.044
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu1.2_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_elastic_nu1.2
  section: 3.4.1.3/4.3.2
  figure: '4.30'
  words: 'elastic impact (e = 1), nu = 1.2: S_f = 0 (every initial condition capsizes) for a >= 0.16'
  thesis_value: 0.16
  compute:
    function: full_erosion
    dataset: results/sf/elastic_nu1.2_e1.nc
    integrity: results/integrity/elastic_nu1.2_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_model1_nu0.88
  section: 4.2.2/4.3.2
  figure: '4.24'
  words: 'Model 1 (e = 0.8), nu = 0.88: S_f < 1 (rollover exists) for a >= 0.092'
  thesis_value: 0.092
  compute:
    function: erosion_onset
    dataset: results/sf/model1_nu0.88_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model1_nu0.88
  section: 4.2.2/4.3.2
  figure: '4.24'
  words: 'Model 1 (e = 0.8), nu = 0.88: S_f = 0 (every initial condition capsizes) for a >= 0.196'
  thesis_value: 0.196
  compute:
    function: full_erosion
    dataset: results/sf/model1_nu0.88_e0.8.nc
    integrity: results/integrity/model1_nu0.88_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_model1_nu0.94
  section: 4.2.2/4.3.2
  figure: '4.27'
  words: 'Model 1 (e = 0.8), nu = 0.94: S_f < 1 (rollover exists) for a >= 0.068'
  thesis_value: 0.068
  compute:
    function: erosion_onset
    dataset: results/sf/model1_nu0.94_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model1_nu0.94
  section: 4.2.2/4.3.2
  figure: '4.27'
  words: 'Model 1 (e = 0.8), nu = 0.94: S_f = 0 (every initial condition capsizes) for a >= 0.216'
  thesis_value: 0.216
  compute:
    function: full_erosion
    dataset: results/sf/model1_nu0.94_e0.8.nc
    integrity: results/integrity/model1_nu0.94_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_model1_nu1.2
  section: 4.2.2/4.3.2
  figure: '4.30'
  words: 'Model 1 (e = 0.8), nu = 1.2: S_f < 1 (rollover exists) for a >= 0.048'
  thesis_value: 0.048
  compute:
    function: erosion_onset
    dataset: results/sf/model1_nu1.2_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model1_nu1.2
  section: 4.2.2/4.3.2
  figure: '4.30'
  words: 'Model 1 (e = 0.8), nu = 1.2: S_f = 0 (every initial condition capsizes) for a >= 0.176'
  thesis_value: 0.176
  compute:
    function: full_erosion
    dataset: results/sf/model1_nu1.2_e0.8.nc
    integrity: results/integrity/model1_nu1.2_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_model2_nu0.88
  section: 4.3.2
  figure: '4.24'
  words: 'Model 2 (e = 0.8), nu = 0.88: S_f < 1 (rollover exists) for a >= 0.116'
  thesis_value: 0.116
  compute:
    function: erosion_onset
    dataset: results/sf/model2_nu0.88_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model2_nu0.88
  section: 4.3.2
  figure: '4.24'
  words: 'Model 2 (e = 0.8), nu = 0.88: S_f = 0 (every initial condition capsizes) for a >= 0.24'
  thesis_value: 0.24
  compute:
    function: full_erosion
    dataset: results/sf/model2_nu0.88_e0.8.nc
    integrity: results/integrity/model2_nu0.88_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
  errata: '18'
- id: onset_model2_nu0.94
  section: 4.3.2
  figure: '4.27'
  words: 'Model 2 (e = 0.8), nu = 0.94: S_f < 1 (rollover exists) for a >= 0.092'
  thesis_value: 0.092
  compute:
    function: erosion_onset
    dataset: results/sf/model2_nu0.94_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model2_nu0.94
  section: 4.3.2
  figure: '4.27'
  words: 'Model 2 (e = 0.8), nu = 0.94: S_f = 0 (every initial condition capsizes) for a >= 0.28'
  thesis_value: 0.28
  compute:
    function: full_erosion
    dataset: results/sf/model2_nu0.94_e0.8.nc
    integrity: results/integrity/model2_nu0.94_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: onset_model2_nu1.2
  section: 4.3.2
  figure: '4.30'
  words: 'Model 2 (e = 0.8), nu = 1.2: S_f < 1 (rollover exists) for a >= 0.084'
  thesis_value: 0.084
  compute:
    function: erosion_onset
    dataset: results/sf/model2_nu1.2_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
- id: full_model2_nu1.2
  section: 4.3.2
  figure: '4.30'
  words: 'Model 2 (e = 0.8), nu = 1.2: S_f = 0 (every initial condition capsizes) for a >= 0.2'
  thesis_value: 0.2
  compute:
    function: full_erosion
    dataset: results/sf/model2_nu1.2_e0.8.nc
    integrity: results/integrity/model2_nu1.2_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: S_f is computed on the thesis's a-step 0.004 after the configured number of periods; the thesis
    does not state its run length or grid, and S_f still falls with N (results/figures/extra_basin_convergence.png),
    which moves both thresholds.
  errata: '18'
- id: full_model2_nu0.88_alt
  section: 4.3.2
  figure: '4.22'
  words: 'Model 2, nu = 0.88: the eroded area increases up to a <= 0.278 (other reading of the full-erosion
    amplitude)'
  thesis_value: 0.278
  compute:
    function: full_erosion
    dataset: results/sf/model2_nu0.88_e0.8.nc
    integrity: results/integrity/model2_nu0.88_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step of the thesis plus half of ours
  errata: '18'
- id: full_model2_nu1.2_alt
  section: 4.3.2
  figure: '4.30'
  words: 'Model 2, nu = 1.2: S_f = 0 for a >= 0.216 (Fig. 4.30 paragraph; Sec. 4.3.2 says 0.2)'
  thesis_value: 0.216
  compute:
    function: full_erosion
    dataset: results/sf/model2_nu1.2_e0.8.nc
    integrity: results/integrity/model2_nu1.2_e0.8.nc
  tolerance: 0.004
  tolerance_reason: half the a-step of the thesis plus half of ours
  errata: '18'
- id: order_onset_nu0.88
  section: 4.3.2
  figure: '4.24'
  words: 'nu = 0.88: erosion starts at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - onset_elastic_nu0.88
    - onset_model1_nu0.88
    - onset_model2_nu0.88
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_full_nu0.88
  section: 4.3.2
  figure: '4.24'
  words: 'nu = 0.88: full erosion at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - full_elastic_nu0.88
    - full_model1_nu0.88
    - full_model2_nu0.88
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_onset_nu0.94
  section: 4.3.2
  figure: '4.27'
  words: 'nu = 0.94: erosion starts at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - onset_elastic_nu0.94
    - onset_model1_nu0.94
    - onset_model2_nu0.94
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_full_nu0.94
  section: 4.3.2
  figure: '4.27'
  words: 'nu = 0.94: full erosion at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - full_elastic_nu0.94
    - full_model1_nu0.94
    - full_model2_nu0.94
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_onset_nu1.2
  section: 4.3.2
  figure: '4.30'
  words: 'nu = 1.2: erosion starts at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - onset_elastic_nu1.2
    - onset_model1_nu1.2
    - onset_model2_nu1.2
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_full_nu1.2
  section: 4.3.2
  figure: '4.30'
  words: 'nu = 1.2: full erosion at a larger amplitude for Model 1 than elastic, and for Model 2 than
    Model 1 (Model 2 more damping)'
  thesis_value: true
  compute:
    function: ordered
    claims:
    - full_elastic_nu1.2
    - full_model1_nu1.2
    - full_model2_nu1.2
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
- id: order_onset_with_nu_elastic
  section: 3.4.1.2
  figure: '3.23'
  words: as the excitation frequency ratio increases, the excitation at the occurrence of capsizing decreases
    (nu = 0.88, 0.94, 1.2)
  thesis_value: true
  compute:
    function: ordered
    claims:
    - onset_elastic_nu1.2
    - onset_elastic_nu0.94
    - onset_elastic_nu0.88
    relation: <=
  tolerance: 0
  tolerance_reason: an ordering of the reproduced values (ties allowed)
  errata: '19'
- id: sf_elastic_nu0.6_a0.08
  section: 3.4.2
  figure: '3.24'
  words: 'nu = 0.6, a = 0.08: the entire domain bounded by the grazing orbit is safe'
  thesis_value: 1.0
  compute:
    function: stability_fraction_at
    dataset: results/basins/elastic_nu0.6_e1.nc
    a: 0.08
  tolerance: 0.0
  tolerance_reason: the statement is S_f = 1 exactly
- id: sf_elastic_nu1.4_a0.08
  section: 3.4.2
  figure: '3.24'
  words: 'nu = 1.4, a = 0.08: the entire domain belongs to bounded motion'
  thesis_value: 1.0
  compute:
    function: stability_fraction_at
    dataset: results/basins/elastic_nu1.4_e1.nc
    a: 0.08
  tolerance: 0.0
  tolerance_reason: the statement is S_f = 1 exactly
- id: eqdamp_error_e0.998
  section: 4.5.3.1
  figure: 4.41-4.46
  words: 'q_i = -0.2, nu = 1.2, a = 0.08, e = 0.998: the error of the equivalent damping method is 0.54
    %'
  thesis_value: 0.54
  compute:
    function: table_value
    table: results/tables/eqdamp_quoted_errors.csv
    row:
      case: e0998
    column: rms_pi_percent
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: the error depends on which attractor each model settles on and on the record length, neither
    stated; the table's ic and record range columns give the spread, and the 2pi reading another value
  errata: '14'
- id: eqdamp_error_e0.995
  section: 4.5.3.1
  figure: 4.41-4.46
  words: 'e = 0.995: the error reaches 75.3 % in the steady state'
  thesis_value: 75.3
  compute:
    function: table_value
    table: results/tables/eqdamp_quoted_errors.csv
    row:
      case: e0995
    column: rms_pi_percent
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: the error depends on which attractor each model settles on and on the record length, neither
    stated; the table's ic and record range columns give the spread, and the 2pi reading another value
  errata: '14'
- id: eqdamp_error_qi0.3
  section: 4.5.3.1
  figure: 4.41-4.46
  words: 'q_i = -0.3, nu = 0.8, e = 0.90: the error in steady state is 50.4 %'
  thesis_value: 50.4
  compute:
    function: table_value
    table: results/tables/eqdamp_quoted_errors.csv
    row:
      case: qi03_e0900
    column: rms_pi_percent
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: the error depends on which attractor each model settles on and on the record length, neither
    stated; the table's ic and record range columns give the spread, and the 2pi reading another value
  errata: '14'
- id: exp_gm
  section: 5.2.1
  words: metacentric height GM = 7.7 mm (eq. 5.1)
  thesis_value: 7.7
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: metacentric height
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_roll_period
  section: 5.2.2
  words: roll period T = 1.3 s from three timed records
  thesis_value: 1.3
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: roll period
    column: computed
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_jg
  section: 5.2.2
  words: J_G = 0.00237 kg m^2 with 20 % added inertia (eq. 5.3)
  thesis_value: 0.00237
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: mass moment of inertia
    column: computed
  tolerance: 5.0e-06
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_dg
  section: 5.2.3
  words: DG = 19 mm from the pendulum test (eqs. 5.4-5.7)
  thesis_value: 19
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: distance D to G
    column: computed
  tolerance: 0.5
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_kg
  section: 5.2.3
  words: KG = 60 mm
  thesis_value: 60
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: height of G above keel
    column: computed
  tolerance: 0.5
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_lcg
  section: 5.2.3
  words: longitudinal centre x = 107.5 mm (eq. 5.8)
  thesis_value: 107.5
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: longitudinal centre of gravity
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_slosh
  section: '5.3'
  words: first sloshing frequency of the tank 4.4 rad/s (eq. 5.9)
  thesis_value: 4.4
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: first sloshing frequency
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_zeta_exp
  section: 5.5.1.1
  words: free-decay damping ratio zeta = 0.14 (eq. 5.19)
  thesis_value: 0.14
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: linear damping ratio
    column: computed
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_omega_exp
  section: 5.5.1.1
  words: omega_n = 4.2 rad/s (eqs. 5.20-5.21)
  thesis_value: 4.2
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: undamped natural frequency
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_c3_exp
  section: 5.5.1.2
  words: C3 = -10.421 s^-2 from the capsize angles 82 and 180 deg (eq. 5.22)
  thesis_value: -10.421
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: cubic restoring coefficient
    column: computed
  tolerance: 0.0005
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_c5_exp
  section: 5.5.1.2
  words: C5 = 0.87 s^-2 (eq. 5.22)
  thesis_value: 0.87
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: quintic restoring coefficient
    column: computed
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv and errata 23-27
- id: exp_free_span
  section: '5.4'
  figure: '5.13'
  words: free response at motor speed 2.4 rad/s reaches 58 deg (range -54 to 58 deg)
  thesis_value: 58
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: ''
      restitution: constant
    column: max_pos_deg
  tolerance: 2
  tolerance_reason: the excitation is calibrated to the 112 deg span; a symmetric model cannot match -54/+58
    separately
  errata: '28'
- id: exp_max_roll_40deg
  section: '5.4'
  figure: '5.26'
  words: 'barrier at -40 deg: maximum positive roll 46 deg (20.7 % reduction)'
  thesis_value: 46
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-40'
      restitution: constant
    column: max_pos_deg
    fallback_column: status
  tolerance: 1
  tolerance_reason: the thesis reads the value off a measured record (whole degrees)
  evidence: 'with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows: the barrier raises the effective natural frequency of this softening oscillator
    towards the wave frequency. The stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with
    the printed C3, C5 stays bounded: 52.6 deg, 6.6 deg above the thesis (column max_pos_deg_stopwatch_wn)'
  errata: '32'
- id: exp_max_roll_10deg
  section: '5.4'
  figure: '5.26'
  words: 'barrier at -10 deg: maximum positive roll about 22 deg'
  thesis_value: 22
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-10'
      restitution: constant
    column: max_pos_deg
    fallback_column: status
  tolerance: 2
  tolerance_reason: the thesis reads the value off a measured record (whole degrees)
  evidence: 'with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows: the barrier raises the effective natural frequency of this softening oscillator
    towards the wave frequency. The stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with
    the printed C3, C5 stays bounded: 29.1 deg, 7.1 deg above the thesis (column max_pos_deg_stopwatch_wn)'
  errata: '32'
- id: regime_00_fig3_5a
  section: 3.4.1.1
  figure: 3.5(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.02: period one (the response is periodic and the ship roll
    amplitude does not reach the barrier)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: 3.5(a)
      model: elastic
      nu: '0.88'
      a: '0.02'
      z0: ''
      dz0: ''
      thesis_regime: period_one
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_01_fig3_5b
  section: 3.4.1.1
  figure: 3.5(b)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.046: modulated (assumes amplitude modulated pattern ... one
    impact per 10 excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: 3.5(b)
      model: elastic
      nu: '0.88'
      a: '0.046'
      z0: ''
      dz0: ''
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_02_fig3_5c
  section: 3.4.1.1
  figure: 3.5(c)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.084: chaotic (the response is bounded chaotic with multi-impacts)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: 3.5(c)
      model: elastic
      nu: '0.88'
      a: '0.084'
      z0: ''
      dz0: ''
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_03_fig3_5d
  section: 3.4.1.1
  figure: 3.5(d)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.094: multi periodic (periodic motion with period-four ...
    one impact per two excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/panel_search.csv
    row:
      model: elastic
      e: '1.0'
      nu: '0.88'
      a: '0.094'
      target: multi-periodic, k = 4, 2 impacts per 4 T
    column: found
  tolerance: 0
  tolerance_reason: the regime is found in the panel's seeded search of the grazing-orbit domain or it
    is not
  evidence: 'the search of the figure panel fig3_05 (d) (results/tables/panel_search.csv, config panel_search:
    its n_ic seeded initial conditions, classified after settling), the same run the figure draws; the
    smoke config searches only a few initial conditions'
- id: regime_04_fig3_5e
  section: 3.4.1.1
  figure: 3.5(e)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.106: multi periodic (period-three ... one impact every three
    excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: 3.5(e)
      model: elastic
      nu: '0.88'
      a: '0.106'
      z0: ''
      dz0: ''
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_05_fig3_5f
  section: 3.4.1.1
  figure: 3.5(f)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.11: multi periodic (followed by period-7)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: 3.5(f)
      model: elastic
      nu: '0.88'
      a: '0.11'
      z0: ''
      dz0: ''
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_06_fig3_10
  section: 3.4.1.1
  figure: '3.10'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.084: rollover (rollover motion exists for excitation amplitude
    a >= 0.084)'
  thesis_value: 0.084
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu0.88_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: 'the same computation as onset_elastic_nu0.88 (rollover from some initial conditions = S_f
    < 1, the S_f sweep the S_f and basin figures draw), not a separate sample: the onset moves with the
    run length N (results/figures/extra_basin_convergence.png)'
- id: regime_07_fig3_5
  section: 3.4.1.1
  figure: '3.5'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.12: rollover (for any excitation amplitude a >= 0.12, the
    ship experiences rollover motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.1
      thesis_figure: '3.5'
      model: elastic
      nu: '0.88'
      a: '0.12'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_08_fig3_11a
  section: 3.4.1.2
  figure: 3.11(a)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.008: period one (the response is periodic and the ship does
    not experience impact)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(a)
      model: elastic
      nu: '0.94'
      a: '0.008'
      z0: ''
      dz0: ''
      thesis_regime: period_one
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_09_fig3_11b
  section: 3.4.1.2
  figure: 3.11(b)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.04: period two (the response experiences period doubling)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(b)
      model: elastic
      nu: '0.94'
      a: '0.04'
      z0: ''
      dz0: ''
      thesis_regime: period_two
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_10_fig3_11c
  section: 3.4.1.2
  figure: 3.11(c)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.06: period one impact (periodic and the ship experiences impact
    ... one impact every excitation period)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(c)
      model: elastic
      nu: '0.94'
      a: '0.06'
      z0: ''
      dz0: ''
      thesis_regime: period_one_impact
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_11_fig3_11d
  section: 3.4.1.2
  figure: 3.11(d)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.07: modulated (the response possesses modulated motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(d)
      model: elastic
      nu: '0.94'
      a: '0.07'
      z0: ''
      dz0: ''
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_12_fig3_11e
  section: 3.4.1.2
  figure: 3.11(e)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.096: multi periodic (multi-periodic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(e)
      model: elastic
      nu: '0.94'
      a: '0.096'
      z0: ''
      dz0: ''
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_13_fig3_11f
  section: 3.4.1.2
  figure: 3.11(f)
  words: 'elastic e = 1.0, nu = 0.94, a = 0.12: multi periodic (followed by period-three)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.2
      thesis_figure: 3.11(f)
      model: elastic
      nu: '0.94'
      a: '0.12'
      z0: ''
      dz0: ''
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_14_fig3_16
  section: 3.4.1.2
  figure: '3.16'
  words: 'elastic e = 1.0, nu = 0.94, a = 0.064: rollover (rollover motion exists for excitation amplitude
    a >= 0.064)'
  thesis_value: 0.064
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu0.94_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: 'the same computation as onset_elastic_nu0.94 (rollover from some initial conditions = S_f
    < 1, the S_f sweep the S_f and basin figures draw), not a separate sample: the onset moves with the
    run length N (results/figures/extra_basin_convergence.png)'
- id: regime_15_fig3_17a
  section: 3.4.1.3
  figure: 3.17(a)
  words: 'elastic e = 1.0, nu = 1.2, a = 0.036: period one (periodic and does not experience impact with
    the barrier)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.3
      thesis_figure: 3.17(a)
      model: elastic
      nu: '1.2'
      a: '0.036'
      z0: ''
      dz0: ''
      thesis_regime: period_one
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_16_fig3_17b
  section: 3.4.1.3
  figure: 3.17(b)
  words: 'elastic e = 1.0, nu = 1.2, a = 0.088: period one impact (some initial conditions yield periodic
    response which experiences impact every excitation period)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/panel_search.csv
    row:
      model: elastic
      e: '1.0'
      nu: '1.2'
      a: '0.088'
      target: period-1 with impact, k = 1, 1 impact per T
    column: found
  tolerance: 0
  tolerance_reason: the regime is found in the panel's seeded search of the grazing-orbit domain or it
    is not
  evidence: 'the search of the figure panel fig3_17 (b) (results/tables/panel_search.csv, config panel_search:
    its n_ic seeded initial conditions, classified after settling), the same run the figure draws; the
    smoke config searches only a few initial conditions'
- id: regime_17_fig3_22
  section: 3.4.1.3
  figure: '3.22'
  words: 'elastic e = 1.0, nu = 1.2, a = 0.044: rollover (it coexists with rollover motion for a >= 0.044)'
  thesis_value: 0.044
  compute:
    function: erosion_onset
    dataset: results/sf/elastic_nu1.2_e1.nc
  tolerance: 0.004
  tolerance_reason: half the a-step 0.004 of the thesis plus half of ours
  evidence: 'the same computation as onset_elastic_nu1.2 (rollover from some initial conditions = S_f
    < 1, the S_f sweep the S_f and basin figures draw), not a separate sample: the onset moves with the
    run length N (results/figures/extra_basin_convergence.png)'
- id: regime_18_fig3_22
  section: 3.4.1.3
  figure: '3.22'
  words: 'elastic e = 1.0, nu = 1.2, a = 0.064: period one impact (periodic impact motion over the excitation
    amplitude range 0.064 <= a <= 0.156)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.3
      thesis_figure: '3.22'
      model: elastic
      nu: '1.2'
      a: '0.064'
      z0: ''
      dz0: ''
      thesis_regime: period_one_impact
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_19_fig3_22
  section: 3.4.1.3
  figure: '3.22'
  words: 'elastic e = 1.0, nu = 1.2, a = 0.156: period one impact (periodic impact motion over the excitation
    amplitude range 0.064 <= a <= 0.156)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 3.4.1.3
      thesis_figure: '3.22'
      model: elastic
      nu: '1.2'
      a: '0.156'
      z0: ''
      dz0: ''
      thesis_regime: period_one_impact
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_20_fig4_2
  section: 4.2.2
  figure: '4.2'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.06, (z0, z0'') = (0.01, 0.01): multi periodic (both ... yield
    the multiperiodic motion (period six) characterized by one impact every three excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.2'
      model: elastic
      nu: '0.88'
      a: '0.06'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_21_fig4_2
  section: 4.2.2
  figure: '4.2'
  words: 'model1 e = 0.8, nu = 0.88, a = 0.06, (z0, z0'') = (0.01, 0.01): multi periodic (both ... yield
    the multiperiodic motion (period six) characterized by one impact every three excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.2'
      model: model1
      nu: '0.88'
      a: '0.06'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_22_fig4_3a
  section: 4.2.2
  figure: 4.3(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.06, (z0, z0'') = (0.11, -0.19): modulated (elastic impact
    yields modulated response characterized by one impact every four excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.3(a)
      model: elastic
      nu: '0.88'
      a: '0.06'
      z0: '0.11'
      dz0: '-0.19'
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_23_fig4_3b
  section: 4.2.2
  figure: 4.3(b)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.06, (z0, z0'') = (0.11, -0.19): multi periodic (inelastic impact
    yields multi-periodic response characterized by one impact every seven excitation periods)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.3(b)
      model: model1
      nu: '0.88'
      a: '0.06'
      z0: '0.11'
      dz0: '-0.19'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_24_fig4_4a
  section: 4.2.2
  figure: 4.4(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.084, (z0, z0'') = (0.15, 0.31): chaotic (elastic impact yields
    chaotic motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.4(a)
      model: elastic
      nu: '0.88'
      a: '0.084'
      z0: '0.15'
      dz0: '0.31'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_25_fig4_4b
  section: 4.2.2
  figure: 4.4(b)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.084, (z0, z0'') = (0.15, 0.31): periodic (inelastic impact
    yields periodic motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.4(b)
      model: model1
      nu: '0.88'
      a: '0.084'
      z0: '0.15'
      dz0: '0.31'
      thesis_regime: periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_26_fig4_5
  section: 4.2.2
  figure: '4.5'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.084, (z0, z0'') = (0.01, 0.03): multi periodic (both cases
    lead to period-four response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.5'
      model: elastic
      nu: '0.88'
      a: '0.084'
      z0: '0.01'
      dz0: '0.03'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_27_fig4_5
  section: 4.2.2
  figure: '4.5'
  words: 'model1 e = 0.8, nu = 0.88, a = 0.084, (z0, z0'') = (0.01, 0.03): multi periodic (both cases
    lead to period-four response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.5'
      model: model1
      nu: '0.88'
      a: '0.084'
      z0: '0.01'
      dz0: '0.03'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_28_fig4_6
  section: 4.2.2
  figure: '4.6'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.104, (z0, z0'') = (0.01, 0.01): multi periodic (both cases
    yield period three response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.6'
      model: elastic
      nu: '0.88'
      a: '0.104'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_29_fig4_6
  section: 4.2.2
  figure: '4.6'
  words: 'model1 e = 0.8, nu = 0.88, a = 0.104, (z0, z0'') = (0.01, 0.01): multi periodic (both cases
    yield period three response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.6'
      model: model1
      nu: '0.88'
      a: '0.104'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_30_fig4_7
  section: 4.2.2
  figure: '4.7'
  words: 'elastic e = 1.0, nu = 0.88, a = 0.104, (z0, z0'') = (0.15, -0.11): chaotic (both cases yield
    chaotic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.7'
      model: elastic
      nu: '0.88'
      a: '0.104'
      z0: '0.15'
      dz0: '-0.11'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_31_fig4_7
  section: 4.2.2
  figure: '4.7'
  words: 'model1 e = 0.8, nu = 0.88, a = 0.104, (z0, z0'') = (0.15, -0.11): chaotic (both cases yield
    chaotic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.7'
      model: model1
      nu: '0.88'
      a: '0.104'
      z0: '0.15'
      dz0: '-0.11'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_32_fig4_8a
  section: 4.2.2
  figure: 4.8(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.104, (z0, z0'') = (0.15, 0.09): chaotic (elastic impact yields
    chaotic motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.8(a)
      model: elastic
      nu: '0.88'
      a: '0.104'
      z0: '0.15'
      dz0: '0.09'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_33_fig4_8b
  section: 4.2.2
  figure: 4.8(b)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.104, (z0, z0'') = (0.15, 0.09): multi periodic (inelastic impact
    yields period-three motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.8(b)
      model: model1
      nu: '0.88'
      a: '0.104'
      z0: '0.15'
      dz0: '0.09'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_34_fig4_9a
  section: 4.2.2
  figure: 4.9(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.104, (z0, z0'') = (0.65, -0.33): rollover (e = 1 yields ship
    capsizing (text: z0'' = -0.33, caption: -0.23))'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.9(a)
      model: elastic
      nu: '0.88'
      a: '0.104'
      z0: '0.65'
      dz0: '-0.33'
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_35_fig4_9a
  section: 4.2.2
  figure: 4.9(a)
  words: 'elastic e = 1.0, nu = 0.88, a = 0.104, (z0, z0'') = (0.65, -0.23): rollover (e = 1 yields ship
    capsizing (text: z0'' = -0.33, caption: -0.23))'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.9(a)
      model: elastic
      nu: '0.88'
      a: '0.104'
      z0: '0.65'
      dz0: '-0.23'
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_36_fig4_9b
  section: 4.2.2
  figure: 4.9(b)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.104, (z0, z0'') = (0.65, -0.33): multi periodic (e = 0.8 yields
    multi-periodic motion (text: z0'' = -0.33, caption: -0.23))'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.9(b)
      model: model1
      nu: '0.88'
      a: '0.104'
      z0: '0.65'
      dz0: '-0.33'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_37_fig4_9b
  section: 4.2.2
  figure: 4.9(b)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.104, (z0, z0'') = (0.65, -0.23): multi periodic (e = 0.8 yields
    multi-periodic motion (text: z0'' = -0.33, caption: -0.23))'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: 4.9(b)
      model: model1
      nu: '0.88'
      a: '0.104'
      z0: '0.65'
      dz0: '-0.23'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_38_fig4_12
  section: 4.2.2
  figure: '4.12'
  words: 'model1 e = 0.8, nu = 0.88, a = 0.092: rollover (rollover motion exists for excitation amplitude
    a >= 0.092)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.12'
      model: model1
      nu: '0.88'
      a: '0.092'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_39_fig4_14
  section: 4.2.2
  figure: '4.14'
  words: 'model1 e = 0.8, nu = 0.94, a = 0.068: rollover (rollover motion exists for excitation amplitude
    a >= 0.068)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.14'
      model: model1
      nu: '0.94'
      a: '0.068'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_40_fig4_16
  section: 4.2.2
  figure: '4.16'
  words: 'model1 e = 0.8, nu = 1.2, a = 0.048: rollover (for inelastic impact, e = 0.8, rollover motion
    exists for a >= 0.048)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.2.2
      thesis_figure: '4.16'
      model: model1
      nu: '1.2'
      a: '0.048'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_41_fig4_17a
  section: 4.3.2
  figure: 4.17(a)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.084, (z0, z0'') = (0.01, 0.01): multi periodic (Model 1 yields
    multi-periodic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.17(a)
      model: model1
      nu: '0.88'
      a: '0.084'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_42_fig4_17b
  section: 4.3.2
  figure: 4.17(b)
  words: 'model2 e = 0.8, nu = 0.88, a = 0.084, (z0, z0'') = (0.01, 0.01): modulated (Model 2 gives modulated
    response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.17(b)
      model: model2
      nu: '0.88'
      a: '0.084'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_43_fig4_18a
  section: 4.3.2
  figure: 4.18(a)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.01, 0.01): chaotic (Figure 4.18 (a) reveals
    chaotic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.18(a)
      model: model1
      nu: '0.88'
      a: '0.12'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_44_fig4_18b
  section: 4.3.2
  figure: 4.18(b)
  words: 'model2 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.01, 0.01): multi periodic (Figure 4.18
    (b) exhibits period-three response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.18(b)
      model: model2
      nu: '0.88'
      a: '0.12'
      z0: '0.01'
      dz0: '0.01'
      thesis_regime: multi_periodic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_45_fig4_19a
  section: 4.3.2
  figure: 4.19(a)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.01, 0.03): chaotic (Figure 4.19 (a) shows
    chaotic response as predicted by Model 1)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.19(a)
      model: model1
      nu: '0.88'
      a: '0.12'
      z0: '0.01'
      dz0: '0.03'
      thesis_regime: chaotic
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_46_fig4_19b
  section: 4.3.2
  figure: 4.19(b)
  words: 'model2 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.01, 0.03): modulated (Model 2 predicts
    modulated response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.19(b)
      model: model2
      nu: '0.88'
      a: '0.12'
      z0: '0.01'
      dz0: '0.03'
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_47_fig4_20a
  section: 4.3.2
  figure: 4.20(a)
  words: 'model1 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.19, 0.13): rollover (Model 1 yields rollover
    or ship capsizing, while Model 2 yields safe ship motion)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.20(a)
      model: model1
      nu: '0.88'
      a: '0.12'
      z0: '0.19'
      dz0: '0.13'
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_48_fig4_20b
  section: 4.3.2
  figure: 4.20(b)
  words: 'model2 e = 0.8, nu = 0.88, a = 0.12, (z0, z0'') = (0.19, 0.13): modulated (Model 2 yields modulated
    response and multi-periodic response)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: 4.20(b)
      model: model2
      nu: '0.88'
      a: '0.12'
      z0: '0.19'
      dz0: '0.13'
      thesis_regime: modulated
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_49_fig4_23
  section: 4.3.2
  figure: '4.23'
  words: 'model2 e = 0.8, nu = 0.88, a = 0.116: rollover (rollover motion exists for excitation amplitude
    a >= 0.116)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: '4.23'
      model: model2
      nu: '0.88'
      a: '0.116'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_50_fig4_26
  section: 4.3.2
  figure: '4.26'
  words: 'model2 e = 0.8, nu = 0.94, a = 0.092: rollover (rollover motion exists for excitation amplitude
    a >= 0.092)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: '4.26'
      model: model2
      nu: '0.94'
      a: '0.092'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: regime_51_fig4_29
  section: 4.3.2
  figure: '4.29'
  words: 'model2 e = 0.8, nu = 1.2, a = 0.084: rollover (rollover motion exists for excitation amplitude
    a >= 0.084)'
  thesis_value: 'yes'
  compute:
    function: table_value
    table: results/tables/regimes.csv
    row:
      section: 4.3.2
      thesis_figure: '4.29'
      model: model2
      nu: '1.2'
      a: '0.084'
      z0: ''
      dz0: ''
      thesis_regime: rollover
    column: occurs
  tolerance: 0
  tolerance_reason: the regime occurs (at the stated initial condition, or in the seeded sample of the
    grazing-orbit domain) or it does not
  evidence: results/tables/regimes.csv lists the regimes found in the sample; the default sample is small
    (config bifurcation), the paper config uses 32 initial conditions per amplitude
- id: ch3_restoring_zero
  section: '3.3'
  figure: 3.2(a)
  words: the restoring moment vanishes at z = 0.4 (q_i = -0.4, C3 = -1.1, C5 = 0.1)
  thesis_value: 0.0
  compute:
    function: zhuravlev_restoring
    z: 0.4
    qi: -0.4
    c3: -1.1
    c5: 0.1
  tolerance: 1.0e-12
  tolerance_reason: 'exact: Gamma(0.4) = R(0) = 0 for q = |z| + q_i (rounding only)'
  evidence: with the literal eq. 3.4, q = |z| - q_i, Gamma(0.4) = 0.269568; only q = |z| + q_i fits
  errata: '1'
- id: ch3_potential_minimum
  section: '3.3'
  figure: 3.2(b)
  words: the lower limit, q_i, is chosen such that at q_i the potential energy is minimum (Pi(q_i) = 0)
  thesis_value: 0.0
  compute:
    function: zhuravlev_potential
    z: -0.4
    qi: -0.4
    c3: -1.1
    c5: 0.1
  tolerance: 1.0e-12
  tolerance_reason: 'exact: Pi(z) = V(|z| + q_i) = V(0) = 0 at |z| = -q_i'
  errata: '1'
- id: ch3_orbit_h0.11
  section: '3.3'
  figure: '3.3'
  words: phase portrait for H = 0.11 (impact orbit)
  thesis_value: impact
  compute:
    function: unperturbed_orbit
    H: 0.11
    qi: -0.4
    c3: -1.1
    c5: 0.1
  tolerance: 0
  tolerance_reason: the kind follows from H against H_g and V(q_c); no numerical error
- id: ch3_orbit_h0.03
  section: '3.3'
  figure: '3.3'
  words: phase portrait for H = 0.03 (periodic oscillation)
  thesis_value: periodic
  compute:
    function: unperturbed_orbit
    H: 0.03
    qi: -0.4
    c3: -1.1
    c5: 0.1
  tolerance: 0
  tolerance_reason: the kind follows from H against H_g and V(q_c); no numerical error
- id: ch3_escape_energy
  section: '3.3'
  figure: '3.3'
  words: 'If z0''^2/2 > 0.0730283 ... the motion is unbounded and the ship will acquire a rollover motion (and:
    Pi(z) < 0.0730283 for the entire range of the ship motion before capsizing)'
  thesis_value: 0.0730283
  compute:
    function: escape_energy
    c3: -1.1
    c5: 0.1
  tolerance: 5.0e-08
  tolerance_reason: seven significant digits printed
  evidence: the energy above which the unperturbed motion is unbounded is V(q_c) = V(1); between H_g = 0.0730283
    and V(1) the orbit impacts and stays bounded (Fig. 3.3's H = 0.11 'impact orbit', claim ch3_orbit_h0.11);
    H_g is the grazing energy
  errata: '3'
- id: ch3_sf_nu0.88_a0.04
  section: 3.4.1.1
  figure: 3.9(a)
  words: 'nu = 0.88, a = 0.04: the entire domain bounded by the grazing orbit experiences bounded oscillations'
  thesis_value: 1.0
  compute:
    function: stability_fraction_at
    dataset: results/basins/elastic_nu0.88_e1.nc
    a: 0.04
  tolerance: 0.0
  tolerance_reason: the statement is S_f = 1 exactly
- id: ch3_eroded_nu0.88_a0.096
  section: 3.4.1.1
  figure: 3.9(b)
  words: 'nu = 0.88: for a = 0.096 the domain is eroded by empty space for ship capsizing'
  thesis_value: true
  compute:
    function: sf_eroded
    dataset: results/basins/elastic_nu0.88_e1.nc
    a: 0.096
  tolerance: 0
  tolerance_reason: the statement is S_f < 1
- id: ch3_erosion_grows_nu0.88
  section: 3.4.1.1
  figure: 3.9(b)-(f)
  words: 'nu = 0.88: by increasing the excitation amplitude, the eroded area representing the rollover motion
    increases as shown in Figures 3.9 (c) through (f) (a = 0.096, 0.1, 0.112, 0.116, 0.12)'
  thesis_value: true
  compute:
    function: sf_sequence
    relation: '>'
    points:
    - dataset: results/basins/elastic_nu0.88_e1.nc
      a: 0.096
    - dataset: results/basins/elastic_nu0.88_e1.nc
      a: 0.1
    - dataset: results/basins/elastic_nu0.88_e1.nc
      a: 0.112
    - dataset: results/basins/elastic_nu0.88_e1.nc
      a: 0.116
    - dataset: results/basins/elastic_nu0.88_e1.nc
      a: 0.12
  tolerance: 0
  tolerance_reason: 'an ordering of the panels'' S_f: strictly decreasing (the eroded area increases)'
- id: ch3_sf_nu0.94_a0.04
  section: 3.4.1.2
  figure: 3.15(a)
  words: 'nu = 0.94, a = 0.04: the entire domain bounded by the grazing orbit experiences bounded oscillations'
  thesis_value: 1.0
  compute:
    function: stability_fraction_at
    dataset: results/basins/elastic_nu0.94_e1.nc
    a: 0.04
  tolerance: 0.0
  tolerance_reason: the statement is S_f = 1 exactly
- id: ch3_eroded_nu0.94_a0.072
  section: 3.4.1.2
  figure: 3.15(b)
  words: 'nu = 0.94: for a = 0.072 the domain is eroded by empty space representing rollover motion'
  thesis_value: true
  compute:
    function: sf_eroded
    dataset: results/basins/elastic_nu0.94_e1.nc
    a: 0.072
  tolerance: 0
  tolerance_reason: the statement is S_f < 1
- id: ch3_erosion_grows_nu0.94
  section: 3.4.1.2
  figure: 3.15(b)-(f)
  words: 'nu = 0.94: by increasing the excitation amplitude, the eroded area representing the unsafe motion
    increases as shown in Figures 3.15 (c) through 3.15 (f) (a = 0.072, 0.08, 0.088, 0.096, 0.104)'
  thesis_value: true
  compute:
    function: sf_sequence
    relation: '>'
    points:
    - dataset: results/basins/elastic_nu0.94_e1.nc
      a: 0.072
    - dataset: results/basins/elastic_nu0.94_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu0.94_e1.nc
      a: 0.088
    - dataset: results/basins/elastic_nu0.94_e1.nc
      a: 0.096
    - dataset: results/basins/elastic_nu0.94_e1.nc
      a: 0.104
  tolerance: 0
  tolerance_reason: 'an ordering of the panels'' S_f: strictly decreasing (the eroded area increases)'
- id: ch3_sf_nu1.2_a0.04
  section: 3.4.1.3
  figure: 3.21(a)
  words: 'nu = 1.2, a = 0.04: the entire domain bounded by the grazing orbit experiences bounded oscillations'
  thesis_value: 1.0
  compute:
    function: stability_fraction_at
    dataset: results/basins/elastic_nu1.2_e1.nc
    a: 0.04
  tolerance: 0.0
  tolerance_reason: the statement is S_f = 1 exactly
- id: ch3_eroded_nu1.2_a0.056
  section: 3.4.1.3
  figure: 3.21(b)
  words: 'nu = 1.2: for a = 0.056 the domain is eroded by empty space for rollover motion'
  thesis_value: true
  compute:
    function: sf_eroded
    dataset: results/basins/elastic_nu1.2_e1.nc
    a: 0.056
  tolerance: 0
  tolerance_reason: the statement is S_f < 1
- id: ch3_erosion_grows_nu1.2
  section: 3.4.1.3
  figure: 3.21(b)-(f)
  words: 'nu = 1.2: by increasing the excitation amplitude, the eroded area representing the rollover motion
    increases as shown in Figures 3.21(c) through 3.21(f) (a = 0.056, 0.064, 0.08, 0.104, 0.12)'
  thesis_value: true
  compute:
    function: sf_sequence
    relation: '>'
    points:
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.056
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.064
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.104
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.12
  tolerance: 0
  tolerance_reason: 'an ordering of the panels'' S_f: strictly decreasing (the eroded area increases)'
- id: ch3_compact_erosion_grows_nu0.88
  section: 3.4.1.1
  figure: 3.9(b)-(f)
  words: 'nu = 0.88: by increasing the excitation amplitude, the eroded area representing the rollover motion
    increases (Figures 3.9(c)-(f), a = 0.096 to 0.12), read as the compact safe area'
  thesis_value: true
  compute:
    function: integrity_decreasing
    dataset: results/integrity/elastic_nu0.88_e1.nc
    variable: iim
    a_from: 0.096
    a_to: 0.12
  tolerance: 0
  tolerance_reason: an ordering over the integrity stage's amplitudes in the panels' range (IIM at the first
    opening radius never rises)
  evidence: IIM (Soliman & Thompson 1989) is the area of the safe basin's compact part, the fractal fingers
    removed by a morphological opening (results/figures/integrity_profile_nu0.88.png); it tests the statement
    without the fingers that S_f counts.
- id: ch3_compact_erosion_grows_nu0.94
  section: 3.4.1.2
  figure: 3.15(b)-(f)
  words: 'nu = 0.94: by increasing the excitation amplitude, the eroded area representing the rollover motion
    increases (Figures 3.15(c)-(f), a = 0.072 to 0.104), read as the compact safe area'
  thesis_value: true
  compute:
    function: integrity_decreasing
    dataset: results/integrity/elastic_nu0.94_e1.nc
    variable: iim
    a_from: 0.072
    a_to: 0.104
  tolerance: 0
  tolerance_reason: an ordering over the integrity stage's amplitudes in the panels' range (IIM at the first
    opening radius never rises)
  evidence: IIM (Soliman & Thompson 1989) is the area of the safe basin's compact part, the fractal fingers
    removed by a morphological opening (results/figures/integrity_profile_nu0.94.png); it tests the statement
    without the fingers that S_f counts.
- id: ch3_compact_erosion_grows_nu1.2
  section: 3.4.1.3
  figure: 3.21(b)-(f)
  words: 'nu = 1.2: by increasing the excitation amplitude, the eroded area representing the rollover motion
    increases (Figures 3.21(c)-(f), a = 0.056 to 0.12), read as the compact safe area'
  thesis_value: true
  compute:
    function: integrity_decreasing
    dataset: results/integrity/elastic_nu1.2_e1.nc
    variable: iim
    a_from: 0.056
    a_to: 0.12
  tolerance: 0
  tolerance_reason: an ordering over the integrity stage's amplitudes in the panels' range (IIM at the first
    opening radius never rises)
  evidence: IIM (Soliman & Thompson 1989) is the area of the safe basin's compact part, the fractal fingers
    removed by a morphological opening (results/figures/integrity_profile_nu1.2.png); it tests the statement
    without the fingers that S_f counts.
- id: ch3_eroded_nu0.92_a0.08
  section: 3.4.2
  figure: 3.24(b)
  words: 'a = 0.08: as the excitation frequency gradually increases and for v = 0.92 the region is eroded by
    regions of rollover motion'
  thesis_value: true
  compute:
    function: sf_eroded
    dataset: results/basins/elastic_nu0.92_e1.nc
    a: 0.08
  tolerance: 0
  tolerance_reason: the statement is S_f < 1
- id: ch3_erosion_grows_to_nu1.12
  section: 3.4.2
  figure: 3.24(b)-(e)
  words: 'a = 0.08: as the excitation frequency increases and up to v = 1.12, the eroded area representing
    the unsafe motion increases (nu = 0.92, 0.96, 1.0, 1.12)'
  thesis_value: true
  compute:
    function: sf_sequence
    relation: '>'
    points:
    - dataset: results/basins/elastic_nu0.92_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu0.96_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1.12_e1.nc
      a: 0.08
  tolerance: 0
  tolerance_reason: 'an ordering of the panels'' S_f: strictly decreasing'
- id: ch3_erosion_shrinks_from_nu1.12
  section: 3.4.2
  figure: 3.24(e)-(h)
  words: 'a = 0.08: for excitation frequency v >= 1.12 the area belongs to rollover motion decreases until
    v = 1.4 at which the entire domain belongs to bounded motion (nu = 1.12, 1.2, 1.28, 1.4)'
  thesis_value: true
  compute:
    function: sf_sequence
    relation: <
    points:
    - dataset: results/basins/elastic_nu1.12_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1.2_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1.28_e1.nc
      a: 0.08
    - dataset: results/basins/elastic_nu1.4_e1.nc
      a: 0.08
  tolerance: 0
  tolerance_reason: 'an ordering of the panels'' S_f: strictly increasing'
- id: ch3_capsize_band_low_a0.08
  section: 3.4.2
  figure: '3.25'
  words: 'a = 0.08: ship capsizing occurs for a certain excitation frequency range which is close to resonance
    (lower end: bounded at v = 0.6, eroded at v = 0.92, Fig. 3.24)'
  thesis_value: 0.76
  compute:
    function: band_edge
    dataset: results/bifurcation/fig3_25.nc
    variable: rollover_fraction
    coord: nu
    where: positive
    edge: low
  tolerance: 0.16
  tolerance_reason: 'the text puts the lower end between the panels nu = 0.6 (safe) and nu = 0.92 (eroded):
    0.76 +- 0.16'
  evidence: the diagram samples n_ic initial conditions of the grazing-orbit domain per nu (config bifurcation);
    a capsizing fraction smaller than 1/n_ic can be missed there while the basins of Fig. 3.24 resolve it (ch3_eroded_nu0.92_a0.08)
- id: ch3_capsize_band_high_a0.08
  section: 3.4.2
  figure: '3.25'
  words: 'a = 0.08: ship capsizing occurs for a certain excitation frequency range which is close to resonance
    (upper end: eroded at v = 1.28, all bounded at v = 1.4, Fig. 3.24)'
  thesis_value: 1.34
  compute:
    function: band_edge
    dataset: results/bifurcation/fig3_25.nc
    variable: rollover_fraction
    coord: nu
    where: positive
    edge: high
  tolerance: 0.06
  tolerance_reason: 'the text puts the upper end between the panels nu = 1.28 (eroded) and nu = 1.4 (safe):
    1.34 +- 0.06'
  evidence: the diagram samples n_ic initial conditions of the grazing-orbit domain per nu (config bifurcation);
    a capsizing fraction smaller than 1/n_ic can be missed there while the basins of Fig. 3.24 resolve it (ch3_eroded_nu0.92_a0.08)
- id: ch3_sf_drop_width_nu0.88
  section: 3.4.1.4
  figure: '3.23'
  words: 'nu = 0.88: S_f falls from 1 (erosion from a = 0.084) to 0 (a = 0.132) over 0.048 in a (the steepness
    of the decreasing S_f curve)'
  thesis_value: 0.048
  compute:
    function: erosion_width
    dataset: results/sf/elastic_nu0.88_e1.nc
  tolerance: 0.008
  tolerance_reason: 'the sum of the two thresholds'' tolerances (0.004 each: half the thesis''s a-step plus
    half of ours)'
  evidence: the same thresholds as onset_elastic_* and full_elastic_*
  errata: '18'
- id: ch3_sf_drop_width_nu0.94
  section: 3.4.1.4
  figure: '3.23'
  words: 'nu = 0.94: S_f falls from 1 (erosion from a = 0.064) to 0 (a = 0.192) over 0.128 in a (the steepness
    of the decreasing S_f curve)'
  thesis_value: 0.128
  compute:
    function: erosion_width
    dataset: results/sf/elastic_nu0.94_e1.nc
  tolerance: 0.008
  tolerance_reason: 'the sum of the two thresholds'' tolerances (0.004 each: half the thesis''s a-step plus
    half of ours)'
  evidence: the same thresholds as onset_elastic_* and full_elastic_*
  errata: '18'
- id: ch3_sf_drop_width_nu1.2
  section: 3.4.1.4
  figure: '3.23'
  words: 'nu = 1.2: S_f falls from 1 (erosion from a = 0.044) to 0 (a = 0.16) over 0.116 in a (the steepness
    of the decreasing S_f curve)'
  thesis_value: 0.116
  compute:
    function: erosion_width
    dataset: results/sf/elastic_nu1.2_e1.nc
  tolerance: 0.008
  tolerance_reason: 'the sum of the two thresholds'' tolerances (0.004 each: half the thesis''s a-step plus
    half of ours)'
  evidence: the same thresholds as onset_elastic_* and full_elastic_*
  errata: '18'
- id: ch3_sf_less_steep_with_nu
  section: 3.4.1.4
  figure: '3.23'
  words: the decreasing curve of the stability fraction becomes progressively less steep when the excitation
    frequency increases above the resonant frequency (nu = 0.88, 0.94, 1.2)
  thesis_value: true
  compute:
    function: ordered
    relation: <
    claims:
    - ch3_sf_drop_width_nu0.88
    - ch3_sf_drop_width_nu0.94
    - ch3_sf_drop_width_nu1.2
  tolerance: 0
  tolerance_reason: 'an ordering of the widths of the S_f drop: a wider drop is a less steep curve'
  evidence: 'the thesis''s own thresholds give widths 0.048, 0.128, 0.116: the curve at nu = 1.2 is steeper
    than at 0.94 by them, so the statement needs a steepness the thesis does not define'
  errata: '19'
- id: ch3_sf_decreases_nu0.88
  section: '3.5'
  figure: '3.23'
  words: 'nu = 0.88: as the excitation amplitude increases the stability fraction decreases until it reaches
    zero'
  thesis_value: true
  compute:
    function: sf_nonincreasing
    dataset: results/sf/elastic_nu0.88_e1.nc
  tolerance: 0
  tolerance_reason: the statement admits no rise of S_f with a; a rise on the grid is reported with its size
  evidence: S_f is estimated on a grid of initial conditions after the configured number of periods; S_f still
    falls with N (results/figures/extra_basin_convergence.png)
- id: ch3_sf_decreases_nu0.94
  section: '3.5'
  figure: '3.23'
  words: 'nu = 0.94: as the excitation amplitude increases the stability fraction decreases until it reaches
    zero'
  thesis_value: true
  compute:
    function: sf_nonincreasing
    dataset: results/sf/elastic_nu0.94_e1.nc
  tolerance: 0
  tolerance_reason: the statement admits no rise of S_f with a; a rise on the grid is reported with its size
  evidence: S_f is estimated on a grid of initial conditions after the configured number of periods; S_f still
    falls with N (results/figures/extra_basin_convergence.png)
- id: ch3_sf_decreases_nu1.2
  section: '3.5'
  figure: '3.23'
  words: 'nu = 1.2: as the excitation amplitude increases the stability fraction decreases until it reaches
    zero'
  thesis_value: true
  compute:
    function: sf_nonincreasing
    dataset: results/sf/elastic_nu1.2_e1.nc
  tolerance: 0
  tolerance_reason: the statement admits no rise of S_f with a; a rise on the grid is reported with its size
  evidence: S_f is estimated on a grid of initial conditions after the configured number of periods; S_f still
    falls with N (results/figures/extra_basin_convergence.png)
- id: ch3_capsize_band_widens
  section: '3.5'
  figure: '4.31'
  words: the excitation frequency range leading to ship capsizing enlarges as the excitation amplitude increases
    (elastic impact)
  thesis_value: true
  compute:
    function: band_widens
    dataset: results/maps/elastic_e1.nc
    coord: nu
    along: a
  tolerance: 0
  tolerance_reason: 'an ordering: the nu-range with S_f < 1 never shrinks as a grows, and grows'
  evidence: read from the elastic integrity chart S_f(nu, a) behind Fig. 4.31 (config basins.map); chapter
    3 shows only a = 0.08 (Figs. 3.24, 3.25)
- id: ch5_omega_n_roll
  section: 5.2.2
  words: The natural frequency of the model is estimated to be omega_n = 2 pi / T = 4.83 rad/s
  thesis_value: 4.83
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: natural frequency (roll period)
    column: computed
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: 2 pi / 1.30111 s; Sec. 5.5.1.1 identifies omega_n = 4.2 rad/s for the same model (exp_omega_exp),
    which the simulations use
  errata: '24'
- id: ch5_pendulum_period
  section: 5.2.3
  words: The recorded time periods are 3.24 s, 3.18 s, and 3.19 s. The average time period for one oscillation
    is taken as T = 0.8 s
  thesis_value: 0.8
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: pendulum period
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: four oscillations per timing give 0.8008 s; the five the text also names give 0.6407 s (alternative
    column), for which eq. 5.7 has no real root
  errata: '23'
- id: ch5_omega_nD
  section: 5.2.3
  words: the natural frequency of roll about axis passes through point D is omega_nD = 2 pi / T = 7.85 rad/s
  thesis_value: 7.85
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: pendulum frequency
    column: computed
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  evidence: see the alternative column of results/tables/experiment_identification.csv
  errata: '23'
- id: ch5_slosh_first_mode
  section: '5.3'
  words: The first natural frequency of the free surface for water depth H = 0.89 m is estimated to be omega_1
    = 4.4 rad/s (as the first sloshing mode of the 3.05 m tank)
  thesis_value: 4.4
  compute:
    function: table_value
    table: results/tables/experiment_identification.csv
    row:
      quantity: first sloshing frequency, standing wave
    column: computed
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: eq. 5.9 as printed (k = 2 m pi / L) gives 4.38 rad/s (exp_slosh); the standing-wave wavenumbers
    m pi / L of a tank of length L make 4.4 rad/s the second mode
  errata: '25'
- id: ch5_wave_frequency_N2.4
  section: '5.4'
  figure: 5.12(c)
  words: 'N_m = 2.4 rad/s: The first frequency is 4.8 rad/s, which is twice the motor speed'
  thesis_value: 4.8
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: ''
      restitution: constant
    column: wave_frequency_rad_s
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: 'roll drives the waves at twice the motor speed, the thesis''s own observation: this checks the
    frequency the predictions use, not a measured spectrum (the wave records are not available)'
  errata: '26'
- id: ch5_wave_frequency_N2.8
  section: '5.4'
  figure: 5.16(c)
  words: 'N_m = 2.8 rad/s: The principle frequency of waves is 5.6 rad/s, which is twice the motor speed'
  thesis_value: 5.6
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.8'
      barrier_deg: ''
      restitution: constant
    column: wave_frequency_rad_s
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: 'roll drives the waves at twice the motor speed, the thesis''s own observation: this checks the
    frequency the predictions use, not a measured spectrum (the wave records are not available)'
  errata: '26'
- id: ch5_wave_frequency_N2.2
  section: '5.4'
  figure: 5.21(c)
  words: 'N_m = 2.2 rad/s: The principle frequency of waves is 4.4 rad/s, which is twice the motor speed'
  thesis_value: 4.4
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.2'
      barrier_deg: ''
      restitution: constant
    column: wave_frequency_rad_s
  tolerance: 0.05
  tolerance_reason: half the last digit printed
  evidence: 'roll drives the waves at twice the motor speed, the thesis''s own observation: this checks the
    frequency the predictions use, not a measured spectrum (the wave records are not available)'
  errata: '26'
- id: ch5_free_min
  section: '5.4'
  figure: 5.13(a)
  words: 'free response at motor speed 2.4 rad/s: the roll angle varies between -54 deg to 58 deg (minimum)'
  thesis_value: -54
  compute:
    function: table_value
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: ''
      restitution: constant
    column: min_deg
  tolerance: 2
  tolerance_reason: the excitation is calibrated to the 112 deg span; a symmetric model cannot match -54/+58
    separately
  errata: '28'
- id: ch5_impact_every_period_N2.4
  section: '5.4'
  figure: 5.13(b)-(e)
  words: 'barrier at -40, -30, -20 and -10 deg, N_m = 2.4 rad/s: It is seen that the ship experiences an impact
    every excitation period'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      restitution: constant
    over:
      barrier_deg:
      - '-40'
      - '-30'
      - '-20'
      - '-10'
    column: impacts_per_period
    relation: ==
    than: 1
  tolerance: 0
  tolerance_reason: 'impacts counted over a whole number of steady forcing periods: one per period is exactly
    1'
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves. The
    stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with the printed C3, C5 holds it, one impact per period at every barrier (column impacts_per_period_stopwatch_wn)
  errata: '32'
- id: ch5_max40_above_barrier
  section: '5.4'
  figure: 5.13(b)
  words: 'barrier at -40 deg: the maximum roll angle amplitude in the positive direction is 46 deg which is
    greater than the absolute value of the impact angle'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-40'
      restitution: constant
    column: max_pos_deg
    relation: '>'
    than: 40
  tolerance: 0
  tolerance_reason: an inequality
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves. The
    stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with the printed C3, C5 holds it, 52.6 deg at -40 deg (column max_pos_deg_stopwatch_wn)
  errata: '32'
- id: ch5_max40_below_free
  section: '5.4'
  figure: 5.13(b)
  words: 'barrier at -40 deg: the maximum positive roll 46 deg is smaller than the maximum positive angle in
    the absence of the barrier'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-40'
      restitution: constant
    than_row:
      barrier_deg: ''
    column: max_pos_deg
    relation: <
  tolerance: 0
  tolerance_reason: an inequality
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves. The
    stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with the printed C3, C5 holds it, 52.6 deg at -40 deg against 56.0 deg free (column max_pos_deg_stopwatch_wn)
  errata: '32'
- id: ch5_reduction_grows_N2.4
  section: '5.4'
  figure: '5.26'
  words: 'N_m = 2.4 rad/s: the % reduction in amplitude of model response increases as the magnitude of impact
    angle decreases (-40, -30, -20, -10 deg)'
  thesis_value: true
  compute:
    function: table_sequence
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      restitution: constant
    by: barrier_deg
    values:
    - '-40'
    - '-30'
    - '-20'
    - '-10'
    column: reduction_pct
    relation: <
  tolerance: 0
  tolerance_reason: 'an ordering: strictly increasing'
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves. The
    stopwatch reading omega_n = 4.83 rad/s (Sec. 5.2.2, errata 24) with the printed C3, C5 holds it, 6.1, 29.3, 43.4, 48.1 % (column reduction_pct_stopwatch_wn)
  errata: '32'
- id: ch5_reduction_grows_N2.8
  section: '5.4'
  figure: '5.26'
  words: 'N_m = 2.8 rad/s: the % reduction in amplitude of model response increases as the magnitude of impact
    angle decreases (-40, -30, -20, -10 deg)'
  thesis_value: true
  compute:
    function: table_sequence
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.8'
      restitution: constant
    by: barrier_deg
    values:
    - '-40'
    - '-30'
    - '-20'
    - '-10'
    column: reduction_pct
    relation: <
  tolerance: 0
  tolerance_reason: 'an ordering: strictly increasing'
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves
  errata: '32'
- id: ch5_reduction_lower_N2.8
  section: '5.4'
  figure: '5.26'
  words: for motor speed N_m = 2.8 rad/s, which simulates severe sea conditions, the significance of damping
    due to inelastic impact is dropped dramatically (reduction below that at 2.4 rad/s for every barrier)
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.8'
      restitution: constant
    over:
      barrier_deg:
      - '-40'
      - '-30'
      - '-20'
      - '-10'
    than_row:
      motor_speed_rad_s: '2.4'
    column: reduction_pct
    relation: <
  tolerance: 0
  tolerance_reason: an inequality per barrier
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves
  errata: '32'
- id: ch5_impact_reduces_amplitude
  section: '5.6'
  figure: '5.26'
  words: Experiments showed that the impact of the ship with the barrier reduced the amplitude of response
    (N_m = 2.4 and 2.8 rad/s, every barrier; here in the predicted response)
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      restitution: constant
    over:
      motor_speed_rad_s:
      - '2.4'
      - '2.8'
      barrier_deg:
      - '-40'
      - '-30'
      - '-20'
      - '-10'
    column: reduction_pct
    relation: '>'
    than: 0
  tolerance: 0
  tolerance_reason: an inequality per case
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves
  errata: '32'
- id: ch5_N2.2_amplitude_falls
  section: '5.4'
  figure: 5.22(b)-(d)
  words: 'N_m = 2.2 rad/s: as the magnitude of impact angle decreases, the model amplitude response in the
    positive direction decreases (-40, -30, -20 deg)'
  thesis_value: true
  compute:
    function: table_sequence
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.2'
      restitution: constant
    by: barrier_deg
    values:
    - '-40'
    - '-30'
    - '-20'
    column: max_pos_deg
    relation: '>'
  tolerance: 0
  tolerance_reason: 'an ordering: strictly decreasing'
  evidence: with the excitation calibrated to the free-response span the predicted motion with the barrier
    capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the weaker waves
  errata: '32'
- id: ch5_N2.2_large_at_10deg
  section: '5.4'
  figure: 5.22(e)
  words: 'N_m = 2.2 rad/s, barrier at -10 deg: the model response reaches a surprisingly large value in the
    positive direction (larger than at -20 deg)'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.2'
      barrier_deg: '-10'
      restitution: constant
    than_row:
      barrier_deg: '-20'
    column: max_pos_deg
    relation: '>'
  tolerance: 0
  tolerance_reason: an inequality
  errata: '32'
- id: ch5_N2.2_sticks_at_10deg
  section: '5.4'
  figure: 5.22(e), 5.25
  words: 'N_m = 2.2 rad/s, barrier at -10 deg: at the instant of impact, the model sticks with the barrier
    for certain interval of time'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.2'
      barrier_deg: '-10'
      restitution: constant
    column: stuck_time_s
    relation: '>'
    than: 0
  tolerance: 0
  tolerance_reason: the model sticks for some time or it does not
  evidence: the constant e = 0.73 the thesis adopts for its simulations (Sec. 5.5.1.3); the velocity-dependent
    law (eq. 5.23) is the row restitution = velocity
  errata: '30'
- id: ch5_restoring_root_82
  section: 5.5.1.2
  words: the restoring moment vanishes at the ship model capsizing angle phi_c = 82 deg (with the printed C3
    = -10.421 s^-2, C5 = 0.87 s^-2 and omega_n = 4.2 rad/s)
  thesis_value: 82
  compute:
    function: restoring_root
    omega_n: 4.2
    c3: -10.421
    c5: 0.87
    index: 0
  tolerance: 0.5
  tolerance_reason: the angles are printed in whole degrees
  evidence: C5 = 0.87 is printed to two digits; the roots 82 and 180 deg give C5 = 0.8726 and C3 = -10.400
    (exp_c5_exp, exp_c3_exp); the printed C3 needs omega_n = 4.2043 rad/s (docs/errata.md, Sec. C, note on
    eq. 5.22)
- id: ch5_restoring_root_180
  section: 5.5.1.2
  words: the restoring moment vanishes at phi = 180 deg (with the printed C3 = -10.421 s^-2, C5 = 0.87 s^-2
    and omega_n = 4.2 rad/s)
  thesis_value: 180
  compute:
    function: restoring_root
    omega_n: 4.2
    c3: -10.421
    c5: 0.87
    index: 1
  tolerance: 0.5
  tolerance_reason: the angles are printed in whole degrees
  evidence: C5 = 0.87 is printed to two digits; the roots 82 and 180 deg give C5 = 0.8726 and C3 = -10.400
    (exp_c5_exp, exp_c3_exp); the printed C3 needs omega_n = 4.2043 rad/s (docs/errata.md, Sec. C, note on
    eq. 5.22)
- id: ch5_restitution_limits
  section: 5.5.1.3
  figure: '5.29'
  words: 'e = Exp{c1 |phi''_-| + c2 |phi''_-|^2} where c1 and c2 < 0 which satisfy the boundary conditions:
    e = 1 at |phi''_-| = 0, and e = 0 at |phi''_-| = infinity (fit c1 = -0.209, c2 = -0.0296; a monotonic decrease)'
  thesis_value: true
  compute:
    function: restitution_limits
    c1: -0.209
    c2: -0.0296
  tolerance: 0
  tolerance_reason: properties of the printed law; no numerical error beyond the grid check
  errata: '30'
- id: ch5_restitution_mean
  section: 5.5.1.3
  words: For motor speed N_m = 2.4 rad/s, the average value of the coefficient of restitution estimated from
    the time history records shown in Figures 5.13 (b)-(e) is found e = 0.73
  thesis_value: 0.73
  compute:
    function: not_computable
    reason: the measured records of Figs. 5.13(b)-(e) and their impact velocities are not available; eq. 5.23
      gives e = 0.73 at |phi'_-| = 1.275 rad/s (experiment_identification.csv)
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  errata: '30'
- id: ch5_restitution_fit_c1
  section: 5.5.1.3
  figure: '5.29'
  words: 'the fitting curve is: e = Exp{-0.209 |phi''_-| - 0.0296 |phi''_-|^2} (c1)'
  thesis_value: -0.209
  compute:
    function: not_computable
    reason: the measured restitution scatter of Fig. 5.29 is not available
  tolerance: 0.0005
  tolerance_reason: half the last digit printed
  errata: '30'
- id: ch5_restitution_fit_c2
  section: 5.5.1.3
  figure: '5.29'
  words: 'the fitting curve is: e = Exp{-0.209 |phi''_-| - 0.0296 |phi''_-|^2} (c2)'
  thesis_value: -0.0296
  compute:
    function: not_computable
    reason: the measured restitution scatter of Fig. 5.29 is not available
  tolerance: 5.0e-05
  tolerance_reason: half the last digit printed
  errata: '30'
- id: ch5_damping_a_fit
  section: 5.5.1.4
  words: Such parameter optimization procedure gives a = 0.05
  thesis_value: 0.05
  compute:
    function: not_computable
    reason: fitted to the measured forced response at N_m = 2.4 rad/s (Figs. 5.12, 5.13(a), 5.14(a), 5.31(a)),
      which is not available; roll uses the printed value
  tolerance: 0.005
  tolerance_reason: half the last digit printed
- id: ch5_neff_fit
  section: 5.5.1.4
  words: Such parameter optimization procedure gives ... N_eff = 0.84 1/sec^2
  thesis_value: 0.84
  compute:
    function: not_computable
    reason: fitted to the measured forced response at N_m = 2.4 rad/s (Figs. 5.12, 5.13(a), 5.14(a), 5.31(a)),
      which is not available; roll uses the printed value
  tolerance: 0.005
  tolerance_reason: half the last digit printed
  errata: '31'
- id: ch5_free_decay_two_cycles
  section: 5.5.1.1
  figure: '5.28'
  words: 'zeta = ln(phi_i / phi_i+1) / (2 pi) from the roll amplitudes of two successive cycles of the free
    vibration from phi_0 = 10 deg (here: the identified eq. 5.12 with N_eff = 0.84, zeta = 0.14, omega_n =
    4.2)'
  thesis_value: true
  compute:
    function: successive_peaks
    dataset: results/experiment/free_decay.nc
    variable: phi_full
  tolerance: 0
  tolerance_reason: a record has two positive peaks or it does not
  evidence: dry friction N_eff / omega_n^2 = 2.73 deg per swing stops the 10 deg decay within one swing; the
    linear decay (phi_linear) gives zeta and omega_n (exp_zeta_exp, exp_omega_exp)
  errata: '31'
- id: ch5_predicted_above_measured_40deg
  section: 5.5.2
  figure: '5.31'
  words: 'barrier at -40 deg, N_m = 2.4 rad/s: It is seen that the predicted amplitude in both time history
    record and FFT plot is larger than the measured one (measured 46 deg; a bounded steady response)'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-40'
      restitution: constant
    column: max_pos_deg
    relation: '>'
    than: 46
  tolerance: 0
  tolerance_reason: an inequality; a capsized run has no steady amplitude
  evidence: the thesis's prediction used the measured multi-harmonic wave; roll's uses one harmonic calibrated
    to the free span (errata 28, 29). with the excitation calibrated to the free-response span the predicted
    motion with the barrier capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the
    weaker waves
  errata: '32'
- id: ch5_predicted_above_measured_10deg
  section: 5.5.2
  figure: '5.31'
  words: 'barrier at -10 deg, N_m = 2.4 rad/s: It is seen that the predicted amplitude in both time history
    record and FFT plot is larger than the measured one (measured 22 deg; a bounded steady response)'
  thesis_value: true
  compute:
    function: table_relation
    table: results/tables/experiment_predictions.csv
    row:
      motor_speed_rad_s: '2.4'
      barrier_deg: '-10'
      restitution: constant
    column: max_pos_deg
    relation: '>'
    than: 22
  tolerance: 0
  tolerance_reason: an inequality; a capsized run has no steady amplitude
  evidence: the thesis's prediction used the measured multi-harmonic wave; roll's uses one harmonic calibrated
    to the free span (errata 28, 29). with the excitation calibrated to the free-response span the predicted
    motion with the barrier capsizes or grows (errata 32); results/tables/experiment_sensitivity.csv has the
    weaker waves
  errata: '32'
- id: ch5_fourier_fit
  section: 5.5.2
  figure: '5.30'
  words: It can be seen that Fourier series representation perfectly agrees with the experimental data
  thesis_value: true
  compute:
    function: not_computable
    reason: the measured wave record (Fig. 5.12) and the fitted h_i, Omega_i, epsilon_i are not given; roll
      uses one harmonic calibrated to the free span (errata 28, 29)
  tolerance: 0
  tolerance_reason: a statement
- id: ch5_same_frequency_components
  section: 5.5.2
  figure: '5.32'
  words: both plots reveal multi-periodic response with the same frequency components
  thesis_value: true
  compute:
    function: not_computable
    reason: the measured responses of Figs. 5.31-5.32 are not available
  tolerance: 0
  tolerance_reason: a statement
- id: ch5_wave_two_frequencies
  section: '5.4'
  figure: 5.12(c)
  words: 'N_m = 2.4 rad/s: the free surface wave height is periodic with two major frequencies'
  thesis_value: 2
  compute:
    function: not_computable
    reason: the measured wave record of Fig. 5.12 is not available; the second frequency is not printed (errata
      28)
  tolerance: 0
  tolerance_reason: a count
- id: ch5_wave_three_frequencies
  section: '5.4'
  figure: 5.21(c)
  words: 'N_m = 2.2 rad/s: the wave generates a multiple frequency excitation of the ship model with three
    major frequencies'
  thesis_value: 3
  compute:
    function: not_computable
    reason: the measured wave record of Fig. 5.21 is not available
  tolerance: 0
  tolerance_reason: a count
- id: ch5_sensor_calibration
  section: 5.3.1
  figure: '5.9'
  words: The calibration curve may be described by the following equation phi(deg) = 18 V(V)
  thesis_value: 18
  compute:
    function: not_computable
    reason: the calibration points of Fig. 5.9 are not given
  tolerance: 0.5
  tolerance_reason: half the last digit printed
- id: ch5_gauge_calibration
  section: 5.3.2
  figure: '5.11'
  words: the calibration curve of wave gauge ... eta(mm) = 50.194 V(V) + 327.55 (slope)
  thesis_value: 50.194
  compute:
    function: not_computable
    reason: the calibration points of Fig. 5.11 are not given
  tolerance: 0.0005
  tolerance_reason: half the last digit printed
- id: ch5_flattening_10deg
  section: '5.4'
  figure: 5.13(e), 5.15(e)
  words: 'barrier at -10 deg, N_m = 2.4 rad/s: the model response exhibits flattening at the positive peak
    at an angle less than 20 deg ... for duration less than 0.5 sec'
  thesis_value: 0.5
  compute:
    function: not_computable
    reason: a feature of the measured record of Fig. 5.13(e), which is not available
  tolerance: 0
  tolerance_reason: an upper bound (s)
- id: ch5_stick_slip_46deg
  section: '5.4'
  figure: 5.15(b)
  words: a small velocity jump that occurs at phi = 46 deg is possibly attributed to the stick-slip phenomenon
    between the ship model and the shaft
  thesis_value: 46
  compute:
    function: not_computable
    reason: a feature of the measured phase plot of Fig. 5.15(b), which is not available
  tolerance: 1
  tolerance_reason: read off a measured record (whole degrees)
