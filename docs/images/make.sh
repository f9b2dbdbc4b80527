#!/bin/sh
# Regenerates the pictures of docs/gui.md and the README: the main window and
# each dock at 1024x700 and 1600x1000, from shipped scenarios, with
# `contourlab --screenshot` under xvfb-run (no saved settings are read).
#   docs/images/make.sh            (uses build/app/gui/contourlab)
#   CONTOURLAB=/path/to/contourlab docs/images/make.sh
# Needs xvfb-run (Debian: xvfb) and, to shrink the files, pngquant if present.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
app=${CONTOURLAB:-$root/build/app/gui/contourlab}
[ -x "$app" ] || { echo "error: $app not found (build the contourlab target or set CONTOURLAB)" >&2; exit 2; }
scen=$root/resources/scenarios
shot() { # OUT SCENARIO SIZE [options...]
  out=$1 scenario=$2 size=$3
  shift 3
  xvfb-run -a -s "-screen 0 1600x1000x24" "$app" "$scenario" --size "$size" --screenshot "$here/$out" "$@"
  if command -v pngquant >/dev/null 2>&1; then pngquant --force --skip-if-larger --quality 70-95 --output "$here/$out" "$here/$out" || true; fi
  echo "$out"
}
# The README's picture: seed 001 Table 5, contour error magnified x200.
shot main_window.png "$scen/papers/seed001_table5_circle_ccc.json" 1600x1000 --magnify 200 --dock path
for size in 1024x700 1600x1000; do
  shot "window-$size-path.png" "$scen/papers/seed001_table5_circle_ccc.json" $size --magnify 200 --dock path
  shot "window-$size-machine.png" "$scen/papers/seed001_table5_circle_ccc.json" $size --view time --dock machine
  shot "window-$size-control.png" "$scen/papers/seed001_table3_circle_estimators.json" $size --view time --dock control
  shot "window-$size-cutting.png" "$scen/papers/seed000_fig8_circle_cutting.json" $size --view tracking --dock cutting
  shot "window-$size-tuning.png" "$scen/papers/seed001_table5_circle_ccc.json" $size --view tracking --dock tuning
done
shot window-1024x700-polar.png "$scen/papers/seed001_table5_circle_ccc.json" 1024x700 --view polar --dock results
# The user guide's "Ballbar": the two-direction test with its ranked diagnosis.
shot window-1600x1000-ballbar.png "$scen/ballbar/combined.json" 1600x1000 --view polar --dock results
# docs/gui.md "Captures": a recording with the seed 001 scenario's simulation over it.
shot capture_overlay.png "$scen/seed001_table2_pid.json" 1600x1000 --view time --dock machine --capture "$root/resources/captures/circle_capture.json"
du -ch "$here"/*.png | tail -1
