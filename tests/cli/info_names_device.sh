#!/usr/bin/env bash
# `facestyler info` prints the device and the limits; `--device llvmpipe`
# selects lavapipe by name and `--device 99` is a one-line error.
set -u
tool="$1"
out=$("$tool" --validate --device llvmpipe info) || { echo "info failed (or validation messages)"; exit 1; }
echo "$out"
grep -q '^device: *llvmpipe' <<<"$out" || { echo "device line does not name llvmpipe"; exit 1; }
for key in driver: vulkan: maxImageDimension2D: 'memory heaps:' 'queue families:' timestamps:; do
  grep -q "^$key" <<<"$out" || { echo "missing $key"; exit 1; }
done
err=$("$tool" --device 99 info 2>&1 >/dev/null); rc=$?
[ $rc -ne 0 ] || { echo "--device 99 should fail"; exit 1; }
[ "$(wc -l <<<"$err")" -eq 1 ] || { echo "expected one line, got: $err"; exit 1; }
grep -q 'no Vulkan device matches "99"' <<<"$err" || { echo "unexpected error: $err"; exit 1; }
echo "ok"
