#!/usr/bin/env bash
# A new user's first commands: --version, help that ends with examples, the
# nearest name for a mistyped subcommand or option, `make` from a photograph to
# DIR/project + DIR/head (its errors too), and the version in the outputs' metadata.
# Usage: first_contact.sh FACESTYLER VERSION
set -u
tool="$1" version="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
photo=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg

[ "$("$tool" --version)" = "facestyler $version" ] || fail "--version printed '$("$tool" --version)'"

# Every subcommand's help ends with examples that name the subcommand.
subs=$("$tool" --help | awk '/^(SUBCOMMANDS|Subcommands):/ {on = 1; next} /^[A-Za-z][A-Za-z ]*:/ {on = 0} on && /^  [a-z]/ {print $1}')
[ "$(wc -w <<<"$subs")" -ge 18 ] || fail "the help lists only: $subs"
for s in $subs; do
  out=$("$tool" "$s" --help) || fail "$s --help exited $?"
  examples=$(awk '/^Examples:/ {on = 1; next} on' <<<"$out")
  [ -n "$examples" ] || fail "$s --help has no examples"
  grep -q "facestyler $s" <<<"$examples" || fail "$s --help's examples do not run $s: $examples"
done

# The nearest name, for a subcommand and for an option.
err=$("$tool" mkae x.jpg -o y 2>&1); rc=$?
[ $rc -ne 0 ] || fail "a mistyped subcommand succeeded"
grep -q "did you mean the subcommand make" <<<"$err" || fail "no suggestion for 'mkae': $err"
err=$("$tool" bake p.fsp -o out --sizee 512 2>&1); rc=$?
[ $rc -ne 0 ] || fail "a mistyped option succeeded"
grep -q "did you mean --size" <<<"$err" || fail "no suggestion for --sizee: $err"
err=$("$tool" make "$photo" -o "$T/x" --no-prevew 2>&1) && fail "make --no-prevew succeeded"
grep -q "did you mean --no-preview" <<<"$err" || fail "no suggestion for --no-prevew: $err"
err=$("$tool" bake p.fsp -o out --zzzzzzzz 2>&1)
grep -q "did you mean" <<<"$err" && fail "a word near nothing got a suggestion: $err"

# make: one command from the photograph to the head, in the demo's layout.
"$tool" --validate make "$photo" -o "$T/me" --size 512 --hair-size 256 > "$T/make.out" 2>&1 \
  || fail "make: $(cat "$T/make.out")"
[ -s "$T/me/project/grace_hopper.fsp" ] || fail "make wrote no project: $(ls -R "$T/me")"
for f in face.fdp face.png hair.wrl iris.png preview_front.png; do
  [ -s "$T/me/head/$f" ] || fail "make wrote no head/$f"
done
grep -q "look at $T/me/head/preview_front.png" "$T/make.out" || fail "make does not say where to look: $(cat "$T/make.out")"
grep -q "facestyler say" "$T/make.out" || fail "make does not say what to do next"
# Again into the same folder: replaced, as bake replaces a head.
"$tool" make "$photo" -o "$T/me" --size 256 --hair-size 128 --no-preview > /dev/null 2>&1 || fail "make into its own folder again"
# The version in the metadata.
grep -q "^# .*Face Styler $version" "$T/me/project/grace_hopper.fsp" || fail "the FSP does not carry the version: $(head -1 "$T/me/project/grace_hopper.fsp")"
"$tool" export "$T/me/head" -o "$T/me.gltf" > /dev/null 2>&1 || fail "export"
grep -q "\"generator\" *: *\"Face Styler $version\"" "$T/me.gltf" || fail "glTF's asset.generator lacks the version"

# An animated WebP (the README's moving picture): RIFF/WEBP with an ANIM chunk and one
# ANMF frame per frame played, the camera swinging (--turn), written atomically.
"$tool" say "Hello there." --fap "$T/hello.fap" > /dev/null || fail "say --fap"
"$tool" --validate play "$T/hello.fap" --head "$T/me/head" --frames 6 --width 96 --height 96 --turn 30 \
  --video "$T/hello.webp" > /dev/null 2>&1 || fail "play --video .webp"
/usr/bin/python3 - "$T/hello.webp" <<'PY' || fail "the animated WebP is not one"
import struct, sys
data = open(sys.argv[1], "rb").read()
assert data[:4] == b"RIFF" and data[8:12] == b"WEBP", "not RIFF/WEBP"
assert struct.unpack("<I", data[4:8])[0] + 8 == len(data), "RIFF size"
chunks, i = [], 12
while i < len(data):
    tag, size = data[i:i + 4], struct.unpack("<I", data[i + 4:i + 8])[0]
    chunks.append((tag, data[i + 8:i + 8 + size]))
    i += 8 + size + (size & 1)
tags = [t for t, _ in chunks]
assert b"VP8X" in tags and b"ANIM" in tags, tags
frames = [p for t, p in chunks if t == b"ANMF"]
assert len(frames) == 6, f"{len(frames)} frames"
w = 1 + int.from_bytes(frames[0][6:9], "little")
h = 1 + int.from_bytes(frames[0][9:12], "little")
assert w <= 96 and h <= 96, (w, h)
assert len(set(frames)) >= 5, "the frames do not change"
print(f"animated WebP: {len(frames)} frames, {len(data)} bytes")
PY
ls -a "$T" | grep -q '\.tmp' && fail "a temporary was left beside the WebP"

# make's bad input: a photo without a face names it; an -o that is not ours is refused.
python3 -c "
import struct, zlib
w = h = 64
raw = b''.join(b'\0' + bytes([200, 200, 200]) * w for _ in range(h))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
open('$T/wall.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
    + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))"
err=$("$tool" make "$T/wall.png" -o "$T/wall" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "make on a photo with no face exited $rc"
grep -q "wall.png" <<<"$err" || fail "the no-face error does not name the photo: $err"
[ ! -e "$T/wall/head" ] || fail "a failed make left a head"
mkdir -p "$T/notes" && echo "mine" > "$T/notes/todo.txt"
err=$("$tool" make "$photo" -o "$T/notes" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "make into a folder of other files exited $rc"
grep -q "not a head or project folder" <<<"$err" && grep -q "todo.txt" <<<"$err" || fail "unclear refusal: $err"
[ "$(cat "$T/notes/todo.txt")" = mine ] && [ "$(ls "$T/notes")" = todo.txt ] || fail "the refused folder changed"
echo ok
