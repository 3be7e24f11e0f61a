"""Output for :mod:`roll`: CF-style NetCDF with provenance, CSV tables, atomic writes.

Every file the pipeline writes goes through :func:`atomic_write` (a hidden
temporary file in the target directory, fsynced, then renamed over the final
name with :func:`os.replace`): NetCDF datasets (:func:`write_netcdf`), CSV tables
(:func:`write_csv`), text (:func:`atomic_text`) and figures
(:func:`roll.plots.style.save`).  Every dataset goes through :func:`write_netcdf`, which

* insists that each data variable and coordinate carries ``units`` and
  ``long_name`` (all thesis quantities are nondimensional, so ``units="1"`` is
  the usual value),
* adds global provenance attributes (:func:`provenance_attrs`): the roll
  version, git commit, library versions, command line, and a SHA-256 hash of
  the canonical JSON of the inputs that produced the file,
* makes the file CF-1.10 conforming (compliance-checker's ``cf:1.10`` suite, run by
  ``tests/test_cf.py``): ``Conventions``, ``title`` / ``institution`` / ``source`` /
  ``history`` / ``references`` (the thesis, :data:`REFERENCES`), no ``_FillValue``
  on coordinate variables, and it refuses a coordinate variable holding NaN or a
  flag variable whose ``flag_meanings`` are not one word per ``flag_values`` entry,
* converts types netCDF cannot store (bool variables -> ``int8``; bool, None,
  dict and list attributes -> int / ``"none"`` / JSON strings),
* writes atomically, so that a reader (or Snakemake) never sees a truncated
  file under the final name.

Numeric data are written losslessly (zlib level 4), so identical inputs give
bit-identical data variables; everything that legitimately differs between
reruns lives in the global attributes named by :data:`PROVENANCE_KEYS`, which
golden-file comparisons should ignore.
"""
from __future__ import annotations

import csv
import datetime as _dt
import hashlib
import importlib.metadata
import json
import os
import platform as _platform
import re
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from io import StringIO
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

__all__ = [
    "PROVENANCE_KEYS",
    "CONVENTIONS",
    "REFERENCES",
    "canonical_json",
    "input_hash",
    "provenance_attrs",
    "var_attrs",
    "set_var_attrs",
    "flag_attrs",
    "atomic_write",
    "atomic_text",
    "csv_text",
    "write_csv",
    "write_netcdf",
    "read_netcdf",
    "gather_netcdf",
]

CONVENTIONS = "CF-1.10"

#: The ``references`` global attribute of every dataset (CF 1.10 section 2.6.2).
REFERENCES = ("Grace, I. M. F. (2012). Analytical and experimental investigations of ships "
              "impact interaction with one-sided barrier. PhD thesis, Wayne State University, "
              "Detroit, Michigan.")

#: ``institution`` when the dataset does not name one (CF: where the data were made).
INSTITUTION = "unspecified (computed with the roll package)"

#: A flag meaning (CF 1.10 section 3.5): letters, digits, ``_ - . + @`` only.
_FLAG_WORD = re.compile(r"^[0-9A-Za-z_.+@-]+$")

#: Global attributes whose values may change between two runs with identical
#: inputs (time stamp, command line, software versions, machine, checkout).
#: ``Conventions``, ``input_hash`` and ``inputs_json`` are *not* listed: they
#: depend on the inputs only and should match in golden comparisons.
PROVENANCE_KEYS: tuple[str, ...] = (
    "source",
    "history",
    "roll_version",
    "git_commit",
    "numpy_version",
    "numba_version",
    "xarray_version",
    "netcdf4_version",
    "python_version",
    "platform",
)

_REPO_DIR = Path(__file__).resolve().parent

# Encoding keys worth keeping from an existing variable's ``encoding`` (e.g. a
# dataset that was itself read from disk); storage-layout keys such as
# ``contiguous`` or ``chunksizes`` are dropped because they can conflict with
# the compression settings chosen here.
_KEPT_ENCODING = ("_FillValue", "dtype", "scale_factor", "add_offset", "units", "calendar")


# --------------------------------------------------------------------------- #
# Provenance
# --------------------------------------------------------------------------- #
def _to_jsonable(obj: Any) -> Any:
    """Convert numpy / pathlib objects into plain JSON-serialisable Python."""
    if isinstance(obj, Mapping):
        return {str(k): _to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _to_jsonable(obj.tolist())
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.floating):
        return float(obj)
    if isinstance(obj, (set, frozenset)):
        return sorted(_to_jsonable(v) for v in obj)
    if isinstance(obj, os.PathLike):
        return os.fspath(obj)
    return obj


def canonical_json(obj: Any) -> str:
    """Canonical JSON text of ``obj``: sorted keys, no whitespace.

    Floats are written with :func:`repr` (shortest round-tripping form, which
    is what :mod:`json` uses), numpy scalars/arrays become Python numbers/lists
    and tuples become lists, so equal inputs always give identical text.
    """
    return json.dumps(_to_jsonable(obj), sort_keys=True, separators=(",", ":"),
                      ensure_ascii=True, allow_nan=True)


def input_hash(inputs: Mapping | None) -> str:
    """SHA-256 hex digest of :func:`canonical_json` of ``inputs`` (None -> {})."""
    text = canonical_json({} if inputs is None else inputs)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _roll_version() -> str:
    try:
        from roll import __version__  # noqa: PLC0415 - optional, may be absent

        return str(__version__)
    except Exception:  # noqa: BLE001 - any import problem -> fall back
        pass
    try:
        return importlib.metadata.version("roll")
    except importlib.metadata.PackageNotFoundError:
        return "0+unknown"


def _dist_version(name: str) -> str:
    try:
        return importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def _git(*args: str) -> str | None:
    try:
        res = subprocess.run(
            ["git", "-C", str(_REPO_DIR), *args],
            capture_output=True, text=True, timeout=10, check=True,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return res.stdout.strip()


def _git_commit() -> str:
    """HEAD of the checkout containing this file, ``-dirty`` if tracked files changed."""
    head = _git("rev-parse", "HEAD")
    if not head:
        return "unknown"
    status = _git("status", "--porcelain", "--untracked-files=no")
    return f"{head}-dirty" if status else head


def provenance_attrs(inputs: dict | None = None) -> dict:
    """Global provenance attributes for a result file.

    Parameters
    ----------
    inputs
        The parameters that determine the result (model name, coefficients,
        grid, solver tolerances, ...).  Their canonical JSON is stored in
        ``inputs_json`` and its SHA-256 in ``input_hash``.

    Returns
    -------
    dict
        ``source``, ``history``, ``roll_version``, ``git_commit``, library
        versions, ``python_version``, ``platform``, ``Conventions``,
        ``input_hash`` and ``inputs_json``.  Keys in :data:`PROVENANCE_KEYS`
        vary between reruns; the rest depend on ``inputs`` only.
    """
    version = _roll_version()
    stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    command = " ".join(sys.argv) if sys.argv else "python"
    inputs_json = canonical_json({} if inputs is None else inputs)
    return {
        "Conventions": CONVENTIONS,
        "source": f"roll {version}",
        "history": f"{stamp}: {command}",
        "roll_version": version,
        "git_commit": _git_commit(),
        "numpy_version": np.__version__,
        "numba_version": _dist_version("numba"),
        "xarray_version": xr.__version__,
        "netcdf4_version": _dist_version("netCDF4"),
        "python_version": _platform.python_version(),
        "platform": _platform.platform(),
        "input_hash": hashlib.sha256(inputs_json.encode("utf-8")).hexdigest(),
        "inputs_json": inputs_json,
    }


# --------------------------------------------------------------------------- #
# Attribute helpers
# --------------------------------------------------------------------------- #
def var_attrs(units: str, long_name: str, **extra: Any) -> dict:
    """The CF attribute dict ``{"units": units, "long_name": long_name, **extra}`` of a
    variable, for building datasets (the one helper; :func:`set_var_attrs` applies it)."""
    return {"units": units, "long_name": long_name, **extra}


def set_var_attrs(da: xr.DataArray, units: str, long_name: str, **extra: Any) -> xr.DataArray:
    """Set ``units``, ``long_name`` and any ``extra`` attributes in place; return ``da``.

    Example: ``set_var_attrs(ds["q"], "1", "nondimensional roll angle",
    standard_name="platform_roll")``.
    """
    da.attrs.update(var_attrs(units, long_name, **extra))
    return da


def flag_attrs(values, meanings, dtype=np.int8) -> dict:
    """CF attributes for a categorical (flag) variable.

    ``meanings`` is a sequence of words (or one space-separated string); words
    are letters, digits and ``_ - . + @`` (use underscores, no prose: CF 1.10
    section 3.5).  ``dtype`` is the variable's integer type.  Returns
    ``{"flag_values": array of dtype, "flag_meanings": "w1 w2 ..."}``.
    """
    words = meanings.split() if isinstance(meanings, str) else [str(m) for m in meanings]
    vals = np.asarray(values, dtype=dtype)
    if len(words) != vals.size:
        raise ValueError(f"{vals.size} flag values but {len(words)} meanings")
    if any(" " in w or not w for w in words):
        raise ValueError("flag meanings must be non-empty words without spaces")
    bad = [w for w in words if not _FLAG_WORD.match(w)]
    if bad:
        raise ValueError(f"flag meanings {bad} are not words: allowed letters, digits, _ - . + @")
    return {"flag_values": vals, "flag_meanings": " ".join(words)}


def _clean_attr(value: Any) -> Any:
    """Map one attribute value onto a type netCDF can store."""
    if value is None:
        return "none"
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (dict, list, tuple, set, frozenset)):
        return canonical_json(value)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, np.ndarray) and value.dtype == bool:
        return value.astype(np.int8)
    return value


def _clean_attrs(attrs: Mapping) -> dict:
    return {str(k): _clean_attr(v) for k, v in attrs.items()}


# --------------------------------------------------------------------------- #
# Writing and reading
# --------------------------------------------------------------------------- #
def _check_metadata(ds: xr.Dataset) -> None:
    """Refuse, naming the variable, what would not be CF: no units / long_name, a
    coordinate variable with NaN, flags whose meanings do not match their values."""
    for name in [*ds.coords, *ds.data_vars]:
        attrs = ds[name].attrs
        kind = "coordinate" if name in ds.coords else "data variable"
        for key in ("units", "long_name"):
            if key not in attrs or attrs[key] is None or attrs[key] == "":
                raise ValueError(f"{kind} {name!r} has no {key!r} attribute")
        var = ds.variables[name]
        if var.dims == (name,) and var.dtype.kind == "f" and np.isnan(var.values).any():
            raise ValueError(f"coordinate {name!r} holds NaN: a CF coordinate variable "
                             "must have no missing values")
        if "flag_meanings" in attrs or "flag_values" in attrs:
            try:
                flag_attrs(attrs.get("flag_values", []), str(attrs.get("flag_meanings", "")),
                           dtype=np.int64)
            except ValueError as err:
                raise ValueError(f"{kind} {name!r}: {err}") from None


def _prepare(ds: xr.Dataset, inputs: dict | None) -> tuple[xr.Dataset, dict]:
    """Copy of ``ds`` ready for netCDF, and its per-variable encoding."""
    out = ds.copy(deep=False)
    for name in list(out.variables):
        if out.variables[name].dtype == bool:
            converted = out[name].astype(np.int8)
            if name in out.coords:
                out = out.assign_coords({name: converted})
            else:
                out[name] = converted
            attrs = dict(out.variables[name].attrs)
            if "flag_values" not in attrs:
                attrs.update(flag_attrs([0, 1], ["false", "true"]))
            out.variables[name].attrs = attrs
    encoding: dict[str, dict] = {}
    for name, var in out.variables.items():
        var.attrs = _clean_attrs(var.attrs)
        if "flag_values" in var.attrs and var.dtype.kind in "iu":  # CF: the variable's type
            var.attrs["flag_values"] = np.asarray(var.attrs["flag_values"]).astype(var.dtype)
        enc = {k: v for k, v in var.encoding.items() if k in _KEPT_ENCODING}
        if var.dtype == np.int8 and ds.variables[name].dtype == bool:
            enc.pop("dtype", None)
        if name in out.data_vars and var.dtype.kind in "fiu" and var.ndim > 0:
            enc.update(zlib=True, complevel=4, shuffle=True)
        if var.dims == (name,):  # a CF coordinate variable: no _FillValue (CF 2.5.1)
            enc["_FillValue"] = None
        var.encoding = {}
        encoding[name] = enc
    out.attrs = _clean_attrs({**_global_defaults(ds), **ds.attrs, **provenance_attrs(inputs)})
    return out, encoding


def _global_defaults(ds: xr.Dataset) -> dict:
    """CF 1.10 section 2.6.2 attributes a builder may override: ``title`` (from the
    variables if the builder gave none), ``institution`` and ``references``."""
    names = list(ds.data_vars)
    listed = ", ".join(names[:4]) + (", ..." if len(names) > 4 else "")
    return {"title": f"roll dataset: {listed}", "institution": INSTITUTION,
            "references": REFERENCES}


def _fsync_path(path: str | os.PathLike, directory: bool = False) -> None:
    flags = os.O_RDONLY | (getattr(os, "O_DIRECTORY", 0) if directory else 0)
    try:
        fd = os.open(path, flags)
    except OSError:
        if directory:  # not supported everywhere (e.g. Windows); best effort
            return
        raise
    try:
        os.fsync(fd)
    except OSError:
        if not directory:
            raise
    finally:
        os.close(fd)


def atomic_write(path: str | os.PathLike, write: Callable[[str], Any]) -> Path:
    """Write a file atomically: the one atomic writer of :mod:`roll`.

    ``write(tmp)`` writes the whole content to the file name ``tmp``, a hidden
    ``.<name>.<random>.tmp`` in the directory of ``path`` (created if needed).  It is
    given normal permissions, fsynced and renamed over ``path``; on any error it is
    removed and the exception re-raised, so ``path`` is either the complete new file
    or untouched.  Returns ``path`` as a :class:`~pathlib.Path`.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_name, 0o666 & ~umask)  # mkstemp creates 0600; use normal permissions
        write(tmp_name)
        _fsync_path(tmp_name)
        os.replace(tmp_name, path)
    except BaseException:
        try:
            os.remove(tmp_name)
        except FileNotFoundError:
            pass
        raise
    _fsync_path(path.parent, directory=True)
    return path


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike, inputs: dict | None = None) -> Path:
    """Validate, annotate and atomically write ``ds`` to ``path`` (netCDF4/HDF5).

    Parameters
    ----------
    ds
        Dataset to write; it is not modified.  Every data variable and
        coordinate must have ``units`` and ``long_name`` attributes.
    path
        Final file name.  Parent directories are created.  The data go first to
        ``.<name>.<random>.tmp`` in the same directory, which is fsynced and then
        renamed over ``path``; on any error the temporary file is removed and the
        exception re-raised, so ``path`` is either the complete new file or
        untouched.
    inputs
        Parameters that determine the result, hashed into ``input_hash``.

    Returns
    -------
    pathlib.Path
        The final path.

    Raises
    ------
    ValueError
        If a variable or coordinate lacks ``units`` or ``long_name``, a
        coordinate variable holds NaN, or a flag variable's ``flag_meanings``
        are not one word per ``flag_values`` entry (the message names it).
    """
    _check_metadata(ds)
    out, encoding = _prepare(ds, inputs)
    return atomic_write(path, lambda tmp: out.to_netcdf(
        tmp, mode="w", format="NETCDF4", engine="netcdf4", encoding=encoding))


def read_netcdf(path: str | os.PathLike) -> xr.Dataset:
    """Read a file written by :func:`write_netcdf` fully into memory and close it."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def gather_netcdf(paths, out, dim: str, drop=()) -> Path:
    """Concatenate chunk datasets along ``dim`` (sorted by that coordinate), drop
    the variables ``drop``, and write atomically to ``out``.  ``paths`` are file
    names or datasets already read (e.g. checked by :func:`roll.checks.read_input`).

    The chunks' provenance is kept from the first chunk except ``input_hash`` /
    ``inputs_json``, which are recomputed from the chunks' own input hashes so the
    gathered file records exactly what it was made from."""
    parts = [p if isinstance(p, xr.Dataset) else read_netcdf(p) for p in paths]
    if not parts:
        raise ValueError("gather_netcdf needs at least one chunk")
    parts = [ds.drop_vars([v for v in drop if v in ds.variables]) for ds in parts]
    ds = xr.concat(parts, dim=dim, data_vars="minimal", coords="minimal", compat="equals",
                   combine_attrs="drop_conflicts")
    ds = ds.sortby(dim)
    keep = {k: v for k, v in parts[0].attrs.items()
            if k not in PROVENANCE_KEYS and k not in ("input_hash", "inputs_json", "Conventions")}
    ds.attrs = keep
    return write_netcdf(ds, out, inputs={"chunks": [p.attrs.get("input_hash", "") for p in parts],
                                         "dim": dim, "drop": list(drop)})


def atomic_text(path, text: str) -> Path:
    """Write ``text`` (UTF-8, newlines as given) to ``path`` with :func:`atomic_write`."""
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8", newline=""))


def csv_text(rows: Iterable[Mapping], columns: Sequence[str],
             fmt: Callable[[Any], Any] | None = None) -> str:
    """CSV text of ``rows`` (dicts keyed by ``columns``) with a header line and
    Unix line ends; ``fmt`` maps each cell value to what is written (default: as is)."""
    buf = StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r if fmt is None else {k: fmt(v) for k, v in r.items()})
    return buf.getvalue()


def write_csv(path, rows: Iterable[Mapping], columns: Sequence[str],
              fmt: Callable[[Any], Any] | None = None) -> Path:
    """Write :func:`csv_text` of ``rows`` to ``path`` atomically: the one CSV writer
    of the pipeline's tables."""
    return atomic_text(path, csv_text(rows, columns, fmt))


def write_frame(path, frame, float_format: str | None = None) -> Path:
    """Write a pandas DataFrame as CSV (no index, Unix line ends) to ``path``
    atomically, through :func:`atomic_text`: the tables the studies build as frames."""
    return atomic_text(path, frame.to_csv(index=False, float_format=float_format,
                                          lineterminator="\n"))
