#!/usr/bin/env bash
# The viewer's windowed bench as a user runs it (validation on): two window
# sizes, the full scene and the present-only ceiling measured at each, the
# JSON report written with both; a bad size is a one-line error.
set -u
xvfb="$1"; viewer="$2"; head="$3"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
out=$("$xvfb" -s "-screen 0 1280x1024x24" "$viewer" --validate --head "$head" --bench 320x240,640x480 \
  --bench-frames 20 --bench-json "$T/w.json" 2>&1) || fail "the bench failed: $out"
echo "$out"
for size in '"width": 320, "height": 240' '"width": 640, "height": 480'; do
  line=$(grep -F "$size" "$T/w.json") || fail "no cell for $size in $(cat "$T/w.json")"
  grep -qE '"window_fps": [1-9][0-9]*\.[0-9]+' <<<"$line" || fail "no window rate: $line"
  grep -qE '"present_only_fps": [1-9][0-9]*\.[0-9]+' <<<"$line" || fail "no present-only rate: $line"
done
grep -q '"device": "' "$T/w.json" || fail "the device is not named"
err=$("$xvfb" "$viewer" --head "$head" --bench 640x 2>&1) && fail "a bad size was accepted"
grep -qF -- "--bench: '640x' is not a size WIDTHxHEIGHT (16 to 16384 each)" <<<"$err" || fail "unexpected error: $err"
echo "window bench: all checks passed"
