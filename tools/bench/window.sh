#!/usr/bin/env bash
# The windowed frame rate beside the headless one (thesis Tables 5-7 measured
# where a person sees them): for each size, in one run, the viewer's full
# scene through its swapchain, the display's present-only ceiling (clear +
# present), and `facestyler play` headless; under Xvfb when there is no display.
# Usage: tools/bench/window.sh [HEAD_DIR] [FRAMES] [SIZES]
# (default: the demo head, 300 frames, 800x600,1024x768,1280x1024,1280x720,1920x1080).
set -eu
source "$(dirname "$0")/common.sh"
head="${1:-facestyler-demo/head}"; frames="${2:-300}"
sizes="${3:-800x600,1024x768,1280x1024,1280x720,1920x1080}"
env_image=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
bench_display 1920x1200x24
"${display[@]}" "$viewer" --head "$head" --environment "$env_image" --bench "$sizes" --bench-frames "$frames" \
  --bench-json "$T/window.json" > "$T/window.txt"
printf '%-10s %12s %14s %10s %18s %16s\n' size window_fps present_only headless window/ceiling window/min
for cell in ${sizes//,/ }; do
  w=${cell%x*}; h=${cell#*x}
  line=$(grep -E "\"width\": $w, \"height\": $h," "$T/window.json" || true)
  win=$(grep -oE '"window_fps": [0-9.]+' <<<"$line" | grep -oE '[0-9.]+$' || echo 0)
  ceil=$(grep -oE '"present_only_fps": [0-9.]+' <<<"$line" | grep -oE '[0-9.]+$' || echo 0)
  headless=$("$tool" play "$fap" --head "$head" --width "$w" --height "$h" --environment "$env_image" \
    --frames "$frames" | grep -oE '\(([0-9.]+) fps\)' | grep -oE '[0-9.]+')
  awk -v c="$cell" -v a="$win" -v b="$ceil" -v d="$headless" 'BEGIN {
    m = b < d ? b : d; printf "%-10s %12.1f %14.1f %10.1f %18.2f %16.2f\n", c, a, b, d, (b > 0 ? a / b : 0), (m > 0 ? a / m : 0) }'
done
echo "device: $(grep -oE '"device": "[^"]*"' "$T/window.json" | cut -d'"' -f4); present mode $(grep -oE '"present_mode": "[^"]*"' "$T/window.json" | cut -d'"' -f4), $(grep -oE '"swapchain_images": [0-9]+' "$T/window.json" | grep -oE '[0-9]+$') images"
