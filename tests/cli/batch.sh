#!/usr/bin/env bash
# facestyler batch, here and on a real one-node Slurm cluster started inside
# this test from Debian's packages (munge, slurmctld, slurmd):
#   - a bad jobs file is refused whole, every line's problems named, nothing run;
#   - 8 jobs (3 heads from the Debian portraits and a generated variant, one
#     baked again from another's project, three say videos, one of them lip-synced
#     to a recording, one export) with
#     --jobs 2: all done, summary and table written;
#   - a rerun skips everything; a changed input reruns that job and its dependants;
#   - a job that fails at run time is marked failed with its error, the rest go on, exit 1;
#   - the batch killed mid-run and rerun gives outputs identical byte for byte;
#   - a folder in use by another batch is refused;
#   - the same batch as Slurm job arrays with one array task killed mid-job,
#     rerun: outputs identical to the local run.
set -u
tool="$1"
T=$(mktemp -d)
cleanup() {
  [ -d "$T/slurm" ] && "$(dirname "$0")/../../tools/slurm_local.sh" stop "$T/slurm"
  rm -rf "$T"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
J="$T/jobs"
mkdir -p "$J"
cp /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg "$J/grace.jpg"
astronaut=$($py -c 'import os, skimage; print(os.path.join(os.path.dirname(skimage.__file__), "data", "astronaut.png"))')
cp "$astronaut" "$J/astronaut.png" || fail "no astronaut portrait (python3-skimage)"
# A generated variant: smaller, as a PNG.
$py - "$J" << 'EOF' || fail "cannot make the photo variants"
import sys
from PIL import Image
d = sys.argv[1]
g = Image.open(d + "/grace.jpg")
g.resize((g.width * 3 // 4, g.height * 3 // 4), Image.LANCZOS).save(d + "/grace_small.png")
EOF
small='"size": 256, "hair_size": 128, "previews": false'
cat > "$J/jobs.jsonl" << EOF
{"name": "grace", "kind": "head", "photos": ["grace.jpg"], $small}
{"name": "astronaut", "kind": "head", "photos": ["astronaut.png"], $small}
{"name": "grace-small", "kind": "head", "photos": ["grace_small.png"], $small}
{"name": "grace-512", "kind": "head", "from": "grace", "size": 512, "hair_size": 128, "previews": false}
{"name": "grace-hello", "kind": "say", "head": "grace", "text": "Hello, I am Grace.", "width": 160, "height": 120, "fap": true}
{"name": "astronaut-hi", "kind": "say", "head": "astronaut", "text_file": "hi.txt", "width": 160, "height": 120}
{"name": "grace-glb", "kind": "export", "head": "grace-512", "texture_size": 256}
{"name": "grace-recorded", "kind": "say", "head": "grace", "audio": "recorded.wav", "text": "This line was recorded.", "width": 160, "height": 120}
EOF
echo "- Hi, from orbit." > "$J/hi.txt"
"$tool" say "This line was recorded." --voice en+m3 --rate 140 --wav "$J/recorded.wav" > /dev/null || fail "the recording"

# A bad file: every line's problem, with its line number; nothing starts.
cat > "$J/bad.jsonl" << 'EOF'
{"name": "a", "kind": "head", "photos": ["grace.jpg"]}
{"name": "b", "kind": "head", "photos": ["no_such.jpg"]}
{"name": "c", "kind": "sing", "head": "a"}
{"name": "d", "kind": "say", "head": "nobody", "text": "Hi"}
{"name": "e", "kind": "head", "from": "f"}
{"name": "f", "kind": "head", "from": "e"}
this is not json
{"name": "a", "kind": "export", "head": "a"}
{"name": "g", "kind": "say", "head": "a", "text": "x", "rate": "fast", "colour": 3}
{"name": "../h", "kind": "export", "head": "a"}
EOF
err=$("$tool" batch "$J/bad.jsonl" -o "$T/bad" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "a bad jobs file should exit 1, got $rc: $err"
for want in "10 problems in $J/bad.jsonl; no job was started" "bad.jsonl:2: $J/no_such.jpg: no such file" \
            "bad.jsonl:3: unknown job kind '\"sing\"'" "bad.jsonl:4: 'nobody' names no head job in this file" \
            "bad.jsonl:5: job 'e' is in a cycle: e -> f -> e" "bad.jsonl:6: job 'f' is in a cycle" \
            "bad.jsonl:7: not valid JSON" "bad.jsonl:8: name 'a' is also the name of the job on line 1" \
            "bad.jsonl:9: \"rate\" must be an integer" "bad.jsonl:9: unknown key 'colour' for a say job" \
            "bad.jsonl:10: name '../h' must be"; do
  grep -qF -- "$want" <<<"$err" || fail "the bad file's report lacks: $want
$err"
done
[ ! -e "$T/bad" ] || fail "a bad jobs file started work"

# The batch here, two jobs at once.
"$tool" batch "$J/jobs.jsonl" -o "$T/a" --jobs 2 > "$T/a.out" 2> "$T/a.err" || fail "batch: $(cat "$T/a.out" "$T/a.err")"
$py - "$T/a/batch.json" << 'EOF' || fail "summary: $(cat "$T/a.out")"
import json, os, sys
s = json.load(open(sys.argv[1]))
assert s["counts"] == {"done": 8, "skipped": 0, "failed": 0}, s["counts"]
assert s["workers"] == 2
assert s["generator"].startswith("Face Styler ") and s["generator"][12:][:1].isdigit(), s["generator"]
for j in s["jobs"]:
    assert j["state"] == "done", j
    assert j["max_rss_kb"] > 10000, j
    for f in j["outputs"]:
        assert os.path.getsize(f) > 0, f
names = [j["name"] for j in s["jobs"]]
assert names.index("grace-512") > names.index("grace") and names.index("grace-glb") > names.index("grace-512")
EOF
grep -q "^8 done, 0 skipped (up to date), 0 failed" "$T/a/batch.txt" || fail "no table: $(cat "$T/a/batch.txt")"
grep -q "grace-hello  *say  *done" "$T/a.out" || fail "the table is not printed: $(cat "$T/a.out")"
grep -q "batch: \[8/8\]" "$T/a.err" || fail "no progress lines: $(cat "$T/a.err")"
head -c 12 "$T/a/grace-hello/video.mp4" | grep -q ftyp || fail "video.mp4 is not an MP4"
head -c 4 "$T/a/grace-glb/head.glb" | grep -q glTF || fail "head.glb is not a GLB"
grep -q "^FAP" "$T/a/grace-hello/speech.fap" 2>/dev/null || head -1 "$T/a/grace-hello/speech.fap" | grep -q . \
  || fail "no FAP stream"

# Rerun: nothing to do. A changed input: that job and what needs it.
"$tool" batch "$J/jobs.jsonl" -o "$T/a" > "$T/r.out" 2>&1 || fail "rerun: $(cat "$T/r.out")"
grep -q "^0 done, 8 skipped" "$T/r.out" || fail "the rerun redid work: $(cat "$T/r.out")"
# On a terminal: one bar with done, failed, skipped, left and an ETA.
script -qec "'$tool' batch '$J/jobs.jsonl' -o '$T/a'" /dev/null > "$T/tty.out" 2>&1 || fail "batch on a terminal"
grep -q "\] 0 done, 0 failed, 8 skipped, 0 left, ETA 0:00" "$T/tty.out" || fail "no progress bar: $(cat "$T/tty.out")"
sed -i 's/I am Grace\./I am Grace Hopper./' "$J/jobs.jsonl"
echo "- Hello, from orbit." > "$J/hi.txt"
"$tool" batch "$J/jobs.jsonl" -o "$T/a" > "$T/r.out" 2>&1 || fail "rerun: $(cat "$T/r.out")"
grep -q "^2 done, 6 skipped" "$T/r.out" || fail "a changed text should redo two say jobs: $(cat "$T/r.out")"
cp "$J/grace_small.png" "$J/keep.png"
$py -c "from PIL import Image; Image.open('$J/grace.jpg').rotate(3).save('$J/grace.jpg', quality=90)"
"$tool" batch "$J/jobs.jsonl" -o "$T/a" > "$T/r.out" 2>&1 || fail "rerun: $(cat "$T/r.out")"
grep -q "^5 done, 3 skipped" "$T/r.out" || fail "a changed photo should redo grace and its four dependants: $(cat "$T/r.out")"
"$tool" batch "$J/jobs.jsonl" -o "$T/a" --force > "$T/r.out" 2>&1 || fail "forced: $(cat "$T/r.out")"
grep -q "^8 done, 0 skipped" "$T/r.out" || fail "--force should redo all: $(cat "$T/r.out")"

# A job that fails at run time: failed with its error, the others go on, exit 1.
head -c 3000 /dev/urandom > "$J/broken.jpg"
{ cat "$J/jobs.jsonl"
  echo '{"name": "broken", "kind": "head", "photos": ["broken.jpg"], "size": 256}'
  echo '{"name": "broken-hi", "kind": "say", "head": "broken", "text": "Hi"}'; } > "$J/failing.jsonl"
"$tool" batch "$J/failing.jsonl" -o "$T/a" > "$T/f.out" 2>&1; rc=$?
[ $rc -eq 1 ] || fail "a failed job should make the batch exit 1, got $rc"
grep -q "^0 done, 8 skipped (up to date), 2 failed" "$T/f.out" || fail "failure summary: $(cat "$T/f.out")"
grep -q "broken  *head  *failed .*broken.jpg" "$T/f.out" || fail "the failed job's error names no photo: $(cat "$T/f.out")"
grep -q "broken-hi  *say  *failed  .*not run: its head job 'broken' failed" "$T/f.out" \
  || fail "the dependant of a failed job: $(cat "$T/f.out")"

# Killed mid-run and rerun: byte-identical outputs.
compare() {  # the outputs of two batch folders, file by file
  for job in grace astronaut grace-small grace-512; do
    for f in $(ls "$1/$job/current/"); do
      cmp -s "$1/$job/current/$f" "$2/$job/current/$f" || fail "$job/$f differs between $1 and $2"
    done
    cmp -s "$1/$job/batch-job.json" "$2/$job/batch-job.json" || fail "$job's record differs"
  done
  for f in grace/project/project.fsp grace-hello/video.mp4 grace-hello/speech.fap astronaut-hi/video.mp4 \
           grace-glb/head.glb grace-recorded/video.mp4; do
    cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"
  done
}
"$tool" batch "$J/jobs.jsonl" -o "$T/b" --jobs 2 > /dev/null 2>&1 &
victim=$!
for _ in $(seq 1 100); do grep -qs '"state": "running"' "$T/b/.batch/status/astronaut.json" && break; sleep 0.1; done
sleep 0.7
kill -9 $victim
wait $victim 2> /dev/null
sleep 0.5
pgrep -f "batch $J/jobs.jsonl -o $T/b" > /dev/null && fail "the killed batch left tasks running"
"$tool" batch "$J/jobs.jsonl" -o "$T/b" --jobs 2 > "$T/k.out" 2>&1 || fail "rerun after kill: $(cat "$T/k.out")"
grep -q "0 failed" "$T/k.out" || fail "rerun after kill: $(cat "$T/k.out")"
compare "$T/a" "$T/b"

# A folder in use by another batch is refused.
(flock 9 && exec sleep 30) 9> "$T/b/.lock" &
holder=$!  # the sleep itself, holding the lock until killed
for _ in $(seq 1 50); do flock -n "$T/b/.lock" true || break; sleep 0.05; done
err=$("$tool" batch "$J/jobs.jsonl" -o "$T/b" 2>&1 >/dev/null) && fail "a folder in use was not refused"
grep -q "$T/b/.lock: in use by another running batch" <<<"$err" || fail "lock message: $err"
kill $holder
wait $holder 2> /dev/null

# A Kubernetes manifest: one Indexed Job per level, valid YAML.
"$tool" batch "$J/jobs.jsonl" -o "$T/a" --k8s-manifest "$T/k8s.yaml" > /dev/null || fail "k8s manifest"
$py - "$T/k8s.yaml" << 'EOF' || fail "k8s manifest: $(cat "$T/k8s.yaml")"
import sys, yaml
docs = [d for d in yaml.safe_load_all(open(sys.argv[1])) if d]
assert [d["metadata"]["name"] for d in docs] == ["facestyler-batch-level-%d" % i for i in range(3)], docs
assert [d["spec"]["completions"] for d in docs] == [3, 4, 1]
for d in docs:
    assert d["spec"]["completionMode"] == "Indexed"
    assert "JOB_COMPLETION_INDEX" in d["spec"]["template"]["spec"]["containers"][0]["command"][2]
EOF

# ---- Slurm: a one-node cluster of this machine ----------------------------
S="$T/slurm"
"$(dirname "$0")/../../tools/slurm_local.sh" start "$S" > "$T/slurm.out" 2>&1 || fail "no Slurm cluster: $(cat "$T/slurm.out")"
export SLURM_CONF="$S/slurm.conf"
"$tool" batch --slurm --wait --partition local --array-max 2 "$J/jobs.jsonl" -o "$T/s" > "$T/s.out" 2> "$T/s.err" &
submitter=$!
# Kill one array task mid-job: the astronaut's head, once its first command (init) has started.
for _ in $(seq 1 600); do grep -qs '^batch: facestyler init' "$T/s/.batch/logs/astronaut.log" && break; sleep 0.05; done
grep -qs '^batch: facestyler init' "$T/s/.batch/logs/astronaut.log" || fail "the astronaut's task never ran: $(cat "$T/s.err")"
read -r array task < <($py -c "import json; print(json.load(open('$T/s/.batch/slurm.json'))['arrays'][0]['id'], \
  json.load(open('$T/s/.batch/status/astronaut.json'))['task'])")
scancel "${array}_${task}" || fail "scancel"
wait $submitter; rc=$?
[ $rc -eq 1 ] || fail "a batch with a cancelled task should exit 1, got $rc: $(cat "$T/s.out" "$T/s.err")"
grep -q "astronaut  *head  *failed  .*no result from Slurm array task ${array}_${task}" "$T/s.out" \
  || fail "the cancelled task is not reported: $(cat "$T/s.out")"
grep -q "astronaut-hi  *say  *failed  .*its head job 'astronaut' has not completed" "$T/s.out" \
  || fail "the cancelled task's dependant: $(cat "$T/s.out")"
grep -q "^6 done, 0 skipped (up to date), 2 failed" "$T/s.out" || fail "Slurm summary: $(cat "$T/s.out")"
"$tool" batch "$J/jobs.jsonl" -o "$T/s" --summary > "$T/sum.out" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "^6 done, 0 skipped (up to date), 2 failed" "$T/sum.out" \
  || fail "--summary should say the same (exit 1): $rc $(cat "$T/sum.out")"
"$tool" batch --slurm --wait "$J/jobs.jsonl" -o "$T/s" > "$T/s2.out" 2> "$T/s2.err" \
  || fail "the Slurm rerun: $(cat "$T/s2.out" "$T/s2.err")"
grep -q "2 of 8 jobs submitted to Slurm" "$T/s2.err" || fail "the rerun should submit only what failed: $(cat "$T/s2.err")"
grep -q "^2 done, 6 skipped (up to date), 0 failed" "$T/s2.out" || fail "Slurm rerun summary: $(cat "$T/s2.out")"
compare "$T/a" "$T/s"
echo "batch: local, killed and resumed, and Slurm runs agree"
