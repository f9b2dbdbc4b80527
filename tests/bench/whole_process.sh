#!/bin/sh
# Whole-process figures of issue 11 item 4, from binaries already built (this
# script builds nothing):
#   run --no-trace     a 100-turn circle (R 10 mm, 62 mm/s, T 1 ms, 101,343 samples,
#                      CCC on the tangent model)       target <= 40 ms
#   run with trace     the same writing trace.csv      target <= 80 ms
#   peak RSS           of the --no-trace run (/usr/bin/time -v)  target <= 20 MB
#   linearity          --no-trace at 10x and 100x the samples (ms per 10^5 samples)
#   gcode --summary    a generated 200,000-move G1/G2/G3 program  target <= 0.2 s
# Each time is the median of REPEAT runs (default 7).
# Usage: tests/bench/whole_process.sh [BUILD_DIR]   (default: build-release, else build)
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-}
if [ -z "$build" ]; then
  if [ -x "$here/build-release/app/cli/contourlab-cli" ]; then build="$here/build-release"; else build="$here/build"; fi
fi
cli="$build/app/cli/contourlab-cli"
[ -x "$cli" ] || { echo "no contourlab-cli in $build (build it first: this script builds nothing)" >&2; exit 1; }
repeat=${REPEAT:-7}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

scenario() {  # scenario TURNS FILE
  cat > "$2" <<JSON
{"name": "whole process: $1-turn circle", "sampling_time_s": 0.001,
 "path": {"type": "circle", "center": [0, 0], "radius": 10, "turns": $1},
 "feed": {"rate_mm_s": 62},
 "axes": {
   "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
         "controller": {"type": "pid", "kp": 5, "ki": 1, "kd": 0.1}},
   "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
         "controller": {"type": "pid", "kp": 5, "ki": 1, "kd": 0.1}}},
 "contour": {"estimator": "tangent", "controller": {"type": "ccc", "gain": 1}}}
JSON
}

now_ns() { date +%s%N; }
have_perf=0
if command -v perf > /dev/null 2>&1 && perf stat -x, -e task-clock true > /dev/null 2>&1; then have_perf=1; fi

# median_ms CMD...: runs CMD $repeat times; prints the median wall time and the
# median CPU time (task-clock from perf stat, else user + sys) in ms. On a loaded
# machine the CPU time is the figure to compare; the wall time includes waiting.
median_ms() {
  i=0
  : > "$tmp/wall"
  : > "$tmp/cpu"
  while [ $i -lt "$repeat" ]; do
    t0=$(now_ns)
    if [ $have_perf = 1 ]; then
      perf stat -x, -e task-clock -o "$tmp/stat" "$@" > /dev/null
      t1=$(now_ns)
      awk -F, '/task-clock/ {printf "%.3f\n", $1}' "$tmp/stat" >> "$tmp/cpu"
    else
      /usr/bin/time -f "%U %S" -o "$tmp/stat" "$@" > /dev/null
      t1=$(now_ns)
      awk '{printf "%.3f\n", ($1 + $2) * 1000}' "$tmp/stat" >> "$tmp/cpu"
    fi
    echo $(( (t1 - t0) / 1000 )) >> "$tmp/wall"
    i=$((i + 1))
  done
  w=$(sort -n "$tmp/wall" | awk '{a[NR]=$1} END {printf "%.1f", a[int((NR+1)/2)]/1000}')
  c=$(sort -n "$tmp/cpu" | awk '{a[NR]=$1} END {printf "%.1f", a[int((NR+1)/2)]}')
  echo "$w ms wall, $c ms CPU"
}

scenario 100 "$tmp/circle100.json"
scenario 1000 "$tmp/circle1000.json"
scenario 10000 "$tmp/circle10000.json"

# A 200,000-move program: G1 lines and G2/G3 half circles, on a drifting grid.
awk 'BEGIN {
  print "G21 G90 G17"; print "G0 X0 Y0"; print "F1200"
  x = 0; y = 0
  for (i = 0; i < 200000; i++) {
    m = i % 3
    if (m == 0) { x += 1.5; printf "G1 X%.3f Y%.3f\n", x, y }
    else if (m == 1) { printf "G2 X%.3f Y%.3f I0.5 J0\n", x + 1, y; x += 1 }
    else { printf "G3 X%.3f Y%.3f I0.5 J0\n", x + 1, y; x += 1 }
    if (x > 500) { x = 0; y += 2; printf "G0 X%.3f Y%.3f\n", x, y; i++ }
  }
  print "M2"
}' > "$tmp/moves200k.ngc"

echo "contourlab whole-process figures ($cli, median of $repeat)"
ms=$(median_ms "$cli" run "$tmp/circle100.json" --out "$tmp/o1" --no-trace --quiet)
echo "run --no-trace, 101,343 samples:     $ms   (target <= 40)"
ms=$(median_ms "$cli" run "$tmp/circle100.json" --out "$tmp/o2" --quiet)
echo "run with trace.csv, 101,343 samples: $ms   (target <= 80)"
rss=$(/usr/bin/time -v "$cli" run "$tmp/circle100.json" --out "$tmp/o3" --no-trace --quiet 2>&1 >/dev/null |
      awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); printf "%.1f", $2 / 1024}')
echo "peak RSS, run --no-trace:            $rss MB   (target <= 20)"
rss=$(/usr/bin/time -v "$cli" run "$tmp/circle100.json" --out "$tmp/o4" --quiet 2>&1 >/dev/null |
      awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); printf "%.1f", $2 / 1024}')
echo "peak RSS, run with trace.csv:        $rss MB"
for turns in 1000 10000; do
  r=$(( repeat < 3 ? repeat : 3 ))
  ms=$(REPEAT=$r; repeat=$r; median_ms "$cli" run "$tmp/circle$turns.json" --out "$tmp/o5" --no-trace --quiet)
  rss=$(/usr/bin/time -v "$cli" run "$tmp/circle$turns.json" --out "$tmp/o6" --no-trace --quiet 2>&1 >/dev/null |
        awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); printf "%.1f", $2 / 1024}')
  echo "run --no-trace, $turns turns ($(( turns * 1013 )) samples): $ms, peak RSS $rss MB"
done
ms=$(median_ms "$cli" gcode "$tmp/moves200k.ngc" --summary)
echo "gcode --summary, 200,000 moves:      $ms   (target <= 200)"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
