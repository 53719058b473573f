#!/usr/bin/env bash
# Throughput of `scoutsim sweep` on the local pool: the same 16 runs of the open-loop
# bound (5 s simulated each, logs written) with --jobs 1 and --jobs 2, wall time of
# each and the speed-up. The load average is printed before and after: the speed-up
# only means something on an otherwise idle machine.
# usage: tools/sweep_bench.sh [REPEAT]   (SCOUTSIM=path/to/scoutsim for another build)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-1}
bin=${SCOUTSIM:-build/scoutsim}
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sweep() {  # $1 jobs, $2 folder: prints the wall time in seconds
  local start end
  start=$(date +%s.%N)
  "$bin" sweep examples/bound_open_loop.lua --vary stance_torque_back_nm=-45:-30:1 \
    --duration 5 --jobs "$1" --quiet --out "$2"
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}
echo "cores: $(nproc), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$repeat"); do
  t1=$(sweep 1 "$scratch/j1_$r")
  t2=$(sweep 2 "$scratch/j2_$r")
  cmp -s "$scratch/j1_$r/results.csv" "$scratch/j2_$r/results.csv" ||
    { echo "results.csv differs between --jobs 1 and 2" >&2; exit 1; }
  printf 'run %d: 16 runs x 5 s: --jobs 1 %.2f s, --jobs 2 %.2f s, speed-up %.2fx\n' \
    "$r" "$t1" "$t2" "$(echo "$t1 / $t2" | bc -l)"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
