#!/usr/bin/env bash
# The CPU test suite built with AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer (every report fatal) in build-asan/, and run: any
# report fails. (InputMemory.* is left out: it bounds peak resident memory,
# which ASan's shadow memory and quarantine change. The GPU suite is not run
# here: lavapipe's own allocations would need suppressions.)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${SANITIZE_BUILD_DIR:-build-asan}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACESTYLER_BUILD_VIEWER=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" > "$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" --target facestyler_unit_tests -- -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export FACESTYLER_CACHE_DIR="${FACESTYLER_CACHE_DIR:-$(mktemp -d)}"
"$BUILD_DIR/tests/facestyler_unit_tests" --gtest_filter='-InputMemory.*' --gtest_brief=1
echo "sanitize: the CPU tests ran under ASan + UBSan with no report"
