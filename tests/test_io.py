"""Tests for roll.io: NetCDF round trip, metadata checks, atomic writes, provenance."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest
import xarray as xr

from roll import io


def _dataset() -> xr.Dataset:
    rng = np.random.default_rng(12345)
    tau = np.linspace(0.0, 10.0, 201)
    ds = xr.Dataset(
        {
            "q": ("time", rng.standard_normal(tau.size)),
            "n_impacts": ((), np.int64(7)),
            "counts": ("time", rng.integers(-5, 5, tau.size).astype(np.int32)),
            "capsized": ((), np.bool_(True)),
        },
        coords={"tau": ("time", tau)},
        attrs={"model": "zhuravlev", "nu": 0.88, "flag": True, "extra": None,
               "params": {"a": 0.1, "e": [1.0, 0.9]}},
    )
    io.set_var_attrs(ds["q"], "1", "nondimensional roll angle")
    io.set_var_attrs(ds["n_impacts"], "1", "number of impacts")
    io.set_var_attrs(ds["counts"], "1", "random counts", comment="test")
    io.set_var_attrs(ds["capsized"], "1", "capsize flag")
    io.set_var_attrs(ds["tau"], "1", "nondimensional time")
    return ds


INPUTS = {"model": "zhuravlev", "a": 0.094, "nu": 0.88, "grid": [64, 64], "tol": 1e-10}


def _listing(directory):
    return sorted(os.listdir(directory))


def test_round_trip_bit_for_bit(tmp_path):
    ds = _dataset()
    path = io.write_netcdf(ds, tmp_path / "out.nc", inputs=INPUTS)
    assert path == tmp_path / "out.nc"
    back = io.read_netcdf(path)

    # data bit-for-bit
    assert back["q"].dtype == np.float64
    np.testing.assert_array_equal(back["q"].values.view(np.uint64), ds["q"].values.view(np.uint64))
    np.testing.assert_array_equal(back["tau"].values, ds["tau"].values)
    np.testing.assert_array_equal(back["counts"].values, ds["counts"].values)
    assert back["counts"].dtype == np.int32
    assert int(back["n_impacts"]) == 7
    # bool -> int8 with CF flag attributes
    assert back["capsized"].dtype == np.int8 and int(back["capsized"]) == 1
    assert back["capsized"].attrs["flag_meanings"] == "false true"
    np.testing.assert_array_equal(back["capsized"].attrs["flag_values"], [0, 1])

    # variable attributes
    assert back["q"].attrs["units"] == "1"
    assert back["q"].attrs["long_name"] == "nondimensional roll angle"
    assert back["counts"].attrs["comment"] == "test"
    assert back["tau"].attrs["long_name"] == "nondimensional time"
    # global attributes, including converted types
    assert back.attrs["model"] == "zhuravlev"
    assert back.attrs["nu"] == pytest.approx(0.88, rel=0, abs=0)
    assert back.attrs["flag"] == 1
    assert back.attrs["extra"] == "none"
    assert json.loads(back.attrs["params"]) == {"a": 0.1, "e": [1.0, 0.9]}
    # provenance
    assert back.attrs["Conventions"] == "CF-1.10"
    assert back.attrs["input_hash"] == io.input_hash(INPUTS)
    assert json.loads(back.attrs["inputs_json"]) == INPUTS
    for key in io.PROVENANCE_KEYS:
        assert key in back.attrs, key
    assert back.attrs["source"].startswith("roll ")
    # compression was requested for data variables
    assert back["q"].encoding.get("zlib") is True
    assert back["q"].encoding.get("complevel") == 4
    # the caller's dataset is untouched
    assert ds["capsized"].dtype == bool
    assert ds.attrs["flag"] is True and "input_hash" not in ds.attrs
    # no temporary files left behind
    assert _listing(tmp_path) == ["out.nc"]


def test_rerun_identical_except_provenance(tmp_path):
    ds = _dataset()
    a = io.read_netcdf(io.write_netcdf(ds, tmp_path / "a.nc", inputs=INPUTS))
    b = io.read_netcdf(io.write_netcdf(ds, tmp_path / "b.nc", inputs=dict(INPUTS)))
    xr.testing.assert_equal(a, b)  # values and coordinates (attributes checked below)
    for name in a.variables:
        assert a[name].values.tobytes() == b[name].values.tobytes(), name
    for name in a.variables:
        assert a[name].attrs.keys() == b[name].attrs.keys(), name

    def strip(attrs):
        return {k: v for k, v in attrs.items() if k not in io.PROVENANCE_KEYS}

    assert strip(a.attrs) == strip(b.attrs)
    assert a.attrs["input_hash"] == b.attrs["input_hash"]


def _open_fds_to(path) -> int:
    fd_dir = "/proc/self/fd"
    target = os.path.realpath(path)
    count = 0
    for fd in os.listdir(fd_dir):
        try:
            if os.path.realpath(os.path.join(fd_dir, fd)) == target:
                count += 1
        except OSError:
            pass
    return count


@pytest.mark.skipif(not os.path.isdir("/proc/self/fd"), reason="needs /proc")
def test_read_loads_and_closes_file(tmp_path):
    path = io.write_netcdf(_dataset(), tmp_path / "x.nc")
    back = io.read_netcdf(path)
    assert _open_fds_to(path) == 0
    os.remove(path)
    np.testing.assert_array_equal(back["q"].values, _dataset()["q"].values)


@pytest.mark.parametrize("name,key,where", [("q", "units", "data"), ("counts", "long_name", "data"),
                                            ("tau", "units", "coord")])
def test_missing_metadata_raises_naming_variable(tmp_path, name, key, where):
    ds = _dataset()
    del ds[name].attrs[key]
    with pytest.raises(ValueError, match=rf"'{name}'.*'{key}'"):
        io.write_netcdf(ds, tmp_path / "bad.nc")
    assert _listing(tmp_path) == []


def test_failed_write_leaves_no_file(tmp_path, monkeypatch):
    seen = []

    def broken_to_netcdf(self, path, *args, **kwargs):
        seen.append(os.fspath(path))
        with open(path, "wb") as fh:
            fh.write(b"\x89HDF\r\n\x1a\npartial")
        raise OSError("disk full (simulated)")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken_to_netcdf)
    with pytest.raises(OSError, match="simulated"):
        io.write_netcdf(_dataset(), tmp_path / "out.nc")
    # the write went to a hidden temp file in the same directory ...
    assert len(seen) == 1
    tmp_name = os.path.basename(seen[0])
    assert os.path.dirname(seen[0]) == str(tmp_path)
    assert tmp_name.startswith(".") and tmp_name.endswith(".tmp")
    # ... which is gone, and the final name never appeared
    assert _listing(tmp_path) == []


def test_failed_write_keeps_previous_file(tmp_path, monkeypatch):
    path = io.write_netcdf(_dataset(), tmp_path / "out.nc")
    before = path.read_bytes()

    def broken(self, *args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(RuntimeError):
        io.write_netcdf(_dataset(), path)
    assert path.read_bytes() == before
    assert _listing(tmp_path) == ["out.nc"]


def test_input_hash_stable_and_sensitive():
    h1 = io.provenance_attrs(INPUTS)["input_hash"]
    h2 = io.provenance_attrs(dict(reversed(list(INPUTS.items()))))["input_hash"]
    assert h1 == h2 == io.input_hash(INPUTS)
    assert len(h1) == 64 and int(h1, 16) >= 0
    # numpy scalars / tuples canonicalise like Python numbers / lists
    np_inputs = {**INPUTS, "a": np.float64(0.094), "grid": (np.int64(64), 64)}
    assert io.input_hash(np_inputs) == h1
    # any change of value changes the hash, including the last digit of a float
    assert io.input_hash({**INPUTS, "a": 0.0940000000000001}) != h1
    assert io.input_hash({**INPUTS, "grid": [64, 65]}) != h1
    assert io.input_hash({**INPUTS, "extra": None}) != h1
    # canonical text is compact and sorted
    text = io.canonical_json({"b": 1.5, "a": [1, 2]})
    assert text == '{"a":[1,2],"b":1.5}'
    assert io.provenance_attrs(INPUTS)["inputs_json"] == io.canonical_json(INPUTS)


def test_provenance_keys_and_values():
    attrs = io.provenance_attrs(None)
    assert set(io.PROVENANCE_KEYS) <= set(attrs)
    assert "input_hash" not in io.PROVENANCE_KEYS and "Conventions" not in io.PROVENANCE_KEYS
    assert attrs["Conventions"] == "CF-1.10"
    assert attrs["inputs_json"] == "{}"
    assert attrs["source"] == f"roll {attrs['roll_version']}"
    commit = attrs["git_commit"]
    assert commit == "unknown" or len(commit.removesuffix("-dirty")) == 40
    assert "Z: " in attrs["history"]
    assert all(isinstance(v, str) for v in attrs.values())


def test_flag_attrs():
    attrs = io.flag_attrs([0, 1, 2], ["bounded", "impacting", "capsized"])
    assert attrs["flag_values"].dtype == np.int8
    np.testing.assert_array_equal(attrs["flag_values"], [0, 1, 2])
    assert attrs["flag_meanings"] == "bounded impacting capsized"
    with pytest.raises(ValueError):
        io.flag_attrs([0, 1], ["only_one"])
    with pytest.raises(ValueError):
        io.flag_attrs([0, 1], ["has space", "ok"])


def test_flag_attrs_written(tmp_path):
    ds = _dataset()
    ds["regime"] = ("time", np.zeros(ds.sizes["time"], dtype=np.int8))
    io.set_var_attrs(ds["regime"], "1", "response regime",
                     **io.flag_attrs([0, 1], ["bounded", "capsized"]))
    back = io.read_netcdf(io.write_netcdf(ds, tmp_path / "f.nc"))
    assert back["regime"].attrs["flag_meanings"] == "bounded capsized"
    np.testing.assert_array_equal(back["regime"].attrs["flag_values"], [0, 1])


def test_atomic_write_leaves_nothing_on_error(tmp_path):
    def broken(tmp):
        with open(tmp, "w") as fh:
            fh.write("partial")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        io.atomic_write(tmp_path / "sub" / "x.txt", broken)
    assert _listing(tmp_path / "sub") == []
    out = io.atomic_write(tmp_path / "sub" / "x.txt", lambda tmp: open(tmp, "w").write("ok"))
    assert out.read_text() == "ok" and _listing(tmp_path / "sub") == ["x.txt"]
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # not mkstemp's 0600


def test_write_csv(tmp_path):
    rows = [{"a": 1, "b": 0.5}, {"a": 2, "b": float("nan")}]
    out = io.write_csv(tmp_path / "t.csv", rows, ["a", "b"],
                       lambda v: "" if isinstance(v, float) and v != v else v)
    assert out.read_bytes() == b"a,b\n1,0.5\n2,\n"
    assert io.csv_text(rows[:1], ["a", "b"]) == "a,b\n1,0.5\n"
