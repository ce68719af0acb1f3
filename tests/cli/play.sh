#!/usr/bin/env bash
# facestyler play: every xface file plays on the demo head headless; PNG frames
# come out; a malformed FAP file is a clear error.
set -u
tool="$1"; head="$2"; xface="$3"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for f in "$xface"/*.fap; do
  out=$("$tool" --validate play "$f" --head "$head" --width 160 --height 120) || fail "play $f: $out"
  grep -q "frames of" <<<"$out" || fail "no summary for $f"
done
"$tool" --validate play "$xface/joy.fap" --head "$head" -o "$T/frames" --every 50 --width 200 --height 150 \
  --environment /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg --blur 10 || fail "play with frames"
[ "$(ls "$T/frames" | wc -l)" -eq 3 ] || fail "expected frames 0, 50, 100; got $(ls "$T/frames")"
printf '2.1 bad 25 3\n0 0 1\n' > "$T/bad.fap"
err=$("$tool" play "$T/bad.fap" --head "$head" 2>&1 >/dev/null) && fail "bad FAP accepted"
grep -q 'bad.fap:2: mask line must have 68 flags' <<<"$err" || fail "unexpected error: $err"
# 69 flags (FAPs 1-68, then an extra 0): played; where a leading FAP 0 slot would fit too
# (FAP 19 and 21, or 18 and 20), the note says so once on stderr, however many frames.
m69() { for k in $(seq 1 68); do case " $* " in *" $k "*) printf '1 ';; *) printf '0 ';; esac; done; echo 0; }
{ echo "2.1 wide 25 3"; for f in 0 1 2; do m69 19 21; echo "$f 300 300"; done; } > "$T/wide.fap"
err=$("$tool" play "$T/wide.fap" --head "$head" --width 160 --height 120 2>&1 >/dev/null) || fail "69-flag file refused: $err"
[ "$(grep -c 'wide.fap:2: a 69-flag mask line read as FAPs 1-68, then one extra flag' <<<"$err")" -eq 1 ] ||
  fail "expected one note on stderr, got: $err"
{ echo "2.1 wide 25 1"; m69 3 68 | sed 's/0$/1/'; echo "0 100 5"; } > "$T/extra.fap"
err=$("$tool" play "$T/extra.fap" --head "$head" 2>&1 >/dev/null) && fail "an extra flag of 1 accepted"
grep -q "extra.fap:2: a 69-flag mask line's last flag" <<<"$err" || fail "unexpected error: $err"
# The light and the environment by name: an unknown light lists the known ones; the head's
# own photograph without the person plays; a head without one says so.
err=$("$tool" play "$xface/joy.fap" --head "$head" --frames 1 --light sunset 2>&1 >/dev/null) && fail "an unknown light was accepted"
grep -q "unknown light 'sunset' (the lights are photo, studio, flat)" <<<"$err" || fail "unexpected error: $err"
for light in photo studio flat; do
  "$tool" --validate play "$xface/joy.fap" --head "$head" --frames 2 --width 160 --height 120 --light $light \
    --environment photo --head-only > /dev/null || fail "play --light $light --environment photo --head-only"
done
mkdir -p "$T/bare"
cp -rL "$head/." "$T/bare/" && find "$T/bare" -name background.png -delete
err=$("$tool" play "$xface/joy.fap" --head "$T/bare" --frames 1 --environment photo 2>&1 >/dev/null) && fail "no background.png, yet played"
grep -q "has no background.png for the photo environment" <<<"$err" || fail "unexpected error: $err"
# Not regular files (a FIFO would block an open for ever, a device never ends): refused at once.
mkfifo "$T/pipe.fap"
err=$(timeout 30 "$tool" play "$T/pipe.fap" --head "$head" 2>&1 >/dev/null) && fail "a FIFO was played"
grep -q 'pipe.fap: is not a regular file (a FIFO, device or socket)' <<<"$err" || fail "unexpected error: $err"
err=$(timeout 30 "$tool" play "$xface/joy.fap" --head "$head" --frames 1 --environment /dev/zero 2>&1 >/dev/null) &&
  fail "/dev/zero was an environment"
grep -q '/dev/zero: is not a regular file' <<<"$err" || fail "unexpected error: $err"
mkdir -p "$T/fifohead"
cp -rL "$head/face.fdp" "$T/fifohead/" && mkfifo "$T/fifohead/face.png"
err=$(timeout 30 "$tool" play "$xface/joy.fap" --head "$T/fifohead" --frames 1 2>&1 >/dev/null) && fail "a FIFO face map was read"
grep -q 'face.png: is not a regular file' <<<"$err" || fail "unexpected error: $err"
# A cache that cannot be kept (its folder under a file): one note, after the work, when the
# command succeeds; none when it fails (its error alone).
touch "$T/notadir"
err=$(FACESTYLER_CACHE_DIR="$T/notadir/cache" "$tool" play "$xface/joy.fap" --head "$head" --frames 2 --width 64 \
  --height 48 2>&1 >/dev/null) || fail "play with an unwritable cache: $err"
[ "$(grep -c 'note: cannot keep a cache' <<<"$err")" -eq 1 ] || fail "expected one cache note: $err"
[ "$(grep -c 'note:' <<<"$err")" -eq 1 ] || fail "expected only the cache note: $err"
err=$(FACESTYLER_CACHE_DIR="$T/notadir/cache" "$tool" play "$T/bad.fap" --head "$head" 2>&1 >/dev/null) &&
  fail "bad FAP accepted"
grep -q 'bad.fap:2: mask line must have 68 flags' <<<"$err" || fail "unexpected error: $err"
grep -q 'note:' <<<"$err" && fail "a failing command noted its cache: $err"
echo ok
