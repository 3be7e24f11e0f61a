"""Attractor-resolved basins and their continuation on cases with known answers:
the linear oscillator (one attractor, at the analytic point), the unforced system
(one attractor, the upright equilibrium; GIM = IIM = 1), two coexisting periodic
attractors (non-impacting and impacting period-1), a chaotic attractor (positive
Lyapunov exponent, as the regime classifier finds), and the matching rules."""
import numpy as np
import pytest

from roll.mapping.attractor_basins import (KIND_CHAOTIC, KIND_PERIODIC, Attractor,
                                           find_attractors, point_set_distance)
from roll.mapping.continuation import continue_attractors, match_attractors
from roll.mapping.profiles import integrity_sweep
from roll.params import ParameterError, RollParams

LINEAR = dict(c3=0.0, c5=0.0, gamma=0.0, zeta=0.1, nu=0.6)


def analytic_strobe(a, nu, zeta):
    """Stroboscopic point (q, q') at phase 0 of q'' + zeta q' + q = a sin(nu t)."""
    amp = a / np.hypot(1 - nu**2, zeta * nu)
    phi = np.arctan2(zeta * nu, 1 - nu**2)
    return -amp * np.sin(phi), amp * nu * np.cos(phi)


def test_linear_oscillator_one_attractor_at_the_analytic_point():
    p = RollParams(a=0.05, **LINEAR)
    b = find_attractors(p, 15, 60, 20, window=16, check_doubling=True)
    assert len(b.attractors) == 1
    att = b.attractors[0]
    assert att.kind == KIND_PERIODIC and att.period == 1 and att.impacts_per_period == 0
    assert att.count == int(b.inside.sum()) and b.sf_total == 1.0 and b.sf_horizon == 1.0
    q, dq = analytic_strobe(0.05, 0.6, 0.1)
    np.testing.assert_allclose(att.points[0], [q, dq], atol=1e-6)
    assert b.label_change == 0.0  # doubling the run changes no label


def test_linear_oscillator_profile_measures():
    """Nothing capsizes: GIM = IIM = 1, and the attractor's LIM (only capsize is
    fatal, capped at the calm-water LIM) is 1.  The hand-computed LIM of the safe
    disk inside the grazing circle is tests/mapping/test_integrity.py's."""
    p = RollParams(a=0.05, **LINEAR)
    n = 41
    ds = integrity_sweep(p, "a", [0.05], n, 60, 20, window=16, check_doubling=False)
    assert float(ds.lim[0]) == 1.0
    assert float(ds.gim[0]) == 1.0 and np.all(ds.iim.values == 1.0)


def test_unforced_system_gim_iim_one_and_one_attractor():
    p = RollParams(a=0.0)  # thesis damping: slow contraction, spurious period-k merged
    ds = integrity_sweep(p, "a", [0.0], 21, 100, 100, check_doubling=True)
    assert float(ds.gim[0]) == 1.0 and float(ds.sf_horizon[0]) == 1.0
    np.testing.assert_array_equal(ds.iim.values, 1.0)
    assert float(ds.integrity_factor[0]) == 1.0
    assert int((ds.attractor_fraction.values[0] > 0).sum()) == 1
    g = int(np.argmax(ds.attractor_fraction.values[0]))
    assert int(ds.attractor_period.values[0, g]) == 1
    assert abs(float(ds.attractor_q.values[0, g, 0])) < 2e-3  # the upright equilibrium
    assert float(ds.label_change[0]) == 0.0


def test_two_coexisting_periodic_attractors():
    """zeta = 0.1, nu = 1.1, a = 0.08: a non-impacting and an impacting period-1 orbit,
    each with a large basin, and labels that do not change when the run is doubled."""
    p = RollParams(nu=1.1, a=0.08, zeta=0.1, gamma=0.0)
    b = find_attractors(p, 17, 100, 100, check_doubling=True)
    n_inside = int(b.inside.sum())
    big = [x for x in b.attractors if x.count >= 0.2 * n_inside]
    assert len(big) == 2 and all(x.kind == KIND_PERIODIC and x.period == 1 for x in big)
    assert sorted(x.impacts_per_period for x in big) == [0.0, 1.0]
    assert point_set_distance(big[0].points, big[1].points) > 0.1
    assert b.label_change < 0.02


def test_chaotic_attractor_has_positive_exponent():
    """Elastic impacts, nu = 0.88, a = 0.08: `roll classify` names it chaotic with an
    exponent of 0.32-0.35 per period; the largest basin here is that attractor."""
    p = RollParams(nu=0.88, a=0.08)
    b = find_attractors(p, 15, 100, 100)
    att = b.attractors[0]
    assert att.kind == KIND_CHAOTIC and 0.2 < att.lyapunov < 0.5
    assert att.count > 0.9 * b.inside.sum()


def test_seed_that_capsizes_and_argument_checks():
    p = RollParams(a=0.05, **LINEAR)
    b = find_attractors(p, 9, 20, 20, window=8, seeds=np.array([[0.0, 3.0]]))
    assert b.seed_labels.tolist() == [-1]  # the seed capsizes: the attractor at infinity
    with pytest.raises(ParameterError, match="window"):
        find_attractors(p, 9, 5, 5, window=20)
    with pytest.raises(ParameterError, match="settle"):
        find_attractors(p, 9, 5, -1)


def test_point_set_distance_and_matching():
    ring = np.column_stack([np.cos(np.linspace(0, 2 * np.pi, 8, endpoint=False)),
                            np.sin(np.linspace(0, 2 * np.pi, 8, endpoint=False))])
    assert point_set_distance(ring, ring[::-1]) == 0.0  # order of the points does not matter
    assert point_set_distance(ring, ring + [0.01, 0]) == pytest.approx(0.01, rel=0.3)
    old = [Attractor(KIND_PERIODIC, 1, 0.0, np.array([[0.0, 0.0]])),
           Attractor(KIND_PERIODIC, 2, 1.0, np.array([[0.3, 0.1], [0.2, -0.1]]))]
    new = [Attractor(KIND_PERIODIC, 2, 1.0, np.array([[0.21, -0.1], [0.31, 0.1]])),
           Attractor(KIND_PERIODIC, 1, 0.0, np.array([[0.02, 0.0]])),
           Attractor(KIND_PERIODIC, 1, 0.0, np.array([[-0.5, 0.0]]))]
    pairs, _ = match_attractors(old, new, 0.05)
    assert sorted(pairs) == [(0, 1), (1, 0)]  # the far one (new 2) is a birth


def test_continuation_linear_oscillator_keeps_one_id():
    p = RollParams(a=0.02, **LINEAR)
    steps, events, n_ids = continue_attractors(p, "a", [0.02, 0.03, 0.04], 9, 40, 20, window=16)
    assert n_ids == 1 and [e.kind for e in events] == ["birth"]
    assert all(s.ids.tolist() == [1] for s in steps)
    with pytest.raises(ParameterError, match="parameter"):
        continue_attractors(p, "zeta", [0.1], 9, 10, 10)
