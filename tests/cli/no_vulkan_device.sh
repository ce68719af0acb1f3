#!/usr/bin/env bash
# With no Vulkan driver the tool prints one clear line and exits non-zero (no crash).
set -u
tool="$1"
err=$(VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json "$tool" info 2>&1 >/dev/null)
rc=$?
echo "rc=$rc: $err"
[ $rc -eq 1 ] || { echo "expected exit code 1"; exit 1; }
[ "$(grep -c . <<<"$err")" -eq 1 ] || { echo "expected exactly one line"; exit 1; }
grep -qi 'vulkan' <<<"$err" || { echo "error does not mention Vulkan"; exit 1; }
echo ok
