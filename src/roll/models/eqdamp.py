"""Model ``eqdamp``: equivalent viscous damping (thesis eqs. 4.29-4.31).

The elastic Zhuravlev model (:mod:`roll.models.elastic`) with the linear damping
zeta-bar replaced by zeta-bar + 2 zeta_eq nu, zeta_eq = (1 - e^2) / (2 pi)
(eq. 4.29): that is (1 - e^2) nu / pi added in the thesis's zeta-bar = 2 zeta
convention of eq. 3.3.  Eq. 4.31 prints (1 - e^2) nu / (2 pi); the parameter
``eqdamp_reading='2pi'`` selects it (docs/errata.md).  The sum is formed in
:attr:`roll.params.RollParams.zeta_effective`; impacts stay elastic.
"""
from roll.models.elastic import (  # noqa: F401  (re-exported: same field, larger damping)
    MODE_MEANINGS,
    N_SURFACES,
    NATIVE_NAMES,
    event,
    from_physical,
    jump_constant,
    q_coeffs,
    restitution,
    rhs,
    screen,
    screened_surface,
    stick_state,
    surface,
    to_physical,
)
