#!/usr/bin/env bash
# Throughput of `scoutsim sweep` on the local pool: the same sweep of the open-loop
# bound (RUNS runs of 5 s simulated each, logs written) with --jobs 1 and --jobs 2,
# REPEAT times in alternating order (1 then 2, then 2 then 1) so that drift in the
# machine's speed falls on both. Prints each pair, then the speed-up of the medians.
# The load average is printed before and after: the figures only mean something on
# an otherwise idle machine.
# usage: tools/sweep_bench.sh [REPEAT [RUNS]]   (SCOUTSIM=path/to/scoutsim for another build)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-5}
runs=${2:-64}
bin=${SCOUTSIM:-build/scoutsim}
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sweep() {  # $1 jobs, $2 folder: prints the wall time in seconds
  local start end
  start=$(date +%s.%N)
  "$bin" sweep examples/bound_open_loop.lua --vary stance_torque_back_nm=-45:$((runs - 46)):1 \
    --duration 5 --jobs "$1" --quiet --out "$2"
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "cores: $(nproc), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
: >"$scratch/t1"
: >"$scratch/t2"
for r in $(seq "$repeat"); do
  if [ $((r % 2)) -eq 1 ]; then
    t1=$(sweep 1 "$scratch/j1_$r")
    t2=$(sweep 2 "$scratch/j2_$r")
  else
    t2=$(sweep 2 "$scratch/j2_$r")
    t1=$(sweep 1 "$scratch/j1_$r")
  fi
  cmp -s "$scratch/j1_$r/results.csv" "$scratch/j2_$r/results.csv" ||
    { echo "results.csv differs between --jobs 1 and 2" >&2; exit 1; }
  rm -rf "$scratch/j1_$r" "$scratch/j2_$r"
  echo "$t1" >>"$scratch/t1"
  echo "$t2" >>"$scratch/t2"
  printf 'pair %d: %d runs x 5 s: --jobs 1 %.2f s, --jobs 2 %.2f s, speed-up %.2fx\n' \
    "$r" "$runs" "$t1" "$t2" "$(echo "$t1 / $t2" | bc -l)"
done
m1=$(median <"$scratch/t1")
m2=$(median <"$scratch/t2")
printf 'medians: --jobs 1 %.2f s (%.0f runs/s), --jobs 2 %.2f s (%.0f runs/s): speed-up %.2fx\n' \
  "$m1" "$(echo "$runs / $m1" | bc -l)" "$m2" "$(echo "$runs / $m2" | bc -l)" \
  "$(echo "$m1 / $m2" | bc -l)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
