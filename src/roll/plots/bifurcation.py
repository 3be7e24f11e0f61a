"""Bifurcation diagrams from sweep datasets (:func:`roll.mapping.bifurcation.bifurcation_sweep`):
the response amplitude against the control parameter, markers by regime as in the
thesis legends (Figs. 3.10, 3.16, 3.22, 3.25, 4.12, 4.14, 4.16, 4.23, 4.26, 4.29).

Panel (a) is the thesis's diagram (both extremes of q per settled forcing period);
(b) the stroboscopic q(kT); (c) the measured rollover: the capsized fraction of
the sampled initial conditions within the basin figures' horizon and within the
whole run, with Wilson intervals (the "RM" shading of (a), (b) marks where some
capsize within the horizon); (d) the largest Lyapunov exponent of every
initial condition (same markers), which is what the regime labels rest on.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from roll.plots import style

__all__ = ["REGIME_STYLE", "bifurcation_figure", "capsize_fractions", "regime_points"]

#: Marker of each regime: the thesis's legend symbols (filled / open square,
#: triangle, diamond, filled circle), in distinct Okabe-Ito colours.
REGIME_STYLE = {
    "period_one": {"marker": "s", "filled": True, "color": "#000000",
                   "label": "Period-one response"},
    "period_one_impact": {"marker": "^", "filled": True, "color": "#0072B2",
                          "label": "Period-one response experiencing impact"},
    "period_two": {"marker": "^", "filled": False, "color": "#009E73",
                   "label": "Period-two response"},
    "multi_periodic": {"marker": "s", "filled": False, "color": "#CC79A7",
                       "label": "Multi-periodic response"},
    "modulated": {"marker": "D", "filled": False, "color": "#E69F00",
                  "label": "Modulated response"},
    "chaotic": {"marker": "o", "filled": True, "color": "#D55E00",
                "label": "Chaotic motion"},
    "unresolved": {"marker": "x", "filled": True, "color": "#888888",
                   "label": "Unresolved (still converging)"},
}
#: Drawing order: dense point clouds first, so periodic markers stay visible.
_ORDER = ("chaotic", "modulated", "unresolved", "multi_periodic", "period_two",
          "period_one_impact", "period_one")
_ROLLOVER_SOME = "#E6E6E6"
_AXIS_LABELS = {"a": r"excitation amplitude $a$ (1)",
                "nu": r"frequency ratio $\nu = \Omega/\omega_n$ (1)"}


def _marker_kw(name: str, size: float) -> dict:
    st = REGIME_STYLE[name]
    kw = {"marker": st["marker"], "linestyle": "none", "markersize": size,
          "color": st["color"], "markeredgewidth": 0.6}
    if st["marker"] != "x":
        kw["markerfacecolor"] = st["color"] if st["filled"] else "none"
    return kw


def _regime_codes(ds: xr.Dataset) -> dict[str, int]:
    """{regime name: code} from the ``regime`` variable's CF flag attributes."""
    attrs = ds["regime"].attrs
    names = str(attrs["flag_meanings"]).split()
    return {n: int(v) for n, v in zip(names, np.asarray(attrs["flag_values"]).ravel())}


def regime_points(ds: xr.Dataset, regime: str, decimals: int = 5):
    """(x, q) of every distinct stroboscopic sample of the trajectories in ``regime``
    (periodic orbits repeat their k points; duplicates to ``decimals`` are dropped)."""
    P = ds.attrs["sweep_parameter"]
    code = _regime_codes(ds).get(regime)
    if code is None:
        return np.empty(0), np.empty(0)
    x = ds[P].values
    reg = ds["regime"].values
    q = ds["q"].values
    xs, qs = [], []
    for i in range(x.size):
        sel = q[i][reg[i] == code].ravel()
        sel = sel[np.isfinite(sel)]
        if sel.size:
            u = np.unique(np.round(sel, decimals))
            xs.append(np.full(u.size, x[i]))
            qs.append(u)
    if not xs:
        return np.empty(0), np.empty(0)
    return np.concatenate(xs), np.concatenate(qs)


def capsize_fractions(ds: xr.Dataset, periods: int | None):
    """Per sweep value: (k, n) initial conditions that capsized within ``periods``
    forcing periods (None: within the whole classifier run), and the 95 % Wilson
    interval (lo, hi) of the fraction k / n (:func:`roll.analysis.intervals.wilson_interval`)."""
    from roll.analysis.intervals import wilson_interval  # noqa: PLC0415

    P = ds.attrs["sweep_parameter"]
    x = ds[P].values
    t = ds["capsize_time"].values  # (value, ic), NaN where safe
    n = t.shape[1]
    if periods is None:
        k = np.isfinite(t).sum(axis=1)
    else:
        nu = x if P == "nu" else np.full(x.size, float(ds.attrs["nu"]))
        horizon = periods * 2.0 * np.pi / nu
        k = (np.isfinite(t) & (t <= horizon[:, None])).sum(axis=1)
    lo, hi = wilson_interval(k, n)
    return k, n, lo, hi


def _rollover_spans(ax, x: np.ndarray, some: np.ndarray) -> bool:
    """Shade each value where some sampled initial conditions capsize ("RM")."""
    if x.size == 0 or not np.any(some):
        return False
    half = 0.5 * (np.min(np.diff(x)) if x.size > 1 else 0.002)
    for xi, f in zip(x, some):
        if f:
            ax.axvspan(xi - half, xi + half, color=_ROLLOVER_SOME, linewidth=0, zorder=0)
    return True


def _regime_scatter(ax, ds: xr.Dataset, variables, present: list) -> None:
    P = ds.attrs["sweep_parameter"]
    x = ds[P].values
    codes = _regime_codes(ds)
    reg = ds["regime"].values
    for name in _ORDER:
        if name not in codes:
            continue
        pts = []
        for var in variables:
            v = ds[var].values  # (value, ic, sample)
            mask = np.broadcast_to((reg == codes[name])[:, :, None], v.shape) & np.isfinite(v)
            if mask.any():
                xs = np.broadcast_to(x[:, None, None], v.shape)[mask]
                u = np.unique(np.column_stack([xs, np.round(v[mask], 4)]), axis=0)
                pts.append(u)
        if pts:
            u = np.concatenate(pts)
            ax.plot(u[:, 0], u[:, 1], zorder=2, **_marker_kw(name, 2.2), alpha=0.85)
            if name not in present:
                present.append(name)


def bifurcation_figure(ds: xr.Dataset, out, thesis_figure: str, caption: str,
                       title: str | None = None, show_exponent: bool = True,
                       capsize_periods: int = 100):
    """Draw the bifurcation diagram of a sweep dataset and save it to ``out``.

    (a) The thesis's diagram "on the plane of response-excitation amplitudes": both
    extremes of q in each settled forcing period (``q_max``, ``q_min``), one marker
    style per regime (thesis legend).  (b) The stroboscopic q(kT).  (c) What was
    measured of rollover: the fraction of the sampled initial conditions that
    capsized within ``capsize_periods`` forcing periods (the basin figures'
    horizon) and within the whole classifier run, with 95 % Wilson intervals;
    panels (a), (b) are shaded ("RM") where some capsize within the horizon.
    (d) If ``show_exponent``: the largest Lyapunov exponent of each trajectory.
    Returns the written path.
    """
    P = ds.attrs["sweep_parameter"]
    x = ds[P].values
    k_h, n, lo_h, hi_h = capsize_fractions(ds, capsize_periods)
    k_all, _, lo_all, hi_all = capsize_fractions(ds, None)
    n_panels = 4 if show_exponent else 3
    fig, axes = style.panel_grid(n_panels, ncols=1, panel_aspect=0.36)
    present: list = []
    rolled = False
    for i, (ax, variables, label) in enumerate(zip(
            axes[:2], (("q_max", "q_min"), ("q",)),
            (r"extremes $q_{\max}$, $q_{\min}$ (1)", r"stroboscopic $q(kT)$ (1)"))):
        rolled |= _rollover_spans(ax, x, k_h > 0)
        _regime_scatter(ax, ds, variables, present)
        qi = ds.attrs.get("qi")
        if qi is not None:
            ax.axhline(float(qi), color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.7,
                       zorder=1)
        ax.set_ylabel(label)
        style.panel_label(ax, i)
    style.fit_title(axes[0], style.thesis_text(title if title is not None else _default_title(ds)))
    cx = axes[2]
    for k, lo, hi, colour, ls, what in (
            (k_h, lo_h, hi_h, "#D55E00", "-", f"within {capsize_periods} periods (basin horizon)"),
            (k_all, lo_all, hi_all, "#555555", "--", "within the whole classifier run")):
        cx.fill_between(x, lo, hi, step="mid", color=colour, alpha=0.15, linewidth=0)
        cx.step(x, k / n, where="mid", color=colour, linestyle=ls, linewidth=1.2,
                label=f"capsized {what}")
    cx.set_ylim(-0.03, 1.03)
    cx.set_ylabel(f"capsized fraction\nof {n} initial conditions")
    style.panel_label(cx, 2)
    if show_exponent:
        bx = axes[3]
        lam = ds["lyapunov"].values
        reg = ds["regime"].values
        codes = _regime_codes(ds)
        for name in _ORDER:
            if name not in codes:
                continue
            code = codes[name]
            xs = np.broadcast_to(x[:, None], reg.shape)[reg == code]
            ys = lam[reg == code]
            ok = np.isfinite(ys)
            if ok.any():
                bx.plot(xs[ok], ys[ok], zorder=2, **_marker_kw(name, 2.4), alpha=0.85)
                if name not in present:
                    present.append(name)
        bx.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.6, zorder=1)
        bx.set_ylabel("largest Lyapunov exponent\nper forcing period (1)")
        style.panel_label(bx, 3)
    for a_ in axes:
        a_.set_xlabel(_AXIS_LABELS.get(P, P))
        if x.size > 1:
            half = 0.5 * np.min(np.diff(x))
            a_.set_xlim(x[0] - half, x[-1] + half)
    present = [n_ for n_ in _ORDER if n_ in present]
    handles = [Line2D([], [], **_marker_kw(n_, 4.0)) for n_ in present]
    labels = [REGIME_STYLE[n_]["label"] for n_ in present]
    handles += cx.get_legend_handles_labels()[0]
    labels += cx.get_legend_handles_labels()[1]
    if rolled:
        handles.append(Patch(color=_ROLLOVER_SOME))
        labels.append(f"RM: some initial conditions capsize within {capsize_periods} periods")
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncols=2)
    return style.save(fig, out, thesis_figure, caption)


def _default_title(ds: xr.Dataset) -> str:
    P = ds.attrs["sweep_parameter"]
    model = ds.attrs.get("model", "")
    parts = [style.MODEL_NAMES.get(str(model), str(model))]
    if "e" in ds.attrs and model != "elastic":
        parts.append(f"$e = {float(ds.attrs['e']):g}$")
    other = "a" if P == "nu" else "nu"
    if other in ds.attrs:
        sym = "a" if other == "a" else r"\nu"
        parts.append(f"${sym} = {float(ds.attrs[other]):g}$")
    parts.append(f"{int(ds.attrs.get('n_ic', ds.sizes['ic']))} initial conditions")
    return ", ".join(parts)
