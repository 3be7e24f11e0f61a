"""Figures of thesis chapter 5 (Figs. 5.13-5.29) from the predictions of
:mod:`roll.experiment.study`; records are read with :mod:`roll.experiment.records`.

Every function takes datasets written by the workflow (or made by the study
functions directly), draws one thesis figure with its panels in the shared style
of :mod:`roll.plots.style`, and saves it with the thesis figure number and caption
in the PNG metadata.  Angles are in degrees, time in seconds, frequencies in rad/s.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from roll.analysis.spectra import amplitude_spectrum
from roll.experiment.model import DEFAULT_READING, restitution_law
from roll.experiment.records import longest_stick, morlet_periods, scalogram
from roll.experiment.theory import THESIS_PREDICTIONS
from roll.plots import style

__all__ = [
    "case_title",
    "time_history_figure",
    "fft_figure",
    "phase_figure",
    "morlet_figure",
    "law_label",
    "sticking_figure",
    "READING_MARKERS",
    "reduction_figure",
    "friction_figure",
    "free_decay_figure",
    "restitution_figure",
]

FFT_OMEGA_MAX = 20.0


def case_title(ds: xr.Dataset, i: int) -> str:
    """Panel title of case ``i`` of a prediction dataset: its barrier angle or "no barrier"."""
    b = float(ds["barrier"].values[i])
    return "no barrier" if not math.isfinite(b) else rf"barrier $\phi_i = {b:g}^\circ$"


def _cases(ds: xr.Dataset, cases: Sequence[int] | None) -> list[int]:
    return list(range(ds.sizes["case"])) if cases is None else [int(c) for c in cases]


def _status_note(ds: xr.Dataset, i: int) -> str | None:
    st = int(ds["status"].values[i])
    if st == 0:
        return None
    word = "capsized" if st == 1 else "event overflow"
    return f"{word} at t = {float(ds['t_end'].values[i]):.1f} s"


def _spectrum_note(ds: xr.Dataset, i: int) -> str | None:
    """The status note of a spectrum panel: a run that capsized before the steady
    window begins is drawn from its transient record, and the note says so."""
    note = _status_note(ds, i)
    if note is not None and float(ds["t_end"].values[i]) < float(ds.attrs["t_steady"]):
        note += f": spectrum of the transient 0-{float(ds['t_end'].values[i]):.1f} s"
    return note


def _note(ax, text, corner="upper"):
    y, va = (0.97, "top") if corner == "upper" else (0.03, "bottom")
    ax.text(0.97, y, text, transform=ax.transAxes, ha="right", va=va, fontsize=7, zorder=10,
            bbox={"boxstyle": "round,pad=0.25", "facecolor": "white", "edgecolor": "0.6",
                  "linewidth": 0.5, "alpha": 0.9})


def _barrier(ax, ds, i, orientation="h"):
    b = float(ds["barrier"].values[i])
    if math.isfinite(b):
        (ax.axhline if orientation == "h" else ax.axvline)(
            b, color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.8, zorder=1)


def _window(ds, i, show_s):
    """Samples shown: the last ``show_s`` seconds of the record (None: the whole
    steady window t >= transient), or, for a run that capsized before that, the
    whole run up to the capsize."""
    t = ds["t"].values
    phi = ds["phi"].values[i]
    keep = t >= ds.attrs["t_steady"] - 1e-9
    if show_s is not None:
        keep &= t >= t[-1] - show_s - 1e-9
    ok = keep & np.isfinite(phi)
    if not ok.any():  # capsized before the window: show the run up to the capsize
        ok = np.isfinite(phi)
    return ok


def _panels(n, draw, titles, xlabel, ylabel, out, thesis, caption, ncols=2, notes=None,
            panel_aspect=0.62):
    """The panel loop of this module: ``notes[k]`` (e.g. "capsized at t = 9.6 s")
    becomes a second title line (a box would hide the record); "(a)" tags only on
    figures of several panels."""
    fig, axes = style.panel_grid(n, ncols=ncols, panel_aspect=panel_aspect)
    for k, ax in enumerate(axes):
        draw(ax, k)
        title = titles[k]
        if notes and notes[k]:
            title = f"{title}\n{notes[k]}" if title else notes[k]
        style.title_panel(ax, title, k, n)
        ax.set_xlabel(xlabel if isinstance(xlabel, str) else xlabel[k])
        ax.set_ylabel(ylabel if isinstance(ylabel, str) else ylabel[k])
    return style.save(fig, out, thesis, caption)


def time_history_figure(ds: xr.Dataset, out, thesis: str, caption: str, show_s=None,
                        cases=None, ncols: int = 2):
    """Roll angle against time, one panel per case (Figs. 5.13, 5.17, 5.22)."""
    cases = _cases(ds, cases)

    def draw(ax, k):
        i = cases[k]
        ok = _window(ds, i, show_s)
        t = ds["t"].values[ok]
        ax.plot(t, ds["phi"].values[i][ok], color=style.CYCLE[0], linewidth=0.7)
        _barrier(ax, ds, i)
        if t.size:
            ax.set_xlim(t[0], t[-1])
        # whole seconds on the time axis, few enough to read in a half-page panel
        ax.xaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 5, 10], integer=True))

    return _panels(len(cases), draw, [case_title(ds, i) for i in cases], "time t (s)",
                   r"roll $\phi$ (deg)", out, thesis, caption, ncols,
                   [_status_note(ds, i) for i in cases])


def fft_figure(ds: xr.Dataset, out, thesis: str, caption: str, show_s=None, cases=None,
               ncols: int = 2, omega_max: float = FFT_OMEGA_MAX):
    """FFT amplitude spectrum of the roll angle (mean kept, as in the thesis's plots,
    which show the zero-frequency component), Figs. 5.14, 5.18, 5.23."""
    cases = _cases(ds, cases)

    def draw(ax, k):
        i = cases[k]
        ok = _window(ds, i, show_s)
        phi = ds["phi"].values[i][ok]
        if phi.size >= 16:
            dt = float(np.median(np.diff(ds["t"].values[ok])))
            om, amp = amplitude_spectrum(phi, dt, window="hann", detrend=False)
            shown = om <= omega_max
            ax.plot(om[shown], amp[shown], color=style.CYCLE[0], linewidth=0.8)
        ax.axvline(ds.attrs["wave_frequency"], color=style.REFERENCE_COLOUR, linestyle=":",
                   linewidth=0.7, zorder=1)
        ax.set_xlim(0.0, omega_max)
        ax.set_ylim(bottom=0.0)

    return _panels(len(cases), draw, [case_title(ds, i) for i in cases],
                   r"frequency $\omega$ (rad/s)", r"amplitude $|\Phi|$ (deg)", out, thesis,
                   caption, ncols, [_spectrum_note(ds, i) for i in cases])


def phase_figure(ds: xr.Dataset, out, thesis: str, caption: str, show_s=None, cases=None,
                 ncols: int = 2):
    """Phase trajectory projections (phi, phi'), Figs. 5.15, 5.19, 5.24."""
    cases = _cases(ds, cases)

    def draw(ax, k):
        i = cases[k]
        ok = _window(ds, i, show_s)
        ax.plot(ds["phi"].values[i][ok], ds["dphi"].values[i][ok], color=style.CYCLE[0],
                linewidth=0.5)
        _barrier(ax, ds, i, "v")

    return _panels(len(cases), draw, [case_title(ds, i) for i in cases], r"roll $\phi$ (deg)",
                   r"roll rate $\dot\phi$ (deg/s)", out, thesis, caption, ncols,
                   [_status_note(ds, i) for i in cases])


def morlet_figure(ds: xr.Dataset, out, thesis: str, caption: str, dt: float = 0.02,
                  scales=(1, 128), show_s=None, cases=None):
    """Morlet scalograms |W(scale, t)| of the roll records (Fig. 5.20 (a)-(e)) and
    the quasi-period of each scale (panel (f)), the wave period dotted; the maps
    share one colour scale, shown by a colour bar beside each."""
    cases = _cases(ds, cases)
    n = len(cases) + 1
    maps = []
    for i in cases:
        ok = _window(ds, i, show_s)
        t = ds["t"].values[ok]
        maps.append(scalogram(t, ds["phi"].values[i][ok], dt, scales) if t.size > 16 else None)
    vmax = max([float(np.nanmax(m[3])) for m in maps if m is not None] or [1.0])

    def draw(ax, k):
        if k == n - 1:
            sc = np.arange(int(scales[0]), int(scales[1]) + 1)
            per = morlet_periods(sc, dt)
            ax.plot(sc, per, color=style.CYCLE[0])
            ax.set_xlim(sc[0], sc[-1])
            wave = 2 * math.pi / ds.attrs["wave_frequency"]
            ax.axhline(wave, color=style.REFERENCE_COLOUR, linestyle=":", linewidth=0.9,
                       label=rf"wave period $2\pi/\omega$ = {wave:.2f} s")
            ax.legend(loc="upper left", fontsize=7)
            return
        m = maps[k]
        if m is None:
            return
        tr, sc, per, mag = m
        mesh = ax.pcolormesh(tr, sc, mag, shading="auto", cmap="viridis", rasterized=True,
                             vmin=0.0, vmax=vmax)
        ax.set_ylim(sc[0], sc[-1])
        ax.figure.colorbar(mesh, ax=ax, label=r"$|W|$ (deg)", pad=0.02)

    titles = [case_title(ds, i) for i in cases] + ["quasi-period vs scale"]
    ylab = ["scale (samples)"] * (n - 1) + ["quasi-period (s)"]
    xlab = ["time t (s)"] * (n - 1) + ["scale (samples)"]
    notes = [_status_note(ds, i) for i in cases] + [rf"Morlet, $\Delta t$ = {dt:g} s"]
    return _panels(n, draw, titles, xlab, ylab, out, thesis, caption, 2, notes)


def law_label(law: str, e: float | None = None) -> str:
    """The restitution law of a run in math text: "constant $e$ = 0.73" or "eq. 5.23"."""
    if law == "constant":
        return "constant $e$" + ("" if e is None else f" = {e:g}")
    return r"$e(|\dot\phi_-|)$ of eq. 5.23"


def sticking_figure(ds: xr.Dataset, case: int, out, thesis: str, caption: str,
                    pad_s: float = 1.5, e: float | None = None):
    """3-D phase plot (t, phi, phi') around the longest sticking episode of ``case``
    in the steady window (Fig. 5.25); the episodes at rest and the impacts are
    marked, and the title names the restitution law of the run (``e``: the
    constant coefficient, for the title).  Without an episode at rest in the steady
    window the steady motion around its last impact is shown, and the title says so."""
    t0, t1, ang, on_b = longest_stick(ds, case)
    t = ds["t"].values
    t_steady = float(ds.attrs["t_steady"])
    ti = ds["impact_time"].values[case]
    speed = ds["impact_speed"].values[case]
    steady_imp = np.isfinite(ti) & (ti >= t_steady)
    rest = math.isfinite(t0)
    if not rest:  # no rest in the steady window: its last impact a whole window shows
        inside = steady_imp & (ti <= float(ds["t_end"].values[case]) - pad_s)
        pick = inside if inside.any() else steady_imp
        t0 = t1 = float(ti[pick][-1]) if pick.any() else float(t[-1]) - pad_s
    keep = (t >= t0 - pad_s) & (t <= t1 + pad_s) & np.isfinite(ds["phi"].values[case])
    b = float(ds["barrier"].values[case])
    hit = np.isfinite(ti) & (ti >= t0 - pad_s) & (ti <= t1 + pad_s)
    if not math.isfinite(b):
        hit[:] = False
    style.apply()
    from matplotlib.figure import Figure  # noqa: PLC0415

    fig = Figure(figsize=(style.FIG_WIDTH_IN, 0.7 * style.FIG_WIDTH_IN), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    # the record with each impact's states just before and after it (phi'_- < 0 at the
    # barrier phi_i < 0, phi'_+ = -e phi'_-): the jump is drawn where it happens
    pre = -np.degrees(speed[hit])
    post = -ds["restitution"].values[case][hit] * pre
    tt = np.concatenate([t[keep], ti[hit], ti[hit]])
    order = np.lexsort((np.r_[np.ones(keep.sum()), np.zeros(hit.sum()), 2 * np.ones(hit.sum())],
                        tt))
    phi = np.concatenate([ds["phi"].values[case][keep], np.full(2 * hit.sum(), b)])
    dphi = np.concatenate([ds["dphi"].values[case][keep], pre, post])
    ax.plot(tt[order], phi[order], dphi[order], color=style.CYCLE[0], linewidth=0.8)
    # episodes at rest from the event log (they may be shorter than a grid step)
    s0, s1 = ds["stick_start"].values[case], ds["stick_end"].values[case]
    s1 = np.where(np.isnan(s1) & np.isfinite(s0), float(ds["t_end"].values[case]), s1)
    sa = ds["stick_angle"].values[case]
    shown = np.isfinite(s0) & (s1 >= t0 - pad_s) & (s0 <= t1 + pad_s)
    for k, j in enumerate(np.nonzero(shown)[0]):
        ax.plot([s0[j], s1[j]], [sa[j], sa[j]], [0.0, 0.0], color=style.CYCLE[1], linewidth=3,
                marker="o", markersize=3, label="at rest" if k == 0 else None)
    extra = []
    if math.isfinite(b):
        # the barrier is the plane phi = phi_i of the (t, phi, phi') space: drawn as a
        # translucent wall over the window and the rates shown, where the jumps land
        tb = t[keep]
        finite = dphi[np.isfinite(dphi)]
        tg, zg = np.meshgrid([tb[0], tb[-1]], [finite.min(), finite.max()])
        ax.plot_surface(tg, np.full_like(tg, b), zg, color=style.REFERENCE_COLOUR, alpha=0.18,
                        linewidth=0, shade=False)
        extra.append(Patch(facecolor=style.REFERENCE_COLOUR, alpha=0.35,
                           label=rf"barrier plane $\phi = \phi_i$ = {b:g}$^\circ$"))
        if hit.any():
            ax.plot(ti[hit], np.full(hit.sum(), b), pre, linestyle="none", marker="v",
                    markersize=4, color=style.CYCLE[2], label=r"impact (at $\dot\phi_-$)")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(r"roll $\phi$ (deg)")
    ax.set_zlabel(r"$\dot\phi$ (deg/s)")
    law = law_label(ds.attrs.get("law", "constant"), e)
    head = f"{case_title(ds, case)}, {law}"
    where = "on the barrier" if on_b else "held by dry friction"
    if rest and t1 > t0:
        ax.set_title(f"{head}\nlongest rest of the steady window: {1e3 * (t1 - t0):.1f} ms "
                     rf"{where} at $\phi$ = {ang:.1f}$^\circ$")
    elif steady_imp.any():
        v = np.median(speed[steady_imp])
        ax.set_title(f"{head}\nno rest in the steady window: every impact rebounds "
                     rf"($|\dot\phi_-|$ = {v:.2f} rad/s)")
    else:
        ax.set_title(f"{head}\nno rest and no impact in the steady window")
    handles, labels = ax.get_legend_handles_labels()
    ax.legend(handles + extra, labels + [h.get_label() for h in extra], loc="upper left")
    return style.save(fig, out, thesis, caption)


#: Marker of each reading of the reduction figure, in the order the readings come.
READING_MARKERS = ("o", "^", "D", "v")


def reduction_figure(predictions: Sequence[xr.Dataset], sensitivity: xr.Dataset | None, out,
                     thesis: str, caption: str, thesis_points=THESIS_PREDICTIONS,
                     reading_labels: dict | None = None):
    """% reduction of the maximum positive roll against the impact angle (Fig. 5.26):
    (a) at the calibrated wave amplitude for every motor speed, restitution law and
    reading of the model given (colour: motor speed, black 2.4 and grey 2.8 rad/s as in
    the thesis; line and fill: the law, solid filled constant e, dashed open eq. 5.23;
    marker: the reading, ``reading_labels`` naming it in the legend), with the thesis's
    two reported points; a capsized run has no steady maximum: it is left off its line
    and drawn with its marker on the top line "capsized"; (b) the same at reduced wave
    amplitudes (``sensitivity``, the identified reading)."""
    colours = {2.4: "#000000", 2.8: "#888888", 2.2: style.CYCLE[0]}
    n = 2 if sensitivity is not None else 1
    readings = list(dict.fromkeys(ds.attrs.get("reading", DEFAULT_READING) for ds in predictions))
    labels = dict(reading_labels or {})

    def reading_label(r):
        if r in labels:
            return labels[r]
        ds = next(d for d in predictions if d.attrs.get("reading", DEFAULT_READING) == r)
        om = ds.attrs.get("omega_n")
        return r if om is None else rf"{r}: $\omega_n$ = {float(om):g} rad/s"

    def draw(ax, k):
        if k == 0:
            top = 100.0
            speeds, capsized = [], []
            for ds in predictions:
                ms = float(ds.attrs["motor_speed"])
                law = ds.attrs["law"]
                speeds.append(ms)
                marker = READING_MARKERS[readings.index(ds.attrs.get("reading", DEFAULT_READING))
                                         % len(READING_MARKERS)]
                colour = colours.get(ms, style.CYCLE[3])
                look = {"marker": marker, "color": colour, "markersize": 5,
                        "markerfacecolor": colour if law == "constant" else "white"}
                b = ds["barrier"].values[1:]
                cap = ds["status"].values[1:] != 0
                # a capsized run has no steady maximum, hence no reduction: not on the line
                r = np.where(cap, np.nan, ds["reduction"].values[1:])
                ax.plot(b, r, "-" if law == "constant" else "--", **look)
                capsized += [(float(v), look) for v in b[cap]]
            for v in dict.fromkeys(v for v, _ in capsized):  # side by side about the angle
                at = [look for w, look in capsized if w == v]
                for i, look in enumerate(at):
                    ax.plot([v + 0.55 * (i - 0.5 * (len(at) - 1))], [top], linestyle="none", **look)
            # the legend: one entry per motor speed, law and reading (proxies, no data)
            for ms in dict.fromkeys(speeds):
                ax.plot([], [], "-", color=colours.get(ms, style.CYCLE[3]),
                        label=f"$N_m$ = {ms:g} rad/s")
            for ms, ref in (thesis_points or {}).items():
                free = ref["free_span_deg"][1]
                bs = sorted(ref["max_pos_deg"])
                ax.plot(bs, [100 * (free - ref["max_pos_deg"][v]) / free for v in bs],
                        linestyle="none", marker="s", markersize=8, markerfacecolor="none",
                        markeredgewidth=1.2, color=colours.get(ms, "k"),
                        label=f"thesis, $N_m$ = {ms:g} rad/s")
            laws = dict.fromkeys(ds.attrs["law"] for ds in predictions)
            for law in laws:
                ax.plot([], [], "-" if law == "constant" else "--", marker="o", color="0.3",
                        markerfacecolor="0.3" if law == "constant" else "white",
                        label=law_label(law))
            for i, rd in enumerate(readings):
                ax.plot([], [], linestyle="none", marker=READING_MARKERS[i % len(READING_MARKERS)],
                        color="0.3", label=reading_label(rd))
            ax.set_ylim(min(-50.0, ax.get_ylim()[0]), top + 8)
            ticks = [t for t in ax.get_yticks() if ax.get_ylim()[0] <= t < top - 10]
            ax.set_yticks(ticks + [top], [f"{t:g}".replace("-", "\u2212") for t in ticks] + ["capsized"])
            ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=3)
        else:
            s = sensitivity
            for i, law in enumerate(s["law"].values):
                for kk, sc in enumerate(s["scale"].values):
                    r = s["reduction"].values[i, 1:, kk]
                    ok = s["status"].values[i, 1:, kk] == 0
                    rr = np.where(ok, r, np.nan)
                    ax.plot(s["barrier"].values[1:], rr, "-" if law == "constant" else "--",
                            marker="o", markersize=3, color=style.CYCLE[kk % len(style.CYCLE)],
                            label=(rf"{sc:g} $\eta$" if i == 0 else None))
            ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2),  # below
                      ncols=3)
        ax.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.6)

    ident = reading_label(DEFAULT_READING) if DEFAULT_READING in readings else DEFAULT_READING
    titles = ["calibrated wave amplitude (markers on the top line: capsized runs, "
              "which have no reduction)",
              "" if sensitivity is None else
              rf"$N_m$ = {sensitivity.attrs['motor_speed']:g} rad/s, reduced wave amplitude, "
              f"{ident}\n(solid: constant $e$, dashed: eq. 5.23)"]
    return _panels(n, draw, titles[:n], r"impact angle $\phi_i$ (deg)", "reduction (%)", out,
                   thesis, caption, ncols=1, panel_aspect=0.55)


def friction_figure(n_eff: float, out, thesis: str, caption: str, v_max: float = 1.0):
    """The dry friction moment N_eff sgn(phi') per unit inertia (Fig. 5.27); at
    phi' = 0 it takes any value in [-N_eff, N_eff] (sticking)."""
    def draw(ax, k):
        ax.plot([-v_max, 0.0], [n_eff, n_eff], color=style.CYCLE[0])
        ax.plot([0.0, v_max], [-n_eff, -n_eff], color=style.CYCLE[0])
        ax.plot([0.0, 0.0], [-n_eff, n_eff], color=style.CYCLE[1], linewidth=2.0,
                label="sticking: any value in [$-N_{eff}$, $N_{eff}$]")
        ax.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.5)
        ax.set_ylim(-1.6 * n_eff, 1.6 * n_eff)
        ax.legend(loc="upper right")

    return _panels(1, draw, [rf"$N_{{eff}}$ = {n_eff:g} s$^{{-2}}$"], r"$\dot\phi$ (rad/s)",
                   r"friction moment $-N_{eff}\,\mathrm{sgn}\,\dot\phi$ (s$^{-2}$)", out,
                   thesis, caption, ncols=1, panel_aspect=0.5)


def free_decay_figure(ds: xr.Dataset, out, thesis: str, caption: str):
    """Predicted free decay from rest at phi_0 (Fig. 5.28): linear eq. 5.18 with
    the identified zeta, omega_n, and the full eq. 5.12 with dry friction."""
    def draw(ax, k):
        t = ds["t"].values
        ax.plot(t, ds["phi_linear"].values, color=style.CYCLE[0],
                label=rf"eq. 5.18: $\zeta$ = {ds.attrs['zeta']:g}, "
                      rf"$\omega_n$ = {ds.attrs['omega_n']:g} rad/s")
        ax.plot(t, ds["phi_full"].values, color=style.CYCLE[1], linestyle="--",
                label="eq. 5.12 with dry friction and nonlinear terms")
        ax.axhline(0.0, color=style.REFERENCE_COLOUR, linewidth=0.5)
        ax.set_xlim(t[0], t[-1])
        ax.legend(loc="upper right")
        z = ds.attrs.get("linear_zeta_5_19")
        if z is not None:
            _note(ax, rf"eq. 5.19 on the linear record: $\zeta$ = {z:.4f}, eq. 5.21: "
                      rf"$\omega_n$ = {ds.attrs['linear_omega_n_5_21']:.3f} rad/s", "lower")

    return _panels(1, draw, [rf"free vibration from $\phi_0$ = {ds.attrs['phi0_deg']:g}$^\circ$"],
                   "time t (s)", r"roll $\phi$ (deg)", out, thesis, caption, ncols=1,
                   panel_aspect=0.5)


def restitution_figure(c1: float, c2: float, e_const: float, predictions: Sequence[xr.Dataset],
                       out, thesis: str, caption: str, v_max: float = 6.0):
    """Eq. 5.23 with the thesis's fitted c1, c2 (Fig. 5.29), the constant e, and the
    impacts of the predicted runs with the velocity-dependent law (markers; they lie
    on the curve by construction, and show which impact speeds occur)."""
    def draw(ax, k):
        v = np.linspace(0.0, v_max, 400)
        ax.plot(v, restitution_law(v, c1, c2), color="k",
                label=rf"$e = \exp({c1:g}|\dot\phi_-| {c2:+g}\dot\phi_-^2)$")
        ax.axhline(e_const, color=style.REFERENCE_COLOUR, linestyle="--", linewidth=0.8,
                   label=f"constant $e = {e_const:g}$")
        for j, ds in enumerate(predictions):
            for i in range(1, ds.sizes["case"]):
                sp = ds["impact_speed"].values[i]
                ee = ds["restitution"].values[i]
                tt = ds["impact_time"].values[i]
                ok = np.isfinite(sp) & (tt >= ds.attrs["t_steady"])
                if not ok.any():
                    ok = np.isfinite(sp)
                if ok.any():
                    ax.plot(sp[ok], ee[ok], linestyle="none", marker="o", markersize=3,
                            color=style.CYCLE[(i - 1) % len(style.CYCLE)],
                            label=(rf"$\phi_i$ = {float(ds['barrier'].values[i]):g}$^\circ$"
                                   if j == 0 else None))
        ax.set_xlim(0.0, v_max)
        ax.set_ylim(0.0, 1.05)
        ax.legend(loc="lower left", fontsize=7)

    return _panels(1, draw, ["coefficient of restitution vs impact speed"],
                   r"impact speed $|\dot\phi_-|$ (rad/s)", "e", out, thesis, caption, ncols=1,
                   panel_aspect=0.55)


# --------------------------------------------------------------------------- #
# One entry point for the workflow
# --------------------------------------------------------------------------- #
KINDS = ("time_history", "fft", "phase", "morlet", "sticking", "reduction", "friction",
         "free_decay", "restitution")


def _case_indices(ds: xr.Dataset, barriers) -> list[int]:
    """Panel (a) = no barrier, then the cases of ``barriers`` (None: all)."""
    b = ds["barrier"].values
    if barriers is None:
        return list(range(ds.sizes["case"]))
    out = [0]
    for v in barriers:
        hit = np.nonzero(np.isclose(b, float(v)))[0]
        if hit.size == 0:
            raise ValueError(f"barrier {v} deg is not among the simulated {b[1:].tolist()}")
        out.append(int(hit[0]))
    return out


def draw_figure(entry: dict, data: dict, settings: dict, out, caption: str):
    """Draw the chapter-5 figure described by a config ``entry`` (its ``kind``,
    ``thesis`` and options) from ``data``: lists of datasets under ``responses``
    (prediction datasets, in the order the entry names them), ``sensitivity`` and
    ``free_decay``.  ``settings`` holds the config's ``model`` and ``morlet`` blocks
    and, for the reduction figure, ``reading_labels`` ({reading: legend label})."""
    kind, thesis = entry["kind"], entry["thesis"]
    resp = data.get("responses", [])
    if kind in ("time_history", "fft", "phase"):
        ds = resp[0]
        fn = {"time_history": time_history_figure, "fft": fft_figure, "phase": phase_figure}[kind]
        kw = {"show_s": entry.get("show_s")} if kind != "fft" else {}
        return fn(ds, out, thesis, caption, cases=_case_indices(ds, entry.get("barriers")), **kw)
    if kind == "morlet":
        ds = resp[0]
        m = settings["morlet"]
        return morlet_figure(ds, out, thesis, caption, dt=m["dt_s"], scales=m["scales"],
                             show_s=entry.get("show_s"),
                             cases=_case_indices(ds, entry.get("barriers")))
    if kind == "sticking":
        ds = resp[0]
        return sticking_figure(ds, _case_indices(ds, [entry["barrier_deg"]])[1], out, thesis,
                               caption, pad_s=entry.get("pad_s", 1.5),
                               e=settings["model"].get("e"))
    if kind == "reduction":
        sens = data.get("sensitivity") or [None]
        return reduction_figure(resp, sens[0], out, thesis, caption,
                                reading_labels=settings.get("reading_labels"))
    model = settings["model"]
    if kind == "friction":
        return friction_figure(model["n_eff"], out, thesis, caption)
    if kind == "free_decay":
        return free_decay_figure(data["free_decay"][0], out, thesis, caption)
    if kind == "restitution":
        return restitution_figure(model["c1"], model["c2"], model["e"], resp, out, thesis,
                                  caption)
    raise ValueError(f"kind = {kind!r} is not one of {', '.join(KINDS)}")
