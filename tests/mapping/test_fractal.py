"""Uncertainty exponent and basin entropy (roll.mapping.fractal) on known boundaries."""
import math

import numpy as np
import pytest

from roll.mapping.fractal import LOG2, basin_entropy, uncertainty_exponent
from roll.mapping.sampling import basin_grid
from roll.params import ParameterError, RollParams

Z0, DZ0, INSIDE = basin_grid(RollParams(), 201)  # the thesis's domain H <= H_g
ZZ, VV = np.meshgrid(Z0, DZ0, indexing="ij")
HALF = INSIDE & (ZZ < 0.4 + 0.3 * VV)  # a straight, oblique boundary through the domain


def test_straight_boundary_has_alpha_one():
    u = uncertainty_exponent(HALF, INSIDE)
    assert u["alpha"] == pytest.approx(1.0, abs=0.05)
    assert u["dimension"] == pytest.approx(1.0, abs=0.05)
    lo, hi = u["ci"]
    assert lo < u["alpha"] < hi and hi - lo < 0.1
    # f doubles with eps: about twice per step of eps_cells (1, 2, 4, 8)
    np.testing.assert_allclose(u["f"][1:] / u["f"][:-1], 2.0, rtol=0.05)
    assert u["pairs"].shape == (4,) and np.all(u["pairs"] > 40000)


def test_iid_random_mask_has_alpha_zero():
    rng = np.random.default_rng(1)
    safe = INSIDE & (rng.random(INSIDE.shape) < 0.5)
    u = uncertainty_exponent(safe, INSIDE)
    assert abs(u["alpha"]) < 0.1
    assert u["dimension"] == pytest.approx(2.0, abs=0.1)
    np.testing.assert_allclose(u["f"], 0.5, atol=0.02)  # 2 p (1 - p) at p = 1/2


def test_no_boundary_gives_nan():
    u = uncertainty_exponent(INSIDE, INSIDE)
    assert math.isnan(u["alpha"]) and np.all(u["f"] == 0.0)


def test_basin_entropy_single_class_is_zero():
    labels = np.where(INSIDE, 1, -2)
    b = basin_entropy(labels, INSIDE)
    assert b["S_b"] == 0.0 and b["n_boundary_boxes"] == 0
    assert math.isnan(b["S_bb"]) and not b["log2_criterion"]
    assert b["n_boxes"] > 900  # boxes of 5 x 5 over 201 x 201, those touching the domain


def test_basin_entropy_half_plane_is_below_log2():
    labels = np.where(INSIDE, np.where(HALF, 1, -1), -2)
    b = basin_entropy(labels, INSIDE)
    assert 0.0 < b["S_bb"] < LOG2 and not b["log2_criterion"]
    lo, hi = b["S_bb_ci"]
    assert lo <= b["S_bb"] <= hi < LOG2
    # the boundary boxes are the few the line crosses
    assert b["n_boundary_boxes"] < 0.05 * b["n_boxes"]
    assert b["S_b"] < 0.05


def test_basin_entropy_random_three_classes_exceeds_log2():
    rng = np.random.default_rng(2)
    labels = np.where(INSIDE, rng.integers(-1, 2, INSIDE.shape), -2)  # capsize, 0, 1
    b = basin_entropy(labels, INSIDE, box=5, seed=3)
    assert b["S_bb"] > LOG2 and b["log2_criterion"]
    assert b["S_bb_ci"][0] > LOG2
    # about ln 3 = 1.0986 less the small-sample bias (K - 1) / (2 n) of a box of 25
    assert b["S_bb"] == pytest.approx(math.log(3.0) - 2 / 50, abs=0.03)
    # the bootstrap is reproducible with its seed
    assert basin_entropy(labels, INSIDE, box=5, seed=3)["S_bb_ci"] == b["S_bb_ci"]


def test_arguments_are_checked():
    with pytest.raises(ParameterError) as e:
        uncertainty_exponent(HALF, INSIDE, eps_cells=(1, 1))
    assert e.value.key == "eps_cells"
    with pytest.raises(ParameterError) as e:
        uncertainty_exponent(HALF, INSIDE, eps_cells=(1, 2, 500))
    assert e.value.key == "eps_cells"
    with pytest.raises(ParameterError) as e:
        uncertainty_exponent(HALF.astype(int), INSIDE)
    assert e.value.key == "safe"
    with pytest.raises(ParameterError) as e:
        basin_entropy(np.where(INSIDE, 1, -2), INSIDE, box=1)
    assert e.value.key == "box"
    with pytest.raises(ParameterError) as e:
        basin_entropy(np.full(INSIDE.shape, -2), INSIDE)  # -2 at inside points
    assert e.value.key == "labels"
    with pytest.raises(ParameterError) as e:
        basin_entropy(HALF, INSIDE)  # a bool mask is not labels
    assert e.value.key == "labels"
