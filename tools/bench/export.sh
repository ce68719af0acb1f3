#!/usr/bin/env bash
# Benchmark of `facestyler export`: the whole command as a user runs it
# (process start included), RUNS times, median and range of the wall time.
# Usage: tools/bench/export.sh [HEAD_DIR] [RUNS] [extra export options...]
# (default: the demo head, 9 runs, with the xface joy.fap animation).
set -eu
source "$(dirname "$0")/common.sh"
head="${1:-facestyler-demo/head}"; runs="${2:-9}"; shift $(( $# > 2 ? 2 : $# ))
args=(); [ -f "$fap" ] && args+=(--fap "$fap")
out="$T"
times=()
for i in $(seq "$runs"); do
  t0=$(date +%s%N)
  line=$("$tool" export "$head" -o "$out/head.glb" "${args[@]}" "$@")
  t1=$(date +%s%N)
  times+=("$(( (t1 - t0) / 1000 ))")  # microseconds
done
echo "$line"
printf '%s\n' "${times[@]}" | sort -n | awk -v n="$runs" '{a[NR]=$1} END {
  printf "export wall over %d runs: median %.3f s (min %.3f, max %.3f); %s bytes\n", n, a[int((n+1)/2)]/1e6, a[1]/1e6, a[n]/1e6, "'"$(stat -c %s "$out/head.glb")"'" }'
