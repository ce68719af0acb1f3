#!/usr/bin/env bash
# clang-tidy (.clang-tidy's checks, every finding an error) on the C++ sources
# changed since tools/tidy-base (else the formatting baseline, tools/format-base),
# with the compile commands of a configured build folder.
#   tools/tidy.sh [BUILD_DIR]     default build/
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
command -v clang-tidy > /dev/null || { echo "tidy: clang-tidy is not installed (tools/setup.sh)"; exit 1; }
[ -f "$build/compile_commands.json" ] || { echo "tidy: no $build/compile_commands.json (configure with tools/setup.sh)"; exit 1; }
# tools/tidy-base: the last commit whose changed sources all passed (moved on
# once a landing's CI passed), else the formatting baseline.
base=$(cat tools/tidy-base 2>/dev/null || cat tools/format-base)
if git rev-parse -q --verify "$base^{commit}" > /dev/null; then
  mapfile -t files < <({ git diff --name-only --diff-filter=ACMR "$base" -- '*.cpp';
                         git ls-files --others --exclude-standard -- '*.cpp'; } | sort -u)
else
  echo "tidy: the baseline $base is not in this clone's history; checking every source"
  mapfile -t files < <(git ls-files -- '*.cpp')
fi
sources=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  case "$f" in tests/fuzz/*) continue ;; esac  # built by clang for libFuzzer, not in this build's commands
  grep -q "\"file\": \"$PWD/$f\"" "$build/compile_commands.json" && sources+=("$f")
done
[ ${#sources[@]} -gt 0 ] || { echo "tidy: no changed sources"; exit 0; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet > "$log" 2>&1; then
  grep -E "(warning|error):" "$log" | grep -v "warnings generated" || cat "$log"
  echo "tidy: findings above"
  exit 1
fi
echo "tidy: ${#sources[@]} changed source(s) since ${base:0:12}, no findings"
