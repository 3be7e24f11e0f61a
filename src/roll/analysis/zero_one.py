"""The 0-1 test for chaos (Gottwald & Melbourne), correlation method.

Reference: G. A. Gottwald and I. Melbourne, "On the implementation of the 0-1
test for chaos", SIAM J. Appl. Dyn. Syst. 8 (2009) 129-145 (section 3: the
modified mean square displacement D_c(n) and its correlation K_c with n).

For a scalar series phi_j (one sample per forcing period, here the stroboscopic
roll angle of the classifier's final run) and a frequency c, the translation
variables p_c(n) = sum_{j<=n} phi_j cos(j c), q_c(n) = sum phi_j sin(j c) give
the mean square displacement M_c(n); the oscillatory term
(E phi)^2 (1 - cos n c) / (1 - cos c) is subtracted (D_c), and K_c is the
correlation coefficient of D_c(n) with n, n = 1 .. n_cut.  The statistic is the
median of K_c over random c: about 0 for regular, about 1 for chaotic dynamics.

Settings (as used by :class:`roll.analysis.classify.ClassifySettings`):
``n_c`` = 64 frequencies drawn uniformly from (pi/5, 4 pi/5) with a fixed seed
(the paper's interval, avoiding resonances at c = 0, pi), n_cut = N/10.  Where
D_c is bounded exactly by the oscillatory term (periodic data to round-off) K_c is
set to 0.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from roll.params import ParameterError

__all__ = ["zero_one_test"]


@njit(cache=True)
def _zero_one(phi, cs, n_cut):
    N = phi.shape[0]
    mean = 0.0
    for j in range(N):
        mean += phi[j]
    mean /= N
    nc = cs.shape[0]
    kc = np.empty(nc)
    pc = np.empty(N + 1)
    qc = np.empty(N + 1)
    D = np.empty(n_cut)
    xi_mean = 0.5 * (n_cut + 1)
    xi_var = 0.0
    for n in range(1, n_cut + 1):
        xi_var += (n - xi_mean) ** 2
    for ic in range(nc):
        c = cs[ic]
        pc[0] = 0.0
        qc[0] = 0.0
        for j in range(N):
            pc[j + 1] = pc[j] + phi[j] * math.cos((j + 1) * c)
            qc[j + 1] = qc[j] + phi[j] * math.sin((j + 1) * c)
        m_max = 0.0
        d_max = 0.0
        for n in range(1, n_cut + 1):
            acc = 0.0
            cnt = N - n_cut
            for j in range(cnt):
                dp = pc[j + n] - pc[j]
                dq = qc[j + n] - qc[j]
                acc += dp * dp + dq * dq
            M = acc / cnt
            vosc = mean * mean * (1.0 - math.cos(n * c)) / (1.0 - math.cos(c))
            D[n - 1] = M - vosc
            m_max = max(m_max, abs(M))
            d_max = max(d_max, abs(D[n - 1]))
        if d_max <= 1e-9 * (m_max + 1e-300):
            kc[ic] = 0.0  # bounded exactly by the oscillatory term: periodic data
            continue
        d_mean = 0.0
        for n in range(n_cut):
            d_mean += D[n]
        d_mean /= n_cut
        cov = 0.0
        d_var = 0.0
        for n in range(n_cut):
            cov += (n + 1 - xi_mean) * (D[n] - d_mean)
            d_var += (D[n] - d_mean) ** 2
        kc[ic] = cov / math.sqrt(xi_var * d_var) if d_var > 0.0 else 0.0
    return np.median(kc)


def zero_one_test(phi, n_c: int = 64, seed: int = 12345) -> float:
    """Gottwald-Melbourne 0-1 test (correlation method, 2009) of a scalar series.

    ``phi``: one sample per forcing period (at least 20 finite values).
    Frequencies c are drawn uniformly from (pi/5, 4 pi/5) with ``seed``;
    n_cut = N/10; returns the median of K_c (about 0: regular, about 1: chaotic).
    """
    phi = np.asarray(phi, dtype=float)
    phi = phi[np.isfinite(phi)]
    if phi.size < 20:
        raise ParameterError(f"phi has {phi.size} finite samples, need at least 20", "phi")
    rng = np.random.default_rng(seed)
    cs = rng.uniform(math.pi / 5.0, 4.0 * math.pi / 5.0, int(n_c))
    n_cut = max(phi.size // 10, 2)
    return float(_zero_one(phi, cs, n_cut))
