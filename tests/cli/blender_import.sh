#!/usr/bin/env bash
# Blender (Debian's, headless) imports what `facestyler export` writes: the
# full-body avatar with the avatar shapes and an xface animation, and the head
# alone with the ARKit set. tests/blender/check_glb.py checks the shape keys'
# names and count, the armature's bones, the action's length and that the skin
# deforms under jawOpen.
set -u
tool="$1"; head="$2"; xface="$3"; here="$(dirname "$0")"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v blender > /dev/null || fail "blender is not installed (tools/setup.sh installs it)"
names="$here/../data/avatar_names.json"

check() {  # GLB, the export's report line, the bones the armature must have (a JSON list)
  targets=$(grep -oE '[0-9]+ \+ [0-9]+ \+ [0-9]+ morph targets' <<<"$2" | cut -d' ' -f1)
  [ -n "$targets" ] || fail "no target count in: $2"
  python3 - "$names" "$targets" "$3" > "$T/expect.json" <<'PYEOF'
import json, sys
names = json.load(open(sys.argv[1]))
# the head alone: its root "neck" is the armature itself, its joints the bones
bones = names["bones"] if sys.argv[3] == "body" else ["head_%d" % k for k in range(9)] + ["eye_left", "eye_right"]
json.dump({"skin_targets": int(sys.argv[2]), "shape_keys": names["shapes"], "bones": bones, "frames": 108, "fps": 25,
           "body": sys.argv[3] == "body"}, sys.stdout)
PYEOF
  blender -b --factory-startup --python-exit-code 1 --python "$here/../blender/check_glb.py" -- "$1" "$T/expect.json" > "$T/blender.log" 2>&1 ||
    fail "blender on $(basename "$1"): $(grep -E 'FAIL|Error|Traceback' "$T/blender.log" | head -5)"
  grep -E '^(jawOpen|LeftArm|blender)' "$T/blender.log"
}

out=$("$tool" export "$head" -o "$T/body.glb" --body --fap "$xface/joy.fap") || fail "export --body"
check "$T/body.glb" "$out" body
out=$("$tool" export "$head" -o "$T/head.glb" --morphs arkit --fap "$xface/joy.fap") || fail "export --morphs arkit"
check "$T/head.glb" "$out" head
echo "blender import: all checks passed"
