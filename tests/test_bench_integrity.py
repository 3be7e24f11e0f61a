"""The continuation benchmark runs and prints its ratio to the S_f baseline (the
timings themselves are not asserted: a benchmark, not a timed test)."""
from roll.bench_integrity import main


def test_bench_integrity_prints_ratio_and_extrapolation(capsys):
    assert main(["--amplitudes", "3", "--n", "9", "--periods", "10", "--settle", "10",
                 "--threads", "1", "--no-doubling"]) == 0
    out = capsys.readouterr().out
    assert "baseline S_f sweep" in out and "x the baseline" in out
    assert "at the issue's size (75 x 101^2 x 1100 periods)" in out
