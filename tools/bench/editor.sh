#!/usr/bin/env bash
# Benchmark of the editor's live head (issue: the Face Styler application):
# under Xvfb, a project made from the Grace Hopper portrait (as init does),
# DRAGS drags of different points in the front view, EVENTS mouse events each,
# the full bake at 2048² (face) / 1024² (hair). Per drag event: the edit, the
# calibration and the new meshes on the GPU; per frame while dragging: that
# plus the panels, the head drawn and the frame presented; from each drag's
# end: until the quick re-bake (1024²) is on screen, and until the 2048² maps
# that refine it are. Medians; JSON in OUT (default: editor.json here).
# Usage: tools/bench/editor.sh [DRAGS] [EVENTS] [OUT]
set -eu
source "$(dirname "$0")/common.sh"
drags="${1:-8}"; events="${2:-20}"; out="${3:-editor.json}"
bench_display 1600x900x24
"$tool" init /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg -o "$T/p.fsp" > /dev/null
points=(9.3 3.5 8.3 2.10 4.3 11.1 20.5 10.1)
script="wait"
for i in $(seq "$drags"); do
  p=${points[$(( (i - 1) % ${#points[@]} ))]}
  dx=$(( i % 2 ? 6 : -6 )); dy=$(( i % 3 ? 3 : -3 ))
  script="$script; select $p; drag front $dx $dy $events; wait"
done
"${display[@]}" "$editor" "$T/p.fsp" --width 1600 --height 900 --frames 100000 --bench-json "$out" \
  --script "$script; quit" | grep "live head"
echo "editor: $out"
