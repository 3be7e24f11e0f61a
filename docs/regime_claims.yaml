# The regimes the thesis names in words (sections 3.4.1, 4.2.2, 4.3.2), one entry a
# claim, quoted from the text; loaded by roll.replication.regime_claims and checked by
# its check_claims (rule regime_claims -> results/bifurcation/regime_claims.nc, then
# rule regime_table -> results/tables/regimes.csv).
#
# Keys (roll.replication.regime_claims.Claim):
#   section, figure    thesis section and the figure that shows it
#   model, e, nu, a    the case (model names of roll.params.MODELS)
#   regime             a name of roll.analysis.regimes.CLAIM_REGIMES ("periodic": any period-k)
#   period             stated period k (omitted: not stated)
#   impacts_per_cycle  stated impacts per k forcing periods (omitted: not stated), e.g.
#                      "period-four ... one impact per two excitation periods": period 4, 2
#   impacts_per_period stated impact rate of a non-periodic response (omitted: none)
#   z0, dz0            stated initial condition (z0, z0') (omitted: none given)
#   text               the thesis's words
# Numbers are written so that they load as the exact floats the checks use.
# One claim a flow mapping; `text` on its own line.
claims:
  # section 3.4.1.1
  - {section: "3.4.1.1", figure: "3.5(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.02, regime: period_one,
     text: "the response is periodic and the ship roll amplitude does not reach the barrier"}
  - {section: "3.4.1.1", figure: "3.5(b)", model: elastic, e: 1.0, nu: 0.88, a: 0.046, regime: modulated, impacts_per_period: 0.1,
     text: "assumes amplitude modulated pattern ... one impact per 10 excitation periods"}
  - {section: "3.4.1.1", figure: "3.5(c)", model: elastic, e: 1.0, nu: 0.88, a: 0.084, regime: chaotic,
     text: "the response is bounded chaotic with multi-impacts"}
  - {section: "3.4.1.1", figure: "3.5(d)", model: elastic, e: 1.0, nu: 0.88, a: 0.094, regime: multi_periodic, period: 4, impacts_per_cycle: 2,
     text: "periodic motion with period-four ... one impact per two excitation periods"}
  - {section: "3.4.1.1", figure: "3.5(e)", model: elastic, e: 1.0, nu: 0.88, a: 0.106, regime: multi_periodic, period: 3, impacts_per_cycle: 1,
     text: "period-three ... one impact every three excitation periods"}
  - {section: "3.4.1.1", figure: "3.5(f)", model: elastic, e: 1.0, nu: 0.88, a: 0.11, regime: multi_periodic, period: 7,
     text: "followed by period-7"}
  - {section: "3.4.1.1", figure: "3.10", model: elastic, e: 1.0, nu: 0.88, a: 0.084, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.084"}
  - {section: "3.4.1.1", figure: "3.5", model: elastic, e: 1.0, nu: 0.88, a: 0.12, regime: rollover,
     text: "for any excitation amplitude a >= 0.12, the ship experiences rollover motion"}
  # section 3.4.1.2
  - {section: "3.4.1.2", figure: "3.11(a)", model: elastic, e: 1.0, nu: 0.94, a: 0.008, regime: period_one,
     text: "the response is periodic and the ship does not experience impact"}
  - {section: "3.4.1.2", figure: "3.11(b)", model: elastic, e: 1.0, nu: 0.94, a: 0.04, regime: period_two,
     text: "the response experiences period doubling"}
  - {section: "3.4.1.2", figure: "3.11(c)", model: elastic, e: 1.0, nu: 0.94, a: 0.06, regime: period_one_impact, period: 1, impacts_per_cycle: 1,
     text: "periodic and the ship experiences impact ... one impact every excitation period"}
  - {section: "3.4.1.2", figure: "3.11(d)", model: elastic, e: 1.0, nu: 0.94, a: 0.07, regime: modulated,
     text: "the response possesses modulated motion"}
  - {section: "3.4.1.2", figure: "3.11(e)", model: elastic, e: 1.0, nu: 0.94, a: 0.096, regime: multi_periodic,
     text: "multi-periodic response"}
  - {section: "3.4.1.2", figure: "3.11(f)", model: elastic, e: 1.0, nu: 0.94, a: 0.12, regime: multi_periodic, period: 3,
     text: "followed by period-three"}
  - {section: "3.4.1.2", figure: "3.16", model: elastic, e: 1.0, nu: 0.94, a: 0.064, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.064"}
  # section 3.4.1.3
  - {section: "3.4.1.3", figure: "3.17(a)", model: elastic, e: 1.0, nu: 1.2, a: 0.036, regime: period_one,
     text: "periodic and does not experience impact with the barrier"}
  - {section: "3.4.1.3", figure: "3.17(b)", model: elastic, e: 1.0, nu: 1.2, a: 0.088, regime: period_one_impact, period: 1, impacts_per_cycle: 1,
     text: "some initial conditions yield periodic response which experiences impact every excitation period"}
  - {section: "3.4.1.3", figure: "3.22", model: elastic, e: 1.0, nu: 1.2, a: 0.044, regime: rollover,
     text: "it coexists with rollover motion for a >= 0.044"}
  - {section: "3.4.1.3", figure: "3.22", model: elastic, e: 1.0, nu: 1.2, a: 0.064, regime: period_one_impact,
     text: "periodic impact motion over the excitation amplitude range 0.064 <= a <= 0.156"}
  - {section: "3.4.1.3", figure: "3.22", model: elastic, e: 1.0, nu: 1.2, a: 0.156, regime: period_one_impact,
     text: "periodic impact motion over the excitation amplitude range 0.064 <= a <= 0.156"}
  # section 4.2.2
  - {section: "4.2.2", figure: "4.2", model: elastic, e: 1.0, nu: 0.88, a: 0.06, regime: multi_periodic, period: 6, impacts_per_cycle: 2, z0: 0.01, dz0: 0.01,
     text: "both ... yield the multiperiodic motion (period six) characterized by one impact every three excitation periods"}
  - {section: "4.2.2", figure: "4.2", model: model1, e: 0.8, nu: 0.88, a: 0.06, regime: multi_periodic, period: 6, impacts_per_cycle: 2, z0: 0.01, dz0: 0.01,
     text: "both ... yield the multiperiodic motion (period six) characterized by one impact every three excitation periods"}
  - {section: "4.2.2", figure: "4.3(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.06, regime: modulated, impacts_per_period: 0.25, z0: 0.11, dz0: -0.19,
     text: "elastic impact yields modulated response characterized by one impact every four excitation periods"}
  - {section: "4.2.2", figure: "4.3(b)", model: model1, e: 0.8, nu: 0.88, a: 0.06, regime: multi_periodic, impacts_per_period: 0.14285714285714285, z0: 0.11, dz0: -0.19,
     text: "inelastic impact yields multi-periodic response characterized by one impact every seven excitation periods"}
  - {section: "4.2.2", figure: "4.4(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.084, regime: chaotic, z0: 0.15, dz0: 0.31,
     text: "elastic impact yields chaotic motion"}
  - {section: "4.2.2", figure: "4.4(b)", model: model1, e: 0.8, nu: 0.88, a: 0.084, regime: periodic, z0: 0.15, dz0: 0.31,
     text: "inelastic impact yields periodic motion"}
  - {section: "4.2.2", figure: "4.5", model: elastic, e: 1.0, nu: 0.88, a: 0.084, regime: multi_periodic, period: 4, z0: 0.01, dz0: 0.03,
     text: "both cases lead to period-four response"}
  - {section: "4.2.2", figure: "4.5", model: model1, e: 0.8, nu: 0.88, a: 0.084, regime: multi_periodic, period: 4, z0: 0.01, dz0: 0.03,
     text: "both cases lead to period-four response"}
  - {section: "4.2.2", figure: "4.6", model: elastic, e: 1.0, nu: 0.88, a: 0.104, regime: multi_periodic, period: 3, z0: 0.01, dz0: 0.01,
     text: "both cases yield period three response"}
  - {section: "4.2.2", figure: "4.6", model: model1, e: 0.8, nu: 0.88, a: 0.104, regime: multi_periodic, period: 3, z0: 0.01, dz0: 0.01,
     text: "both cases yield period three response"}
  - {section: "4.2.2", figure: "4.7", model: elastic, e: 1.0, nu: 0.88, a: 0.104, regime: chaotic, z0: 0.15, dz0: -0.11,
     text: "both cases yield chaotic response"}
  - {section: "4.2.2", figure: "4.7", model: model1, e: 0.8, nu: 0.88, a: 0.104, regime: chaotic, z0: 0.15, dz0: -0.11,
     text: "both cases yield chaotic response"}
  - {section: "4.2.2", figure: "4.8(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.104, regime: chaotic, z0: 0.15, dz0: 0.09,
     text: "elastic impact yields chaotic motion"}
  - {section: "4.2.2", figure: "4.8(b)", model: model1, e: 0.8, nu: 0.88, a: 0.104, regime: multi_periodic, period: 3, z0: 0.15, dz0: 0.09,
     text: "inelastic impact yields period-three motion"}
  - {section: "4.2.2", figure: "4.9(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.104, regime: rollover, z0: 0.65, dz0: -0.33,
     text: "e = 1 yields ship capsizing (text: z0' = -0.33, caption: -0.23)"}
  - {section: "4.2.2", figure: "4.9(a)", model: elastic, e: 1.0, nu: 0.88, a: 0.104, regime: rollover, z0: 0.65, dz0: -0.23,
     text: "e = 1 yields ship capsizing (text: z0' = -0.33, caption: -0.23)"}
  - {section: "4.2.2", figure: "4.9(b)", model: model1, e: 0.8, nu: 0.88, a: 0.104, regime: multi_periodic, z0: 0.65, dz0: -0.33,
     text: "e = 0.8 yields multi-periodic motion (text: z0' = -0.33, caption: -0.23)"}
  - {section: "4.2.2", figure: "4.9(b)", model: model1, e: 0.8, nu: 0.88, a: 0.104, regime: multi_periodic, z0: 0.65, dz0: -0.23,
     text: "e = 0.8 yields multi-periodic motion (text: z0' = -0.33, caption: -0.23)"}
  - {section: "4.2.2", figure: "4.12", model: model1, e: 0.8, nu: 0.88, a: 0.092, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.092"}
  - {section: "4.2.2", figure: "4.14", model: model1, e: 0.8, nu: 0.94, a: 0.068, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.068"}
  - {section: "4.2.2", figure: "4.16", model: model1, e: 0.8, nu: 1.2, a: 0.048, regime: rollover,
     text: "for inelastic impact, e = 0.8, rollover motion exists for a >= 0.048"}
  # section 4.3.2
  - {section: "4.3.2", figure: "4.17(a)", model: model1, e: 0.8, nu: 0.88, a: 0.084, regime: multi_periodic, z0: 0.01, dz0: 0.01,
     text: "Model 1 yields multi-periodic response"}
  - {section: "4.3.2", figure: "4.17(b)", model: model2, e: 0.8, nu: 0.88, a: 0.084, regime: modulated, z0: 0.01, dz0: 0.01,
     text: "Model 2 gives modulated response"}
  - {section: "4.3.2", figure: "4.18(a)", model: model1, e: 0.8, nu: 0.88, a: 0.12, regime: chaotic, z0: 0.01, dz0: 0.01,
     text: "Figure 4.18 (a) reveals chaotic response"}
  - {section: "4.3.2", figure: "4.18(b)", model: model2, e: 0.8, nu: 0.88, a: 0.12, regime: multi_periodic, period: 3, z0: 0.01, dz0: 0.01,
     text: "Figure 4.18 (b) exhibits period-three response"}
  - {section: "4.3.2", figure: "4.19(a)", model: model1, e: 0.8, nu: 0.88, a: 0.12, regime: chaotic, z0: 0.01, dz0: 0.03,
     text: "Figure 4.19 (a) shows chaotic response as predicted by Model 1"}
  - {section: "4.3.2", figure: "4.19(b)", model: model2, e: 0.8, nu: 0.88, a: 0.12, regime: modulated, z0: 0.01, dz0: 0.03,
     text: "Model 2 predicts modulated response"}
  - {section: "4.3.2", figure: "4.20(a)", model: model1, e: 0.8, nu: 0.88, a: 0.12, regime: rollover, z0: 0.19, dz0: 0.13,
     text: "Model 1 yields rollover or ship capsizing, while Model 2 yields safe ship motion"}
  - {section: "4.3.2", figure: "4.20(b)", model: model2, e: 0.8, nu: 0.88, a: 0.12, regime: modulated, z0: 0.19, dz0: 0.13,
     text: "Model 2 yields modulated response and multi-periodic response"}
  - {section: "4.3.2", figure: "4.23", model: model2, e: 0.8, nu: 0.88, a: 0.116, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.116"}
  - {section: "4.3.2", figure: "4.26", model: model2, e: 0.8, nu: 0.94, a: 0.092, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.092"}
  - {section: "4.3.2", figure: "4.29", model: model2, e: 0.8, nu: 1.2, a: 0.084, regime: rollover,
     text: "rollover motion exists for excitation amplitude a >= 0.084"}
