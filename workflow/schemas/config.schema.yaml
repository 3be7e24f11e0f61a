$schema: "https://json-schema.org/draft/2020-12/schema"
title: roll workflow configuration
description: >
  Configuration of the roll workflow (replication of Grace 2012). Validated by
  workflow/rules/common.smk before any job is planned; missing optional keys are
  filled with the defaults given here. All quantities are nondimensional (roll
  angle q = phi / phi_c, time tau = omega_n t). Ranges mirror those enforced by
  roll.params.RollParams / Numerics; cross-field rules (qi > -q_capsize,
  transient < periods, 0 <= z0 < q_capsize - qi, ...) are checked right after this
  schema by roll.pipeline.common.check_globals and each stage's check. Every optional
  key has a default; required keys (figures, and per figure kind, thesis, nu, panels,
  a, orbits, H) have none, so forgetting one is an error rather than a silent guess.
  Validated by roll.pipeline.common.validate_config, which adds to draft 2020-12: an
  integer refuses an integer-valued float (21.0), orderedKeys [[lo, hi], ...] asks a
  mapping for lo <= hi, and ordered: true asks a list for increasing values.
type: object
additionalProperties: false
required: [figures]
properties:
  study:
    description: >
      The study this config belongs to (roll.pipeline.config): grace2012, the thesis
      replication (config/config.yaml, the default), or a study of your own, read alone
      from config/studies/<study>.yaml (`--config study=NAME`) or from a --configfile that
      sets it, with its outputs under results/<study>/ (its working directory).
    type: string
    pattern: "^[a-z][a-z0-9_]{0,40}$"
    default: grace2012
  physics:
    description: Coefficients of the roll equation (thesis eq. 3.3) shared by every figure.
    type: object
    additionalProperties: false
    default: {}
    properties:
      zeta:
        description: Linear damping zeta-bar = 2 zeta (thesis eq. 3.3).
        type: number
        minimum: 0
        maximum: 10
        default: 0.01
      gamma:
        description: Quadratic damping coefficient gamma.
        type: number
        minimum: 0
        maximum: 10
        default: 0.005
      c3:
        description: Cubic restoring coefficient C3-bar.
        type: number
        minimum: -100
        maximum: 100
        default: -1.1
      c5:
        description: Quintic restoring coefficient C5-bar.
        type: number
        minimum: -100
        maximum: 100
        default: 0.1
      qi:
        description: Barrier (impact) angle q_i, strictly between -1 and 0 (the barrier stands at q = qi).
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0
        default: -0.4
      q_capsize:
        description: Capsize angle; a trajectory passing q = q_capsize is counted as capsized.
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 1.0
      eqdamp_reading:
        description: "Equivalent-damping model reading: 'pi' for (1-e^2) nu / pi, '2pi' for eq. 4.31's (1-e^2) nu / (2 pi)."
        type: string
        enum: [pi, "2pi"]
        default: pi
      model1_jump:
        description: "model1 velocity jump: 'delta_limit' applies exp(-(1-e)), 'restitution' applies e."
        type: string
        enum: [delta_limit, restitution]
        default: delta_limit
      v_stick:
        description: Impact speed below which a state pressed onto the barrier sticks to it.
        type: number
        minimum: 0
        maximum: 0.01
        default: 1.0e-7
  numerics:
    description: Integration settings shared by every simulation (roll.params.Numerics).
    type: object
    additionalProperties: false
    default: {}
    properties:
      steps_per_period:
        description: RK4 steps per forcing period 2 pi / nu (the time step is T / steps_per_period).
        type: integer
        minimum: 8
        maximum: 65536
        default: 128
      max_events_per_step:
        description: Most switching events handled within one step before the state sticks or the run stops.
        type: integer
        minimum: 4
        maximum: 100000
        default: 256
  basins:
    description: Resolution of the basin-type studies (safe basins, S_f sweeps, integrity charts, convergence).
    type: object
    additionalProperties: false
    default: {}
    properties:
      n: {description: "Grid points per axis of the basin panels (n x n over the grazing orbit).", type: integer, minimum: 3, maximum: 4001, default: 101}
      periods: {description: "Forcing periods after which a point not capsized counts as safe (thesis does not state it).", type: integer, minimum: 1, maximum: 100000, default: 100}
      window: {description: "Trailing stroboscopic samples used to label attractors (>= 2).", type: integer, minimum: 2, maximum: 100000, default: 64}
      max_attractors: {description: "Attractors kept per basin (largest basins first).", type: integer, minimum: 1, maximum: 1000, default: 16}
      threads: {description: "Numba threads of each basin, S_f, integrity-chart and convergence job (1 lets -j jobs run side by side: a job's single-threaded start-up then never idles a core; the SLURM profile sets 2 with set-threads).", type: integer, minimum: 1, maximum: 256, default: 1}
      sf:
        description: S_f(a) sweeps of the stability-fraction figures.
        type: object
        additionalProperties: false
        default: {}
        orderedKeys: [[a_min, a_max], [periods, periods_long]]
        properties:
          n: {description: "Grid points per axis.", type: integer, minimum: 3, maximum: 4001, default: 51}
          periods: {description: "Forcing periods per trajectory.", type: integer, minimum: 1, maximum: 100000, default: 100}
          periods_long: {description: "Forcing periods of the long-run twin of every S_f sweep (dataset <sweep>_N<periods_long>), drawn dashed beside it: the run-length check of the S_f figures (>= periods; null, the default: none; config/config.yaml sets 400).", type: [integer, "null"], minimum: 1, maximum: 100000, default: null}
          a_min: {description: "First amplitude of the a-grid.", type: number, minimum: 0, maximum: 10, default: 0.0}
          a_max: {description: "Last amplitude of the a-grid (>= a_min).", type: number, minimum: 0, maximum: 10, default: 0.3}
          a_step: {description: "Step of the a-grid (> 0).", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.004}
          a_step_long: {description: "Step of the a-grid of the long-run twins (null, the default: a_step; config/config.yaml sets 3 x a_step, so the twins fall on every third amplitude and the default run stays in its budget).", type: [number, "null"], exclusiveMinimum: 0, maximum: 10, default: null}
          chunks: {description: "Jobs each sweep is split into (chunking never changes the data).", type: integer, minimum: 1, maximum: 10000, default: 2}
      map:
        description: Integrity charts S_f(nu, a) behind the stability boundaries (Fig. 4.31).
        type: object
        additionalProperties: false
        default: {}
        orderedKeys: [[nu_min, nu_max], [a_min, a_max]]
        properties:
          n: {description: "Grid points per axis.", type: integer, minimum: 3, maximum: 4001, default: 21}
          periods: {description: "Forcing periods per trajectory.", type: integer, minimum: 1, maximum: 100000, default: 100}
          nu_min: {description: "First nu of the grid (> 0).", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.6}
          nu_max: {description: "Last nu of the grid.", type: number, exclusiveMinimum: 0, maximum: 10, default: 1.4}
          nu_step: {description: "Step of the nu-grid (> 0).", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.02}
          a_min: {description: "First amplitude.", type: number, minimum: 0, maximum: 10, default: 0.0}
          a_max: {description: "Last amplitude.", type: number, minimum: 0, maximum: 10, default: 0.3}
          a_step: {description: "Step of the a-grid (> 0).", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.008}
          chunks: {description: "Jobs each chart is split into (in nu).", type: integer, minimum: 1, maximum: 10000, default: 4}
      convergence:
        description: Convergence study of S_f (results/figures/extra_basin_convergence.png).
        type: object
        additionalProperties: false
        default: {}
        properties:
          cases:
            description: Representative cases.
            type: array
            default: [{model: elastic, nu: 0.88, a: 0.12, e: 1.0}, {model: model2, nu: 0.88, a: 0.16, e: 0.8}]
            items:
              type: object
              additionalProperties: false
              required: [model, nu, a, e]
              properties:
                model: {$ref: "#/$defs/model"}
                nu: {description: "Frequency ratio.", type: number, exclusiveMinimum: 0, maximum: 10}
                a: {description: "Amplitude.", type: number, minimum: 0, maximum: 10}
                e: {$ref: "#/$defs/restitution"}
          base_n: {description: "Grid size of the periods and steps curves.", type: integer, minimum: 3, maximum: 4001, default: 51}
          base_periods: {description: "Periods of the grid and steps curves.", type: integer, minimum: 1, maximum: 100000, default: 100}
          periods: {description: "Run lengths compared.", type: array, items: {type: integer, minimum: 1, maximum: 100000}, minItems: 1, default: [20, 50, 100, 200, 400]}
          n: {description: "Grid sizes compared.", type: array, items: {type: integer, minimum: 3, maximum: 4001}, minItems: 1, default: [51, 101, 201]}
          steps_per_period: {description: "Steps per period compared.", type: array, items: {type: integer, minimum: 8, maximum: 65536}, minItems: 1, default: [64, 128, 256]}
  experiment:
    description: >
      Chapter 5 (thesis Secs. 5.2-5.5): identification of the ship model, the dimensional
      roll model eqs. 5.12-5.17 with dry friction and the barrier, and its predictions of the
      experiment (roll.experiment.study, roll.experiment.model; config layer roll.pipeline.experiment). SI units, angles in
      degrees. Cross-field rules (transient < periods, figure motor speeds and barriers among
      those simulated, model ranges) are checked by roll.pipeline.experiment.check_block.
      Without this section no chapter-5 target is built.
    type: object
    additionalProperties: false
    properties:
      model:
        description: Coefficients of eq. 5.12 and the impact law (defaults are the thesis's identified values).
        type: object
        additionalProperties: false
        default: {}
        properties:
          omega_n: {description: "Natural frequency omega_n (rad/s; thesis 4.2 from the free decay).", type: number, exclusiveMinimum: 0, maximum: 100, default: 4.2}
          zeta: {description: "Linear damping ratio zeta (thesis 0.14).", type: number, minimum: 0, maximum: 10, default: 0.14}
          a: {description: "Quadratic damping coefficient a of a phi'|phi'| (1/rad; thesis 0.05).", type: number, minimum: 0, maximum: 100, default: 0.05}
          n_eff: {description: "Effective dry-friction moment per unit inertia N_eff (s^-2; thesis 0.84).", type: number, minimum: 0, maximum: 1000, default: 0.84}
          c3: {description: "Cubic restoring coefficient C3 (s^-2; thesis -10.421, eq. 5.22).", type: number, minimum: -1000, maximum: 1000, default: -10.421}
          c5: {description: "Quintic restoring coefficient C5 (s^-2; thesis 0.87, eq. 5.22).", type: number, minimum: -1000, maximum: 1000, default: 0.87}
          e: {description: "Constant coefficient of restitution (thesis 0.73, Sec. 5.5.1.3).", type: number, exclusiveMinimum: 0, maximum: 1, default: 0.73}
          c1: {description: "c1 of the velocity-dependent law e = exp(c1 |v| + c2 v^2), v in rad/s (eq. 5.23, Fig. 5.29: -0.209).", type: number, minimum: -100, maximum: 0, default: -0.209}
          c2: {description: "c2 of eq. 5.23 (Fig. 5.29: -0.0296).", type: number, minimum: -100, maximum: 0, default: -0.0296}
          phi_capsize_deg: {description: "Capsize angle (deg); a run passing +-phi_c stops as capsized (thesis 82).", type: number, exclusiveMinimum: 0, maximum: 180, default: 82.0}
          v_stick: {description: "Rebound speed (rad/s) below which accumulating impacts end in sticking to the barrier.", type: number, minimum: 0, maximum: 0.1, default: 1.0e-6}
          formulation: {description: "'model2' (as Model 2 of chapter 4): eq. 5.17 in the Ivanov coordinates (S, V); 'rk' (as R.K.): (phi, phi') with the impact map phi' -> -e phi' (same physics).", type: string, enum: [model2, rk], default: model2}
      readings:
        description: >
          Readings of the model predicted beside `model` (the default reading, named
          "identified"): each sets some model keys (no defaults: the others are those of
          `model`) and gets its own wave-amplitude calibration and prediction runs
          (results/experiment/readings/<name>/), the predictions table columns
          <column>_<name> and, where a reduction figure names it, its markers there.
          Errata 24 and 32: stopwatch_wn = Sec. 5.2.2's omega_n = 4.83 rad/s with the printed C3, C5.
        type: object
        default: {}
        propertyNames:
          pattern: "^[a-z][a-z0-9_]*$"
          not: {const: identified}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [model]
          properties:
            label: {description: "Words naming the reading in legends (its model keys are added).", type: string, minLength: 1, maxLength: 60}
            model:
              description: Model keys of this reading (ranges as in `model`).
              type: object
              additionalProperties: false
              minProperties: 1
              properties:
                omega_n: {type: number, exclusiveMinimum: 0, maximum: 100}
                zeta: {type: number, minimum: 0, maximum: 10}
                a: {type: number, minimum: 0, maximum: 100}
                n_eff: {type: number, minimum: 0, maximum: 1000}
                c3: {type: number, minimum: -1000, maximum: 1000}
                c5: {type: number, minimum: -1000, maximum: 1000}
                e: {type: number, exclusiveMinimum: 0, maximum: 1}
                c1: {type: number, minimum: -100, maximum: 0}
                c2: {type: number, minimum: -100, maximum: 0}
                phi_capsize_deg: {type: number, exclusiveMinimum: 0, maximum: 180}
      excitation:
        description: Wave moment of eqs. 5.13-5.15; principal wave frequency 2 N_m.
        type: object
        additionalProperties: false
        default: {}
        properties:
          alpha0: {description: "Effective wave slope coefficient alpha0 (not given by the thesis; only alpha0 eta is calibrated).", type: number, exclusiveMinimum: 0, maximum: 10, default: 1.0}
          g: {description: "Gravitational acceleration (m/s^2) in lambda = 2 pi g / Omega^2 (eq. 5.14).", type: number, exclusiveMinimum: 0, maximum: 100, default: 9.81}
          ramp_periods: {description: "Principal wave periods over which the waves build up from calm water (smooth (1 - cos) ramp; 0: none).", type: number, minimum: 0, maximum: 100000, default: 10.0}
          components:
            description: Harmonics of the wave, Omega_i = factor 2 N_m, eta_i = ratio eta, phase eps_i (rad); default the principal alone.
            type: array
            minItems: 1
            maxItems: 32
            default: [{factor: 1.0, ratio: 1.0, phase: 0.0}]
            items:
              type: object
              additionalProperties: false
              required: [factor, ratio]
              properties:
                factor: {description: "Frequency as a multiple of the principal wave frequency 2 N_m.", type: number, exclusiveMinimum: 0, maximum: 100}
                ratio: {description: "Wave amplitude relative to the principal one.", type: number, minimum: 0, maximum: 100}
                phase: {description: "Phase eps_i (rad).", type: number, minimum: -10, maximum: 10, default: 0.0}
      calibration:
        description: Calibration of the principal wave amplitude to the reported free response (Sec. 5.4).
        type: object
        additionalProperties: false
        default: {}
        properties:
          motor_speed: {description: "Wave-maker motor speed N_m (rad/s) of the calibration (thesis 2.4).", type: number, exclusiveMinimum: 0, maximum: 100, default: 2.4}
          span_deg: {description: "Reported free-response range [min, max] (deg); its span max - min is matched.", type: array, items: {type: number, minimum: -180, maximum: 180}, minItems: 2, maxItems: 2, ordered: true, default: [-54.0, 58.0]}
          eta_max: {description: "Largest wave amplitude scanned (m).", type: number, exclusiveMinimum: 0, maximum: 100, default: 2.0}
          n_scan: {description: "Amplitudes scanned in (0, eta_max] before Brent refines the bracket.", type: integer, minimum: 2, maximum: 10000, default: 24}
          periods: {description: "Principal wave periods per calibration run.", type: integer, minimum: 2, maximum: 1000000, default: 80}
          transient: {description: "Periods discarded before the steady extremes (< periods).", type: integer, minimum: 0, maximum: 1000000, default: 40}
      simulation:
        description: Prediction runs (Figs. 5.13-5.26, 5.29), all from rest.
        type: object
        additionalProperties: false
        default: {}
        properties:
          periods: {description: "Principal wave periods simulated.", type: integer, minimum: 2, maximum: 1000000, default: 120}
          transient: {description: "Periods discarded before the steady window (< periods).", type: integer, minimum: 0, maximum: 1000000, default: 60}
          steps_per_period: {description: "RK4 steps per principal wave period.", type: integer, minimum: 8, maximum: 65536, default: 128}
          phi0_deg: {description: "Initial roll angle (deg), at rest.", type: number, minimum: -80, maximum: 80, default: 0.0}
          max_events: {description: "Most switching events in one step before sticking (pressed) or stopping the run.", type: integer, minimum: 4, maximum: 100000, default: 256}
      motor_speeds:
        description: Wave-maker motor speeds N_m simulated (rad/s; thesis 2.2, 2.4, 2.8).
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 1
        default: [2.2, 2.4, 2.8]
      barriers_deg:
        description: Barrier angles phi_i (deg, negative; thesis -40, -30, -20, -10).
        type: array
        items: {type: number, exclusiveMinimum: -180, exclusiveMaximum: 0}
        minItems: 1
        default: [-40.0, -30.0, -20.0, -10.0]
      sensitivity:
        description: Predictions at reduced wave amplitudes (results/tables/experiment_sensitivity.csv, Fig. 5.26 (b)).
        type: object
        additionalProperties: false
        default: {}
        properties:
          motor_speed: {description: "Motor speed N_m (rad/s).", type: number, exclusiveMinimum: 0, maximum: 100, default: 2.4}
          scales: {description: "Wave amplitudes as fractions of the calibrated one.", type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 1, default: [0.3, 0.5, 0.7, 0.9]}
      free_decay:
        description: Free vibration test of Sec. 5.5.1.1 (Fig. 5.28).
        type: object
        additionalProperties: false
        default: {}
        properties:
          phi0_deg: {description: "Initial roll angle (deg; thesis 10).", type: number, exclusiveMinimum: 0, maximum: 80, default: 10.0}
          duration_s: {description: "Record length (s).", type: number, exclusiveMinimum: 0, maximum: 100000, default: 8.0}
          dt_s: {description: "Time step and sampling interval (s).", type: number, minimum: 0.0002, maximum: 1, default: 0.005}
      morlet:
        description: Morlet scalograms of Fig. 5.20 (MATLAB cwt(x, 1:128, 'morl')).
        type: object
        additionalProperties: false
        default: {}
        properties:
          dt_s: {description: "Sampling interval (s) the records are resampled at (scales are in samples).", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.02}
          scales: {description: "First and last integer scale.", type: array, items: {type: integer, minimum: 1, maximum: 4096}, minItems: 2, maxItems: 2, ordered: true, default: [1, 128]}
      figures:
        description: >
          Chapter-5 figures, keyed by figure id (fig5_13 = thesis Fig. 5.13); every id needs a
          caption file workflow/report/<id>.rst.
        type: object
        default: {}
        propertyNames:
          pattern: "^fig5_[0-9]+[a-z]?$"
        additionalProperties:
          $ref: "#/$defs/experiment_figure"
  eqdamp:
    description: >
      Equivalent viscous damping study of thesis Sec. 4.5 (roll.eqdamp.study,
      workflow/rules/eqdamp.smk): rk, Model 2 and eqdamp compared under both readings
      of the equivalent damping ((1-e^2) nu / pi and eq. 4.31's (1-e^2) nu / (2 pi)),
      the energy error of eqs. 4.33-4.34 (as printed and as a relative RMS error, whole
      record and steady state), error surfaces over (q_i, nu, e), the sensitivity of
      the three quoted errors, and Figs. 4.36-4.54. The physics coefficients (zeta,
      gamma, c3, c5, q_capsize, v_stick) and numerics come from the physics and
      numerics sections; q_i, nu, a, e are this section's. Absent: no eqdamp targets.
      Cross-field rules (transient < periods, n_per_period divides
      numerics.steps_per_period, runs named by figures exist, ...) are checked by
      roll.pipeline.eqdamp.check_block.
    type: object
    additionalProperties: false
    required: [runs, figures]
    properties:
      z0:
        description: Initial Zhuravlev coordinate z0 = q0 - q_i of every run (thesis z_o = 0.01).
        type: number
        minimum: 0
        maximum: 2
        default: 0.01
      dz0:
        description: Initial velocity z0' = q0' of every run (thesis z_o' = 0.01).
        type: number
        minimum: -10
        maximum: 10
        default: 0.01
      n_per_period:
        description: >
          Error samples n per forcing period, tau_i = i (2 pi / nu) / n (eq. 4.33); must
          divide numerics.steps_per_period.
        type: integer
        minimum: 1
        maximum: 65536
        default: 32
      periods:
        description: Forcing periods of each comparison run and of the nominal quoted errors.
        type: integer
        minimum: 2
        maximum: 1000000
        default: 600
      transient:
        description: Forcing periods before the steady state (0 <= transient < periods).
        type: integer
        minimum: 0
        maximum: 1000000
        default: 300
      window_periods:
        description: Length in forcing periods of the start / end windows drawn (at most periods - transient).
        type: integer
        minimum: 1
        maximum: 1000000
        default: 40
      zeta_check:
        description: Grid of the check of eqs. 4.28-4.29 against a numerical energy balance (results/eqdamp/zeta_eq_check.nc).
        type: object
        additionalProperties: false
        default: {}
        properties:
          e:
            description: Coefficients of restitution, each in (0, 1].
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 1}
            default: [0.5, 0.7, 0.9, 0.99, 0.998]
          eps:
            description: Values of epsilon = phi_i / phi_A, each in (-1, 1).
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 1}
            default: [-0.9, -0.75, -0.5, -0.3, -0.1, 0.0, 0.1, 0.3, 0.5]
      runs:
        description: Comparison runs (Figs. 4.36-4.46), keyed by name; each integrates rk, Model 2 and eqdamp (both readings).
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [qi, nu, a, e]
          properties:
            qi:
              description: Barrier angle q_i, in (-1, 0).
              type: number
              exclusiveMinimum: -1
              exclusiveMaximum: 0
            nu:
              description: Excitation frequency ratio nu, in (0, 10].
              type: number
              exclusiveMinimum: 0
              maximum: 10
            a:
              description: Excitation amplitude a, in [0, 10].
              type: number
              minimum: 0
              maximum: 10
            e:
              description: Coefficient of restitution e, in (0, 1].
              type: number
              exclusiveMinimum: 0
              maximum: 1
      surfaces:
        description: Error surfaces over (q_i, nu, e), one NetCDF per e range (results/eqdamp/surface_<range>.nc).
        type: object
        additionalProperties: false
        default: {}
        orderedKeys: [[nu_min, nu_max]]
        properties:
          qi:
            description: Barrier angles q_i, each in (-1, 0) (one surface figure per value).
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0}
            default: [-0.1, -0.2, -0.3, -0.4]
          a:
            description: Excitation amplitude used with each q_i (same length; the thesis uses 0.06 at q_i = -0.4).
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 10}
            default: [0.08, 0.08, 0.08, 0.06]
          nu_min:
            description: Smallest excitation frequency ratio, in (0, 10].
            type: number
            exclusiveMinimum: 0
            maximum: 10
            default: 0.6
          nu_max:
            description: Largest excitation frequency ratio (>= nu_min), at most 10.
            type: number
            exclusiveMinimum: 0
            maximum: 10
            default: 1.4
          nu_step:
            description: Step of the nu grid, in (0, 10].
            type: number
            exclusiveMinimum: 0
            maximum: 10
            default: 0.05
          e_ranges:
            description: "Ranges of e, keyed by name: [e_min, e_max] within (0, 1] (the thesis uses [0.9, 1] and [0.99, 1])."
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[A-Za-z0-9]+$"}
            additionalProperties:
              type: array
              minItems: 2
              maxItems: 2
              ordered: true
              items: {type: number, exclusiveMinimum: 0, maximum: 1}
            default: {wide: [0.9, 1.0], narrow: [0.99, 1.0]}
          n_e:
            description: Number of evenly spaced e values per range (>= 1).
            type: integer
            minimum: 1
            maximum: 10000
            default: 11
          periods:
            description: Forcing periods integrated at each grid point (>= 2).
            type: integer
            minimum: 2
            maximum: 1000000
            default: 400
          transient:
            description: Forcing periods before the steady state at each grid point (< periods).
            type: integer
            minimum: 0
            maximum: 1000000
            default: 200
      sensitivity:
        description: The three errors quoted by the thesis against initial condition, record length and n (results/eqdamp/sensitivity.nc and the table).
        type: object
        additionalProperties: false
        default: {}
        properties:
          quoted:
            description: The quoted errors, keyed by name; each names a run, the record part the thesis means and its value.
            type: object
            minProperties: 1
            additionalProperties:
              type: object
              additionalProperties: false
              required: [run, window, thesis_percent]
              properties:
                run:
                  description: Name of an entry of eqdamp.runs.
                  type: string
                window:
                  description: "'whole' (whole record) or 'steady' (after the transient)."
                  type: string
                  enum: [whole, steady]
                thesis_percent:
                  description: The error the thesis quotes, in percent (>= 0).
                  type: number
                  minimum: 0
                  maximum: 100000
            default:
              e0998: {run: qi02_e0998, window: whole, thesis_percent: 0.54}
              e0995: {run: qi02_e0995, window: steady, thesis_percent: 75.3}
              qi03_e0900: {run: qi03_e0900, window: steady, thesis_percent: 50.4}
          record_periods:
            description: Record lengths in forcing periods (each >= 2); the steady state keeps the nominal transient fraction.
            type: array
            minItems: 1
            items: {type: integer, minimum: 2, maximum: 1000000}
            default: [10, 20, 50, 100, 200, 600, 1000]
          n_per_period:
            description: Samples per forcing period tried (each divides numerics.steps_per_period).
            type: array
            minItems: 1
            items: {type: integer, minimum: 1, maximum: 65536}
            default: [1, 4, 16, 32, 128]
          z0:
            description: Initial z0 values tried (each >= 0).
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 2}
            default: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
          dz0:
            description: Initial z0' values tried (each in [-10, 10]).
            type: array
            minItems: 1
            items: {type: number, minimum: -10, maximum: 10}
            default: [-0.05, -0.01, 0.0, 0.01, 0.02, 0.05]
      figures:
        description: Figures of Sec. 4.5, keyed by figure id (caption in workflow/report/<id>.rst).
        type: object
        minProperties: 1
        propertyNames:
          pattern: "^[A-Za-z][A-Za-z0-9_]{0,60}$"
        additionalProperties:
          $ref: "#/$defs/eqdamp_figure"
  bifurcation:
    description: >
      Bifurcation diagrams with regime classification (roll.mapping.bifurcation,
      roll.analysis.classify, workflow/rules/bifurcation.smk): for every value of a (or nu) the
      same seeded, space-filling sample of initial conditions inside the grazing orbit
      is settled adaptively and classified (rollover, period-k with impacts per k
      periods, modulated, chaotic by the largest Lyapunov exponent, 0-1 test beside
      it), giving thesis Figs. 3.10, 3.16, 3.22, 3.25, 4.12, 4.14, 4.16, 4.23, 4.26,
      4.29; and results/tables/regimes.csv, every regime thesis sections 3.4.1, 4.2.2
      and 4.3.2 name in words, checked. The physics coefficients and numerics come
      from the physics and numerics sections. Absent: no bifurcation targets.
      Cross-field rules (start <= stop, every sweep value a valid parameter, the
      classifier's chunk >= window + k_max, ...) are checked by
      roll.pipeline.sweeps.check_block.
    type: object
    additionalProperties: false
    required: [diagrams]
    properties:
      n_ic:
        description: Initial conditions per sweep value (a Halton sample of the grazing orbit with a seeded shift).
        type: integer
        minimum: 1
        maximum: 100000
        default: 32
      seed:
        description: Seed of the shift of the initial-condition sample.
        type: integer
        minimum: 0
        maximum: 4294967295
        default: 0
      n_samples:
        description: Stroboscopic samples q(kT) kept per trajectory (from the end of the final run; at most classifier.lyap_periods + 1).
        type: integer
        minimum: 1
        maximum: 100000
        default: 64
      threads:
        description: Numba threads of each sweep job (the diagrams are independent jobs, so 1 lets -j jobs run side by side).
        type: integer
        minimum: 1
        maximum: 256
        default: 1
      classifier:
        $ref: "#/$defs/classifier_settings"
      table:
        description: The regime table results/tables/regimes.csv (roll.replication.regime_table).
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_ic:
            description: Grazing-orbit initial conditions classified per claim, beside the thesis's own initial condition.
            type: integer
            minimum: 1
            maximum: 100000
            default: 32
          seed:
            description: Seed of the shift of that sample.
            type: integer
            minimum: 0
            maximum: 4294967295
            default: 0
      diagrams:
        description: >
          Bifurcation diagrams to draw, keyed by figure id (fig<chapter>_<number>); each
          needs a caption file workflow/report/<id>.rst and gives results/figures/<id>.png.
        type: object
        propertyNames:
          pattern: "^[A-Za-z][A-Za-z0-9_]{0,60}$"
        additionalProperties:
          $ref: "#/$defs/bifurcation_diagram"
  integrity:
    description: >
      Beyond the thesis's S_f (issue 18; roll.mapping.attractor_basins, continuation,
      profiles, integrity, fractal, integrity_study; workflow/rules/integrity.smk): every
      grid point labelled by the attractor it reaches (periodic by period and impacts per
      period, chaotic by a positive Lyapunov exponent, capsize as the attractor at
      infinity), the attractors continued over a (and over nu) by seeding and matching,
      and the dynamical integrity measures GIM, IIM, LIM and IF (Soliman & Thompson 1989,
      Rega & Lenci 2005) with the Dover cliff, the uncertainty exponent and the basin
      entropy of each safe basin; run-length and grid-resolution studies. Absent: no
      integrity targets.
    type: object
    additionalProperties: false
    properties:
      threads:
        description: Numba threads of each job.
        type: integer
        minimum: 1
        maximum: 256
        default: 1
      n:
        description: Grid points per axis of the basin grid over the grazing orbit.
        type: integer
        minimum: 5
        maximum: 4001
        default: 51
      periods:
        description: The thesis's capsize horizon N (forcing periods) at which S_f is read.
        type: integer
        minimum: 1
        maximum: 1000000
        default: 100
      settle:
        description: Further forcing periods before the attractors are read (and after which GIM, IIM, LIM are measured).
        type: integer
        minimum: 0
        maximum: 1000000
        default: 100
      window:
        description: Trailing stroboscopic samples for the attractor labels (at most periods + settle + 1, at most 65).
        type: integer
        minimum: 2
        maximum: 65
        default: 64
      radii:
        description: IIM opening disk radii in the (z0, z0') plane (nondimensional); state several to show the dependence.
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        default: [0.02, 0.05]
      match_distance:
        description: Largest point-set distance at which an attractor at the next parameter value continues one at the previous.
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
      check_doubling:
        description: Continue every safe trajectory for another periods + settle and report the fraction of labels that change.
        type: boolean
        default: true
      entropy_box:
        description: Box size (grid cells per side) of the basin entropy.
        type: integer
        minimum: 2
        maximum: 100
        default: 5
      profiles:
        description: Continuations over a, one per (model, e) and nu.
        type: object
        additionalProperties: false
        required: [models, nu]
        orderedKeys: [[a_min, a_max]]
        properties:
          models:
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [model]
              properties:
                model: {$ref: "#/$defs/model"}
                e: {$ref: "#/$defs/restitution"}
          nu:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 10}
          a_min: {type: number, minimum: 0, maximum: 10, default: 0.0}
          a_max: {type: number, minimum: 0, maximum: 10, default: 0.3}
          a_step: {type: number, exclusiveMinimum: 0, maximum: 10, default: 0.01}
      nu_sweeps:
        description: Continuations over nu at a fixed a (e.g. a = 0.08, the case of thesis Fig. 3.24).
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [a, nu_min, nu_max, nu_step]
          orderedKeys: [[nu_min, nu_max]]
          properties:
            model: {$ref: "#/$defs/model"}
            e: {$ref: "#/$defs/restitution"}
            a: {type: number, minimum: 0, maximum: 10}
            nu_min: {type: number, exclusiveMinimum: 0, maximum: 10}
            nu_max: {type: number, exclusiveMinimum: 0, maximum: 10}
            nu_step: {type: number, exclusiveMinimum: 0, maximum: 10}
      run_length:
        description: S_f, the attractors and the integrity measures at several run lengths N (labels converged when they do not change).
        type: object
        additionalProperties: false
        required: [nu, a, periods]
        properties:
          model: {$ref: "#/$defs/model"}
          e: {$ref: "#/$defs/restitution"}
          nu: {type: number, exclusiveMinimum: 0, maximum: 10}
          a:
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 10}
          periods:
            type: array
            minItems: 2
            items: {type: integer, minimum: 1, maximum: 1000000}
      resolution:
        description: GIM, IIM and LIM on several grid sizes n.
        type: object
        additionalProperties: false
        required: [nu, a, n]
        properties:
          model: {$ref: "#/$defs/model"}
          e: {$ref: "#/$defs/restitution"}
          nu: {type: number, exclusiveMinimum: 0, maximum: 10}
          a:
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 10}
          n:
            type: array
            minItems: 2
            items: {type: integer, minimum: 5, maximum: 4001}
      figures:
        description: Figures of the stage keyed by id, each with a caption file workflow/report/<id>.rst.
        type: object
        default: {}
        propertyNames:
          pattern: "^[A-Za-z][A-Za-z0-9_.]{0,60}$"
        additionalProperties:
          $ref: "#/$defs/integrity_figure"
  random_seas:
    description: >
      Beyond the thesis (issue 20, its For Future Research; roll.mapping.capsize_sweep,
      roll.mapping.capsize_probability; workflow/rules/random_seas.smk): Monte Carlo
      capsize probability in an irregular beam sea (JONSWAP-shaped S_F) and under
      Poisson ice impulses for every impact model, with Wilson intervals, survival
      curves and capsize rates; sweeps against sigma_F, the ice rate and mean |J|, the
      models at e = 0.8 and 1, the equivalent-damping question of Sec. 4.5 over e; the
      forcing sample against its target; Monte Carlo against stochastic averaging.
      Absent: no random-seas targets.
    type: object
    additionalProperties: false
    properties:
      threads:
        description: Numba threads of each sweep job.
        type: integer
        minimum: 1
        maximum: 256
        default: 1
      chunks:
        description: >
          Trajectory chunks per sweep (SLURM fan-out): 1 runs each sweep in one job
          (rule random_seas_sweep); k > 1 runs k jobs (random_seas_sweep_chunk) and a gather
          (random_seas_gather) whose result equals the one-job run bit for bit.
        type: integer
        minimum: 1
        maximum: 10000
        default: 1
      seed:
        description: Seed of every point (trajectory i draws sea, ice and start from child i).
        type: integer
        minimum: 0
        maximum: 9223372036854775807
        default: 20122012
      n:
        description: Realisations (trajectories) per point.
        type: integer
        minimum: 1
        maximum: 10000000
        default: 10000
      periods:
        description: Exposure in peak periods T_p = 2 pi / nu_p.
        type: integer
        minimum: 1
        maximum: 100000
        default: 50
      start:
        description: Initial states, upright at rest or uniform in the calm-water safe basin.
        type: string
        enum: [rest, basin]
        default: rest
      n_components:
        description: Random-phase components per realisation.
        type: integer
        minimum: 8
        maximum: 65536
        default: 256
      level:
        description: Confidence level of the intervals.
        type: number
        minimum: 0.5
        maximum: 0.9999
        default: 0.95
      spectrum: {$ref: "#/$defs/sea_spectrum", default: {}}
      model:
        description: The model of the sea and ice sweeps.
        type: object
        additionalProperties: false
        default: {}
        properties:
          model: {$ref: "#/$defs/model", default: model2}
          e: {$ref: "#/$defs/restitution", default: 0.8}
      ice:
        description: Poisson ice impulses (jumps of q' by J), rate per peak period.
        type: object
        additionalProperties: false
        default: {}
        properties:
          rate: {description: "Arrivals per peak period (lambda).", type: number, minimum: 0, maximum: 1000, default: 0.5}
          mean: {description: "Mean |J|.", type: number, exclusiveMinimum: 0, maximum: 10, default: 0.1}
          distribution: {type: string, enum: [exponential, lognormal, constant], default: exponential}
          sign: {type: string, enum: [positive, negative, both], default: both}
      sweeps:
        description: The sweeps (each one NetCDF with a point dimension).
        type: object
        additionalProperties: false
        default: {}
        properties:
          sigma:
            description: P against sigma_F, one sweep per nu_p (model and e of random_seas.model).
            type: object
            additionalProperties: false
            required: [nu_p, sigma_f]
            properties:
              nu_p:
                type: array
                minItems: 1
                items: {type: number, minimum: 0.1, maximum: 5}
              sigma_f:
                type: array
                minItems: 1
                ordered: true
                items: {type: number, minimum: 0, maximum: 10}
          ice_rate:
            description: P against the ice rate lambda (calm sea; on_sea adds the same on the sea).
            type: object
            additionalProperties: false
            required: [rate]
            properties:
              rate:
                type: array
                minItems: 1
                ordered: true
                items: {type: number, minimum: 0, maximum: 1000}
              on_sea: {type: boolean, default: false}
          ice_mean:
            description: P against the mean |J| (calm sea; on_sea adds the same on the sea).
            type: object
            additionalProperties: false
            required: [mean]
            properties:
              mean:
                type: array
                minItems: 1
                ordered: true
                items: {type: number, exclusiveMinimum: 0, maximum: 10}
              on_sea: {type: boolean, default: false}
          models:
            description: Every model on the sea at each e (elastic at e = 1 only).
            type: object
            additionalProperties: false
            required: [models, e]
            properties:
              models:
                type: array
                minItems: 1
                items: {$ref: "#/$defs/model"}
              e:
                type: array
                minItems: 1
                items: {$ref: "#/$defs/restitution"}
          eqdamp:
            description: The equivalent-damping question (Sec. 4.5) over e; the figure adds the models sweeps' points.
            type: object
            additionalProperties: false
            required: [e]
            properties:
              models:
                type: array
                minItems: 1
                items: {$ref: "#/$defs/model"}
                default: [eqdamp, model2, rk]
              e:
                type: array
                minItems: 1
                ordered: true
                items: {$ref: "#/$defs/restitution"}
      forcing:
        description: The forcing sample (a record and the Welch spectrum against S_F).
        type: object
        additionalProperties: false
        default: {}
        properties:
          records: {type: integer, minimum: 1, maximum: 100000, default: 64}
          periods: {type: integer, minimum: 1, maximum: 100000, default: 200}
          segment_periods: {type: integer, minimum: 1, maximum: 100000, default: 32}
      first_passage:
        description: >
          Monte Carlo mean first-passage time against stochastic averaging
          (roll.mapping.first_passage); null: not run.
        type: [object, "null"]
        additionalProperties: false
        required: [spectrum, n, max_periods]
        properties:
          spectrum: {$ref: "#/$defs/sea_spectrum"}
          zeta: {type: number, minimum: 0, maximum: 10, default: 0.02}
          qi: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0, default: -0.4}
          restitution:
            type: array
            minItems: 1
            items: {$ref: "#/$defs/restitution"}
            default: [1.0, 0.95]
          n: {type: integer, minimum: 1, maximum: 10000000}
          max_periods: {type: integer, minimum: 1, maximum: 1000000}
          seed: {type: integer, minimum: 0, maximum: 9223372036854775807, default: 20122012}
          steps_per_period:
            description: RK4 steps per peak period of this job (the weakly damped runs are long; the band needs >= ~56).
            type: integer
            minimum: 8
            maximum: 4096
            default: 64
          n_components: {description: Least number of sea components., type: integer, minimum: 8, maximum: 65536, default: 512}
      figures:
        description: Figures of the stage keyed by id, each with a caption file workflow/report/<id>.rst.
        type: object
        default: {}
        propertyNames:
          pattern: "^[A-Za-z][A-Za-z0-9_.]{0,60}$"
        additionalProperties:
          $ref: "#/$defs/random_seas_figure"
  responses:
    description: >
      Response rows (figures of kinds time_history, fft, phase, poincare, combined;
      roll.mapping.records): each row's initial condition is classified with these
      settings and its record of `periods` forcing periods starts at the
      classifier's settling time, so that time history, spectrum, phase portrait and
      Poincare map show the regime the row title names (with the periods
      discarded). Searched panels use panel_search.classifier; overlays are
      recorded from the initial condition.
    type: object
    additionalProperties: false
    default: {}
    properties:
      classifier:
        $ref: "#/$defs/classifier_settings"
  panel_search:
    description: >
      Reproducible search for the initial condition of a response panel that names a
      target regime instead of (z0, z0') (roll.mapping.search): the seeded grazing-orbit
      sample of the bifurcation diagrams is classified and the first candidate, in
      sample order, with the target regime is drawn; where none has it the figure and
      its caption say so and the first bounded candidate is shown.
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_ic:
        description: Candidates classified per searched panel (a Halton sample of the grazing orbit with a seeded shift).
        type: integer
        minimum: 1
        maximum: 100000
        default: 48
      seed:
        description: Seed of the shift of the candidate sample.
        type: integer
        minimum: 0
        maximum: 4294967295
        default: 0
      threads:
        description: Numba threads of each search job.
        type: integer
        minimum: 1
        maximum: 256
        default: 1
      classifier:
        $ref: "#/$defs/classifier_settings"
  figures:
    description: >
      Figures to build, keyed by figure id (the thesis study: fig<chapter>_<number>, e.g.
      fig3_05 for thesis Fig. 3.5, each with a caption file workflow/report/<id>.rst; a
      study of your own: any id, a default caption where no file exists). Each entry
      names its kind and parameters. Targets of rule all are derived from here.
    type: object
    minProperties: 1
    propertyNames:
      pattern: "^[A-Za-z][A-Za-z0-9_]{0,60}$"
    additionalProperties:
      $ref: "#/$defs/figure"

$defs:
  classifier_settings:
    description: Settings of roll.analysis.classify.ClassifySettings (defaults are the library's); periods are forcing periods.
    type: object
    additionalProperties: false
    default: {}
    properties:
      k_max:
        description: Largest period k tested.
        type: integer
        minimum: 1
        maximum: 256
        default: 32
      window:
        description: Stroboscopic samples over which x_j = x_{j-k} must hold.
        type: integer
        minimum: 4
        maximum: 100000
        default: 64
      settle_min:
        description: Bulk transient from the initial condition before any test (>= window + k_max).
        type: integer
        minimum: 1
        maximum: 10000000
        default: 200
      chunk:
        description: Periods per adaptive-settling chunk, also the baseline of the measured contraction (>= window + k_max).
        type: integer
        minimum: 2
        maximum: 1000000
        default: 100
      settle_max:
        description: Bound on the periods from the initial condition to the final run (adaptive settling stops earlier when the samples stop converging).
        type: integer
        minimum: 1
        maximum: 10000000
        default: 3000
      conv_tol:
        description: Converged when a recurrence residual d_k is below conv_tol x attractor size.
        type: number
        exclusiveMinimum: 0
        maximum: 0.001
        default: 1.0e-9
      loose_tol:
        description: A contracting residual below loose_tol x size passes the period test (>= conv_tol).
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.001
      min_contraction:
        description: Decay rate per period below which a residual does not count as contracting (periodic orbits here contract at 0.03-0.11).
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.002
      transient_tol:
        description: Residuals above transient_tol x size are the set's own size, never a decaying transient (>= loose_tol).
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.05
      size_floor:
        description: Smallest attractor size used to scale tolerances (the unforced equilibrium has size 0).
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.001
      plateau_chunks:
        description: Successive chunks without convergence that end adaptive settling.
        type: integer
        minimum: 1
        maximum: 1000
        default: 2
      max_rounds:
        description: Rounds of settling and final run (slow convergence, chaotic transients).
        type: integer
        minimum: 1
        maximum: 100
        default: 3
      lyap_periods:
        description: Length of the final run (Lyapunov exponent, 0-1 test, samples; >= chunk + window + k_max).
        type: integer
        minimum: 2
        maximum: 10000000
        default: 1000
      lyap_renorm:
        description: Periods between renormalisations of the Benettin companion trajectory.
        type: integer
        minimum: 1
        maximum: 1000
        default: 1
      lyap_d0:
        description: Separation of the Benettin companion in the continuous state.
        type: number
        exclusiveMinimum: 0
        maximum: 0.001
        default: 1.0e-8
      chaos_threshold:
        description: Largest Lyapunov exponent per forcing period above which a non-periodic set is chaotic (else modulated).
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.01
      zero_one_c:
        description: Random frequencies c of the 0-1 test (median over them).
        type: integer
        minimum: 1
        maximum: 10000
        default: 64
      seed:
        description: Seed of the 0-1 test's frequencies.
        type: integer
        minimum: 0
        maximum: 9223372036854775807
        default: 12345
  thesis:
    description: >
      Thesis figure number, e.g. "3.5" (written into the PNG metadata and the report);
      required in the thesis study, optional in a study of your own (the figure id is used).
    type: string
    pattern: "^[0-9]+\\.[0-9]+[a-z]?$"
  model:
    description: Impact model (roll.params.MODELS).
    type: string
    enum: [elastic, model1, model2, rk, eqdamp]
    default: elastic
  restitution:
    description: Coefficient of restitution e, in (0, 1].
    type: number
    exclusiveMinimum: 0
    maximum: 1
    default: 1.0
  grid_size:
    description: Number of grid points (at least 3).
    type: integer
    minimum: 3
    maximum: 1000000
    default: 801
  z_range:
    description: "Zhuravlev-coordinate range [z_min, z_max] drawn."
    type: array
    items: {type: number, minimum: -10, maximum: 10}
    minItems: 2
    maxItems: 2
    ordered: true
    default: [-1.4, 1.4]

  figure:
    description: One figure; the keys allowed depend on its kind.
    type: object
    required: [kind]
    properties:
      kind:
        description: >
          What is drawn: potential (Fig. 3.2, restoring moment and potential), orbits
          (Fig. 3.3, unperturbed phase portraits), or a response figure from
          simulations: time_history, fft, phase, poincare, combined (one row of all
          four per panel, Figs. 4.2-4.8, 4.17-4.20) or overlay (several models on the
          same axes, Figs. 4.32-4.34).
        type: string
        enum: [potential, orbits, time_history, fft, phase, poincare, combined, overlay, grid,
               basins, stability_fraction, stability_boundary]
    allOf:
      - if: {properties: {kind: {const: potential}}, required: [kind]}
        then: {$ref: "#/$defs/potential_figure"}
      - if: {properties: {kind: {const: orbits}}, required: [kind]}
        then: {$ref: "#/$defs/orbits_figure"}
      - if: {properties: {kind: {enum: [time_history, fft, phase, poincare, combined, overlay]}}, required: [kind]}
        then: {$ref: "#/$defs/response_figure"}
      - if: {properties: {kind: {const: grid}}, required: [kind]}
        then: {$ref: "#/$defs/grid_figure"}
      - if: {properties: {kind: {const: basins}}, required: [kind]}
        then: {$ref: "#/$defs/basins_figure"}
      - if: {properties: {kind: {const: stability_fraction}}, required: [kind]}
        then: {$ref: "#/$defs/sf_figure"}
      - if: {properties: {kind: {const: stability_boundary}}, required: [kind]}
        then: {$ref: "#/$defs/boundary_figure"}

  potential_figure:
    description: Restoring moment Gamma(z) and potential Pi(z) in Zhuravlev's coordinate (thesis Fig. 3.2).
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind: {description: "Figure kind.", type: string, const: potential}
      thesis: {$ref: "#/$defs/thesis"}
      z_range: {$ref: "#/$defs/z_range"}
      n: {$ref: "#/$defs/grid_size"}

  orbits_figure:
    description: Unperturbed phase portraits z'^2/2 + Pi(z) = H (thesis Fig. 3.3).
    type: object
    additionalProperties: false
    required: [kind, orbits]
    properties:
      kind: {description: "Figure kind.", type: string, const: orbits}
      thesis: {$ref: "#/$defs/thesis"}
      z_range: {$ref: "#/$defs/z_range"}
      n: {$ref: "#/$defs/grid_size"}
      orbits:
        description: Energy levels drawn, in legend order.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [H]
          properties:
            H:
              description: Energy level H (> 0), or "grazing" for the grazing energy H_g = Pi(0) (drawn dashed).
              oneOf:
                - {type: number, exclusiveMinimum: 0, maximum: 10}
                - {type: string, const: grazing}
            label:
              description: Legend note, e.g. "grazing impact".
              type: string
              default: ""

  response_figure:
    description: >
      Panels of simulations (thesis Figs. 3.5-3.8 and alike), one per entry of
      panels. Panels of figures with equal parameters share one simulation.
    type: object
    additionalProperties: false
    required: [kind, nu, panels]
    properties:
      kind:
        description: time_history (q against tau), fft (amplitude spectrum of q), phase (q' against q), poincare (stroboscopic samples), combined (a row of all four per panel) or overlay (the series' q and q' on the same axes, with their largest deviation).
        type: string
        enum: [time_history, fft, phase, poincare, combined, overlay]
      thesis: {$ref: "#/$defs/thesis"}
      model: {$ref: "#/$defs/model"}
      nu:
        description: Excitation frequency ratio nu = Omega / omega_n, in (0, 10].
        type: number
        exclusiveMinimum: 0
        maximum: 10
      e: {$ref: "#/$defs/restitution"}
      periods:
        description: Forcing periods recorded per row (>= 1) - after the regime classifier's settling time (responses.classifier), except for overlays, which start at the initial condition; a Poincare map has periods + 1 strobes.
        type: integer
        minimum: 1
        maximum: 1000000
        default: 400
      transient:
        description: Forcing periods of an overlay not drawn (0 <= transient < periods); the other kinds take 0 (they start after the classifier's settling time).
        type: integer
        minimum: 0
        maximum: 1000000
        default: 0
      window:
        description: >
          Section [start, end] of a time_history (also the time-history column of
          combined figures), in forcing periods from the start of the record (the
          classifier's settling time; the initial condition for overlays); null shows
          the whole record. Ignored by the other kinds, which always use the whole
          (settled) record.
        type: [array, "null"]
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        ordered: true
        default: null
      series:
        description: Models overlaid on every panel of an overlay figure, the first is the reference of the deviations printed.
        type: array
        minItems: 1
        maxItems: 6
        items:
          type: object
          additionalProperties: false
          required: [model]
          properties:
            model: {description: "Model of this series.", type: string, enum: [elastic, model1, model2, rk, eqdamp]}
            e: {description: "Restitution of this series, in (0, 1]; null uses the panel's or figure's.", type: [number, "null"], exclusiveMinimum: 0, maximum: 1, default: null}
            label: {description: "Legend label; null uses the model name.", type: [string, "null"], default: null}
      ncols:
        description: Panels per row.
        type: integer
        minimum: 1
        maximum: 4
        default: 2
      panels:
        description: One simulation per panel, in reading order (a), (b), ...
        type: array
        minItems: 1
        maxItems: 26
        items:
          type: object
          additionalProperties: false
          required: [a]
          properties:
            a:
              description: Excitation amplitude a, in [0, 10].
              type: number
              minimum: 0
              maximum: 10
            z0:
              description: Initial Zhuravlev coordinate z0 >= 0 (q0 = qi + z0); give z0 and dz0, or search.
              type: [number, "null"]
              minimum: 0
              maximum: 20
              default: null
            dz0:
              description: Initial velocity z0' (= q0'); give z0 and dz0, or search.
              type: [number, "null"]
              minimum: -10
              maximum: 10
              default: null
            search:
              description: Target regime whose initial condition the panel_search finds (instead of z0, dz0).
              type: object
              additionalProperties: false
              required: [regime]
              properties:
                regime:
                  description: Regime name of roll.analysis.regimes.CLAIM_REGIMES.
                  type: string
                  enum: [rollover, period_one, period_one_impact, period_two, multi_periodic, modulated, chaotic, unresolved, periodic]
                period: {description: "Period k in forcing periods (0 - any).", type: integer, minimum: 0, maximum: 256, default: 0}
                impacts_per_cycle: {description: "Impacts per k periods (-1 - any).", type: integer, minimum: -1, maximum: 10000, default: -1}
            label:
              description: Panel or row label, e.g. "Elastic impact, e = 1"; null names the model / e overrides.
              type: [string, "null"]
              default: null
            model:
              description: Model of this panel; null uses the figure's model.
              type: [string, "null"]
              enum: [elastic, model1, model2, rk, eqdamp, null]
              default: null
            e:
              description: Restitution of this panel, in (0, 1]; null uses the figure's e.
              type: [number, "null"]
              exclusiveMinimum: 0
              maximum: 1
              default: null

  # ---- basin-type figures (workflow/rules/basins.smk, roll.pipeline.basins) ----
  basin_spec:
    description: Model, frequency, amplitude and restitution of a basin, each optional where a higher level sets it.
    type: object
    properties:
      model: {description: "Impact model (null - take the enclosing level's).", type: [string, "null"], enum: [elastic, model1, model2, rk, eqdamp, null], default: null}
      nu: {description: "Frequency ratio nu in (0, 10].", type: [number, "null"], exclusiveMinimum: 0, maximum: 10, default: null}
      a: {description: "Amplitude a in [0, 10].", type: [number, "null"], minimum: 0, maximum: 10, default: null}
      e: {description: "Restitution e in (0, 1].", type: [number, "null"], exclusiveMinimum: 0, maximum: 1, default: null}
      label: {description: "Legend label (curves only).", type: [string, "null"], default: null}
      title: {description: "Panel title (panels only).", type: [string, "null"], default: null}
  grid_figure:
    description: The grid of initial conditions over the grazing orbit (thesis Fig. 3.4).
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind: {description: "Figure kind.", type: string, const: grid}
      thesis: {$ref: "#/$defs/thesis"}
      n: {description: "Grid points per axis drawn.", type: integer, minimum: 3, maximum: 401, default: 51}
  basins_figure:
    description: Safe-basin panels; panel keys override the figure's model, nu, a, e.
    type: object
    additionalProperties: false
    required: [kind, panels]
    properties:
      kind: {description: "Figure kind.", type: string, const: basins}
      thesis: {$ref: "#/$defs/thesis"}
      model: {description: "Impact model of every panel unless overridden.", type: string, enum: [elastic, model1, model2, rk, eqdamp], default: elastic}
      nu: {description: "Frequency ratio unless overridden.", type: [number, "null"], exclusiveMinimum: 0, maximum: 10, default: null}
      a: {description: "Amplitude unless overridden.", type: [number, "null"], minimum: 0, maximum: 10, default: null}
      e: {$ref: "#/$defs/restitution"}
      ncols: {description: "Panels per row.", type: integer, minimum: 1, maximum: 4, default: 2}
      panels:
        description: One basin per panel, in reading order.
        type: array
        minItems: 1
        maxItems: 26
        items:
          allOf: [{$ref: "#/$defs/basin_spec"}]
          unevaluatedProperties: false
  sf_figure:
    description: Stability fraction against a; panels of curves, each curve one S_f sweep.
    type: object
    additionalProperties: false
    required: [kind, panels]
    properties:
      kind: {description: "Figure kind.", type: string, const: stability_fraction}
      thesis: {$ref: "#/$defs/thesis"}
      model: {description: "Default model of the curves.", type: string, enum: [elastic, model1, model2, rk, eqdamp], default: elastic}
      nu: {description: "Default frequency ratio.", type: [number, "null"], exclusiveMinimum: 0, maximum: 10, default: null}
      e: {$ref: "#/$defs/restitution"}
      ncols: {description: "Panels per row.", type: integer, minimum: 1, maximum: 4, default: 1}
      curves:
        description: Curves of every panel that lists none.
        type: array
        default: []
        items:
          allOf: [{$ref: "#/$defs/basin_spec"}]
          unevaluatedProperties: false
      panels:
        description: Panels in reading order.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          properties:
            nu: {description: "Frequency ratio of the panel's curves.", type: [number, "null"], exclusiveMinimum: 0, maximum: 10, default: null}
            title: {description: "Panel title.", type: [string, "null"], default: null}
            curves:
              description: This panel's curves.
              type: array
              default: []
              items:
                allOf: [{$ref: "#/$defs/basin_spec"}]
                unevaluatedProperties: false
  boundary_figure:
    description: Stability boundaries against nu with one integrity chart per model (thesis Fig. 4.31).
    type: object
    additionalProperties: false
    required: [kind, models]
    properties:
      kind: {description: "Figure kind.", type: string, const: stability_boundary}
      thesis: {$ref: "#/$defs/thesis"}
      models:
        description: Models drawn, the first one's unbounded region shaded.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [model, e]
          properties:
            model: {$ref: "#/$defs/model"}
            e: {$ref: "#/$defs/restitution"}
            label: {description: "Legend label.", type: [string, "null"], default: null}

  experiment_figure:
    description: One chapter-5 figure; which keys matter depends on its kind.
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind:
        description: >
          time_history, fft, phase (Figs. 5.13-5.15, 5.17-5.19, 5.22-5.24), morlet (5.20),
          sticking (5.25, 3-D phase plot), reduction (5.26), friction (5.27), free_decay (5.28)
          or restitution (5.29).
        type: string
        enum: [time_history, fft, phase, morlet, sticking, reduction, friction, free_decay, restitution]
      thesis: {$ref: "#/$defs/thesis"}
      motor_speed: {description: "Motor speed N_m (rad/s) of the runs drawn (time_history, fft, phase, morlet, sticking); one of experiment.motor_speeds.", type: number, exclusiveMinimum: 0, maximum: 100}
      law: {description: "Restitution law of the runs drawn: constant e or velocity (eq. 5.23).", type: string, enum: [constant, velocity], default: constant}
      barriers: {description: "Barrier angles drawn after panel (a) without barrier; null: all of experiment.barriers_deg.", type: [array, "null"], items: {type: number}, default: null}
      barrier_deg: {description: "Barrier angle of the sticking figure (deg).", type: number, exclusiveMaximum: 0, default: -10.0}
      show_s: {description: "Length (s) of the final section of the record drawn; null: the whole steady window.", type: [number, "null"], exclusiveMinimum: 0, default: null}
      pad_s: {description: "Time (s) shown either side of the sticking episode.", type: number, exclusiveMinimum: 0, maximum: 1000, default: 1.5}
      motor_speeds: {description: "Motor speeds (rad/s) of the reduction (black 2.4, grey 2.8 as in the thesis) and restitution figures.", type: array, items: {type: number, exclusiveMinimum: 0, maximum: 100}, minItems: 1, default: [2.4, 2.8]}
      laws: {description: "Restitution laws of the reduction figure.", type: array, items: {type: string, enum: [constant, velocity]}, minItems: 1, default: [constant, velocity]}
      readings: {description: "Readings of the model drawn by the reduction figure: identified (the model block) and names of experiment.readings.", type: array, items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}, minItems: 1, uniqueItems: true, default: [identified]}

  eqdamp_figure:
    description: >
      One figure of the eqdamp study: overlay (Figs. 4.36-4.40: rk, Model 2, eqdamp
      histories, phase plot, steady-state impacts), history / energy (Figs. 4.41-4.46:
      q or E(q, q') of Model 2 against eqdamp per window), surface (Figs. 4.47-4.50:
      3-D error surfaces), contour (Figs. 4.51-4.54) or impact_arc (Fig. 4.35: the
      undamped roll impacting the barrier, eq. 4.19; needs eps).
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind:
        description: overlay, history, energy, surface, contour or impact_arc.
        type: string
        enum: [overlay, history, energy, surface, contour, impact_arc]
      thesis: {$ref: "#/$defs/thesis"}
      run:
        description: Name of an entry of eqdamp.runs (kinds overlay, history, energy).
        type: string
      qi:
        description: Barrier angle of the surface drawn, one of eqdamp.surfaces.qi (kinds surface, contour).
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0
      history_window:
        description: "Window of the overlay's histories: start, end or whole record."
        type: string
        enum: [start, end, whole]
        default: start
      phase_window:
        description: "Window of the overlay's phase plot: start, end or whole record."
        type: string
        enum: [start, end, whole]
        default: end
      windows:
        description: Windows of a history / energy figure, one panel each (start, end, whole).
        type: array
        minItems: 1
        maxItems: 4
        items: {type: string, enum: [start, end, whole]}
        default: [start, end]
      window_periods:
        description: This figure's window length in forcing periods; null uses eqdamp.window_periods.
        type: [integer, "null"]
        minimum: 1
        maximum: 1000000
        default: null
      series:
        description: Series drawn (rk, model2, eqdamp_pi, eqdamp_2pi); null draws the kind's default.
        type: [array, "null"]
        minItems: 1
        items: {type: string, enum: [rk, model2, eqdamp_pi, eqdamp_2pi]}
        default: null
      error:
        description: "Error drawn by surface / contour figures: 'rms' (relative RMS) or 'printed' (eq. 4.34 as printed)."
        type: string
        enum: [rms, printed]
        default: rms
      window:
        description: "Record part of the error drawn by surface / contour figures: 'whole' or 'steady'."
        type: string
        enum: [whole, steady]
        default: whole
      readings:
        description: Equivalent-damping readings drawn by surface / contour figures, one row of panels each.
        type: array
        minItems: 1
        maxItems: 2
        items: {type: string, enum: [pi, "2pi"]}
        default: [pi, "2pi"]
      eps:
        description: "Kind impact_arc: the barrier angle over the response amplitude, eps = phi_i / phi_A (required)."
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 1
      e:
        description: "Kind impact_arc: coefficient of restitution of the impacts (1: every arc the same); default 1."
        type: number
        exclusiveMinimum: 0
        maximum: 1
      arcs:
        description: "Kind impact_arc: number of arcs (impacts) drawn; default 3."
        type: integer
        minimum: 1
        maximum: 100
  sea_spectrum:
    description: The nondimensional sea spectrum S_F(nu) (roll.excitation.spectrum).
    type: object
    additionalProperties: false
    default: {}
    properties:
      name: {type: string, enum: [jonswap, pierson_moskowitz], default: jonswap}
      nu_p: {description: "Peak frequency ratio.", type: number, minimum: 0.1, maximum: 5, default: 0.94}
      gamma: {description: "Peak enhancement (1: Pierson-Moskowitz).", type: number, minimum: 1, maximum: 10, default: 3.3}
      sigma_f: {description: "Standard deviation of F(tau).", type: number, minimum: 0, maximum: 10, default: 0.05}
  random_seas_figure:
    description: One figure of the random-seas stage.
    type: object
    additionalProperties: false
    required: [kind, thesis]
    properties:
      kind:
        type: string
        enum: [forcing, probability, survival, models, eqdamp, ice, convergence, first_passage]
      thesis:
        description: Label in the report, "R.<k>" (beyond the thesis).
        type: string
        pattern: "^R\\.[0-9]+$"
      sweeps:
        description: The sweeps drawn (default by kind).
        type: array
        minItems: 1
        items: {type: string}
      sweep:
        description: The one sweep of a survival or convergence figure.
        type: string
      point:
        description: The swept value of a convergence figure's point.
        type: number
      points:
        description: The swept values whose survival curves are drawn (default all).
        type: array
        items: {type: number}
      n:
        description: The n of a convergence figure (<= random_seas.n).
        type: array
        minItems: 1
        items: {type: integer, minimum: 1, maximum: 10000000}
      log:
        description: Logarithmic probability axis.
        type: boolean
        default: true
  integrity_figure:
    description: One figure of the integrity stage.
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind:
        type: string
        enum: [profile, shares, continuation, basins, run_length, resolution]
      thesis:
        description: Label in the report, "I.<k>" (figures beyond the thesis) or the thesis figure it accompanies.
        type: string
        pattern: "^(I\\.[0-9]+|[0-9]+\\.[0-9]+[a-z]?)$"
      nu:
        description: The frequency ratio of a profile, shares or continuation figure over a (one of profiles.nu).
        type: number
        exclusiveMinimum: 0
        maximum: 10
      case:
        description: One dataset by name (e.g. elastic_nu0.88_e1, elastic_a0.08_e1_nu).
        type: string
      models:
        description: The (model, e) drawn (default every profiles model).
        type: array
        items:
          type: object
          additionalProperties: false
          required: [model]
          properties:
            model: {$ref: "#/$defs/model"}
            e: {$ref: "#/$defs/restitution"}
      a:
        description: Amplitudes of the panels of a basins figure (the nearest values of the continuation).
        type: array
        items: {type: number, minimum: 0, maximum: 10}
  bifurcation_diagram:
    description: One bifurcation diagram - a sweep of a (nu fixed) or of nu (a fixed).
    type: object
    additionalProperties: false
    orderedKeys: [[start, stop]]
    required: [sweep, start, stop, step]
    properties:
      thesis: {$ref: "#/$defs/thesis"}
      model:
        description: Impact model (roll.params.MODELS).
        type: string
        enum: [elastic, model1, model2, rk, eqdamp]
        default: elastic
      e:
        description: Coefficient of restitution e, in (0, 1].
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 1.0
      sweep:
        description: The swept parameter, a (excitation amplitude) or nu (frequency ratio).
        type: string
        enum: [a, nu]
      nu:
        description: Fixed frequency ratio nu in (0, 10] of an a-sweep (required there).
        type: [number, "null"]
        exclusiveMinimum: 0
        maximum: 10
        default: null
      a:
        description: Fixed excitation amplitude a in [0, 10] of a nu-sweep (required there).
        type: [number, "null"]
        minimum: 0
        maximum: 10
        default: null
      start:
        description: First value of the swept parameter.
        type: number
        minimum: 0
        maximum: 10
      stop:
        description: Last value of the swept parameter (inclusive; >= start).
        type: number
        minimum: 0
        maximum: 10
      step:
        description: Step of the swept parameter (the issue's default for a is 0.002).
        type: number
        exclusiveMinimum: 0
        maximum: 10
