"""Shared set-up of the report stage: the claims registry and which of the files
it reads this configuration produces.  Functions only; no rules.  Included after
every other stage, so their target functions are defined."""

import roll.replication.claims as CL

CLAIMS_REGISTRY = "docs/claims.yaml"
CLAIMS = CL.load_registry(REPO / CLAIMS_REGISTRY)


def _producible():
    """Every dataset and table the stages of this configuration make."""
    out = {f"results/basins/{n}.nc" for n in BASIN_SWEEPS}
    out |= {f"results/sf/{n}.nc" for n in SF_SWEEPS}
    out |= {f"results/maps/{n}.nc" for n in MAPS}
    out |= set(basin_extra_targets())
    for fn in ("eqdamp_targets", "experiment_targets", "bifurcation_targets"):
        if fn in globals():
            out |= set(globals()[fn]())
    return out


def claim_inputs():
    """The registry's inputs that this configuration produces (the others make
    their claims "not computable" in the report, and say so)."""
    made = _producible()
    return [p for p in CL.inputs_of(CLAIMS) if p in made]
