#!/usr/bin/env bash
# --track: a live face puppeteers the head in serve and in the viewer. A video
# file plays at its own rate; an endless generated source (this machine has no
# camera: lavfi stands in for v4l2) ends on SIGINT with the FAP stream written
# whole; a missing source is a clear error before anything starts.
set -u
tool="$1"; viewer="$2"; video="$3"; head="$4"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
frames_of() { head -1 "$1" | awk '{print $4}'; }
# serve, a file at its own rate for 4 s.
err=$("$tool" --validate serve --head "$head" --video-out "$T/live.mp4" --seconds 4 --track "$video" \
      --track-out "$T/live.fap" 2>&1 >/dev/null) || fail "serve --track: $err"
grep -q "delay from arrival to the head drawn p50" <<<"$err" || fail "no delay reported: $err"
n=$(frames_of "$T/live.fap")
[ "$n" -ge 50 ] && [ "$n" -le 100 ] || fail "a file at its own rate for 4 s gave $n frames"
[ "$(( $(grep -vc '^#' "$T/live.fap") ))" -eq $((2 * n + 1)) ] || fail "the FAP file does not hold its $n frames"
"$tool" play "$T/live.fap" --head "$head" --width 64 --height 48 > /dev/null || fail "the live track does not play"
# serve, an endless source: SIGINT ends it, the stream written whole.
"$tool" serve --head "$head" --video-out "$T/endless.mp4" --track "lavfi:testsrc2=size=320x240:rate=25" \
  --track-out "$T/endless.fap" > /dev/null 2> "$T/endless.err" &
pid=$!
sleep 4
kill -INT $pid
wait $pid || fail "serve after SIGINT: $(cat "$T/endless.err")"
n=$(frames_of "$T/endless.fap")
[ "$n" -gt 10 ] || fail "an endless track ended by SIGINT wrote $n frames"
[ "$(( $(grep -vc '^#' "$T/endless.fap") ))" -eq $((2 * n + 1)) ] || fail "the endless track's file is not whole"
! ls -a "$T" | grep -q '\.tmp-' || fail "a temporary file was left"
# A missing source: an error naming it, before the head starts.
err=$("$tool" serve --head "$head" --video-out "$T/x.mp4" --seconds 1 --track "$T/nothing.mp4" 2>&1) &&
  fail "a missing source accepted"
grep -q "nothing.mp4: no such file" <<<"$err" || fail "unexpected: $err"
# The viewer, in a real (virtual) window.
err=$("$(dirname "$0")/xvfb_run.sh" "$viewer" --validate --head "$head" --track "$video" --track-out "$T/viewer.fap" --frames 300 \
      --width 320 --height 240 2>&1 >/dev/null) || fail "viewer --track: $err"
grep -q "delay from arrival to the head drawn" <<<"$err" || fail "viewer: no delay reported: $err"
[ "$(frames_of "$T/viewer.fap")" -gt 0 ] || fail "viewer: no frame tracked"
echo "track_live: ok"
