"""Figures of the random-seas stage (issue 20): capsize probability in an irregular
sea and under ice impulses, with its intervals.

* :func:`forcing_figure` - (a) a realisation F(tau), (b) its Welch spectrum against
  the target S_F(nu), the band holding 95 % of the variance shaded;
* :func:`probability_figure` - P(capsize) against the swept value, one curve per
  sweep (e.g. per nu_p), Wilson bands;
* :func:`survival_figure` - survival curves of one sweep's points with their bands;
* :func:`models_figure` - P per model at each e;
* :func:`eqdamp_figure` - capsize rate of equivalent damping against Model 2 and R.K.
  over e (Sec. 4.5 in random seas);
* :func:`ice_figure` - P against the ice rate lambda and against the mean |J|;
* :func:`convergence_figure` - P of one point against n.

Rare events are not hidden: P is drawn on a log axis where asked, the smallest
probability the run resolves (the Wilson upper end at zero capsizes) is a dashed
line, and a point without capsizes is drawn as an upper bound (a downward triangle at
that end), never as zero.  Every function of :data:`FIGURES` takes ``(datasets, entry,
out, thesis_figure, caption)``; these functions only draw.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import xarray as xr

from roll.plots import style

__all__ = ["forcing_figure", "probability_figure", "survival_figure", "models_figure",
           "eqdamp_figure", "ice_figure", "convergence_figure", "FIGURES"]

SWEPT_LABEL = {"sigma_f": r"standard deviation of the moment $\sigma_F$ (1)",
               "ice_rate": r"ice impulses per peak period $\lambda$ (1)",
               "ice_mean": r"mean impulse $E|J|$ (1)", "e": r"coefficient of restitution $e$ (1)"}
P_LABEL = r"$P$(capsize within the exposure) (1)"
_SYMBOL = {"sigma_f": r"\sigma_F", "ice_rate": r"\lambda", "ice_mean": r"E|J|", "e": "e"}


def _resolved(ds: xr.Dataset) -> float:
    return float(ds.attrs["smallest_resolved_probability"])


def _estimates(ax, x, p, lo, hi, st, label, log, floor):
    """Points with intervals; zero estimates as upper bounds (downward triangles)."""
    x, p, lo, hi = (np.asarray(v, float) for v in (x, p, lo, hi))
    zero = p == 0.0
    shown = np.where(zero, np.nan, p)
    ax.plot(x, shown, color=st["color"], ls=st["linestyle"], marker="o", ms=3.5, lw=1.1, label=label)
    band_lo = np.where(zero, floor if log else 0.0, lo)
    ax.fill_between(x, band_lo, hi, color=st["color"], alpha=0.18, lw=0)
    if zero.any():
        ax.plot(x[zero], hi[zero], ls="none", marker="v", ms=5, color=st["color"],
                markerfacecolor="white")


def _p_axis(ax, datasets, log, values=None):
    floor = min(_resolved(d) for d in datasets)
    ax.axhline(floor, color=style.REFERENCE_COLOUR, ls="--", lw=0.8)
    if log:
        ax.set_yscale("log")
        top = max(float(np.nanmax(d.capsize_probability_upper.values)) for d in datasets)
        # the bottom below every band's lower end (a few capsizes: P below the floor line)
        lows = [v for d in datasets for v in np.ravel(d.capsize_probability_lower.values)
                if np.isfinite(v) and v > 0.0]
        ax.set_ylim(min([floor / 3.0] + [v / 1.5 for v in lows]), min(1.0, top) * 1.6)
    else:
        ax.set_ylim(-0.02, 1.02)
    ax.set_ylabel(P_LABEL)
    return floor


def _finish(fig, ax, title: str, out, thesis_figure: str, caption: str):
    """Title the one panel, put the legend below it and save (the figure check runs)."""
    ax.set_title(title, fontsize=8)
    _legend_below(fig, ax)
    return style.save(fig, out, thesis_figure, caption)


def _legend_below(fig, ax, resolved: bool = True):
    """The series, the smallest-resolved line (if drawn) and the upper-bound marker,
    below the panels."""
    from matplotlib.lines import Line2D  # noqa: PLC0415

    handles, labels = ax.get_legend_handles_labels()
    if resolved:
        handles.append(Line2D([], [], color=style.REFERENCE_COLOUR, ls="--", lw=0.8))
        labels.append("smallest resolved probability")
    handles.append(Line2D([], [], ls="none", marker="v", color="k", markerfacecolor="white"))
    labels.append("no capsize: upper bound")
    fig.legend(handles, labels, loc="outside lower center",
               ncols=style.legend_columns(labels), fontsize=7)


def _sea_text(ds: xr.Dataset, j: int = 0) -> str:
    name = str(ds.spectrum.values[j])
    if name == "none":
        return "calm sea"
    return (f"{name.replace('_', '-')}, $\\nu_p = {float(ds.nu_p.values[j]):g}$, "
            f"$\\gamma = {float(ds.gamma_spectrum.values[j]):g}$")


def _model_text(ds: xr.Dataset, j: int = 0) -> str:
    m = str(ds.model.values[j])
    return f"{style.MODEL_NAMES.get(m, m)}, $e = {float(ds.e.values[j]):g}$"


def _exposure(ds: xr.Dataset) -> str:
    return f"{int(ds.attrs['periods'])} peak periods, $n = {int(ds.attrs['n_trajectories'])}$"


def forcing_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                   caption: str):
    """(a) F(tau) over the first 20 peak periods, (b) the Welch spectrum of the
    records against the target S_F, the 95 % band shaded."""
    ds = datasets[0]
    fig, axes = style.panel_grid(2, ncols=1, panel_aspect=0.36)
    T = 2 * np.pi / float(ds.attrs["nu_p"])
    keep = ds.tau.values <= 20 * T
    axes[0].plot(ds.tau.values[keep], ds.forcing.values[keep], lw=0.7, color=style.CYCLE[0])
    axes[0].set_xlabel(r"time $\tau$ (1)")
    axes[0].set_ylabel(r"moment $F(\tau)$ (1)")
    axes[0].set_title(f"(a) one realisation $F(\\tau)$, $\\sigma_F = {float(ds.attrs['sigma_f']):g}$",
                      fontsize=8)
    nu = ds.nu.values
    lo, hi = float(ds.attrs["band_lower"]), float(ds.attrs["band_upper"])
    axes[1].axvspan(lo, hi, color="0.9", lw=0, label="band of 95 % of the variance")
    axes[1].plot(nu, ds.target.values, color="k", lw=1.2, label=r"target $S_F(\nu)$")
    axes[1].plot(nu, ds.welch.values, color=style.CYCLE[1], lw=1.0, ls="--",
                 label=f"Welch, {int(ds.attrs['records'])} records")
    axes[1].set_xlim(0, min(float(nu[-1]), 2.5 * hi))
    axes[1].set_xlabel(r"frequency ratio $\nu$ (1)")
    axes[1].set_ylabel(r"$S_F(\nu)$ (1)")
    axes[1].ticklabel_format(axis="y", style="plain", useOffset=False)
    dev = float(ds.attrs["band_max_deviation"])
    axes[1].set_title(f"(b) sample spectrum against the target: largest deviation in the band "
                      f"{dev:.1%}", fontsize=8)
    axes[1].legend(loc="upper right", fontsize=7)
    fig.suptitle(f"Forcing sample: {str(ds.attrs['spectrum']).replace('_', '-')}, "
                 f"$\\nu_p = {float(ds.attrs['nu_p']):g}$, "
                 f"$\\gamma = {float(ds.attrs['gamma_spectrum']):g}$", fontsize=9)
    return style.save(fig, out, thesis_figure, caption)


def probability_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                       caption: str):
    """P(capsize) against the swept value, one curve per sweep, with Wilson bands."""
    log = bool(entry.get("log", True))
    fig, axes = style.panel_grid(1, ncols=1, panel_aspect=0.55)
    ax = axes[0]
    floor = _p_axis(ax, datasets, log)
    for i, ds in enumerate(datasets):
        label = _sea_text(ds) if ds.attrs["swept"] == "sigma_f" else _model_text(ds)
        _estimates(ax, ds.point.values, ds.capsize_probability.values,
                   ds.capsize_probability_lower.values, ds.capsize_probability_upper.values,
                   style.series_style(i), label, log, floor)
    ax.set_xlabel(SWEPT_LABEL.get(ds.attrs["swept"], ds.attrs["swept"]))
    return _finish(fig, ax, f"Capsize probability against $\\sigma_F$: "
                   f"{_model_text(datasets[0])}, {_exposure(datasets[0])}",
                   out, thesis_figure, caption)


def survival_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                    caption: str):
    """Survival curves (fraction not capsized by period k) of one sweep, with bands."""
    ds = datasets[0]
    fig, axes = style.panel_grid(1, ncols=1, panel_aspect=0.55)
    ax = axes[0]
    k = np.concatenate([[0], ds.period.values])
    wanted = entry.get("points")
    for i, v in enumerate(ds.point.values):
        if wanted and float(v) not in [float(w) for w in wanted]:
            continue
        st = style.series_style(i)
        s = np.concatenate([[1.0], ds.survival.values[i]])
        ax.fill_between(k, np.concatenate([[1.0], ds.survival_lower.values[i]]),
                        np.concatenate([[1.0], ds.survival_upper.values[i]]),
                        color=st["color"], alpha=0.18, lw=0, step="post")
        ax.step(k, s, where="post", color=st["color"], ls=st["linestyle"], lw=1.1,
                label=f"${_SYMBOL.get(ds.attrs['swept'], ds.attrs['swept'])} = {float(v):g}$")
    ax.set_xlim(0, k[-1])
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(r"exposure $k$ (peak periods $T_p$)")
    ax.set_ylabel("fraction not capsized (1)")
    ax.set_title(f"Survival curves: {_model_text(ds)}, {_sea_text(ds)}, "
                 f"$n = {int(ds.attrs['n_trajectories'])}$", fontsize=8)
    ax.legend(loc="lower left", fontsize=7)
    return style.save(fig, out, thesis_figure, caption)


def models_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                  caption: str):
    """P(capsize) of every model at each e (one marker series per e)."""
    log = bool(entry.get("log", True))
    order = ["elastic", "model1", "model2", "rk", "eqdamp"]
    fig, axes = style.panel_grid(1, ncols=1, panel_aspect=0.55)
    ax = axes[0]
    floor = _p_axis(ax, datasets, log)
    for i, ds in enumerate(datasets):
        st = style.series_style(i)
        x = np.array([order.index(str(m)) for m in ds.model.values]) + 0.12 * (i - 0.5)
        p = ds.capsize_probability.values
        lo, hi = ds.capsize_probability_lower.values, ds.capsize_probability_upper.values
        zero = p == 0
        err = np.array([p - lo, hi - p])
        ax.errorbar(x[~zero], p[~zero], yerr=err[:, ~zero], ls="none", marker="os"[i % 2], ms=4,
                    color=st["color"], capsize=2, label=f"$e = {float(ds.e.values[0]):g}$")
        if zero.any():
            ax.plot(x[zero], hi[zero], ls="none", marker="v", ms=5, color=st["color"],
                    markerfacecolor="white")
    ax.set_xticks(range(len(order)), [style.MODEL_NAMES.get(m, m) for m in order])
    ax.set_xlim(-0.5, len(order) - 0.5)
    ax.set_xlabel("impact model")
    ds = datasets[0]
    return _finish(fig, ax, f"Capsize probability of every model: {_sea_text(ds)}, "
                   f"$\\sigma_F = {float(ds.sigma_f.values[0]):g}$, {_exposure(ds)}",
                   out, thesis_figure, caption)


def eqdamp_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                  caption: str):
    """Capsize rate (per peak period) of equivalent damping, Model 2 and R.K. against e,
    from the e-sweeps and the models sweeps' points, with exact Poisson intervals."""
    models = ["eqdamp", "model2", "rk"]
    rows: dict = {m: {} for m in models}
    for ds in datasets:
        for j in range(ds.sizes["point"]):
            m = str(ds.model.values[j])
            if m in rows:
                rows[m][float(ds.e.values[j])] = (float(ds.capsize_rate.values[j]),
                                                  float(ds.capsize_rate_lower.values[j]),
                                                  float(ds.capsize_rate_upper.values[j]))
    fig, axes = style.panel_grid(1, ncols=1, panel_aspect=0.55)
    ax = axes[0]
    ax.set_yscale("log")
    for i, m in enumerate(models):
        if not rows[m]:
            continue
        e = np.array(sorted(rows[m]))
        r, lo, hi = (np.array([rows[m][x][c] for x in e]) for c in range(3))
        st = style.series_style(i)
        xs = e + 0.006 * (i - 1)
        pos = r > 0
        ax.errorbar(xs[pos], r[pos], yerr=[r[pos] - np.maximum(lo[pos], r[pos] * 1e-3),
                                           hi[pos] - r[pos]],
                    color=st["color"], ls=st["linestyle"], marker="os^"[i], ms=4, capsize=2,
                    label=style.MODEL_NAMES.get(m, m))
        if (~pos).any():
            ax.plot(xs[~pos], hi[~pos], ls="none", marker="v", ms=5, color=st["color"],
                    markerfacecolor="white")
    ax.set_xlabel(SWEPT_LABEL["e"])
    ax.set_ylabel("capsize rate per peak period at risk (1)")
    ds = datasets[0]
    ax.set_title(f"Equivalent damping against Model 2 and R.K.: $\\sigma_F = "
                 f"{float(ds.sigma_f.values[0]):g}$, {_exposure(ds)}", fontsize=8)
    fig.suptitle(f"Capsize rate over $e$ in random seas: {_sea_text(ds)}", fontsize=9)
    _legend_below(fig, ax, resolved=False)
    return style.save(fig, out, thesis_figure, caption)


def ice_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
               caption: str):
    """(a) P against the ice rate lambda, (b) P against the mean |J| (calm sea, and on
    the sea where swept there too)."""
    log = bool(entry.get("log", True))
    panels = [("ice_rate", r"(a) against the ice rate $\lambda$"),
              ("ice_mean", r"(b) against the mean $|J|$")]
    panels = [(k, t) for k, t in panels if any(d.attrs["swept"] == k for d in datasets)]
    fig, axes = style.panel_grid(len(panels), ncols=2, panel_aspect=0.8)
    for ax, (key, title) in zip(axes, panels):
        sel = [d for d in datasets if d.attrs["swept"] == key]
        floor = _p_axis(ax, sel, log)
        for i, ds in enumerate(sel):
            _estimates(ax, ds.point.values, ds.capsize_probability.values,
                       ds.capsize_probability_lower.values, ds.capsize_probability_upper.values,
                       style.series_style(i), _sea_text(ds), log, floor)
        other = "mean $|J|" if key == "ice_rate" else r"$\lambda"
        fixed = sel[0].ice_mean.values[0] if key == "ice_rate" else sel[0].ice_rate.values[0]
        ax.set_xlabel(SWEPT_LABEL[key])
        ax.set_title(f"{title}, {other} = {float(fixed):g}$", fontsize=8)
    _legend_below(fig, axes[0])
    ds = datasets[0]
    fig.suptitle(f"Ice-load intensity: {_model_text(ds)}, {str(ds.ice_distribution.values[0])} "
                 f"$|J|$, sign {str(ds.ice_sign.values[0])}, {_exposure(ds)}", fontsize=9)
    return style.save(fig, out, thesis_figure, caption)


def convergence_figure(datasets: Sequence[xr.Dataset], entry: Mapping, out, thesis_figure: str,
                       caption: str):
    """P of one point with its Wilson interval against n (the first n trajectories:
    :func:`roll.mapping.capsize_sweep.prefix_estimates`), the smallest resolved
    probability at each n as a dashed line."""
    ds = datasets[0]
    fig, axes = style.panel_grid(1, ncols=1, panel_aspect=0.55)
    ax = axes[0]
    n = ds.n.values
    p = ds.capsize_probability.values
    lo, hi = ds.capsize_probability_lower.values, ds.capsize_probability_upper.values
    pos = p > 0
    ax.errorbar(n[pos], p[pos], yerr=[p[pos] - lo[pos], hi[pos] - p[pos]], marker="o", ms=4,
                capsize=3, color=style.CYCLE[0], label="$P$ with its 95 % Wilson interval")
    if (~pos).any():
        ax.plot(n[~pos], hi[~pos], ls="none", marker="v", ms=5, color=style.CYCLE[0],
                markerfacecolor="white", label="no capsize: upper bound")
    ax.plot(n, ds.smallest_resolved_probability.values, color=style.REFERENCE_COLOUR, ls="--",
            lw=0.8, label="smallest resolved probability")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(n.min() / 2, n.max() * 2)
    ax.set_xlabel("realisations $n$ (the first $n$ of the sweep)")
    ax.set_ylabel(P_LABEL)
    sym = _SYMBOL.get(ds.attrs["swept"], ds.attrs["swept"])
    ax.set_title(f"Convergence with $n$: sweep {ds.attrs['sweep']}, ${sym} = "
                 f"{float(ds.attrs['point']):g}$", fontsize=8)
    ax.legend(loc="lower left", fontsize=7)
    return style.save(fig, out, thesis_figure, caption)


#: Figure kind -> drawing function.
FIGURES = {"forcing": forcing_figure, "probability": probability_figure,
           "survival": survival_figure, "models": models_figure, "eqdamp": eqdamp_figure,
           "ice": ice_figure, "convergence": convergence_figure}
