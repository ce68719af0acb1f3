#!/usr/bin/env bash
# facestyler say: a sentence becomes an MP4 (H.264 + AAC), a FAP stream the
# player plays and a WAV that sox reads at the same length; bad input is a
# one-line error that leaves no file (and an earlier video as it was).
set -u
tool="$1"; head="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
out=$("$tool" --validate say "Hello. This head speaks, with its lips in time." --head "$head" --width 320 --height 240 \
  --emotion joy:0.5 -o "$T/hello.mp4" --fap "$T/hello.fap" --wav "$T/hello.wav") || fail "say: $out"
echo "$out"
grep -q "frames 320x240 at 25 fps" <<<"$out" || fail "no summary: $out"
grep -q "synthesis .* render .* readback .* encode" <<<"$out" || fail "no breakdown: $out"
for f in hello.mp4 hello.fap hello.wav; do [ -s "$T/$f" ] || fail "$f missing"; done
head -c 12 "$T/hello.mp4" | grep -q "ftyp" || fail "hello.mp4 is not an MP4 file"
seconds=$(sed -n 's/.*: \([0-9.]*\) s of speech.*/\1/p' <<<"$out")
wav=$(soxi -D "$T/hello.wav") || fail "sox cannot read the WAV"
awk -v a="$seconds" -v b="$wav" 'BEGIN { exit !(a - b < 0.02 && b - a < 0.02) }' || fail "WAV is $wav s, speech $seconds s"
[ "$(soxi -r "$T/hello.wav")" = 22050 ] || fail "WAV rate $(soxi -r "$T/hello.wav")"
frames=$(head -1 "$T/hello.fap" | awk '{print $4}')
samples=$(soxi -s "$T/hello.wav")
expected=$(( (samples * 25 + 22049) / 22050 + 1 ))  # every frame of the sound, and the face at rest
[ "$frames" = "$expected" ] || fail "FAP stream has $frames frames, expected $expected for $samples samples"
"$tool" --validate play "$T/hello.fap" --head "$head" --width 64 --height 48 > /dev/null || fail "the FAP stream does not play"
ls -a "$T" | grep -q '\.tmp-' && fail "temporary files left: $(ls -a "$T")"

# Only the stream and the sound: no head, no GPU needed.
out=$("$tool" say "Only sound." --fap "$T/only.fap" --wav "$T/only.wav" --voice de --rate 220) || fail "say --fap --wav: $out"
[ -s "$T/only.fap" ] && [ -s "$T/only.wav" ] || fail "only.fap / only.wav missing"
printf 'Read from a file.\n' > "$T/text.txt"
"$tool" say --text-file "$T/text.txt" --wav "$T/file.wav" > /dev/null || fail "--text-file"

# Voices of both engines: listed, and Flite's speaks at its own rate (16 kHz).
voices=$("$tool" say --voices) || fail "say --voices"
for v in "flite      flite:slt" "espeak-ng  de " "espeak-ng  cmn-latn-pinyin"; do
  grep -qF -- "$v" <<<"$voices" || fail "say --voices lacks '$v': $voices"
done
"$tool" say "Good morning, my friend." --voice flite:slt --wav "$T/flite.wav" --fap "$T/flite.fap" > /dev/null \
  || fail "say --voice flite:slt"
[ "$(sox --i -r "$T/flite.wav")" = 16000 ] || fail "flite.wav is not 16 kHz"
out=$("$tool" say "妈妈" --voice cmn --wav "$T/cmn.wav" 2>&1 >/dev/null) || fail "say --voice cmn: $out"
grep -q "note: espeak-ng read part of the text in another language (en)" <<<"$out" \
  || fail "no note for espeak-ng's switch to English: $out"

# Lip sync to a recording of the text: another voice, slower; the stream as long as the recording.
"$tool" say "Hello, this is a recorded line." --voice en+m3 --rate 130 --wav "$T/recorded.wav" > /dev/null \
  || fail "the recording"
out=$("$tool" say "Hello, this is a recorded line." --audio "$T/recorded.wav" --fap "$T/recorded.fap" --wav "$T/back.wav") \
  || fail "say --audio: $out"
grep -q "s of speech" <<<"$out" || fail "say --audio printed: $out"
# Without its transcript: the words recognised (English), then aligned; in German, the loudness.
err=$("$tool" say --audio "$T/recorded.wav" --fap "$T/heard.fap" 2>&1 >/dev/null) || fail "say --audio, no text: $err"
grep -q "recorded.wav: no transcript: recognised as \"" <<<"$err" || fail "no recognition note: $err"
[ "$(head -1 "$T/heard.fap" | awk '{print $4}')" = "$(head -1 "$T/recorded.fap" | awk '{print $4}')" ] || fail "the recognised stream's length differs"
err=$("$tool" say --audio "$T/recorded.wav" --voice de --fap "$T/loud.fap" 2>&1 >/dev/null) || fail "say --audio --voice de: $err"
grep -q "'de' is not English: the mouth follows the sound's loudness" <<<"$err" || fail "no loudness note: $err"
# A recording of another sentence: aligned all the same, with a note that it does not seem to say the transcript.
"$tool" say "Bright yellow taxis queue outside the railway station every single morning." --voice en+m3 \
  --wav "$T/other.wav" > /dev/null || fail "the other recording"
err=$("$tool" say "Hello, this is a recorded line." --audio "$T/other.wav" --fap "$T/other.fap" 2>&1 >/dev/null) \
  || fail "say --audio (another sentence): $err"
grep -q "other.wav: low confidence: the recording does not seem to say the transcript" <<<"$err" \
  || fail "no low-confidence note: $err"
err=$("$tool" say "Hello, this is a recorded line." --audio "$T/recorded.wav" --fap "$T/recorded2.fap" 2>&1 >/dev/null)
grep -q "low confidence" <<<"$err" && fail "a matching recording was called low confidence: $err"
cmp -s "$T/recorded.wav" "$T/back.wav" || fail "say --audio did not keep the recording's sound"
rec=$(sox --i -D "$T/recorded.wav")
frames=$(head -1 "$T/recorded.fap" | awk '{print $4}')
awk -v f="$frames" -v s="$rec" 'BEGIN { exit !(f >= s * 25 - 1 && f <= s * 25 + 2) }' \
  || fail "the stream has $frames frames for $rec s of recording"
out=$("$tool" say "Hello, this is a recorded line." --audio "$T/recorded.wav" --head "$head" --width 64 --height 48 \
  -o "$T/recorded.mp4") || fail "say --audio -o: $out"
grep -q "$(printf '%.3f' "$rec") s of speech" <<<"$out" || fail "the video is not as long as the recording ($rec s): $out"
# The sound of a video (AAC in MP4) is a recording too.
err=$("$tool" say --audio "$T/recorded.mp4" "Hello, this is a recorded line." --fap "$T/from_mp4.fap" 2>&1 >/dev/null) \
  || fail "say --audio VIDEO: $err"
[ "$(head -1 "$T/from_mp4.fap" | awk '{print $4}')" -ge "$(head -1 "$T/recorded.fap" | awk '{print $4}')" ] \
  || fail "the video's sound is shorter than the recording"

cp "$T/hello.mp4" "$T/keep.mp4"
expect_error() {  # expect_error PATTERN ARGS...: fails with PATTERN in its one-line error
  local pattern="$1"; shift
  local err
  err=$("$tool" say "$@" 2>&1 >/dev/null) && fail "accepted: $*"
  grep -q -- "$pattern" <<<"$err" || fail "expected '$pattern', got: $err"
  [ "$(wc -l <<<"$err")" -eq 1 ] || fail "more than one line: $err"
}
expect_error "nothing to say: the text is empty" "   " --head "$head" -o "$T/empty.mp4"
expect_error "unknown voice 'zz-none'" "Hello" --voice zz-none --head "$head" -o "$T/voice.mp4"
expect_error "$T/nodir/x.mp4: its folder does not exist" "Hello" --head "$head" -o "$T/nodir/x.mp4"
expect_error "unknown emotion 'glee'" "Hello" --emotion glee --wav "$T/e.wav"
expect_error "must be even" "Hello" --head "$head" --width 321 -o "$T/odd.mp4"
expect_error "nothing to write" "Hello"
expect_error "no baked head here" "Hello" --head "$T/nohead" -o "$T/nohead.mp4"
expect_error "text.txt.missing: no such file" --text-file "$T/text.txt.missing" --wav "$T/m.wav"
expect_error "nosuch.wav: no such file" "Hello" --audio "$T/nosuch.wav" --fap "$T/a.fap"
expect_error "text.txt: cannot open" "Hello" --audio "$T/text.txt" --fap "$T/a.fap"
expect_error "^facestyler: $T/clip.avi1: no video container for this file name" "Hello" --head "$head" -o "$T/clip.avi1"
printf "ffconcat version 1.0\nfile '%s'\n" "$T/recorded.wav" > "$T/list.ffconcat"
expect_error "list.ffconcat: is not a sound file read here" "Hello" --audio "$T/list.ffconcat" --fap "$T/a.fap"
ln -s loop.wav "$T/loop.wav"
expect_error "loop.wav: cannot be read: Too many levels of symbolic links" "Hello" --audio "$T/loop.wav" --fap "$T/a.fap"
for f in a.fap empty.mp4 voice.mp4 e.wav odd.mp4 nohead.mp4 m.wav clip.avi1; do [ -e "$T/$f" ] && fail "$f written by a failed run"; done
# A failure while writing (injected at the first durable-write step) leaves the earlier video as it was.
FACESTYLER_TEST_FAULT=fail@1 "$tool" say "Another line." --head "$head" --width 64 --height 48 -o "$T/keep.mp4" \
  > /dev/null 2>&1 && fail "the injected failure was not reported"
cmp -s "$T/keep.mp4" "$T/hello.mp4" || fail "a failed run changed keep.mp4"
ls -a "$T" | grep -q '\.tmp-' && fail "temporary files left after a failure: $(ls -a "$T")"
echo ok
