"""The 0-1 test for chaos (Gottwald & Melbourne 2009) on textbook series."""
import numpy as np
import pytest

from roll.analysis.zero_one import zero_one_test
from roll.params import ParameterError


def test_zero_one_test_on_textbook_series():
    j = np.arange(2000)
    periodic = np.sin(2 * np.pi * j / 3.0) + 0.3 * np.cos(2 * np.pi * j / 5.0)
    assert abs(zero_one_test(periodic)) < 0.1
    assert zero_one_test(np.full(500, 0.3)) == 0.0
    x = np.empty(2000)
    x[0] = 0.3
    for k in range(1, x.size):
        x[k] = 3.97 * x[k - 1] * (1 - x[k - 1])  # chaotic logistic map
    assert zero_one_test(x) > 0.9
    with pytest.raises(ParameterError, match="phi"):
        zero_one_test(np.ones(5))
