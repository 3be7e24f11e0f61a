"""The replication layer: the claims registry (:mod:`~roll.replication.claims`,
``docs/claims.yaml``) and the regime claims of the thesis
(:mod:`~roll.replication.regime_claims`, ``docs/regime_claims.yaml``) with the
regime table built from them (:mod:`~roll.replication.regime_table`)."""
