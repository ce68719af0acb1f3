#!/usr/bin/env bash
# Benchmark of facestyler batch: heads per hour and video-seconds per hour on
# this machine with --jobs 1 and --jobs 2 (the speed-up), the overhead of the
# Slurm path over the local one for the same batch (a one-node cluster of this
# machine, tools/slurm_local.sh), and the memory per worker (peak RSS of each
# job's processes). Heads are made as a user gets them (2048² face map, 1024²
# hair, previews) from the Debian portraits and generated variants; videos
# are 640x480 at 25 fps of one of those heads. JSON in OUT (default
# batch_bench.json here).
# Usage: tools/bench/batch.sh [HEADS] [VIDEOS] [OUT]
set -eu
source "$(dirname "$0")/common.sh"
heads="${1:-6}"; videos="${2:-6}"; out="${3:-batch_bench.json}"
py=/usr/bin/python3
bench_on_exit+=('"$here/tools/slurm_local.sh" stop "$T/slurm" > /dev/null 2>&1')
astronaut=$($py -c 'import os, skimage; print(os.path.join(os.path.dirname(skimage.__file__), "data", "astronaut.png"))')
$py - "$T" "$heads" /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg "$astronaut" << 'EOF'
import sys
from PIL import Image, ImageOps
d, n, sources = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
variants = [lambda im: im, ImageOps.mirror, lambda im: im.resize((im.width * 3 // 4, im.height * 3 // 4)),
            lambda im: im.crop((im.width // 10, 0, im.width, im.height))]
with open(d + "/heads.jsonl", "w") as f:
    for i in range(n):
        im = Image.open(sources[i % 2]).convert("RGB")
        variants[(i // 2) % len(variants)](im).save("%s/photo%d.png" % (d, i))
        f.write('{"name": "head%d", "kind": "head", "photos": ["photo%d.png"]}\n' % (i, i))
EOF
lines=("Hello, I am a talking head made from one photograph." "Every lesson in this course has its own narrator."
       "The museum opens at nine and closes at five." "Turn left at the second door, then take the stairs.")
"$tool" demo -o "$T/demo" > /dev/null 2>&1
for i in $(seq 0 $((videos - 1))); do
  printf '{"name": "video%d", "kind": "say", "head": "%s", "text": "%s"}\n' "$i" "$T/demo/head" "${lines[$((i % 4))]}"
done > "$T/videos.jsonl"

run() {  # NAME JOBS-FILE ARGS...: one fresh batch
  local name="$1" file="$2"; shift 2
  "$tool" batch "$file" -o "$T/$name" "$@" > "$T/$name.out" 2> "$T/$name.err" \
    || { echo "batch $name failed:"; cat "$T/$name.out" "$T/$name.err"; exit 1; }
  echo "$name: $(tail -1 "$T/$name.out")"
}
run heads1 "$T/heads.jsonl" --jobs 1
run heads2 "$T/heads.jsonl" --jobs 2
run videos1 "$T/videos.jsonl" --jobs 1
run videos2 "$T/videos.jsonl" --jobs 2
"$here/tools/slurm_local.sh" start "$T/slurm" > /dev/null
export SLURM_CONF="$T/slurm/slurm.conf"
run heads_slurm "$T/heads.jsonl" --slurm --wait
run videos_slurm "$T/videos.jsonl" --slurm --wait

$py - "$T" "$out" "$(nproc)" "$(lscpu | sed -n 's/^Model name: *//p' | head -1)" << 'EOF'
import json, re, statistics, sys
d, out, cores, cpu = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
def load(name):
    s = json.load(open("%s/%s/batch.json" % (d, name)))
    assert s["counts"]["failed"] == 0, s
    return s
def speech_seconds(s):
    total = 0.0
    for j in s["jobs"]:
        m = re.search(r"([0-9.]+) s of speech", open(j["log"]).read())
        total += float(m.group(1))
    return total
r = {"machine": {"cores": cores, "cpu": cpu}}
for kind in ("heads", "videos"):
    one, two, slurm = load(kind + "1"), load(kind + "2"), load(kind + "_slurm")
    n = len(one["jobs"])
    unit = "heads" if kind == "heads" else "video_seconds"
    amount = n if kind == "heads" else speech_seconds(one)
    rss = [j["max_rss_kb"] / 1024 for j in one["jobs"]]
    r[kind] = {
        "count": n,
        "video_seconds": None if kind == "heads" else round(amount, 2),
        "wall_s": {"jobs_1": round(one["wall_seconds"], 2), "jobs_2": round(two["wall_seconds"], 2),
                   "slurm": round(slurm["wall_seconds"], 2)},
        unit + "_per_hour": {"jobs_1": round(amount / one["wall_seconds"] * 3600, 1),
                             "jobs_2": round(amount / two["wall_seconds"] * 3600, 1),
                             "slurm": round(amount / slurm["wall_seconds"] * 3600, 1)},
        "speedup_jobs_2": round(one["wall_seconds"] / two["wall_seconds"], 2),
        "slurm_overhead_s": round(slurm["wall_seconds"] - two["wall_seconds"], 2),
        "slurm_overhead_per_job_s": round((slurm["wall_seconds"] - two["wall_seconds"]) / n, 2),
        "worker_rss_mb": {"median": round(statistics.median(rss)), "max": round(max(rss))},
        "job_seconds_median": round(statistics.median(j["seconds"] for j in one["jobs"]), 2),
    }
json.dump(r, open(out, "w"), indent=2)
print(json.dumps(r, indent=2))
EOF
echo "batch bench: $out"
