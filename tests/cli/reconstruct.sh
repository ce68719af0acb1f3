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
grep -q 'mask = "demo_front_mask.png"' "$T/p/demo.fsp" || fail "the project does not reference the person mask"
[ -s "$T/p/demo_front_mask.png" ] || fail "init did not write the person mask"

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

# A side photograph: the baked head rendered in profile is given as the left
# view; init aligns it from its profile, fits the hair to its outline,
# mirrors it for the right, and masks all three.
fap="$(dirname "$0")/../data/shared/data/fap/xface/joy.fap"  # the shared FAP files' copy in the tests
"$tool" play "$fap" --head "$T/out" --yaw 90 --frames 1 --width 600 --height 800 -o "$T/profile" > /dev/null \
  || fail "play (the profile)"
"$tool" init "$photo" --left "$T/profile/frame_00000.png" -o "$T/side/s.fsp" > "$T/side.out" 2>&1 \
  || fail "init with a side view: $(cat "$T/side.out")"
for v in front left right; do
  grep -q "View \"$v\"" "$T/side/s.fsp" || fail "no $v view"
  grep -q "role = \"$v\"" "$T/side/s.fsp" || fail "the $v view's role is not recorded"
  [ -s "$T/side/s_${v}_mask.png" ] || fail "no $v mask"
done
[ -s "$T/side/s_right_mirrored.png" ] || fail "the left view was not mirrored for the right"
[ "$(grep -c 'aligned from its profile' "$T/side.out")" -eq 2 ] || fail "the side views were not aligned: $(cat "$T/side.out")"
grep -q "hair fitted to the profile's outline" "$T/side.out" || fail "the hair was not fitted to a profile"

# A failed bake (missing photograph) names the file and changes nothing.
before=$(cd "$T/out" && ls -la --time-style=+%s | md5sum)
sed 's/image = "[^"]*"/image = "missing_photo.jpg"/' "$T/p/demo.fsp" > "$T/p/broken.fsp"
err=$("$tool" bake "$T/p/broken.fsp" -o "$T/out" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "broken bake should exit 1, got $rc"
grep -q 'broken.fsp:[0-9]*: image "missing_photo.jpg" names no file' <<<"$err" || fail "unexpected error: $err"
after=$(cd "$T/out" && ls -la --time-style=+%s | md5sum)
[ "$before" = "$after" ] || fail "the failed bake changed the previous output"

# A malformed project names file and line.
printf 'FaceStyler 1.0\nView "front" = {\n  fdp = "demo.fdp"\n  colour = 3\n}\n' > "$T/p/bad.fsp"
err=$("$tool" bake "$T/p/bad.fsp" -o "$T/out2" 2>&1 >/dev/null) && fail "bad project accepted"
grep -q 'bad.fsp:4: unknown view key' <<<"$err" || fail "unexpected error: $err"
[ ! -e "$T/out2/face.png" ] || fail "output written for a bad project"

# A mask of the wrong size, and a focal length <= 0, are one-line errors naming the file.
sed 's/mask = "[^"]*"/mask = "..\/out\/iris.png"/' "$T/p/demo.fsp" > "$T/p/badmask.fsp"
err=$("$tool" bake "$T/p/badmask.fsp" -o "$T/out3" 2>&1 >/dev/null) && fail "a mask of the wrong size was accepted"
grep -q 'iris.png: mask is 256x256, its photograph 512x600' <<<"$err" || fail "unexpected error: $err"
[ ! -e "$T/out3/face.png" ] || fail "output written for a bad mask"
sed 's/^  imageRotate = \(.*\)$/  imageRotate = \1\n  focalLength = -2/' "$T/p/demo.fsp" > "$T/p/badfocal.fsp"
err=$("$tool" bake "$T/p/badfocal.fsp" -o "$T/out3" 2>&1 >/dev/null) && fail "a negative focal length was accepted"
grep -q 'badfocal.fsp:[0-9]*: view "front": focalLength must be a positive' <<<"$err" || fail "unexpected error: $err"

# A group photo: the astronaut portrait also shows a badge the detector takes for a face;
# the clear face is chosen and said, --face picks another, a face that is not there is an error.
astronaut=/usr/lib/python3/dist-packages/skimage/data/astronaut.png
if [ -e "$astronaut" ]; then
  out=$("$tool" init "$astronaut" -o "$T/a/a.fsp") || fail "init of the astronaut portrait"
  grep -q '2 faces found; using face 2' <<<"$out" || fail "the choice of face was not said: $out"
  grep -q 'head turned' <<<"$out" || fail "the pose was not said: $out"
  err=$("$tool" init "$astronaut" --face 3 -o "$T/a/b.fsp" 2>&1 >/dev/null) && fail "face 3 of 2 accepted"
  grep -q 'face 3 asked for, but 2 faces were found' <<<"$err" || fail "unexpected error: $err"
else
  fail "$astronaut (Debian package python3-skimage) is not installed"
fi

# An init that fails at its last step (the project's name is taken by a folder) leaves
# none of the files it wrote on the way (masks, FDP file).
mkdir -p "$T/w/w.fsp"
"$tool" init "$photo" -o "$T/w/w.fsp" > /dev/null 2> "$T/w.err" && fail "init wrote over a folder"
[ ! -e "$T/w/w_front_mask.png" ] && [ ! -e "$T/w/w.fdp" ] || fail "a failed init left files: $(ls "$T/w")"
grep -q 'w.fsp' "$T/w.err" || fail "unexpected error: $(cat "$T/w.err")"

# A second init over a project that fails on the way (an injected write failure)
# leaves the first project's files as they were, and no temporaries.
"$tool" init "$photo" -o "$T/r/r.fsp" > /dev/null || fail "init r"
before=$(cd "$T/r" && md5sum r.fsp r.fdp r_front_mask.png)
FACESTYLER_TEST_FAULT=fail@2 "$tool" init "$photo" -o "$T/r/r.fsp" > /dev/null 2> "$T/r.err" && fail "the injected failure was not reported"
grep -q 'injected failure' "$T/r.err" || fail "unexpected error: $(cat "$T/r.err")"
[ "$(cd "$T/r" && md5sum r.fsp r.fdp r_front_mask.png)" = "$before" ] || fail "a failed init changed the previous project"
[ -z "$(ls -a "$T/r" | grep tmp-)" ] || fail "a failed init left temporaries: $(ls -a "$T/r")"

# No face in the photograph.
"$tool" init "$T/out/hair.png" -o "$T/q/none.fsp" 2> "$T/noface.err" && fail "init accepted a photo with no face"
grep -q 'no face found' "$T/noface.err" || fail "unexpected error: $(cat "$T/noface.err")"
[ ! -e "$T/q/none.fsp" ] || fail "project written although init failed"
echo ok
