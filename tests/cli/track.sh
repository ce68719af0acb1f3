#!/usr/bin/env bash
# facestyler track on the command line: a real recording's short cut to a FAP
# stream the player plays, its sidecar and ARKit curves; bad input is a clear
# error naming the file, with nothing written.
set -u
tool="$1"; video="$2"; head="$3"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
out=$("$tool" track "$video" -o "$T/a.fap" --seconds 3 --arkit-curves "$T/a.csv") || fail "track: $out"
grep -q "75 tracked" <<<"$out" || fail "expected all 75 frames tracked: $out"
grep -q "x realtime" <<<"$out" || fail "no speed in the summary: $out"
head -1 "$T/a.fap" | grep -q "^2.1 facestyler-track 25 75$" || fail "FAP header: $(head -1 "$T/a.fap")"
[ -s "$T/a.track.json" ] || fail "no sidecar"
python3 - "$T/a.track.json" <<'PY' || fail "sidecar"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "facestyler-track" and len(d["frames"]) == 75, d.keys()
assert all(f["face"] and f["translation"][2] > 0 for f in d["frames"])
assert d["filter"]["delay_s"] > 0
PY
[ "$(wc -l < "$T/a.csv")" -eq 76 ] || fail "ARKit curves: $(wc -l < "$T/a.csv") lines for 75 frames"
"$tool" --validate play "$T/a.fap" --head "$head" --width 160 --height 120 > /dev/null || fail "the track does not play"
# reenact: the demo head re-performs the recording, side by side; a video with
# sound (say's) is re-performed with its sound.
out=$("$tool" --validate reenact "$video" --head "$head" -o "$T/re.mp4" --side-by-side --seconds 2 \
      --frames "$T/re" --every 25) || fail "reenact: $out"
grep -q "50 frames at 800x300" <<<"$out" || fail "reenact side by side: $out"
[ "$(ls "$T/re" | wc -l)" -eq 2 ] || fail "reenact --frames: $(ls "$T/re")"
"$tool" say "Hello there, this is a test of the sound." --head "$head" -o "$T/hello.mp4" --width 320 --height 240 > /dev/null ||
  fail "say"
out=$("$tool" reenact "$T/hello.mp4" --head "$head" -o "$T/hello_re.mp4") || fail "reenact with sound: $out"
grep -q "with its sound ([1-9]" <<<"$out" || fail "reenact lost the sound: $out"
err=$("$tool" reenact "$video" --head "$head" -o "$T/re.txt" 2>&1) && fail "reenact to .txt accepted"
grep -q "re.txt" <<<"$err" || fail "unexpected: $err"
# Bad input.
expect() {  # expect PATTERN ARGS...: fails with PATTERN on stderr and writes no FAP file
  local pattern="$1"; shift
  rm -f "$T/bad.fap"
  err=$("$tool" track "$@" -o "$T/bad.fap" 2>&1 >/dev/null) && fail "accepted: $*"
  grep -q -- "$pattern" <<<"$err" || fail "track $*: expected '$pattern', got: $err"
  [ ! -e "$T/bad.fap" ] || fail "track $*: a FAP file was written"
  ! ls -a "$T" | grep -q '\.tmp-' || fail "track $*: a temporary file was left"
}
expect "missing.mp4: no such file" "$T/missing.mp4"
sox -n -r 16000 "$T/voice.wav" synth 1 sine 300 2> /dev/null
expect "voice.wav: holds no video stream" "$T/voice.wav"
head -c 20000 /dev/urandom > "$T/junk.mp4"
expect "junk.mp4" "$T/junk.mp4"
expect "no face in the first" "lavfi:testsrc2=size=320x240:rate=25:duration=12"
expect "face 3 asked for" "$video" --face 3 --seconds 1
err=$("$tool" track "$video" -o "$T/x.txt" 2>&1) && fail "an output not ending in .fap accepted"
grep -q "x.txt: the FAP stream's name must end in .fap" <<<"$err" || fail "unexpected: $err"
echo "track: ok"
