"""Continuation of attractors over a parameter (the forcing amplitude a, or nu):
seed, find, match (Attractors.jl's ``AttractorSeedContinueMatch`` in spirit).

At each parameter value p_k, in increasing order:

1. :func:`roll.mapping.attractor_basins.find_attractors` labels the grid; the
   stroboscopic points of every attractor found at p_{k-1} are integrated beside
   the grid as seeds, so an attractor whose basin has become smaller than a grid
   cell is still followed (it then has basin share 0).
2. The attractors of p_k are matched to those of p_{k-1} by the point-set
   distance of their stroboscopic points
   (:func:`~roll.mapping.attractor_basins.point_set_distance`), optimally
   (``scipy.optimize.linear_sum_assignment``), a pair matching when its distance
   is at most ``match_distance`` and both are attractors (periodic or chaotic;
   kind and period may change along a branch: a period doubling keeps the id).
3. Matched attractors keep their global id; an unmatched new attractor is a
   *birth* (new id); an unmatched old one is a *merge* when it lies within
   ``match_distance`` of a new attractor that already carries another id, else a
   *death*.  Transients and unsettled groups are not continued (they get ids
   but never match).

Continuation is sequential in p (each value depends on the previous), unlike
the other mappers; every value's grid run is still the same as an independent
run, only the seeds differ.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from roll.mapping.attractor_basins import (KIND_CHAOTIC, KIND_PERIODIC, Attractor,
                                           AttractorBasin, find_attractors, point_set_distance)
from roll.params import Numerics, ParameterError, RollParams, check_range

__all__ = ["Event", "ContinuationStep", "match_attractors", "continue_attractors"]

CONTINUED = (KIND_PERIODIC, KIND_CHAOTIC)


@dataclass
class Event:
    """One change along the continuation: ``kind`` birth / death / merge /
    bifurcation (kind or period changed along a branch), at parameter ``value``,
    of global id ``attractor`` (``into``: the id it merged into)."""

    kind: str
    value: float
    attractor: int
    into: int = -1
    text: str = ""


@dataclass
class ContinuationStep:
    """One parameter value: its basin and each attractor's global id."""

    value: float
    basin: AttractorBasin
    ids: np.ndarray  # global id of basin.attractors[m]


def match_attractors(old: list[Attractor], new: list[Attractor], match_distance: float):
    """Optimal one-to-one matching (module docstring, step 2): returns a list of
    (i_old, j_new) pairs and the distance matrix."""
    cost = np.full((len(old), len(new)), np.inf)
    for i, a in enumerate(old):
        for j, b in enumerate(new):
            if a.kind in CONTINUED and b.kind in CONTINUED:
                cost[i, j] = point_set_distance(a.points, b.points)
    if not cost.size:
        return [], cost
    big = 1e6
    rows, cols = linear_sum_assignment(np.where(np.isfinite(cost), cost, big))
    pairs = [(int(i), int(j)) for i, j in zip(rows, cols) if cost[i, j] <= match_distance]
    return pairs, cost


def continue_attractors(params: RollParams, parameter: str, values, n: int, periods: int,
                        settle: int, numerics: Numerics = Numerics(), threads: int = 1,
                        window: int = 64, match_distance: float = 0.1, seed: bool = True,
                        check_doubling: bool = False, progress=None):
    """Follow the attractors of ``params`` over ``parameter`` ('a' or 'nu') at
    ``values`` (sorted ascending).  Returns (steps, events, n_ids): a
    :class:`ContinuationStep` per value, the list of :class:`Event` and the
    number of global ids issued."""
    if parameter not in ("a", "nu"):
        raise ParameterError(f"parameter = {parameter!r} is not one of ('a', 'nu')", "parameter")
    check_range("match_distance", match_distance, 0.0, 1.0, lo_open=True)
    values = np.sort(np.asarray(values, float).ravel())
    if values.size == 0:
        raise ParameterError(f"{parameter}: the continuation needs at least one value", parameter)
    steps: list[ContinuationStep] = []
    events: list[Event] = []
    next_id = 1
    prev: list[Attractor] = []
    prev_ids = np.zeros(0, np.int64)
    for v in values:
        p = params.replace(**{parameter: float(v)})
        seeds = None
        if seed and prev:
            seeds = np.concatenate([a.points for a in prev if a.kind in CONTINUED] or [np.zeros((0, 2))])
        basin = find_attractors(p, n, periods, settle, numerics, threads, window, seeds=seeds,
                                check_doubling=check_doubling, progress=progress)
        new = basin.attractors
        ids = np.zeros(len(new), np.int64)
        pairs, cost = match_attractors(prev, new, match_distance)
        taken = {j for _, j in pairs}
        for i, j in pairs:
            ids[j] = prev_ids[i]
            a, b = prev[i], new[j]
            if (a.kind, a.period) != (b.kind, b.period):
                events.append(Event("bifurcation", float(v), int(ids[j]),
                                    text=f"{a.describe()} -> {b.describe()}"))
        for j in range(len(new)):
            if j not in taken:
                ids[j] = next_id
                next_id += 1
                if new[j].kind in CONTINUED:
                    events.append(Event("birth", float(v), int(ids[j]), text=new[j].describe()))
        matched_old = {i for i, _ in pairs}
        for i, a in enumerate(prev):
            if i in matched_old or a.kind not in CONTINUED:
                continue
            near = [j for j in taken if cost[i, j] <= match_distance]
            if near:
                events.append(Event("merge", float(v), int(prev_ids[i]), into=int(ids[near[0]]),
                                    text=a.describe()))
            else:
                events.append(Event("death", float(v), int(prev_ids[i]), text=a.describe()))
        steps.append(ContinuationStep(float(v), basin, ids))
        prev, prev_ids = new, ids
    return steps, events, next_id - 1
