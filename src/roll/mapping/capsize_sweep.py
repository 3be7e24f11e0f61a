"""Sweeps of Monte Carlo capsize probability (issue 20): one call, one dataset.

A sweep is a list of points (model, e, sea spectrum, ice loads), one swept value per
point (sigma_F, the ice rate lambda, the mean |J|, e or the model), each a Monte Carlo
estimate from the same n trajectories' seeds (common random numbers: trajectory i of
every point draws its sea, ice and start from child i of ``SeedSequence(seed)``, so a
curve over sigma_F compares like with like).  :func:`capsize_sweep` returns one CF
dataset with a ``point`` dimension: the point's whole specification, P(capsize within
the exposure) with its Wilson interval, the survival curve with its band, the capsize
rate with its exact Poisson interval, the capsize time and impacts of every trajectory,
and the smallest probability the run resolves.

Fan-out (SLURM): :func:`sweep_trajectories` runs trajectories [i0, i1) of every point
(:func:`chunk_rows` splits 0 .. n - 1 into contiguous chunks) and
:func:`gather_sweep` joins the chunks and summarises them; since a trajectory depends
on its index only, the gathered dataset equals the one-chunk :func:`capsize_sweep`
bit for bit.  :func:`prefix_estimates` reads P at smaller n from the first
trajectories of one point (convergence with n), and :func:`forcing_sample` is the
sea a sweep runs on, sampled: one record and the Welch spectrum of many against S_F.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from roll.analysis.intervals import wilson_interval
from roll.excitation.ice import IceLoads
from roll.excitation.seeding import check_seed
from roll.excitation.spectrum import ForcingSpectrum
from roll.integrate.kernel import STATUS_CAPSIZED, STATUS_MEANINGS
from roll.io import PROVENANCE_KEYS, flag_attrs, var_attrs
from roll.mapping.capsize_probability import (run_trajectories, smallest_resolved, summarise,
                                              summary_attrs)
from roll.params import Numerics, ParameterError, RollParams, check_periods, check_range

__all__ = ["SweepPoint", "chunk_rows", "sweep_trajectories", "summarise_sweep", "gather_sweep",
           "capsize_sweep", "prefix_estimates", "forcing_sample"]

#: Attributes of a chunk that its gathered sweep does not keep.
CHUNK_ATTRS = ("rows_start", "rows_stop", "input_hash", "inputs_json", "Conventions")


@dataclass(frozen=True)
class SweepPoint:
    """One point of a sweep: the model and e, the sea (None: calm) and the ice loads
    (None: none); ``nu_ref`` the reference frequency of a point without a sea (its
    exposure is counted in periods 2 pi / nu_ref, the period of the ice rate)."""

    model: str
    e: float
    spectrum: ForcingSpectrum | None = None
    ice: IceLoads | None = None
    nu_ref: float = 0.9

    @property
    def nu(self) -> float:
        """The frequency of the run's grid and period: nu_p of the sea, else nu_ref."""
        return float(self.spectrum.nu_p) if self.spectrum is not None else float(self.nu_ref)


def chunk_rows(n: int, chunks: int, i: int) -> tuple[int, int]:
    """Trajectories (i0, i1) of chunk ``i`` of ``chunks`` near-equal contiguous chunks
    of 0 .. n - 1 (chunks <= n)."""
    n = check_periods("n", n, 1, 10_000_000)
    chunks = check_periods("chunks", chunks, 1, n)
    i = check_periods("chunk", i, 0, chunks - 1)
    return n * i // chunks, n * (i + 1) // chunks


def _point_vars(points: Sequence[SweepPoint], seed: int) -> dict:
    """The specification of every point as (point,) variables."""
    def num(f):
        return np.array([f(p) for p in points], dtype=float)

    def txt(f):
        return np.array([f(p) for p in points], dtype=str)

    sea = [p.spectrum for p in points]
    ice = [p.ice for p in points]
    nan = float("nan")
    rows = {
        "model": (txt(lambda p: p.model), "1", "impact model"),
        "e": (num(lambda p: p.e), "1", "coefficient of restitution e"),
        "nu_ref": (num(lambda p: p.nu), "1", "frequency ratio of the period T_p = 2 pi / nu_ref"),
        "spectrum": (np.array([s.name if s else "none" for s in sea], str), "1",
                     "spectrum of F(tau) (none: calm sea)"),
        "nu_p": (np.array([s.nu_p if s else nan for s in sea]), "1", "peak frequency ratio nu_p"),
        "gamma_spectrum": (np.array([s.gamma if s else nan for s in sea]), "1",
                           "JONSWAP peak enhancement gamma"),
        "sigma_f": (np.array([s.sigma_f if s else nan for s in sea]), "1",
                    "standard deviation sigma_F of F(tau)"),
        "ice_rate": (np.array([c.rate if c else 0.0 for c in ice]), "1",
                     "ice impulses per period T_p (lambda)"),
        "ice_mean": (np.array([c.mean if c else nan for c in ice]), "1", "mean |J| of an impulse"),
        "ice_distribution": (np.array([c.distribution if c else "none" for c in ice], str), "1",
                             "distribution of |J|"),
        "ice_sign": (np.array([c.sign if c else "none" for c in ice], str), "1", "sign of J"),
        "seed": (np.full(len(points), seed, np.int64), "1", "seed of trajectory i: child i"),
    }
    return {k: (("point",), v, var_attrs(u, name)) for k, (v, u, name) in rows.items()}


def _point_coord(values, swept):
    """The ``point`` coordinate: the swept values, or, where they are names (the
    models), the point index (a CF coordinate must be numeric and monotonic; the names
    are then the variable of that name, e.g. ``model``)."""
    vals = np.asarray(values)
    if np.issubdtype(vals.dtype, np.number):
        return ("point", vals.astype(float), var_attrs("1", f"swept value: {swept}"))
    return ("point", np.arange(vals.size), var_attrs("1", f"point index (swept: {swept}, "
                                                          f"named by variable {swept})"))


def _check_points(points, values):
    if not points or any(not isinstance(p, SweepPoint) for p in points):
        raise ParameterError("points must be a non-empty list of SweepPoint", "points")
    if len(values) != len(points):
        raise ParameterError(f"values: {len(values)} given for {len(points)} points "
                             "(allowed: one per point)", "values")


def sweep_trajectories(params: RollParams, points: Sequence[SweepPoint], values, swept: str,
                       seed: int, n: int, periods: int, numerics: Numerics = Numerics(),
                       start: str = "rest", n_components: int = 256, chunk: int = 256,
                       threads: int = 1, level: float = 0.95, rows=None,
                       progress=None) -> xr.Dataset:
    """Trajectories ``rows`` = (i0, i1) (default all n) of every point: a dataset of
    dims (point, trajectory) with the status, capsize time and impacts and the initial
    state, the points' specifications, and the run's settings as attributes.
    ``params`` gives the physics (zeta, gamma, C3, C5, q_i, ...); each point sets the
    model, e and nu.  ``progress`` is called with trajectories done."""
    _check_points(points, values)
    seed = check_seed(seed)
    n = check_periods("n", n, 1, 10_000_000)
    check_range("level", level, 0.5, 0.9999)
    i0, i1 = (0, n) if rows is None else (int(rows[0]), int(rows[1]))
    if not 0 <= i0 < i1 <= n:
        raise ParameterError(f"rows = ({i0}, {i1}): allowed 0 <= i0 < i1 <= n = {n}", "rows")
    m = i1 - i0
    status = np.zeros((len(points), m), np.int8)
    tau_end, q0, dq0 = np.zeros((3, len(points), m))
    impacts = np.zeros((len(points), m), np.int64)
    for j, pt in enumerate(points):
        p = params.replace(model=pt.model, e=float(pt.e), nu=pt.nu)
        tr = run_trajectories(p, pt.spectrum, seed, (i0, i1), periods, numerics, pt.ice, start,
                              n_components, min(chunk, m), threads, progress)
        status[j], tau_end[j], impacts[j] = tr["status"], tr["tau_end"], tr["impacts"]
        q0[j], dq0[j] = tr["q0"], tr["dq0"]
    capsized = status == STATUS_CAPSIZED
    dims = ("point", "trajectory")
    return xr.Dataset(
        {
            "status": (dims, status, var_attrs("1", "integration status", **flag_attrs(
                list(range(len(STATUS_MEANINGS))), list(STATUS_MEANINGS), dtype=np.int8))),
            "capsize_time": (dims, np.where(capsized, tau_end, np.nan), var_attrs(
                "1", "capsize time tau (NaN: survived the exposure)")),
            "impacts": (dims, impacts, var_attrs("1", "impacts on the barrier")),
            "q0": (dims, q0, var_attrs("1", "initial roll angle q0")),
            "dq0": (dims, dq0, var_attrs("1", "initial roll rate q0'")),
            **_point_vars(points, seed),
        },
        coords={"point": _point_coord(values, swept),
                "trajectory": ("trajectory", np.arange(i0, i1),
                               var_attrs("1", "trajectory index (its seed child)"))},
        attrs={**{k: v for k, v in params.as_dict().items() if k not in ("model", "e", "nu", "a")},
               "swept": swept, "seed": seed, "n_trajectories": n, "periods": periods,
               "start": start, "n_components": n_components, "level": level,
               "steps_per_period": numerics.steps_per_period, "rows_start": i0, "rows_stop": i1,
               "smallest_resolved_probability": smallest_resolved(n, level),
               "title": f"Monte Carlo capsize probability against {swept}"},
    )


def summarise_sweep(ds: xr.Dataset) -> xr.Dataset:
    """The estimates of every point from all n trajectories of ``ds`` (a
    :func:`sweep_trajectories` dataset of rows 0 .. n - 1): adds the capsize count,
    P with its Wilson interval, the survival curve and its band (dim ``period``), the
    capsize rate with its Poisson interval and the exposure at risk."""
    n, periods, level = int(ds.attrs["n_trajectories"]), int(ds.attrs["periods"]), float(ds.attrs["level"])
    if not np.array_equal(ds.trajectory.values, np.arange(n)):
        raise ParameterError(f"trajectories: the sweep needs all of 0 .. {n - 1} once "
                             f"(got {ds.sizes['trajectory']})", "trajectories")
    cols: dict = {}
    for j in range(ds.sizes["point"]):
        t = ds.capsize_time.values[j]
        sm = summarise(np.isfinite(t), np.nan_to_num(t), periods, float(ds.nu_ref.values[j]), level)
        for k, v in sm.items():
            cols.setdefault(k, []).append(v)
    at = summary_attrs(level)
    pt, pp = ("point",), ("point", "period")
    out = ds.copy()
    out = out.assign_coords(period=("period", np.arange(1, periods + 1),
                                    var_attrs("1", "exposure in peak periods T_p")))
    for v in ("survival", "survival_lower", "survival_upper"):
        out[v] = (pp, np.array(cols[v]), at[v])
    for name, key in (("probability", "p"), ("rate", "rate")):
        for end in ("", "_lower", "_upper"):
            out[f"capsize_{name}{end}"] = (pt, np.array(cols[key + end], float), at[f"capsize_{name}{end}"])
    out["capsized_count"] = (pt, np.array(cols["k"], np.int64), var_attrs("1", "trajectories capsized"))
    out["exposure"] = (pt, np.array(cols["exposure"]), var_attrs("1", "peak periods at risk, all trajectories"))
    out.attrs = {k: v for k, v in ds.attrs.items() if k not in CHUNK_ATTRS}
    return out


def gather_sweep(parts: Sequence[xr.Dataset]) -> xr.Dataset:
    """The sweep from its chunks (:func:`sweep_trajectories` datasets of the same sweep
    over disjoint rows, any order): concatenated along ``trajectory`` and summarised;
    equal to :func:`capsize_sweep` in one chunk, bit for bit."""
    if not parts:
        raise ParameterError("gather_sweep needs at least one chunk", "chunks")
    parts = sorted(parts, key=lambda d: int(d.trajectory.values[0]))
    point_vars = [v for v in parts[0].data_vars if parts[0][v].dims == ("point",)]
    traj = [p.drop_vars(point_vars) for p in parts]
    ds = xr.concat(traj, dim="trajectory", data_vars="minimal", coords="minimal",
                   compat="equals", combine_attrs="override")
    for v in point_vars:
        if any(not parts[0][v].equals(p[v]) for p in parts[1:]):
            raise ParameterError(f"chunks: {v} differs between chunks (allowed: chunks of one "
                                 "sweep)", "chunks")
        ds[v] = parts[0][v]
    ds = ds[list(parts[0].data_vars)]
    ds.attrs = {k: v for k, v in parts[0].attrs.items() if k not in PROVENANCE_KEYS}
    return summarise_sweep(ds)


def capsize_sweep(params: RollParams, points: Sequence[SweepPoint], values, swept: str,
                  seed: int, n: int, periods: int, numerics: Numerics = Numerics(),
                  start: str = "rest", n_components: int = 256, chunk: int = 256,
                  threads: int = 1, level: float = 0.95, progress=None) -> xr.Dataset:
    """The whole sweep in one call: :func:`sweep_trajectories` of all n trajectories,
    summarised (:func:`summarise_sweep`)."""
    return summarise_sweep(sweep_trajectories(params, points, values, swept, seed, n, periods,
                                              numerics, start, n_components, chunk, threads,
                                              level, None, progress))


def prefix_estimates(ds: xr.Dataset, point, n_values) -> xr.Dataset:
    """P(capsize) of one point of a sweep (``point``: its swept value) from its first
    n trajectories, for each n of ``n_values`` (<= the sweep's n): dim ``n`` with P,
    its Wilson interval and the smallest resolved probability (convergence with n;
    the estimates are nested, not independent)."""
    n_all, level = int(ds.attrs["n_trajectories"]), float(ds.attrs["level"])
    sel = ds.sel(point=point)
    ns = np.array(sorted({check_periods("n", int(v), 1, n_all) for v in n_values}), np.int64)
    capsized = np.isfinite(sel.capsize_time.values)
    k = np.array([int(capsized[:m].sum()) for m in ns])
    lo, hi = wilson_interval(k, ns, level)
    return xr.Dataset(
        {"capsize_probability": (("n",), k / ns, var_attrs("1", "probability of capsize within the exposure")),
         "capsize_probability_lower": (("n",), lo, var_attrs("1", f"{level:.0%} Wilson interval, lower end")),
         "capsize_probability_upper": (("n",), hi, var_attrs("1", f"{level:.0%} Wilson interval, upper end")),
         "smallest_resolved_probability": (("n",), np.array([smallest_resolved(m, level) for m in ns]),
                                           var_attrs("1", "Wilson upper end at zero capsizes"))},
        coords={"n": ("n", ns, var_attrs("1", "trajectories (the first n of the sweep)"))},
        attrs={"point": str(point), "swept": ds.attrs["swept"], "level": level})


def forcing_sample(spectrum: ForcingSpectrum, seed: int, records: int, periods: int,
                   numerics: Numerics = Numerics(), n_components: int = 256,
                   segment_periods: int = 32, fraction: float = 0.95) -> xr.Dataset:
    """The sea of a sweep, sampled: the record F(tau) of trajectory 0 and the Welch
    spectrum (scipy.signal.welch, Hann segments of ``segment_periods`` peak periods,
    averaged over ``records`` trajectories, resampled to 32 values per period) against
    the target S_F(nu), one-sided in nu; attributes: the band holding ``fraction`` of
    sigma_F^2 and the largest relative deviation inside it."""
    from scipy.signal import welch  # noqa: PLC0415

    from roll.integrate.forced import ForcedExcitation, forced_grid  # noqa: PLC0415

    records = check_periods("records", records, 1, 100_000)
    periods = check_periods("periods", periods, 1, 100_000)
    segment_periods = check_periods("segment_periods", segment_periods, 1, periods)
    check_range("fraction", fraction, 0.5, 0.999)
    p = RollParams(nu=float(spectrum.nu_p))
    h, n_steps = forced_grid(p, periods, numerics)
    table = ForcedExcitation.from_sea(spectrum, seed, np.arange(records), p, periods, numerics,
                                      n_components).table[:, :2 * n_steps + 1]
    dt_table = 0.5 * h  # the table is on the half-step grid tau_j = j h / 2
    stride = max(1, (2 * n_steps // periods) // 32)
    x = table[:, ::stride]
    dt = dt_table * stride
    f, pxx = welch(x, fs=1.0 / dt, nperseg=int(round(segment_periods * 2 * math.pi / spectrum.nu_p / dt)),
                   axis=-1)
    nu, s_welch = 2.0 * math.pi * f, pxx.mean(axis=0) / (2.0 * math.pi)
    target = spectrum.density(nu)
    lo, hi = spectrum.quantile_band(fraction)
    inside = (nu >= lo) & (nu <= hi)
    dev = float(np.max(np.abs(s_welch[inside] / target[inside] - 1.0))) if inside.any() else float("nan")
    tau = np.arange(table.shape[1]) * dt_table
    return xr.Dataset(
        {"forcing": (("tau",), table[0], var_attrs("1", "F(tau) of trajectory 0")),
         "welch": (("nu",), s_welch, var_attrs("1", f"Welch spectrum of F, mean of {records} records")),
         "target": (("nu",), target, var_attrs("1", "target spectrum S_F(nu)"))},
        coords={"tau": ("tau", tau, var_attrs("1", "nondimensional time tau")),
                "nu": ("nu", nu, var_attrs("1", "frequency ratio nu"))},
        attrs={"spectrum": spectrum.name, "nu_p": spectrum.nu_p, "gamma_spectrum": spectrum.gamma,
               "sigma_f": spectrum.sigma_f, "seed": check_seed(seed), "records": records,
               "periods": periods, "segment_periods": segment_periods, "n_components": n_components,
               "steps_per_period": numerics.steps_per_period, "band_fraction": fraction,
               "band_lower": lo, "band_upper": hi, "band_max_deviation": dev,
               "band_bins": int(inside.sum()), "sample_variance": float(np.var(table)),
               "title": f"Forcing sample, {spectrum.name} nu_p = {spectrum.nu_p}"},
    )
