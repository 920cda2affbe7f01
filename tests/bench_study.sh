#!/usr/bin/env bash
# Speed of `kitesim study` (issue 13, deliverable 7, local part):
#   1. per-run overhead of a `kitesim run` process (what a Dask worker
#      starts per run): process start, FMU unpack and load, scenario parse,
#      one 10 ms step, summary.json and system.ssp written;
#   2. per-run overhead inside `kitesim study` (FMUs loaded once per
#      process, one instance set per run);
#   3. one thread against two on the same study, and the study's
#      throughput in simulated seconds per wall second.
# Usage: tests/bench_study.sh [KITESIM] (default target/release/kitesim);
# the FMUs from $KITE_FMU_DIR or target/fmu. Prints the load (uptime)
# before and after: the machine has 2 cores, shared.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/kitesim}
export KITE_FMU_DIR=${KITE_FMU_DIR:-$PWD/target/fmu}
work=target/bench-study
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
echo "load before: $(uptime)"

ms() { echo $(( ($(date +%s%N) - $1) / 1000000 )); }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

# 1. kitesim run processes, 20 of them, each a new output directory.
for i in $(seq 20); do
    t=$(date +%s%N)
    "$bin" run defaults --stop 0.01 --no-plots --out "$work/run$i" >/dev/null
    ms "$t"
done | median | xargs -I{} echo "kitesim run process (start, unpack, parse, 1 step, files): median {} ms wall of 20"
cpu=$( { /usr/bin/time -f "%U %S" "$bin" run defaults --stop 0.01 --no-plots --out "$work/cpu" >/dev/null; } 2>&1 | tail -1)
echo "  its CPU time (user sys): $cpu s"

# 2. 100 runs of one step inside one study process, one thread.
cat >"$work/overhead.toml" <<'EOF'
scenario = "defaults"
stop = 0.01
[random]
n = 100
seed = 1
"controller.path.b" = [1.5, 1.7]
EOF
t=$(date +%s%N)
"$bin" study "$work/overhead.toml" --out "$work/overhead" --threads 1 >/dev/null 2>&1
w=$(ms "$t")
echo "kitesim study, 100 runs of one step on 1 thread: $w ms wall, $((w * 10)) us per run (start-up and check included)"

# 3. 8 runs of 300 s, on 1 then 2 threads (fresh output each), five
#    times interleaved: the best of each, the least disturbed by others.
cat >"$work/scale.toml" <<'EOF'
scenario = "defaults"
stop = 300
seeds = [1, 2, 3, 4]
[grid]
"controller.path.mean_elevation" = [0.25, 0.3]
EOF
for rep in 1 2 3 4 5; do
    for n in 1 2; do
        rm -rf "$work/scale$n"
        t=$(date +%s%N)
        cpu=$( { /usr/bin/time -f "%U %S" "$bin" study "$work/scale.toml" --out "$work/scale$n" --threads "$n" >/dev/null 2>"$work/err"; } 2>&1; tail -1 "$work/err")
        w=$(ms "$t")
        c=$(echo "$cpu" | tail -1 | awk '{printf "%d", 1000 * ($1 + $2)}')
        echo "$n $w $c"
        echo "  threads $n: $w ms wall, $c ms CPU" >&2
    done
done >"$work/scale.txt"
best() { awk -v n="$1" '$1 == n {print $2}' "$work/scale.txt" | sort -n | head -1; }
b1=$(best 1)
b2=$(best 2)
cpu() { awk -v n="$1" '$1 == n {print $3}' "$work/scale.txt" | sort -n | head -1; }
echo "  least CPU time of the study: 1 thread $(cpu 1) ms, 2 threads $(cpu 2) ms (equal: the threads share no work; 2x on two idle cores)"
echo "8 runs of 300 s (2400 simulated s), best of 5: 1 thread $b1 ms ($((2400000 / b1)) simulated s per wall s), 2 threads $b2 ms ($((2400000 / b2)) simulated s per wall s): 2 threads $(awk -v a="$b1" -v b="$b2" 'BEGIN {printf "%.2f", a / b}')x 1"
echo "load after: $(uptime)"
