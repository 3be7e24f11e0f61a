"""Model ``model1``: Zhuravlev transform plus the inelastic term (thesis eq. 4.4).

Eq. 4.4 adds (1-e) z'|z'| delta_-(z) to eq. 3.5.  Between crossings this term
vanishes, so the smooth field is the elastic one (:mod:`roll.models.elastic`).
Across z = 0, for any regularised delta of vanishing width,
dz'/dz = -(1-e) |z'| delta(z) sgn(...) integrates to

    z'_+ = exp(-(1 - e)) z'_-

(docs/derivations.md), which is the jump map used here by default
(``model1_jump='delta_limit'``).  ``model1_jump='restitution'`` applies z'_+ = e z'_-
(eq. 4.1) instead.  The kernel receives the factor as ``r``.
"""
import math

from roll.models.elastic import (  # noqa: F401  (re-exported: same smooth field)
    MODE_MEANINGS,
    N_SURFACES,
    NATIVE_NAMES,
    event,
    from_physical,
    jump_constant,
    q_coeffs,
    rhs,
    screen,
    screened_surface,
    stick_state,
    surface,
    to_physical,
)


def restitution(params) -> float:
    """Velocity factor r of the jump z'_+ = r z'_-: exp(-(1 - e)) (the delta limit,
    default) or e (``model1_jump='restitution'``)."""
    if params.model1_jump == "delta_limit":
        return math.exp(-(1.0 - params.e))
    return params.e
