#!/usr/bin/env bash
# Memory benchmark: peak resident memory of a run after 1 min and after 60 min of
# simulated time (logging at 1 Hz, so the log file is small), planar and 3D. Flat
# memory means the two figures of a model are about the same.
# usage: tools/memory_bench.sh [MINUTES]   (default 60; SCOUTSIM=path/to/scoutsim)
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-60}
bin=${SCOUTSIM:-build/scoutsim}
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
peak_kb() {  # scenario duration_s -> peak RSS in kB
  /usr/bin/time -f "%M" -o "$out/rss" "$bin" run "$1" --duration "$2" --quiet \
    --set log_rate_hz=1 --set failure.stop_after_s=-1 --out "$out/run" >/dev/null
  cat "$out/rss"
}
printf "%-28s %14s %14s %10s\n" scenario "peak RSS 1 min" "at $minutes min" "growth"
for scenario in examples/bound_open_loop.lua examples/bound_3d.lua; do
  a=$(peak_kb "$scenario" 60)
  b=$(peak_kb "$scenario" $((minutes * 60)))
  awk -v s="$scenario" -v a="$a" -v b="$b" \
    'BEGIN { printf "%-28s %11.1f MB %11.1f MB %7.1f MB\n", s, a / 1024, b / 1024, (b - a) / 1024 }'
done
