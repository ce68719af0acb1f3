#!/usr/bin/env bash
# Benchmark of the control channel (docs/control.md) on this machine, in the
# viewer under Xvfb: say -> first sound and first frame on screen (p95 over
# 50 lines, espeak-ng), silence inserted in lines streamed in pieces 200 ms
# apart, stop -> the first frame without the line, and 16 clients sending 10
# messages a second for LOAD_MINUTES (default 10): nothing lost or reordered,
# frame rate and memory over the run. JSON in OUT (default control_bench.json).
# Usage: tools/bench/control.sh [LOAD_MINUTES] [OUT]
set -eu
source "$(dirname "$0")/common.sh"
minutes="${1:-10}"; out="${2:-control_bench.json}"
head="${FACESTYLER_HEAD:-$T/demo/head}"
[ -d "$head" ] || "$tool" demo --output "$T/demo" > /dev/null
/usr/bin/python3 "$here/tools/bench/control_bench.py" "$viewer" "$head" "$out" --load-minutes "$minutes"
