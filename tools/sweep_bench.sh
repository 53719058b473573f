#!/usr/bin/env bash
# Throughput of `scoutsim sweep` on the local pool, one core against two: the same
# sweep of the open-loop bound (RUNS runs of 5 s simulated each, logs written) with
# --jobs 1 pinned to each of two cores in turn, and with --jobs 2 on both, REPEAT
# times in rotating order so that drift in the machine's speed falls on all three.
#
# One core's throughput is the mean of the two cores' (runs/s): on a VM the two can
# differ by 20-50 % for minutes at a time, so a --jobs 1 run that happens to land on
# the slow or the fast one says little by itself. Prints each round, then the
# medians and the speed-up: --jobs 2's throughput over one core's.
# usage: tools/sweep_bench.sh [REPEAT [RUNS]]   (SCOUTSIM=path/to/scoutsim for another build)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-5}
runs=${2:-64}
bin=${SCOUTSIM:-build/scoutsim}
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 1; }
command -v taskset >/dev/null || { echo "needs taskset (util-linux)" >&2; exit 1; }
read -r cpu_a cpu_b < <(taskset -pc $$ | sed 's/.*: //' | tr ',' '\n' |
  awk -F- '{if (NF == 2) for (i = $1; i <= $2; ++i) print i; else print $1}' | head -2 | xargs)
[ -n "${cpu_b:-}" ] || { echo "needs two cores" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sweep() {  # $1 cores (taskset list), $2 jobs, $3 folder: prints the wall time in seconds
  local start end
  start=$(date +%s.%N)
  taskset -c "$1" "$bin" sweep examples/bound_open_loop.lua \
    --vary stance_torque_back_nm=-45:$((runs - 46)):1 --duration 5 --jobs "$2" --quiet --out "$3"
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "cores $cpu_a and $cpu_b of $(nproc), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
: >"$scratch/speedups"
for r in $(seq "$repeat"); do
  declare -A t=()
  for k in 0 1 2; do  # the order rotates from round to round
    case $(((k + r) % 3)) in
      0) t[a]=$(sweep "$cpu_a" 1 "$scratch/a") ;;
      1) t[b]=$(sweep "$cpu_b" 1 "$scratch/b") ;;
      2) t[two]=$(sweep "$cpu_a,$cpu_b" 2 "$scratch/two") ;;
    esac
  done
  for one in a b; do
    cmp -s "$scratch/$one/results.csv" "$scratch/two/results.csv" ||
      { echo "results.csv differs between --jobs 1 and 2" >&2; exit 1; }
  done
  rm -rf "$scratch/a" "$scratch/b" "$scratch/two"
  # runs/s of one core: the mean of the two cores' rates
  speedup=$(echo "($runs / ${t[two]}) / (($runs / ${t[a]} + $runs / ${t[b]}) / 2)" | bc -l)
  echo "$speedup" >>"$scratch/speedups"
  printf 'round %d: %d runs x 5 s: --jobs 1 on core %s %.2f s, on core %s %.2f s; --jobs 2 %.2f s: speed-up %.2fx\n' \
    "$r" "$runs" "$cpu_a" "${t[a]}" "$cpu_b" "${t[b]}" "${t[two]}" "$speedup"
done
printf 'median speed-up of --jobs 2 over one core: %.2fx (%d rounds)\n' "$(median <"$scratch/speedups")" "$repeat"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
