"""The continuous state of the Benettin method (roll.models.to_continuous) and the
Lyapunov exponent's final run."""
import numpy as np
import pytest

from roll.analysis.lyapunov import continuous_state
from roll.integrate.trajectory import simulate
from roll.models import from_continuous, kernel_params, restitution, to_continuous
from roll.params import RollParams


@pytest.mark.parametrize("model", ["model1", "rk", "model2"])
def test_continuous_state_has_no_jump_at_impacts(model):
    """The Lyapunov state (s, v) changes by O(h) across an impact, while plain
    mirroring (z, z') keeps the (1 - r) z' jump of an inelastic impact."""
    p = RollParams(model=model, nu=0.88, a=0.1, e=0.8)
    tr = simulate(p, p.qi + 0.3, -0.3, 3)
    d = tr.dense
    parity = 1.0
    sv, zz = [], []
    t_imp = list(tr.impact_time)
    assert len(t_imp) >= 2
    for i in range(d.shape[0]):
        tau = i * tr.h
        while t_imp and t_imp[0] <= tau:
            t_imp.pop(0)
            parity = -parity
        sv.append(continuous_state(p, int(d[i, 4]), d[i, 2], d[i, 3], parity))
        zz.append((parity * (d[i, 0] - p.qi), parity * d[i, 1]))  # mirrored (z, z')
    sv, zz = np.array(sv), np.array(zz)
    jump_sv = np.max(np.abs(np.diff(sv, axis=0)))
    jump_zz = np.max(np.abs(np.diff(zz, axis=0)))
    r = restitution(p)
    v_imp = np.abs(tr.impact_pre).min()
    assert jump_sv < 0.05
    assert jump_zz > 0.5 * (1 - r) * v_imp
    assert jump_zz > 2 * jump_sv


@pytest.mark.parametrize("model", ["elastic", "model1", "rk", "model2", "eqdamp"])
def test_from_continuous_inverts_to_continuous(model):
    """from_continuous(to_continuous(x)) is the same physical state, and the
    unfolding parity it returns maps it back to the same (s, v)."""
    p = RollParams(model=model, nu=0.88, a=0.1, e=0.8)
    r = restitution(p)
    K = (1.0 - r) / (1.0 + r)
    kp = kernel_params(p)
    rng = np.random.default_rng(0)
    for s, v in rng.uniform(-0.3, 0.3, (20, 2)):
        mode, x0, x1, parity = from_continuous(p.model_id, s, v, K, kp)
        s2, v2 = to_continuous(p.model_id, mode, x0, x1, parity, K, kp)
        assert s2 == pytest.approx(s, abs=1e-15) and v2 == pytest.approx(v, rel=1e-14)
        assert continuous_state(p, mode, x0, x1, parity) == (s2, v2)


@pytest.mark.parametrize("model,e,a", [("elastic", 1.0, 0.084), ("model1", 0.8, 0.15),
                                       ("model2", 0.8, 0.26), ("rk", 0.8, 0.15),
                                       ("eqdamp", 0.8, 0.15)])
def test_final_run_lanes_equal_scalar(model, e, a):
    """The final run on the lane kernel (references and companions in lockstep, two
    blocks over two threads) gives the scalar kernel's numbers bit for bit: samples,
    impacts per period and every result column, with capsizes (model1, model2, rk
    here) and with renormalisation every period or every third period; and with
    renormalisation every third period the reference (samples, impacts per period)
    is the same trajectory as with renormalisation every period."""
    from roll.analysis.lyapunov import R_NIMP, R_STATUS, final_run
    from roll.mapping.sampling import grazing_sample
    from roll.params import Numerics

    p = RollParams(model=model, e=e, a=a, nu=0.88)
    z0, dz0 = grazing_sample(p, 40, 0)
    runs = {}
    for renorm in (1, 3):
        sc = final_run(p, z0 + p.qi, dz0, 60, Numerics(), renorm, 1e-8, 1, kernel="scalar")
        la = final_run(p, z0 + p.qi, dz0, 60, Numerics(), renorm, 1e-8, 2, kernel="lanes",
                       lane_width=32)  # 16 references per block: three blocks
        for x, y in zip(sc, la):
            np.testing.assert_array_equal(x, y)
        runs[renorm] = sc
        strobe, imp, res = sc
        np.testing.assert_array_equal(imp.sum(axis=1), res[:, R_NIMP])
    np.testing.assert_array_equal(runs[1][0], runs[3][0])
    np.testing.assert_array_equal(runs[1][1], runs[3][1])
    capsized = (runs[1][2][:, R_STATUS] == 1).sum()
    assert (capsized > 0) == (model in ("model1", "model2", "rk"))


def test_final_run_rejects_unknown_kernel():
    from roll.analysis.lyapunov import final_run
    from roll.params import Numerics, ParameterError

    p = RollParams(model="elastic", nu=0.88, a=0.1)
    with pytest.raises(ParameterError, match="kernel"):
        final_run(p, np.array([p.qi + 0.1]), np.array([0.0]), 2, Numerics(), 1, 1e-8,
                  kernel="gpu")
