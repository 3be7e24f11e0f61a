"""The `roll` command line: every subcommand on a tiny case, `plot` on each dataset
kind, and a table of bad invocations that must stop before any work."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from roll.cli import common, main
from roll.io import read_netcdf

GOLDEN = Path(__file__).resolve().parent / "golden"
#: classifier settings small enough for a tiny run (window + k_max <= chunk <= settle_min)
TINY = ["--classifier", "window=8", "--classifier", "k_max=4", "--classifier", "chunk=12",
        "--classifier", "settle_min=12", "--classifier", "settle_max=48",
        "--classifier", "zero_one_c=4"]


# --------------------------------------------------------------------------- good runs
def test_simulate_writes_dataset(tmp_path, capsys):
    out = tmp_path / "case.nc"
    rc = main(["simulate", "--model", "model2", "--nu", "0.88", "--a", "0.12", "--e", "0.8",
               "--q0", "-0.2", "--dq0", "0.0", "--periods", "20", "--transient", "5",
               "--out", str(out), "--quiet"])
    assert rc == 0
    ds = read_netcdf(out)
    assert ds.attrs["model"] == "model2" and ds.attrs["e"] == 0.8
    assert ds.sizes["period"] == 16
    assert float(ds.tau[0]) == pytest.approx(5 * 2 * np.pi / 0.88, rel=1e-12)
    assert {"s", "v", "q", "dq", "impact_time", "input_hash"} <= set(ds.variables) | set(ds.attrs)
    cap = capsys.readouterr()
    assert "wrote" in cap.out and cap.err == ""  # --quiet: nothing on stderr


def test_basin_and_progress(tmp_path, capsys):
    out = tmp_path / "basin.nc"
    assert main(["basin", "--a", "0.1", "--n", "5", "--periods", "3", "--threads", "1",
                 "--out", str(out)]) == 0
    ds = read_netcdf(out)
    assert ds.basin.shape == (5, 5) and ds.attrs["grid_n"] == 5
    inside = int(ds.inside.sum())
    assert ds.attrs["n_inside"] == inside and 0 < inside < 25
    assert ds.attrs["stability_fraction"] == pytest.approx(ds.attrs["n_safe"] / inside, abs=1e-15)
    cap = capsys.readouterr()
    assert "S_f = " in cap.out
    assert f"{inside}/{inside}" in cap.err  # tqdm bar: trajectories done


def test_sf_sweep(tmp_path, capsys):
    out = tmp_path / "sf.nc"
    assert main(["sf", "--n", "5", "--periods", "3", "--a-min", "0", "--a-max", "0.1",
                 "--a-step", "0.05", "--threads", "1", "--out", str(out), "--quiet"]) == 0
    ds = read_netcdf(out)
    np.testing.assert_allclose(ds.a.values, [0.0, 0.05, 0.1], atol=1e-12)
    assert "basin" not in ds and ds.stability_fraction.dims == ("a",)
    assert float(ds.stability_fraction[0]) == 1.0  # a = 0: nothing capsizes in 3 periods


def test_chart(tmp_path):
    out = tmp_path / "chart.nc"
    assert main(["chart", "--n", "5", "--periods", "3", "--nu-min", "0.8", "--nu-max", "0.9",
                 "--nu-step", "0.1", "--a-min", "0", "--a-max", "0.1", "--a-step", "0.05",
                 "--threads", "1", "--out", str(out), "--quiet"]) == 0
    ds = read_netcdf(out)
    assert ds.stability_fraction.shape == (2, 3)
    np.testing.assert_allclose(ds.nu.values, [0.8, 0.9], atol=1e-12)
    np.testing.assert_array_equal(ds.stability_fraction.values[:, 0], [1.0, 1.0])


def test_integrity_and_basin_attractors(tmp_path, capsys):
    out = tmp_path / "integrity.nc"
    assert main(["integrity", "--n", "9", "--periods", "10", "--settle", "10", "--min", "0",
                 "--max", "0.1", "--step", "0.05", "--threads", "1", "--out", str(out),
                 "--quiet"]) == 0
    ds = read_netcdf(out)
    np.testing.assert_allclose(ds.a.values, [0.0, 0.05, 0.1], atol=1e-12)
    assert ds.attractor.shape == (3, 9, 9) and ds.iim.shape == (3, 2)
    assert float(ds.gim[0]) == 1.0 and float(ds.iim[0, 0]) == 1.0  # unforced: nothing capsizes
    assert "GIM from 1.000" in capsys.readouterr().out
    out2 = tmp_path / "basin.nc"
    assert main(["basin", "--a", "0.0", "--zeta", "0.1", "--n", "9", "--periods", "10", "--settle", "30",
                 "--attractors", "--threads", "1", "--out", str(out2), "--quiet"]) == 0
    line = capsys.readouterr().out
    assert "S_f = 1.0000" in line and "#1 period-1 (0 impacts/period) 1.000" in line, line


def test_bifurcation(tmp_path):
    out = tmp_path / "bif.nc"
    assert main(["bifurcation", "--min", "0.05", "--max", "0.1", "--step", "0.05", "--n-ic", "2",
                 "--n-samples", "4", "--threads", "1", "--out", str(out), "--quiet",
                 "--classifier", "lyap_periods=24"] + TINY) == 0
    ds = read_netcdf(out)
    assert ds.attrs["sweep_parameter"] == "a" and ds.attrs["nu"] == 0.88
    assert ds.q.shape == (2, 2, 4)
    assert set(np.unique(ds.regime.values)) <= set(range(ds.sizes["regime_id"]))


def test_classify_prints_regime(capsys):
    # unforced, at rest upright: the equilibrium, a period-1 point without impacts
    assert main(["classify", "--a", "0.0", "--q0", "0", "--dq0", "0", "--quiet",
                 "--classifier", "lyap_periods=64"] + TINY) == 0
    assert "roll classify: period-1, no impact (" in capsys.readouterr().out
    # thrown over: q' = 5 at q = 0.5 passes q_capsize = 1 within 0.2 time units
    assert main(["classify", "--a", "0.1", "--q0", "0.5", "--dq0", "5", "--quiet",
                 "--classifier", "lyap_periods=64"] + TINY) == 0
    out = capsys.readouterr().out
    assert out.startswith("roll classify: rollover (capsized at tau = 0.1")


@pytest.mark.parametrize("name, kind", [
    ("sim_model2_fig4_34.nc", "trajectory"), ("basins_elastic_nu0.88_e1.nc", "basin"),
    ("sf_model1_nu0.88_e0.8.nc", "sf"), ("map_elastic_e1.nc", "chart"),
    ("bifurcation_small.nc", "bifurcation"),
])
def test_plot_each_kind(tmp_path, capsys, name, kind):
    out = tmp_path / "fig.png"
    assert main(["plot", str(GOLDEN / name), "--out", str(out)]) == 0
    assert f"{kind} figure of {name}" in capsys.readouterr().out
    head = out.read_bytes()[:8]
    assert head == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


def test_plot_default_out_beside_input(tmp_path):
    src = tmp_path / "traj.nc"
    shutil.copy(GOLDEN / "sim_model2_fig4_34.nc", src)
    assert main(["plot", str(src), "--quiet"]) == 0
    assert (tmp_path / "traj.png").is_file()


def test_version_and_python_m():
    for cmd in ([sys.executable, "-m", "roll", "--version"],):
        r = subprocess.run(cmd, capture_output=True, text=True, check=True)
        assert r.stdout.strip().startswith("roll ")
    r = subprocess.run([sys.executable, "-m", "roll", "basin", "--a", "0.1", "--threads", "9999"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip() == (f"roll basin: error: --threads: 9999 is out of range: allowed "
                                f"[1, {common.max_threads()}] (the cores available to this process)")


# --------------------------------------------------------------------------- bad invocations
SIM = ["simulate", "--a", "0.1", "--periods", "10"]
BAS = ["basin", "--a", "0.1", "--n", "5", "--periods", "3"]
SF = ["sf", "--n", "5", "--periods", "3"]
CH = ["chart", "--n", "5", "--periods", "3"]
BIF = ["bifurcation", "--n-ic", "2"]
CLS = ["classify", "--a", "0.1"]
INT = ["integrity", "--n", "5", "--periods", "3", "--settle", "2", "--min", "0", "--max", "0.1",
       "--step", "0.05"]
BAD = [
    (INT + ["--settle", "-1"], "--settle"), (INT + ["--radii", "0"], "--radii"),
    (INT + ["--radii", "1.5"], "--radii"), (INT + ["--over", "nu", "--min", "0.8", "--max", "0.9"], "--a"),
    (INT + ["--over", "nu", "--a", "0.1", "--min", "0"], "--min"), (INT + ["--n", "4"], "--n"),
    (INT + ["--step", "0"], "--step"), (INT + ["--max", "-0.1"], "--max"),
    (BAS + ["--attractors", "--settle", "-5"], "--settle"),
    (SIM + ["--e", "1.5"], "--e"), (SIM + ["--qi", "0.2"], "--qi"), (SIM + ["--nu", "-1"], "--nu"),
    (SIM + ["--nu", "abc"], "--nu"), (SIM + ["--nu", "nan"], "--nu"), (SIM + ["--a", "11"], "--a"),
    (SIM + ["--q0", "-0.9"], "--q0"), (SIM + ["--dq0", "11"], "--dq0"),
    (SIM + ["--periods", "0"], "--periods"), (SIM + ["--periods", "2.5"], "--periods"),
    (SIM + ["--steps-per-period", "2"], "--steps-per-period"),
    (SIM + ["--transient", "10"], "--transient"), (SIM + ["--model", "foo"], "--model"),
    (SIM + ["--c3", "1000"], "--c3"), (SIM + ["--v-stick", "1"], "--v-stick"),
    (SIM + ["--max-events-per-step", "1"], "--max-events-per-step"),
    (SIM + ["--frobnicate", "1"], "--frobnicate"),
    (["simulate", "--a", "0.1", "--periods", "1000000", "--steps-per-period", "65536"],
     "--periods x --steps-per-period"),
    (BAS + ["--n", "2"], "--n"), (BAS + ["--n", "4002"], "--n"),
    (BAS + ["--threads", "1000"], "--threads"), (BAS + ["--threads", "0"], "--threads"),
    (["basin", "--n", "5"], "--a"),
    (SF + ["--a-step", "0"], "--a-step"), (SF + ["--a-min", "0.3", "--a-max", "0.1"], "--a-max"),
    (SF + ["--a-step", "1e-9"], "--a-step"), (SF + ["--a-min", "-1"], "--a-min"),
    (CH + ["--nu-min", "0"], "--nu-min"), (CH + ["--n", "5000"], "--n"),
    (CH + ["--a-step", "inf"], "--a-step"),
    (BIF + ["--over", "nu"], "--a"), (BIF + ["--a", "0.1"], "--a"), (BIF + ["--over", "x"], "--over"),
    (BIF + ["--n-ic", "0"], "--n-ic"), (BIF + ["--classifier", "foo=1"], "--classifier"),
    (BIF + ["--classifier", "lyap_periods=abc"], "--classifier"),
    (BIF + ["--classifier", "lyap_periods=10"], "--classifier"),
    (BIF + ["--n-samples", "5000"], "--n-samples"), (BIF + ["--step", "-0.1"], "--step"),
    (CLS + ["--q0", "2"], "--q0"), (CLS + ["--classifier", "settle_max"], "--classifier"),
    (CLS + ["--classifier", "lyap_periods=30"], "--classifier"),
]
OUT_BAD = [("", "--out"), ("newdir/", "--out"), (".", "--out"), ("{tmp}", "--out"),
           ("missing/x.nc", "--out"), ("x.txt", "--out"), ("ro.nc", "--out")]


def _assert_refused(argv, opt, capsys, tmp_path, before):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    cap = capsys.readouterr()
    err = cap.err.strip()
    assert "\n" not in err and "Traceback" not in err, err
    assert err.startswith(f"roll {argv[0]}: error: {opt}"), err
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written


@pytest.mark.parametrize("argv, opt", BAD, ids=[f"{a[0]} {' '.join(a[-2:])}" for a, _ in BAD])
def test_bad_invocation(tmp_path, capsys, monkeypatch, argv, opt):
    monkeypatch.chdir(tmp_path)
    _assert_refused(argv + ["--out", "out.nc"] if argv[0] != "classify" else argv, opt,
                    capsys, tmp_path, [])


@pytest.mark.parametrize("out, opt", OUT_BAD)
@pytest.mark.parametrize("cmd", [SIM, BAS + ["--threads", "1"]], ids=["simulate", "basin"])
def test_bad_out(tmp_path, capsys, monkeypatch, cmd, out, opt):
    monkeypatch.chdir(tmp_path)
    ro = tmp_path / "ro.nc"
    ro.write_text("keep me")
    ro.chmod(0o444)
    _assert_refused(cmd + ["--out", out.format(tmp=tmp_path)], opt, capsys, tmp_path, ["ro.nc"])
    assert ro.read_text() == "keep me"


def test_immutable_out(tmp_path, capsys):
    f = tmp_path / "imm.nc"
    f.write_text("keep me")
    if shutil.which("chattr") is None or subprocess.run(["chattr", "+i", str(f)]).returncode:
        pytest.skip("chattr +i is not available here (needs root on ext4/xfs)")
    try:
        _assert_refused(SIM + ["--out", str(f)], "--out", capsys, tmp_path, ["imm.nc"])
    finally:
        subprocess.run(["chattr", "-i", str(f)], check=True)


def test_memory_estimate_refuses_large_basin(tmp_path, capsys, monkeypatch):
    """n = 4001 is inside --n's range; its ~18 GiB must fit in the memory available."""
    from roll.cli import basin
    from roll.params import RollParams

    est = basin.memory(RollParams(), 4001, 1, 64)
    assert 11.8 * 2**30 < est < 25 * 2**30  # the strobe array alone is 11.8 GiB
    monkeypatch.setattr(common, "available_memory", lambda: 8 * 2**30)
    _assert_refused(["basin", "--a", "0.1", "--n", "4001", "--out", str(tmp_path / "b.nc")],
                    "--n", capsys, tmp_path, [])


@pytest.mark.parametrize("content, opt", [(None, "FILE.nc"), (b"not a netcdf file", "FILE.nc"),
                                          ("eqdamp_surface_coarse.nc", "FILE.nc")])
def test_plot_bad_inputs(tmp_path, capsys, content, opt):
    src = tmp_path / "in.nc"
    if isinstance(content, bytes):
        src.write_bytes(content)
    elif isinstance(content, str):
        shutil.copy(GOLDEN / content, src)
    before = sorted(p.name for p in tmp_path.iterdir())
    _assert_refused(["plot", str(src), "--out", str(tmp_path / "f.png")], opt, capsys, tmp_path,
                    before)


@pytest.mark.parametrize("out", ["x.jpg", "{tmp}", "nodir/f.png"])
def test_plot_bad_out(tmp_path, capsys, monkeypatch, out):
    monkeypatch.chdir(tmp_path)
    _assert_refused(["plot", str(GOLDEN / "map_elastic_e1.nc"), "--out", out.format(tmp=tmp_path)],
                    "--out", capsys, tmp_path, [])


def test_help_lists_ranges_and_defaults():
    for cmd in ("simulate", "basin", "sf", "chart", "bifurcation", "classify", "plot", "integrity"):
        r = subprocess.run([sys.executable, "-m", "roll", cmd, "--help"], capture_output=True,
                           text=True, check=True, env={**os.environ, "COLUMNS": "200"})
        assert "--quiet" in r.stdout
    assert "(default 0.004)" in subprocess.run(
        [sys.executable, "-m", "roll", "sf", "--help"], capture_output=True, text=True,
        env={**os.environ, "COLUMNS": "200"}).stdout


def test_progress_chunks_give_identical_results():
    """The progress callback splits the lane kernel into chunks: same numbers, all counted."""
    from roll.integrate.batch import run_batch
    from roll.params import Numerics, RollParams

    p = RollParams(nu=0.88, a=0.11)
    q0 = np.linspace(p.qi, 0.3, 300)
    dq0 = np.linspace(-0.3, 0.3, 300)
    done = []
    a = run_batch(p, q0, dq0, 4, Numerics(32), keep_periods=3, lane_width=8)
    b = run_batch(p, q0, dq0, 4, Numerics(32), keep_periods=3, lane_width=8, progress=done.append)
    assert sum(done) == 300 and len(done) > 1
    for name in ("status", "tau_end", "n_impacts", "final", "strobe", "impacts_window"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
