#!/usr/bin/env bash
# Benchmark of tracking and re-performing (the tracking issue's figures):
#   - track's speed at 640x480 and 25 fps (a 640x480 video of the demo head
#     driven by the round trip's stream, and talk_a.mp4 scaled to 640x480),
#     as x realtime, median of 3 runs;
#   - reenact's speed on the same 640x480 video;
#   - the live delay from a frame's arrival to the head drawn with it
#     (serve --track on a 640x480 file at its own rate), p50 and p95;
#   - self-reenactment (bench-reenact) on both webcam recordings and on a
#     video of our synthetic person (the round trip's astronaut head), each
#     figure plotted over time (reenact_plot.py: figures.png).
# Each bench-reenact's pairs are scored by face-api (tools/bench/faceapi_score.mjs:
# landmark NME and identity distance; install it with tools/setup.sh --bench).
# JSON in OUT (default track_bench.json here); bench-reenact's folders in
# OUT's folder (reenact_talk_a/, reenact_talk_b/, reenact_synthetic/).
# Usage: tools/bench/track.sh [OUT]
set -eu
source "$(dirname "$0")/common.sh"
out="${1:-track_bench.json}"
outdir="$(cd "$(dirname "$out")" && pwd)"
py=/usr/bin/python3
videos="$here/../shared/data/video"
astronaut=$($py -c 'import os, skimage; print(os.path.join(os.path.dirname(skimage.__file__), "data", "astronaut.png"))')
faceapi="$here/build/faceapi"
[ -f "$faceapi/version" ] || { echo "track.sh: face-api is not installed: run bash tools/setup.sh --bench" >&2; exit 1; }
"$tool" demo -o "$T/demo" > /dev/null
# A 640x480 video: the demo head driven by the round trip's streams (turns, talking, blinks).
$py "$here/tests/cli/track_roundtrip.py" "$tool" "$T/rt" --head "$T/demo/head" > "$T/rt_demo.json" 2>&1 || true
video640="$T/rt/truth.mp4"
median3() { sort -n | sed -n 2p; }
speed() {  # speed CMD...: the "x realtime" figure of its output
  "$@" 2>/dev/null | sed -n 's/.*(\([0-9.]*\)x realtime).*/\1/p' | tail -1
}
track640=$(for i in 1 2 3; do speed "$tool" track "$video640" -o "$T/t.fap" --head "$T/demo/head"; done | median3)
reenact640=$(for i in 1 2 3; do speed "$tool" reenact "$video640" --head "$T/demo/head" -o "$T/r.mp4"; done | median3)
trackA=$(for i in 1 2 3; do speed "$tool" track "$videos/talk_a.mp4" -o "$T/a.fap"; done | median3)
live=$("$tool" serve --head "$T/demo/head" --video-out "$T/live.mp4" --width 640 --height 480 --seconds 12 \
       --track "$video640" --track-out "$T/live.fap" 2>&1 >/dev/null | grep "delay from arrival")
p50=$(sed -n 's/.*p50 \([0-9.]*\) ms.*/\1/p' <<<"$live"); p95=$(sed -n 's/.*p95 \([0-9.]*\) ms.*/\1/p' <<<"$live")
$py "$here/tests/cli/track_roundtrip.py" "$tool" "$T/rta" --photo "$astronaut" > /dev/null 2>&1 || true
for v in talk_a talk_b; do
  "$tool" bench-reenact "$videos/$v.mp4" -o "$outdir/reenact_$v" > "$T/$v.txt" 2>&1
done
"$tool" bench-reenact "$T/rta/truth.mp4" -o "$outdir/reenact_synthetic" --focal 1.866 > "$T/synthetic.txt" 2>&1
for v in talk_a talk_b synthetic; do
  node "$here/tools/bench/faceapi_score.mjs" "$faceapi" "$outdir/reenact_$v" > /dev/null
  $py "$here/tools/bench/reenact_plot.py" "$outdir/reenact_$v"  # figures.png: each figure over time
done
$py - "$out" "$track640" "$reenact640" "$trackA" "$p50" "$p95" "$outdir" "$T/rt_demo.json" << 'PY'
import json, sys
out, t640, r640, ta, p50, p95, d, rt = sys.argv[1:9]
report = {"track_640x480_x_realtime": float(t640), "reenact_640x480_x_realtime": float(r640),
          "track_talk_a_400x300_x_realtime": float(ta),
          "live_delay_ms": {"p50": float(p50), "p95": float(p95)}, "reenact": {}}
for v in ("talk_a", "talk_b", "synthetic"):
    r = json.load(open(f"{d}/reenact_{v}/reenact.json"))
    report["reenact"][v] = {k: r[k] for k in ("frame_k", "compared_frames", "psnr", "ssim", "baseline_psnr", "baseline_ssim")}
    f = json.load(open(f"{d}/reenact_{v}/faceapi.json"))
    report["reenact"][v].update({"nme": f["nme"], "identity": f["identity"], "no_face_ours": f["no_face_ours"]})
try:
    text = open(rt).read()
    report["round_trip_demo_head"] = json.loads(text[text.index("{"):text.rindex("}") + 1])
except Exception:
    pass
json.dump(report, open(out, "w"), indent=1)
print(json.dumps(report, indent=1))
PY
