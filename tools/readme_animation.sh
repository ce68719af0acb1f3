#!/usr/bin/env bash
# The README's moving picture (docs/head.webp): the demo head saying a line while
# the camera swings 30 degrees to each side and back, as an animated WebP.
# Usage: bash tools/readme_animation.sh [FACESTYLER] [HEAD] [OUT.webp]
#   (defaults: build/tools/facestyler, the demo head built into build/readme-demo, docs/head.webp)
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-build/tools/facestyler}
head=${2:-}
out=${3:-docs/head.webp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$head" ]; then
  "$tool" demo -o build/readme-demo > /dev/null
  head=build/readme-demo/head
fi
"$tool" say "Hello. I was a photograph a moment ago; now I can talk to you." --fap "$work/line.fap" > /dev/null
"$tool" play "$work/line.fap" --head "$head" --environment photo --blur 10 --zoom 0.95 \
  --video "$out" --width 320 --height 320 --turn 30 > /dev/null
echo "wrote $out ($(du -h "$out" | cut -f1))"
