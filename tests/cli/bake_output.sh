#!/usr/bin/env bash
# The bake's output, as a user and an unkind machine treat it: killed at the
# steps of its switch, two bakes at once, a name taken by a folder, a file-size
# limit and a full tmpfs. What a reader sees is always the whole old head or
# the whole new one, and a failure exits 1 naming the file.
set -u
tool="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
photo=/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
names="face.fdp face.png face.ppm hair.png hair.ppm hair.wrl iris.png iris.ppm eyeball.png eyeball.ppm head.obj
       mouth.obj mouth.png preview_front.png preview_three_quarter.png"

# What a reader sees through the head's stable names: one line per file that opens.
# (A file that goes between the test and the read, its set removed by a later
# bake, is one that did not open.)
seen() { (cd "$1" && for f in $names; do h=$({ md5sum < "$f"; } 2> /dev/null) && echo "$f ${h:0:32}"; done); }
small() { "$tool" bake "$T/p/g.fsp" --size 128 --hair-size 64 --no-preview "$@"; }  # the "old" head
large() { "$tool" bake "$T/p/g.fsp" --size 256 --hair-size 128 "$@"; }             # the "new" head
leftovers() { ls -a "$1" | grep -E '\.incomplete$|\.link-|\.tmp-|^\.staging-'; }

"$tool" init "$photo" -o "$T/p/g.fsp" > /dev/null || fail "init"
small -o "$T/old" > /dev/null || fail "bake (old)"
large -o "$T/new" > /dev/null || fail "bake (new)"
seen "$T/old" > "$T/old.seen"; seen "$T/new" > "$T/new.seen"
[ "$(wc -l < "$T/old.seen")" -eq 13 ] && [ "$(wc -l < "$T/new.seen")" -eq 15 ] || fail "unexpected file sets"
cmp -s "$T/old.seen" "$T/new.seen" && fail "the two heads should differ"
[ "$(readlink "$T/new/face.png")" = current/face.png ] || fail "face.png is not a link into current/"
[ -d "$T/new/$(readlink "$T/new/current")" ] || fail "current does not name a folder"

# Killed at every step of the switch and at a sample of the staging writes.
cp -a "$T/old" "$T/base"
FACESTYLER_TEST_FAULT=count large -o "$T/base" 2> "$T/points" > /dev/null || fail "counting bake"
grep -c '^fault point' "$T/points" > /dev/null || fail "no fault points were reported"
points=$(grep -E '^fault point [0-9]+: (complete|link|switch|switched) ' "$T/points" | sed -E 's/^fault point ([0-9]+):.*/\1/')
points="$points $(grep -E '^fault point [0-9]+: (write|fsync|rename) ' "$T/points" | sed -E 's/^fault point ([0-9]+):.*/\1/' | awk 'NR % 12 == 1')"
killed=0; sawold=0; sawnew=0
for n in $points; do
  rm -rf "$T/k"; cp -a "$T/old" "$T/k"
  FACESTYLER_TEST_FAULT="kill@$n" large -o "$T/k" > /dev/null 2>&1; rc=$?
  [ $rc -eq 137 ] || fail "kill@$n: expected the bake to be killed, rc $rc"
  seen "$T/k" > "$T/k.seen"
  if cmp -s "$T/k.seen" "$T/old.seen"; then sawold=$((sawold + 1))
  elif cmp -s "$T/k.seen" "$T/new.seen"; then sawnew=$((sawnew + 1))
  else fail "kill@$n ($(grep "^fault point $n:" "$T/points")) left a mixed head: $(diff "$T/old.seen" "$T/k.seen" | head -5)"; fi
  killed=$((killed + 1))
  small -o "$T/k" > /dev/null || fail "the bake after kill@$n"
  [ -z "$(leftovers "$T/k")" ] || fail "leftovers after kill@$n and another bake: $(leftovers "$T/k")"
  [ "$(ls "$T/k" | grep -c '^bake-')" -le 2 ] || fail "more than two sets kept: $(ls "$T/k")"
  cmp -s <(seen "$T/k") "$T/old.seen" || fail "the bake after kill@$n did not give the old head back"
done
[ $killed -ge 10 ] && [ $sawold -gt 0 ] && [ $sawnew -gt 0 ] || fail "kills: $killed, old $sawold, new $sawnew"
echo "killed at $killed points: $sawold left the old head, $sawnew the new one"

# Two bakes into one folder at once: both succeed, one after the other; never a mix.
# (Read through the stable names one by one, files opened on either side of the
# switch come from different sets, as with any folder that changes; a reader
# that needs one set resolves `current` once, as the player and viewer do.)
rm -rf "$T/c"; cp -a "$T/old" "$T/c"
large -o "$T/c" > /dev/null 2> "$T/c1.err" & p1=$!
small -o "$T/c" > /dev/null 2> "$T/c2.err" & p2=$!
for _ in $(seq 200); do
  # A reader of several files resolves the folder once (a set it resolved may be
  # gone two bakes later: then files are missing, never mixed).
  s=$(seen "$(readlink -f "$T/c/current")")
  [ "$s" = "$(cat "$T/old.seen")" ] || [ "$s" = "$(cat "$T/new.seen")" ] || \
    [ "$(wc -l <<<"$s")" -lt 13 ] || fail "a reader saw a mixed head during concurrent bakes"
  kill -0 $p1 2>/dev/null || kill -0 $p2 2>/dev/null || break
  sleep 0.02
done
wait $p1 || fail "concurrent bake 1: $(cat "$T/c1.err")"
wait $p2 || fail "concurrent bake 2: $(cat "$T/c2.err")"
seen "$T/c" > "$T/c.seen"
cmp -s "$T/c.seen" "$T/old.seen" || cmp -s "$T/c.seen" "$T/new.seen" || fail "concurrent bakes left a mixed head"
[ -z "$(leftovers "$T/c")" ] || fail "concurrent bakes left $(leftovers "$T/c")"

# A destination name taken by a folder: exit 1, the real cause, the old head intact.
rm -rf "$T/d"; cp -a "$T/old" "$T/d"; rm "$T/d/head.obj"; mkdir "$T/d/head.obj"
seen "$T/d" > "$T/d.before"
err=$(large -o "$T/d" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "a folder in the way: rc $rc"
grep -q 'head.obj: cannot link into place: Is a directory' <<<"$err" || fail "unexpected message: $err"
cmp -s <(seen "$T/d") "$T/d.before" || fail "the failed bake changed the head"
[ -z "$(leftovers "$T/d")" ] || fail "the failed bake left $(leftovers "$T/d")"

# Out of space, as a quota does it: a file-size limit (the kernel's EFBIG).
rm -rf "$T/f"; cp -a "$T/old" "$T/f"
err=$(bash -c 'trap "" XFSZ; ulimit -f 500; exec "$@"' _ "$tool" bake "$T/p/g.fsp" --size 512 -o "$T/f" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "bake over a file-size limit: rc $rc ($err)"
grep -qE '/f/[a-z_]+\.(ppm|png|obj): cannot write: File too large' <<<"$err" \
  || fail "unexpected message: $err"
cmp -s <(seen "$T/f") "$T/old.seen" || fail "the failed bake changed the head"
[ -z "$(leftovers "$T/f")" ] || fail "the failed bake left $(leftovers "$T/f")"

# A full disk: a 4 MiB tmpfs (in a private mount namespace, where this machine allows one).
mkdir -p "$T/tmpfs"
if unshare -rm true 2>/dev/null; then
  out=$(unshare -rm bash -c '
    mount -t tmpfs -o size=4m none "$1" || exit 3
    "$2" bake "$3" --size 128 --hair-size 64 --no-preview -o "$1/h" > /dev/null || exit 4
    (cd "$1/h" && md5sum face.fdp face.png eyeball.ppm) > "$1/../before"
    "$2" bake "$3" --size 512 -o "$1/h" 2>&1 >/dev/null; echo "rc=$?"
    (cd "$1/h" && md5sum face.fdp face.png eyeball.ppm) | cmp -s - "$1/../before" && echo intact
    ls -a "$1/h" | grep -E "\.incomplete$" && echo leftover
    true' _ "$T/tmpfs" "$tool" "$T/p/g.fsp")
  grep -q 'rc=1' <<<"$out" || fail "a bake onto a full tmpfs: $out"
  grep -q 'No space left on device' <<<"$out" || fail "the message does not say the disk is full: $out"
  grep -qE '/h/[a-z_]+\.[a-z]+: ' <<<"$out" || fail "the message does not name the file: $out"
  grep -q '^intact$' <<<"$out" || fail "the full disk damaged the previous head: $out"
  grep -q '^leftover$' <<<"$out" && fail "the full disk left a partial set: $out"
else
  echo "note: no private mount namespace here, so no tmpfs to fill; the file-size limit above stands for a full disk"
fi
echo "bake output: all checks passed"
