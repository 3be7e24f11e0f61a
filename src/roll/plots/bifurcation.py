"""Bifurcation diagrams from sweep datasets (:func:`roll.mapping.bifurcation.bifurcation_sweep`):
stroboscopic roll angle q(kT) against the control parameter, markers by regime as
in the thesis legends (Figs. 3.10, 3.16, 3.22, 3.25, 4.12, 4.14, 4.16, 4.23, 4.26,
4.29), the rollover range shaded and marked "RM".

Panel (a) is the thesis's diagram; panel (b) adds the largest Lyapunov exponent of
every initial condition (same markers), which is what the regime labels rest on.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from roll.plots import style

__all__ = ["REGIME_STYLE", "bifurcation_figure", "regime_points"]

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
_ROLLOVER_ALL = "#BDBDBD"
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


def _rollover_spans(ax, x: np.ndarray, frac: np.ndarray) -> bool:
    """Shade each value where some (light) or all (darker) initial conditions capsize."""
    if x.size == 0 or not np.any(frac > 0):
        return False
    half = 0.5 * (np.min(np.diff(x)) if x.size > 1 else 0.002)
    for xi, f in zip(x, frac):
        if f > 0:
            ax.axvspan(xi - half, xi + half, color=_ROLLOVER_ALL if f >= 1 else _ROLLOVER_SOME,
                       linewidth=0, zorder=0)
    first = x[np.argmax(frac > 0)]
    ax.annotate("RM", xy=(first - half, 1.0), xycoords=("data", "axes fraction"),
                xytext=(2, -2), textcoords="offset points", ha="left", va="top", fontsize=7,
                fontweight="bold", color="#444444")
    return True


def bifurcation_figure(ds: xr.Dataset, out, thesis_figure: str, caption: str,
                       title: str | None = None, show_exponent: bool = True):
    """Draw the bifurcation diagram of a sweep dataset and save it to ``out``.

    Panel (a): q(kT) after settling against the sweep parameter, one marker
    style per regime (thesis legend), rollover range shaded ("RM": some initial
    conditions capsize; darker: all do).  Panel (b), if ``show_exponent``: the
    largest Lyapunov exponent per forcing period of each initial condition.
    Returns the written path.
    """
    P = ds.attrs["sweep_parameter"]
    x = ds[P].values
    n_panels = 2 if show_exponent else 1
    fig, axes = style.panel_grid(n_panels, ncols=1, panel_aspect=0.42)
    ax = axes[0]
    rolled = _rollover_spans(ax, x, ds["rollover_fraction"].values)
    present = []
    for name in _ORDER:
        xs, qs = regime_points(ds, name)
        if xs.size:
            ax.plot(xs, qs, zorder=2, **_marker_kw(name, 2.2), alpha=0.85)
            present.append(name)
    qi = ds.attrs.get("qi")
    if qi is not None:
        ax.axhline(float(qi), color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.7,
                   zorder=1)
    ax.set_ylabel(r"stroboscopic roll $q(kT)$ (1)")
    style.fit_title(ax, style.thesis_text(title if title is not None else _default_title(ds)))
    style.panel_label(ax, 0)
    if show_exponent:
        bx = axes[1]
        _rollover_spans(bx, x, ds["rollover_fraction"].values)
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
        bx.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.6, zorder=1)
        bx.set_ylabel("largest Lyapunov exponent\nper forcing period (1)")
        style.panel_label(bx, 1)
    for a_ in axes:
        a_.set_xlabel(_AXIS_LABELS.get(P, P))
        if x.size > 1:
            half = 0.5 * np.min(np.diff(x))
            a_.set_xlim(x[0] - half, x[-1] + half)
    handles = [Line2D([], [], **_marker_kw(n, 4.0)) for n in present]
    labels = [REGIME_STYLE[n]["label"] for n in present]
    if rolled:
        handles += [Patch(color=_ROLLOVER_SOME), Patch(color=_ROLLOVER_ALL)]
        labels += ["RM: rollover from some initial conditions", "RM: from all"]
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
