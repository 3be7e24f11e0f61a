"""Tests of the equivalent damping derivations (thesis eqs. 4.14-4.29, roll.eqdamp.theory).

Hand-computed checkpoints of eqs. 4.27-4.29 and the numerical energy balance of the
linear oscillator with a barrier (docs/errata.md entry 12).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from roll.eqdamp import theory as Q
from roll.params import ParameterError


# --------------------------------------------------------------------------- #
# zeta_eq: eqs. 4.27-4.29
# --------------------------------------------------------------------------- #
def test_zeta_eq_hand_value():
    # (1 - 0.09)(1 - 0.49) / (4 (arccos(-0.3) + 0.3 sqrt(0.91)))
    #   = 0.4641 / (4 (1.8754889808 + 0.2861817604)) = 0.4641 / 8.6466829650
    assert Q.zeta_eq(0.7, -0.3) == pytest.approx(0.0536737616, rel=1e-9)
    # eq. 4.27 with (phi_A, phi_i) = (1, -0.3): the same number, positive (errata 12)
    assert Q.zeta_eq_from_amplitude(0.7, 1.0, -0.3) == pytest.approx(0.0536737616, rel=1e-9)
    assert Q.zeta_eq_from_amplitude(0.7, 2.0, -0.6) == pytest.approx(0.0536737616, rel=1e-9)
    # e = 1: no loss, no equivalent damping
    assert Q.zeta_eq(1.0, -0.5) == 0.0


def test_zeta_eq_small_epsilon_limit():
    for e in (0.5, 0.8, 0.995):
        assert Q.zeta_eq(e, 0.0) == pytest.approx((1 - e**2) / (2 * math.pi), rel=1e-14)
        assert Q.zeta_eq_limit(e) == pytest.approx((1 - e**2) / (2 * math.pi), rel=1e-14)
    assert Q.zeta_eq_limit(0.8) == pytest.approx(0.0572957795, rel=1e-9)  # 0.36 / (2 pi)
    # first order: zeta_eq = limit (1 + 4 eps / pi + O(eps^2)) (docs/derivations.md section 4)
    for eps in (1e-3, -1e-3):
        ratio = Q.zeta_eq(0.5, eps) / Q.zeta_eq_limit(0.5)
        assert ratio == pytest.approx(1 + 4 * eps / math.pi, abs=1e-6)
    # far from the limit for the thesis's barriers: eps = -0.5 gives 0.0742 (1 - e^2)
    assert Q.zeta_eq(0.0 + 1e-12, -0.5) == pytest.approx(0.0742, abs=5e-5)
    # broadcasting
    got = Q.zeta_eq(np.array([0.9, 0.8]), np.array([0.0, 0.0]))
    np.testing.assert_allclose(got, [0.19, 0.36] / np.array(2 * math.pi), rtol=1e-14)


@pytest.mark.parametrize(("call", "key", "allowed"), [
    (lambda: Q.zeta_eq(1.2, 0.0), "e", "(0, 1]"),
    (lambda: Q.zeta_eq(0.0, 0.0), "e", "(0, 1]"),
    (lambda: Q.zeta_eq(0.9, 1.0), "eps", "(-1, 1)"),
    (lambda: Q.zeta_eq_limit(-0.1), "e", "(0, 1]"),
    (lambda: Q.zeta_eq_from_amplitude(0.9, 1.0, -1.5), "phi_i", "(-1.0, 1.0)"),
    (lambda: Q.energy_balance(0.9, 0.0, omega_n=0.0), "omega_n", "(0.0, inf)"),
])
def test_bad_input_names_key_and_range(call, key, allowed):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.key == key
    assert allowed in str(info.value)


# --------------------------------------------------------------------------- #
# The numerical energy balance (eqs. 4.14-4.26)
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize(("e", "eps", "omega_n"), [(0.7, -0.3, 1.3), (0.9, -0.5, 1.0),
                                                   (0.99, 0.2, 2.0), (0.5, 0.0, 1.0)])
def test_energy_balance_matches_eq_4_28(e, eps, omega_n):
    b = Q.energy_balance(e, eps, omega_n)
    # the undamped arc: eq. 4.21's duration and the impact speed omega_n sqrt(phi_A^2 - phi_i^2)
    assert b.arc_time == pytest.approx(b.arc_time_formula, rel=1e-10)
    assert b.impact_speed == pytest.approx(b.impact_speed_formula, rel=1e-10)
    # eq. 4.23: Delta E_eq = zeta x loss_per_zeta, with int phi'^2 integrated numerically
    assert -2 * omega_n * b.velocity_integral == pytest.approx(b.loss_per_zeta_formula, rel=1e-10)
    # eq. 4.26 (sign corrected): a loss
    assert b.loss_impact == pytest.approx(0.5 * omega_n**2 * (1 - eps**2) * (e**2 - 1), rel=1e-10)
    assert b.loss_impact < 0
    # the balance reproduces eq. 4.28
    assert b.zeta_quadrature == pytest.approx(b.zeta_formula, rel=1e-9)


def test_energy_balance_example_of_errata_12():
    b = Q.energy_balance(0.7, -0.3, omega_n=1.3)
    assert b.loss_impact == pytest.approx(-0.392165, abs=1e-6)
    assert b.zeta_formula == pytest.approx(0.05367, abs=1e-5)


def test_damped_arc_tends_to_eq_4_28_as_e_tends_to_1():
    """The exact equivalent damping (damped arc loses the impact loss) differs from
    eq. 4.28 at order zeta: the thesis's small-damping step (eq. 4.18)."""
    gaps = []
    for e in (0.9, 0.99, 0.999):
        b = Q.energy_balance(e, -0.5)
        gap = b.zeta_damped / b.zeta_formula - 1
        assert 0 < gap < 5 * b.zeta_formula
        gaps.append(gap)
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] == pytest.approx(6.1e-4, rel=0.1)


def test_zeta_eq_check_dataset():
    ds = Q.zeta_eq_check([0.9, 0.99], [-0.5, 0.0, 0.5])
    assert ds["zeta_eq_formula"].dims == ("e", "eps")
    np.testing.assert_allclose(ds["zeta_eq_quadrature"], ds["zeta_eq_formula"], rtol=1e-9)
    np.testing.assert_allclose(ds["zeta_eq_formula"].sel(eps=0.0), ds["zeta_eq_limit"].sel(eps=0.0),
                               rtol=1e-14)
    for name in ds.variables:
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"]


@pytest.mark.parametrize("eps", [-0.6, -0.4, 0.0, 0.3])
def test_impact_response_follows_eqs_4_19_to_4_21(eps):
    """Fig. 4.35: each arc leaves and meets the barrier at eps, peaks at phi_A = 1, lasts
    T of eq. 4.21 (also found by integrating the arc) and is sent back with its rate
    reversed; the part cut off lies below the barrier."""
    import math

    from roll.eqdamp.theory import impact_response

    ds = impact_response(eps, arcs=3, n_per_arc=2001)
    T = math.pi - 2.0 * math.asin(eps)
    assert ds.attrs["arc_time_formula"] == pytest.approx(T, abs=1e-15)
    assert ds.attrs["arc_time_numerical"] == pytest.approx(T, abs=1e-9)
    assert ds.attrs["impact_speed_numerical"] == pytest.approx(math.sqrt(1 - eps**2), abs=1e-9)
    assert np.allclose(ds["tau_impact"].values, T * np.arange(1, 4), atol=1e-12)
    phi, dphi = ds["phi"].values, ds["dphi"].values
    assert phi.max() == pytest.approx(1.0, abs=1e-6) and phi.min() == pytest.approx(eps, abs=1e-12)
    assert np.allclose(phi[::2001], eps, atol=1e-12)  # every arc starts at the barrier
    assert np.allclose(dphi[2000::2001], -math.sqrt(1 - eps**2), atol=1e-12)  # meets it
    free = ds["phi_free"].values
    assert np.isfinite(free).sum() > 0 and np.nanmax(free) <= eps + 1e-12
    assert np.nanmin(free) == pytest.approx(-1.0, abs=1e-4)
    assert ds.attrs["impact_loss_formula"] == 0.0


def test_impact_response_inelastic_arcs_shrink_by_e():
    """With e < 1 each impact multiplies the rate by e; the first loss is eq. 4.26's."""
    from roll.eqdamp.theory import impact_response

    ds = impact_response(-0.4, e=0.8, arcs=4)
    v = ds["speed_impact"].values
    assert np.allclose(v[1:] / v[:-1], 0.8, rtol=1e-12)
    assert ds.attrs["impact_loss_formula"] == pytest.approx(0.5 * (1 - 0.16) * (0.64 - 1))
    with pytest.raises(ParameterError, match="eps"):
        impact_response(1.0)
