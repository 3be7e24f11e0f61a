"""Safe basins over the grazing orbit (thesis section 3.3, Fig. 3.4) and the
stability fraction S_f.

The grid is n x n over (z0, z0') = (q0 - q_i, q0') with z0 in [0, -2 q_i] and
z0' in [-sqrt(2 H_g), sqrt(2 H_g)], end points included
(:func:`roll.mapping.sampling.basin_grid`); a point is inside the grazing orbit
when H = z0'^2/2 + V(q0) <= H_g.  Points outside are not integrated.  A safe
point is one that does not capsize within the run; S_f = safe / inside (the
thesis's "stability fraction", an integrity measure in the sense of Soliman &
Thompson, J. Sound Vib. 135 (1989) 453).  The safe trajectories are labelled by
the attractor they reach (:func:`roll.mapping.attractors.label_attractors`),
attractors numbered by decreasing basin size.  S_f over a (nu, a) grid, the
integrity chart, is in :mod:`roll.mapping.charts`.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.integrate.batch import BatchResult, run_batch
from roll.integrate.kernel import STATUS_MEANINGS
from roll.io import flag_attrs, var_attrs
from roll.mapping.attractors import LABEL_CAPSIZED, LABEL_OUTSIDE, label_attractors
from roll.mapping.sampling import basin_grid
from roll.params import Numerics, ParameterError, RollParams, check_periods
from roll.physics import grazing_energy
from roll.models import restitution

__all__ = ["BASIN_OUTSIDE", "BASIN_SAFE", "BASIN_CAPSIZED", "BASIN_MEANINGS", "LABEL_OTHER",
           "stability_fraction", "basin_sweep", "basin_sweep_pair", "compute_basin",
           "convergence_study"]

BASIN_OUTSIDE, BASIN_SAFE, BASIN_CAPSIZED = 0, 1, 2
BASIN_MEANINGS = "outside_grazing_orbit safe capsized"
LABEL_OTHER = -3  # a periodic attractor beyond the max_attractors largest basins
ATTRACTOR_MEANINGS = ("other_periodic_attractor", "outside_grazing_orbit", "capsized",
                      "unresolved_not_periodic_in_window")  # values -3 .. 0; m >= 1: attractor_m
DEFAULT_WINDOW = 64
DEFAULT_MAX_ATTRACTORS = 16


def stability_fraction(n_safe: int, n_inside: int) -> tuple[float, float]:
    """S_f = safe / inside and its sampling standard error sqrt(S(1-S)/N)."""
    if n_inside <= 0:
        raise ParameterError("no grid point lies inside the grazing orbit", "n")
    s = n_safe / n_inside
    return s, float(np.sqrt(s * (1.0 - s) / n_inside))


def _one_basin(params, z0, dz0, inside, periods, numerics, threads, window, max_attractors,
               progress=None, start=None):
    """Arrays of one basin (one forcing amplitude) on a prepared grid, and the run of
    its inside points (:class:`roll.integrate.batch.BatchResult`); ``start``: a run of
    the inside points after ``start_periods`` periods to continue, as (result,
    start_periods)."""
    iz, iv = np.nonzero(inside)
    keep = min(window, periods + 1)
    if start is None:
        res = run_batch(params, z0[iz] + params.qi, dz0[iv], periods, numerics, threads,
                        keep_periods=keep, progress=progress)
    else:
        res = _continued(params, *start, periods, numerics, threads, keep, progress)
    return _basin_arrays(inside, res, max_attractors), res


def _continued(params, base, base_periods, periods, numerics, threads, keep, progress):
    """The run of ``periods`` periods of the trajectories of ``base`` (a run of
    ``base_periods``): those that completed it go on from their native end states
    (:func:`roll.integrate.batch.run_batch`'s ``native``: step for step the longer
    run), the others keep their outcome.  ``tau_end`` of a survivor is the longer
    run's own (n_steps h), of a later capsize base_periods T + the continuation's
    (equal to rounding).  The kept window must lie in the continuation, periods >=
    base_periods + max(1, keep - 1): :func:`basin_sweep_pair`, the caller, checks it
    before any run."""
    rest = periods - base_periods
    alive = np.flatnonzero(base.status == 0)
    out = run_batch(params, None, None, rest, numerics, threads, keep_periods=keep,
                    progress=progress, native=base.final_native[alive])
    n = base.status.size
    status, tau_end = base.status.copy(), base.tau_end.copy()
    n_imp, n_stick = base.n_impacts.copy(), base.n_sticks.copy()
    final, final_native = np.full((n, 2), np.nan), np.full((n, 3), np.nan)
    strobe, imp_window = np.full((n, keep, 2), np.nan), np.zeros(n, np.int64)
    N = out.steps_per_period_effective
    status[alive] = out.status
    tau_end[alive] = np.where(out.status == 0, periods * N * (2.0 * np.pi / params.nu / N),
                              base_periods * params.period + out.tau_end)
    n_imp[alive] += out.n_impacts
    n_stick[alive] += out.n_sticks
    final[alive], final_native[alive] = out.final, out.final_native
    strobe[alive], imp_window[alive] = out.strobe, out.impacts_window
    return BatchResult(status, tau_end, n_imp, n_stick, final, strobe, imp_window,
                       final_native, N, base.kernel_seconds + out.kernel_seconds)


def _basin_arrays(inside, res, max_attractors):
    """Arrays of one basin from the run ``res`` of its inside points."""
    iz, iv = np.nonzero(inside)
    shape = inside.shape
    basin = np.full(shape, BASIN_OUTSIDE, np.int8)
    basin[iz, iv] = np.where(res.capsized, BASIN_CAPSIZED, BASIN_SAFE)
    t_cap = np.full(shape, np.nan)
    t_cap[iz, iv] = np.where(res.capsized, res.tau_end, np.nan)
    n_imp = np.full(shape, -1, np.int32)
    n_imp[iz, iv] = res.n_impacts
    status = np.full(shape, -1, np.int8)
    status[iz, iv] = res.status
    safe = res.status == 0
    lab, per, ipp, table = label_attractors(res.strobe, res.impacts_window, safe)
    # order attractors by basin size (then period, q) so labels are deterministic
    order = sorted(range(len(table.count)),
                   key=lambda m: (-table.count[m], table.period[m], table.q[m], table.dq[m]))
    relabel = np.full(len(order) + 1, LABEL_OTHER, np.int32)
    relabel[0] = 0
    for new, m in enumerate(order[:max_attractors]):
        relabel[m + 1] = new + 1
    lab = np.where(lab >= 0, relabel[np.clip(lab, 0, None)], lab)
    attractor = np.full(shape, LABEL_OUTSIDE, np.int16)
    attractor[iz, iv] = lab
    period = np.full(shape, -1, np.int8)
    period[iz, iv] = np.where(safe, per, -1)
    n_inside = int(inside.sum())
    att = {k: np.full(max_attractors, np.nan) for k in ("q", "dq", "ipp", "frac")}
    att_period = np.zeros(max_attractors, np.int8)
    for new, m in enumerate(order[:max_attractors]):
        att_period[new] = table.period[m]
        att["ipp"][new] = table.impacts_per_period[m]
        att["q"][new] = table.q[m]
        att["dq"][new] = table.dq[m]
        att["frac"][new] = table.count[m] / n_inside
    n_safe = int(np.sum(basin == BASIN_SAFE))
    sf, se = stability_fraction(n_safe, n_inside)
    return dict(basin=basin, capsize_time=t_cap, n_impacts=n_imp, status=status,
                attractor=attractor, period=period, att_period=att_period, att=att,
                n_attractors=len(order), n_safe=n_safe, sf=sf, se=se,
                unresolved_fraction=float(np.sum(lab == 0)) / n_inside)


def basin_sweep(params: RollParams, a_values, n: int, periods: int,
                numerics: Numerics = Numerics(), threads: int = 1,
                window: int = DEFAULT_WINDOW, max_attractors: int = DEFAULT_MAX_ATTRACTORS,
                progress=None) -> xr.Dataset:
    """Safe basins for every forcing amplitude in ``a_values`` (dimension ``a``).

    Each amplitude is integrated independently, so a sweep split into chunks of
    ``a`` and concatenated is identical to the whole sweep.  ``progress``, if
    given, is called with the number of trajectories finished (of
    ``len(a_values)`` x the points inside the grazing orbit) as they finish.
    """
    periods, window, max_attractors, a_values = _checked(periods, window, max_attractors,
                                                         a_values)
    z0, dz0, inside = basin_grid(params, n)
    parts = [_one_basin(params.replace(a=float(a)), z0, dz0, inside, periods, numerics,
                        threads, window, max_attractors, progress)[0] for a in a_values]
    return _basin_dataset(params, a_values, parts, z0, dz0, inside, periods, numerics,
                          window, max_attractors)


def basin_sweep_pair(params: RollParams, a_values, n: int, periods: int, a_long,
                     periods_long: int, numerics: Numerics = Numerics(), threads: int = 1,
                     window: int = DEFAULT_WINDOW,
                     max_attractors: int = DEFAULT_MAX_ATTRACTORS,
                     progress=None) -> tuple[xr.Dataset, xr.Dataset]:
    """A sweep after ``periods`` and its long-run twin after ``periods_long`` at the
    amplitudes ``a_long``: ``(basin_sweep(params, a_values, n, periods, ...),
    basin_sweep(params, a_long, n, periods_long, ...))``, where a twin amplitude that
    is also in ``a_values`` continues the short run's trajectories from their states
    after ``periods`` instead of starting again (step for step the same integration,
    so the same basins, labels and S_f; capsize times equal to rounding).  The
    window must lie in the continuation: ``periods_long >= periods + window - 1``."""
    periods, window, max_attractors, a_values = _checked(periods, window, max_attractors,
                                                         a_values)
    periods_long, _, _, a_long = _checked(periods_long, window, max_attractors, a_long)
    keep = min(window, periods_long + 1)
    if periods_long < periods + max(1, keep - 1):
        raise ParameterError(f"periods_long = {periods_long} is too short to continue "
                             f"runs of {periods} periods with a window of {keep} samples: "
                             f"allowed >= {periods + max(1, keep - 1)}", "periods_long")
    z0, dz0, inside = basin_grid(params, n)
    parts, long_parts = [], {}
    for a in a_values:
        p = params.replace(a=float(a))
        arrays, res = _one_basin(p, z0, dz0, inside, periods, numerics, threads, window,
                                 max_attractors, progress)
        parts.append(arrays)
        if np.any(a_long == a):
            long_parts[float(a)] = _one_basin(p, z0, dz0, inside, periods_long, numerics,
                                              threads, window, max_attractors, progress,
                                              start=(res, periods))[0]
    for a in a_long:
        if float(a) not in long_parts:
            long_parts[float(a)] = _one_basin(params.replace(a=float(a)), z0, dz0, inside,
                                              periods_long, numerics, threads, window,
                                              max_attractors, progress)[0]
    return (_basin_dataset(params, a_values, parts, z0, dz0, inside, periods, numerics,
                           window, max_attractors),
            _basin_dataset(params, a_long, [long_parts[float(a)] for a in a_long], z0, dz0,
                           inside, periods_long, numerics, window, max_attractors))


def _checked(periods, window, max_attractors, a_values):
    periods = check_periods("periods", periods, 1)
    window = check_periods("window", window, 2, 100000)
    max_attractors = check_periods("max_attractors", max_attractors, 1, 1000)
    a_values = np.asarray(a_values, dtype=float).ravel()
    if a_values.size == 0:
        raise ParameterError("a: the sweep needs at least one amplitude", "a")
    return periods, window, max_attractors, a_values


def _basin_dataset(params, a_values, parts, z0, dz0, inside, periods, numerics, window,
                   max_attractors) -> xr.Dataset:
    """The dataset of :func:`basin_sweep` from the arrays of each amplitude."""

    def stack(key):
        return np.stack([p[key] for p in parts])

    def stack_att(key):
        return np.stack([p["att"][key] for p in parts])

    grid = ("a", "z0", "dz0")
    n_inside = int(inside.sum())
    ds = xr.Dataset(
        {
            "basin": (grid, stack("basin"), var_attrs(
                "1", "safe basin over the grazing orbit",
                flag_values=np.array([0, 1, 2], np.int8), flag_meanings=BASIN_MEANINGS)),
            "capsize_time": (grid, stack("capsize_time"), var_attrs("1", "nondimensional time to capsize")),
            "n_impacts": (grid, stack("n_impacts"), var_attrs(
                "1", "number of impacts before capsize or end of run",
                comment="-1 outside the grazing orbit (not integrated)")),
            "status": (grid, stack("status"), var_attrs(
                "1", "integrator outcome", flag_values=np.arange(-1, 3, dtype=np.int8),
                flag_meanings="outside_grazing_orbit " + " ".join(STATUS_MEANINGS))),
            "attractor": (grid, stack("attractor"), var_attrs(
                "1", "attractor reached (value of the attractor_id coordinate)",
                comment="values >= 1 are the attractor_id of the attractor reached",
                **flag_attrs([LABEL_OTHER, LABEL_OUTSIDE, LABEL_CAPSIZED, 0,
                              *range(1, max_attractors + 1)],
                             [*ATTRACTOR_MEANINGS,
                              *(f"attractor_{m}" for m in range(1, max_attractors + 1))],
                             dtype=np.int16))),
            "period": (grid, stack("period"), var_attrs(
                "1", "stroboscopic period of the safe trajectory",
                comment="0: no period <= 32 in the window; -1: capsized or outside the orbit")),
            "stability_fraction": ("a", np.array([p["sf"] for p in parts]), var_attrs(
                "1", "stability fraction S_f = safe / inside grazing orbit")),
            "stability_fraction_stderr": ("a", np.array([p["se"] for p in parts]), var_attrs(
                "1", "sampling standard error of S_f, sqrt(S_f (1 - S_f) / N_inside)")),
            "n_safe": ("a", np.array([p["n_safe"] for p in parts], np.int64), var_attrs(
                "1", "number of safe initial conditions")),
            "unresolved_fraction": ("a", np.array([p["unresolved_fraction"] for p in parts]), var_attrs(
                "1", "fraction of inside points safe but not periodic in the window")),
            "n_attractors": ("a", np.array([p["n_attractors"] for p in parts], np.int64), var_attrs(
                "1", "number of distinct periodic attractors found")),
            "attractor_period": (("a", "attractor_id"), stack("att_period"), var_attrs(
                "1", "period of the attractor in forcing periods (0: unused slot)")),
            "attractor_impacts_per_period": (("a", "attractor_id"), stack_att("ipp"), var_attrs(
                "1", "impacts per forcing period on the attractor")),
            "attractor_q": (("a", "attractor_id"), stack_att("q"), var_attrs(
                "1", "representative stroboscopic roll angle (smallest q of the cycle)")),
            "attractor_dq": (("a", "attractor_id"), stack_att("dq"), var_attrs(
                "1", "roll rate at the representative stroboscopic point")),
            "attractor_fraction": (("a", "attractor_id"), stack_att("frac"), var_attrs(
                "1", "basin fraction: share of the inside points attracted")),
        },
        coords={
            "a": ("a", a_values, var_attrs("1", "excitation amplitude a")),
            "z0": ("z0", z0, var_attrs("1", "initial Zhuravlev coordinate z0 = q0 - q_i")),
            "dz0": ("dz0", dz0, var_attrs("1", "initial roll rate z0' = q0'")),
            "attractor_id": ("attractor_id", np.arange(1, max_attractors + 1, dtype=np.int16),
                          var_attrs("1", "attractor index (by decreasing basin size)")),
            "inside": (("z0", "dz0"), inside.astype(np.int8), var_attrs(
                "1", "inside the grazing orbit H <= H_g", flag_values=np.array([0, 1], np.int8),
                flag_meanings="outside inside")),
        },
        attrs={
            **{k: v for k, v in params.as_dict().items() if k != "a"},
            "periods": periods,
            "steps_per_period": numerics.steps_per_period,
            "steps_per_period_effective": numerics.effective_steps(params),
            "max_events_per_step": numerics.max_events_per_step,
            "grid_n": int(len(z0)),
            "attractor_window": window,
            "grazing_energy": grazing_energy(params.qi, params.c3, params.c5),
            "n_inside": n_inside,
            "zeta_effective_formula": "zeta + (1-e^2) nu / pi" if params.eqdamp_reading == "pi"
            else "zeta + (1-e^2) nu / (2 pi)",
            "title": f"safe basins, model {params.model}, nu = {params.nu}",
        },
    )
    return ds


def compute_basin(params: RollParams, n: int, periods: int, numerics: Numerics = Numerics(),
                  threads: int = 1, window: int = DEFAULT_WINDOW, progress=None) -> xr.Dataset:
    """One basin (the amplitude of ``params``); S_f and its standard error are
    also global attributes ``stability_fraction`` / ``stability_fraction_stderr``.
    ``progress``: as in :func:`basin_sweep`."""
    ds = basin_sweep(params, [params.a], n, periods, numerics, threads, window,
                     progress=progress).isel(a=0)
    ds.attrs.update(
        a=params.a,
        n_safe=int(ds.n_safe),
        stability_fraction=float(ds.stability_fraction),
        stability_fraction_stderr=float(ds.stability_fraction_stderr),
        restitution_applied=restitution(params),
        zeta_effective=params.zeta_effective,
        title=f"safe basin, model {params.model}, nu = {params.nu}, a = {params.a}",
    )
    return ds


def convergence_study(params: RollParams, base_n: int, base_periods: int, numerics: Numerics,
                      n_values, periods_values, steps_values, threads: int = 1) -> xr.Dataset:
    """S_f of one case against run length, grid size and step (others at base).

    The run-length curve uses one run of max(periods_values) periods per point,
    counting as safe at N the points not capsized by tau = N T (identical to
    separate runs of N periods, since the integration does not depend on where
    it stops)."""
    n_values = [check_periods("n", v, 3, 4001) for v in n_values]
    periods_values = sorted(check_periods("periods", v, 1) for v in periods_values)
    steps_values = [check_periods("steps_per_period", v, 8, 65536) for v in steps_values]
    z0, dz0, inside = basin_grid(params, base_n)
    iz, iv = np.nonzero(inside)
    q0, dq0 = z0[iz] + params.qi, dz0[iv]
    n_in = int(inside.sum())
    res = run_batch(params, q0, dq0, periods_values[-1], numerics, threads)
    by_periods = [stability_fraction(int(np.sum(~(res.capsized & (res.tau_end <= N * params.period)))),
                                     n_in) for N in periods_values]
    by_n = []
    for n in n_values:
        z, d, ins = basin_grid(params, n)
        jz, jv = np.nonzero(ins)
        r = run_batch(params, z[jz] + params.qi, d[jv], base_periods, numerics, threads)
        by_n.append(stability_fraction(int(np.sum(r.status == 0)), int(ins.sum())))
    by_steps = []
    for N in steps_values:
        r = run_batch(params, q0, dq0, base_periods,
                      Numerics(N, numerics.max_events_per_step), threads)
        by_steps.append(stability_fraction(int(np.sum(r.status == 0)), n_in))

    def var(dim, pairs, what):
        return {
            f"sf_vs_{what}": (dim, np.array([p[0] for p in pairs]), var_attrs(
                "1", f"stability fraction against {what}")),
            f"sf_stderr_vs_{what}": (dim, np.array([p[1] for p in pairs]), var_attrs(
                "1", f"sampling standard error of S_f against {what}")),
        }

    return xr.Dataset(
        {**var("periods", by_periods, "periods"), **var("grid_n", by_n, "grid_n"),
         **var("steps_per_period", by_steps, "steps_per_period")},
        coords={
            "periods": ("periods", np.array(periods_values), var_attrs("1", "forcing periods integrated")),
            "grid_n": ("grid_n", np.array(n_values), var_attrs("1", "grid points per axis")),
            "steps_per_period": ("steps_per_period", np.array(steps_values),
                                 var_attrs("1", "RK4 steps per forcing period")),
        },
        attrs={**params.as_dict(), "base_grid_n": base_n, "base_periods": base_periods,
               "base_steps_per_period": numerics.steps_per_period,
               "title": f"convergence of S_f, model {params.model}, nu = {params.nu}, a = {params.a}"},
    )
