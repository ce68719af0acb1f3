#!/usr/bin/env bash
# Benchmark of start-up: `facestyler play FAP --frames 1` (wall, process start
# included), `facestyler info`, and the viewer's first frame (its own report,
# measured from the start of the process, under Xvfb when there is no
# display); each cold (an empty cache folder: the generic head derived, no
# pipeline cache) and warm (the caches of the run before), RUNS times, medians.
# Usage: tools/bench/startup.sh [HEAD_DIR] [RUNS]
set -eu
source "$(dirname "$0")/common.sh"
head="${1:-facestyler-demo/head}"; runs="${2:-7}"
[ -f "$fap" ] || { echo "startup: no FAP file at $fap"; exit 1; }
bench_display

median() { sort -n | awk '{a[NR]=$1} END {printf "%.3f", a[int((NR+1)/2)]}'; }
wall() {  # seconds of one run of "$@"
  local t0 t1; t0=$(date +%s%N); "$@" > /dev/null 2>&1; t1=$(date +%s%N)
  echo "$(( (t1 - t0) / 1000 ))" | awk '{printf "%.4f\n", $1 / 1e6}'
}
first_frame() { "${display[@]}" "$viewer" --head "$head" --frames 1 "$@" 2>/dev/null | grep -oE 'first frame presented [0-9.]+' | grep -oE '[0-9.]+$'; }

for mode in cold warm; do
  play=(); info=(); view=()
  for i in $(seq "$runs"); do
    if [ "$mode" = cold ]; then rm -rf "$T/cache"; fi
    export FACESTYLER_CACHE_DIR="$T/cache"
    play+=("$(wall "$tool" play "$fap" --head "$head" --frames 1)")
    info+=("$(wall "$tool" info)")
    if [ "$mode" = cold ]; then rm -rf "$T/cache"; fi
    view+=("$(first_frame)")
  done
  printf '%s: play --frames 1 %s s, info %s s, viewer first frame %s s (medians of %d)\n' "$mode" \
    "$(printf '%s\n' "${play[@]}" | median)" "$(printf '%s\n' "${info[@]}" | median)" \
    "$(printf '%s\n' "${view[@]}" | median)" "$runs"
done
echo "device: $("$tool" info 2>/dev/null | grep -m1 -oE 'llvmpipe[^,;]*|NVIDIA[^,;]*|AMD[^,;]*|Intel[^,;]*' || echo unknown)"
