# An example study of another ship: read alone, not over config/config.yaml.
#
#   snakemake -j2 all --config study=example_ship      # outputs under studies/example_ship/
#
# The ship: a softening cubic restoring moment R(q) = q + c3 q^3 (c5 = 0), whose
# angle of vanishing stability is 1/sqrt(0.6) = 1.291 (in units of the thesis
# ship's, whose R vanishes at q = 1); twice the thesis's damping; a barrier nearer
# the upright, q_i = -0.3.  Keys left out take the schema's defaults
# (workflow/schemas/config.schema.yaml).  Figures without a caption file
# workflow/report/<id>.rst get a default caption made from their settings, and no
# claim of the thesis is evaluated for a study.
study: example_ship

physics:
  zeta: 0.02
  gamma: 0.01
  c3: -0.6
  c5: 0.0
  qi: -0.3
  q_capsize: 1.29          # just inside the angle of vanishing stability, 1.2910

numerics:
  steps_per_period: 128
  max_events_per_step: 256

basins:
  n: 61                    # grid points per axis of a basin panel
  periods: 100
  sf:
    n: 41
    periods: 100
    a_min: 0.0
    a_max: 0.24
    a_step: 0.01
    chunks: 1

figures:
  ship_potential:
    kind: potential
    z_range: [-1.6, 1.6]   # from the barrier (z = 0) to beyond capsize (|z| = 1.59)
    n: 801
  ship_orbits:
    kind: orbits
    z_range: [-1.6, 1.6]
    n: 801
    orbits:
      - {H: grazing, label: grazing impact}
      - {H: 0.02, label: periodic oscillation}
  ship_response:
    kind: combined
    model: model2
    nu: 0.9
    e: 0.8
    periods: 200             # recorded after the regime classifier's settling time
    window: [170, 200]       # periods of that record shown in the time history
    panels:
      - {a: 0.06, z0: 0.01, dz0: 0.01, label: "Model 2, $e = 0.8$"}
      - {a: 0.12, z0: 0.01, dz0: 0.01, label: "Model 2, $e = 0.8$"}
  ship_basins:
    kind: basins
    model: model2
    nu: 0.9
    e: 0.8
    panels: [{a: 0.04}, {a: 0.08}, {a: 0.12}]
  ship_sf:
    kind: stability_fraction
    nu: 0.9
    panels:
      - curves:
          - {model: elastic, e: 1.0, label: "elastic, $e = 1$"}
          - {model: model2, e: 0.8, label: "Model 2, $e = 0.8$"}
