#!/usr/bin/env bash
# facestyler bench, a few frames per mode: every output is complete and well-formed
# (a smoke test of the benchmark, not a timed test).
set -u
tool="$1"; head="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$tool" --validate bench -o "$T/out" --head "$head" --frames 4 --resolutions 160x120,128x96 \
  --bake-sizes 256,512 --bake-views 1,3 > "$T/log" 2>&1 || { cat "$T/log"; fail "bench failed"; }
cat "$T/log"
for f in bench.csv bench.json bench.png; do [ -s "$T/out/$f" ] || fail "missing $f"; done
# CSV: header, 2 resolutions x 6 modes, 2 sizes x 2 view counts.
[ "$(grep -c '^frame,' "$T/out/bench.csv")" -eq 12 ] || fail "expected 12 frame rows"
[ "$(grep -c '^bake,' "$T/out/bench.csv")" -eq 4 ] || fail "expected 4 bake rows"
head -1 "$T/out/bench.csv" | grep -q '^kind,width,height,mode,frames,median_ms,p10_ms,p90_ms,fps,cpu_ms,gpu_ms' || fail "CSV header"
for mode in textured/cached/full textured/cached/face textured/standard/full textured/standard/face smooth/full smooth/face; do
  grep -q ",160,120,$mode,4," "$T/out/bench.csv" || fail "no 160x120 $mode row with 4 frames"
done
# JSON: the environment and one entry per cell.
for key in '"device"' '"driver"' '"vulkan"' '"lp_num_threads"' '"cpu_count"'; do
  grep -q "$key" "$T/out/bench.json" || fail "JSON lacks $key"
done
[ "$(grep -c '"median_ms"' "$T/out/bench.json")" -eq 12 ] || fail "JSON should hold 12 frame cells"
[ "$(grep -c '"gpu_bake_ms"' "$T/out/bench.json")" -eq 4 ] || fail "JSON should hold 4 bake cells"
if command -v python3 >/dev/null; then python3 -m json.tool "$T/out/bench.json" > /dev/null || fail "JSON does not parse"; fi
# PNG: signature.
[ "$(head -c 8 "$T/out/bench.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "bench.png is not a PNG"
grep -q 'map size  views' "$T/log" || fail "no bake table on the terminal"
grep -q 'resolution  mode' "$T/log" || fail "no frame table on the terminal"
# --window: the viewer's swapchain rate (under Xvfb without a display) beside the
# present-only ceiling and the headless rate of the same run, as CSV and JSON.
"$tool" --validate bench -o "$T/win" --head "$head" --frames 20 --resolutions 320x240 --no-bake --window > "$T/wlog" 2>&1 ||
  { cat "$T/wlog"; fail "bench --window failed"; }
cat "$T/wlog"
head -1 "$T/win/window.csv" | grep -q '^width,height,window_fps,present_only_fps,headless_fps,' || fail "window.csv header"
row=$(grep '^320,240,' "$T/win/window.csv") || fail "no 320x240 row in window.csv"
awk -F, '{ exit !($3 > 0 && $4 > 0 && $5 > 0) }' <<< "$row" || fail "a rate is not positive: $row"
python3 -m json.tool "$T/win/window.json" > /dev/null || fail "window.json does not parse"
grep -q '"present_mode"' "$T/win/window.json" || fail "window.json lacks the present mode"
grep -q 'window/ceiling' "$T/wlog" || fail "no window table on the terminal"
echo ok
