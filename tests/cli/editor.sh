#!/usr/bin/env bash
# facestyler-editor in a real (virtual) X window, validation on, driven by its
# --script: a new project from a photograph (as init does), two points dragged
# in the front view over ten mouse events with the live head following, undo
# and redo, Save, a full Bake; then the saved points must have moved by the
# drag, the editor's bake must equal `facestyler bake` of the saved project
# file for file, and the screenshot must show the editor. Bad input: a missing
# project, a malformed script, --front without -o, a script the window cannot
# finish, each a one-line error and a non-zero exit.
set -u
editor="$1"; tool="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
photo=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
run() { timeout 240 xvfb-run -a -s "-screen 0 1400x860x24" "$editor" --validate --width 1400 --height 860 "$@" 2>&1; }

out=$(run --front "$photo" -o "$T/p.fsp" --frames 2000 --size 512 --hair-size 256 --bake-output "$T/edited" \
  --bench-json "$T/live.json" \
  --script "wait; select 9.3,3.5; drag front 12 -5 10; wait; undo; redo; save; bake; screenshot $T/shot.png; quit") ||
  fail "editor session: $out"
echo "$out" | tail -3
grep -q "live head: 10 drag events" <<<"$out" || fail "the drag did not reach the live head: $out"
[ -f "$T/p.fsp" ] && [ -f "$T/p.fdp" ] && [ -f "$T/p_front_mask.png" ] || fail "no project from --front"

# The drag moved 9.3 and 3.5 (and only they moved among the placed points) as init had put them: compare with a fresh init.
"$tool" init "$photo" -o "$T/fresh.fsp" > /dev/null || fail "init"
python3 - "$T/fresh.fdp" "$T/p.fdp" <<'PY' || fail "saved points"
import sys
def read(p):
    pts = {}
    for line in open(p):
        f = line.split()
        if len(f) >= 4 and f[0][0].isdigit(): pts[f[0]] = tuple(map(float, f[1:4]))
    return pts
a, b = read(sys.argv[1]), read(sys.argv[2])
moved = {k for k in a if max(abs(x - y) for x, y in zip(a[k], b[k])) > 1e-6}
assert moved == {"9.3", "3.5"}, f"moved: {sorted(moved)}"
for k in moved:
    dx, dy = b[k][0] - a[k][0], b[k][1] - a[k][1]
    # 12 px right, 5 px up on a 600 px high photo of a head ~0.42 model units per image height
    assert 0.004 < dx < 0.015 and 0.001 < dy < 0.007, f"{k} moved by {dx:.4f} {dy:.4f}"
PY

"$tool" bake "$T/p.fsp" -o "$T/cli" --size 512 --hair-size 256 > /dev/null || fail "facestyler bake"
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
