#!/usr/bin/env bash
# Time `snakemake -jJ all` from a clean clone of HEAD, as the README's run times
# are measured: empty numba cache (compilation included), no results.
#
# Usage:  bash tools/time_workflow.sh [-jJ | -j J] [--configfile config/smoke.yaml] [-- ARGS]
#   -jJ, -j J       jobs (default 2)
#   --configfile F  config merged over config/config.yaml (default: none)
#   -- ARGS         further Snakemake arguments, e.g. -- --scheduler ilp
# Uses the snakemake on PATH (activate the venv first).  Prints the wall time, the
# number of jobs, the summed job times and CPU times from the benchmark files, the
# peak memory of any job, the share of CPU time the hypervisor took (steal), and the
# machine (nproc, CPU model, load average before and after).
# The clone is removed afterwards unless KEEP=1.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs=2
configfile=()
extra=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        -j|--jobs) jobs="${2:-}"; shift 2 ;;
        -j*) jobs="${1#-j}"; shift ;;
        --configfile) configfile=(--configfile "$2"); shift 2 ;;
        --) shift; extra=("$@"); break ;;
        *) echo "time_workflow.sh: unknown argument $1 (allowed: -j J, --configfile F, -- ARGS)" >&2; exit 2 ;;
    esac
done
if ! [[ "$jobs" =~ ^[1-9][0-9]*$ ]]; then
    echo "time_workflow.sh: -j must be a positive integer, got '$jobs'" >&2
    exit 2
fi
command -v snakemake > /dev/null || { echo "time_workflow.sh: snakemake not on PATH" >&2; exit 1; }

work="$(mktemp -d "${TMPDIR:-/tmp}/roll-time.XXXXXX")"
[[ "${KEEP:-0}" == 1 ]] || trap 'rm -rf "$work"' EXIT
git clone -q "$repo" "$work/clone"
cd "$work/clone"
unset NUMBA_CACHE_DIR ROLL_NUMBA_CACHE_BASE  # the clone's own, empty, cache

load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
stat_before="$(head -1 /proc/stat)"
start=$(date +%s.%N)
set +e
snakemake -j"$jobs" all "${extra[@]}" "${configfile[@]}" > "$work/snakemake.log" 2>&1 &
pid=$!
main_cpu=0  # CPU seconds of the Snakemake process itself (not its jobs), polled
tick="$(getconf CLK_TCK)"
while kill -0 "$pid" 2> /dev/null; do
    if stat="$(cat /proc/$pid/stat 2> /dev/null)"; then
        read -r -a f <<< "${stat##*) }"  # fields after the command name; utime is f[11]
        main_cpu=$(( (f[11] + f[12]) / tick ))
    fi
    sleep 1
done
wait "$pid"
rc=$?
set -e
end=$(date +%s.%N)
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
stat_after="$(head -1 /proc/stat)"
if [[ $rc -ne 0 ]]; then
    tail -40 "$work/snakemake.log" >&2
    echo "time_workflow.sh: snakemake failed (exit $rc); log kept in $work" >&2
    trap - EXIT
    exit $rc
fi

python3 - "$start" "$end" "$jobs" "${configfile[*]:-config/config.yaml}" \
    "$(git rev-parse --short HEAD)${extra[*]:+ ${extra[*]}}" "$load_before" "$load_after" "$work/snakemake.log" "$main_cpu" "$stat_before" "$stat_after" <<'EOF'
import csv, pathlib, re, subprocess, sys
start, end, jobs, config, commit, lb, la, log, main_cpu, sb, sa = sys.argv[1:]
wall = float(end) - float(start)
n_jobs = len(re.findall(r"^Finished jobid", pathlib.Path(log).read_text(), re.M))
total, cpu_total, peak, where = 0.0, 0.0, 0.0, ""
for f in pathlib.Path("results/benchmarks").rglob("*.tsv"):
    rows = list(csv.DictReader(f.open(), delimiter="\t"))
    if rows:
        total += float(rows[-1]["s"])
        if rows[-1].get("cpu_time") not in (None, "", "-", "NA"):
            cpu_total += float(rows[-1]["cpu_time"])
        rss = rows[-1]["max_rss"]
        if rss not in ("-", "NA") and float(rss) > peak:
            peak, where = float(rss), str(f)
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
print(f"commit {commit}, {config}, -j{jobs}: {n_jobs} jobs in {wall:.0f} s "
      f"({int(wall // 60)} min {wall % 60:.0f} s)")
# /proc/stat cpu line: user nice system idle iowait irq softirq steal ...
d = [int(b) - int(a) for a, b in zip(sb.split()[1:9], sa.split()[1:9])]
steal = 100.0 * d[7] / max(sum(d), 1)
print(f"summed job time (benchmark files) {total:.0f} s, job CPU {cpu_total:.0f} s; Snakemake's own "
      f"process {main_cpu} CPU s; peak job memory {peak:.0f} MB ({where})")
print(f"CPU time stolen by the hypervisor during the run: {steal:.1f} %")
print(f"machine: {nproc} cores, {cpu}; load average before {lb}, after {la}")
EOF
