#!/usr/bin/env bash
# The test suites built with AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer (every report fatal) in build-asan/, and run: any
# report fails. The CPU tests all (InputMemory.* is left out: it bounds peak
# resident memory, which ASan's shadow memory and quarantine change), then the
# GPU tests on lavapipe with validation on (Soak.* left out: its length, not
# its checks). Leaks are suppressed only inside the Vulkan driver, its LLVM and
# the loader (tools/lsan.supp). The leak check runs after the last test, not at
# exit, where the libraries' thread pools stop (tests/leak_check.cpp).
# intercept_tls_get_addr=0: up to GCC 13, the runtime's __tls_get_addr
# interceptor takes a dynamic TLS block whose start lies 16 bytes into a page
# for a pre-2.25 glibc header and reads the two words before it as a range;
# LeakSanitizer's tracer then faults on that range now and then ("Tracer caught
# signal 11", no leak reported). Static TLS and every thread's stack are still
# scanned.
#
#   tools/sanitize.sh            ASan + UBSan, CPU and GPU tests
#   tools/sanitize.sh thread     ThreadSanitizer, the threaded parts' CPU tests (build-tsan/;
#                                TSAN_FILTER=GTEST_FILTER for others, '-InputMemory.*' for all)
set -euo pipefail
cd "$(dirname "$0")/.."
MODE="${1:-address}"
case "$MODE" in
  address)
    BUILD_DIR="${SANITIZE_BUILD_DIR:-build-asan}"
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    targets=(facestyler_unit_tests facestyler_gpu_tests) ;;
  thread)
    BUILD_DIR="${SANITIZE_BUILD_DIR:-build-tsan}"
    flags="-fsanitize=thread -fno-omit-frame-pointer"
    targets=(facestyler_unit_tests) ;;
  *) echo "usage: tools/sanitize.sh [address|thread]" >&2; exit 2 ;;
esac
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACESTYLER_BUILD_VIEWER=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" > "$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" --target "${targets[@]}" -- -j"$(nproc)"
export FACESTYLER_CACHE_DIR="${FACESTYLER_CACHE_DIR:-$(mktemp -d)}"
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  XDG_RUNTIME_DIR="$(mktemp -d)"
  chmod 700 "$XDG_RUNTIME_DIR"
  export XDG_RUNTIME_DIR
fi
if [ "$MODE" = thread ]; then
  # The suites of every part that runs threads of its own: the control
  # channel's poll thread, the live session's speech queue and audio clock,
  # recognition's parallel decoders, the video writer's encoder and the
  # reader, the live tracker, the landmark model's loader, the maps' completion
  # and the glTF's image encodes, the head cache, and the output sets' writers.
  threaded='ControlChannel.*:ControlProtocol.*:SpeechSession.*:ManualSink.*:FapFeed.*:Gaze.*:Phrases.*'
  threaded+=':Recognition.*:Media.*:VideoReader.*:Track.*:Landmarks.*:MapCompletion.*:GltfExport.*'
  threaded+=':HeadCache.*:AtomicFile.*:OutputSet.*'
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp"
  "$BUILD_DIR/tests/facestyler_unit_tests" --gtest_filter="${TSAN_FILTER:-$threaded}" --gtest_brief=1
  echo "sanitize: the threaded parts' tests ran under ThreadSanitizer with no report"
  exit 0
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"$BUILD_DIR/tests/facestyler_unit_tests" --gtest_filter='-InputMemory.*' --gtest_brief=1
echo "sanitize: the CPU tests ran under ASan + UBSan with no report"
# The Vulkan loader unloads the driver when the last instance goes; what the
# driver still held would then be reported as leaked from an unknown module.
# Preloaded, lavapipe stays mapped to the end, and LeakSanitizer sees its memory
# as what it is: still reachable from the driver.
lvp=$(sed -n 's/.*"library_path": *"\([^"]*\)".*/\1/p' /usr/share/vulkan/icd.d/lvp_icd.*.json | head -1)
asan=$(realpath "$(${CXX:-c++} -print-file-name=libasan.so)")
LD_PRELOAD="$asan $lvp" LP_NUM_THREADS=2 "$BUILD_DIR/tests/facestyler_gpu_tests" --gtest_filter='-Soak.*' --gtest_brief=1
echo "sanitize: the GPU tests ran under ASan + UBSan (lavapipe, validation on) with no report"
