#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/, and runs each for RUNS executions
# (default 20000) from its seed corpus (tests/fuzz/corpus/<target>/; what the
# fuzzer finds new is kept in build-fuzz/corpus/<target>/, not in the tree).
# A crash, leak, sanitizer report, broken property or an input slower than
# 10 s fails the run; the input is left in build-fuzz/findings/<target>/.
#
#   tools/fuzz.sh [RUNS] [TARGET...]     e.g. tools/fuzz.sh 1000000 fap fsp
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS="${1:-20000}"
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fap fsp fdp vrml semantics lighting image audio video control)
BUILD_DIR="${FUZZ_BUILD_DIR:-build-fuzz}"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only"
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  mkdir -p "$BUILD_DIR"
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
    -DFACESTYLER_FUZZ=ON -DFACESTYLER_BUILD_TESTS=OFF -DFACESTYLER_BUILD_VIEWER=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" > "$BUILD_DIR/configure.log" 2>&1 ||
    { cat "$BUILD_DIR/configure.log"; exit 1; }
fi
cmake --build "$BUILD_DIR" --target fuzz_targets -- -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
printf '%-10s %10s %8s %10s %8s\n' target execs seconds exec/s corpus
for t in "${TARGETS[@]}"; do
  corpus="$BUILD_DIR/corpus/$t"
  findings="$BUILD_DIR/findings/$t"
  mkdir -p "$corpus" "$findings"
  log="$BUILD_DIR/fuzz_$t.log"
  start=$(date +%s.%N)
  if "$BUILD_DIR/tests/fuzz/fuzz_$t" -runs="$RUNS" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" "tests/fuzz/corpus/$t" > "$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
  fi
  end=$(date +%s.%N)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%-10s %10s %8.1f %10s %8s %s\n' "$t" "${execs:-?}" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "${rate:-?}" \
    "$(find "$corpus" -type f | wc -l)" "$result"
  if [ "$result" = FAILED ]; then
    tail -40 "$log"
    ls -l "$findings"
  fi
done
exit $status
