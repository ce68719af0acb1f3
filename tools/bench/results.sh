#!/usr/bin/env bash
# docs/results.md's charts, measured again: the frame rate at LP_NUM_THREADS 2 and 1, the bake
# against the map's size, the lip sync's alignment and the novel views of bench-real, each
# bench's JSON kept in OUT, then tools/bench/plots.py draws docs/charts/ from them.
# Usage: bash tools/bench/results.sh [OUT (default build/bench-results)] [FRAMES per cell (default 200)]
set -euo pipefail
cd "$(dirname "$0")/../.."
tool=build/tools/facestyler
out=${1:-build/bench-results}
frames=${2:-200}
mkdir -p "$out"
[ -d build/readme-demo/head ] || "$tool" demo -o build/readme-demo > /dev/null
head=build/readme-demo/head
"$tool" bench --head "$head" --frames "$frames" --bake-sizes 512,1024,2048,4096 --bake-views 1,3 -o "$out/threads2"
LP_NUM_THREADS=1 "$tool" bench --head "$head" --frames "$frames" --no-bake -o "$out/threads1"
"$tool" bench --align -o "$out/align"
"$tool" bench-real --size 1024 -o "$out/real"
/usr/bin/python3 tools/bench/plots.py --bench "$out/threads2" "$out/threads1" --align "$out/align" \
  --realism "$out/real" -o docs/charts
