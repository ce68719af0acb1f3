#!/usr/bin/env bash
# The C++ files changed since the formatting baseline (tools/format-base: the
# commit before this check began), committed or not, must be as clang-format
# (Debian 12's clang-format 14, with .clang-format) writes them. Files nobody
# touched since keep their layout until they are next edited, so the check
# never rewrites history wholesale.
#   tools/check_format.sh          check; name each file that differs
#   tools/check_format.sh --fix    format those files in place
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format > /dev/null || { echo "check_format: clang-format is not installed (tools/setup.sh)"; exit 1; }
base=$(cat tools/format-base)
if git rev-parse -q --verify "$base^{commit}" > /dev/null; then
  mapfile -t files < <({ git diff --name-only --diff-filter=ACMR "$base" -- '*.cpp' '*.h' '*.hpp';
                         git ls-files --others --exclude-standard -- '*.cpp' '*.h' '*.hpp'; } | sort -u)
else
  echo "check_format: the baseline $base is not in this clone's history; checking every file"
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h' '*.hpp')
fi
checked=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  case "$f" in tests/fuzz/corpus/* | tests/fuzz/regressions/*) continue ;; esac
  checked+=("$f")
done
bad=()
if [ ${#checked[@]} -gt 0 ]; then
  if [ "${1:-}" = --fix ]; then
    printf '%s\0' "${checked[@]}" | xargs -0 -P "$(nproc)" -n 16 clang-format -i
  else
    # Sixteen files a call, one call a core; a file that differs is named in
    # clang-format's own "FILE:LINE:COL: error:" lines.
    log=$(mktemp)
    trap 'rm -f "$log"' EXIT
    status=0
    printf '%s\0' "${checked[@]}" | xargs -0 -P "$(nproc)" -n 16 clang-format --dry-run -Werror > /dev/null 2> "$log" ||
      status=$?
    mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error:.*/\1/p' "$log" | sort -u)
    if [ "$status" -ne 0 ] && [ ${#bad[@]} -eq 0 ]; then
      cat "$log"
      echo "check_format: clang-format failed (exit $status) without naming a file"
      exit 1
    fi
  fi
fi
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check_format: not as clang-format writes it: %s\n' "${bad[@]}"
  echo "check_format: fix with tools/check_format.sh --fix (or clang-format -i FILE)"
  exit 1
fi
echo "check_format: ${#files[@]} changed file(s) since ${base:0:12}, all formatted"
