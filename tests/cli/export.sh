#!/usr/bin/env bash
# facestyler export as a user runs it: the demo head as .glb (with an xface FAP
# animation), as .gltf + .bin, with JPEG maps downscaled; every file passes the
# Khronos glTF-Validator with no error and no warning; bad input is a one-line
# error naming the file, and leaves no file behind.
set -u
tool="$1"; head="$2"; xface="$3"; validator="$4"; here="$(dirname "$0")"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -d "$validator/node_modules/gltf-validator" ] || fail "the glTF validator is not installed in $validator (tools/setup.sh installs it)"
validate() { node "$here/../gltf/validate.js" "$validator" "$1" > "$T/report" 2>&1 || fail "validator: $(cat "$T/report")"; tail -1 "$T/report"; }

# PNG maps in, PNG maps out: OpenImageIO's module is never needed (here it cannot be found).
FACESTYLER_IMAGE_MODULE="$T/none.so" "$tool" export "$head" -o "$T/head.glb" --fap "$xface/joy.fap" > "$T/out" ||
  fail "export .glb"
cat "$T/out"
grep -q '108 animation frames' "$T/out" || fail "the animation was not exported: $(cat "$T/out")"
validate "$T/head.glb"
size=$(stat -c %s "$T/head.glb")
[ "$size" -le 20000000 ] || fail "the 2048² head with its morph targets is $size bytes (> 20 MB)"

"$tool" export "$head" -o "$T/g/head.gltf" --fap "$xface/fear.fap" > /dev/null 2>&1 && fail "export into a missing folder succeeded"
mkdir -p "$T/g"
"$tool" export "$head" -o "$T/g/head.gltf" --fap "$xface/fear.fap" > /dev/null || fail "export .gltf"
[ -s "$T/g/head.bin" ] || fail "no head.bin beside head.gltf"
validate "$T/g/head.gltf"

err=$(FACESTYLER_IMAGE_MODULE="$T/none.so" "$tool" export "$head" -o "$T/j.glb" --texture-format jpeg 2>&1) &&
  fail "JPEG maps were written without the image module"
grep -q "this image format needs OpenImageIO, whose module (libfacestyler_oiio.so) could not be loaded: $T/none.so: no such file" <<<"$err" ||
  fail "unexpected error without the image module: $err"
[ ! -e "$T/j.glb" ] || fail "a failed export left j.glb"
"$tool" export "$head" -o "$T/small.glb" --texture-format jpeg --texture-size 512 > /dev/null || fail "export jpeg"
validate "$T/small.glb"
[ "$(stat -c %s "$T/small.glb")" -lt "$size" ] || fail "downscaled JPEG maps did not make the file smaller"

# Import too: the exported head (morph targets, skin) and its semantics load as a generic head.
"$tool" export "$head" -o "$T/gh.glb" --semantics "$T/gh.semantics.json" > /dev/null || fail "export with --semantics"
out=$("$tool" generic-head --mesh "$T/gh.glb" --semantics "$T/gh.semantics.json") || fail "the exported head does not load as a generic head"
want=$("$tool" generic-head | grep -oE '[0-9]+ of 84 FDPs on the skin')
grep -q "$want" <<<"$out" || fail "the exported head as a generic head: $out (the MakeHuman head: $want)"

# The avatar shapes alone (ARKit, Oculus visemes, extras), animated by ARKit weights fitted to the
# FAP stream, and the stream as ARKit weight curves (CSV and JSON).
"$tool" export "$head" -o "$T/arkit.glb" --morphs arkit --fap "$xface/joy.fap" --arkit-curves "$T/joy.csv" > "$T/out" ||
  fail "export --morphs arkit"
grep -q '92 + 92 + 20 morph targets' "$T/out" || fail "the ARKit set is not 72 shapes and 20 arc correctives on skin and mouth: $(cat "$T/out")"
validate "$T/arkit.glb"
"$tool" export "$head" -o "$T/arkit2.glb" --morphs arkit --fap "$xface/joy.fap" --arkit-curves "$T/joy.json" > /dev/null ||
  fail "export --arkit-curves .json"
python3 - "$T/joy.csv" "$T/joy.json" <<'PYEOF2' || fail "the ARKit curves"
import csv, json, sys
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], rows[1:]
assert head[:4] == ["frame", "time", "eyeBlinkLeft", "eyeLookDownLeft"] and head[-1] == "tongueOut" and len(head) == 54, head
assert len(body) == 108, len(body)
assert abs(float(body[25][1]) - 1.0) < 1e-3, body[25][1]  # 25 fps
values = [[float(x) for x in r[2:]] for r in body]
assert all(0.0 <= x <= 1.0 for r in values for x in r)
jaw = head.index("jawOpen") - 2
assert max(r[jaw] for r in values) > 0.2, "the jaw never opens"
doc = json.load(open(sys.argv[2]))
assert doc["fps"] == 25 and doc["names"] == head[2:] and len(doc["frames"]) == 108
assert max(abs(a - b) for r, q in zip(values, doc["frames"]) for a, b in zip(r, q)) < 2e-4
PYEOF2
err=$("$tool" export "$head" -o "$T/x.glb" --morphs blendshapes 2>&1) && fail "an unknown morph set was accepted"
grep -q 'unknown morph set "blendshapes" (mpeg4, arkit or all)' <<<"$err" || fail "unexpected error: $err"
err=$("$tool" export "$head" -o "$T/x.glb" --arkit-curves "$T/c.csv" 2>&1) && fail "curves without a FAP stream"
grep -q -- "--arkit-curves needs a FAP stream" <<<"$err" || fail "unexpected error: $err"
err=$("$tool" export "$head" -o "$T/x.glb" --fap "$xface/joy.fap" --arkit-curves "$T/c.txt" 2>&1) && fail "curves as .txt"
grep -q "c.txt: the curves' file must end in .csv or .json" <<<"$err" || fail "unexpected error: $err"
[ ! -e "$T/c.csv" ] && [ ! -e "$T/c.txt" ] || fail "a refused export wrote its curves"
"$tool" export "$head" -o "$T/missing/x.glb" --fap "$xface/joy.fap" --arkit-curves "$T/c.csv" > /dev/null 2>&1 &&
  fail "an export into a missing folder succeeded"
[ ! -e "$T/c.csv" ] || fail "a failed glTF left its curves behind"

# The full-body avatar: valid, and within the size the avatar tools take.
"$tool" export "$head" -o "$T/body.glb" --body --fap "$xface/joy.fap" > "$T/out" || fail "export --body"
cat "$T/out"
grep -q ', 67 joints' "$T/out" || fail "the body's skeleton is not Mixamo's 67 joints: $(cat "$T/out")"
validate "$T/body.glb"
[ "$(stat -c %s "$T/body.glb")" -le 15000000 ] || fail "the body's GLB is over 15 MB"
err=$("$tool" export "$T/nohead" -o "$T/x.glb" --body 2>&1) && fail "--body on a head that was never baked"
grep -q "nohead: no baked head here" <<<"$err" || fail "unexpected error: $err"
err=$("$tool" export "$head" -o "$T/x.glb" --body --head-only 2>&1) && fail "--body with --head-only was accepted"
grep -q -- "--body and --head-only exclude each other" <<<"$err" || fail "unexpected error: $err"

# Bad input.
err=$("$tool" export "$T/nohead" -o "$T/x.glb" 2>&1) && fail "a missing head was exported"
grep -q "nohead: no baked head here" <<<"$err" || fail "unexpected error: $err"
printf 'not a fap file\n' > "$T/bad.fap"
err=$("$tool" export "$head" -o "$T/x.glb" --fap "$T/bad.fap" 2>&1) && fail "a bad FAP file was accepted"
grep -q "bad.fap" <<<"$err" || fail "the error does not name the FAP file: $err"
[ "$(wc -l <<<"$err")" -eq 1 ] || fail "not a one-line error: $err"
err=$("$tool" export "$head" -o "$T/x.obj" 2>&1) && fail "an .obj output was accepted"
grep -q "x.obj: the output must end in .glb or .gltf" <<<"$err" || fail "unexpected error: $err"
mkdir -p "$T/ro" && chmod 500 "$T/ro"
if [ "$(id -u)" -ne 0 ]; then
  err=$("$tool" export "$head" -o "$T/ro/x.glb" 2>&1) && fail "export into a read-only folder succeeded"
  grep -q "ro/x.glb: cannot open for writing" <<<"$err" || fail "unexpected error: $err"
fi
mkdir -p "$T/taken.glb"
err=$("$tool" export "$head" -o "$T/taken.glb" 2>&1) && fail "export over a folder succeeded"
grep -q "taken.glb: cannot rename into place" <<<"$err" || fail "unexpected error: $err"
[ -z "$(ls -a "$T" "$T/g" | grep -E 'tmp-')" ] || fail "temporaries left: $(ls -a "$T")"
[ ! -e "$T/x.glb" ] || fail "a failed export left x.glb"
echo "export: all checks passed"
