"""Figure of the first-passage check (issue 20): Monte Carlo against stochastic averaging.

* :func:`first_passage_figure` - (a) per case (smooth, barrier with each e) the Monte
  Carlo mean first-passage time to H_c with its 95 % interval, the averaged value
  beside it, and the Monte Carlo mean time until q passes q_c; (b) the empirical
  survival of the passage times to H_c (fraction of trajectories that have not reached
  H_c) against the exponential law with the averaged mean, exp(-tau / T_avg).

Input: the dataset of :func:`roll.mapping.first_passage.first_passage_comparison`;
times are drawn in peak periods T_p = 2 pi / nu_p.  Signature as in
:mod:`roll.plots.integrity`: ``(datasets, entry, out, thesis_figure, caption, **_)``.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr
from matplotlib.lines import Line2D

from roll.plots import style

__all__ = ["first_passage_figure", "FIGURES"]

#: Horizontal offsets of the three markers of one case in panel (a).
OFFSETS = (-0.2, 0.0, 0.2)


def _case_label(name: str, sep: str = ", ") -> str:
    return "smooth" if name == "smooth" else f"barrier{sep}${name.replace('e=', 'e = ')}$"


def _means_panel(ax, ds: xr.Dataset, t_p: float) -> list:
    """Panel (a): one colour per case (as in panel (b)), one marker per quantity."""
    cases = [str(c) for c in ds["case"].values]
    rows = [("mean_energy_passage", "o", "Monte Carlo, $H$ reaches $H_c$", True),
            ("theory_mean_passage", "s", "stochastic averaging, $H$ reaches $H_c$", False),
            ("mean_capsize_time", "^", "Monte Carlo, $q$ passes $q_c$", True)]
    handles = []
    for k, (var, marker, label, has_ci) in enumerate(rows):
        for c in range(len(cases)):
            colour = style.series_style(c)["color"]
            y = float(ds[var].values[c]) / t_p
            kw = {"color": colour, "marker": marker, "ms": 5, "ls": "none"}
            if has_ci:
                err = [[y - float(ds[f"{var}_lower"].values[c]) / t_p],
                       [float(ds[f"{var}_upper"].values[c]) / t_p - y]]
                ax.errorbar([c + OFFSETS[k]], [y], yerr=err, capsize=3, lw=1.0, **kw)
            else:
                ax.plot([c + OFFSETS[k]], [y], mfc="none", mew=1.3, **kw)
        handles.append(Line2D([], [], color="0.2", marker=marker, ms=5, ls="none",
                              mfc="0.2" if has_ci else "none", label=label))
    ax.set_xticks(np.arange(len(cases)), [_case_label(c, "\n") for c in cases])
    ax.set_xlim(-0.6, len(cases) - 0.4)
    top = max(float(np.nanmax(ds["mean_capsize_time_upper"].values)),
              float(np.nanmax(ds["theory_mean_passage"].values))) / t_p
    ax.set_ylim(0.0, 1.12 * top)
    ax.set_xlabel("case")
    ax.set_ylabel(r"mean passage time $\tau / T_p$ (1)")
    style.title_panel(ax, "mean first-passage times with 95 % intervals", 0, 2)
    return handles


def _survival_panel(ax, ds: xr.Dataset, t_p: float) -> list:
    handles = []
    t_max = float(ds.attrs["max_periods"])
    for c, name in enumerate(str(v) for v in ds["case"].values):
        st = style.series_style(c)
        t = np.sort(ds["energy_passage_time"].values[c] / t_p)
        n = t.size
        done = t[np.isfinite(t)]
        surv = 1.0 - np.arange(1, done.size + 1) / n
        keep = surv > 0
        ax.step(np.concatenate([[0.0], done[keep]]), np.concatenate([[1.0], surv[keep]]),
                where="post", color=st["color"], lw=1.1)
        mean_th = float(ds["theory_mean_passage"].values[c]) / t_p
        grid = np.linspace(0.0, t_max, 200)
        ax.plot(grid, np.exp(-grid / mean_th), color=st["color"], ls="--", lw=0.9)
        handles.append(Line2D([], [], color=st["color"], lw=1.1, label=_case_label(name)))
    n_traj = int(ds["energy_passage_time"].shape[1])
    ax.set_yscale("log")
    ax.set_ylim(max(0.5 / n_traj, 1e-5), 1.3)
    done_all = ds["energy_passage_time"].values / t_p
    hi = float(np.nanmax(done_all)) if np.isfinite(done_all).any() else t_max
    ax.set_xlim(0.0, min(t_max, 1.05 * hi))
    ax.set_xlabel(r"time $\tau / T_p$ (1)")
    ax.set_ylabel("fraction not at $H_c$ (1)")
    style.title_panel(ax, "survival: Monte Carlo (steps), averaged exponential (dashed)", 1, 2)
    handles.append(Line2D([], [], color="0.3", ls="--", lw=0.9,
                          label=r"$\exp(-\tau / T_{avg})$, averaged mean"))
    return handles


def first_passage_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out,
                         thesis_figure: str, caption: str, **_):
    """(a) Monte Carlo mean passage times to H_c and to q_c with 95 % intervals
    against the averaged mean, per case; (b) the survival of the passage times to H_c
    against exp(-tau / T_avg) (module docstring).  ``datasets[0]`` is the comparison
    dataset; ``entry`` is the figure's config entry (unused)."""
    ds = datasets[0]
    t_p = float(ds.attrs["forcing_period"])
    fig, axes = style.panel_grid(2, ncols=2, panel_aspect=0.95)
    left = _means_panel(axes[0], ds, t_p)
    right = _survival_panel(axes[1], ds, t_p)
    fig.legend(left + right, [h.get_label() for h in left + right], loc="outside lower center",
               ncols=2, fontsize=7)
    fig.suptitle(style.thesis_text(
        "Mean first passage from rest to the capsize energy $H_c$ and to $q_c$\n"
        f"{ds.attrs['spectrum'].replace('_', '-')} sea, "
        f"$\\nu_p = {float(ds.attrs['nu_p']):g}$, $\\sigma_F = {float(ds.attrs['sigma_f']):g}$, "
        f"$\\bar\\zeta = {float(ds.attrs['zeta']):g}$, $q_i = {float(ds.attrs['qi']):g}$, "
        f"$n = {int(ds.attrs['n'])}$"), fontsize=8)
    return style.save(fig, out, thesis_figure, caption)


FIGURES = {"first_passage": first_passage_figure}
