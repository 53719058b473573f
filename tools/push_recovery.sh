#!/usr/bin/env bash
# Push recovery as a figure of merit (issue 13): for C1, C2 and pitch control, the
# largest push (N, held for 0.1 s at t = 7 s; forward unless DIRECTION_DEG says
# otherwise, 180 backward) after which the gait recovers
# (summary.json's push.recovered: back within tolerance for three cycles, no failure),
# found by bisection over push.force_n with plain runs, two at a time.
# Bisection assumes one boundary: below it every push recovers, above none does. It
# reports the boundary it found and, as a check, the outcome at half of it.
# usage: tools/push_recovery.sh [DIRECTION_DEG] [RESOLUTION_N] [MAX_N]
set -euo pipefail
cd "$(dirname "$0")/.."
direction=${1:-0}
resolution=${2:-5}
max=${3:-800}
bin=build/scoutsim
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# prints "true" when the gait recovered from a push of $2 N in scenario $1, else why not
recovered() {
  local dir="$out/$(basename "$1" .lua)_$2"
  "$bin" run "$1" --quiet --out "$dir" --set push.t_s=7 --set push.force_n="$2" \
    --set push.duration_s=0.1 --set push.direction_deg="$direction" --duration 11 >/dev/null 2>&1 || true
  /usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1]))['push']
print('true' if p['recovered'] else p['why_not'])" "$dir/summary.json"
}

bisect() {  # scenario -> "largest_recovered_n first_failing_n"
  local lo=1 hi=$max
  if [ "$(recovered "$1" "$hi")" = true ]; then echo "$hi >$max"; return; fi
  while [ $((hi - lo)) -gt "$resolution" ]; do
    local mid=$(((lo + hi) / 2))
    if [ "$(recovered "$1" "$mid")" = true ]; then lo=$mid; else hi=$mid; fi
  done
  echo "$lo $hi"
}

printf '%-16s %-30s %14s %14s %12s\n' controller scenario recovers_n fails_n half_check
run_one() {
  local base
  base=$(recovered "$2" 1)  # a 1 N push: is there a steady gait to push at all?
  if [ "$base" != true ]; then
    printf '%-16s %-30s %s\n' "$1" "$2" "no steady gait to push (1 N push: $base)"
    return
  fi
  read -r lo hi < <(bisect "$2")
  local half=$(((lo + 1) / 2)) check
  check=$([ "$(recovered "$2" "$half")" = true ] && echo "ok" || echo "FAILS at $half")
  printf '%-16s %-30s %14s %14s %12s\n' "$1" "$2" "$lo" "$hi" "$check"
}
run_one C1 examples/bound_open_loop.lua > "$out/c1.txt" &
run_one C2 examples/bound_closed_loop.lua > "$out/c2.txt"
wait
run_one pitch_control examples/pitch_control.lua > "$out/pc.txt"
cat "$out/c1.txt" "$out/c2.txt" "$out/pc.txt"
echo "push: force_n for 0.1 s at t = 7 s, direction ${direction} deg (0 forward, 180 back); runs of 11 s;" \
  "resolution ${resolution} N (impulse = force x 0.1 s)"
