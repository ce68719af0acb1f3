#!/usr/bin/env bash
# init + bake from the command line, as a user runs them: outputs complete and
# well-formed (VRML checked by view3dscene's tovrmlx3d), errors clear, and a
# failed bake leaves the previous output untouched.
set -u
tool="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
photo=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg

"$tool" init "$photo" -o "$T/p/demo.fsp" || fail "init"
[ -s "$T/p/demo.fsp" ] && [ -s "$T/p/demo.fdp" ] || fail "init did not write project and FDP file"
grep -q '^FaceStyler 1.0' "$T/p/demo.fsp" || fail "no FSP header"
grep -q 'View "front"' "$T/p/demo.fsp" || fail "no front view"
[ "$(grep -cE '^[0-9]+\.[0-9]+ ' "$T/p/demo.fdp")" -eq 185 ] || fail "FDP file should hold 84 + 101 points"

"$tool" --validate bake "$T/p/demo.fsp" -o "$T/out" --size 512 --hair-size 256 --json > "$T/summary.json" \
  || fail "bake"
for f in face.fdp face.png face.ppm hair.wrl hair.png iris.ppm iris.png eyeball.ppm head.obj \
         preview_front.png preview_three_quarter.png; do
  [ -s "$T/out/$f" ] || fail "missing output $f"
  grep -q "\"$f\"" "$T/summary.json" || fail "summary does not list $f"
done
head -c 2 "$T/out/face.ppm" | grep -q P6 || fail "face.ppm is not a binary PPM"
grep -q '"gpu_bake"' "$T/summary.json" || fail "summary has no timings"
ls -a "$T/out" | grep -q staging && fail "staging directory left behind"

if command -v tovrmlx3d >/dev/null; then
  tovrmlx3d "$T/out/hair.wrl" > "$T/hair.x3dv" 2> "$T/vrml.err" || fail "tovrmlx3d failed: $(cat "$T/vrml.err")"
  [ ! -s "$T/vrml.err" ] || fail "tovrmlx3d complained: $(cat "$T/vrml.err")"
  grep -q IndexedFaceSet "$T/hair.x3dv" || fail "converted hair has no IndexedFaceSet"
else
  fail "tovrmlx3d (Debian package view3dscene) is not installed"
fi

# A failed bake (missing photograph) names the file and changes nothing.
before=$(cd "$T/out" && ls -la --time-style=+%s | md5sum)
sed 's/image = "[^"]*"/image = "missing_photo.jpg"/' "$T/p/demo.fsp" > "$T/p/broken.fsp"
err=$("$tool" bake "$T/p/broken.fsp" -o "$T/out" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "broken bake should exit 1, got $rc"
grep -q 'missing_photo.jpg: no such file' <<<"$err" || fail "unexpected error: $err"
after=$(cd "$T/out" && ls -la --time-style=+%s | md5sum)
[ "$before" = "$after" ] || fail "the failed bake changed the previous output"

# A malformed project names file and line.
printf 'FaceStyler 1.0\nView "front" = {\n  fdp = "demo.fdp"\n  colour = 3\n}\n' > "$T/p/bad.fsp"
err=$("$tool" bake "$T/p/bad.fsp" -o "$T/out2" 2>&1 >/dev/null) && fail "bad project accepted"
grep -q 'bad.fsp:4: unknown view key' <<<"$err" || fail "unexpected error: $err"
[ ! -e "$T/out2/face.png" ] || fail "output written for a bad project"

# No face in the photograph.
"$tool" init "$T/out/hair.png" -o "$T/q/none.fsp" 2> "$T/noface.err" && fail "init accepted a photo with no face"
grep -q 'no face found' "$T/noface.err" || fail "unexpected error: $(cat "$T/noface.err")"
[ ! -e "$T/q/none.fsp" ] || fail "project written although init failed"
echo ok
