# Golden datasets: copies of smoke-workflow outputs (config/smoke.yaml), compared
# with a fresh smoke run by tests/test_golden.py through roll.golden.compare.
# Regenerate all of them with `python tools/regen_goldens.py`; never edit by hand.
#
# Tolerances: floating variables default to rtol 1e-10, atol 1e-12 (the kernels
# are deterministic and bit-identical across thread counts and lane widths, so
# anything looser would hide a change); categorical maps must match exactly
# unless max_mismatch_fraction says otherwise.
goldens:
  basins_elastic_nu0.88_e1.nc:
    output: results/basins/elastic_nu0.88_e1.nc
    what: safe basins and attractor labels of Fig. 3.9 (elastic, nu = 0.88)
  basins_model2_nu0.88_e0.8.nc:
    output: results/basins/model2_nu0.88_e0.8.nc
    what: safe basins of Figs. 4.21-4.22 (Model 2, nu = 0.88)
  sf_model1_nu0.88_e0.8.nc:
    output: results/sf/model1_nu0.88_e0.8.nc
    what: one S_f(a) curve of Fig. 4.24 (Model 1, nu = 0.88)
  map_elastic_e1.nc:
    output: results/maps/elastic_e1.nc
    what: the elastic integrity chart behind Fig. 4.31
  bifurcation_fig3_22.nc:
    output: results/bifurcation/fig3_22.nc
    what: one bifurcation sweep (elastic, nu = 1.2) with regimes, exponents, 0-1 statistics
  eqdamp_surface_wide.nc:
    output: results/eqdamp/surface_wide.nc
    what: one equivalent-damping error surface (qi, nu, e), both readings
  search_elastic_nu0.88_a0.094.nc:
    output: results/search/elastic_nu0.88_a0.094_e1_Smulti_periodic-k4-i2-n4-s0_N64_M256.nc
    what: the initial-condition search of Fig. 3.5(d) (period-4 target), every candidate classified
  sim_model2_fig4_34.nc:
    output: results/sims/model2_nu0.88_a0.12_e0.8_z0.2_dz0_P10_N64_M256.nc
    what: the Model 2 run of Fig. 4.34 (a = 0.12, e = 0.8, from (0.2, 0))
  experiment_identification.csv:
    output: results/tables/experiment_identification.csv
    what: the chapter-5 identification table

# Goldens made by a library call inside their test (written when the test runs
# with ROLL_REGEN_GOLDEN=1; tools/regen_goldens.py does that too).
library_goldens:
  eqdamp_surface_coarse.nc:
    test: tests/eqdamp/test_eqdamp_study.py
    what: a coarse equivalent-damping error surface (qi, nu, e), both readings
  bifurcation_small.nc:
    test: tests/mapping/test_bifurcation.py
    what: one small bifurcation sweep with regimes, exponents and 0-1 statistics
