#!/usr/bin/env bash
# facestyler-viewer --say: the line is heard through an audio device (SDL's
# disk driver: a real device clock, writing what it plays to a file) and the
# head plays the line's frames on that clock; with no audio device it speaks
# silently and says so once; a wrong --say is a one-line error.
set -u
viewer="$1"; tool="$2"; head="$3"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
xvfb="$(dirname "$0")/xvfb_run.sh"  # a display of its own (tests may run at once)
line="Hello there. The head speaks with sound."
"$tool" say "$line" --wav "$T/line.wav" > /dev/null || fail "say --wav"
samples=$(soxi -s "$T/line.wav")

out=$(SDL_AUDIODRIVER=disk SDL_DISKAUDIOFILE="$T/heard.raw" "$xvfb" "$viewer" --validate --head "$head" --say "$line" \
  --quit-after-speech --width 320 --height 240 2>&1) || fail "viewer --say: $out"
echo "$out" | tail -2
grep -q "spoke 1 line(s) through disk" <<<"$out" || fail "not spoken through the device: $out"
# The viewer makes a line a sentence at a time (each sentence's pause its own): its sound is
# within a tenth of the whole line's, and the device played all of it.
made=$(sed -n 's/.*last line: \([0-9]*\) samples.*/\1/p' <<<"$out")
[ -n "$made" ] && [ $(( made * 10 )) -ge $(( samples * 9 )) ] && [ $(( made * 10 )) -le $(( samples * 11 )) ] ||
  fail "the line's sound is ${made:-not reported} samples, the whole line's $samples: $out"
heard=$(( $(stat -c %s "$T/heard.raw") / 2 ))
[ "$heard" -ge "$made" ] || fail "the device played $heard samples of $made"
read -r last total < <(sed -n 's/.*frames up to \([0-9]*\) of \([0-9]*\) shown.*/\1 \2/p' <<<"$out")
[ -n "$total" ] && [ "$total" -gt 30 ] || fail "no line frames reported: $out"
[ "$last" -ge $(( total - 3 )) ] || fail "the head stopped at frame $last of $total"

# A recording of the line in another voice, slower: the device plays the recording, the head its aligned frames.
"$tool" say "$line" --voice en+f3 --rate 130 --wav "$T/recorded.wav" > /dev/null || fail "say --wav (recording)"
recorded=$(soxi -s "$T/recorded.wav")
out=$(SDL_AUDIODRIVER=disk SDL_DISKAUDIOFILE="$T/heard2.raw" "$xvfb" "$viewer" --validate --head "$head" \
  --audio "$T/recorded.wav" --text "$line" --quit-after-speech --width 320 --height 240 2>&1) || fail "viewer --audio: $out"
grep -q "spoke 1 line(s) through disk" <<<"$out" || fail "the recording was not played through the device: $out"
heard=$(( $(stat -c %s "$T/heard2.raw") / 2 ))
[ "$heard" -ge "$recorded" ] || fail "the device played $heard samples of the recording's $recorded"
grep -q "last line: $recorded samples" <<<"$out" || fail "the line is not the recording's $recorded samples: $out"
read -r last total < <(sed -n 's/.*frames up to \([0-9]*\) of \([0-9]*\) shown.*/\1 \2/p' <<<"$out")
expected=$(( recorded * 25 / 22050 ))
[ -n "$total" ] && [ "$total" -ge $(( expected - 2 )) ] && [ "$total" -le $(( expected + 2 )) ] \
  || fail "the stream has ${total:-no} frames for the recording's $expected: $out"
[ "$last" -ge $(( total - 3 )) ] || fail "the head stopped at frame $last of $total"
out=$(SDL_AUDIODRIVER=nosuchdriver "$xvfb" "$viewer" --head "$head" --audio "$T/recorded.wav" --quit-after-speech \
  --width 320 --height 240 2>&1) || fail "viewer --audio without a transcript: $out"
grep -q "recorded.wav: no transcript: recognised as" <<<"$out" || fail "no recognition note: $out"
grep -q "spoke 1 line(s)" <<<"$out" || fail "the recording was not played: $out"

out=$(SDL_AUDIODRIVER=nosuchdriver "$xvfb" "$viewer" --validate --head "$head" --say "$line" --quit-after-speech \
  --width 320 --height 240 2>&1) || fail "viewer --say without a device: $out"
[ "$(grep -c "speaking silently" <<<"$out")" -eq 1 ] || fail "expected one note about speaking silently: $out"
grep -q "spoke 1 line(s) through no device (silently)" <<<"$out" || fail "$out"

err=$(SDL_AUDIODRIVER=nosuchdriver "$xvfb" "$viewer" --head "$head" --say "Hello" --voice zz-none --quit-after-speech 2>&1) &&
  fail "an unknown voice was accepted"
grep -q "facestyler-viewer: unknown voice 'zz-none'" <<<"$err" || fail "unexpected error: $err"
err=$(SDL_AUDIODRIVER=nosuchdriver "$xvfb" "$viewer" --head "$head" --say "Hello" --emotion glee 2>&1) &&
  fail "an unknown emotion was accepted"
grep -q "unknown emotion 'glee'" <<<"$err" || fail "unexpected error: $err"
echo ok
