#!/usr/bin/env bash
# facestyler-editor in a real (virtual) X window, validation on, driven by its
# --script: a new project from a photograph (as init does), two points dragged
# in the front view over ten mouse events with the live head following, undo
# and redo, Save, a full Bake; then the saved points must have moved by the
# drag, the editor's bake must equal `facestyler bake` of the saved project
# file for file, and the screenshot must show the editor. Then: the mouth group
# scaled and one step undone, checked in the saved FDP file, with the window
# against its golden image (F1's help open); errors shown in the window and on
# stderr (a missing photo, a project that does not parse, a save where none can
# be written) with the open project kept; File > Open. Bad input on the command
# line: a missing project, a malformed script, --front without -o, a script the
# window cannot finish, each a one-line error and a non-zero exit.
set -u
editor="$1"; tool="$2"; golden="$3"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
photo=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
# An FDP file's points by name, for the checks below.
cat > "$T/fdp_points.py" <<'PY'
def read(p):
    pts = {}
    for line in open(p):
        f = line.split()
        if len(f) >= 4 and f[0][0].isdigit(): pts[f[0]] = tuple(map(float, f[1:4]))
    return pts
PY
xvfb="$(dirname "$0")/xvfb_run.sh"  # a display of its own (tests may run at once)
run() { timeout 240 "$xvfb" -s "-screen 0 1400x860x24" "$editor" --validate --width 1400 --height 860 "$@" 2>&1; }

out=$(run --front "$photo" -o "$T/p.fsp" --frames 2000 --size 256 --hair-size 128 --bake-output "$T/edited" \
  --bench-json "$T/live.json" \
  --script "wait; select 9.3,3.5; drag front 12 -5 10; wait; undo; redo; save; bake; screenshot $T/shot.png; quit") ||
  fail "editor session: $out"
echo "$out" | tail -3
grep -q "live head: 10 drag events" <<<"$out" || fail "the drag did not reach the live head: $out"
[ -f "$T/p.fsp" ] && [ -f "$T/p.fdp" ] && [ -f "$T/p_front_mask.png" ] || fail "no project from --front"

# The drag moved 9.3 and 3.5 (and only they moved among the placed points) as init had put them: compare with a fresh init.
"$tool" init "$photo" -o "$T/fresh.fsp" > /dev/null || fail "init"
python3 - "$T/fresh.fdp" "$T/p.fdp" "$T" <<'PY' || fail "saved points"
import sys
sys.path.insert(0, sys.argv[3])
from fdp_points import read
a, b = read(sys.argv[1]), read(sys.argv[2])
moved = {k for k in a if max(abs(x - y) for x, y in zip(a[k], b[k])) > 1e-6}
assert moved == {"9.3", "3.5"}, f"moved: {sorted(moved)}"
for k in moved:
    dx, dy = b[k][0] - a[k][0], b[k][1] - a[k][1]
    # 12 px right, 5 px up on a 600 px high photo of a head ~0.42 model units per image height
    assert 0.004 < dx < 0.015 and 0.001 < dy < 0.007, f"{k} moved by {dx:.4f} {dy:.4f}"
PY

"$tool" bake "$T/p.fsp" -o "$T/cli" --size 256 --hair-size 128 > /dev/null || fail "facestyler bake"
n=0
for f in "$T/cli/current/"*; do
  name=$(basename "$f")
  cmp -s "$f" "$T/edited/current/$name" || fail "the editor's $name differs from facestyler bake's"
  n=$((n + 1))
done
[ "$n" -ge 12 ] || fail "only $n files baked"
[ "$(ls "$T/edited/current" | wc -l)" -eq "$n" ] || fail "the editor baked other files than facestyler bake"

python3 - "$T/shot.png" "$T/live.json" <<'PY' || fail "screenshot or timings"
import json, struct, sys, zlib
data = open(sys.argv[1], "rb").read()
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (1400, 860), (w, h)
j = json.load(open(sys.argv[2]))
assert j["drag_events"] == 10 and j["drag_event_ms"]["median"] > 0, j
assert len(j["drag_end_to_maps_ms"]["all"]) >= 1, j
PY

# The mouth group scaled by dragging 30 px with the Scale tool (x exp(30/200) about its
# centre), then a drag of 9.3 undone: only the mouth moved, away from its centre.
cp "$T/p.fdp" "$T/before_scale.fdp"
# (Relative paths from inside the folder: the window then shows no temporary folder's name.)
out=$(cd "$T" && run p.fsp --frames 2000 --script "wait; select group mouth; tool scale; drag front 30 0 6; wait; \
  tool move; select 9.3; drag front 9 9 3; wait; undo; save; select 8.3; help; wait; screenshot scaled.png; quit") ||
  fail "scale session: $out"
python3 - "$T/before_scale.fdp" "$T/p.fdp" "$T" <<'PY' || fail "the mouth's scale"
import math, sys
sys.path.insert(0, sys.argv[3])
from fdp_points import read
a, b = read(sys.argv[1]), read(sys.argv[2])
mouth = [k for k in a if k.startswith("8.") or k in ("2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9")]
moved = {k for k in a if max(abs(x - y) for x, y in zip(a[k], b[k])) > 1e-6}
assert moved and moved <= set(mouth), f"moved: {sorted(moved)}"
assert "9.3" not in moved, "the undone drag stayed"
ca = [sum(a[k][i] for k in mouth) / len(mouth) for i in range(2)]
cb = [sum(b[k][i] for k in mouth) / len(mouth) for i in range(2)]
ra = sum(math.dist(a[k][:2], ca) for k in mouth); rb = sum(math.dist(b[k][:2], cb) for k in mouth)
ratio = rb / ra
assert abs(ratio - math.exp(30 / 200)) < 0.02, f"spread x{ratio:.3f}, expected x{math.exp(30 / 200):.3f}"
PY
"$golden" "$T/scaled.png" editor_session || fail "the window differs from its golden image"

# Errors in the window (and on stderr); the open project stays.
printf 'FaceStyler 1.0\nView "front" = { cameraPos = { 0 0 }\n' > "$T/broken.fsp"
sed 's|image = "[^"]*"|image = "missing.jpg"|' "$T/p.fsp" > "$T/nophoto.fsp"
cp "$T/p.fdp" "$T/nophoto.fdp"; sed -i 's|fdp = "p.fdp"|fdp = "nophoto.fdp"|' "$T/nophoto.fsp"
cp "$T/p.fsp" "$T/p.keep"
out=$(run "$T/p.fsp" --frames 2000 --script "wait; open $T/broken.fsp; wait; saveas /proc/none/q.fsp; quit") ||
  fail "error session: $out"
grep -q "broken.fsp" <<<"$out" || fail "no message naming the broken project: $out"
grep -q "project: $T/p.fsp" <<<"$out" || fail "the open project was lost: $out"
grep -q "/proc/none/q\.f" <<<"$out" || fail "no message naming the unwritable place: $out"
cmp -s "$T/p.fsp" "$T/p.keep" || fail "the project changed"
out=$(run "$T/nophoto.fsp" --frames 300 --script "wait; quit") || fail "a missing photo: $out"
grep -q "missing.jpg" <<<"$out" || fail "no message naming the missing photo: $out"

# File > Open: another project replaces the first, its photograph and head with it.
cp "$T/fresh.fdp" "$T/fresh.before"; cp "$T/p.fdp" "$T/p.before"
out=$(run "$T/p.fsp" --frames 2000 --script "wait; open $T/fresh.fsp; wait; select 9.3; drag front 0 4 5; save; quit") ||
  fail "open: $out"
grep -q "project: $T/fresh.fsp" <<<"$out" || fail "the second project was not opened: $out"
cmp -s "$T/fresh.fdp" "$T/fresh.before" && fail "the edit after open was not saved into the opened project"
cmp -s "$T/p.fdp" "$T/p.before" || fail "the edit after open changed the first project"
err=$(run "$T/p.fsp" --frames 500 --script "wait; select 9.3; drag front 3 0 2; open $T/fresh.fsp") &&
  fail "open with unsaved changes went ahead"
grep -q "unsaved changes" <<<"$err" || fail "unexpected: $err"

# Bad input.
err=$(run "$T/none.fsp" --frames 5) && fail "a missing project opened"
grep -q "none.fsp" <<<"$err" || fail "the error does not name the project: $err"
err=$(run "$T/p.fsp" --frames 5 --script "wiggle 9.3") && fail "a malformed script ran"
grep -q "unknown command 'wiggle'" <<<"$err" || fail "unexpected: $err"
err=$(run --front "$photo" --frames 5) && fail "--front without -o"
grep -q -- "--front needs -o" <<<"$err" || fail "unexpected: $err"
err=$(run "$T/p.fsp" --frames 3 --script "select 9.3; drag front 5 0 50") && fail "an unfinished script passed"
grep -q "before the script finished" <<<"$err" || fail "unexpected: $err"
echo ok
