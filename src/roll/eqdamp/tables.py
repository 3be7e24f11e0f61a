"""The table of the three energy errors the thesis quotes (section 4.5.3.1).

:func:`quoted_errors_table` sets each thesis value beside the reproduced ones of
:func:`roll.eqdamp.study.sensitivity`: both readings of the equivalent damping, both
error definitions (eqs. 4.34 as printed and the relative RMS error, docs/errata.md
entry 14), and their ranges over initial condition and record length.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from roll.eqdamp.errors import ERROR_DEFINITIONS

__all__ = ["quoted_errors_table"]


def _pct(x) -> str:
    return "nan" if not np.isfinite(x) else f"{100 * x:.3g}"


def _range(arr) -> str:
    arr = np.asarray(arr, dtype=float).ravel()
    arr = arr[np.isfinite(arr)]
    if arr.size == 0:
        return "nan"
    return f"{_pct(arr.min())}-{_pct(arr.max())}"


def quoted_errors_table(sens: xr.Dataset):
    """The thesis's three quoted errors against the reproduced ones (a DataFrame).

    One row per case: the thesis value and window, the nominal value of each
    reading (eq. 4.34 as printed and relative RMS, percent), the ranges of the
    relative RMS error over the initial conditions and the record lengths of
    :func:`sensitivity`, the record length whose relative RMS error comes closest to
    the thesis value, the nominal steady-state impact rates, and the relative RMS
    error and impact rates of the run from q0 = z0 (``upright``).
    """
    import pandas as pd  # noqa: PLC0415

    rows = []
    for case in sens["case"].values:
        c = sens.sel(case=case)
        w = "steady" if int(c["steady_window"]) else "whole"
        row = {"case": str(case),
               "parameters": (f"qi={float(c['case_qi']):g} nu={float(c['case_nu']):g} "
                              f"a={float(c['case_a']):g} e={float(c['case_e']):g}"),
               "window": w, "thesis_percent": round(100 * float(c["thesis_error"]), 6)}
        for r in sens["reading"].values:
            cr = c.sel(reading=r)
            for d in ERROR_DEFINITIONS:
                row[f"{d}_{r}_percent"] = _pct(float(cr[f"nominal_error_{d}_{w}"]))
        for r in sens["reading"].values:
            cr = c.sel(reading=r)
            row[f"rms_{r}_ic_range_percent"] = _range(cr[f"ic_error_rms_{w}"].values)
            rec = np.asarray(cr[f"record_error_rms_{w}"].values, dtype=float)
            row[f"rms_{r}_record_range_percent"] = _range(rec)
            gap = np.abs(rec - float(c["thesis_error"]))
            best = int(np.nanargmin(gap)) if np.any(np.isfinite(gap)) else None
            row[f"rms_{r}_closest_record_periods"] = (
                "nan" if best is None else int(sens["record"].values[best]))
        for m, rate in zip(sens["model"].values, c["nominal_impacts_per_period"].values):
            row[f"impacts_per_period_{m}"] = f"{float(rate):.3g}"
        if "floor_error_rms_whole" in sens:
            row["rms_rk_vs_model2_percent"] = _pct(float(c[f"floor_error_rms_{w}"]))
        if "upright_error_rms_whole" in sens:
            for r in sens["reading"].values:
                row[f"rms_{r}_upright_percent"] = _pct(float(c.sel(reading=r)[f"upright_error_rms_{w}"]))
            for m, rate in zip(sens["model"].values, c["upright_impacts_per_period"].values):
                row[f"upright_impacts_per_period_{m}"] = f"{float(rate):.3g}"
        rows.append(row)
    return pd.DataFrame(rows)
