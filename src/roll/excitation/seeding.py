"""One random stream per trajectory and per excitation, from one integer seed.

Trajectory i's :class:`numpy.random.SeedSequence` is ``SeedSequence(seed).spawn(n)[i]``
(the same for every n > i, so a trajectory's draws depend on neither the chunk it is
computed in nor the lane or thread), i.e. ``SeedSequence(seed, spawn_key=(i,))``.  Its
children are the streams: child 0 drives the sea (:mod:`roll.excitation.realisation`),
child 1 the ice loads (:mod:`roll.excitation.ice`, which splits it once more into
gaps, magnitudes and signs), child 2 the initial state where it is drawn
(:mod:`roll.mapping.capsize_probability`), so sea, ice and start of one trajectory are
independent and adding a stream changes none of the others.
"""
from __future__ import annotations

import numpy as np

from roll.params import ParameterError, check_range

__all__ = ["STREAMS", "check_seed", "check_trajectories", "trajectory_rng", "sub_rngs"]

#: stream number of each excitation within a trajectory's SeedSequence
STREAMS = {"sea": 0, "ice": 1, "start": 2}
SEED_MAX = 2**63 - 1


def check_seed(seed) -> int:
    """The seed as an int; :class:`ParameterError` (key ``seed``) unless it is an
    integer in [0, 2^63 - 1]."""
    return check_range("seed", seed, 0, SEED_MAX, integer=True)


def check_trajectories(trajectories) -> np.ndarray:
    """Trajectory indices as an int64 array: an int n means 0 .. n-1, else a sequence
    of integers >= 0; :class:`ParameterError` (key ``trajectories``) otherwise."""
    if isinstance(trajectories, (int, np.integer)) and not isinstance(trajectories, bool):
        n = check_range("trajectories", trajectories, 1, 10**9, integer=True)
        return np.arange(n, dtype=np.int64)
    idx = np.asarray(trajectories)
    if idx.ndim != 1 or idx.size == 0 or not np.issubdtype(idx.dtype, np.integer) \
            or idx.min() < 0:
        raise ParameterError("trajectories must be a count >= 1 or a non-empty sequence of "
                             f"integer indices >= 0, got {trajectories!r}", "trajectories")
    return idx.astype(np.int64)


def trajectory_rng(seed: int, i: int, stream: str) -> np.random.Generator:
    """The generator of trajectory ``i``'s ``stream`` (a key of :data:`STREAMS`):
    ``default_rng(SeedSequence(seed).spawn(n)[i].spawn(3)[STREAMS[stream]])``."""
    if stream not in STREAMS:
        raise ParameterError(f"stream = {stream!r} is not one of {', '.join(STREAMS)}", "stream")
    ss = np.random.SeedSequence(check_seed(seed), spawn_key=(int(i), STREAMS[stream]))
    return np.random.default_rng(ss)


def sub_rngs(seed: int, i: int, stream: str, n: int) -> list[np.random.Generator]:
    """``n`` independent generators below trajectory ``i``'s ``stream`` (its
    SeedSequence's children 0 .. n-1), e.g. one per kind of draw, so that the k-th
    draw of each kind does not depend on how many draws of another kind were made."""
    if stream not in STREAMS:
        raise ParameterError(f"stream = {stream!r} is not one of {', '.join(STREAMS)}", "stream")
    n = check_range("n", n, 1, 64, integer=True)
    key = (int(i), STREAMS[stream])
    return [np.random.default_rng(np.random.SeedSequence(check_seed(seed), spawn_key=key + (m,)))
            for m in range(n)]
