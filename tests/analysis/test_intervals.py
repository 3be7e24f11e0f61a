"""Wilson intervals (roll.analysis.intervals) against values computed by hand from
Wilson's formula (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)."""
import numpy as np

from roll.analysis.intervals import wilson_interval


def _by_hand(k, n, z=1.959963984540054):
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return c - h, c + h


def test_matches_the_formula_and_does_not_collapse_at_0_and_1():
    k = np.array([0, 1, 17, 73, 73])
    n = np.array([73, 73, 73, 73, 0])
    lo, hi = wilson_interval(k, n)
    for i in range(4):
        want = _by_hand(k[i], n[i])
        assert abs(lo[i] - want[0]) < 1e-12 and abs(hi[i] - want[1]) < 1e-12
    assert lo[0] == 0.0 and hi[0] > 0.04  # S_f = 0: upper end 0.0500 for n = 73
    assert hi[3] == 1.0 and lo[3] < 0.96
    assert np.isnan(lo[4]) and np.isnan(hi[4])
